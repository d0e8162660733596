//! Parametric roll: SGISC Level 1 and Level 2 (sgisc.md §1–2), the Mathieu equation and its
//! Ince–Strutt chart (§6), the averaging method (§2.5), a time-domain onset map, and the direct
//! 3-DOF route ([`direct`]) beside the 1-DOF model.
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
