//! Restoring lever GZ(φ) for the roll models: read from a computed
//! [`GzCurve`] (its shape-preserving cubic) or from a closure for analytic tests.
//!
//! Outside the computed heel range the lever is **not** extrapolated: [`Restoring::lever_m`]
//! returns [`OutOfRange`], and the simulators stop and report it. A curve computed only for
//! heel ≥ 0 is mirrored, GZ(−φ) = −GZ(φ) (symmetric ship, lib.rs conventions); the mirroring
//! is recorded in [`Restoring::mirrored`].

use crate::hydrostatics::GzCurve;
use std::sync::Arc;
use thiserror::Error;

/// A heel at which GZ is not known (beyond the computed curve).
#[derive(Debug, Clone, Copy, PartialEq, Error)]
#[error("heel {heel_deg:.3}° is outside the GZ curve range [{lo_deg:.3}°, {hi_deg:.3}°]")]
pub struct OutOfRange {
    pub heel_deg: f64,
    pub lo_deg: f64,
    pub hi_deg: f64,
}

#[derive(Debug, Clone, PartialEq, Error)]
pub enum RestoringError {
    #[error("GZ curve starts at {first_deg}° > 0°: it cannot be mirrored to negative heel without a gap")]
    CurveStartsAboveZero { first_deg: f64 },
    #[error("restoring range [{lo_deg}°, {hi_deg}°] must contain 0° and be non-degenerate")]
    BadRange { lo_deg: f64, hi_deg: f64 },
    #[error("GM {gm_m:.4} m must be finite and positive for a roll model (upright ship unstable)")]
    NonPositiveGm { gm_m: f64 },
}

type LeverFn = Arc<dyn Fn(f64) -> f64 + Send + Sync>;

/// The curve's own Hermite cubic (knots, values and the interpolant's knot slopes, read back
/// exactly with `derivative`) evaluated with an O(1) interval search on uniform knots.
#[derive(Clone)]
struct Hermite {
    x: Vec<f64>,
    y: Vec<f64>,
    m: Vec<f64>,
    /// (first knot, spacing) when the knots are uniform to 1e-9.
    uniform: Option<(f64, f64)>,
}

impl Hermite {
    fn from_curve(c: &GzCurve) -> Self {
        let p = c.interpolant();
        let x = p.x().to_vec();
        let y = p.y().to_vec();
        let m = x.iter().map(|&t| p.derivative(t).unwrap_or(0.0)).collect();
        let h = (x[x.len() - 1] - x[0]) / (x.len() - 1) as f64;
        let uniform = x
            .iter()
            .enumerate()
            .all(|(i, t)| (t - (x[0] + i as f64 * h)).abs() < 1e-9 * h.max(1.0))
            .then_some((x[0], h));
        Self { x, y, m, uniform }
    }

    #[inline]
    fn eval(&self, t: f64) -> f64 {
        let n = self.x.len();
        let i = match self.uniform {
            Some((x0, h)) => (((t - x0) / h) as usize).min(n - 2),
            None => self
                .x
                .partition_point(|v| *v <= t)
                .saturating_sub(1)
                .min(n - 2),
        };
        let h = self.x[i + 1] - self.x[i];
        let s = (t - self.x[i]) / h;
        let (s2, s3) = (s * s, s * s * s);
        (2.0 * s3 - 3.0 * s2 + 1.0) * self.y[i]
            + (s3 - 2.0 * s2 + s) * h * self.m[i]
            + (-2.0 * s3 + 3.0 * s2) * self.y[i + 1]
            + (s3 - s2) * h * self.m[i + 1]
    }
}

#[derive(Clone)]
enum Source {
    Curve(Arc<GzCurve>, Arc<Hermite>),
    /// Lever in metres as a function of heel in radians.
    Closure(LeverFn),
}

