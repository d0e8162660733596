//! A tank as the ship file gives it (`[[tank]]`): its shape, the fraction of it the liquid
//! can fill, and its usual content.

use super::parse::LengthUnit;
use super::span::LineCol;
use crate::geometry::AxisBox;
use serde::Serialize;
use std::path::PathBuf;

/// Where a tank's geometry comes from.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum TankShape {
    /// A compartment bounded by planes and by the hull: the box ∩ the hull.
    Box { bounds: AxisBox },
    /// A closed mesh of the tank (STL), read and checked like the hull; path as written in
    /// the ship file (resolved against its folder when read).
    Mesh { path: PathBuf, units: LengthUnit },
}

/// One `[[tank]]` table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TankSpec {
    pub name: String,
    pub shape: TankShape,
    /// Fraction of the tank's volume the liquid can occupy (internal structure takes the rest).
    pub permeability: f64,
    /// Density of its usual content, t/m³ (a condition may give another).
    pub density_t_m3: f64,
    pub content: Option<String>,
    /// Consumables (fuel, fresh water, stores): scaled by a derived condition's `consumables`.
    pub consumable: bool,
    /// Where the shape (`box` or `mesh`) is written, for errors found once it is built.
    #[serde(skip)]
    pub at: Option<LineCol>,
}
