//! Lateral silhouette of closed meshes above a waterline: area and first moment of the union
//! of their projections onto the centreplane (x, z), clipped by a waterline plane that
//! contains the transverse axis, h = z − (z₀ + s·x) ≥ 0 (IS Code 2008 Part A 2.3.2: A and Z).
//!
//! Exact method (slab decomposition). The projection of a closed solid along y is the union
//! of the projections of its port-facing faces (n_y > 0): every line along +y that meets the
//! solid leaves it through one. Between consecutive vertex abscissae no triangle has a corner,
//! so the cut of each triangle at x is an interval whose ends are linear in x. Inside such a
//! slab the slab is split further where any two ends (or an end and h = 0) cross; inside each
//! piece the union of the intervals keeps its structure, so its length is linear in x and its
//! moment ∫h dh quadratic, and Simpson's rule on the union at the ends and middle of the piece
//! integrates both exactly. Overlapping projections are counted once.

use super::mesh::Mesh;

/// Union of the lateral projections above the waterline.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Silhouette {
    /// Projected area above the waterline, m².
    pub area_m2: f64,
    /// First moment of that area about the waterline, m³.
    pub moment_above_wl_m3: f64,
}

impl Silhouette {
    /// Height of the centroid above the waterline, m (0 for an empty silhouette).
    pub fn centroid_above_wl_m(&self) -> f64 {
        if self.area_m2 > 0.0 {
            self.moment_above_wl_m3 / self.area_m2
        } else {
            0.0
        }
    }
}

/// Waterline z = `z_at_x0_m` + `slope` · x (trim, no heel).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LateralWaterline {
    pub z_at_x0_m: f64,
    pub slope: f64,
}

/// A triangle's corners as (x, h), h above the waterline.
type Tri = [(f64, f64); 3];

/// Silhouette of the union of `meshes` (each closed, outward-oriented) above `wl`.
pub fn silhouette_above(meshes: &[&Mesh], wl: LateralWaterline) -> Silhouette {
    let mut tris: Vec<Tri> = Vec::new();
    for m in meshes {
        for t in 0..m.triangles.len() {
            if m.area_vector(t).y <= 0.0 {
                continue;
            }
            let c = m
                .corners(t)
                .map(|p| (p.x, p.z - wl.z_at_x0_m - wl.slope * p.x));
            if c.iter().any(|p| p.1 > 0.0) {
                tris.push(c);
            }
        }
    }
    let span = |t: &Tri| {
        let xs = t.map(|p| p.0);
        (xs[0].min(xs[1]).min(xs[2]), xs[0].max(xs[1]).max(xs[2]))
    };
    tris.sort_by(|a, b| span(a).0.total_cmp(&span(b).0));
    let mut xs: Vec<f64> = tris.iter().flat_map(|t| t.map(|p| p.0)).collect();
    xs.sort_by(f64::total_cmp);
    xs.dedup();
    let mut out = Silhouette {
        area_m2: 0.0,
        moment_above_wl_m3: 0.0,
    };
    let mut active: Vec<usize> = Vec::new();
    let mut next = 0;
    for w in xs.windows(2) {
        let (xa, xb) = (w[0], w[1]);
        while next < tris.len() && span(&tris[next]).0 <= xa {
            active.push(next);
            next += 1;
        }
        active.retain(|&i| span(&tris[i]).1 > xa);
        let lines: Vec<Line> = active
            .iter()
            .flat_map(|&i| cut_lines(&tris[i], xa, xb))
            .collect();
        let (a, m) = slab(&lines, xb - xa);
        out.area_m2 += a;
        out.moment_above_wl_m3 += m;
    }
    out
}

/// An interval end over a slab: h at its left (`a`) and right (`b`) side.
#[derive(Debug, Clone, Copy)]
struct Line {
    a: f64,
    b: f64,
}

impl Line {
    fn at(&self, t: f64) -> f64 {
        self.a + t * (self.b - self.a)
    }
}

/// The two ends of the cut of `t` over the slab [xa, xb] (no corner inside it), as lines.
fn cut_lines(t: &Tri, xa: f64, xb: f64) -> [Line; 2] {
    let xm = 0.5 * (xa + xb);
    let mut ends = [Line { a: 0.0, b: 0.0 }; 2];
    let mut n = 0;
    for k in 0..3 {
        let (p, q) = (t[k], t[(k + 1) % 3]);
        if (p.0 < xm) != (q.0 < xm) && n < 2 {
            let h = |x: f64| p.1 + (q.1 - p.1) * (x - p.0) / (q.0 - p.0);
            ends[n] = Line { a: h(xa), b: h(xb) };
            n += 1;
        }
    }
    ends
}

/// Area and moment of the union over one slab of width `dx`; `lines` come in pairs, one pair
/// per triangle.
fn slab(lines: &[Line], dx: f64) -> (f64, f64) {
    // Split where two ends (or an end and h = 0) change order: insertion sort by the right
    // side of the lines sorted by their left side swaps exactly the crossing pairs.
    let mut all: Vec<Line> = lines.to_vec();
    all.push(Line { a: 0.0, b: 0.0 });
    all.sort_by(|p, q| p.a.total_cmp(&q.a).then(p.b.total_cmp(&q.b)));
    let mut ts = vec![0.0, 1.0];
    for i in 1..all.len() {
        let mut j = i;
        while j > 0 && all[j - 1].b > all[j].b {
            let (p, q) = (all[j - 1], all[j]);
            let d = (p.a - q.a) - (p.b - q.b);
            let t = (p.a - q.a) / d;
            if t > 0.0 && t < 1.0 {
                ts.push(t);
            }
            all.swap(j - 1, j);
            j -= 1;
        }
    }
    ts.sort_by(f64::total_cmp);
    ts.dedup();
    let (mut area, mut moment) = (0.0, 0.0);
    let mut buf = Vec::with_capacity(lines.len() / 2);
    for w in ts.windows(2) {
        let (t0, t1) = (w[0], w[1]);
        let [f0, fm, f1] = [t0, 0.5 * (t0 + t1), t1].map(|t| union_at(lines, t, &mut buf));
        let width = (t1 - t0) * dx;
        area += width * (f0.0 + 4.0 * fm.0 + f1.0) / 6.0;
        moment += width * (f0.1 + 4.0 * fm.1 + f1.1) / 6.0;
    }
    (area, moment)
}