/// GZ as a function of heel, with its range and vanishing angles.
#[derive(Clone)]
pub struct Restoring {
    source: Source,
    /// The curve covers only positive heel and negative heel uses GZ(−φ) = −GZ(φ).
    pub mirrored: bool,
    /// Range in which the lever is known, rad.
    pub lo_rad: f64,
    pub hi_rad: f64,
    /// Heel above 0 where GZ returns to zero (ship lost beyond it); `None` beyond the range.
    pub vanishing_pos_rad: Option<f64>,
    /// Heel below 0 where GZ returns to zero; `None` beyond the range.
    pub vanishing_neg_rad: Option<f64>,
    /// Upright GM, m.
    pub gm_m: f64,
}

impl std::fmt::Debug for Restoring {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Restoring")
            .field(
                "source",
                &match self.source {
                    Source::Curve(..) => "GzCurve",
                    Source::Closure(_) => "closure",
                },
            )
            .field("mirrored", &self.mirrored)
            .field("lo_deg", &self.lo_rad.to_degrees())
            .field("hi_deg", &self.hi_rad.to_degrees())
            .field("vanishing_pos_rad", &self.vanishing_pos_rad)
            .field("vanishing_neg_rad", &self.vanishing_neg_rad)
            .field("gm_m", &self.gm_m)
            .finish()
    }
}

impl Restoring {
    /// From a computed GZ curve. GM is the curve's (free-surface corrected) `gm_m`.
    pub fn from_curve(curve: &GzCurve) -> Result<Self, RestoringError> {
        if !(curve.gm_m.is_finite() && curve.gm_m > 0.0) {
            return Err(RestoringError::NonPositiveGm { gm_m: curve.gm_m });
        }
        let (lo, hi) = curve.interpolant().domain();
        if lo > 0.0 {
            return Err(RestoringError::CurveStartsAboveZero { first_deg: lo });
        }
        if hi <= 0.0 {
            return Err(RestoringError::BadRange {
                lo_deg: lo,
                hi_deg: hi,
            });
        }
        let mirrored = lo == 0.0;
        let vanishing_pos = curve.angle_vanishing_deg.map(f64::to_radians);
        let vanishing_neg = if mirrored {
            vanishing_pos.map(|v| -v)
        } else {
            // Minimum of GZ on the negative side, then the first zero below it.
            let (imin, _) = curve
                .heel_deg
                .iter()
                .zip(&curve.gz_m)
                .enumerate()
                .filter(|(_, (h, _))| **h <= 0.0)
                .fold(
                    (0, f64::INFINITY),
                    |acc, (i, (_, g))| {
                        if *g < acc.1 {
                            (i, *g)
                        } else {
                            acc
                        }
                    },
                );
            curve
                .first_crossing(curve.heel_deg[imin], 0.0, true)
                .map(f64::to_radians)
        };
        let hi_rad = hi.to_radians();
        Ok(Self {
            source: Source::Curve(
                Arc::new(curve.clone()),
                Arc::new(Hermite::from_curve(curve)),
            ),
            mirrored,
            lo_rad: if mirrored { -hi_rad } else { lo.to_radians() },
            hi_rad,
            vanishing_pos_rad: vanishing_pos,
            vanishing_neg_rad: vanishing_neg,
            gm_m: curve.gm_m,
        })
    }

    /// From a closure `gz_m(heel_rad)` valid on `[lo_deg, hi_deg]`, with upright `gm_m`.
    /// Vanishing angles are found by scanning in 0.25° steps and refining with Brent.
    pub fn from_closure<F>(
        gz_m: F,
        lo_deg: f64,
        hi_deg: f64,
        gm_m: f64,
    ) -> Result<Self, RestoringError>
    where
        F: Fn(f64) -> f64 + Send + Sync + 'static,
    {
        if !(lo_deg < 0.0 && hi_deg > 0.0 && lo_deg.is_finite() && hi_deg.is_finite()) {
            return Err(RestoringError::BadRange { lo_deg, hi_deg });
        }
        if !(gm_m.is_finite() && gm_m > 0.0) {
            return Err(RestoringError::NonPositiveGm { gm_m });
        }
        let f: LeverFn = Arc::new(gz_m);
        let vanishing_pos = scan_vanishing(&*f, hi_deg.to_radians());
        let vanishing_neg = scan_vanishing(&*f, lo_deg.to_radians());
        Ok(Self {
            source: Source::Closure(f),
            mirrored: false,
            lo_rad: lo_deg.to_radians(),
            hi_rad: hi_deg.to_radians(),
            vanishing_pos_rad: vanishing_pos,
            vanishing_neg_rad: vanishing_neg,
            gm_m,
        })
    }

