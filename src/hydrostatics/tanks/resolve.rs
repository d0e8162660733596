//! A ship whose conditions are built from parts, resolved for the engine: each condition's
//! loading table is summed (tank contents at the condition's equilibrium trim) and the
//! condition handed on in the direct form — displacement, LCG, TCG, KG solid and ΣFSM — so
//! every stage downstream reads it as any other condition. With `free_surface = "shift"` the
//! GZ curve also moves the liquid ([`super::shift`]; [`shift_for`]).

use super::error::TankError;
use super::loading_table::{loading_table, LoadingTable, TankTrim};
use super::model::TankModel;
use super::shift::LiquidShift;
use crate::hydrostatics::condition::hull_model;
use crate::hydrostatics::gz::{upright_equilibrium, Loading};
use crate::ship::span::LineCol;
use crate::ship::{load_ship_with_tanks, FreeSurfaceMode, PartsCondition, Ship, ShipError};
use nalgebra::Point3;
use std::path::{Path, PathBuf};
use thiserror::Error;

#[derive(Debug, Error)]
pub enum LoadError {
    #[error(transparent)]
    Ship(#[from] ShipError),
    #[error("{}: condition '{condition}': {source}", location(.path, *.at))]
    Tank {
        path: PathBuf,
        condition: String,
        at: Option<LineCol>,
        source: Box<TankError>,
    },
}

fn location(path: &Path, at: Option<LineCol>) -> String {
    match at {
        Some(LineCol { line, column }) => format!("{}:{line}:{column}", path.display()),
        None => path.display().to_string(),
    }
}

/// Every tank of `ship` prepared for the engine.
pub fn tank_models(ship: &Ship) -> Vec<TankModel> {
    ship.loading
        .tanks
        .iter()
        .map(TankModel::from_tank)
        .collect()
}

/// Most tables of one condition while its trim settles ([`parts_table`]).
const MAX_TRIM_TABLES: usize = 30;

/// The loading table of `parts` on `ship`, its tank contents at the condition's own upright
/// equilibrium trim (the booklet's convention): the table at even keel floats at a trim, the
/// tanks are computed again there, and so on until the trim stays within 1e-9·Lpp (the
/// liquid's longitudinal shift is small beside the hull's trimming moment). A ship that
/// floats at even keel within that keeps the even-keel table. When even the even-keel table
/// cannot float upright, that table is returned and every command reports the balance's
/// error as for any condition.
pub fn parts_table(
    ship: &Ship,
    models: &[TankModel],
    parts: &PartsCondition,
) -> Result<LoadingTable, TankError> {
    let light = ship
        .loading
        .lightship
        .as_ref()
        .ok_or_else(|| TankError::NoLightship {
            condition: parts.name.clone(),
        })?;
    let lpp = ship.particulars.lpp_m;
    let table = |trim| loading_table(light, models, parts, trim, lpp);
    let hull = hull_model(ship);
    let tol_m = 1e-9 * lpp.max(1.0);
    let mut t = table(TankTrim::EvenKeel)?;
    let mut trim_m = 0.0;
    for pass in 0..MAX_TRIM_TABLES {
        let c = t.totals().condition(parts);
        let loading = Loading {
            displacement_t: t.displacement_t,
            water_density_t_m3: c.water_density_t_m3,
            gravity: Point3::new(t.lcg_m, t.tcg_m, t.kg_fluid_m),
            deck_immersion_allowed: c.deck_immersion_allowed,
        };
        let up = match upright_equilibrium(&hull, &loading) {
            Ok(up) => up,
            Err(_) if pass == 0 => return Ok(t),
            Err(e) => {
                return Err(TankError::NoTrim {
                    condition: parts.name.clone(),
                    trim_m,
                    reason: e.to_string(),
                })
            }
        };
        let floats_m = lpp * up.position.trim_rad.tan();
        if (floats_m - trim_m).abs() <= tol_m {
            return Ok(t);
        }
        trim_m = floats_m;
        t = table(TankTrim::ConditionTrim { trim_m })?;
    }
    Err(TankError::NoTrim {
        condition: parts.name.clone(),
        trim_m,
        reason: format!("the trim still moved after {MAX_TRIM_TABLES} tables"),
    })
}

/// Reads the ship file at `path` as [`load_ship_with_tanks`] does, and adds every condition
/// built from parts to [`Ship::conditions`] in the direct form, all in the file's order.
pub fn load_ship(path: &Path) -> Result<Ship, LoadError> {
    let mut ship = load_ship_with_tanks(path)?;
    let models = tank_models(&ship);
    let mut resolved = Vec::with_capacity(ship.loading.conditions.len());
    for parts in &ship.loading.conditions {
        let err = |source| LoadError::Tank {
            path: path.to_path_buf(),
            condition: parts.name.clone(),
            at: parts.at,
            source: Box::new(source),
        };
        let t = parts_table(&ship, &models, parts).map_err(err)?;
        resolved.push(t.totals().condition(parts));
    }
    ship.conditions.extend(resolved);
    let order = &ship.loading.condition_order;
    let place = |name: &str| order.iter().position(|n| n == name).unwrap_or(order.len());
    ship.conditions.sort_by_key(|c| place(&c.name));
    Ok(ship)
}

/// The moving liquid of the condition called `name`, when it is built from parts with
/// `free_surface = "shift"` and has a slack tank; `None` otherwise.
pub fn shift_for(ship: &Ship, name: &str) -> Result<Option<LiquidShift>, TankError> {
    let Some(parts) = ship.loading.condition(name) else {
        return Ok(None);
    };
    if parts.free_surface != FreeSurfaceMode::Shift {
        return Ok(None);
    }
    let models = tank_models(ship);
    let t = parts_table(ship, &models, parts)?;
    LiquidShift::new(&models, &t, ship.particulars.lpp_m)
}
