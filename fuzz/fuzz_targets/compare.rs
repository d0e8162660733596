//! `compare`'s reader and the comparison, against itself and against a small fixed result.
#![no_main]

use intact::report::compare::{compare, parse};
use libfuzzer_sys::fuzz_target;

const FIXED: &[u8] = br#"{"schema_version": 1, "ship": {"name": "box"}, "conditions": [{"name": "design", "criteria": [
  {"id": "gm", "unit": "m", "value": 3.1, "required": 0.15, "margin": 2.95, "pass": true, "verdict": {"status": "pass"}}]}]}"#;

fuzz_target!(|data: &[u8]| {
    let Ok(v) = parse(data, "new.json") else {
        return;
    };
    let fixed = parse(FIXED, "old.json").expect("the fixed document is valid");
    let _ = compare(&v, &v, "new.json", "new.json");
    if let Ok(c) = compare(&fixed, &v, "old.json", "new.json") {
        for ch in &c.changes {
            let _ = (
                ch.margin_change(),
                ch.relative_margin_change(),
                ch.newly_failed(),
            );
        }
    }
});