    /// GZ in metres at `heel_rad`; [`OutOfRange`] outside the known range (never extrapolated).
    #[inline]
    pub fn lever_m(&self, heel_rad: f64) -> Result<f64, OutOfRange> {
        if !(heel_rad >= self.lo_rad && heel_rad <= self.hi_rad) {
            return Err(OutOfRange {
                heel_deg: heel_rad.to_degrees(),
                lo_deg: self.lo_rad.to_degrees(),
                hi_deg: self.hi_rad.to_degrees(),
            });
        }
        Ok(match &self.source {
            Source::Closure(f) => f(heel_rad),
            Source::Curve(_, h) => {
                let d = heel_rad.to_degrees();
                if self.mirrored && d < 0.0 {
                    -h.eval(-d)
                } else {
                    h.eval(d)
                }
            }
        })
    }

    /// Whether `heel_rad` lies beyond a vanishing angle (the ship cannot right itself).
    pub fn beyond_vanishing(&self, heel_rad: f64) -> bool {
        match (self.vanishing_pos_rad, self.vanishing_neg_rad) {
            (Some(p), _) if heel_rad > p => true,
            (_, Some(n)) if heel_rad < n => true,
            _ => false,
        }
    }

    /// ∫ GZ dφ from `a_rad` to `b_rad` (m·rad). Exact for a curve (cubic integrals);
    /// composite Simpson with 2000 panels for a closure.
    pub fn area_mrad(&self, a_rad: f64, b_rad: f64) -> Result<f64, OutOfRange> {
        self.lever_m(a_rad)?;
        self.lever_m(b_rad)?;
        match &self.source {
            Source::Curve(c, _) if !self.mirrored || (a_rad >= 0.0 && b_rad >= 0.0) => c
                .area_mrad(a_rad.to_degrees(), b_rad.to_degrees())
                .ok_or(OutOfRange {
                    heel_deg: b_rad.to_degrees(),
                    lo_deg: self.lo_rad.to_degrees(),
                    hi_deg: self.hi_rad.to_degrees(),
                }),
            Source::Curve(c, _) => {
                // Mirrored (odd) GZ: P(x) = ∫_0^x GZ dφ is even, so ∫_a^b = P(|b|) − P(|a|).
                let part =
                    |x: f64| -> f64 { c.area_mrad(0.0, x.abs().to_degrees()).unwrap_or(f64::NAN) };
                Ok(part(b_rad) - part(a_rad))
            }
            Source::Closure(f) => {
                let n = 2000;
                let h = (b_rad - a_rad) / n as f64;
                let mut s = f(a_rad) + f(b_rad);
                for i in 1..n {
                    let w = if i % 2 == 1 { 4.0 } else { 2.0 };
                    s += w * f(a_rad + i as f64 * h);
                }
                Ok(s * h / 3.0)
            }
        }
    }
}

