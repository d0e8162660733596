//! Triangulation of a planar cap bounded by several closed loops: outer boundaries
//! counter-clockwise, holes clockwise, in any nesting. Each hole is bridged to the boundary
//! around it (a cut along a visible diagonal, after D. Eberly, "Triangulation by ear
//! clipping", 2002), and the resulting weakly simple polygons are ear-clipped. Every loop
//! vertex is kept and no vertex is added, so the cap's edges are exactly the loops' edges.

use super::earcut::{cross, scale2, triangulate_ring};

/// Why a cap could not be triangulated; `at` is a point of the offending loop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum CapFailure {
    /// A loop encloses no area (all its points on a line).
    Degenerate { at: usize },
    /// A clockwise loop lies inside no counter-clockwise one.
    HoleOutside { at: usize },
    /// No valid ear: the loops cross each other or themselves.
    NotSimple { at: usize },
}

/// Triangles (counter-clockwise, indices into `pts`) covering the region bounded by `loops`
/// (each a cycle of indices into `pts`, the last point joined to the first).
pub(crate) fn triangulate_loops(
    pts: &[[f64; 2]],
    loops: &[Vec<usize>],
) -> Result<Vec<[usize; 3]>, CapFailure> {
    let all: Vec<[f64; 2]> = loops.iter().flatten().map(|&i| pts[i]).collect();
    let eps = 1e-12 * scale2(&all);
    let mut outers: Vec<(usize, f64)> = Vec::new();
    let mut holes: Vec<usize> = Vec::new();
    for (k, l) in loops.iter().enumerate() {
        let a = signed_area2(pts, l);
        if l.len() < 3 || a.abs() <= eps {
            return Err(CapFailure::Degenerate { at: l[0] });
        }
        if a > 0.0 {
            outers.push((k, a));
        } else {
            holes.push(k);
        }
    }
    // Each hole belongs to the smallest outer boundary around it.
    let mut holes_of: Vec<Vec<usize>> = vec![Vec::new(); loops.len()];
    for &h in &holes {
        let owner = outers
            .iter()
            .filter(|(o, _)| contains_loop(pts, &loops[*o], &loops[h]))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(o, _)| *o)
            .ok_or(CapFailure::HoleOutside { at: loops[h][0] })?;
        holes_of[owner].push(h);
    }
    let mut out = Vec::new();
    for &(o, _) in &outers {
        let mut ring = loops[o].clone();
        let mut own: Vec<&Vec<usize>> = holes_of[o].iter().map(|&h| &loops[h]).collect();
        // Rightmost holes first, so that every bridge runs to the boundary built so far.
        own.sort_by(|a, b| max_x(pts, b).total_cmp(&max_x(pts, a)));
        for hole in own {
            ring = bridge(pts, ring, hole).ok_or(CapFailure::NotSimple { at: hole[0] })?;
        }
        let at = ring[0];
        out.extend(triangulate_ring(pts, ring).ok_or(CapFailure::NotSimple { at })?);
    }
    Ok(out)
}

/// Twice the signed area of a loop (positive counter-clockwise).
fn signed_area2(pts: &[[f64; 2]], l: &[usize]) -> f64 {
    let n = l.len();
    (0..n)
        .map(|i| {
            let (a, b) = (pts[l[i]], pts[l[(i + 1) % n]]);
            a[0] * b[1] - a[1] * b[0]
        })
        .sum()
}

fn max_x(pts: &[[f64; 2]], l: &[usize]) -> f64 {
    l.iter()
        .map(|&i| pts[i][0])
        .fold(f64::NEG_INFINITY, f64::max)
}

/// Where a point lies against a closed loop.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Side {
    Inside,
    Outside,
    On,
}

/// Point in polygon by the crossing number; points on an edge (within a relative 1e-12)
/// are `On`.
fn side(pts: &[[f64; 2]], l: &[usize], q: [f64; 2]) -> Side {
    let n = l.len();
    let mut inside = false;
    for i in 0..n {
        let (a, b) = (pts[l[i]], pts[l[(i + 1) % n]]);
        let len2 = (b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2);
        let c = cross(a, b, q);
        if c * c <= 1e-24 * len2 * len2.max(1e-300) {
            let t = ((q[0] - a[0]) * (b[0] - a[0]) + (q[1] - a[1]) * (b[1] - a[1])) / len2;
            if (-1e-12..=1.0 + 1e-12).contains(&t) {
                return Side::On;
            }
        }
        if (a[1] > q[1]) != (b[1] > q[1]) {
            let x = a[0] + (q[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]);
            if x > q[0] {
                inside = !inside;
            }
        }
    }
    if inside {
        Side::Inside
    } else {
        Side::Outside
    }
}

