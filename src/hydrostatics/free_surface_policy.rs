//! How a command treats the liquid of a condition's slack tanks, stated in its output so
//! that no result silently mixes the free-surface correction (IS Code 2008 Part B 3.3) and
//! the moving liquid (`free_surface = "shift"`).

use super::condition::ResolvedCondition;
use serde::Serialize;

/// What a quantity does with the slack tanks' liquid.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum LiquidTreatment {
    /// No free-surface moment: no slack tank (or none given for a direct condition).
    None,
    /// G raised by the virtual rise ΣFSM/Δ (IS Code 2008 Part B 3.3).
    Fsm,
    /// The liquid settled below its own free surface at every heel and trim.
    Shift,
}

impl LiquidTreatment {
    fn words(self) -> &'static str {
        match self {
            Self::None => "no free surface",
            Self::Fsm => "KG + ΣFSM/Δ (IS Code 2008 Part B 3.3)",
            Self::Shift => "the liquid settled at every heel and trim",
        }
    }
}

/// The free-surface policy of one command's results for one condition.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct FreeSurfacePolicy {
    /// ΣFSM of the condition, t·m (0 when nothing is slack).
    pub fsm_tm: f64,
    /// The virtual rise ΣFSM/Δ = KG fluid − KG solid, m.
    pub virtual_rise_m: f64,
    /// Every GM (calm water and in waves) and every single-KG use (roll period, OG).
    pub gm: LiquidTreatment,
    /// The calm-water GZ curve.
    pub calm_gz: LiquidTreatment,
    /// The GZ curves in waves.
    pub gz_in_waves: LiquidTreatment,
    /// The same in words.
    pub text: String,
}

impl FreeSurfacePolicy {
    /// The policy of `rc`, its GZ curves in waves moving the liquid when
    /// `waves_move_liquid` (and the condition has moving liquid), else using the virtual rise.
    pub fn of(rc: &ResolvedCondition, waves_move_liquid: bool) -> Self {
        let virtual_rise_m = rc.kg_fluid_m - rc.kg_solid_m;
        let fixed = if virtual_rise_m != 0.0 {
            LiquidTreatment::Fsm
        } else {
            LiquidTreatment::None
        };
        let moving = rc.liquids.is_some();
        let calm_gz = if moving {
            LiquidTreatment::Shift
        } else {
            fixed
        };
        let gz_in_waves = if moving && waves_move_liquid {
            LiquidTreatment::Shift
        } else {
            fixed
        };
        // Upright the shift's slope is ΣFSM/Δ exactly: GM is the fsm one in both modes.
        let gm = if moving { LiquidTreatment::Fsm } else { fixed };
        let text = if (gm, calm_gz, gz_in_waves) == (fixed, fixed, fixed) && !moving {
            match fixed {
                LiquidTreatment::None => "free surface: none (no free-surface moment)".to_string(),
                _ => format!(
                    "free surface: fsm, every GM and GZ curve with KG + ΣFSM/Δ (IS Code 2008 Part B 3.3; ΣFSM {:.1} t·m, virtual rise {:.4} m)",
                    virtual_rise_m * rc.loading.displacement_t,
                    virtual_rise_m
                ),
            }
        } else {
            format!(
            "free surface: GM {}; calm GZ {}; GZ in waves {} (ΣFSM {:.1} t·m, virtual rise {:.4} m)",
            gm.words(),
            calm_gz.words(),
            gz_in_waves.words(),
            virtual_rise_m * rc.loading.displacement_t,
            virtual_rise_m
            )
        };
        Self {
            fsm_tm: virtual_rise_m * rc.loading.displacement_t,
            virtual_rise_m,
            gm,
            calm_gz,
            gz_in_waves,
            text,
        }
    }
}
