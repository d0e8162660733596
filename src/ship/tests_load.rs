//! Tests of `load_ship`: hull path resolution, unit scaling, hull-dependent checks.

use super::*;
use nalgebra::{Point3, Vector3};
use std::path::{Path, PathBuf};

/// A fresh folder for one test.
fn scratch(test: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("intact-ship-{}-{test}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// ASCII STL of the closed box [0, l] × [−b/2, b/2] × [0, d], outward facets.
fn box_stl(l: f64, b: f64, d: f64) -> String {
    cuboid_stl([0.0, -b / 2.0, 0.0], [l, b / 2.0, d])
}

/// ASCII STL of the closed box [lo, hi], outward facets.
fn cuboid_stl(lo: [f64; 3], hi: [f64; 3]) -> String {
    let c = |i: usize| {
        Point3::new(
            if i & 1 == 0 { lo[0] } else { hi[0] },
            if i & 2 == 0 { lo[1] } else { hi[1] },
            if i & 4 == 0 { lo[2] } else { hi[2] },
        )
    };
    // Each face as 4 corner indices around its edge.
    let faces = [
        [0, 1, 3, 2],
        [4, 5, 7, 6],
        [0, 1, 5, 4],
        [2, 3, 7, 6],
        [0, 2, 6, 4],
        [1, 3, 7, 5],
    ];
    let centre = Point3::from([0, 1, 2].map(|k| 0.5 * (lo[k] + hi[k])));
    let mut s = String::from("solid box\n");
    for f in faces {
        for t in [[f[0], f[1], f[2]], [f[0], f[2], f[3]]] {
            let [a, mut p, mut q] = t.map(c);
            let n: Vector3<f64> = (p - a).cross(&(q - a));
            if n.dot(&(a - centre)) < 0.0 {
                std::mem::swap(&mut p, &mut q);
            }
            s += "facet normal 0 0 0\nouter loop\n";
            for v in [a, p, q] {
                s += &format!("vertex {} {} {}\n", v.x, v.y, v.z);
            }
            s += "endloop\nendfacet\n";
        }
    }
    s + "endsolid box\n"
}

fn sample_text() -> String {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("ships/box-barge/ship.toml");
    std::fs::read_to_string(p).unwrap()
}

#[test]
fn loads_box_barge_and_resolves_hull_path() {
    let dir = scratch("box");
    std::fs::write(dir.join("box.stl"), box_stl(100.0, 20.0, 10.0)).unwrap();
    let path = dir.join("ship.toml");
    std::fs::write(&path, sample_text()).unwrap();
    let ship = load_ship(&path).unwrap();
    assert_eq!(
        ship.hull.source,
        HullSource::Stl {
            path: dir.join("box.stl")
        }
    );
    let b = ship.hull.mesh.bounds().unwrap();
    assert_eq!(
        (b.min, b.max),
        (Point3::new(0.0, -10.0, 0.0), Point3::new(100.0, 10.0, 10.0))
    );
    assert!((ship.hull.mesh.signed_volume() - 20_000.0).abs() < 1e-6);
    assert_eq!(ship.deck_edge.len(), 2);
    let light = ship.condition("light").unwrap();
    assert_eq!(light.kg_m, 4.5);
    // Given values are used as they stand (no profile in this file).
    let w = ship.windage_at(light, 3.0, 3.0).unwrap();
    assert_eq!(
        (w.windage.area_m2, w.windage.centroid_above_wl_m),
        (700.0, 3.5)
    );
    assert_eq!(w.source, super::windage::WindageSource::Given);
    let e = ship.condition("heavy").unwrap_err().to_string();
    assert!(e.contains("'design', 'light'"), "{e}");
}

#[test]
fn millimetre_stl_is_scaled_to_metres() {
    let dir = scratch("mm");
    std::fs::write(dir.join("box.stl"), box_stl(100_000.0, 20_000.0, 10_000.0)).unwrap();
    let path = dir.join("ship.toml");
    std::fs::write(
        &path,
        sample_text().replace("units = \"m\"", "units = \"mm\""),
    )
    .unwrap();
    let ship = load_ship(&path).unwrap();
    let size = ship.hull.mesh.bounds().unwrap().size();
    assert!((size - Vector3::new(100.0, 20.0, 10.0)).norm() < 1e-9);
}

#[test]
fn missing_hull_file_names_resolved_path() {
    let dir = scratch("missing");
    let path = dir.join("ship.toml");
    std::fs::write(&path, sample_text()).unwrap();
    let err = load_ship(&path).unwrap_err();
    let ShipError::HullNotFound { hull_path, .. } = &err else {
        panic!("{err:?}")
    };
    assert_eq!(hull_path, &dir.join("box.stl"));
    assert!(err
        .to_string()
        .contains(&dir.join("box.stl").display().to_string()));
}

#[test]
fn missing_ship_file_is_a_read_error() {
    let err = load_ship(Path::new("/nonexistent/ship.toml")).unwrap_err();
    assert!(matches!(err, ShipError::Read { .. }), "{err:?}");
}

#[test]
fn displacement_beyond_whole_hull_is_refused() {
    let dir = scratch("sink");
    std::fs::write(dir.join("box.stl"), box_stl(100.0, 20.0, 10.0)).unwrap();
    let path = dir.join("ship.toml");
    // Whole box: 1.025 · 20 000 m³ = 20 500 t; the file's ρ·L·B·D warning fires too.
    let text = sample_text().replace("displacement = 10250.0", "displacement = 20600.0");
    std::fs::write(&path, text).unwrap();
    let err = load_ship(&path).unwrap_err();
    let ShipError::Invalid { key, condition, .. } = &err else {
        panic!("{err:?}")
    };
    assert_eq!(
        (key.as_str(), condition.as_deref()),
        ("condition.displacement", Some("design"))
    );
}

/// Every sample ship in `ships/` loads with its real hull file and validates.
#[test]
fn every_sample_ship_loads() {
    for name in ["box-barge", "s175", "wigley"] {
        let p = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("ships/{name}/ship.toml"));
        let ship = load_ship(&p).unwrap_or_else(|e| panic!("{e}"));
        let size = ship.hull.mesh.bounds().unwrap().size();
        let pt = &ship.particulars;
        assert!(
            (size.y - pt.breadth_m).abs() < 0.02 * pt.breadth_m,
            "{name}: breadth {size}"
        );
    }
}

/// The box barge without typed windage, with a deckhouse x 10…30 m, y ±5 m, z 8…20 m given
/// in millimetres (sunk 2 m into the deck, so its projection overlaps the hull's side).
fn with_deckhouse(dir: &Path) -> PathBuf {
    std::fs::write(dir.join("box.stl"), box_stl(100.0, 20.0, 10.0)).unwrap();
    let house = cuboid_stl([10_000.0, -5_000.0, 8_000.0], [30_000.0, 5_000.0, 20_000.0]);
    std::fs::write(dir.join("house.stl"), house).unwrap();
    let text: String = sample_text()
        .lines()
        .filter(|l| !l.starts_with("windage_"))
        .map(|l| format!("{l}\n"))
        .collect();
    let path = dir.join("ship.toml");
    let text = text + "\n[[superstructure]]\nmesh = \"house.stl\"\nunits = \"mm\"\n";
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn windage_from_a_box_superstructure_at_two_drafts() {
    let dir = scratch("deckhouse");
    let ship = load_ship(&with_deckhouse(&dir)).unwrap();
    let light = ship.condition("light").unwrap();
    // Union of the side 100 × (10 − T) (centroid (10 − T)/2 above the WL) and the house
    // above the deck, 20 × 10 (centroid 15 − T); the 2 m of house below the deck count once.
    for t in [3.0, 5.0] {
        let w = ship.windage_at(light, t, t).unwrap();
        let side = 100.0 * (10.0 - t);
        let a = side + 200.0;
        let z = (side * (10.0 - t) / 2.0 + 200.0 * (15.0 - t)) / a;
        assert!((w.windage.area_m2 - a).abs() < 1e-9, "{t}: {w:?}");
        assert!(
            (w.windage.centroid_above_wl_m - z).abs() < 1e-12,
            "{t}: {w:?}"
        );
        assert_eq!(w.source, super::windage::WindageSource::Meshes);
    }
    // T = 3 m: A = 900 m², Z = (700 · 3.5 + 200 · 12)/900 = 4850/900 m.
    let w = ship.windage_at(light, 3.0, 3.0).unwrap().windage;
    assert!(
        (w.area_m2 - 900.0).abs() < 1e-9 && (w.centroid_above_wl_m - 4850.0 / 900.0).abs() < 1e-12
    );
}

#[test]
fn superstructure_errors_name_the_file() {
    let dir = scratch("deckhouse-bad");
    let path = with_deckhouse(&dir);
    let text = std::fs::read_to_string(&path).unwrap();
    // both a profile and meshes
    let both = text.clone() + "\n[windage]\nprofile = [[0.0, 0.0], [100.0, 0.0], [100.0, 20.0]]\n";
    std::fs::write(&path, both).unwrap();
    let e = load_ship(&path).unwrap_err().to_string();
    assert!(
        e.contains("not both") && e.contains("superstructure.mesh"),
        "{e}"
    );
    // a missing file, an open mesh, a bad unit
    std::fs::write(&path, text.replace("house.stl", "none.stl")).unwrap();
    let e = load_ship(&path).unwrap_err().to_string();
    assert!(e.contains("none.stl"), "{e}");
    let open: String = cuboid_stl([10.0, -5.0, 8.0], [30.0, 5.0, 20.0])
        .split("facet normal")
        .take(12)
        .collect::<Vec<_>>()
        .join("facet normal")
        + "endsolid box\n";
    std::fs::write(dir.join("house.stl"), open).unwrap();
    std::fs::write(&path, text.replace("\"mm\"", "\"m\"")).unwrap();
    let e = load_ship(&path).unwrap_err().to_string();
    assert!(e.contains("house.stl") && e.contains("open"), "{e}");
    std::fs::write(&path, text.replace("\"mm\"", "\"yd\"")).unwrap();
    let e = load_ship(&path).unwrap_err().to_string();
    assert!(e.contains("superstructure.units"), "{e}");
}
