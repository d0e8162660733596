//! The simulated roll-back angle of MSC.1/Circ.1200 §4 — resonant regular beam seas of the
//! Table 4.5.1 steepness, φ1 = 0.7·φ1r — as one function used both by `weather-sim`'s
//! beam-sea scenario and by the weather criterion's `simulated` outside-range policy, so the
//! two give the same number for a condition.
//!
//! The roll model: inertia from the natural period the rule uses (I + a44 = Δ g GM (T/2π)²),
//! restoring from the engine's GZ curve, damping by the one policy of `dynamics::damping_policy`.

use super::case::Case;
use super::weather_sim::OMEGA_RATIOS;
use crate::dynamics::restoring::{Restoring, RestoringError};
use crate::dynamics::roll::{RollError, RollModel};
use crate::dynamics::roll_setup::{RollSetup, RollSetupError};
use crate::dynamics::scenarios::{
    beam_sea_response, circ1200_steepness, BeamSeaResult, ScenarioError,
};
use crate::rules::{AssessmentInput, CriterionKind, RuleSet, SimulatedRollBack, WeatherDetails};
use thiserror::Error;

#[derive(Debug, Error)]
pub enum RollModelError {
    #[error(transparent)]
    Restoring(#[from] RestoringError),
    #[error("roll model: {0}")]
    Roll(#[from] RollError),
    #[error("roll period: {0}")]
    Period(#[from] RollSetupError),
}

/// The 1-DOF roll model of a condition and the roll setup it was built from.
pub(crate) struct ConditionRollModel {
    pub model: RollModel,
    pub setup: RollSetup,
}

/// The 1-DOF roll model of `case` on its GZ curve at the case's natural period: inertia on
/// the displacement and GM of the upright equilibrium the curve starts from.
pub(crate) fn condition_roll_model(case: &Case) -> Result<ConditionRollModel, RollModelError> {
    let setup = case.roll.clone()?;
    let restoring = Restoring::from_curve(case.curve())?;
    let model = setup.roll_model(restoring)?;
    Ok(ConditionRollModel { model, setup })
}

/// Extra frequencies above Circ.1200's highest (ω/ω0 = 1.2): added four at a time, 0.1
/// apart, up to 2.0.
const EXTRA_RATIOS: usize = 4;
const EXTRA_RATIO_STEP: f64 = 0.1;
const MAX_OMEGA_RATIO: f64 = 2.0;

/// The beam-sea run and the roll-back angle it gives.
pub(crate) struct BeamSeaRun {
    /// `None` when the model is undamped (no steady resonant amplitude exists).
    pub result: Option<BeamSeaResult>,
    pub steepness: f64,
    pub rollback: SimulatedRollBack,
}

/// Regular beam seas at the Circ.1200 frequencies (extended upward while the response still
/// rises at the highest); the roll-back angle is computed only when every frequency reached
/// a steady state (a capsize leaves φ1r without a steady value) and the peak lies between two
/// of them (else the resonance was not found).
pub(crate) fn beam_sea_rollback(
    m: &ConditionRollModel,
    period_s: f64,
    r: f64,
) -> Result<BeamSeaRun, ScenarioError> {
    let steepness = circ1200_steepness(period_s);
    let lq = m.model.lin_quad;
    if lq.b1 == 0.0 && lq.b2 == 0.0 {
        return Ok(BeamSeaRun {
            result: None,
            steepness,
            rollback: SimulatedRollBack::Unavailable {
                reason: "the roll model is undamped, so no steady resonant amplitude exists".into(),
            },
        });
    }
    // Circ.1200 §4.5's frequencies, with extra points above 1.2 while the largest steady
    // amplitude sits at the highest one (a hardening GZ bends the resonance upward).
    let mut ratios = OMEGA_RATIOS.to_vec();
    let b = loop {
        let b = beam_sea_response(&m.model, steepness, r, &ratios)?;
        let all_steady = b.response.iter().all(|p| p.converged);
        let last = ratios[ratios.len() - 1];
        let at_top = b.peak.is_some_and(|p| !p.refined && p.omega_ratio == last);
        if !(all_steady && at_top) || last >= MAX_OMEGA_RATIO - 1e-9 {
            break b;
        }
        ratios.extend((1..=EXTRA_RATIOS).map(|i| last + EXTRA_RATIO_STEP * i as f64));
        ratios.retain(|q| *q <= MAX_OMEGA_RATIO + 1e-9);
    };
    let stopped: Vec<String> = b
        .response
        .iter()
        .filter_map(|p| p.stop.map(|_| format!("{}", p.omega_ratio)))
        .collect();
    let unsteady: Vec<String> = b
        .response
        .iter()
        .filter(|p| p.stop.is_none() && !p.converged)
        .map(|p| format!("{}", p.omega_ratio))
        .collect();
    let rollback = match b.peak {
        _ if !stopped.is_empty() => SimulatedRollBack::Unavailable {
            reason: format!(
                "in the Circ.1200 regular beam seas the ship capsized or left its GZ curve at \
                 ω/ω0 = {}, so φ1r has no steady value",
                stopped.join(", ")
            ),
        },
        _ if !unsteady.is_empty() => SimulatedRollBack::Unavailable {
            reason: format!("no steady roll amplitude at ω/ω0 = {}", unsteady.join(", ")),
        },
        None => SimulatedRollBack::Unavailable {
            reason: "no frequency reached a steady state".into(),
        },
        Some(p) if !p.refined => SimulatedRollBack::Unavailable {
            reason: format!(
                "the largest steady amplitude {:.2}° lies at the end of the frequencies run \
                 (ω/ω0 = {}): the resonance peak φ1r lies outside them",
                p.amplitude_deg, p.omega_ratio
            ),
        },
        Some(p) => SimulatedRollBack::Computed {
            phi1_deg: p.rollback_deg,
            phi1r_deg: p.amplitude_deg,
            peak_omega_ratio: p.omega_ratio,
            damping: m.setup.damping.text.clone(),
            damping_assumed: m.setup.damping.assumed,
        },
    };
    Ok(BeamSeaRun {
        result: Some(b),
        steepness,
        rollback,
    })
}

/// The simulated roll-back angle for the first weather criterion of `rules` that needs it
/// (policy `simulated`, ship outside the tables), at the case's natural period with that
/// rule's r.
/// Whatever stops the simulation comes back as [`SimulatedRollBack::Unavailable`].
pub fn simulated_rollback_for(
    case: &Case,
    rules: &RuleSet,
    input: &AssessmentInput,
) -> SimulatedRollBack {
    let unavailable = |reason: String| SimulatedRollBack::Unavailable { reason };
    let Some(rule) = rules.criteria.iter().find_map(|c| match &c.kind {
        CriterionKind::Weather(w) if w.needs_simulated_rollback(input) => Some(w),
        _ => None,
    }) else {
        return unavailable("no weather criterion asks for it".into());
    };
    let mut d = WeatherDetails::default();
    if let Err(e) = rule.roll_amplitude(input, &mut d) {
        return unavailable(e);
    }
    let Some(r) = d.r else {
        return unavailable("the rule gives no effective wave slope coefficient r".into());
    };
    let m = match condition_roll_model(case) {
        Ok(m) => m,
        Err(e) => return unavailable(e.to_string()),
    };
    match beam_sea_rollback(&m, m.setup.period_s(), r) {
        Ok(run) => run.rollback,
        Err(e) => unavailable(format!("beam seas: {e}")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::damping::Damping;
    use crate::dynamics::damping_policy::{DampingSource, ResolvedDamping};
    use crate::dynamics::roll_setup::{PeriodSource, RollPeriod};
    use std::f64::consts::PI;

    /// A linear restoring of slope k·GM declared with GM: its natural frequency is √k·ω0,
    /// where ω0 = 2π/T is the frequency the Circ.1200 frequencies are scaled on.
    fn model(k: f64, zeta: f64) -> ConditionRollModel {
        let gm = 1.0;
        let r = Restoring::from_closure(move |x| k * gm * x, -90.0, 90.0, gm).unwrap();
        let damping = if zeta == 0.0 {
            Damping::None
        } else {
            Damping::LinearRatio { zeta }
        };
        ConditionRollModel {
            model: RollModel::from_natural_period(15_000.0, 12.0, r, damping.clone()).unwrap(),
            setup: RollSetup {
                period: RollPeriod {
                    period_s: 12.0,
                    source: PeriodSource::Given,
                },
                displacement_t: 15_000.0,
                gm_m: gm,
                damping: ResolvedDamping {
                    source: DampingSource::ConditionRatio { zeta },
                    assumed: false,
                    text: format!("linear ζ = {zeta}"),
                    omega0_rad_s: 2.0 * PI / 12.0,
                },
            },
        }
    }

    /// A resonance above Circ.1200's highest frequency (ω/ω0 = 1.2) is found by the extra
    /// frequencies. For φ'' + 2ζω0 φ' + k ω0² φ = ω0² r π s sin ωt the peak lies at
    /// ω/ω0 = √(k − 2ζ²) with amplitude r π s / (2ζ √(k − ζ²)).
    #[test]
    fn a_resonance_above_1_2_is_found_by_extra_frequencies() {
        let (k, zeta, r) = (1.69, 0.05, 0.2);
        let m = model(k, zeta);
        let period = 12.0;
        let s = circ1200_steepness(period);
        let run = beam_sea_rollback(&m, period, r).unwrap();
        let b = run.result.unwrap();
        assert!(b.response.len() > OMEGA_RATIOS.len());
        let p = b.peak.unwrap();
        let q = (k - 2.0 * zeta * zeta).sqrt();
        let amp = (r * PI * s / (2.0 * zeta * (k - zeta * zeta).sqrt())).to_degrees();
        assert!(p.refined);
        assert!((p.omega_ratio - q).abs() < 0.01, "{} vs {q}", p.omega_ratio);
        assert!(
            (p.amplitude_deg / amp - 1.0).abs() < 0.003,
            "{} vs {amp}",
            p.amplitude_deg
        );
        let SimulatedRollBack::Computed { phi1_deg, .. } = run.rollback else {
            panic!("{:?}", run.rollback)
        };
        assert!((phi1_deg - 0.7 * p.amplitude_deg).abs() < 1e-12);
        // At k = 1 the peak lies inside Circ.1200's frequencies: none are added.
        let inside = beam_sea_rollback(&model(1.0, zeta), period, r).unwrap();
        assert_eq!(inside.result.unwrap().response.len(), OMEGA_RATIOS.len());
    }

    #[test]
    fn an_undamped_model_gives_no_roll_back_angle() {
        let m = model(1.0, 0.0);
        let run = beam_sea_rollback(&m, 12.0, 0.8).unwrap();
        assert!(run.result.is_none());
        assert!(matches!(
            run.rollback,
            SimulatedRollBack::Unavailable { .. }
        ));
    }
}
