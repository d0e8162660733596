//! The input files of an assessment with their SHA-256, so a report names exactly what it
//! was computed from.

use crate::rules::RuleSet;
use crate::ship::{HullSource, Ship};
use serde::Serialize;
use sha2::{Digest, Sha256};
use std::path::Path;

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct InputFile {
    pub role: &'static str,
    pub path: String,
    /// Hex SHA-256 of the file's bytes, or `None` if it could not be read again.
    pub sha256: Option<String>,
}

/// SHA-256 of a file, hex.
pub fn sha256_hex(path: &Path) -> Option<String> {
    let bytes = std::fs::read(path).ok()?;
    let d = Sha256::digest(&bytes);
    Some(d.iter().map(|b| format!("{b:02x}")).collect())
}

pub fn input_files(ship: &Ship, rules: &RuleSet) -> Vec<InputFile> {
    let mut v = vec![InputFile {
        role: "ship file",
        path: ship.path.display().to_string(),
        sha256: sha256_hex(&ship.path),
    }];
    let hull = match &ship.hull.source {
        HullSource::Stl { path } | HullSource::Offsets { path } => path.clone(),
    };
    v.push(InputFile {
        role: "hull geometry",
        path: hull.display().to_string(),
        sha256: sha256_hex(&hull),
    });
    for f in &rules.source_files {
        v.push(InputFile {
            role: "rule file",
            path: f.display().to_string(),
            sha256: sha256_hex(f),
        });
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    /// FIPS 180-2 test vector: SHA-256("abc").
    #[test]
    fn sha256_of_abc() {
        let dir = std::env::temp_dir().join(format!("intact-sha-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let f = dir.join("abc.txt");
        std::fs::write(&f, b"abc").unwrap();
        assert_eq!(
            sha256_hex(&f).unwrap(),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        );
    }
}
