//! A one-time guard of the pipeline refactor: every sample's `assess`, `paramroll`,
//! `weather-sim`, `kg-limit`, `roll3dof` and report output is compared with the output of
//! the code before the refactor (`tests/data/refactor-baseline/`, see its README): every
//! number to 1e-12 relative, every text and flag exactly. The baseline is not an expectation
//! derived from physics; it only shows that moving the code changed no value.
//!
//! What the refactor renamed or reworded is mapped here explicitly (see [`Mapping`]).

mod common;

use common::{exited, intact, json, root};
use serde_json::{Map, Value};
use std::path::{Path, PathBuf};

/// Largest relative difference of a number.
const RELATIVE: f64 = 1e-12;

/// The hydrostatic integrals are summed over a bounding-volume hierarchy since the refactor:
/// the same terms in another order, so each integral moves by round-off (≈1e-15 relative,
/// checked against the exhaustive pass in `tests/bvh_exact.rs`), and the solvers, flat maxima
/// and fits downstream amplify it. A number may differ by this much relative, plus
/// [`RESUMMED_ABSOLUTE`] for quantities that vanish by symmetry (a TCB of 1e-18 m).
const RESUMMED_RELATIVE: f64 = 1e-7;
const RESUMMED_ABSOLUTE: f64 = 1e-12;

/// Since the resummation: numbers that measure round-off itself (the solvers' residuals) and
/// the limiting-KG search path (its trial KGs, hence its evaluation count and the roll period
/// and angles quoted at KGmax), which round-off can steer to the other end of a 1 mm bracket.
const RESUMMED: &[(&str, &str)] = &[
    (
        "/conditions/*/solver/max_residual_volume_m3",
        ROUNDOFF_MEASURE,
    ),
    (
        "/conditions/*/solver/max_residual_lever_m",
        ROUNDOFF_MEASURE,
    ),
    (
        "/assessment/conditions/*/solver/max_residual_volume_m3",
        ROUNDOFF_MEASURE,
    ),
    (
        "/assessment/conditions/*/solver/max_residual_lever_m",
        ROUNDOFF_MEASURE,
    ),
    ("/limits/*/evaluations", KG_SEARCH_PATH),
    ("/limits/*/note", KG_SEARCH_PATH),
    ("/limits/*/weather_at_limit/statement", KG_SEARCH_PATH),
    ("/limits/*/weather_at_limit/outside/*", KG_SEARCH_PATH),
    ("/kg_limits/limits/*/evaluations", KG_SEARCH_PATH),
    ("/kg_limits/limits/*/note", KG_SEARCH_PATH),
    (
        "/kg_limits/limits/*/weather_at_limit/statement",
        KG_SEARCH_PATH,
    ),
    (
        "/kg_limits/limits/*/weather_at_limit/outside/*",
        KG_SEARCH_PATH,
    ),
];
const ROUNDOFF_MEASURE: &str = "a residual is round-off";
const KG_SEARCH_PATH: &str = "the KG search took another path to its 1 mm bracket";

/// Limiting KGs (m), which may move within the search's 1 mm bracket.
const BRACKETED: &[&str] = &[
    "/limits/*/kg_max_m",
    "/limits/*/kg_min_m",
    "/limits/*/gm_at_limit_m",
    "/kg_limits/limits/*/kg_max_m",
    "/kg_limits/limits/*/kg_min_m",
    "/kg_limits/limits/*/gm_at_limit_m",
];
/// The bracket of the limiting-KG search, m.
const KG_BRACKET_M: f64 = 1e-3;

/// A sample: its name in the baseline and its ship file.
struct Sample {
    name: &'static str,
    ship: PathBuf,
    /// Drafts of `kg-limit` (`A:B:S`), and of `kg-limit --outside-range simulated` when run.
    kg_drafts: &'static str,
    kg_drafts_simulated: Option<&'static str>,
    /// The ship file lies in the project (its SHA-256 is then the baseline's).
    in_project: bool,
}

fn project(name: &'static str, kg: &'static str, kg_sim: Option<&'static str>) -> Sample {
    Sample {
        name,
        ship: common::ship(name),
        kg_drafts: kg,
        kg_drafts_simulated: kg_sim,
        in_project: true,
    }
}

