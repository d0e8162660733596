//! A loading condition of a ship resolved for the engine: displacement (given, or from the
//! draft and trim), the free-surface-corrected centre of gravity, deck edge and openings.

use super::equilibrium::EquilibriumError;
use super::gz::{
    gz_curve_with, upright_equilibrium, FloodPoint, GzError, GzOptions, GzResult, Loading,
};
use super::model::HullModel;
use super::pose::FloatingPosition;
use super::pose_check::{check_upright, PoseDefect};
use super::tanks::{shift_for, LiquidShift, TankError};
use super::upright::{hydrostatics_at, Hydrostatics};
use crate::ship::{self, deck_edge_both_sides, Condition, Ship};
use nalgebra::Point3;
use std::sync::Arc;
use thiserror::Error;

#[derive(Debug, Clone, Error, PartialEq)]
pub enum ConditionError {
    #[error("condition {condition:?}: {source}")]
    Gz { condition: String, source: GzError },
    #[error("condition {condition:?}: upright equilibrium: {source}")]
    Upright {
        condition: String,
        source: EquilibriumError,
    },
    #[error("condition {condition:?}: the draft {draft_m} m gives no immersed volume")]
    EmptyDraft { condition: String, draft_m: f64 },
    #[error("condition {condition:?}: draft {draft_m} m with trim {trim_m} m puts the waterline outside the hull: {defect}")]
    DraftOutsideHull {
        condition: String,
        draft_m: f64,
        trim_m: f64,
        defect: PoseDefect,
    },
    #[error("condition {condition:?}: {source}")]
    Tank {
        condition: String,
        source: TankError,
    },
}

/// The engine's view of a condition.
#[derive(Debug, Clone, PartialEq)]
pub struct ResolvedCondition {
    pub name: String,
    pub loading: Loading,
    pub kg_solid_m: f64,
    pub kg_fluid_m: f64,
    /// Where the deck edge came from.
    pub deck_edge_source: &'static str,
    pub deck_points: Vec<Point3<f64>>,
    pub openings: Vec<FloodPoint>,
    pub warnings: Vec<String>,
    /// The slack tanks' liquid, moved at every heel of the GZ curve (a condition built from
    /// parts with `free_surface = "shift"`); `None`: G is fixed.
    pub liquids: Option<Arc<LiquidShift>>,
}

/// The hull of a ship prepared for the engine.
pub fn hull_model(ship: &Ship) -> HullModel {
    let p = &ship.particulars;
    HullModel::new(&ship.hull.mesh, p.lpp_m, p.breadth_m, p.depth_m)
}

/// Deck-at-side points: the ship file's line (both sides) or, failing that, every mesh
/// vertex within 1 mm of the moulded depth or above it.
pub fn deck_points(ship: &Ship) -> (Vec<Point3<f64>>, &'static str) {
    if !ship.deck_edge.is_empty() {
        return (
            deck_edge_both_sides(&ship.deck_edge),
            "deck-edge line from the ship file / offsets",
        );
    }
    let depth = ship.particulars.depth_m;
    let pts = ship
        .hull
        .mesh
        .vertices
        .iter()
        .copied()
        .filter(|v| v.z >= depth - 1e-3)
        .collect();
    (pts, "mesh vertices at or above the moulded depth")
}

