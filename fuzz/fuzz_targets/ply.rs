//! The PLY reader (and gzip) and the mesh validation that follows it.
#![no_main]

use intact::geometry::{decode_mesh, validate, ValidationHints};
use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let name = if data.starts_with(&[0x1f, 0x8b]) {
        "fuzz.ply.gz"
    } else {
        "fuzz.ply"
    };
    if let Ok(mesh) = decode_mesh(data, Path::new(name)) {
        let _ = validate(&mesh, &ValidationHints::default());
    }
});