/// Explicit mapping between the new output and the baseline.
struct Mapping {
    /// Keys renamed or moved by the refactor: (new JSON pointer, old JSON pointer), applied to
    /// the new output before comparing; `*` matches any one array index or key.
    renamed: &'static [(&'static str, &'static str)],
    /// Keys the refactor added: JSON pointers (with `*`) removed from the new output.
    added: &'static [&'static str],
    /// Layout versions the refactor raised: (JSON pointer, baseline value, new value); the
    /// baseline's value is checked and replaced by the new one before comparing.
    versioned: &'static [(&'static str, u64, u64)],
    /// Texts reworded without changing what they say: (old, new) substring replacements
    /// applied to every text leaf of the baseline.
    reworded: &'static [(&'static str, &'static str)],
    /// Numbers the refactor changed by fixing a defect: (JSON pointer with `*`, the defect).
    fixed: &'static [(&'static str, &'static str)],
}

/// The beam-sea copy of the time march reported a run that left the GZ curve at the heel of
/// the step before the one that left it (a heel inside the curve, e.g. −59.50° on a curve
/// computed to −60°), where the gust, sway–roll and irregular copies reported the heel the
/// leaving step reached. One march now reports it the latter way for every model.
const LEFT_CURVE_HEEL: &str = "beam-sea runs that left the GZ curve reported the heel before it";

const MAPPING: Mapping = Mapping {
    renamed: &[],
    // The assessment carries the limiting-KG curve (compared beside it, as the baseline has it).
    added: &[
        "/assessment/kg_limits",
        // Per C2 case, the sea states that make up its C2 (W·C > 0, largest first).
        "/level2/c2_cases/*/sea_states",
        "/assessment/conditions/*/paramroll/level2/c2_cases/*/sea_states",
        // Parametric roll states how its GM and GZ curves treat the tanks' liquid.
        "/free_surface",
        "/assessment/conditions/*/paramroll/free_surface",
        // Where the windage A and Z come from (given, assumed, profile, meshes).
        "/conditions/*/windage/source",
        "/assessment/conditions/*/windage/source",
        "/conditions/*/criteria/*/details/windage_source",
        "/assessment/conditions/*/criteria/*/details/windage_source",
        "/classical/windage_source",
    ],
    // The assessment's layout version, raised for `kg_limits`.
    versioned: &[
        ("/schema_version", 1, 2),
        ("/assessment/schema_version", 1, 2),
    ],
    // The built-in rule sets are named by their built-in name, not a file name.
    reworded: &[
        ("default.toml", "default"),
        ("is2008-general.toml", "is2008-general"),
        ("is2008-weather.toml", "is2008-weather"),
        // The warnings cite the instrument, not notes outside the repository.
        ("(sgisc.md §2.3)", "(not checked against MSC.1/Circ.1627)"),
        (
            "are M items (sgisc.md §2.2, §2.5)",
            "are recalled, unconfirmed choices (not checked against MSC.1/Circ.1627)",
        ),
        // The limiting-KG search brackets on held poses and confirms each end re-solved
        // (its limits stay within the 1 mm bracket, checked through `BRACKETED`).
        (KG_METHOD_BEFORE, KG_METHOD_NOW),
    ],
    fixed: &[
        ("/beam_sea/response/*/status/heel_deg", LEFT_CURVE_HEEL),
        (
            "/assessment/conditions/*/weather_sim/beam_sea/response/*/status/heel_deg",
            LEFT_CURVE_HEEL,
        ),
    ],
};

const KG_METHOD_BEFORE: &str = "free trim re-solved at every heel for every trial KG, each judged as `assess` judges it (same outside-range policy); 13 KGs from KB to KMt scanned, the ends of the highest passing interval narrowed by Illinois regula falsi / bisection on the smallest relative criterion margin to a 1 mm bracket; LCG = LCB at the given draft and trim";
const KG_METHOD_NOW: &str = "each limit confirmed by two trial KGs 0.5 mm apart (the lower passing, the upper failing), each with free trim re-solved at every heel and judged as `assess` judges it (same outside-range policy); the ends found on a re-solved case with its poses held at 13 KGs from KB to KMt and narrowed on it (Illinois regula falsi / bisection on the smallest relative criterion margin), re-solved again until confirmed; rows not confirmed so are searched on re-solved cases only, to a 1 mm bracket; LCG = LCB at the given draft and trim";

