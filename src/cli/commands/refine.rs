//! `intact refine SHIP --max-edge L --out fine.stl`: the hull mesh with every edge longer than
//! L split (closed, the same surface and volume), written as STL in metres.

use super::check_hull_repair::write_checked_stl;
use crate::cli::json::json_text;
use crate::cli::Outcome;
use anyhow::{bail, Context};
use intact::assessment::inputs::relative_to_ship;
use intact::geometry::refine::refine;
use intact::ship::read_hull;
use serde::Serialize;
use std::path::Path;

#[derive(Serialize)]
struct RefineJson {
    hull: String,
    max_edge_m: f64,
    longest_edge_before_m: f64,
    longest_edge_after_m: f64,
    edges_split: usize,
    triangles_before: usize,
    triangles_after: usize,
    volume_before_m3: f64,
    volume_after_m3: f64,
    written: String,
    /// `ascii` or `binary` STL; coordinates in metres.
    format: &'static str,
}

pub fn run(
    ship_path: &Path,
    max_edge_m: f64,
    out: &Path,
    binary: bool,
    json: bool,
) -> anyhow::Result<Outcome> {
    let raw = read_hull(ship_path)?;
    let hull = relative_to_ship(ship_path, &raw.hull_path);
    if !raw.parts.is_empty() {
        bail!(
            "{}: refine works on a hull given as one mesh; this hull is {} parts",
            ship_path.display(),
            raw.parts.len()
        );
    }
    let hints = raw.hints();
    let r = refine(&raw.mesh, max_edge_m, &hints)
        .with_context(|| format!("{hull}: not refined, nothing written"))?;
    write_checked_stl(&r.mesh, out, binary, &hints, "the refined mesh")?;
    let mut warnings = raw.warnings.clone();
    if raw.file.hull.units.to_metres() != 1.0 {
        warnings.push(format!(
            "{} is in metres: a ship file reading it needs units = \"m\"",
            out.display()
        ));
    }
    let j = RefineJson {
        hull,
        max_edge_m,
        longest_edge_before_m: r.longest_edge_before_m,
        longest_edge_after_m: r.longest_edge_after_m,
        edges_split: r.edges_split,
        triangles_before: raw.mesh.triangles.len(),
        triangles_after: r.mesh.triangles.len(),
        volume_before_m3: raw.mesh.signed_volume(),
        volume_after_m3: r.mesh.signed_volume(),
        written: relative_to_ship(ship_path, out),
        format: if binary { "binary" } else { "ascii" },
    };
    let stdout = if json {
        json_text(
            "refine",
            &super::check_hull::hull_inputs(ship_path, &raw),
            &warnings,
            &j,
        )? + "\n"
    } else {
        format!(
            "{}\n  {} edge(s) split: longest edge {:.4} m → {:.4} m (limit {} m), triangles {} → \
             {}\n  volume {:.6} m³ → {:.6} m³\n  written to {} ({} STL, metres)\n",
            j.hull,
            j.edges_split,
            j.longest_edge_before_m,
            j.longest_edge_after_m,
            j.max_edge_m,
            j.triangles_before,
            j.triangles_after,
            j.volume_before_m3,
            j.volume_after_m3,
            j.written,
            j.format
        )
    };
    Ok(Outcome::success(
        stdout,
        if json { vec![] } else { warnings },
    ))
}
