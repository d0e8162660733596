//! View of the dynamic results (issue 4 weather simulation, issue 5 parametric roll): their
//! charts and rounded tables. Level 1 and Level 2 are the stages' own JSON, shown flattened.

use super::charts::{paramroll as pr, weather_sim as ws};
use super::view::{anchor, f, kv, pass_word, ChartView, Kv};
use crate::assessment::dynamic::{GustSummary, ResponseStatus, RunEnd, WeatherSimSummary};
use crate::assessment::findings::{summary_line, worst, DynamicFinding, Severity};
use crate::paramroll::summary::ParamRollSummary;
use crate::paramroll::verdict::{CheckVerdict, ParamRollVerdict};
use crate::rules::SimulatedRollBack;
use serde_json::Value;

pub struct SimView {
    pub comparison: String,
    pub charts: Vec<ChartView>,
    pub rows: Vec<Kv>,
    /// e.g. "✗ 3 critical, 1 assumed input".
    pub findings_line: String,
    pub findings_class: &'static str,
    pub findings: Vec<FindingRow>,
}

/// One dynamic finding, its severity as a word and a CSS class.
pub struct FindingRow {
    pub severity: &'static str,
    pub class: &'static str,
    pub message: String,
}

/// CSS class of a findings list by its worst severity.
pub fn findings_class(f: &[DynamicFinding]) -> &'static str {
    match worst(f) {
        Some(Severity::Critical) => "fail",
        Some(_) => "warn",
        None => "pass",
    }
}

pub fn finding_rows(f: &[DynamicFinding]) -> Vec<FindingRow> {
    f.iter()
        .map(|x| FindingRow {
            severity: x.severity.word(),
            class: match x.severity {
                Severity::Critical => "fail",
                _ => "warn",
            },
            message: x.message.clone(),
        })
        .collect()
}

pub struct ParamView {
    /// The typed verdict: Level 1, C1, C2, Level 2, the condition, the damping it rests on.
    pub verdict: Vec<Kv>,
    pub level1: Vec<Kv>,
    pub level2: Vec<Kv>,
    pub time_domain: Vec<Kv>,
    pub charts: Vec<ChartView>,
}

fn gust_rows(rows: &mut Vec<Kv>, what: &str, g: &GustSummary) {
    let end = match g.end {
        RunEnd::Completed => String::new(),
        e => format!(", {}", e.describe()),
    };
    let classical = match (&g.classical_max_heel_deg, &g.classical_status) {
        (Some(c), _) => f(Some(*c), 2),
        (None, st) => format!("not computed: {}", st.reason().unwrap_or("—")),
    };
    rows.push(kv(
        &format!("{what}: max heel [deg]"),
        format!(
            "{} at {} s (classical {classical}, φ2 {}) — {}{end}",
            f(Some(g.max_heel_deg), 2),
            f(Some(g.time_of_max_s), 1),
            f(Some(g.phi2_deg), 2),
            pass_word(g.pass).0
        ),
    ));
    rows.push(kv(
        &format!("{what}: start heel [deg], damping"),
        format!("{}, {}", f(Some(g.start_heel_deg), 2), g.damping),
    ));
}

