//! `intact damping fit`: period, ζ(φ), Bertin N(φ) and b1/b2 from a free roll-decay record
//! (dynamics::decay::fit_decay; sgisc.md §5.2, is-code-2008.md §3.3 step 1).

use crate::cli::Outcome;
use crate::dynamics::decay::{fit_decay, read_decay_csv, AngleUnit, DecayFit};
use std::fmt::Write;
use std::path::Path;

pub fn run(
    decay: &Path,
    time_column: &str,
    phi_column: &str,
    unit: AngleUnit,
    scale: f64,
    json: bool,
) -> anyhow::Result<Outcome> {
    // The error's message already names its cause: print it once, not as a chain.
    let rec =
        read_decay_csv(decay, time_column, phi_column, unit).map_err(|e| anyhow::anyhow!("{e}"))?;
    let fit = fit_decay(&rec, scale).map_err(|e| anyhow::anyhow!("{}: {e}", decay.display()))?;
    let stdout = if json {
        serde_json::to_string_pretty(&fit)? + "\n"
    } else {
        text(decay, &fit)
    };
    Ok(Outcome::success(stdout, vec![]))
}

pub fn text(file: &Path, f: &DecayFit) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{}: free roll decay, scale 1:{}",
        file.display(),
        f.scale_factor
    );
    let _ = writeln!(
        s,
        "damped period {:.4} s (record) = {:.3} s full scale; natural period {:.3} s full scale",
        f.period_model_s, f.period_s, f.natural_period_s
    );
    let _ = writeln!(
        s,
        "{} extremes used, offset {:.4}°",
        f.peaks.len(),
        f.offset_deg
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
    s
}
