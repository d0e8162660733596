//! The rule files of `rules/`, compiled into the crate so that a copied or installed binary
//! needs no file beside it. A built-in file is named `builtin:NAME` (NAME its file name without
//! `.toml`); its includes are resolved among the built-in files, never on disk.

use super::error::RuleError;
use super::ruleset::{parse_rule_set_with, RuleSet};
use sha2::{Digest, Sha256};
use std::path::{Path, PathBuf};

/// What a built-in file holds, and so which command reads it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BuiltinKind {
    /// A criteria rule set (`assess`, `kg-limit`, `report`, `weather-sim`).
    Criteria,
    /// The parametric-roll rule data of `paramroll`.
    ParametricRoll,
}

/// One rule file compiled in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BuiltinRuleFile {
    /// The file name without `.toml`, e.g. `default`.
    pub name: &'static str,
    pub kind: BuiltinKind,
    /// The file's text, exactly as in `rules/`.
    pub text: &'static str,
}

impl BuiltinRuleFile {
    /// `builtin:NAME`, the name that stands for the file in outputs and in `--rules`.
    pub fn label(&self) -> String {
        format!("{PREFIX}{}", self.name)
    }

    /// Hex SHA-256 of the text.
    pub fn sha256(&self) -> String {
        Sha256::digest(self.text.as_bytes())
            .iter()
            .map(|b| format!("{b:02x}"))
            .collect()
    }

    /// The criteria rule set with its includes (an error for the parametric-roll data).
    pub fn rule_set(&self) -> Result<RuleSet, RuleError> {
        if self.kind != BuiltinKind::Criteria {
            return Err(RuleError::NotCriteria { name: self.label() });
        }
        parse_rule_set_with(self.text, Path::new(&self.label()), &load_included)
    }
}

/// The prefix of a built-in file's name.
pub(crate) const PREFIX: &str = "builtin:";

/// The criteria rule set used when none is named.
pub const DEFAULT: &str = "default";

/// The parametric-roll rule data used when none is named.
pub const PARAMETRIC_ROLL: &str = "sgisc-parametric-roll";

/// The text of `rules/sgisc-parametric-roll.toml`.
pub(crate) const PARAMETRIC_ROLL_TOML: &str =
    include_str!("../../rules/sgisc-parametric-roll.toml");

/// Every file of `rules/`, in the order `intact rules list` prints them.
pub const BUILTIN: &[BuiltinRuleFile] = &[
    BuiltinRuleFile {
        name: DEFAULT,
        kind: BuiltinKind::Criteria,
        text: include_str!("../../rules/default.toml"),
    },
    BuiltinRuleFile {
        name: "is2008-general",
        kind: BuiltinKind::Criteria,
        text: include_str!("../../rules/is2008-general.toml"),
    },
    BuiltinRuleFile {
        name: "is2008-weather",
        kind: BuiltinKind::Criteria,
        text: include_str!("../../rules/is2008-weather.toml"),
    },
    BuiltinRuleFile {
        name: "is2008-passenger",
        kind: BuiltinKind::Criteria,
        text: include_str!("../../rules/is2008-passenger.toml"),
    },
    BuiltinRuleFile {
        name: PARAMETRIC_ROLL,
        kind: BuiltinKind::ParametricRoll,
        text: PARAMETRIC_ROLL_TOML,
    },
];

/// The built-in file called `name` (with or without the `builtin:` prefix and `.toml`).
pub fn find(name: &str) -> Result<&'static BuiltinRuleFile, RuleError> {
    let bare = name.strip_prefix(PREFIX).unwrap_or(name);
    let bare = bare.strip_suffix(".toml").unwrap_or(bare);
    BUILTIN
        .iter()
        .find(|b| b.name == bare)
        .ok_or_else(|| RuleError::UnknownBuiltin {
            name: name.to_string(),
            known: names(),
        })
}

/// The names of the built-in files.
pub fn names() -> Vec<&'static str> {
    BUILTIN.iter().map(|b| b.name).collect()
}

/// The built-in file a path stands for, when it is written `builtin:NAME`.
pub fn of_path(path: &Path) -> Option<&'static BuiltinRuleFile> {
    let s = path.to_str()?;
    s.starts_with(PREFIX).then(|| find(s).ok()).flatten()
}

/// True when the path is written `builtin:…` (a built-in name, known or not).
pub fn is_builtin_path(path: &Path) -> bool {
    path.to_str().is_some_and(|s| s.starts_with(PREFIX))
}