/// Whether `inner` lies inside `outer`: decided by the first point of `inner` that is not on
/// `outer` (loops touch at most at points; they do not cross).
fn contains_loop(pts: &[[f64; 2]], outer: &[usize], inner: &[usize]) -> bool {
    let mut probe = inner.iter().map(|&i| pts[i]).chain(
        // All vertices on the outer boundary: decide by an edge midpoint.
        (0..inner.len()).map(|k| {
            let (a, b) = (pts[inner[k]], pts[inner[(k + 1) % inner.len()]]);
            [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])]
        }),
    );
    probe
        .find_map(|q| match side(pts, outer, q) {
            Side::On => None,
            s => Some(s == Side::Inside),
        })
        .unwrap_or(false)
}

/// The ring with `hole` spliced in along a diagonal from the hole's rightmost point to a
/// ring point visible from it; `None` if no such point is found.
fn bridge(pts: &[[f64; 2]], ring: Vec<usize>, hole: &[usize]) -> Option<Vec<usize>> {
    let (hm, &m) = hole
        .iter()
        .enumerate()
        .max_by(|a, b| pts[*a.1][0].total_cmp(&pts[*b.1][0]))?;
    let mp = pts[m];
    let n = ring.len();
    // The nearest crossing of the ray from M towards +x with the ring.
    let mut hit: Option<(f64, usize)> = None;
    for k in 0..n {
        let (a, b) = (pts[ring[k]], pts[ring[(k + 1) % n]]);
        if (a[1] - mp[1]) * (b[1] - mp[1]) > 0.0 || a[1] == b[1] {
            continue;
        }
        let x = a[0] + (mp[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]);
        if x >= mp[0] && hit.is_none_or(|(hx, _)| x < hx) {
            hit = Some((x, k));
        }
    }
    let (ix, k) = hit?;
    let (ka, kb) = (k, (k + 1) % n);
    let i_pt = [ix, mp[1]];
    // The edge end farther along +x, unless the ray meets an end exactly.
    let mut p = if pts[ring[ka]] == i_pt {
        ring[ka]
    } else if pts[ring[kb]] == i_pt || pts[ring[kb]][0] >= pts[ring[ka]][0] {
        ring[kb]
    } else {
        ring[ka]
    };
    // Points of the ring inside the triangle M, I, P would hide P: take the one seen at the
    // smallest angle from the ray (the nearest on a tie).
    let pp = pts[p];
    if pp != i_pt {
        let (t0, t1, t2) = if cross(mp, i_pt, pp) > 0.0 {
            (mp, i_pt, pp)
        } else {
            (mp, pp, i_pt)
        };
        let mut best: Option<(f64, f64, usize)> = None;
        for &r in &ring {
            let q = pts[r];
            if r == p || q == mp {
                continue;
            }
            let inside =
                cross(t0, t1, q) >= 0.0 && cross(t1, t2, q) >= 0.0 && cross(t2, t0, q) >= 0.0;
            if !inside {
                continue;
            }
            let (dx, dy) = (q[0] - mp[0], q[1] - mp[1]);
            let angle = dy.atan2(dx).abs();
            let d2 = dx * dx + dy * dy;
            if best.is_none_or(|(ba, bd, _)| angle < ba || (angle == ba && d2 < bd)) {
                best = Some((angle, d2, r));
            }
        }
        if let Some((_, _, r)) = best {
            p = r;
        }
    }
    // P may appear more than once (an earlier bridge): splice where the diagonal P → M lies
    // in the interior angle.
    let dir = [mp[0] - pts[p][0], mp[1] - pts[p][1]];
    let at = (0..n)
        .filter(|&j| ring[j] == p)
        .find(|&j| {
            let prev = pts[ring[(j + n - 1) % n]];
            let next = pts[ring[(j + 1) % n]];
            in_sector(pts[p], prev, next, dir)
        })
        .or_else(|| ring.iter().position(|&r| r == p))?;
    let mut out = Vec::with_capacity(n + hole.len() + 2);
    out.extend_from_slice(&ring[..=at]);
    let h = hole.len();
    out.extend((0..=h).map(|j| hole[(hm + j) % h]));
    out.push(p);
    out.extend_from_slice(&ring[at + 1..]);
    out.dedup();
    if out.len() > 1 && out[0] == out[out.len() - 1] {
        out.pop();
    }
    Some(out)
}

