//! A loading condition resolved once into the case every stage reads — the rules, the
//! limiting KG, the simulated weather criterion, the parametric-roll screening, the direct
//! 3-DOF model and the report: the hull model, the resolved loading, the free-trim GZ curve on
//! both sides with its upright equilibrium, the windage at the case's own waterline, and the
//! roll setup (period, inertia, damping) built from them. No stage after the resolution goes
//! back to the ship file.

use crate::dynamics::roll_setup::{RollPeriod, RollSetup, RollSetupError, RollSetupInputs};
use crate::hydrostatics::condition::ResolvedCondition;
use crate::hydrostatics::condition::{condition_gz, hull_model, resolve, ConditionError};
use crate::hydrostatics::gz::{upright_equilibrium, GzResult};
use crate::hydrostatics::model::HullModel;
use crate::hydrostatics::upright::Hydrostatics;
use crate::hydrostatics::GzCurve;
use crate::rules::windage::{LeverReference, WindageInput};
use crate::rules::{AssessmentInput, RollPeriodFormula};
use crate::ship::{Condition, Particulars, Ship, ShipError};
use std::sync::Arc;
use thiserror::Error;

/// Heels of the curve every case carries: both sides, so the weather criterion's roll-back
/// angle lies on the computed curve (not on a mirrored one).
pub fn assessment_heels_deg() -> Vec<f64> {
    (-60..=90).map(f64::from).collect()
}

#[derive(Debug, Error)]
pub enum CaseError {
    #[error(transparent)]
    Ship(#[from] ShipError),
    #[error(transparent)]
    Condition(#[from] ConditionError),
}

/// A ship prepared once for the engine: the hull model every case shares and the ship-level
/// data the stages read (particulars, the deepest upright draft of its conditions).
#[derive(Debug, Clone)]
pub struct ShipModel<'s> {
    pub ship: &'s Ship,
    pub hull: Arc<HullModel>,
}

impl<'s> ShipModel<'s> {
    pub fn new(ship: &'s Ship) -> Self {
        Self {
            ship,
            hull: Arc::new(hull_model(ship)),
        }
    }

    /// Resolves `cond` (a condition of the ship, or one derived from it such as a trial KG).
    pub fn case(&self, cond: &Condition) -> Result<Case, ConditionError> {
        Case::resolve(self.ship, &self.hull, cond)
    }

    /// Resolves the condition named `name`.
    pub fn case_named(&self, name: &str) -> Result<Case, CaseError> {
        Ok(self.case(self.ship.condition(name)?)?)
    }

    /// The full-load draft d_full of the parametric-roll Level 1 (the ship file has no key for
    /// it): the deepest upright draft at Lpp/2 over `case` and the ship's other conditions
    /// that resolve.
    pub fn full_load_draft(&self, case: &Case) -> FullLoadDraft {
        let hull = &self.hull;
        let mut full = FullLoadDraft {
            draft_m: case.upright().draft_m,
            condition: case.name().to_string(),
        };
        for c in self
            .ship
            .conditions
            .iter()
            .filter(|c| c.name != case.name())
        {
            let upright =
                resolve(self.ship, hull, c).map(|r| upright_equilibrium(hull, &r.loading));
            if let Ok(Ok(e)) = upright {
                let d = e
                    .position
                    .placement(hull.reference())
                    .draft_at(0.5 * hull.lpp_m);
                if d > full.draft_m {
                    full = FullLoadDraft {
                        draft_m: d,
                        condition: c.name.clone(),
                    };
                }
            }
        }
        full
    }
}

/// The deepest upright draft over the ship's conditions, and whose it is.
#[derive(Debug, Clone, PartialEq)]
pub struct FullLoadDraft {
    pub draft_m: f64,
    pub condition: String,
}

/// One loading condition resolved for every stage.
#[derive(Debug, Clone)]
pub struct Case {
    pub ship_name: String,
    pub particulars: Particulars,
    pub hull: Arc<HullModel>,
    /// The condition as given (the ship file's, or one derived from it).
    pub condition: Condition,
    pub resolved: ResolvedCondition,
    /// The free-trim GZ curve on [`assessment_heels_deg`] and its upright equilibrium.
    pub gz: GzResult,
    /// Windage at the case's own waterline (`None`: none given, the weather criterion is not
    /// evaluable).
    pub windage: Option<WindageInput>,
    /// The one roll setup every roll model of the case reads (weather simulation, simulated
    /// roll-back, parametric roll, direct 3-DOF, and through them the report): the natural
    /// period with its source ([`case_roll_period`]), the damping with its provenance resolved
    /// at ω0 = 2π/T_φ, and the inertia Δ·g·GM·(T_φ/2π)² on the upright equilibrium's
    /// displacement and free-surface-corrected GM (the GM of the case's GZ curve).
    pub roll: Result<RollSetup, RollSetupError>,
    /// The resolution's warnings (deck edge, draft-given trim).
    pub warnings: Vec<String>,
}

/// The case's natural roll period: the condition's `roll_period_s`, else IS Code 2008 Part A
/// 2.3.4, T = 2·C·B/√GM with the Code's C, at the upright equilibrium — GM corrected for free
/// surface, d the mean moulded draught, Lwl its waterline length.
pub fn case_roll_period(
    particulars: &Particulars,
    condition: &Condition,
    upright: &Hydrostatics,
) -> Result<RollPeriod, RollSetupError> {
    RollPeriod::resolve(
        condition.roll_period_s,
        &RollPeriodFormula::IS_CODE_2008,
        particulars.breadth_m,
        0.5 * (upright.draft_aft_m + upright.draft_fwd_m),
        upright.lwl_m,
        upright.gmt_m.unwrap_or(f64::NAN),
    )
}

/// The case's roll setup: [`case_roll_period`], then the damping by the one policy at
/// ω0 = 2π/T_φ (Ikeda's roll axis at the solid KG) and the inertia on the upright
/// equilibrium's displacement and GM.
pub(crate) fn case_roll_setup(
    particulars: &Particulars,
    condition: &Condition,
    resolved: &ResolvedCondition,
    upright: &Hydrostatics,
) -> Result<RollSetup, RollSetupError> {
    let period = case_roll_period(particulars, condition, upright)?;
    Ok(RollSetup::resolve(&RollSetupInputs {
        particulars,
        condition,
        displacement_t: upright.displacement_t,
        draft_m: upright.draft_m,
        cb: upright.cb,
        cm: upright.cm,
        kg_solid_m: resolved.kg_solid_m,
        gm_m: upright.gmt_m.unwrap_or(f64::NAN),
        period,
    }))
}

impl Case {
    /// Resolves `cond` on `hull`: loading, GZ curve on both sides, windage.
    pub fn resolve(
        ship: &Ship,
        hull: &Arc<HullModel>,
        cond: &Condition,
    ) -> Result<Self, ConditionError> {
        let resolved = resolve(ship, hull, cond)?;
        let (gz, warnings) = condition_gz(hull, cond, &resolved, &assessment_heels_deg(), true)?;
        let windage = ship
            .windage_at(cond, gz.upright.draft_aft_m, gz.upright.draft_fwd_m)
            .map(|w| WindageInput {
                area_m2: w.windage.area_m2,
                centroid_above_wl_m: w.windage.centroid_above_wl_m,
                lever_reference: LeverReference::HalfDraft,
                source: w.source,
            });
        Ok(Self {
            ship_name: ship.name.clone(),
            particulars: ship.particulars.clone(),
            hull: Arc::clone(hull),
            condition: cond.clone(),
            roll: case_roll_setup(&ship.particulars, cond, &resolved, &gz.upright),
            resolved,
            gz,
            windage,
            warnings,
        })
    }

