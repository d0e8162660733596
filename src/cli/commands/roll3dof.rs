//! `intact roll3dof`: the direct 3-DOF heave–roll–pitch simulation in a regular longitudinal
//! wave beside the 1-DOF roll model ([`intact::dynamics::in_waves::direct`]), at one speed or
//! over a sweep of speeds. Informative: exit 0 unless the input is bad.

use crate::cli::json::{json_text, listed};
use crate::cli::Outcome;
use intact::assessment::inputs::ship_input_files;
use intact::assessment::stages::direct_runs_observed;
use intact::assessment::ShipModel;
use intact::dynamics::in_waves::direct::{DirectCase, DirectComparison, RunSummary};
use intact::dynamics::in_waves::onset::OnsetSettings;
use intact::dynamics::waves::Heading;
use intact::hydrostatics::froude_krylov::FkPressure;
use intact::hydrostatics::tanks::load_ship;
use intact::progress::Progress;
use std::fmt::Write;
use std::path::Path;

/// The checked request.
#[derive(Debug, Clone)]
pub struct Request {
    pub speeds_kn: Vec<f64>,
    pub heading: Heading,
    pub wave_height_m: f64,
    pub wave_length_m: Option<f64>,
    pub periods: usize,
    pub smith: bool,
}

/// Strips of the radiation strip theory.
const STRIPS: usize = 60;

/// In place of a value over the last period(s) when the run stopped before them.
const STOPPED_BEFORE: &str = "— (the run stopped before the last periods)";

fn amplitude(s: &RunSummary) -> String {
    match (s.steady_amplitude_deg, &s.stopped) {
        (Some(a), _) => format!("{a:.2}°"),
        (None, Some(_)) => format!(">{:.0}° (stopped)", s.max_roll_deg),
        (None, None) => "—".into(),
    }
}

fn onset(s: &RunSummary) -> String {
    s.onset_periods
        .map_or("none".into(), |p| format!("{p:.1} periods"))
}

fn detail(d: &DirectComparison, name: &str) -> String {
    let line = |s: &RunSummary| {
        let stop = s
            .stopped
            .as_deref()
            .map_or(String::new(), |w| format!(" ({w})"));
        format!(
            "steady roll amplitude {}, max {:.2}°, onset {}{stop}; GM {}",
            amplitude(s),
            s.max_roll_deg,
            onset(s),
            match (s.gm_mean_m, s.gm_half_range_m) {
                (Some(m), Some(h)) => format!("{m:.3} ± {h:.3} m"),
                _ => STOPPED_BEFORE.into(),
            }
        )
    };
    let c = &d.case;
    let mut t = String::new();
    let _ = writeln!(
        t,
        "{name} — direct 3-DOF run, condition {:?}: {:?} seas, {:.1} kn, λ = {:.2} m, H = {:.3} m, ωe = {:.4} rad/s, T_φ = {:.2} s, GM {:.3} m",
        d.condition,
        c.heading,
        c.speed_kn,
        c.wave_length_m,
        c.wave_height_m,
        d.omega_e_rad_s,
        d.roll_period_s,
        d.gm_m
    );
    let _ = writeln!(
        t,
        "roll damping: {} (α {:.4e} 1/s, γ {:.4e} s)",
        d.damping_source.text, d.roll_damping.alpha_per_s, d.roll_damping.gamma_s
    );
    let _ = writeln!(t, "3-DOF (heave, roll, pitch): {}", line(&d.three_dof.roll));
    let or_stopped = |v: Option<f64>, unit: &str| {
        v.map_or(STOPPED_BEFORE.to_string(), |v| format!("{v:.3}{unit}"))
    };
    let _ = writeln!(
        t,
        "  heave amplitude {}, pitch amplitude {}, {} steps of {:.4} s on {} triangles",
        or_stopped(d.three_dof.heave_amplitude_m, " m"),
        or_stopped(d.three_dof.pitch_amplitude_deg, "°"),
        d.three_dof.steps,
        d.three_dof.time_step_s,
        d.three_dof.triangles
    );
    let _ = writeln!(t, "1-DOF (GZ table in the wave): {}", line(&d.one_dof));
    t
}

fn table(runs: &[DirectComparison], name: &str) -> String {
    let mut t = String::new();
    if let Some(d) = runs.first() {
        let _ = writeln!(
            t,
            "{name} — direct 3-DOF and 1-DOF roll, condition {:?}: {:?} seas, λ = {:.2} m, H = {:.3} m, T_φ = {:.2} s",
            d.condition, d.case.heading, d.case.wave_length_m, d.case.wave_height_m, d.roll_period_s
        );
        let _ = writeln!(t, "roll damping: {}", d.damping_source.text);
    }
    let _ = writeln!(
        t,
        "{:>8} {:>9} {:>16} {:>15} {:>14} {:>16} {:>15} {:>14}",
        "speed kn",
        "ωe/ωφ",
        "3-DOF amplitude",
        "3-DOF onset",
        "3-DOF GM m",
        "1-DOF amplitude",
        "1-DOF onset",
        "1-DOF GM m"
    );
    for d in runs {
        let gm = |s: &RunSummary| match (s.gm_mean_m, s.gm_half_range_m) {
            (Some(m), Some(h)) => format!("{m:.3}±{h:.3}"),
            _ => "— (stopped)".into(),
        };
        let _ = writeln!(
            t,
            "{:>8.2} {:>9.3} {:>16} {:>15} {:>14} {:>16} {:>15} {:>14}",
            d.case.speed_kn,
            d.omega_e_rad_s * d.roll_period_s / (2.0 * std::f64::consts::PI),
            amplitude(&d.three_dof.roll),
            onset(&d.three_dof.roll),
            gm(&d.three_dof.roll),
            amplitude(&d.one_dof),
            onset(&d.one_dof),
            gm(&d.one_dof)
        );
    }
    t
}

pub fn run(
    ship_path: &Path,
    condition: &str,
    r: Request,
    json: bool,
    progress: &dyn Progress,
) -> anyhow::Result<Outcome> {
    let ship = load_ship(ship_path)?;
    let onset = OnsetSettings {
        encounter_periods: r.periods,
        steady_window_periods: (r.periods / 5).clamp(1, 20),
        ..OnsetSettings::default()
    };
    let cases: Vec<DirectCase> = r
        .speeds_kn
        .iter()
        .map(|&speed_kn| DirectCase {
            speed_kn,
            heading: r.heading,
            wave_length_m: r.wave_length_m.unwrap_or(ship.particulars.lpp_m),
            wave_height_m: r.wave_height_m,
            pressure: if r.smith {
                FkPressure::Linear
            } else {
                FkPressure::Hydrostatic
            },
            onset,
            strips: STRIPS,
        })
        .collect();
    let case = ShipModel::new(&ship).case_named(condition)?;
    let runs = direct_runs_observed(&case, &cases, progress)?;
    let mut warnings = ship.warnings.clone();
    for d in &runs {
        for w in &d.warnings {
            if !warnings.contains(w) {
                warnings.push(w.clone());
            }
        }
    }
    let stdout = match (json, runs.as_slice()) {
        (true, [one]) => json_text("roll3dof", &ship_input_files(&ship), &warnings, one)?,
        (true, many) => json_text(
            "roll3dof",
            &ship_input_files(&ship),
            &warnings,
            &listed("runs", many),
        )?,
        (false, [one]) => detail(one, &ship.name),
        (false, many) => table(many, &ship.name),
    };
    Ok(Outcome::success(stdout, warnings))
}
