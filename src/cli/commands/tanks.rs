//! `intact tanks`: capacity and sounding tables of the ship's tanks.

use crate::cli::json::json_text;
use crate::cli::Outcome;
use anyhow::bail;
use intact::assessment::inputs::ship_input_files;
use intact::hydrostatics::tanks::{default_soundings, sounding_table, SoundingTable, TankModel};
use intact::ship::load_ship_with_tanks;
use rayon::prelude::*;
use serde::Serialize;
use std::fmt::Write;
use std::path::Path;

#[derive(Serialize, schemars::JsonSchema)]
pub(crate) struct TankTables<'a> {
    ship: &'a str,
    /// T_fwd − T_aft, m.
    trim_m: f64,
    tanks: Vec<SoundingTable>,
}

pub fn run(
    ship_path: &Path,
    tank: Option<&str>,
    soundings_m: Option<&[f64]>,
    trim_m: f64,
    json: bool,
) -> anyhow::Result<Outcome> {
    let ship = load_ship_with_tanks(ship_path)?;
    let tanks = &ship.loading.tanks;
    if tanks.is_empty() {
        bail!(
            "{}: the ship file has no [[tank]] table",
            ship_path.display()
        );
    }
    let depth = ship.particulars.depth_m;
    if trim_m.abs() > depth {
        bail!(
            "--trim {trim_m}: at most the moulded depth ({depth} m) either way: beyond it one \
             end of the ship is out of the water and the other over the deck"
        );
    }
    let selected: Vec<_> = match tank {
        Some(name) => match ship.loading.tank(name) {
            Some(t) => vec![t],
            None => bail!(
                "{}: no tank named '{name}'; the tanks are {}",
                ship_path.display(),
                tanks
                    .iter()
                    .map(|t| format!("'{}'", t.spec.name))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        },
        None => tanks.iter().collect(),
    };
    let lpp = ship.particulars.lpp_m;
    let att = intact::hydrostatics::tanks::Attitude::trimmed(trim_m, lpp);
    let tables = selected
        .par_iter()
        .map(|t| {
            let model = TankModel::from_tank(t);
            let rows = match soundings_m {
                Some(s) => s.to_vec(),
                None => default_soundings(model.height_m(&att)),
            };
            sounding_table(&model, trim_m, lpp, &rows)
        })
        .collect::<Result<Vec<_>, _>>()?;
    let stdout = if json {
        json_text(
            "tanks",
            &ship_input_files(&ship),
            &ship.warnings,
            &TankTables {
                ship: &ship.name,
                trim_m,
                tanks: tables,
            },
        )? + "\n"
    } else {
        text(&ship.name, trim_m, &tables)
    };
    Ok(Outcome::success(stdout, ship.warnings.clone()))
}

fn text(ship: &str, trim_m: f64, tables: &[SoundingTable]) -> String {
    let mut s = String::new();
    let attitude = if trim_m == 0.0 {
        "even keel".to_string()
    } else {
        format!("trim {trim_m:.3} m (T_fwd − T_aft)")
    };
    let _ = writeln!(s, "{ship} — tank tables, {attitude}");
    for t in tables {
        let _ = writeln!(
            s,
            "\n{}{}: capacity {:.3} m³ = {:.3} t at {} t/m³, permeability {}, height {:.3} m",
            t.name,
            t.content
                .as_deref()
                .map(|c| format!(" ({c})"))
                .unwrap_or_default(),
            t.capacity_m3,
            t.capacity_t,
            t.density_t_m3,
            t.permeability,
            t.height_m
        );
        let _ = writeln!(
            s,
            "  {:>10} {:>9} {:>11} {:>10} {:>8} {:>8} {:>8} {:>10}",
            "sound. [m]",
            "ull. [m]",
            "vol. [m³]",
            "mass [t]",
            "LCG [m]",
            "TCG [m]",
            "VCG [m]",
            "FSM [t·m]"
        );
        for r in &t.rows {
            let _ = writeln!(
                s,
                "  {:>10.3} {:>9.3} {:>11.3} {:>10.3} {:>8} {:>8} {:>8} {:>10.3}",
                r.sounding_m,
                r.ullage_m,
                r.volume_m3,
                r.mass_t,
                super::opt(r.lcg_m, 3),
                super::opt(r.tcg_m, 3),
                super::opt(r.vcg_m, 3),
                r.fsm_tm
            );
        }
    }
    s
}
