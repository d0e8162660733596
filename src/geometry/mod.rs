//! Geometry: the closed triangle mesh every calculation stands on, its readers
//! (STL, OBJ, PLY, offsets tables) and its validation.

pub(crate) mod box_clip;
pub mod builder;
mod cap;
pub(crate) mod clip;
pub(crate) mod containment;
mod earcut;
mod edges;
pub(crate) mod error;
mod fasthash;
pub(crate) mod mesh;
pub(crate) mod mesh_file;
pub(crate) mod obj;
pub(crate) mod offsets;
mod offsets_parse;
mod offsets_parts;
pub(crate) mod parts;
pub(crate) mod ply;
mod polygon;
pub mod primitives;
pub mod refine;
pub mod repair;
pub mod silhouette;
pub mod stl;
pub mod validate;

pub use box_clip::{clip_to_box, AxisBox};
pub use clip::{clip_half_space, ClipError, HalfSpace};
pub use error::{GeometryError, MeshDefect, Xyz};
pub use mesh::Mesh;
pub use mesh_file::{decode_mesh, mesh_format, read_mesh, MeshFormat};
pub use obj::{parse_obj_bytes, write_obj};
pub use offsets::{
    hull_from_stations, parse_offsets_str, read_offsets, OffsetsHull, OffsetsOptions, SectionPart,
    Station,
};
pub use parts::{check_parts_apart, join_parts, Contact, HullPart, PART_TOLERANCE_M};
pub use ply::{parse_ply_bytes, write_ply_ascii, write_ply_binary};
pub use stl::{decode_stl, parse_stl_bytes, read_stl, write_stl_ascii, write_stl_binary};
pub use validate::{inspect, validate, MeshReport, ValidationHints};

/// The shared reference data folder for unit tests: `INTACT_SHARED_DATA`, else
/// `../shared/data` beside the project (it may be missing; the tests then skip).
#[cfg(test)]
pub(crate) fn shared_data_dir() -> std::path::PathBuf {
    std::env::var_os("INTACT_SHARED_DATA")
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/data"))
}