    pub fn name(&self) -> &str {
        &self.condition.name
    }

    pub fn upright(&self) -> &Hydrostatics {
        &self.gz.upright
    }

    pub fn curve(&self) -> &GzCurve {
        &self.gz.curve
    }

    /// The rule engine's view of the case (no simulated roll-back angle yet).
    pub fn rule_input(&self) -> AssessmentInput<'_> {
        let p = &self.particulars;
        let up = self.upright();
        let cond = &self.condition;
        AssessmentInput {
            name: &cond.name,
            curve: &self.gz.curve,
            displacement_t: up.displacement_t,
            draft_m: 0.5 * (up.draft_aft_m + up.draft_fwd_m),
            kg_fluid_m: self.resolved.kg_fluid_m,
            kg_solid_m: Some(cond.kg_m),
            gm0_m: up.gmt_m.unwrap_or(f64::NAN),
            breadth_m: p.breadth_m,
            lwl_m: up.lwl_m,
            cb: up.cb,
            bilge_keel_area_m2: p.bilge_keel_area_m2,
            bar_keel_area_m2: p.bar_keel_area_m2,
            sharp_bilge: p.sharp_bilge,
            windage: self.windage,
            roll_period_s: cond.roll_period_s,
            deck_edge_immersion_deg: self.gz.curve.deck_edge_immersion_deg,
            downflooding_deg: self.gz.curve.downflooding_deg,
            service_speed_kn: cond.service_speed_or(p.service_speed_kn),
            passenger_crowding_moment_tm: cond.passenger_crowding_moment_tm,
            simulated_rollback: None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The box barge 100 × 20 m at T = 5 m, KG 6 m: GM = KB + BM − KG = 2.5 + B²/12T − 6, and
    /// T_φ = 2·C·B/√GM with C = 0.373 + 0.023·B/d − 0.043·L/100 (IS Code 2008 Part A 2.3.4).
    #[test]
    fn the_case_period_is_the_code_formula_at_the_upright_equilibrium() {
        let path =
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("ships/box-barge/ship.toml");
        let ship = crate::ship::load_ship(&path).unwrap();
        let case = ShipModel::new(&ship).case_named("design").unwrap();
        let (b, d, l): (f64, f64, f64) = (20.0, 5.0, 100.0);
        let gm = 2.5 + b * b / (12.0 * d) - 6.0;
        let c = 0.373 + 0.023 * b / d - 0.043 * l / 100.0;
        let t = case.roll.clone().unwrap().period;
        assert_eq!(t.source, crate::dynamics::roll_setup::PeriodSource::Formula);
        assert!((t.period_s - 2.0 * c * b / gm.sqrt()).abs() < 1e-9, "{t:?}");
        // a given period wins
        let mut cond = case.condition.clone();
        cond.roll_period_s = Some(12.5);
        let t = case_roll_period(&case.particulars, &cond, case.upright()).unwrap();
        assert_eq!(
            (t.period_s, t.source),
            (12.5, crate::dynamics::roll_setup::PeriodSource::Given)
        );
    }
}
