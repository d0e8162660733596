//! Windage from geometry through the CLI: the box barge without typed A and Z, with a box
//! deckhouse mesh, against the hand-computed silhouette at the two conditions' drafts.

mod common;

use common::{intact, json, num, sample_copy};
use std::process::Command;

/// ASCII STL of the closed box [lo, hi], outward facets.
fn cuboid_stl(lo: [f64; 3], hi: [f64; 3]) -> String {
    let c = |i: usize| [0, 1, 2].map(|k| if i >> k & 1 == 0 { lo[k] } else { hi[k] });
    let centre = [0, 1, 2].map(|k| 0.5 * (lo[k] + hi[k]));
    let faces = [
        [0, 1, 3, 2],
        [4, 5, 7, 6],
        [0, 1, 5, 4],
        [2, 3, 7, 6],
        [0, 2, 6, 4],
        [1, 3, 7, 5],
    ];
    let mut s = String::from("solid house\n");
    for f in faces {
        for t in [[f[0], f[1], f[2]], [f[0], f[2], f[3]]] {
            let [a, mut p, mut q] = t.map(c);
            let (u, v) = (
                [0, 1, 2].map(|k| p[k] - a[k]),
                [0, 1, 2].map(|k| q[k] - a[k]),
            );
            let n = [
                u[1] * v[2] - u[2] * v[1],
                u[2] * v[0] - u[0] * v[2],
                u[0] * v[1] - u[1] * v[0],
            ];
            if (0..3).map(|k| n[k] * (a[k] - centre[k])).sum::<f64>() < 0.0 {
                std::mem::swap(&mut p, &mut q);
            }
            s += "facet normal 0 0 0\nouter loop\n";
            for w in [a, p, q] {
                s += &format!("vertex {} {} {}\n", w[0], w[1], w[2]);
            }
            s += "endloop\nendfacet\n";
        }
    }
    s + "endsolid house\n"
}

#[test]
fn assess_and_report_use_the_silhouette_of_hull_and_deckhouse() {
    let ship = sample_copy("box-barge", "windage-meshes", |t| {
        let kept: String = t
            .lines()
            .filter(|l| !l.starts_with("windage_"))
            .map(|l| format!("{l}\n"))
            .collect();
        kept + "\n[[superstructure]]\nmesh = \"house.stl\"\n"
    });
    // Deckhouse x 10…30, y ±5, z 8…20: 2 m of it below the deck, inside the hull's side.
    let house = cuboid_stl([10.0, -5.0, 8.0], [30.0, 5.0, 20.0]);
    std::fs::write(ship.with_file_name("house.stl"), house).unwrap();
    let o = intact(&["assess", ship.to_str().unwrap(), "--json"]);
    let v = json(&o);
    // The deckhouse is an input file like the hull: named relative to the ship file, with
    // the SHA-256 of its bytes.
    let house_sha256: String = {
        use sha2::Digest;
        let bytes = std::fs::read(ship.with_file_name("house.stl")).unwrap();
        sha2::Sha256::digest(&bytes)
            .iter()
            .map(|b| format!("{b:02x}"))
            .collect()
    };
    let input = v["inputs"]
        .as_array()
        .unwrap()
        .iter()
        .find(|f| f["role"] == "superstructure geometry")
        .unwrap_or_else(|| panic!("no superstructure in the inputs: {}", v["inputs"]));
    assert_eq!(input["path"], "house.stl", "{input}");
    assert_eq!(input["sha256"], house_sha256.as_str(), "{input}");
    // design floats at 5 m, light at 3 m, even keel: A = 100 (10 − T) + 20 · 10, centroid
    // ((10 − T)² · 50 + 200 (15 − T)) / A above the waterline, lever Z to half the draft.
    for (name, t) in [("design", 5.0), ("light", 3.0)] {
        let c = v["conditions"]
            .as_array()
            .unwrap()
            .iter()
            .find(|c| c["name"] == name)
            .unwrap();
        let side = 100.0 * (10.0 - t);
        let a = side + 200.0;
        let h = (side * (10.0 - t) / 2.0 + 200.0 * (15.0 - t)) / a;
        let w = &c["windage"];
        assert_eq!(w["source"], "meshes", "{w}");
        assert!((num(w, "area_m2") - a).abs() < 1e-9, "{name}: {w}");
        assert!(
            (num(w, "centroid_above_wl_m") - h).abs() < 1e-9,
            "{name}: {w}"
        );
        let d = &c["criteria"]
            .as_array()
            .unwrap()
            .iter()
            .find(|k| k["kind"] == "weather")
            .unwrap()["details"];
        assert!(
            (num(d, "lever_z_m") - (h + t / 2.0)).abs() < 1e-9,
            "{name}: {d}"
        );
        assert_eq!(
            d["windage_source"], "computed from the hull and superstructure meshes",
            "{d}"
        );
    }
    let html = ship.with_file_name("report.html");
    let o = Command::new(env!("CARGO_BIN_EXE_intact"))
        .args(["report", ship.to_str().unwrap(), "--condition", "design"])
        .args(["--kg-drafts", "4:6:1", "--out"])
        .arg(&html)
        .output()
        .unwrap();
    assert!(matches!(o.status.code(), Some(0 | 1)), "{o:?}");
    let text = std::fs::read_to_string(&html).unwrap();
    assert!(
        text.contains("A and its centroid: computed from the hull and superstructure meshes"),
        "the weather inputs do not say where A came from"
    );
}
