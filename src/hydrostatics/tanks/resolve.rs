//! A ship whose conditions are built from parts, resolved for the engine: each condition's
//! loading table is summed (tank contents at even keel, [`TankTrim::EvenKeel`]) and the
//! condition handed on in the direct form — displacement, LCG, TCG, KG solid and ΣFSM — so
//! every stage downstream reads it as any other condition. With `free_surface = "shift"` the
//! GZ curve also moves the liquid ([`super::shift`]; [`shift_for`]).

use super::error::TankError;
use super::loading_table::{loading_table, LoadingTable, TankTrim};
use super::model::TankModel;
use super::shift::LiquidShift;
use crate::ship::span::LineCol;
use crate::ship::{load_ship_with_tanks, FreeSurfaceMode, PartsCondition, Ship, ShipError};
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

/// The loading table of `parts` on `ship` (tank contents at even keel).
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
    loading_table(
        light,
        models,
        parts,
        TankTrim::EvenKeel,
        ship.particulars.lpp_m,
    )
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
