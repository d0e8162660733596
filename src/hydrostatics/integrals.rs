//! Exact integrals of the hull below a plane water surface (Matusiak, Dynamics of a Rigid
//! Ship, eqs. (7.17)–(7.27), integrated exactly).
//!
//! Each triangle is moved to the earth frame and clipped exactly at Z = 0 (vertices on the
//! plane, fully wet and fully dry triangles included); [`PreparedHull::integrate`] does this
//! only where the plane may cut, and adds wholly wet parts of the hull from sums stored in a
//! bounding-volume hierarchy (`bvh`). The submerged volume and its moments,
//! and the waterplane's area and moments, all follow from surface integrals over the wetted
//! triangles alone, by the divergence theorem with fields that vanish on (or are divergence
//! free across) the plane Z = 0:
//!
//! * V = ∫ Z n_Z dS, ∫X dV = ∫ X Z n_Z dS, ∫Y dV = ∫ Y Z n_Z dS, ∫Z dV = ∫ ½Z² n_Z dS;
//! * A_W = −∫ n_Z dS, ∫_W X dA = −∫ X n_Z dS, and so on for the second moments.
//!
//! The integrands are polynomials of degree ≤ 2 on flat triangles, integrated in closed
//! form, so the results are exact for the mesh. This equals the pressure integration
//! F = −∫ p n dS of Matusiak's eq. (7.27) with p = −ρ g Z. Coordinates are taken relative to the
//! reference point, never the far origin, and summed in f64.

use super::pose::FloatingPosition;
use crate::geometry::Mesh;
use nalgebra::{Matrix3, Point3, Vector3};

/// A mesh prepared for repeated clipping: a flat triangle soup, relative to a reference point.
#[derive(Debug, Clone)]
pub struct PreparedHull {
    /// Corner coordinates relative to `reference`, 9 per triangle.
    corners: Vec<[f64; 9]>,
    /// Vertices relative to `reference`, and the triangles indexing them.
    vertices: Vec<[f64; 3]>,
    triangles: Vec<[u32; 3]>,
    pub reference: Point3<f64>,
    /// The hierarchy over the triangles for [`Self::integrate`].
    bvh: super::bvh::Bvh,
    /// Fixed chunks of triangles with their own vertex lists, for the parallel wave cut.
    chunks: std::sync::OnceLock<Vec<super::wave_cut::TriangleChunk>>,
}

/// Integrals of the wetted hull in the earth frame of one floating position. Earth X, Y are
/// measured from the point of the surface above the reference point.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WettedIntegrals {
    pub volume_m3: f64,
    /// ∫X dV, ∫Y dV, ∫Z dV.
    pub volume_moment: [f64; 3],
    pub waterplane_area_m2: f64,
    /// ∫X dA, ∫Y dA over the waterplane.
    pub waterplane_moment: [f64; 2],
    /// ∫X² dA, ∫Y² dA, ∫XY dA over the waterplane.
    pub waterplane_second: [f64; 3],
    pub wetted_surface_m2: f64,
    /// Extents of the waterline: min X, max X, min Y, max Y (NaN when there is none).
    pub waterline_extent: [f64; 4],
}

impl WettedIntegrals {
    /// Centre of buoyancy in the earth frame.
    pub fn centroid(&self) -> Point3<f64> {
        let v = self.volume_m3;
        Point3::new(
            self.volume_moment[0] / v,
            self.volume_moment[1] / v,
            self.volume_moment[2] / v,
        )
    }

    /// Centre of flotation (earth X, Y).
    pub(crate) fn flotation(&self) -> [f64; 2] {
        let a = self.waterplane_area_m2;
        [self.waterplane_moment[0] / a, self.waterplane_moment[1] / a]
    }

    /// Second moment of the waterplane about the earth-longitudinal axis through F (m⁴).
    pub(crate) fn transverse_inertia_m4(&self) -> f64 {
        let f = self.flotation();
        self.waterplane_second[1] - self.waterplane_area_m2 * f[1] * f[1]
    }

    /// Second moment of the waterplane about the earth-transverse axis through F (m⁴).
    pub(crate) fn longitudinal_inertia_m4(&self) -> f64 {
        let f = self.flotation();
        self.waterplane_second[0] - self.waterplane_area_m2 * f[0] * f[0]
    }
}

/// Meshes larger than this are integrated in fixed chunks in parallel; the chunk sums are
/// added in chunk order, so the result does not depend on thread scheduling.
const PARALLEL_CHUNK: usize = 16_384;

thread_local! {
    /// Earth coordinates of the vertices, reused between calls on the serial path.
    static SCRATCH: std::cell::RefCell<Vec<[f64; 3]>> = const { std::cell::RefCell::new(Vec::new()) };
}

impl PreparedHull {
    pub fn new(mesh: &Mesh, reference: Point3<f64>) -> Self {
        let corners: Vec<[f64; 9]> = (0..mesh.triangles.len())
            .map(|i| {
                let [a, b, c] = mesh.corners(i);
                let (a, b, c) = (a - reference, b - reference, c - reference);
                [a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z]
            })
            .collect();
        let bvh = super::bvh::Bvh::new(&corners);
        let vertices = mesh
            .vertices
            .iter()
            .map(|p| [p.x - reference.x, p.y - reference.y, p.z - reference.z])
            .collect();
        Self {
            corners,
            bvh,
            vertices,
            triangles: mesh.triangles.clone(),
            reference,
            chunks: std::sync::OnceLock::new(),
        }
    }

