//! The findings of the simulated weather criterion as verdicts of their own, beside the
//! rule's (which stays the rule's): capsizes, exceedances of φ2, a simulated roll-back angle
//! above the rule's φ1, parts not evaluated, and inputs the simulation assumed.

use super::dynamic::{ResponseStatus, RunEnd, WeatherSimSummary};
use crate::rules::SimulatedRollBack;
use serde::Serialize;

/// How much a finding weighs, most severe first.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Severity {
    /// The simulated ship capsized, left its GZ curve or exceeded φ2.
    Critical,
    /// The simulation is less favourable than the rule, or part of it was not evaluated.
    Warning,
    /// An input of the simulation was assumed rather than computed or given.
    AssumedInput,
}

impl Severity {
    /// Word with symbol, readable without colour.
    pub fn word(self) -> &'static str {
        match self {
            Self::Critical => "✗ CRITICAL",
            Self::Warning => "! WARNING",
            Self::AssumedInput => "~ ASSUMED INPUT",
        }
    }
}

/// A gust scenario.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum GustScenario {
    /// 1-DOF roll from the roll-back angle under lw2.
    Gust,
    /// Coupled sway–roll under the gust force.
    SwayRollGust,
}

impl GustScenario {
    fn label(self) -> &'static str {
        match self {
            Self::Gust => "gust",
            Self::SwayRollGust => "sway–roll gust",
        }
    }
}

/// What was found, with its numbers.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "finding", rename_all = "snake_case")]
pub enum Finding {
    GustCapsize {
        scenario: GustScenario,
        time_s: f64,
        heel_deg: f64,
    },
    GustLeftGzCurve {
        scenario: GustScenario,
        time_s: f64,
        heel_deg: f64,
    },
    GustAbovePhi2 {
        scenario: GustScenario,
        max_heel_deg: f64,
        phi2_deg: f64,
    },
    /// Regular beam seas (Circ.1200 §4): runs that capsized or left the GZ curve.
    BeamSeaCapsize {
        omega_ratios: Vec<f64>,
        times_s: Vec<f64>,
    },
    BeamSeaNotSteady {
        omega_ratios: Vec<f64>,
    },
    BeamSeaNotEvaluated {
        reason: String,
    },
    /// The simulated roll-back angle 0.7·φ1r exceeds the rule's φ1.
    RollBackAboveRule {
        simulated_deg: f64,
        rule_deg: f64,
        excess_deg: f64,
        /// Some frequencies capsized: the simulated angle is only a lower bound.
        lower_bound: bool,
    },
    IrregularCapsizes {
        capsizes: usize,
        realisations: usize,
        times_s: Vec<f64>,
    },
    IrregularLeftGzCurve {
        count: usize,
        realisations: usize,
    },
    IrregularAbovePhi2 {
        exceedances: usize,
        realisations: usize,
        phi2_deg: f64,
        largest_deg: f64,
    },
    DampingAssumed {
        source: String,
        description: String,
    },
}

/// One finding: its severity, what and the numbers, and a sentence.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DynamicFinding {
    pub severity: Severity,
    #[serde(flatten)]
    pub finding: Finding,
    pub message: String,
}

fn push(out: &mut Vec<DynamicFinding>, severity: Severity, finding: Finding, message: String) {
    out.push(DynamicFinding {
        severity,
        finding,
        message,
    });
}

fn list(v: &[f64], digits: usize) -> String {
    v.iter()
        .map(|x| format!("{x:.digits$}"))
        .collect::<Vec<_>>()
        .join(", ")
}

fn gust_findings(
    out: &mut Vec<DynamicFinding>,
    scenario: GustScenario,
    g: &super::dynamic::GustSummary,
) {
    let what = scenario.label();
    match g.end {
        RunEnd::Capsized { time_s, heel_deg } => push(
            out,
            Severity::Critical,
            Finding::GustCapsize {
                scenario,
                time_s,
                heel_deg,
            },
            format!("{what} from the roll-back angle: capsized at t = {time_s:.1} s"),
        ),
        RunEnd::LeftGzCurve { time_s, heel_deg } => push(
            out,
            Severity::Critical,
            Finding::GustLeftGzCurve {
                scenario,
                time_s,
                heel_deg,
            },
            format!(
                "{what} from the roll-back angle: heel {heel_deg:.1}° beyond the computed GZ \
                 curve at t = {time_s:.1} s (not evaluated further)"
            ),
        ),
        RunEnd::Completed if g.max_heel_deg >= g.phi2_deg => push(
            out,
            Severity::Critical,
            Finding::GustAbovePhi2 {
                scenario,
                max_heel_deg: g.max_heel_deg,
                phi2_deg: g.phi2_deg,
            },
            format!(
                "{what} from the roll-back angle: maximum heel {:.2}° reaches φ2 = {:.2}°",
                g.max_heel_deg, g.phi2_deg
            ),
        ),
        RunEnd::Completed => {}
    }
}

