//! Tests of parsing and checking ship-file text.

use super::*;
use std::path::{Path, PathBuf};

/// A valid ship file (the box barge's particulars, two conditions), shared with the other
/// ship-file tests.
pub(super) const BASE: &str = r#"name = "test barge"
[hull]
mesh = "box.stl"
units = "m"
[particulars]
lpp = 100.0
breadth = 20.0
depth = 10.0
bilge_keel_area_m2 = 0.0
sharp_bilge = true
[[condition]]
name = "design"
displacement = 10250.0
kg = 6.0
lcg = 50.0
[[condition]]
name = "light"
draft = 3.0
kg = 4.5
lcg = 50.0
"#;

fn p() -> &'static Path {
    Path::new("ships/test/ship.toml")
}

pub(super) fn parse(text: &str) -> Result<ShipFile, ShipError> {
    parse_ship_str(text, p())
}

/// Line (1-based) of the first line containing `needle`.
pub(super) fn line_of(text: &str, needle: &str) -> usize {
    text.lines().position(|l| l.contains(needle)).unwrap() + 1
}

/// (key, condition, line, reason) of an `Invalid` error.
pub(super) fn invalid(text: &str) -> (String, Option<String>, Option<usize>, String) {
    match parse(text) {
        Err(ShipError::Invalid {
            key,
            condition,
            at,
            reason,
            ..
        }) => (key, condition, at.map(|a| a.line), reason),
        other => panic!("expected Invalid, got {other:?}"),
    }
}

fn sample(name: &str) -> ShipFile {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("ships/{name}/ship.toml"));
    let text = std::fs::read_to_string(&path).unwrap();
    parse_ship_str(&text, &path).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn base_parses_with_documented_defaults() {
    let s = parse(BASE).unwrap();
    assert_eq!(s.conditions.len(), 2);
    let d = &s.conditions[0];
    assert_eq!(
        d.loading,
        Loading::Displacement {
            displacement_t: 10250.0
        }
    );
    assert_eq!(d.water_density_t_m3, 1.025);
    assert_eq!((d.tcg_m, d.free_surface_moment_tm), (0.0, 0.0));
    assert_eq!(d.windage, None, "windage is never defaulted");
    assert_eq!(
        s.conditions[1].loading,
        Loading::Draft {
            draft_m: 3.0,
            trim_m: 0.0
        }
    );
    assert_eq!(s.particulars.bar_keel_area_m2, 0.0);
    assert!(s.warnings.is_empty(), "{:?}", s.warnings);
}

#[test]
fn integers_are_accepted_for_numbers() {
    let s = parse(&BASE.replace("lpp = 100.0", "lpp = 100")).unwrap();
    assert_eq!(s.particulars.lpp_m, 100.0);
}

#[test]
fn box_barge_sample() {
    let s = sample("box-barge");
    assert_eq!(
        s.hull.source,
        HullSource::Stl {
            path: "box.stl".into()
        }
    );
    let d = s.condition("design").unwrap();
    // 10 250 t / (1.025 t/m³ · 100 m · 20 m) = 5 m draft; freeboard rectangle 100 × 5.
    let Loading::Displacement { displacement_t } = d.loading else {
        panic!()
    };
    assert!((displacement_t / (d.water_density_t_m3 * 100.0 * 20.0) - 5.0).abs() < 1e-12);
    let w = d.windage.unwrap();
    assert_eq!((w.area_m2, w.centroid_above_wl_m), (100.0 * 5.0, 5.0 / 2.0));
    let l = s.condition("light").unwrap();
    assert_eq!(
        l.windage.unwrap(),
        windage_above_waterline(
            &[(0.0, 0.0), (100.0, 0.0), (100.0, 10.0), (0.0, 10.0)],
            3.0,
            3.0,
            100.0
        )
    );
    assert_eq!(s.deck_edge.as_ref().unwrap().len(), 2);
}

#[test]
fn s175_sample() {
    let s = sample("s175");
    assert!(matches!(s.hull.source, HullSource::Offsets { .. }));
    let p = &s.particulars;
    assert_eq!((p.lpp_m, p.breadth_m, p.depth_m), (175.0, 25.4, 15.4));
    assert!((p.bilge_keel_area_m2 - 2.0 * 43.75 * 0.45).abs() < 1e-9);
    let d = s.condition("design").unwrap();
    assert_eq!(
        d.loading,
        Loading::Draft {
            draft_m: 9.5,
            trim_m: 0.0
        }
    );
    // Hull side 175 × 5.9 at 2.95 m plus containers 140 × 5.2 at 8.5 m above the WL.
    let w = d.windage.unwrap();
    let (a1, a2) = (175.0 * 5.9, 140.0 * 5.2);
    assert!((w.area_m2 - (a1 + a2)).abs() < 1e-9);
    let z = (a1 * 2.95 + a2 * 8.5) / (a1 + a2);
    assert!((w.centroid_above_wl_m - z).abs() < 1e-3);
    assert_eq!(s.openings[0].points().len(), 2);
}

