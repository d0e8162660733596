//! The parametric-roll screening of one condition as plain data: the typed verdict, the
//! stages' results and what the report draws (GM over crest positions, the Ince–Strutt chart
//! with the operating points, the onset map, one roll history).

use super::gzfit::OddPolynomialFit;
use super::level1::{Level1Method, Level1Result, WaterplanePrecondition};
use super::level2::{C1Case, C2Outcome, C2SeaState, WaveGmRow};
use super::verdict::Vulnerability;
use crate::dynamics::history::TimeHistory;
use crate::dynamics::in_waves::onset::OnsetRun;
use crate::dynamics::waves::Heading;
use serde::Serialize;

#[derive(Debug, Clone, Serialize, PartialEq, schemars::JsonSchema)]
pub struct CrestPoint {
    /// Wave-crest position from the AP, m.
    pub crest_from_ap_m: f64,
    /// GM with the crest there (the ship balanced in the wave), m.
    pub gm_m: f64,
}

/// One point of an onset map (speed × wave height).
#[derive(Debug, Clone, Serialize, PartialEq, schemars::JsonSchema)]
pub struct OnsetPoint {
    /// "head" or "following".
    pub heading: String,
    /// Ship speed, kn.
    pub speed_kn: f64,
    /// Wave height, m.
    pub wave_height_m: f64,
    /// Steady roll amplitude of the run, else its largest |φ|, deg.
    pub roll_amplitude_deg: f64,
    /// Encounter periods to the first |φ| above the onset threshold; `None` if never.
    pub onset_periods: Option<f64>,
}

/// An operating point on the Ince–Strutt chart.
#[derive(Debug, Clone, Serialize, PartialEq, schemars::JsonSchema)]
pub struct OperatingPoint {
    /// Heading, speed and wave of the point.
    pub label: String,
    /// ω_e / ω_φ.
    pub frequency_ratio: f64,
    /// h = ΔGM / GM.
    pub h: f64,
}

/// The Ince–Strutt chart as a boundary curve and the ship's operating points.
#[derive(Debug, Clone, Default, Serialize, PartialEq, schemars::JsonSchema)]
pub struct InceStruttSummary {
    /// Linear damping ratio ζ the boundary is drawn for.
    pub zeta: f64,
    /// Boundary of the first (principal) instability region: (ω_e/ω_φ, h) pairs.
    pub boundary: Vec<[f64; 2]>,
    /// The ship's points (λ = L) on the chart.
    pub operating_points: Vec<OperatingPoint>,
}

/// Parametric-roll screening. `verdict` is the typed outcome (Level 1, Level 2 with C1 and
/// C2, the condition, the damping it rests on); `level1`, `level2` and `time_domain` the
/// stages' numbers.
#[derive(Debug, Clone, Serialize, PartialEq, schemars::JsonSchema)]
pub struct ParamRollSummary {
    /// The typed outcome: Level 1, Level 2 (C1, C2) and the damping it rests on.
    pub verdict: super::verdict::ParamRollVerdict,
    /// Level 1 (MSC.1/Circ.1627 ch. 2): both methods and the governing one.
    pub level1: Level1Summary,
    /// Level 2 (C1, C2) as screened.
    pub level2: Level2Summary,
    /// The time-domain onset map and its worst run.
    pub time_domain: TimeDomainSummary,
    /// GM against crest position in the Level 1 wave (λ = L).
    pub gm_vs_crest: Vec<CrestPoint>,
    /// The Ince–Strutt chart and the operating points.
    pub ince_strutt: InceStruttSummary,
    /// Every onset run, speed × wave height × heading.
    pub onset_map: Vec<OnsetPoint>,
    /// The roll history of the worst onset run.
    pub roll_history: TimeHistory,
    /// How GM and the GZ curves of the screening treat the slack tanks' liquid.
    pub free_surface: crate::hydrostatics::free_surface_policy::FreeSurfacePolicy,
    /// Items of the rule data that are this implementation's reading of MSC.1/Circ.1627.
    pub unconfirmed: Vec<String>,
    /// What the screening assumed or could not do.
    pub warnings: Vec<String>,
}

