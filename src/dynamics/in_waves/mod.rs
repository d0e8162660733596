//! Roll in a longitudinal regular wave: the 1-DOF model with the restoring read from a
//! precomputed GZ(φ, crest position) table and its onset map ([`onset`]), and the coupled
//! heave–roll–pitch simulation beside it ([`direct`]).

pub mod direct;
pub mod onset;
