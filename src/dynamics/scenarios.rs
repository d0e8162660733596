//! Scenario functions on plain inputs (the lead wires them to the ship): the gust after
//! roll-back with a heeling lever and with sway–roll, regular beam-sea response and the
//! Circ.1200 roll-back angle, and irregular beam seas with gusts.

pub(crate) mod beam_sea;
pub(crate) mod gust;
pub(crate) mod irregular;

pub use beam_sea::{
    beam_sea_response, circ1200_steepness, three_step_rollback, BeamSeaResult, ResponsePoint,
};
pub use gust::{dynamic_lever_angle, gust_from_rollback, gust_sway_roll, GustResult};
pub use irregular::{
    irregular_beam_sea, irregular_beam_sea_observed, GustSpec, IrregularInput, Realisations,
};

use thiserror::Error;

/// Errors of the scenario functions.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ScenarioError {
    #[error("{name} = {value} must be finite and positive")]
    NotPositive { name: &'static str, value: f64 },
    #[error("no omega ratios given")]
    NoFrequencies,
    #[error(transparent)]
    Wave(#[from] crate::dynamics::waves::WaveError),
    #[error("Bertin N table: {0}")]
    Table(String),
    #[error("{0}")]
    Other(String),
}

pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64, ScenarioError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(ScenarioError::NotPositive { name, value })
    }
}

impl From<crate::numeric::TableError> for ScenarioError {
    fn from(e: crate::numeric::TableError) -> Self {
        ScenarioError::Table(e.to_string())
    }
}
