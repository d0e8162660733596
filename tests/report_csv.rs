//! `report --csv DIR`: every table of the booklet as CSV. Every file parses, its header row
//! carries the units, the GZ table equals `gz --json` and the KN table `kn --json` to the
//! rounding shown, and on the box barge the hydrostatic and GZ tables equal the closed forms
//! (KB = T/2, BMt = B²/12T, Δ = ρLBT; wall-sided GZ = sin φ (GM + ½ BMt tan² φ)).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

fn intact(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_intact"))
        .args(args)
        .arg("--quiet")
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap()
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("intact-csv-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A CSV file as its header and rows.
struct Csv {
    head: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl Csv {
    fn read(p: &Path) -> Csv {
        let mut r = csv::Reader::from_path(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
        let head = r.headers().unwrap().iter().map(String::from).collect();
        let rows = r
            .records()
            .map(|x| {
                x.unwrap_or_else(|e| panic!("{}: {e}", p.display()))
                    .iter()
                    .map(String::from)
                    .collect()
            })
            .collect();
        Csv { head, rows }
    }

    fn col(&self, key: &str) -> Vec<f64> {
        let i = self
            .head
            .iter()
            .position(|h| h == key)
            .unwrap_or_else(|| panic!("no column {key} in {:?}", self.head));
        self.rows.iter().map(|r| r[i].parse().unwrap()).collect()
    }
}

/// Runs the report of `ship` with `--csv`; the files by table id.
fn report_csv(ship: &str, extra: &[&str], name: &str) -> (PathBuf, BTreeMap<String, Csv>) {
    let dir = scratch(name);
    let csv_dir = dir.join("tables/new");
    let html = dir.join("r.html");
    let mut args = vec![
        "report",
        ship,
        "--out",
        html.to_str().unwrap(),
        "--csv",
        csv_dir.to_str().unwrap(),
    ];
    args.extend(extra);
    let o = intact(&args);
    assert!(
        o.status.code().is_some_and(|c| c <= 1),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let mut files = BTreeMap::new();
    for e in std::fs::read_dir(&csv_dir).unwrap() {
        let p = e.unwrap().path();
        assert_eq!(
            p.extension().and_then(|x| x.to_str()),
            Some("csv"),
            "only CSV files (no temporary left): {}",
            p.display()
        );
        let id = p.file_stem().unwrap().to_string_lossy().into_owned();
        files.insert(id, Csv::read(&p));
    }
    (dir, files)
}

fn json(args: &[&str]) -> serde_json::Value {
    let o = intact(args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).unwrap()
}

fn nums(v: &serde_json::Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// `shown` (rounded to `digits` decimals) equals `exact` to the rounding.
fn rounded_eq(shown: f64, exact: f64, digits: i32, what: &str) {
    let half = 0.5 * 10f64.powi(-digits) + 1e-9;
    assert!(
        (shown - exact).abs() <= half,
        "{what}: shown {shown}, exact {exact}"
    );
}

#[test]
fn s175_tables_parse_carry_units_and_equal_the_commands() {
    let (dir, files) = report_csv("ships/s175/ship.toml", &[], "s175");
    for id in [
        "openings-rows",
        "assumptions-defaults",
        "hydrostatic-table-rows",
        "cross-curves-rows",
        "gz-table-design",
        "criteria-design",
        "weather-inputs-design-rows",
        "kg-limit-rows",
    ] {
        let t = files
            .get(id)
            .unwrap_or_else(|| panic!("{id}.csv missing: {:?}", files.keys()));
        assert!(!t.rows.is_empty(), "{id}: no rows");
        for r in &t.rows {
            assert_eq!(r.len(), t.head.len(), "{id}: ragged row {r:?}");
        }
    }
    // units in the header row
    assert_eq!(
        files["gz-table-design"].head,
        ["heel_deg", "gz_m", "kn_m", "draft_m", "trim_m"]
    );
    let units = [
        "_m",
        "_t",
        "_m3",
        "_m2",
        "_deg",
        "_deg_m",
        "_t_per_cm",
        "_tm_per_cm",
    ];
    for (id, t) in &files {
        if [
            "hydrostatic-table-rows",
            "cross-curves-rows",
            "kg-limit-rows",
        ]
        .contains(&id.as_str())
        {
            let numeric = t
                .head
                .iter()
                .filter(|h| !["cb", "cw", "cm", "governing", "status"].contains(&h.as_str()));
            for h in numeric {
                assert!(
                    units.iter().any(|u| h.ends_with(u)),
                    "{id}: column {h} has no unit"
                );
            }
        }
    }

    // GZ table = `gz --json` at the same heels, to the millimetre shown.
    let gz = &files["gz-table-design"];
    let heels = gz.col("heel_deg");
    assert_eq!(heels, (0..=9).map(|i| 10.0 * i as f64).collect::<Vec<_>>());
    let j = json(&[
        "gz",
        "ships/s175/ship.toml",
        "--condition",
        "design",
        "--heels",
        "0:90:10",
        "--json",
    ]);
    assert_eq!(nums(&j["heel_deg"]), heels);
    for key in ["gz_m", "kn_m", "draft_m", "trim_m"] {
        for (s, e) in gz.col(key).iter().zip(nums(&j[key])) {
            rounded_eq(*s, e, 3, key);
        }
    }

    // KN table = `kn --json` at each displacement of the table.
    let kn = &files["cross-curves-rows"];
    let disp = kn.col("displacement_t");
    assert!(disp.len() >= 5, "{disp:?}");
    for (i, d) in disp.iter().enumerate() {
        let range = format!("{d}:{d}:1");
        let j = json(&[
            "kn",
            "ships/s175/ship.toml",
            "--displacements",
            &range,
            "--heels",
            "10:90:10",
            "--json",
        ]);
        let row = &j["rows"][0];
        assert_eq!(row["displacement_t"].as_f64(), Some(*d));
        for (k, h) in nums(&j["heel_deg"]).iter().enumerate() {
            let key = format!("kn_{h}_deg_m");
            rounded_eq(kn.col(&key)[i], row["kn_m"][k].as_f64().unwrap(), 3, &key);
        }
        rounded_eq(
            kn.col("lcg_m")[i],
            row["lcg_m"].as_f64().unwrap(),
            3,
            "lcg_m",
        );
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn box_barge_tables_equal_the_closed_forms() {
    let (dir, files) = report_csv("ships/box-barge/ship.toml", &["--no-kg-limit"], "box");
    let (l, b, rho) = (100.0, 20.0, 1.025);
    let h = &files["hydrostatic-table-rows"];
    let t = h.col("draft_m");
    assert!(t.len() >= 5, "{t:?}");
    for (i, d) in t.iter().enumerate() {
        rounded_eq(h.col("kb_m")[i], d / 2.0, 3, "KB = T/2");
        rounded_eq(h.col("bmt_m")[i], b * b / (12.0 * d), 3, "BMt = B²/12T");
        rounded_eq(h.col("displacement_t")[i], rho * l * b * d, 1, "Δ = ρLBT");
        rounded_eq(h.col("lcb_m")[i], l / 2.0, 3, "LCB = L/2");
    }
    // Wall-sided box at T = 5 m, KG = 6 m: deck edge at atan(5/10) = 26.6°.
    let gz = &files["gz-table-design"];
    let (draft, kg) = (5.0, 6.0);
    let bmt = b * b / (12.0 * draft);
    let gm = draft / 2.0 + bmt - kg;
    for (phi, g) in gz.col("heel_deg").iter().zip(gz.col("gz_m")) {
        if *phi > 25.0 {
            break;
        }
        let r = phi.to_radians();
        rounded_eq(
            g,
            r.sin() * (gm + 0.5 * bmt * r.tan().powi(2)),
            3,
            "wall-sided GZ",
        );
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn tank_and_loading_tables_equal_the_tanks_and_hydrostatics_commands() {
    let (dir, files) = report_csv("ships/s175/loading.toml", &["--no-kg-limit"], "loading");
    let j = json(&["tanks", "ships/s175/loading.toml", "--json"]);
    let tanks = j["tanks"].as_array().unwrap();
    let cap = &files["tanks-capacity"];
    assert_eq!(cap.rows.len(), tanks.len());
    for (r, t) in cap.col("capacity_m3").iter().zip(tanks) {
        rounded_eq(*r, t["capacity_m3"].as_f64().unwrap(), 1, "capacity_m3");
    }
    for t in tanks {
        let id = format!(
            "tank-{}",
            t["name"]
                .as_str()
                .unwrap()
                .to_lowercase()
                .replace(|c: char| !c.is_ascii_alphanumeric(), "-")
        );
        let s = &files[&id];
        let rows = t["rows"].as_array().unwrap();
        assert_eq!(s.rows.len(), rows.len(), "{id}");
        for (v, r) in s.col("volume_m3").iter().zip(rows) {
            rounded_eq(*v, r["volume_m3"].as_f64().unwrap(), 2, &id);
        }
    }
    for cond in ["departure", "arrival"] {
        let j = json(&[
            "hydrostatics",
            "ships/s175/loading.toml",
            "--condition",
            cond,
            "--json",
        ]);
        let l = &j["loading"];
        let t = &files[&format!("loading-{cond}-rows")];
        let last = t.rows.last().unwrap();
        assert_eq!(last[0], "displacement");
        let n = |i: usize| last[i].parse::<f64>().unwrap();
        rounded_eq(n(2), l["displacement_t"].as_f64().unwrap(), 1, "Δ");
        rounded_eq(n(3), l["lcg_m"].as_f64().unwrap(), 3, "LCG");
        rounded_eq(n(5), l["kg_m"].as_f64().unwrap(), 3, "KG solid");
        rounded_eq(n(6), l["fsm_tm"].as_f64().unwrap(), 1, "ΣFSM");
    }
    std::fs::remove_dir_all(&dir).ok();
}
