//! The righting-lever curve as a value: computed once per condition, read by criteria and
//! roll models (architecture.md: "GZ is a value, not a recomputation").

use crate::numeric::ShapePreservingCubic;
use serde::Serialize;

/// Rule used for areas and for GZ between computed heels.
pub const INTERPOLATION_RULE: &str =
    "shape-preserving piecewise cubic Hermite through the computed points \
(three-point slopes, Fritsch-Carlson limited); areas are its exact integrals";

/// A GZ curve and the angles and areas read from it. Angles in degrees, levers in metres,
/// areas in metre·radians.
#[derive(Debug, Clone, Serialize)]
pub struct GzCurve {
    pub heel_deg: Vec<f64>,
    pub gz_m: Vec<f64>,
    pub kn_m: Vec<f64>,
    pub draft_m: Vec<f64>,
    pub trim_m: Vec<f64>,
    /// Upright fluid GM (free-surface corrected).
    pub gm_m: f64,
    /// KG used (free-surface corrected), m above baseline.
    pub kg_m: f64,
    pub displacement_t: f64,
    pub max_gz_m: f64,
    pub angle_max_gz_deg: f64,
    /// First heel above the maximum where GZ returns to zero; `None` beyond the range.
    pub angle_vanishing_deg: Option<f64>,
    /// First positive heel at which the deck edge reaches the water; `None` if not reached.
    pub deck_edge_immersion_deg: Option<f64>,
    /// First positive heel at which an unprotected opening reaches the water;
    /// `None` when the ship has no openings or none immerses in the range.
    pub downflooding_deg: Option<f64>,
    /// Name of the opening that sets `downflooding_deg`.
    pub downflooding_opening: Option<String>,
    pub area_0_30_mrad: Option<f64>,
    pub area_0_40_mrad: Option<f64>,
    pub area_30_40_mrad: Option<f64>,
    /// `true` for free trim, `false` for trim fixed at the upright value.
    pub free_trim: bool,
    pub interpolation: &'static str,
    #[serde(skip)]
    interp: ShapePreservingCubic,
}

/// Why a curve could not be built from samples.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CurveError {
    #[error("a GZ curve needs at least two heel angles, strictly increasing, with finite levers")]
    BadSamples,
}

impl GzCurve {
    /// Builds a curve from computed points; the derived angles and areas are read from the
    /// interpolant and may later be replaced by values refined on the engine.
    pub fn from_samples(
        heel_deg: Vec<f64>,
        gz_m: Vec<f64>,
        gm_m: f64,
        kg_m: f64,
        displacement_t: f64,
    ) -> Result<Self, CurveError> {
        let interp = ShapePreservingCubic::new(&heel_deg, &gz_m).ok_or(CurveError::BadSamples)?;
        let kn_m = heel_deg
            .iter()
            .zip(&gz_m)
            .map(|(h, g)| g + kg_m * h.to_radians().sin())
            .collect();
        let n = heel_deg.len();
        let mut c = Self {
            kn_m,
            draft_m: vec![f64::NAN; n],
            trim_m: vec![f64::NAN; n],
            heel_deg,
            gz_m,
            gm_m,
            kg_m,
            displacement_t,
            max_gz_m: f64::NAN,
            angle_max_gz_deg: f64::NAN,
            angle_vanishing_deg: None,
            deck_edge_immersion_deg: None,
            downflooding_deg: None,
            downflooding_opening: None,
            area_0_30_mrad: None,
            area_0_40_mrad: None,
            area_30_40_mrad: None,
            free_trim: true,
            interpolation: INTERPOLATION_RULE,
            interp,
        };
        c.refresh_derived();
        Ok(c)
    }

    /// Recomputes the maximum, vanishing angle and standard areas from the points.
    pub fn refresh_derived(&mut self) {
        let (imax, _) = self
            .gz_m
            .iter()
            .enumerate()
            .filter(|(i, _)| self.heel_deg[*i] >= 0.0)
            .fold((usize::MAX, f64::NEG_INFINITY), |acc, (i, g)| {
                if *g > acc.1 {
                    (i, *g)
                } else {
                    acc
                }
            });
        if imax != usize::MAX {
            let (a, g) = self.refine_max(imax);
            self.angle_max_gz_deg = a;
            self.max_gz_m = g;
            self.angle_vanishing_deg = self.first_crossing(a, 0.0, false);
        }
        self.area_0_30_mrad = self.area_mrad(0.0, 30.0);
        self.area_0_40_mrad = self.area_mrad(0.0, 40.0);
        self.area_30_40_mrad = self.area_mrad(30.0, 40.0);
    }

