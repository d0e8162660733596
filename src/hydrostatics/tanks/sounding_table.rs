//! Capacity and sounding tables of a tank (the stability booklet's tank tables): at each
//! sounding, the liquid's volume, mass, centroid and free-surface moment, exact for the tank's
//! geometry and permeability, at even keel or a given trim.

use super::error::TankError;
use super::model::{Attitude, TankModel};
use serde::Serialize;

/// One row of a sounding table.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, schemars::JsonSchema)]
pub struct SoundingRow {
    /// Height of the liquid surface above the tank's lowest point, m.
    pub sounding_m: f64,
    /// Height of the tank's highest point above the surface, m.
    pub ullage_m: f64,
    pub volume_m3: f64,
    pub mass_t: f64,
    /// Centroid of the liquid, ship frame; `None` for an empty tank.
    pub lcg_m: Option<f64>,
    pub tcg_m: Option<f64>,
    pub vcg_m: Option<f64>,
    /// Free-surface moment ρ·μ·i_t, t·m (0 when empty or full).
    pub fsm_tm: f64,
}

/// A tank's capacity and its sounding table.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct SoundingTable {
    pub name: String,
    pub content: Option<String>,
    pub density_t_m3: f64,
    pub permeability: f64,
    /// Liquid volume at 100 % (μ × the tank's volume), m³.
    pub capacity_m3: f64,
    /// Mass at 100 % of the usual content, t.
    pub capacity_t: f64,
    /// Lowest to highest point of the tank along the vertical at this trim, m.
    pub height_m: f64,
    /// Trim of the table, m (T_fwd − T_aft; 0 at even keel).
    pub trim_m: f64,
    pub rows: Vec<SoundingRow>,
}

/// Soundings from 0 to the top of a tank `height_m` high, at the roundest step (1, 2 or 5 ×
/// a power of ten, in metres) giving at least 20 intervals, and the top itself.
pub fn default_soundings(height_m: f64) -> Vec<f64> {
    let raw = height_m / 20.0;
    let p = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * p)
        .rev()
        .find(|s| *s <= raw)
        .unwrap_or(p);
    let n = (height_m / step * (1.0 + 1e-12)).floor() as usize;
    let mut v: Vec<f64> = (0..=n).map(|i| i as f64 * step).collect();
    if height_m - v[n] > 1e-9 * height_m {
        v.push(height_m);
    } else {
        v[n] = height_m;
    }
    v
}

/// The table of `tank` at `soundings` (each within the tank's height at the trim), upright at
/// `trim_m` over `lpp_m`.
pub fn sounding_table(
    tank: &TankModel,
    trim_m: f64,
    lpp_m: f64,
    soundings: &[f64],
) -> Result<SoundingTable, TankError> {
    let att = Attitude::trimmed(trim_m, lpp_m);
    let rho = tank.density_t_m3;
    let rows = soundings
        .iter()
        .map(|&s| {
            let l = tank.liquid_at_sounding(&att, s, rho)?;
            let c = l.centroid_m;
            Ok(SoundingRow {
                sounding_m: l.sounding_m,
                ullage_m: l.ullage_m,
                volume_m3: l.volume_m3,
                mass_t: l.mass_t,
                lcg_m: c.map(|c| c[0]),
                tcg_m: c.map(|c| c[1]),
                vcg_m: c.map(|c| c[2]),
                fsm_tm: l.fsm_tm,
            })
        })
        .collect::<Result<Vec<_>, TankError>>()?;
    Ok(SoundingTable {
        name: tank.name.clone(),
        content: tank.content.clone(),
        density_t_m3: rho,
        permeability: tank.permeability,
        capacity_m3: tank.capacity_m3(),
        capacity_t: rho * tank.capacity_m3(),
        height_m: tank.height_m(&att),
        trim_m,
        rows,
    })
}
