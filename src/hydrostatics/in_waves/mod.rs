//! Hydrostatics in a longitudinal regular wave: GM and GZ of the ship balanced in sinkage and
//! trim at constant displacement under the wave profile ([`hull::HullInWaves`]), and the
//! interfaces through which the parametric-roll checks read them ([`sources`]).

pub(crate) mod hull;
pub(crate) mod sources;

pub use hull::{BalancedGm, HullInWaves, HullWaveError};
pub use sources::{
    ChainFailure, SourceError, WaterplaneAtDraft, WaterplaneSource, WavePoint, WaveStability,
};
