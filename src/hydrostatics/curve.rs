//! The righting-lever curve as a value: computed once per condition, read by criteria and
//! roll models: GZ is a value, not a recomputation.

use crate::numeric::ShapePreservingCubic;
use serde::Serialize;

/// Rule used for areas and for GZ between computed heels.
pub(crate) const INTERPOLATION_RULE: &str =
    "shape-preserving piecewise cubic Hermite through the computed points \
(three-point slopes, Fritsch-Carlson limited); areas are its exact integrals";

/// Whether the angle of vanishing stability was found.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum VanishingStatus {
    /// GZ returns to zero beyond its maximum within the computed heels.
    Found,
    /// GZ is still positive at the last computed heel.
    BeyondRange,
    /// GZ is nowhere positive at positive heels: there is no range of stability.
    NoPositiveGz,
    /// The curve has no heel > 0.
    NoPositiveHeels,
}

/// Whether the maximum of GZ was found.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum MaxGzStatus {
    /// A maximum inside the computed heels.
    Found,
    /// GZ is largest at the last computed heel (still rising there).
    AtEndOfRange,
    /// GZ is nowhere positive at positive heels (the value is the largest, ≤ 0).
    NoPositiveGz,
    /// The curve has no heel ≥ 0 (the value is not a number).
    NoPositiveHeels,
}

/// Whether a point (deck edge, opening) reaches the water within the computed heels.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ImmersionStatus {
    /// Reaches the water at the given heel.
    Found,
    /// Already at or below the water upright (the angle is 0).
    ImmersedUpright,
    /// Still above the water at the last computed heel.
    NotReached,
    /// The ship has no deck-edge line (nor mesh points at the moulded depth).
    NoDeckEdge,
    /// The ship has no unprotected openings.
    NoOpenings,
}

/// The upright state: stable, lolling, or capsizing.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum LollStatus {
    /// GM > 0 (or GZ positive from the first heel): the ship is stable upright, no loll.
    StableUpright,
    /// GM ≤ 0 with positive GZ further out: the ship lolls to `angle_of_loll_deg`.
    Loll,
    /// GM ≤ 0 and GZ nowhere positive at positive heels: the ship capsizes upright.
    CapsizesUpright,
    /// GM ≤ 0 but the curve has no heel > 0 to tell loll from capsize.
    NoPositiveHeels,
}

impl VanishingStatus {
    pub fn describe(self) -> &'static str {
        match self {
            Self::Found => "found",
            Self::BeyondRange => "beyond the computed range (GZ still positive at its end)",
            Self::NoPositiveGz => "none: GZ is nowhere positive (capsizes upright)",
            Self::NoPositiveHeels => "not computed: the curve has no heel > 0°",
        }
    }
}

impl MaxGzStatus {
    pub fn describe(self) -> &'static str {
        match self {
            Self::Found => "found",
            Self::AtEndOfRange => "at the end of the computed range (GZ still rising)",
            Self::NoPositiveGz => "GZ is nowhere positive (capsizes upright)",
            Self::NoPositiveHeels => "not computed: the curve has no heel ≥ 0°",
        }
    }
}

impl ImmersionStatus {
    pub fn describe(self) -> &'static str {
        match self {
            Self::Found => "found",
            Self::ImmersedUpright => "already immersed upright",
            Self::NotReached => "not reached within the computed range",
            Self::NoDeckEdge => "not evaluated: no deck-edge line",
            Self::NoOpenings => "none: the ship has no unprotected openings",
        }
    }
}

impl LollStatus {
    pub fn describe(self) -> &'static str {
        match self {
            Self::StableUpright => "none (stable upright)",
            Self::Loll => "loll (GM ≤ 0)",
            Self::CapsizesUpright => "capsizes upright: GM ≤ 0 and GZ nowhere positive",
            Self::NoPositiveHeels => "not assessed: GM ≤ 0 and the curve has no heel > 0°",
        }
    }
}