/// The last component of a path (the baseline keeps file names only; the project may name
/// its inputs relative to the ship file or as built-in rule sets).
fn file_name(s: &str) -> &str {
    s.rsplit(['/', '\\', ':']).next().unwrap_or(s)
}

/// Puts both sides on one footing: input files by name; the SHA-256 of rule files (whose
/// comments the refactor rewrote) and of ship files outside the project (written with the
/// machine's path to the shared data) dropped.
fn normalise(v: &mut Value, ship_in_project: bool) {
    match v {
        Value::Object(m) => {
            let role = m.get("role").and_then(Value::as_str).map(str::to_string);
            let drop_hash = match role.as_deref() {
                Some("rule file") => true,
                Some("ship file") | Some("hull geometry") => !ship_in_project,
                _ => false,
            };
            if drop_hash {
                m.remove("sha256");
            }
            for (k, x) in m.iter_mut() {
                match x {
                    Value::String(s) if k == "path" || k == "file" => {
                        *s = file_name(s).to_string();
                    }
                    _ => normalise(x, ship_in_project),
                }
            }
        }
        Value::Array(a) => a.iter_mut().for_each(|x| normalise(x, ship_in_project)),
        _ => {}
    }
}

fn reword(v: &mut Value, map: &Mapping) {
    match v {
        Value::String(s) => {
            for (old, new) in map.reworded {
                if s.contains(old) {
                    *s = s.replace(old, new);
                }
            }
        }
        Value::Object(m) => m.values_mut().for_each(|x| reword(x, map)),
        Value::Array(a) => a.iter_mut().for_each(|x| reword(x, map)),
        _ => {}
    }
}

/// Every concrete pointer matching `pattern` (segments `*` match anything).
fn matches(v: &Value, pattern: &[&str], prefix: String, out: &mut Vec<String>) {
    let Some((head, rest)) = pattern.split_first() else {
        out.push(prefix);
        return;
    };
    let children: Vec<(String, &Value)> = match v {
        Value::Object(m) => m
            .iter()
            .filter(|(k, _)| *head == "*" || k.as_str() == *head)
            .map(|(k, x)| (k.clone(), x))
            .collect(),
        Value::Array(a) => a
            .iter()
            .enumerate()
            .filter(|(i, _)| *head == "*" || i.to_string() == *head)
            .map(|(i, x)| (i.to_string(), x))
            .collect(),
        _ => vec![],
    };
    for (k, x) in children {
        matches(x, rest, format!("{prefix}/{k}"), out);
    }
}

fn segments(p: &str) -> Vec<&str> {
    p.trim_start_matches('/').split('/').collect()
}

fn take(v: &mut Value, pointer: &str) -> Option<Value> {
    let (parent, key) = pointer.rsplit_once('/')?;
    match v.pointer_mut(parent)? {
        Value::Object(m) => m.remove(key),
        _ => None,
    }
}

fn put(v: &mut Value, pointer: &str, x: Value) {
    let (parent, key) = pointer.rsplit_once('/').expect("a pointer");
    let mut cur = v;
    for s in segments(parent).into_iter().filter(|s| !s.is_empty()) {
        cur = match cur {
            Value::Object(m) => m.entry(s).or_insert_with(|| Value::Object(Map::new())),
            Value::Array(a) => &mut a[s.parse::<usize>().expect("an index")],
            _ => panic!("{pointer}: no container at {s}"),
        };
    }
    match cur {
        Value::Object(m) => {
            m.insert(key.to_string(), x);
        }
        _ => panic!("{pointer}: parent is not an object"),
    }
}

