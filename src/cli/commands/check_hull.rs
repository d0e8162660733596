//! `intact check-hull`: the mesh report (closed, manifold, oriented, sized). Exit code 2 when
//! the mesh has a defect that the engine would refuse.

use crate::cli::json::{input_file, json_text};
use crate::cli::{Outcome, Status};
use intact::assessment::inputs::{relative_to_ship, sha256_hex, InputFile};
use intact::geometry::validate::{inspect, validate};
use intact::ship::read_hull;
use serde::Serialize;
use std::path::Path;

#[derive(Serialize)]
struct CheckJson<'a> {
    hull: String,
    valid: bool,
    defect: Option<String>,
    report: &'a intact::geometry::validate::MeshReport,
    warnings: &'a [String],
}

pub fn run(ship_path: &Path, json: bool) -> anyhow::Result<Outcome> {
    let raw = read_hull(ship_path)?;
    let hints = raw.hints();
    let report = inspect(&raw.mesh, &hints);
    let defect = validate(&raw.mesh, &hints).err().map(|d| d.to_string());
    // named relative to the ship file, never by an absolute path
    let hull = relative_to_ship(ship_path, &raw.hull_path);
    let stdout = if json {
        let inputs = [
            input_file("ship file", ship_path),
            InputFile {
                role: "hull geometry",
                path: hull.clone(),
                sha256: sha256_hex(&raw.hull_path),
            },
        ];
        json_text(
            "check-hull",
            &inputs,
            &raw.warnings,
            &CheckJson {
                hull,
                valid: defect.is_none(),
                defect: defect.clone(),
                report: &report,
                warnings: &raw.warnings,
            },
        )? + "\n"
    } else {
        let verdict = match &defect {
            None => "VALID: closed, manifold, consistently outward, plausible size, extents match the particulars".to_string(),
            Some(d) => format!("REFUSED: {d}"),
        };
        format!("{hull}\n{report}{verdict}\n")
    };
    let status = if defect.is_some() {
        Status::BadInput
    } else {
        Status::Success
    };
    Ok(Outcome {
        stdout,
        warnings: if json { vec![] } else { raw.warnings },
        status,
    })
}
