//! The results folder of a sweep: a copy of the plan (`plan.json`) and one result file per
//! case (`<id>.json`), each written atomically (a temporary file in the folder, then renamed),
//! so that a killed run leaves whole files or none.

use super::error::SweepError;
use super::plan::{read_plan, Plan};
use serde::{Deserialize, Serialize};
use std::io::Write;
use std::path::{Path, PathBuf};

/// Format tag of a case's result file.
pub const CASE_FORMAT: &str = "intact-sweep-case/1";

/// The result of one case, as `sweep run` writes it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CaseResult {
    pub format: String,
    pub plan_id: String,
    pub tool_version: String,
    pub index: usize,
    pub id: String,
    /// The command's exit code: 0 success / every criterion passes, 1 a criterion fails.
    pub exit_status: u8,
    /// The command's `--json` output.
    pub output: serde_json::Value,
}

/// The copy of the plan in the results folder.
pub fn plan_copy_path(dir: &Path) -> PathBuf {
    dir.join("plan.json")
}

/// The result file of the case with this id.
pub fn result_path(dir: &Path, id: &str) -> PathBuf {
    dir.join(format!("{id}.json"))
}

/// True for the name of a result file: 64 hex digits and `.json`.
pub fn is_result_name(name: &str) -> bool {
    name.strip_suffix(".json")
        .is_some_and(|id| id.len() == 64 && id.bytes().all(|b| b.is_ascii_hexdigit()))
}

/// Writes `bytes` to `path` through a temporary file in the same folder and a rename.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), SweepError> {
    let err = |source| SweepError::Write {
        path: path.to_path_buf(),
        source,
    };
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let mut tmp = tempfile::Builder::new()
        .prefix(".partial-")
        .tempfile_in(dir)
        .map_err(err)?;
    tmp.write_all(bytes).map_err(err)?;
    #[cfg(unix)]
    {
        // a temporary file is private (0600); a result is read by the merge job and by others
        use std::os::unix::fs::PermissionsExt;
        tmp.as_file()
            .set_permissions(std::fs::Permissions::from_mode(0o644))
            .map_err(err)?;
    }
    tmp.as_file().sync_all().map_err(err)?;
    tmp.persist(path).map_err(|e| err(e.error))?;
    Ok(())
}

/// Prepares `dir` for `plan`: creates it and writes the plan's copy, or checks that the copy
/// already there is of the same plan.
pub fn prepare_dir(dir: &Path, plan: &Plan) -> Result<(), SweepError> {
    std::fs::create_dir_all(dir).map_err(|source| SweepError::Write {
        path: dir.to_path_buf(),
        source,
    })?;
    let copy = plan_copy_path(dir);
    if copy.exists() {
        let there = read_plan(&copy)?;
        if there.plan_id != plan.plan_id {
            return Err(SweepError::Results {
                path: dir.to_path_buf(),
                message: format!(
                    "holds the results of another plan ({}); give another --out folder",
                    there.plan_id
                ),
            });
        }
        return Ok(());
    }
    let text = serde_json::to_string_pretty(plan).expect("a plan serialises") + "\n";
    write_atomic(&copy, text.as_bytes())
}

/// Reads a case's result file.
pub fn read_result(path: &Path) -> Result<CaseResult, SweepError> {
    let text = crate::read_limit::read_text(path, crate::read_limit::MAX_TABLE_BYTES).map_err(
        |source| SweepError::Io {
            path: path.to_path_buf(),
            source,
        },
    )?;
    let r: CaseResult = serde_json::from_str(&text).map_err(|e| SweepError::Results {
        path: path.to_path_buf(),
        message: format!("not a case result: {e}"),
    })?;
    if r.format != CASE_FORMAT {
        return Err(SweepError::Results {
            path: path.to_path_buf(),
            message: format!("format {:?}, expected {CASE_FORMAT:?}", r.format),
        });
    }
    Ok(r)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_atomic_write_leaves_only_the_file() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("a.json");
        write_atomic(&p, b"{}").unwrap();
        write_atomic(&p, b"[1]").unwrap();
        assert_eq!(std::fs::read(&p).unwrap(), b"[1]");
        let names: Vec<_> = std::fs::read_dir(dir.path())
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names, vec![std::ffi::OsString::from("a.json")]);
        assert!(is_result_name(&format!("{}.json", "a".repeat(64))));
        assert!(
            !is_result_name("plan.json") && !is_result_name(&format!("{}.json", "g".repeat(64)))
        );
    }
}
