//! `check-hull --repair`: a box barge 100 × 20 × 10 m given with every defect a CFD or CAD
//! export leaves (a pinched vertex, zero-area faces, a small hole, duplicated and flipped
//! faces) is repaired to the exact analytic volume, every change listed with its place; the
//! written STL passes `check-hull` read back; a large hole is refused and nothing written.

mod common;

use common::{dtmb_ship, intact, json, stderr, stdout, temp_dir};
use intact::geometry::builder::MeshBuilder;
use intact::geometry::primitives::box_mesh;
use intact::geometry::{write_stl_ascii, Mesh};
use nalgebra::{Point3, Vector3};
use serde_json::Value;
use std::path::{Path, PathBuf};

const L: f64 = 100.0;
const B: f64 = 20.0;
const D: f64 = 10.0;
/// The pyramid standing on its apex at (25, 0, 10) on the deck: base triangle of area 2 m²
/// at z = 11, height 1 m, so (1/3)·2·1 m³.
const V_PYRAMID: f64 = 2.0 / 3.0;

fn boxm() -> Mesh {
    box_mesh(L, B, D, 4, 2, 2)
}

/// The box, and the pyramid touching its deck at one point (a pinched vertex).
fn box_with_pyramid() -> Mesh {
    let apex = Point3::new(25.0, 0.0, 10.0);
    let base = [
        Point3::new(24.0, -1.0, 11.0),
        Point3::new(26.0, -1.0, 11.0),
        Point3::new(25.0, 1.0, 11.0),
    ];
    let mut b = MeshBuilder::default();
    let m = boxm();
    let idx: Vec<u32> = m.vertices.iter().map(|&p| b.vertex(p)).collect();
    assert!(
        m.vertices.contains(&apex),
        "the apex is a vertex of the deck"
    );
    for t in &m.triangles {
        b.push_raw(t.map(|i| idx[i as usize]));
    }
    let centre = Point3::new(25.0, -1.0 / 3.0, 10.75);
    let (a, c) = (b.vertex(apex), base.map(|p| b.vertex(p)));
    for (p, q, r) in [
        (a, c[0], c[1]),
        (a, c[1], c[2]),
        (a, c[2], c[0]),
        (c[0], c[1], c[2]),
    ] {
        let mid = (b.point(p).coords + b.point(q).coords + b.point(r).coords) / 3.0;
        b.triangle_outward(p, q, r, mid - centre.coords);
    }
    b.finish()
}

/// The deck triangles of the box (z = D everywhere), by index.
fn deck(m: &Mesh) -> Vec<usize> {
    (0..m.triangles.len())
        .filter(|&t| m.corners(t).iter().all(|p| p.z == D))
        .collect()
}

/// A scratch ship reading `hull.stl` (written from `mesh`), particulars of the box.
fn ship_with(tag: &str, mesh: &Mesh) -> PathBuf {
    let dir = temp_dir(&format!("repair-{tag}"));
    let mut bytes = Vec::new();
    write_stl_ascii(mesh, tag, &mut bytes).unwrap();
    std::fs::write(dir.join("hull.stl"), bytes).unwrap();
    ship_reading(&dir, "hull.stl")
}

fn ship_reading(dir: &Path, mesh: &str) -> PathBuf {
    let text = format!(
        "name = \"box barge\"\n\n[hull]\nmesh = \"{mesh}\"\nunits = \"m\"\n\n[particulars]\n\
         lpp = 100.0\nbreadth = 20.0\ndepth = 10.0\nbilge_keel_area_m2 = 0.0\n\
         sharp_bilge = true\n\n[[condition]]\nname = \"design\"\ndraft = 5.0\nkg = 6.0\n\
         lcg = 50.0\n"
    );
    let path = dir.join(format!("ship-{}.toml", mesh.replace('.', "-")));
    std::fs::write(&path, text).unwrap();
    path
}

