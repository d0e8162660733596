//! The hull cut by a longitudinal wave surface ζ(X) (physics.md §2, §4): the vertices are
//! moved to the earth frame once, h = Z − ζ(X) is evaluated once per vertex, and every wetted
//! sub-triangle is handed to the caller. Shared by the quasi-static integrals
//! ([`super::wave`]) and the Froude–Krylov pressure loads ([`super::froude_krylov`]).
//!
//! A triangle is cut where h changes sign, by linear interpolation of h along its edges; the
//! cut point is placed on the surface at the interpolated (X, Y). This is exact for the calm
//! plane and converges as O((k·Δx)²) with the mesh size Δx in a wave.

use super::integrals::PreparedHull;
use super::pose::FloatingPosition;
use std::cell::RefCell;

/// Radon's 7-point rule on a triangle: barycentric (λ₁, λ₂) and weights (sum 1), degree 5.
/// The first point is the centroid.
pub(super) const RULE7: [(f64, f64, f64); 7] = {
    const A1: f64 = 0.101_286_507_323_456_34; // (6 − √15)/21
    const A2: f64 = 0.470_142_064_105_115_1; // (6 + √15)/21
    const W1: f64 = 0.125_939_180_544_827_15; // (155 − √15)/1200
    const W2: f64 = 0.132_394_152_788_506_2; // (155 + √15)/1200
    [
        (1.0 / 3.0, 1.0 / 3.0, 0.225),
        (A1, A1, W1),
        (A1, 1.0 - 2.0 * A1, W1),
        (1.0 - 2.0 * A1, A1, W1),
        (A2, A2, W2),
        (A2, 1.0 - 2.0 * A2, W2),
        (1.0 - 2.0 * A2, A2, W2),
    ]
};

/// The surface ζ(X) = a·cos(k(X − X_c)) in the earth frame of a [`PreparedHull`].
#[derive(Debug, Clone, Copy)]
pub(super) struct Surface {
    pub k: f64,
    pub amp: f64,
    pub x_c: f64,
}

/// Largest |k·(X − X̄)| over a triangle for which [`Surface::zeta_rule7`] uses its series.
const SERIES_LIMIT: f64 = 0.5;

impl Surface {
    #[inline]
    pub fn zeta(&self, x: f64) -> f64 {
        self.amp * (self.k * (x - self.x_c)).cos()
    }

    /// ζ at the seven [`RULE7`] points `xs` of one triangle (`xs[0]` the centroid). One sin/cos
    /// at the centroid, then cos(θ̄ + v) = cos θ̄·cos v − sin θ̄·sin v with v = k(X − X̄) from
    /// their Taylor series to v⁹ (relative error < v¹⁰/10! ≈ 3·10⁻¹⁰ for |v| ≤ 0.5); direct
    /// cosines on triangles that are large against the wave length.
    #[inline]
    pub fn zeta_rule7(&self, xs: &[f64; 7]) -> [f64; 7] {
        let x0 = xs[0];
        let vmax = xs
            .iter()
            .fold(0.0f64, |m, x| m.max((self.k * (x - x0)).abs()));
        let mut out = [0.0; 7];
        if vmax > SERIES_LIMIT {
            for (o, x) in out.iter_mut().zip(xs) {
                *o = self.zeta(*x);
            }
            return out;
        }
        let (s, c) = (self.k * (x0 - self.x_c)).sin_cos();
        let (s, c) = (self.amp * s, self.amp * c);
        for (o, x) in out.iter_mut().zip(xs) {
            let v = self.k * (x - x0);
            let v2 = v * v;
            let cv = 1.0
                - v2 / 2.0
                    * (1.0 - v2 / 12.0 * (1.0 - v2 / 30.0 * (1.0 - v2 / 56.0 * (1.0 - v2 / 90.0))));
            let sv = v
                * (1.0
                    - v2 / 6.0
                        * (1.0 - v2 / 20.0 * (1.0 - v2 / 42.0 * (1.0 - v2 / 72.0))));
            *o = c * cv - s * sv;
        }
        out
    }
}

/// The [`RULE7`] points of triangle (a, b, c): X coordinates and (X, Y, Z).
#[inline]
pub(super) fn rule7_points(a: &[f64; 3], b: &[f64; 3], c: &[f64; 3]) -> [[f64; 3]; 7] {
    let mut out = [[0.0; 3]; 7];
    for (o, &(l1, l2, _)) in out.iter_mut().zip(&RULE7) {
        let l3 = 1.0 - l1 - l2;
        for k in 0..3 {
            o[k] = l1 * a[k] + l2 * b[k] + l3 * c[k];
        }
    }
    out
}

