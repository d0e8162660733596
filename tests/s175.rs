//! The S175 containership built from its 24 offsets sections (MSS, MIT) checked against its
//! published particulars.
//!
//! What we compare with, and why: the ITTC S175 is a standard benchmark hull, quoted with
//! Lpp 175 m, B 25.4 m, design draft 9.5 m, block coefficient C_B = 0.572 and, for the
//! published loading used with this hull (VCG 9.55 m, LCG 84.95 m from the AP), a metacentric
//! height of about 1.0 m and an even-keel float (LCG chosen over the LCB). Those are the
//! numbers a designer would check an import against. The tolerances reflect the hull
//! definition, not the engine: 24 stations joined by straight lines, and sides carried
//! vertically above z = 11 m, lose some volume against the faired hull the published C_B is
//! from (about 0.5 %).

use intact::hydrostatics::condition::{condition_upright, hull_model, resolve};
use intact::ship::load_ship;
use std::path::Path;

#[test]
fn s175_design_condition_matches_published_particulars() {
    let ship =
        load_ship(&Path::new(env!("CARGO_MANIFEST_DIR")).join("ships/s175/ship.toml")).unwrap();
    let hull = hull_model(&ship);
    let cond = ship.condition("design").unwrap();
    let rc = resolve(&ship, &hull, cond).unwrap();
    let (h, _) = condition_upright(&hull, cond, &rc).unwrap();
    let published_volume = 0.572 * 175.0 * 25.4 * 9.5;
    let rel = (h.volume_m3 - published_volume) / published_volume;
    assert!(
        rel.abs() < 0.012,
        "volume {} m³ vs C_B volume {published_volume} m³ ({:.2} %)",
        h.volume_m3,
        100.0 * rel
    );
    assert!((h.cb - 0.572).abs() < 0.007, "C_B {}", h.cb);
    // The published LCG floats her level: the free-trim solution has (almost) no trim.
    assert!(h.trim_m.abs() < 0.10, "trim {} m", h.trim_m);
    assert!((h.draft_m - 9.5).abs() < 0.02, "draft {}", h.draft_m);
    // GM about 1.0 m for KG 9.55 m.
    let gm = h.gmt_m.unwrap();
    assert!((gm - 1.0).abs() < 0.05, "GM {gm} m");
    // Midship section of a containership: C_M close to 0.97.
    assert!((h.cm - 0.97).abs() < 0.02, "C_M {}", h.cm);
}
