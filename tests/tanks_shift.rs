//! The liquid's shift (`free_surface = "shift"`) against independent references: a box barge
//! with a slack rectangular tank off the centreline, its GZ by a 2-D clip of the hull section
//! and of the liquid written here; the free-surface moment of the rectangle, ρ·μ·l·b³/12; the
//! `fsm` curve as the shift's small-angle limit (their difference is the wall-sided
//! −ΣFSM/Δ·½·tan²φ·sin φ, second order in φ relative to the lever); a mesh tank and the same
//! box tank giving one curve.

mod common;

use common::*;
use intact::geometry::primitives::box_mesh;
use intact::geometry::write_stl_ascii;
use intact::hydrostatics::condition::{condition_gz, hull_model, resolve};
use intact::hydrostatics::gz::GzResult;
use intact::hydrostatics::tanks::{load_ship, parts_table, tank_models};
use nalgebra::Vector3;
use std::path::{Path, PathBuf};

const L: f64 = 100.0;
const B: f64 = 20.0;
const D: f64 = 10.0;
const RHO_SEA: f64 = 1.025;
const DISPLACEMENT_T: f64 = 10_250.0; // draft 5 m
                                      // The tank: x 40 … 60 (about midship, so nothing trims), y 1 … 9, z 0.5 … 4.5.
const TL: f64 = 20.0;
const TB: f64 = 8.0;
const TY: (f64, f64) = (1.0, 9.0);
const TZ: (f64, f64) = (0.5, 4.5);
const MU: f64 = 0.98;
const RHO_TANK: f64 = 1.025;
const SOUNDING: f64 = 2.0;
const KG_LIGHT: f64 = 6.5;

fn liquid_t() -> f64 {
    RHO_TANK * MU * TL * TB * SOUNDING
}

/// The lightship that makes Δ = 10 250 t with G on the centreline.
fn light() -> (f64, f64) {
    let m = DISPLACEMENT_T - liquid_t();
    let tcg = -liquid_t() * 0.5 * (TY.0 + TY.1) / m;
    (m, tcg)
}

fn barge(dir: &Path, tank: &str, mode: &str) -> PathBuf {
    let (m, tcg) = light();
    let hull = root().join("ships/box-barge/box.stl");
    let text = format!(
        "name = \"barge with a slack tank\"\n[hull]\nmesh = {:?}\nunits = \"m\"\n\
         [particulars]\nlpp = 100.0\nbreadth = 20.0\ndepth = 10.0\nbilge_keel_area_m2 = 0.0\n\
         sharp_bilge = true\n[deck_edge]\npoints = [[0.0, 10.0, 10.0], [100.0, 10.0, 10.0]]\n\
         [lightship]\nmass_t = {m:?}\nlcg = 50.0\nvcg = {KG_LIGHT:?}\ntcg = {tcg:?}\n\
         [[tank]]\nname = \"T\"\n{tank}\npermeability = {MU:?}\ndensity = {RHO_TANK:?}\n\
         [[condition]]\nname = \"slack\"\ntanks = [{{ name = \"T\", sounding_m = {SOUNDING:?} }}]\n\
         free_surface = \"{mode}\"\n",
        hull.display().to_string()
    );
    let p = dir.join(format!("{mode}.toml"));
    write_whole(&p, &text);
    p
}

const BOX: &str = "box = { x = [40.0, 60.0], y = [1.0, 9.0], z = [0.5, 4.5] }";

fn curve(ship: &Path, heels: &[f64]) -> GzResult {
    let ship = load_ship(ship).unwrap();
    let hull = hull_model(&ship);
    let cond = ship.condition("slack").unwrap();
    let rc = resolve(&ship, &hull, cond).unwrap();
    condition_gz(&hull, cond, &rc, heels, true).unwrap().0
}

/// GZ of the barge with its liquid moving, in 2-D: G of the lightship turned with the
/// section, the liquid at the centroid of the heeled tank section cut to hold its area, B at
/// the centroid of the heeled hull section cut to the displaced area.
fn gz_2d(phi: f64) -> f64 {
    let (m_light, tcg) = light();
    let (s, c) = phi.sin_cos();
    let hull = [(-0.5 * B, 0.0), (0.5 * B, 0.0), (0.5 * B, D), (-0.5 * B, D)];
    let tank = [(TY.0, TZ.0), (TY.1, TZ.0), (TY.1, TZ.1), (TY.0, TZ.1)];
    let (yb, _) = common::clipped_centroid(&hull, phi, DISPLACEMENT_T / RHO_SEA / L);
    let (yl, _) = common::clipped_centroid(&tank, phi, TB * SOUNDING);
    let y_light = c * tcg - s * KG_LIGHT;
    let yg = (m_light * y_light + liquid_t() * yl) / DISPLACEMENT_T;
    yg - yb
}

