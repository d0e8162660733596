//! The loading table of a condition built from parts: the lightship, every deadweight item
//! and every tank with its mass, centre of gravity and free-surface moment, and their sums —
//! the displacement, the centre of gravity (KG solid, and corrected for free surface by the
//! solid-equivalent method, KG + ΣFSM/Δ, IS Code 2008 Part B 3.1).
//!
//! Tank contents are computed upright. Their trim follows the stability booklet's
//! convention: at the condition's trim when it is known, else at even keel ([`TankTrim`]).
//! The totals ([`LoadingTotals`]) are what the engine needs of a condition: displacement,
//! LCG, TCG, KG solid and ΣFSM.

use super::error::TankError;
use super::model::{Attitude, TankModel};
use crate::ship::{
    Condition, FreeSurfaceMode, Lightship, Loading, PartsCondition, TankAmount, Weight,
};
use serde::Serialize;

/// The trim at which tank contents are computed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, schemars::JsonSchema)]
#[serde(tag = "basis", rename_all = "snake_case")]
pub enum TankTrim {
    /// Even keel: the convention when the condition's trim is not known yet.
    EvenKeel,
    /// The condition's trim, m (T_fwd − T_aft).
    ConditionTrim { trim_m: f64 },
}

/// A weight at a point: the lightship or a deadweight item.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct WeightRow {
    pub name: String,
    pub mass_t: f64,
    pub lcg_m: f64,
    pub tcg_m: f64,
    pub vcg_m: f64,
}

/// One tank's contents in the condition.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct TankRow {
    pub name: String,
    pub content: Option<String>,
    /// The amount as the condition gives it, and the factor on its volume (a derived
    /// condition's `consumables` for a consumable tank, else 1).
    pub given: TankAmount,
    pub scale: f64,
    pub density_t_m3: f64,
    /// Volume as a fraction of the capacity.
    pub fill: f64,
    pub sounding_m: f64,
    pub ullage_m: f64,
    pub volume_m3: f64,
    pub mass_t: f64,
    /// Centroid of the liquid; `None` when the tank is empty.
    pub lcg_m: Option<f64>,
    pub tcg_m: Option<f64>,
    pub vcg_m: Option<f64>,
    pub fsm_tm: f64,
}

/// The loading table of one condition.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct LoadingTable {
    pub condition: String,
    pub free_surface: FreeSurfaceMode,
    pub tank_trim: TankTrim,
    pub lightship: WeightRow,
    pub items: Vec<WeightRow>,
    pub tanks: Vec<TankRow>,
    /// Items and tank contents, t.
    pub deadweight_t: f64,
    pub displacement_t: f64,
    pub lcg_m: f64,
    pub tcg_m: f64,
    /// KG of the solid masses (the liquid at its centroid), m.
    pub kg_m: f64,
    /// ΣFSM of the tanks, t·m.
    pub fsm_tm: f64,
    /// kg_m + fsm_tm / displacement_t, m.
    pub kg_fluid_m: f64,
}

/// What the engine needs of a condition.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LoadingTotals {
    pub displacement_t: f64,
    pub lcg_m: f64,
    pub tcg_m: f64,
    pub kg_solid_m: f64,
    pub fsm_tm: f64,
    pub free_surface: FreeSurfaceMode,
}