/// Resolves `cond` on `hull`.
pub fn resolve(
    ship: &Ship,
    hull: &HullModel,
    cond: &Condition,
) -> Result<ResolvedCondition, ConditionError> {
    let mut warnings = Vec::new();
    let displacement_t = match cond.loading {
        ship::Loading::Displacement { displacement_t } => displacement_t,
        ship::Loading::Draft { draft_m, trim_m } => {
            let pos = FloatingPosition::from_draft(draft_m, trim_m, hull.lpp_m);
            let ints = hull.prepared.integrate(&pos);
            let v = ints.volume_m3;
            if v <= 0.0 {
                return Err(ConditionError::EmptyDraft {
                    condition: cond.name.clone(),
                    draft_m,
                });
            }
            check_upright(hull, &pos, &ints, cond.deck_immersion_allowed).map_err(|defect| {
                ConditionError::DraftOutsideHull {
                    condition: cond.name.clone(),
                    draft_m,
                    trim_m,
                    defect,
                }
            })?;
            v * cond.water_density_t_m3
        }
    };
    let kg_fluid_m = cond.kg_fluid_m(displacement_t);
    let (deck_points, deck_edge_source) = deck_points(ship);
    if deck_points.is_empty() {
        warnings.push("no deck-edge line and no mesh vertex at the moulded depth: deck-edge immersion is not evaluated".into());
    }
    let openings = ship
        .openings
        .iter()
        .flat_map(|o| {
            let pts = o.points();
            let two = pts.len() == 2;
            pts.into_iter().map(move |p| FloodPoint {
                name: if two {
                    format!(
                        "{} ({})",
                        o.name,
                        if p.y >= 0.0 { "port" } else { "starboard" }
                    )
                } else {
                    o.name.clone()
                },
                point: [p.x, p.y, p.z],
            })
        })
        .collect();
    let liquids = shift_for(ship, &cond.name).map_err(|source| ConditionError::Tank {
        condition: cond.name.clone(),
        source,
    })?;
    Ok(ResolvedCondition {
        name: cond.name.clone(),
        loading: Loading {
            displacement_t,
            water_density_t_m3: cond.water_density_t_m3,
            gravity: Point3::new(cond.lcg_m, cond.tcg_m, kg_fluid_m),
            deck_immersion_allowed: cond.deck_immersion_allowed,
        },
        kg_solid_m: cond.kg_m,
        kg_fluid_m,
        deck_edge_source,
        deck_points,
        openings,
        warnings,
        liquids: liquids.map(Arc::new),
    })
}

/// Upright free-trim equilibrium of a resolved condition and its hydrostatics.
pub fn condition_upright(
    hull: &HullModel,
    cond: &Condition,
    rc: &ResolvedCondition,
) -> Result<(Hydrostatics, Vec<String>), ConditionError> {
    let e = upright_equilibrium(hull, &rc.loading).map_err(|source| ConditionError::Upright {
        condition: rc.name.clone(),
        source,
    })?;
    let h = hydrostatics_at(
        hull,
        &e.position,
        &e.integrals,
        rc.loading.water_density_t_m3,
        Some(rc.kg_fluid_m),
    );
    let mut warnings = rc.warnings.clone();
    warnings.extend(trim_warning(cond, &h));
    Ok((h, warnings))
}

/// For a draft-given condition, says how far the equilibrium with the given LCG lies from
/// the given draft and trim.
fn trim_warning(cond: &Condition, up: &Hydrostatics) -> Option<String> {
    if let ship::Loading::Draft { draft_m, trim_m } = cond.loading {
        let (dt, tt) = (up.draft_m - draft_m, up.trim_m - trim_m);
        if dt.abs() > 0.01 || tt.abs() > 0.01 {
            return Some(format!(
                "condition {:?}: with LCG {} m the ship floats at draft {:.3} m and trim {:.3} m, not the given {:.3} m / {:.3} m (the given draft fixes the displacement only)",
                cond.name, cond.lcg_m, up.draft_m, up.trim_m, draft_m, trim_m
            ));
        }
    }
    None
}

/// GZ curve of a resolved condition; for a draft-given condition, says how far the free-trim
/// upright equilibrium with the given LCG lies from the given trim.
pub fn condition_gz(
    hull: &HullModel,
    cond: &Condition,
    rc: &ResolvedCondition,
    heels_deg: &[f64],
    free_trim: bool,
) -> Result<(GzResult, Vec<String>), ConditionError> {
    let opts = GzOptions {
        heels_deg: heels_deg.to_vec(),
        free_trim,
        max_step_deg: 2.0,
        deck_points: rc.deck_points.clone(),
        openings: rc.openings.clone(),
        water: Default::default(),
    };
    let r = gz_curve_with(hull, &rc.loading, &opts, rc.liquids.as_deref()).map_err(|source| {
        ConditionError::Gz {
            condition: rc.name.clone(),
            source,
        }
    })?;
    let mut warnings = rc.warnings.clone();
    warnings.extend(trim_warning(cond, &r.upright));
    Ok((r, warnings))
}
