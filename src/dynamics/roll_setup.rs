//! One roll setup per loading condition, used by every roll model (the weather criterion's
//! 1-DOF and sway–roll models, the parametric-roll 1-DOF model in waves, the direct 3-DOF
//! model):
//! * the natural roll period T_φ: the condition's `roll_period_s`, else IS Code 2008 Part A
//!   2.3.4, T = 2·C·B/√GM ([`RollPeriodFormula`]);
//! * the total roll inertia from it, I + a44 = Δ·g·GM·(T_φ/2π)² (Matusiak §5.1);
//! * the damping by the one policy of [`super::damping_policy`], resolved at ω0 = 2π/T_φ,
//!   reduced to b1·φ̇ + b2·φ̇|φ̇| for the weather models ([`RollSetup::roll_model`]) or to
//!   (α, γ) of φ̈ + 2αφ̇ + γφ̇³ for the parametric-roll models ([`RollSetup::alpha_gamma`]).

use super::damping_policy::{resolve_roll_damping, DampingInputs, ResolvedDamping};
use super::restoring::Restoring;
use super::roll::{RollError, RollModel};
use crate::rules::RollPeriodFormula;
use crate::ship::{Condition, Particulars};
use crate::G_M_S2;
use serde::Serialize;
use std::f64::consts::PI;
use thiserror::Error;

/// Amplitudes at which the equivalent linear ζ is matched to (α, γ), deg.
pub(crate) const MATCH_AMPLITUDES_DEG: [f64; 2] = [10.0, 25.0];

#[derive(Debug, Clone, PartialEq, Error)]
pub enum RollSetupError {
    #[error("the condition's roll period {0} s is not positive")]
    GivenPeriod(f64),
    #[error("GM {0:.3} m is not positive: the roll period formula T = 2CB/√GM needs GM > 0")]
    NonPositiveGm(f64),
}

/// Where the natural roll period came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum PeriodSource {
    /// The condition's `roll_period_s` (e.g. measured).
    Given,
    /// IS Code 2008 Part A 2.3.4, T = 2·C·B/√GM.
    Formula,
}

impl PeriodSource {
    /// e.g. "IS Code 2008 Part A 2.3.4 formula".
    pub fn describe(self) -> &'static str {
        match self {
            PeriodSource::Given => "condition roll_period_s",
            PeriodSource::Formula => "IS Code 2008 Part A 2.3.4 formula",
        }
    }
}

/// A natural roll period and its source.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RollPeriod {
    pub period_s: f64,
    pub source: PeriodSource,
}

impl RollPeriod {
    /// The condition's `given_s`, else the formula at breadth B, mean draft d, waterline
    /// length Lwl and GM (m).
    pub fn resolve(
        given_s: Option<f64>,
        formula: &RollPeriodFormula,
        breadth_m: f64,
        draft_m: f64,
        lwl_m: f64,
        gm_m: f64,
    ) -> Result<Self, RollSetupError> {
        match given_s {
            Some(t) if t > 0.0 => Ok(Self {
                period_s: t,
                source: PeriodSource::Given,
            }),
            Some(t) => Err(RollSetupError::GivenPeriod(t)),
            None => {
                let c = formula.c_coefficient(breadth_m, draft_m, lwl_m);
                formula
                    .period_s(c, breadth_m, gm_m)
                    .map(|period_s| Self {
                        period_s,
                        source: PeriodSource::Formula,
                    })
                    .ok_or(RollSetupError::NonPositiveGm(gm_m))
            }
        }
    }
}

/// What the setup needs of the ship and the condition.
#[derive(Debug, Clone, Copy)]
pub struct RollSetupInputs<'a> {
    pub particulars: &'a Particulars,
    pub condition: &'a Condition,
    pub displacement_t: f64,
    /// Upright draft at Lpp/2, block and midship coefficients.
    pub draft_m: f64,
    pub cb: f64,
    pub cm: f64,
    /// Solid KG above the baseline (the roll axis of Ikeda), m.
    pub kg_solid_m: f64,
    /// Free-surface-corrected GM, m.
    pub gm_m: f64,
    pub period: RollPeriod,
}

/// Roll damping coefficients of φ̈ + 2αφ̇ + γφ̇³ + … (MSC.1/Circ.1627 Level 2, the averaging
/// method of the C2 check).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, schemars::JsonSchema)]
pub struct RollDamping {
    pub alpha_per_s: f64,
    pub gamma_s: f64,
}

/// The roll period, inertia and damping of one condition.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RollSetup {
    pub period: RollPeriod,
    pub displacement_t: f64,
    /// GM the inertia is scaled on, m.
    pub gm_m: f64,
    /// The damping policy's choice and where it came from.
    pub damping: ResolvedDamping,
}

impl RollSetup {
    /// Resolves the damping at ω0 = 2π/T_φ.
    pub fn resolve(inp: &RollSetupInputs) -> Self {
        let damping = resolve_roll_damping(&DampingInputs {
            particulars: inp.particulars,
            condition: inp.condition,
            draft_m: inp.draft_m,
            cb: inp.cb,
            cm: inp.cm,
            kg_solid_m: inp.kg_solid_m,
            gm_m: inp.gm_m,
            omega0_rad_s: 2.0 * PI / inp.period.period_s,
        });
        Self {
            period: inp.period,
            displacement_t: inp.displacement_t,
            gm_m: inp.gm_m,
            damping,
        }
    }

