//! A ship bundle: a `.tar.gz` or `.zip` archive with `ship.toml` at its root and the meshes
//! and tank files beside it, read in memory within limits (entry count, unpacked size) and
//! confined to itself (no absolute path, no `..`, no link). Its id is the SHA-256 of its
//! normalised contents, so the same files give the same id however they were packed.

use sha2::{Digest, Sha256};
use std::collections::BTreeMap;
use std::io::{Cursor, Read};
use std::path::{Component, Path};
use thiserror::Error;

/// The ship file every bundle has at its root.
pub const SHIP_FILE: &str = "ship.toml";

/// What a bundle may hold.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BundleLimits {
    /// Files in the archive (folders not counted).
    pub max_entries: usize,
    /// Sum of the files' unpacked sizes, bytes.
    pub max_unpacked_bytes: u64,
}

impl Default for BundleLimits {
    fn default() -> Self {
        Self {
            max_entries: 1000,
            max_unpacked_bytes: 1 << 30,
        }
    }
}

#[derive(Debug, Error, PartialEq, Eq)]
pub enum BundleError {
    #[error("the upload is neither a .tar.gz nor a .zip archive")]
    NotAnArchive,
    #[error("the archive cannot be read: {0}")]
    Corrupt(String),
    #[error("archive entry {entry:?}: {why}; every entry must be a plain file or folder inside the bundle")]
    Unsafe { entry: String, why: &'static str },
    #[error("the archive holds more than {max} files")]
    TooManyEntries { max: usize },
    #[error("the archive unpacks to more than {max} bytes")]
    TooLarge { max: u64 },
    #[error("archive entry {0:?} appears twice")]
    Duplicate(String),
    #[error("the bundle has no {SHIP_FILE} at its root")]
    NoShipFile,
}

/// The files of a bundle, by normalised path (`/`-separated, relative, no `.` or `..`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Bundle {
    pub files: BTreeMap<String, Vec<u8>>,
}

impl Bundle {
    /// Reads a `.tar.gz` (gzip magic) or `.zip` (local-header magic) archive.
    pub fn read(bytes: &[u8], limits: &BundleLimits) -> Result<Bundle, BundleError> {
        let mut files = Files {
            map: BTreeMap::new(),
            unpacked: 0,
            limits: *limits,
        };
        if bytes.starts_with(&[0x1f, 0x8b]) {
            read_tar_gz(bytes, &mut files)?;
        } else if bytes.starts_with(b"PK\x03\x04") || bytes.starts_with(b"PK\x05\x06") {
            read_zip(bytes, &mut files)?;
        } else {
            return Err(BundleError::NotAnArchive);
        }
        if !files.map.contains_key(SHIP_FILE) {
            return Err(BundleError::NoShipFile);
        }
        Ok(Bundle { files: files.map })
    }

    /// SHA-256 (hex) of the files in path order, each as its path's length (u64, little
    /// endian), the path, its content's length and the content.
    pub fn id(&self) -> String {
        let mut h = Sha256::new();
        for (path, bytes) in &self.files {
            h.update((path.len() as u64).to_le_bytes());
            h.update(path.as_bytes());
            h.update((bytes.len() as u64).to_le_bytes());
            h.update(bytes);
        }
        format!("{:x}", h.finalize())
    }

    /// Writes every file under `dir` (which must exist).
    pub fn write_to(&self, dir: &Path) -> std::io::Result<()> {
        for (path, bytes) in &self.files {
            let p = dir.join(path);
            if let Some(parent) = p.parent() {
                std::fs::create_dir_all(parent)?;
            }
            std::fs::write(p, bytes)?;
        }
        Ok(())
    }
}

/// The files read so far, and the limits they must stay within.
struct Files {
    map: BTreeMap<String, Vec<u8>>,
    unpacked: u64,
    limits: BundleLimits,
}

impl Files {
    /// Adds the file `name` read from `content`, at most the unpacked-size budget left.
    fn add(&mut self, name: &str, content: &mut dyn Read) -> Result<(), BundleError> {
        let path = normalised(name)?;
        if self.map.len() >= self.limits.max_entries {
            return Err(BundleError::TooManyEntries {
                max: self.limits.max_entries,
            });
        }
        let left = self.limits.max_unpacked_bytes - self.unpacked;
        let mut bytes = Vec::new();
        content
            .take(left + 1)
            .read_to_end(&mut bytes)
            .map_err(|e| BundleError::Corrupt(format!("entry {name:?}: {e}")))?;
        if bytes.len() as u64 > left {
            return Err(BundleError::TooLarge {
                max: self.limits.max_unpacked_bytes,
            });
        }
        self.unpacked += bytes.len() as u64;
        if self.map.insert(path.clone(), bytes).is_some() {
            return Err(BundleError::Duplicate(path));
        }
        Ok(())
    }
}

