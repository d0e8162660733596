//! Parametric roll: SGISC Level 1 and Level 2 (MSC.1/Circ.1627 §2.5 as
//! recalled; paragraph numbers and many values not checked against the Circular's text), the
//! Mathieu equation and its Ince–Strutt chart, the averaging method, a time-domain onset map, and
//! the direct 3-DOF route ([`direct`]) beside the 1-DOF model.
//!
//! The rule numbers are data (`rules/sgisc-parametric-roll.toml`, [`rules`]). Hull quantities
//! come through the traits in [`level1`] ([`level1::WaterplaneSource`],
//! [`level1::WaveStability`]), which the hydrostatics engine implements. The outcome is
//! typed ([`verdict`]): not vulnerable, vulnerable, or not assessed with the reason.

pub mod averaging;
pub mod direct;
pub mod gzfit;
pub mod hull;
pub mod level1;
pub mod level2;
pub mod mathieu;
pub mod onset;
pub mod rules;
pub mod screen;
pub mod summary;
pub mod verdict;
