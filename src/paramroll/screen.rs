//! Parametric-roll screening of one loading condition: Level 1 by both methods,
//! Level 2 (C1, C2), the time-domain onset map, the Ince–Strutt chart with the ship's
//! operating points and one roll history, gathered into [`ParamRollSummary`].
//!
//! Inputs and the choices made where the ship file leaves a gap (each reported in `warnings`
//! or in the JSON; nothing is defaulted silently):
//! * service speed: the condition's `service_speed_kn`, else `[particulars]`; without one
//!   Level 2 and the time domain are not evaluated (reason given);
//! * roll period T_φ: the condition's `roll_period_s`, else the IS Code 2008 Part A 2.3.4
//!   formula T = 2·C·B/√GM, C = 0.373 + 0.023·B/d − 0.043·L_wl/100 (its use
//!   for C1 is recalled, unconfirmed);
//! * damping: the one policy of `dynamics::damping_policy` (given ζ, measured `[damping]`,
//!   simplified Ikeda with its speed terms, else an ASSUMED ζ), converted to (α, γ) by
//!   matching B_eq/(I + A44) = 2α + ¾γω²φa² at φa = 10° and 25°
//!   ([`crate::dynamics::roll_setup::alpha_gamma`]). C2 computed with an assumed damping is shown
//!   for information and is *not assessed*; the time domain and the chart use it, labelled;
//! * verdicts: typed ([`super::verdict`]); C1 and C2 not assessed without a service speed;
//! * d_full: the deepest upright draft over the ship's conditions (no ship-file key exists);
//! * R_PR uses the bilge-keel area only (Level 1 R_PR), not the bar keel.

use super::level1::{
    level1_direct_wave, level1_waterplane, waterplane_precondition, HullForm, Level1Condition,
    Level1Error,
};
use super::level2::{
    assess_level2, c1_cases, DampingQuery, Level2Error, Level2Input, Level2Result, RollDampingInput,
};
use super::mathieu::{ince_strutt_chart, MathieuError};
use super::rules::ParamRollRules;
use super::summary::{
    C2CaseSummary, C2SeaStateContribution, CrestPoint, InceStruttSummary, Level1Summary,
    Level2Checks, Level2Summary, Level2Threshold, OnsetPoint, OnsetRunSettings, OperatingPoint,
    ParamRollSummary, TimeDomainSummary, WorstOnsetRun,
};
use super::verdict::{CheckVerdict, Level2Verdict, ParamRollVerdict, Vulnerability};
use crate::dynamics::damping_policy::ASSUMED_ZETA;
use crate::dynamics::history::TimeHistory;
use crate::dynamics::in_waves::onset::{
    simulate_onset, simulate_onset_observed, GzWaveTable, OnsetError, OnsetRun, OnsetSettings,
    RollParameters,
};
use crate::dynamics::roll_setup::{RollDamping, RollSetup, RollSetupError};
use crate::dynamics::waves::{encounter_frequency, Heading};
use crate::hydrostatics::condition::{ConditionError, ResolvedCondition};
use crate::hydrostatics::in_waves::{HullInWaves, HullWaveError};
use crate::hydrostatics::model::HullModel;
use crate::hydrostatics::upright::Hydrostatics;
use crate::hydrostatics::GzCurve;
use crate::progress::{Progress, Silent};
use crate::ship::{Condition, Particulars, ShipError};
use std::f64::consts::PI;
use thiserror::Error;

/// Knots to m/s.
pub use crate::KNOT_M_S;

