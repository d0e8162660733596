//! The ship file: TOML parsing and every check of its values (no hull is read).
#![no_main]

use intact::ship::parse_ship_str;
use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = parse_ship_str(text, Path::new("fuzz/ship.toml"));
    }
});
