//! Parsing a ship file's text into a checked [`ShipFile`] (no hull reading).

use super::check::check;
use super::condition::Condition;
use super::error::ShipError;
use super::opening::Opening;
use super::particulars::Particulars;
use super::raw::RawShip;
use super::span::{key_path_at, line_col};
use nalgebra::Point3;
use serde::Serialize;
use std::path::{Path, PathBuf};

/// Length unit of the hull file (`[hull] units`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum LengthUnit {
    #[serde(rename = "m")]
    Metre,
    #[serde(rename = "mm")]
    Millimetre,
    /// The international foot, 0.3048 m exactly.
    #[serde(rename = "ft")]
    Foot,
}

impl LengthUnit {
    /// Factor taking the file's coordinates to metres.
    pub fn to_metres(self) -> f64 {
        match self {
            LengthUnit::Metre => 1.0,
            LengthUnit::Millimetre => 0.001,
            LengthUnit::Foot => 0.3048,
        }
    }

    /// The mesh in metres: as read for metres (no rounding), scaled otherwise.
    pub fn mesh_in_metres(self, mesh: crate::geometry::Mesh) -> crate::geometry::Mesh {
        match self {
            LengthUnit::Metre => mesh,
            _ => mesh.scaled(self.to_metres()),
        }
    }
}

/// Where the hull geometry comes from. In a [`ShipFile`] the path is as written; in a loaded
/// `Ship` it is resolved against the ship file's folder.
/// Serialised with `kind` = `stl`, `obj` or `ply` (the mesh file's format), `offsets` or
/// `parts`, beside its `path` or `paths`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum HullSource {
    /// Closed triangle mesh: STL (ASCII or binary), OBJ or PLY, by the file's extension,
    /// optionally gzip-compressed.
    Stl { path: PathBuf },
    /// Sections table, one point per row: x, y (half-breadth), z.
    Offsets { path: PathBuf },
    /// Closed meshes (`[[hull.part]]`) that touch but do not overlap; their volumes add.
    Parts { paths: Vec<PathBuf> },
}

impl Serialize for HullSource {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use crate::geometry::mesh_file::{mesh_format, MeshFormat};
        use serde::ser::SerializeStruct;
        let mut st = s.serialize_struct("HullSource", 2)?;
        match self {
            HullSource::Stl { path } => {
                let kind = match mesh_format(path).map(|f| f.0) {
                    Ok(MeshFormat::Obj) => "obj",
                    Ok(MeshFormat::Ply) => "ply",
                    _ => "stl",
                };
                st.serialize_field("kind", kind)?;
                st.serialize_field("path", path)?;
            }
            HullSource::Offsets { path } => {
                st.serialize_field("kind", "offsets")?;
                st.serialize_field("path", path)?;
            }
            HullSource::Parts { paths } => {
                st.serialize_field("kind", "parts")?;
                st.serialize_field("paths", paths)?;
            }
        }
        st.end()
    }
}

impl HullSource {
    /// The hull file (the first part's for a hull of parts).
    pub fn path(&self) -> &Path {
        self.paths()[0]
    }

    /// Every file the hull is read from.
    pub fn paths(&self) -> Vec<&Path> {
        match self {
            HullSource::Stl { path } | HullSource::Offsets { path } => vec![path],
            HullSource::Parts { paths } => paths.iter().map(PathBuf::as_path).collect(),
        }
    }

    /// The same source with its path resolved relative to the folder of `ship_path`
    /// (absolute paths are kept).
    pub fn resolved(&self, ship_path: &Path) -> HullSource {
        let base = ship_path.parent().unwrap_or_else(|| Path::new(""));
        match self {
            HullSource::Stl { path } => HullSource::Stl {
                path: base.join(path),
            },
            HullSource::Offsets { path } => HullSource::Offsets {
                path: base.join(path),
            },
            HullSource::Parts { paths } => HullSource::Parts {
                paths: paths.iter().map(|p| base.join(p)).collect(),
            },
        }
    }
}

/// The `[hull]` table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HullSpec {
    pub source: HullSource,
    pub units: LengthUnit,
}

/// One `[[superstructure]]`: a closed mesh file and its length unit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SuperstructureSpec {
    pub path: PathBuf,
    pub units: LengthUnit,
}

/// A parsed and checked ship file, hull not yet read.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ShipFile {
    pub name: String,
    /// The path the text was read from (used in errors and to resolve the hull path).
    pub path: PathBuf,
    pub hull: HullSpec,
    pub particulars: Particulars,
    pub conditions: Vec<Condition>,
    pub openings: Vec<Opening>,
    /// Port deck-at-side line `[deck_edge] points` (x, y ≥ 0, z), if given.
    #[serde(skip)]
    pub deck_edge: Option<Vec<Point3<f64>>>,
    /// Lateral windage profile `[windage] profile` (x, z), closed implicitly, if given.
    pub windage_profile: Option<Vec<(f64, f64)>>,
    /// `[[superstructure]]` meshes (paths as written), for the windage silhouette.
    pub superstructures: Vec<SuperstructureSpec>,
    /// Things that are allowed but look wrong.
    pub warnings: Vec<String>,
    /// `[lightship]`, `[[tank]]` and the conditions built from them.
    pub loading: super::loading::LoadingSpec,
    /// `[identity]` (all blank when absent).
    pub identity: super::identity::Identity,
    /// The keys `assumed = [...]` marks as assumed.
    pub assumed: Vec<String>,
}

/// Parse `text` as a ship file and check every value; `path_for_errors` names the file in
/// errors and anchors the (relative) hull path.
pub fn parse_ship_str(text: &str, path_for_errors: &Path) -> Result<ShipFile, ShipError> {
    let raw: RawShip = toml::from_str(text).map_err(|e| toml_error(text, path_for_errors, &e))?;
    check(raw, text, path_for_errors)
}

fn toml_error(text: &str, path: &Path, e: &toml::de::Error) -> ShipError {
    let at = e.span().map(|s| (line_col(text, s.start), s.start));
    ShipError::Toml {
        path: path.to_path_buf(),
        at: at.map(|(lc, _)| lc),
        key: at.and_then(|(_, off)| key_path_at(text, off)),
        message: crate::snippet::bounded_message(e.message()),
    }
}