/// The path an `include = ["X.toml"]` of a built-in file stands for: `builtin:X`.
pub(crate) fn include_path(included: &str) -> PathBuf {
    let bare = included.strip_suffix(".toml").unwrap_or(included);
    PathBuf::from(format!("{PREFIX}{bare}"))
}

/// Reads an include written `builtin:NAME` (or one of a built-in file): only built-in
/// criteria files exist there.
pub(crate) fn load_included(path: &Path) -> std::io::Result<String> {
    match of_path(path) {
        Some(b) if b.kind == BuiltinKind::Criteria => Ok(b.text.to_string()),
        _ => Err(std::io::Error::new(
            std::io::ErrorKind::NotFound,
            format!(
                "no built-in criteria rule set of that name (built in: {})",
                criteria_names().join(", ")
            ),
        )),
    }
}

fn criteria_names() -> Vec<&'static str> {
    BUILTIN
        .iter()
        .filter(|b| b.kind == BuiltinKind::Criteria)
        .map(|b| b.name)
        .collect()
}

/// The default criteria rule set, the combined IS Code 2008 set.
pub fn default_rule_set() -> Result<RuleSet, RuleError> {
    find(DEFAULT)?.rule_set()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every file of `rules/` is built in, with exactly the text on disk.
    #[test]
    fn every_rule_file_is_built_in_verbatim() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("rules");
        let mut on_disk: Vec<String> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .filter(|n| n.ends_with(".toml"))
            .collect();
        on_disk.sort();
        let mut built: Vec<String> = BUILTIN.iter().map(|b| format!("{}.toml", b.name)).collect();
        built.sort();
        assert_eq!(on_disk, built);
        for b in BUILTIN {
            let text = std::fs::read_to_string(dir.join(format!("{}.toml", b.name))).unwrap();
            assert_eq!(b.text, text, "{}", b.name);
        }
    }

    /// The built-in default reads the same criteria as the file on disk, named `builtin:`.
    #[test]
    fn builtin_default_equals_the_file_on_disk_with_builtin_names() {
        let disk = super::super::load_rule_set(
            &Path::new(env!("CARGO_MANIFEST_DIR")).join("rules/default.toml"),
        )
        .unwrap();
        let built = default_rule_set().unwrap();
        assert_eq!(built.name, disk.name);
        assert_eq!(built.instrument, disk.instrument);
        assert_eq!(built.paragraphs, disk.paragraphs);
        let ids = |s: &RuleSet| s.criteria.iter().map(|c| c.id.clone()).collect::<Vec<_>>();
        assert_eq!(ids(&built), ids(&disk));
        let kinds = |s: &RuleSet| {
            s.criteria
                .iter()
                .map(|c| c.kind.clone())
                .collect::<Vec<_>>()
        };
        assert_eq!(kinds(&built), kinds(&disk));
        let files: Vec<String> = built
            .source_files
            .iter()
            .map(|p| p.display().to_string())
            .collect();
        assert_eq!(
            files,
            [
                "builtin:default",
                "builtin:is2008-general",
                "builtin:is2008-weather"
            ]
        );
        // the passenger set includes the general and weather sets too
        let p = find("builtin:is2008-passenger")
            .unwrap()
            .rule_set()
            .unwrap();
        assert!(p.criterion("IS2008-A2.2.1-a").is_some() && p.weather_rule().is_some());
    }

    #[test]
    fn names_are_found_with_or_without_prefix_and_suffix() {
        for n in [
            "default",
            "builtin:default",
            "default.toml",
            "builtin:default.toml",
        ] {
            assert_eq!(find(n).unwrap().name, "default", "{n}");
        }
        let e = find("builtin:nope").unwrap_err().to_string();
        assert!(
            e.contains("builtin:nope") && e.contains("is2008-general"),
            "{e}"
        );
        let e = find(PARAMETRIC_ROLL)
            .unwrap()
            .rule_set()
            .unwrap_err()
            .to_string();
        assert!(e.contains("parametric-roll"), "{e}");
    }

    /// FIPS 180-2 test vector for the hash: SHA-256("abc").
    #[test]
    fn sha256_of_the_text() {
        let b = BuiltinRuleFile {
            name: "x",
            kind: BuiltinKind::Criteria,
            text: "abc",
        };
        assert_eq!(
            b.sha256(),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        );
    }
}