    /// Natural period T_φ, s.
    pub fn period_s(&self) -> f64 {
        self.period.period_s
    }

    /// Natural frequency ω0 = 2π/T_φ, rad/s.
    pub fn omega0_rad_s(&self) -> f64 {
        2.0 * PI / self.period.period_s
    }

    /// Total roll inertia I + a44 = Δ·g·GM/ω0², kg·m².
    pub fn inertia_kgm2(&self) -> f64 {
        self.inertia_for_kgm2(self.displacement_t)
    }

    /// [`Self::inertia_kgm2`] for a model of displacement `displacement_t` (its own mass, so
    /// that its natural period is T_φ exactly), kg·m².
    pub fn inertia_for_kgm2(&self, displacement_t: f64) -> f64 {
        let w = self.omega0_rad_s();
        1000.0 * displacement_t * G_M_S2 * self.gm_m / (w * w)
    }

    /// The 1-DOF roll model on `restoring` (whose GM sets the inertia), damping
    /// b1·φ̇ + b2·φ̇|φ̇|.
    pub fn roll_model(&self, restoring: Restoring) -> Result<RollModel, RollError> {
        RollModel::from_natural_period(
            self.displacement_t,
            self.period.period_s,
            restoring,
            self.damping.roll_model(),
        )
    }

    /// (α, γ) at `speed_m_s` (see [`alpha_gamma`]).
    pub(crate) fn alpha_gamma(&self, speed_m_s: f64) -> Result<RollDamping, String> {
        alpha_gamma(&self.damping, speed_m_s)
    }
}

/// (α, γ) of φ̈ + 2αφ̇ + γφ̇³ + … matched to the equivalent linear ζ at φa = 10° and 25°
/// (MSC.1/Circ.1627 Level 2): with B_eq/(I + A44) = 2ζ_eq·ω = 2α + ¾γω²φa², two amplitudes
/// give α and γ. A constant ζ gives α = ζω, γ = 0.
pub(crate) fn alpha_gamma(d: &ResolvedDamping, speed_m_s: f64) -> Result<RollDamping, String> {
    let w = d.omega0_rad_s;
    let [a1, a2] = MATCH_AMPLITUDES_DEG;
    let z = |a: f64| d.equivalent_zeta(a, speed_m_s).map_err(|e| e.to_string());
    let (p1, p2) = (a1.to_radians(), a2.to_radians());
    let (z1, z2) = (z(a1)?, z(a2)?);
    let gamma = 2.0 * w * (z2 - z1) / (0.75 * w * w * (p2 * p2 - p1 * p1));
    let alpha = w * z1 - 0.375 * gamma * w * w * p1 * p1;
    if !(alpha >= 0.0 && gamma >= 0.0) {
        return Err(format!(
            "the damping gives α = {alpha:.4e} 1/s, γ = {gamma:.4e} s at {speed_m_s:.2} m/s: a negative coefficient"
        ));
    }
    Ok(RollDamping {
        alpha_per_s: alpha,
        gamma_s: gamma,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::damping_policy::DampingSource;

    fn constant(zeta: f64, omega0: f64) -> ResolvedDamping {
        ResolvedDamping {
            source: DampingSource::ConditionRatio { zeta },
            assumed: false,
            text: String::new(),
            omega0_rad_s: omega0,
        }
    }

    /// A constant ζ gives α = ζω0, γ = 0; the inertia is Δ g GM (T/2π)².
    #[test]
    fn constant_ratio_and_inertia() {
        let s = RollSetup {
            period: RollPeriod {
                period_s: 12.0,
                source: PeriodSource::Given,
            },
            displacement_t: 10_000.0,
            gm_m: 1.5,
            damping: constant(0.05, 2.0 * PI / 12.0),
        };
        let d = s.alpha_gamma(3.0).unwrap();
        assert!((d.alpha_per_s - 0.05 * 2.0 * PI / 12.0).abs() < 1e-15);
        assert_eq!(d.gamma_s, 0.0);
        let want = 1e7 * G_M_S2 * 1.5 * (12.0 / (2.0 * PI)).powi(2);
        assert!((s.inertia_kgm2() / want - 1.0).abs() < 1e-14);
    }

    #[test]
    fn the_period_is_given_or_the_formula() {
        let f = RollPeriodFormula::IS_CODE_2008;
        let p = RollPeriod::resolve(Some(14.0), &f, 25.4, 9.5, 177.8, -1.0).unwrap();
        assert_eq!((p.period_s, p.source), (14.0, PeriodSource::Given));
        let p = RollPeriod::resolve(None, &f, 25.4, 9.5, 177.8, 0.99).unwrap();
        assert_eq!(p.source, PeriodSource::Formula);
        assert!((p.period_s - 18.28).abs() < 0.01);
        assert_eq!(
            RollPeriod::resolve(None, &f, 25.4, 9.5, 177.8, -0.1),
            Err(RollSetupError::NonPositiveGm(-0.1))
        );
        assert_eq!(
            RollPeriod::resolve(Some(0.0), &f, 25.4, 9.5, 177.8, 1.0),
            Err(RollSetupError::GivenPeriod(0.0))
        );
    }
}
