//! The ship-level tables of the booklet, computed by the library's hydrostatics once per
//! report: the hydrostatic table over the draft range, the KN cross curves over the
//! displacement range, the immersion angle of every down-flooding point in every condition,
//! the tank tables and each condition's loading table. A table that cannot be computed keeps
//! its reason; its section says so (never an empty table read as a result).

use crate::assessment::{Case, ShipModel};
use crate::hydrostatics::gz::{gz_curve_with, GzOptions};
use crate::hydrostatics::table::{hydrostatic_table, kn_cross_curves, KnTable};
use crate::hydrostatics::tanks::{
    default_soundings, parts_table, sounding_table, tank_models, Attitude, LoadingTable,
    SoundingTable, TankModel,
};
use crate::hydrostatics::upright::Hydrostatics;
use rayon::prelude::*;

/// Draft step of the booklet's hydrostatic table, m.
pub(crate) const DRAFT_STEP_M: f64 = 0.5;
/// Heels of the KN table, deg (0 is KN = 0 by definition and not printed).
pub(crate) const KN_HEELS_DEG: [f64; 9] = [10.0, 20.0, 30.0, 40.0, 50.0, 60.0, 70.0, 80.0, 90.0];
/// Heels at which the immersion of each opening is searched, deg (refined between samples).
const OPENING_HEELS_DEG: [f64; 10] = [0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0, 70.0, 80.0, 90.0];
/// Sea water of the ship-level tables, t/m³ (the conditions' own density is used for theirs).
pub(crate) const TABLE_DENSITY_T_M3: f64 = 1.025;

/// The drafts of the hydrostatic table: every [`DRAFT_STEP_M`] from half the shallowest
/// condition draft to 1.2 × the deepest, within the hull (above the keel, at most the depth).
pub(crate) fn table_drafts_m(condition_drafts_m: &[f64], keel_m: f64, depth_m: f64) -> Vec<f64> {
    let lo = condition_drafts_m
        .iter()
        .copied()
        .fold(f64::INFINITY, f64::min);
    let hi = condition_drafts_m
        .iter()
        .copied()
        .fold(f64::NEG_INFINITY, f64::max);
    if !lo.is_finite() || !hi.is_finite() {
        return vec![];
    }
    let first = ((0.5 * lo) / DRAFT_STEP_M).round().max(1.0) * DRAFT_STEP_M;
    let last = (1.2 * hi).min(depth_m);
    (0..)
        .map(|i| first + DRAFT_STEP_M * i as f64)
        .take_while(|d| *d <= last + 1e-9)
        .filter(|d| *d > keel_m)
        .collect()
}

/// One down-flooding point and the heel at which it reaches the water in each condition.
#[derive(Debug, Clone)]
pub struct OpeningAngles {
    pub name: String,
    pub point_m: [f64; 3],
    /// Per condition: its name and the immersion angle (`Err`: why not computed; `Ok(None)`:
    /// not reached by 90°).
    pub angles: Vec<(String, Result<Option<f64>, String>)>,
}

/// The ship-level tables (see the module doc).
#[derive(Debug, Clone, Default)]
pub struct ShipTables {
    /// Upright even-keel hydrostatics at [`table_drafts_m`], or why not.
    pub hydrostatics: Option<Result<Vec<Hydrostatics>, String>>,
    /// KN at [`KN_HEELS_DEG`] over the table's displacement range, or why not.
    pub kn: Option<Result<KnTable, String>>,
    pub openings: Vec<OpeningAngles>,
    /// Capacity and sounding tables at even keel (empty: the ship has no tanks).
    pub tanks: Vec<Result<SoundingTable, String>>,
    /// The loading table of every condition built from parts.
    pub loading: Vec<(String, Result<LoadingTable, String>)>,
}