fn heels() -> Vec<f64> {
    let mut h: Vec<f64> = (0..=60).map(f64::from).collect();
    h.extend([0.25, 0.5]);
    h
}

#[test]
fn the_rectangle_s_free_surface_moment_is_rho_mu_l_b_cubed_over_12() {
    let dir = temp_dir("shift-fsm");
    let ship = load_ship(&barge(&dir, BOX, "fsm")).unwrap();
    let parts = ship.loading.condition("slack").unwrap();
    let t = parts_table(&ship, &tank_models(&ship), parts).unwrap();
    let fsm = RHO_TANK * MU * TL * TB.powi(3) / 12.0;
    assert!(
        (t.tanks[0].fsm_tm - fsm).abs() < 1e-9 * fsm,
        "{}",
        t.tanks[0].fsm_tm
    );
    assert!((t.tanks[0].mass_t - liquid_t()).abs() < 1e-9 * liquid_t());
    assert!((t.displacement_t - DISPLACEMENT_T).abs() < 1e-9 * DISPLACEMENT_T);
    assert!(t.tcg_m.abs() < 1e-12);
}

#[test]
fn shift_gz_matches_a_2d_clip_of_the_hull_and_the_liquid_from_0_to_60_degrees() {
    let dir = temp_dir("shift-2d");
    let r = curve(&barge(&dir, BOX, "shift"), &heels());
    let mut worst: f64 = 0.0;
    for (h, gz) in r.curve.heel_deg.iter().zip(&r.curve.gz_m) {
        let want = gz_2d(h.to_radians());
        assert!((gz - want).abs() < 1e-6, "heel {h}: {gz} vs 2-D {want}");
        worst = worst.max((gz - want).abs());
    }
    // Symmetric about midship, so free trim stays level.
    assert!(r.curve.trim_m.iter().all(|t| t.abs() < 1e-7));
    eprintln!("shift vs 2-D clip, 0–60°: worst {worst:.2e} m");
}

#[test]
fn fsm_is_the_small_angle_limit_of_the_shift() {
    let dir = temp_dir("shift-limit");
    let small = [0.0, 0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0];
    let shift = curve(&barge(&dir, BOX, "shift"), &small);
    let fsm = curve(&barge(&dir, BOX, "fsm"), &small);
    // The same upright GM: ΣFSM/Δ is the slope of the liquid's shift at 0.
    assert!((shift.curve.gm_m - fsm.curve.gm_m).abs() < 1e-12);
    let rise = RHO_TANK * MU * TL * TB.powi(3) / 12.0 / DISPLACEMENT_T;
    // Wall-sided liquid (the surface meets neither the top nor the bottom below 26.6°): its
    // centroid moves by (i/V)·sin φ·(1 + ½tan²φ) across the earth vertical, the virtual
    // rise by (i/V)·sin φ.
    let mut per_rad = Vec::new();
    for (i, h) in small.iter().enumerate().skip(1) {
        let phi = h.to_radians();
        let diff = shift.curve.gz_m[i] - fsm.curve.gz_m[i];
        let want = -rise * 0.5 * phi.tan().powi(2) * phi.sin();
        assert!((diff - want).abs() < 1e-9, "heel {h}: {diff} vs {want}");
        per_rad.push(diff / phi.sin());
    }
    // Second order: halving the heel quarters the difference in the lever per radian (up
    // to 8°, where tan²φ is still φ² within 2 %).
    for w in per_rad[..6].windows(2) {
        let q = w[1] / w[0];
        assert!((q - 4.0).abs() < 0.05, "{q}: {per_rad:?}");
    }
}

#[test]
fn a_mesh_tank_and_the_same_box_tank_give_one_shift_curve() {
    let dir = temp_dir("shift-mesh");
    let mesh = box_mesh(TL, TB, TZ.1 - TZ.0, 4, 3, 2).translated(Vector3::new(
        40.0,
        0.5 * (TY.0 + TY.1),
        TZ.0,
    ));
    let mut f = std::fs::File::create(dir.join("t.stl")).unwrap();
    write_stl_ascii(&mesh, "t", &mut f).unwrap();
    let sub = dir.join("box");
    std::fs::create_dir_all(&sub).unwrap();
    let a = curve(
        &barge(&dir, "mesh = \"t.stl\"\nunits = \"m\"", "shift"),
        &heels(),
    );
    let b = curve(&barge(&sub, BOX, "shift"), &heels());
    for (x, y) in a.curve.gz_m.iter().zip(&b.curve.gz_m) {
        assert!((x - y).abs() < 1e-9, "{x} vs {y}");
    }
    assert!((a.curve.gm_m - b.curve.gm_m).abs() < 1e-12);
}

