//! Limiting KG curve (SOLAS II-1/5-1, MSC/Circ.920 §3.7): for each draft, the largest
//! free-surface-corrected KG at which every criterion of a rule set passes — exactly as
//! `assess` judges it, under the same outside-range policy — and the criterion that fails
//! first above it.
//!
//! Exact method: every trial KG that decides a row re-solves the free-trim equilibrium at
//! every heel (trim depends on KG once heeled, so GZ = KN − KG·sin φ from one set of cross
//! curves is not exact with free trim), and is judged by [`evaluate_condition`], the path
//! `assess` takes. The search is bracketed on one re-solved case per draft moved to each trial
//! KG with its poses held ([`case_at_held_poses`], exact at those poses): [`SCAN_STEPS`] + 1
//! KGs from KB to KMt (the passing set need not start at KB: the weather criterion's tables
//! end at KG/d − 1 = −0.3), then the ends of the highest passing interval narrowed on it by
//! the Illinois variant of regula falsi on the smallest relative margin (bisection where a
//! margin does not decide). Each end is then re-solved at two KGs 0.5 mm apart: when the
//! lower passes and the upper fails the end is confirmed; otherwise the re-solved case
//! nearer the end becomes the new reference and the end is narrowed again. A row the held
//! poses cannot bracket in [`CONFIRM_ROUNDS`] (or where no KG passes, or everything passes to
//! KMt unconfirmed) is searched with re-solved cases only: the scan, then the narrowing to
//! 1 mm.

use super::case::{Case, ShipModel};
use super::evaluate::evaluate_condition;
use super::held_poses::case_at_held_poses;
use crate::hydrostatics::condition::ConditionError;
use crate::hydrostatics::pose::FloatingPosition;
use crate::hydrostatics::upright::hydrostatics_at;
use crate::progress::{Progress, Silent};
use crate::rules::{ConditionAssessment, CriterionResult, OutsideRange, PolicyUse, RuleSet};
use crate::ship::{Condition, Loading};
use rayon::prelude::*;
use serde::Serialize;

/// Width of the final KG bracket, m.
pub const KG_TOLERANCE_M: f64 = 1e-3;
/// Intervals of the first scan from KB to KMt.
pub const SCAN_STEPS: usize = 12;
/// Most trial KGs per row.
const MAX_EVALUATIONS: usize = 120;
/// Rounds of re-solving an end predicted on held poses before the row is searched re-solved.
pub const CONFIRM_ROUNDS: usize = 4;
/// The scan KG (of [`SCAN_STEPS`]) re-solved as the held poses' first reference.
const REFERENCE_STEP: usize = 9;
/// Width to which an end is narrowed on held poses before it is re-solved, m.
const HELD_TOLERANCE_M: f64 = 0.1 * KG_TOLERANCE_M;

/// What a row's limit is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum LimitStatus {
    /// Every criterion passes at `kg_max_m`, something fails 1 mm above it.
    Limited,
    /// Every criterion passes up to KMt (GM = 0): not limited by this rule set.
    PassesToKmt,
    /// No KG tried from KB to KMt passes (`kg_max_m` is absent).
    NoPassingKg,
}

#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct KgLimitRow {
    pub draft_m: f64,
    pub trim_m: f64,
    pub displacement_t: f64,
    pub lcg_m: f64,
    /// The KG range searched: KB and KMt at this draft (m).
    pub kb_m: f64,
    pub kmt_m: f64,
    pub status: LimitStatus,
    /// Largest KG (free-surface corrected) at which every criterion passes.
    pub kg_max_m: Option<f64>,
    /// Lowest KG of the passing interval that ends at `kg_max_m`, when a lower KG fails
    /// (`None`: the interval reaches down to KB).
    pub kg_min_m: Option<f64>,
    /// Id of the criterion that fails first above `kg_max_m` (or, with no passing KG, the
    /// one closest to passing).
    pub governing: Option<String>,
    /// Id of the criterion that fails below `kg_min_m`.
    pub governing_below: Option<String>,
    pub gm_at_limit_m: Option<f64>,
    /// The weather criterion's outside-range policy and who set it (`None`: no weather
    /// criterion in the rule set).
    pub outside_range: Option<OutsideRange>,
    /// How that policy bore on the weather criterion at `kg_max_m`.
    pub weather_at_limit: Option<PolicyUse>,
    /// Trial KGs re-solved (free trim at every heel) for this row.
    pub evaluations: usize,
    pub note: Option<String>,
}

