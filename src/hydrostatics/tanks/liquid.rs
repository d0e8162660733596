//! The liquid in a tank at a given attitude of the ship: below a horizontal free surface, at
//! a sounding or holding a volume.
//!
//! The liquid fills the permeability μ of the tank's volume uniformly, so its volume, mass
//! and free-surface moment are μ times the clipped tank's, and its centroid is the clipped
//! tank's. The free-surface moment is ρ·μ·i_t, with i_t the second moment of the free
//! surface about its own centroidal axis parallel to the ship's x axis (IS Code 2008
//! Part B 3.1, A.749(18) 3.3); scaled by μ as the liquid is, it stays the small-angle limit of
//! the liquid's shift. A tank filled to its top has no free surface.

use super::error::TankError;
use super::model::{Attitude, TankModel};
use crate::hydrostatics::integrals::WettedIntegrals;
use crate::hydrostatics::pose::Placement;
use nalgebra::Point3;

/// The liquid in one tank.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Liquid {
    /// Height of the free surface above the tank's lowest point, along the vertical, m.
    pub sounding_m: f64,
    /// Height of the tank's highest point above the free surface, m.
    pub ullage_m: f64,
    /// Liquid volume (μ × the clipped tank's), m³.
    pub volume_m3: f64,
    pub mass_t: f64,
    /// Centroid, ship frame (x from the AP, y to port, z from the baseline); `None` when empty.
    pub centroid_m: Option<[f64; 3]>,
    /// Area of the free surface (0 when empty or full), m².
    pub free_surface_area_m2: f64,
    /// Its second moment about its centroidal axis parallel to the ship's x axis, m⁴.
    pub i_t_m4: f64,
    /// ρ·μ·i_t, t·m.
    pub fsm_tm: f64,
    /// Centroid of the free surface, ship frame; `None` when there is none.
    pub surface_centroid_m: Option<[f64; 3]>,
}

impl TankModel {
    /// The liquid of density `density_t_m3` with its surface `sounding_m` above the tank's
    /// lowest point at `att`.
    pub fn liquid_at_sounding(
        &self,
        att: &Attitude,
        sounding_m: f64,
        density_t_m3: f64,
    ) -> Result<Liquid, TankError> {
        let (lo, hi) = self.extent(att);
        let height_m = hi - lo;
        if !(sounding_m.is_finite() && sounding_m >= 0.0) {
            return Err(TankError::BadAmount {
                tank: self.name.clone(),
                what: "sounding",
                value: sounding_m,
            });
        }
        if sounding_m > height_m * (1.0 + 1e-12) {
            return Err(TankError::SoundingAboveTank {
                tank: self.name.clone(),
                sounding_m,
                height_m,
                trim_deg: att.trim_rad.to_degrees(),
            });
        }
        Ok(self.liquid_at_level(att, lo, height_m, sounding_m.min(height_m), density_t_m3))
    }

    fn liquid_at_level(
        &self,
        att: &Attitude,
        lowest: f64,
        height_m: f64,
        level_m: f64,
        density_t_m3: f64,
    ) -> Liquid {
        let (w, placement) = self.below(att, lowest, level_m);
        self.liquid_of(&w, &placement, height_m, level_m, density_t_m3)
    }

    /// The liquid below the surface `level_m` whose clipped tank is `w`.
    fn liquid_of(
        &self,
        w: &WettedIntegrals,
        placement: &Placement,
        height_m: f64,
        level_m: f64,
        density_t_m3: f64,
    ) -> Liquid {
        let mu = self.permeability;
        let full = level_m >= height_m;
        let volume_m3 = if full {
            self.volume_m3
        } else {
            w.volume_m3.max(0.0)
        } * mu;
        let centroid_m = (w.volume_m3 > 0.0).then(|| {
            let c = placement.to_body(&w.centroid());
            [c.x, c.y, c.z]
        });
        let (area, i_t) = if full || w.waterplane_area_m2 <= 0.0 {
            (0.0, 0.0)
        } else {
            (w.waterplane_area_m2, w.transverse_inertia_m4())
        };
        let surface_centroid_m = (area > 0.0).then(|| {
            let [x, y] = w.flotation();
            let c = placement.to_body(&Point3::new(x, y, 0.0));
            [c.x, c.y, c.z]
        });
        Liquid {
            sounding_m: level_m,
            ullage_m: height_m - level_m,
            volume_m3,
            mass_t: density_t_m3 * volume_m3,
            centroid_m,
            free_surface_area_m2: area,
            i_t_m4: i_t,
            fsm_tm: density_t_m3 * mu * i_t,
            surface_centroid_m,
        }
    }