#[derive(Debug, Error)]
pub enum ScreenError {
    #[error(transparent)]
    Ship(#[from] ShipError),
    #[error(transparent)]
    Condition(#[from] ConditionError),
    #[error(transparent)]
    Hull(#[from] HullWaveError),
    #[error("Level 1: {0}")]
    Level1(#[from] Level1Error),
    #[error("Level 2: {0}")]
    Level2(#[from] Level2Error),
    #[error("time domain: {0}")]
    Onset(#[from] OnsetError),
    #[error("Ince–Strutt chart: {0}")]
    Mathieu(#[from] MathieuError),
    #[error("roll period: {0}")]
    RollPeriod(#[from] RollSetupError),
    #[error("condition {condition:?}: upright GM {gm_m:.4} m is not positive; parametric-roll screening needs GM > 0")]
    NonPositiveGm { condition: String, gm_m: f64 },
}

/// Run settings of the time-domain part.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeDomainSettings {
    /// Wave heights of the onset map as fractions of L (λ = L).
    pub height_fractions_of_length: Vec<f64>,
    /// Speeds as fractions of the service speed.
    pub speed_fractions: Vec<f64>,
    pub heels_deg: Vec<f64>,
    pub crest_count: usize,
    pub onset: OnsetSettings,
}

impl Default for TimeDomainSettings {
    fn default() -> Self {
        Self {
            height_fractions_of_length: vec![0.01, 0.02, 0.03],
            speed_fractions: vec![0.0, 0.25, 0.5, 0.75, 1.0],
            heels_deg: (0..=28).map(|i| 2.5 * i as f64).collect(),
            crest_count: 10,
            onset: OnsetSettings::default(),
        }
    }
}

/// What the screening reads of a loading condition resolved for the engine.
#[derive(Debug, Clone, Copy)]
pub struct ScreenInput<'a> {
    pub hull: &'a HullModel,
    pub particulars: &'a Particulars,
    pub condition: &'a Condition,
    pub resolved: &'a ResolvedCondition,
    /// The upright free-trim equilibrium.
    pub upright: &'a Hydrostatics,
    /// The calm-water free-trim GZ curve (its heels ≥ 0 are fitted for Level 2).
    pub calm_gz: &'a GzCurve,
    /// The Level 1 full-load draft d_full at Lpp/2, and the condition it comes from.
    pub full_load_draft_m: f64,
    pub full_load_condition: &'a str,
    /// The case's roll setup (period, damping, inertia), resolved once for every roll model.
    pub roll: &'a Result<RollSetup, RollSetupError>,
    /// The resolution's warnings.
    pub warnings: &'a [String],
}

/// Screens one resolved condition.
pub fn screen(
    input: &ScreenInput,
    rules: &ParamRollRules,
    td: &TimeDomainSettings,
) -> Result<ParamRollSummary, ScreenError> {
    screen_observed(input, rules, td, &Silent)
}

/// [`screen`], telling `progress` how far it is: one stage, a step for Level 1, one for
/// Level 2 and one for each time-domain onset run (head and following seas × wave heights ×
/// speeds).
pub(crate) fn screen_observed(
    input: &ScreenInput,
    rules: &ParamRollRules,
    td: &TimeDomainSettings,
    progress: &dyn Progress,
) -> Result<ParamRollSummary, ScreenError> {
    let hull = input.hull;
    let cond = input.condition;
    let onset_runs = 2 * td.height_fractions_of_length.len() * td.speed_fractions.len();
    progress.begin(
        &format!("parametric roll, condition {:?}", cond.name),
        2 + onset_runs as u64,
    );
    let rc = input.resolved;
    let hydro = input.upright;
    let mut warnings = input.warnings.to_vec();
    let hw = HullInWaves::new(hull, rc.loading.clone())?;
    let calm = hw.calm_gm();
    let gm = calm.gm_m;
    if gm.is_nan() || gm <= 0.0 {
        return Err(ScreenError::NonPositiveGm {
            condition: rc.name.clone(),
            gm_m: gm,
        });
    }
    let p = input.particulars;
    let l = p.lpp_m;
    // The wave cut interpolates h = Z − ζ linearly along edges: long edges misplace it.
    let span = hull
        .prepared
        .corners()
        .iter()
        .map(|c| c[0].max(c[3]).max(c[6]) - c[0].min(c[3]).min(c[6]))
        .fold(0.0, f64::max);
    if span > l / 25.0 {
        warnings.push(format!(
            "the mesh has triangles {span:.2} m long (more than L/25 = {:.2} m): the wave cut is interpolated along edges, so GM in waves (method (b), Level 2, time domain) is inaccurate; refine the mesh along the length",
            l / 25.0
        ));
    }
    let full = (input.full_load_draft_m, input.full_load_condition);
    warnings.push(format!(
        "full-load draft d_full (Level 1 d_L floor) taken as the deepest condition draft, {:.3} m ({:?}): the ship file has no full-load draft key",
        full.0, full.1
    ));

    let form = HullForm {
        length_m: l,
        breadth_m: p.breadth_m,
        midship_coefficient: hydro.cm,
        bilge_keel_area_m2: p.bilge_keel_area_m2,
        sharp_bilge: p.sharp_bilge,
    };
    let l1c = Level1Condition {
        hull: form,
        depth_m: p.depth_m,
        draft_m: hydro.draft_m,
        full_load_draft_m: full.0,
        trim_m: hydro.trim_m,
        gm_m: gm,
    };
    let pre = waterplane_precondition(&l1c, &rules.level1, &hw)?;
    let l1a = level1_waterplane(&l1c, &rules.level1, &hw);
    let l1b = level1_direct_wave(&l1c, &rules.level1, &hw)?;
    progress.step();
    let gov = match (&l1a, pre.met) {
        (Ok(a), true) => a,
        _ => &l1b,
    };
    let level1 = Level1Summary {
        method: gov.method,
        delta_gm_m: gov.delta_gm_m,
        gm_m: gov.gm_m,
        ratio: gov.ratio,
        r_pr: gov.r_pr.value,
        vulnerable: gov.vulnerable,
        precondition: pre,
        waterplane_inertia: l1a.as_ref().ok().cloned(),
        waterplane_inertia_error: l1a.as_ref().err().map(|e| e.to_string()),
        direct_wave: l1b.clone(),
    };
    let gm_vs_crest = l1b
        .crest_gm
        .iter()
        .map(|c| CrestPoint {
            crest_from_ap_m: c.crest_from_ap_m,
            gm_m: c.gm_m,
        })
        .collect();

    // Roll period, speed and damping.
    let speed_kn = cond.service_speed_or(p.service_speed_kn);
    let roll = input.roll.clone()?;
    let period_s = roll.period_s();
    if roll.damping.assumed {
        warnings.push(format!(
            "roll damping: {}; C2 computed with it is for information only (not assessed), the time domain and the Ince–Strutt chart use it",
            roll.damping.text
        ));
    }

    // Level 2.
    let calm_gz = input.calm_gz;
    let (level2, level2_verdict) = match speed_kn {
        None => {
            warnings.push("no service_speed_kn in the condition or [particulars]: Level 2 and the time domain are not assessed".into());
            let reason = "no service speed (service_speed_kn in the condition or [particulars])";
            let v = not_assessed_level2(rules, reason);
            (
                Level2Summary {
                    evaluated: false,
                    reason: Some(reason.into()),
                    verdict: v.verdict.clone(),
                    checks: None,
                },
                v,
            )
        }
        Some(vs_kn) => level2_json(&hw, &form, gm, &roll, vs_kn * KNOT_M_S, calm_gz, rules)?,
    };
    progress.step();
    let level1_verdict = Vulnerability::from_vulnerable(gov.vulnerable);
    let verdict = ParamRollVerdict::new(level1_verdict, level2_verdict, roll.damping.clone());

    // Time domain, Mathieu chart and history.
    let omega_phi = 2.0 * PI / period_s;
    let mut onset_points = Vec::new();
    let mut time_domain = TimeDomainSummary {
        evaluated: false,
        reason: None,
        worst: None,
    };
    let mut history = TimeHistory::default();
    let mut operating_points = Vec::new();
    let h_l1 = rules.level1.wave_steepness * l;
    for (heading, k) in c2_speed_cases(rules) {
        if let Some(vs) = speed_kn {
            let v = k * vs * KNOT_M_S;
            let we = encounter_frequency(l, v, heading);
            operating_points.push(OperatingPoint {
                label: format!(
                    "{} {:.1} kn, λ = L, H = {:.2} m",
                    heading.name(),
                    k * vs,
                    h_l1
                ),
                frequency_ratio: we / omega_phi,
                h: l1b.ratio,
            });
        }
    }
    let chart_damping = roll.alpha_gamma(speed_kn.unwrap_or(0.0) * KNOT_M_S);
    let zeta_chart = match &chart_damping {
        Ok(d) => d.alpha_per_s / omega_phi,
        Err(e) => {
            warnings.push(format!("Ince–Strutt chart drawn undamped (ζ = 0): {e}"));
            0.0
        }
    };
    // The damping at every speed of the onset map, or why the time domain cannot run.
    let td_damping: Result<Vec<RollDamping>, String> = match speed_kn {
        None => Err("needs the service speed (service_speed_kn)".into()),
        Some(vs_kn) => td
            .speed_fractions
            .iter()
            .map(|sf| roll.alpha_gamma(sf * vs_kn * KNOT_M_S))
            .collect(),
    };
    match (speed_kn, &td_damping) {
        (Some(vs_kn), Ok(dampings)) => {
            let mut tables = Vec::new();
            for f in &td.height_fractions_of_length {
                tables.push(GzWaveTable::from_wave_stability(
                    &hw,
                    l,
                    l,
                    f * l,
                    td.crest_count,
                    td.heels_deg.clone(),
                )?);
            }
            let mut runs: Vec<(OnsetRun, RollDamping)> = Vec::new();
            for heading in [Heading::Head, Heading::Following] {
                for t in &tables {
                    for (sf, d) in td.speed_fractions.iter().zip(dampings) {
                        let v = sf * vs_kn * KNOT_M_S;
                        let ship_roll = RollParameters {
                            gm_m: gm,
                            roll_period_s: period_s,
                            alpha_per_s: d.alpha_per_s,
                            gamma_s: d.gamma_s,
                        };
                        let r = simulate_onset(t, &ship_roll, v, heading, &td.onset)?;
                        progress.step();
                        onset_points.push(OnsetPoint {
                            heading: heading.name().into(),
                            speed_kn: sf * vs_kn,
                            wave_height_m: t.wave_height_m,
                            roll_amplitude_deg: run_amplitude(&r),
                            onset_periods: r.onset_encounter_periods,
                        });
                        runs.push((r, *d));
                    }
                }
            }
            let worst = runs
                .iter()
                .max_by(|a, b| run_amplitude(&a.0).total_cmp(&run_amplitude(&b.0)))
                .cloned();
            if let Some((w, d)) = &worst {
                let t = tables
                    .iter()
                    .find(|t| t.wave_height_m == w.wave_height_m)
                    .expect("run from a table");
                let ship_roll = RollParameters {
                    gm_m: gm,
                    roll_period_s: period_s,
                    alpha_per_s: d.alpha_per_s,
                    gamma_s: d.gamma_s,
                };
                history = roll_history(t, &ship_roll, w, &td.onset)?;
                let runs: Vec<&OnsetRun> = runs.iter().map(|r| &r.0).collect();
                time_domain = TimeDomainSummary {
                    evaluated: true,
                    reason: None,
                    worst: Some(WorstOnsetRun {
                        speed_kn: w.speed_m_s / KNOT_M_S,
                        heading: w.heading.name().into(),
                        wave_height_m: w.wave_height_m,
                        wave_length_m: l,
                        roll_amplitude_deg: run_amplitude(w),
                        left_gz_table: w.left_table_at_s.is_some(),
                        onset_periods: w.onset_encounter_periods,
                        roll_period_s: period_s,
                        damping: roll.damping.text.clone(),
                        damping_assumed: roll.damping.assumed,
                        settings: OnsetRunSettings {
                            initial_roll_deg: td.onset.initial_roll_deg,
                            onset_threshold_deg: td.onset.onset_threshold_deg,
                            encounter_periods: td.onset.encounter_periods,
                            gz_table_max_heel_deg: t.max_heel_deg(),
                        },
                        runs: runs.into_iter().cloned().collect(),
                    }),
                };
            }
        }
        (_, Err(reason)) => {
            time_domain = TimeDomainSummary {
                evaluated: false,
                reason: Some(reason.clone()),
                worst: None,
            };
        }
        (None, Ok(_)) => unreachable!("no speed gives Err above"),
    }

    let ratios: Vec<f64> = (0..=50).map(|i| 0.5 + 0.05 * i as f64).collect();
    let hs: Vec<f64> = (0..=12).map(|i| 0.05 * i as f64).collect();
    let chart = ince_strutt_chart(zeta_chart, &ratios, &hs)?;
    let boundary = chart
        .boundary
        .iter()
        .filter_map(|b| b.h_min.map(|h| [b.frequency_ratio, h]))
        .collect();
    if zeta_chart == 0.0 && chart_damping.is_ok() {
        warnings.push("Ince–Strutt chart drawn undamped (ζ = 0 at the service speed)".into());
    }

    let mut unconfirmed = vec![format!(
        "{}: status {:?}. Every constant of the parametric-roll rule file (R_PR table, S_W, d_L floor, method (a) precondition, crest steps, wave cases, C1/C2 thresholds and names, speed factors, 25° roll limit, C2 wave-height grid, GZ fit order, Rec.34 scatter table) is this implementation's reading of MSC.1/Circ.1627, not checked against the primary text",
        rules.name, rules.status
    )];
    let flagged = rules
        .level2
        .wave_cases
        .iter()
        .filter(|w| w.recalled_unverified)
        .count();
    unconfirmed.push(format!(
        "{flagged} of the {} C1 wave cases carry recalled, unverified λ/H values (not checked against MSC.1/Circ.1627)",
        rules.level2.wave_cases.len()
    ));
    unconfirmed.push(
        "V_PR formula, the roll-period source of C1 and the choice of the largest averaging root are recalled, unconfirmed choices (not checked against MSC.1/Circ.1627)".into(),
    );
    warnings.push(format!(
        "roll period T_φ = {period_s:.2} s from the {}",
        roll.period.source.describe()
    ));

    Ok(ParamRollSummary {
        verdict,
        level1,
        level2,
        time_domain,
        gm_vs_crest,
        ince_strutt: InceStruttSummary {
            zeta: zeta_chart,
            boundary,
            operating_points,
        },
        onset_map: onset_points,
        roll_history: history,
        // GM and the GZ tables in waves are built on `rc.loading` (KG + ΣFSM/Δ): the liquid
        // does not move in them; C2's calm-water GZ fit is the condition's curve.
        free_surface: crate::hydrostatics::free_surface_policy::FreeSurfacePolicy::of(rc, false),
        unconfirmed,
        warnings,
    })
}

/// Roll amplitude reported for a run: the steady amplitude, or the largest roll reached when
/// the run left the GZ table (beyond its last heel).
fn run_amplitude(r: &OnsetRun) -> f64 {
    r.steady_amplitude_deg.unwrap_or(r.max_roll_deg)
}

/// The 7 C2 cases in the order of Level 2 C2: head at K_i, zero speed, following at K_i.
fn c2_speed_cases(rules: &ParamRollRules) -> Vec<(Heading, f64)> {
    let k = &rules.level2.speed_factors;
    let mut v: Vec<(Heading, f64)> = k.iter().map(|k| (Heading::Head, *k)).collect();
    v.push((Heading::ZeroSpeed, 0.0));
    v.extend(k.iter().map(|k| (Heading::Following, *k)));
    v
}

fn check_verdict(
    t: &super::rules::NamedThreshold,
    check: &str,
    value: Option<f64>,
    verdict: Vulnerability,
) -> CheckVerdict {
    CheckVerdict {
        check: check.into(),
        value,
        threshold_name: t.name.clone(),
        threshold: t.value,
        verdict,
    }
}

/// Level 2 with neither check assessed, for `reason`.
fn not_assessed_level2(rules: &ParamRollRules, reason: &str) -> Level2Verdict {
    let l2 = &rules.level2;
    let na = || Vulnerability::NotAssessed {
        reason: reason.into(),
    };
    Level2Verdict::combine(
        check_verdict(&l2.c1_threshold, "C1", None, na()),
        check_verdict(&l2.c2_threshold, "C2", None, na()),
    )
}

/// Level 2 at service speed `vs` (m/s): its JSON and its typed verdict. C1 needs no damping;
/// C2 is not assessed when the damping cannot be reduced to (α, γ) at one of its speeds, and
/// is computed for information but not assessed when the damping is assumed.
fn level2_json(
    hw: &HullInWaves,
    form: &HullForm,
    gm: f64,
    roll: &RollSetup,
    vs: f64,
    calm_gz: &crate::hydrostatics::GzCurve,
    rules: &ParamRollRules,
) -> Result<(Level2Summary, Level2Verdict), ScreenError> {
    let l2 = &rules.level2;
    let thresholds = vec![
        Level2Threshold {
            check: "C1".into(),
            name: l2.c1_threshold.name.clone(),
            value: l2.c1_threshold.value,
        },
        Level2Threshold {
            check: "C2".into(),
            name: l2.c2_threshold.name.clone(),
            value: l2.c2_threshold.value,
        },
    ];
    let closure =
        |q: &DampingQuery| -> Result<RollDamping, String> { roll.alpha_gamma(q.speed_m_s) };
    let damping_error = c2_speed_cases(rules)
        .iter()
        .find_map(|(_, k)| roll.alpha_gamma(k * vs).err());
    let input = Level2Input {
        hull: *form,
        gm_m: gm,
        roll_period_s: roll.period_s(),
        service_speed_m_s: vs,
        calm_gz,
        damping: RollDampingInput::Closure(&closure),
    };
    let c1_verdict = |c1: f64| {
        check_verdict(
            &l2.c1_threshold,
            "C1",
            Some(c1),
            Vulnerability::from_vulnerable(c1 > l2.c1_threshold.value),
        )
    };
    if let Some(why) = damping_error {
        // C1 needs no damping: evaluate it alone.
        let rpr = super::level1::r_pr(form, &rules.level1.r_pr)?;
        let cases = c1_cases(&input, rules, rpr.value, hw)?;
        let c1: f64 = cases.iter().map(|c| c.weight * c.c).sum();
        let reason = format!("roll damping: {why}");
        let verdict = Level2Verdict::combine(
            c1_verdict(c1),
            check_verdict(
                &l2.c2_threshold,
                "C2",
                None,
                Vulnerability::NotAssessed {
                    reason: reason.clone(),
                },
            ),
        );
        let summary = Level2Summary {
            evaluated: true,
            reason: None,
            verdict: verdict.verdict.clone(),
            checks: Some(Level2Checks {
                c1,
                c2: None,
                c2_reason: Some(reason),
                r_pr0: l2.c1_threshold.value,
                r_pr1: l2.c2_threshold.value,
                thresholds,
                r_pr: rpr.value,
                service_speed_kn: vs / KNOT_M_S,
                roll_period_s: roll.period_s(),
                damping: roll.damping.text.clone(),
                gz_fit: None,
                c2_wave_length_m: None,
                c2_gm_table: None,
                c2_height_clamped_count: None,
                c1_cases: cases,
                c2_cases: vec![],
            }),
        };
        return Ok((summary, verdict));
    }
    let r: Level2Result = assess_level2(&input, rules, hw)?;
    let c2_status = if roll.damping.assumed {
        Vulnerability::NotAssessed {
            reason: format!(
                "roll damping is ASSUMED (ζ = {ASSUMED_ZETA}), not given, measured or computed: C2 = {:.4} with it is for information only",
                r.c2
            ),
        }
    } else {
        Vulnerability::from_vulnerable(r.c2 > r.c2_threshold.value)
    };
    let verdict = Level2Verdict::combine(
        c1_verdict(r.c1),
        check_verdict(&r.c2_threshold, "C2", Some(r.c2), c2_status),
    );
    let cases: Vec<C2CaseSummary> = r
        .c2_cases
        .iter()
        .map(|c| C2CaseSummary {
            sea_states: C2SeaStateContribution::of_case(&r.c2_sea_states, &c.outcomes),
            heading: c.heading,
            speed_factor: c.speed_factor,
            speed_kn: c.speed_m_s / KNOT_M_S,
            froude_number: c.froude_number,
            omega_e: c.omega_e,
            alpha_per_s: c
                .outcomes
                .first()
                .map_or(f64::NAN, |o| o.damping.alpha_per_s),
            gamma_s: c.outcomes.first().map_or(f64::NAN, |o| o.damping.gamma_s),
            c2: c.c2,
            exceeding_sea_states: c.outcomes.iter().filter(|o| o.c > 0.0).count(),
        })
        .collect();
    let summary = Level2Summary {
        evaluated: true,
        reason: None,
        verdict: verdict.verdict.clone(),
        checks: Some(Level2Checks {
            c1: r.c1,
            c2: Some(r.c2),
            c2_reason: None,
            r_pr0: r.c1_threshold.value,
            r_pr1: r.c2_threshold.value,
            thresholds,
            r_pr: r.r_pr.value,
            service_speed_kn: vs / KNOT_M_S,
            roll_period_s: roll.period_s(),
            damping: roll.damping.text.clone(),
            gz_fit: Some(r.gz_fit),
            c2_wave_length_m: Some(r.c2_wave_length_m),
            c2_gm_table: Some(r.c2_gm_table),
            c2_height_clamped_count: Some(r.c2_height_clamped_count),
            c1_cases: r.c1_cases,
            c2_cases: cases,
        }),
    };
    Ok((summary, verdict))
}

/// The roll history of one run (same equation and table as [`simulate_onset`]), sampled
/// every step, for the report's chart.
/// The roll history of run `run` (every step up to 2000 samples).
fn roll_history(
    t: &GzWaveTable,
    ship: &RollParameters,
    run: &OnsetRun,
    s: &OnsetSettings,
) -> Result<TimeHistory, OnsetError> {
    let te = 2.0 * PI / run.omega_e;
    let dt = te.min(ship.roll_period_s) / s.steps_per_period.max(8) as f64;
    let stride = ((s.encounter_periods as f64 * te / dt / 2000.0).ceil() as usize).max(1);
    let mut out = TimeHistory::default();
    let mut i = 0usize;
    simulate_onset_observed(t, ship, run.speed_m_s, run.heading, s, &mut |time, phi| {
        if i % stride == 0 && phi.is_finite() {
            out.time_s.push(time);
            out.heel_deg.push(phi.to_degrees());
        }
        i += 1;
    })?;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hydrostatics::condition::{condition_gz, condition_upright, hull_model, resolve};
    use crate::ship::load_ship;
    use std::path::Path;

    /// Timing of Level 2 on the S175 (C1 and C2 with the GM-in-waves tables; crest phases and
    /// sea states on the rayon pool); run once with
    /// `cargo test --release --lib paramroll::screen -- --ignored --nocapture`.
    #[test]
    #[ignore]
    fn s175_level2_timing() {
        let ship =
            load_ship(&Path::new(env!("CARGO_MANIFEST_DIR")).join("ships/s175/ship.toml")).unwrap();
        let hull = hull_model(&ship);
        let cond = ship.condition("design").unwrap();
        let rc = resolve(&ship, &hull, cond).unwrap();
        let (hydro, _) = condition_upright(&hull, cond, &rc).unwrap();
        let rules = ParamRollRules::builtin().unwrap();
        let heels: Vec<f64> = (0..=90).map(f64::from).collect();
        let gz = condition_gz(&hull, cond, &rc, &heels, true)
            .unwrap()
            .0
            .curve;
        let t0 = std::time::Instant::now();
        let hw = HullInWaves::new(&hull, rc.loading.clone()).unwrap();
        let input = Level2Input {
            hull: HullForm {
                length_m: 175.0,
                breadth_m: 25.4,
                midship_coefficient: hydro.cm,
                bilge_keel_area_m2: 39.375,
                sharp_bilge: false,
            },
            gm_m: hw.calm_gm().gm_m,
            roll_period_s: 18.0,
            service_speed_m_s: 22.5 * KNOT_M_S,
            calm_gz: &gz,
            damping: RollDampingInput::LinearRatio { zeta: 0.05 },
        };
        let r = assess_level2(&input, &rules, &hw).unwrap();
        println!(
            "S175 Level 2 (C1 16×10 balances, C2 table 11×10, {} sea states × 7 cases): {:.3} s wall on {} threads, {} triangles, C1 {}, C2 {}",
            r.c2_sea_states.len(),
            t0.elapsed().as_secs_f64(),
            rayon::current_num_threads(),
            hull.prepared.triangle_count(),
            r.c1,
            r.c2
        );
    }
}
