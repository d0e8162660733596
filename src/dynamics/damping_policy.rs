//! One roll-damping policy for every command (`weather-sim`, `paramroll`, `roll3dof`, the
//! report): the damping of a loading condition and a record of where it came from
//! (ITTC 7.5-02-07-04.5; MSC.1/Circ.1627 asks for Ikeda's method or model tests).
//!
//! Precedence, the first that applies:
//! 1. **given**: the condition's `roll_damping_ratio` ζ (0 = undamped);
//! 2. **measured**: the condition's `[condition.damping]`, else the ship's `[damping]`
//!    (b1/I and b2/I, or a ζ(φ) table reduced to its least-squares line; `ship::damping`);
//! 3. **simplified Ikeda** (ikeda.rs) when the bilge keels are given by length and breadth
//!    (or there are none), every input lies in its validity box, and the zero-speed
//!    B44_eq(φa) over 5–30° fits b1 + b2 with both parts ≥ 0;
//! 4. otherwise **assumed**: ζ = [`ASSUMED_ZETA`] (a common placeholder in practice; no
//!    IMO default exists), with the reason. Every output shows it as ASSUMED.
//!
//! Given and measured damping applies at every speed (a decay test is usually at zero
//! speed, and forward speed normally adds damping); Ikeda adds its own speed terms. Ikeda's
//! inputs are the upright draft at Lpp/2, its Cb and Cm, the solid KG (the roll axis at G),
//! the free-surface-corrected GM and the consumer's natural roll frequency ω0.
//!
//! Consumers reduce the law to their model: [`ResolvedDamping::roll_model`] gives the
//! b1·φ̇ + b2·φ̇|φ̇| model (weather criterion), [`ResolvedDamping::equivalent_zeta`] the
//! equivalent linear ζ at an amplitude and speed (parametric roll's α, γ).

use super::damping::{Damping, IkedaDamping};
use super::ikeda::{fit_linear_quadratic, simplified_ikeda, IkedaError, IkedaInput};
use crate::ship::{Condition, MeasuredDamping, MeasuredForm, Particulars};
use serde::Serialize;
use std::f64::consts::PI;

/// Linear damping ratio used when nothing is given, measured or computable (common practice,
/// not an IMO value).
pub(crate) const ASSUMED_ZETA: f64 = 0.05;
/// Amplitudes of the zero-speed Ikeda fit b1 + b2 (deg).
pub(crate) const IKEDA_FIT_AMPLITUDES_DEG: [f64; 6] = [5.0, 10.0, 15.0, 20.0, 25.0, 30.0];
/// Kinematic viscosity of sea water at 15 °C (ITTC 7.5-02-01-03), m²/s, for Ikeda friction.
pub(crate) const SEA_WATER_NU_M2_S: f64 = 1.188_31e-6;

/// What the policy needs of the ship and the condition.
#[derive(Debug, Clone, Copy)]
pub(crate) struct DampingInputs<'a> {
    pub particulars: &'a Particulars,
    pub condition: &'a Condition,
    /// Upright draft at Lpp/2, block and midship coefficients.
    pub draft_m: f64,
    pub cb: f64,
    pub cm: f64,
    /// Solid KG above the baseline, m.
    pub kg_solid_m: f64,
    /// Free-surface-corrected GM, m.
    pub gm_m: f64,
    /// Natural roll frequency of the consumer's model, rad/s.
    pub omega0_rad_s: f64,
}

/// Where the damping came from.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
#[serde(tag = "source", rename_all = "snake_case")]
pub enum DampingSource {
    /// The condition's `roll_damping_ratio`.
    ConditionRatio { zeta: f64 },
    /// The ship file's `[condition.damping]` or `[damping]`.
    Measured { measured: MeasuredDamping },
    /// Simplified Ikeda inside its validity box: the inputs (zero speed, 10°) and the
    /// zero-speed fit b1 + b2.
    SimplifiedIkeda {
        input: IkedaInput,
        fit: IkedaDamping,
    },
    /// Nothing given or measured, and Ikeda not applicable (`reason`).
    Assumed { zeta: f64, reason: String },
}