    /// The liquid of density `density_t_m3` and volume `volume_m3` (≤ the capacity) settled
    /// at `att`: its surface is the horizontal plane holding that volume, found by Newton
    /// steps on the level (the volume's derivative is the free surface's area), kept inside a
    /// bracket that bisection shrinks when a step would leave it.
    pub fn liquid_of_volume(
        &self,
        att: &Attitude,
        volume_m3: f64,
        density_t_m3: f64,
    ) -> Result<Liquid, TankError> {
        self.liquid_of_volume_near(att, volume_m3, density_t_m3, None)
    }

    /// As [`Self::liquid_of_volume`], the search starting from the horizontal plane through
    /// `surface_point` (ship frame), e.g. the centroid of the free surface at a nearby
    /// attitude: a wall-sided tank's free surface turns about it.
    pub fn liquid_of_volume_near(
        &self,
        att: &Attitude,
        volume_m3: f64,
        density_t_m3: f64,
        surface_point: Option<[f64; 3]>,
    ) -> Result<Liquid, TankError> {
        if !(volume_m3.is_finite() && volume_m3 >= 0.0) {
            return Err(TankError::BadAmount {
                tank: self.name.clone(),
                what: "volume",
                value: volume_m3,
            });
        }
        let cap = self.capacity_m3();
        if volume_m3 > cap * (1.0 + 1e-9) {
            return Err(TankError::AboveCapacity {
                tank: self.name.clone(),
                volume_m3,
                capacity_m3: cap,
            });
        }
        let (lo_z, hi_z) = self.extent(att);
        let height = hi_z - lo_z;
        let target = volume_m3 / self.permeability;
        let at = |level: f64| self.liquid_at_level(att, lo_z, height, level, density_t_m3);
        if target <= 0.0 {
            return Ok(at(0.0));
        }
        if target >= self.volume_m3 {
            return Ok(at(height));
        }
        let (mut lo, mut hi) = (0.0, height);
        let hint = surface_point.map(|p| {
            let r = crate::hydrostatics::pose::FloatingPosition {
                heel_rad: att.heel_rad,
                trim_rad: att.trim_rad,
                depth_m: 0.0,
            }
            .rotation();
            let v = Point3::from(p) - self.reference();
            (r.row(2) * v)[0] - lo_z
        });
        let mut h = match hint {
            Some(h) if h > 0.0 && h < height => h,
            _ => height * target / self.volume_m3,
        };
        const MAX_STEPS: usize = 100;
        for _ in 0..MAX_STEPS {
            let (w, placement) = self.below(att, lo_z, h);
            let f = w.volume_m3 - target;
            if f.abs() <= 1e-14 * self.volume_m3 {
                return Ok(self.liquid_of(&w, &placement, height, h, density_t_m3));
            }
            if f < 0.0 {
                lo = h;
            } else {
                hi = h;
            }
            let newton = h - f / w.waterplane_area_m2;
            let next = if newton > lo && newton < hi {
                newton
            } else {
                0.5 * (lo + hi)
            };
            if (next - h).abs() <= 1e-13 * height || hi - lo <= 1e-13 * height {
                return Ok(at(next));
            }
            h = next;
        }
        Err(TankError::NoLevel {
            tank: self.name.clone(),
            volume_m3,
            heel_deg: att.heel_rad.to_degrees(),
            trim_deg: att.trim_rad.to_degrees(),
            iterations: MAX_STEPS,
        })
    }
}
