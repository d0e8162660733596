//! Running cases of a plan into a results folder: in parallel (rayon), each result written
//! atomically as soon as its case ends, cases whose result is already there skipped, and the
//! summary in plan order whatever the order the cases end in.

use super::case::Case;
use super::error::SweepError;
use super::plan::Plan;
use super::store::{prepare_dir, read_result, result_path, write_atomic, CaseResult, CASE_FORMAT};
use crate::assessment::inputs::sha256_hex;
use rayon::prelude::*;
use std::path::Path;

/// What a case's command gave: its exit code (0 or 1) and its `--json` text.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseOutput {
    pub exit_status: u8,
    pub json: String,
}

/// How a run went, each list in plan order.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RunSummary {
    pub ran: Vec<usize>,
    /// Cases whose result was already in the folder.
    pub skipped: Vec<usize>,
    /// Cases that could not be run, with the reason (no result is written for them).
    pub failed: Vec<(usize, String)>,
}

enum Done {
    Ran,
    Skipped,
    Failed(String),
}

/// Runs the plan's cases `selected` (indices) into `dir` with `exec`, which runs one case.
/// A case whose files changed since the plan was made is not run (it fails).
pub fn run_cases<F>(
    plan: &Plan,
    selected: &[usize],
    dir: &Path,
    exec: F,
) -> Result<RunSummary, SweepError>
where
    F: Fn(&Case) -> Result<CaseOutput, String> + Sync,
{
    prepare_dir(dir, plan)?;
    let done: Vec<(usize, Result<Done, SweepError>)> = selected
        .par_iter()
        .map(|&i| (i, run_one(plan, &plan.cases[i], dir, &exec)))
        .collect();
    let mut summary = RunSummary::default();
    for (i, d) in done {
        match d? {
            Done::Ran => summary.ran.push(i),
            Done::Skipped => summary.skipped.push(i),
            Done::Failed(why) => summary.failed.push((i, why)),
        }
    }
    Ok(summary)
}

fn run_one<F>(plan: &Plan, case: &Case, dir: &Path, exec: &F) -> Result<Done, SweepError>
where
    F: Fn(&Case) -> Result<CaseOutput, String>,
{
    let path = result_path(dir, &case.id);
    if path.exists() {
        let r = read_result(&path)?;
        if r.plan_id != plan.plan_id || r.id != case.id || r.index != case.index {
            return Err(SweepError::Results {
                path,
                message: "a result of another plan or case".into(),
            });
        }
        return Ok(Done::Skipped);
    }
    for f in case
        .files
        .iter()
        .filter(|f| !f.path.starts_with("builtin:"))
    {
        if sha256_hex(Path::new(&f.path)).as_deref() != Some(f.sha256.as_str()) {
            return Ok(Done::Failed(format!(
                "{} {}: changed or unreadable since the plan was made; plan the sweep again",
                f.role, f.path
            )));
        }
    }
    let out = match exec(case) {
        Ok(o) => o,
        Err(why) => return Ok(Done::Failed(why)),
    };
    let output: serde_json::Value = match serde_json::from_str(&out.json) {
        Ok(v) => v,
        Err(e) => {
            return Ok(Done::Failed(format!(
                "the command's JSON does not parse: {e}"
            )))
        }
    };
    let result = CaseResult {
        format: CASE_FORMAT.into(),
        plan_id: plan.plan_id.clone(),
        tool_version: plan.tool.version.clone(),
        index: case.index,
        id: case.id.clone(),
        exit_status: out.exit_status,
        output,
    };
    let text = serde_json::to_string_pretty(&result).expect("a result serialises") + "\n";
    write_atomic(&path, text.as_bytes())?;
    Ok(Done::Ran)
}
