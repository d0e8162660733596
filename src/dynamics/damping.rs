//! Roll damping models and the damping moment (Matusiak, Dynamics of a Rigid Ship, §8 and eq.
//! (10.1); ITTC 7.5-02-07-04.5).
//!
//! Every model is reduced, once and before any time loop, to the linear + quadratic form
//! `M_d = b1·φ̇ + b2·φ̇|φ̇|` (b1 in N·m·s, b2 in N·m·s²) by [`Damping::resolve`].
//!
//! Energy relations used (harmonic roll φ = φa sin ωt, total inertia I, ω ≈ ω0, light damping):
//! * linear: energy lost per half cycle = (π/2)·b1·ω·φa², so the decrement per half cycle is
//!   Δφ = π·ζ·φa with ζ = b1/(2 I ω0);
//! * quadratic: energy lost per half cycle = (4/3)·b2·ω²·φa³, so Δφ = (4/3)(b2/I)·φa²,
//!   and the equivalent linear coefficient is B_eq = (8/(3π))·b2·ω·φa.
//! * **Bertin** (MSC.1/Circ.1200 §4.6): Δφ per half cycle = N(φa)·φa², φ and Δφ in degrees,
//!   N in 1/deg. N in 1/rad is N_deg·180/π. A tabulated N(φa) is fitted by least squares to
//!   N(φa) = a/φa + c (i.e. Δφ = a·φa + c·φa², the linear + quadratic decrement), then
//!   b1 = 2 I ω0 a/π and b2 = (3/4)·I·c_rad. A single row gives pure quadratic damping (a = 0).

use thiserror::Error;

/// Linear + quadratic damping coefficients, dimensional.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct LinQuad {
    /// N·m·s.
    pub b1: f64,
    /// N·m·s².
    pub b2: f64,
}

impl LinQuad {
    /// Damping moment b1·φ̇ + b2·φ̇|φ̇| (N·m), φ̇ in rad/s; it opposes the motion.
    #[inline]
    pub fn moment(&self, phi_dot: f64) -> f64 {
        self.b1 * phi_dot + self.b2 * phi_dot * phi_dot.abs()
    }
}

/// One row of Bertin's N against mean amplitude.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, schemars::JsonSchema)]
pub struct BertinPoint {
    pub amplitude_deg: f64,
    /// N in 1/deg.
    pub n_per_deg: f64,
}

/// Ikeda damping already reduced to b1, b2 (see `ikeda::fit_linear_quadratic`).
#[derive(Debug, Clone, PartialEq, serde::Serialize, schemars::JsonSchema)]
pub struct IkedaDamping {
    pub b1: f64,
    pub b2: f64,
    /// Amplitudes (deg) and equivalent-linear B44 (N·m·s) the fit was made on.
    pub amplitudes_deg: Vec<f64>,
    pub b44_eq: Vec<f64>,
}

/// A damping model.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub enum Damping {
    None,
    /// Linear damping ratio ζ = b1/(2 I ω0).
    LinearRatio {
        zeta: f64,
    },
    /// b1·φ̇ + b2·φ̇|φ̇| in N·m·s and N·m·s².
    LinearQuadratic {
        b1: f64,
        b2: f64,
    },
    /// Bertin's N(φa), 1/deg, against mean amplitude in degrees.
    Bertin {
        table: Vec<BertinPoint>,
    },
    Ikeda(IkedaDamping),
    /// Per unit total inertia I: b1 = (b1/I)·I, b2 = (b2/I)·I (a measured decay).
    PerInertia {
        b1_per_inertia_1_s: f64,
        b2_per_inertia: f64,
    },
    /// ζ(φ) = ζ1 + (4/(3π))(b2/I)φ: b1 = 2 ζ1 I ω0, b2 = (b2/I)·I (a measured ζ table).
    ZetaLine {
        zeta1: f64,
        b2_per_inertia: f64,
    },
}

