//! Incremental mesh construction with exact vertex welding, and the port-to-starboard
//! mirroring used by every symmetric hull (offsets tables, Wigley hull).

use nalgebra::{Point3, Vector3};

use super::fasthash::{fast_map, FastMap};
use super::mesh::Mesh;

/// Bit pattern of a point, with −0.0 taken as +0.0, for exact welding.
fn key(p: &Point3<f64>) -> [u64; 3] {
    let b = |c: f64| if c == 0.0 { 0u64 } else { c.to_bits() };
    [b(p.x), b(p.y), b(p.z)]
}

/// Builds a mesh, sharing vertices whose coordinates are bitwise equal.
#[derive(Default)]
pub struct MeshBuilder {
    vertices: Vec<Point3<f64>>,
    triangles: Vec<[u32; 3]>,
    index: FastMap<[u64; 3], u32>,
}

impl MeshBuilder {
    pub fn with_capacity(vertices: usize, triangles: usize) -> Self {
        Self {
            vertices: Vec::with_capacity(vertices),
            triangles: Vec::with_capacity(triangles),
            index: fast_map(vertices),
        }
    }

    /// Index of the vertex at `p`, added if no bitwise-equal vertex exists yet.
    pub fn vertex(&mut self, p: Point3<f64>) -> u32 {
        let n = self.vertices.len() as u32;
        let i = *self.index.entry(key(&p)).or_insert(n);
        if i == n {
            self.vertices.push(p);
        }
        i
    }

    /// Triangles added so far.
    pub fn triangle_count(&self) -> usize {
        self.triangles.len()
    }

    pub fn point(&self, i: u32) -> Point3<f64> {
        self.vertices[i as usize]
    }

    /// Adds triangle (a, b, c) unless it repeats a vertex; returns whether it was added.
    pub fn triangle(&mut self, a: u32, b: u32, c: u32) -> bool {
        if a == b || b == c || a == c {
            return false;
        }
        self.triangles.push([a, b, c]);
        true
    }

    /// Adds a triangle as given, even a degenerate one (readers keep what the file says,
    /// so that validation can name the bad facet).
    pub fn push_raw(&mut self, t: [u32; 3]) {
        self.triangles.push(t);
    }

    /// Adds a triangle, flipped if needed so that its normal has a positive component
    /// along `outward`.
    pub fn triangle_outward(&mut self, a: u32, b: u32, c: u32, outward: Vector3<f64>) -> bool {
        let (pa, pb, pc) = (self.point(a), self.point(b), self.point(c));
        if (pb - pa).cross(&(pc - pa)).dot(&outward) < 0.0 {
            self.triangle(a, c, b)
        } else {
            self.triangle(a, b, c)
        }
    }

    /// The mesh, with vertices no triangle uses removed (mirroring can orphan some).
    pub fn finish(self) -> Mesh {
        Mesh::new(self.vertices, self.triangles).without_unused_vertices()
    }

    /// Treats the triangles built so far as the port half (y ≥ 0) of a symmetric hull and adds
    /// the starboard mirror image. Vertices on the centreplane (y = 0) are shared; triangles
    /// lying wholly in the centreplane are dropped on both sides (a port triangle and its mirror
    /// would be a zero-thickness double sheet; dropping the pair keeps every edge balanced).
    /// Returns the starboard index of every port vertex.
    pub(crate) fn mirror_port_to_starboard(&mut self) -> Vec<u32> {
        let n = self.vertices.len();
        let mut star = Vec::with_capacity(n);
        for i in 0..n {
            let p = self.vertices[i];
            star.push(if p.y == 0.0 {
                i as u32
            } else {
                self.vertex(Point3::new(p.x, -p.y, p.z))
            });
        }
        let port = std::mem::take(&mut self.triangles);
        for t in port {
            if t.iter().all(|&i| self.vertices[i as usize].y == 0.0) {
                continue;
            }
            self.triangles.push(t);
            self.triangles.push([
                star[t[0] as usize],
                star[t[2] as usize],
                star[t[1] as usize],
            ]);
        }
        star
    }
}
