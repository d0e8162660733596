//! Lewis two-parameter conformal sections: the fit to breadth, draft and area, its range of
//! validity, and the sectional heave coefficients used by the strip theory.
//!
//! Mapping (section symmetric about the centreline, y horizontal = real axis, z downward =
//! imaginary axis, contour at |ζ| = 1):
//!     y + i·z = M·(ζ + a1/ζ + a3/ζ³),
//! so the half breadth is B/2 = M(1 + a1 + a3), the draft T = M(1 − a1 + a3) and the full
//! (double-body) area πM²(1 − a1² − 3a3²). Hence
//!     H0 = B/(2T) = (1 + a1 + a3)/(1 − a1 + a3),
//!     σ  = A/(B·T) = (π/4)(1 − a1² − 3a3²)/((1 + a3)² − a1²)      (A: the half below water).
//! Eliminating a1 = c(1 + a3), c = (H0 − 1)/(H0 + 1), leaves C1·u² − 6u + 2 = 0 for
//! u = 1 + a3 with C1 = (3 + 4σ/π) + (1 − 4σ/π)c²; the root that gives the physical section is
//! a3 = (−C1 + 3 + √(9 − 2C1))/C1.
//!
//! Validity: the map must be conformal outside the unit circle, i.e. dz/dζ ∝ ζ⁴ − a1ζ² − 3a3
//! has no zero with |ζ| > 1 (a zero there folds the exterior: the contour loops, re-entrant).
//! By the Schur–Cohn (Jury) test on w = ζ², both roots of w² − a1·w − 3a3 lie in |w| ≤ 1 iff
//!     |3a3| ≤ 1   and   |a1| ≤ 1 − 3a3,
//! equality being a cusp on the contour. a3 falls monotonically as σ grows, and the bounds
//! become, for a given H0,
//!     σ_max = (π/32)(10 + H0 + 1/H0)                (a3 = −1/3, where also 9 − 2C1 = 0),
//!     σ_min = (3π/32)(2 − min(H0, 1/H0))            (|a1| = 1 − 3a3),
//! the limits published by Journée (TU Delft report 909, 1992, "Quick strip theory
//! calculations in ship design").

use std::f64::consts::PI;
use thiserror::Error;

#[derive(Debug, Clone, PartialEq, Error)]
pub enum LewisError {
    #[error("Lewis section: breadth {breadth_m:.3} m, draft {draft_m:.3} m and area {area_m2:.3} m² must be positive and finite")]
    BadSection {
        breadth_m: f64,
        draft_m: f64,
        area_m2: f64,
    },
    #[error("Lewis section: B = {breadth_m:.3} m, T = {draft_m:.3} m (H0 = {h0:.3}), σ = {sigma:.3} is outside the conformal range [{sigma_min:.3}, {sigma_max:.3}] (re-entrant contour)")]
    OutOfRange {
        breadth_m: f64,
        draft_m: f64,
        h0: f64,
        sigma: f64,
        sigma_min: f64,
        sigma_max: f64,
    },
}

/// The area coefficients σ for which a Lewis form of a given H0 is a non-re-entrant section.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SigmaRange {
    pub min: f64,
    pub max: f64,
}

impl SigmaRange {
    /// Journée's bounds, derived in the module docs.
    pub fn for_h0(h0: f64) -> Self {
        Self {
            min: 3.0 * PI / 32.0 * (2.0 - h0.min(1.0 / h0)),
            max: PI / 32.0 * (10.0 + h0 + 1.0 / h0),
        }
    }
}

/// A fitted Lewis section.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LewisSection {
    pub breadth_m: f64,
    pub draft_m: f64,
    /// Half-breadth to draft ratio B/(2T).
    pub h0: f64,
    /// Area coefficient A/(B·T) the coefficients reproduce.
    pub sigma: f64,
    pub a1: f64,
    pub a3: f64,
}

impl LewisSection {
    /// Fits breadth `breadth_m`, draft `draft_m` and immersed area `area_m2`; an error if σ is
    /// outside [`SigmaRange::for_h0`] (never clamped here).
    pub fn fit(breadth_m: f64, draft_m: f64, area_m2: f64) -> Result<Self, LewisError> {
        let ok = |v: f64| v.is_finite() && v > 0.0;
        if !(ok(breadth_m) && ok(draft_m) && ok(area_m2)) {
            return Err(LewisError::BadSection {
                breadth_m,
                draft_m,
                area_m2,
            });
        }
        let h0 = breadth_m / (2.0 * draft_m);
        let sigma = area_m2 / (breadth_m * draft_m);
        let range = SigmaRange::for_h0(h0);
        if !(range.min..=range.max).contains(&sigma) {
            return Err(LewisError::OutOfRange {
                breadth_m,
                draft_m,
                h0,
                sigma,
                sigma_min: range.min,
                sigma_max: range.max,
            });
        }
        Ok(Self::from_h0_sigma(breadth_m, draft_m, h0, sigma))
    }

