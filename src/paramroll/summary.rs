//! The parametric-roll screening of one condition as plain data: the typed verdict, the
//! stages' results and what the report draws (GM over crest positions, the Ince–Strutt chart
//! with the operating points, the onset map, one roll history).

use crate::dynamics::history::TimeHistory;
use serde::Serialize;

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

/// Parametric-roll screening. `verdict` is the typed outcome (Level 1, Level 2 with
/// C1 and C2, the condition, the damping it rests on); `level1`, `level2` and `time_domain`
/// hold the stages' own serialised results.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ParamRollSummary {
    pub verdict: super::verdict::ParamRollVerdict,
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
