//! Duplicate triangles (the same three vertices) removed. Copies that all run the same way
//! are one face written several times: one is kept. Copies running both ways are decided by
//! the surface around them: the copy whose edges pair with the neighbours' is kept, or none
//! when the neighbours already pair among themselves (a double sheet inside the hull); any
//! other case is left for [`validate`] to name.
//!
//! [`validate`]: crate::geometry::validate::validate

use crate::geometry::fasthash::{fast_map, FastMap};

use super::report::DuplicateFix;
use super::Work;
use crate::geometry::edges::{edges_of, DirectedEdges};

/// Whether `t` runs the same way round as `first` (both have the same three vertices).
fn same_way(first: &[u32; 3], t: &[u32; 3]) -> bool {
    (0..3).any(|r| (0..3).all(|i| t[(i + r) % 3] == first[i]))
}

/// Removes the duplicate triangles of `w`.
pub(super) fn remove_duplicates(w: &mut Work) -> Vec<DuplicateFix> {
    let mut groups: FastMap<[u32; 3], Vec<usize>> = fast_map(w.triangles.len());
    for (k, t) in w.triangles.iter().enumerate() {
        let mut key = *t;
        key.sort_unstable();
        groups.entry(key).or_default().push(k);
    }
    let mut groups: Vec<Vec<usize>> = groups.into_values().filter(|g| g.len() > 1).collect();
    groups.sort_unstable_by_key(|g| g[0]);
    let mut keep = vec![true; w.triangles.len()];
    let mut edges = DirectedEdges::new(&w.triangles);
    let mut fixes = Vec::new();
    // One way round first, so that the mixed groups see their neighbours single.
    for mixed in [false, true] {
        for g in &groups {
            let first = w.triangles[g[0]];
            let (same, opposite): (Vec<usize>, Vec<usize>) =
                g.iter().partition(|&&k| same_way(&first, &w.triangles[k]));
            if opposite.is_empty() == mixed {
                continue;
            }
            let kept = if !mixed {
                Some(g[0])
            } else {
                // neighbours' traversals of each edge, the group left out: +1 per opposite
                let nets: Vec<isize> = edges_of(&first)
                    .iter()
                    .map(|&(u, v)| {
                        let fwd = edges.get(u, v).len() - same.len();
                        let bwd = edges.get(v, u).len() - opposite.len();
                        bwd as isize - fwd as isize
                    })
                    .collect();
                match nets[..] {
                    [1, 1, 1] => Some(same[0]),
                    [-1, -1, -1] => Some(opposite[0]),
                    [0, 0, 0] => None,
                    _ => continue,
                }
            };
            let removed: Vec<usize> = g.iter().copied().filter(|&k| Some(k) != kept).collect();
            let mut volume_change_m3 = 0.0;
            for &k in &removed {
                keep[k] = false;
                edges.remove(k, &w.triangles[k]);
                volume_change_m3 -= w.cone(&w.triangles[k]);
            }
            fixes.push(DuplicateFix {
                removed: removed.iter().map(|&k| w.input_index(k)).collect(),
                kept: kept.and_then(|k| w.input_index(k)),
                corners: [w.xyz(first[0]), w.xyz(first[1]), w.xyz(first[2])],
                volume_change_m3,
            });
        }
    }
    w.retain(&keep);
    fixes
}
