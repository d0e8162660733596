//! Averaging-method steady amplitude of parametric roll (first-order averaging
//! as in J. Mar. Sci. Technol., doi:10.1007/s00773-017-0490-6):
//! φ̈ + 2αφ̇ + γφ̇³ + (ω_φ²/GM)·([GM_m + GM_a cos ω_e t]φ + Σ l_{2k+1} φ^{2k+1}) = 0,
//! φ = A cos(ω_e t/2 + ε). With y = A² and c_k the first-harmonic factor of cos^{2k+1},
//! F(y) = [ω² − (ω_φ²/GM)(GM_m + Σ c_k l_{2k+1} y^k)]² + [2αω + ¾γω³y]² − [ω_φ²GM_a/(2GM)]² = 0.

use crate::numeric::brent;
use serde::Serialize;
use thiserror::Error;

/// Scan points over the amplitude range before bisection.
pub const SCAN_POINTS: usize = 4000;

#[derive(Debug, Error, PartialEq)]
pub enum AveragingError {
    #[error("{name} = {value} is not valid: {reason}")]
    BadInput {
        name: &'static str,
        value: f64,
        reason: &'static str,
    },
    #[error("only {available} first-harmonic factors are tabulated; the GZ fit has terms up to φ^{order}")]
    OrderTooHigh { order: usize, available: usize },
    #[error("root refinement failed between A = {a_lo_rad} and {a_hi_rad} rad: {message}")]
    Root {
        a_lo_rad: f64,
        a_hi_rad: f64,
        message: String,
    },
}

/// First-harmonic factors of cos^{2k+1}, k = 1..5.
pub const HARMONIC_FACTORS: [f64; 5] = [
    3.0 / 4.0,
    5.0 / 8.0,
    35.0 / 64.0,
    63.0 / 128.0,
    231.0 / 512.0,
];

/// Inputs of the averaging solution.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AveragingInput {
    /// Calm-water natural roll frequency, rad/s.
    pub omega_phi: f64,
    /// Calm-water GM, m.
    pub gm_m: f64,
    /// Mean GM in the wave, m.
    pub gm_mean_m: f64,
    /// Half the GM range in the wave, m.
    pub gm_amplitude_m: f64,
    /// [l3, l5, …] of the calm-water GZ fit, m.
    pub nonlinear_coefficients_m: Vec<f64>,
    /// Linear damping α (= ζω_φ), 1/s.
    pub alpha_per_s: f64,
    /// Cubic damping γ, s.
    pub gamma_s: f64,
    /// Encounter frequency, rad/s.
    pub omega_e: f64,
    /// Roots are searched for 0 < A ≤ this (the range of the GZ fit), rad.
    pub max_amplitude_rad: f64,
}

/// Outcome: all nontrivial roots and the conservative maximum.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AveragingResult {
    /// Every steady amplitude found in (0, max_amplitude], degrees, ascending.
    pub amplitudes_deg: Vec<f64>,
    /// The largest of them; 0 if none and the upright state is stable; `None` if the upright
    /// state is unstable and no steady amplitude exists within the range (roll grows beyond
    /// the fitted GZ range).
    pub max_roll_deg: Option<f64>,
    /// Upright (trivial) solution unstable: F(0) < 0.
    pub trivial_unstable: bool,
    pub search_limit_deg: f64,
}

impl AveragingInput {
    fn check(&self) -> Result<(), AveragingError> {
        let pos = |name, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(AveragingError::BadInput {
                    name,
                    value: v,
                    reason: "must be positive",
                })
            }
        };
        pos("omega_phi", self.omega_phi)?;
        pos("gm_m", self.gm_m)?;
        pos("omega_e", self.omega_e)?;
        pos("max_amplitude_rad", self.max_amplitude_rad)?;
        for (name, v) in [
            ("gm_mean_m", self.gm_mean_m),
            ("gm_amplitude_m", self.gm_amplitude_m),
            ("alpha_per_s", self.alpha_per_s),
            ("gamma_s", self.gamma_s),
        ] {
            if !v.is_finite() {
                return Err(AveragingError::BadInput {
                    name,
                    value: v,
                    reason: "must be finite",
                });
            }
        }
        if self.nonlinear_coefficients_m.len() > HARMONIC_FACTORS.len() {
            return Err(AveragingError::OrderTooHigh {
                order: 2 * self.nonlinear_coefficients_m.len() + 1,
                available: HARMONIC_FACTORS.len(),
            });
        }
        Ok(())
    }

    #[cfg(test)]
    /// F(A²), the residual of the amplitude equation.
    pub fn residual(&self, amplitude_rad: f64) -> f64 {
        AmplitudeEquation::new(self).residual(amplitude_rad)
    }
}

