//! Which triangles traverse each directed edge, the adjacency every repair step reads.

use crate::geometry::fasthash::{fast_map, FastMap};

/// Directed edge (from, to) → the triangles (positions) traversing it in that direction.
pub(crate) struct DirectedEdges(FastMap<(u32, u32), Vec<usize>>);

/// The three directed edges of a triangle, in its order.
pub(crate) fn edges_of(t: &[u32; 3]) -> [(u32, u32); 3] {
    [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])]
}

impl DirectedEdges {
    pub fn new(triangles: &[[u32; 3]]) -> Self {
        let mut m: FastMap<(u32, u32), Vec<usize>> = fast_map(triangles.len() * 3);
        for (k, t) in triangles.iter().enumerate() {
            for e in edges_of(t) {
                if e.0 != e.1 {
                    m.entry(e).or_default().push(k);
                }
            }
        }
        Self(m)
    }

    /// Triangles traversing `from → to`.
    pub fn get(&self, from: u32, to: u32) -> &[usize] {
        self.0.get(&(from, to)).map_or(&[], |v| &v[..])
    }

    /// Triangles using the edge in either direction.
    pub fn uses(&self, a: u32, b: u32) -> usize {
        self.get(a, b).len() + self.get(b, a).len()
    }

    pub fn add(&mut self, k: usize, t: &[u32; 3]) {
        for e in edges_of(t) {
            if e.0 != e.1 {
                self.0.entry(e).or_default().push(k);
            }
        }
    }

    pub fn remove(&mut self, k: usize, t: &[u32; 3]) {
        for e in edges_of(t) {
            if let Some(v) = self.0.get_mut(&e) {
                v.retain(|&x| x != k);
            }
        }
    }

    /// Every directed edge with its triangles, sorted (for a reproducible order).
    pub fn sorted(&self) -> Vec<((u32, u32), &[usize])> {
        let mut v: Vec<_> = self.0.iter().map(|(k, t)| (*k, &t[..])).collect();
        v.sort_unstable_by_key(|(k, _)| *k);
        v
    }
}
