//! `intact damping fit`: period, ζ(φ), Bertin N(φ) and b1/b2 from a free roll-decay record
//! (dynamics::decay::fit_decay_with; MSC.1/Circ.1200 §4.6 step 1), only from
//! its free half-cycles, with the ship-file `[damping]` table it gives. The fit's warnings
//! (unphysical, weak, half-periods rejected) go to standard error; exit 0 unless the input
//! is bad.

use crate::cli::json::{input_file, json_text};
use crate::cli::Outcome;
use intact::dynamics::decay::{fit_decay_with, read_decay_csv, AngleUnit, DecayFit, DecayOptions};
use std::fmt::Write;
use std::path::Path;

pub fn run(
    decay: &Path,
    time_column: &str,
    phi_column: &str,
    unit: AngleUnit,
    scale: f64,
    options: &DecayOptions,
    json: bool,
) -> anyhow::Result<Outcome> {
    // The error's message already names its cause: print it once, not as a chain.
    let rec =
        read_decay_csv(decay, time_column, phi_column, unit).map_err(|e| anyhow::anyhow!("{e}"))?;
    let fit = fit_decay_with(&rec, scale, options)
        .map_err(|e| anyhow::anyhow!("{}: {e}", decay.display()))?;
    let stdout = if json {
        json_text(
            "damping fit",
            &[input_file("decay record", decay)],
            &fit.warnings,
            &fit,
        )? + "\n"
    } else {
        text(decay, &fit)
    };
    Ok(Outcome::success(stdout, fit.warnings.clone()))
}

/// The `[damping]` table for the ship file, when the fit is physical (b1, b2 ≥ 0).
pub fn ship_file_table(file: &Path, f: &DecayFit) -> Option<String> {
    if !(f.b1_per_inertia_1_s >= 0.0 && f.b2_per_inertia >= 0.0) {
        return None;
    }
    let name = file.file_name().map_or_else(
        || file.display().to_string(),
        |n| n.to_string_lossy().into(),
    );
    Some(format!(
        "[damping]\nb1_per_inertia_1_s = {:.6e}\nb2_per_inertia = {:.6e}\nsource = \"free decay {}, scale 1:{}, {:.2}–{:.2} s\"\n",
        f.b1_per_inertia_1_s,
        f.b2_per_inertia,
        name.replace('"', "'"),
        f.scale_factor,
        f.window_s[0],
        f.window_s[1]
    ))
}

pub fn text(file: &Path, f: &DecayFit) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{}: free roll decay, scale 1:{}, analysed {:.2}–{:.2} s",
        intact::assessment::inputs::shown_path(file),
        f.scale_factor,
        f.window_s[0],
        f.window_s[1]
    );
    let _ = writeln!(
        s,
        "damped period {:.4} s (record) = {:.3} s full scale; natural period {:.3} s full scale",
        f.period_model_s, f.period_s, f.natural_period_s
    );
    let _ = writeln!(
        s,
        "{} extremes, offset {:.4}°; median half-period {:.4} s, {} half-period(s) beyond ±{:.0} % rejected",
        f.peaks.len(),
        f.offset_deg,
        f.median_half_period_s,
        f.rejected_half_periods.len(),
        100.0 * f.max_half_period_deviation
    );
    let _ = writeln!(
        s,
        "  {:>14} {:>10} {:>14}",
        "amplitude (°)", "ζ", "N (1/deg)"
    );
    for (z, n) in f.zeta_vs_amplitude.iter().zip(&f.bertin_n_vs_amplitude) {
        let _ = writeln!(
            s,
            "  {:>14.3} {:>10.5} {:>14.6}",
            z.amplitude_deg, z.zeta, n.n_per_deg
        );
    }
    let _ = writeln!(
        s,
        "ζ(φ) = ζ1 + (4/(3π))(b2/I)·φ: ζ1 = {:.5}; b1/I = {:.5e} 1/s (full scale), b2/I = {:.5} 1/rad",
        f.zeta1, f.b1_per_inertia_1_s, f.b2_per_inertia
    );
    match ship_file_table(file, f) {
        Some(t) => {
            let _ = writeln!(s, "For the ship file ([damping], or [condition.damping]):");
            s.push_str(&t);
        }
        None => {
            let _ = writeln!(
                s,
                "No ship-file [damping] table: the fit is unphysical (see the warnings)."
            );
        }
    }
    s
}