/// Whether direction `d` from vertex `v` lies in the interior angle of a counter-clockwise
/// ring at `v` (from the outgoing edge towards `next`, turning counter-clockwise to the
/// incoming edge from `prev`).
fn in_sector(v: [f64; 2], prev: [f64; 2], next: [f64; 2], d: [f64; 2]) -> bool {
    let ang = |p: [f64; 2]| (p[1]).atan2(p[0]);
    let tau = std::f64::consts::TAU;
    let a_next = ang([next[0] - v[0], next[1] - v[1]]);
    let a_prev = ang([prev[0] - v[0], prev[1] - v[1]]);
    let span = (a_prev - a_next).rem_euclid(tau);
    let off = (ang(d) - a_next).rem_euclid(tau);
    off > 0.0 && off < span
}

#[cfg(test)]
mod tests {
    use super::*;

    fn area(pts: &[[f64; 2]], tris: &[[usize; 3]]) -> f64 {
        tris.iter()
            .map(|t| 0.5 * cross(pts[t[0]], pts[t[1]], pts[t[2]]))
            .sum()
    }

    /// Every loop edge must be used once by the triangles, in the loop's direction.
    fn edges_match(loops: &[Vec<usize>], tris: &[[usize; 3]]) {
        let mut tri_edges: Vec<(usize, usize)> = tris
            .iter()
            .flat_map(|t| [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])])
            .collect();
        // Interior edges come in opposite pairs; remove them.
        tri_edges.sort_unstable();
        let set: std::collections::HashSet<(usize, usize)> = tri_edges.iter().copied().collect();
        let mut boundary: Vec<(usize, usize)> = tri_edges
            .into_iter()
            .filter(|&(a, b)| !set.contains(&(b, a)))
            .collect();
        boundary.sort_unstable();
        let mut want: Vec<(usize, usize)> = loops
            .iter()
            .flat_map(|l| (0..l.len()).map(move |k| (l[k], l[(k + 1) % l.len()])))
            .collect();
        want.sort_unstable();
        assert_eq!(boundary, want);
    }

    #[test]
    fn square_with_two_holes_and_an_island() {
        let mut pts = vec![[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]];
        let outer = vec![0, 1, 2, 3];
        // Two square holes (clockwise) and an island (counter-clockwise) inside the first.
        let mut square = |x0: f64, y0: f64, s: f64, ccw: bool| {
            let base = pts.len();
            pts.extend([[x0, y0], [x0 + s, y0], [x0 + s, y0 + s], [x0, y0 + s]]);
            let mut l: Vec<usize> = (base..base + 4).collect();
            if !ccw {
                l.reverse();
            }
            l
        };
        let h1 = square(1.0, 1.0, 4.0, false);
        let island = square(2.0, 2.0, 1.0, true);
        let h2 = square(6.0, 6.0, 2.0, false);
        let loops = vec![outer, h1, island, h2];
        let t = triangulate_loops(&pts, &loops).unwrap();
        assert!((area(&pts, &t) - (100.0 - 16.0 + 1.0 - 4.0)).abs() < 1e-12);
        assert!(t
            .iter()
            .all(|t| cross(pts[t[0]], pts[t[1]], pts[t[2]]) > 0.0));
        edges_match(&loops, &t);
    }

    #[test]
    fn hole_touching_nothing_to_its_right_and_collinear_points() {
        // An annulus of regular polygons with collinear mid-edge points on the outer one.
        let n = 24;
        let mut pts = Vec::new();
        for k in 0..n {
            let a = std::f64::consts::TAU * k as f64 / n as f64;
            pts.push([5.0 * a.cos(), 5.0 * a.sin()]);
        }
        for k in 0..n {
            let a = -std::f64::consts::TAU * k as f64 / n as f64;
            pts.push([2.0 * a.cos(), 2.0 * a.sin()]);
        }
        let outer: Vec<usize> = (0..n).collect();
        let hole: Vec<usize> = (n..2 * n).collect();
        let loops = vec![outer, hole];
        let t = triangulate_loops(&pts, &loops).unwrap();
        let poly = |r: f64| 0.5 * n as f64 * r * r * (std::f64::consts::TAU / n as f64).sin();
        assert!((area(&pts, &t) - (poly(5.0) - poly(2.0))).abs() < 1e-10);
        edges_match(&loops, &t);
    }

    #[test]
    fn hole_outside_every_boundary_is_refused() {
        let pts = [
            [0.0, 0.0],
            [1.0, 0.0],
            [1.0, 1.0],
            [0.0, 1.0],
            [3.0, 0.0],
            [3.0, 1.0],
            [4.0, 1.0],
            [4.0, 0.0],
        ];
        let r = triangulate_loops(&pts, &[vec![0, 1, 2, 3], vec![4, 5, 6, 7]]);
        assert!(matches!(r, Err(CapFailure::HoleOutside { .. })), "{r:?}");
        let r = triangulate_loops(&pts, &[vec![0, 1, 4]]);
        assert!(matches!(r, Err(CapFailure::Degenerate { .. })), "{r:?}");
    }
}
