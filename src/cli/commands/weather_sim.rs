//! `intact weather-sim`: the classical weather criterion and its time-domain simulation side
//! by side (issue 4). Informative: exit 0 whatever the verdicts (the rule verdict is
//! `intact assess`'s job); exit 2 only on bad input. A capsize is a result, not an error.

use super::opt;
use crate::assessment::dynamic::GustSummary;
use crate::assessment::weather_sim::{weather_sim, WeatherSimOptions, WeatherSimOutput};
use crate::cli::write::{check_target, write_atomically};
use crate::cli::Outcome;
use crate::rules::load_rule_set;
use crate::ship::load_ship;
use std::fmt::Write;
use std::path::Path;

pub fn run(
    ship_path: &Path,
    rules_path: &Path,
    condition: &str,
    options: &WeatherSimOptions,
    timeseries: Option<&Path>,
    json: bool,
) -> anyhow::Result<Outcome> {
    if let Some(path) = timeseries {
        check_target(path, "the time series")?;
    }
    let ship = load_ship(ship_path)?;
    let rules = load_rule_set(rules_path)?;
    let out = weather_sim(&ship, &rules, condition, options)?;
    if let Some(path) = timeseries {
        write_atomically(path, timeseries_csv(&out).as_bytes(), "the time series")?;
    }
    let stdout = if json {
        serde_json::to_string_pretty(&out)? + "\n"
    } else {
        text(&out)
    };
    Ok(Outcome::success(stdout, out.summary.warnings.clone()))
}

/// `time_s,gust_heel_deg,sway_roll_heel_deg`; a scenario that stopped early leaves its cells
/// empty after the stop.
pub fn timeseries_csv(out: &WeatherSimOutput) -> String {
    let empty = Default::default();
    let h1 = out.summary.gust.as_ref().map_or(&empty, |g| &g.history);
    let h2 = out
        .summary
        .sway_roll
        .as_ref()
        .map_or(&empty, |g| &g.history);
    let n = h1.time_s.len().max(h2.time_s.len());
    let mut s = String::from("time_s,gust_heel_deg,sway_roll_heel_deg\n");
    for i in 0..n {
        let t = h1
            .time_s
            .get(i)
            .or(h2.time_s.get(i))
            .copied()
            .unwrap_or(0.0);
        let cell = |v: Option<&f64>| v.map(|x| format!("{x:.6}")).unwrap_or_default();
        let _ = writeln!(
            s,
            "{t:.6},{},{}",
            cell(h1.heel_deg.get(i)),
            cell(h2.heel_deg.get(i))
        );
    }
    s
}

fn gust_line(s: &mut String, label: &str, g: &GustSummary) {
    let _ = writeln!(
        s,
        "  {label:<28} max heel {:>7.2}° at {:>6.2} s   φ2 {:.2}°   {}{}",
        g.max_heel_deg,
        g.time_of_max_s,
        g.phi2_deg,
        if g.pass { "below φ2" } else { "NOT below φ2" },
        g.capsize_time_s
            .map(|t| format!(" — CAPSIZE at t = {t:.2} s"))
            .unwrap_or_default()
    );
}

/// The readable summary (rounded; the JSON carries full precision).
pub fn text(o: &WeatherSimOutput) -> String {
    let mut s = String::new();
    let d = &o.classical;
    let m = &o.model;
    let _ = writeln!(
        s,
        "{} — condition {:?}: weather criterion simulated",
        o.ship, o.condition
    );
    let _ = writeln!(
        s,
        "\nclassical (IS Code 2008 2.3): lw1 {} m, lw2 {} m, φ0 {}°, φ1 {}°, roll-back {}°, φ2 {}°, a {} b {} m·rad",
        opt(d.lw1_m, 4),
        opt(d.lw2_m, 4),
        opt(d.phi0_deg, 2),
        opt(d.phi1_deg, 2),
        opt(d.phi_rollback_deg, 2),
        opt(d.phi2_deg, 2),
        opt(d.area_a_mrad, 4),
        opt(d.area_b_mrad, 4)
    );
    let _ = writeln!(
        s,
        "roll model: Δ {:.1} t, GM {:.3} m, T {:.2} s ({}), I+a44 {:.4e} kg·m²\n  damping: {}",
        m.displacement_t,
        m.gm_m,
        m.natural_period_s,
        m.period_source,
        m.inertia_kgm2,
        m.damping_text
    );
    let _ = writeln!(s, "\ngust from the roll-back angle (lw2 constant):");
    if let Some(g) = &o.summary.gust {
        let _ = writeln!(
            s,
            "  {:<28} {}°",
            "classical dynamic angle",
            opt(g.classical_max_heel_deg, 2)
        );
        gust_line(&mut s, "1-DOF simulation", g);
    }
    if let Some(g) = &o.summary.sway_roll {
        gust_line(&mut s, "sway–roll simulation", g);
    }
    if let Some(b) = &o.summary.beam_sea {
        let _ = writeln!(
            s,
            "\nresonant beam seas (Circ.1200 s = {:.4}, r = {}):",
            b.steepness,
            opt(o.details.beam_sea_r, 3)
        );
        for p in &b.response {
            let _ = writeln!(
                s,
                "  ω/ω0 {:>6.3}  amplitude {:>7.2}°",
                p.omega_ratio, p.amplitude_deg
            );
        }
        let _ = writeln!(
            s,
            "  φ1r {:.2}° (peak at ω/ω0 {}), simulated φ1 = 0.7 φ1r {:.2}°, rule φ1 {:.2}°, three-step {}°",
            b.roll_amplitude_deg,
            opt(o.details.beam_sea_peak_omega_ratio, 3),
            b.rollback_deg,
            b.rule_rollback_deg,
            opt(b.three_step_rollback_deg, 2)
        );
    }
    if let Some(i) = &o.summary.irregular {
        let mut v = i.max_heel_deg.clone();
        v.sort_by(f64::total_cmp);
        let pick = |q: f64| {
            v.get(((v.len() as f64 - 1.0) * q).round() as usize)
                .copied()
        };
        let _ = writeln!(
            s,
            "\nirregular beam seas with gusts ({}; seed {}): {} × {:.0} s",
            o.details.irregular_spectrum, i.seed, i.realisations, i.duration_s
        );
        let _ = writeln!(
            s,
            "  max heel: min {}°, median {}°, max {}°; exceeding φ2: {}; capsizes: {}",
            opt(pick(0.0), 2),
            opt(pick(0.5), 2),
            opt(pick(1.0), 2),
            i.exceedances,
            i.capsizes
        );
    }
    let _ = writeln!(s, "\n{}", o.summary.comparison);
    s
}
