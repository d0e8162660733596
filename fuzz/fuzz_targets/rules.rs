//! The rule file (criteria, includes served from memory) and its angle expressions, parsed,
//! bounded and evaluated.
#![no_main]

use intact::rules::{parse_rule_set_with, AngleContext, AngleExpr};
use libfuzzer_sys::fuzz_target;
use std::path::Path;

/// Includes name `a.toml` or `b.toml` beside the file (each includes the other, so cycles and
/// repeats are reached); anything else is not found. Nothing is read from disk.
fn load(path: &Path) -> std::io::Result<String> {
    let inc = |other: &str| {
        format!(
            "name = \"n\"\ninstrument = \"i\"\ninclude = [\"{other}\"]\n\n[[criterion]]\nid = \"{other}\"\ntitle = \"t\"\nkind = \"initial_gm\"\nreference = \"r\"\nmin_m = 0.15\n"
        )
    };
    match path.file_name().and_then(|n| n.to_str()) {
        Some("a.toml") => Ok(inc("b.toml")),
        Some("b.toml") => Ok(inc("a.toml")),
        _ => Err(std::io::Error::new(
            std::io::ErrorKind::NotFound,
            "not found",
        )),
    }
}

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let _ = parse_rule_set_with(text, Path::new("fuzz/rules.toml"), &load);
    if let Ok(e) = AngleExpr::parse(text) {
        let _ = e.bounds_deg();
        for ctx in [
            AngleContext::default(),
            AngleContext {
                flooding_deg: Some(35.0),
                deck_edge_deg: Some(0.0),
                vanishing_deg: Some(72.0),
                max_gz_deg: Some(f64::INFINITY),
            },
        ] {
            let _ = e.eval_deg(&ctx);
        }
    }
});
