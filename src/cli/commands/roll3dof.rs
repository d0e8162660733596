//! `intact roll3dof`: the direct 3-DOF heave–roll–pitch simulation in a regular longitudinal
//! wave beside the 1-DOF roll model (issue 5, [`crate::paramroll::direct`]). Informative: exit
//! 0 unless the input is bad.

use crate::cli::Outcome;
use crate::hydrostatics::froude_krylov::FkPressure;
use crate::paramroll::direct::{direct_comparison, DirectCase, RunSummary};
use crate::paramroll::level2::Heading;
use crate::paramroll::onset::OnsetSettings;
use crate::ship::load_ship;
use std::fmt::Write;
use std::path::Path;

/// The checked request.
#[derive(Debug, Clone, Copy)]
pub struct Request {
    pub speed_kn: f64,
    pub heading: Heading,
    pub wave_height_m: f64,
    pub wave_length_m: Option<f64>,
    pub periods: usize,
    pub smith: bool,
}

/// Strips of the radiation strip theory.
const STRIPS: usize = 60;

pub fn run(ship_path: &Path, condition: &str, r: Request, json: bool) -> anyhow::Result<Outcome> {
    let ship = load_ship(ship_path)?;
    let onset = OnsetSettings {
        encounter_periods: r.periods,
        steady_window_periods: (r.periods / 5).clamp(1, 20),
        ..OnsetSettings::default()
    };
    let case = DirectCase {
        speed_kn: r.speed_kn,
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
    };
    let d = direct_comparison(&ship, condition, &case)?;
    let mut warnings = ship.warnings.clone();
    warnings.extend(d.warnings.iter().cloned());
    let stdout = if json {
        serde_json::to_string_pretty(&d)?
    } else {
        let line = |s: &RunSummary| {
            let steady = s
                .steady_amplitude_deg
                .map_or("—".into(), |a| format!("{a:.2}°"));
            let onset = s
                .onset_periods
                .map_or("none".into(), |p| format!("{p:.1} periods"));
            let stop = s.stopped.as_deref().map_or(String::new(), |w| format!(" ({w})"));
            format!(
                "steady roll amplitude {steady}, max {:.2}°, onset {onset}{stop}; GM {:.3} ± {:.3} m",
                s.max_roll_deg, s.gm_mean_m, s.gm_half_range_m
            )
        };
        let mut t = String::new();
        let c = &d.case;
        let _ = writeln!(
            t,
            "{} — direct 3-DOF run, condition {:?}: {:?} seas, {:.1} kn, λ = {:.2} m, H = {:.3} m, ωe = {:.4} rad/s, T_φ = {:.2} s, GM {:.3} m",
            ship.name,
            d.condition,
            c.heading,
            c.speed_kn,
            c.wave_length_m,
            c.wave_height_m,
            d.omega_e_rad_s,
            d.roll_period_s,
            d.gm_m
        );
        let _ = writeln!(t, "3-DOF (heave, roll, pitch): {}", line(&d.three_dof.roll));
        let _ = writeln!(
            t,
            "  heave amplitude {:.3} m, pitch amplitude {:.3}°, {} steps of {:.4} s on {} triangles",
            d.three_dof.heave_amplitude_m,
            d.three_dof.pitch_amplitude_deg,
            d.three_dof.steps,
            d.three_dof.time_step_s,
            d.three_dof.triangles
        );
        let _ = writeln!(t, "1-DOF (GZ table in the wave): {}", line(&d.one_dof));
        t
    };
    Ok(Outcome::success(stdout, warnings))
}
