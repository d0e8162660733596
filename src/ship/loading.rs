//! The loading data of a ship file — `[lightship]`, `[[tank]]` and the conditions built from
//! them — as parsed, and as loaded with each tank's geometry.

use super::lightship::Lightship;
use super::parts_condition::PartsCondition;
use super::tank_geometry::Tank;
use super::tank_spec::TankSpec;
use serde::Serialize;

/// As parsed and checked, tank geometry not yet built.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct LoadingSpec {
    pub lightship: Option<Lightship>,
    pub tanks: Vec<TankSpec>,
    /// The conditions given as lightship + items + tanks, derived ones expanded.
    pub conditions: Vec<PartsCondition>,
    /// The names of all the file's conditions (direct and from parts) in its order.
    #[serde(skip)]
    pub condition_order: Vec<String>,
}

/// As loaded: every tank a closed mesh inside the hull, tanks apart, contents within them.
#[derive(Debug, Clone, Default)]
pub struct ShipLoading {
    pub lightship: Option<Lightship>,
    pub tanks: Vec<Tank>,
    pub conditions: Vec<PartsCondition>,
    /// The names of all the file's conditions (direct and from parts) in its order.
    pub condition_order: Vec<String>,
}

impl ShipLoading {
    pub fn tank(&self, name: &str) -> Option<&Tank> {
        self.tanks.iter().find(|t| t.spec.name == name)
    }

    pub fn condition(&self, name: &str) -> Option<&PartsCondition> {
        self.conditions.iter().find(|c| c.name == name)
    }
}
