//! The plan of a sweep: every case of the axes crossed (ships × conditions × rule sets ×
//! drafts × trims × seeds, in that nesting), each with its id and estimated cost, and the
//! shards of balanced cost.

use super::case::{case_id, hex, Case, CaseInputs, FileDigest};
use super::error::SweepError;
use super::file::{RulesChoice, SweepCommand, SweepFile};
use super::shard::{balance, Shard};
use crate::assessment::inputs::sha256_hex;
use crate::hydrostatics::tanks::load_ship;
use crate::rules::{builtin, load_rule_set};
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use std::path::Path;

/// Format tag of a plan file.
pub const PLAN_FORMAT: &str = "intact-sweep-plan/1";

/// The program that made a plan or a result.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Tool {
    pub name: String,
    pub version: String,
}

impl Tool {
    /// This program.
    pub fn this() -> Self {
        Self {
            name: "intact".into(),
            version: env!("CARGO_PKG_VERSION").into(),
        }
    }
}

/// A sweep's plan (`plan.json`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Plan {
    pub format: String,
    /// [`plan_id`] of the tool version and the case ids; independent of the shard count.
    pub plan_id: String,
    pub tool: Tool,
    pub sweep_file: String,
    pub sweep_sha256: String,
    pub cases: Vec<Case>,
    pub shards: Vec<Shard>,
}

/// Hex SHA-256 of the tool version and every case id in order.
pub fn plan_id(tool: &Tool, cases: &[Case]) -> String {
    let mut h = Sha256::new();
    h.update(format!("{} {}", tool.name, tool.version).as_bytes());
    for c in cases {
        h.update(b"\n");
        h.update(c.id.as_bytes());
    }
    hex(&h.finalize())
}

/// Relative cost of one case: a weight per command (about its work relative to one GZ
/// curve) times `1 + triangles / 1000` (the clipping work grows with the mesh). Units are
/// relative, not seconds; only their ratios balance the shards.
pub fn case_cost(inputs: &CaseInputs, triangles: usize) -> f64 {
    let weight = match inputs.command.as_str() {
        "gz" => 1.0,
        "assess" => 5.0,
        "paramroll" => 20.0,
        "kg-limit" => 20.0,
        "weather-sim" => {
            let r = inputs.realisations.unwrap_or(20) as f64;
            let d = inputs.duration_s.unwrap_or(3600.0);
            50.0 * (r / 20.0) * (d / 3600.0)
        }
        _ => 1.0,
    };
    weight * (1.0 + triangles as f64 / 1000.0)
}

/// The plan of `sweep` in `shard_count` shards (≥ 1). Reads every ship (its conditions, its
/// hull for the cost) and digests every file a case reads.
pub fn plan_sweep(sweep: &SweepFile, shard_count: usize) -> Result<Plan, SweepError> {
    if shard_count == 0 {
        return Err(SweepError::Option {
            flag: "shards",
            value: "0".into(),
            message: "at least 1 shard".into(),
        });
    }
    let rules: Vec<(Option<RulesChoice>, Vec<FileDigest>)> = match &sweep.rules {
        None => vec![(None, vec![])],
        Some(list) => list
            .iter()
            .map(|r| Ok((Some(r.clone()), rules_digests(sweep, r)?)))
            .collect::<Result<_, SweepError>>()?,
    };
    let mut cases = Vec::new();
    for (label, path) in &sweep.ships {
        let ship_err = |m: String| sweep.error_at("ships", format!("{label}: {m}"));
        let ship_file = std::fs::canonicalize(path).map_err(|e| ship_err(e.to_string()))?;
        let ship = load_ship(&ship_file).map_err(|e| ship_err(e.to_string()))?;
        let mut files = vec![digest("ship file", &ship_file).map_err(ship_err)?];
        for file in ship.geometry_files() {
            files.push(digest(file.role, file.path).map_err(ship_err)?);
        }
        let names: Vec<String> = ship.conditions.iter().map(|c| c.name.clone()).collect();
        let conditions: Vec<Option<String>> = match &sweep.conditions {
            Some(list) => {
                if let Some(missing) = list.iter().find(|n| !names.contains(n)) {
                    return Err(sweep.error_at(
                        "conditions",
                        format!(
                            "{label} has no condition {missing:?}; it has: {}",
                            names.join(", ")
                        ),
                    ));
                }
                list.iter().cloned().map(Some).collect()
            }
            None if sweep.command == SweepCommand::KgLimit => vec![None],
            None if names.is_empty() => {
                return Err(ship_err("the ship file has no loading condition".into()))
            }
            None => names.into_iter().map(Some).collect(),
        };
        let triangles = ship.hull.mesh.triangles.len();
        for condition in &conditions {
            for (choice, digest) in &rules {
                for draft_m in axis(&sweep.drafts_m) {
                    for trim_m in axis(&sweep.trims_m) {
                        for seed in axis(&sweep.seeds) {
                            let inputs = CaseInputs {
                                command: sweep.command.name().into(),
                                ship: label.clone(),
                                condition: condition.clone(),
                                rules: choice.as_ref().map(|r| r.label.clone()),
                                draft_m,
                                trim_m,
                                seed,
                                heels: sweep.heels.clone(),
                                fixed_trim: sweep.fixed_trim,
                                realisations: sweep.realisations,
                                duration_s: sweep.duration_s,
                                outside_range: sweep.outside_range.clone(),
                            };
                            let mut case_files = files.clone();
                            case_files.extend(digest.clone());
                            let cost = case_cost(&inputs, triangles);
                            cases.push(Case {
                                index: cases.len(),
                                id: case_id(&inputs, &case_files),
                                inputs,
                                ship_file: ship_file.clone(),
                                rules_arg: choice.as_ref().map(|r| match digest.first() {
                                    Some(d) if !r.is_builtin => d.path.clone(),
                                    _ => r.arg.clone(),
                                }),
                                files: case_files,
                                cost,
                            });
                        }
                    }
                }
            }
        }
    }
    let tool = Tool::this();
    let costs: Vec<f64> = cases.iter().map(|c| c.cost).collect();
    Ok(Plan {
        format: PLAN_FORMAT.into(),
        plan_id: plan_id(&tool, &cases),
        tool,
        sweep_file: sweep.path.display().to_string(),
        sweep_sha256: sha256_hex(&sweep.path).unwrap_or_default(),
        shards: balance(&costs, shard_count),
        cases,
    })
}

