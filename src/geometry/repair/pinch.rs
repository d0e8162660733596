//! Pinched vertices split: a vertex whose triangles form several fans that share no edge
//! there (two surfaces touching at a point, as at a skeg) gets one copy per fan, at the same
//! position, so that every vertex has one umbrella of triangles. Nothing moves, so no volume
//! changes.

use super::report::PinchFix;
use super::Work;

/// Root of `i` in a small union–find over positions `0..n`.
fn root(parent: &mut [usize], mut i: usize) -> usize {
    while parent[i] != i {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    i
}

/// Splits every pinched vertex of `w` (meant for a closed mesh: at a hole's edge a vertex
/// may rightly have several fans).
pub(super) fn split_pinched(w: &mut Work) -> Vec<PinchFix> {
    let nv = w.vertices.len();
    let mut incident: Vec<Vec<usize>> = vec![Vec::new(); nv];
    for (k, t) in w.triangles.iter().enumerate() {
        for &i in t {
            if incident[i as usize].last() != Some(&k) {
                incident[i as usize].push(k);
            }
        }
    }
    let mut fixes = Vec::new();
    for v in 0..nv as u32 {
        let tris = std::mem::take(&mut incident[v as usize]);
        if tris.len() < 2 {
            continue;
        }
        // triangles at v joined when they share an edge v–x
        let mut parent: Vec<usize> = (0..tris.len()).collect();
        let mut by_other: Vec<(u32, usize)> = Vec::with_capacity(2 * tris.len());
        for (j, &k) in tris.iter().enumerate() {
            by_other.extend(w.triangles[k].iter().filter(|&&x| x != v).map(|&x| (x, j)));
        }
        by_other.sort_unstable();
        for pair in by_other.windows(2) {
            if pair[0].0 == pair[1].0 {
                let (a, b) = (root(&mut parent, pair[0].1), root(&mut parent, pair[1].1));
                parent[a.max(b)] = a.min(b);
            }
        }
        let roots: Vec<usize> = (0..tris.len()).map(|j| root(&mut parent, j)).collect();
        let mut fans: Vec<usize> = roots.clone();
        fans.sort_unstable();
        fans.dedup();
        if fans.len() < 2 {
            continue;
        }
        // the fan of the first triangle keeps v; each other fan gets a copy
        for &fan in &fans[1..] {
            let copy = w.vertices.len() as u32;
            w.vertices.push(w.point(v));
            for (j, &k) in tris.iter().enumerate() {
                if roots[j] == fan {
                    for i in w.triangles[k].iter_mut() {
                        if *i == v {
                            *i = copy;
                        }
                    }
                }
            }
        }
        fixes.push(PinchFix {
            vertex: v,
            at: w.xyz(v),
            fans: fans.len(),
        });
    }
    fixes
}
