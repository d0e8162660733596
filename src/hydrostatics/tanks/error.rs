//! Errors of the tank calculations, each naming the tank.

use thiserror::Error;

#[derive(Debug, Clone, PartialEq, Error)]
pub enum TankError {
    #[error("no tank named '{0}'")]
    UnknownTank(String),
    #[error(
        "tank '{tank}': sounding {sounding_m} m is above its top, {height_m:.3} m above its \
         lowest point at a trim of {trim_deg:.3}°"
    )]
    SoundingAboveTank {
        tank: String,
        sounding_m: f64,
        height_m: f64,
        trim_deg: f64,
    },
    #[error("tank '{tank}': {what} {value} must be a finite number ≥ 0")]
    BadAmount {
        tank: String,
        what: &'static str,
        value: f64,
    },
    #[error(
        "tank '{tank}': {volume_m3:.6} m³ of liquid exceeds its capacity of {capacity_m3:.6} m³"
    )]
    AboveCapacity {
        tank: String,
        volume_m3: f64,
        capacity_m3: f64,
    },
    #[error(
        "tank '{tank}': no liquid level found holding {volume_m3:.6} m³ at heel {heel_deg:.3}°, \
         trim {trim_deg:.3}° after {iterations} steps"
    )]
    NoLevel {
        tank: String,
        volume_m3: f64,
        heel_deg: f64,
        trim_deg: f64,
        iterations: usize,
    },
    #[error(
        "condition '{condition}': no equilibrium trim for its tanks (last trim {trim_m:.6} m): \
         {reason}"
    )]
    NoTrim {
        condition: String,
        trim_m: f64,
        reason: String,
    },
    #[error("condition '{condition}' is built from parts but the ship file has no [lightship]")]
    NoLightship { condition: String },
}