    /// The Lewis form of B and T with σ moved to the nearest bound of its valid range (a
    /// section with a cusp): the fallback the strip theory reports when [`Self::fit`] fails.
    pub fn fit_nearest_valid(breadth_m: f64, draft_m: f64, sigma: f64) -> Self {
        let h0 = breadth_m / (2.0 * draft_m);
        let range = SigmaRange::for_h0(h0);
        Self::from_h0_sigma(breadth_m, draft_m, h0, sigma.clamp(range.min, range.max))
    }

    /// The closed-form roots of the module docs, for σ inside the valid range.
    fn from_h0_sigma(breadth_m: f64, draft_m: f64, h0: f64, sigma: f64) -> Self {
        let c = (h0 - 1.0) / (h0 + 1.0);
        let s = 4.0 * sigma / PI;
        let c1 = (3.0 + s) + (1.0 - s) * c * c;
        // 9 − 2C1 ≥ 0 holds analytically for σ ≤ σ_max; only round-off can make it negative.
        let a3 = (-c1 + 3.0 + (9.0 - 2.0 * c1).max(0.0).sqrt()) / c1;
        let a1 = (1.0 + a3) * c;
        Self {
            breadth_m,
            draft_m,
            h0,
            sigma,
            a1,
            a3,
        }
    }

    #[cfg(test)]
    /// Scale factor M of the mapping: B/2 = M(1 + a1 + a3).
    pub fn scale_m(&self) -> f64 {
        0.5 * self.breadth_m / (1.0 + self.a1 + self.a3)
    }

    /// Infinite-frequency 2-D heave added mass, kg/m:
    /// a33 = ρ(π/8)B²((1 + a1)² + 3a3²)/(1 + a1 + a3)².
    ///
    /// As ω → ∞ the free-surface condition is φ = 0; the odd extension of φ above the
    /// surface is the flow about the double body (section + mirror image) translating
    /// vertically in unbounded fluid. Its stream function on |ζ| = 1 must equal −V·y, which
    /// w = −iVM((1 + a1)/ζ + a3/ζ³) satisfies; the kinetic energy −(ρ/2)∮φ dψ gives the
    /// double-body added mass ρπM²((1 + a1)² + 3a3²), of which the section has half.
    pub fn heave_added_mass_kg_m(&self, rho_kg_m3: f64) -> f64 {
        let (a1, a3) = (self.a1, self.a3);
        rho_kg_m3 * PI / 8.0 * self.breadth_m.powi(2) * ((1.0 + a1).powi(2) + 3.0 * a3 * a3)
            / (1.0 + a1 + a3).powi(2)
    }
}

#[cfg(test)]
/// Area coefficient of the Lewis form (a1, a3): (π/4)(1 − a1² − 3a3²)/((1 + a3)² − a1²).
pub fn lewis_area_coefficient(a1: f64, a3: f64) -> f64 {
    PI / 4.0 * (1.0 - a1 * a1 - 3.0 * a3 * a3) / ((1.0 + a3).powi(2) - a1 * a1)
}

#[cfg(test)]
/// Half-breadth to draft ratio of the Lewis form (a1, a3): (1 + a1 + a3)/(1 − a1 + a3).
pub fn lewis_h0(a1: f64, a3: f64) -> f64 {
    (1.0 + a1 + a3) / (1.0 - a1 + a3)
}

/// 2-D heave wave damping, N·s/m², deep water: b33 = ρωB²·exp(−2kT*), k = ω²/g, T* = A/B.
///
/// Engineering estimate. Energy flux of the two radiated waves gives b33 = ρg²Ā²/ω³ (Ā the
/// radiated to heave amplitude ratio) and the 2-D Haskind relation for a symmetric section
/// X3 = ρg²Ā/ω², so b33 = ω|X3|²/(ρg²). X3 is taken as the Froude–Krylov force of a long
/// wave on the waterline breadth at the mean draft, ρgB·e^{−kT*}: exact as ω → 0 (X3 → ρgB,
/// b33 → ρωB²), an approximation elsewhere (diffraction and the section shape ignored).
pub fn heave_wave_damping_n_s_m2(
    rho_kg_m3: f64,
    omega_rad_s: f64,
    breadth_m: f64,
    area_m2: f64,
) -> f64 {
    if breadth_m <= 0.0 {
        return 0.0;
    }
    let k = omega_rad_s * omega_rad_s / crate::G_M_S2;
    rho_kg_m3 * omega_rad_s * breadth_m * breadth_m * (-2.0 * k * area_m2 / breadth_m).exp()
}