/// Level 1 as screened: the governing method's numbers (method (a) when its precondition is
/// met and it could be evaluated, else method (b)) and both methods' results.
#[derive(Debug, Clone, Serialize, PartialEq, schemars::JsonSchema)]
pub struct Level1Summary {
    /// The governing method.
    pub method: Level1Method,
    /// ΔGM of the governing method: (I_H − I_L)/(2V) for (a), (GM_max − GM_min)/2 over the
    /// crest positions for (b), m.
    pub delta_gm_m: f64,
    /// Calm-water upright GM (free-surface corrected), m.
    pub gm_m: f64,
    /// ΔGM/GM, compared with R_PR.
    pub ratio: f64,
    /// The standard R_PR the ratio is compared with.
    pub r_pr: f64,
    /// True when ΔGM/GM > R_PR.
    pub vulnerable: bool,
    /// The precondition of method (a), (V_D − V)/(A_W (D − d)) ≥ required.
    pub precondition: WaterplanePrecondition,
    /// Method (a): `None` with the reason in `waterplane_inertia_error` when it cannot be
    /// evaluated.
    pub waterplane_inertia: Option<Level1Result>,
    /// Why method (a) could not be evaluated.
    pub waterplane_inertia_error: Option<String>,
    /// Method (b): GM in the Level 1 wave at each crest position.
    pub direct_wave: Level1Result,
}

/// A Level 2 criterion threshold (R_PR0 for C1, R_PR1 for C2).
#[derive(Debug, Clone, Serialize, PartialEq, schemars::JsonSchema)]
pub struct Level2Threshold {
    /// "C1" or "C2".
    pub check: String,
    /// The threshold's name in the rule data.
    pub name: String,
    /// Its value (R_PR0 or R_PR1).
    pub value: f64,
}

/// One C2 speed case as screened.
#[derive(Debug, Clone, Serialize, PartialEq, schemars::JsonSchema)]
pub struct C2CaseSummary {
    /// Head, following or zero speed.
    pub heading: Heading,
    /// K_i, the fraction of the service speed.
    pub speed_factor: f64,
    /// K_i × service speed, kn.
    pub speed_kn: f64,
    /// Fn = V/√(g·L).
    pub froude_number: f64,
    /// Encounter frequency of the λ = L wave, rad/s.
    pub omega_e: f64,
    /// Damping (α, γ) of the case's first sea state (NaN when it has none).
    pub alpha_per_s: f64,
    /// γ of φ̈ + 2αφ̇ + γφ̇³, s (NaN when the case has no sea state).
    pub gamma_s: f64,
    /// C2 of the case, Σ Wᵢ·Cᵢ.
    pub c2: f64,
    /// Sea states whose maximum roll exceeds the limit (or is unbounded).
    pub exceeding_sea_states: usize,
    /// The sea states that make up `c2` (Wᵢ·Cᵢ > 0), largest contribution first (ties in
    /// scatter-table order): their Wᵢ·Cᵢ sum to `c2` (MSC.1/Circ.1627 Level 2, C2 = Σ Wᵢ·Cᵢ).
    pub sea_states: Vec<C2SeaStateContribution>,
}

/// One sea state of the wave scatter table and its share of a C2 case.
#[derive(Debug, Clone, Serialize, PartialEq, schemars::JsonSchema)]
pub struct C2SeaStateContribution {
    /// Significant wave height H_s, m.
    pub hs_m: f64,
    /// Zero-crossing period T_z, s.
    pub tz_s: f64,
    /// Wᵢ: the sea state's occurrences over the table's total.
    pub weight: f64,
    /// Maximum roll by the averaging method; `None` when it is unbounded (upright unstable,
    /// no steady amplitude within the GZ-fit range).
    pub max_roll_deg: Option<f64>,
    /// Cᵢ: 1 where the roll exceeds the limit angle.
    pub c: f64,
    /// Wᵢ·Cᵢ.
    pub weighted_c: f64,
}