pub fn weather_sim_view(cond: &str, s: &WeatherSimSummary, phi2: Option<f64>) -> SimView {
    let id = |k: &str| format!("{k}-{}", anchor(cond));
    let mut charts = vec![];
    let mut rows = vec![kv(
        if s.damping.assumed {
            "roll damping (ASSUMED)"
        } else {
            "roll damping"
        },
        s.damping.text.clone(),
    )];
    if let Some(g) = &s.gust {
        charts.push(
            ws::gust_chart(&id("gust"), "Gust roll history (rolled back, then gust)", g).into(),
        );
        gust_rows(&mut rows, "gust", g);
    }
    if let Some(why) = s.beam_sea_status.reason() {
        rows.push(kv("beam sea", format!("not evaluated: {why}")));
    }
    if let Some(b) = &s.beam_sea {
        charts.push(ws::beam_sea_chart(&id("beam-sea"), "Beam-sea roll response", b).into());
        rows.push(kv(
            "beam sea: φ1r / 0.7·φ1r / rule φ1 [deg]",
            format!(
                "{} / {} / {}",
                f(b.roll_amplitude_deg, 2),
                f(b.rollback_deg, 2),
                f(Some(b.rule_rollback_deg), 2)
            ),
        ));
        if let SimulatedRollBack::Unavailable { reason } = &b.simulated_rollback {
            rows.push(kv(
                "beam sea: simulated roll-back angle",
                format!("not available: {reason}"),
            ));
        }
        for p in b
            .response
            .iter()
            .filter(|p| p.status != ResponseStatus::Steady)
        {
            rows.push(kv(
                &format!("beam sea at ω/ω0 = {}", f(Some(p.omega_ratio), 3)),
                p.status.describe(p.amplitude_deg),
            ));
        }
        rows.push(kv(
            "beam sea: three-step roll-back [deg], steepness",
            format!(
                "{}, {}",
                match (b.three_step_rollback_deg, b.three_step_status.reason()) {
                    (Some(t), _) => f(Some(t), 2),
                    (None, why) => format!("not computed ({})", why.unwrap_or("—")),
                },
                f(Some(b.steepness), 4)
            ),
        ));
    }
    if let Some(g) = &s.sway_roll {
        charts.push(ws::gust_chart(&id("sway-roll"), "Coupled sway–roll gust response", g).into());
        gust_rows(&mut rows, "sway–roll", g);
    }
    if let Some(r) = &s.irregular {
        charts.push(
            ws::irregular_chart(
                &id("irregular"),
                "Irregular beam seas with gusty wind",
                r,
                phi2,
            )
            .into(),
        );
        let mean = r.max_heel_deg.iter().sum::<f64>() / r.max_heel_deg.len().max(1) as f64;
        let max = r
            .max_heel_deg
            .iter()
            .copied()
            .reduce(f64::max)
            .filter(|x| x.is_finite());
        rows.push(kv(
            "irregular: realisations × duration [s], seed",
            format!(
                "{} × {}, {}",
                r.realisations,
                f(Some(r.duration_s), 0),
                r.seed
            ),
        ));
        rows.push(kv(
            "irregular: Hs [m], T1 [s], wind [m/s]",
            format!(
                "{}, {}, {}",
                f(Some(r.hs_m), 2),
                f(Some(r.t1_s), 2),
                f(Some(r.wind_speed_m_s), 1)
            ),
        ));
        rows.push(kv(
            "irregular: max heel mean / largest [deg]",
            format!("{} / {}", f(Some(mean), 2), f(max, 2)),
        ));
        rows.push(kv(
            "irregular: exceeding φ2 / capsized / left the GZ curve",
            format!(
                "{} / {} / {} of {}",
                r.exceedances, r.capsizes, r.left_gz_curve, r.realisations
            ),
        ));
    }
    SimView {
        comparison: s.comparison.clone(),
        charts,
        rows,
        findings_line: summary_line(&s.findings),
        findings_class: findings_class(&s.findings),
        findings: finding_rows(&s.findings),
    }
}

/// Flattens a JSON value into `path: value` rows, numbers to 4 significant digits.
pub fn flatten(v: &Value) -> Vec<Kv> {
    let mut out = vec![];
    walk("", v, &mut out);
    out
}

fn walk(path: &str, v: &Value, out: &mut Vec<Kv>) {
    let join = |k: &str| {
        if path.is_empty() {
            k.to_string()
        } else {
            format!("{path}.{k}")
        }
    };
    match v {
        Value::Object(m) => m.iter().for_each(|(k, x)| walk(&join(k), x, out)),
        Value::Array(a) if a.iter().all(|x| !x.is_object() && !x.is_array()) && a.len() <= 12 => {
            out.push(kv(
                path,
                a.iter().map(scalar).collect::<Vec<_>>().join(", "),
            ))
        }
        Value::Array(a) if a.len() > 40 => out.push(kv(path, format!("({} values)", a.len()))),
        Value::Array(a) => a
            .iter()
            .enumerate()
            .for_each(|(i, x)| walk(&join(&i.to_string()), x, out)),
        Value::Null => {}
        x => out.push(kv(path, scalar(x))),
    }
}

fn scalar(v: &Value) -> String {
    match v {
        Value::Number(n) => match n.as_f64() {
            Some(x) if n.is_f64() => sig4(x),
            _ => n.to_string(),
        },
        Value::String(s) => s.clone(),
        Value::Bool(b) => (if *b { "yes" } else { "no" }).into(),
        Value::Null => "—".into(),
        other => other.to_string(),
    }
}