/// First zero of GZ between the first positive-lever region and `end_rad` (either sign).
fn scan_vanishing(f: &dyn Fn(f64) -> f64, end_rad: f64) -> Option<f64> {
    let step = 0.25f64.to_radians().copysign(end_rad);
    let n = (end_rad / step).floor() as usize;
    let mut a = step;
    let righting = |x: f64| f(x) * x.signum();
    let mut fa = righting(a);
    for i in 2..=n + 1 {
        let b = if i > n { end_rad } else { i as f64 * step };
        let fb = righting(b);
        if fa > 0.0 && fb <= 0.0 {
            let (lo, hi) = if a < b { (a, b) } else { (b, a) };
            return crate::numeric::brent(f, lo, hi, 1e-12).ok().map(|r| r.x);
        }
        a = b;
        fa = fb;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    fn half_curve() -> GzCurve {
        let heel: Vec<f64> = (0..=120).map(|i| i as f64).collect();
        let gz: Vec<f64> = heel
            .iter()
            .map(|h| 0.5 * (2.0 * h.to_radians()).sin())
            .collect();
        GzCurve::from_samples(heel, gz, 1.0, 5.0, 1000.0).unwrap()
    }

    #[test]
    fn curve_is_mirrored_and_not_extrapolated() {
        let r = Restoring::from_curve(&half_curve()).unwrap();
        assert!(r.mirrored);
        let x = 30f64.to_radians();
        assert!((r.lever_m(x).unwrap() - 0.5 * (2.0 * x).sin()).abs() < 1e-5);
        assert_eq!(r.lever_m(-x).unwrap(), -r.lever_m(x).unwrap());
        let e = r.lever_m(121f64.to_radians()).unwrap_err();
        assert!((e.hi_deg - 120.0).abs() < 1e-9);
        assert!((r.vanishing_pos_rad.unwrap().to_degrees() - 90.0).abs() < 1e-6);
        assert!((r.vanishing_neg_rad.unwrap().to_degrees() + 90.0).abs() < 1e-6);
        assert!(r.beyond_vanishing(91f64.to_radians()) && !r.beyond_vanishing(-89f64.to_radians()));
    }

    #[test]
    fn fast_evaluation_is_the_curves_interpolant() {
        // Uniform and non-uniform knots: identical to GzCurve::gz_at_deg to rounding.
        let c1 = half_curve();
        let heel = vec![
            0.0, 2.0, 5.0, 10.0, 15.0, 22.0, 30.0, 45.0, 60.0, 75.0, 90.0,
        ];
        let gz: Vec<f64> = heel
            .iter()
            .map(|h: &f64| 0.4 * h.to_radians().sin() + 0.1 * (h / 30.0).powi(2))
            .collect();
        let c2 = GzCurve::from_samples(heel, gz, 0.4, 5.0, 1000.0).unwrap();
        for c in [c1, c2] {
            let r = Restoring::from_curve(&c).unwrap();
            let hi = c.heel_deg.last().copied().unwrap();
            for k in 0..=1000 {
                let d = hi * k as f64 / 1000.0;
                let a = r.lever_m(d.to_radians()).unwrap();
                let b = c.gz_at_deg(d.to_radians().to_degrees().min(hi)).unwrap();
                assert!((a - b).abs() < 1e-12, "{d}: {a} vs {b}");
            }
        }
    }

    #[test]
    fn areas_match_closed_form_across_zero() {
        let r = Restoring::from_curve(&half_curve()).unwrap();
        // ∫ 0.5 sin 2φ dφ = −cos 2φ / 4; from −20° to 40°.
        let (a, b) = (-20f64.to_radians(), 40f64.to_radians());
        let exact = -((2.0 * b).cos() - (2.0 * a).cos()) / 4.0;
        assert!((r.area_mrad(a, b).unwrap() - exact).abs() < 1e-6);
    }

    #[test]
    fn closure_vanishing_angles_and_errors() {
        let r = Restoring::from_closure(|x| x.sin() * (1.0 - x * x), -80.0, 80.0, 1.0).unwrap();
        assert!((r.vanishing_pos_rad.unwrap() - 1.0).abs() < 1e-10);
        assert!((r.vanishing_neg_rad.unwrap() + 1.0).abs() < 1e-10);
        assert!(Restoring::from_closure(|x| x, 0.0, 10.0, 1.0).is_err());
        assert!(Restoring::from_closure(|x| x, -10.0, 10.0, -1.0).is_err());
        let h: Vec<f64> = vec![5.0, 10.0, 20.0];
        let c = GzCurve::from_samples(h, vec![0.1, 0.2, 0.3], 1.0, 1.0, 1.0).unwrap();
        assert!(matches!(
            Restoring::from_curve(&c),
            Err(RestoringError::CurveStartsAboveZero { .. })
        ));
    }
}