impl C2SeaStateContribution {
    /// The sea states of one case with Wᵢ·Cᵢ > 0, largest first; a stable sort keeps the
    /// scatter-table order among equal contributions (reproducible output). `outcomes` is
    /// parallel to `seas`.
    pub(crate) fn of_case(seas: &[C2SeaState], outcomes: &[C2Outcome]) -> Vec<Self> {
        let mut v: Vec<Self> = seas
            .iter()
            .zip(outcomes)
            .map(|(s, o)| Self {
                hs_m: s.hs_m,
                tz_s: s.tz_s,
                weight: s.weight,
                max_roll_deg: o.max_roll_deg,
                c: o.c,
                weighted_c: s.weight * o.c,
            })
            .filter(|x| x.weighted_c > 0.0)
            .collect();
        v.sort_by(|a, b| b.weighted_c.total_cmp(&a.weighted_c));
        v
    }
}

fn is_true(b: &bool) -> bool {
    *b
}

/// Level 2 (C1, C2) as screened. Without a service speed it is not evaluated (`evaluated`
/// false, `reason`, `verdict` only); when the damping gives no (α, γ), C1 alone (`c2` null,
/// `c2_reason`).
#[derive(Debug, Clone, Serialize, PartialEq, schemars::JsonSchema)]
pub struct Level2Summary {
    /// Written only when false.
    #[serde(skip_serializing_if = "is_true")]
    pub evaluated: bool,
    /// Why Level 2 was not evaluated.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
    /// Vulnerable, not vulnerable, or not assessed.
    pub verdict: Vulnerability,
    /// The numbers of an evaluated Level 2.
    #[serde(flatten)]
    pub checks: Option<Level2Checks>,
}

/// The numbers of an evaluated Level 2.
#[derive(Debug, Clone, Serialize, PartialEq, schemars::JsonSchema)]
pub struct Level2Checks {
    /// C1 = Σ Wᵢ·Cᵢ over the wave cases (MSC.1/Circ.1627 Level 2).
    pub c1: f64,
    /// C2, the mean of the speed cases' C2; `None` when not computed.
    pub c2: Option<f64>,
    /// Why C2 was not computed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub c2_reason: Option<String>,
    /// R_PR0, the C1 threshold.
    pub r_pr0: f64,
    /// R_PR1, the C2 threshold.
    pub r_pr1: f64,
    /// The thresholds as named in the rule data.
    pub thresholds: Vec<Level2Threshold>,
    /// R_PR of Level 1, used by C1.
    pub r_pr: f64,
    /// Service speed, kn.
    pub service_speed_kn: f64,
    /// Natural roll period T_φ, s.
    pub roll_period_s: f64,
    /// The damping and where it came from.
    pub damping: String,
    /// The rest is present when C2 was computed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gz_fit: Option<OddPolynomialFit>,
    /// Wave length of the C2 GM table, m.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub c2_wave_length_m: Option<f64>,
    /// GM in waves against wave height and crest position for C2.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub c2_gm_table: Option<Vec<WaveGmRow>>,
    /// Sea states whose effective height fell outside the height grid (its end row used).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub c2_height_clamped_count: Option<usize>,
    /// The C1 wave cases.
    pub c1_cases: Vec<C1Case>,
    /// The C2 speed cases.
    pub c2_cases: Vec<C2CaseSummary>,
}

/// The time-domain onset map: whether it ran, why not, and its worst run.
#[derive(Debug, Clone, Serialize, PartialEq, schemars::JsonSchema)]
pub struct TimeDomainSummary {
    /// Whether the onset map ran.
    pub evaluated: bool,
    /// Why it did not.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
    /// Its run with the largest roll.
    #[serde(flatten)]
    pub worst: Option<WorstOnsetRun>,
}

