//! Holes filled: each loop of open edges (edges used by one triangle) up to a stated number of
//! edges, if nearly planar, is ear-clipped in its mean plane (its Newell normal) with no
//! vertex added, the new triangles running the loop's way so that they pair with the
//! triangles around. Larger holes, loops that meet at a vertex or do not close, and loops
//! that cross themselves seen along their normal are refused.

use nalgebra::{Point3, Vector3};

use crate::geometry::earcut::triangulate;
use crate::geometry::fasthash::{fast_map, FastMap};
use crate::geometry::polygon::newell_normal;

use super::error::RepairError;
use super::report::HoleFix;
use super::Work;
use crate::geometry::edges::DirectedEdges;

/// Largest distance of a boundary corner from the hole's mean plane, as a fraction of the
/// hole's size (its bounding-box diagonal), that is filled flat.
pub const HOLE_PLANARITY_LIMIT: f64 = 0.1;

/// The loops of open edges, each in the direction its filling triangles run (against the
/// triangle beside each edge), started at their lowest vertex for a reproducible order.
fn boundary_loops(w: &Work, max_edges: usize) -> Result<Vec<Vec<u32>>, RepairError> {
    let edges = DirectedEdges::new(&w.triangles);
    let mut next: FastMap<u32, Vec<u32>> = fast_map(64);
    let mut open = 0usize;
    for ((a, b), _) in edges.sorted() {
        if edges.uses(a, b) == 1 {
            next.entry(b).or_default().push(a);
            open += 1;
        }
    }
    let mut starts: Vec<u32> = next.keys().copied().collect();
    starts.sort_unstable();
    if let Some(&v) = starts.iter().find(|&&v| next[&v].len() > 1) {
        return Err(RepairError::BoundariesMeet {
            vertex: v,
            at: w.xyz(v),
            outgoing: next[&v].len(),
        });
    }
    let mut done: FastMap<u32, ()> = fast_map(open);
    let mut loops = Vec::new();
    for s in starts {
        if done.contains_key(&s) {
            continue;
        }
        let mut ring = vec![s];
        done.insert(s, ());
        let mut cur = s;
        loop {
            let Some(&n) = next.get(&cur).and_then(|v| v.first()) else {
                return Err(RepairError::BoundaryNotClosed {
                    at: w.xyz(s),
                    end: w.xyz(cur),
                });
            };
            if n == s {
                break;
            }
            if done.insert(n, ()).is_some() {
                return Err(RepairError::BoundaryNotClosed {
                    at: w.xyz(s),
                    end: w.xyz(n),
                });
            }
            ring.push(n);
            cur = n;
        }
        if ring.len() > max_edges {
            let perimeter_m = perimeter(w, &ring);
            return Err(RepairError::HoleTooLarge {
                edges: ring.len(),
                limit: max_edges,
                perimeter_m,
                at: w.xyz(s),
            });
        }
        loops.push(ring);
    }
    Ok(loops)
}

fn perimeter(w: &Work, ring: &[u32]) -> f64 {
    (0..ring.len())
        .map(|i| (w.point(ring[i]) - w.point(ring[(i + 1) % ring.len()])).norm())
        .sum()
}

/// Fills every hole of `w` with at most `max_edges` boundary edges; refuses any other.
pub(super) fn fill_holes(w: &mut Work, max_edges: usize) -> Result<Vec<HoleFix>, RepairError> {
    let loops = boundary_loops(w, max_edges)?;
    let mut fixes = Vec::with_capacity(loops.len());
    for ring in loops {
        let pts: Vec<Point3<f64>> = ring.iter().map(|&i| w.point(i)).collect();
        let not_simple = || RepairError::HoleNotSimple {
            edges: ring.len(),
            at: w.xyz(ring[0]),
        };
        let n = newell_normal(&pts);
        if n.norm().is_nan() || n.norm() == 0.0 {
            return Err(not_simple());
        }
        let n = n.normalize();
        let centre = pts.iter().fold(Vector3::zeros(), |s, p| s + p.coords) / pts.len() as f64;
        let off_plane_m = pts
            .iter()
            .map(|p| (p.coords - centre).dot(&n).abs())
            .fold(0.0, f64::max);
        let size_m = {
            let (mut lo, mut hi) = (pts[0], pts[0]);
            for p in &pts {
                lo = lo.inf(p);
                hi = hi.sup(p);
            }
            (hi - lo).norm()
        };
        if off_plane_m > HOLE_PLANARITY_LIMIT * size_m {
            return Err(RepairError::HoleNotPlanar {
                edges: ring.len(),
                at: w.xyz(ring[0]),
                off_plane_m,
                size_m,
                limit_fraction: HOLE_PLANARITY_LIMIT,
            });
        }
        // (u, v, n) right-handed: the loop, counter-clockwise about n, is so in (u, v)
        let helper = if n.x.abs() < 0.9 {
            Vector3::x()
        } else {
            Vector3::y()
        };
        let u = n.cross(&helper).normalize();
        let v = n.cross(&u);
        let flat: Vec<[f64; 2]> = pts
            .iter()
            .map(|p| [(p.coords - centre).dot(&u), (p.coords - centre).dot(&v)])
            .collect();
        let tris = triangulate(&flat).ok_or_else(not_simple)?;
        let (mut area_m2, mut volume_change_m3) = (0.0, 0.0);
        for t in &tris {
            let tri = [ring[t[0]], ring[t[1]], ring[t[2]]];
            let [a, b, c] = w.corners(&tri);
            area_m2 += 0.5 * (b - a).cross(&(c - a)).norm();
            volume_change_m3 += w.cone(&tri);
            w.triangles.push(tri);
            w.origin.push(None);
        }
        fixes.push(HoleFix {
            edges: ring.len(),
            boundary: ring.iter().map(|&i| w.xyz(i)).collect(),
            perimeter_m: perimeter(w, &ring),
            area_m2,
            off_plane_m,
            triangles_added: tris.len(),
            volume_change_m3,
        });
    }
    Ok(fixes)
}
