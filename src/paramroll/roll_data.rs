//! The ship's roll period and damping for Level 2 and the time domain (the choices are listed
//! in [`super::screen`]'s module docs): shared by the 1-DOF screening and the 3-DOF direct run.

use super::level2::RollDamping;
use crate::dynamics::ikeda::{simplified_ikeda, IkedaInput};
use crate::hydrostatics::condition::ResolvedCondition;
use crate::hydrostatics::upright::Hydrostatics;
use crate::paramroll::screen::{KNOT_M_S, SEA_WATER_NU_M2_S};
use crate::ship::{Condition, Particulars};
use serde::Serialize;
use std::f64::consts::PI;

/// Where the roll damping came from.
#[derive(Debug, Clone, Serialize)]
#[serde(tag = "source", rename_all = "snake_case")]
pub enum DampingSource {
    ConditionRatio { zeta: f64 },
    SimplifiedIkeda { amplitudes_deg: [f64; 2] },
    Unavailable { reason: String },
}

/// The ship's roll data for Level 2 and the time domain.
pub(crate) struct RollData {
    pub period_s: f64,
    pub period_source: &'static str,
    pub damping: DampingSource,
    /// (α, γ) per speed, when damping is available.
    ikeda: Option<IkedaInput>,
    zeta: Option<f64>,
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
        let speed_kn = cond.service_speed_or(p.service_speed_kn);
        let l = p.lpp_m;
        let (damping, ikeda, zeta) = match cond.roll_damping_ratio {
            Some(z) => (DampingSource::ConditionRatio { zeta: z }, None, Some(z)),
            None => {
                let base = IkedaInput {
                    lpp_m: l,
                    beam_m: p.breadth_m,
                    draft_m: hydro.draft_m,
                    cb: hydro.cb,
                    cm: hydro.cm,
                    kg_m: rc.kg_solid_m,
                    gm_m: gm,
                    phi_a_deg: 10.0,
                    omega_rad_s: 2.0 * PI / period_s,
                    bk_breadth_m: p.bilge_keel_breadth_m.unwrap_or(0.0),
                    bk_length_m: p.bilge_keel_length_m.unwrap_or(0.0),
                    speed_m_s: 0.0,
                    rho_kg_m3: 1000.0 * rc.loading.water_density_t_m3,
                    nu_m2_s: SEA_WATER_NU_M2_S,
                };
                match ikeda_validity(&base, p.bilge_keel_area_m2, speed_kn) {
                    Ok(()) => (
                        DampingSource::SimplifiedIkeda {
                            amplitudes_deg: [10.0, 25.0],
                        },
                        Some(base),
                        None,
                    ),
                    Err(reason) => (
                        DampingSource::Unavailable {
                            reason: format!(
                                "no roll_damping_ratio in the condition and simplified Ikeda is not applicable: {reason}"
                            ),
                        },
                        None,
                        None,
                    ),
                }
            }
        };
        RollData {
            period_s,
            period_source,
            damping,
            ikeda,
            zeta,
        }
    }

    /// (α, γ) at `speed_m_s`; `None` when no damping is available.
    pub(crate) fn coefficients(&self, speed_m_s: f64) -> Result<Option<RollDamping>, String> {
        let w = 2.0 * PI / self.period_s;
        if let Some(z) = self.zeta {
            return Ok(Some(RollDamping {
                alpha_per_s: z * w,
                gamma_s: 0.0,
            }));
        }
        let Some(base) = self.ikeda else {
            return Ok(None);
        };
        ikeda_alpha_gamma(&base, speed_m_s).map(Some)
    }
}

/// (α, γ) from simplified Ikeda at φa = 10°, 25° (sgisc.md §2.5): with I + A44 = ρgVGM/ω²
/// and ζ_eq = B44·ω/(2ρgV·GM), B44/(I + A44) = 2ζ_eq·ω = 2α + ¾γω²φa².
fn ikeda_alpha_gamma(base: &IkedaInput, speed_m_s: f64) -> Result<RollDamping, String> {
    let w = base.omega_rad_s;
    let z = |a: f64| {
        simplified_ikeda(&IkedaInput {
            phi_a_deg: a,
            speed_m_s,
            ..*base
        })
        .map(|r| r.zeta)
        .map_err(|e| e.to_string())
    };
    let (p1, p2) = (10f64.to_radians(), 25f64.to_radians());
    let (z1, z2) = (z(10.0)?, z(25.0)?);
    let gamma = 2.0 * w * (z2 - z1) / (0.75 * w * w * (p2 * p2 - p1 * p1));
    let alpha = w * z1 - 0.375 * gamma * w * w * p1 * p1;
    if !(alpha >= 0.0 && gamma >= 0.0) {
        return Err(format!(
            "Ikeda gives α = {alpha:.4e} 1/s, γ = {gamma:.4e} s: a negative coefficient"
        ));
    }
    Ok(RollDamping {
        alpha_per_s: alpha,
        gamma_s: gamma,
    })
}

fn ikeda_validity(base: &IkedaInput, ak_m2: f64, speed_kn: Option<f64>) -> Result<(), String> {
    if ak_m2 > 0.0 && (base.bk_breadth_m <= 0.0 || base.bk_length_m <= 0.0) {
        return Err("the ship has bilge keels (bilge_keel_area_m2 > 0) but no bilge_keel_length_m / bilge_keel_breadth_m".into());
    }
    for v in [0.0, speed_kn.unwrap_or(0.0) * KNOT_M_S] {
        for a in [10.0, 25.0] {
            let r = simplified_ikeda(&IkedaInput {
                phi_a_deg: a,
                speed_m_s: v,
                ..*base
            })
            .map_err(|e| e.to_string())?;
            if let Some(x) = r.violations.first() {
                return Err(format!(
                    "{} = {:.4} outside its validity range [{}, {}]",
                    x.parameter, x.value, x.lo, x.hi
                ));
            }
        }
    }
    Ok(())
}
