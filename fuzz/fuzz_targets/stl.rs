//! The STL reader (ASCII, binary, gzip) and the mesh validation that follows it.
#![no_main]

use intact::geometry::{decode_stl, validate, ValidationHints};
use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    // gzip members go through the bounded decompression, the rest is read as STL directly
    let name = if data.starts_with(&[0x1f, 0x8b]) {
        "fuzz.stl.gz"
    } else {
        "fuzz.stl"
    };
    if let Ok(mesh) = decode_stl(data, Path::new(name)) {
        let _ = validate(&mesh, &ValidationHints::default());
    }
});
