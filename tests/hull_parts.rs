//! A hull of several closed parts (`[[hull.part]]`): analytic boxes whose volumes and
//! moments add, an overlap refused with its location, and the depth below the baseline.

mod common;

use common::{intact, json, stderr, stdout};
use intact::geometry::primitives::box_mesh;
use intact::geometry::{write_obj, write_ply_binary, write_stl_ascii, Mesh};
use nalgebra::Vector3;
use std::path::PathBuf;

/// A box x0..x0+l, y −b/2..b/2, z z0..z0+d.
fn cuboid(l: f64, b: f64, d: f64, x0: f64, z0: f64) -> Mesh {
    box_mesh(l, b, d, 4, 2, 2).translated(Vector3::new(x0, 0.0, z0))
}

/// A scratch ship of the box hull 100 × 20 × 10 m, a skeg (OBJ) of `skeg_top` m above the
/// baseline and a bow block (PLY) ahead of it reaching the deck from 1 m above the baseline,
/// condition at 5 m with LCG `lcg`.
fn parts_ship(tag: &str, skeg_top_m: f64, lcg: f64) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("intact-parts-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let write = |name: &str, f: &dyn Fn(&mut Vec<u8>)| {
        let mut b = Vec::new();
        f(&mut b);
        std::fs::write(dir.join(name), b).unwrap();
    };
    write("hull.stl", &|w| {
        write_stl_ascii(&cuboid(100.0, 20.0, 10.0, 0.0, 0.0), "hull", w).unwrap()
    });
    write("skeg.obj", &|w| {
        write_obj(&cuboid(20.0, 1.0, skeg_top_m + 2.0, 10.0, -2.0), "skeg", w).unwrap()
    });
    write("bulb.ply", &|w| {
        write_ply_binary(&cuboid(5.0, 4.0, 9.0, 100.0, 1.0), "bulb", true, w).unwrap()
    });
    let ship = format!(
        "name = \"box with skeg and bulb\"\n\n[hull]\nunits = \"m\"\n\n\
         [[hull.part]]\nmesh = \"hull.stl\"\n\n[[hull.part]]\nmesh = \"skeg.obj\"\n\n\
         [[hull.part]]\nmesh = \"bulb.ply\"\n\n\
         [particulars]\nlpp = 100.0\nbreadth = 20.0\ndepth = 10.0\nbilge_keel_area_m2 = 0.0\n\
         sharp_bilge = true\n\n[[condition]]\nname = \"design\"\ndraft = 5.0\nkg = 6.0\n\
         lcg = {lcg:?}\n"
    );
    std::fs::write(dir.join("ship.toml"), ship).unwrap();
    dir.join("ship.toml")
}