/// The box with every defect: a pinched vertex (the pyramid), a sliver at a T-junction and a
/// triangle with a repeated vertex, a missing triangle of a side, two duplicated faces (one
/// the same, one turned over) and one face turned over.
fn defective() -> Mesh {
    let mut m = box_with_pyramid();
    // T-junction on triangle 6: its edge q–r split at the midpoint k, and the sliver (q, r, k)
    let [p, q, r] = m.triangles[6];
    let k = m.vertices.len() as u32;
    m.vertices.push(nalgebra::center(
        &m.vertices[q as usize],
        &m.vertices[r as usize],
    ));
    m.triangles[6] = [p, q, k];
    m.triangles.push([p, k, r]);
    m.triangles.push([q, r, k]);
    let t = m.triangles[20];
    m.triangles.push([t[0], t[0], t[1]]);
    let (d1, d2) = (m.triangles[3], m.triangles[9]);
    m.triangles.push(d1);
    m.triangles.push([d2[0], d2[2], d2[1]]);
    m.triangles[11].swap(1, 2);
    m.triangles.remove(56); // a bottom triangle amidships
    m
}

/// `check-hull SHIP --repair --out OUT --json`, which must succeed.
fn repaired_json(ship: &Path, out: &Path) -> Value {
    let o = intact(&[
        "check-hull",
        ship.to_str().unwrap(),
        "--repair",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    json(&o)
}

fn arr<'a>(v: &'a Value, k: &str) -> &'a Vec<Value> {
    v[k].as_array()
        .unwrap_or_else(|| panic!("{k} is not a list: {v}"))
}