#[derive(Debug, Clone, PartialEq, Error)]
pub enum DampingError {
    #[error("damping parameter {name} = {value} must be finite and non-negative")]
    Negative { name: &'static str, value: f64 },
    #[error("Bertin table is empty")]
    EmptyBertin,
    #[error("Bertin table row {row}: amplitude {amplitude_deg}° and N {n_per_deg}/deg must be positive and finite")]
    BadBertinRow {
        row: usize,
        amplitude_deg: f64,
        n_per_deg: f64,
    },
    #[error("Bertin table fit gives negative coefficients (a = {a}, c = {c} 1/deg): N must not grow faster than 1/φ falls")]
    BertinFitNegative { a: f64, c: f64 },
    #[error("inertia {inertia} kg·m² and natural frequency {omega0} rad/s must be positive")]
    BadModel { inertia: f64, omega0: f64 },
}

fn non_negative(name: &'static str, value: f64) -> Result<f64, DampingError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(DampingError::Negative { name, value })
    }
}

/// Least-squares fit of N(φ) = a/φ + c (φ in deg): returns (a, c), a dimensionless, c in 1/deg.
pub fn fit_bertin(table: &[BertinPoint]) -> Result<(f64, f64), DampingError> {
    if table.is_empty() {
        return Err(DampingError::EmptyBertin);
    }
    for (row, p) in table.iter().enumerate() {
        if !(p.amplitude_deg > 0.0
            && p.n_per_deg > 0.0
            && p.amplitude_deg.is_finite()
            && p.n_per_deg.is_finite())
        {
            return Err(DampingError::BadBertinRow {
                row,
                amplitude_deg: p.amplitude_deg,
                n_per_deg: p.n_per_deg,
            });
        }
    }
    if table.len() == 1 {
        return Ok((0.0, table[0].n_per_deg));
    }
    // Linear least squares in the basis (1/φ, 1).
    let (mut s11, mut s12, mut s22, mut r1, mut r2) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for p in table {
        let u = 1.0 / p.amplitude_deg;
        s11 += u * u;
        s12 += u;
        s22 += 1.0;
        r1 += u * p.n_per_deg;
        r2 += p.n_per_deg;
    }
    let det = s11 * s22 - s12 * s12;
    if det.abs() < 1e-300 {
        // All amplitudes equal: pure quadratic with the mean N.
        return Ok((0.0, r2 / s22));
    }
    let a = (r1 * s22 - r2 * s12) / det;
    let c = (s11 * r2 - s12 * r1) / det;
    if a < 0.0 || c < 0.0 {
        return Err(DampingError::BertinFitNegative { a, c });
    }
    Ok((a, c))
}

impl Damping {
    /// Reduces the model to b1, b2 for total inertia `inertia` (kg·m²) and natural
    /// frequency `omega0` (rad/s).
    pub fn resolve(&self, inertia: f64, omega0: f64) -> Result<LinQuad, DampingError> {
        if !(inertia > 0.0 && omega0 > 0.0 && inertia.is_finite() && omega0.is_finite()) {
            return Err(DampingError::BadModel { inertia, omega0 });
        }
        Ok(match self {
            Damping::None => LinQuad { b1: 0.0, b2: 0.0 },
            Damping::LinearRatio { zeta } => LinQuad {
                b1: 2.0 * non_negative("zeta", *zeta)? * inertia * omega0,
                b2: 0.0,
            },
            Damping::LinearQuadratic { b1, b2 } => LinQuad {
                b1: non_negative("b1", *b1)?,
                b2: non_negative("b2", *b2)?,
            },
            Damping::Bertin { table } => {
                let (a, c_deg) = fit_bertin(table)?;
                LinQuad {
                    b1: 2.0 * inertia * omega0 * a / std::f64::consts::PI,
                    b2: 0.75 * inertia * c_deg.to_degrees(),
                }
            }
            Damping::Ikeda(k) => LinQuad {
                b1: non_negative("Ikeda b1", k.b1)?,
                b2: non_negative("Ikeda b2", k.b2)?,
            },
            Damping::PerInertia {
                b1_per_inertia_1_s,
                b2_per_inertia,
            } => LinQuad {
                b1: non_negative("b1/I", *b1_per_inertia_1_s)? * inertia,
                b2: non_negative("b2/I", *b2_per_inertia)? * inertia,
            },
            Damping::ZetaLine {
                zeta1,
                b2_per_inertia,
            } => LinQuad {
                b1: 2.0 * non_negative("zeta1", *zeta1)? * inertia * omega0,
                b2: non_negative("b2/I", *b2_per_inertia)? * inertia,
            },
        })
    }
}

