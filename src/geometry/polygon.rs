//! Faces of more than three corners (OBJ, PLY) split into triangles, refusing the faces whose
//! split is not unique: a non-planar face (the volume depends on the diagonal chosen) or a
//! non-convex one (a fan from the first corner would fold over itself).

use nalgebra::{Point3, Vector3};

use super::builder::MeshBuilder;

/// Largest distance of a corner from the face's plane, as a fraction of the face's largest
/// extent, accepted as planar (rounding of exported coordinates).
pub const PLANAR_REL_TOLERANCE: f64 = 1e-6;

/// Adds `corners` (indices into `b`, counter-clockwise seen from outside) as triangles: a
/// triangle as given (even degenerate, so that validation names it), a larger convex planar
/// face as a fan from its first corner. The error says why the face cannot be split.
pub fn push_face(b: &mut MeshBuilder, corners: &[u32]) -> Result<(), String> {
    match corners.len() {
        0..=2 => Err(format!(
            "a face needs at least 3 corners, this one has {}",
            corners.len()
        )),
        3 => {
            b.push_raw([corners[0], corners[1], corners[2]]);
            Ok(())
        }
        n => {
            let pts: Vec<Point3<f64>> = corners.iter().map(|&i| b.point(i)).collect();
            check_planar_convex(&pts)?;
            for k in 1..n - 1 {
                b.push_raw([corners[0], corners[k], corners[k + 1]]);
            }
            Ok(())
        }
    }
}

/// Newell's normal of a polygon (twice its vector area).
pub(crate) fn newell_normal(pts: &[Point3<f64>]) -> Vector3<f64> {
    let mut n = Vector3::zeros();
    for (k, p) in pts.iter().enumerate() {
        let q = pts[(k + 1) % pts.len()];
        n += p.coords.cross(&q.coords);
    }
    n
}

fn check_planar_convex(pts: &[Point3<f64>]) -> Result<(), String> {
    let n = newell_normal(pts);
    let len = n.norm();
    if len.is_nan() || len <= 0.0 {
        return Err("the face has zero area (all corners on one line or point)".into());
    }
    let unit = n / len;
    let centre = pts.iter().fold(Vector3::zeros(), |s, p| s + p.coords) / pts.len() as f64;
    let extent = pts
        .iter()
        .flat_map(|p| pts.iter().map(move |q| (p - q).norm()))
        .fold(0.0, f64::max);
    let (worst, off) = pts
        .iter()
        .map(|p| (p.coords - centre).dot(&unit).abs())
        .enumerate()
        .fold((0, 0.0), |m, (k, d)| if d > m.1 { (k, d) } else { m });
    if off > PLANAR_REL_TOLERANCE * extent {
        return Err(format!(
            "the face of {} corners is not planar: corner {} is {off:.3e} (file units) off the \
             mean plane, so the volume depends on how it is split; triangulate it in the exporter",
            pts.len(),
            worst + 1,
        ));
    }
    for k in 0..pts.len() {
        let (a, b, c) = (pts[k], pts[(k + 1) % pts.len()], pts[(k + 2) % pts.len()]);
        if (b - a).cross(&(c - b)).dot(&unit) < 0.0 {
            return Err(format!(
                "the face of {} corners is not convex at corner {}: triangulate it in the \
                 exporter",
                pts.len(),
                (k + 1) % pts.len() + 1
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn builder(pts: &[[f64; 3]]) -> (MeshBuilder, Vec<u32>) {
        let mut b = MeshBuilder::default();
        let idx = pts
            .iter()
            .map(|p| b.vertex(Point3::new(p[0], p[1], p[2])))
            .collect();
        (b, idx)
    }

    #[test]
    fn a_square_is_split_into_two_triangles_of_its_area() {
        let (mut b, idx) = builder(&[[0., 0., 0.], [2., 0., 0.], [2., 3., 0.], [0., 3., 0.]]);
        push_face(&mut b, &idx).unwrap();
        let m = b.finish();
        assert_eq!(m.triangles.len(), 2);
        let area: f64 = (0..2).map(|t| m.area_vector(t).z).sum();
        assert_eq!(area, 6.0);
    }

    #[test]
    fn non_planar_non_convex_and_short_faces_are_refused() {
        let (mut b, idx) = builder(&[[0., 0., 0.], [2., 0., 0.], [2., 3., 0.1], [0., 3., 0.]]);
        let e = push_face(&mut b, &idx).unwrap_err();
        assert!(e.contains("not planar") && e.contains("corner"), "{e}");
        // the corner at (3, 1) points inward
        let (mut b, idx) = builder(&[[0., 0., 0.], [4., 0., 0.], [4., 4., 0.], [3., 1., 0.]]);
        let e = push_face(&mut b, &idx).unwrap_err();
        assert!(e.contains("not convex at corner 4"), "{e}");
        let (mut b, idx) = builder(&[[0., 0., 0.], [2., 0., 0.]]);
        assert!(push_face(&mut b, &idx).unwrap_err().contains("has 2"));
    }
}