    fn refine_max(&self, i: usize) -> (f64, f64) {
        let lo = self.heel_deg[i.saturating_sub(1)].max(0.0f64.max(self.heel_deg[0]));
        let hi = self.heel_deg[(i + 1).min(self.heel_deg.len() - 1)];
        let (mut a, mut b) = (lo, hi);
        let r = 0.5 * (5f64.sqrt() - 1.0);
        for _ in 0..80 {
            let c = b - r * (b - a);
            let d = a + r * (b - a);
            if self.gz_at_deg(c).unwrap() > self.gz_at_deg(d).unwrap() {
                b = d;
            } else {
                a = c;
            }
        }
        let x = 0.5 * (a + b);
        let gx = self.gz_at_deg(x).unwrap();
        if gx >= self.gz_m[i] {
            (x, gx)
        } else {
            (self.heel_deg[i], self.gz_m[i])
        }
    }

    /// GZ at `heel_deg` by the curve's interpolation; `None` outside the computed range.
    pub fn gz_at_deg(&self, heel_deg: f64) -> Option<f64> {
        self.interp.eval(heel_deg)
    }

    /// dGZ/dφ per radian at `heel_deg`.
    pub fn slope_per_rad(&self, heel_deg: f64) -> Option<f64> {
        self.interp.derivative(heel_deg).map(|d| d.to_degrees())
    }

    /// ∫ GZ dφ from `from_deg` to `to_deg`, φ in radians (m·rad); `None` outside the range.
    pub fn area_mrad(&self, from_deg: f64, to_deg: f64) -> Option<f64> {
        self.interp
            .integral(from_deg, to_deg)
            .map(|a| a.to_radians())
    }

    /// First heel ≥ `from_deg` (or ≤ when `downward`) where GZ − `lever_m` changes sign,
    /// refined on the interpolant; `None` when it does not within the range.
    pub fn first_crossing(&self, from_deg: f64, lever_m: f64, downward: bool) -> Option<f64> {
        self.first_crossing_with(from_deg, |_| lever_m, downward)
    }

    /// As [`Self::first_crossing`] against a lever that varies with heel. Each interval
    /// between computed heels is scanned in four parts, so two crossings close together are
    /// still seen; the crossing is refined by Brent's method.
    pub fn first_crossing_with(
        &self,
        from_deg: f64,
        lever: impl Fn(f64) -> f64,
        downward: bool,
    ) -> Option<f64> {
        let f = |h: f64| self.gz_at_deg(h).map(|g| g - lever(h));
        let mut knots: Vec<f64> = self.heel_deg.clone();
        if downward {
            knots.retain(|h| *h < from_deg);
            knots.reverse();
        } else {
            knots.retain(|h| *h > from_deg);
        }
        let mut a = from_deg;
        let mut fa = f(a)?;
        if fa == 0.0 {
            return Some(a);
        }
        for b in knots {
            for j in 1..=4 {
                let x = a + (b - a) * f64::from(j) / 4.0;
                let fx = f(x)?;
                if fx == 0.0 {
                    return Some(x);
                }
                if fa * fx < 0.0 {
                    let (lo, hi) = if a < x { (a, x) } else { (x, a) };
                    return crate::numeric::brent(|h| f(h).unwrap_or(f64::NAN), lo, hi, 1e-10)
                        .ok()
                        .map(|r| r.x);
                }
                a = x;
                fa = fx;
            }
        }
        None
    }

    /// The underlying interpolant.
    pub fn interpolant(&self) -> &ShapePreservingCubic {
        &self.interp
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sine_curve() -> GzCurve {
        let heel: Vec<f64> = (0..=100).map(|i| i as f64).collect();
        let gz: Vec<f64> = heel.iter().map(|h| (2.0 * h.to_radians()).sin()).collect();
        GzCurve::from_samples(heel, gz, 2.0, 5.0, 1000.0).unwrap()
    }

    #[test]
    fn areas_match_closed_form() {
        let c = sine_curve();
        // ∫₀^{30°} sin 2φ dφ = (1 − cos 60°)/2 = 0.25
        assert!((c.area_0_30_mrad.unwrap() - 0.25).abs() < 1e-6);
        let a040 = (1.0 - 80f64.to_radians().cos()) / 2.0;
        assert!((c.area_0_40_mrad.unwrap() - a040).abs() < 1e-6);
    }

    #[test]
    fn maximum_and_vanishing_angle() {
        let c = sine_curve();
        assert!((c.angle_max_gz_deg - 45.0).abs() < 1e-3);
        assert!((c.max_gz_m - 1.0).abs() < 1e-6);
        assert!((c.angle_vanishing_deg.unwrap() - 90.0).abs() < 1e-9);
    }
}