/// `name` as a relative `/`-separated path of plain components (`./` dropped).
pub fn normalised(name: &str) -> Result<String, BundleError> {
    let unsafe_entry = |why| BundleError::Unsafe {
        entry: name.to_string(),
        why,
    };
    if name.contains('\\') {
        return Err(unsafe_entry("a backslash in the path"));
    }
    let mut parts = Vec::new();
    for c in Path::new(name).components() {
        match c {
            Component::Normal(s) => parts.push(
                s.to_str()
                    .ok_or_else(|| unsafe_entry("the path is not UTF-8"))?,
            ),
            Component::CurDir => {}
            Component::ParentDir => return Err(unsafe_entry("the path climbs out with `..`")),
            Component::RootDir | Component::Prefix(_) => {
                return Err(unsafe_entry("the path is absolute"))
            }
        }
    }
    if parts.is_empty() {
        return Err(unsafe_entry("the path is empty"));
    }
    Ok(parts.join("/"))
}

fn read_tar_gz(bytes: &[u8], files: &mut Files) -> Result<(), BundleError> {
    let corrupt = |e: std::io::Error| BundleError::Corrupt(e.to_string());
    let mut archive = tar::Archive::new(flate2::read::GzDecoder::new(bytes));
    for entry in archive.entries().map_err(corrupt)? {
        let mut entry = entry.map_err(corrupt)?;
        let name = String::from_utf8_lossy(&entry.path_bytes()).into_owned();
        match entry.header().entry_type() {
            tar::EntryType::Directory => {
                normalised(&name)?;
            }
            tar::EntryType::Regular | tar::EntryType::Continuous => files.add(&name, &mut entry)?,
            tar::EntryType::Symlink | tar::EntryType::Link => {
                return Err(BundleError::Unsafe {
                    entry: name,
                    why: "a link",
                })
            }
            // pax and GNU long-name headers are read by `tar` itself; anything else is not
            // a file of a ship
            _ => {
                return Err(BundleError::Unsafe {
                    entry: name,
                    why: "not a plain file or folder",
                })
            }
        }
    }
    Ok(())
}

fn read_zip(bytes: &[u8], files: &mut Files) -> Result<(), BundleError> {
    let corrupt = |e: zip::result::ZipError| BundleError::Corrupt(e.to_string());
    let mut archive = zip::ZipArchive::new(Cursor::new(bytes)).map_err(corrupt)?;
    if archive.len() > files.limits.max_entries {
        return Err(BundleError::TooManyEntries {
            max: files.limits.max_entries,
        });
    }
    for i in 0..archive.len() {
        let mut entry = archive.by_index(i).map_err(corrupt)?;
        let name = entry.name().to_string();
        if entry.is_symlink() {
            return Err(BundleError::Unsafe {
                entry: name,
                why: "a link",
            });
        }
        if entry.is_dir() {
            normalised(&name)?;
        } else {
            files.add(&name, &mut entry)?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_are_confined_and_normalised() {
        assert_eq!(normalised("./a/b.stl").unwrap(), "a/b.stl");
        assert_eq!(normalised("ship.toml").unwrap(), "ship.toml");
        for bad in ["../x", "a/../../x", "/etc/passwd", "", ".", "a\\..\\x"] {
            assert!(
                matches!(normalised(bad), Err(BundleError::Unsafe { .. })),
                "{bad:?}"
            );
        }
    }

    #[test]
    fn the_id_depends_on_contents_not_on_packing_order() {
        let of = |files: [(&str, &str); 2]| Bundle {
            files: files
                .into_iter()
                .map(|(p, c)| (p.to_string(), c.as_bytes().to_vec()))
                .collect(),
        };
        let a = of([("ship.toml", "x"), ("m.stl", "y")]);
        assert_eq!(a.id(), of([("m.stl", "y"), ("ship.toml", "x")]).id());
        // a path/content boundary moved is another bundle
        assert_ne!(a.id(), of([("ship.toml", "x"), ("m.st", "ly")]).id());
    }

    #[test]
    fn not_an_archive_is_refused() {
        assert_eq!(
            Bundle::read(b"hello", &BundleLimits::default()),
            Err(BundleError::NotAnArchive)
        );
    }
}
