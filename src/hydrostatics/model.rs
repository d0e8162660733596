//! The hull as the hydrostatic engine sees it: the prepared mesh with its principal
//! dimensions, and the calculations that need the mesh itself (transverse sections).

use super::integrals::PreparedHull;
use super::pose::FloatingPosition;
use crate::geometry::Mesh;
use nalgebra::Point3;

/// A validated closed hull ready for repeated hydrostatic evaluation.
#[derive(Debug, Clone)]
pub struct HullModel {
    pub prepared: PreparedHull,
    pub lpp_m: f64,
    pub breadth_m: f64,
    pub depth_m: f64,
    /// Lowest and highest z of the mesh, ship frame.
    pub z_range_m: (f64, f64),
    /// Enclosed volume of the closed mesh, m³.
    pub capacity_m3: f64,
    /// The top of the hull (highest point of its transverse section) along its length,
    /// `[x from AP, z above the baseline]`, x increasing: at the perpendiculars and at [`DECK_PROFILE_STATIONS`] equal stations over the hull's length.
    /// An upright waterline may not rise above it (the deck under water).
    pub deck_profile_m: Vec<[f64; 2]>,
    /// Diagonal of the hull's cross-section box, √(y extent² + z extent²), m: the most a
    /// section can extend vertically at any heel.
    pub section_diagonal_m: f64,
}

/// Stations of [`HullModel::deck_profile_m`] over the hull's length (besides the
/// perpendiculars): enough to find a dip of the sheer, few enough to cost little.
pub(crate) const DECK_PROFILE_STATIONS: usize = 64;

/// The immersed part of a transverse section at body `x_m` (calm water plane).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SectionCut {
    pub x_m: f64,
    /// Immersed area, as [`HullModel::section_area_m2`].
    pub area_m2: f64,
    /// Distance, in the section plane, between the extreme points where the section contour
    /// crosses the water plane; 0 if it does not cross it.
    pub waterline_breadth_m: f64,
    /// Depth below the water surface (along the earth vertical) of the deepest immersed
    /// point of the section; 0 if nothing is immersed.
    pub draft_m: f64,
}

/// One piece of the section contour below the water, from the triangle that straddles the
/// section plane, clipped at the water plane. Relative (y, z) coordinates.
struct ImmersedSegment {
    p: [f64; 2],
    q: [f64; 2],
    /// Heights above the water of `p` and `q` (≤ 0; exactly 0 where clipped).
    hp: f64,
    hq: f64,
    /// Whether `p` / `q` lies on the water plane (clipped there, or a vertex exactly on it).
    p_on_water: bool,
    q_on_water: bool,
    /// ±1: sign making (dz, −dy)·outward the outward perpendicular of the segment.
    outward: f64,
}

impl HullModel {
    /// Prepares `mesh` about the reference point (Lpp/2, 0, 0).
    pub fn new(mesh: &Mesh, lpp_m: f64, breadth_m: f64, depth_m: f64) -> Self {
        let reference = Point3::new(0.5 * lpp_m, 0.0, 0.0);
        let b = mesh.bounds().expect("validated mesh has vertices");
        let prepared = PreparedHull::new(mesh, reference);
        // The section just inside the hull when a perpendicular lies at (or beyond) its end.
        let inside = 1e-6 * (b.max.x - b.min.x);
        let top = |x: f64| {
            let x = x.clamp(b.min.x + inside, b.max.x - inside);
            section_top(&prepared, x - reference.x).unwrap_or(depth_m)
        };
        let mut deck_profile_m: Vec<[f64; 2]> = (0..=DECK_PROFILE_STATIONS)
            .map(|k| b.min.x + (b.max.x - b.min.x) * k as f64 / DECK_PROFILE_STATIONS as f64)
            .chain([0.0, lpp_m])
            .filter(|x| (b.min.x..=b.max.x).contains(x))
            .map(|x| [x, top(x)])
            .collect();
        deck_profile_m.sort_by(|a, b| a[0].total_cmp(&b[0]));
        Self {
            deck_profile_m,
            section_diagonal_m: (b.max.y - b.min.y).hypot(b.max.z - b.min.z),
            prepared,
            lpp_m,
            breadth_m,
            depth_m,
            z_range_m: (b.min.z, b.max.z),
            capacity_m3: mesh.signed_volume(),
        }
    }

    pub fn reference(&self) -> Point3<f64> {
        self.prepared.reference
    }

