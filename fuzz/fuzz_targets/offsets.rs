//! The offsets reader: parsing the `x,y,z` table and closing the hull from its stations.
#![no_main]

use intact::geometry::{parse_offsets_str, OffsetsOptions};
use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    for unit_scale in [1.0, 0.001] {
        let opts = OffsetsOptions {
            depth_m: 10.0,
            unit_scale,
        };
        let _ = parse_offsets_str(text, &opts, Path::new("fuzz.csv"));
    }
});