#[cfg(test)]
mod tests {
    use super::*;

    const RHO: f64 = 1025.0;

    /// Points of the Lewis contour below the water, θ from the starboard waterline through
    /// the keel to the port waterline: (y, depth) = M((1+a1)cosθ + a3cos3θ, (1−a1)sinθ − a3sin3θ).
    fn contour(m: f64, a1: f64, a3: f64, n: usize) -> Vec<[f64; 2]> {
        (0..=n)
            .map(|i| {
                let t = PI * i as f64 / n as f64;
                [
                    m * ((1.0 + a1) * t.cos() + a3 * (3.0 * t).cos()),
                    m * ((1.0 - a1) * t.sin() - a3 * (3.0 * t).sin()),
                ]
            })
            .collect()
    }

    /// Shoelace area of the closed polygon (the waterline closes it).
    fn polygon_area(p: &[[f64; 2]]) -> f64 {
        let n = p.len();
        0.5 * (0..n)
            .map(|i| p[i][0] * p[(i + 1) % n][1] - p[(i + 1) % n][0] * p[i][1])
            .sum::<f64>()
            .abs()
    }

    /// Largest |w| of the roots of w² − a1·w − 3a3 (w = ζ², zeros of dz/dζ).
    fn max_root_modulus(a1: f64, a3: f64) -> f64 {
        let disc = a1 * a1 + 12.0 * a3;
        if disc >= 0.0 {
            let r = disc.sqrt();
            ((a1 + r) / 2.0).abs().max(((a1 - r) / 2.0).abs())
        } else {
            (3.0 * a3).abs().sqrt() // complex pair: |w|² = product = −3a3
        }
    }

    #[test]
    fn semicircle_gives_zero_coefficients_and_half_circle_added_mass() {
        let r = 4.0;
        let s = LewisSection::fit(2.0 * r, r, PI * r * r / 2.0).unwrap();
        assert!(s.a1.abs() < 1e-14 && s.a3.abs() < 1e-14, "{s:?}");
        let exact = RHO * PI * r * r / 2.0;
        assert!((s.heave_added_mass_kg_m(RHO) - exact).abs() < 1e-12 * exact);
    }

    /// σ = π/4 at any H0 is an ellipse (a3 = 0): vertical added mass of the double body
    /// ρπ(B/2)² whatever the vertical semi-axis (Lamb §72), half of it for the section.
    #[test]
    fn half_ellipses_have_a3_zero_and_flat_plate_added_mass() {
        for h0 in [0.2, 0.7, 1.6, 3.5] {
            let (b, t) = (10.0, 5.0 / h0);
            let s = LewisSection::fit(b, t, PI / 4.0 * b * t).unwrap();
            assert!(s.a3.abs() < 1e-14, "H0 {h0}: a3 {}", s.a3);
            assert!((s.a1 - (h0 - 1.0) / (h0 + 1.0)).abs() < 1e-14);
            let exact = RHO * PI * b * b / 8.0;
            assert!((s.heave_added_mass_kg_m(RHO) - exact).abs() < 1e-12 * exact);
        }
    }

    /// The Lewis area coefficient and H0 formulas against the mapped contour itself
    /// (shoelace area, extreme breadth and depth), for a few valid forms.
    #[test]
    fn lewis_area_and_h0_formulas_match_the_mapped_contour() {
        for (a1, a3) in [(0.3, -0.1), (-0.4, 0.15), (0.1, 0.2), (0.5, -0.2)] {
            let m = 2.0;
            let p = contour(m, a1, a3, 20_000);
            // B at the waterline (θ = 0, π), T on the centreline (θ = π/2): the fitted pair.
            let breadth = p[0][0] - p[p.len() - 1][0];
            let draft = p[p.len() / 2][1];
            let area = polygon_area(&p);
            assert!((breadth / (2.0 * draft) - lewis_h0(a1, a3)).abs() < 1e-6);
            let sigma = area / (breadth * draft);
            assert!(
                (sigma - lewis_area_coefficient(a1, a3)).abs() < 1e-6,
                "({a1}, {a3}): shoelace σ {sigma} vs {}",
                lewis_area_coefficient(a1, a3)
            );
        }
    }