/// Length of the union of the intervals above h = 0 at slab position `t`, and ∫ h dh over it.
fn union_at(lines: &[Line], t: f64, buf: &mut Vec<(f64, f64)>) -> (f64, f64) {
    buf.clear();
    for pair in lines.chunks_exact(2) {
        let (u, v) = (pair[0].at(t), pair[1].at(t));
        let (lo, hi) = (u.min(v).max(0.0), u.max(v));
        if hi > lo {
            buf.push((lo, hi));
        }
    }
    buf.sort_by(|p, q| p.0.total_cmp(&q.0));
    let (mut len, mut mom) = (0.0, 0.0);
    let mut cur: Option<(f64, f64)> = None;
    let mut close = |(lo, hi): (f64, f64)| {
        len += hi - lo;
        mom += 0.5 * (hi * hi - lo * lo);
    };
    for &(lo, hi) in buf.iter() {
        cur = match cur {
            Some((clo, chi)) if lo <= chi => Some((clo, chi.max(hi))),
            Some(c) => {
                close(c);
                Some((lo, hi))
            }
            None => Some((lo, hi)),
        };
    }
    if let Some(c) = cur {
        close(c);
    }
    (len, mom)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::primitives::box_mesh;
    use nalgebra::{Point3, Vector3};

    fn level(z: f64) -> LateralWaterline {
        LateralWaterline {
            z_at_x0_m: z,
            slope: 0.0,
        }
    }

    fn cuboid(min: [f64; 3], max: [f64; 3]) -> Mesh {
        let mut m = box_mesh(max[0] - min[0], max[1] - min[1], max[2] - min[2], 5, 2, 3);
        let shift = Vector3::new(min[0], 0.5 * (min[1] + max[1]), min[2]);
        for v in &mut m.vertices {
            *v += shift;
        }
        m
    }

    #[test]
    fn a_box_gives_its_side_above_the_waterline() {
        let b = cuboid([0.0, -10.0, 0.0], [100.0, 10.0, 10.0]);
        let s = silhouette_above(&[&b], level(4.0));
        assert!((s.area_m2 - 600.0).abs() < 1e-9, "{s:?}");
        assert!((s.centroid_above_wl_m() - 3.0).abs() < 1e-12, "{s:?}");
        assert_eq!(silhouette_above(&[&b], level(11.0)).area_m2, 0.0);
    }

    #[test]
    fn overlapping_projections_count_once() {
        // A deckhouse x 10…30, z 8…20 sunk 2 m into a 100 × 10 m side, waterline at 4 m:
        // the union is the side 100 × 6 plus 20 × 10 above the deck.
        let hull = cuboid([0.0, -10.0, 0.0], [100.0, 10.0, 10.0]);
        let house = cuboid([10.0, -5.0, 8.0], [30.0, 5.0, 20.0]);
        let s = silhouette_above(&[&hull, &house], level(4.0));
        let a = 600.0 + 200.0;
        let m = 600.0 * 3.0 + 200.0 * 11.0;
        assert!((s.area_m2 - a).abs() < 1e-9, "{s:?}");
        assert!((s.moment_above_wl_m3 - m).abs() < 1e-9, "{s:?}");
    }

    #[test]
    fn a_trimmed_waterline_and_crossing_faces_integrate_exactly() {
        // Side 100 × 10, waterline 4 + 0.02 x: A = ∫(6 − 0.02x)dx = 500, moment
        // ∫(6 − 0.02x)²/2 dx = (6³ − 4³)/(3 · 0.02 · 2) = 1266.67 (as ship::windage's test).
        let hull = cuboid([0.0, -10.0, 0.0], [100.0, 10.0, 10.0]);
        let wl = LateralWaterline {
            z_at_x0_m: 4.0,
            slope: 0.02,
        };
        let s = silhouette_above(&[&hull], wl);
        assert!((s.area_m2 - 500.0).abs() < 1e-9, "{s:?}");
        assert!((s.moment_above_wl_m3 - 1266.0 - 2.0 / 3.0).abs() < 1e-9);
        // A box rotated 45° about y overlapping the side: its faces cross the side's edges
        // inside slabs; the union is the side plus the square's part outside it.
        let mut diamond = cuboid([-5.0, -1.0, -5.0], [5.0, 1.0, 5.0]);
        let r =
            nalgebra::Rotation3::from_axis_angle(&Vector3::y_axis(), 0.25 * std::f64::consts::PI);
        for v in &mut diamond.vertices {
            *v = Point3::new(50.0, 0.0, 10.0) + r * v.coords;
        }
        // The diamond (half-diagonal 5√2) centred on the deck edge: the half above z = 10
        // adds a triangle of area (5√2)² = 50, centroid (5√2)/3 above the deck.
        let s = silhouette_above(&[&hull, &diamond], level(4.0));
        let d = 5.0 * 2f64.sqrt();
        assert!((s.area_m2 - (600.0 + d * d)).abs() < 1e-9, "{s:?}");
        let m = 600.0 * 3.0 + d * d * (6.0 + d / 3.0);
        assert!((s.moment_above_wl_m3 - m).abs() < 1e-9, "{s:?}");
    }
}
