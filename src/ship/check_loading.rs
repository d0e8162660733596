//! Checks of `[lightship]`, `[[tank]]` and of the conditions built from them: every number
//! finite and in range, names known and unique, one form per condition. What needs the tanks'
//! geometry (a sounding above a tank, a mass beyond its capacity, tanks inside the hull and
//! apart) is checked when the ship is loaded (`tank_geometry.rs`).

use super::check_condition::{check_settings, condition_name};
use super::ctx::{Ctx, Rule};
use super::error::ShipError;
use super::lightship::{DeadweightItem, Lightship};
use super::parse::LengthUnit;
use super::particulars::Particulars;
use super::parts_condition::{Derivation, FreeSurfaceMode, PartsCondition, TankAmount, TankFill};
use super::raw::{RawCondition, S};
use super::raw_loading::{RawBox, RawLightship, RawTank};
use super::span::span_line_col;
use super::tank_spec::{TankShape, TankSpec};
use crate::geometry::AxisBox;
use std::collections::HashSet;

/// Whether a condition is given as lightship + items + tanks (any of their keys present).
pub(super) fn is_parts_form(r: &RawCondition) -> bool {
    r.items.is_some()
        || r.tanks.is_some()
        || r.free_surface.is_some()
        || r.derive_from.is_some()
        || r.consumables.is_some()
}

pub(super) fn check_lightship(
    cx: &Ctx,
    r: &S<RawLightship>,
    p: &Particulars,
) -> Result<Lightship, ShipError> {
    use Rule::*;
    let r = r.get_ref();
    let (l, half_b) = (p.lpp_m, p.breadth_m / 2.0);
    Ok(Lightship {
        mass_t: cx.num("lightship.mass_t", None, &r.mass_t, Positive)?,
        lcg_m: cx.num("lightship.lcg", None, &r.lcg, Within(-0.5 * l, 1.5 * l))?,
        vcg_m: cx.num("lightship.vcg", None, &r.vcg, Positive)?,
        tcg_m: cx
            .opt("lightship.tcg", None, &r.tcg, Within(-half_b, half_b))?
            .unwrap_or(0.0),
    })
}

pub(super) fn check_tanks(cx: &Ctx, raw: &[RawTank]) -> Result<Vec<TankSpec>, ShipError> {
    use Rule::*;
    let mut seen = HashSet::new();
    let mut out = Vec::with_capacity(raw.len());
    for r in raw {
        let name = r.name.get_ref().trim().to_string();
        if name.is_empty() {
            return Err(cx.err("tank.name", None, Some(r.name.span()), "must not be empty"));
        }
        if !seen.insert(name.clone()) {
            return Err(cx.err(
                "tank.name",
                None,
                Some(r.name.span()),
                format!("tank '{name}' is defined twice"),
            ));
        }
        let tank = |key: &str| format!("tank '{name}': {key}");
        let (shape, at) = match (&r.bounds, &r.mesh) {
            (Some(b), None) => {
                if let Some(u) = &r.units {
                    return Err(cx.err(
                        "tank.units",
                        None,
                        Some(u.span()),
                        format!(
                            "tank '{name}': `units` goes with `mesh`; a box is in metres like \
                             every length of the ship file"
                        ),
                    ));
                }
                let bounds = check_box(cx, &name, b)?;
                (TankShape::Box { bounds }, span_line_col(cx.text, Some(b.span())))
            }
            (None, Some(m)) => {
                let path = m.get_ref().trim();
                if path.is_empty() {
                    return Err(cx.err("tank.mesh", None, Some(m.span()), tank("file name must not be empty")));
                }
                let units = match r.units.as_ref().map(|u| (u.get_ref().as_str(), u)) {
                    Some(("m", _)) => LengthUnit::Metre,
                    Some(("mm", _)) => LengthUnit::Millimetre,
                    Some(("ft", _)) => LengthUnit::Foot,
                    Some((other, u)) => {
                        return Err(cx.err(
                            "tank.units",
                            None,
                            Some(u.span()),
                            format!("tank '{name}': unit \"{other}\" is not supported; use \"m\", \"mm\" or \"ft\""),
                        ))
                    }
                    None => {
                        return Err(cx.err(
                            "tank.units",
                            None,
                            Some(m.span()),
                            tank("a mesh needs `units = \"m\"`, `\"mm\"` or `\"ft\"`, as the hull does"),
                        ))
                    }
                };
                (
                    TankShape::Mesh {
                        path: path.into(),
                        units,
                    },
                    span_line_col(cx.text, Some(m.span())),
                )
            }
            (Some(_), Some(m)) => {
                return Err(cx.err(
                    "tank.mesh",
                    None,
                    Some(m.span()),
                    tank("give either `box` or `mesh`, not both"),
                ))
            }
            (None, None) => {
                return Err(cx.err(
                    "tank",
                    None,
                    Some(r.name.span()),
                    tank("give its shape: `box = { x = [..], y = [..], z = [..] }` or `mesh = \"….stl\"` (or .obj, .ply)"),
                ))
            }
        };
        let permeability = cx.num("tank.permeability", None, &r.permeability, Within(0.0, 1.0))?;
        if permeability == 0.0 {
            return Err(cx.err(
                "tank.permeability",
                None,
                Some(r.permeability.span()),
                tank("must be > 0 (the fraction of the tank the liquid can fill)"),
            ));
        }
        let content = r
            .content
            .as_ref()
            .map(|c| c.get_ref().trim().to_string())
            .filter(|c| !c.is_empty());
        out.push(TankSpec {
            permeability,
            density_t_m3: cx.num("tank.density", None, &r.density, Within(0.1, 3.0))?,
            content,
            consumable: r.consumable.as_ref().is_some_and(|c| *c.get_ref()),
            shape,
            at,
            name,
        });
    }
    Ok(out)
}

