//! The ship's own weight (`[lightship]`) and the deadweight items of a condition: masses at
//! fixed centres of gravity, ship frame (x from the AP, y to port, z from the baseline).

use serde::Serialize;

/// The lightship: the ship complete and empty, on which every loading condition is built
/// (the standard conditions of IS Code 2008 Part B 3.4.1).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Lightship {
    pub mass_t: f64,
    pub lcg_m: f64,
    pub vcg_m: f64,
    pub tcg_m: f64,
}

/// One deadweight item of a condition (cargo, stores, crew, …) other than tank contents.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DeadweightItem {
    pub name: String,
    pub mass_t: f64,
    pub lcg_m: f64,
    pub vcg_m: f64,
    pub tcg_m: f64,
}
