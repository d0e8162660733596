//! `intact gz`: the righting-lever curve of a loading condition.

use super::opt;
use crate::cli::json::json_text;
use crate::cli::Outcome;
use intact::assessment::inputs::ship_input_files;
use intact::hydrostatics::condition::{condition_gz, hull_model, resolve};
use intact::hydrostatics::curve::{
    GzCurve, ImmersionStatus, LollStatus, MaxGzStatus, VanishingStatus,
};
use intact::hydrostatics::gz::GzResult;
use intact::hydrostatics::tanks::load_ship;
use serde::Serialize;
use std::fmt::Write;
use std::path::Path;

/// The JSON record, with exactly the documented keys.
#[derive(Serialize, schemars::JsonSchema)]
pub(crate) struct GzJson<'a> {
    heel_deg: &'a [f64],
    gz_m: &'a [f64],
    kn_m: &'a [f64],
    draft_m: &'a [f64],
    trim_m: &'a [f64],
    gm_m: f64,
    max_gz_m: Option<f64>,
    angle_max_gz_deg: Option<f64>,
    max_gz_status: MaxGzStatus,
    angle_vanishing_deg: Option<f64>,
    angle_vanishing_status: VanishingStatus,
    deck_edge_immersion_deg: Option<f64>,
    deck_edge_immersion_status: ImmersionStatus,
    downflooding_deg: Option<f64>,
    downflooding_status: ImmersionStatus,
    angle_of_loll_deg: Option<f64>,
    loll_status: LollStatus,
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
        json_text(
            "gz",
            &ship_input_files(&ship),
            &warnings,
            &GzJson {
                heel_deg: &c.heel_deg,
                gz_m: &c.gz_m,
                kn_m: &c.kn_m,
                draft_m: &c.draft_m,
                trim_m: &c.trim_m,
                gm_m: c.gm_m,
                max_gz_m: Some(c.max_gz_m).filter(|v| v.is_finite()),
                angle_max_gz_deg: Some(c.angle_max_gz_deg).filter(|v| v.is_finite()),
                max_gz_status: c.max_gz_status,
                angle_vanishing_deg: c.angle_vanishing_deg,
                angle_vanishing_status: c.angle_vanishing_status,
                deck_edge_immersion_deg: c.deck_edge_immersion_deg,
                deck_edge_immersion_status: c.deck_edge_immersion_status,
                downflooding_deg: c.downflooding_deg,
                downflooding_status: c.downflooding_status,
                angle_of_loll_deg: c.angle_of_loll_deg,
                loll_status: c.loll_status,
                area_0_30_mrad: c.area_0_30_mrad,
                area_0_40_mrad: c.area_0_40_mrad,
                area_30_40_mrad: c.area_30_40_mrad,
            },
        )?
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
    for line in angle_lines(c) {
        let _ = writeln!(s, "  {line}");
    }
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

/// The curve's characteristic angles as text, each with its status when it has no value
/// (shared by `gz` and `gz-wave`; never prints a number that was not computed).
pub(crate) fn angle_lines(c: &GzCurve) -> Vec<String> {
    let deg = |v: Option<f64>, why: &str| match v {
        Some(a) => format!("{a:.2}°"),
        None => format!("— ({why})"),
    };
    let max = match c.max_gz_status {
        MaxGzStatus::NoPositiveHeels => format!("— ({})", c.max_gz_status.describe()),
        MaxGzStatus::Found => format!("{:.4} m at {:.2}°", c.max_gz_m, c.angle_max_gz_deg),
        s => format!(
            "{:.4} m at {:.2}° ({})",
            c.max_gz_m,
            c.angle_max_gz_deg,
            s.describe()
        ),
    };
    let immersion = |v: Option<f64>, s: ImmersionStatus| match (v, s) {
        (Some(a), ImmersionStatus::ImmersedUpright) => format!("{a:.2}° ({})", s.describe()),
        (v, s) => deg(v, s.describe()),
    };
    let fl = match (&c.downflooding_deg, &c.downflooding_opening) {
        (Some(_), Some(n)) => format!(
            "{} ({n})",
            immersion(c.downflooding_deg, c.downflooding_status)
        ),
        _ => immersion(c.downflooding_deg, c.downflooding_status),
    };
    let loll = match (c.loll_status, c.angle_of_loll_deg) {
        (LollStatus::Loll, Some(a)) => format!(
            "{a:.2}° (GM {:.4} m ≤ 0: the ship lolls; an assessment measures the criteria from this angle)",
            c.gm_m
        ),
        (s, _) => s.describe().to_string(),
    };
    vec![
        format!("max GZ                 {max}"),
        format!(
            "angle of vanishing     {}",
            deg(c.angle_vanishing_deg, c.angle_vanishing_status.describe())
        ),
        format!(
            "deck-edge immersion    {}",
            immersion(c.deck_edge_immersion_deg, c.deck_edge_immersion_status)
        ),
        format!("down-flooding          {fl}"),
        format!("angle of loll          {loll}"),
    ]
}
