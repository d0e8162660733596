//! Degenerate triangles removed. One with a repeated vertex covers nothing and its edges
//! cancel, so it simply goes. A sliver (three distinct corners on one line, as exporters leave
//! at a T-junction) goes too, and the triangle across its long edge is split at the sliver's
//! middle corner, so the surface stays closed and keeps its shape.

use crate::geometry::validate::DEGENERATE_REL_AREA;

use super::report::DegenerateFix;
use super::Work;
use crate::geometry::edges::DirectedEdges;

fn area(w: &Work, t: &[u32; 3]) -> f64 {
    let [a, b, c] = w.corners(t);
    0.5 * (b - a).cross(&(c - a)).norm()
}

/// Removes the degenerate triangles of `w` (area below the one [`validate`] refuses).
///
/// [`validate`]: crate::geometry::validate::validate
pub(super) fn remove_degenerate(w: &mut Work) -> Vec<DegenerateFix> {
    let min_area = DEGENERATE_REL_AREA * w.diag2;
    let mut edges = DirectedEdges::new(&w.triangles);
    let mut keep = vec![true; w.triangles.len()];
    let mut fixes = Vec::new();
    let mut k = 0;
    while k < w.triangles.len() {
        let t = w.triangles[k];
        let a = area(w, &t);
        let repeated = t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
        if !keep[k] || !(repeated || a.is_nan() || a < min_area) {
            k += 1;
            continue;
        }
        keep[k] = false;
        edges.remove(k, &t);
        let mut volume_change_m3 = -w.cone(&t) + 0.0; // never a negative zero
        let (mut neighbour_split, mut split_neighbour) = (false, None);
        if !repeated {
            // the long edge p → q of the sliver and its middle corner m
            let i = (0..3)
                .max_by(|&i, &j| {
                    let len = |i: usize| (w.point(t[i]) - w.point(t[(i + 1) % 3])).norm();
                    len(i).total_cmp(&len(j))
                })
                .expect("three edges");
            let (p, q, m) = (t[i], t[(i + 1) % 3], t[(i + 2) % 3]);
            let across: Vec<usize> = edges
                .get(q, p)
                .iter()
                .copied()
                .filter(|&n| keep[n])
                .collect();
            if let [n] = across[..] {
                let nt = w.triangles[n];
                let j = (0..3)
                    .find(|&j| nt[j] == q && nt[(j + 1) % 3] == p)
                    .expect("the neighbour traverses q → p");
                let r = nt[(j + 2) % 3];
                if r != m && area(w, &nt) >= min_area {
                    let (h1, h2) = ([q, m, r], [m, p, r]);
                    volume_change_m3 += w.cone(&h1) + w.cone(&h2) - w.cone(&nt);
                    edges.remove(n, &nt);
                    w.triangles[n] = h1;
                    edges.add(n, &h1);
                    let k2 = w.triangles.len();
                    w.triangles.push(h2);
                    w.origin.push(w.origin[n]);
                    keep.push(true);
                    edges.add(k2, &h2);
                    (neighbour_split, split_neighbour) = (true, w.origin[n]);
                }
            }
        }
        fixes.push(DegenerateFix {
            triangle: w.input_index(k),
            corners: [w.xyz(t[0]), w.xyz(t[1]), w.xyz(t[2])],
            area_m2: a,
            neighbour_split,
            split_neighbour,
            volume_change_m3,
        });
        k += 1;
    }
    w.retain(&keep);
    fixes
}
