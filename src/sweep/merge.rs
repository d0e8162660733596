//! Merging a results folder into one result: every case of the plan exactly once, in plan
//! order, all of the same plan and tool version; and its table as CSV.

use super::case::CaseInputs;
use super::error::SweepError;
use super::plan::{read_plan, Tool};
use super::store::{is_result_name, plan_copy_path, read_result, result_path};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// Format tag of a merged result.
pub const RESULT_FORMAT: &str = "intact-sweep-result/1";

/// A merged sweep (`result.json`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Merged {
    pub format: String,
    pub plan_id: String,
    pub tool: Tool,
    pub sweep_file: String,
    pub summary: MergedSummary,
    pub cases: Vec<MergedCase>,
}

/// Counts of the cases by exit code.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MergedSummary {
    pub cases: usize,
    /// Exit code 0: success (every criterion passes, where the command has criteria).
    pub passed: usize,
    /// Exit code 1: a criterion fails.
    pub criterion_failed: usize,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MergedCase {
    pub index: usize,
    pub id: String,
    pub inputs: CaseInputs,
    pub exit_status: u8,
    pub output: serde_json::Value,
}

/// Merges the results folder `dir` (written by `sweep run`).
pub fn merge_results(dir: &Path) -> Result<Merged, SweepError> {
    let plan = read_plan(&plan_copy_path(dir))?;
    let bad = |message: String| SweepError::Results {
        path: dir.to_path_buf(),
        message,
    };
    let entries = std::fs::read_dir(dir).map_err(|source| SweepError::Io {
        path: dir.to_path_buf(),
        source,
    })?;
    for e in entries {
        let e = e.map_err(|source| SweepError::Io {
            path: dir.to_path_buf(),
            source,
        })?;
        let name = e.file_name().to_string_lossy().into_owned();
        if is_result_name(&name) && !plan.cases.iter().any(|c| format!("{}.json", c.id) == name) {
            return Err(bad(format!(
                "{name}: the result of a case that is not in the plan"
            )));
        }
    }
    let mut missing = Vec::new();
    let mut cases = Vec::with_capacity(plan.cases.len());
    for c in &plan.cases {
        let path = result_path(dir, &c.id);
        if !path.exists() {
            missing.push(c.index);
            continue;
        }
        let r = read_result(&path)?;
        if r.plan_id != plan.plan_id || r.id != c.id || r.index != c.index {
            return Err(bad(format!(
                "{}: the result of another plan or case",
                path.display()
            )));
        }
        if r.tool_version != plan.tool.version {
            return Err(bad(format!(
                "{}: made by intact {}, the plan by {}",
                path.display(),
                r.tool_version,
                plan.tool.version
            )));
        }
        cases.push(MergedCase {
            index: c.index,
            id: c.id.clone(),
            inputs: c.inputs.clone(),
            exit_status: r.exit_status,
            output: r.output,
        });
    }
    if !missing.is_empty() {
        let shown: Vec<String> = missing.iter().take(20).map(|i| i.to_string()).collect();
        return Err(bad(format!(
            "{} of {} cases have no result (cases {}{}): run them (`intact sweep run`) first",
            missing.len(),
            plan.cases.len(),
            shown.join(", "),
            if missing.len() > 20 { ", …" } else { "" }
        )));
    }
    let passed = cases.iter().filter(|c| c.exit_status == 0).count();
    Ok(Merged {
        format: RESULT_FORMAT.into(),
        plan_id: plan.plan_id,
        tool: plan.tool,
        sweep_file: plan.sweep_file,
        summary: MergedSummary {
            cases: cases.len(),
            passed,
            criterion_failed: cases.len() - passed,
        },
        cases,
    })
}

/// The merged cases as CSV: one row per case, its axis values, its verdict and, where the
/// command gives one number a designer reads first, that number.
pub fn merged_csv(m: &Merged) -> Result<String, csv::Error> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record([
        "index",
        "id",
        "command",
        "ship",
        "condition",
        "rules",
        "draft_m",
        "trim_m",
        "seed",
        "exit_status",
        "verdict",
        "key_result",
        "key_value",
    ])?;
    for c in &m.cases {
        let i = &c.inputs;
        let num = |v: Option<f64>| v.map(|x| x.to_string()).unwrap_or_default();
        let (key, value) = key_result(&i.command, &c.output);
        w.write_record([
            c.index.to_string(),
            c.id.clone(),
            i.command.clone(),
            i.ship.clone(),
            i.condition.clone().unwrap_or_default(),
            i.rules.clone().unwrap_or_default(),
            num(i.draft_m),
            num(i.trim_m),
            i.seed.map(|s| s.to_string()).unwrap_or_default(),
            c.exit_status.to_string(),
            verdict(&i.command, c.exit_status).to_string(),
            key.to_string(),
            value.map(|x| x.to_string()).unwrap_or_default(),
        ])?;
    }
    let bytes = w.into_inner().map_err(|e| e.into_error())?;
    Ok(String::from_utf8(bytes).expect("the CSV is UTF-8"))
}

/// The exit code in words, as the command means it.
fn verdict(command: &str, exit_status: u8) -> &'static str {
    match (command, exit_status) {
        ("gz", 0) => "computed",
        ("paramroll", 0) => "not vulnerable",
        ("paramroll", _) => "vulnerable or not assessed",
        (_, 0) => "pass",
        _ => "fail",
    }
}

/// The number of a command's JSON a designer reads first, by name.
fn key_result(command: &str, output: &serde_json::Value) -> (&'static str, Option<f64>) {
    let at = |pointer: &str| output.pointer(pointer).and_then(serde_json::Value::as_f64);
    match command {
        "assess" => ("gm_m", at("/conditions/0/gz/gm_m")),
        "gz" => ("gm_m", at("/gm_m")),
        "kg-limit" => ("kg_max_m", at("/limits/0/kg_max_m")),
        _ => ("", None),
    }
}
