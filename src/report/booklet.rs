//! Everything the booklet shows, computed as `intact report` computes it: the assessment of
//! the chosen conditions with the simulated weather criterion and the parametric-roll
//! screening, the limiting-KG curve, and the ship-level tables. The command line and the
//! service both call [`booklet`].

use super::sections::ship_tables::{self, ShipTables};
use crate::assessment::assessed::{Assessed, AssessedError};
use crate::assessment::{add_dynamics_observed, add_kg_limits_observed, assess_cases, ShipModel};
use crate::hydrostatics::tanks::load_ship;
use crate::progress::Progress;
use crate::rules::RuleSet;
use std::path::Path;

/// The drafts of the limiting-KG curve.
#[derive(Debug, Clone, PartialEq)]
pub enum KgDrafts {
    /// 0.6·d to min(1.1·d, D − 0.5) of the first reported condition ([`auto_kg_drafts`]).
    Auto,
    Given(Vec<f64>),
    Off,
}

/// Drafts of the default limiting-KG curve: 11 from 0.6·d to min(1.1·d, D − 0.5).
pub fn auto_kg_drafts(draft_m: f64, depth_m: f64) -> Option<Vec<f64>> {
    let (lo, hi) = (0.6 * draft_m, (1.1 * draft_m).min(depth_m - 0.5));
    (hi > lo && lo > 0.0).then(|| (0..11).map(|i| lo + (hi - lo) * i as f64 / 10.0).collect())
}

/// The booklet's contents.
pub struct Booklet {
    /// The assessment; its warnings: the rule set's, the curve's note, the assessment's,
    /// the curve's own.
    pub assessed: Assessed,
    pub tables: ShipTables,
}

/// Assesses `names` (none: every condition) of the ship at `ship_path` for the booklet.
pub fn booklet(
    ship_path: &Path,
    rules: &RuleSet,
    rule_warnings: Vec<String>,
    names: &[String],
    kg: &KgDrafts,
    progress: &dyn Progress,
) -> Result<Booklet, AssessedError> {
    let ship = load_ship(ship_path)?;
    for n in names {
        ship.condition(n)?;
    }
    let model = ShipModel::new(&ship);
    let cases = model.cases(names)?;
    let mut a = assess_cases(&model, rules, &cases);
    add_dynamics_observed(&model, rules, &cases, &mut a, progress);
    let mut warnings = rule_warnings;
    if let Some(first) = a.conditions.first() {
        let drafts = match kg {
            KgDrafts::Off => None,
            KgDrafts::Given(d) => Some(d.clone()),
            KgDrafts::Auto => {
                let d = auto_kg_drafts(first.hydrostatics.draft_m, model.ship.particulars.depth_m);
                if d.is_none() {
                    warnings.push(format!(
                        "no limiting-KG curve: no draft range between 0.6·d and D − 0.5 for condition {:?}",
                        first.name
                    ));
                }
                d
            }
        };
        if let Some(d) = drafts {
            add_kg_limits_observed(&model, rules, &cases, &d, &mut a, progress)?;
        }
    }
    warnings.extend(a.warnings.iter().cloned());
    warnings.extend(a.kg_limits.iter().flat_map(|k| k.warnings.iter().cloned()));
    let tables = ship_tables::compute(&model, &cases);
    Ok(Booklet {
        assessed: Assessed {
            assessment: a,
            warnings,
        },
        tables,
    })
}

#[cfg(test)]
mod tests {
    use super::auto_kg_drafts;

    #[test]
    fn default_drafts_span_the_stated_range() {
        let d = auto_kg_drafts(9.5, 15.4).unwrap();
        assert_eq!(d.len(), 11);
        assert!((d[0] - 5.7).abs() < 1e-12 && (d[10] - 10.45).abs() < 1e-12);
        // Deep draft: capped at D − 0.5.
        let d = auto_kg_drafts(9.0, 10.0).unwrap();
        assert!((d[10] - 9.5).abs() < 1e-12);
        assert!(auto_kg_drafts(9.0, 5.0).is_none());
    }
}
