//! What a loading condition says besides its weight: water, windage, roll data, damping.
//! Shared by the direct form and the form built from the lightship, items and tanks.

use super::condition::{Condition, Loading};
use super::damping::MeasuredDamping;
use super::windage::Windage;
use serde::Serialize;

/// The keys of a `[[condition]]` that do not fix its weight (see [`Condition`] for each).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ConditionSettings {
    pub water_density_t_m3: f64,
    pub windage: Option<Windage>,
    pub roll_period_s: Option<f64>,
    pub roll_damping_ratio: Option<f64>,
    pub service_speed_kn: Option<f64>,
    pub passenger_crowding_moment_tm: Option<f64>,
    pub damping: Option<MeasuredDamping>,
    pub deck_immersion_allowed: bool,
}

/// The weight of a condition: how it floats and where its centre of gravity is.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Weight {
    pub loading: Loading,
    pub kg_m: f64,
    pub lcg_m: f64,
    pub tcg_m: f64,
    pub free_surface_moment_tm: f64,
}

impl ConditionSettings {
    /// The condition called `name` with this weight.
    pub fn into_condition(self, name: String, w: Weight) -> Condition {
        Condition {
            name,
            loading: w.loading,
            kg_m: w.kg_m,
            lcg_m: w.lcg_m,
            tcg_m: w.tcg_m,
            water_density_t_m3: self.water_density_t_m3,
            free_surface_moment_tm: w.free_surface_moment_tm,
            windage: self.windage,
            roll_period_s: self.roll_period_s,
            roll_damping_ratio: self.roll_damping_ratio,
            service_speed_kn: self.service_speed_kn,
            passenger_crowding_moment_tm: self.passenger_crowding_moment_tm,
            damping: self.damping,
            deck_immersion_allowed: self.deck_immersion_allowed,
        }
    }
}
