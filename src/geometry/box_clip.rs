//! A closed mesh cut to an axis-aligned box (six half-space cuts), e.g. a tank given as a
//! box in the ship frame, bounded by the hull.

use nalgebra::{Point3, Vector3};
use serde::Serialize;

use super::clip::{clip_half_space, ClipError, HalfSpace};
use super::mesh::Mesh;

/// The box `min ≤ p ≤ max` (ship frame, metres).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AxisBox {
    pub min: [f64; 3],
    pub max: [f64; 3],
}

impl AxisBox {
    /// The six half-spaces whose intersection is the box: x faces first (they remove the
    /// most of a ship's hull), then y, then z.
    pub fn half_spaces(&self) -> [HalfSpace; 6] {
        let mut out = [HalfSpace {
            normal: Vector3::zeros(),
            offset: 0.0,
        }; 6];
        for k in 0..3 {
            let mut n = Vector3::zeros();
            n[k] = 1.0;
            out[2 * k] = HalfSpace::through(Point3::from(self.max), n);
            out[2 * k + 1] = HalfSpace::through(Point3::from(self.min), -n);
        }
        out
    }

    /// The common part of two boxes, if it has a volume.
    pub fn intersection(&self, other: &AxisBox) -> Option<AxisBox> {
        let mut b = *self;
        for k in 0..3 {
            b.min[k] = b.min[k].max(other.min[k]);
            b.max[k] = b.max[k].min(other.max[k]);
            if b.max[k] <= b.min[k] {
                return None;
            }
        }
        Some(b)
    }

    pub fn volume_m3(&self) -> f64 {
        (0..3).map(|k| self.max[k] - self.min[k]).product()
    }
}

/// The part of the closed `mesh` inside `bx`, closed (empty when they do not meet).
pub fn clip_to_box(mesh: &Mesh, bx: &AxisBox) -> Result<Mesh, ClipError> {
    let mut m = mesh.clone();
    for h in bx.half_spaces() {
        m = clip_half_space(&m, &h)?;
        if m.triangles.is_empty() {
            break;
        }
    }
    Ok(m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::primitives::{box_mesh, wigley};
    use crate::geometry::validate::{validate, ValidationHints};

    #[test]
    fn a_box_inside_a_box_hull_is_itself() {
        let hull = box_mesh(100.0, 20.0, 10.0, 10, 2, 2);
        let bx = AxisBox {
            min: [40.0, 0.5, 0.0],
            max: [55.0, 8.0, 3.5],
        };
        let t = clip_to_box(&hull, &bx).unwrap();
        let r = validate(&t, &ValidationHints::default()).unwrap();
        assert!((r.volume_m3 - 15.0 * 7.5 * 3.5).abs() < 1e-9);
        let b = t.bounds().unwrap();
        assert_eq!([b.min.x, b.min.y, b.min.z], bx.min);
        assert_eq!([b.max.x, b.max.y, b.max.z], bx.max);
        // Reaching beyond the hull: cut by it.
        let big = AxisBox {
            min: [-5.0, -30.0, -1.0],
            max: [10.0, 30.0, 30.0],
        };
        let r = validate(
            &clip_to_box(&hull, &big).unwrap(),
            &ValidationHints::default(),
        )
        .unwrap();
        assert!((r.volume_m3 - 10.0 * 20.0 * 10.0).abs() < 1e-9);
        // Outside the hull: empty.
        let away = AxisBox {
            min: [200.0, 0.0, 0.0],
            max: [210.0, 1.0, 1.0],
        };
        assert!(clip_to_box(&hull, &away).unwrap().triangles.is_empty());
    }

    #[test]
    fn a_box_in_a_wigley_hull_is_closed() {
        let hull = wigley(100.0, 10.0, 6.25, 10.0, 40, 12);
        let bx = AxisBox {
            min: [20.0, 0.5, 0.0],
            max: [45.0, 8.0, 4.0],
        };
        let t = clip_to_box(&hull, &bx).unwrap();
        let r = validate(&t, &ValidationHints::default()).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(r.euler_characteristic, 2);
        let b = t.bounds().unwrap();
        assert!((b.min.x - 20.0).abs() < 1e-12 && (b.max.x - 45.0).abs() < 1e-12);
        assert!((b.min.y - 0.5).abs() < 1e-12 && b.max.y < 5.0);
    }
}
