//! Hydrostatics: exact integrals of the clipped hull, equilibrium, GZ curves.

pub mod curve;

pub use curve::GzCurve;