    /// Calls `f` for every immersed piece of the section contour at body `x_m`: the
    /// triangles straddling x = const cut to segments, each clipped at h = 0.
    fn for_each_immersed_segment(
        &self,
        x_m: f64,
        pos: &FloatingPosition,
        mut f: impl FnMut(ImmersedSegment),
    ) {
        let pl = pos.placement(self.reference());
        let n = pl.earth_axis_in_body(2);
        let xs = x_m - self.reference().x;
        // Height above water of a body point (relative coordinates), linear in (y, z).
        let h = |p: [f64; 3]| n.x * p[0] + n.y * p[1] + n.z * p[2] - pos.depth_m;
        for c in self.prepared.corners() {
            let v = [[c[0], c[1], c[2]], [c[3], c[4], c[5]], [c[6], c[7], c[8]]];
            let front = [v[0][0] >= xs, v[1][0] >= xs, v[2][0] >= xs];
            let nf = front.iter().filter(|f| **f).count();
            if nf == 0 || nf == 3 {
                continue;
            }
            let mut pts = Vec::with_capacity(2);
            for k in 0..3 {
                let (a, b) = (v[k], v[(k + 1) % 3]);
                if front[k] != front[(k + 1) % 3] {
                    let t = (xs - a[0]) / (b[0] - a[0]);
                    pts.push([xs, a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])]);
                }
            }
            // Outward direction of the contour: the triangle normal's (y, z) part.
            let e1 = [v[1][1] - v[0][1], v[1][2] - v[0][2], v[1][0] - v[0][0]];
            let e2 = [v[2][1] - v[0][1], v[2][2] - v[0][2], v[2][0] - v[0][0]];
            let ny = e1[1] * e2[2] - e1[2] * e2[1];
            let nz = e1[2] * e2[0] - e1[0] * e2[2];
            let (mut p, mut q) = (pts[0], pts[1]);
            let (mut hp, mut hq) = (h(p), h(q));
            if hp >= 0.0 && hq >= 0.0 {
                continue;
            }
            let (p_on_water, q_on_water) = (hp >= 0.0, hq >= 0.0);
            if hp >= 0.0 || hq >= 0.0 {
                let t = hp / (hp - hq);
                let m = [xs, p[1] + t * (q[1] - p[1]), p[2] + t * (q[2] - p[2])];
                if hp >= 0.0 {
                    p = m;
                    hp = 0.0;
                } else {
                    q = m;
                    hq = 0.0;
                }
            }
            let (dy, dz) = (q[1] - p[1], q[2] - p[2]);
            // Outward perpendicular of the segment: ±(dz, −dy), signed by the triangle normal.
            let outward = if dz * ny - dy * nz < 0.0 { -1.0 } else { 1.0 };
            f(ImmersedSegment {
                p: [p[1], p[2]],
                q: [q[1], q[2]],
                hp,
                hq,
                p_on_water,
                q_on_water,
                outward,
            });
        }
    }

    /// Area of the immersed part of the transverse section at body `x_m` (Green's theorem on
    /// the section contour, clipped exactly at the water plane).
    pub(crate) fn section_area_m2(&self, x_m: f64, pos: &FloatingPosition) -> f64 {
        self.section_cut(x_m, pos).area_m2
    }

    /// Immersed area, waterline breadth and draft of the transverse section at body `x_m`
    /// in calm water (the section of the strip theory, `dynamics::radiation`).
    pub(crate) fn section_cut(&self, x_m: f64, pos: &FloatingPosition) -> SectionCut {
        let n = pos.placement(self.reference()).earth_axis_in_body(2);
        // Unit direction of the waterline within the section plane, ⟂ (n_y, n_z).
        let norm = n.y.hypot(n.z);
        let dir = [n.z / norm, -n.y / norm];
        let (mut area, mut depth) = (0.0, 0.0_f64);
        let (mut s_min, mut s_max) = (f64::INFINITY, f64::NEG_INFINITY);
        self.for_each_immersed_segment(x_m, pos, |s| {
            // Field (0, h/n_z): divergence 1 in (y, z), zero on the waterline.
            let pz = -(s.q[0] - s.p[0]) * s.outward;
            area += 0.5 * (s.hp + s.hq) / n.z * pz;
            depth = depth.max(-s.hp).max(-s.hq);
            for (on, pt) in [(s.p_on_water, s.p), (s.q_on_water, s.q)] {
                if on {
                    let along = dir[0] * pt[0] + dir[1] * pt[1];
                    s_min = s_min.min(along);
                    s_max = s_max.max(along);
                }
            }
        });
        SectionCut {
            x_m,
            area_m2: area,
            waterline_breadth_m: if s_max >= s_min { s_max - s_min } else { 0.0 },
            draft_m: depth,
        }
    }
}

