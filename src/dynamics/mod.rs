//! Dynamics: integrators, waves, wind, the roll models, their damping and the scenarios
//! the weather-criterion simulator runs (IS Code 2008 Part A 2.3,
//! MSC.1/Circ.1200; Matusiak, Dynamics of a Rigid Ship, ch. 6, 8, 10 and 11).
//!
//! * [`integrate`] — fixed-step RK4 on nalgebra vectors.
//! * [`restoring`] — GZ(φ) from a `GzCurve` (never extrapolated) or a closure.
//! * [`damping`] — damping models reduced to b1·φ̇ + b2·φ̇|φ̇| (Bertin's N, ζ, Ikeda).
//! * [`damping_policy`] — the one policy choosing a condition's damping (given, measured,
//!   Ikeda, assumed) and recording where it came from.
//! * [`ikeda`] — simplified Ikeda roll damping with its validity report.
//! * [`roll`] — the 1-DOF roll model, capsize detection.
//! * [`decay`] — free-decay records: peaks, ζ(φ), Bertin N(φ), b1/b2.
//! * [`waves`] — Airy relations, spectra, seeded irregular realisations, ramp.
//! * [`wind`] — Davenport gust spectrum and realisations.
//! * [`sway_roll`] — the 2-DOF sway–roll cross-flow model.
//! * [`scenarios`] — gust after roll-back, beam-sea response, irregular beam seas.
//! * [`heave_roll_pitch`] — the 3-DOF model with pressure-integrated loads on the
//!   instantaneous wetted hull (the direct parametric-roll route).
//! * [`radiation`] — heave–pitch added mass and damping by strip theory (Lewis sections).
//! * [`in_waves`] — roll in a longitudinal regular wave: the 1-DOF model on a GZ-in-waves
//!   table, its onset map, and the 3-DOF model beside it.

pub mod damping;
pub mod damping_policy;
pub mod decay;
pub mod heave_roll_pitch;
pub mod history;
pub(crate) mod ikeda;
pub mod in_waves;
pub(crate) mod integrate;
pub(crate) mod march;
pub(crate) mod radiation;
pub mod restoring;
pub mod roll;
pub mod roll_setup;
pub mod scenarios;
pub(crate) mod sway_roll;
pub mod waves;
pub mod wind;
