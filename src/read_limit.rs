//! Reading an input file within a size limit, so that a huge file, or a device that never
//! ends (`/dev/zero`), is refused with a message instead of filling the memory.
//!
//! | input | limit |
//! |---|---|
//! | ship file, rule file (TOML) | [`MAX_TOML_BYTES`] |
//! | offsets table, decay record (CSV), `compare` JSON | [`MAX_TABLE_BYTES`] |
//! | STL (after decompression) | `geometry::stl::MAX_STL_BYTES` |

use std::io::Read;
use std::path::Path;

/// Largest ship or rule file: 16 MiB.
pub const MAX_TOML_BYTES: u64 = 16 << 20;
/// Largest offsets table, decay record or assessment JSON: 256 MiB.
pub const MAX_TABLE_BYTES: u64 = 256 << 20;

/// The file's bytes, or an error once more than `limit` bytes have been read.
pub fn read_bytes(path: &Path, limit: u64) -> std::io::Result<Vec<u8>> {
    let file = std::fs::File::open(path)?;
    let hint = file.metadata().map(|m| m.len()).unwrap_or(0).min(limit);
    let mut bytes = Vec::with_capacity(hint as usize);
    file.take(limit + 1).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > limit {
        return Err(std::io::Error::new(
            std::io::ErrorKind::FileTooLarge,
            format!("the file is larger than the {} MiB limit", limit >> 20),
        ));
    }
    Ok(bytes)
}

/// As [`read_bytes`], as UTF-8 text (an error names the first byte that is not).
pub fn read_text(path: &Path, limit: u64) -> std::io::Result<String> {
    String::from_utf8(read_bytes(path, limit)?).map_err(|e| {
        std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            format!(
                "not UTF-8 text (byte {} is not): not a text file",
                e.utf8_error().valid_up_to() + 1
            ),
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limits_and_text_are_enforced() {
        let d = std::env::temp_dir().join(format!("intact-read-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        let p = d.join("f");
        std::fs::write(&p, vec![b'a'; 3 << 20]).unwrap();
        assert_eq!(read_text(&p, 3 << 20).unwrap().len(), 3 << 20);
        let e = read_bytes(&p, 2 << 20).unwrap_err();
        assert_eq!(e.kind(), std::io::ErrorKind::FileTooLarge);
        assert!(e.to_string().contains("2 MiB"), "{e}");
        std::fs::write(&p, b"ok\xff\xfesecret").unwrap();
        let e = read_text(&p, 1 << 20).unwrap_err().to_string();
        assert!(e.contains("byte 3") && !e.contains("secret"), "{e}");
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[cfg(unix)]
    #[test]
    fn an_endless_device_is_refused() {
        let e = read_bytes(Path::new("/dev/zero"), 1 << 20).unwrap_err();
        assert_eq!(e.kind(), std::io::ErrorKind::FileTooLarge);
    }
}
