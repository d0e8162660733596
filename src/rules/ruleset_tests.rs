//! Tests of rule-file reading: the shipped files load; every kind of bad file is refused
//! with its file and line.

use super::*;
use crate::rules::kinds::CriterionKind;

fn rules_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("rules")
}

const GOOD: &str = r#"name = "test"
instrument = "test instrument"
paragraphs = ["A 1"]

[[criterion]]
id = "T-1"
title = "area"
kind = "area"
reference = "A 1"
from_deg = 0
to_deg = "min(40, flooding)"
min_mrad = 0.09
"#;

fn parse(text: &str) -> Result<RuleSet, RuleError> {
    parse_rule_set_str(text, Path::new("/nowhere/test.toml"))
}

/// `GOOD` with line `n` (1-based) replaced.
fn with_line(n: usize, replacement: &str) -> String {
    GOOD.lines()
        .enumerate()
        .map(|(i, l)| if i + 1 == n { replacement } else { l })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn shipped_rule_files_load() {
    let general = load_rule_set(&rules_dir().join("is2008-general.toml")).unwrap();
    let ids: Vec<&str> = general.criteria.iter().map(|c| c.id.as_str()).collect();
    assert_eq!(
        ids,
        [
            "IS2008-A2.2.1-a",
            "IS2008-A2.2.1-b",
            "IS2008-A2.2.1-c",
            "IS2008-A2.2.2",
            "IS2008-A2.2.3",
            "IS2008-A2.2.4"
        ]
    );
    match &general.criteria[1].kind {
        CriterionKind::Area(a) => {
            assert_eq!(a.to_deg.text(), "min(40, flooding)");
            assert_eq!(
                a.min_mrad,
                crate::rules::kinds::area::RequiredArea::Fixed(0.09)
            );
        }
        k => panic!("{k:?}"),
    }
    let weather = load_rule_set(&rules_dir().join("is2008-weather.toml")).unwrap();
    assert_eq!(weather.criteria.len(), 1);
    let default = load_rule_set(&rules_dir().join("default.toml")).unwrap();
    assert_eq!(default.criteria.len(), 7);
    assert_eq!(default.source_files.len(), 3);
    assert_eq!(default.weather_rule().unwrap().wind_pressure_pa, 504.0);
    assert!(general.weather_rule().is_none());
    // the location is the `[[criterion]]` header line in the included file
    let text = std::fs::read_to_string(rules_dir().join("is2008-general.toml")).unwrap();
    let id_line = text
        .lines()
        .position(|l| l.contains("\"IS2008-A2.2.4\""))
        .unwrap()
        + 1;
    let loc = &default.criterion("IS2008-A2.2.4").unwrap().location;
    assert_eq!(loc.line, id_line - 1);
    assert!(loc.file.ends_with("is2008-general.toml"));
    assert!(default.paragraphs.contains(&"Part A 2.3".to_string()));
    let pax = load_rule_set(&rules_dir().join("is2008-passenger.toml")).unwrap();
    assert_eq!(pax.criteria.len(), 9);
    assert!(pax.criteria.iter().any(|c| c.id == "IS2008-A3.1-turning"));
}

#[test]
fn good_text_parses() {
    let s = parse(GOOD).unwrap();
    assert_eq!(s.name, "test");
    assert_eq!(s.criteria[0].location.line, 5);
}

#[test]
fn misspelt_key_is_refused_with_line_and_known_keys() {
    let e = parse(&with_line(12, "min_mrd = 0.09")).unwrap_err();
    match &e {
        RuleError::UnknownKey {
            line,
            key,
            known,
            path,
            ..
        } => {
            assert_eq!(*line, 12);
            assert_eq!(key, "min_mrd");
            assert!(known.contains(&"min_mrad"));
            assert_eq!(path, Path::new("/nowhere/test.toml"));
        }
        other => panic!("{other:?}"),
    }
    assert!(e.to_string().starts_with("/nowhere/test.toml:12:"), "{e}");
}

#[test]
fn misspelt_top_level_key_is_refused_with_line() {
    let e = parse(&with_line(3, "paragraph = [\"A 1\"]")).unwrap_err();
    match e {
        RuleError::Syntax { line, message, .. } => {
            assert_eq!(line, 3, "{message}");
            assert!(message.contains("paragraph"), "{message}");
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn unknown_kind_lists_known_kinds() {
    let e = parse(&with_line(8, "kind = \"aera\"")).unwrap_err();
    let msg = e.to_string();
    match e {
        RuleError::UnknownKind {
            line, kind, known, ..
        } => {
            assert_eq!(line, 8);
            assert_eq!(kind, "aera");
            assert_eq!(known, crate::rules::KINDS.to_vec());
        }
        other => panic!("{other:?}"),
    }
    assert!(msg.contains("area, gz_at_or_beyond"), "{msg}");
}

#[test]
fn missing_limit_is_refused_at_the_criterion() {
    let e = parse(&with_line(12, "")).unwrap_err();
    match e {
        RuleError::MissingKey { line, key, .. } => {
            assert_eq!(line, 5);
            assert_eq!(key, "min_mrad");
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn non_numeric_angle_is_refused_with_line() {
    for bad in [
        "to_deg = \"forty\"",
        "to_deg = true",
        "to_deg = \"min(40, floding)\"",
    ] {
        let e = parse(&with_line(11, bad)).unwrap_err();
        match e {
            RuleError::BadValue { line, key, .. } => {
                assert_eq!(line, 11, "{bad}");
                assert_eq!(key, "to_deg");
            }
            other => panic!("{bad}: {other:?}"),
        }
    }
    // a non-numeric limit, too
    let e = parse(&with_line(12, "min_mrad = \"0.09\"")).unwrap_err();
    assert!(matches!(e, RuleError::BadValue { line: 12, .. }), "{e:?}");
}

#[test]
fn syntax_error_gives_line() {
    let e = parse(&with_line(10, "from_deg = = 0")).unwrap_err();
    assert!(matches!(e, RuleError::Syntax { line: 10, .. }), "{e:?}");
}

#[test]
fn duplicate_ids_and_empty_sets_are_refused() {
    let twice = format!("{GOOD}\n{}", &GOOD[GOOD.find("[[criterion]]").unwrap()..]);
    let e = parse(&twice).unwrap_err();
    assert!(
        matches!(
            e,
            RuleError::DuplicateId {
                line: 14,
                first_line: 5,
                ..
            }
        ),
        "{e:?}"
    );
    let e = parse("name = \"x\"\ninstrument = \"y\"\n").unwrap_err();
    assert!(matches!(e, RuleError::NoCriteria { .. }));
}

#[test]
fn weather_rule_missing_table_is_refused() {
    let text = std::fs::read_to_string(rules_dir().join("is2008-weather.toml")).unwrap();
    let cut: String = text
        .lines()
        .filter(|l| !l.starts_with("gust_factor"))
        .collect::<Vec<_>>()
        .join("\n");
    let e = parse(&cut).unwrap_err();
    assert!(
        matches!(&e, RuleError::MissingKey { key, .. } if key == "gust_factor"),
        "{e:?}"
    );
    // an unsorted table row is refused at the table's line
    let bad = text.replace("[0.50, 0.82]", "[0.40, 0.82]");
    let line = bad.lines().position(|l| l.starts_with("x2_table")).unwrap() + 1;
    let e = parse(&bad).unwrap_err();
    assert!(
        matches!(&e, RuleError::BadValue { key, line: l, .. } if key == "x2_table" && *l == line),
        "{e:?}"
    );
}

#[test]
fn includes_resolve_relative_and_cycles_are_refused() {
    let dir = std::env::temp_dir().join(format!("intact-rules-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("sub")).unwrap();
    std::fs::write(dir.join("sub/a.toml"), GOOD).unwrap();
    std::fs::write(
        dir.join("top.toml"),
        "name = \"top\"\ninstrument = \"i\"\ninclude = [\"sub/a.toml\"]\n",
    )
    .unwrap();
    let s = load_rule_set(&dir.join("top.toml")).unwrap();
    assert_eq!(s.criteria[0].id, "T-1");
    assert_eq!(s.source_files.len(), 2);
    std::fs::write(
        dir.join("loop.toml"),
        "name = \"l\"\ninstrument = \"i\"\ninclude = [\"loop.toml\"]\n",
    )
    .unwrap();
    let e = load_rule_set(&dir.join("loop.toml")).unwrap_err();
    assert!(
        matches!(e, RuleError::IncludeCycle { line: 3, .. }),
        "{e:?}"
    );
    let e = load_rule_set(&dir.join("missing.toml")).unwrap_err();
    assert!(matches!(e, RuleError::Io { .. }));
    std::fs::write(
        dir.join("bad_inc.toml"),
        "name = \"b\"\ninstrument = \"i\"\ninclude = [\"nope.toml\"]\n",
    )
    .unwrap();
    let e = load_rule_set(&dir.join("bad_inc.toml")).unwrap_err();
    assert!(matches!(e, RuleError::BadValue { line: 3, .. }), "{e:?}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn an_error_in_a_later_criterion_refuses_the_whole_set() {
    let text = format!(
        "{GOOD}\n[[criterion]]\nid = \"T-2\"\ntitle = \"gm\"\nkind = \"initial_gm\"\nreference = \"x\"\nmin_m = \"high\"\n"
    );
    assert!(parse(&text).is_err());
}

#[test]
fn conflicting_or_misplaced_keys_are_refused() {
    let both = GOOD.replace(
        "min_mrad = 0.09",
        "min_mrad = 0.09\nmin_mrad_table = [[15, 0.07], [30, 0.055]]\nmin_mrad_against_deg = \"max_gz\"",
    );
    let e = parse(&both).unwrap_err();
    assert!(matches!(&e, RuleError::BadValue { line: 13, .. }), "{e:?}");
    let table_only = GOOD.replace(
        "min_mrad = 0.09",
        "min_mrad_table = [[15, 0.07], [30, 0.055]]\nmin_mrad_against_deg = \"max_gz\"",
    );
    assert!(parse(&table_only).is_ok());
    let crowding = r#"name = "p"
instrument = "i"

[[criterion]]
id = "P-1"
title = "crowding"
kind = "heel_under_moment"
reference = "x"
moment = "passenger_crowding"
lever_variation = "cos"
turning_coefficient = 0.2
max_heel_deg = 10
"#;
    let e = parse(crowding).unwrap_err();
    assert!(
        matches!(&e, RuleError::BadValue { line: 11, key, .. } if key == "turning_coefficient"),
        "{e:?}"
    );
    let e = parse(
        &crowding
            .replace("\"cos\"", "\"cosine\"")
            .replace("turning_coefficient = 0.2\n", ""),
    )
    .unwrap_err();
    assert!(e.to_string().contains("constant, cos"), "{e}");
}

/// A one-criterion rule file of `kind` with these keys.
fn one(kind: &str, keys: &str) -> String {
    format!(
        "name = \"t\"\ninstrument = \"i\"\n\n[[criterion]]\nid = \"X\"\ntitle = \"x\"\nkind = \"{kind}\"\nreference = \"r\"\n{keys}\n"
    )
}

#[test]
fn mistakes_that_can_be_seen_at_load_are_refused_with_their_line() {
    // (kind, keys, line of the bad key, key, fragment of the message)
    let cases = [
        ("area", "from_deg = 0\nto_deg = -30\nmin_mrad = 0.05", 10, "to_deg", "outside 0° to 90°"),
        ("area", "from_deg = 40\nto_deg = 30\nmin_mrad = 0.05", 10, "to_deg", "interval is empty"),
        ("area", "from_deg = 30\nto_deg = 30\nmin_mrad = 0.05", 10, "to_deg", "interval is empty"),
        ("area", "from_deg = 0\nto_deg = 400\nmin_mrad = 0.05", 10, "to_deg", "400° lies outside"),
        ("area", "from_deg = 0\nto_deg = \"30 / 0\"\nmin_mrad = 0.05", 10, "to_deg", "divides by zero"),
        ("area", "from_deg = 0\nto_deg = \"30 / (flooding - 30)\"\nmin_mrad = 0.05", 10, "to_deg", "can be zero"),
        ("area", "from_deg = 0\nto_deg = \"flooding - vanishing\"\nmin_mrad = 0.05", 10, "to_deg", "∞ − ∞"),
        ("area", "from_deg = 0\nto_deg = \"0 * flooding\"\nmin_mrad = 0.05", 10, "to_deg", "0 × ∞"),
        ("area", "from_deg = 0\nto_deg = \"max(100, flooding)\"\nmin_mrad = 0.05", 10, "to_deg", "for every ship"),
        ("area", "from_deg = 50\nto_deg = \"min(40, flooding)\"\nmin_mrad = 0.05", 10, "to_deg", "interval is empty"),
        ("area", "from_deg = 0\nto_deg = \"1e308 * 10\"\nmin_mrad = 0.05", 10, "to_deg", "finite"),
        ("area", "from_deg = 0\nto_deg = \"min(40, floding)\"\nmin_mrad = 0.05", 10, "to_deg", "unknown name"),
        ("area", "from_deg = 0\nto_deg = 30\nmin_mrad = -0.05", 11, "min_mrad", "negative"),
        ("area", "from_deg = 0\nto_deg = 30\nmin_mrad = inf", 11, "min_mrad", "finite"),
        ("area", "from_deg = 0\nto_deg = 30\nmin_mrad = nan", 11, "min_mrad", "finite"),
        ("area", "from_deg = 0\nto_deg = 30\nmin_mrad = \"0.05\"", 11, "min_mrad", "expected a number"),
        ("area", "from_deg = 0\nto_deg = [30]\nmin_mrad = 0.05", 10, "to_deg", "found array"),
        ("area", "from_deg = 0\nto_deg = 30\nmin_mrad_table = [[15, 0.07], [120, 0.055]]\nmin_mrad_against_deg = \"max_gz\"", 11, "min_mrad_table", "row 2"),
        ("area", "from_deg = 0\nto_deg = 30\nmin_mrad_table = [[15, -0.07]]\nmin_mrad_against_deg = \"max_gz\"", 11, "min_mrad_table", "at least zero"),
        ("gz_at_or_beyond", "from_deg = 30\nto_deg = 20\nmin_m = 0.2", 10, "to_deg", "interval is empty"),
        ("gz_at_or_beyond", "from_deg = 30\nmin_m = -0.2", 10, "min_m", "negative"),
        ("initial_gm", "min_m = -inf", 9, "min_m", "finite"),
        ("angle_of_max_gz", "min_deg = 95", 9, "min_deg", "outside"),
        ("max_steady_heel", "max_deg = \"-deck_edge - 1\"", 9, "max_deg", "for every ship"),
    ];
    for (kind, keys, line, key, what) in cases {
        let text = one(kind, keys);
        match parse(&text) {
            Err(RuleError::BadValue {
                line: l,
                key: k,
                message,
                ..
            }) => {
                assert_eq!((l, k.as_str()), (line, key), "{keys}: {message}");
                assert!(message.contains(what), "{keys}: {message}");
                for w in [" inf", "NaN"] {
                    assert!(!message.contains(w), "{keys}: {message}");
                }
            }
            other => panic!("{kind} {keys:?}: {other:?}"),
        }
    }
    // a limit that depends on the ship stays: φf below 30° fails when evaluated (IS Code)
    assert!(parse(&one(
        "area",
        "from_deg = 30\nto_deg = \"min(40, flooding)\"\nmin_mrad = 0.03"
    ))
    .is_ok());
    assert!(parse(&one(
        "area",
        "from_deg = 0\nto_deg = \"flooding - 5\"\nmin_mrad = 0"
    ))
    .is_ok());
    // GZ read at one heel is a point, not an empty interval
    assert!(parse(&one(
        "gz_at_or_beyond",
        "from_deg = 30\nto_deg = 30\nmin_m = 0.2"
    ))
    .is_ok());
    // missing key, by the table header's line
    let e = parse(&one("area", "from_deg = 0\nmin_mrad = 0.05")).unwrap_err();
    assert!(
        matches!(&e, RuleError::MissingKey { line: 4, key, .. } if key == "to_deg"),
        "{e:?}"
    );
}

#[test]
fn weather_tables_need_positive_factors() {
    let text = std::fs::read_to_string(rules_dir().join("is2008-weather.toml")).unwrap();
    let line = text.lines().position(|l| l.starts_with("s_table")).unwrap() + 1;
    let bad = text.replacen("s_table = [", "s_table = [[4, -0.1], ", 1);
    let e = parse(&bad).unwrap_err();
    assert!(
        matches!(&e, RuleError::BadValue { key, line: l, message, .. }
            if key == "s_table" && *l == line && message.contains("positive")),
        "{e:?}"
    );
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("intact-rules-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn criterion_toml(id: &str) -> String {
    format!("[[criterion]]\nid = \"{id}\"\ntitle = \"gm\"\nkind = \"initial_gm\"\nreference = \"r\"\nmin_m = 0.15\n")
}

#[test]
fn a_diamond_of_includes_reads_each_file_once() {
    // level k has files a_k and b_k, each including a_{k+1} and b_{k+1}: 2^14 paths from a0
    // to the bottom through 29 files, each read once
    let d = scratch("diamond");
    let levels = 15;
    for k in 0..levels {
        for side in ["a", "b"] {
            let inc = if k + 1 < levels {
                format!("include = [\"a{}.toml\", \"b{}.toml\"]\n", k + 1, k + 1)
            } else {
                String::new()
            };
            std::fs::write(
                d.join(format!("{side}{k}.toml")),
                format!(
                    "name = \"{side}{k}\"\ninstrument = \"i\"\nparagraphs = [\"p{k}\"]\n{inc}\n{}",
                    criterion_toml(&format!("{side}{k}"))
                ),
            )
            .unwrap();
        }
    }
    let s = load_rule_set(&d.join("a0.toml")).unwrap();
    // a0 and every file below it once: 1 + 2·14 files
    assert_eq!(s.criteria.len(), 1 + 2 * (levels - 1));
    assert_eq!(s.source_files.len(), 1 + 2 * (levels - 1));
    // included files first, in include order, depth first: a14 is the first criterion
    assert_eq!(s.criteria[0].id, format!("a{}", levels - 1));
    assert_eq!(s.criteria.last().unwrap().id, "a0");
    std::fs::remove_dir_all(&d).ok();
}

#[test]
fn too_deep_and_doubly_listed_includes_are_refused() {
    let d = scratch("deep");
    let n = MAX_INCLUDE_DEPTH + 2;
    for k in 0..n {
        let inc = if k + 1 < n {
            format!("include = [\"f{}.toml\"]\n", k + 1)
        } else {
            String::new()
        };
        std::fs::write(
            d.join(format!("f{k}.toml")),
            format!(
                "name = \"f\"\ninstrument = \"i\"\n{inc}\n{}",
                criterion_toml(&format!("f{k}"))
            ),
        )
        .unwrap();
    }
    // f1 reaches f17: 16 deep, the limit
    assert!(load_rule_set(&d.join("f1.toml")).is_ok());
    let e = load_rule_set(&d.join("f0.toml")).unwrap_err();
    assert!(
        matches!(&e, RuleError::IncludeTooDeep { depth: 17, .. }),
        "{e:?}"
    );
    assert!(e.to_string().contains("f16.toml:3"), "{e}");
    std::fs::write(
        d.join("twice.toml"),
        "name = \"t\"\ninstrument = \"i\"\ninclude = [\"f16.toml\", \"./f16.toml\"]\n",
    )
    .unwrap();
    let e = load_rule_set(&d.join("twice.toml")).unwrap_err();
    assert!(
        matches!(&e, RuleError::IncludedTwice { line: 3, .. }),
        "{e:?}"
    );
    std::fs::remove_dir_all(&d).ok();
}