#[test]
fn wigley_sample_windage_from_profile() {
    let s = sample("wigley");
    let d = s.condition("design").unwrap();
    assert!(d.windage.is_none());
    let w = windage_above_waterline(s.windage_profile.as_ref().unwrap(), 6.25, 6.25, 100.0);
    // Freeboard rectangle 100 × 3.75.
    assert!((w.area_m2 - 375.0).abs() < 1e-9);
    assert!((w.centroid_above_wl_m - 1.875).abs() < 1e-12);
}

#[test]
fn misspelt_key_names_key_and_line() {
    let text = BASE.replace("kg = 4.5", "kgg = 4.5");
    let err = parse(&text).unwrap_err();
    let ShipError::Toml {
        at, key, message, ..
    } = &err
    else {
        panic!("{err:?}")
    };
    assert_eq!(at.map(|a| a.line), Some(line_of(&text, "kgg")));
    assert_eq!(key.as_deref(), Some("condition[2].kgg"));
    assert!(message.contains("kgg"), "{message}");
    let shown = err.to_string();
    assert!(
        shown.starts_with(&format!("ships/test/ship.toml:{}:", line_of(&text, "kgg"))),
        "{shown}"
    );
}

#[test]
fn misspelt_key_in_particulars() {
    let text = BASE.replace("breadth = 20.0", "beam = 20.0");
    let err = parse(&text).unwrap_err();
    let ShipError::Toml { at, key, .. } = &err else {
        panic!("{err:?}")
    };
    assert_eq!(at.map(|a| a.line), Some(line_of(&text, "beam")));
    assert_eq!(key.as_deref(), Some("particulars.beam"));
}

#[test]
fn wrong_type_gives_line() {
    let text = BASE.replace("depth = 10.0", "depth = \"ten\"");
    let err = parse(&text).unwrap_err();
    let ShipError::Toml { at, key, .. } = &err else {
        panic!("{err:?}")
    };
    assert_eq!(at.map(|a| a.line), Some(line_of(&text, "depth")));
    assert_eq!(key.as_deref(), Some("particulars.depth"));
}

#[test]
fn displacement_and_draft_refused() {
    let text = BASE.replace("draft = 3.0", "draft = 3.0\ndisplacement = 6150.0");
    let (key, cond, line, reason) = invalid(&text);
    assert_eq!(key, "condition.draft");
    assert_eq!(cond.as_deref(), Some("light"));
    assert_eq!(line, Some(line_of(&text, "draft = 3.0")));
    assert!(reason.contains("not both"), "{reason}");
}

#[test]
fn neither_displacement_nor_draft_refused() {
    let text = BASE.replace("draft = 3.0\n", "");
    let (key, cond, line, _) = invalid(&text);
    assert_eq!(key, "condition.displacement");
    assert_eq!(cond.as_deref(), Some("light"));
    assert_eq!(line, Some(line_of(&text, "\"light\"")));
}

#[test]
fn units_inch_refused() {
    let text = BASE.replace("units = \"m\"", "units = \"inch\"");
    let (key, _, line, reason) = invalid(&text);
    assert_eq!(key, "hull.units");
    assert_eq!(line, Some(4));
    assert!(
        reason.contains("inch") && reason.contains("\"mm\""),
        "{reason}"
    );
}

#[test]
fn unknown_condition_lists_names() {
    let s = parse(BASE).unwrap();
    let err = s.condition("ballast").unwrap_err();
    let shown = err.to_string();
    assert!(shown.contains("'ballast'"), "{shown}");
    assert!(shown.contains("'design', 'light'"), "{shown}");
}