/// A condition's roll damping and its provenance.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct ResolvedDamping {
    #[serde(flatten)]
    pub source: DampingSource,
    /// True when the value is assumed rather than given, measured or computed.
    pub assumed: bool,
    /// One sentence saying what it is and where it came from ("ASSUMED …" when assumed).
    pub text: String,
    /// Natural roll frequency it was resolved for, rad/s.
    pub omega0_rad_s: f64,
}

/// Resolves the damping of `inp.condition` by the precedence of the module doc.
pub(crate) fn resolve_roll_damping(inp: &DampingInputs) -> ResolvedDamping {
    let cond = inp.condition;
    let (source, text) = if let Some(z) = cond.roll_damping_ratio {
        let text = if z == 0.0 {
            "undamped (roll_damping_ratio = 0 in the condition)".to_string()
        } else {
            format!("linear ζ = {z} (roll_damping_ratio in the condition)")
        };
        (DampingSource::ConditionRatio { zeta: z }, text)
    } else if let Some(m) = &cond.damping {
        (
            DampingSource::Measured {
                measured: m.clone(),
            },
            measured_text(m),
        )
    } else {
        match ikeda(inp) {
            Ok((input, fit)) => (
                DampingSource::SimplifiedIkeda { input, fit },
                "simplified Ikeda (Kawahara, Maekawa & Ikeda 2009), every input inside its validity box"
                    .to_string(),
            ),
            Err(why) => {
                let text = format!(
                    "ASSUMED linear ζ = {ASSUMED_ZETA}: no roll_damping_ratio or [damping] in the ship file, and simplified Ikeda is not applicable ({why})"
                );
                (
                    DampingSource::Assumed {
                        zeta: ASSUMED_ZETA,
                        reason: format!("simplified Ikeda not applicable: {why}"),
                    },
                    text,
                )
            }
        }
    };
    ResolvedDamping {
        assumed: matches!(source, DampingSource::Assumed { .. }),
        source,
        text,
        omega0_rad_s: inp.omega0_rad_s,
    }
}

fn measured_text(m: &MeasuredDamping) -> String {
    let from = match &m.source {
        Some(s) => format!("ship file {}, {s}", m.table_key()),
        None => format!("ship file {}", m.table_key()),
    };
    match &m.form {
        MeasuredForm::LinearQuadratic {
            b1_per_inertia_1_s,
            b2_per_inertia,
        } => format!(
            "measured ({from}): b1/I = {b1_per_inertia_1_s:.5e} 1/s, b2/I = {b2_per_inertia:.5} 1/rad"
        ),
        MeasuredForm::ZetaTable {
            rows,
            zeta1,
            b2_per_inertia,
        } => format!(
            "measured ζ(φ) table ({from}; {} rows, {}–{}°, extrapolated beyond them): ζ1 = {zeta1:.5}, b2/I = {b2_per_inertia:.5} 1/rad",
            rows.len(),
            rows.first().map_or(0.0, |r| r.amplitude_deg),
            rows.last().map_or(0.0, |r| r.amplitude_deg)
        ),
    }
}

/// Simplified Ikeda if it applies (module doc, step 3), else why not.
fn ikeda(inp: &DampingInputs) -> Result<(IkedaInput, IkedaDamping), String> {
    let p = inp.particulars;
    let (bk_breadth_m, bk_length_m) = match (p.bilge_keel_breadth_m, p.bilge_keel_length_m) {
        (Some(b), Some(l)) => (b, l),
        _ if p.bilge_keel_area_m2 > 0.0 => {
            return Err(
                "bilge keels are given only as an area; Ikeda needs bilge_keel_length_m and bilge_keel_breadth_m"
                    .into(),
            )
        }
        _ => (0.0, 0.0),
    };
    let input = IkedaInput {
        lpp_m: p.lpp_m,
        beam_m: p.breadth_m,
        draft_m: inp.draft_m,
        cb: inp.cb,
        cm: inp.cm,
        kg_m: inp.kg_solid_m,
        gm_m: inp.gm_m,
        phi_a_deg: 10.0,
        omega_rad_s: inp.omega0_rad_s,
        bk_breadth_m,
        bk_length_m,
        speed_m_s: 0.0,
        rho_kg_m3: inp.condition.water_density_t_m3 * 1000.0,
        nu_m2_s: SEA_WATER_NU_M2_S,
    };
    // The validity box depends on the hull and ω only, not on amplitude or speed.
    let at10 = simplified_ikeda(&input).map_err(|e| e.to_string())?;
    if !at10.violations.is_empty() {
        return Err(at10
            .violations
            .iter()
            .map(|v| {
                format!(
                    "{} = {:.3} outside [{}, {}]",
                    v.parameter, v.value, v.lo, v.hi
                )
            })
            .collect::<Vec<_>>()
            .join(", "));
    }
    let fit = fit_linear_quadratic(&input, &IKEDA_FIT_AMPLITUDES_DEG).map_err(|e| e.to_string())?;
    Ok((input, fit))
}

