//! The input files of an assessment with their SHA-256, so a report names exactly what it
//! was computed from. No absolute path goes into a result: the ship file is named as given
//! on the command line (its file name when that was absolute), every other file relative to
//! the ship file's folder, and a built-in rule file `builtin:NAME` with the hash of its text.

use crate::rules::builtin;
use crate::rules::RuleSet;
use crate::ship::Ship;
use serde::Serialize;
use sha2::{Digest, Sha256};
use std::path::{Component, Path, PathBuf};

#[derive(Debug, Clone, Serialize, PartialEq, schemars::JsonSchema)]
pub struct InputFile {
    pub role: &'static str,
    /// The ship file as given (or its file name), the others relative to its folder, or
    /// `builtin:NAME`.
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

/// A path for an output: as given when relative, its file name when absolute.
pub fn shown_path(path: &Path) -> String {
    if path.is_absolute() {
        path.file_name()
            .map_or_else(String::new, |n| n.to_string_lossy().into_owned())
    } else {
        path.display().to_string()
    }
}

/// `file` relative to the folder of the ship file `ship_path` (both as the program knows
/// them, relative to the working folder or absolute). Without a common root (another drive)
/// the file name alone.
pub fn relative_to_ship(ship_path: &Path, file: &Path) -> String {
    let folder = ship_path.parent().unwrap_or(Path::new(""));
    if let Ok(rest) = file.strip_prefix(folder) {
        if rest.components().all(|c| matches!(c, Component::Normal(_))) {
            return rest.display().to_string();
        }
    }
    let absolute = |p: &Path| -> Option<PathBuf> {
        let dir = if p.as_os_str().is_empty() {
            Path::new(".")
        } else {
            p
        };
        std::fs::canonicalize(dir).ok()
    };
    let file_folder = file.parent().unwrap_or(Path::new(""));
    match (absolute(folder), absolute(file_folder), file.file_name()) {
        (Some(from), Some(to), Some(name)) => match relative_path(&from, &to) {
            Some(r) => r.join(name).display().to_string(),
            None => name.to_string_lossy().into_owned(),
        },
        (_, _, Some(name)) => name.to_string_lossy().into_owned(),
        _ => shown_path(file),
    }
}

/// The path from folder `from` to folder `to`, both absolute and normalised; `None` when they
/// share no root.
fn relative_path(from: &Path, to: &Path) -> Option<PathBuf> {
    let a: Vec<Component> = from.components().collect();
    let b: Vec<Component> = to.components().collect();
    if a.first() != b.first() {
        return None;
    }
    let common = a.iter().zip(&b).take_while(|(x, y)| x == y).count();
    let mut r = PathBuf::new();
    for _ in common..a.len() {
        r.push("..");
    }
    for c in &b[common..] {
        r.push(c.as_os_str());
    }
    Some(r)
}

/// The ship file, its geometry files and its rule files.
pub fn input_files(ship: &Ship, rules: &RuleSet) -> Vec<InputFile> {
    let mut v = ship_input_files(ship);
    for f in &rules.source_files {
        v.push(match builtin::of_path(f) {
            Some(b) => InputFile {
                role: "rule file",
                path: b.label(),
                sha256: Some(b.sha256()),
            },
            None => InputFile {
                role: "rule file",
                path: relative_to_ship(&ship.path, f),
                sha256: sha256_hex(f),
            },
        });
    }
    v
}

/// The ship file and every geometry file it names (hull, tank meshes, superstructures).
pub fn ship_input_files(ship: &Ship) -> Vec<InputFile> {
    let mut v = vec![InputFile {
        role: "ship file",
        path: shown_path(&ship.path),
        sha256: sha256_hex(&ship.path),
    }];
    for file in ship.geometry_files() {
        v.push(InputFile {
            role: file.role,
            path: relative_to_ship(&ship.path, file.path),
            sha256: sha256_hex(file.path),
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

    #[test]
    fn paths_are_named_relative_to_the_ship_file() {
        // a hull beside the ship file, as the ship file writes it
        assert_eq!(
            relative_to_ship(
                Path::new("ships/s175/ship.toml"),
                Path::new("ships/s175/o.csv")
            ),
            "o.csv"
        );
        assert_eq!(
            relative_to_ship(Path::new("/a/b/ship.toml"), Path::new("/a/b/mesh/h.stl")),
            "mesh/h.stl"
        );
        assert_eq!(
            relative_to_ship(Path::new("ship.toml"), Path::new("h.stl")),
            "h.stl"
        );
        // a file elsewhere: up from the ship's folder (real folders, resolved)
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        assert_eq!(
            relative_to_ship(
                &root.join("ships/s175/ship.toml"),
                &root.join("rules/default.toml")
            ),
            "../../rules/default.toml"
        );
        assert_eq!(
            relative_path(Path::new("/x/y/z"), Path::new("/x/w")).unwrap(),
            Path::new("../../w")
        );
        // the ship file itself: as given, or its name when absolute
        assert_eq!(
            shown_path(Path::new("ships/a/ship.toml")),
            "ships/a/ship.toml"
        );
        assert_eq!(shown_path(Path::new("/home/u/a/ship.toml")), "ship.toml");
    }
}
