//! `intact check-hull --repair [--out FILE.stl]`: the repair's list of changes, the repaired
//! mesh's report and, if asked, the repaired mesh as STL in metres. The file is written only
//! when the repair succeeded and the bytes, read back, pass the check (temp file + rename).

use crate::cli::config::RepairRequest;
use crate::cli::json::json_text;
use crate::cli::write::write_atomically;
use crate::cli::Outcome;
use anyhow::{bail, Context};
use intact::assessment::inputs::relative_to_ship;
use intact::geometry::repair::{repair, RepairReport};
use intact::geometry::validate::{validate, MeshReport};
use intact::geometry::{parse_stl_bytes, write_stl_ascii, write_stl_binary};
use intact::ship::RawHull;
use serde::Serialize;
use std::path::Path;

#[derive(Serialize)]
struct RepairJson<'a> {
    hull: String,
    /// The input's first defect (`None`: it was valid already).
    input_defect: Option<String>,
    repair: &'a RepairReport,
    /// The check of the repaired mesh (it passed).
    repaired: &'a MeshReport,
    /// The STL written (relative to the ship file), if any.
    written: Option<String>,
    /// `ascii` or `binary` STL; coordinates in metres.
    format: Option<&'static str>,
    warnings: &'a [String],
}

pub fn run(
    ship_path: &Path,
    raw: RawHull,
    request: &RepairRequest,
    json: bool,
) -> anyhow::Result<Outcome> {
    let hull = relative_to_ship(ship_path, &raw.hull_path);
    if !raw.parts.is_empty() {
        bail!(
            "{}: --repair works on a hull given as one mesh; this hull is {} parts, each \
             checked on reading: repair a part through a ship file whose [hull] mesh is that \
             part",
            ship_path.display(),
            raw.parts.len()
        );
    }
    let hints = raw.hints();
    let input_defect = validate(&raw.mesh, &hints).err().map(|d| d.to_string());
    let repaired = repair(&raw.mesh, &request.options, &hints)
        .with_context(|| format!("{hull}: not repaired, nothing written"))?;
    let mut warnings = raw.warnings.clone();
    let units = raw.file.hull.units;
    let written = match &request.out {
        None => None,
        Some(out) => {
            write_checked_stl(
                &repaired.mesh,
                out,
                request.binary,
                &hints,
                "the repaired mesh",
            )?;
            if units.to_metres() != 1.0 {
                warnings.push(format!(
                    "{} is in metres, the hull file in {}: a ship file reading it needs \
                     units = \"m\"",
                    out.display(),
                    serde_json::to_value(units)?
                        .as_str()
                        .unwrap_or("other units")
                ));
            }
            Some(relative_to_ship(ship_path, out))
        }
    };
    let format = written
        .as_ref()
        .map(|_| if request.binary { "binary" } else { "ascii" });
    let stdout = if json {
        json_text(
            "check-hull",
            &super::check_hull::hull_inputs(ship_path, &raw),
            &warnings,
            &RepairJson {
                hull,
                input_defect,
                repair: &repaired.report,
                repaired: &repaired.check,
                written,
                format,
                warnings: &warnings,
            },
        )? + "\n"
    } else {
        let input = match &input_defect {
            None => "input: VALID before repair".to_string(),
            Some(d) => format!("input: REFUSED: {d}"),
        };
        let out = match (&written, format) {
            (Some(w), Some(f)) => format!("written to {w} ({f} STL, metres)"),
            _ => "not written (give --out FILE.stl)".to_string(),
        };
        format!(
            "{hull}\n{input}\n{}Repaired mesh\n{}REPAIRED: closed, manifold, consistently \
             outward, plausible size; {out}\n",
            repaired.report,
            repaired
                .check
                .to_string()
                .replacen("Hull mesh check\n", "", 1)
        )
    };
    Ok(Outcome::success(
        stdout,
        if json { vec![] } else { warnings },
    ))
}

/// Writes `mesh` to `out` as STL (ASCII, exact, or binary, f32) through a temporary file and
/// a rename, after reading the bytes back and checking them against `hints`: nothing is
/// written if the file would be defective (f32 rounding can merge close vertices).
pub(super) fn write_checked_stl(
    mesh: &intact::geometry::Mesh,
    out: &Path,
    binary: bool,
    hints: &intact::geometry::ValidationHints,
    what: &'static str,
) -> anyhow::Result<()> {
    let mut bytes = Vec::new();
    if binary {
        write_stl_binary(mesh, "intact", &mut bytes)?;
    } else {
        write_stl_ascii(mesh, "intact", &mut bytes)?;
    }
    let back = parse_stl_bytes(&bytes, out)?;
    if let Err(d) = validate(&back, hints) {
        bail!(
            "{}: {what} as {} STL would be defective, nothing written: {d}",
            out.display(),
            if binary { "binary (f32)" } else { "ASCII" }
        );
    }
    write_atomically(out, &bytes, what)?;
    Ok(())
}
