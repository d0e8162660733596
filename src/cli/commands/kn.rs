//! `intact kn`: KN cross curves.

use crate::cli::json::json_text;
use crate::cli::Outcome;
use intact::assessment::inputs::ship_input_files;
use intact::hydrostatics::condition::hull_model;
use intact::hydrostatics::table::kn_cross_curves;
use intact::hydrostatics::tanks::load_ship;
use std::fmt::Write;
use std::path::Path;

pub fn run(
    ship_path: &Path,
    displacements_t: &[f64],
    heels_deg: &[f64],
    lcg_m: Option<f64>,
    density: f64,
    json: bool,
) -> anyhow::Result<Outcome> {
    let ship = load_ship(ship_path)?;
    let hull = hull_model(&ship);
    let t = kn_cross_curves(&hull, displacements_t, heels_deg, density, lcg_m)?;
    let stdout = if json {
        json_text("kn", &ship_input_files(&ship), &ship.warnings, &t)?
    } else {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "{} — KN cross curves [m], water {density} t/m³\n  G at the keel (KG = {} m); {}; trim at heel {}",
            ship.name, t.kg_m, t.lcg_basis, t.trim_at_heel
        );
        let _ = write!(
            s,
            "{:>10} {:>8} {:>8} {:>8}",
            "Δ [t]", "LCG [m]", "T [m]", "trim [m]"
        );
        for h in &t.heel_deg {
            let _ = write!(s, " {:>7}", format!("{h}°"));
        }
        let _ = writeln!(s);
        for r in &t.rows {
            let _ = write!(
                s,
                "{:>10.1} {:>8.3} {:>8.3} {:>8.3}",
                r.displacement_t, r.lcg_m, r.draft_m, r.trim_m
            );
            for k in &r.kn_m {
                let _ = write!(s, " {k:>7.3}");
            }
            let _ = writeln!(s);
        }
        s
    };
    Ok(Outcome::success(stdout + "\n", ship.warnings.clone()))
}
