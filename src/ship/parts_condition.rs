//! A loading condition built from the lightship, deadweight items and tank contents, instead
//! of a displacement and a centre of gravity given directly.

use super::lightship::DeadweightItem;
use super::settings::ConditionSettings;
use super::span::LineCol;
use serde::Serialize;

/// How much liquid a tank holds, as the condition gives it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum TankAmount {
    /// Fraction of the tank's capacity (0 … 1).
    Fill(f64),
    /// Height of the liquid surface above the tank's lowest point, m.
    SoundingM(f64),
    /// Mass of liquid, t.
    MassT(f64),
}

/// One entry of a condition's `tanks`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TankFill {
    pub tank: String,
    pub amount: TankAmount,
    /// Density of this content, t/m³, when it is not the tank's usual one.
    pub density_t_m3: Option<f64>,
    /// Factor on the amount's volume: 1, or a derived condition's `consumables` for a
    /// consumable tank it takes from its base.
    pub scale: f64,
    #[serde(skip)]
    pub at: Option<LineCol>,
}

/// How slack tanks act on stability.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum FreeSurfaceMode {
    /// Each slack tank's free-surface moment raises G (IS Code 2008 Part B 3.1, the
    /// solid-equivalent method).
    Fsm,
    /// The liquid moves at every heel and trim: its centroid where it settles.
    Shift,
}

/// Where a derived condition comes from.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Derivation {
    /// The condition it is derived from.
    pub base: String,
    /// Factor on the base's consumable tanks (e.g. 0.10 for arrival with 10 % consumables).
    pub consumables: Option<f64>,
}

/// A `[[condition]]` given as lightship + items + tanks (derived ones already expanded: their
/// items and tanks are the complete lists).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PartsCondition {
    pub name: String,
    pub items: Vec<DeadweightItem>,
    pub tanks: Vec<TankFill>,
    pub free_surface: FreeSurfaceMode,
    pub derived_from: Option<Derivation>,
    pub settings: ConditionSettings,
    #[serde(skip)]
    pub at: Option<LineCol>,
}