#[test]
fn semantic_errors_name_key_condition_and_line() {
    let cases: &[(&str, &str, &str, Option<&str>)] = &[
        (
            "breadth = 20.0",
            "breadth = -20.0",
            "particulars.breadth",
            None,
        ),
        ("kg = 6.0", "kg = 0.0", "condition.kg", Some("design")),
        ("kg = 4.5", "kg = nan", "condition.kg", Some("light")),
        (
            "lcg = 50.0\n[[condition]]",
            "lcg = 50.0\nwater_density = 1.5\n[[condition]]",
            "condition.water_density",
            Some("design"),
        ),
        (
            "draft = 3.0",
            "draft = 10.5",
            "condition.draft",
            Some("light"),
        ),
        (
            "draft = 3.0",
            "draft = 3.0\ntrim = 1.0\nfree_surface_moment = -1.0",
            "condition.free_surface_moment",
            Some("light"),
        ),
        (
            "displacement = 10250.0",
            "displacement = 10250.0\ntrim = 0.5",
            "condition.trim",
            Some("design"),
        ),
        (
            "kg = 4.5",
            "kg = 4.5\nwindage_area_m2 = 700.0",
            "condition.windage_centroid_above_wl_m",
            Some("light"),
        ),
        (
            "kg = 4.5",
            "kg = 4.5\nroll_damping_ratio = -0.1",
            "condition.roll_damping_ratio",
            Some("light"),
        ),
        (
            "kg = 4.5",
            "kg = 4.5\ntcg = 11.0",
            "condition.tcg",
            Some("light"),
        ),
        (
            "name = \"light\"",
            "name = \"design\"",
            "condition.name",
            Some("design"),
        ),
        (
            "mesh = \"box.stl\"",
            "mesh = \"box.stl\"\noffsets = \"o.csv\"",
            "hull.offsets",
            None,
        ),
        ("mesh = \"box.stl\"\n", "", "hull", None),
        (
            "bilge_keel_area_m2 = 0.0",
            "bilge_keel_area_m2 = 0.0\nbilge_keel_length_m = 20.0",
            "particulars.bilge_keel_area_m2",
            None,
        ),
    ];
    for (from, to, key, cond) in cases {
        assert!(BASE.contains(from), "{from}");
        let text = BASE.replacen(from, to, 1);
        let (k, c, line, reason) = invalid(&text);
        assert_eq!(&k, key, "{to}: {reason}");
        assert_eq!(c.as_deref(), *cond, "{to}");
        assert!(line.is_some(), "{to}: no line");
    }
}

#[test]
fn no_condition_refused() {
    let text = BASE.split("[[condition]]").next().unwrap();
    let (key, _, _, reason) = invalid(text);
    assert_eq!(key, "condition");
    assert!(reason.contains("[[condition]]"));
}

#[test]
fn openings_default_both_sides_and_are_checked() {
    let ok = format!("{BASE}[[opening]]\nname = \"vent\"\nx = 30.0\ny = 5.0\nz = 12.0\n");
    let s = parse(&ok).unwrap();
    assert!(s.openings[0].both_sides);
    let low = ok.replace("z = 12.0", "z = 2.0");
    let s = parse(&low).unwrap();
    assert!(
        s.warnings.iter().any(|w| w.contains("below the waterline")),
        "{:?}",
        s.warnings
    );
    let (key, _, line, _) = invalid(&ok.replace("z = 12.0", "z = -1.0"));
    assert_eq!(
        (key.as_str(), line),
        ("opening.z", Some(line_of(&ok, "z = 12.0")))
    );
    let dup = format!("{ok}[[opening]]\nname = \"vent\"\nx = 31.0\ny = 5.0\nz = 12.0\n");
    assert_eq!(invalid(&dup).0, "opening.name");
}

#[test]
fn deck_edge_and_profile_checked() {
    let de = format!("{BASE}[deck_edge]\npoints = [[0.0, 10.0, 10.0], [100.0, -10.0, 10.0]]\n");
    let (key, _, _, reason) = invalid(&de);
    assert_eq!(key, "deck_edge.points");
    assert!(reason.contains("port"), "{reason}");
    let bow_tie = format!("{BASE}[windage]\nprofile = [[0, 0], [1, 1], [1, 0], [0, 1]]\n");
    assert_eq!(invalid(&bow_tie).0, "windage.profile");
    let wrong_len = format!("{BASE}[windage]\nprofile = [[0, 0, 1], [1, 1], [1, 0]]\n");
    let (key, _, line, reason) = invalid(&wrong_len);
    assert_eq!(key, "windage.profile");
    assert_eq!(line, Some(line_of(&wrong_len, "profile")));
    assert!(reason.contains("point 1 has 3 numbers"), "{reason}");
    let de4 =
        format!("{BASE}[deck_edge]\npoints = [[0.0, 10.0, 10.0], [100.0, 10.0, 10.0, 1.0]]\n");
    assert!(invalid(&de4).3.contains("point 2 has 4 numbers"));
}