/// The digest of the file at `path` (made absolute).
fn digest(role: &str, path: &Path) -> Result<FileDigest, String> {
    let abs = std::fs::canonicalize(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let sha256 = sha256_hex(&abs).ok_or_else(|| format!("{}: cannot read", abs.display()))?;
    Ok(FileDigest {
        role: role.into(),
        path: abs.display().to_string(),
        sha256,
    })
}

/// The values of an optional axis: one `None` when absent.
fn axis<T: Copy>(values: &Option<Vec<T>>) -> Vec<Option<T>> {
    match values {
        None => vec![None],
        Some(v) => v.iter().copied().map(Some).collect(),
    }
}

/// The digests of a rule set's files: the file itself first, then (a criteria set) every
/// file it includes, so that an edited include changes the case ids.
fn rules_digests(sweep: &SweepFile, r: &RulesChoice) -> Result<Vec<FileDigest>, SweepError> {
    let err = |m: String| sweep.error_at("rules", format!("{}: {m}", r.label));
    let of_builtin = |b: &builtin::BuiltinRuleFile| FileDigest {
        role: "rule file".into(),
        path: b.label(),
        sha256: b.sha256(),
    };
    if r.is_builtin {
        let b = builtin::find(&r.label).map_err(|e| err(e.to_string()))?;
        return Ok(vec![of_builtin(b)]);
    }
    let first = digest("rule file", Path::new(&r.arg)).map_err(err)?;
    let mut all = vec![first.clone()];
    if sweep.command != SweepCommand::Paramroll {
        // the parametric-roll rule file includes nothing; a criteria set may
        let set = load_rule_set(Path::new(&first.path)).map_err(|e| err(e.to_string()))?;
        for f in set.source_files.iter().skip(1) {
            all.push(match builtin::of_path(f) {
                Some(b) => of_builtin(b),
                None => digest("rule file", f).map_err(err)?,
            });
        }
    }
    Ok(all)
}

/// Reads a plan written by `intact sweep plan`, refusing one of another format or tool
/// version, or whose ids or shards do not add up.
pub fn read_plan(path: &Path) -> Result<Plan, SweepError> {
    let bad = |message: String| SweepError::Plan {
        path: path.to_path_buf(),
        message,
    };
    let text = crate::read_limit::read_text(path, crate::read_limit::MAX_TABLE_BYTES).map_err(
        |source| SweepError::Io {
            path: path.to_path_buf(),
            source,
        },
    )?;
    let plan: Plan =
        serde_json::from_str(&text).map_err(|e| bad(format!("not a sweep plan: {e}")))?;
    if plan.format != PLAN_FORMAT {
        return Err(bad(format!(
            "format {:?}, expected {PLAN_FORMAT:?}",
            plan.format
        )));
    }
    let tool = Tool::this();
    if plan.tool != tool {
        return Err(bad(format!(
            "made by {} {}, this is {} {}: plan the sweep again",
            plan.tool.name, plan.tool.version, tool.name, tool.version
        )));
    }
    for (i, c) in plan.cases.iter().enumerate() {
        if c.index != i || c.id != case_id(&c.inputs, &c.files) {
            return Err(bad(format!(
                "case {i}: its index or id does not match its inputs"
            )));
        }
    }
    if plan.plan_id != plan_id(&tool, &plan.cases) {
        return Err(bad("the plan id does not match its cases".into()));
    }
    let mut seen = vec![0usize; plan.cases.len()];
    for s in &plan.shards {
        for &i in &s.cases {
            *seen
                .get_mut(i)
                .ok_or_else(|| bad(format!("shard {}: no case {i}", s.index)))? += 1;
        }
    }
    if plan.shards.is_empty() || seen.iter().any(|&n| n != 1) {
        return Err(bad("the shards do not hold every case exactly once".into()));
    }
    let mut ids: Vec<&str> = plan.cases.iter().map(|c| c.id.as_str()).collect();
    ids.sort_unstable();
    if ids.windows(2).any(|w| w[0] == w[1]) {
        return Err(bad("two cases have the same id".into()));
    }
    Ok(plan)
}
