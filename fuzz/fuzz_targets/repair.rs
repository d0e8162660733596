//! The mesh repair on whatever the OBJ reader accepts: no panic, no hang, and a mesh the repair
//! returns always passes validation.
#![no_main]

use intact::geometry::repair::{repair, RepairOptions};
use intact::geometry::{decode_mesh, validate, ValidationHints};
use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let Ok(mesh) = decode_mesh(data, Path::new("fuzz.obj")) else {
        return;
    };
    let hints = ValidationHints::default();
    if let Ok(fixed) = repair(&mesh, &RepairOptions::default(), &hints) {
        assert!(validate(&fixed.mesh, &hints).is_ok(), "a repaired mesh fails validation");
    }
});