#[test]
fn every_defect_is_repaired_to_the_exact_volume_and_listed() {
    let exact = L * B * D + V_PYRAMID;
    let ship = ship_with("all", &defective());
    let s = ship.to_str().unwrap();
    // as given, the hull is refused
    let o = intact(&["check-hull", s]);
    assert_eq!(o.status.code(), Some(2), "{}", stdout(&o));
    assert!(stdout(&o).contains("REFUSED"));

    let out = ship.with_file_name("fixed.stl");
    let j = repaired_json(&ship, &out);
    let rep = &j["repair"];
    assert!(j["input_defect"].as_str().unwrap().contains("degenerate"));
    let count = |k: &str| arr(rep, k).len();
    assert_eq!(
        [
            count("welds"),
            count("degenerate"),
            count("duplicates"),
            count("holes"),
            count("pinches"),
            count("flips")
        ],
        [0, 2, 2, 1, 1, 1],
        "{rep:#}"
    );
    // every change says where it is
    let pinch = &arr(rep, "pinches")[0];
    assert_eq!(pinch["at"], serde_json::json!([25.0, 0.0, 10.0]));
    let hole = &arr(rep, "holes")[0];
    assert_eq!(
        (hole["edges"].as_u64(), hole["triangles_added"].as_u64()),
        (Some(3), Some(1))
    );
    assert_eq!(arr(hole, "boundary").len(), 3);
    let flipped = &arr(rep, "flips")[0];
    assert_eq!(arr(flipped, "triangles"), &vec![Value::from(11)]);
    let removed: Vec<&Value> = arr(rep, "duplicates")
        .iter()
        .flat_map(|d| arr(d, "removed"))
        .collect();
    let n = box_with_pyramid().triangles.len();
    // the copies were appended after the two T-junction triangles and the repeated-vertex one
    assert_eq!(removed, [&Value::from(n + 2), &Value::from(n + 3)]);
    assert!(arr(rep, "degenerate")
        .iter()
        .all(|d| d["corners"].as_array().unwrap().len() == 3));
    let after = rep["volume_after_m3"].as_f64().unwrap();
    assert!(((after - exact) / exact).abs() < 1e-9, "{after}");
    assert_eq!(j["written"], "fixed.stl");

    // the file read back passes check-hull with the exact volume
    let back = ship_reading(out.parent().unwrap(), "fixed.stl");
    let o = intact(&["check-hull", back.to_str().unwrap(), "--json"]);
    assert!(o.status.success(), "{}", stdout(&o));
    let v = json(&o)["report"]["volume_m3"].as_f64().unwrap();
    assert!(((v - exact) / exact).abs() < 1e-9, "{v}");
    // and floats at 5 m like the box it is: L·B·T (the pyramid is above the water)
    let o = intact(&[
        "hydrostatics",
        back.to_str().unwrap(),
        "--draft",
        "5",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v = json(&o)["volume_m3"].as_f64().unwrap();
    assert!((v / (L * B * 5.0) - 1.0).abs() < 1e-9, "{v}");
}

#[test]
fn the_text_lists_every_change_and_binary_stl_reads_back() {
    let ship = ship_with("text", &defective());
    let out = ship.with_file_name("fixed-binary.stl");
    let o = intact(&[
        "check-hull",
        ship.to_str().unwrap(),
        "--repair",
        "--out",
        out.to_str().unwrap(),
        "--binary",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    for want in [
        "input: REFUSED",
        "degenerate triangles removed: 2",
        "across its long edge split",
        "duplicate triangles removed: 2",
        "holes filled: 1",
        "pinched vertices split: 1",
        "surfaces re-oriented: 1",
        "(25.000000, 0.000000, 10.000000)",
        "REPAIRED",
        "(binary STL, metres)",
    ] {
        assert!(text.contains(want), "{want:?} missing:\n{text}");
    }
    let bytes = std::fs::read(&out).unwrap();
    let n = u32::from_le_bytes(bytes[80..84].try_into().unwrap()) as usize;
    assert_eq!(bytes.len(), 84 + 50 * n);
    let back = ship_reading(out.parent().unwrap(), "fixed-binary.stl");
    let o = intact(&["check-hull", back.to_str().unwrap(), "--json"]);
    assert!(o.status.success(), "{}", stdout(&o));
    let v = json(&o)["report"]["volume_m3"].as_f64().unwrap();
    // every coordinate is a small integer or half-integer, exact in f32
    let exact = L * B * D + V_PYRAMID;
    assert!(((v - exact) / exact).abs() < 1e-9, "{v}");
}

#[test]
fn a_large_hole_is_refused_and_nothing_is_written() {
    let mut m = boxm();
    let top = deck(&m);
    let mut k = 0;
    m.triangles.retain(|_| {
        k += 1;
        !top.contains(&(k - 1))
    });
    let ship = ship_with("large-hole", &m);
    let out = ship.with_file_name("fixed.stl");
    let args = |extra: &[&str]| {
        let mut a = vec![
            "check-hull",
            ship.to_str().unwrap(),
            "--repair",
            "--out",
            out.to_str().unwrap(),
        ];
        a.extend_from_slice(extra);
        intact(&a)
    };
    let o = args(&[]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("hull.stl: not repaired, nothing written")
            && e.contains("a hole of 12 edges (perimeter 240.0000 m")
            && e.contains("--max-hole-edges"),
        "{e}"
    );
    assert!(stdout(&o).is_empty());
    assert!(!out.exists());
    // with the limit raised to the deck's 12 edges, the deck is filled flat: L·B·D exactly
    let o = args(&["--max-hole-edges", "12", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let j = json(&o);
    let v = j["repair"]["volume_after_m3"].as_f64().unwrap();
    assert!((v / (L * B * D) - 1.0).abs() < 1e-9, "{v}");
    assert_eq!(arr(&j["repair"], "holes")[0]["edges"], 12);
    assert!(out.exists());
}

#[test]
fn a_sound_hull_needs_no_change_and_a_weld_is_reported_with_its_tolerance() {
    let mut m = boxm();
    // one corner given twice, 1 µm apart
    let v = m.triangles[0][0];
    let k = m.vertices.len() as u32;
    m.vertices
        .push(m.vertices[v as usize] + Vector3::new(0.0, 0.0, 1e-6));
    m.triangles[0][0] = k;
    let ship = ship_with("weld", &m);
    let s = ship.to_str().unwrap();
    let o = intact(&["check-hull", s, "--repair", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let j = json(&o);
    let tol = j["repair"]["weld_tolerance_m"].as_f64().unwrap();
    let diag = (L * L + B * B + D * D).sqrt();
    assert!((tol - 1e-6 * diag).abs() < 1e-12, "{tol}");
    assert_eq!(arr(&j["repair"], "welds").len(), 1);
    assert!(j["written"].is_null());
    // a tolerance below the gap: nothing welded, and the 1 µm slit left between the corner
    // and its copy encloses no area seen along its normal: refused, not filled
    let o = intact(&["check-hull", s, "--repair", "--weld-tolerance", "1e-7"]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("hole of 4 edges") && e.contains("cannot be filled flat"),
        "{e}"
    );
    // a sound hull: nothing to change
    let ship = ship_with("sound", &boxm());
    let o = intact(&["check-hull", ship.to_str().unwrap(), "--repair"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("no change needed"), "{}", stdout(&o));
    assert!(stdout(&o).contains("input: VALID"), "{}", stdout(&o));
}

#[test]
fn the_dtmb_5415_with_holes_duplicates_and_a_flip_is_repaired_to_its_own_volume() {
    let Some(ship) = dtmb_ship("repair-source") else {
        return;
    };
    let text = std::fs::read_to_string(&ship).unwrap();
    let stl = common::shared_data_dir().join("dtmb5415/dtmb5415.stl");
    let m = intact::geometry::read_mesh(&stl).unwrap();
    let exact = m.signed_volume();
    // five triangles far apart removed (no two share a corner: five holes of 3 edges), one
    // face given twice the same way and one turned over, one face flipped
    let gone = [100, 900, 1700, 2500, 3300];
    for (i, &a) in gone.iter().enumerate() {
        for &b in &gone[i + 1..] {
            assert!(m.triangles[a].iter().all(|v| !m.triangles[b].contains(v)));
        }
    }
    let mut d = m.clone();
    let (t1, t2) = (d.triangles[50], d.triangles[2000]);
    d.triangles.push(t1);
    d.triangles.push([t2[0], t2[2], t2[1]]);
    d.triangles[1234].swap(1, 2);
    for &t in gone.iter().rev() {
        d.triangles.remove(t);
    }
    let dir = ship.parent().unwrap();
    let mut bytes = Vec::new();
    write_stl_ascii(&d, "dtmb-defective", &mut bytes).unwrap();
    std::fs::write(dir.join("hull.stl"), bytes).unwrap();
    let text = text.replacen(
        &format!("{:?}", stl.display().to_string()),
        "\"hull.stl\"",
        1,
    );
    assert!(text.contains("mesh = \"hull.stl\""), "{text}");
    std::fs::write(&ship, text).unwrap();
    let out = dir.join("fixed.stl");
    let j = repaired_json(&ship, &out);
    let rep = &j["repair"];
    let holes = arr(rep, "holes");
    assert_eq!(holes.len(), 5);
    assert!(holes
        .iter()
        .all(|h| h["edges"] == 3 && h["triangles_added"] == 1));
    assert_eq!(arr(rep, "duplicates").len(), 2);
    assert_eq!(arr(rep, "flips").len(), 1);
    assert_eq!(arr(&arr(rep, "flips")[0], "triangles").len(), 1);
    assert_eq!(arr(rep, "welds").len() + arr(rep, "pinches").len(), 0);
    let after = rep["volume_after_m3"].as_f64().unwrap();
    assert!(((after - exact) / exact).abs() < 1e-9, "{after} vs {exact}");
    // the repaired file reads back valid, with the original mesh's volume
    let back = ship.with_file_name("back.toml");
    std::fs::write(
        &back,
        std::fs::read_to_string(&ship).unwrap().replacen(
            "mesh = \"hull.stl\"",
            "mesh = \"fixed.stl\"",
            1,
        ),
    )
    .unwrap();
    let o = intact(&["check-hull", back.to_str().unwrap(), "--json"]);
    assert!(o.status.success(), "{}", stdout(&o));
    let v = json(&o)["report"]["volume_m3"].as_f64().unwrap();
    assert!(((v - exact) / exact).abs() < 1e-9, "{v} vs {exact}");
}
