//! Every warning of an assessment in one list: the ship's, each condition's and criterion's
//! (already gathered in `Assessment.warnings`), the weather criterion's empirical-range notes,
//! the simulations', unconfirmed SGISC constants, the limiting-KG curve's, and solver
//! iterations near their limit. Duplicates are dropped, order kept.

use super::Extras;
use crate::assessment::Assessment;

/// Share of the iteration limit above which a condition's solver use is reported.
pub const ITERATIONS_NEAR_LIMIT: f64 = 0.8;

pub fn collect(a: &Assessment, _x: &Extras) -> Vec<String> {
    let mut w: Vec<String> = a.warnings.clone();
    for c in &a.conditions {
        for cr in c.criteria.iter().filter(|cr| cr.kind == "weather") {
            if let Some(d) = cr.details.weather() {
                w.extend(
                    d.empirical_range_notes.iter().map(|n| {
                        format!("{} / {}: outside the empirical range: {n}", c.name, cr.id)
                    }),
                );
            }
        }
        if let Some(s) = &c.weather_sim {
            w.extend(
                s.warnings
                    .iter()
                    .map(|m| format!("{} / weather simulation: {m}", c.name)),
            );
        }
        if let Some(p) = &c.paramroll {
            w.extend(
                p.warnings
                    .iter()
                    .map(|m| format!("{} / parametric roll: {m}", c.name)),
            );
            w.extend(p.unconfirmed.iter().map(|m| {
                format!(
                    "{} / parametric roll: unconfirmed SGISC constant: {m}",
                    c.name
                )
            }));
        }
        let s = &c.solver;
        if s.iteration_limit > 0
            && s.max_iterations_per_heel as f64 >= ITERATIONS_NEAR_LIMIT * s.iteration_limit as f64
        {
            w.push(format!(
                "{}: the equilibrium solver needed {} of its {} iterations at one heel",
                c.name, s.max_iterations_per_heel, s.iteration_limit
            ));
        }
    }
    if let Some(k) = &a.kg_limits {
        w.extend(k.warnings.iter().map(|m| format!("limiting KG: {m}")));
    }
    let mut seen = std::collections::HashSet::new();
    w.retain(|m| seen.insert(m.clone()));
    w
}
