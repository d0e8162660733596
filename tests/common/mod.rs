//! Helpers shared by the integration tests: the sample ships and the `intact` binary.
#![allow(dead_code)]

pub mod demo;

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// `ships/NAME/ship.toml`.
pub fn ship(name: &str) -> PathBuf {
    root().join("ships").join(name).join("ship.toml")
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

/// `o` after asserting that it exited with `code` (standard error in the message).
pub fn exited(o: Output, code: i32) -> Output {
    assert_eq!(o.status.code(), Some(code), "stderr: {}", stderr(&o));
    o
}

/// `intact paramroll SHIP --condition design` in JSON and in text: the exit code (0 or 1,
/// never 2, the same for both), the JSON and the text.
pub fn paramroll_json(ship: &Path) -> (i32, Value, String) {
    let s = ship.to_str().unwrap();
    let o = intact(&["paramroll", s, "--condition", "design", "--json"]);
    let code = o.status.code().unwrap();
    assert!(code == 0 || code == 1, "exit {code}: {}", stderr(&o));
    let t = intact(&["paramroll", s, "--condition", "design"]);
    assert_eq!(t.status.code(), Some(code));
    (code, json(&o), stdout(&t))
}

/// `intact roll3dof SHIP --condition design` at 8 kn in head seas of λ = Lpp and H = 5.25 m
/// (0.03·L of the S175) over `periods` encounter periods, as JSON (exit 0 asserted).
pub fn roll3dof_json(ship: &Path, periods: &str) -> Value {
    let args = [
        "roll3dof",
        ship.to_str().unwrap(),
        "--condition",
        "design",
        "--speed",
        "8",
        "--heading",
        "head",
        "--wave-height",
        "5.25",
        "--periods",
        periods,
        "--json",
    ];
    json(&exited(intact(&args), 0))
}

/// The GZ curve of the first condition of `path` from 0° to 90° in 1° steps, free or fixed
/// trim, by the library.
pub fn first_condition_curve(path: &Path, free_trim: bool) -> intact::hydrostatics::gz::GzResult {
    use intact::hydrostatics::condition::{condition_gz, hull_model, resolve};
    let s = intact::ship::load_ship(path).unwrap();
    let hull = hull_model(&s);
    let c = s.conditions[0].clone();
    let rc = resolve(&s, &hull, &c).unwrap();
    let heels: Vec<f64> = (0..=90).map(f64::from).collect();
    condition_gz(&hull, &c, &rc, &heels, free_trim)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .0
}

/// A number under key `k`.
pub fn num(v: &Value, k: &str) -> f64 {
    v.get(k)
        .and_then(Value::as_f64)
        .unwrap_or_else(|| panic!("{k} missing in {v}"))
}

/// The project folder.
pub fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// A scratch folder `intact-TAG-PID` in the system's temporary folder (created).
pub fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("intact-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A word `nan`, `inf` or `infinity` (any case) in `text`: a number that was not computed.
pub fn non_finite_word(text: &str) -> Option<String> {
    text.split(|c: char| !(c.is_alphanumeric() || c == '_'))
        .map(str::to_lowercase)
        .find(|w| matches!(w.as_str(), "nan" | "inf" | "infinity"))
}

/// A copy of the sample `ships/SAMPLE/ship.toml` with its hull path (`mesh` or `offsets`)
/// made absolute and `edit` applied, as `ship.toml` in `temp_dir(tag)`.
pub fn sample_copy(sample: &str, tag: &str, edit: impl FnOnce(String) -> String) -> PathBuf {
    let src = ship(sample);
    let text = std::fs::read_to_string(&src).unwrap();
    let mut out = String::new();
    for line in text.lines() {
        let l = line.trim_start();
        let hull = ["mesh", "offsets"]
            .into_iter()
            .find_map(|k| l.strip_prefix(&format!("{k} = \"")).map(|r| (k, r)));
        match hull {
            Some((key, r)) => {
                let file = &r[..r.find('"').unwrap()];
                let abs = src.with_file_name(file).display().to_string();
                out.push_str(&format!("{key} = {abs:?}{}\n", &r[file.len() + 1..]));
            }
            None => {
                out.push_str(line);
                out.push('\n');
            }
        }
    }
    let path = temp_dir(tag).join("ship.toml");
    write_whole(&path, &edit(out));
    path
}

/// Writes `text` to `path` through a temporary file and a rename, so a test running at the
/// same time reads the old file or the new one, never half of one.
pub fn write_whole(path: &Path, text: &str) {
    let tmp = path.with_extension(format!("part-{:?}", std::thread::current().id()));
    std::fs::write(&tmp, text).unwrap();
    std::fs::rename(&tmp, path).unwrap();
}

/// The box barge with its design KG (6.0 m) replaced: 9.5 m lolls, 13 m capsizes upright.
pub fn box_with_kg(kg: f64, tag: &str) -> PathBuf {
    sample_copy("box-barge", tag, |t| {
        let text = t.replacen("kg = 6.0", &format!("kg = {kg}"), 1);
        assert!(
            text.contains(&format!("kg = {kg}")),
            "the design KG line moved"
        );
        text
    })
}

/// The shared reference data folder: `INTACT_SHARED_DATA`, else `../shared/data` beside the
/// project (it may be missing).
pub fn shared_data_dir() -> PathBuf {
    std::env::var_os("INTACT_SHARED_DATA")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("../shared/data"))
}

/// The shared reference data ([`shared_data_dir`]), or `None` with a message when it is
/// missing (the caller skips).
pub fn shared_data() -> Option<PathBuf> {
    let dir = shared_data_dir();
    if dir.is_dir() {
        Some(dir)
    } else {
        eprintln!("skipped: no reference data at {}", dir.display());
        None
    }
}

/// `[particulars]` lines of a DTMB 5415 without bilge keels.
pub const DTMB_NO_BILGE_KEELS: &str = "bilge_keel_area_m2 = 0.0";
/// `[particulars]` lines of a DTMB 5415 with bilge keels ASSUMED 2 × 34 m × 0.6 m.
pub const DTMB_BILGE_KEELS_ASSUMED: &str =
    "bilge_keel_area_m2 = 40.8\nbilge_keel_length_m = 34.0\nbilge_keel_breadth_m = 0.6";
/// Condition lines of a DTMB 5415 windage ASSUMED at the 6.15 m draft: hull side
/// 142 m × 6.3 m of freeboard and the superstructure, about 1500 m², centroid 6 m above the WL.
pub const DTMB_WINDAGE_ASSUMED: &str =
    "windage_area_m2 = 1500.0\nwindage_centroid_above_wl_m = 6.0";

/// A ship file for the DTMB 5415 mesh of the shared data (published particulars: Lpp 142 m,
/// B(WL) 19.06 m, depth 12.47 m, T 6.15 m, KG 7.55 m, 30 kn; LCG at the even-keel LCB at
/// 6.15 m, 70.28 m), no bilge keels, written to a fresh temporary folder; `None` (skip)
/// without the shared data. The mesh itself is never copied.
pub fn dtmb_ship(tag: &str) -> Option<PathBuf> {
    dtmb_ship_with(tag, 7.55, DTMB_NO_BILGE_KEELS, "")
}

/// [`dtmb_ship`] with KG `kg_m`, the bilge-keel lines `particulars` of `[particulars]` and
/// `condition` lines added to the design condition.
pub fn dtmb_ship_with(tag: &str, kg_m: f64, particulars: &str, condition: &str) -> Option<PathBuf> {
    let stl = shared_data()?.join("dtmb5415/dtmb5415.stl");
    if !stl.is_file() {
        eprintln!("skipped: {} not found", stl.display());
        return None;
    }
    let path = temp_dir(&format!("dtmb-{tag}")).join("ship.toml");
    write_whole(
        &path,
        &format!(
            r#"name = "DTMB 5415"
[hull]
mesh = {:?}
units = "m"
[particulars]
lpp = 142.0
breadth = 19.06
depth = 12.47
sharp_bilge = false
service_speed_kn = 30
{particulars}
[[condition]]
name = "design"
draft = 6.15
kg = {kg_m}
lcg = 70.28
{condition}
"#,
            stl.display().to_string()
        ),
    );
    Some(path)
}

/// The immersed rectangle B × D of a box section heeled by φ (starboard down for φ > 0),
/// cut at the level that immerses `area_m2`: its centroid (y, z) in earth axes with the
/// origin at the keel centre, found by bisection on the clipped polygon's area. An
/// independent 2-D reference for box GZ and KN at any heel.
pub fn box_section_centroid(b: f64, d: f64, area_m2: f64, phi_rad: f64) -> (f64, f64) {
    let h = 0.5 * b;
    clipped_centroid(&[(-h, 0.0), (h, 0.0), (h, d), (-h, d)], phi_rad, area_m2)
}

/// A polygon (y, z) heeled by φ (starboard down for φ > 0) into earth axes, cut at the
/// horizontal level that keeps `area_m2` below it: the centroid (y, z) of what is below.
pub fn clipped_centroid(poly: &[(f64, f64)], phi: f64, area_m2: f64) -> (f64, f64) {
    let (s, c) = phi.sin_cos();
    let rot: Vec<(f64, f64)> = poly
        .iter()
        .map(|&(y, z)| (c * y - s * z, s * y + c * z))
        .collect();
    let below = |level: f64| -> (f64, f64, f64) {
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
    let lo0 = rot.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
    let hi0 = rot.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
    let (mut lo, mut hi) = (lo0, hi0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if below(mid).0 < area_m2 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let (_, y, z) = below(0.5 * (lo + hi));
    (y, z)
}

/// GZ of a box section with G on the centreline at height `kg` (2-D reference).
pub fn box_section_gz(b: f64, d: f64, area_m2: f64, kg: f64, phi_rad: f64) -> f64 {
    let (yb, _) = box_section_centroid(b, d, area_m2, phi_rad);
    -phi_rad.sin() * kg - yb
}
