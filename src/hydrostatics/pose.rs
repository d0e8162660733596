//! Floating position of the ship: heel, trim and depth of the reference point, and the
//! rigid transform from the ship frame to the earth frame (conventions in the crate docs).

use nalgebra::{Matrix3, Point3, Vector3};

/// Where the ship floats. The reference point `(x_ref, 0, 0)` (keel at Lpp/2) lies
/// `depth_m` below the still-water surface along the earth vertical.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FloatingPosition {
    pub heel_rad: f64,
    pub trim_rad: f64,
    pub depth_m: f64,
}

/// Body → earth transform of a [`FloatingPosition`]: `E = R·(p − p_ref) − depth·Ẑ`,
/// `R = R_y(θ)·R_x(φ)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Placement {
    pub rotation: Matrix3<f64>,
    pub reference: Point3<f64>,
    pub depth_m: f64,
}

impl FloatingPosition {
    pub fn upright(depth_m: f64) -> Self {
        Self {
            heel_rad: 0.0,
            trim_rad: 0.0,
            depth_m,
        }
    }

    /// The body → earth rotation `R_y(θ)·R_x(φ)`.
    pub fn rotation(&self) -> Matrix3<f64> {
        let (sp, cp) = self.heel_rad.sin_cos();
        let (st, ct) = self.trim_rad.sin_cos();
        let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, cp, -sp, 0.0, sp, cp);
        let ry = Matrix3::new(ct, 0.0, st, 0.0, 1.0, 0.0, -st, 0.0, ct);
        ry * rx
    }

    pub fn placement(&self, reference: Point3<f64>) -> Placement {
        Placement {
            rotation: self.rotation(),
            reference,
            depth_m: self.depth_m,
        }
    }

    /// Position for a draft at the reference station and a trim in metres over `lpp_m`
    /// (upright): θ = atan(trim/Lpp), depth = T·cos θ.
    pub(crate) fn from_draft(draft_m: f64, trim_m: f64, lpp_m: f64) -> Self {
        let trim_rad = (trim_m / lpp_m).atan();
        Self {
            heel_rad: 0.0,
            trim_rad,
            depth_m: draft_m * trim_rad.cos(),
        }
    }
}

impl Placement {
    pub fn to_earth(&self, p: &Point3<f64>) -> Point3<f64> {
        let v = self.rotation * (p - self.reference);
        Point3::new(v.x, v.y, v.z - self.depth_m)
    }

    pub fn to_body(&self, e: &Point3<f64>) -> Point3<f64> {
        let v = Vector3::new(e.x, e.y, e.z + self.depth_m);
        self.reference + self.rotation.transpose() * v
    }

    /// Earth axis `k` (0 = X, 1 = Y, 2 = Z) expressed in the body frame.
    pub(crate) fn earth_axis_in_body(&self, k: usize) -> Vector3<f64> {
        self.rotation.row(k).transpose()
    }

    /// Height above the water of the waterplane's crossing with the centreline vertical at
    /// body `x`: returns the body z of the waterline there (the draft at `x`).
    pub(crate) fn draft_at(&self, x_m: f64) -> f64 {
        let n = self.earth_axis_in_body(2);
        (self.depth_m - n.x * (x_m - self.reference.x)) / n.z
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotation_is_orthonormal_and_round_trips() {
        let pos = FloatingPosition {
            heel_rad: 0.7,
            trim_rad: -0.05,
            depth_m: 4.0,
        };
        let r = pos.rotation();
        assert!((r.transpose() * r - Matrix3::identity()).norm() < 1e-14);
        assert!((r.determinant() - 1.0).abs() < 1e-14);
        let pl = pos.placement(Point3::new(50.0, 0.0, 0.0));
        let p = Point3::new(12.0, -3.0, 7.5);
        assert!((pl.to_body(&pl.to_earth(&p)) - p).norm() < 1e-12);
    }

    #[test]
    fn positive_heel_puts_starboard_down_and_positive_trim_bow_down() {
        let pl = FloatingPosition {
            heel_rad: 0.1,
            trim_rad: 0.0,
            depth_m: 0.0,
        }
        .placement(Point3::origin());
        assert!(
            pl.to_earth(&Point3::new(0.0, -5.0, 0.0)).z < 0.0,
            "starboard (y<0) goes down"
        );
        let pl = FloatingPosition {
            heel_rad: 0.0,
            trim_rad: 0.1,
            depth_m: 0.0,
        }
        .placement(Point3::origin());
        assert!(
            pl.to_earth(&Point3::new(50.0, 0.0, 0.0)).z < 0.0,
            "bow goes down"
        );
    }

    #[test]
    fn draft_and_trim_round_trip() {
        let pos = FloatingPosition::from_draft(5.0, 1.0, 100.0);
        let pl = pos.placement(Point3::new(50.0, 0.0, 0.0));
        assert!((pl.draft_at(50.0) - 5.0).abs() < 1e-12);
        assert!((pl.draft_at(100.0) - pl.draft_at(0.0) - 1.0).abs() < 1e-12);
    }
}