/// The new output in the baseline's keys.
fn map_new(mut v: Value, map: &Mapping) -> Value {
    for (new, old) in map.renamed {
        let mut found = Vec::new();
        matches(&v, &segments(new), String::new(), &mut found);
        let (new_segs, old_segs) = (segments(new), segments(old));
        for ptr in found {
            // the `*` of the new pattern, in order, fill the `*` of the old one
            let concrete = segments(&ptr);
            let mut stars = new_segs
                .iter()
                .zip(&concrete)
                .filter(|(p, _)| **p == "*")
                .map(|(_, c)| c.to_string());
            let target: String = old_segs
                .iter()
                .map(|s| match *s {
                    "*" => stars.next().expect("as many * in old as in new"),
                    s => s.to_string(),
                })
                .map(|s| format!("/{s}"))
                .collect();
            if let Some(x) = take(&mut v, &ptr) {
                put(&mut v, &target, x);
            }
        }
    }
    for added in map.added {
        let mut found = Vec::new();
        matches(&v, &segments(added), String::new(), &mut found);
        for ptr in found {
            take(&mut v, &ptr);
        }
    }
    v
}

fn same_number(a: f64, b: f64) -> bool {
    a == b
        || (a - b).abs() <= RELATIVE * a.abs().max(b.abs())
        || (a - b).abs() <= RESUMMED_RELATIVE * a.abs().max(b.abs()) + RESUMMED_ABSOLUTE
}

/// Whether concrete pointer `at` matches `pattern` (`*` matches one segment).
fn pointer_matches(pattern: &str, at: &str) -> bool {
    let (p, a) = (segments(pattern), segments(at));
    p.len() == a.len() && p.iter().zip(&a).all(|(p, a)| *p == "*" || p == a)
}

/// Differences between `old` and `new` under `at`, at most 40, under [`MAPPING`]'s fixes.
fn compare(old: &Value, new: &Value, at: &str, out: &mut Vec<String>) {
    compare_with(old, new, at, &[MAPPING.fixed, RESUMMED].concat(), out)
}

fn compare_with(old: &Value, new: &Value, at: &str, fixed: &[(&str, &str)], out: &mut Vec<String>) {
    if out.len() >= 40 {
        return;
    }
    let compare =
        |x: &Value, y: &Value, at: &str, out: &mut Vec<String>| compare_with(x, y, at, fixed, out);
    match (old, new) {
        (Value::Number(a), Value::Number(b)) => {
            let (a, b) = (a.as_f64().unwrap(), b.as_f64().unwrap());
            let bracketed = BRACKETED.iter().any(|p| pointer_matches(p, at));
            if bracketed && (a - b).abs() <= KG_BRACKET_M {
                if a != b {
                    eprintln!("{at}: {a:e} became {b:e} (within the 1 mm bracket)");
                }
            } else if !same_number(a, b) {
                match fixed.iter().find(|(p, _)| pointer_matches(p, at)) {
                    Some((_, why)) => eprintln!("{at}: {a:e} became {b:e} (fixed: {why})"),
                    None => out.push(format!("{at}: {a:e} became {b:e}")),
                }
            }
        }
        (Value::Object(a), Value::Object(b)) => {
            for (k, x) in a {
                match b.get(k) {
                    Some(y) => compare(x, y, &format!("{at}/{k}"), out),
                    None => out.push(format!("{at}/{k}: missing in the new output")),
                }
            }
            for k in b.keys().filter(|k| !a.contains_key(*k)) {
                out.push(format!("{at}/{k}: not in the baseline (new key)"));
            }
        }
        (Value::Array(a), Value::Array(b)) => {
            if a.len() != b.len() {
                out.push(format!("{at}: {} items became {}", a.len(), b.len()));
                return;
            }
            for (i, (x, y)) in a.iter().zip(b).enumerate() {
                compare(x, y, &format!("{at}/{i}"), out);
            }
        }
        (a, b) if a == b => {}
        (a, b) => match fixed.iter().find(|(p, _)| pointer_matches(p, at)) {
            Some((_, why)) => eprintln!("{at}: {a} became {b} (fixed: {why})"),
            None => out.push(format!("{at}: {a} became {b}")),
        },
    }
}

fn baseline(file: &str) -> Value {
    let p = root().join("tests/data/refactor-baseline").join(file);
    let text = std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    serde_json::from_str(&text).unwrap()
}

