//! Tanks: the liquid in a closed tank mesh, computed by the hull's exact engine
//! ([`super::integrals`]) with the tank in place of the hull and the liquid's free surface in
//! place of the sea's. Below a horizontal plane the clipped tank is the liquid; its volume and
//! moments are the liquid's, and the plane's area and second moments are the free surface's.
//!
//! * [`model`]: a tank prepared for clipping, and the ship's attitude it is seen at;
//! * [`liquid`]: the liquid at a sounding, or holding a volume (the plane found by a
//!   bracketed solve on its level) at any heel and trim;
//! * [`sounding_table`]: capacity and sounding tables;
//! * [`loading_table`]: a condition's lightship, items and tanks summed;
//! * [`resolve`]: a ship's conditions built from parts handed to the engine in the direct form;
//! * [`shift`]: the liquid re-settled at every heel and trim of the GZ curve.

pub(crate) mod error;
pub(crate) mod liquid;
pub mod loading_table;
pub(crate) mod model;
pub(crate) mod resolve;
pub(crate) mod shift;
pub mod sounding_table;

pub use error::TankError;
pub use liquid::{Liquid, SettledCentroid};
pub use loading_table::{loading_table, LoadingTable, LoadingTotals, TankTrim};
pub use model::{Attitude, TankModel};
pub use resolve::{load_ship, parts_table, shift_for, tank_models, LoadError};
pub use shift::{LiquidShift, MovingGravity, Settling, ShiftedGravity};
pub use sounding_table::{default_soundings, sounding_table, SoundingRow, SoundingTable};

#[cfg(test)]
mod tests;
