//! Dynamics: integrators, waves, the roll model and its damping.

pub mod integrate;
