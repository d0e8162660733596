//! Integrals of the hull below a regular longitudinal wave (Matusiak, Dynamics of a Rigid
//! Ship, eq. (7.27); MSC.1/Circ.1627 PR Level 1 method (b)): hydrostatic pressure under the wave
//! profile (Froude–Krylov hypothesis, no Smith effect), for GM and GZ in waves.
//!
//! Surface ζ(X) = (H/2)·cos(2π(X − X_c)/λ) in the earth frame. The divergence-theorem trick of
//! [`super::integrals`] still holds with fields that vanish on the surface Z = ζ(X):
//!
//! * V = ∫ (Z − ζ) n_Z dS, ∫X dV = ∫ X (Z − ζ) n_Z dS, ∫Y dV = ∫ Y (Z − ζ) n_Z dS,
//!   ∫Z dV = ∫ ½(Z² − ζ²) n_Z dS over the wetted hull;
//! * A_W = −∫ n_Z dS and the other "waterplane" integrals are unchanged: they now give the
//!   horizontal projection of the cut (what the Newton Jacobian and BM need).
//!
//! The hull is cut by the surface in [`super::wave_cut`] (h = Z − ζ(X) interpolated along
//! edges, cut points placed on the surface). This is
//! exact for the calm plane (a wave of height 0 gives bit for bit the calm integrals) and
//! converges as O((k·Δx)²) with the mesh size Δx for the wave. The polynomial parts are
//! integrated in closed form (as for calm water); the ζ terms with the 7-point Radon rule on
//! each wetted sub-triangle (exact for polynomials of degree 5; error O((k·Δx)⁶)).

use super::integrals::{Accumulator, PreparedHull, WettedIntegrals};
use super::pose::FloatingPosition;
use super::wave_cut::{rule7_points, Phase, Surface, RULE7};
use std::f64::consts::PI;
use thiserror::Error;

/// A regular wave travelling along the ship's length (head or following seas: the heading is
/// irrelevant for the quasi-static balance).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LongitudinalWave {
    /// Wave length λ, m.
    pub length_m: f64,
    /// Height H (crest to trough), m.
    pub height_m: f64,
    /// Crest position along the ship from the AP, at the upright reference: in the earth frame
    /// the crest is at X_c = `crest_x_m` − x_ref (x_ref = Lpp/2 for a [`super::model::HullModel`]).
    pub crest_x_m: f64,
}

#[derive(Debug, Clone, Error, PartialEq)]
pub enum WaveError {
    #[error("wave {name} = {value} m is not valid: {reason}")]
    Bad {
        name: &'static str,
        value: f64,
        reason: &'static str,
    },
}

impl LongitudinalWave {
    /// A checked wave: λ > 0, H ≥ 0, crest position finite.
    pub fn new(length_m: f64, height_m: f64, crest_x_m: f64) -> Result<Self, WaveError> {
        let bad = |name, value, reason| {
            Err(WaveError::Bad {
                name,
                value,
                reason,
            })
        };
        if !(length_m.is_finite() && length_m > 0.0) {
            return bad("length", length_m, "must be a positive number");
        }
        if !(height_m.is_finite() && height_m >= 0.0) {
            return bad("height", height_m, "must be a number ≥ 0");
        }
        if !crest_x_m.is_finite() {
            return bad("crest position", crest_x_m, "must be finite");
        }
        Ok(Self {
            length_m,
            height_m,
            crest_x_m,
        })
    }

    /// Elevation ζ at earth X for a hull whose reference point has ship x = `x_ref`.
    pub fn elevation(&self, x_earth: f64, x_ref: f64) -> f64 {
        let k = 2.0 * PI / self.length_m;
        0.5 * self.height_m * (k * (x_earth - (self.crest_x_m - x_ref))).cos()
    }
}

/// Sums of the ζ terms, each as N_Z·(weighted mean), N = 2·area·n.
#[derive(Default)]
struct WaveTerms {
    z: f64,
    xz: f64,
    yz: f64,
    zz: f64,
}

