//! The source tree follows the pipeline: no top-level module of `src/` uses one that comes
//! after it in [`PIPELINE`], so there is no import cycle between top-level modules either.
//! [`UTILITIES`] serve every module and use no pipeline module themselves. Every `crate::`
//! path of every `src/**/*.rs` file is checked, tests beside the code included; comments are
//! not code and are skipped.

use std::path::{Path, PathBuf};

/// The pipeline, first stage first: a module may use the ones before it.
const PIPELINE: [&str; 11] = [
    "geometry",
    "ship",
    "hydrostatics",
    "rules",
    "dynamics",
    "paramroll",
    "assessment",
    "report",
    "sweep",
    "service",
    "cli",
];

/// Usable by every module; they use no pipeline module.
const UTILITIES: [&str; 4] = ["numeric", "snippet", "read_limit", "progress"];

/// Rank of a top-level module: its place in the pipeline, utilities first (−1); `None` for a
/// module in neither list.
fn rank(module: &str) -> Option<isize> {
    if UTILITIES.contains(&module) {
        return Some(-1);
    }
    PIPELINE
        .iter()
        .position(|m| *m == module)
        .map(|i| i as isize)
}

/// The text of `source` without comments (`//` to the end of the line, `/* … */`) and with
/// the contents of string literals blanked, so neither counts as a use.
fn code_only(source: &str) -> String {
    let mut out = String::with_capacity(source.len());
    let mut i = 0;
    let mut in_str = false;
    while i < source.len() {
        let rest = &source[i..];
        let ch = rest.chars().next().unwrap();
        if in_str {
            if rest.starts_with("\\\\") || rest.starts_with("\\\"") {
                out.push_str("  ");
                i += 2;
                continue;
            }
            if ch == '"' {
                in_str = false;
                out.push('"');
            } else {
                out.push(if ch == '\n' { '\n' } else { ' ' });
            }
            i += ch.len_utf8();
        } else if let Some(raw) = rest.strip_prefix("r#\"") {
            // raw string r#"…"#
            let end = raw.find("\"#").map_or(rest.len(), |e| e + 5);
            out.push_str("\"\"");
            i += end;
        } else if rest.starts_with("'\"'") {
            i += 3;
        } else if rest.starts_with("'\\\"'") {
            i += 4;
        } else if ch == '"' {
            in_str = true;
            out.push('"');
            i += 1;
        } else if rest.starts_with("//") {
            i += rest.find('\n').unwrap_or(rest.len());
        } else if rest.starts_with("/*") {
            i += rest.find("*/").map_or(rest.len(), |e| e + 2);
        } else {
            out.push(ch);
            i += ch.len_utf8();
        }
    }
    out
}

/// Top-level modules named by the `crate::` paths of `code` (`crate::a::…` and the members
/// of `crate::{a::…, b}`).
fn crate_paths(code: &str) -> Vec<String> {
    let ident = |s: &str| -> String {
        s.chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect()
    };
    let mut out = Vec::new();
    for (at, _) in code.match_indices("crate::") {
        // `crate` as a whole word
        if at > 0 {
            let prev = code[..at].chars().last().unwrap();
            if prev.is_alphanumeric() || prev == '_' {
                continue;
            }
        }
        let rest = code[at + "crate::".len()..].trim_start();
        if let Some(group) = rest.strip_prefix('{') {
            let end = group.find('}').unwrap_or(group.len());
            out.extend(
                group[..end]
                    .split(',')
                    .map(|m| ident(m.trim()))
                    .filter(|m| !m.is_empty()),
            );
        } else {
            out.push(ident(rest));
        }
    }
    out
}

/// The upward uses of a file of top-level module `module`: (used module, why it is refused).
fn refused_uses(module: &str, source: &str) -> Vec<(String, &'static str)> {
    let Some(own) = rank(module) else {
        return vec![(module.to_string(), "is not a listed top-level module")];
    };
    crate_paths(&code_only(source))
        .into_iter()
        .filter(|m| m != module)
        .filter_map(|m| match rank(&m) {
            // a constant or type of the crate root (e.g. `crate::G_M_S2`)
            None if m.chars().next().is_some_and(char::is_uppercase) => None,
            None => Some((m, "is not a listed top-level module")),
            Some(_) if own == -1 && rank(&m) != Some(-1) => {
                Some((m, "is a pipeline module, used by a utility"))
            }
            Some(r) if r > own => Some((m, "comes later in the pipeline")),
            Some(_) => None,
        })
        .collect()
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

#[test]
fn no_module_uses_a_later_stage() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    files.sort();
    let mut refused = Vec::new();
    let mut seen = 0;
    for f in &files {
        let rel = f.strip_prefix(&src).unwrap();
        let first = rel
            .components()
            .next()
            .unwrap()
            .as_os_str()
            .to_str()
            .unwrap();
        // the crate root declares the modules; the binary uses the library by name
        if first == "lib.rs" || first == "main.rs" {
            continue;
        }
        let module = first.trim_end_matches(".rs");
        let text = std::fs::read_to_string(f).unwrap();
        seen += 1;
        for (m, why) in refused_uses(module, &text) {
            refused.push(format!("src/{}: `crate::{m}` {why}", rel.display()));
        }
    }
    assert!(
        seen > 100,
        "only {seen} source files found under {}",
        src.display()
    );
    refused.dedup();
    assert!(
        refused.is_empty(),
        "the pipeline is {PIPELINE:?} (utilities {UTILITIES:?}); these uses go against it:\n{}",
        refused.join("\n")
    );
}

/// The checker finds an upward use in code, in a `crate::{…}` group and in a test beside the
/// code, and not in a comment or a string.
#[test]
fn the_checker_can_fail() {
    let refused = |m: &str, s: &str| {
        refused_uses(m, s)
            .into_iter()
            .map(|(m, _)| m)
            .collect::<Vec<_>>()
    };
    assert_eq!(
        refused("paramroll", "use crate::assessment::dynamic::X;"),
        ["assessment"]
    );
    assert_eq!(
        refused("hydrostatics", "use crate::{geometry::Mesh, rules::Rule};"),
        ["rules"]
    );
    assert_eq!(
        refused(
            "rules",
            "#[cfg(test)]\nmod t { fn f() { crate::cli::run(); } }"
        ),
        ["cli"]
    );
    assert!(refused("rules", "// see crate::cli\n/* crate::report */ let x = 1;").is_empty());
    assert!(refused(
        "rules",
        "use crate::hydrostatics::GzCurve; let g = crate::G_M_S2;"
    )
    .is_empty());
    assert_eq!(refused("numeric", "use crate::ship::Ship;"), ["ship"]);
    assert_eq!(refused("newstage", "use crate::numeric::x;"), ["newstage"]);
    assert!(refused(
        "rules",
        "let s = \"crate::cli\"; let q = '\"'; let r = r#\"crate::cli\"#;"
    )
    .is_empty());
}
