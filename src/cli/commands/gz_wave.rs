//! `intact gz-wave`: the GZ curve in a longitudinal regular wave with the crest at a given
//! position, or GM over a sweep of crest positions (mean and half range, MSC.1/Circ.1627 PR Level 1
//! method (b), Level 2 C1). The ship is balanced in sinkage and trim at constant displacement;
//! hydrostatic pressure below the wave profile (Froude–Krylov, no Smith effect), or with `--smith`
//! the linear wave pressure stretched to the surface.

use crate::cli::config::CrestChoice;
use crate::cli::json::json_text;
use crate::cli::Outcome;
use intact::assessment::inputs::ship_input_files;
use intact::hydrostatics::condition::{hull_model, resolve};
use intact::hydrostatics::curve::{ImmersionStatus, LollStatus, MaxGzStatus, VanishingStatus};
use intact::hydrostatics::free_surface_policy::FreeSurfacePolicy;
use intact::hydrostatics::froude_krylov::FkPressure;
use intact::hydrostatics::gz::GzOptions;
use intact::hydrostatics::in_waves::{BalancedGm, HullInWaves};
use intact::hydrostatics::tanks::load_ship;
use intact::hydrostatics::water::{LongitudinalWave, Water};
use serde::Serialize;
use std::fmt::Write;
use std::path::Path;

#[derive(Serialize, schemars::JsonSchema)]
pub(crate) struct CurveJson<'a> {
    wave_length_m: f64,
    wave_height_m: f64,
    crest_from_ap_m: f64,
    calm: BalancedGm,
    in_wave: BalancedGm,
    heel_deg: &'a [f64],
    gz_m: &'a [f64],
    draft_m: &'a [f64],
    trim_m: &'a [f64],
    max_gz_m: Option<f64>,
    angle_max_gz_deg: Option<f64>,
    max_gz_status: MaxGzStatus,
    angle_vanishing_deg: Option<f64>,
    angle_vanishing_status: VanishingStatus,
    deck_edge_immersion_deg: Option<f64>,
    deck_edge_immersion_status: ImmersionStatus,
    downflooding_deg: Option<f64>,
    downflooding_status: ImmersionStatus,
    angle_of_loll_deg: Option<f64>,
    loll_status: LollStatus,
    /// How GM and the curve treat the slack tanks' liquid.
    free_surface: FreeSurfacePolicy,
}

#[derive(Serialize, schemars::JsonSchema)]
pub(crate) struct SweepJson {
    wave_length_m: f64,
    wave_height_m: f64,
    calm: BalancedGm,
    crests: Vec<BalancedGm>,
    gm_mean_m: f64,
    gm_half_range_m: f64,
    /// How GM treats the slack tanks' liquid.
    free_surface: FreeSurfacePolicy,
}

/// The wave of `gz-wave` and its pressure model.
#[derive(Debug, Clone, Copy)]
pub struct WaveArgs {
    pub length_m: f64,
    pub height_m: f64,
    /// Linear wave pressure with stretching (Smith effect) instead of hydrostatic.
    pub smith: bool,
}

