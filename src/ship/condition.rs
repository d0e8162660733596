//! A loading condition (`[[condition]]` table).

use super::damping::MeasuredDamping;
use super::windage::Windage;
use serde::Serialize;

/// How the floating position of a condition is fixed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Loading {
    /// Displacement given; draft and trim follow from free-trim equilibrium with LCG.
    Displacement { displacement_t: f64 },
    /// Draft at Lpp/2 and trim (T_fwd − T_aft, positive bow down) given.
    Draft { draft_m: f64, trim_m: f64 },
}

/// One loading condition. Lengths in metres, ship frame (x from AP, y to port, z from baseline).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Condition {
    pub name: String,
    pub loading: Loading,
    /// VCG above baseline (solid, without free-surface correction).
    pub kg_m: f64,
    /// LCG from AP.
    pub lcg_m: f64,
    /// TCG from centreline, positive to port.
    pub tcg_m: f64,
    pub water_density_t_m3: f64,
    /// Sum of the free-surface moments of slack tanks, t·m (IS Code 2008 Part B 3.3).
    pub free_surface_moment_tm: f64,
    /// Lateral windage area and its centroid height, if given for this condition.
    pub windage: Option<Windage>,
    /// Measured natural roll period, s.
    pub roll_period_s: Option<f64>,
    /// Linear equivalent roll damping ratio ζ (0 = undamped), overriding estimated damping.
    pub roll_damping_ratio: Option<f64>,
    /// Service speed for this condition, knots (overrides `[particulars]`).
    pub service_speed_kn: Option<f64>,
    /// Heeling moment from passengers crowding to one side, t·m (IS Code Part A 3.1.2.5);
    /// a magnitude: the rules apply it towards the worse side.
    pub passenger_crowding_moment_tm: Option<f64>,
    /// Measured roll damping: the condition's `[condition.damping]`, else the ship's
    /// `[damping]` (absent when the condition gives `roll_damping_ratio`).
    pub damping: Option<MeasuredDamping>,
    /// The condition intends the deck to be under water at an end when upright
    /// (`deck_immersion_allowed = true`); otherwise such a balance is refused.
    pub deck_immersion_allowed: bool,
}

impl Condition {
    /// Free-surface-corrected KG by the solid-equivalent method: KG + ΣFSM/Δ
    /// (IS Code 2008 Part B 3.3; `src/lib.rs` conventions).
    pub fn kg_fluid_m(&self, displacement_t: f64) -> f64 {
        self.kg_m + self.free_surface_moment_tm / displacement_t
    }

    /// Service speed of this condition, falling back to the ship's.
    pub fn service_speed_or(&self, ship_default_kn: Option<f64>) -> Option<f64> {
        self.service_speed_kn.or(ship_default_kn)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kg_fluid_adds_fsm_over_displacement() {
        let c = Condition {
            name: "x".into(),
            loading: Loading::Displacement {
                displacement_t: 10_000.0,
            },
            kg_m: 6.0,
            lcg_m: 50.0,
            tcg_m: 0.0,
            water_density_t_m3: 1.025,
            free_surface_moment_tm: 2_500.0,
            windage: None,
            roll_period_s: None,
            roll_damping_ratio: None,
            service_speed_kn: None,
            passenger_crowding_moment_tm: None,
            damping: None,
            deck_immersion_allowed: false,
        };
        // 2500 t·m / 10 000 t = 0.25 m rise of G.
        assert!((c.kg_fluid_m(10_000.0) - 6.25).abs() < 1e-12);
        // Halving Δ doubles the virtual rise.
        assert!((c.kg_fluid_m(5_000.0) - 6.5).abs() < 1e-12);
    }
}
