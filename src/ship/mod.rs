//! The ship file (TOML): schema, checked loading with precise errors, and the hull read
//! through the geometry readers.
//!
//! Schema, all lengths in metres in the ship frame (x from AP, y to port, z from baseline);
//! every table refuses keys it does not know:
//!
//! * `name` — text.
//! * `[hull]` — `mesh = "hull.stl"` (STL, ASCII or binary, may be `.gz`) **or**
//!   `offsets = "offsets.csv"` (sections table x, y, z); path relative to the ship file;
//!   `units = "m" | "mm"` (required).
//! * `[particulars]` — `lpp`, `breadth`, `depth`, `bilge_keel_area_m2` (Ak, both sides, IS Code
//!   2.3.4), `sharp_bilge` (required); optional `bar_keel_area_m2` (0 if absent),
//!   `bilge_keel_length_m`, `bilge_keel_breadth_m`, `service_speed_kn`, `roll_gyradius_m`,
//!   `pitch_gyradius_m`.
//! * `[[condition]]` (at least one, unique names) — `name`; `displacement` (t) **or** `draft`
//!   (m at Lpp/2) with optional `trim` (m, T_fwd − T_aft, 0 if absent); `kg`, `lcg` (required);
//!   `tcg` (0 if absent, + to port), `water_density` (1.025 t/m³ if absent, 0.9 … 1.1),
//!   `free_surface_moment` (t·m, 0 if absent); `windage_area_m2` with
//!   `windage_centroid_above_wl_m` (both or neither, never defaulted); optional `roll_period_s`,
//!   `roll_damping_ratio`, `service_speed_kn`, `passenger_crowding_moment_tm`,
//!   `deck_immersion_allowed` (false if absent: an upright balance with the waterline above
//!   the top of the hull at a perpendicular is refused unless this says it is intended).
//! * `[lightship]` — `mass_t`, `lcg`, `vcg`, `tcg` (0 if absent): needed by any condition built
//!   from parts.
//! * `[[tank]]` — `name`; `box = { x = [a, b], y = [a, b], z = [a, b] }` (cut by the hull) **or**
//!   `mesh` (STL, OBJ or PLY, read as the hull's) with `units`; `permeability` (0 … 1], `density` (t/m³); optional `content`,
//!   `consumable`. Tanks lie inside the hull and apart.
//! * A `[[condition]]` built from parts instead of `displacement`/`draft`, `kg`, `lcg`:
//!   `items = [{ name, mass_t, lcg, vcg, tcg }]`, `tanks = [{ name, fill | sounding_m |
//!   mass_t, density? }]`, `free_surface = "fsm" | "shift"`; or `derive_from` another with
//!   optional `consumables`; its other keys as for the direct form.
//! * `[[opening]]` — `name`, `x`, `y`, `z`, `both_sides` (default true: the mirror point
//!   (x, −y, z) is an opening too).
//! * `[deck_edge] points = [[x, y, z], …]` — port deck-at-side line, x increasing, y ≥ 0;
//!   starboard is its mirror image.
//! * `[windage] profile = [[x, z], …]` — lateral windage polygon, closed implicitly; the area and
//!   centroid above any waterline come from [`windage_above_waterline`].
//! * `[damping]` (whole ship) and `[condition.damping]` (one condition) — measured roll
//!   damping, `b1_per_inertia_1_s` + `b2_per_inertia` or `zeta_table`, optional `source`
//!   ([`damping`] has the rules). Precedence of a condition's damping: its `roll_damping_ratio`
//!   or `[condition.damping]` (not both), then the ship's `[damping]`, then simplified Ikeda,
//!   then an assumed ζ (`dynamics::damping_policy`).

mod check;
mod check_condition;
mod check_features;
mod check_loading;
pub(crate) mod condition;
mod ctx;
pub(crate) mod damping;
mod derive;
pub(crate) mod error;
pub(crate) mod identity;
pub(crate) mod lightship;
pub(crate) mod load;
pub(crate) mod loading;
pub(crate) mod opening;
pub(crate) mod parse;
pub(crate) mod particulars;
pub(crate) mod parts_condition;
mod raw;
mod raw_loading;
pub(crate) mod settings;
pub(crate) mod span;
pub(crate) mod tank_geometry;
pub(crate) mod tank_spec;
pub(crate) mod windage;

pub use condition::{Condition, Loading};
pub use damping::{DampingScope, MeasuredDamping, MeasuredForm, ZetaRow};
pub use error::ShipError;
pub use identity::Identity;
pub use lightship::{DeadweightItem, Lightship};
pub use load::{load_ship, load_ship_with_tanks, read_hull, Hull, RawHull, Ship};
pub use loading::{LoadingSpec, ShipLoading};
pub use opening::{deck_edge_both_sides, Opening};
pub use parse::{parse_ship_str, HullSource, HullSpec, LengthUnit, ShipFile};
pub use particulars::Particulars;
pub use parts_condition::{Derivation, FreeSurfaceMode, PartsCondition, TankAmount, TankFill};
pub use settings::{ConditionSettings, Weight};
pub use tank_geometry::{Tank, TANK_TOLERANCE_M};
pub use tank_spec::{TankShape, TankSpec};
pub use windage::{condition_windage, windage_above_waterline, Windage};

#[cfg(test)]
mod tests_damping;
#[cfg(test)]
mod tests_load;
#[cfg(test)]
mod tests_parse;
