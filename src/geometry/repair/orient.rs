//! Orientation made consistent and outward: each connected surface (triangles joined across
//! edges used by exactly two triangles) is walked from its first triangle, marking every
//! neighbour that runs a shared edge the same way. Before the holes are filled the smaller
//! of the two sets is turned over (an open surface has no inside yet); once closed, the set
//! that leaves the surface enclosing a positive volume. A surface that cannot be oriented (a
//! Möbius-like band) is left for [`validate`] to name.
//!
//! [`validate`]: crate::geometry::validate::validate

use std::collections::VecDeque;

use super::report::FlipFix;
use super::Work;
use crate::geometry::edges::{edges_of, DirectedEdges};

/// Turns over the triangles of `w` that run against their surface, and with `outward` (the
/// surface closed) also every surface that points inward.
pub(super) fn orient(w: &mut Work, outward: bool) -> Vec<FlipFix> {
    let n = w.triangles.len();
    let edges = DirectedEdges::new(&w.triangles);
    let mut flip: Vec<Option<bool>> = vec![None; n];
    let mut fixes = Vec::new();
    for seed in 0..n {
        if flip[seed].is_some() {
            continue;
        }
        flip[seed] = Some(false);
        let mut surface = vec![seed];
        let mut queue = VecDeque::from([seed]);
        let mut orientable = true;
        while let Some(t) = queue.pop_front() {
            let ft = flip[t].expect("visited");
            for (u, v) in edges_of(&w.triangles[t]) {
                if edges.uses(u, v) != 2 {
                    continue;
                }
                let (same, other): (bool, usize) = match (edges.get(u, v), edges.get(v, u)) {
                    ([a, b], []) => (true, if *a == t { *b } else { *a }),
                    ([_], [b]) => (false, *b),
                    _ => continue,
                };
                let want = ft ^ same;
                match flip[other] {
                    None => {
                        flip[other] = Some(want);
                        surface.push(other);
                        queue.push_back(other);
                    }
                    Some(f) if f != want => orientable = false,
                    Some(_) => {}
                }
            }
        }
        if !orientable {
            continue;
        }
        let signed: f64 = surface
            .iter()
            .map(|&k| {
                let c = w.cone(&w.triangles[k]);
                if flip[k] == Some(true) {
                    -c
                } else {
                    c
                }
            })
            .sum();
        let marked = surface.iter().filter(|&&k| flip[k] == Some(true)).count();
        let outward_flip = if outward {
            signed < 0.0
        } else {
            2 * marked > surface.len()
        };
        surface.sort_unstable();
        let turned: Vec<usize> = surface
            .iter()
            .copied()
            .filter(|&k| flip[k] != Some(outward_flip))
            .collect();
        if turned.is_empty() {
            continue;
        }
        let mut volume_change_m3 = 0.0;
        for &k in &turned {
            volume_change_m3 -= 2.0 * w.cone(&w.triangles[k]);
            w.triangles[k].swap(1, 2);
        }
        let t0 = w.triangles[turned[0]];
        fixes.push(FlipFix {
            triangles: turned.iter().map(|&k| w.input_index(k)).collect(),
            first_corners: [w.xyz(t0[0]), w.xyz(t0[1]), w.xyz(t0[2])],
            whole_surface: turned.len() == surface.len(),
            volume_change_m3,
        });
    }
    fixes
}
