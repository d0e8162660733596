//! One hull in every mesh format (STL, OBJ, PLY ASCII and binary) gives identical
//! hydrostatics and GZ through the commands; units "mm" and "ft" scale to metres.

mod common;

use common::{intact, json, stderr};
use intact::geometry::{read_stl, write_obj, write_ply_ascii, write_ply_binary, Mesh};
use serde_json::Value;
use std::path::{Path, PathBuf};

fn sample(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("ships")
        .join(name)
}

/// A scratch copy of sample `name`'s ship file reading `file` (written by `write`) in `units`.
fn variant(
    name: &str,
    stl: &str,
    file: &str,
    units: &str,
    write: impl Fn(&mut Vec<u8>),
) -> PathBuf {
    let dir = std::env::temp_dir().join(format!(
        "intact-formats-{name}-{}-{}",
        file.replace('.', "-"),
        std::process::id()
    ));
    std::fs::create_dir_all(&dir).unwrap();
    let text = std::fs::read_to_string(sample(name).join("ship.toml")).unwrap();
    let text = text
        .replacen(
            &format!("mesh = \"{stl}\""),
            &format!("mesh = \"{file}\""),
            1,
        )
        .replacen("units = \"m\"", &format!("units = \"{units}\""), 1);
    assert!(text.contains(file), "{text}");
    std::fs::write(dir.join("ship.toml"), text).unwrap();
    let mut bytes = Vec::new();
    write(&mut bytes);
    std::fs::write(dir.join(file), bytes).unwrap();
    dir.join("ship.toml")
}

/// Hydrostatics and the GZ curve 0–80° of `condition`, as JSON.
fn results(ship: &Path, condition: &str) -> (Value, Value) {
    let ship = ship.to_str().unwrap();
    let run = |args: &[&str]| {
        let o = intact(args);
        assert!(o.status.success(), "{args:?}: {}", stderr(&o));
        // the files read (names and hashes) differ by format; the results must not
        let mut v = json(&o);
        v.as_object_mut().unwrap().remove("inputs");
        v
    };
    (
        run(&["hydrostatics", ship, "--condition", condition, "--json"]),
        run(&[
            "gz",
            ship,
            "--condition",
            condition,
            "--heels",
            "0:80:5",
            "--json",
        ]),
    )
}

/// Writes a mesh file's bytes.
type Writer<'a> = Box<dyn Fn(&mut Vec<u8>) + 'a>;

fn formats(mesh: &Mesh) -> Vec<(&'static str, Writer<'_>)> {
    vec![
        (
            "hull.obj",
            Box::new(|w| write_obj(mesh, "hull", w).unwrap()),
        ),
        (
            "hull.ply",
            Box::new(|w| write_ply_ascii(mesh, "hull", w).unwrap()),
        ),
        (
            "hull-le.ply",
            Box::new(|w| write_ply_binary(mesh, "hull", true, w).unwrap()),
        ),
        (
            "hull-be.PLY",
            Box::new(|w| write_ply_binary(mesh, "hull", false, w).unwrap()),
        ),
    ]
}

#[test]
fn wigley_and_box_give_identical_results_in_every_format() {
    for (name, stl, condition) in [
        ("wigley", "wigley.stl", "design"),
        ("box-barge", "box.stl", "design"),
    ] {
        let mesh = read_stl(&sample(name).join(stl)).unwrap();
        let reference = results(&sample(name).join("ship.toml"), condition);
        for (file, write) in formats(&mesh) {
            let ship = variant(name, stl, file, "m", write);
            let got = results(&ship, condition);
            assert_eq!(got.0, reference.0, "{name} {file}: hydrostatics");
            assert_eq!(got.1, reference.1, "{name} {file}: GZ");
            std::fs::remove_dir_all(ship.parent().unwrap()).unwrap();
        }
        if name == "box-barge" {
            // the analytic box at 5 m: V = 100·20·5, KB = T/2, BMt = B²/12T
            let h = &reference.0;
            assert_eq!(h["volume_m3"], 10_000.0);
            assert_eq!(h["kb_m"], 2.5);
            assert!((h["bmt_m"].as_f64().unwrap() - 400.0 / 60.0).abs() < 1e-12);
        }
    }
}

#[test]
fn millimetres_and_feet_are_scaled_to_metres() {
    let mesh = read_stl(&sample("box-barge").join("box.stl")).unwrap();
    let reference = results(&sample("box-barge").join("ship.toml"), "design").0;
    for (units, per_metre) in [("mm", 1000.0), ("ft", 1.0 / 0.3048)] {
        let scaled = mesh.scaled(per_metre);
        let ship = variant("box-barge", "box.stl", "hull.obj", units, |w| {
            write_obj(&scaled, "box", w).unwrap()
        });
        let got = results(&ship, "design").0;
        for key in [
            "draft_m",
            "volume_m3",
            "kb_m",
            "bmt_m",
            "waterplane_area_m2",
            "lcb_m",
        ] {
            let (g, r) = (got[key].as_f64().unwrap(), reference[key].as_f64().unwrap());
            assert!(
                (g - r).abs() <= 1e-9 * r.abs().max(1.0),
                "{units} {key}: {g} vs {r}"
            );
        }
        std::fs::remove_dir_all(ship.parent().unwrap()).unwrap();
    }
}