pub fn run(
    ship_path: &Path,
    condition: &str,
    wave: &WaveArgs,
    crest: &CrestChoice,
    heels_deg: &[f64],
    json: bool,
) -> anyhow::Result<Outcome> {
    let (wave_length_m, wave_height_m) = (wave.length_m, wave.height_m);
    let ship = load_ship(ship_path)?;
    let hull = hull_model(&ship);
    let cond = ship.condition(condition)?;
    let rc = resolve(&ship, &hull, cond)?;
    let mut hw = HullInWaves::new(&hull, rc.loading.clone())?;
    hw.liquids = rc.liquids.clone();
    if wave.smith {
        hw.pressure = FkPressure::Linear;
    }
    let calm = hw.calm_gm();
    let mut warnings = ship.warnings.clone();
    warnings.extend(rc.warnings.iter().cloned());
    let lpp = hull.lpp_m;
    let head = format!(
        "{} — condition {:?}, wave λ = {wave_length_m:.3} m, H = {wave_height_m:.3} m, {} (ship balanced, free trim)\n  calm water: GM {:.4} m, draft {:.3} m, trim {:.3} m\n",
        ship.name,
        rc.name,
        if wave.smith {
            "linear wave pressure with the Smith effect (GM = slope of GZ)"
        } else {
            "hydrostatic pressure below the profile"
        },
        calm.gm_m,
        calm.draft_m,
        calm.trim_m
    );
    // The curve in the wave moves the liquid as the calm one does (`hw.liquids`).
    let policy = FreeSurfacePolicy::of(&rc, true);
    let head = format!("{head}  {}\n", policy.text);
    let stdout = match *crest {
        CrestChoice::At(x) => {
            let w = LongitudinalWave::new(wave_length_m, wave_height_m, x)?;
            let g = hw.gm(&w)?;
            let base = GzOptions {
                heels_deg: heels_deg.to_vec(),
                free_trim: true,
                max_step_deg: 2.0,
                deck_points: rc.deck_points.clone(),
                openings: rc.openings.clone(),
                water: Water::Calm,
            };
            let r = hw.gz_curve(&w, &base)?;
            let c = &r.curve;
            if json {
                json_text(
                    "gz-wave",
                    &ship_input_files(&ship),
                    &warnings,
                    &CurveJson {
                        wave_length_m,
                        wave_height_m,
                        crest_from_ap_m: x,
                        calm,
                        in_wave: g,
                        heel_deg: &c.heel_deg,
                        gz_m: &c.gz_m,
                        draft_m: &c.draft_m,
                        trim_m: &c.trim_m,
                        max_gz_m: Some(c.max_gz_m).filter(|v| v.is_finite()),
                        angle_max_gz_deg: Some(c.angle_max_gz_deg).filter(|v| v.is_finite()),
                        max_gz_status: c.max_gz_status,
                        angle_vanishing_deg: c.angle_vanishing_deg,
                        angle_vanishing_status: c.angle_vanishing_status,
                        deck_edge_immersion_deg: c.deck_edge_immersion_deg,
                        deck_edge_immersion_status: c.deck_edge_immersion_status,
                        downflooding_deg: c.downflooding_deg,
                        downflooding_status: c.downflooding_status,
                        angle_of_loll_deg: c.angle_of_loll_deg,
                        loll_status: c.loll_status,
                        free_surface: policy,
                    },
                )?
            } else {
                let mut s = head;
                let how = if g.kb_m.is_nan() {
                    "slope of GZ".to_string()
                } else {
                    format!("KB {:.4} + BM {:.4} − KG", g.kb_m, g.bm_m)
                };
                let _ = writeln!(
                    s,
                    "  crest at {x:.3} m from AP: GM {:.4} m ({how}), draft {:.3} m, trim {:.3} m",
                    g.gm_m, g.draft_m, g.trim_m
                );
                let _ = writeln!(
                    s,
                    "{:>8} {:>9} {:>9} {:>9}",
                    "heel [°]", "GZ [m]", "T [m]", "trim [m]"
                );
                for i in 0..c.heel_deg.len() {
                    let _ = writeln!(
                        s,
                        "{:>8.2} {:>9.4} {:>9.4} {:>9.4}",
                        c.heel_deg[i], c.gz_m[i], c.draft_m[i], c.trim_m[i]
                    );
                }
                for line in super::gz::angle_lines(c) {
                    let _ = writeln!(s, "  {line}");
                }
                s
            }
        }
        CrestChoice::Sweep(n) => {
            let crests = (0..n)
                .map(|k| {
                    let x = 0.5 * lpp + k as f64 / n as f64 * wave_length_m;
                    hw.gm(&LongitudinalWave::new(wave_length_m, wave_height_m, x)?)
                })
                .collect::<Result<Vec<_>, _>>()?;
            let mean = crests.iter().map(|c| c.gm_m).sum::<f64>() / n as f64;
            let max = crests.iter().map(|c| c.gm_m).fold(f64::MIN, f64::max);
            let min = crests.iter().map(|c| c.gm_m).fold(f64::MAX, f64::min);
            let sweep = SweepJson {
                wave_length_m,
                wave_height_m,
                calm,
                gm_mean_m: mean,
                gm_half_range_m: 0.5 * (max - min),
                crests,
                free_surface: policy,
            };
            if json {
                json_text("gz-wave", &ship_input_files(&ship), &warnings, &sweep)?
            } else {
                let mut s = head;
                let _ = writeln!(
                    s,
                    "{:>14} {:>9} {:>9} {:>9} {:>9} {:>9}",
                    "crest [m AP]", "GM [m]", "KB [m]", "BM [m]", "T [m]", "trim [m]"
                );
                for c in &sweep.crests {
                    let _ = writeln!(
                        s,
                        "{:>14.3} {:>9.4} {:>9} {:>9} {:>9.4} {:>9.4}",
                        c.crest_from_ap_m.unwrap_or(f64::NAN),
                        c.gm_m,
                        dash(c.kb_m),
                        dash(c.bm_m),
                        c.draft_m,
                        c.trim_m
                    );
                }
                let _ = writeln!(
                    s,
                    "  mean GM {:.4} m, half range {:.4} m (ΔGM/GM_calm = {:.4})",
                    sweep.gm_mean_m,
                    sweep.gm_half_range_m,
                    sweep.gm_half_range_m / calm.gm_m
                );
                s
            }
        }
    };
    Ok(Outcome::success(stdout + "\n", warnings))
}

/// A length to 4 decimals, or "—" when it has no meaning (NaN).
fn dash(v: f64) -> String {
    if v.is_nan() {
        "—".into()
    } else {
        format!("{v:.4}")
    }
}