/// A GZ curve and the angles and areas read from it. Angles in degrees, levers in metres,
/// areas in metre·radians. Every value that can be absent has a status beside it.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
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
    /// Largest GZ at heels ≥ 0 (not a number when `max_gz_status` is `no_positive_heels`).
    pub max_gz_m: f64,
    pub angle_max_gz_deg: f64,
    pub max_gz_status: MaxGzStatus,
    /// First heel above the maximum where GZ returns to zero; `None` as `angle_vanishing_status` says.
    pub angle_vanishing_deg: Option<f64>,
    pub angle_vanishing_status: VanishingStatus,
    /// First positive heel at which the deck edge reaches the water; `None` as the status says.
    pub deck_edge_immersion_deg: Option<f64>,
    pub deck_edge_immersion_status: ImmersionStatus,
    /// First positive heel at which an unprotected opening reaches the water; `None` as
    /// `downflooding_status` says.
    pub downflooding_deg: Option<f64>,
    pub downflooding_status: ImmersionStatus,
    /// Name of the opening that sets `downflooding_deg`.
    pub downflooding_opening: Option<String>,
    /// First positive heel where GZ turns positive when GM ≤ 0; `None` as `loll_status` says.
    pub angle_of_loll_deg: Option<f64>,
    pub loll_status: LollStatus,
    /// Heel the angles of this curve are measured from: 0, or the angle of loll on the copy
    /// the criteria read (see [`GzCurve::measured_from`]).
    pub angles_from_deg: f64,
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
            max_gz_status: MaxGzStatus::NoPositiveHeels,
            angle_vanishing_deg: None,
            angle_vanishing_status: VanishingStatus::BeyondRange,
            deck_edge_immersion_deg: None,
            deck_edge_immersion_status: ImmersionStatus::NoDeckEdge,
            downflooding_deg: None,
            downflooding_status: ImmersionStatus::NoOpenings,
            downflooding_opening: None,
            angle_of_loll_deg: None,
            loll_status: LollStatus::StableUpright,
            angles_from_deg: 0.0,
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
    pub(crate) fn refresh_derived(&mut self) {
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
            self.max_gz_status = if !self.has_positive_gz() {
                MaxGzStatus::NoPositiveGz
            } else if imax + 1 == self.heel_deg.len() {
                MaxGzStatus::AtEndOfRange
            } else {
                MaxGzStatus::Found
            };
        } else {
            self.max_gz_status = MaxGzStatus::NoPositiveHeels;
        }
        self.set_vanishing_status();
        let loll = self.loll_bracket().map(|(lo, hi)| {
            crate::numeric::brent(|h| self.gz_at_deg(h).unwrap_or(f64::NAN), lo, hi, 1e-10)
                .map(|r| r.x)
                .unwrap_or(hi)
        });
        self.set_loll(loll);
        self.area_0_30_mrad = self.area_mrad(0.0, 30.0);
        self.area_0_40_mrad = self.area_mrad(0.0, 40.0);
        self.area_30_40_mrad = self.area_mrad(30.0, 40.0);
    }

    /// Whether the curve has a heel > 0.
    pub(crate) fn has_positive_heels(&self) -> bool {
        self.heel_deg.iter().any(|h| *h > 0.0)
    }

    /// Whether any computed GZ at a heel > 0 is positive.
    pub(crate) fn has_positive_gz(&self) -> bool {
        self.heel_deg
            .iter()
            .zip(&self.gz_m)
            .any(|(h, g)| *h > 0.0 && *g > 0.0)
    }

    /// Sets the vanishing status from `angle_vanishing_deg` and the sign of GZ.
    pub(crate) fn set_vanishing_status(&mut self) {
        self.angle_vanishing_status = if !self.has_positive_heels() {
            self.angle_vanishing_deg = None;
            VanishingStatus::NoPositiveHeels
        } else if !self.has_positive_gz() {
            self.angle_vanishing_deg = None;
            VanishingStatus::NoPositiveGz
        } else if self.angle_vanishing_deg.is_some() {
            VanishingStatus::Found
        } else {
            VanishingStatus::BeyondRange
        };
    }

    /// When the upright is not stable (GM ≤ 0, or not a number), the computed heels that
    /// bracket the first turn of GZ from ≤ 0 to > 0 at positive heels; `None` when GM > 0,
    /// when GZ is positive from the first heel (stable after all) or nowhere positive.
    pub(crate) fn loll_bracket(&self) -> Option<(f64, f64)> {
        if self.gm_m > 0.0 {
            return None;
        }
        let first = self.heel_deg.iter().position(|h| *h > 0.0)?;
        let i = (first..self.heel_deg.len()).find(|&i| self.gz_m[i] > 0.0)?;
        let hi = self.heel_deg[i];
        let lo = if i > first {
            self.heel_deg[i - 1]
        } else if self.gm_m < 0.0 {
            // Between upright and the first heel: GZ ≈ GM·φ < 0 just off upright.
            1e-6 * hi
        } else {
            return None;
        };
        Some((lo, hi))
    }

    /// Sets the loll angle and status: `angle` is the refined turn of GZ found in
    /// [`Self::loll_bracket`], if any.
    pub(crate) fn set_loll(&mut self, angle: Option<f64>) {
        let unstable = self.gm_m.is_nan() || self.gm_m <= 0.0;
        (self.loll_status, self.angle_of_loll_deg) = if unstable && !self.has_positive_heels() {
            (LollStatus::NoPositiveHeels, None)
        } else if unstable && !self.has_positive_gz() {
            (LollStatus::CapsizesUpright, None)
        } else if let (true, Some(a)) = (unstable, angle) {
            (LollStatus::Loll, Some(a))
        } else {
            (LollStatus::StableUpright, None)
        };
    }

    /// The curve as the criteria read it for a ship at loll: heels and every angle measured
    /// from `from_deg` (GZ(ψ) = GZ(ψ + from_deg)); areas between the shifted limits. Angles
    /// that lie below `from_deg` (deck edge or opening already in the water at the loll angle)
    /// become 0 with status `immersed_upright`.
    pub(crate) fn measured_from(&self, from_deg: f64) -> GzCurve {
        let heels: Vec<f64> = self.heel_deg.iter().map(|h| h - from_deg).collect();
        let mut c = GzCurve::from_samples(
            heels,
            self.gz_m.clone(),
            self.gm_m,
            self.kg_m,
            self.displacement_t,
        )
        .expect("a valid curve shifted stays valid");
        let shift = |a: f64| a - from_deg;
        c.kn_m = self.kn_m.clone();
        c.draft_m = self.draft_m.clone();
        c.trim_m = self.trim_m.clone();
        c.max_gz_m = self.max_gz_m;
        c.angle_max_gz_deg = shift(self.angle_max_gz_deg);
        c.max_gz_status = self.max_gz_status;
        c.angle_vanishing_deg = self.angle_vanishing_deg.map(shift);
        c.angle_vanishing_status = self.angle_vanishing_status;
        let rebase = |a: Option<f64>, s: ImmersionStatus| match a {
            Some(a) if a <= from_deg => (Some(0.0), ImmersionStatus::ImmersedUpright),
            Some(a) => (Some(a - from_deg), s),
            None => (None, s),
        };
        (c.deck_edge_immersion_deg, c.deck_edge_immersion_status) = rebase(
            self.deck_edge_immersion_deg,
            self.deck_edge_immersion_status,
        );
        (c.downflooding_deg, c.downflooding_status) =
            rebase(self.downflooding_deg, self.downflooding_status);
        c.downflooding_opening = self.downflooding_opening.clone();
        c.angle_of_loll_deg = self.angle_of_loll_deg;
        c.loll_status = self.loll_status;
        c.free_trim = self.free_trim;
        c.angles_from_deg = self.angles_from_deg + from_deg;
        c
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
    pub(crate) fn slope_per_rad(&self, heel_deg: f64) -> Option<f64> {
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
    pub(crate) fn first_crossing(
        &self,
        from_deg: f64,
        lever_m: f64,
        downward: bool,
    ) -> Option<f64> {
        self.first_crossing_with(from_deg, |_| lever_m, downward)
    }

    /// As [`Self::first_crossing`] against a lever that varies with heel. Each interval
    /// between computed heels is scanned in four parts, so two crossings close together are
    /// still seen; the crossing is refined by Brent's method.
    pub(crate) fn first_crossing_with(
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
    pub(crate) fn interpolant(&self) -> &ShapePreservingCubic {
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

    /// Wall-sided GZ with GM < 0: loll at tan φ = √(−2GM/BM), found on the interpolant.
    fn wall_sided(gm: f64, bm: f64, to_deg: i32) -> GzCurve {
        let heel: Vec<f64> = (0..=to_deg).map(f64::from).collect();
        let gz = heel
            .iter()
            .map(|h| {
                let p = h.to_radians();
                p.sin() * (gm + 0.5 * bm * p.tan().powi(2))
            })
            .collect();
        GzCurve::from_samples(heel, gz, gm, 9.5, 10250.0).unwrap()
    }

    #[test]
    fn statuses_say_why_a_value_is_absent() {
        let c = sine_curve();
        assert_eq!(c.angle_vanishing_status, VanishingStatus::Found);
        assert_eq!(c.max_gz_status, MaxGzStatus::Found);
        assert_eq!(c.loll_status, LollStatus::StableUpright);
        assert_eq!(c.deck_edge_immersion_status, ImmersionStatus::NoDeckEdge);
        assert_eq!(c.downflooding_status, ImmersionStatus::NoOpenings);
        // sin 2φ up to 40°: still rising, vanishing beyond the range.
        let h: Vec<f64> = (0..=40).map(f64::from).collect();
        let g = h.iter().map(|h| (2.0 * h.to_radians()).sin()).collect();
        let c = GzCurve::from_samples(h, g, 2.0, 5.0, 1000.0).unwrap();
        assert_eq!(c.angle_vanishing_status, VanishingStatus::BeyondRange);
        assert_eq!(c.max_gz_status, MaxGzStatus::AtEndOfRange);
        assert_eq!(c.angle_vanishing_deg, None);
        // −sin φ: GZ nowhere positive, GM < 0: capsizes upright, no vanishing angle.
        let h: Vec<f64> = (0..=90).map(f64::from).collect();
        let g = h.iter().map(|h| -h.to_radians().sin()).collect();
        let c = GzCurve::from_samples(h, g, -1.0, 5.0, 1000.0).unwrap();
        assert_eq!(c.angle_vanishing_status, VanishingStatus::NoPositiveGz);
        assert_eq!(c.max_gz_status, MaxGzStatus::NoPositiveGz);
        assert_eq!(c.loll_status, LollStatus::CapsizesUpright);
        assert_eq!((c.angle_vanishing_deg, c.angle_of_loll_deg), (None, None));
        // Only negative heels: nothing at positive heels is claimed.
        let h: Vec<f64> = (-30..=-1).map(f64::from).collect();
        let g = h.iter().map(|h| h.to_radians().sin()).collect();
        let c = GzCurve::from_samples(h, g, 1.0, 5.0, 1000.0).unwrap();
        assert_eq!(c.max_gz_status, MaxGzStatus::NoPositiveHeels);
        assert!(c.max_gz_m.is_nan());
        assert_eq!(c.angle_vanishing_status, VanishingStatus::NoPositiveHeels);
    }

    #[test]
    fn loll_of_a_wall_sided_curve_and_the_curve_measured_from_it() {
        let (gm, bm) = (-1.0 / 3.0, 20.0 / 3.0);
        let c = wall_sided(gm, bm, 60);
        let phi = (-2.0 * gm / bm).sqrt().atan().to_degrees();
        assert_eq!(c.loll_status, LollStatus::Loll);
        assert!(
            (c.angle_of_loll_deg.unwrap() - phi).abs() < 1e-3,
            "{:?}",
            c.angle_of_loll_deg
        );
        let mut c = c;
        c.deck_edge_immersion_deg = Some(10.0);
        c.deck_edge_immersion_status = ImmersionStatus::Found;
        let r = c.measured_from(phi);
        assert_eq!(r.angles_from_deg, phi);
        assert!((r.heel_deg[0] + phi).abs() < 1e-12);
        // Areas from the loll angle; the maximum counted from it; GZ unchanged.
        assert!((r.area_0_30_mrad.unwrap() - c.area_mrad(phi, phi + 30.0).unwrap()).abs() < 1e-12);
        assert!((r.angle_max_gz_deg - (c.angle_max_gz_deg - phi)).abs() < 1e-12);
        assert!((r.gz_at_deg(5.0).unwrap() - c.gz_at_deg(phi + 5.0).unwrap()).abs() < 1e-12);
        // The deck edge was in the water before the loll angle: immersed at the equilibrium.
        assert_eq!(r.deck_edge_immersion_deg, Some(0.0));
        assert_eq!(
            r.deck_edge_immersion_status,
            ImmersionStatus::ImmersedUpright
        );
        // GM > 0: no loll even with the same curve shape beyond.
        assert_eq!(
            wall_sided(0.5, bm, 60).loll_status,
            LollStatus::StableUpright
        );
    }

    #[test]
    fn maximum_and_vanishing_angle() {
        let c = sine_curve();
        assert!((c.angle_max_gz_deg - 45.0).abs() < 1e-3);
        assert!((c.max_gz_m - 1.0).abs() < 1e-6);
        assert!((c.angle_vanishing_deg.unwrap() - 90.0).abs() < 1e-9);
    }
}