/// The loading table of `cond` on `lightship`, with the tanks' liquid computed on `tanks`
/// (one model per tank the condition names) at `trim` (over `lpp_m`).
pub fn loading_table(
    lightship: &Lightship,
    tanks: &[TankModel],
    cond: &PartsCondition,
    trim: TankTrim,
    lpp_m: f64,
) -> Result<LoadingTable, TankError> {
    let att = match trim {
        TankTrim::EvenKeel => Attitude::even_keel(),
        TankTrim::ConditionTrim { trim_m } => Attitude::trimmed(trim_m, lpp_m),
    };
    let light = WeightRow {
        name: "lightship".into(),
        mass_t: lightship.mass_t,
        lcg_m: lightship.lcg_m,
        tcg_m: lightship.tcg_m,
        vcg_m: lightship.vcg_m,
    };
    let items: Vec<WeightRow> = cond
        .items
        .iter()
        .map(|i| WeightRow {
            name: i.name.clone(),
            mass_t: i.mass_t,
            lcg_m: i.lcg_m,
            tcg_m: i.tcg_m,
            vcg_m: i.vcg_m,
        })
        .collect();
    let mut rows = Vec::with_capacity(cond.tanks.len());
    for f in &cond.tanks {
        let t = tanks
            .iter()
            .find(|t| t.name == f.tank)
            .ok_or_else(|| TankError::UnknownTank(f.tank.clone()))?;
        let rho = f.density_t_m3.unwrap_or(t.density_t_m3);
        let given_volume = match f.amount {
            TankAmount::Fill(x) => x * t.capacity_m3(),
            TankAmount::SoundingM(s) => t.liquid_at_sounding(&att, s, rho)?.volume_m3,
            TankAmount::MassT(m) => m / rho,
        };
        let l = match (f.amount, f.scale) {
            (TankAmount::SoundingM(s), 1.0) => t.liquid_at_sounding(&att, s, rho)?,
            _ => t.liquid_of_volume(&att, f.scale * given_volume, rho)?,
        };
        let c = l.centroid_m;
        rows.push(TankRow {
            name: t.name.clone(),
            content: t.content.clone(),
            given: f.amount,
            scale: f.scale,
            density_t_m3: rho,
            fill: l.volume_m3 / t.capacity_m3(),
            sounding_m: l.sounding_m,
            ullage_m: l.ullage_m,
            volume_m3: l.volume_m3,
            mass_t: l.mass_t,
            lcg_m: c.map(|c| c[0]),
            tcg_m: c.map(|c| c[1]),
            vcg_m: c.map(|c| c[2]),
            fsm_tm: l.fsm_tm,
        });
    }
    // Sums over every weight with mass (an empty tank has none and no centroid).
    let points = std::iter::once(&light)
        .chain(&items)
        .map(|w| (w.mass_t, [w.lcg_m, w.tcg_m, w.vcg_m]))
        .chain(
            rows.iter()
                .filter_map(|r| Some((r.mass_t, [r.lcg_m?, r.tcg_m?, r.vcg_m?]))),
        );
    let (mut m, mut mom) = (0.0, [0.0; 3]);
    for (mass, c) in points {
        m += mass;
        for k in 0..3 {
            mom[k] += mass * c[k];
        }
    }
    let fsm_tm: f64 = rows.iter().map(|r| r.fsm_tm).sum();
    let deadweight_t = m - light.mass_t;
    let kg_m = mom[2] / m;
    Ok(LoadingTable {
        condition: cond.name.clone(),
        free_surface: cond.free_surface,
        tank_trim: trim,
        lightship: light,
        items,
        tanks: rows,
        deadweight_t,
        displacement_t: m,
        lcg_m: mom[0] / m,
        tcg_m: mom[1] / m,
        kg_m,
        fsm_tm,
        kg_fluid_m: kg_m + fsm_tm / m,
    })
}

impl LoadingTable {
    /// The displacement, centre of gravity and ΣFSM the engine needs.
    pub fn totals(&self) -> LoadingTotals {
        LoadingTotals {
            displacement_t: self.displacement_t,
            lcg_m: self.lcg_m,
            tcg_m: self.tcg_m,
            kg_solid_m: self.kg_m,
            fsm_tm: self.fsm_tm,
            free_surface: self.free_surface,
        }
    }
}

impl LoadingTotals {
    /// The condition in the direct form: its displacement (the trim follows from the LCG),
    /// KG solid, LCG, TCG and ΣFSM, with `parts`' other keys. With `free_surface = "shift"`
    /// ΣFSM is the small-angle limit of the liquid's shift: the upright GM and every stage
    /// that reads one KG use it, and the GZ curve moves the liquid itself.
    pub fn condition(&self, parts: &PartsCondition) -> Condition {
        parts.settings.clone().into_condition(
            parts.name.clone(),
            Weight {
                loading: Loading::Displacement {
                    displacement_t: self.displacement_t,
                },
                kg_m: self.kg_solid_m,
                lcg_m: self.lcg_m,
                tcg_m: self.tcg_m,
                free_surface_moment_tm: self.fsm_tm,
            },
        )
    }
}
