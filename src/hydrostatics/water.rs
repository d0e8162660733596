//! The water the hull floats in: calm, or (for GM and GZ in waves) a wave surface. Every
//! equilibrium and GZ calculation takes it, so the same solver serves both.

use super::integrals::{PreparedHull, WettedIntegrals};
use super::pose::FloatingPosition;

/// The free surface.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Water {
    /// Still water, the plane Z = 0.
    #[default]
    Calm,
}

impl PreparedHull {
    /// Integrals of the hull below the free surface `water`.
    pub fn integrate_in(&self, pos: &FloatingPosition, water: &Water) -> WettedIntegrals {
        match water {
            Water::Calm => self.integrate(pos),
        }
    }
}
