//! A mesh file read by its extension: `.stl`, `.obj` or `.ply`, each optionally gzipped
//! (`.stl.gz`, …). Any other extension is refused rather than guessed.

use std::path::Path;

use super::error::GeometryError;
use super::mesh::Mesh;
use super::obj::parse_obj_bytes;
use super::ply::parse_ply_bytes;
use super::stl::{gunzip_within, parse_stl_bytes, MAX_STL_BYTES};

/// The mesh formats the readers know.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MeshFormat {
    Stl,
    Obj,
    Ply,
}

/// The format and whether the file is gzipped, from the file name.
pub fn mesh_format(path: &Path) -> Result<(MeshFormat, bool), GeometryError> {
    let name = path
        .file_name()
        .and_then(|n| n.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    let (stem, gz) = match name.strip_suffix(".gz") {
        Some(s) => (s, true),
        None => (name.as_str(), false),
    };
    let format = match stem.rsplit_once('.').map(|(_, e)| e) {
        Some("stl") => MeshFormat::Stl,
        Some("obj") => MeshFormat::Obj,
        Some("ply") => MeshFormat::Ply,
        _ => {
            return Err(GeometryError::UnknownFormat {
                path: path.to_path_buf(),
                message: "the mesh format is told by the file's extension: .stl, .obj or .ply \
                          (each optionally followed by .gz)"
                    .into(),
            })
        }
    };
    Ok((format, gz))
}

/// Reads the mesh file at `path` in the format its extension names.
pub fn read_mesh(path: &Path) -> Result<Mesh, GeometryError> {
    mesh_format(path)?;
    let io = |source| GeometryError::Io {
        path: path.to_path_buf(),
        source,
    };
    let raw = crate::read_limit::read_bytes(path, MAX_STL_BYTES).map_err(io)?;
    decode_mesh(&raw, path)
}

/// Parses a mesh file's bytes as read from disk, in the format `path_for_errors` names
/// (gunzipped first, within [`MAX_STL_BYTES`], for a `.gz` name).
pub fn decode_mesh(raw: &[u8], path_for_errors: &Path) -> Result<Mesh, GeometryError> {
    let (format, gz) = mesh_format(path_for_errors)?;
    let unzipped;
    let bytes = if gz {
        unzipped = gunzip_within(raw, MAX_STL_BYTES, path_for_errors)?;
        &unzipped[..]
    } else {
        raw
    };
    match format {
        MeshFormat::Stl => parse_stl_bytes(bytes, path_for_errors),
        MeshFormat::Obj => parse_obj_bytes(bytes, path_for_errors),
        MeshFormat::Ply => parse_ply_bytes(bytes, path_for_errors),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_extension_chooses_the_format() {
        let f = |n: &str| mesh_format(Path::new(n)).map_err(|e| e.to_string());
        assert_eq!(f("a/Hull.STL").unwrap(), (MeshFormat::Stl, false));
        assert_eq!(f("hull.obj.gz").unwrap(), (MeshFormat::Obj, true));
        assert_eq!(f("hull.v2.ply").unwrap(), (MeshFormat::Ply, false));
        for bad in ["hull", "hull.gz", "hull.step", "obj"] {
            let e = f(bad).unwrap_err();
            assert!(e.contains(".stl, .obj or .ply"), "{bad}: {e}");
        }
    }
}
