//! Limiting KG curve (SOLAS II-1/5-1, MSC/Circ.920 §3.7): for each draft, the largest
//! free-surface-corrected KG that meets every criterion of a rule set, and the criterion that
//! governs there.
//!
//! Exact method: every trial KG re-solves the free-trim equilibrium at every heel (trim
//! depends on KG once heeled, so GZ = KN − KG·sin φ from one set of cross curves is not
//! exact with free trim). The bracket [KB, KMt] is narrowed by the Illinois variant of
//! regula falsi on the smallest relative margin, falling back to bisection, until it is
//! narrower than 1 mm; the lower end, at which everything passes, is returned.

use super::{assessment_heels_deg, condition_windage, rule_input};
use crate::hydrostatics::condition::{condition_gz, hull_model, resolve, ConditionError};
use crate::hydrostatics::model::HullModel;
use crate::hydrostatics::pose::FloatingPosition;
use crate::hydrostatics::upright::hydrostatics_at;
use crate::rules::{assess, ConditionAssessment, RuleSet, Verdict};
use crate::ship::{Condition, Loading, Ship};
use rayon::prelude::*;
use serde::Serialize;

/// Width of the final KG bracket, m.
pub const KG_TOLERANCE_M: f64 = 1e-3;

#[derive(Debug, Clone, Serialize)]
pub struct KgLimitRow {
    pub draft_m: f64,
    pub trim_m: f64,
    pub displacement_t: f64,
    pub lcg_m: f64,
    /// Largest KG (free-surface corrected) meeting every criterion; `None` when even KG = KB fails.
    pub kg_max_m: Option<f64>,
    /// Id of the criterion that fails first above `kg_max_m` (or already at KB).
    pub governing: Option<String>,
    pub gm_at_limit_m: Option<f64>,
    pub evaluations: usize,
    pub note: Option<String>,
}

#[derive(Debug, Clone, Serialize)]
pub struct KgLimits {
    pub rule_set: String,
    pub based_on_condition: String,
    pub method: &'static str,
    pub limits: Vec<KgLimitRow>,
    pub warnings: Vec<String>,
}

const METHOD: &str = "free trim re-solved at every heel for every trial KG; Illinois regula falsi / bisection on the \
smallest relative criterion margin to a 1 mm bracket; LCG = LCB at the given draft and trim";

/// A criterion counts as met for the limiting curve when it passes, or when its margin is
/// non-negative but the ship lies outside the empirical range of the weather criterion's
/// tables (the row then says so: the limit rests on an extrapolated φ1).
fn met(c: &crate::rules::CriterionResult) -> bool {
    c.pass
        || matches!(c.verdict, Verdict::NeedsAlternativeAssessment { .. })
            && c.margin.is_some_and(|m| m >= 0.0)
}

fn all_met(a: &ConditionAssessment) -> bool {
    !a.criteria.is_empty() && a.criteria.iter().all(met)
}

fn flagged(a: &ConditionAssessment) -> bool {
    a.criteria
        .iter()
        .any(|c| matches!(c.verdict, Verdict::NeedsAlternativeAssessment { .. }))
}

/// Smallest relative margin; −∞ when a criterion cannot pass (not evaluable, alternative
/// assessment needed, or no margin).
fn score(a: &ConditionAssessment) -> f64 {
    a.criteria
        .iter()
        .map(|c| match (c.margin, c.required) {
            (Some(m), Some(r)) if met(c) || m < 0.0 => m / r.abs().max(1e-3),
            _ if met(c) => f64::INFINITY,
            _ => f64::NEG_INFINITY,
        })
        .fold(f64::INFINITY, f64::min)
}

/// The failing criterion with the smallest relative margin.
fn governing(a: &ConditionAssessment) -> Option<String> {
    a.criteria
        .iter()
        .filter(|c| !met(c))
        .min_by(|x, y| {
            let k = |c: &crate::rules::CriterionResult| {
                c.margin
                    .zip(c.required)
                    .map(|(m, r)| m / r.abs().max(1e-3))
                    .unwrap_or(f64::NEG_INFINITY)
            };
            k(x).partial_cmp(&k(y)).unwrap()
        })
        .map(|c| c.id.clone())
}

struct Trial<'a> {
    ship: &'a Ship,
    hull: &'a HullModel,
    rules: &'a RuleSet,
    base: Condition,
}

impl Trial<'_> {
    fn assess(&self, kg_fluid: f64) -> Result<ConditionAssessment, ConditionError> {
        let mut c = self.base.clone();
        let disp = match c.loading {
            Loading::Displacement { displacement_t } => displacement_t,
            Loading::Draft { .. } => unreachable!("trial conditions are displacement-given"),
        };
        // The rule's KG is the fluid KG: take the solid KG so that KG + FSM/Δ = kg_fluid.
        c.kg_m = kg_fluid - c.free_surface_moment_tm / disp;
        let rc = resolve(self.ship, self.hull, &c)?;
        let (r, _) = condition_gz(self.hull, &c, &rc, &assessment_heels_deg(), true)?;
        let windage = condition_windage(self.ship, &c, &r.upright);
        let input = rule_input(self.ship, &c, &r.curve, &r.upright, rc.kg_fluid_m, windage);
        Ok(assess(self.rules, &input))
    }
}