impl ResolvedDamping {
    pub fn is_assumed(&self) -> bool {
        self.assumed
    }

    /// The model b1·φ̇ + b2·φ̇|φ̇| (reduced with the model's inertia and ω0 by
    /// [`Damping::resolve`]); Ikeda as its zero-speed fit over 5–30°.
    pub fn roll_model(&self) -> Damping {
        match &self.source {
            DampingSource::ConditionRatio { zeta } if *zeta == 0.0 => Damping::None,
            DampingSource::ConditionRatio { zeta } | DampingSource::Assumed { zeta, .. } => {
                Damping::LinearRatio { zeta: *zeta }
            }
            DampingSource::Measured { measured } => match &measured.form {
                MeasuredForm::LinearQuadratic {
                    b1_per_inertia_1_s,
                    b2_per_inertia,
                } => Damping::PerInertia {
                    b1_per_inertia_1_s: *b1_per_inertia_1_s,
                    b2_per_inertia: *b2_per_inertia,
                },
                MeasuredForm::ZetaTable {
                    zeta1,
                    b2_per_inertia,
                    ..
                } => Damping::ZetaLine {
                    zeta1: *zeta1,
                    b2_per_inertia: *b2_per_inertia,
                },
            },
            DampingSource::SimplifiedIkeda { fit, .. } => Damping::Ikeda(fit.clone()),
        }
    }

