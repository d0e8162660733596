//! Conditions derived from another (`derive_from`): the standard arrival conditions of
//! IS Code 2008 Part B 3.4.1 are their departure with 10 % stores and fuel.
//!
//! A derived condition takes its base's items, tanks and `free_surface`. Its `consumables`
//! factor scales the volume of every base tank marked `consumable = true` (the same liquid,
//! so the same density). Its own `items` and `tanks` entries replace the base's entry of the
//! same name, or add one, and are taken as written (not scaled). Every other key (water
//! density, windage, roll data, damping) is its own, as for any condition. The base must be
//! built from parts and not itself derived.

use super::ctx::Ctx;
use super::error::ShipError;
use super::parts_condition::PartsCondition;
use super::tank_spec::TankSpec;
use std::collections::HashSet;
use std::ops::Range;

/// A checked condition of the parts form before its base is merged in.
pub(super) struct Pending {
    pub cond: PartsCondition,
    pub free_surface_given: bool,
    /// Where `derive_from` is written.
    pub derive_span: Option<Range<usize>>,
}

/// Every condition complete: derived ones merged with their base.
pub(super) fn expand_derived(
    cx: &Ctx,
    pending: Vec<Pending>,
    direct_names: &HashSet<String>,
    tanks: &[TankSpec],
    warnings: &mut Vec<String>,
) -> Result<Vec<PartsCondition>, ShipError> {
    let mut out = Vec::with_capacity(pending.len());
    for p in &pending {
        let Some(d) = &p.cond.derived_from else {
            out.push(p.cond.clone());
            continue;
        };
        let c = Some(p.cond.name.as_str());
        let err = |why: String| cx.err("condition.derive_from", c, p.derive_span.clone(), why);
        if d.base == p.cond.name {
            return Err(err("a condition cannot be derived from itself".into()));
        }
        let Some(base) = pending.iter().find(|q| q.cond.name == d.base) else {
            if direct_names.contains(&d.base) {
                return Err(err(format!(
                    "condition '{}' is given directly (displacement or draft, kg, lcg): derive \
                     only from a condition built from the lightship, items and tanks",
                    d.base
                )));
            }
            let known: Vec<String> = pending
                .iter()
                .filter(|q| q.cond.derived_from.is_none())
                .map(|q| format!("'{}'", q.cond.name))
                .collect();
            return Err(err(format!(
                "no condition named '{}' to derive from; the conditions built from parts are {}",
                d.base,
                if known.is_empty() {
                    "(none)".to_string()
                } else {
                    known.join(", ")
                }
            )));
        };
        if base.cond.derived_from.is_some() {
            return Err(err(format!(
                "condition '{}' is itself derived: derive from the condition it is derived from, \
                 or give '{}' in full",
                d.base, d.base
            )));
        }
        let mut cond = p.cond.clone();
        let mut items = base.cond.items.clone();
        for own in &p.cond.items {
            match items.iter_mut().find(|i| i.name == own.name) {
                Some(slot) => *slot = own.clone(),
                None => items.push(own.clone()),
            }
        }
        let factor = d.consumables.unwrap_or(1.0);
        let consumable = |name: &str| tanks.iter().any(|t| t.name == name && t.consumable);
        if d.consumables.is_some() && !base.cond.tanks.iter().any(|f| consumable(&f.tank)) {
            warnings.push(format!(
                "condition '{}': `consumables` has no effect, since no tank of '{}' is marked \
                 `consumable = true`",
                p.cond.name, d.base
            ));
        }
        let mut fills: Vec<_> = base
            .cond
            .tanks
            .iter()
            .map(|f| {
                let mut f = f.clone();
                if consumable(&f.tank) {
                    f.scale *= factor;
                }
                f
            })
            .collect();
        for own in &p.cond.tanks {
            match fills.iter_mut().find(|f| f.tank == own.tank) {
                Some(slot) => *slot = own.clone(),
                None => fills.push(own.clone()),
            }
        }
        cond.items = items;
        cond.tanks = fills;
        if !p.free_surface_given {
            cond.free_surface = base.cond.free_surface;
        }
        out.push(cond);
    }
    Ok(out)
}
