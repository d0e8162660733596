//! A bounding-volume hierarchy over a prepared hull's triangles, for the exact integrals of
//! [`super::integrals`] at a cost that follows the waterline rather than the whole mesh.
//!
//! Every integral the clipper sums over a wholly wet triangle is a polynomial in the earth
//! coordinates of its corners, and the earth coordinates are E = R·v − d·Ẑ of the body
//! coordinates v (relative to the reference point). Expanding, each sum over a set of wholly
//! wet triangles is a fixed contraction of R's rows and d with three body-frame sums of the set
//! (n the un-normalised body normal (b − a)×(c − a), S = a + b + c,
//! M = Σ vᵢvᵢᵀ + S Sᵀ, the matrix of ∫ uv dA = A/12·M):
//!
//! * Σ n, Σ n⊗S, Σ n⊗M (3 + 9 + 18 numbers), and Σ |n| for the wetted surface.
//!
//! A node stores those sums of its triangles. A node wholly below the plane (its box's
//! highest earth Z below zero) adds its sums in O(1); one wholly above adds nothing; only the
//! leaves the plane may cut are clipped triangle by triangle, exactly as the exhaustive pass
//! does. The node sums are added up in body coordinates and turned into earth-frame integrals
//! once per call (`contract`), which is exact algebra, so the result equals the exhaustive
//! pass up to round-off.

use super::integrals::{clip_triangle, earth_of, Accumulator};
use super::pose::FloatingPosition;

/// Triangles per leaf.
const LEAF_TRIANGLES: usize = 4;

/// Weights of the centroid extents when choosing the split axis: the earth Z of a body point
/// depends on its x only through sin θ (trims are small), on y and z through the heel, so a
/// node long in x but thin in y and z is classified as well as a short one.
const SPLIT_WEIGHT: [f64; 3] = [0.05, 1.0, 1.0];

/// Σ|n|, Σn (1..4), Σ n_a S_b at 4 + 3a + b, Σ n_a M_ij at 13 + 6a + k with
/// k over (00, 11, 22, 01, 02, 12).
const SUMS: usize = 31;
type Sums = [f64; SUMS];

/// Index pairs of the six distinct entries of the symmetric M.
const PAIRS: [(usize, usize); 6] = [(0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)];

#[derive(Debug, Clone, Copy)]
struct Node {
    /// Box of the node's corners, body coordinates relative to the reference point.
    lo: [f64; 3],
    hi: [f64; 3],
    /// Leaf: its first triangle in [`Bvh::corners`] and `count` > 0. Interior: `first` is
    /// the left child, `first + 1` the right one, and `count` = 0.
    first: u32,
    count: u32,
}

/// The hierarchy: nodes (root first), their moment sums, and the triangles' corners in leaf
/// order.
#[derive(Debug, Clone)]
pub(super) struct Bvh {
    nodes: Vec<Node>,
    sums: Vec<Sums>,
    corners: Vec<[f64; 9]>,
    /// Largest |coordinate| of any corner, m: the scale of the classification margin.
    radius_m: f64,
}

/// The moment sums of one triangle with body corners `c` (relative coordinates).
fn triangle_sums(c: &[f64; 9]) -> Sums {
    let v = [[c[0], c[1], c[2]], [c[3], c[4], c[5]], [c[6], c[7], c[8]]];
    let u = [v[1][0] - v[0][0], v[1][1] - v[0][1], v[1][2] - v[0][2]];
    let w = [v[2][0] - v[0][0], v[2][1] - v[0][1], v[2][2] - v[0][2]];
    let n = [
        u[1] * w[2] - u[2] * w[1],
        u[2] * w[0] - u[0] * w[2],
        u[0] * w[1] - u[1] * w[0],
    ];
    let s = [
        v[0][0] + v[1][0] + v[2][0],
        v[0][1] + v[1][1] + v[2][1],
        v[0][2] + v[1][2] + v[2][2],
    ];
    let m =
        PAIRS.map(|(i, j)| v[0][i] * v[0][j] + v[1][i] * v[1][j] + v[2][i] * v[2][j] + s[i] * s[j]);
    let mut out = [0.0; SUMS];
    out[0] = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    for a in 0..3 {
        out[1 + a] = n[a];
        for b in 0..3 {
            out[4 + 3 * a + b] = n[a] * s[b];
        }
        for k in 0..6 {
            out[13 + 6 * a + k] = n[a] * m[k];
        }
    }
    out
}

