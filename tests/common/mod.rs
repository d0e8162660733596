//! Helpers shared by the integration tests: the sample ships and the `intact` binary.
#![allow(dead_code)]

use serde_json::Value;
use std::path::PathBuf;
use std::process::{Command, Output};

/// `ships/NAME/ship.toml`.
pub fn ship(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("ships")
        .join(name)
        .join("ship.toml")
}

/// Runs the `intact` binary from the project folder (relative paths are the project's).
pub fn intact(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_intact"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("runs")
}

/// Standard output as text.
pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// Standard error as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Standard output parsed as JSON (panics with both streams otherwise).
pub fn json(o: &Output) -> Value {
    serde_json::from_slice(&o.stdout).unwrap_or_else(|e| {
        panic!(
            "not JSON ({e}): {}\nstderr: {}",
            String::from_utf8_lossy(&o.stdout),
            String::from_utf8_lossy(&o.stderr)
        )
    })
}

/// A number under key `k`.
pub fn num(v: &Value, k: &str) -> f64 {
    v.get(k)
        .and_then(Value::as_f64)
        .unwrap_or_else(|| panic!("{k} missing in {v}"))
}

/// The shared reference data (`../shared/data` beside the project, or the folder named by
/// `INTACT_SHARED_DATA`), or `None` with a message when it is missing (the caller skips).
pub fn shared_data() -> Option<PathBuf> {
    let dir = std::env::var_os("INTACT_SHARED_DATA")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/data"));
    if dir.is_dir() {
        Some(dir)
    } else {
        eprintln!("skipped: no reference data at {}", dir.display());
        None
    }
}

/// A ship file for the DTMB 5415 mesh of the shared data (published particulars: Lpp 142 m,
/// B(WL) 19.06 m, depth 12.47 m, T 6.15 m, KG 7.55 m, 30 kn), written to a fresh temporary
/// folder; `None` (skip) without the shared data. The mesh itself is never copied.
pub fn dtmb_ship(tag: &str) -> Option<PathBuf> {
    let stl = shared_data()?.join("dtmb5415/dtmb5415.stl");
    if !stl.is_file() {
        eprintln!("skipped: {} not found", stl.display());
        return None;
    }
    let dir = std::env::temp_dir().join(format!("intact-dtmb-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("ship.toml");
    std::fs::write(
        &path,
        format!(
            r#"name = "DTMB 5415"
[hull]
mesh = "{}"
units = "m"
[particulars]
lpp = 142.0
breadth = 19.06
depth = 12.47
bilge_keel_area_m2 = 0.0
sharp_bilge = false
service_speed_kn = 30
[[condition]]
name = "design"
draft = 6.15
kg = 7.55
lcg = 70.28
"#,
            stl.display()
        ),
    )
    .unwrap();
    Some(path)
}

/// The immersed rectangle B × D of a box section heeled by φ (starboard down for φ > 0),
/// cut at the level that immerses `area_m2`: its centroid (y, z) in earth axes with the
/// origin at the keel centre, found by bisection on the clipped polygon's area. An
/// independent 2-D reference for box GZ and KN at any heel.
pub fn box_section_centroid(b: f64, d: f64, area_m2: f64, phi_rad: f64) -> (f64, f64) {
    let h = 0.5 * b;
    let rect = [(-h, 0.0), (h, 0.0), (h, d), (-h, d)];
    let (s, c) = phi_rad.sin_cos();
    let rot: Vec<(f64, f64)> = rect
        .iter()
        .map(|&(y, z)| (c * y - s * z, s * y + c * z))
        .collect();
    let clip = |level: f64| -> (f64, f64, f64) {
        let mut out = Vec::new();
        for k in 0..rot.len() {
            let (p, q) = (rot[k], rot[(k + 1) % rot.len()]);
            if p.1 < level {
                out.push(p);
            }
            if (p.1 < level) != (q.1 < level) {
                let t = (level - p.1) / (q.1 - p.1);
                out.push((p.0 + t * (q.0 - p.0), level));
            }
        }
        let (mut a, mut my, mut mz) = (0.0, 0.0, 0.0);
        for k in 0..out.len() {
            let (p, q) = (out[k], out[(k + 1) % out.len()]);
            let cr = p.0 * q.1 - q.0 * p.1;
            a += 0.5 * cr;
            my += cr * (p.0 + q.0) / 6.0;
            mz += cr * (p.1 + q.1) / 6.0;
        }
        (a, my / a, mz / a)
    };
    let (mut lo, mut hi) = (-2.0 * (b + d), 2.0 * (b + d));
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if clip(mid).0 < area_m2 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let (_, y, z) = clip(0.5 * (lo + hi));
    (y, z)
}

/// GZ of a box section with G on the centreline at height `kg` (2-D reference).
pub fn box_section_gz(b: f64, d: f64, area_m2: f64, kg: f64, phi_rad: f64) -> f64 {
    let (yb, _) = box_section_centroid(b, d, area_m2, phi_rad);
    -phi_rad.sin() * kg - yb
}
