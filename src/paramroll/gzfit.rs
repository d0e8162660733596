//! Least-squares odd-polynomial fit of a calm-water GZ curve up to the angle of vanishing
//! stability, GZ(φ) ≈ a1·φ + a3·φ³ + … + a_n·φⁿ, φ in radians (the restoring of the averaging
//! method).

use crate::hydrostatics::GzCurve;
use nalgebra::{DMatrix, DVector};
use serde::Serialize;
use thiserror::Error;

#[derive(Debug, Error, PartialEq)]
pub enum GzFitError {
    #[error("fit order {order} must be odd and ≥ 1")]
    BadOrder { order: usize },
    #[error(
        "{points} GZ points between 0° and {max_heel_deg:.2}° cannot fix {unknowns} coefficients"
    )]
    TooFewPoints {
        points: usize,
        unknowns: usize,
        max_heel_deg: f64,
    },
    #[error("heel and GZ lists differ in length ({heels} vs {levers})")]
    LengthMismatch { heels: usize, levers: usize },
    #[error("least-squares system is singular")]
    Singular,
}

/// The fitted odd polynomial.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct OddPolynomialFit {
    pub order: usize,
    /// [a1, a3, a5, …], metres per radian^k.
    pub coefficients: Vec<f64>,
    pub linear_fixed: bool,
    /// Largest heel used, degrees.
    pub max_heel_deg: f64,
    pub points_used: usize,
    pub rms_residual_m: f64,
}

impl OddPolynomialFit {
    pub fn eval(&self, phi_rad: f64) -> f64 {
        self.coefficients
            .iter()
            .enumerate()
            .map(|(k, a)| a * phi_rad.powi(2 * k as i32 + 1))
            .sum()
    }
    /// [a3, a5, …]: the nonlinear coefficients l_{2k+1} used by the averaging method.
    pub fn nonlinear(&self) -> &[f64] {
        &self.coefficients[1..]
    }
}

/// Fits points with 0 ≤ heel ≤ `max_heel_deg`; `fixed_linear` pins a1 (e.g. to the GM).
pub fn fit_odd_polynomial(
    heel_deg: &[f64],
    gz_m: &[f64],
    max_heel_deg: f64,
    order: usize,
    fixed_linear: Option<f64>,
) -> Result<OddPolynomialFit, GzFitError> {
    if order % 2 == 0 {
        return Err(GzFitError::BadOrder { order });
    }
    if heel_deg.len() != gz_m.len() {
        return Err(GzFitError::LengthMismatch {
            heels: heel_deg.len(),
            levers: gz_m.len(),
        });
    }
    let pts: Vec<(f64, f64)> = heel_deg
        .iter()
        .zip(gz_m)
        .filter(|(h, _)| **h >= 0.0 && **h <= max_heel_deg + 1e-9)
        .map(|(h, g)| (h.to_radians(), *g))
        .collect();
    let n_terms = order.div_ceil(2);
    let first_free = usize::from(fixed_linear.is_some());
    let unknowns = n_terms - first_free;
    if pts.len() < unknowns.max(1) {
        return Err(GzFitError::TooFewPoints {
            points: pts.len(),
            unknowns,
            max_heel_deg,
        });
    }
    let mut coefficients = vec![fixed_linear.unwrap_or(0.0); 1];
    coefficients.resize(n_terms, 0.0);
    if unknowns > 0 {
        let a = DMatrix::from_fn(pts.len(), unknowns, |i, j| {
            pts[i].0.powi(2 * (j + first_free) as i32 + 1)
        });
        let b = DVector::from_iterator(
            pts.len(),
            pts.iter().map(|(p, g)| g - fixed_linear.unwrap_or(0.0) * p),
        );
        let x = a
            .svd(true, true)
            .solve(&b, 1e-14)
            .map_err(|_| GzFitError::Singular)?;
        for j in 0..unknowns {
            coefficients[j + first_free] = x[j];
        }
    }
    let mut fit = OddPolynomialFit {
        order,
        coefficients,
        linear_fixed: fixed_linear.is_some(),
        max_heel_deg,
        points_used: pts.len(),
        rms_residual_m: 0.0,
    };
    let ss: f64 = pts.iter().map(|(p, g)| (fit.eval(*p) - g).powi(2)).sum();
    fit.rms_residual_m = (ss / pts.len() as f64).sqrt();
    Ok(fit)
}

/// Fits a calm-water curve up to its vanishing angle (or its last heel if GZ stays positive).
pub fn fit_calm_gz(
    curve: &GzCurve,
    order: usize,
    fix_linear_to_gm: bool,
) -> Result<OddPolynomialFit, GzFitError> {
    let max = curve
        .angle_vanishing_deg
        .unwrap_or_else(|| curve.heel_deg.iter().cloned().fold(0.0, f64::max));
    fit_odd_polynomial(
        &curve.heel_deg,
        &curve.gz_m,
        max,
        order,
        fix_linear_to_gm.then_some(curve.gm_m),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_quintic_is_recovered() {
        let heels: Vec<f64> = (0..=60).map(|i| i as f64).collect();
        let f = |p: f64| 1.5 * p - 0.9 * p.powi(3) + 0.1 * p.powi(5);
        let gz: Vec<f64> = heels.iter().map(|h| f(h.to_radians())).collect();
        for fixed in [None, Some(1.5)] {
            let fit = fit_odd_polynomial(&heels, &gz, 60.0, 5, fixed).unwrap();
            for (c, w) in fit.coefficients.iter().zip([1.5, -0.9, 0.1]) {
                assert!((c - w).abs() < 1e-8, "{:?}", fit.coefficients);
            }
            assert!(fit.rms_residual_m < 1e-12);
        }
    }

    /// GZ = sin φ − ... fitted to 5th order: Taylor-like coefficients, small residual.
    #[test]
    fn fit_of_curve_up_to_vanishing_angle() {
        // box-like curve GZ = GM sin φ (1 − sin²φ/ (2·0.5)) vanishes at 45°.
        let heels: Vec<f64> = (0..=90).map(|i| i as f64).collect();
        let gz: Vec<f64> = heels
            .iter()
            .map(|h| {
                let s = h.to_radians().sin();
                1.0 * s * (1.0 - 2.0 * s * s)
            })
            .collect();
        let curve = GzCurve::from_samples(heels, gz, 1.0, 5.0, 1000.0).unwrap();
        let v = curve.angle_vanishing_deg.unwrap();
        assert!((v - 45.0).abs() < 0.1, "{v}");
        let fit = fit_calm_gz(&curve, 5, true).unwrap();
        assert_eq!(fit.coefficients[0], 1.0);
        // sinφ(1 − 2 sin²φ) = φ − (13/6)φ³ + … : the cubic term dominates with that sign
        assert!(
            fit.coefficients[1] < -1.5 && fit.coefficients[1] > -3.0,
            "{:?}",
            fit.coefficients
        );
        assert!(fit.rms_residual_m < 2e-3, "{}", fit.rms_residual_m);
    }

    #[test]
    fn too_few_points_is_an_error() {
        let e = fit_odd_polynomial(&[0.0, 10.0], &[0.0, 0.1], 30.0, 7, None).unwrap_err();
        assert!(matches!(e, GzFitError::TooFewPoints { .. }));
        assert!(fit_odd_polynomial(&[0.0], &[0.0], 30.0, 4, None).is_err());
    }
}
