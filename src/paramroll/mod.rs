//! Parametric roll, the regulation: SGISC Level 1 and Level 2 (MSC.1/Circ.1627 §2.5 as
//! recalled; paragraph numbers and many values not checked against the Circular's text), their
//! rule data, the Mathieu equation and its Ince–Strutt chart, and the averaging method;
//! [`screen`] runs them on one loading condition.
//!
//! The rule numbers are data (`rules/sgisc-parametric-roll.toml`, [`rules`]). Hull quantities
//! come through the traits [`level1::WaterplaneSource`] and [`level1::WaveStability`], which
//! the hydrostatics engine implements ([`crate::hydrostatics::in_waves`]); roll in waves, the
//! onset map and the 3-DOF route are dynamics ([`crate::dynamics::in_waves`]). The outcome is
//! typed ([`verdict`]): not vulnerable, vulnerable, or not assessed with the reason.

pub(crate) mod averaging;
#[cfg(test)]
mod engine_tests;
pub(crate) mod gzfit;
pub mod level1;
pub(crate) mod level2;
pub(crate) mod mathieu;
pub mod rules;
pub mod screen;
pub mod summary;
pub mod verdict;
