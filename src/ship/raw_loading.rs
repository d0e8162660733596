//! The loading tables of the ship file as written (serde side): `[lightship]`, `[[tank]]` and
//! the parts of a `[[condition]]` built from them. Checked in `check_loading.rs`.

use super::raw::S;
use serde::Deserialize;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawLightship {
    pub mass_t: S<f64>,
    pub lcg: S<f64>,
    pub vcg: S<f64>,
    pub tcg: Option<S<f64>>,
}

/// `box = { x = [a, b], y = [c, d], z = [e, f] }`; two numbers each, checked later.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawBox {
    pub x: S<Vec<f64>>,
    pub y: S<Vec<f64>>,
    pub z: S<Vec<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawTank {
    pub name: S<String>,
    #[serde(rename = "box")]
    pub bounds: Option<S<RawBox>>,
    pub mesh: Option<S<String>>,
    pub units: Option<S<String>>,
    pub permeability: S<f64>,
    pub density: S<f64>,
    pub content: Option<S<String>>,
    pub consumable: Option<S<bool>>,
}

/// One entry of a condition's `items`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawItem {
    pub name: S<String>,
    pub mass_t: S<f64>,
    pub lcg: S<f64>,
    pub vcg: S<f64>,
    pub tcg: Option<S<f64>>,
}

/// One entry of a condition's `tanks`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawTankFill {
    pub name: S<String>,
    pub fill: Option<S<f64>>,
    pub sounding_m: Option<S<f64>>,
    pub mass_t: Option<S<f64>>,
    pub density: Option<S<f64>>,
}
