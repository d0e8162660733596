//! The ship's roll period and damping for Level 2 and the time domain (the choices are listed
//! in [`super::screen`]'s module docs): shared by the 1-DOF screening and the 3-DOF direct run.
//! The damping is the one policy of [`crate::dynamics::damping_policy`].

use super::level2::RollDamping;
use crate::dynamics::damping_policy::{resolve_roll_damping, DampingInputs, ResolvedDamping};
use crate::hydrostatics::condition::ResolvedCondition;
use crate::hydrostatics::upright::Hydrostatics;
use crate::ship::{Condition, Particulars};
use std::f64::consts::PI;

/// Amplitudes at which the equivalent linear ζ is matched to (α, γ), deg.
pub const MATCH_AMPLITUDES_DEG: [f64; 2] = [10.0, 25.0];

/// The ship's roll data for Level 2 and the time domain.
pub(crate) struct RollData {
    pub period_s: f64,
    pub period_source: &'static str,
    pub damping: ResolvedDamping,
}

impl RollData {
    /// Roll period and damping of condition `cond` (see the module docs of [`super::screen`]).
    pub(crate) fn resolve(
        p: &Particulars,
        cond: &Condition,
        hydro: &Hydrostatics,
        rc: &ResolvedCondition,
        gm: f64,
    ) -> Self {
        let (period_s, period_source) = match cond.roll_period_s {
            Some(t) => (t, "condition roll_period_s"),
            None => {
                let c = 0.373 + 0.023 * p.breadth_m / hydro.draft_m - 0.043 * hydro.lwl_m / 100.0;
                (
                    2.0 * c * p.breadth_m / gm.sqrt(),
                    "IS Code 2008 Part A 2.3.4 formula",
                )
            }
        };
        let damping = resolve_roll_damping(&DampingInputs {
            particulars: p,
            condition: cond,
            draft_m: hydro.draft_m,
            cb: hydro.cb,
            cm: hydro.cm,
            kg_solid_m: rc.kg_solid_m,
            gm_m: gm,
            omega0_rad_s: 2.0 * PI / period_s,
        });
        RollData {
            period_s,
            period_source,
            damping,
        }
    }

    /// (α, γ) at `speed_m_s` (see [`alpha_gamma`]).
    pub(crate) fn coefficients(&self, speed_m_s: f64) -> Result<RollDamping, String> {
        alpha_gamma(&self.damping, speed_m_s)
    }
}

/// (α, γ) of φ̈ + 2αφ̇ + γφ̇³ + … matched to the equivalent linear ζ at φa = 10° and 25°
/// (sgisc.md §2.5): with B_eq/(I + A44) = 2ζ_eq·ω = 2α + ¾γω²φa², two amplitudes give
/// α and γ. A constant ζ gives α = ζω, γ = 0.
pub fn alpha_gamma(d: &ResolvedDamping, speed_m_s: f64) -> Result<RollDamping, String> {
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
