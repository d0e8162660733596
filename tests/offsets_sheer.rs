//! A hull with sheer from an offsets table with a `deck` column equals the same hull built
//! here as a mesh, panel by panel, in GZ from 0 to 60° (to 1 mm; the surfaces are the same,
//! so they agree to round-off), while the table without its deck (sides carried to a flat
//! deck at the depth) does not: the sheer is what the deck column carries.

mod common;

use common::{intact, json, stderr, temp_dir};
use intact::geometry::builder::MeshBuilder;
use intact::geometry::{write_stl_ascii, Mesh};
use nalgebra::{Point3, Vector3};
use std::path::{Path, PathBuf};

/// Stations x = 0, 10, …, 80 m.
const STATIONS: [f64; 9] = [0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0, 70.0, 80.0];
const DEPTH: f64 = 8.0;

/// Deck at side: 8 m amidships rising to 8.8 m at both ends.
fn sheer(x: f64) -> f64 {
    DEPTH + 0.0005 * (x - 40.0) * (x - 40.0)
}

/// The hard-chine section, counter-clockwise in (y, z): flat bottom 6 m wide, chine to the
/// half-breadth 5 m at 2 m, vertical side to the deck at side, flat deck.
fn section(x: f64) -> Vec<(f64, f64)> {
    let z = sheer(x);
    vec![
        (-3.0, 0.0),
        (3.0, 0.0),
        (5.0, 2.0),
        (5.0, z),
        (-5.0, z),
        (-5.0, 2.0),
    ]
}

/// The hull as a mesh, independently of the offsets builder: each bay's panels (planar
/// quads, two triangles each) and the end sections fanned, all outward.
fn mesh() -> Mesh {
    let mut b = MeshBuilder::default();
    let p = |b: &mut MeshBuilder, x: f64, (y, z): (f64, f64)| b.vertex(Point3::new(x, y, z));
    for w in STATIONS.windows(2) {
        let (sa, sb) = (section(w[0]), section(w[1]));
        let n = sa.len();
        for k in 0..n {
            let (k1, dy, dz) = (
                (k + 1) % n,
                sa[(k + 1) % n].0 - sa[k].0,
                sa[(k + 1) % n].1 - sa[k].1,
            );
            // outward normal of a counter-clockwise ring's edge
            let out = Vector3::new(0.0, dz, -dy);
            let (a0, a1) = (p(&mut b, w[0], sa[k]), p(&mut b, w[0], sa[k1]));
            let (b0, b1) = (p(&mut b, w[1], sb[k]), p(&mut b, w[1], sb[k1]));
            b.triangle_outward(a0, a1, b1, out);
            b.triangle_outward(a0, b1, b0, out);
        }
    }
    for (x, out) in [(STATIONS[0], -Vector3::x()), (STATIONS[8], Vector3::x())] {
        let ring: Vec<u32> = section(x).into_iter().map(|q| p(&mut b, x, q)).collect();
        for k in 1..ring.len() - 1 {
            b.triangle_outward(ring[0], ring[k], ring[k + 1], out);
        }
    }
    b.finish()
}

/// The port half-section from the keel to the deck at side, as an offsets table would give
/// it, with the deck column (flat deck: at the deck at side's height) or without.
fn offsets_table(with_deck: bool) -> String {
    let mut t = String::from(if with_deck { "x,y,z,deck\n" } else { "x,y,z\n" });
    for &x in &STATIONS {
        let z = sheer(x);
        let rows: Vec<(f64, f64)> = if with_deck {
            vec![(3.0, 0.0), (5.0, 2.0), (5.0, z)]
        } else {
            vec![(3.0, 0.0), (5.0, 2.0)]
        };
        for (i, (y, zz)) in rows.iter().enumerate() {
            let deck = if with_deck && i == 0 {
                format!(",{z:?}")
            } else if with_deck {
                ",".to_string()
            } else {
                String::new()
            };
            t += &format!("{x:?},{y:?},{zz:?}{deck}\n");
        }
    }
    t
}

fn ship_file(dir: &Path, name: &str, hull: &str) -> PathBuf {
    let text = format!(
        "name = \"chine hull with sheer\"\n\n[hull]\n{hull}\nunits = \"m\"\n\n[particulars]\n\
         lpp = 80.0\nbreadth = 10.0\ndepth = {DEPTH:?}\nbilge_keel_area_m2 = 0.0\n\
         sharp_bilge = true\n\n[[condition]]\nname = \"design\"\ndraft = 5.0\nkg = 4.0\n\
         lcg = 40.0\n"
    );
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

fn gz(ship: &Path) -> Vec<f64> {
    let o = intact(&[
        "gz",
        ship.to_str().unwrap(),
        "--condition",
        "design",
        "--heels",
        "0:60:2.5",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    json(&o)["gz_m"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect()
}

#[test]
fn a_hull_with_sheer_from_offsets_matches_the_mesh_in_gz_to_60_degrees() {
    let dir = temp_dir("offsets-sheer");
    let mut bytes = Vec::new();
    write_stl_ascii(&mesh(), "sheer", &mut bytes).unwrap();
    std::fs::write(dir.join("hull.stl"), bytes).unwrap();
    std::fs::write(dir.join("deck.csv"), offsets_table(true)).unwrap();
    std::fs::write(dir.join("flat.csv"), offsets_table(false)).unwrap();
    let from_mesh = ship_file(&dir, "mesh.toml", "mesh = \"hull.stl\"");
    let from_deck = ship_file(&dir, "deck.toml", "offsets = \"deck.csv\"");
    let flat = ship_file(&dir, "flat.toml", "offsets = \"flat.csv\"");
    for s in [&from_mesh, &from_deck] {
        let o = intact(&["check-hull", s.to_str().unwrap()]);
        assert!(o.status.success(), "{}", common::stdout(&o));
    }
    // the volume: bays of section area 6·2 + 2·(2·2/2) + 10·(z − 2) between stations
    let o = intact(&["check-hull", from_deck.to_str().unwrap(), "--json"]);
    let v = json(&o)["report"]["volume_m3"].as_f64().unwrap();
    let area = |x: f64| 12.0 + 4.0 + 10.0 * (sheer(x) - 2.0);
    let exact: f64 = STATIONS
        .windows(2)
        .map(|w| 10.0 * 0.5 * (area(w[0]) + area(w[1])))
        .sum();
    assert!((v - exact).abs() < 1e-9 * exact, "{v} vs {exact}");

    let (a, b, c) = (gz(&from_mesh), gz(&from_deck), gz(&flat));
    assert_eq!(a.len(), 25);
    let worst = a
        .iter()
        .zip(&b)
        .map(|(p, q)| (p - q).abs())
        .fold(0.0, f64::max);
    assert!(
        worst < 1e-3,
        "offsets with the deck column differ by {worst} m"
    );
    // without its deck the same table closes flat at 8 m: at large heel the ends' sheer
    // is missing from the righting lever
    let missing = a
        .iter()
        .zip(&c)
        .map(|(p, q)| (p - q).abs())
        .fold(0.0, f64::max);
    assert!(missing > 1e-2, "the sheer changes GZ by only {missing} m");
    eprintln!("GZ 0–60°: offsets with deck vs mesh {worst:.2e} m; without the deck {missing:.3} m");
}
