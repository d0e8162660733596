//! The roll-decay CSV reader (only the reader: the fit is not fuzzed here).
#![no_main]

use intact::dynamics::decay::{parse_decay_csv, AngleUnit};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        for unit in [AngleUnit::Rad, AngleUnit::Deg] {
            let _ = parse_decay_csv(text, "fuzz.csv", "time", "phi", unit);
        }
    }
});