#[inline]
fn add_sums(into: &mut Sums, s: &Sums) {
    for (a, b) in into.iter_mut().zip(s) {
        *a += *b;
    }
}

impl Bvh {
    /// Builds the hierarchy over `corners` (9 relative coordinates per triangle): median
    /// splits along the longest axis of the triangles' centroids (weighted by
    /// [`SPLIT_WEIGHT`]), ties broken by index, so
    /// the tree depends on the mesh alone.
    pub(super) fn new(corners: &[[f64; 9]]) -> Self {
        let mut order: Vec<u32> = (0..corners.len() as u32).collect();
        let centroid = |i: u32| {
            let c = &corners[i as usize];
            [
                (c[0] + c[3] + c[6]) / 3.0,
                (c[1] + c[4] + c[7]) / 3.0,
                (c[2] + c[5] + c[8]) / 3.0,
            ]
        };
        let centroids: Vec<[f64; 3]> = order.iter().map(|&i| centroid(i)).collect();
        let mut bvh = Bvh {
            nodes: vec![],
            sums: vec![],
            corners: Vec::with_capacity(corners.len()),
            radius_m: corners
                .iter()
                .flat_map(|c| c.iter())
                .fold(0.0f64, |r, x| r.max(x.abs())),
        };
        if corners.is_empty() {
            return bvh;
        }
        // Split pass: nodes in breadth-first-like order with children adjacent.
        bvh.nodes.push(Node {
            lo: [0.0; 3],
            hi: [0.0; 3],
            first: 0,
            count: 0,
        });
        let mut ranges = vec![(0usize, corners.len())];
        let mut i = 0;
        while i < ranges.len() {
            let (start, end) = ranges[i];
            if end - start > LEAF_TRIANGLES {
                let slice = &mut order[start..end];
                let mut lo = [f64::INFINITY; 3];
                let mut hi = [f64::NEG_INFINITY; 3];
                for &t in slice.iter() {
                    let c = centroids[t as usize];
                    for k in 0..3 {
                        lo[k] = lo[k].min(c[k]);
                        hi[k] = hi[k].max(c[k]);
                    }
                }
                let axis = (0..3)
                    .max_by(|&a, &b| {
                        let w = |k: usize| SPLIT_WEIGHT[k] * (hi[k] - lo[k]);
                        w(a).total_cmp(&w(b))
                    })
                    .expect("three axes");
                slice.sort_by(|&a, &b| {
                    centroids[a as usize][axis]
                        .total_cmp(&centroids[b as usize][axis])
                        .then(a.cmp(&b))
                });
                let mid = start + (end - start) / 2;
                bvh.nodes[i].first = ranges.len() as u32;
                ranges.push((start, mid));
                ranges.push((mid, end));
                bvh.nodes.push(bvh.nodes[i]);
                bvh.nodes.push(bvh.nodes[i]);
            } else {
                bvh.nodes[i].first = start as u32;
                bvh.nodes[i].count = (end - start) as u32;
            }
            i += 1;
        }
        bvh.corners = order.iter().map(|&t| corners[t as usize]).collect();
        bvh.sums = vec![[0.0; SUMS]; bvh.nodes.len()];
        // Children come after their parent: fill boxes and sums from the last node back.
        for i in (0..bvh.nodes.len()).rev() {
            let node = bvh.nodes[i];
            let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
            let mut sums = [0.0; SUMS];
            if node.count > 0 {
                let (f, n) = (node.first as usize, node.count as usize);
                for c in &bvh.corners[f..f + n] {
                    add_sums(&mut sums, &triangle_sums(c));
                    for p in c.chunks_exact(3) {
                        for k in 0..3 {
                            lo[k] = lo[k].min(p[k]);
                            hi[k] = hi[k].max(p[k]);
                        }
                    }
                }
            } else {
                for child in [node.first as usize, node.first as usize + 1] {
                    add_sums(&mut sums, &bvh.sums[child]);
                    for k in 0..3 {
                        lo[k] = lo[k].min(bvh.nodes[child].lo[k]);
                        hi[k] = hi[k].max(bvh.nodes[child].hi[k]);
                    }
                }
            }
            bvh.nodes[i].lo = lo;
            bvh.nodes[i].hi = hi;
            bvh.sums[i] = sums;
        }
        bvh
    }

