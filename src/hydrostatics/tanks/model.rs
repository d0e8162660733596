//! A tank prepared for the exact engine, and the attitude of the ship it is seen at.

use crate::geometry::Mesh;
use crate::hydrostatics::integrals::{PreparedHull, WettedIntegrals};
use crate::hydrostatics::pose::{FloatingPosition, Placement};
use crate::ship::Tank;
use nalgebra::Point3;

/// The ship's heel and trim (crate conventions: heel first, then trim; positive heel puts
/// starboard down, positive trim bow down).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Attitude {
    pub heel_rad: f64,
    pub trim_rad: f64,
}

impl Attitude {
    pub fn even_keel() -> Self {
        Self::default()
    }

    /// Upright with a trim in metres (T_fwd − T_aft) over `lpp_m`: θ = atan(trim/Lpp), as
    /// [`FloatingPosition::from_draft`].
    pub fn trimmed(trim_m: f64, lpp_m: f64) -> Self {
        Self {
            heel_rad: 0.0,
            trim_rad: (trim_m / lpp_m).atan(),
        }
    }
}

/// A closed tank mesh ready for repeated clipping at a free-surface plane.
#[derive(Debug, Clone)]
pub struct TankModel {
    pub name: String,
    prepared: PreparedHull,
    /// Volume enclosed by the mesh, m³ (before permeability).
    pub volume_m3: f64,
    /// Fraction of the volume the liquid fills.
    pub permeability: f64,
    /// Density of the usual content, t/m³.
    pub density_t_m3: f64,
    /// What it usually holds (free text).
    pub content: Option<String>,
}

impl TankModel {
    /// Prepares the closed, outward-oriented `mesh` about the centre of its bounds.
    pub fn new(name: &str, mesh: &Mesh, permeability: f64, density_t_m3: f64) -> Self {
        let b = mesh.bounds().expect("a tank mesh has vertices");
        Self {
            name: name.to_string(),
            prepared: PreparedHull::new(mesh, nalgebra::center(&b.min, &b.max)),
            volume_m3: mesh.signed_volume(),
            permeability,
            density_t_m3,
            content: None,
        }
    }

    pub fn from_tank(t: &Tank) -> Self {
        Self {
            content: t.spec.content.clone(),
            ..Self::new(
                &t.spec.name,
                &t.mesh,
                t.spec.permeability,
                t.spec.density_t_m3,
            )
        }
    }

    /// Volume the liquid can fill: permeability × enclosed volume, m³.
    pub fn capacity_m3(&self) -> f64 {
        self.permeability * self.volume_m3
    }

    pub fn reference(&self) -> Point3<f64> {
        self.prepared.reference
    }

    /// Lowest and highest earth height of the tank at `att`, relative to its reference point.
    pub(super) fn extent(&self, att: &Attitude) -> (f64, f64) {
        let r = FloatingPosition {
            heel_rad: att.heel_rad,
            trim_rad: att.trim_rad,
            depth_m: 0.0,
        }
        .rotation();
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for v in self.prepared.vertices() {
            let z = r[(2, 0)] * v[0] + r[(2, 1)] * v[1] + r[(2, 2)] * v[2];
            lo = lo.min(z);
            hi = hi.max(z);
        }
        (lo, hi)
    }

    /// Height from the lowest to the highest point of the tank at `att`, along the vertical, m.
    pub fn height_m(&self, att: &Attitude) -> f64 {
        let (lo, hi) = self.extent(att);
        hi - lo
    }

    /// The clipped tank below the horizontal plane `level_m` above its lowest point, and the
    /// placement that takes its earth coordinates back to the ship frame.
    pub(super) fn below(
        &self,
        att: &Attitude,
        lowest: f64,
        level_m: f64,
    ) -> (WettedIntegrals, Placement) {
        let pos = FloatingPosition {
            heel_rad: att.heel_rad,
            trim_rad: att.trim_rad,
            depth_m: lowest + level_m,
        };
        (
            self.prepared.integrate(&pos),
            pos.placement(self.prepared.reference),
        )
    }
}