#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct KgLimits {
    pub rule_set: String,
    pub based_on_condition: String,
    pub method: &'static str,
    pub outside_range: Option<OutsideRange>,
    pub limits: Vec<KgLimitRow>,
    pub warnings: Vec<String>,
}

const METHOD: &str = "each limit confirmed by two trial KGs 0.5 mm apart (the lower passing, the upper failing), \
each with free trim re-solved at every heel and judged as `assess` judges it (same outside-range policy); \
the ends found on a re-solved case with its poses held at 13 KGs from KB to KMt and narrowed on it \
(Illinois regula falsi / bisection on the smallest relative criterion margin), re-solved again until confirmed; \
rows not confirmed so are searched on re-solved cases only, to a 1 mm bracket; \
LCG = LCB at the given draft and trim";

/// `margin / |required|`, when both exist and the ratio is a number.
fn relative_margin(c: &CriterionResult) -> Option<f64> {
    let v = c.margin? / c.required?.abs().max(1e-3);
    (!v.is_nan()).then_some(v)
}

/// Smallest relative margin: positive when everything passes, negative when something fails;
/// −∞ when a failing criterion has no negative margin to interpolate on (not evaluable, not
/// assessed), +∞ when no passing criterion has a margin.
fn score(a: &ConditionAssessment) -> f64 {
    a.criteria
        .iter()
        .map(|c| match relative_margin(c) {
            Some(v) if c.pass => v.max(0.0),
            Some(v) if v < 0.0 => v,
            _ if c.pass => f64::INFINITY,
            _ => f64::NEG_INFINITY,
        })
        .fold(f64::INFINITY, f64::min)
}

/// The failing criterion furthest from passing (a failure without a negative margin first).
fn governing(a: &ConditionAssessment) -> Option<String> {
    let key = |c: &CriterionResult| {
        relative_margin(c)
            .filter(|v| *v < 0.0)
            .unwrap_or(f64::NEG_INFINITY)
    };
    a.criteria
        .iter()
        .filter(|c| !c.pass)
        .min_by(|x, y| key(x).total_cmp(&key(y)))
        .map(|c| c.id.clone())
}

fn weather_use(a: &ConditionAssessment) -> Option<PolicyUse> {
    a.criteria
        .iter()
        .find(|c| c.kind == crate::rules::weather::KIND)
        .map(|c| c.outside_range.clone())
}

struct Trial<'a> {
    model: &'a ShipModel<'a>,
    rules: &'a RuleSet,
    base: Condition,
    displacement_t: f64,
}

/// One evaluated trial KG.
#[derive(Clone)]
struct Point {
    kg: f64,
    a: ConditionAssessment,
    score: f64,
    /// The re-solved case (`None`: judged on held poses).
    case: Option<Case>,
}

type Eval<'e> = &'e (dyn Fn(f64) -> Result<Point, ConditionError> + Sync);

