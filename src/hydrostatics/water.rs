//! The water the hull floats in: calm, or (for GM and GZ in waves) a wave surface. Every
//! equilibrium and GZ calculation takes it, so the same solver serves both.

use super::integrals::{PreparedHull, WettedIntegrals};
use super::pose::FloatingPosition;
pub use super::wave::LongitudinalWave;

/// The free surface.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Water {
    /// Still water, the plane Z = 0.
    #[default]
    Calm,
    /// A regular longitudinal wave, hydrostatic pressure below its profile ([`super::wave`]).
    Wave(LongitudinalWave),
}

impl PreparedHull {
    /// Integrals of the hull below the free surface `water`.
    pub fn integrate_in(&self, pos: &FloatingPosition, water: &Water) -> WettedIntegrals {
        match water {
            Water::Calm => self.integrate(pos),
            Water::Wave(w) => self.integrate_wave(pos, w),
        }
    }
}
