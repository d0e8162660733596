//! Vertices closer than a tolerance welded into one: in index order, each vertex joins the
//! lowest-numbered earlier kept vertex within the tolerance (found through a grid of cells of
//! that size), which keeps its position. Kept vertices never move, so no chain of welds
//! carries a vertex farther than the tolerance.

use crate::geometry::fasthash::{fast_map, FastMap};

use super::report::WeldFix;
use super::Work;

/// Welds the vertices of `w` within `tolerance_m` (0: only identical positions).
pub(super) fn weld(w: &mut Work, tolerance_m: f64) -> Vec<WeldFix> {
    let n = w.vertices.len();
    let mut into: Vec<u32> = (0..n as u32).collect();
    let mut fixes = Vec::new();
    // A cell per tolerance; where the tolerance is below the coordinates' resolution (or 0)
    // only identical coordinates can weld, and the bit pattern is the cell.
    let cell = |c: f64| -> i64 {
        let q = c / tolerance_m;
        if q.is_finite() && q.abs() < 1e15 {
            q.floor() as i64
        } else {
            c.to_bits() as i64
        }
    };
    let mut grid: FastMap<[i64; 3], Vec<u32>> = fast_map(n);
    for (v, &p) in w.vertices.iter().enumerate() {
        // −0.0 and +0.0 are the same position
        let p = p.map(|c| if c == 0.0 { 0.0 } else { c });
        let key = [cell(p.x), cell(p.y), cell(p.z)];
        let mut best: Option<(u32, f64)> = None;
        for dx in -1..=1_i64 {
            for dy in -1..=1_i64 {
                for dz in -1..=1_i64 {
                    let k = [
                        key[0].wrapping_add(dx),
                        key[1].wrapping_add(dy),
                        key[2].wrapping_add(dz),
                    ];
                    for &q in grid.get(&k).map_or(&[][..], |c| &c[..]) {
                        let d = (w.vertices[q as usize] - p).norm();
                        if d <= tolerance_m && best.is_none_or(|(b, _)| q < b) {
                            best = Some((q, d));
                        }
                    }
                }
            }
        }
        match best {
            Some((q, d)) => {
                into[v] = q;
                fixes.push(WeldFix {
                    vertex: v as u32,
                    into: q,
                    at: p.into(),
                    distance_m: d,
                });
            }
            None => grid.entry(key).or_default().push(v as u32),
        }
    }
    if !fixes.is_empty() {
        for t in &mut w.triangles {
            for i in t.iter_mut() {
                *i = into[*i as usize];
            }
        }
    }
    fixes
}