impl Trial<'_> {
    fn at(&self, kg_fluid: f64) -> Result<Point, ConditionError> {
        let mut c = self.base.clone();
        // The rule's KG is the fluid KG: take the solid KG so that KG + FSM/Δ = kg_fluid.
        c.kg_m = kg_fluid - c.free_surface_moment_tm / self.displacement_t;
        let case = self.model.case(&c)?;
        let a = evaluate_condition(self.rules, &case).assessment;
        Ok(Point {
            kg: kg_fluid,
            score: score(&a),
            a,
            case: Some(case),
        })
    }

    /// Trial KG `kg_fluid` judged on `reference`'s poses held.
    fn held(&self, kg_fluid: f64, reference: &Case) -> Point {
        let a = evaluate_condition(self.rules, &case_at_held_poses(reference, kg_fluid)).assessment;
        Point {
            kg: kg_fluid,
            score: score(&a),
            a,
            case: None,
        }
    }

    /// Narrows a bracket with a passing and a failing end to [`KG_TOLERANCE_M`] on re-solved
    /// cases; returns the passing and the failing end.
    fn refine(
        &self,
        pass: Point,
        fail: Point,
        evaluations: &mut usize,
    ) -> Result<(Point, Point), ConditionError> {
        refine_with(pass, fail, KG_TOLERANCE_M, &|x| self.at(x), evaluations)
    }

    /// Confirms the end of a passing interval between `pass_kg` and `fail_kg` (passing and
    /// failing on `reference`'s held poses) on re-solved cases 0.5 mm apart: the passing and
    /// the failing end, or `None` when [`CONFIRM_ROUNDS`] do not confirm it.
    fn confirm(
        &self,
        mut pass_kg: f64,
        mut fail_kg: f64,
        reference: &Case,
        evaluations: &mut usize,
    ) -> Result<Option<(Point, Point)>, ConditionError> {
        let mut newer: Option<Case> = None;
        for _ in 0..CONFIRM_ROUNDS {
            let r = newer.as_ref().unwrap_or(reference);
            let (hp, hf) = (self.held(pass_kg, r), self.held(fail_kg, r));
            if !hp.a.pass || hf.a.pass {
                return Ok(None);
            }
            let mut held_trials = 0;
            let eval = |x: f64| Ok(self.held(x, r));
            let (p, _) = refine_with(hp, hf, HELD_TOLERANCE_M, &eval, &mut held_trials)?;
            let up = (fail_kg - pass_kg).signum();
            let (kp, kf) = (p.kg, p.kg + 0.5 * KG_TOLERANCE_M * up);
            let (ep, ef) = rayon::join(|| self.at(kp), || self.at(kf));
            let (ep, ef) = (ep?, ef?);
            *evaluations += 2;
            match (ep.a.pass, ef.a.pass) {
                (true, false) => return Ok(Some((ep, ef))),
                (false, _) => {
                    fail_kg = kp;
                    newer = ep.case;
                }
                (true, true) => {
                    pass_kg = kf;
                    newer = ef.case;
                }
            }
        }
        Ok(None)
    }
}

/// Narrows a bracket with a passing and a failing end to `tol_m`, judging with `eval`;
/// returns the passing and the failing end.
fn refine_with(
    mut pass: Point,
    mut fail: Point,
    tol_m: f64,
    eval: Eval,
    evaluations: &mut usize,
) -> Result<(Point, Point), ConditionError> {
    let (mut f_pass, mut f_fail) = (pass.score, fail.score);
    let mut side = 0i8;
    while (pass.kg - fail.kg).abs() > tol_m && *evaluations < MAX_EVALUATIONS {
        let (lo, hi) = (pass.kg.min(fail.kg), pass.kg.max(fail.kg));
        let mut x = 0.5 * (lo + hi);
        if f_pass.is_finite() && f_fail.is_finite() && f_pass > f_fail {
            let xr = fail.kg - f_fail * (pass.kg - fail.kg) / (f_pass - f_fail);
            if xr > lo && xr < hi {
                x = xr;
            }
        }
        // Keep the step from stalling at one end of the bracket.
        x = x.clamp(lo + 0.25 * tol_m, hi - 0.25 * tol_m);
        let p = eval(x)?;
        *evaluations += 1;
        if p.a.pass {
            f_pass = p.score;
            pass = p;
            if side == -1 {
                f_fail *= 0.5;
            }
            side = -1;
        } else {
            f_fail = p.score;
            fail = p;
            if side == 1 {
                f_pass *= 0.5;
            }
            side = 1;
        }
    }
    Ok((pass, fail))
}