/// Bertin's N (1/deg) implied by linear + quadratic damping at amplitude `amplitude_deg`:
/// N = Δφ/φ² with Δφ = π ζ1 φ + (4/3)(b2/I) φ² (radians), converted to degrees.
pub fn bertin_n_per_deg(lq: &LinQuad, inertia: f64, omega0: f64, amplitude_deg: f64) -> f64 {
    let phi = amplitude_deg.to_radians();
    let zeta1 = lq.b1 / (2.0 * inertia * omega0);
    let dphi = std::f64::consts::PI * zeta1 * phi + 4.0 / 3.0 * lq.b2 / inertia * phi * phi;
    (dphi / (phi * phi)).to_radians()
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    #[test]
    fn linear_ratio_gives_critical_fraction() {
        let lq = Damping::LinearRatio { zeta: 0.05 }
            .resolve(2.0e9, 0.3)
            .unwrap();
        assert!((lq.b1 - 2.0 * 0.05 * 2.0e9 * 0.3).abs() < 1e-3);
        assert_eq!(lq.moment(-0.1), -0.1 * lq.b1);
    }

    #[test]
    fn bertin_round_trip_through_energy_relation() {
        // Build a table from a known (b1, b2) through the energy relation and recover them.
        let (inertia, omega0) = (1.0e9, 0.35);
        let truth = LinQuad {
            b1: 2.0 * 0.01 * inertia * omega0,
            b2: 0.08 * inertia,
        };
        let table: Vec<BertinPoint> = [5.0, 10.0, 15.0, 20.0, 25.0]
            .iter()
            .map(|&a| BertinPoint {
                amplitude_deg: a,
                n_per_deg: bertin_n_per_deg(&truth, inertia, omega0, a),
            })
            .collect();
        let lq = Damping::Bertin { table }.resolve(inertia, omega0).unwrap();
        assert!((lq.b1 / truth.b1 - 1.0).abs() < 1e-9);
        assert!((lq.b2 / truth.b2 - 1.0).abs() < 1e-9);
    }

    #[test]
    fn circ1227_table_gives_positive_linear_and_quadratic_parts() {
        // Circ.1227 N(φ): decreasing with amplitude → both a > 0 and c > 0.
        let table = circ1227_bertin_table();
        let (a, c) = fit_bertin(&table).unwrap();
        assert!(a > 0.0 && c > 0.0);
        for p in &table {
            assert!((a / p.amplitude_deg + c - p.n_per_deg).abs() < 2e-4);
        }
    }

    #[test]
    fn bad_inputs_are_errors() {
        assert!(Damping::LinearRatio { zeta: -0.1 }
            .resolve(1.0, 1.0)
            .is_err());
        assert!(Damping::Bertin { table: vec![] }.resolve(1.0, 1.0).is_err());
        assert!(Damping::None.resolve(0.0, 1.0).is_err());
        let grow = vec![
            BertinPoint {
                amplitude_deg: 5.0,
                n_per_deg: 0.01,
            },
            BertinPoint {
                amplitude_deg: 10.0,
                n_per_deg: 0.03,
            },
        ];
        assert!(matches!(
            fit_bertin(&grow),
            Err(DampingError::BertinFitNegative { .. })
        ));
    }

    /// Bertin's N measured in the MSC.1/Circ.1227 example (amplitudes 10°–25°).
    pub(crate) fn circ1227_bertin_table() -> Vec<BertinPoint> {
        [
            (10.0, 0.0122),
            (12.5, 0.0117),
            (15.0, 0.0113),
            (17.5, 0.0111),
            (20.0, 0.0109),
            (22.5, 0.0108),
            (25.0, 0.0106),
        ]
        .iter()
        .map(|&(a, n)| BertinPoint {
            amplitude_deg: a,
            n_per_deg: n,
        })
        .collect()
    }
}