#[test]
fn volumes_and_moments_of_touching_parts_add() {
    // at 5 m: hull 100·20·5, skeg 20·1·2 (wholly immersed), bow block 5·4·(5 − 1)
    let (v_hull, v_skeg, v_bulb) = (10_000.0, 40.0, 80.0);
    let v = v_hull + v_skeg + v_bulb;
    let lcb = (v_hull * 50.0 + v_skeg * 20.0 + v_bulb * 102.5) / v;
    let (kb_hull, kb_skeg, kb_bulb) = (2.5, -1.0, 3.0);
    let kb = (v_hull * kb_hull + v_skeg * kb_skeg + v_bulb * kb_bulb) / v;
    let ship = parts_ship("add", 0.0, lcb);
    let s = ship.to_str().unwrap();
    let o = intact(&["hydrostatics", s, "--condition", "design", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let h = json(&o);
    let get = |k: &str| h[k].as_f64().unwrap();
    assert!((get("draft_m") - 5.0).abs() < 1e-6, "{h}");
    assert!(get("trim_m").abs() < 1e-6, "{h}");
    assert!((get("volume_m3") - v).abs() < 1e-6 * v, "{h}");
    assert!((get("lcb_m") - lcb).abs() < 1e-6, "{h}");
    assert!((get("kb_m") - kb).abs() < 1e-6, "{h}");
    // the waterplane is the hull's and the bow block's (the skeg is wholly immersed)
    assert!((get("waterplane_area_m2") - 2020.0).abs() < 1e-6, "{h}");
    let lcf = (2000.0 * 50.0 + 20.0 * 102.5) / 2020.0;
    assert!((get("lcf_m") - lcf).abs() < 1e-6, "{h}");

    let o = intact(&["check-hull", s]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    for want in [
        "hull of 3 parts",
        "part hull.stl: volume 20000.0000 m³",
        "part skeg.obj: volume 40.0000 m³",
        "part bulb.ply: volume 180.0000 m³",
        "enclosed volume 20220.0000 m³",
        "below the baseline: the hull reaches 2.000 m under z = 0",
    ] {
        assert!(out.contains(want), "{want}\n{out}");
    }
    let err = stderr(&o);
    assert!(
        err.contains("hull parts hull.stl and skeg.obj touch") && err.contains("wetted"),
        "{err}"
    );
    std::fs::remove_dir_all(ship.parent().unwrap()).unwrap();
}

#[test]
fn overlapping_parts_are_refused_with_the_overlap() {
    // the skeg reaches 0.5 m up into the hull
    let ship = parts_ship("overlap", 0.5, 50.0);
    for cmd in ["check-hull", "hydrostatics"] {
        let mut args = vec![cmd, ship.to_str().unwrap()];
        if cmd == "hydrostatics" {
            args.extend(["--condition", "design"]);
        }
        let o = intact(&args);
        assert_eq!(o.status.code(), Some(2), "{cmd}: {}", stderr(&o));
        let err = stderr(&o);
        assert!(err.contains("hull parts"), "{err}");
        assert!(
            err.contains("hull.stl") && err.contains("skeg.obj"),
            "{err}"
        );
        assert!(
            err.contains("overlap") && err.contains("m inside the other"),
            "{err}"
        );
    }
    std::fs::remove_dir_all(ship.parent().unwrap()).unwrap();
}

/// The DTMB 5415's sonar dome dips to about 3.0 m below the baseline (reference data, not
/// in the project: skipped when the folder is missing).
#[test]
fn check_hull_says_how_far_the_dtmb_dome_reaches_below_the_baseline() {
    let shared = std::env::var_os("INTACT_SHARED_DATA")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/data"));
    let stl = shared.join("dtmb5415/dtmb5415.stl");
    if !stl.is_file() {
        eprintln!("skipping: {} not found", stl.display());
        return;
    }
    let dir = std::env::temp_dir().join(format!("intact-parts-dtmb-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("ship.toml"),
        format!(
            "name = \"DTMB 5415\"\n[hull]\nmesh = {:?}\nunits = \"m\"\n[particulars]\n\
             lpp = 142.0\nbreadth = 19.06\ndepth = 12.47\nbilge_keel_area_m2 = 0.0\n\
             sharp_bilge = false\n[[condition]]\nname = \"design\"\ndraft = 6.15\nkg = 7.55\n\
             lcg = 70.0\n",
            stl.to_str().unwrap()
        ),
    )
    .unwrap();
    let o = intact(&[
        "check-hull",
        dir.join("ship.toml").to_str().unwrap(),
        "--json",
    ]);
    let v = json(&o);
    let b = &v["report"]["below_baseline"];
    let depth = b["depth_m"].as_f64().unwrap_or_else(|| panic!("{v}"));
    assert!((2.95..3.1).contains(&depth), "{depth}");
    // the dome is forward, near the keel's centreline
    let at = b["lowest_point"].as_array().unwrap();
    assert!(
        at[0].as_f64().unwrap() > 100.0 && at[1].as_f64().unwrap().abs() < 2.0,
        "{b}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