    pub(crate) fn corners_slice(&self) -> &[[f64; 9]] {
        &self.corners
    }

    /// Vertices relative to the reference point.
    pub(super) fn vertices(&self) -> &[[f64; 3]] {
        &self.vertices
    }

    pub(super) fn triangle_indices(&self) -> &[[u32; 3]] {
        &self.triangles
    }

    /// The triangles in consecutive chunks of [`super::wave_cut::CHUNK_TRIANGLES`] (built
    /// once), each with the vertices it uses renumbered locally.
    pub(super) fn triangle_chunks(&self) -> &[super::wave_cut::TriangleChunk] {
        self.chunks.get_or_init(|| {
            super::wave_cut::TriangleChunk::split(&self.triangles, super::wave_cut::CHUNK_TRIANGLES)
        })
    }

    pub fn triangle_count(&self) -> usize {
        self.triangles.len()
    }

    /// Exact integrals of the part of the hull below the still-water plane, over the
    /// bounding-volume hierarchy (wholly wet nodes in O(1), only the cut leaves clipped):
    /// equal to [`Self::integrate_exhaustive`] up to round-off.
    pub fn integrate(&self, pos: &FloatingPosition) -> WettedIntegrals {
        self.bvh.accumulate(pos).finish()
    }

    /// The same integrals with every triangle moved to the earth frame and clipped: the
    /// reference the hierarchy is checked against.
    pub fn integrate_exhaustive(&self, pos: &FloatingPosition) -> WettedIntegrals {
        let r = pos.rotation();
        let d = pos.depth_m;
        let transform = |out: &mut Vec<[f64; 3]>| {
            out.clear();
            out.extend(self.vertices.iter().map(|v| earth_of(&r, d, v)));
        };
        if self.triangles.len() > 2 * PARALLEL_CHUNK {
            use rayon::prelude::*;
            let mut earth = Vec::with_capacity(self.vertices.len());
            transform(&mut earth);
            let parts: Vec<Accumulator> = self
                .triangles
                .par_chunks(PARALLEL_CHUNK)
                .map(|tris| accumulate(tris, &earth))
                .collect();
            let mut acc = Accumulator::default();
            for p in &parts {
                acc.merge(p);
            }
            return acc.finish();
        }
        SCRATCH.with(|s| {
            let mut earth = s.borrow_mut();
            transform(&mut earth);
            accumulate(&self.triangles, &earth).finish()
        })
    }
}

/// Earth coordinates E = R·v − d·Ẑ of the body point `v` (relative to the reference point).
/// One expression for the exhaustive pass and the hierarchy's cut leaves, so both clip the
/// same numbers.
#[inline]
pub(super) fn earth_of(r: &Matrix3<f64>, d: f64, v: &[f64; 3]) -> [f64; 3] {
    [
        r[(0, 0)] * v[0] + r[(0, 1)] * v[1] + r[(0, 2)] * v[2],
        r[(1, 0)] * v[0] + r[(1, 1)] * v[1] + r[(1, 2)] * v[2],
        r[(2, 0)] * v[0] + r[(2, 1)] * v[1] + r[(2, 2)] * v[2] - d,
    ]
}

/// Clips and integrates the triangles `tris` whose vertices have earth coordinates `earth`.
fn accumulate(tris: &[[u32; 3]], earth: &[[f64; 3]]) -> Accumulator {
    let mut acc = Accumulator::default();
    for t in tris {
        let p = [
            earth[t[0] as usize],
            earth[t[1] as usize],
            earth[t[2] as usize],
        ];
        clip_triangle(&mut acc, &p);
    }
    acc
}

/// Clips the triangle with earth corners `p` at Z = 0 and adds its wet part to `acc`
/// (a corner counts as wet when Z < 0; a dry triangle adds its corners lying on the plane to
/// the waterline).
#[inline]
pub(super) fn clip_triangle(acc: &mut Accumulator, p: &[[f64; 3]; 3]) {
    let wet = [p[0][2] < 0.0, p[1][2] < 0.0, p[2][2] < 0.0];
    match wet.iter().filter(|w| **w).count() {
        0 => {
            for q in p {
                if q[2] == 0.0 {
                    acc.waterline_point(q);
                }
            }
        }
        3 => acc.add(&p[0], &p[1], &p[2]),
        _ => {
            let mut poly = [[0.0f64; 3]; 4];
            let mut n = 0;
            for k in 0..3 {
                let a = &p[k];
                let b = &p[(k + 1) % 3];
                let (wa, wb) = (wet[k], wet[(k + 1) % 3]);
                if wa {
                    poly[n] = *a;
                    n += 1;
                }
                if wa != wb {
                    let t = a[2] / (a[2] - b[2]);
                    let q = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), 0.0];
                    acc.waterline_point(&q);
                    poly[n] = q;
                    n += 1;
                }
            }
            acc.add(&poly[0], &poly[1], &poly[2]);
            if n == 4 {
                acc.add(&poly[0], &poly[2], &poly[3]);
            }
        }
    }
}