/// Four significant digits, no exponent for ordinary magnitudes; `0` for either zero, a dash
/// for a value that is not a number.
pub fn sig4(x: f64) -> String {
    if x == 0.0 {
        return "0".into();
    }
    if !x.is_finite() {
        return "—".into();
    }
    let mag = x.abs().log10().floor() as i32;
    if !(-4..=6).contains(&mag) {
        return format!("{x:.3e}");
    }
    let digits = (3 - mag).max(0) as usize;
    format!("{x:.digits$}")
}

pub fn paramroll_view(cond: &str, p: &ParamRollSummary) -> ParamView {
    let id = |k: &str| format!("{k}-{}", anchor(cond));
    let mut charts: Vec<ChartView> = vec![];
    if !p.gm_vs_crest.is_empty() {
        charts.push(pr::gm_crest_chart(&id("gm-crest"), &p.gm_vs_crest).into());
    }
    if !p.ince_strutt.boundary.is_empty() || !p.ince_strutt.operating_points.is_empty() {
        charts.push(pr::ince_strutt_chart(&id("ince-strutt"), &p.ince_strutt).into());
    }
    if !p.onset_map.is_empty() {
        charts.push(pr::onset_chart(&id("onset"), &p.onset_map).into());
    }
    if !p.roll_history.time_s.is_empty() {
        charts.push(
            pr::roll_history_chart(
                &id("param-roll"),
                "Parametric roll time history",
                &p.roll_history,
            )
            .into(),
        );
    }
    ParamView {
        verdict: verdict_rows(&p.verdict),
        level1: flatten(&json_of(&p.level1)),
        level2: flatten(&json_of(&p.level2)),
        time_domain: flatten(&json_of(&p.time_domain)),
        charts,
    }
}

/// The typed parametric-roll verdict as rows.
pub fn verdict_rows(v: &ParamRollVerdict) -> Vec<Kv> {
    let check = |c: &CheckVerdict| {
        let value = c.value.map_or("—".into(), sig4);
        kv(
            &format!("Level 2 {} (≤ {})", c.check, sig4(c.threshold)),
            format!("{value} → {}", c.verdict.words()),
        )
    };
    vec![
        kv("Level 1", v.level1.words()),
        check(&v.level2.c1),
        check(&v.level2.c2),
        kv("Level 2", v.level2.verdict.words()),
        kv(
            "parametric roll (condition)",
            format!(
                "{} (decided by {})",
                v.overall.words(),
                match v.decided_by {
                    crate::paramroll::verdict::DecidedBy::Level1 => "Level 1",
                    crate::paramroll::verdict::DecidedBy::Level2 => "Level 2",
                }
            ),
        ),
        kv(
            if v.damping.assumed {
                "roll damping (ASSUMED)"
            } else {
                "roll damping"
            },
            v.damping.text.clone(),
        ),
    ]
}

/// A typed stage result as the generic key–value table shows it.
fn json_of<T: serde::Serialize>(v: &T) -> Value {
    serde_json::to_value(v).unwrap_or(Value::Null)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn four_significant_digits() {
        assert_eq!(sig4(0.0123456), "0.01235");
        assert_eq!(sig4(123.456), "123.5");
        assert_eq!(sig4(-2.0), "-2.000");
        assert_eq!(sig4(1.5e-7), "1.500e-7");
        assert_eq!(
            (sig4(-0.0), sig4(f64::NAN), sig4(f64::INFINITY)),
            ("0".into(), "—".into(), "—".into())
        );
        // the report's fixed decimals: a value that rounds to zero has no sign
        use crate::report::view::f;
        assert_eq!(f(Some(-1e-12), 3), "0.000");
        assert_eq!(f(Some(-0.0), 1), "0.0");
        assert_eq!(f(Some(-0.0006), 3), "-0.001");
        assert_eq!(f(Some(f64::NAN), 3), "—");
    }

    #[test]
    fn flattening_names_each_leaf() {
        let v = serde_json::json!({"a": {"b": 1.23456, "c": [1, 2]}, "pass": true});
        let rows = flatten(&v);
        let keys: Vec<_> = rows.iter().map(|r| r.key.as_str()).collect();
        assert_eq!(keys, ["a.b", "a.c", "pass"]);
        assert_eq!(rows[0].value, "1.235");
        assert_eq!(rows[1].value, "1, 2");
    }
}