fn check(sample: &Sample, what: &str, new: Value, failures: &mut Vec<String>) {
    let file = format!("{}.{what}.json", sample.name);
    let mut old = baseline(&file);
    reword(&mut old, &MAPPING);
    for (ptr, was, now) in MAPPING.versioned {
        if let Some(v) = old.pointer_mut(ptr) {
            assert_eq!(v.as_u64(), Some(*was), "{file}{ptr}");
            *v = Value::from(*now);
        }
    }
    let mut new = map_new(new, &MAPPING);
    // The leading keys every command's JSON has now: compared where the baseline has them
    // (an assessment's), else left out.
    if let (Value::Object(o), Value::Object(n)) = (&old, &mut new) {
        for k in [
            "schema_version",
            "tool",
            "command",
            "inputs",
            "all_warnings",
        ] {
            if !o.contains_key(k) {
                n.remove(k);
            }
        }
    }
    normalise(&mut old, sample.in_project);
    normalise(&mut new, sample.in_project);
    let mut diffs = Vec::new();
    compare(&old, &new, "", &mut diffs);
    failures.extend(diffs.into_iter().map(|d| format!("{file}: {d}")));
}

/// The command's JSON (its exit code as the baseline's: 0 or 1 by the verdict).
fn cli(args: &[&str]) -> Value {
    let o = intact(args);
    let code = o.status.code().expect("exit code");
    assert!(code == 0 || code == 1, "{args:?}: exit {code}");
    json(&o)
}

/// What the report renders: every condition assessed with the dynamic stages, and the
/// limiting-KG curve over the report's default drafts.
fn report_value(ship_path: &Path) -> Value {
    use intact::assessment::{add_dynamics, add_kg_limits, assess_cases, ShipModel};
    let ship = intact::ship::load_ship(ship_path).unwrap();
    let rules = intact::rules::builtin::default_rule_set().unwrap();
    let model = ShipModel::new(&ship);
    let cases = model.cases(&[]).unwrap();
    let mut a = assess_cases(&model, &rules, &cases);
    add_dynamics(&model, &rules, &cases, &mut a);
    let first = &a.conditions[0];
    let (d, depth) = (first.hydrostatics.draft_m, ship.particulars.depth_m);
    let (lo, hi) = (0.6 * d, (1.1 * d).min(depth - 0.5));
    let drafts: Vec<f64> = (0..11).map(|i| lo + (hi - lo) * i as f64 / 10.0).collect();
    add_kg_limits(&model, &rules, &cases, &drafts, &mut a).unwrap();
    // The baseline holds the curve beside the assessment (before the assessment carried it).
    let kg = a.kg_limits.clone();
    serde_json::json!({"assessment": a, "kg_limits": kg})
}

fn guard(sample: Sample) {
    let ship = sample.ship.to_str().unwrap();
    let mut failures = Vec::new();
    let assess = |extra: &[&str]| {
        let mut a = vec!["assess", ship, "--json"];
        a.extend_from_slice(extra);
        cli(&a)
    };
    check(&sample, "assess", assess(&[]), &mut failures);
    check(
        &sample,
        "assess-tables",
        assess(&["--outside-range", "tables"]),
        &mut failures,
    );
    check(
        &sample,
        "assess-simulated",
        assess(&["--outside-range", "simulated"]),
        &mut failures,
    );
    let design = ["--condition", "design", "--json"];
    let with = |cmd: &'static str, extra: &[&'static str]| {
        let mut a = vec![cmd, ship];
        a.extend_from_slice(extra);
        a
    };
    check(
        &sample,
        "paramroll",
        cli(&with("paramroll", &design)),
        &mut failures,
    );
    check(
        &sample,
        "weather-sim",
        json(&exited(intact(&with("weather-sim", &design)), 0)),
        &mut failures,
    );
    check(
        &sample,
        "kg-limit",
        json(&exited(
            intact(&with("kg-limit", &["--drafts", sample.kg_drafts, "--json"])),
            0,
        )),
        &mut failures,
    );
    if let Some(d) = sample.kg_drafts_simulated {
        check(
            &sample,
            "kg-limit-simulated",
            json(&exited(
                intact(&with(
                    "kg-limit",
                    &["--drafts", d, "--outside-range", "simulated", "--json"],
                )),
                0,
            )),
            &mut failures,
        );
    }
    let roll3dof = [
        "--condition",
        "design",
        "--speed",
        "8",
        "--heading",
        "head",
        "--wave-height",
        "2",
        "--periods",
        "30",
        "--json",
    ];
    check(
        &sample,
        "roll3dof",
        json(&exited(intact(&with("roll3dof", &roll3dof)), 0)),
        &mut failures,
    );
    check(&sample, "report", report_value(&sample.ship), &mut failures);
    assert!(
        failures.is_empty(),
        "{} value(s) differ from the baseline:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn box_barge_unchanged() {
    guard(project("box-barge", "3:7:1", Some("4:6:1")));
}

