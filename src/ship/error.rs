//! Errors of ship-file loading. Every variant names the ship file; positions are 1-based.

use super::span::LineCol;
use crate::geometry::error::GeometryError;
use crate::geometry::error::MeshDefect;
use std::path::PathBuf;

/// Why a ship file could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum ShipError {
    /// The ship file itself could not be read.
    #[error("{}: cannot read the ship file: {source}", .path.display())]
    Read {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// TOML syntax or schema error (unknown key, wrong type, missing key).
    #[error("{}: {}{message}", location(.path, *.at), key_prefix(.key.as_deref(), None))]
    Toml {
        path: PathBuf,
        /// Line and column (1-based) in the ship file, when known.
        at: Option<LineCol>,
        /// Key path, e.g. `particulars.lpp` or `condition[2].kg` (1-based table number).
        key: Option<String>,
        message: String,
    },
    /// A value that parses but makes no sense (negative breadth, both displacement and draft, ...).
    #[error("{}: {}{reason}", location(.path, *.at), key_prefix(Some(.key), .condition.as_deref()))]
    Invalid {
        path: PathBuf,
        key: String,
        /// Name of the loading condition the key belongs to, if any.
        condition: Option<String>,
        /// Line and column (1-based) in the ship file, when known.
        at: Option<LineCol>,
        reason: String,
    },
    /// The hull file named by `[hull]` does not exist.
    #[error("{}: hull file {} not found (resolved relative to the ship file)", .path.display(), .hull_path.display())]
    HullNotFound { path: PathBuf, hull_path: PathBuf },
    /// The hull file exists but could not be read as geometry.
    #[error("{}: hull file {}: {source}", .path.display(), .hull_path.display())]
    Geometry {
        path: PathBuf,
        hull_path: PathBuf,
        #[source]
        source: Box<GeometryError>,
    },
    /// A `[[superstructure]]` mesh file does not exist.
    #[error("{}: superstructure mesh {} not found (resolved relative to the ship file)", .path.display(), .mesh_path.display())]
    SuperstructureNotFound { path: PathBuf, mesh_path: PathBuf },
    /// A `[[superstructure]]` file exists but could not be read as geometry.
    #[error("{}: superstructure mesh {}: {source}", .path.display(), .mesh_path.display())]
    SuperstructureGeometry {
        path: PathBuf,
        mesh_path: PathBuf,
        #[source]
        source: Box<GeometryError>,
    },
    /// A `[[superstructure]]` mesh was read but is not a closed, outward, usable solid.
    #[error("{}: superstructure mesh {} is not valid: {source}", .path.display(), .mesh_path.display())]
    SuperstructureMesh {
        path: PathBuf,
        mesh_path: PathBuf,
        #[source]
        source: Box<MeshDefect>,
    },
    /// The hull mesh was read but is not usable (open, inverted, wrong size, ...).
    #[error("{}: hull mesh from {} is not valid: {source}", .path.display(), .hull_path.display())]
    Mesh {
        path: PathBuf,
        hull_path: PathBuf,
        #[source]
        source: Box<MeshDefect>,
    },
    /// A condition built from the lightship, items and tanks, read by a loader that takes
    /// only conditions given directly.
    #[error(
        "{}: condition '{condition}' is built from the lightship, items and tanks; this reader \
         takes only conditions given directly (load the ship with the tank engine to resolve \
         it)", location(.path, *.at)
    )]
    PartsCondition {
        path: PathBuf,
        condition: String,
        at: Option<LineCol>,
    },
    /// A loading condition was asked for by a name the ship file does not define.
    #[error("{}: no loading condition named '{name}'; available: {}", .path.display(), list(.available))]
    UnknownCondition {
        path: PathBuf,
        name: String,
        available: Vec<String>,
    },
}

fn location(path: &std::path::Path, at: Option<LineCol>) -> String {
    match at {
        Some(LineCol { line, column }) => format!("{}:{line}:{column}", path.display()),
        None => path.display().to_string(),
    }
}

fn key_prefix(key: Option<&str>, condition: Option<&str>) -> String {
    match (key, condition) {
        (Some(k), Some(c)) => format!("key `{k}` (condition '{c}'): "),
        (Some(k), None) => format!("key `{k}`: "),
        (None, _) => String::new(),
    }
}

fn list(names: &[String]) -> String {
    if names.is_empty() {
        return "(none)".into();
    }
    names
        .iter()
        .map(|n| format!("'{n}'"))
        .collect::<Vec<_>>()
        .join(", ")
}
