//! One case of a sweep: its inputs, the files it reads with their SHA-256, its stable id and
//! its estimated cost.

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use std::path::PathBuf;

/// What a case runs: the command and its values on every axis. Files appear by the name the
/// sweep file gives them; their contents enter the id through [`Case::files`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CaseInputs {
    pub command: String,
    /// The ship file as the sweep file names it (relative to the sweep file's folder).
    pub ship: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub condition: Option<String>,
    /// The rule set as the sweep file names it (`None`: the command's default).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rules: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub draft_m: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub trim_m: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heels: Option<String>,
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub fixed_trim: bool,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub realisations: Option<u64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub duration_s: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub outside_range: Option<String>,
}

/// A file a case reads, with the SHA-256 of its bytes when the plan was made.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FileDigest {
    /// `ship file`, `hull geometry` or `rule file`.
    pub role: String,
    /// Absolute path (a built-in rule set: `builtin:NAME`).
    pub path: String,
    pub sha256: String,
}

/// A planned case.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Case {
    /// Position in the plan (the merged result's order).
    pub index: usize,
    /// [`case_id`] of the inputs and the files' digests.
    pub id: String,
    pub inputs: CaseInputs,
    /// The ship file, absolute.
    pub ship_file: PathBuf,
    /// The `--rules` value: `builtin:NAME` or an absolute path (`None`: the default).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rules_arg: Option<String>,
    pub files: Vec<FileDigest>,
    /// Estimated cost in relative units (see `plan::case_cost`), for balancing shards.
    pub cost: f64,
}

/// Hex SHA-256 of the case's inputs (as JSON) and of each file's role and digest: the same
/// inputs and file contents give the same id on any machine and in any folder.
pub fn case_id(inputs: &CaseInputs, files: &[FileDigest]) -> String {
    let mut h = Sha256::new();
    h.update(
        serde_json::to_string(inputs)
            .expect("case inputs serialise")
            .as_bytes(),
    );
    for f in files {
        h.update(b"\n");
        h.update(f.role.as_bytes());
        h.update(b":");
        h.update(f.sha256.as_bytes());
    }
    hex(&h.finalize())
}

pub(crate) fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn inputs() -> CaseInputs {
        CaseInputs {
            command: "assess".into(),
            ship: "s/ship.toml".into(),
            condition: Some("design".into()),
            rules: None,
            draft_m: None,
            trim_m: None,
            seed: None,
            heels: None,
            fixed_trim: false,
            realisations: None,
            duration_s: None,
            outside_range: None,
        }
    }

    fn file(sha: &str, path: &str) -> FileDigest {
        FileDigest {
            role: "ship file".into(),
            path: path.into(),
            sha256: sha.into(),
        }
    }

    #[test]
    fn the_id_follows_inputs_and_contents_not_where_the_files_are() {
        let a = case_id(&inputs(), &[file("ab", "/x/ship.toml")]);
        assert_eq!(a.len(), 64);
        assert_eq!(a, case_id(&inputs(), &[file("ab", "/elsewhere/ship.toml")]));
        assert_ne!(a, case_id(&inputs(), &[file("ac", "/x/ship.toml")]));
        let mut other = inputs();
        other.condition = Some("light".into());
        assert_ne!(a, case_id(&other, &[file("ab", "/x/ship.toml")]));
    }
}
