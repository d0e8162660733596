//! The hull cut by a longitudinal wave surface ζ(X): the vertices are
//! moved to the earth frame once, h = Z − ζ(X) is evaluated once per vertex, and every wetted
//! sub-triangle is handed to the caller. Shared by the quasi-static integrals
//! ([`super::wave`]) and the Froude–Krylov pressure loads ([`super::froude_krylov`]).
//!
//! A triangle is cut where h changes sign, by linear interpolation of h along its edges; the
//! cut point is placed on the surface at the interpolated (X, Y). This is exact for the calm
//! plane and converges as O((k·Δx)²) with the mesh size Δx in a wave.

use super::integrals::PreparedHull;
use super::pose::FloatingPosition;
use crate::numeric::trig::sin_cos;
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
const SERIES_LIMIT: f64 = 0.3;

impl Surface {
    #[inline]
    pub fn zeta(&self, x: f64) -> f64 {
        self.amp * sin_cos(self.k * (x - self.x_c)).1
    }

    /// ζ at the seven [`RULE7`] points `xs` of the triangle with vertex abscissae `corners`
    /// (`xs[0]` the centroid). The phase θ₀ at a corner (`phase`) or one sin/cos at the
    /// centroid, then cos(θ₀ + v) = cos θ₀·cos v − sin θ₀·sin v with v = k(X − X₀) from their
    /// Taylor series to
    /// v⁷ (error below v⁸/8! ≈ 1.6·10⁻⁹ of the amplitude for |v| ≤ 0.3); direct cosines on
    /// triangles that are large against the wave length.
    #[inline]
    pub fn zeta_rule7(&self, xs: &[f64; 7], corners: [f64; 3], phase: Option<Phase>) -> [f64; 7] {
        let x0 = phase.map_or(xs[0], |p| p.x_m);
        let lo = corners[0].min(corners[1]).min(corners[2]);
        let hi = corners[0].max(corners[1]).max(corners[2]);
        let mut out = [0.0; 7];
        if self.k * (hi - x0).max(x0 - lo) > SERIES_LIMIT {
            for (o, x) in out.iter_mut().zip(xs) {
                *o = self.zeta(*x);
            }
            return out;
        }
        let (s, c) = match phase {
            Some(p) => (p.sin_cos[0], p.sin_cos[1]),
            None => sin_cos(self.k * (x0 - self.x_c)),
        };
        let (s, c) = (self.amp * s, self.amp * c);
        const C2: f64 = 1.0 / 2.0;
        const C4: f64 = 1.0 / 24.0;
        const C6: f64 = 1.0 / 720.0;
        const S3: f64 = 1.0 / 6.0;
        const S5: f64 = 1.0 / 120.0;
        const S7: f64 = 1.0 / 5040.0;
        for (o, x) in out.iter_mut().zip(xs) {
            let v = self.k * (x - x0);
            let v2 = v * v;
            let cv = 1.0 - v2 * (C2 - v2 * (C4 - v2 * C6));
            let sv = v * (1.0 - v2 * (S3 - v2 * (S5 - v2 * S7)));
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

/// A vertex in the earth frame with its height h = Z − ζ(X) above the surface and the sine and
/// cosine of its wave phase k(X − X_c).
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct WaveVertex {
    pub p: [f64; 3],
    pub h: f64,
    pub sin_cos: [f64; 2],
}

/// The sine and cosine of the wave phase at a corner `x_m` of a wetted triangle, when known.
#[derive(Debug, Clone, Copy)]
pub(super) struct Phase {
    pub x_m: f64,
    pub sin_cos: [f64; 2],
}

/// Triangles per chunk of the parallel wave cut (fixed, so sums do not depend on threads).
pub(super) const CHUNK_TRIANGLES: usize = 512;

/// A chunk of triangles that can be cut on its own: the global indices of the vertices it
/// uses, and its triangles indexing that local list.
#[derive(Debug, Clone)]
pub(super) struct TriangleChunk {
    pub vertices: Vec<u32>,
    pub triangles: Vec<[u32; 3]>,
}

impl TriangleChunk {
    /// Consecutive chunks of `size` triangles (the last may be shorter).
    pub fn split(tris: &[[u32; 3]], size: usize) -> Vec<Self> {
        tris.chunks(size.max(1))
            .map(|part| {
                let mut local = std::collections::HashMap::new();
                let mut vertices = Vec::new();
                let triangles = part
                    .iter()
                    .map(|t| {
                        t.map(|g| {
                            *local.entry(g).or_insert_with(|| {
                                vertices.push(g);
                                (vertices.len() - 1) as u32
                            })
                        })
                    })
                    .collect();
                Self {
                    vertices,
                    triangles,
                }
            })
            .collect()
    }
}

thread_local! {
    /// Vertices in the earth frame, reused between calls.
    static CUT_SCRATCH: RefCell<Vec<WaveVertex>> = const { RefCell::new(Vec::new()) };
}

impl PreparedHull {
    /// The vertices at `pos` under the surface `s`, into `out`; only those listed in `subset`
    /// (global indices, in that order) when given.
    pub(super) fn wave_vertices(
        &self,
        pos: &FloatingPosition,
        s: &Surface,
        out: &mut Vec<WaveVertex>,
        subset: Option<&[u32]>,
    ) {
        let r = pos.rotation();
        let d = pos.depth_m;
        let vertex = |v: &[f64; 3]| {
            let x = r[(0, 0)] * v[0] + r[(0, 1)] * v[1] + r[(0, 2)] * v[2];
            let y = r[(1, 0)] * v[0] + r[(1, 1)] * v[1] + r[(1, 2)] * v[2];
            let z = r[(2, 0)] * v[0] + r[(2, 1)] * v[1] + r[(2, 2)] * v[2] - d;
            let (sn, cs) = sin_cos(s.k * (x - s.x_c));
            WaveVertex {
                p: [x, y, z],
                h: z - s.amp * cs,
                sin_cos: [sn, cs],
            }
        };
        out.clear();
        let all = self.vertices();
        match subset {
            Some(ids) => out.extend(ids.iter().map(|&g| vertex(&all[g as usize]))),
            None => out.extend(all.iter().map(vertex)),
        }
    }

    /// Cuts the hull at `pos` by the surface `s`: calls `wet(a, b, c, phase)` for every wetted
    /// (sub-)triangle, outward oriented, in earth coordinates (`phase` at `a` for uncut
    /// triangles), and `line(q)` for every point where the hull meets the surface (cut points
    /// and vertices lying on it).
    pub(super) fn cut_below_wave<L, W>(&self, pos: &FloatingPosition, s: &Surface, line: L, wet: W)
    where
        L: FnMut(&[f64; 3]),
        W: FnMut(&[f64; 3], &[f64; 3], &[f64; 3], Option<Phase>),
    {
        CUT_SCRATCH.with(|cell| {
            let mut verts = cell.borrow_mut();
            self.wave_vertices(pos, s, &mut verts, None);
            cut_triangles(self.triangle_indices(), &verts, s, line, wet);
        });
    }
}

/// The cut of triangles `tris` whose vertices are `verts` (see [`PreparedHull::cut_below_wave`]).
pub(super) fn cut_triangles<L, W>(
    tris: &[[u32; 3]],
    verts: &[WaveVertex],
    s: &Surface,
    mut line: L,
    mut wet: W,
) where
    L: FnMut(&[f64; 3]),
    W: FnMut(&[f64; 3], &[f64; 3], &[f64; 3], Option<Phase>),
{
    for t in tris {
        let v = [
            verts[t[0] as usize],
            verts[t[1] as usize],
            verts[t[2] as usize],
        ];
        let p = [v[0].p, v[1].p, v[2].p];
        let h = [v[0].h, v[1].h, v[2].h];
        let w = [h[0] < 0.0, h[1] < 0.0, h[2] < 0.0];
        match w.iter().filter(|w| **w).count() {
            0 => {
                for (q, hq) in p.iter().zip(&h) {
                    if *hq == 0.0 {
                        line(q);
                    }
                }
            }
            3 => wet(
                &p[0],
                &p[1],
                &p[2],
                Some(Phase {
                    x_m: p[0][0],
                    sin_cos: v[0].sin_cos,
                }),
            ),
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
                wet(&poly[0], &poly[1], &poly[2], None);
                if n == 4 {
                    wet(&poly[0], &poly[2], &poly[3], None);
                }
            }
        }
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
        for size in [0.5, 3.0, 5.0, 20.0] {
            let (a, b, c) = (
                [-40.0, 0.0, 0.0],
                [-40.0 + size, 1.0, 0.0],
                [-40.0, 2.0, -1.0],
            );
            let pts = rule7_points(&a, &b, &c);
            let xs = pts.map(|p| p[0]);
            let z = s.zeta_rule7(&xs, [a[0], b[0], c[0]], None);
            let (sn, cs) = (s.k * (a[0] - s.x_c)).sin_cos();
            let phase = Phase {
                x_m: a[0],
                sin_cos: [sn, cs],
            };
            let zp = s.zeta_rule7(&xs, [a[0], b[0], c[0]], Some(phase));
            for (zi, x) in zp.iter().zip(&xs) {
                assert!(
                    (zi - s.zeta(*x)).abs() < 5e-9,
                    "size {size} from a corner: {zi}"
                );
            }
            for (zi, x) in z.iter().zip(&xs) {
                assert!((zi - s.zeta(*x)).abs() < 5e-9, "size {size}: {zi}");
            }
        }
    }
}
