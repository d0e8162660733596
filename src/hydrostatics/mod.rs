//! Hydrostatics: exact integrals of the clipped hull, equilibrium, GZ curves.

mod bvh;
pub mod condition;
pub mod curve;
pub mod equilibrium;
pub mod free_surface_policy;
pub mod froude_krylov;
pub mod gz;
pub mod in_waves;
pub mod integrals;
pub mod model;
pub mod pose;
pub mod pose_check;
pub mod reach;
pub(crate) mod sinkage;
pub mod table;
pub mod tanks;
#[cfg(test)]
pub(crate) mod testing;
pub mod upright;
pub mod water;
pub mod wave;
mod wave_cut;

pub use curve::GzCurve;
pub use integrals::{PreparedHull, WettedIntegrals};
pub use pose::FloatingPosition;