/// Running sums; every term is accumulated as 2·N_Z × (polynomial average) and scaled once.
#[derive(Default)]
pub(super) struct Accumulator {
    vol: f64,
    mx: f64,
    my: f64,
    mz: f64,
    aw: f64,
    ax: f64,
    ay: f64,
    axx: f64,
    ayy: f64,
    axy: f64,
    wetted: f64,
    ext: Option<[f64; 4]>,
}

impl Accumulator {
    #[inline]
    pub(super) fn add(&mut self, a: &[f64; 3], b: &[f64; 3], c: &[f64; 3]) {
        let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
        let nx = u[1] * v[2] - u[2] * v[1];
        let ny = u[2] * v[0] - u[0] * v[2];
        let nz = u[0] * v[1] - u[1] * v[0];
        self.wetted += (nx * nx + ny * ny + nz * nz).sqrt();
        let sx = a[0] + b[0] + c[0];
        let sy = a[1] + b[1] + c[1];
        let sz = a[2] + b[2] + c[2];
        // ∫ uv dA = A/12 (Σ uᵢvᵢ + Σu Σv) for linear u, v on a triangle.
        let xz = a[0] * a[2] + b[0] * b[2] + c[0] * c[2] + sx * sz;
        let yz = a[1] * a[2] + b[1] * b[2] + c[1] * c[2] + sy * sz;
        let zz = a[2] * a[2] + b[2] * b[2] + c[2] * c[2] + sz * sz;
        let xx = a[0] * a[0] + b[0] * b[0] + c[0] * c[0] + sx * sx;
        let yy = a[1] * a[1] + b[1] * b[1] + c[1] * c[1] + sy * sy;
        let xy = a[0] * a[1] + b[0] * b[1] + c[0] * c[1] + sx * sy;
        self.vol += nz * sz;
        self.mx += nz * xz;
        self.my += nz * yz;
        self.mz += nz * zz;
        self.aw += nz;
        self.ax += nz * sx;
        self.ay += nz * sy;
        self.axx += nz * xx;
        self.ayy += nz * yy;
        self.axy += nz * xy;
    }

    /// Adds the contracted sums of wholly wet triangles.
    pub(super) fn add_contracted(&mut self, c: &super::bvh::Contracted) {
        self.vol += c.vol;
        self.mx += c.mx;
        self.my += c.my;
        self.mz += c.mz;
        self.aw += c.aw;
        self.ax += c.ax;
        self.ay += c.ay;
        self.axx += c.axx;
        self.ayy += c.ayy;
        self.axy += c.axy;
        self.wetted += c.wetted;
    }

    pub(super) fn merge(&mut self, o: &Accumulator) {
        self.vol += o.vol;
        self.mx += o.mx;
        self.my += o.my;
        self.mz += o.mz;
        self.aw += o.aw;
        self.ax += o.ax;
        self.ay += o.ay;
        self.axx += o.axx;
        self.ayy += o.ayy;
        self.axy += o.axy;
        self.wetted += o.wetted;
        if let Some(e) = o.ext {
            let q = |x: f64, y: f64| [x, y, 0.0];
            self.waterline_point(&q(e[0], e[2]));
            self.waterline_point(&q(e[1], e[3]));
        }
    }

    #[inline]
    pub(super) fn waterline_point(&mut self, q: &[f64; 3]) {
        let e = self.ext.get_or_insert([q[0], q[0], q[1], q[1]]);
        e[0] = e[0].min(q[0]);
        e[1] = e[1].max(q[0]);
        e[2] = e[2].min(q[1]);
        e[3] = e[3].max(q[1]);
    }

    pub(super) fn finish(self) -> WettedIntegrals {
        // Area vector = n/2; averages: Σ/3 for linear, (…)/12 for quadratic terms.
        WettedIntegrals {
            volume_m3: self.vol / 6.0,
            volume_moment: [self.mx / 24.0, self.my / 24.0, self.mz / 48.0],
            waterplane_area_m2: -self.aw / 2.0,
            waterplane_moment: [-self.ax / 6.0, -self.ay / 6.0],
            waterplane_second: [-self.axx / 24.0, -self.ayy / 24.0, -self.axy / 24.0],
            wetted_surface_m2: self.wetted / 2.0,
            waterline_extent: self.ext.unwrap_or([f64::NAN; 4]),
        }
    }
}

/// Earth-frame position of a body point for a floating position about `reference`.
pub fn body_to_earth(
    pos: &FloatingPosition,
    reference: &Point3<f64>,
    p: &Point3<f64>,
) -> Point3<f64> {
    pos.placement(*reference).to_earth(p)
}

/// Unit earth axis `k` in the body frame for a floating position.
pub fn earth_axis(pos: &FloatingPosition, k: usize) -> Vector3<f64> {
    pos.rotation().row(k).transpose()
}
