//! Geometry: the closed triangle mesh every calculation stands on, its readers
//! (STL, offsets tables) and its validation.

pub mod builder;
pub mod error;
pub mod mesh;
pub mod primitives;
pub mod stl;
pub mod validate;

pub use error::{GeometryError, MeshDefect, Xyz};
pub use mesh::Mesh;
pub use stl::{parse_stl_bytes, read_stl, write_stl_ascii};
pub use validate::{inspect, validate, MeshReport, ValidationHints};
