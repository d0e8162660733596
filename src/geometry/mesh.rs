//! A closed, outward-oriented triangle mesh in the ship frame (metres).

use nalgebra::{Point3, Vector3};

/// Triangle mesh: flat vertex array and triangle index triples.
///
/// Triangles are ordered counter-clockwise seen from outside, so that
/// `(b − a) × (c − a)` points out of the hull (Matusiak, Dynamics of a Rigid Ship, eqs.
/// (7.19)–(7.22)).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Mesh {
    pub vertices: Vec<Point3<f64>>,
    pub triangles: Vec<[u32; 3]>,
}

/// Axis-aligned bounds of a mesh, ship frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    pub min: Point3<f64>,
    pub max: Point3<f64>,
}

impl Bounds {
    pub fn size(&self) -> Vector3<f64> {
        self.max - self.min
    }
}

impl Mesh {
    pub fn new(vertices: Vec<Point3<f64>>, triangles: Vec<[u32; 3]>) -> Self {
        Self {
            vertices,
            triangles,
        }
    }

    pub fn triangle_count(&self) -> usize {
        self.triangles.len()
    }

    /// The three corner points of triangle `i`.
    pub fn corners(&self, i: usize) -> [Point3<f64>; 3] {
        let t = self.triangles[i];
        [
            self.vertices[t[0] as usize],
            self.vertices[t[1] as usize],
            self.vertices[t[2] as usize],
        ]
    }

    /// Area-weighted normal of triangle `i`: `(b − a) × (c − a) / 2`.
    pub fn area_vector(&self, i: usize) -> Vector3<f64> {
        let [a, b, c] = self.corners(i);
        (b - a).cross(&(c - a)) * 0.5
    }

    /// Axis-aligned bounds, or `None` for a mesh without vertices.
    pub fn bounds(&self) -> Option<Bounds> {
        let first = *self.vertices.first()?;
        let (mut min, mut max) = (first, first);
        for p in &self.vertices {
            for k in 0..3 {
                min[k] = min[k].min(p[k]);
                max[k] = max[k].max(p[k]);
            }
        }
        Some(Bounds { min, max })
    }

    /// Enclosed volume by the divergence theorem, summed about the bounds' centre
    /// (positive for an outward-oriented closed mesh).
    pub fn signed_volume(&self) -> f64 {
        let Some(b) = self.bounds() else { return 0.0 };
        let o = nalgebra::center(&b.min, &b.max);
        let mut v = 0.0;
        for i in 0..self.triangles.len() {
            let [a, b, c] = self.corners(i);
            v += (a - o).dot(&(b - o).cross(&(c - o)));
        }
        v / 6.0
    }

    /// Total surface area.
    pub fn surface_area(&self) -> f64 {
        (0..self.triangles.len())
            .map(|i| self.area_vector(i).norm())
            .sum()
    }

    /// The same surface moved by `offset`.
    pub fn translated(&self, offset: Vector3<f64>) -> Self {
        Self {
            vertices: self.vertices.iter().map(|p| p + offset).collect(),
            triangles: self.triangles.clone(),
        }
    }

    /// Every coordinate multiplied by `factor` (e.g. 0.001 for a mesh in millimetres).
    pub fn scaled(&self, factor: f64) -> Self {
        Self {
            vertices: self.vertices.iter().map(|p| p * factor).collect(),
            triangles: self.triangles.clone(),
        }
    }

    /// The same triangles with the vertices none of them uses removed; the others keep
    /// the order of their first use.
    pub fn without_unused_vertices(self) -> Self {
        let mut new_index = vec![u32::MAX; self.vertices.len()];
        let mut vertices = Vec::with_capacity(self.vertices.len());
        let mut triangles = self.triangles;
        for t in &mut triangles {
            for i in t.iter_mut() {
                let slot = &mut new_index[*i as usize];
                if *slot == u32::MAX {
                    *slot = vertices.len() as u32;
                    vertices.push(self.vertices[*i as usize]);
                }
                *i = *slot;
            }
        }
        Self::new(vertices, triangles)
    }

    /// Mirror image in the centreplane (y → −y), orientation kept outward.
    pub fn mirrored_y(&self) -> Self {
        Self {
            vertices: self
                .vertices
                .iter()
                .map(|p| Point3::new(p.x, -p.y, p.z))
                .collect(),
            triangles: self.triangles.iter().map(|t| [t[0], t[2], t[1]]).collect(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit_tetra() -> Mesh {
        Mesh::new(
            vec![
                Point3::new(0.0, 0.0, 0.0),
                Point3::new(1.0, 0.0, 0.0),
                Point3::new(0.0, 1.0, 0.0),
                Point3::new(0.0, 0.0, 1.0),
            ],
            vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
        )
    }

    #[test]
    fn tetra_volume_is_one_sixth() {
        assert!((unit_tetra().signed_volume() - 1.0 / 6.0).abs() < 1e-15);
    }

    #[test]
    fn mirror_keeps_volume_positive() {
        let m = unit_tetra().mirrored_y();
        assert!((m.signed_volume() - 1.0 / 6.0).abs() < 1e-15);
    }
}
