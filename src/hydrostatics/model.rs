//! The hull as the hydrostatic engine sees it: the prepared mesh with its principal
//! dimensions, and the calculations that need the mesh itself (midship section).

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
}

impl HullModel {
    /// Prepares `mesh` about the reference point (Lpp/2, 0, 0).
    pub fn new(mesh: &Mesh, lpp_m: f64, breadth_m: f64, depth_m: f64) -> Self {
        let reference = Point3::new(0.5 * lpp_m, 0.0, 0.0);
        let b = mesh.bounds().expect("validated mesh has vertices");
        Self {
            prepared: PreparedHull::new(mesh, reference),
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

    /// Area of the immersed part of the transverse section at body `x_m` (Green's theorem on
    /// the section contour, clipped exactly at the water plane).
    pub fn section_area_m2(&self, x_m: f64, pos: &FloatingPosition) -> f64 {
        let pl = pos.placement(self.reference());
        let n = pl.earth_axis_in_body(2);
        let xs = x_m - self.reference().x;
        // Height above water of a body point (relative coordinates), linear in (y, z).
        let h = |p: [f64; 3]| n.x * p[0] + n.y * p[1] + n.z * p[2] - pos.depth_m;
        let mut area = 0.0;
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
            let pz = -dy * outward;
            // Field (0, h/n_z): divergence 1 in (y, z), zero on the waterline.
            area += 0.5 * (hp + hq) / n.z * pz;
        }
        area
    }
}

impl PreparedHull {
    /// The relative corner coordinates, 9 per triangle.
    pub fn corners(&self) -> &[[f64; 9]] {
        self.corners_slice()
    }
}