/// The amplitude equation with its A-independent factors evaluated once (the scan calls it
/// thousands of times per sea state); same operations in the same order as the formula, so
/// the values are bit for bit those of [`AveragingInput::residual`].
struct AmplitudeEquation {
    w2: f64,
    k: f64,
    gm_mean_m: f64,
    /// c_k·l_{2k+1}.
    stiffening: [f64; HARMONIC_FACTORS.len()],
    terms: usize,
    b0: f64,
    b1: f64,
    r2: f64,
}

impl AmplitudeEquation {
    fn new(p: &AveragingInput) -> Self {
        let w = 0.5 * p.omega_e;
        let k = p.omega_phi * p.omega_phi / p.gm_m;
        let mut stiffening = [0.0; HARMONIC_FACTORS.len()];
        let terms = p.nonlinear_coefficients_m.len().min(HARMONIC_FACTORS.len());
        for ((s, c), l) in stiffening
            .iter_mut()
            .zip(&HARMONIC_FACTORS)
            .zip(&p.nonlinear_coefficients_m)
        {
            *s = c * l;
        }
        let r = 0.5 * k * p.gm_amplitude_m;
        Self {
            w2: w * w,
            k,
            gm_mean_m: p.gm_mean_m,
            stiffening,
            terms,
            b0: 2.0 * p.alpha_per_s * w,
            b1: 0.75 * p.gamma_s * w.powi(3),
            r2: r * r,
        }
    }

    fn residual(&self, amplitude_rad: f64) -> f64 {
        let y = amplitude_rad * amplitude_rad;
        let mut stiff = self.gm_mean_m;
        let mut yk = 1.0;
        for cl in &self.stiffening[..self.terms] {
            yk *= y;
            stiff += cl * yk;
        }
        let a = self.w2 - self.k * stiff;
        let b = self.b0 + self.b1 * y;
        a * a + b * b - self.r2
    }
}

