//! `intact gz`: the righting-lever curve of a loading condition.

use super::opt;
use crate::cli::Outcome;
use crate::hydrostatics::condition::{condition_gz, hull_model, resolve};
use crate::hydrostatics::gz::GzResult;
use crate::ship::load_ship;
use serde::Serialize;
use std::fmt::Write;
use std::path::Path;

/// The JSON record, with exactly the documented keys.
#[derive(Serialize)]
struct GzJson<'a> {
    heel_deg: &'a [f64],
    gz_m: &'a [f64],
    kn_m: &'a [f64],
    draft_m: &'a [f64],
    trim_m: &'a [f64],
    gm_m: f64,
    max_gz_m: f64,
    angle_max_gz_deg: f64,
    angle_vanishing_deg: Option<f64>,
    deck_edge_immersion_deg: Option<f64>,
    downflooding_deg: Option<f64>,
    area_0_30_mrad: Option<f64>,
    area_0_40_mrad: Option<f64>,
    area_30_40_mrad: Option<f64>,
}

pub fn run(
    ship_path: &Path,
    condition: &str,
    heels_deg: &[f64],
    free_trim: bool,
    json: bool,
) -> anyhow::Result<Outcome> {
    let ship = load_ship(ship_path)?;
    let hull = hull_model(&ship);
    let cond = ship.condition(condition)?;
    let rc = resolve(&ship, &hull, cond)?;
    let (r, w) = condition_gz(&hull, cond, &rc, heels_deg, free_trim)?;
    let mut warnings = ship.warnings.clone();
    warnings.extend(w);
    let c = &r.curve;
    let stdout = if json {
        serde_json::to_string_pretty(&GzJson {
            heel_deg: &c.heel_deg,
            gz_m: &c.gz_m,
            kn_m: &c.kn_m,
            draft_m: &c.draft_m,
            trim_m: &c.trim_m,
            gm_m: c.gm_m,
            max_gz_m: c.max_gz_m,
            angle_max_gz_deg: c.angle_max_gz_deg,
            angle_vanishing_deg: c.angle_vanishing_deg,
            deck_edge_immersion_deg: c.deck_edge_immersion_deg,
            downflooding_deg: c.downflooding_deg,
            area_0_30_mrad: c.area_0_30_mrad,
            area_0_40_mrad: c.area_0_40_mrad,
            area_30_40_mrad: c.area_30_40_mrad,
        })?
    } else {
        text(&ship.name, &rc.name, rc.kg_fluid_m, &r)
    };
    Ok(Outcome::success(stdout + "\n", warnings))
}

fn text(ship: &str, cond: &str, kg: f64, r: &GzResult) -> String {
    let c = &r.curve;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{ship} — GZ curve, condition {cond:?} ({} trim), Δ {:.1} t, KG (fluid) {kg:.3} m, GM {:.4} m",
        if c.free_trim { "free" } else { "fixed" },
        c.displacement_t,
        c.gm_m
    );
    let _ = writeln!(
        s,
        "{:>8} {:>9} {:>9} {:>9} {:>9} {:>5}",
        "heel [°]", "GZ [m]", "KN [m]", "T [m]", "trim [m]", "iter"
    );
    for (i, p) in r.points.iter().enumerate() {
        let _ = writeln!(
            s,
            "{:>8.2} {:>9.4} {:>9.4} {:>9.4} {:>9.4} {:>5}",
            p.heel_deg, p.gz_m, c.kn_m[i], p.draft_m, p.trim_m, p.iterations
        );
    }
    let _ = writeln!(
        s,
        "  max GZ                 {:.4} m at {:.2}°",
        c.max_gz_m, c.angle_max_gz_deg
    );
    let _ = writeln!(
        s,
        "  angle of vanishing     {} °",
        opt(c.angle_vanishing_deg, 2)
    );
    let _ = writeln!(
        s,
        "  deck-edge immersion    {} °",
        opt(c.deck_edge_immersion_deg, 2)
    );
    let fl = match (&c.downflooding_deg, &c.downflooding_opening) {
        (Some(a), Some(n)) => format!("{a:.2} ° ({n})"),
        _ => "— (no opening immerses)".into(),
    };
    let _ = writeln!(s, "  down-flooding          {fl}");
    let _ = writeln!(
        s,
        "  areas 0–30 / 0–40 / 30–40   {} / {} / {} m·rad",
        opt(c.area_0_30_mrad, 4),
        opt(c.area_0_40_mrad, 4),
        opt(c.area_30_40_mrad, 4)
    );
    let _ = writeln!(s, "  (GZ between points: {})", c.interpolation);
    let _ = writeln!(
        s,
        "  solver: at most {} Newton iterations per heel",
        r.max_iterations_used
    );
    s
}
