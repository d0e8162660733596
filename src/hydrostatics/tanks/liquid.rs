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
use nalgebra::{Point3, Vector3};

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
        let l = self.level_for(att, lo_z, height, target, surface_point, 0.0, volume_m3)?;
        Ok(self.liquid_of(&l.w, &l.placement, height, l.level_m, density_t_m3))
    }
}

/// Where a level search ends: the tank clipped at `level_m`, and the Newton step that
/// remains from there to the level holding the volume (0 when the clip holds it).
struct Level {
    w: WettedIntegrals,
    placement: Placement,
    level_m: f64,
    step_m: f64,
}

/// A slack tank's liquid settled at an attitude, as the moving liquid needs it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SettledCentroid {
    /// Centroid of the liquid, ship frame, m.
    pub centroid_m: Point3<f64>,
    /// Its rate of change with the trim at the same heel, ship frame, m/rad.
    pub per_trim_m: Vector3<f64>,
    /// Centroid of the free surface, ship frame, m: where the search at a nearby attitude
    /// starts.
    pub surface_m: [f64; 3],
}

/// The largest remaining Newton step, as a fraction of the tank's height, that
/// [`TankModel::settled_centroid_near`] closes by the slab of the free surface instead of
/// another clip: the slab's volume and moment are exact to O(step²), ≤ 1e-14 of the
/// tank's.
const SLAB_STEP: f64 = 1e-7;

impl TankModel {
    /// The level between the tank's lowest point `lo_z` and its top `height` holding the
    /// geometric volume `target` at `att`, by Newton steps on the level (the volume's
    /// derivative is the free surface's area) kept inside a bracket that bisection shrinks
    /// when a step would leave it. The search starts from the horizontal plane through
    /// `surface_point` (ship frame) when given. It stops early when the next Newton step is
    /// at most `accept_step_m`, returning that step.
    #[allow(clippy::too_many_arguments)]
    fn level_for(
        &self,
        att: &Attitude,
        lo_z: f64,
        height: f64,
        target: f64,
        surface_point: Option<[f64; 3]>,
        accept_step_m: f64,
        volume_m3: f64,
    ) -> Result<Level, TankError> {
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
                return Ok(Level {
                    w,
                    placement,
                    level_m: h,
                    step_m: 0.0,
                });
            }
            if f < 0.0 {
                lo = h;
            } else {
                hi = h;
            }
            let newton = h - f / w.waterplane_area_m2;
            let inside = newton > lo && newton < hi;
            if inside && (newton - h).abs() <= accept_step_m {
                return Ok(Level {
                    w,
                    placement,
                    level_m: h,
                    step_m: newton - h,
                });
            }
            let next = if inside { newton } else { 0.5 * (lo + hi) };
            if (next - h).abs() <= 1e-13 * height || hi - lo <= 1e-13 * height {
                let (w, placement) = self.below(att, lo_z, next);
                return Ok(Level {
                    w,
                    placement,
                    level_m: next,
                    step_m: 0.0,
                });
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

    /// The centroid of a slack tank's liquid of volume `volume_m3` (strictly between empty
    /// and full) settled at `att`, the search starting from the horizontal plane through
    /// `surface_point` as [`Self::liquid_of_volume_near`]; and its rate of change with the
    /// trim. A last Newton step of at most [`SLAB_STEP`] of the height is closed by the slab
    /// of the free surface it adds (area × step at the surface's centroid) rather than by
    /// another clip.
    ///
    /// The rate: trimming by δθ turns the free surface, relative to the tank, about the
    /// earth-transverse axis through its centroid; the wedges it moves shift the centroid by
    /// (I_XX, I_XY)·δθ / V along the earth X, Y axes (I about the surface's centroid).
    pub fn settled_centroid_near(
        &self,
        att: &Attitude,
        volume_m3: f64,
        surface_point: Option<[f64; 3]>,
    ) -> Result<SettledCentroid, TankError> {
        self.settle_near(att, volume_m3, surface_point, SLAB_STEP)
    }

    /// As [`Self::settled_centroid_near`], the first Newton step that stays inside the
    /// level's bracket closed by the slab whatever its size: usually one clip. Its error is
    /// second order in that step (½·dA/dh·step² of volume); a prediction only, to balance the
    /// hull on before the liquid is settled exactly at the trim found.
    pub fn predicted_centroid_near(
        &self,
        att: &Attitude,
        volume_m3: f64,
        surface_point: Option<[f64; 3]>,
    ) -> Result<SettledCentroid, TankError> {
        self.settle_near(att, volume_m3, surface_point, f64::INFINITY)
    }

    /// The settled centroid, a last Newton step of at most `slab_step` of the height closed
    /// by the slab of the free surface.
    fn settle_near(
        &self,
        att: &Attitude,
        volume_m3: f64,
        surface_point: Option<[f64; 3]>,
        slab_step: f64,
    ) -> Result<SettledCentroid, TankError> {
        let target = volume_m3 / self.permeability;
        if !(target > 0.0 && target < self.volume_m3) {
            return Err(TankError::BadAmount {
                tank: self.name.clone(),
                what: "slack volume",
                value: volume_m3,
            });
        }
        let (lo_z, hi_z) = self.extent(att);
        let height = hi_z - lo_z;
        let l = self.level_for(
            att,
            lo_z,
            height,
            target,
            surface_point,
            slab_step * height,
            volume_m3,
        )?;
        let w = &l.w;
        let a = w.waterplane_area_m2;
        let [fx, fy] = if a > 0.0 { w.flotation() } else { [0.0, 0.0] };
        let slab = a * l.step_m;
        let v = w.volume_m3 + slab;
        let m = Vector3::from(w.volume_moment) + slab * Vector3::new(fx, fy, 0.5 * l.step_m);
        let centroid_m = l.placement.to_body(&Point3::from(m / v));
        let (ixx, ixy) = if a > 0.0 {
            (
                w.waterplane_second[0] - a * fx * fx,
                w.waterplane_second[2] - a * fx * fy,
            )
        } else {
            (0.0, 0.0)
        };
        let per_trim_m = l.placement.rotation.transpose() * Vector3::new(ixx / v, ixy / v, 0.0);
        let s = l.placement.to_body(&Point3::new(fx, fy, l.step_m));
        Ok(SettledCentroid {
            centroid_m,
            per_trim_m,
            surface_m: [s.x, s.y, s.z],
        })
    }
}
