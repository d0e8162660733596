//! `intact check-hull`: the mesh report (closed, manifold, oriented, sized). Exit code 2 when
//! the mesh has a defect that the engine would refuse. With `--repair`, the repair's list of
//! changes and the repaired mesh's report ([`repair`](super::check_hull_repair)).

use crate::cli::config::RepairRequest;
use crate::cli::json::{input_file, json_text};
use crate::cli::{Outcome, Status};
use intact::assessment::inputs::{relative_to_ship, sha256_hex, InputFile};
use intact::geometry::validate::{inspect, validate};
use intact::ship::{read_hull, RawHull};
use serde::Serialize;
use std::path::Path;

#[derive(Serialize, schemars::JsonSchema)]
pub(crate) struct CheckJson<'a> {
    hull: String,
    valid: bool,
    defect: Option<String>,
    report: &'a intact::geometry::validate::MeshReport,
    /// Each part of a `[[hull.part]]` hull with its volume (empty otherwise).
    parts: Vec<PartJson>,
    warnings: &'a [String],
}

#[derive(Serialize, schemars::JsonSchema)]
pub(crate) struct PartJson {
    mesh: String,
    volume_m3: f64,
}

/// The ship file and the hull's files, named relative to the ship file.
pub(super) fn hull_inputs(ship_path: &Path, raw: &RawHull) -> Vec<InputFile> {
    let mut inputs = vec![input_file("ship file", ship_path)];
    let hull_files: Vec<&Path> = if raw.parts.is_empty() {
        vec![raw.hull_path.as_path()]
    } else {
        raw.parts.iter().map(|p| p.path.as_path()).collect()
    };
    for f in hull_files {
        inputs.push(InputFile {
            role: "hull geometry",
            path: relative_to_ship(ship_path, f),
            sha256: sha256_hex(f),
        });
    }
    inputs
}

pub fn run(
    ship_path: &Path,
    json: bool,
    repair: Option<&RepairRequest>,
) -> anyhow::Result<Outcome> {
    let raw = read_hull(ship_path)?;
    if let Some(request) = repair {
        return super::check_hull_repair::run(ship_path, raw, request, json);
    }
    let hints = raw.hints();
    let report = inspect(&raw.mesh, &hints);
    let defect = validate(&raw.mesh, &hints).err().map(|d| d.to_string());
    // named relative to the ship file, never by an absolute path
    let hull = relative_to_ship(ship_path, &raw.hull_path);
    let parts: Vec<PartJson> = raw
        .parts
        .iter()
        .map(|p| PartJson {
            mesh: relative_to_ship(ship_path, &p.path),
            volume_m3: p.mesh.signed_volume(),
        })
        .collect();
    let stdout = if json {
        json_text(
            "check-hull",
            &hull_inputs(ship_path, &raw),
            &raw.warnings,
            &CheckJson {
                hull,
                valid: defect.is_none(),
                defect: defect.clone(),
                report: &report,
                parts,
                warnings: &raw.warnings,
            },
        )? + "\n"
    } else {
        let verdict = match &defect {
            None => "VALID: closed, manifold, consistently outward, plausible size, extents match the particulars".to_string(),
            Some(d) => format!("REFUSED: {d}"),
        };
        let listed: String = parts
            .iter()
            .map(|p| format!("  part {}: volume {:.4} m³\n", p.mesh, p.volume_m3))
            .collect();
        let hull = if parts.is_empty() {
            hull
        } else {
            format!("hull of {} parts (volumes added)", parts.len())
        };
        format!("{hull}\n{report}{listed}{verdict}\n")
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