/// The findings of one simulated weather criterion, most severe first (stable within a
/// severity: gust, sway–roll, beam seas, irregular seas, damping).
pub fn findings(s: &WeatherSimSummary) -> Vec<DynamicFinding> {
    let mut out = Vec::new();
    if let Some(g) = &s.gust {
        gust_findings(&mut out, GustScenario::Gust, g);
    }
    if let Some(g) = &s.sway_roll {
        gust_findings(&mut out, GustScenario::SwayRollGust, g);
    }
    if let Some(reason) = s.beam_sea_status.reason() {
        push(
            &mut out,
            Severity::Warning,
            Finding::BeamSeaNotEvaluated {
                reason: reason.into(),
            },
            format!("regular beam seas not evaluated: {reason}"),
        );
    }
    if let Some(b) = &s.beam_sea {
        let (mut ratios, mut times) = (Vec::new(), Vec::new());
        let mut unsteady = Vec::new();
        for p in &b.response {
            match p.status {
                ResponseStatus::Capsized { time_s, .. }
                | ResponseStatus::LeftGzCurve { time_s, .. } => {
                    ratios.push(p.omega_ratio);
                    times.push(time_s);
                }
                ResponseStatus::NotSteady => unsteady.push(p.omega_ratio),
                ResponseStatus::Steady => {}
            }
        }
        if !ratios.is_empty() {
            let message = format!(
                "regular beam seas (Circ.1200 steepness {:.4}): capsized or left the GZ curve \
                 at ω/ω0 = {} (t = {} s)",
                b.steepness,
                list(&ratios, 3),
                list(&times, 1)
            );
            push(
                &mut out,
                Severity::Critical,
                Finding::BeamSeaCapsize {
                    omega_ratios: ratios.clone(),
                    times_s: times,
                },
                message,
            );
        }
        if !unsteady.is_empty() {
            let message = format!(
                "regular beam seas: no steady state at ω/ω0 = {}",
                list(&unsteady, 3)
            );
            push(
                &mut out,
                Severity::Warning,
                Finding::BeamSeaNotSteady {
                    omega_ratios: unsteady,
                },
                message,
            );
        }
        if let Some(sim) = b.rollback_deg.filter(|r| *r > b.rule_rollback_deg) {
            let lower_bound = !matches!(b.simulated_rollback, SimulatedRollBack::Computed { .. });
            push(
                &mut out,
                Severity::Warning,
                Finding::RollBackAboveRule {
                    simulated_deg: sim,
                    rule_deg: b.rule_rollback_deg,
                    excess_deg: sim - b.rule_rollback_deg,
                    lower_bound,
                },
                format!(
                    "simulated roll-back angle 0.7·φ1r = {sim:.2}°{} exceeds the rule's φ1 = \
                     {:.2}° by {:.2}°",
                    if lower_bound { " (a lower bound)" } else { "" },
                    b.rule_rollback_deg,
                    sim - b.rule_rollback_deg
                ),
            );
        }
    }
    if let Some(i) = &s.irregular {
        let times: Vec<f64> = i
            .runs
            .iter()
            .filter_map(|r| match r {
                RunEnd::Capsized { time_s, .. } => Some(*time_s),
                _ => None,
            })
            .collect();
        let sea = format!(
            "irregular beam seas (sea state chosen by the tool: JONSWAP Hs {} m, gusts about {} m/s)",
            i.hs_m, i.wind_speed_m_s
        );
        if i.capsizes > 0 {
            push(
                &mut out,
                Severity::Critical,
                Finding::IrregularCapsizes {
                    capsizes: i.capsizes,
                    realisations: i.realisations,
                    times_s: times,
                },
                format!(
                    "{sea}: capsized in {} of {} realisations",
                    i.capsizes, i.realisations
                ),
            );
        }
        if i.left_gz_curve > 0 {
            push(
                &mut out,
                Severity::Critical,
                Finding::IrregularLeftGzCurve {
                    count: i.left_gz_curve,
                    realisations: i.realisations,
                },
                format!(
                    "{sea}: {} of {} realisations rolled beyond the computed GZ curve (not \
                     evaluated further)",
                    i.left_gz_curve, i.realisations
                ),
            );
        }
        if i.exceedances > 0 {
            let largest = i
                .max_heel_deg
                .iter()
                .copied()
                .fold(f64::NEG_INFINITY, f64::max);
            push(
                &mut out,
                Severity::Critical,
                Finding::IrregularAbovePhi2 {
                    exceedances: i.exceedances,
                    realisations: i.realisations,
                    phi2_deg: i.phi2_deg,
                    largest_deg: largest,
                },
                format!(
                    "{sea}: maximum heel above φ2 = {:.2}° in {} of {} realisations (largest \
                     {largest:.1}°)",
                    i.phi2_deg, i.exceedances, i.realisations
                ),
            );
        }
    }
    if s.damping.assumed {
        push(
            &mut out,
            Severity::AssumedInput,
            Finding::DampingAssumed {
                source: s.damping.source.clone(),
                description: s.damping.description.clone(),
            },
            format!(
                "roll damping assumed, not computed: {}",
                s.damping.description
            ),
        );
    }
    out.sort_by_key(|f| f.severity);
    out
}

/// The findings in one line per severity count, e.g. "✗ 3 critical, 1 warning, 1 assumed
/// input"; "✓ no adverse findings" when there are none.
pub fn summary_line(f: &[DynamicFinding]) -> String {
    let n = |s: Severity| f.iter().filter(|x| x.severity == s).count();
    let (c, w, a) = (
        n(Severity::Critical),
        n(Severity::Warning),
        n(Severity::AssumedInput),
    );
    if f.is_empty() {
        return "✓ no adverse findings".into();
    }
    let mut parts = Vec::new();
    if c > 0 {
        parts.push(format!("{c} critical"));
    }
    if w > 0 {
        parts.push(format!("{w} warning{}", if w == 1 { "" } else { "s" }));
    }
    if a > 0 {
        parts.push(format!(
            "{a} assumed input{}",
            if a == 1 { "" } else { "s" }
        ));
    }
    let sym = if c > 0 {
        "✗"
    } else if w > 0 {
        "!"
    } else {
        "~"
    };
    format!("{sym} {}", parts.join(", "))
}

/// Worst severity of a list (`None`: no findings).
pub fn worst(f: &[DynamicFinding]) -> Option<Severity> {
    f.iter().map(|x| x.severity).min()
}