    /// Independent check of a33 by Taylor's added-mass theorem in 2-D: the double body's
    /// added mass is ρ(2πμ/V − S), μ the far-field dipole (w → −iμ/z, μ = VM²(1 + a1)) and S
    /// its area, here measured numerically from the contour.
    #[test]
    fn added_mass_matches_dipole_theorem() {
        for (b, t, sigma) in [(20.0, 8.0, 0.98), (12.0, 9.0, 0.6), (6.0, 10.0, 0.9)] {
            let s = LewisSection::fit(b, t, sigma * b * t).unwrap();
            let m = s.scale_m();
            let area_double = 2.0 * polygon_area(&contour(m, s.a1, s.a3, 20_000));
            let taylor = RHO * (2.0 * PI * m * m * (1.0 + s.a1) - area_double) / 2.0;
            let a33 = s.heave_added_mass_kg_m(RHO);
            assert!((a33 - taylor).abs() < 1e-6 * a33, "{a33} vs {taylor}");
        }
    }

    /// Box sections (σ = 1): the fit reproduces σ and H0 through the Lewis formulas.
    #[test]
    fn box_fit_reproduces_sigma_and_h0() {
        for h0 in [0.5, 1.0, 1.8, 2.5, 4.0] {
            let (b, t) = (2.0 * h0 * 3.0, 3.0);
            let s = LewisSection::fit(b, t, b * t).unwrap();
            assert!((lewis_area_coefficient(s.a1, s.a3) - 1.0).abs() < 1e-12);
            assert!((lewis_h0(s.a1, s.a3) - h0).abs() < 1e-12);
            assert!(max_root_modulus(s.a1, s.a3) < 1.0, "conformal for H0 {h0}");
        }
    }

    /// The σ bounds are the conformal boundary: inside, both zeros of dz/dζ lie inside the
    /// unit circle; just outside, fit refuses and the unchecked roots leave the circle.
    #[test]
    fn sigma_range_is_the_conformal_boundary() {
        for h0 in [0.25, 0.6, 1.0, 1.5, 3.0] {
            let (b, t) = (2.0 * h0, 1.0);
            let r = SigmaRange::for_h0(h0);
            for (sig, inside) in [
                (r.min * 1.001, true),
                (r.max * 0.999, true),
                (r.min * 0.99, false),
                (r.max * 1.01, false),
            ] {
                let unchecked = LewisSection::from_h0_sigma(b, t, h0, sig);
                let rho = max_root_modulus(unchecked.a1, unchecked.a3);
                let fit = LewisSection::fit(b, t, sig * b * t);
                if inside {
                    assert!(rho < 1.0 && fit.is_ok(), "H0 {h0} σ {sig}: |w| {rho}");
                } else {
                    assert!(
                        matches!(fit, Err(LewisError::OutOfRange { .. })),
                        "H0 {h0} σ {sig}"
                    );
                    // Above σ_max the root itself is complex (9 − 2C1 < 0): no Lewis form.
                    if sig < r.min {
                        assert!(rho > 1.0, "H0 {h0} σ {sig}: |w| {rho}");
                    }
                }
            }
            let lo = LewisSection::fit_nearest_valid(b, t, 0.1);
            assert!(
                (lo.a1.abs() - (1.0 - 3.0 * lo.a3)).abs() < 1e-9,
                "cusp at σ_min"
            );
            let hi = LewisSection::fit_nearest_valid(b, t, 2.0);
            assert!((hi.a3 + 1.0 / 3.0).abs() < 1e-6, "a3 = −1/3 at σ_max");
        }
    }

    #[test]
    fn bad_sections_are_errors() {
        for (b, t, a) in [(0.0, 1.0, 1.0), (1.0, -1.0, 1.0), (1.0, 1.0, f64::NAN)] {
            assert!(matches!(
                LewisSection::fit(b, t, a),
                Err(LewisError::BadSection { .. })
            ));
        }
    }

    /// b33 → ρωB² as ω → 0 (X3 → ρgB); the exponential factor at finite ω.
    #[test]
    fn damping_low_frequency_limit_and_depth_factor() {
        let (b, area) = (16.0, 16.0 * 6.0);
        let w = 1e-4;
        let low = heave_wave_damping_n_s_m2(RHO, w, b, area) / (RHO * w * b * b);
        assert!((low - 1.0).abs() < 1e-7);
        let w = 0.8;
        let k = w * w / crate::G_M_S2;
        let ratio = heave_wave_damping_n_s_m2(RHO, w, b, area) / (RHO * w * b * b);
        assert!((ratio - (-2.0 * k * 6.0).exp()).abs() < 1e-14);
        assert_eq!(heave_wave_damping_n_s_m2(RHO, w, 0.0, 0.0), 0.0);
    }
}
