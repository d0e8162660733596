//! Why a mesh was not repaired; each names where the problem is.

use crate::geometry::error::{MeshDefect, Xyz};

/// A defect the repair refuses to patch over (nothing is written then).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RepairError {
    #[error("the weld tolerance must be a finite length ≥ 0 m, not {tolerance_m}")]
    BadTolerance { tolerance_m: f64 },
    #[error("cannot repair: {0}")]
    Unrepairable(MeshDefect),
    #[error(
        "a hole of {edges} edges (perimeter {perimeter_m:.4} m, from {at}) is larger than the \
         {limit} edges a repair may fill (--max-hole-edges); an open surface or a missing part \
         of the hull must be closed in the modeller"
    )]
    HoleTooLarge {
        edges: usize,
        limit: usize,
        perimeter_m: f64,
        at: Xyz,
    },
    #[error(
        "open boundaries meet at vertex {vertex} {at} ({outgoing} of them leave it): which \
         hole is which is ambiguous, so none is filled"
    )]
    BoundariesMeet {
        vertex: u32,
        at: Xyz,
        outgoing: usize,
    },
    #[error(
        "the open boundary from {at} does not close into a loop (it ends at {end}): the \
         surface is not a closed hull with holes"
    )]
    BoundaryNotClosed { at: Xyz, end: Xyz },
    #[error(
        "the hole of {edges} edges from {at} is not planar enough to fill: a corner lies \
         {off_plane_m:.4} m off its mean plane, more than {limit_fraction} of its size \
         {size_m:.4} m"
    )]
    HoleNotPlanar {
        edges: usize,
        at: Xyz,
        off_plane_m: f64,
        size_m: f64,
        limit_fraction: f64,
    },
    #[error(
        "the hole of {edges} edges from {at} cannot be filled flat: seen along its normal, its \
         boundary crosses itself or encloses no area"
    )]
    HoleNotSimple { edges: usize, at: Xyz },
    #[error("after {changes} change(s) the mesh is still defective: {defect}")]
    StillDefective {
        defect: Box<MeshDefect>,
        changes: usize,
    },
}