/// Highest z (relative to the reference point, which lies on the baseline) of the hull's
/// transverse section at relative x `xs`; `None` when no triangle crosses it.
fn section_top(hull: &PreparedHull, xs: f64) -> Option<f64> {
    let mut top: Option<f64> = None;
    for c in hull.corners() {
        let v = [[c[0], c[2]], [c[3], c[5]], [c[6], c[8]]];
        for k in 0..3 {
            let (a, b) = (v[k], v[(k + 1) % 3]);
            if (a[0] >= xs) != (b[0] >= xs) {
                let z = a[1] + (xs - a[0]) / (b[0] - a[0]) * (b[1] - a[1]);
                top = Some(top.map_or(z, |t: f64| t.max(z)));
            }
        }
    }
    top
}

impl PreparedHull {
    /// The relative corner coordinates, 9 per triangle.
    pub fn corners(&self) -> &[[f64; 9]] {
        self.corners_slice()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::primitives::{box_mesh, horizontal_cylinder};

    /// Upright box L × B × D at draft T: the section is the rectangle B × T exactly.
    #[test]
    fn box_section_cut_is_exact() {
        let (l, b, d, t) = (60.0, 12.0, 8.0, 3.7);
        let hull = HullModel::new(&box_mesh(l, b, d, 7, 5, 4), l, b, d);
        let pos = FloatingPosition::upright(t);
        for x in [0.3, 17.0, 30.0, 59.1] {
            let c = hull.section_cut(x, &pos);
            assert_eq!(c.x_m, x);
            assert!((c.area_m2 - b * t).abs() < 1e-10, "area {}", c.area_m2);
            assert!((c.waterline_breadth_m - b).abs() < 1e-10);
            assert!((c.draft_m - t).abs() < 1e-10);
            assert_eq!(c.area_m2, hull.section_area_m2(x, &pos));
        }
        // Waterline exactly on a mesh vertex row (z = D/2 with nz = 4).
        let c = hull.section_cut(10.0, &FloatingPosition::upright(4.0));
        assert!((c.waterline_breadth_m - b).abs() < 1e-12 && (c.draft_m - 4.0).abs() < 1e-12);
        // Outside the hull, and above the water: nothing.
        let c = hull.section_cut(l + 1.0, &pos);
        assert_eq!(
            (c.area_m2, c.waterline_breadth_m, c.draft_m),
            (0.0, 0.0, 0.0)
        );
        let c = hull.section_cut(10.0, &FloatingPosition::upright(-1.0));
        assert_eq!(
            (c.area_m2, c.waterline_breadth_m, c.draft_m),
            (0.0, 0.0, 0.0)
        );
    }

    /// Heeled box whose waterline cuts both sides: breadth B/cos φ along the waterline,
    /// area B·d/cos φ, deepest point the starboard bilge at depth d + (B/2)·sin φ.
    #[test]
    fn heeled_box_section_cut_is_exact() {
        let (l, b, d, depth, phi) = (40.0, 10.0, 8.0, 4.0, 0.2_f64);
        let hull = HullModel::new(&box_mesh(l, b, d, 4, 3, 3), l, b, d);
        let pos = FloatingPosition {
            heel_rad: phi,
            trim_rad: 0.0,
            depth_m: depth,
        };
        let c = hull.section_cut(13.0, &pos);
        assert!((c.waterline_breadth_m - b / phi.cos()).abs() < 1e-10);
        assert!((c.area_m2 - b * depth / phi.cos()).abs() < 1e-10);
        assert!((c.draft_m - (depth + 0.5 * b * phi.sin())).abs() < 1e-10);
    }

    /// Half-immersed circular cylinder (regular n-gon, n a multiple of 4): breadth 2R and
    /// draft R exactly; area = (n/4)·R²·sin(2π/n) → πR²/2 with error O(1/n²).
    #[test]
    fn half_immersed_cylinder_section_converges_to_half_circle() {
        let (l, r) = (20.0, 3.0);
        let exact = std::f64::consts::PI * r * r / 2.0;
        let mut errors = Vec::new();
        for n in [16, 32, 64] {
            let hull = HullModel::new(&horizontal_cylinder(l, r, n, 5), l, 2.0 * r, 2.0 * r);
            let c = hull.section_cut(7.3, &FloatingPosition::upright(r));
            let polygon = 0.25 * n as f64 * r * r * (std::f64::consts::TAU / n as f64).sin();
            assert!((c.area_m2 - polygon).abs() < 1e-10, "n {n}: {}", c.area_m2);
            assert!((c.waterline_breadth_m - 2.0 * r).abs() < 1e-10);
            assert!((c.draft_m - r).abs() < 1e-10);
            errors.push((exact - c.area_m2) / exact);
        }
        assert!(errors[2] < 2e-3, "n = 64: relative error {}", errors[2]);
        for w in errors.windows(2) {
            let ratio = w[0] / w[1];
            assert!(
                (ratio - 4.0).abs() < 0.1,
                "second-order convergence, ratio {ratio}"
            );
        }
    }
}
