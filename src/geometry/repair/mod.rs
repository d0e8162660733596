//! Mesh repair that is never silent: vertices welded within a stated tolerance, degenerate
//! and duplicate triangles removed, small holes filled, pinched vertices split and
//! inconsistent triangles re-oriented. Every change is listed with its location and the
//! volume it changed; what cannot be repaired safely (a hole beyond the stated size, an open
//! surface, a defect left after the steps) is refused, never patched over.
//!
//! Volumes are summed about one fixed point, the centre of the input's bounding box, so that
//! the change of every step is defined even while the surface is open; once the result is
//! closed, the changes add up exactly to the final volume minus the input's.

mod degenerate;
mod duplicate;
mod error;
mod holes;
mod orient;
mod pinch;
mod report;
mod weld;

use nalgebra::Point3;

pub use error::RepairError;
pub use report::{DegenerateFix, DuplicateFix, FlipFix, HoleFix, PinchFix, RepairReport, WeldFix};

use super::error::Xyz;
use super::mesh::Mesh;
use super::validate::{validate, MeshReport, ValidationHints};

/// Default weld tolerance as a fraction of the bounding-box diagonal (1 mm on a 1 km
/// diagonal): far below any hull detail, far above the f32 rounding of a binary STL.
pub(crate) const DEFAULT_WELD_REL: f64 = 1e-6;
/// Default largest hole filled, in boundary edges.
pub const DEFAULT_MAX_HOLE_EDGES: usize = 8;

/// What the repair may do.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RepairOptions {
    /// Vertices closer than this are welded into one, m; `None`: [`DEFAULT_WELD_REL`] × the
    /// bounding-box diagonal.
    pub weld_tolerance_m: Option<f64>,
    /// Holes with more boundary edges than this are refused.
    pub max_hole_edges: usize,
}

impl Default for RepairOptions {
    fn default() -> Self {
        Self {
            weld_tolerance_m: None,
            max_hole_edges: DEFAULT_MAX_HOLE_EDGES,
        }
    }
}

/// A repaired mesh, its report of changes and the check of the result.
#[derive(Debug, Clone)]
pub struct Repaired {
    pub mesh: Mesh,
    pub report: RepairReport,
    /// [`validate`] of the repaired mesh (it passed).
    pub check: MeshReport,
}

/// The mesh while it is being repaired: triangles carry the index they had in the input
/// (`None` for triangles the repair made), so that every change names input triangles.
pub(crate) struct Work {
    pub vertices: Vec<Point3<f64>>,
    pub triangles: Vec<[u32; 3]>,
    pub origin: Vec<Option<usize>>,
    /// Reference point of every volume: the centre of the input's bounding box.
    pub centre: Point3<f64>,
    /// Squared bounding-box diagonal of the input, m².
    pub diag2: f64,
}

impl Work {
    pub fn point(&self, i: u32) -> Point3<f64> {
        self.vertices[i as usize]
    }

    pub fn corners(&self, t: &[u32; 3]) -> [Point3<f64>; 3] {
        [self.point(t[0]), self.point(t[1]), self.point(t[2])]
    }

    /// Signed volume of the cone from the reference point over triangle `t`, m³.
    pub(crate) fn cone(&self, t: &[u32; 3]) -> f64 {
        let [a, b, c] = self.corners(t);
        let o = self.centre;
        (a - o).dot(&(b - o).cross(&(c - o))) / 6.0
    }

    /// Signed volume about the reference point (the enclosed volume once closed), m³.
    pub fn volume(&self) -> f64 {
        self.triangles.iter().map(|t| self.cone(t)).sum()
    }

    /// The triangle's number in the input, or `None` for one the repair made.
    pub(crate) fn input_index(&self, k: usize) -> Option<usize> {
        self.origin[k]
    }

