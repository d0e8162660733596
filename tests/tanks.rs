//! Tanks end to end: the S175 loading sample (its conditions summed independently, the
//! derived arrival, the hand-over to the engine), a tank given as a mesh against the same tank
//! as a box, and `intact tanks` in text and JSON.

mod common;

use common::*;
use intact::geometry::primitives::box_mesh;
use intact::geometry::write_stl_ascii;
use intact::hydrostatics::condition::{condition_upright, hull_model, resolve};
use intact::hydrostatics::tanks::{loading_table, LoadingTable, TankModel, TankTrim};
use intact::ship::{load_ship_with_tanks, FreeSurfaceMode, Ship, TankAmount};
use nalgebra::Vector3;
use serde_json::Value;
use std::path::{Path, PathBuf};

fn sample() -> Ship {
    load_ship_with_tanks(&root().join("ships/s175/loading.toml")).unwrap()
}

fn table(ship: &Ship, condition: &str, trim: TankTrim) -> LoadingTable {
    let models: Vec<TankModel> = ship
        .loading
        .tanks
        .iter()
        .map(TankModel::from_tank)
        .collect();
    let cond = ship.loading.condition(condition).unwrap();
    let light = ship.loading.lightship.as_ref().unwrap();
    loading_table(light, &models, cond, trim, ship.particulars.lpp_m).unwrap()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

#[test]
fn the_s175_departure_sums_to_its_parts_and_hands_the_engine_its_weight() {
    let ship = sample();
    let t = table(&ship, "departure", TankTrim::EvenKeel);
    // The sums, recomputed here from the rows.
    let mut rows: Vec<(f64, [f64; 3])> = vec![(
        t.lightship.mass_t,
        [t.lightship.lcg_m, t.lightship.tcg_m, t.lightship.vcg_m],
    )];
    rows.extend(
        t.items
            .iter()
            .map(|i| (i.mass_t, [i.lcg_m, i.tcg_m, i.vcg_m])),
    );
    for r in &t.tanks {
        if r.mass_t > 0.0 {
            rows.push((
                r.mass_t,
                [r.lcg_m.unwrap(), r.tcg_m.unwrap(), r.vcg_m.unwrap()],
            ));
        }
    }
    let m: f64 = rows.iter().map(|r| r.0).sum();
    let mom = |k: usize| rows.iter().map(|r| r.0 * r.1[k]).sum::<f64>() / m;
    assert!(rel(t.displacement_t, m) < 1e-12);
    assert!(rel(t.deadweight_t, m - 8700.0) < 1e-12);
    assert!(rel(t.lcg_m, mom(0)) < 1e-12 && rel(t.kg_m, mom(2)) < 1e-12);
    // Only the diesel-oil tank is off the centreline (to port).
    assert!((t.tcg_m - mom(1)).abs() < 1e-12 && t.tcg_m > 0.0);
    let fsm: f64 = t.tanks.iter().map(|r| r.fsm_tm).sum();
    assert!(rel(t.fsm_tm, fsm) < 1e-12 && fsm > 0.0);
    assert!(rel(t.kg_fluid_m, t.kg_m + fsm / m) < 1e-12);
    // Each tank holds what the condition says.
    let row = |n: &str| t.tanks.iter().find(|r| r.name == n).unwrap();
    assert!((row("FO 1P").fill - 0.98).abs() < 1e-12);
    assert!((row("BW 2P").sounding_m - 0.8).abs() < 1e-9);
    assert!((row("FP").mass_t - 150.0).abs() < 1e-9);
    // Full tanks have no free surface; the slack ones do.
    assert_eq!(row("FW P").fsm_tm, 0.0);
    assert!(row("BW 2P").fsm_tm > 0.0);

    // The hand-over: the condition in the direct form floats with the table's weight.
    let totals = t.totals();
    let parts = ship.loading.condition("departure").unwrap();
    let cond = totals.condition(parts);
    let hull = hull_model(&ship);
    let rc = resolve(&ship, &hull, &cond).unwrap();
    assert!(rel(rc.loading.displacement_t, t.displacement_t) < 1e-12);
    assert!(rel(rc.kg_solid_m, t.kg_m) < 1e-12 && rel(rc.kg_fluid_m, t.kg_fluid_m) < 1e-12);
    assert_eq!(rc.loading.gravity.x, t.lcg_m);
    let (h, _) = condition_upright(&hull, &cond, &rc).unwrap();
    assert!(
        rel(h.displacement_t, t.displacement_t) < 1e-9,
        "{}",
        h.displacement_t
    );
    // B under G: at trim θ, earth X = x cos θ + z sin θ, so LCB − LCG = tan θ (KG − KB).
    let tan = h.trim_m / ship.particulars.lpp_m;
    let want = tan * (t.kg_fluid_m - h.kb_m);
    assert!(
        (h.lcb_m - t.lcg_m - want).abs() < 1e-6,
        "LCB {} LCG {} trim {}",
        h.lcb_m,
        t.lcg_m,
        h.trim_m
    );
    eprintln!(
        "S175 departure: Δ {:.1} t, LCG {:.3} m, KG {:.3} m, ΣFSM {:.1} t·m, KG fluid {:.3} m; \
         floats at {:.3} m, trim {:.3} m",
        t.displacement_t, t.lcg_m, t.kg_m, t.fsm_tm, t.kg_fluid_m, h.draft_m, h.trim_m
    );
}

#[test]
fn the_arrival_is_the_departure_with_ten_per_cent_consumables() {
    let ship = sample();
    let dep = table(&ship, "departure", TankTrim::EvenKeel);
    let arr = table(&ship, "arrival", TankTrim::EvenKeel);
    assert_eq!(dep.items, arr.items);
    for d in &dep.tanks {
        let a = arr.tanks.iter().find(|r| r.name == d.name).unwrap();
        let consumable = ship.loading.tank(&d.name).unwrap().spec.consumable;
        if d.name == "FP" {
            assert_eq!((a.mass_t, a.given), (0.0, TankAmount::Fill(0.0)));
        } else if d.name.starts_with("BW 2") || d.name.starts_with("BW 3") {
            // Its own entries replace the base's, as written.
            assert_eq!(
                (a.fill, a.given, a.fsm_tm),
                (1.0, TankAmount::Fill(1.0), 0.0)
            );
        } else if consumable {
            assert!(rel(a.volume_m3, 0.1 * d.volume_m3) < 1e-9, "{}", d.name);
            assert_eq!(a.scale, 0.1);
        } else {
            assert_eq!(a, d);
        }
    }
    assert_eq!(arr.free_surface, FreeSurfaceMode::Fsm);
}

#[test]
fn at_the_conditions_trim_fills_and_masses_keep_their_volume_and_soundings_do_not() {
    let ship = sample();
    let even = table(&ship, "departure", TankTrim::EvenKeel);
    let trimmed = table(&ship, "departure", TankTrim::ConditionTrim { trim_m: -1.5 });
    for (e, t) in even.tanks.iter().zip(&trimmed.tanks) {
        match e.given {
            TankAmount::SoundingM(_) => assert!((e.volume_m3 - t.volume_m3).abs() > 1e-3),
            _ => assert!(rel(t.volume_m3, e.volume_m3) < 1e-9, "{}", e.name),
        }
    }
    // By the stern: a slack tank's liquid runs aft.
    let row = |tab: &LoadingTable, n: &str| {
        tab.tanks
            .iter()
            .find(|r| r.name == n)
            .unwrap()
            .lcg_m
            .unwrap()
    };
    assert!(row(&trimmed, "FO 1P") < row(&even, "FO 1P"));
}

#[test]
fn a_shift_condition_hands_the_engine_the_same_weight_as_fsm() {
    // Upright, the liquid's shift has the free-surface moment as its small-angle limit: both
    // modes give the engine one displacement, centre of gravity and ΣFSM.
    let ship = sample();
    let fsm = ship.loading.condition("departure").unwrap().clone();
    let mut shift = fsm.clone();
    shift.free_surface = FreeSurfaceMode::Shift;
    let models: Vec<TankModel> = ship
        .loading
        .tanks
        .iter()
        .map(TankModel::from_tank)
        .collect();
    let light = ship.loading.lightship.unwrap();
    let a = loading_table(&light, &models, &fsm, TankTrim::EvenKeel, 175.0).unwrap();
    let b = loading_table(&light, &models, &shift, TankTrim::EvenKeel, 175.0).unwrap();
    assert_eq!(a.totals().condition(&fsm), b.totals().condition(&shift));
}

/// A box-barge ship file in `dir` with one tank given by `tank` (a `box = …` or
/// `mesh = …` line).
fn barge_with_tank(dir: &Path, tank: &str) -> PathBuf {
    let hull = root().join("ships/box-barge/box.stl");
    let text = format!(
        "name = \"barge\"\n[hull]\nmesh = {:?}\nunits = \"m\"\n[particulars]\nlpp = 100.0\n\
         breadth = 20.0\ndepth = 10.0\nbilge_keel_area_m2 = 0.0\nsharp_bilge = true\n\
         [[tank]]\nname = \"T\"\n{tank}\npermeability = 0.97\ndensity = 1.025\n\
         [[condition]]\nname = \"design\"\ndisplacement = 10250.0\nkg = 6.0\nlcg = 50.0\n",
        hull.display().to_string()
    );
    let p = dir.join("ship.toml");
    write_whole(&p, &text);
    p
}

fn tanks_json(ship: &Path, extra: &[&str]) -> Value {
    let mut args = vec!["tanks", ship.to_str().unwrap(), "--json"];
    args.extend_from_slice(extra);
    json(&exited(intact(&args), 0))
}

/// The rows of two `intact tanks --json` results agree to `tol` in every number.
fn same_rows(a: &Value, b: &Value, tol: f64) {
    let (ra, rb) = (&a["tanks"][0]["rows"], &b["tanks"][0]["rows"]);
    assert_eq!(ra.as_array().unwrap().len(), rb.as_array().unwrap().len());
    for (x, y) in ra.as_array().unwrap().iter().zip(rb.as_array().unwrap()) {
        for k in [
            "sounding_m",
            "ullage_m",
            "volume_m3",
            "mass_t",
            "lcg_m",
            "tcg_m",
            "vcg_m",
            "fsm_tm",
        ] {
            match (x[k].as_f64(), y[k].as_f64()) {
                (Some(p), Some(q)) => {
                    assert!((p - q).abs() <= tol * (1.0 + q.abs()), "{k}: {p} {q}")
                }
                (p, q) => assert_eq!(p, q, "{k}"),
            }
        }
    }
    let cap = |v: &Value| v["tanks"][0]["capacity_m3"].as_f64().unwrap();
    assert!((cap(a) - cap(b)).abs() <= tol * cap(b));
}

#[test]
fn a_tank_given_as_a_mesh_and_the_same_tank_as_a_box_give_the_same_table() {
    let dir = temp_dir("tank-mesh-box");
    // An independent mesh of the box: another grid, its own vertices.
    let mesh = box_mesh(15.0, 7.5, 3.5, 5, 3, 4).translated(Vector3::new(40.0, 4.25, 0.0));
    let mut f = std::fs::File::create(dir.join("t.stl")).unwrap();
    write_stl_ascii(&mesh, "t", &mut f).unwrap();
    let as_box = barge_with_tank(
        &dir.join(".."),
        "box = { x = [40.0, 55.0], y = [0.5, 8.0], z = [0.0, 3.5] }",
    );
    let as_mesh = barge_with_tank(&dir, "mesh = \"t.stl\"\nunits = \"m\"");
    for extra in [&[][..], &["--trim", "0.8"], &["--soundings", "0:3.5:0.25"]] {
        let (a, b) = (tanks_json(&as_mesh, extra), tanks_json(&as_box, extra));
        same_rows(&a, &b, 1e-9);
    }
    // And the exact values: 0.97 × 15 × 7.5 × s, FSM 1.025 × 0.97 × 15 × 7.5³/12.
    let v = tanks_json(&as_mesh, &["--soundings", "1.4"]);
    let r = &v["tanks"][0]["rows"][0];
    assert!((num(r, "volume_m3") - 0.97 * 15.0 * 7.5 * 1.4).abs() < 1e-9);
    assert!((num(r, "fsm_tm") - 1.025 * 0.97 * 15.0 * 7.5f64.powi(3) / 12.0).abs() < 1e-9);
    assert!((num(r, "vcg_m") - 0.7).abs() < 1e-9 && (num(r, "tcg_m") - 4.25).abs() < 1e-9);
}

#[test]
fn a_tank_given_as_an_obj_in_feet_and_the_same_tank_as_a_box_give_the_same_table() {
    // The tanks' meshes go through the hull's reader: OBJ (and PLY) by the extension, with
    // `units`. The box of the test above, written by hand as OBJ in international feet.
    let dir = temp_dir("tank-obj-feet");
    let mesh = box_mesh(15.0, 7.5, 3.5, 3, 2, 2).translated(Vector3::new(40.0, 4.25, 0.0));
    let mut obj = String::from("# a box tank in feet\n");
    for v in &mesh.vertices {
        let ft = v / 0.3048;
        obj += &format!("v {:?} {:?} {:?}\n", ft.x, ft.y, ft.z);
    }
    for t in &mesh.triangles {
        obj += &format!("f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1);
    }
    write_whole(&dir.join("t.obj"), &obj);
    let box_dir = dir.join("box");
    std::fs::create_dir_all(&box_dir).unwrap();
    let as_box = barge_with_tank(
        &box_dir,
        "box = { x = [40.0, 55.0], y = [0.5, 8.0], z = [0.0, 3.5] }",
    );
    let as_obj = barge_with_tank(&dir, "mesh = \"t.obj\"\nunits = \"ft\"");
    for extra in [&[][..], &["--trim", "0.8"], &["--soundings", "0:3.5:0.25"]] {
        let (a, b) = (tanks_json(&as_obj, extra), tanks_json(&as_box, extra));
        same_rows(&a, &b, 1e-9);
    }
}

#[test]
fn a_curved_tank_exported_as_a_mesh_reads_back_to_the_same_table() {
    // The S175's FO 1P (a box cut by the hull's curved bilge), written to STL and read back
    // as a mesh tank: the inside-the-hull check accepts a tank on the shell.
    let ship = sample();
    let t = ship.loading.tank("FO 1P").unwrap();
    let dir = temp_dir("tank-curved");
    let mut f = std::fs::File::create(dir.join("fo1p.stl")).unwrap();
    write_stl_ascii(&t.mesh, "fo1p", &mut f).unwrap();
    let text = std::fs::read_to_string(root().join("ships/s175/loading.toml")).unwrap();
    let offsets = root().join("ships/s175/offsets.csv");
    let text = text
        .replace(
            "offsets = \"offsets.csv\"",
            &format!("offsets = {:?}", offsets.display().to_string()),
        )
        .replacen(
            "box = { x = [35.0, 55.0], y = [0.5, 13.0], z = [0.0, 1.6] }",
            "mesh = \"fo1p.stl\"\nunits = \"m\"",
            1,
        );
    let p = dir.join("ship.toml");
    write_whole(&p, &text);
    let a = tanks_json(&p, &["--tank", "FO 1P", "--trim", "-0.6"]);
    let b = tanks_json(
        &root().join("ships/s175/loading.toml"),
        &["--tank", "FO 1P", "--trim", "-0.6"],
    );
    same_rows(&a, &b, 1e-12);
}

#[test]
fn intact_tanks_prints_every_tank_in_text_and_json() {
    let p = root().join("ships/s175/loading.toml");
    let v = tanks_json(&p, &[]);
    let tanks = v["tanks"].as_array().unwrap();
    assert_eq!(tanks.len(), 13);
    for t in tanks {
        let rows = t["rows"].as_array().unwrap();
        let first = &rows[0];
        let last = rows.last().unwrap();
        assert_eq!(num(first, "volume_m3"), 0.0);
        assert!(first["lcg_m"].is_null(), "empty tank: no centroid");
        assert!(
            (num(last, "volume_m3") - num(t, "capacity_m3")).abs() < 1e-9 * num(t, "capacity_m3")
        );
        assert_eq!(num(last, "ullage_m"), 0.0);
        // Volumes rise with the sounding.
        for w in rows.windows(2) {
            assert!(num(&w[1], "volume_m3") > num(&w[0], "volume_m3"));
        }
    }
    let o = exited(intact(&["tanks", p.to_str().unwrap(), "--tank", "FW P"]), 0);
    let text = stdout(&o);
    assert!(text.contains("FW P (fresh water): capacity"), "{text}");
    assert!(non_finite_word(&text).is_none());
    // The design condition of ship.toml is untouched.
    exited(
        intact(&[
            "hydrostatics",
            "ships/s175/ship.toml",
            "--condition",
            "design",
        ]),
        0,
    );
}

/// The rows of a loading table in JSON summed here: (Δ, LCG, TCG, KG solid, ΣFSM).
fn sum_rows(t: &Value) -> [f64; 5] {
    let mut rows = vec![&t["lightship"]];
    rows.extend(t["items"].as_array().unwrap());
    let (mut m, mut mx, mut my, mut mz, mut fsm) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for r in rows {
        m += num(r, "mass_t");
        mx += num(r, "mass_t") * num(r, "lcg_m");
        my += num(r, "mass_t") * num(r, "tcg_m");
        mz += num(r, "mass_t") * num(r, "vcg_m");
    }
    for r in t["tanks"].as_array().unwrap() {
        fsm += num(r, "fsm_tm");
        if num(r, "mass_t") > 0.0 {
            m += num(r, "mass_t");
            mx += num(r, "mass_t") * num(r, "lcg_m");
            my += num(r, "mass_t") * num(r, "tcg_m");
            mz += num(r, "mass_t") * num(r, "vcg_m");
        }
    }
    [m, mx / m, my / m, mz / m, fsm]
}

#[test]
fn hydrostatics_of_a_condition_built_from_parts_floats_the_sum_of_its_loading_table() {
    let p = root().join("ships/s175/loading.toml");
    for cond in ["departure", "arrival"] {
        let args = ["hydrostatics", p.to_str().unwrap(), "--condition", cond];
        let h = json(&exited(intact(&[&args[..], &["--json"]].concat()), 0));
        let t = &h["loading"];
        assert_eq!(t["condition"], cond);
        let [m, lcg, tcg, kg, fsm] = sum_rows(t);
        for (k, v) in [
            ("displacement_t", m),
            ("lcg_m", lcg),
            ("kg_m", kg),
            ("fsm_tm", fsm),
        ] {
            assert!(
                rel(num(t, k), v) < 1e-12,
                "{cond} {k}: {} vs {v}",
                num(t, k)
            );
        }
        assert!((num(t, "tcg_m") - tcg).abs() < 1e-12);
        assert!(rel(num(t, "kg_fluid_m"), kg + fsm / m) < 1e-12);
        assert!(rel(num(t, "deadweight_t"), m - 8700.0) < 1e-12);
        // What the engine solved: the displacement floated, KG fluid = KMt − GMt, and B on
        // the vertical through G (at trim θ: LCB − LCG = tan θ·(KG − KB)).
        assert!(rel(num(&h, "displacement_t"), m) < 1e-9);
        let kg_solved = num(&h, "kmt_m") - num(&h, "gmt_m");
        assert!(rel(kg_solved, kg + fsm / m) < 1e-9, "{kg_solved}");
        let tan = num(&h, "trim_m") / 175.0;
        let lcg_solved = num(&h, "lcb_m") - tan * (kg_solved - num(&h, "kb_m"));
        assert!(rel(lcg_solved, lcg) < 1e-9, "{lcg_solved} vs {lcg}");
        // The text carries the same table.
        let text = stdout(&exited(intact(&args), 0));
        assert!(text.contains("loading table") && text.contains("KG fluid (KG + ΣFSM/Δ)"));
        assert!(
            text.contains(&format!("{:.4} m", num(t, "kg_fluid_m"))),
            "{text}"
        );
        assert!(non_finite_word(&text).is_none());
    }
}

#[test]
fn every_command_reads_the_conditions_built_from_parts() {
    let p = root().join("ships/s175/loading.toml");
    let s = p.to_str().unwrap();
    // The assessment, end to end: both conditions with their GM from the loading table.
    let a = json(&intact(&["assess", s, "--json"]));
    let conds = a["conditions"].as_array().unwrap();
    let names: Vec<&str> = conds.iter().map(|c| c["name"].as_str().unwrap()).collect();
    assert_eq!(names, ["departure", "arrival"]);
    for c in conds {
        let name = c["name"].as_str().unwrap();
        let h = json(&exited(
            intact(&["hydrostatics", s, "--condition", name, "--json"]),
            0,
        ));
        let gm = num(&h, "gmt_m");
        let gm0 = c["criteria"]
            .as_array()
            .unwrap()
            .iter()
            .find(|r| r["id"] == "IS2008-A2.2.4")
            .unwrap();
        assert!(
            (num(gm0, "value") - gm).abs() < 1e-9,
            "{name}: {gm0} vs {gm}"
        );
    }
    let gz = json(&exited(
        intact(&["gz", s, "--condition", "arrival", "--json"]),
        0,
    ));
    assert!(gz["gz_m"].as_array().unwrap().len() > 2, "{gz}");
    exited(
        intact(&[
            "kg-limit",
            s,
            "--drafts",
            "9:9.5:0.5",
            "--condition",
            "arrival",
        ]),
        0,
    );
    let o = intact(&["paramroll", s, "--condition", "departure", "--json"]);
    assert!(matches!(o.status.code(), Some(0 | 1)), "{}", stderr(&o));
    assert!(json(&o)["level1"].is_object());
    let o = intact(&[
        "weather-sim",
        s,
        "--condition",
        "departure",
        "--realisations",
        "1",
        "--duration",
        "450",
    ]);
    assert!(matches!(o.status.code(), Some(0 | 1)), "{}", stderr(&o));
    let dir = temp_dir("tank-report");
    let out = dir.join("r.html");
    let o = intact(&["report", s, "--out", out.to_str().unwrap(), "--no-kg-limit"]);
    assert!(matches!(o.status.code(), Some(0 | 1)), "{}", stderr(&o));
    assert!(std::fs::read_to_string(&out).unwrap().contains("arrival"));
}

#[test]
fn conditions_built_from_parts_keep_their_place_in_the_file() {
    let p = barge_from_parts(
        "tank-condition-order",
        [40.0, 55.0],
        "[[condition]]\nname = \"loaded\"\ntanks = [{ name = \"T\", fill = 0.5 }]\n\
         [[condition]]\nname = \"direct\"\ndisplacement = 10250.0\nkg = 6.0\nlcg = 50.0\n\
         [[condition]]\nname = \"empty\"\ntanks = [{ name = \"T\", fill = 0.0 }]\n",
    );
    let ship = intact::hydrostatics::tanks::load_ship(&p).unwrap();
    let names: Vec<&str> = ship.conditions.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(names, ["loaded", "direct", "empty"]);
}

#[test]
fn the_loading_table_is_taken_at_the_conditions_equilibrium_trim() {
    use intact::hydrostatics::condition::{condition_gz, hull_model, resolve};
    use intact::hydrostatics::tanks::{load_ship, parts_table, tank_models};
    // The S175 departure floats trimmed: its table is taken at that trim, and floating the
    // table gives the trim back (within the 1e-9·Lpp the iteration stops at).
    let ship = load_ship(&root().join("ships/s175/loading.toml")).unwrap();
    let models = tank_models(&ship);
    let parts = ship.loading.condition("departure").unwrap();
    let t = parts_table(&ship, &models, parts).unwrap();
    let TankTrim::ConditionTrim { trim_m } = t.tank_trim else {
        panic!("departure floats trimmed: {:?}", t.tank_trim)
    };
    let hull = hull_model(&ship);
    let cond = ship.condition("departure").unwrap();
    let rc = resolve(&ship, &hull, cond).unwrap();
    let (h, _) = condition_upright(&hull, cond, &rc).unwrap();
    assert!(trim_m.abs() > 0.1, "{trim_m}");
    assert!((h.trim_m - trim_m).abs() < 2e-7, "{} vs {trim_m}", h.trim_m);
    // The table at that trim differs from the even-keel one.
    let even = table(&ship, "departure", TankTrim::EvenKeel);
    assert!((even.fsm_tm - t.fsm_tm).abs() > 1e-3 * t.fsm_tm);
    // And the shift's upright GM (ΣFSM of the liquid settled at its solved trim) comes close
    // to the fsm GM of the table taken at the fsm trim: at even keel they were 3.9e-4 m
    // apart. What is left comes from the trims, 3.4e-4 m apart: the fsm balance trims with
    // the virtual rise ΣFSM/Δ in G, the shift with the solid G and the liquid moved.
    let text = std::fs::read_to_string(root().join("ships/s175/loading.toml"))
        .unwrap()
        .replace(
            "offsets = \"offsets.csv\"",
            &format!(
                "offsets = {:?}",
                root().join("ships/s175/offsets.csv").display().to_string()
            ),
        )
        .replacen("free_surface = \"fsm\"", "free_surface = \"shift\"", 1);
    let dir = temp_dir("tank-equilibrium-trim");
    let p = dir.join("ship.toml");
    write_whole(&p, &text);
    let shifted = load_ship(&p).unwrap();
    let hs = hull_model(&shifted);
    let cs = shifted.condition("departure").unwrap();
    let rs = resolve(&shifted, &hs, cs).unwrap();
    let g = condition_gz(&hs, cs, &rs, &[0.0, 5.0, 10.0], true)
        .unwrap()
        .0;
    let gm_fsm = h.gmt_m.unwrap();
    assert!((g.points[0].trim_m - h.trim_m).abs() < 1e-3);
    assert!(
        (g.curve.gm_m - gm_fsm).abs() < 3e-5,
        "{} vs {gm_fsm}",
        g.curve.gm_m
    );
}

#[test]
fn a_ship_floating_at_even_keel_keeps_its_even_keel_table() {
    use intact::hydrostatics::tanks::{load_ship, parts_table, tank_models};
    // The box barge with a tank about midship and every weight at mid-length floats level.
    let p = barge_from_parts(
        "tank-even-keel-table",
        [40.0, 60.0],
        "[[condition]]\nname = \"slack\"\ntanks = [{ name = \"T\", fill = 0.4 }]\n",
    );
    let ship = load_ship(&p).unwrap();
    let t = parts_table(
        &ship,
        &tank_models(&ship),
        ship.loading.condition("slack").unwrap(),
    )
    .unwrap();
    assert_eq!(t.tank_trim, TankTrim::EvenKeel);
    assert_eq!(t, table(&ship, "slack", TankTrim::EvenKeel));
}

/// A box-barge ship file with a 3 000 t lightship at mid-length and one tank `T` (x as given,
/// y 0.5 … 8, z 0 … 3.5), followed by `conditions`, written to a fresh folder `name`.
fn barge_from_parts(name: &str, tank_x: [f64; 2], conditions: &str) -> PathBuf {
    let hull = root().join("ships/box-barge/box.stl");
    let text = format!(
        "name = \"barge\"\n[hull]\nmesh = {:?}\nunits = \"m\"\n[particulars]\nlpp = 100.0\n\
         breadth = 20.0\ndepth = 10.0\nbilge_keel_area_m2 = 0.0\nsharp_bilge = true\n\
         [lightship]\nmass_t = 3000.0\nlcg = 50.0\nvcg = 6.0\n\
         [[tank]]\nname = \"T\"\nbox = {{ x = {tank_x:?}, y = [0.5, 8.0], z = [0.0, 3.5] }}\n\
         permeability = 0.97\ndensity = 1.025\n{conditions}",
        hull.display().to_string()
    );
    let p = temp_dir(name).join("ship.toml");
    write_whole(&p, &text);
    p
}
