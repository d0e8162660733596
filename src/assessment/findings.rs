//! The findings of the simulated weather criterion as verdicts of their own, beside the
//! rule's (which stays the rule's): capsizes, exceedances of φ2, a simulated roll-back angle
//! above the rule's φ1, parts not evaluated, and inputs the simulation assumed.

use super::dynamic::{ResponseStatus, RunEnd, WeatherSimSummary};
use crate::rules::SimulatedRollBack;
use serde::Serialize;

/// How much a finding weighs, most severe first.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, schemars::JsonSchema)]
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
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, schemars::JsonSchema)]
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
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
#[serde(tag = "finding", rename_all = "snake_case")]
pub enum Finding {
    /// A gust scenario capsized.
    GustCapsize {
        /// Which gust scenario.
        scenario: GustScenario,
        /// Time of the event, s.
        time_s: f64,
        /// Heel then, deg.
        heel_deg: f64,
    },
    /// A gust scenario left the computed GZ curve.
    GustLeftGzCurve {
        /// Which gust scenario.
        scenario: GustScenario,
        /// Time of the event, s.
        time_s: f64,
        /// Heel then, deg.
        heel_deg: f64,
    },
    /// A gust scenario heeled beyond φ2.
    GustAbovePhi2 {
        /// Which gust scenario.
        scenario: GustScenario,
        /// Largest heel, deg.
        max_heel_deg: f64,
        /// φ2 of the weather criterion, deg.
        phi2_deg: f64,
    },
    /// Regular beam seas (Circ.1200 §4): runs that capsized or left the GZ curve.
    BeamSeaCapsize {
        /// The frequencies, ω/ω0.
        omega_ratios: Vec<f64>,
        /// Times of the events, s.
        times_s: Vec<f64>,
    },
    /// Regular beam seas: frequencies without a steady state.
    BeamSeaNotSteady {
        /// The frequencies, ω/ω0.
        omega_ratios: Vec<f64>,
    },
    /// The beam-sea roll-back angle was not evaluated.
    BeamSeaNotEvaluated {
        /// Why.
        reason: String,
    },
    /// The simulated roll-back angle 0.7·φ1r exceeds the rule's φ1.
    RollBackAboveRule {
        /// The simulated roll-back angle 0.7·φ1r, deg.
        simulated_deg: f64,
        /// The rule's φ1, deg.
        rule_deg: f64,
        /// Simulated minus rule, deg.
        excess_deg: f64,
        /// Some frequencies capsized: the simulated angle is only a lower bound.
        lower_bound: bool,
    },
    /// Irregular seas: realisations that capsized.
    IrregularCapsizes {
        /// Realisations that capsized.
        capsizes: usize,
        /// Realisations run.
        realisations: usize,
        /// Times of the events, s.
        times_s: Vec<f64>,
    },
    /// Irregular seas: realisations that left the computed GZ curve.
    IrregularLeftGzCurve {
        /// Realisations that left the curve.
        count: usize,
        /// Realisations run.
        realisations: usize,
    },
    /// Irregular seas: realisations whose largest heel exceeded φ2.
    IrregularAbovePhi2 {
        /// Realisations above φ2.
        exceedances: usize,
        /// Realisations run.
        realisations: usize,
        /// φ2 of the weather criterion, deg.
        phi2_deg: f64,
        /// The largest heel over the realisations, deg.
        largest_deg: f64,
    },
    /// The roll damping was assumed.
    DampingAssumed {
        /// What was assumed and why (the damping policy's sentence).
        description: String,
    },
}

