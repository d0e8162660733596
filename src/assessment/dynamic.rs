//! The dynamic results an assessment carries beside the classical ones, as plain data with
//! the JSON keys the issues name. The dynamics and parametric-roll stages fill them; the
//! report draws them. Angles in degrees, times in seconds.

use crate::dynamics::history::TimeHistory;
use crate::dynamics::march::Stop;
use crate::rules::SimulatedRollBack;
use serde::Serialize;

/// How a simulated run ended.
#[derive(Debug, Clone, Copy, Serialize, PartialEq, schemars::JsonSchema)]
#[serde(tag = "status", rename_all = "snake_case")]
pub enum RunEnd {
    /// Ran for its whole duration.
    Completed,
    /// Heel beyond the vanishing angle.
    Capsized { time_s: f64, heel_deg: f64 },
    /// Heel beyond the computed GZ curve: not evaluated after `time_s`.
    LeftGzCurve { time_s: f64, heel_deg: f64 },
}

impl RunEnd {
    pub(crate) fn from_stop(stop: Option<Stop>) -> Self {
        match stop {
            None => Self::Completed,
            Some(Stop::Capsize { time_s, heel_deg }) => Self::Capsized { time_s, heel_deg },
            Some(Stop::OutOfRange { time_s, heel_deg }) => Self::LeftGzCurve { time_s, heel_deg },
        }
    }

    /// e.g. "capsized at t = 412.0 s (heel 61.3°)".
    pub fn describe(&self) -> String {
        match self {
            Self::Completed => "ran to the end".into(),
            Self::Capsized { time_s, heel_deg } => {
                format!("capsized at t = {time_s:.1} s (heel {heel_deg:.1}°)")
            }
            Self::LeftGzCurve { time_s, heel_deg } => format!(
                "left the computed GZ curve at t = {time_s:.1} s (heel {heel_deg:.1}°): not evaluated further"
            ),
        }
    }
}

/// Whether a derived value was computed, and why not.
#[derive(Debug, Clone, Serialize, PartialEq, schemars::JsonSchema)]
#[serde(tag = "status", rename_all = "snake_case")]
pub enum ValueStatus {
    Computed,
    NotComputed { reason: String },
}

impl ValueStatus {
    pub fn reason(&self) -> Option<&str> {
        match self {
            Self::Computed => None,
            Self::NotComputed { reason } => Some(reason),
        }
    }
}

/// Whether a dynamic stage ran for a condition.
#[derive(Debug, Clone, Serialize, PartialEq, schemars::JsonSchema)]
#[serde(tag = "status", rename_all = "snake_case")]
pub enum StageStatus {
    /// The command did not ask for it (e.g. `assess` without dynamics).
    NotRequested,
    Run,
    /// Asked for, but it could not run.
    Failed {
        reason: String,
    },
}

/// A gust scenario simulated in the time domain (scenarios 1 and 2).
#[derive(Debug, Clone, Serialize, PartialEq, schemars::JsonSchema)]
pub struct GustSummary {
    /// Largest heel until the run ended (see `end`).
    pub max_heel_deg: f64,
    /// Time of that heel, s.
    pub time_of_max_s: f64,
    /// The classical dynamic-lever angle (where the energy balance closes); see
    /// `classical_status` when absent.
    pub classical_max_heel_deg: Option<f64>,
    /// Whether the classical angle was computed, and why not.
    pub classical_status: ValueStatus,
    /// φ2 of the weather criterion (IS Code 2008 Part A 2.3), deg.
    pub phi2_deg: f64,
    /// Completed without capsize and below φ2.
    pub pass: bool,
    /// Time of capsize, when it capsized.
    pub capsize_time_s: Option<f64>,
    /// How the run ended.
    pub end: RunEnd,
    /// Heel the gust starts from (windward, the roll-back angle), deg.
    pub start_heel_deg: f64,
    /// The damping and where it came from.
    pub damping: String,
    /// The heel time history.
    pub history: TimeHistory,
}

/// One frequency of the regular beam-sea response.
#[derive(Debug, Clone, Serialize, PartialEq, schemars::JsonSchema)]
pub struct ResponsePoint {
    /// Wave frequency over the natural roll frequency, ω/ω0.
    pub omega_ratio: f64,
    /// Steady roll amplitude; `None` when the run stopped (see `status`).
    pub amplitude_deg: Option<f64>,
    /// Steady, or why not.
    pub status: ResponseStatus,
}

