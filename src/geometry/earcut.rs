//! Ear-clipping triangulation of a simple planar polygon, keeping every vertex (no vertex may
//! be dropped: the polygon's edges are shared with the hull surface around it).

/// Twice the signed area of triangle (a, b, c); positive when counter-clockwise.
pub(crate) fn cross(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

/// Triangulates the simple polygon `pts` (either orientation; collinear vertices allowed).
/// Returns triangles as indices into `pts`, each counter-clockwise, or `None` when the polygon
/// is degenerate or self-intersecting. Of the available ears the one with the largest
/// smallest angle is cut first, which avoids slivers at collinear runs.
pub fn triangulate(pts: &[[f64; 2]]) -> Option<Vec<[usize; 3]>> {
    let n = pts.len();
    if n < 3 {
        return None;
    }
    let area2: f64 = (0..n)
        .map(|i| {
            let (a, b) = (pts[i], pts[(i + 1) % n]);
            a[0] * b[1] - a[1] * b[0]
        })
        .sum();
    let eps = 1e-12 * scale2(pts);
    if area2.abs() <= eps {
        return None;
    }
    let mut ring: Vec<usize> = (0..n).collect();
    if area2 < 0.0 {
        ring.reverse();
    }
    triangulate_ring(pts, ring)
}

/// Squared diagonal of the bounding box of `pts`.
pub(crate) fn scale2(pts: &[[f64; 2]]) -> f64 {
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in pts {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    (hi[0] - lo[0]).powi(2) + (hi[1] - lo[1]).powi(2)
}

/// Ear clipping of the counter-clockwise `ring` of indices into `pts`. The ring may visit a
/// point twice (a weakly simple polygon, such as an outer boundary bridged to its holes):
/// points coinciding with an ear's corners never block it. Only vertices that are not
/// strictly convex can lie inside an ear of a simple polygon, so only those are tested.
pub(crate) fn triangulate_ring(pts: &[[f64; 2]], mut ring: Vec<usize>) -> Option<Vec<[usize; 3]>> {
    if ring.len() < 3 {
        return None;
    }
    let ring_pts: Vec<[f64; 2]> = ring.iter().map(|&i| pts[i]).collect();
    let eps = 1e-12 * scale2(&ring_pts);
    let mut out = Vec::with_capacity(ring.len() - 2);
    let mut blockers: Vec<usize> = Vec::with_capacity(ring.len());
    while ring.len() > 3 {
        let m = ring.len();
        blockers.clear();
        blockers.extend((0..m).filter_map(|k| {
            let (ia, ib, ic) = (ring[(k + m - 1) % m], ring[k], ring[(k + 1) % m]);
            (cross(pts[ia], pts[ib], pts[ic]) <= eps).then_some(ib)
        }));
        let mut best: Option<(usize, f64)> = None;
        for k in 0..m {
            let (ia, ib, ic) = (ring[(k + m - 1) % m], ring[k], ring[(k + 1) % m]);
            let (a, b, c) = (pts[ia], pts[ib], pts[ic]);
            if cross(a, b, c) <= eps {
                continue; // reflex or straight: not an ear tip
            }
            let blocked = blockers.iter().any(|&iq| {
                let q = pts[iq];
                if q == a || q == b || q == c {
                    return false;
                }
                cross(a, b, q) >= -eps && cross(b, c, q) >= -eps && cross(c, a, q) >= -eps
            });
            if blocked {
                continue;
            }
            let q = min_angle_quality(a, b, c);
            if best.is_none_or(|(_, bq)| q > bq) {
                best = Some((k, q));
            }
        }
        let (k, _) = best?;
        let m = ring.len();
        out.push([ring[(k + m - 1) % m], ring[k], ring[(k + 1) % m]]);
        ring.remove(k);
    }
    let (a, b, c) = (pts[ring[0]], pts[ring[1]], pts[ring[2]]);
    if cross(a, b, c) <= eps {
        return None;
    }
    out.push([ring[0], ring[1], ring[2]]);
    Some(out)
}

/// A monotone measure of the smallest angle: 2·area / (longest edge)².
fn min_angle_quality(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    let d = |p: [f64; 2], q: [f64; 2]| (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2);
    cross(a, b, c) / d(a, b).max(d(b, c)).max(d(c, a))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn area(pts: &[[f64; 2]], tris: &[[usize; 3]]) -> f64 {
        tris.iter()
            .map(|t| 0.5 * cross(pts[t[0]], pts[t[1]], pts[t[2]]))
            .sum()
    }

    #[test]
    fn square_with_collinear_points_keeps_all_vertices() {
        // Clockwise, with mid-edge points.
        let pts = [
            [0.0, 0.0],
            [0.0, 1.0],
            [0.0, 2.0],
            [2.0, 2.0],
            [2.0, 1.0],
            [2.0, 0.0],
            [1.0, 0.0],
        ];
        let t = triangulate(&pts).unwrap();
        assert_eq!(t.len(), pts.len() - 2);
        assert!((area(&pts, &t) - 4.0).abs() < 1e-12);
        assert!(t
            .iter()
            .all(|t| cross(pts[t[0]], pts[t[1]], pts[t[2]]) > 0.0));
    }

    #[test]
    fn non_convex_section_with_a_bulb() {
        // A bulbous-bow-like section: narrow waist between bulb and upper part.
        let port = [
            [0.0, 0.0],
            [1.3, 2.0],
            [0.1, 9.0],
            [0.3, 11.0],
            [0.3, 15.0],
            [0.0, 15.0],
        ];
        let mut pts: Vec<[f64; 2]> = port.to_vec();
        pts.extend(port[1..5].iter().rev().map(|p| [-p[0], p[1]]));
        let t = triangulate(&pts).unwrap();
        let exact: f64 = {
            let n = pts.len();
            0.5 * (0..n)
                .map(|i| {
                    let (a, b) = (pts[i], pts[(i + 1) % n]);
                    a[0] * b[1] - a[1] * b[0]
                })
                .sum::<f64>()
        };
        assert!((area(&pts, &t) - exact).abs() < 1e-12);
    }

    #[test]
    fn degenerate_polygon_is_refused() {
        assert!(triangulate(&[[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]]).is_none());
        // Bow tie (self-intersecting): no valid triangulation of the whole area.
        let bow = [[0.0, 0.0], [2.0, 2.0], [2.0, 0.0], [0.0, 2.0]];
        assert!(triangulate(&bow).is_none());
    }
}