    /// The sums of the triangles below the still-water plane of `pos`: the wholly wet nodes'
    /// body-frame sums, contracted once, plus every triangle of a leaf the plane may cut,
    /// clipped as the exhaustive pass clips it.
    pub(super) fn accumulate(&self, pos: &FloatingPosition) -> Accumulator {
        let r = pos.rotation();
        let d = pos.depth_m;
        let mut acc = Accumulator::default();
        if self.nodes.is_empty() {
            return acc;
        }
        let r2 = [r[(2, 0)], r[(2, 1)], r[(2, 2)]];
        let a2 = r2.map(f64::abs);
        // Far above the round-off of Z = R·v − d at a corner, so a node classified wet (dry)
        // has every corner's computed Z below (above) zero.
        let margin = 1e-9 * (self.radius_m + d.abs());
        let mut wet = [0.0; SUMS];
        let mut stack = [0u32; 64];
        let mut top = 1;
        while top > 0 {
            top -= 1;
            let i = stack[top] as usize;
            let node = &self.nodes[i];
            let mut mid = -d;
            let mut half = 0.0;
            for k in 0..3 {
                mid += r2[k] * 0.5 * (node.lo[k] + node.hi[k]);
                half += a2[k] * 0.5 * (node.hi[k] - node.lo[k]);
            }
            if mid + half < -margin {
                add_sums(&mut wet, &self.sums[i]);
            } else if mid - half > margin {
                continue;
            } else if node.count > 0 {
                let (f, n) = (node.first as usize, node.count as usize);
                for c in &self.corners[f..f + n] {
                    let p = [
                        earth_of(&r, d, &[c[0], c[1], c[2]]),
                        earth_of(&r, d, &[c[3], c[4], c[5]]),
                        earth_of(&r, d, &[c[6], c[7], c[8]]),
                    ];
                    clip_triangle(&mut acc, &p);
                }
            } else {
                stack[top] = node.first;
                stack[top + 1] = node.first + 1;
                top += 2;
            }
        }
        acc.add_contracted(&contract(&r, d, &wet));
        acc
    }
}

/// The earth-frame sums (in the [`Accumulator`]'s units) of triangles whose body-frame sums
/// are `s`, for the pose with rotation `r` and depth `d`. With E = R·v − d·Ẑ, r_k the rows of
/// R, P = Σ n⊗S and Tq(u, w) = Σ_a r₂ₐ uᵀ(Σ n_a M)w:
/// N_Z = r₂·Σn; Σ N_Z S_X = r₂ᵀP r₀; Σ N_Z S_Z = r₂ᵀP r₂ − 3d r₂·Σn;
/// Σ N_Z (XX) = Tq(r₀, r₀); Σ N_Z (XZ) = Tq(r₀, r₂) − 4d r₂ᵀP r₀;
/// Σ N_Z (ZZ) = Tq(r₂, r₂) − 8d r₂ᵀP r₂ + 12d² r₂·Σn; and so on for Y.
fn contract(r: &nalgebra::Matrix3<f64>, d: f64, s: &Sums) -> Contracted {
    let row = |k: usize| [r[(k, 0)], r[(k, 1)], r[(k, 2)]];
    let (r0, r1, r2) = (row(0), row(1), row(2));
    let pn = |u: &[f64; 3]| -> f64 {
        let mut t = 0.0;
        for a in 0..3 {
            for b in 0..3 {
                t += r2[a] * s[4 + 3 * a + b] * u[b];
            }
        }
        t
    };
    let tq = |u: &[f64; 3], w: &[f64; 3]| -> f64 {
        let mut t = 0.0;
        for a in 0..3 {
            let m = &s[13 + 6 * a..19 + 6 * a];
            let q = m[0] * u[0] * w[0]
                + m[1] * u[1] * w[1]
                + m[2] * u[2] * w[2]
                + m[3] * (u[0] * w[1] + u[1] * w[0])
                + m[4] * (u[0] * w[2] + u[2] * w[0])
                + m[5] * (u[1] * w[2] + u[2] * w[1]);
            t += r2[a] * q;
        }
        t
    };
    let nz = r2[0] * s[1] + r2[1] * s[2] + r2[2] * s[3];
    let (px, py, pz) = (pn(&r0), pn(&r1), pn(&r2));
    Contracted {
        vol: pz - 3.0 * d * nz,
        mx: tq(&r0, &r2) - 4.0 * d * px,
        my: tq(&r1, &r2) - 4.0 * d * py,
        mz: tq(&r2, &r2) - 8.0 * d * pz + 12.0 * d * d * nz,
        aw: nz,
        ax: px,
        ay: py,
        axx: tq(&r0, &r0),
        ayy: tq(&r1, &r1),
        axy: tq(&r0, &r1),
        wetted: s[0],
    }
}