thread_local! {
    /// Earth coordinates and surface heights of the vertices, reused between calls.
    static CUT_SCRATCH: RefCell<(Vec<[f64; 3]>, Vec<f64>)> = const { RefCell::new((Vec::new(), Vec::new())) };
}

impl PreparedHull {
    /// Cuts the hull at `pos` by the surface `s`: calls `wet(a, b, c)` for every wetted
    /// (sub-)triangle, outward oriented, in earth coordinates, and `line(q)` for every point
    /// where the hull meets the surface (cut points and vertices lying on it).
    pub(super) fn cut_below_wave<L, W>(
        &self,
        pos: &FloatingPosition,
        s: &Surface,
        mut line: L,
        mut wet: W,
    ) where
        L: FnMut(&[f64; 3]),
        W: FnMut(&[f64; 3], &[f64; 3], &[f64; 3]),
    {
        let r = pos.rotation();
        let d = pos.depth_m;
        CUT_SCRATCH.with(|cell| {
            let mut guard = cell.borrow_mut();
            let (earth, height) = &mut *guard;
            earth.clear();
            height.clear();
            for v in self.vertices() {
                let x = r[(0, 0)] * v[0] + r[(0, 1)] * v[1] + r[(0, 2)] * v[2];
                let y = r[(1, 0)] * v[0] + r[(1, 1)] * v[1] + r[(1, 2)] * v[2];
                let z = r[(2, 0)] * v[0] + r[(2, 1)] * v[1] + r[(2, 2)] * v[2] - d;
                earth.push([x, y, z]);
                height.push(z - s.zeta(x));
            }
            for t in self.triangle_indices() {
                let i = [t[0] as usize, t[1] as usize, t[2] as usize];
                let p = [earth[i[0]], earth[i[1]], earth[i[2]]];
                let h = [height[i[0]], height[i[1]], height[i[2]]];
                let w = [h[0] < 0.0, h[1] < 0.0, h[2] < 0.0];
                match w.iter().filter(|w| **w).count() {
                    0 => {
                        for (q, hq) in p.iter().zip(&h) {
                            if *hq == 0.0 {
                                line(q);
                            }
                        }
                    }
                    3 => wet(&p[0], &p[1], &p[2]),
                    _ => {
                        let mut poly = [[0.0f64; 3]; 4];
                        let mut n = 0;
                        for k in 0..3 {
                            let (a, b) = (&p[k], &p[(k + 1) % 3]);
                            let (wa, wb) = (w[k], w[(k + 1) % 3]);
                            if wa {
                                poly[n] = *a;
                                n += 1;
                            }
                            if wa != wb {
                                let (ha, hb) = (h[k], h[(k + 1) % 3]);
                                let t = ha / (ha - hb);
                                let x = a[0] + t * (b[0] - a[0]);
                                let q = [x, a[1] + t * (b[1] - a[1]), s.zeta(x)];
                                line(&q);
                                poly[n] = q;
                                n += 1;
                            }
                        }
                        wet(&poly[0], &poly[1], &poly[2]);
                        if n == 4 {
                            wet(&poly[0], &poly[2], &poly[3]);
                        }
                    }
                }
            }
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn radon_rule_integrates_degree_five_exactly() {
        // Reference triangle (0,0),(1,0),(0,1): ∫ x^i y^j = i! j! / (i + j + 2)!.
        let fact = |n: u32| (1..=n).map(f64::from).product::<f64>();
        for i in 0..=5u32 {
            for j in 0..=(5 - i) {
                let q: f64 = RULE7
                    .iter()
                    .map(|&(l1, l2, w)| {
                        let (x, y) = (l2, 1.0 - l1 - l2);
                        0.5 * w * x.powi(i as i32) * y.powi(j as i32)
                    })
                    .sum();
                let exact = fact(i) * fact(j) / fact(i + j + 2);
                assert!((q - exact).abs() < 1e-15, "x^{i} y^{j}: {q} vs {exact}");
            }
        }
    }

    #[test]
    fn series_elevation_matches_the_cosine() {
        let s = Surface {
            k: 2.0 * PI / 70.0,
            amp: 1.5,
            x_c: 13.0,
        };
        // Triangles of growing size against λ: series below the limit, cosines above.
        for size in [0.5, 3.0, 5.5, 20.0] {
            let (a, b, c) = ([-40.0, 0.0, 0.0], [-40.0 + size, 1.0, 0.0], [-40.0, 2.0, -1.0]);
            let pts = rule7_points(&a, &b, &c);
            let xs = pts.map(|p| p[0]);
            let z = s.zeta_rule7(&xs);
            for (zi, x) in z.iter().zip(&xs) {
                assert!((zi - s.zeta(*x)).abs() < 1e-12, "size {size}: {zi}");
            }
        }
    }
}
