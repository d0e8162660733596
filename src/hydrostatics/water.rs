//! The water the hull floats in: calm, or (for GM and GZ in waves) a wave surface. Every
//! equilibrium and GZ calculation takes it, so the same solver serves both.

use super::froude_krylov::FkPressure;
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
    /// The same wave with the linear wave pressure stretched to the surface (the Smith
    /// effect, [`super::froude_krylov::FkPressure::Linear`]): the "volume" and its horizontal
    /// moments are the vertical pressure force and its moments over ρg. ∫Z dV stays the
    /// hydrostatic one below the profile: it feeds only the Newton Jacobian, and GM in this
    /// water must come from the GZ slope, not from KB + BM.
    WaveSmith(LongitudinalWave),
}

impl Water {
    /// Highest elevation of the surface above Z = 0, m.
    pub(crate) fn max_elevation_m(&self) -> f64 {
        match self {
            Water::Calm => 0.0,
            Water::Wave(w) | Water::WaveSmith(w) => 0.5 * w.height_m,
        }
    }
}

impl PreparedHull {
    /// Integrals of the hull below the free surface `water`.
    pub(crate) fn integrate_in(&self, pos: &FloatingPosition, water: &Water) -> WettedIntegrals {
        match water {
            Water::Calm => self.integrate(pos),
            Water::Wave(w) => self.integrate_wave(pos, w),
            Water::WaveSmith(w) => {
                let mut i = self.integrate_wave(pos, w);
                let p = self.pressure_loads(pos, w, FkPressure::Linear);
                i.volume_m3 = p.force_m3[2];
                i.volume_moment[0] = p.vertical_moment_m4[0];
                i.volume_moment[1] = p.vertical_moment_m4[1];
                i
            }
        }
    }
}