#[derive(Debug, Clone, Copy, Serialize, PartialEq, schemars::JsonSchema)]
#[serde(tag = "status", rename_all = "snake_case")]
pub enum ResponseStatus {
    Steady,
    /// No steady state within the run's limit: the amplitude of its last period.
    NotSteady,
    Capsized {
        time_s: f64,
        heel_deg: f64,
    },
    LeftGzCurve {
        time_s: f64,
        heel_deg: f64,
    },
}

impl ResponseStatus {
    /// The amplitude, or what happened instead (for text).
    pub fn describe(&self, amplitude_deg: Option<f64>) -> String {
        let a = amplitude_deg.map_or("—".into(), |a| format!("{a:.2}°"));
        match self {
            Self::Steady => format!("amplitude {a}"),
            Self::NotSteady => format!("amplitude {a} (no steady state)"),
            Self::Capsized { time_s, .. } => format!("capsized at t = {time_s:.1} s"),
            Self::LeftGzCurve { time_s, heel_deg } => {
                format!("left the GZ curve at t = {time_s:.1} s (heel {heel_deg:.1}°)")
            }
        }
    }
}

/// Resonant beam seas and the simulated roll-back angle (MSC.1/Circ.1200 §4).
#[derive(Debug, Clone, Serialize, PartialEq, schemars::JsonSchema)]
pub struct BeamSeaSummary {
    /// Peak steady roll amplitude φ1r over the frequencies that reached a steady state
    /// (`None`: none did).
    pub roll_amplitude_deg: Option<f64>,
    /// 0.7 × that peak.
    pub rollback_deg: Option<f64>,
    /// ω/ω0 of the peak.
    pub peak_omega_ratio: Option<f64>,
    /// The simulated roll-back angle as the `simulated` outside-range policy takes it:
    /// computed only when every frequency reached a steady state.
    pub simulated_rollback: SimulatedRollBack,
    /// The rule's 109·k·X1·X2·√(r·s).
    pub rule_rollback_deg: f64,
    /// The roll-back angle by Circ.1200 §4.6's three-step method with Bertin's N, deg.
    pub three_step_rollback_deg: Option<f64>,
    /// Whether the three-step angle was computed, and why not.
    pub three_step_status: ValueStatus,
    /// Wave steepness s of Circ.1200 Table 4.5.1 at T_φ.
    pub steepness: f64,
    /// The steady response at each frequency.
    pub response: Vec<ResponsePoint>,
}

/// Irregular beam seas with gusty wind, N seeded realisations.
#[derive(Debug, Clone, Serialize, PartialEq, schemars::JsonSchema)]
pub struct IrregularSummary {
    /// Number of seeded realisations.
    pub realisations: usize,
    /// Length of each, s.
    pub duration_s: f64,
    /// Seed of the realisations.
    pub seed: u64,
    /// Largest leeward heel of each realisation until it ended (see `runs`).
    pub max_heel_deg: Vec<f64>,
    /// How each realisation ended.
    pub runs: Vec<RunEnd>,
    /// Realisations whose maximum heel exceeded φ2.
    pub exceedances: usize,
    /// φ2 of the weather criterion, deg.
    pub phi2_deg: f64,
    /// Realisations that capsized.
    pub capsizes: usize,
    /// Realisations that left the computed GZ curve.
    pub left_gz_curve: usize,
    /// Significant wave height H_s, m.
    pub hs_m: f64,
    /// Mean period T1 of the JONSWAP spectrum, s.
    pub t1_s: f64,
    /// Mean wind speed, m/s.
    pub wind_speed_m_s: f64,
}

/// The weather criterion simulated.
#[derive(Debug, Clone, Serialize, PartialEq, schemars::JsonSchema)]
pub struct WeatherSimSummary {
    /// Scenario 1: the 1-DOF gust from the roll-back angle.
    pub gust: Option<GustSummary>,
    /// Scenario 2: the gust on the sway–roll model.
    pub sway_roll: Option<GustSummary>,
    /// Scenario 3: resonant regular beam seas.
    pub beam_sea: Option<BeamSeaSummary>,
    /// Whether the beam-sea scenario ran, and why not.
    pub beam_sea_status: ValueStatus,
    /// Scenario 4: irregular beam seas with gusty wind.
    pub irregular: Option<IrregularSummary>,
    /// Verdicts of the simulation, beside the rule's (see `findings.rs`).
    pub findings: Vec<super::findings::DynamicFinding>,
    /// One sentence: which is more conservative for this ship and by how much.
    pub comparison: String,
    /// The roll damping the simulation used and where it came from (`assumed` flag).
    pub damping: crate::dynamics::damping_policy::ResolvedDamping,
    /// What the simulation assumed or could not do.
    pub warnings: Vec<String>,
}