fn check_box(cx: &Ctx, name: &str, b: &S<RawBox>) -> Result<AxisBox, ShipError> {
    let r = b.get_ref();
    let mut out = AxisBox {
        min: [0.0; 3],
        max: [0.0; 3],
    };
    for (k, (axis, v)) in [("x", &r.x), ("y", &r.y), ("z", &r.z)]
        .into_iter()
        .enumerate()
    {
        let bad = |why: String| {
            cx.err(
                &format!("tank.box.{axis}"),
                None,
                Some(v.span()),
                format!("tank '{name}': {why}"),
            )
        };
        match v.get_ref().as_slice() {
            [lo, hi] if lo.is_finite() && hi.is_finite() && lo < hi => {
                out.min[k] = *lo;
                out.max[k] = *hi;
            }
            [lo, hi] if lo.is_finite() && hi.is_finite() => {
                return Err(bad(format!(
                    "{axis} = [{lo}, {hi}]: the first must be the smaller"
                )))
            }
            [_, _] => return Err(bad(format!("{axis} must be two finite numbers"))),
            other => {
                return Err(bad(format!(
                    "{axis} must be [from, to] (two numbers), got {} number(s)",
                    other.len()
                )))
            }
        }
    }
    Ok(out)
}

/// A condition in the form built from parts, and whether it gives `free_surface`; derived
/// conditions keep only their own entries here and are completed by
/// [`super::derive::expand_derived`].
pub(super) fn check_parts_condition(
    cx: &Ctx,
    r: &RawCondition,
    p: &Particulars,
    lightship: Option<&Lightship>,
    tanks: &[TankSpec],
) -> Result<(PartsCondition, bool), ShipError> {
    use Rule::*;
    let name = condition_name(cx, r)?;
    let c = Some(name.as_str());
    let k = |key: &str| format!("condition.{key}");
    // Never both forms.
    let direct: [(&str, Option<std::ops::Range<usize>>); 7] = [
        ("displacement", r.displacement.as_ref().map(|v| v.span())),
        ("draft", r.draft.as_ref().map(|v| v.span())),
        ("trim", r.trim.as_ref().map(|v| v.span())),
        ("kg", r.kg.as_ref().map(|v| v.span())),
        ("lcg", r.lcg.as_ref().map(|v| v.span())),
        ("tcg", r.tcg.as_ref().map(|v| v.span())),
        (
            "free_surface_moment",
            r.free_surface_moment.as_ref().map(|v| v.span()),
        ),
    ];
    if let Some((key, span)) = direct.iter().find(|(_, s)| s.is_some()) {
        return Err(cx.err(
            &k(key),
            c,
            span.clone(),
            format!(
                "the condition is built from the lightship, items and tanks (it gives {}), so it \
                 cannot also give `{key}`: give either the direct form (displacement or draft, \
                 kg, lcg, …) or the parts, not both",
                parts_keys(r)
            ),
        ));
    }
    if lightship.is_none() {
        return Err(cx.err(
            "lightship",
            c,
            Some(r.name.span()),
            "the condition is built from parts, but the ship file has no [lightship] table",
        ));
    }
    let (l, half_b) = (p.lpp_m, p.breadth_m / 2.0);
    let mut items = Vec::new();
    if let Some(list) = &r.items {
        let mut seen = HashSet::new();
        for (i, it) in list.get_ref().iter().enumerate() {
            let key = |f: &str| format!("condition.items[{}].{f}", i + 1);
            let it = it.get_ref();
            let item_name = it.name.get_ref().trim().to_string();
            if item_name.is_empty() {
                return Err(cx.err(&key("name"), c, Some(it.name.span()), "must not be empty"));
            }
            if !seen.insert(item_name.clone()) {
                return Err(cx.err(
                    &key("name"),
                    c,
                    Some(it.name.span()),
                    format!("item '{item_name}' is listed twice"),
                ));
            }
            items.push(DeadweightItem {
                mass_t: cx.num(&key("mass_t"), c, &it.mass_t, NonNegative)?,
                lcg_m: cx.num(&key("lcg"), c, &it.lcg, Within(-0.5 * l, 1.5 * l))?,
                vcg_m: cx.num(
                    &key("vcg"),
                    c,
                    &it.vcg,
                    Within(-p.depth_m, 10.0 * p.depth_m),
                )?,
                tcg_m: cx
                    .opt(&key("tcg"), c, &it.tcg, Within(-2.0 * half_b, 2.0 * half_b))?
                    .unwrap_or(0.0),
                name: item_name,
            });
        }
    }
    let mut fills = Vec::new();
    if let Some(list) = &r.tanks {
        let mut seen = HashSet::new();
        for (i, tf) in list.get_ref().iter().enumerate() {
            let key = |f: &str| format!("condition.tanks[{}].{f}", i + 1);
            let span = Some(tf.span());
            let tf = tf.get_ref();
            let tank_name = tf.name.get_ref().trim().to_string();
            if !tanks.iter().any(|t| t.name == tank_name) {
                let known: Vec<String> = tanks.iter().map(|t| format!("'{}'", t.name)).collect();
                return Err(cx.err(
                    &key("name"),
                    c,
                    Some(tf.name.span()),
                    format!(
                        "no [[tank]] named '{tank_name}'; the tanks are {}",
                        if known.is_empty() {
                            "(none)".to_string()
                        } else {
                            known.join(", ")
                        }
                    ),
                ));
            }
            if !seen.insert(tank_name.clone()) {
                return Err(cx.err(
                    &key("name"),
                    c,
                    Some(tf.name.span()),
                    format!("tank '{tank_name}' is listed twice"),
                ));
            }
            let amount = match (&tf.fill, &tf.sounding_m, &tf.mass_t) {
                (Some(f), None, None) => TankAmount::Fill(cx.num(&key("fill"), c, f, Within(0.0, 1.0))?),
                (None, Some(s), None) => {
                    TankAmount::SoundingM(cx.num(&key("sounding_m"), c, s, NonNegative)?)
                }
                (None, None, Some(m)) => TankAmount::MassT(cx.num(&key("mass_t"), c, m, NonNegative)?),
                (None, None, None) => {
                    return Err(cx.err(
                        &key("name"),
                        c,
                        Some(tf.name.span()),
                        format!("tank '{tank_name}': give its content as `fill` (0 … 1), `sounding_m` or `mass_t`"),
                    ))
                }
                _ => {
                    return Err(cx.err(
                        &key("name"),
                        c,
                        Some(tf.name.span()),
                        format!("tank '{tank_name}': give one of `fill`, `sounding_m` and `mass_t`, not several"),
                    ))
                }
            };
            fills.push(TankFill {
                tank: tank_name,
                amount,
                density_t_m3: cx.opt(&key("density"), c, &tf.density, Within(0.1, 3.0))?,
                scale: 1.0,
                at: span_line_col(cx.text, span),
            });
        }
    }
    let free_surface = match r.free_surface.as_ref().map(|f| (f.get_ref().as_str(), f)) {
        None | Some(("fsm", _)) => FreeSurfaceMode::Fsm,
        Some(("shift", _)) => FreeSurfaceMode::Shift,
        Some((other, f)) => {
            return Err(cx.err(
                &k("free_surface"),
                c,
                Some(f.span()),
                format!("\"{other}\" is not a free-surface method; use \"fsm\" or \"shift\""),
            ))
        }
    };
    let derived_from = match (&r.derive_from, &r.consumables) {
        (Some(b), f) => Some(Derivation {
            base: b.get_ref().trim().to_string(),
            consumables: cx.opt(&k("consumables"), c, f, Within(0.0, 1.0))?,
        }),
        (None, Some(f)) => {
            return Err(cx.err(
                &k("consumables"),
                c,
                Some(f.span()),
                "`consumables` scales the tanks of the condition named by `derive_from`, which is missing",
            ))
        }
        (None, None) => None,
    };
    let cond = PartsCondition {
        items,
        tanks: fills,
        free_surface,
        derived_from,
        settings: check_settings(cx, r, &name)?,
        at: span_line_col(cx.text, Some(r.name.span())),
        name,
    };
    Ok((cond, r.free_surface.is_some()))
}

/// The keys of the parts form that `r` gives, for a message.
fn parts_keys(r: &RawCondition) -> String {
    [
        ("items", r.items.is_some()),
        ("tanks", r.tanks.is_some()),
        ("free_surface", r.free_surface.is_some()),
        ("derive_from", r.derive_from.is_some()),
        ("consumables", r.consumables.is_some()),
    ]
    .iter()
    .filter(|(_, on)| *on)
    .map(|(k, _)| format!("`{k}`"))
    .collect::<Vec<_>>()
    .join(", ")
}