/// One finding: its severity, what and the numbers, and a sentence.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct DynamicFinding {
    /// How serious it is.
    pub severity: Severity,
    /// What was found, with its numbers.
    #[serde(flatten)]
    pub finding: Finding,
    /// One sentence saying it.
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
                description: s.damping.text.clone(),
            },
            format!("roll damping: {}", s.damping.text),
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::assessment::dynamic::*;
    use crate::dynamics::damping_policy::{DampingSource, ResolvedDamping};
    use crate::dynamics::history::TimeHistory;

    /// A simulated weather criterion with nothing adverse but an assumed damping.
    fn quiet() -> WeatherSimSummary {
        let gust = GustSummary {
            max_heel_deg: 20.0,
            time_of_max_s: 5.0,
            classical_max_heel_deg: Some(22.0),
            classical_status: ValueStatus::Computed,
            phi2_deg: 50.0,
            pass: true,
            capsize_time_s: None,
            end: RunEnd::Completed,
            start_heel_deg: -15.0,
            damping: "linear ζ = 0.05".into(),
            history: TimeHistory::default(),
        };
        WeatherSimSummary {
            gust: Some(gust.clone()),
            sway_roll: Some(gust),
            beam_sea: Some(BeamSeaSummary {
                roll_amplitude_deg: Some(20.0),
                rollback_deg: Some(14.0),
                peak_omega_ratio: Some(1.0),
                simulated_rollback: SimulatedRollBack::Computed {
                    phi1_deg: 14.0,
                    phi1r_deg: 20.0,
                    peak_omega_ratio: 1.0,
                    damping: "linear ζ = 0.05".into(),
                    damping_assumed: true,
                },
                rule_rollback_deg: 15.0,
                three_step_rollback_deg: Some(14.5),
                three_step_status: ValueStatus::Computed,
                steepness: 0.05,
                response: vec![ResponsePoint {
                    omega_ratio: 1.0,
                    amplitude_deg: Some(20.0),
                    status: ResponseStatus::Steady,
                }],
            }),
            beam_sea_status: ValueStatus::Computed,
            irregular: Some(IrregularSummary {
                realisations: 20,
                duration_s: 3600.0,
                seed: 1,
                max_heel_deg: vec![30.0; 20],
                runs: vec![RunEnd::Completed; 20],
                exceedances: 0,
                phi2_deg: 50.0,
                capsizes: 0,
                left_gz_curve: 0,
                hs_m: 9.0,
                t1_s: 10.0,
                wind_speed_m_s: 26.0,
            }),
            damping: ResolvedDamping {
                source: DampingSource::Assumed {
                    zeta: 0.05,
                    reason: "test".into(),
                },
                assumed: true,
                text: "ASSUMED linear ζ = 0.05 (test)".into(),
                omega0_rad_s: 0.5,
            },
            findings: vec![],
            comparison: String::new(),
            warnings: vec![],
        }
    }

    #[test]
    fn capsizes_exceedances_and_assumed_damping_are_findings_with_their_numbers() {
        let mut s = quiet();
        // the demo: nothing adverse but its assumed damping
        let f = findings(&s);
        assert_eq!(f.len(), 1);
        assert_eq!(f[0].severity, Severity::AssumedInput);
        assert_eq!(summary_line(&f), "~ 1 assumed input");
        let b = s.beam_sea.as_mut().unwrap();
        b.response.push(ResponsePoint {
            omega_ratio: 1.05,
            amplitude_deg: None,
            status: ResponseStatus::Capsized {
                time_s: 412.0,
                heel_deg: 71.0,
            },
        });
        b.rule_rollback_deg = 1.0;
        let i = s.irregular.as_mut().unwrap();
        i.exceedances = 20;
        i.capsizes = 1;
        i.runs[3] = RunEnd::Capsized {
            time_s: 99.5,
            heel_deg: 80.0,
        };
        s.gust.as_mut().unwrap().end = RunEnd::Capsized {
            time_s: 7.25,
            heel_deg: 75.0,
        };
        let f = findings(&s);
        let kinds: Vec<_> = f.iter().map(|x| (x.severity, &x.finding)).collect();
        assert!(matches!(
            kinds[0],
            (
                Severity::Critical,
                Finding::GustCapsize {
                    scenario: GustScenario::Gust,
                    time_s: 7.25,
                    ..
                }
            )
        ));
        assert!(f.iter().any(|x| x.finding
            == Finding::BeamSeaCapsize {
                omega_ratios: vec![1.05],
                times_s: vec![412.0]
            }));
        assert!(f.iter().any(|x| matches!(
            x.finding,
            Finding::IrregularAbovePhi2 {
                exceedances: 20,
                realisations: 20,
                ..
            }
        )));
        assert!(f.iter().any(|x| x.finding
            == Finding::IrregularCapsizes {
                capsizes: 1,
                realisations: 20,
                times_s: vec![99.5]
            }));
        assert!(f.iter().any(|x| matches!(
            &x.finding,
            Finding::RollBackAboveRule { rule_deg, .. } if *rule_deg == 1.0
        )));
        // most severe first
        assert!(f.windows(2).all(|w| w[0].severity <= w[1].severity));
        assert_eq!(worst(&f), Some(Severity::Critical));
        assert!(summary_line(&f).starts_with("✗ 4 critical, 1 warning, 1 assumed input"));
        let j = serde_json::to_value(&f[0]).unwrap();
        assert_eq!(j["severity"], "critical");
        assert_eq!(j["finding"], "gust_capsize");
        assert_eq!(j["time_s"], 7.25);
        assert!(f.iter().all(|x| !x.message.contains("NaN")));
    }
}
