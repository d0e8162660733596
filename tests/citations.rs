//! Comments, doc comments, rule files and templates cite what a reader of this repository can
//! open, or the instrument and paragraph (IS Code 2008 Part A 2.3.4, MSC.1/Circ.1200 §4.6,
//! Matusiak, Dynamics of a Rigid Ship, eq. (7.27)): never a path of the development machine,
//! never a section of the notes the project was written from, never an issue number.
//!
//! Scanned: `src/`, `rules/`, `templates/` and `README.md`. A failure names every offending
//! `file:line`.

use std::path::{Path, PathBuf};

/// Notes kept outside the repository; a reader of the repository cannot open them.
const OUTSIDE_NOTES: [&str; 4] = [
    "physics.md",
    "sgisc.md",
    "is-code-2008.md",
    "architecture.md",
];

/// What a line must not contain, as (lower-case substring, why).
const FORBIDDEN: [(&str, &str); 3] = [
    ("/work/", "a path of the development machine"),
    ("shared/spec", "the notes outside the repository"),
    ("spec §", "a section of the notes outside the repository"),
];

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Every file under `dir`, in a fixed order.
fn files_under(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let mut paths: Vec<PathBuf> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
    paths.sort();
    for p in paths {
        if p.is_dir() {
            files_under(&p, out);
        } else {
            out.push(p);
        }
    }
}

/// An issue reference: "issue 5", "Issues #12", "(#7)". Digits must follow.
fn cites_an_issue(lower: &str) -> bool {
    let starts_with_digit = |s: &str| s.chars().next().is_some_and(|c| c.is_ascii_digit());
    for (i, _) in lower.match_indices("issue") {
        let mut rest = &lower[i + "issue".len()..];
        rest = rest.strip_prefix('s').unwrap_or(rest);
        rest = rest.trim_start();
        rest = rest.strip_prefix('#').unwrap_or(rest);
        if starts_with_digit(rest) {
            return true;
        }
    }
    lower
        .match_indices("(#")
        .any(|(i, _)| starts_with_digit(&lower[i + 2..]))
}

/// What is wrong with one line, if anything.
fn defect(line: &str) -> Option<String> {
    let lower = line.to_lowercase();
    if let Some(name) = OUTSIDE_NOTES.iter().find(|n| lower.contains(*n)) {
        return Some(format!(
            "cites {name}, notes outside the repository: cite the instrument and paragraph or the published source instead"
        ));
    }
    if let Some((s, why)) = FORBIDDEN.iter().find(|(s, _)| lower.contains(s)) {
        return Some(format!("contains {s:?}, {why}"));
    }
    if cites_an_issue(&lower) {
        return Some("cites an issue number".into());
    }
    None
}

/// Every offending line of the scanned files, as `file:line: why: text`.
fn offences() -> Vec<String> {
    let root = root();
    let mut files = Vec::new();
    for dir in ["src", "rules", "templates"] {
        files_under(&root.join(dir), &mut files);
    }
    files.push(root.join("README.md"));
    assert!(
        files.len() > 50,
        "the scan found only {} files under {}",
        files.len(),
        root.display()
    );
    let mut found = Vec::new();
    for file in &files {
        let Ok(text) = std::fs::read_to_string(file) else {
            continue; // not text (e.g. an image)
        };
        let shown = file
            .strip_prefix(&root)
            .unwrap_or(file)
            .display()
            .to_string();
        for (n, line) in text.lines().enumerate() {
            if let Some(why) = defect(line) {
                found.push(format!("{shown}:{}: {why}: {}", n + 1, line.trim()));
            }
        }
    }
    found
}

#[test]
fn sources_cite_only_what_a_reader_can_open() {
    let found = offences();
    assert!(
        found.is_empty(),
        "{} line(s) cite what a reader of the repository cannot open:\n{}",
        found.len(),
        found.join("\n")
    );
}

#[test]
fn the_check_catches_each_kind_of_citation() {
    for bad in [
        "//! Exact integrals (physics.md §2).",
        "# Numbers from /work/shared/spec/is-code-2008.md §1.1.",
        "/// The table s (spec §2.4).",
        "// see ../shared/spec/notes",
        "//! Parametric roll (issue 5): GM against the crest.",
        "//! From Issues #12 and #13.",
        "/// Fixed in (#42).",
        "/// Reads /work/shared/data/s175/offsets.csv.",
    ] {
        assert!(defect(bad).is_some(), "not caught: {bad}");
    }
    for good in [
        "//! IS Code 2008 Part A 2.3.4; MSC.1/Circ.1200 §4.6.",
        "//! Matusiak, Dynamics of a Rigid Ship, eq. (7.27).",
        "fn issue_free() {}",
        "th { color: #111; }",
        "// the data folder: INTACT_SHARED_DATA, else ../shared/data",
        "//! See tests/bad_inputs/README.md.",
    ] {
        assert_eq!(defect(good), None, "{good}");
    }
}
