//! Shards: the cases split into N groups of balanced estimated cost (longest processing time
//! first, deterministic), and the shard a run takes (`--shard I/N`, or the index a batch
//! scheduler gives the task).

use super::error::SweepError;
use serde::{Deserialize, Serialize};

/// One shard of a plan: its case indices in plan order and their summed cost.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Shard {
    pub index: usize,
    pub cost: f64,
    pub cases: Vec<usize>,
}

/// Splits cases of these costs into `n` shards (n ≥ 1) by LPT: the costliest case first (ties
/// by index), each to the shard of least cost so far (ties: the lowest shard). The result does
/// not depend on anything but the costs and `n`.
pub fn balance(costs: &[f64], n: usize) -> Vec<Shard> {
    let n = n.max(1);
    let mut order: Vec<usize> = (0..costs.len()).collect();
    order.sort_by(|&a, &b| costs[b].total_cmp(&costs[a]).then(a.cmp(&b)));
    let mut shards: Vec<Shard> = (0..n)
        .map(|index| Shard {
            index,
            cost: 0.0,
            cases: Vec::new(),
        })
        .collect();
    for i in order {
        let least = (0..n)
            .min_by(|&a, &b| shards[a].cost.total_cmp(&shards[b].cost).then(a.cmp(&b)))
            .expect("n ≥ 1");
        shards[least].cost += costs[i];
        shards[least].cases.push(i);
    }
    for s in &mut shards {
        s.cases.sort_unstable();
    }
    shards
}

/// Shard `index` (0-based) of `count`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ShardChoice {
    pub index: usize,
    pub count: usize,
}

/// Parses `I/N` (0 ≤ I < N).
pub fn parse_shard(value: &str) -> Result<ShardChoice, SweepError> {
    let bad = |message: &str| SweepError::Shard {
        value: value.to_string(),
        message: message.to_string(),
    };
    let (i, n) = value
        .split_once('/')
        .ok_or_else(|| bad("expected I/N, e.g. 0/4 (I counts from 0)"))?;
    let index: usize = i
        .trim()
        .parse()
        .map_err(|_| bad("I is not a whole number"))?;
    let count: usize = n
        .trim()
        .parse()
        .map_err(|_| bad("N is not a whole number"))?;
    if count == 0 || index >= count {
        return Err(bad("expected 0 ≤ I < N"));
    }
    Ok(ShardChoice { index, count })
}

/// The shard index a batch scheduler gives the task: `SLURM_ARRAY_TASK_ID`, else Kubernetes'
/// `JOB_COMPLETION_INDEX`; `None` when neither is set. `plan_shards` is the plan's shard
/// count (an array resubmitted for one failed task, `--array=I`, still names its shard).
pub fn shard_from_env(
    var: impl Fn(&str) -> Option<String>,
    plan_shards: usize,
) -> Result<Option<ShardChoice>, SweepError> {
    let (name, value) = match (var("SLURM_ARRAY_TASK_ID"), var("JOB_COMPLETION_INDEX")) {
        (Some(v), _) => ("SLURM_ARRAY_TASK_ID", v),
        (None, Some(v)) => ("JOB_COMPLETION_INDEX", v),
        (None, None) => return Ok(None),
    };
    let bad = |message: String| SweepError::Shard {
        value: format!("{name}={value}"),
        message,
    };
    let index: usize = value
        .trim()
        .parse()
        .map_err(|_| bad("not a whole number".into()))?;
    if index >= plan_shards {
        return Err(bad(format!(
            "the plan has {plan_shards} shards (0 to {})",
            plan_shards - 1
        )));
    }
    Ok(Some(ShardChoice {
        index,
        count: plan_shards,
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lpt_balances_and_keeps_plan_order_inside_a_shard() {
        // LPT on 7,6,5,4,3,2,1 into 3: 7→0, 6→1, 5→2, 4→2 (9), 3→1 (9), 2→0 (9), 1→0 (10).
        let costs = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0];
        let s = balance(&costs, 3);
        assert_eq!(s[0].cases, vec![0, 1, 6]);
        assert_eq!(s[1].cases, vec![2, 5]);
        assert_eq!(s[2].cases, vec![3, 4]);
        assert_eq!(
            s.iter().map(|s| s.cost).collect::<Vec<_>>(),
            vec![10.0, 9.0, 9.0]
        );
        // every case exactly once, more shards than cases leaves some empty
        let s = balance(&costs[..2], 4);
        let mut all: Vec<usize> = s.iter().flat_map(|s| s.cases.clone()).collect();
        all.sort_unstable();
        assert_eq!(all, vec![0, 1]);
        assert!(s[2].cases.is_empty() && s[3].cases.is_empty());
    }

    #[test]
    fn a_shard_is_i_of_n() {
        assert_eq!(
            parse_shard("2/7").unwrap(),
            ShardChoice { index: 2, count: 7 }
        );
        for bad in ["7/7", "1", "a/2", "0/0", "-1/3"] {
            assert!(parse_shard(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn the_scheduler_names_the_shard() {
        let env = |pairs: &'static [(&'static str, &'static str)]| {
            move |k: &str| {
                pairs
                    .iter()
                    .find(|(n, _)| *n == k)
                    .map(|(_, v)| v.to_string())
            }
        };
        assert_eq!(shard_from_env(env(&[]), 3).unwrap(), None);
        let s = shard_from_env(env(&[("SLURM_ARRAY_TASK_ID", "2")]), 3).unwrap();
        assert_eq!(s, Some(ShardChoice { index: 2, count: 3 }));
        let k = shard_from_env(env(&[("JOB_COMPLETION_INDEX", "1")]), 3).unwrap();
        assert_eq!(k, Some(ShardChoice { index: 1, count: 3 }));
        assert!(shard_from_env(env(&[("SLURM_ARRAY_TASK_ID", "3")]), 3).is_err());
        assert!(shard_from_env(env(&[("SLURM_ARRAY_TASK_ID", "x")]), 3).is_err());
    }
}
