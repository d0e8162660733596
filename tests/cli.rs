//! The commands as a user runs them: output keys, values on the analytic box barge, exit
//! codes, and clear errors for bad input (exit code 2, never a number).

mod common;

use common::{intact, json, stderr, stdout};
use std::path::{Path, PathBuf};

/// A scratch folder holding a copy of the box barge with `edit` applied to its ship file.
fn box_variant(tag: &str, edit: impl Fn(String) -> String, stl: Option<String>) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("intact-cli-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("ships/box-barge");
    let text = std::fs::read_to_string(root.join("ship.toml")).unwrap();
    std::fs::write(dir.join("ship.toml"), edit(text)).unwrap();
    let mesh = stl.unwrap_or_else(|| std::fs::read_to_string(root.join("box.stl")).unwrap());
    std::fs::write(dir.join("box.stl"), mesh).unwrap();
    dir.join("ship.toml")
}

/// The keys every command's JSON leads with.
const LEADING_KEYS: [&str; 5] = [
    "schema_version",
    "tool",
    "command",
    "inputs",
    "all_warnings",
];

#[test]
fn hydrostatics_json_has_exactly_the_documented_keys_and_exact_box_values() {
    let o = intact(&[
        "hydrostatics",
        "ships/box-barge/ship.toml",
        "--condition",
        "design",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v = json(&o);
    let mut keys: Vec<&str> = v.as_object().unwrap().keys().map(|k| k.as_str()).collect();
    keys.sort();
    let mut want = vec![
        "draft_m",
        "trim_m",
        "displacement_t",
        "volume_m3",
        "lcb_m",
        "tcb_m",
        "kb_m",
        "waterplane_area_m2",
        "lcf_m",
        "bmt_m",
        "bml_m",
        "kmt_m",
        "gmt_m",
        "wetted_surface_m2",
        "cb",
        "cw",
        "cm",
        "lwl_m",
        "bwl_m",
        "tpc_t_per_cm",
        "mct_tm_per_cm",
    ];
    want.extend(LEADING_KEYS);
    want.sort();
    assert_eq!(keys, want);
    // 10 250 t in 1.025 t/m³ on a 100 × 20 m box: T = 5 m, KB = 2.5, BM = B²/12T, GM = KB + BM − KG.
    let close = |k: &str, e: f64| {
        assert!(
            (v[k].as_f64().unwrap() - e).abs() < 1e-9 * e.abs().max(1.0),
            "{k}: {} vs {e}",
            v[k]
        )
    };
    close("draft_m", 5.0);
    close("volume_m3", 10000.0);
    close("kb_m", 2.5);
    close("bmt_m", 400.0 / 60.0);
    close("gmt_m", 2.5 + 400.0 / 60.0 - 6.0);
    close("tpc_t_per_cm", 1.025 * 2000.0 / 100.0);
}

#[test]
fn hydrostatic_table_over_drafts() {
    let o = intact(&[
        "hydrostatics",
        "ships/box-barge/ship.toml",
        "--drafts",
        "2:8:2",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v = json(&o);
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 4);
    for (r, t) in rows.iter().zip([2.0, 4.0, 6.0, 8.0]) {
        assert!((r["volume_m3"].as_f64().unwrap() - 2000.0 * t).abs() < 1e-8);
        assert!((r["bmt_m"].as_f64().unwrap() - 400.0 / (12.0 * t)).abs() < 1e-10);
    }
}

#[test]
fn gz_json_keys_and_wall_sided_values() {
    let o = intact(&[
        "gz",
        "ships/box-barge/ship.toml",
        "--condition",
        "design",
        "--heels",
        "0:60:5",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v = json(&o);
    let mut keys: Vec<&str> = v.as_object().unwrap().keys().map(|k| k.as_str()).collect();
    keys.sort();
    let mut want = vec![
        "heel_deg",
        "gz_m",
        "kn_m",
        "draft_m",
        "trim_m",
        "gm_m",
        "max_gz_m",
        "angle_max_gz_deg",
        "angle_vanishing_deg",
        "deck_edge_immersion_deg",
        "downflooding_deg",
        "max_gz_status",
        "angle_vanishing_status",
        "deck_edge_immersion_status",
        "downflooding_status",
        "angle_of_loll_deg",
        "loll_status",
        "area_0_30_mrad",
        "area_0_40_mrad",
        "area_30_40_mrad",
    ];
    want.extend(LEADING_KEYS);
    want.sort();
    assert_eq!(keys, want);
    let heels = v["heel_deg"].as_array().unwrap();
    let gz = v["gz_m"].as_array().unwrap();
    assert_eq!(heels.len(), 13);
    let (gm, bm) = (2.5 + 400.0 / 60.0 - 6.0, 400.0 / 60.0);
    for (h, g) in heels.iter().zip(gz).take(6) {
        let p = h.as_f64().unwrap().to_radians();
        let wall = p.sin() * (gm + 0.5 * bm * p.tan().powi(2));
        assert!((g.as_f64().unwrap() - wall).abs() < 1e-6, "{h}");
    }
    // Deck edge at atan(5/10); no openings on the barge.
    assert!(
        (v["deck_edge_immersion_deg"].as_f64().unwrap() - 0.5f64.atan().to_degrees()).abs() < 1e-5
    );
    assert!(v["downflooding_deg"].is_null());
    // Every absent value says why: no openings, vanishing beyond 60°, stable upright.
    assert_eq!(v["downflooding_status"], "no_openings");
    assert_eq!(v["angle_vanishing_status"], "beyond_range");
    assert!(v["angle_vanishing_deg"].is_null());
    assert_eq!(v["deck_edge_immersion_status"], "found");
    assert_eq!(v["loll_status"], "stable_upright");
    assert!(v["angle_of_loll_deg"].is_null());
    assert_eq!(v["max_gz_status"], "found");
}

#[test]
fn fixed_trim_and_free_trim_agree_for_the_symmetric_box() {
    let a = json(&intact(&[
        "gz",
        "ships/box-barge/ship.toml",
        "--condition",
        "design",
        "--heels",
        "0:40:10",
        "--json",
    ]));
    let b = json(&intact(&[
        "gz",
        "ships/box-barge/ship.toml",
        "--condition",
        "design",
        "--heels",
        "0:40:10",
        "--fixed-trim",
        "--json",
    ]));
    for (x, y) in a["gz_m"]
        .as_array()
        .unwrap()
        .iter()
        .zip(b["gz_m"].as_array().unwrap())
    {
        assert!((x.as_f64().unwrap() - y.as_f64().unwrap()).abs() < 1e-9);
    }
}

#[test]
fn kn_cross_curves_run() {
    let o = intact(&[
        "kn",
        "ships/box-barge/ship.toml",
        "--displacements",
        "6000:12000:3000",
        "--heels",
        "0:20:10",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v = json(&o);
    assert_eq!(v["rows"].as_array().unwrap().len(), 3);
}

#[test]
fn check_hull_accepts_the_samples() {
    for s in ["box-barge", "s175", "wigley"] {
        let o = intact(&["check-hull", &format!("ships/{s}/ship.toml")]);
        assert!(o.status.success(), "{s}: {}{}", stdout(&o), stderr(&o));
        assert!(stdout(&o).contains("VALID"));
    }
}

/// The box STL with its first facet removed: an open mesh.
fn box_stl_without_first_facet() -> String {
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("ships/box-barge/box.stl"),
    )
    .unwrap();
    let start = text.find("facet").unwrap();
    let end = text[start..].find("endfacet").unwrap() + start + "endfacet".len();
    format!("{}{}", &text[..start], &text[end..])
}

#[test]
fn an_open_mesh_is_refused_with_the_defect_named() {
    let ship = box_variant("open", |t| t, Some(box_stl_without_first_facet()));
    let o = intact(&["check-hull", ship.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stdout(&o).contains("open edge"), "{}", stdout(&o));
    let o = intact(&["gz", ship.to_str().unwrap(), "--condition", "design"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("open edge"), "{}", stderr(&o));
    assert!(o.stdout.is_empty(), "no number printed");
}

#[test]
fn flipped_normals_are_refused() {
    // Swap the last two vertices of every facet: every normal points inward.
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("ships/box-barge/box.stl"),
    )
    .unwrap();
    let mut out = String::new();
    let mut buf: Vec<&str> = Vec::new();
    for line in text.lines() {
        if line.trim_start().starts_with("vertex") {
            buf.push(line);
            if buf.len() == 3 {
                out.push_str(&format!("{}\n{}\n{}\n", buf[0], buf[2], buf[1]));
                buf.clear();
            }
        } else {
            out.push_str(line);
            out.push('\n');
        }
    }
    let ship = box_variant("flipped", |t| t, Some(out));
    let o = intact(&[
        "hydrostatics",
        ship.to_str().unwrap(),
        "--condition",
        "design",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("inward"), "{}", stderr(&o));
}

#[test]
fn bad_input_gets_a_clear_error_and_exit_code_2() {
    let missing = intact(&["gz", "ships/nowhere/ship.toml", "--condition", "design"]);
    assert_eq!(missing.status.code(), Some(2));
    assert!(
        stderr(&missing).contains("ships/nowhere/ship.toml"),
        "{}",
        stderr(&missing)
    );

    let typo = box_variant("typo", |t| t.replace("kg = 6.0", "kgg = 6.0"), None);
    let o = intact(&["gz", typo.to_str().unwrap(), "--condition", "design"]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    let line = std::fs::read_to_string(&typo)
        .unwrap()
        .lines()
        .position(|l| l.starts_with("kgg"))
        .unwrap()
        + 1;
    assert!(
        e.contains(&format!("ship.toml:{line}:")) && e.contains("kgg"),
        "{e}"
    );

    let deep = box_variant("deep", |t| t.replace("draft = 3.0", "draft = 10.5"), None);
    let o = intact(&["gz", deep.to_str().unwrap(), "--condition", "light"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("draft"), "{}", stderr(&o));

    let heavy = box_variant(
        "heavy",
        |t| t.replace("displacement = 10250.0", "displacement = 30000.0"),
        None,
    );
    let o = intact(&["gz", heavy.to_str().unwrap(), "--condition", "design"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(o.stdout.is_empty());

    let o = intact(&["gz", "ships/box-barge/ship.toml", "--condition", "nosuch"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("design") && stderr(&o).contains("light"),
        "{}",
        stderr(&o)
    );

    let o = intact(&[
        "gz",
        "ships/box-barge/ship.toml",
        "--condition",
        "design",
        "--heels",
        "0:90:0",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--heels"), "{}", stderr(&o));
}

#[test]
fn assess_exit_codes_gate_ci() {
    // S175 design condition passes the default IS Code set.
    let o = intact(&["assess", "ships/s175/ship.toml", "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stdout(&o));
    let v = json(&o);
    assert_eq!(v["schema_version"], 2);
    let c = &v["conditions"][0];
    for key in ["name", "pass", "criteria"] {
        assert!(c.get(key).is_some(), "{key}");
    }
    for key in [
        "id", "title", "kind", "value", "required", "unit", "pass", "margin", "details",
    ] {
        assert!(c["criteria"][0].get(key).is_some(), "{key}");
    }
    let weather = c["criteria"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["kind"] == "weather")
        .unwrap();
    for key in [
        "lw1_m",
        "lw2_m",
        "phi0_deg",
        "phi0_limit_deg",
        "phi1_deg",
        "k",
        "x1",
        "x2",
        "r",
        "s",
        "roll_period_s",
        "phi_rollback_deg",
        "phi_lw2_deg",
        "phic_deg",
        "phi2_deg",
        "area_a_mrad",
        "area_b_mrad",
        "outside_empirical_range",
    ] {
        assert!(
            weather["details"].get(key).is_some(),
            "weather detail {key}"
        );
    }
    // KG raised until GM is below 0.15 m: a criterion fails, exit code 1.
    let high = box_variant("highkg", |t| t.replace("kg = 6.0", "kg = 9.1"), None);
    let o = intact(&["assess", high.to_str().unwrap(), "--condition", "design"]);
    assert_eq!(o.status.code(), Some(1), "{}", stdout(&o));
    assert!(stdout(&o).contains("FAIL"));
}