/// The run of the onset map with the largest roll, and every run.
#[derive(Debug, Clone, Serialize, PartialEq, schemars::JsonSchema)]
pub struct WorstOnsetRun {
    /// Ship speed, kn.
    pub speed_kn: f64,
    /// "head" or "following".
    pub heading: String,
    /// Wave height, m.
    pub wave_height_m: f64,
    /// Wave length, m.
    pub wave_length_m: f64,
    /// Steady roll amplitude, else the largest |φ|, deg.
    pub roll_amplitude_deg: f64,
    /// True when the roll left the GZ table (capsize or beyond its heels).
    pub left_gz_table: bool,
    /// Encounter periods to the first |φ| above the onset threshold; `None` if never.
    pub onset_periods: Option<f64>,
    /// Natural roll period T_φ, s.
    pub roll_period_s: f64,
    /// The damping and where it came from.
    pub damping: String,
    /// True when the damping is assumed.
    pub damping_assumed: bool,
    /// The settings of every run.
    pub settings: OnsetRunSettings,
    /// Every run of the map.
    pub runs: Vec<OnsetRun>,
}

/// Settings of the onset runs.
#[derive(Debug, Clone, Serialize, PartialEq, schemars::JsonSchema)]
pub struct OnsetRunSettings {
    /// Heel each run starts from, deg.
    pub initial_roll_deg: f64,
    /// |φ| that counts as onset, deg.
    pub onset_threshold_deg: f64,
    /// Encounter periods simulated per run.
    pub encounter_periods: usize,
    /// Largest heel of the GZ(φ, crest) table, deg.
    pub gz_table_max_heel_deg: f64,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::roll_setup::RollDamping;

    fn sea(hs_m: f64, tz_s: f64, weight: f64) -> C2SeaState {
        C2SeaState {
            hs_m,
            tz_s,
            weight,
            effective_height_m: 0.5 * hs_m,
            gm_mean_m: 1.0,
            gm_amplitude_m: 0.1,
            height_clamped: false,
        }
    }

    fn outcome(max_roll_deg: Option<f64>, c: f64) -> C2Outcome {
        C2Outcome {
            damping: RollDamping {
                alpha_per_s: 0.01,
                gamma_s: 0.0,
            },
            amplitudes_deg: vec![],
            max_roll_deg,
            trivial_unstable: false,
            c,
        }
    }

    /// Kept: exactly the states with C = 1, largest W first, equal W in table order; their
    /// W·C sum to Σ W·C over all states (the case's C2).
    #[test]
    fn contributions_are_the_exceeding_states_largest_first() {
        let seas = [
            sea(1.5, 7.5, 0.25),
            sea(2.5, 8.5, 0.125),
            sea(3.5, 9.5, 0.5),
            sea(4.5, 10.5, 0.125),
        ];
        let out = [
            outcome(Some(10.0), 0.0),
            outcome(Some(30.0), 1.0),
            outcome(None, 1.0),
            outcome(Some(26.0), 1.0),
        ];
        let v = C2SeaStateContribution::of_case(&seas, &out);
        let hs: Vec<f64> = v.iter().map(|x| x.hs_m).collect();
        assert_eq!(hs, [3.5, 2.5, 4.5]);
        assert_eq!(v[0].max_roll_deg, None);
        assert_eq!(v[1].tz_s, 8.5);
        let total: f64 = seas.iter().zip(&out).map(|(s, o)| s.weight * o.c).sum();
        assert_eq!(v.iter().map(|x| x.weighted_c).sum::<f64>(), total);
        assert_eq!(total, 0.75);
        assert!(C2SeaStateContribution::of_case(&seas[..1], &out[..1]).is_empty());
    }
}
