//! A sampled time history of a simulated run, as the charts draw it.

use serde::Serialize;

/// A sampled time history (for charts).
#[derive(Debug, Clone, Default, Serialize, PartialEq, schemars::JsonSchema)]
pub struct TimeHistory {
    pub time_s: Vec<f64>,
    pub heel_deg: Vec<f64>,
}