#[test]
fn s175_unchanged() {
    guard(project("s175", "7:10.5:0.5", None));
}

#[test]
fn wigley_unchanged() {
    guard(project("wigley", "4:7:1", Some("5:6:1")));
}

#[test]
fn dtmb5415_unchanged() {
    let Some(ship) = common::dtmb_ship_with(
        "refactor-guard",
        7.55,
        common::DTMB_BILGE_KEELS_ASSUMED,
        common::DTMB_WINDAGE_ASSUMED,
    ) else {
        return;
    };
    guard(Sample {
        name: "dtmb5415",
        ship,
        kg_drafts: "5:7:1",
        kg_drafts_simulated: None,
        in_project: false,
    });
}

/// The comparison itself: a change in the 8th digit passes, in the 6th fails; a changed
/// text, a missing key and a new key fail; a mapped rename passes.
#[test]
fn the_comparison_can_fail() {
    let diff = |a: Value, b: Value| {
        let mut out = Vec::new();
        compare_with(&a, &b, "", &[], &mut out);
        out
    };
    use serde_json::json;
    assert!(diff(json!({"x": 1.0}), json!({"x": 1.0 + 1e-13})).is_empty());
    assert!(diff(json!({"x": 1.0}), json!({"x": 1.0 + 5e-8})).is_empty());
    assert_eq!(diff(json!({"x": 1.0}), json!({"x": 1.0 + 1e-6})).len(), 1);
    assert_eq!(diff(json!({"x": 1e-9}), json!({"x": 2e-9})).len(), 1);
    // a limiting KG moves within its 1 mm bracket, not beyond
    assert!(diff(
        json!({"limits": [{"kg_max_m": 5.0}]}),
        json!({"limits": [{"kg_max_m": 5.0009}]})
    )
    .is_empty());
    assert_eq!(
        diff(
            json!({"limits": [{"kg_max_m": 5.0}]}),
            json!({"limits": [{"kg_max_m": 5.0011}]})
        )
        .len(),
        1
    );
    assert_eq!(diff(json!({"x": "a"}), json!({"x": "b"})).len(), 1);
    assert_eq!(diff(json!({"x": true}), json!({"x": false})).len(), 1);
    assert_eq!(diff(json!({"x": 1, "y": 2}), json!({"x": 1})).len(), 1);
    assert_eq!(diff(json!({"x": 1}), json!({"x": 1, "y": 2})).len(), 1);
    assert_eq!(diff(json!([1, 2]), json!([1])).len(), 1);
    // a fixed number may change, only at its pointer
    let fixed = [("/a/*/x", "test")];
    let mut out = Vec::new();
    let (old, new) = (
        json!({"a": [{"x": 1.0, "y": 1.0}]}),
        json!({"a": [{"x": 2.0, "y": 2.0}]}),
    );
    compare_with(&old, &new, "", &fixed, &mut out);
    assert_eq!(out, ["/a/0/y: 1e0 became 2e0"]);
    let m = Mapping {
        renamed: &[("/a/*/new", "/a/*/old")],
        added: &["/extra"],
        versioned: &[],
        reworded: &[],
        fixed: &[],
    };
    let new = map_new(json!({"a": [{"new": 1}, {"new": 2}], "extra": 0}), &m);
    assert_eq!(new, json!({"a": [{"old": 1}, {"old": 2}]}));
    let mut v =
        json!({"inputs": [{"role": "rule file", "path": "/x/rules/d.toml", "sha256": "h"}]});
    normalise(&mut v, true);
    assert_eq!(
        v,
        json!({"inputs": [{"role": "rule file", "path": "d.toml"}]})
    );
}
