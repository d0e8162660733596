//! `intact weather-sim`: the classical weather criterion and its time-domain simulation side
//! by side. Informative: exit 0 whatever the verdicts (the rule verdict is
//! `intact assess`'s job); exit 2 only on bad input. A capsize is a result, not an error.

use super::assess::verdict_word;
use super::opt;
use super::RulesArg;
use crate::cli::json::json_text;
use crate::cli::write::Destination;
use crate::cli::Outcome;
use intact::assessment::dynamic::{GustSummary, RunEnd};
use intact::assessment::findings::{summary_line, DynamicFinding};
use intact::assessment::inputs::input_files;
use intact::assessment::weather_sim::{weather_sim_observed, WeatherSimOptions, WeatherSimOutput};
use intact::assessment::ShipModel;
use intact::hydrostatics::tanks::load_ship;
use intact::progress::Progress;
use intact::rules::{PolicyUse, SimulatedRollBack, Verdict};
use std::fmt::Write;
use std::path::Path;

pub fn run(
    ship_path: &Path,
    rules_arg: &RulesArg,
    condition: &str,
    options: &WeatherSimOptions,
    timeseries: Option<&Destination>,
    json: bool,
    progress: &dyn Progress,
) -> anyhow::Result<Outcome> {
    if let Some(d) = timeseries {
        d.check("the time series")?;
    }
    let ship = load_ship(ship_path)?;
    let (rules, mut warnings) = rules_arg.load()?;
    let case = ShipModel::new(&ship).case_named(condition)?;
    let out = weather_sim_observed(&case, &rules, options, progress)?;
    let csv = match timeseries {
        Some(d) => d.write(timeseries_csv(&out), "the time series")?,
        None => None,
    };
    warnings.extend(out.summary.warnings.iter().cloned());
    let stdout = if let Some(csv) = csv {
        csv
    } else if json {
        json_text("weather-sim", &input_files(&ship, &rules), &warnings, &out)? + "\n"
    } else {
        text(&out)
    };
    Ok(Outcome::success(stdout, warnings))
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

/// Realisations that ended early listed one by one in the text.
const LISTED_RUNS: usize = 10;

fn gust_line(s: &mut String, label: &str, g: &GustSummary) {
    let end = match g.end {
        RunEnd::Completed if g.pass => "below φ2".to_string(),
        RunEnd::Completed => "NOT below φ2".to_string(),
        e => format!("— {}", e.describe().to_uppercase()),
    };
    let _ = writeln!(
        s,
        "  {label:<28} max heel {:>7.2}° at {:>6.2} s   φ2 {:.2}°   {end}",
        g.max_heel_deg, g.time_of_max_s, g.phi2_deg,
    );
}

/// The findings block shared by `weather-sim` and `assess`/`report` text.
pub(crate) fn findings_text(s: &mut String, indent: &str, f: &[DynamicFinding]) {
    let _ = writeln!(s, "{indent}dynamic findings: {}", summary_line(f));
    for x in f {
        let _ = writeln!(s, "{indent}  {:<16} {}", x.severity.word(), x.message);
    }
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
        "\nclassical (IS Code 2008 2.3, tables): lw1 {} m, lw2 {} m, φ0 {}°, φ1 {}°, roll-back {}°, φ2 {}°, a {} b {} m·rad",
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
        "rule verdict: {}{}",
        verdict_word(&o.classical_verdict),
        policy_note(&o.classical_outside_range)
    );
    if let Some(why) = verdict_reason(&o.classical_verdict) {
        let _ = writeln!(s, "  reason: {why}");
    }
    if let (Some(st), false) = (
        o.classical_outside_range.statement(),
        matches!(
            o.classical_verdict,
            Verdict::NeedsAlternativeAssessment { .. }
        ),
    ) {
        let _ = writeln!(s, "  policy: {st}");
    }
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
        let classical = match (&g.classical_max_heel_deg, &g.classical_status) {
            (Some(c), _) => format!("{c:.2}°"),
            (None, st) => format!(
                "not computed ({})",
                st.reason().unwrap_or("no energy balance")
            ),
        };
        let _ = writeln!(s, "  {:<28} {classical}", "classical dynamic angle");
        gust_line(&mut s, "1-DOF simulation", g);
    }
    if let Some(g) = &o.summary.sway_roll {
        gust_line(&mut s, "sway–roll simulation", g);
    }
    match &o.summary.beam_sea {
        Some(b) => {
            let _ = writeln!(
                s,
                "\nresonant beam seas (Circ.1200 s = {:.4}, r = {}):",
                b.steepness,
                opt(o.details.beam_sea_r, 3)
            );
            for p in &b.response {
                let _ = writeln!(
                    s,
                    "  ω/ω0 {:>6.3}  {}",
                    p.omega_ratio,
                    p.status.describe(p.amplitude_deg)
                );
            }
            let peak = match (b.roll_amplitude_deg, b.rollback_deg, b.peak_omega_ratio) {
                (Some(a), Some(r), Some(q)) => {
                    format!("φ1r {a:.2}° (peak at ω/ω0 {q:.3}), simulated φ1 = 0.7 φ1r {r:.2}°")
                }
                _ => "φ1r not computed (no frequency reached a steady state)".into(),
            };
            let three = match (b.three_step_rollback_deg, b.three_step_status.reason()) {
                (Some(t), _) => format!("{t:.2}°"),
                (None, why) => format!("not computed ({})", why.unwrap_or("—")),
            };
            let _ = writeln!(
                s,
                "  {peak}, rule φ1 {:.2}°, three-step {three}",
                b.rule_rollback_deg
            );
            if let SimulatedRollBack::Unavailable { reason } = &b.simulated_rollback {
                let _ = writeln!(
                    s,
                    "  simulated roll-back angle (as policy `simulated` takes it): not available — {reason}"
                );
            }
        }
        None => {
            let _ = writeln!(
                s,
                "\nresonant beam seas: not evaluated ({})",
                o.summary.beam_sea_status.reason().unwrap_or("—")
            );
        }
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
            "  max heel (until each run ended): min {}°, median {}°, max {}°; exceeding φ2: {}; capsizes: {}; left the GZ curve: {}",
            opt(pick(0.0), 2),
            opt(pick(0.5), 2),
            opt(pick(1.0), 2),
            i.exceedances,
            i.capsizes,
            i.left_gz_curve
        );
        let ended: Vec<_> = i
            .runs
            .iter()
            .enumerate()
            .filter(|(_, r)| **r != RunEnd::Completed)
            .collect();
        for (k, r) in ended.iter().take(LISTED_RUNS) {
            let _ = writeln!(s, "  realisation {}: {}", k + 1, r.describe());
        }
        if ended.len() > LISTED_RUNS {
            let _ = writeln!(
                s,
                "  … and {} more realisations that ended early (see the JSON)",
                ended.len() - LISTED_RUNS
            );
        }
    }
    let _ = writeln!(s, "\n{}", o.summary.comparison);
    let _ = writeln!(s);
    findings_text(&mut s, "", &o.summary.findings);
    s
}

/// " (outside-range policy `…`, set …)" when the policy decided the verdict.
pub(crate) fn policy_note(p: &PolicyUse) -> String {
    match p {
        PolicyUse::Applied { .. } => p
            .policy()
            .map(|o| format!(" ({})", o.label()))
            .unwrap_or_default(),
        _ => String::new(),
    }
}

fn verdict_reason(v: &Verdict) -> Option<&str> {
    match v {
        Verdict::Fail { reason: Some(r) }
        | Verdict::NeedsAlternativeAssessment { reason: r }
        | Verdict::NotEvaluable { reason: r } => Some(r),
        _ => None,
    }
}
