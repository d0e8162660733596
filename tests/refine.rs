//! `intact refine`: the Wigley sample refined to edges of 4, 2 and 1 m keeps its volume and
//! its calm-water GZ (the surface is the same), and its GZ in a wave converges: each halving
//! of the edge changes it several times less than the one before, as the triangles follow the
//! curved wave surface more closely.

mod common;

use common::{intact, json, stderr, temp_dir};
use std::path::{Path, PathBuf};

fn refined(dir: &Path, max_edge: &str) -> PathBuf {
    let stl = dir.join(format!("fine-{max_edge}.stl"));
    let ship = common::ship("wigley");
    let o = intact(&[
        "refine",
        ship.to_str().unwrap(),
        "--max-edge",
        max_edge,
        "--out",
        stl.to_str().unwrap(),
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let j = json(&o);
    let (v0, v1) = (
        j["volume_before_m3"].as_f64().unwrap(),
        j["volume_after_m3"].as_f64().unwrap(),
    );
    assert!(((v1 - v0) / v0).abs() < 1e-12, "{v0} → {v1}");
    let limit: f64 = max_edge.parse().unwrap();
    assert!(j["longest_edge_after_m"].as_f64().unwrap() <= limit);
    assert!(j["edges_split"].as_u64().unwrap() > 0);
    let text = std::fs::read_to_string(&ship).unwrap().replacen(
        "mesh = \"wigley.stl\"",
        &format!("mesh = {:?}", stl.display().to_string()),
        1,
    );
    let path = dir.join(format!("ship-{max_edge}.toml"));
    std::fs::write(&path, text).unwrap();
    let o = intact(&["check-hull", path.to_str().unwrap()]);
    assert!(o.status.success(), "{}", common::stdout(&o));
    path
}

fn curve(args: &[&str]) -> Vec<f64> {
    let o = intact(args);
    assert!(o.status.success(), "{}", stderr(&o));
    json(&o)["gz_m"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect()
}

fn largest_difference(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(p, q)| (p - q).abs())
        .fold(0.0, f64::max)
}

#[test]
fn refinement_keeps_the_surface_and_gz_in_a_wave_converges() {
    let dir = temp_dir("refine-wigley");
    let ships: Vec<PathBuf> = ["4", "2", "1"].iter().map(|l| refined(&dir, l)).collect();
    let calm = |s: &Path| {
        curve(&[
            "gz",
            s.to_str().unwrap(),
            "--condition",
            "design",
            "--heels",
            "0:60:5",
            "--json",
        ])
    };
    let wave = |s: &Path| {
        curve(&[
            "gz-wave",
            s.to_str().unwrap(),
            "--condition",
            "design",
            "--wave-length",
            "100",
            "--wave-height",
            "5",
            "--crest",
            "50",
            "--heels",
            "0:60:5",
            "--json",
        ])
    };
    let original = common::ship("wigley");
    let c0 = calm(&original);
    for s in &ships {
        let d = largest_difference(&c0, &calm(s));
        assert!(d < 1e-8, "calm-water GZ changed by {d} m");
    }
    let w: Vec<Vec<f64>> = ships.iter().map(|s| wave(s)).collect();
    let (d42, d21) = (
        largest_difference(&w[0], &w[1]),
        largest_difference(&w[1], &w[2]),
    );
    eprintln!("GZ in the wave: 4 → 2 m changes {d42:.2e} m, 2 → 1 m {d21:.2e} m");
    assert!(d42 > 0.0 && d21 < 0.5 * d42, "{d42} then {d21}");
}