/// The limiting KG at each draft (at Lpp/2) with trim `trim_m`, other inputs (density,
/// free-surface moment, TCG, windage without a profile, speed) from the condition of `base`;
/// each trial KG is a case of `model`'s hull.
pub fn kg_limits(
    model: &ShipModel,
    rules: &RuleSet,
    drafts_m: &[f64],
    trim_m: f64,
    base: &Case,
) -> Result<KgLimits, ConditionError> {
    kg_limits_observed(model, rules, drafts_m, trim_m, base, &Silent)
}

/// [`kg_limits`], telling `progress` of each draft done (one stage, a step per draft).
pub fn kg_limits_observed(
    model: &ShipModel,
    rules: &RuleSet,
    drafts_m: &[f64],
    trim_m: f64,
    base: &Case,
    progress: &dyn Progress,
) -> Result<KgLimits, ConditionError> {
    let ship = model.ship;
    let base = &base.condition;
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
    progress.begin("limiting KG, drafts", drafts_m.len() as u64);
    let rows = drafts_m
        .par_iter()
        .map(|&d| {
            let row = limit_at(model, rules, base, d, trim_m);
            progress.step();
            row
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(KgLimits {
        rule_set: rules.name.clone(),
        based_on_condition: base.name.clone(),
        method: METHOD,
        outside_range: rules.outside_range(),
        limits: rows,
        warnings,
    })
}

fn limit_at(
    model: &ShipModel,
    rules: &RuleSet,
    base: &Condition,
    draft_m: f64,
    trim_m: f64,
) -> Result<KgLimitRow, ConditionError> {
    let hull = &model.hull;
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
        model,
        rules,
        base: c,
        displacement_t: h.displacement_t,
    };
    let mut row = KgLimitRow {
        draft_m,
        trim_m,
        displacement_t: h.displacement_t,
        lcg_m: h.lcb_m,
        kb_m: h.kb_m,
        kmt_m: h.kmt_m,
        status: LimitStatus::NoPassingKg,
        kg_max_m: None,
        kg_min_m: None,
        governing: None,
        governing_below: None,
        gm_at_limit_m: None,
        outside_range: rules.outside_range(),
        weather_at_limit: None,
        evaluations: 0,
        note: None,
    };
    let (kb, kmt) = (h.kb_m, h.kmt_m);
    let scan_kg = |i: usize| kb + (kmt - kb) * i as f64 / SCAN_STEPS as f64;
    let reference = trial.at(scan_kg(REFERENCE_STEP))?;
    row.evaluations = 1;
    let found = match bracketed(&trial, &reference, &scan_kg, &mut row.evaluations)? {
        Some(found) => found,
        None => match resolved(&trial, reference, &scan_kg, &mut row.evaluations)? {
            Ok(found) => found,
            Err(best) => {
                row.governing = governing(&best.a);
                row.note = Some(format!(
                    "no KG passes: every criterion was tried at {} KGs from KB = {kb:.3} m to KMt = {kmt:.3} m",
                    SCAN_STEPS + 1
                ));
                return Ok(row);
            }
        },
    };
    let at_limit = match found.above {
        None => {
            row.status = LimitStatus::PassesToKmt;
            row.note = Some(
                "passes up to GM = 0; the curve is not limited by this rule set below KMt".into(),
            );
            found.at_limit
        }
        Some(fail) => {
            row.status = LimitStatus::Limited;
            row.governing = governing(&fail.a);
            found.at_limit
        }
    };
    if let Some((pass, fail)) = found.below {
        row.kg_min_m = Some(pass.kg);
        row.governing_below = governing(&fail.a);
    }
    row.kg_max_m = Some(at_limit.kg);
    row.gm_at_limit_m = Some(kmt - at_limit.kg);
    row.weather_at_limit = weather_use(&at_limit.a);
    if let Some(st) = row.weather_at_limit.as_ref().and_then(PolicyUse::statement) {
        row.note = Some(match row.note.take() {
            Some(n) => format!("{n}; at KGmax the weather criterion is {st}"),
            None => format!("at KGmax the weather criterion is {st}"),
        });
    }
    Ok(row)
}

/// The ends of a row's highest passing interval, each a passing and a failing re-solved
/// trial at most 1 mm apart.
struct Found {
    /// Passing at KGmax.
    at_limit: Point,
    /// Failing just above KGmax (`None`: passes to KMt).
    above: Option<Point>,
    /// Passing at KGmin and failing just below it (`None`: the interval reaches KB).
    below: Option<(Point, Point)>,
}

/// Highest passing interval of `scan` (by its points' verdicts): the indices of its top and
/// bottom, `None` when nothing passes.
fn highest_interval(scan: &[Point]) -> Option<(usize, usize)> {
    let top = scan.iter().rposition(|p| p.a.pass)?;
    let bottom = (0..=top)
        .rev()
        .take_while(|&i| scan[i].a.pass)
        .last()
        .unwrap_or(top);
    Some((top, bottom))
}

/// The row bracketed on `reference`'s held poses and confirmed on re-solved cases; `None`
/// when they do not confirm it (the row is then searched re-solved).
fn bracketed(
    trial: &Trial,
    reference: &Point,
    scan_kg: &(dyn Fn(usize) -> f64 + Sync),
    evaluations: &mut usize,
) -> Result<Option<Found>, ConditionError> {
    let r = reference.case.as_ref().expect("the reference is re-solved");
    let scan: Vec<Point> = (0..=SCAN_STEPS)
        .into_par_iter()
        .map(|i| trial.held(scan_kg(i), r))
        .collect();
    let Some((top, bottom)) = highest_interval(&scan) else {
        return Ok(None);
    };
    let (at_limit, above) = if top == SCAN_STEPS {
        let p = trial.at(scan_kg(SCAN_STEPS))?;
        *evaluations += 1;
        if !p.a.pass {
            return Ok(None);
        }
        (p, None)
    } else {
        match trial.confirm(scan[top].kg, scan[top + 1].kg, r, evaluations)? {
            Some((pass, fail)) => (pass, Some(fail)),
            None => return Ok(None),
        }
    };
    let below = if bottom > 0 {
        match trial.confirm(scan[bottom].kg, scan[bottom - 1].kg, r, evaluations)? {
            Some(b) => Some(b),
            None => return Ok(None),
        }
    } else {
        None
    };
    Ok(Some(Found {
        at_limit,
        above,
        below,
    }))
}

/// The row searched on re-solved cases only: the scan (`reference` is its point
/// [`REFERENCE_STEP`]), the ends of the highest passing interval narrowed to 1 mm. `Err`
/// holds the point closest to passing when no scanned KG passes.
fn resolved(
    trial: &Trial,
    reference: Point,
    scan_kg: &(dyn Fn(usize) -> f64 + Sync),
    evaluations: &mut usize,
) -> Result<Result<Found, Point>, ConditionError> {
    let mut scan: Vec<Point> = (0..=SCAN_STEPS)
        .into_par_iter()
        .filter(|&i| i != REFERENCE_STEP)
        .map(|i| trial.at(scan_kg(i)))
        .collect::<Result<_, _>>()?;
    scan.insert(REFERENCE_STEP, reference);
    *evaluations += SCAN_STEPS;
    let Some((top, bottom)) = highest_interval(&scan) else {
        let best = scan
            .into_iter()
            .max_by(|x, y| x.score.total_cmp(&y.score))
            .expect("the scan has points");
        return Ok(Err(best));
    };
    let mut scan: Vec<Option<Point>> = scan.into_iter().map(Some).collect();
    let mut take = |i: usize| scan[i].take().expect("each scan point is taken once");
    let upper_pass = take(top);
    let lower = (bottom > 0).then(|| (take(bottom), take(bottom - 1)));
    let (at_limit, above) = if top == SCAN_STEPS {
        (upper_pass, None)
    } else {
        let (pass, fail) = trial.refine(upper_pass, take(top + 1), evaluations)?;
        (pass, Some(fail))
    };
    let below = match lower {
        Some((pass, fail)) => Some(trial.refine(pass, fail, evaluations)?),
        None => None,
    };
    Ok(Ok(Found {
        at_limit,
        above,
        below,
    }))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rules::Verdict;

    fn result(id: &str, pass: bool, margin: Option<f64>, required: Option<f64>) -> CriterionResult {
        CriterionResult {
            id: id.into(),
            title: String::new(),
            kind: "area",
            reference: String::new(),
            value: None,
            required,
            unit: "m",
            pass,
            verdict: if pass {
                Verdict::Pass
            } else {
                Verdict::Fail { reason: None }
            },
            margin,
            details: crate::rules::CriterionDetails::None,
            outside_range: PolicyUse::NotApplicable,
            warnings: vec![],
        }
    }

    fn assessment(criteria: Vec<CriterionResult>) -> ConditionAssessment {
        ConditionAssessment {
            name: "t".into(),
            rule_set: "t".into(),
            pass: criteria.iter().all(|c| c.pass),
            criteria,
        }
    }

    /// An infinite limit gives a NaN relative margin (−∞/∞): ordered, not a panic.
    #[test]
    fn infinite_limits_and_nan_margins_do_not_panic() {
        let a = assessment(vec![
            result("inf", false, Some(f64::NEG_INFINITY), Some(f64::INFINITY)),
            result("nan", false, Some(f64::NAN), Some(0.2)),
            result("small", false, Some(-0.01), Some(0.1)),
            result("ok", true, Some(0.5), Some(0.1)),
        ]);
        assert_eq!(score(&a), f64::NEG_INFINITY);
        // the failures without a usable negative margin come first, in their order
        assert_eq!(governing(&a).as_deref(), Some("inf"));
        let b = assessment(vec![
            result("a", false, Some(-0.02), Some(0.1)),
            result("b", false, Some(-0.05), Some(0.1)),
        ]);
        assert_eq!(governing(&b).as_deref(), Some("b"));
        assert!((score(&b) + 0.5).abs() < 1e-12);
        let c = assessment(vec![result("ok", true, Some(f64::NAN), Some(0.1))]);
        assert_eq!(score(&c), f64::INFINITY);
    }

    /// The observer is told of every draft, and observing changes no result: the rows are
    /// bit-identical to the unobserved run's, in the drafts' order.
    #[test]
    fn an_observer_sees_each_draft_and_changes_nothing() {
        let path =
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("ships/box-barge/ship.toml");
        let ship = crate::ship::load_ship(&path).unwrap();
        let rules = crate::rules::builtin::default_rule_set().unwrap();
        let drafts = [1.5, 2.5, 3.5];
        let model = crate::assessment::ShipModel::new(&ship);
        let base = model.case(&ship.conditions[0]).unwrap();
        let plain = kg_limits(&model, &rules, &drafts, 0.0, &base).unwrap();
        let seen = crate::progress::counting::Counting::default();
        let observed = kg_limits_observed(&model, &rules, &drafts, 0.0, &base, &seen).unwrap();
        assert_eq!(
            serde_json::to_string(&plain).unwrap(),
            serde_json::to_string(&observed).unwrap()
        );
        let drafts_out: Vec<f64> = observed.limits.iter().map(|r| r.draft_m).collect();
        assert_eq!(drafts_out, drafts);
        let stages = seen.stages.lock().unwrap();
        assert_eq!(*stages, vec![("limiting KG, drafts".to_string(), 3, 3)]);
    }
}
