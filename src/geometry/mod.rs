//! Geometry: the closed triangle mesh every calculation stands on, its readers
//! (STL, offsets tables) and its validation.

pub mod mesh;

pub use mesh::Mesh;