/// Earth-frame sums of wholly wet triangles, in the [`Accumulator`]'s units.
pub(super) struct Contracted {
    pub vol: f64,
    pub mx: f64,
    pub my: f64,
    pub mz: f64,
    pub aw: f64,
    pub ax: f64,
    pub ay: f64,
    pub axx: f64,
    pub ayy: f64,
    pub axy: f64,
    pub wetted: f64,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::primitives::box_mesh;
    use crate::hydrostatics::integrals::PreparedHull;
    use nalgebra::Point3;

    /// Leaves hold every triangle once, and a node's box holds its children's.
    #[test]
    fn the_tree_covers_every_triangle_once() {
        let mesh = box_mesh(30.0, 8.0, 5.0, 9, 4, 3);
        let hull = PreparedHull::new(&mesh, Point3::new(15.0, 0.0, 0.0));
        let bvh = Bvh::new(hull.corners_slice());
        let mut seen = 0;
        for n in &bvh.nodes {
            if n.count > 0 {
                seen += n.count as usize;
                assert!(n.count as usize <= LEAF_TRIANGLES);
            } else {
                for c in [n.first as usize, n.first as usize + 1] {
                    let ch = &bvh.nodes[c];
                    assert!((0..3).all(|k| n.lo[k] <= ch.lo[k] && ch.hi[k] <= n.hi[k]));
                }
            }
        }
        assert_eq!(seen, mesh.triangle_count());
        let mut sorted: Vec<_> = bvh.corners.iter().map(|c| c.map(f64::to_bits)).collect();
        let mut orig: Vec<_> = hull
            .corners_slice()
            .iter()
            .map(|c| c.map(f64::to_bits))
            .collect();
        sorted.sort();
        orig.sort();
        assert_eq!(sorted, orig);
    }

    /// Box L × B × D, origin at the keel amidships, upright at draft T: every wet triangle
    /// is a whole node or clipped, and the closed-form integrals come out: V = LBT,
    /// ∫Z dV = −LBT²/2, A_W = LB, I_T = LB³/12, I_L = L³B/12, wetted LB + 2(L + B)T.
    #[test]
    fn upright_box_is_exact() {
        let (l, b, d, t) = (30.0, 8.0, 5.0, 2.3);
        let mesh = box_mesh(l, b, d, 12, 6, 5);
        let hull = PreparedHull::new(&mesh, Point3::new(l / 2.0, 0.0, 0.0));
        let i = hull.integrate(&FloatingPosition::upright(t));
        let close = |a: f64, e: f64| (a - e).abs() <= 1e-12 * e.abs().max(1.0);
        assert!(close(i.volume_m3, l * b * t), "{}", i.volume_m3);
        assert!(close(i.volume_moment[2], -l * b * t * t / 2.0));
        assert!(i.volume_moment[0].abs() < 1e-10 && i.volume_moment[1].abs() < 1e-10);
        assert!(close(i.waterplane_area_m2, l * b));
        assert!(close(i.transverse_inertia_m4(), l * b.powi(3) / 12.0));
        assert!(close(i.longitudinal_inertia_m4(), l.powi(3) * b / 12.0));
        assert!(close(i.wetted_surface_m2, l * b + 2.0 * (l + b) * t));
        assert_eq!(i.waterline_extent, [-l / 2.0, l / 2.0, -b / 2.0, b / 2.0]);
    }

    /// Wholly submerged and wholly dry: no clipping at all, the root's sums alone.
    #[test]
    fn deep_and_dry_poses_need_no_clipping() {
        let (l, b, d) = (30.0, 8.0, 5.0);
        let mesh = box_mesh(l, b, d, 6, 3, 3);
        let hull = PreparedHull::new(&mesh, Point3::new(l / 2.0, 0.0, 0.0));
        let deep = FloatingPosition {
            heel_rad: 0.4,
            trim_rad: 0.05,
            depth_m: 40.0,
        };
        let i = hull.integrate(&deep);
        assert!((i.volume_m3 - l * b * d).abs() < 1e-9 * l * b * d);
        assert!(i.waterplane_area_m2.abs() < 1e-9);
        assert!(i.waterline_extent.iter().all(|x| x.is_nan()));
        let dry = hull.integrate(&FloatingPosition::upright(-1.0));
        assert_eq!(dry.volume_m3, 0.0);
        assert_eq!(dry.wetted_surface_m2, 0.0);
    }
}