/// The limiting KG at each draft (at Lpp/2) with trim `trim_m`, other inputs (density,
/// free-surface moment, TCG, windage without a profile, speed) from `base`.
pub fn kg_limits(
    ship: &Ship,
    rules: &RuleSet,
    drafts_m: &[f64],
    trim_m: f64,
    base: &Condition,
) -> Result<KgLimits, ConditionError> {
    let hull = hull_model(ship);
    let mut warnings = Vec::new();
    if base.roll_period_s.is_some() {
        warnings.push(format!(
            "condition {:?} gives a measured roll period; it holds for its own KG only, so the limiting KG uses T = 2CB/√GM",
            base.name
        ));
    }
    if ship.windage_profile.is_none() && base.windage.is_some() {
        warnings.push(format!(
            "no [windage] profile: the windage area and centroid height of condition {:?} are held at every draft",
            base.name
        ));
    }
    let rows = drafts_m
        .par_iter()
        .map(|&d| limit_at(ship, &hull, rules, base, d, trim_m))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(KgLimits {
        rule_set: rules.name.clone(),
        based_on_condition: base.name.clone(),
        method: METHOD,
        limits: rows,
        warnings,
    })
}

fn limit_at(
    ship: &Ship,
    hull: &HullModel,
    rules: &RuleSet,
    base: &Condition,
    draft_m: f64,
    trim_m: f64,
) -> Result<KgLimitRow, ConditionError> {
    let pos = FloatingPosition::from_draft(draft_m, trim_m, hull.lpp_m);
    let ints = hull.prepared.integrate(&pos);
    let h = hydrostatics_at(hull, &pos, &ints, base.water_density_t_m3, None);
    let mut c = base.clone();
    c.loading = Loading::Displacement {
        displacement_t: h.displacement_t,
    };
    c.lcg_m = h.lcb_m;
    c.roll_period_s = None;
    let trial = Trial {
        ship,
        hull,
        rules,
        base: c,
    };
    let mut row = KgLimitRow {
        draft_m,
        trim_m,
        displacement_t: h.displacement_t,
        lcg_m: h.lcb_m,
        kg_max_m: None,
        governing: None,
        gm_at_limit_m: None,
        evaluations: 0,
        note: None,
    };
    let (mut lo, mut hi) = (h.kb_m, h.kmt_m);
    let a_lo = trial.assess(lo)?;
    row.evaluations += 1;
    if !all_met(&a_lo) {
        row.governing = governing(&a_lo);
        row.note = Some(format!("fails already at KG = KB = {lo:.3} m"));
        return Ok(row);
    }
    let a_hi = trial.assess(hi)?;
    row.evaluations += 1;
    if all_met(&a_hi) {
        row.kg_max_m = Some(hi);
        row.note =
            Some("passes up to GM = 0; the curve is not limited by this rule set below KMt".into());
        return Ok(row);
    }
    let (mut f_lo, mut f_hi) = (score(&a_lo), score(&a_hi));
    let mut gov = governing(&a_hi);
    let mut side = 0i8;
    let mut flagged_at_lo = flagged(&a_lo);
    while hi - lo > KG_TOLERANCE_M && row.evaluations < 80 {
        let mut x = 0.5 * (lo + hi);
        if f_lo.is_finite() && f_hi.is_finite() && f_lo > f_hi {
            let xr = hi - f_hi * (hi - lo) / (f_hi - f_lo);
            if xr > lo && xr < hi {
                x = xr;
            }
        }
        // Keep the step from stalling at one end of the bracket.
        x = x.clamp(lo + 0.25 * KG_TOLERANCE_M, hi - 0.25 * KG_TOLERANCE_M);
        let a = trial.assess(x)?;
        row.evaluations += 1;
        let f = score(&a);
        if all_met(&a) {
            lo = x;
            flagged_at_lo = flagged(&a);
            f_lo = f;
            if side == -1 {
                f_hi *= 0.5;
            }
            side = -1;
        } else {
            hi = x;
            f_hi = f;
            gov = governing(&a);
            if side == 1 {
                f_lo *= 0.5;
            }
            side = 1;
        }
    }
    if flagged_at_lo {
        row.note = Some("at this KG the weather criterion is outside its tables' empirical range (alternative assessment needed)".into());
    }
    row.kg_max_m = Some(lo);
    row.gm_at_limit_m = Some(h.kmt_m - lo);
    row.governing = gov;
    Ok(row)
}