#[test]
fn in_a_wave_of_zero_height_the_shift_gz_is_the_calm_shift_gz() {
    use intact::hydrostatics::gz::GzOptions;
    use intact::hydrostatics::in_waves::HullInWaves;
    use intact::hydrostatics::wave::LongitudinalWave;
    let dir = temp_dir("shift-wave");
    let p = barge(&dir, BOX, "shift");
    let calm = curve(&p, &heels());
    let ship = load_ship(&p).unwrap();
    let hull = hull_model(&ship);
    let cond = ship.condition("slack").unwrap();
    let rc = resolve(&ship, &hull, cond).unwrap();
    assert!(rc.liquids.is_some());
    let mut hw = HullInWaves::new(&hull, rc.loading.clone()).unwrap();
    hw.liquids = rc.liquids.clone();
    let base = GzOptions {
        heels_deg: heels(),
        free_trim: true,
        max_step_deg: 2.0,
        deck_points: rc.deck_points.clone(),
        openings: rc.openings.clone(),
        water: Default::default(),
    };
    let flat = LongitudinalWave::new(100.0, 0.0, 50.0).unwrap();
    let w = hw.gz_curve(&flat, &base).unwrap();
    assert_eq!(w.curve.heel_deg, calm.curve.heel_deg);
    for ((h, a), b) in calm
        .curve
        .heel_deg
        .iter()
        .zip(&w.curve.gz_m)
        .zip(&calm.curve.gz_m)
    {
        assert!(
            (a - b).abs() < 1e-9,
            "heel {h}: {a} in the wave vs {b} calm"
        );
    }
    // Without the moving liquid the wave curve is the fsm one: the shift is what moved it.
    hw.liquids = None;
    let fixed = hw.gz_curve(&flat, &base).unwrap();
    let at_40 = calm.curve.heel_deg.iter().position(|h| *h == 40.0).unwrap();
    assert!(
        (fixed.curve.gz_m[at_40] - calm.curve.gz_m[at_40]).abs() > 1e-4,
        "{} {}",
        fixed.curve.gz_m[at_40],
        calm.curve.gz_m[at_40]
    );
    // The command says which free-surface model its curve and its GM use.
    let text = stdout(&exited(
        intact(&[
            "gz-wave",
            p.to_str().unwrap(),
            "--condition",
            "slack",
            "--wave-length",
            "100",
            "--wave-height",
            "0",
            "--crest",
            "50",
        ]),
        0,
    ));
    assert!(
        text.contains(
            "free surface: GM KG + ΣFSM/Δ (IS Code 2008 Part B 3.3); calm GZ the liquid settled at every heel and trim; GZ in waves the liquid settled at every heel and trim"
        ),
        "{text}"
    );
    let v = json(&exited(
        intact(&[
            "gz-wave",
            p.to_str().unwrap(),
            "--condition",
            "slack",
            "--wave-length",
            "100",
            "--wave-height",
            "0",
            "--crest",
            "50",
            "--json",
        ]),
        0,
    ));
    let fs = &v["free_surface"];
    assert_eq!(fs["gm"], "fsm", "{fs}");
    assert_eq!(fs["calm_gz"], "shift", "{fs}");
    assert_eq!(fs["gz_in_waves"], "shift", "{fs}");
    let rise = RHO_TANK * MU * TL * TB.powi(3) / 12.0 / DISPLACEMENT_T;
    assert!(
        (fs["virtual_rise_m"].as_f64().unwrap() - rise).abs() < 1e-9 * rise,
        "{fs}"
    );
}

/// `paramroll` does not move the liquid in its GM and GZ tables in waves: it says so, labelled,
/// in its text and JSON; the same ship in `fsm` says fsm throughout.
#[test]
fn paramroll_states_its_free_surface_policy() {
    let dir = temp_dir("shift-paramroll");
    for (mode, calm) in [("shift", "shift"), ("fsm", "fsm")] {
        let p = barge(&dir, BOX, mode);
        let s = p.to_str().unwrap();
        let o = intact(&["paramroll", s, "--condition", "slack", "--json"]);
        let code = o.status.code().unwrap();
        assert!(code == 0 || code == 1, "exit {code}: {}", stderr(&o));
        let v = json(&o);
        let fs = &v["free_surface"];
        assert_eq!(fs["gm"], "fsm", "{fs}");
        assert_eq!(fs["calm_gz"], calm, "{fs}");
        assert_eq!(fs["gz_in_waves"], "fsm", "{fs}");
        let t = stdout(&intact(&["paramroll", s, "--condition", "slack"]));
        let expect = if mode == "shift" {
            "GZ in waves KG + ΣFSM/Δ (IS Code 2008 Part B 3.3)"
        } else {
            "free surface: fsm, every GM and GZ curve with KG + ΣFSM/Δ"
        };
        assert!(t.contains(expect), "{t}");
    }
}
