//! The ship file exactly as written (serde side). Every table refuses unknown keys; values
//! keep their byte span so semantic errors can point at a line. Checked in `check.rs`.

use super::raw_loading::{RawItem, RawLightship, RawTank, RawTankFill};
use serde::Deserialize;
use toml::Spanned;

pub(super) type S<T> = Spanned<T>;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawShip {
    pub name: S<String>,
    pub hull: RawHull,
    pub particulars: RawParticulars,
    #[serde(default)]
    pub condition: Vec<RawCondition>,
    #[serde(default)]
    pub opening: Vec<RawOpening>,
    pub deck_edge: Option<RawDeckEdge>,
    pub windage: Option<RawWindage>,
    /// `[[superstructure]]`: closed meshes above the hull, for the windage silhouette.
    #[serde(default)]
    pub superstructure: Vec<RawSuperstructure>,
    pub damping: Option<S<RawDamping>>,
    pub lightship: Option<S<RawLightship>>,
    #[serde(default)]
    pub tank: Vec<RawTank>,
    pub identity: Option<S<super::identity::Identity>>,
    /// Keys of this file marked as assumed, e.g. `["service_speed_kn"]`.
    #[serde(default)]
    pub assumed: Vec<S<String>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawHull {
    pub mesh: Option<S<String>>,
    pub offsets: Option<S<String>>,
    /// `[[hull.part]]`: closed meshes whose volumes add.
    pub part: Option<Vec<RawHullPart>>,
    pub units: S<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawHullPart {
    pub mesh: S<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawSuperstructure {
    pub mesh: S<String>,
    /// Defaults to the hull's `units`.
    pub units: Option<S<String>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawParticulars {
    pub lpp: S<f64>,
    pub breadth: S<f64>,
    pub depth: S<f64>,
    pub bilge_keel_area_m2: S<f64>,
    pub sharp_bilge: bool,
    pub bar_keel_area_m2: Option<S<f64>>,
    pub bilge_keel_length_m: Option<S<f64>>,
    pub bilge_keel_breadth_m: Option<S<f64>>,
    pub service_speed_kn: Option<S<f64>>,
    pub roll_gyradius_m: Option<S<f64>>,
    pub pitch_gyradius_m: Option<S<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawCondition {
    pub name: S<String>,
    pub displacement: Option<S<f64>>,
    pub draft: Option<S<f64>>,
    pub trim: Option<S<f64>>,
    /// Required in the direct form (checked in `check_condition.rs`).
    pub kg: Option<S<f64>>,
    pub lcg: Option<S<f64>>,
    pub tcg: Option<S<f64>>,
    pub water_density: Option<S<f64>>,
    pub free_surface_moment: Option<S<f64>>,
    pub windage_area_m2: Option<S<f64>>,
    pub windage_centroid_above_wl_m: Option<S<f64>>,
    pub roll_period_s: Option<S<f64>>,
    pub roll_damping_ratio: Option<S<f64>>,
    pub service_speed_kn: Option<S<f64>>,
    pub passenger_crowding_moment_tm: Option<S<f64>>,
    pub damping: Option<S<RawDamping>>,
    pub deck_immersion_allowed: Option<bool>,
    /// The form built from `[lightship]`, items and tanks (`check_loading.rs`).
    pub items: Option<S<Vec<S<RawItem>>>>,
    pub tanks: Option<S<Vec<S<RawTankFill>>>>,
    pub free_surface: Option<S<String>>,
    pub derive_from: Option<S<String>>,
    pub consumables: Option<S<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawOpening {
    pub name: S<String>,
    pub x: S<f64>,
    pub y: S<f64>,
    pub z: S<f64>,
    pub both_sides: Option<bool>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawDeckEdge {
    /// Checked for 3 numbers per point in `check.rs` (serde arrays drop extra elements).
    pub points: S<Vec<Vec<f64>>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawWindage {
    /// Checked for 2 numbers per point in `check.rs`.
    pub profile: S<Vec<Vec<f64>>>,
}

/// `[damping]` / `[condition.damping]`; checked in `damping.rs`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawDamping {
    pub b1_per_inertia_1_s: Option<S<f64>>,
    pub b2_per_inertia: Option<S<f64>>,
    /// Rows checked for 2 numbers each.
    pub zeta_table: Option<S<Vec<Vec<f64>>>>,
    pub source: Option<S<String>>,
}