impl WaveTerms {
    #[inline]
    fn add(&mut self, s: &Surface, a: &[f64; 3], b: &[f64; 3], c: &[f64; 3], phase: Option<Phase>) {
        let nz = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
        let pts = rule7_points(a, b, c);
        let zeta = s.zeta_rule7(&pts.map(|p| p[0]), [a[0], b[0], c[0]], phase);
        let (mut z, mut xz, mut yz, mut zz) = (0.0, 0.0, 0.0, 0.0);
        for ((&(_, _, w), p), e) in RULE7.iter().zip(&pts).zip(zeta) {
            let (x, y) = (p[0], p[1]);
            z += w * e;
            xz += w * x * e;
            yz += w * y * e;
            zz += w * e * e;
        }
        self.z += nz * z;
        self.xz += nz * xz;
        self.yz += nz * yz;
        self.zz += nz * zz;
    }
}

impl PreparedHull {
    /// Integrals of the part of the hull below the wave surface `wave`.
    pub(crate) fn integrate_wave(
        &self,
        pos: &FloatingPosition,
        wave: &LongitudinalWave,
    ) -> WettedIntegrals {
        let s = Surface {
            k: 2.0 * PI / wave.length_m,
            amp: 0.5 * wave.height_m,
            x_c: wave.crest_x_m - self.reference.x,
        };
        let mut acc = Accumulator::default();
        let mut wt = WaveTerms::default();
        let mut line = Accumulator::default();
        self.cut_below_wave(
            pos,
            &s,
            |q| line.waterline_point(q),
            |a, b, c, phase| {
                acc.add(a, b, c);
                wt.add(&s, a, b, c, phase);
            },
        );
        acc.merge(&line);
        let mut out = acc.finish();
        // ∫ f n_Z dS = (N_Z/2)·mean(f) on a flat triangle.
        out.volume_m3 -= 0.5 * wt.z;
        out.volume_moment[0] -= 0.5 * wt.xz;
        out.volume_moment[1] -= 0.5 * wt.yz;
        out.volume_moment[2] -= 0.25 * wt.zz;
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::primitives::box_mesh;
    use crate::hydrostatics::equilibrium::{
        solve_at_heel, Problem, SolverSettings, Target, TrimMode,
    };
    use crate::hydrostatics::model::HullModel;
    use crate::hydrostatics::water::Water;
    use nalgebra::Point3;

    const L: f64 = 100.0;
    const B: f64 = 20.0;
    const D: f64 = 10.0;
    const T: f64 = 5.0;

    #[test]
    fn zero_height_wave_gives_exactly_the_calm_integrals() {
        let hull = HullModel::new(&box_mesh(L, B, D, 20, 4, 5), L, B, D).prepared;
        for pos in [
            FloatingPosition::upright(T),
            FloatingPosition {
                heel_rad: 0.4,
                trim_rad: 0.02,
                depth_m: 4.3,
            },
        ] {
            for crest in [0.0, 37.0] {
                let w = LongitudinalWave::new(80.0, 0.0, crest).unwrap();
                // The wave cut clips every triangle, as the exhaustive calm pass does.
                let calm = hull.integrate_exhaustive(&pos);
                assert_eq!(hull.integrate_wave(&pos, &w), calm);
                assert_eq!(hull.integrate_in(&pos, &Water::Wave(w)), calm);
            }
        }
    }

    /// Box upright at draft T in a wave of length λ, crest at X_c (earth, from mid-length):
    /// with u = X − X_c, columns from −T to ζ:
    /// V = B∫(T + ζ)dX, ∫X dV = B∫X(T + ζ)dX, ∫Z dV = (B/2)∫(ζ² − T²)dX, by hand below.
    #[test]
    fn box_in_a_wave_matches_closed_form_and_converges() {
        let (lam, hgt) = (70.0, 3.0);
        let (a, k) = (0.5 * hgt, 2.0 * PI / lam);
        let xc = 13.0; // earth X of the crest
        let (x0, x1) = (-0.5 * L, 0.5 * L);
        // ∫cos(k(X−Xc)) = sin(k(X−Xc))/k; ∫X cos(k(X−Xc)) = X sin/k + cos/k²;
        // ∫cos² = X/2 + sin(2k(X−Xc))/(4k).
        let s1 = |x: f64| (k * (x - xc)).sin() / k;
        let sx = |x: f64| x * (k * (x - xc)).sin() / k + (k * (x - xc)).cos() / (k * k);
        let s2 = |x: f64| 0.5 * x + (2.0 * k * (x - xc)).sin() / (4.0 * k);
        let vol = B * (T * L + a * (s1(x1) - s1(x0)));
        let mx = B * a * (sx(x1) - sx(x0)); // ∫X·T dX = 0 over the symmetric box
        let mz = 0.5 * B * (a * a * (s2(x1) - s2(x0)) - T * T * L);
        let wave = LongitudinalWave::new(lam, hgt, xc + 0.5 * L).unwrap();
        let mut errs = Vec::new();
        for nx in [25, 50, 100] {
            let hull = HullModel::new(&box_mesh(L, B, D, nx, 4, 4), L, B, D).prepared;
            let i = hull.integrate_wave(&FloatingPosition::upright(T), &wave);
            let e = [
                (i.volume_m3 - vol) / vol,
                (i.volume_moment[0] - mx) / (vol * L),
                (i.volume_moment[2] - mz) / (vol * T),
                i.volume_moment[1] / (vol * B),
            ];
            // Projected waterplane of a box that is not overtopped: the full L × B rectangle.
            assert!((i.waterplane_area_m2 - L * B).abs() < 1e-9 * L * B);
            errs.push(e.iter().fold(0.0f64, |m, v| m.max(v.abs())));
        }
        println!("relative errors {errs:?}");
        assert!(errs[2] < 2e-5, "errors {errs:?}");
        assert!(
            errs[1] < 0.3 * errs[0] && errs[2] < 0.3 * errs[1],
            "O(Δx²): {errs:?}"
        );
    }

    /// Equilibrium of a box in λ = L with the crest a quarter length forward of amidships:
    /// ∫ζ = 0, so no sinkage. Small angles: the body LCB moves by (θ·L³/12 + ∫Xζ)/(L·T) and
    /// must equal θ·(KG − KB) (B and G on one vertical), so θ = −∫Xζ/(L·T·GM_L) with
    /// GM_L = L²/(12T) + T/2 − KG and ∫Xζ = a·L²/(2π) (ζ = a·sin kX): bow up (θ < 0).
    #[test]
    fn box_balances_in_a_wave_with_the_trim_of_the_closed_form() {
        let hull = HullModel::new(&box_mesh(L, B, D, 100, 4, 4), L, B, D);
        let h = 0.0167 * L;
        let a = 0.5 * h;
        let wave = LongitudinalWave::new(L, h, 0.75 * L).unwrap();
        let target = Target {
            volume_m3: L * B * T,
            gravity: Point3::new(0.5 * L, 0.0, 6.0),
        };
        let settings = SolverSettings::for_length(L);
        let water = Water::Wave(wave);
        let p = Problem {
            hull: &hull.prepared,
            target: &target,
            settings: &settings,
            length_m: L,
            water: &water,
        };
        let e = solve_at_heel(&p, 0.0, TrimMode::Free, FloatingPosition::upright(T)).unwrap();
        assert!(e.iterations < 10, "{} iterations", e.iterations);
        assert!((e.integrals.volume_m3 - L * B * T).abs() < 1e-8 * L * B * T);
        let gml = L * L / (12.0 * T) + 0.5 * T - 6.0;
        let theta = -(a * L * L / (2.0 * PI)) / (L * T * gml);
        assert!(
            (e.position.trim_rad - theta).abs() < 2e-3 * theta.abs(),
            "trim {} vs {theta}",
            e.position.trim_rad
        );
        assert!((e.position.depth_m / e.position.trim_rad.cos() - T).abs() < 2e-3);
    }
}