    /// Equivalent linear ratio ζ_eq = B_eq/(2 I ω0) at roll amplitude `amplitude_deg` and
    /// speed `speed_m_s`: for b1, b2 per unit inertia B_eq/I = b1/I + (8/(3π))·ω0·φa·b2/I
    /// (damping.rs), so ζ_eq = (b1/I)/(2ω0) + (4/(3π))·(b2/I)·φa; Ikeda's own ζ at that
    /// amplitude and speed.
    pub(crate) fn equivalent_zeta(
        &self,
        amplitude_deg: f64,
        speed_m_s: f64,
    ) -> Result<f64, IkedaError> {
        let phi = amplitude_deg.to_radians();
        let k = 4.0 / (3.0 * PI);
        Ok(match &self.source {
            DampingSource::ConditionRatio { zeta } | DampingSource::Assumed { zeta, .. } => *zeta,
            DampingSource::Measured { measured } => match &measured.form {
                MeasuredForm::LinearQuadratic {
                    b1_per_inertia_1_s,
                    b2_per_inertia,
                } => b1_per_inertia_1_s / (2.0 * self.omega0_rad_s) + k * b2_per_inertia * phi,
                MeasuredForm::ZetaTable {
                    zeta1,
                    b2_per_inertia,
                    ..
                } => zeta1 + k * b2_per_inertia * phi,
            },
            DampingSource::SimplifiedIkeda { input, .. } => {
                simplified_ikeda(&IkedaInput {
                    phi_a_deg: amplitude_deg,
                    speed_m_s,
                    ..*input
                })?
                .zeta
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ship::{load_ship, DampingScope, Ship, ZetaRow};
    use std::path::Path;

    fn ship(sample: &str) -> Ship {
        load_ship(
            &Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("ships")
                .join(sample)
                .join("ship.toml"),
        )
        .unwrap()
    }

    /// The design condition's upright draft, Cb, Cm (replaced when given), solid KG and GM,
    /// with ω0 from the IS Code period the roll models use (18.28 s on the S175).
    fn inputs<'a>(s: &'a Ship, c: &'a Condition, cm: Option<f64>) -> DampingInputs<'a> {
        let hull = crate::hydrostatics::condition::hull_model(s);
        let rc = crate::hydrostatics::condition::resolve(s, &hull, c).unwrap();
        let (h, _) = crate::hydrostatics::condition::condition_upright(&hull, c, &rc).unwrap();
        DampingInputs {
            particulars: &s.particulars,
            condition: c,
            draft_m: h.draft_m,
            cb: h.cb,
            cm: cm.unwrap_or(h.cm),
            kg_solid_m: rc.kg_solid_m,
            gm_m: h.gmt_m.unwrap(),
            omega0_rad_s: 2.0 * PI / 18.28,
        }
    }

    #[test]
    fn precedence_given_then_measured_then_ikeda_then_assumed() {
        let s = ship("s175");
        let mut c = s.conditions[0].clone();
        // S175 proportions: Ikeda applies.
        let r = resolve_roll_damping(&inputs(&s, &c, None));
        assert!(
            matches!(r.source, DampingSource::SimplifiedIkeda { .. }) && !r.assumed,
            "{}",
            r.text
        );
        // A measured table wins over Ikeda.
        let measured = MeasuredDamping {
            scope: DampingScope::Ship,
            form: MeasuredForm::LinearQuadratic {
                b1_per_inertia_1_s: 0.002,
                b2_per_inertia: 0.1,
            },
            source: Some("decay test".into()),
        };
        c.damping = Some(measured.clone());
        let r = resolve_roll_damping(&inputs(&s, &c, None));
        assert_eq!(r.source, DampingSource::Measured { measured });
        assert!(r.text.contains("[damping], decay test"), "{}", r.text);
        // The condition's ratio wins over everything.
        c.roll_damping_ratio = Some(0.0);
        let r = resolve_roll_damping(&inputs(&s, &c, None));
        assert_eq!(r.roll_model(), Damping::None);
        // Outside the box (Cm = 0.8): assumed, labelled, with the reason.
        let c = s.conditions[0].clone();
        let r = resolve_roll_damping(&inputs(&s, &c, Some(0.8)));
        assert!(r.assumed && r.text.starts_with("ASSUMED linear ζ = 0.05"));
        assert!(
            r.text.contains("Cm = 0.800 outside [0.9, 0.99]"),
            "{}",
            r.text
        );
        assert_eq!(r.roll_model(), Damping::LinearRatio { zeta: 0.05 });
        // Bilge keels known only by area: Ikeda would omit their dominant term.
        let mut area_only = s.clone();
        area_only.particulars.bilge_keel_length_m = None;
        let r = resolve_roll_damping(&inputs(&area_only, &c, None));
        assert!(
            r.assumed && r.text.contains("only as an area"),
            "{}",
            r.text
        );
    }

    /// The per-inertia forms reproduce the energy relation of damping.rs: ζ_eq at φa equals
    /// the equivalent linear B_eq/(2Iω0) of the dimensional b1, b2 the roll model gets.
    #[test]
    fn equivalent_zeta_matches_the_dimensional_model() {
        let s = ship("s175");
        let (inertia, w0) = (2.0e9, 0.34);
        for form in [
            MeasuredForm::LinearQuadratic {
                b1_per_inertia_1_s: 0.004,
                b2_per_inertia: 0.12,
            },
            MeasuredForm::ZetaTable {
                rows: vec![
                    ZetaRow {
                        amplitude_deg: 5.0,
                        zeta: 0.01,
                    },
                    ZetaRow {
                        amplitude_deg: 15.0,
                        zeta: 0.02,
                    },
                ],
                zeta1: 0.005,
                b2_per_inertia: 0.75 * PI * 0.01 / 10f64.to_radians(),
            },
        ] {
            let mut c = s.conditions[0].clone();
            c.damping = Some(MeasuredDamping {
                scope: DampingScope::Condition,
                form,
                source: None,
            });
            let mut i = inputs(&s, &c, None);
            i.omega0_rad_s = w0;
            let r = resolve_roll_damping(&i);
            let lq = r.roll_model().resolve(inertia, w0).unwrap();
            for a in [5.0, 10.0, 25.0] {
                let b_eq = lq.b1 + 8.0 / (3.0 * PI) * lq.b2 * w0 * f64::to_radians(a);
                let want = b_eq / (2.0 * inertia * w0);
                let got = r.equivalent_zeta(a, 3.0).unwrap();
                assert!((got / want - 1.0).abs() < 1e-12, "{a}: {got} vs {want}");
            }
        }
    }
}