/// Displacements of the KN table: those of the hydrostatic table at whole metres of draft,
/// rounded to 100 t.
fn kn_displacements(rows: &[Hydrostatics]) -> Vec<f64> {
    let mut d: Vec<f64> = rows
        .iter()
        .filter(|h| (h.draft_m - h.draft_m.round()).abs() < 1e-9)
        .map(|h| (h.displacement_t / 100.0).round() * 100.0)
        .filter(|d| *d > 0.0)
        .collect();
    d.dedup();
    d
}

fn opening_angles(cases: &[Case]) -> Vec<OpeningAngles> {
    let Some(first) = cases.first() else {
        return vec![];
    };
    first
        .resolved
        .openings
        .iter()
        .map(|o| OpeningAngles {
            name: o.name.clone(),
            point_m: o.point,
            angles: cases
                .par_iter()
                .map(|c| {
                    let opts = GzOptions {
                        heels_deg: OPENING_HEELS_DEG.to_vec(),
                        free_trim: true,
                        max_step_deg: 2.0,
                        deck_points: vec![],
                        openings: vec![o.clone()],
                        water: Default::default(),
                    };
                    let a = gz_curve_with(
                        &c.hull,
                        &c.resolved.loading,
                        &opts,
                        c.resolved.liquids.as_deref(),
                    )
                    .map(|r| r.curve.downflooding_deg)
                    .map_err(|e| e.to_string());
                    (c.name().to_string(), a)
                })
                .collect(),
        })
        .collect()
}

/// Computes the ship-level tables for the booklet of `cases`.
pub fn compute(model: &ShipModel, cases: &[Case]) -> ShipTables {
    let hull = &model.hull;
    let ship = model.ship;
    let drafts: Vec<f64> = cases.iter().map(|c| c.upright().draft_m).collect();
    let table = table_drafts_m(&drafts, hull.z_range_m.0, hull.depth_m);
    let hydrostatics = (!table.is_empty()).then(|| {
        hydrostatic_table(hull, &table, 0.0, TABLE_DENSITY_T_M3, None).map_err(|e| e.to_string())
    });
    let kn = match &hydrostatics {
        Some(Ok(rows)) => {
            let disp = kn_displacements(rows);
            (!disp.is_empty()).then(|| {
                kn_cross_curves(hull, &disp, &KN_HEELS_DEG, TABLE_DENSITY_T_M3, None)
                    .map_err(|e| e.to_string())
            })
        }
        _ => None,
    };
    let lpp = ship.particulars.lpp_m;
    let att = Attitude::trimmed(0.0, lpp);
    let tanks = ship
        .loading
        .tanks
        .par_iter()
        .map(|t| {
            let m = TankModel::from_tank(t);
            sounding_table(&m, 0.0, lpp, &default_soundings(m.height_m(&att)))
                .map_err(|e| e.to_string())
        })
        .collect();
    let models = tank_models(ship);
    let loading = cases
        .iter()
        .filter_map(|c| {
            let parts = ship.loading.condition(c.name())?;
            Some((
                c.name().to_string(),
                parts_table(ship, &models, parts).map_err(|e| e.to_string()),
            ))
        })
        .collect();
    ShipTables {
        hydrostatics,
        kn,
        openings: opening_angles(cases),
        tanks,
        loading,
    }
}

#[cfg(test)]
mod tests {
    use super::table_drafts_m;

    #[test]
    fn drafts_every_half_metre_over_the_condition_range() {
        let d = table_drafts_m(&[9.5], 0.0, 15.4);
        assert_eq!(d.first(), Some(&5.0));
        assert_eq!(d.last(), Some(&11.0));
        assert_eq!(d.len(), 13);
        // capped at the depth, never at or below the keel
        let d = table_drafts_m(&[0.6, 4.0], 0.0, 4.5);
        assert_eq!((d[0], *d.last().unwrap()), (0.5, 4.5));
        assert!(table_drafts_m(&[], 0.0, 5.0).is_empty());
    }
}
