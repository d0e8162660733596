//! Exact test hulls for the engine's unit tests (analytic cases).

use crate::geometry::Mesh;
use nalgebra::Point3;

/// Closed box [0, L] × [−B/2, B/2] × [0, D], two triangles per face, outward.
pub fn simple_box(l: f64, b: f64, d: f64) -> Mesh {
    let h = 0.5 * b;
    let v = vec![
        Point3::new(0.0, -h, 0.0),
        Point3::new(l, -h, 0.0),
        Point3::new(l, h, 0.0),
        Point3::new(0.0, h, 0.0),
        Point3::new(0.0, -h, d),
        Point3::new(l, -h, d),
        Point3::new(l, h, d),
        Point3::new(0.0, h, d),
    ];
    let t = vec![
        [0, 2, 1],
        [0, 3, 2], // bottom
        [4, 5, 6],
        [4, 6, 7], // deck
        [0, 1, 5],
        [0, 5, 4], // starboard
        [2, 3, 7],
        [2, 7, 6], // port
        [0, 4, 7],
        [0, 7, 3], // aft
        [1, 2, 6],
        [1, 6, 5], // fwd
    ];
    Mesh::new(v, t)
}
