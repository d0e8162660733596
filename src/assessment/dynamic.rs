//! The dynamic results an assessment carries beside the classical ones, as plain data with
//! the JSON keys the issues name. The dynamics and parametric-roll stages fill them; the
//! report draws them. Angles in degrees, times in seconds.

use serde::Serialize;

/// A sampled time history (for charts).
#[derive(Debug, Clone, Default, Serialize, PartialEq)]
pub struct TimeHistory {
    pub time_s: Vec<f64>,
    pub heel_deg: Vec<f64>,
}

/// A gust scenario simulated in the time domain (issue 4, scenarios 1 and 2).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct GustSummary {
    pub max_heel_deg: f64,
    pub time_of_max_s: f64,
    /// The classical dynamic-lever angle (where the energy balance closes).
    pub classical_max_heel_deg: Option<f64>,
    pub phi2_deg: f64,
    pub pass: bool,
    /// Time of capsize, when it capsized.
    pub capsize_time_s: Option<f64>,
    pub start_heel_deg: f64,
    pub damping: String,
    pub history: TimeHistory,
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ResponsePoint {
    pub omega_ratio: f64,
    pub amplitude_deg: f64,
}

/// Resonant beam seas and the simulated roll-back angle (MSC.1/Circ.1200 §4).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct BeamSeaSummary {
    /// Peak steady roll amplitude φ1r.
    pub roll_amplitude_deg: f64,
    /// Simulated roll-back angle 0.7·φ1r.
    pub rollback_deg: f64,
    /// The rule's 109·k·X1·X2·√(r·s).
    pub rule_rollback_deg: f64,
    pub three_step_rollback_deg: Option<f64>,
    pub steepness: f64,
    pub response: Vec<ResponsePoint>,
}

/// Irregular beam seas with gusty wind, N seeded realisations.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct IrregularSummary {
    pub realisations: usize,
    pub duration_s: f64,
    pub seed: u64,
    pub max_heel_deg: Vec<f64>,
    /// Realisations whose maximum heel exceeded φ2.
    pub exceedances: usize,
    pub capsizes: usize,
    pub hs_m: f64,
    pub t1_s: f64,
    pub wind_speed_m_s: f64,
}

/// The weather criterion simulated (issue 4).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct WeatherSimSummary {
    pub gust: Option<GustSummary>,
    pub sway_roll: Option<GustSummary>,
    pub beam_sea: Option<BeamSeaSummary>,
    pub irregular: Option<IrregularSummary>,
    /// One sentence: which is more conservative for this ship and by how much.
    pub comparison: String,
    /// The roll damping the simulation used and where it came from (`assumed` flag).
    pub damping: crate::dynamics::damping_policy::ResolvedDamping,
    pub warnings: Vec<String>,
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct CrestPoint {
    pub crest_from_ap_m: f64,
    pub gm_m: f64,
}

/// One point of an onset map (speed × wave height).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct OnsetPoint {
    /// "head" or "following".
    pub heading: String,
    pub speed_kn: f64,
    pub wave_height_m: f64,
    pub roll_amplitude_deg: f64,
    pub onset_periods: Option<f64>,
}

/// An operating point on the Ince–Strutt chart.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct OperatingPoint {
    pub label: String,
    /// ω_e / ω_φ.
    pub frequency_ratio: f64,
    /// h = ΔGM / GM.
    pub h: f64,
}

/// The Ince–Strutt chart as a boundary curve and the ship's operating points.
#[derive(Debug, Clone, Default, Serialize, PartialEq)]
pub struct InceStruttSummary {
    pub zeta: f64,
    /// Boundary of the first (principal) instability region: (ω_e/ω_φ, h) pairs.
    pub boundary: Vec<[f64; 2]>,
    pub operating_points: Vec<OperatingPoint>,
}

/// Parametric-roll screening (issue 5). `verdict` is the typed outcome (Level 1, Level 2 with
/// C1 and C2, the condition, the damping it rests on); `level1`, `level2` and `time_domain`
/// hold the stages' own serialised results.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ParamRollSummary {
    pub verdict: crate::paramroll::verdict::ParamRollVerdict,
    pub level1: serde_json::Value,
    pub level2: serde_json::Value,
    pub time_domain: serde_json::Value,
    pub gm_vs_crest: Vec<CrestPoint>,
    pub ince_strutt: InceStruttSummary,
    pub onset_map: Vec<OnsetPoint>,
    pub roll_history: TimeHistory,
    /// Items of the rule data that are this implementation's reading of MSC.1/Circ.1627.
    pub unconfirmed: Vec<String>,
    pub warnings: Vec<String>,
}