/// Solves the amplitude equation by a scan over A and Brent refinement of each sign change
/// (tangent double roots between scan points may be missed).
pub fn steady_amplitude(input: &AveragingInput) -> Result<AveragingResult, AveragingError> {
    input.check()?;
    let a_max = input.max_amplitude_rad;
    let eq = AmplitudeEquation::new(input);
    let trivial_unstable = eq.residual(0.0) < 0.0;
    let mut roots = Vec::new();
    let mut a0 = 0.0;
    let mut f0 = eq.residual(0.0);
    for i in 1..=SCAN_POINTS {
        let a1 = a_max * i as f64 / SCAN_POINTS as f64;
        let f1 = eq.residual(a1);
        if f1 == 0.0 {
            roots.push(a1);
        } else if f0 != 0.0 && (f0 < 0.0) != (f1 < 0.0) {
            let r = brent(|a| eq.residual(a), a0, a1, 1e-12).map_err(|e| AveragingError::Root {
                a_lo_rad: a0,
                a_hi_rad: a1,
                message: e.to_string(),
            })?;
            roots.push(r.x);
        }
        a0 = a1;
        f0 = f1;
    }
    let amplitudes_deg: Vec<f64> = roots.iter().map(|a| a.to_degrees()).collect();
    let max_roll_deg = match amplitudes_deg.last() {
        Some(a) => Some(*a),
        None if trivial_unstable => None,
        None => Some(0.0),
    };
    Ok(AveragingResult {
        amplitudes_deg,
        max_roll_deg,
        trivial_unstable,
        search_limit_deg: a_max.to_degrees(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::integrate::rk4_step;
    use nalgebra::Vector2;
    use std::f64::consts::PI;

    fn reference_case() -> AveragingInput {
        let wphi = 2.0 * PI / 25.0;
        AveragingInput {
            omega_phi: wphi,
            gm_m: 1.0,
            gm_mean_m: 1.0,
            gm_amplitude_m: 0.3,
            nonlinear_coefficients_m: vec![-0.8],
            alpha_per_s: 0.01 * wphi,
            gamma_s: 0.0,
            omega_e: 2.0 * wphi,
            max_amplitude_rad: 60f64.to_radians(),
        }
    }

    /// Steady amplitude of the same equation by RK4 from a small perturbation.
    fn time_domain_amplitude_deg(p: &AveragingInput, dt: f64, duration: f64) -> f64 {
        let k = p.omega_phi * p.omega_phi / p.gm_m;
        let mut f = |t: f64, y: &Vector2<f64>| {
            let mut gz = (p.gm_mean_m + p.gm_amplitude_m * (p.omega_e * t).cos()) * y[0];
            for (i, l) in p.nonlinear_coefficients_m.iter().enumerate() {
                gz += l * y[0].powi(2 * i as i32 + 3);
            }
            Vector2::new(
                y[1],
                -2.0 * p.alpha_per_s * y[1] - p.gamma_s * y[1].powi(3) - k * gz,
            )
        };
        let mut y = Vector2::new(1e-3, 0.0);
        let n = (duration / dt) as usize;
        let mut amp: f64 = 0.0;
        for i in 0..n {
            y = rk4_step(&mut f, i as f64 * dt, &y, dt);
            if (i as f64) * dt > duration - 300.0 {
                amp = amp.max(y[0].abs());
            }
        }
        amp.to_degrees()
    }

    /// Averaging against the time domain: T_φ = 25 s, GM_a/GM = 0.3,
    /// GZ = GM(φ − 0.8φ³), ζ = 0.01, ω_e = 2ω_φ: ≈ 28.5° by averaging, ≈ 28.9° by RK4
    /// (dt 0.05 s, 6000 s), within 2 %. Closed form here: 0.6y = √(0.15² − 0.02²).
    #[test]
    fn averaging_against_time_domain_reference_case() {
        let p = reference_case();
        let r = steady_amplitude(&p).unwrap();
        assert!(r.trivial_unstable);
        assert_eq!(r.amplitudes_deg.len(), 1);
        let avg = r.max_roll_deg.unwrap();
        let exact = ((0.15f64.powi(2) - 0.02f64.powi(2)).sqrt() / 0.6)
            .sqrt()
            .to_degrees();
        assert!((avg - exact).abs() < 1e-8, "{avg} vs {exact}");
        assert!((avg - 28.5).abs() < 0.05, "{avg}");
        let td = time_domain_amplitude_deg(&p, 0.05, 6000.0);
        eprintln!("averaging {avg:.3}°, time domain {td:.3}°");
        assert!((td - 28.9).abs() < 0.3, "{td}");
        assert!((td / avg - 1.0).abs() < 0.02, "{td} vs {avg}");
    }

    /// Below the 4ζ threshold with no detuning: upright stable, no roots, amplitude 0.
    #[test]
    fn stable_upright_gives_zero() {
        let mut p = reference_case();
        p.gm_amplitude_m = 0.03; // < 4ζ·GM = 0.04
        let r = steady_amplitude(&p).unwrap();
        assert!(!r.trivial_unstable);
        assert_eq!(r.max_roll_deg, Some(0.0));
    }

    /// Stiffening GZ (l3 > 0) with ω_e above 2ω_φ: detuned upright stable, but two
    /// nontrivial branches exist (the jump case of a softening GZ); both are reported.
    #[test]
    fn multiple_branches_are_all_reported() {
        let mut p = reference_case();
        p.nonlinear_coefficients_m = vec![0.8];
        p.omega_e = 2.0 * p.omega_phi * 1.1;
        let r = steady_amplitude(&p).unwrap();
        assert!(!r.trivial_unstable);
        assert_eq!(r.amplitudes_deg.len(), 2, "{:?}", r.amplitudes_deg);
        for a in &r.amplitudes_deg {
            assert!(p.residual(a.to_radians()).abs() < 1e-12);
        }
        assert_eq!(r.max_roll_deg, Some(r.amplitudes_deg[1]));
    }

    /// Linear restoring, upright unstable: no finite amplitude → None.
    #[test]
    fn unbounded_growth_is_reported_as_none() {
        let mut p = reference_case();
        p.nonlinear_coefficients_m.clear();
        let r = steady_amplitude(&p).unwrap();
        assert!(r.trivial_unstable && r.max_roll_deg.is_none());
    }

    /// The prepared equation gives F bit for bit as the formula of the module doc written out.
    #[test]
    fn prepared_residual_is_the_formula_bit_for_bit() {
        let mut p = reference_case();
        p.nonlinear_coefficients_m = vec![-0.8, 0.3, -0.05];
        p.gamma_s = 0.7;
        let eq = AmplitudeEquation::new(&p);
        for i in 0..=200 {
            let a = 1.2 * i as f64 / 200.0;
            let y = a * a;
            let w = 0.5 * p.omega_e;
            let k = p.omega_phi * p.omega_phi / p.gm_m;
            let stiff = p.gm_mean_m
                + 0.75 * -0.8 * y
                + 5.0 / 8.0 * 0.3 * (y * y)
                + 35.0 / 64.0 * -0.05 * (y * y * y);
            let f = (w * w - k * stiff).powi(2)
                + (2.0 * p.alpha_per_s * w + 0.75 * p.gamma_s * w.powi(3) * y).powi(2)
                - (0.5 * k * p.gm_amplitude_m).powi(2);
            assert_eq!(eq.residual(a).to_bits(), p.residual(a).to_bits());
            assert!(
                (eq.residual(a) - f).abs() <= 1e-15 * f.abs().max(1e-6),
                "{a}"
            );
        }
    }

    #[test]
    fn bad_input_is_an_error() {
        let mut p = reference_case();
        p.gm_m = 0.0;
        assert!(steady_amplitude(&p).is_err());
        let mut p = reference_case();
        p.nonlinear_coefficients_m = vec![0.0; 6];
        assert!(matches!(
            steady_amplitude(&p),
            Err(AveragingError::OrderTooHigh { .. })
        ));
    }
}