    /// Keeps the triangles for which `keep` is true (by current position).
    pub fn retain(&mut self, keep: &[bool]) {
        let mut k = 0;
        self.triangles.retain(|_| {
            k += 1;
            keep[k - 1]
        });
        let mut k = 0;
        self.origin.retain(|_| {
            k += 1;
            keep[k - 1]
        });
    }

    pub(crate) fn xyz(&self, i: u32) -> Xyz {
        self.point(i).into()
    }

    /// The mesh, without the vertices no triangle uses any more.
    fn into_mesh(self) -> Mesh {
        Mesh::new(self.vertices, self.triangles).without_unused_vertices()
    }
}

/// Repairs `mesh` in a fixed order (weld, degenerate, duplicates, consistent orientation,
/// holes, pinched vertices, outward orientation) and checks the result with [`validate`] against `hints`; refuses what it
/// cannot repair and a result that is still defective.
pub fn repair(
    mesh: &Mesh,
    options: &RepairOptions,
    hints: &ValidationHints,
) -> Result<Repaired, RepairError> {
    let nv = mesh.vertices.len();
    if mesh.triangles.is_empty() {
        return Err(RepairError::Unrepairable(super::error::MeshDefect::Empty));
    }
    if let Some((t, &i)) = mesh
        .triangles
        .iter()
        .enumerate()
        .find_map(|(t, tri)| tri.iter().find(|&&i| i as usize >= nv).map(|i| (t, i)))
    {
        return Err(RepairError::Unrepairable(
            super::error::MeshDefect::IndexOutOfRange {
                triangle: t,
                index: i,
                vertices: nv,
            },
        ));
    }
    if let Some(v) = mesh
        .vertices
        .iter()
        .position(|p| !p.coords.iter().all(|c| c.is_finite()))
    {
        let p = mesh.vertices[v];
        return Err(RepairError::Unrepairable(
            super::error::MeshDefect::NonFiniteVertex {
                vertex: v,
                coords: [p.x, p.y, p.z],
            },
        ));
    }
    let bounds = mesh.bounds().expect("a mesh with triangles has vertices");
    let diag = bounds.size().norm();
    let tolerance_m = match options.weld_tolerance_m {
        Some(t) if t.is_finite() && t >= 0.0 => t,
        Some(t) => return Err(RepairError::BadTolerance { tolerance_m: t }),
        None => DEFAULT_WELD_REL * diag,
    };
    let mut w = Work {
        vertices: mesh.vertices.clone(),
        triangles: mesh.triangles.clone(),
        origin: (0..mesh.triangles.len()).map(Some).collect(),
        centre: nalgebra::center(&bounds.min, &bounds.max),
        diag2: diag * diag,
    };
    let volume_before_m3 = w.volume();
    let welds = weld::weld(&mut w, tolerance_m);
    let weld_volume_change_m3 = w.volume() - volume_before_m3;
    let degenerate = degenerate::remove_degenerate(&mut w);
    let duplicates = duplicate::remove_duplicates(&mut w);
    // consistent first, so that every hole's boundary runs one way round
    let mut flips = orient::orient(&mut w, false);
    let holes = holes::fill_holes(&mut w, options.max_hole_edges)?;
    let pinches = pinch::split_pinched(&mut w);
    flips.extend(orient::orient(&mut w, true));
    let report = RepairReport {
        weld_tolerance_m: tolerance_m,
        weld_tolerance_is_default: options.weld_tolerance_m.is_none(),
        max_hole_edges: options.max_hole_edges,
        reference_point: w.centre.into(),
        volume_before_m3,
        volume_after_m3: w.volume(),
        welds,
        weld_volume_change_m3,
        degenerate,
        duplicates,
        holes,
        pinches,
        flips,
    };
    let mesh = w.into_mesh();
    let check = validate(&mesh, hints).map_err(|defect| RepairError::StillDefective {
        defect: Box::new(defect),
        changes: report.change_count(),
    })?;
    Ok(Repaired {
        mesh,
        report,
        check,
    })
}

#[cfg(test)]
mod tests;
