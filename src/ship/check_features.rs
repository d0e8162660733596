//! Checks of `[[opening]]`, `[deck_edge]` and `[windage]`.

use super::ctx::{Ctx, Rule};
use super::error::ShipError;
use super::opening::Opening;
use super::particulars::Particulars;
use super::raw::{RawDeckEdge, RawOpening, RawWindage};
use super::windage::profile_defect;
use nalgebra::Point3;
use std::collections::HashSet;

pub(super) fn check_openings(
    cx: &Ctx,
    raw: &[RawOpening],
    p: &Particulars,
) -> Result<Vec<Opening>, ShipError> {
    use Rule::*;
    let mut seen = HashSet::new();
    let mut out = Vec::with_capacity(raw.len());
    for r in raw {
        let name = r.name.get_ref().trim().to_string();
        if name.is_empty() {
            return Err(cx.err(
                "opening.name",
                None,
                Some(r.name.span()),
                "must not be empty",
            ));
        }
        if !seen.insert(name.clone()) {
            return Err(cx.err(
                "opening.name",
                None,
                Some(r.name.span()),
                format!("opening '{name}' is defined twice"),
            ));
        }
        let l = p.lpp_m;
        let o = Opening {
            x_m: cx.num("opening.x", None, &r.x, Within(-0.5 * l, 1.5 * l))?,
            y_m: cx.num("opening.y", None, &r.y, Within(-p.breadth_m, p.breadth_m))?,
            z_m: cx.num("opening.z", None, &r.z, Positive)?,
            both_sides: r.both_sides.unwrap_or(true),
            name,
        };
        out.push(o);
    }
    Ok(out)
}

pub(super) fn check_deck_edge(cx: &Ctx, d: &RawDeckEdge) -> Result<Vec<Point3<f64>>, ShipError> {
    let pts = d.points.get_ref();
    let bad = |reason: String| cx.err("deck_edge.points", None, Some(d.points.span()), reason);
    if pts.len() < 2 {
        return Err(bad(format!("needs at least 2 points, has {}", pts.len())));
    }
    for (i, p) in pts.iter().enumerate() {
        if p.len() != 3 {
            return Err(bad(format!(
                "point {} has {} numbers; expected [x, y, z]",
                i + 1,
                p.len()
            )));
        }
        if p.iter().any(|v| !v.is_finite()) {
            return Err(bad(format!("point {} is not finite", i + 1)));
        }
        if p[1] < 0.0 {
            return Err(bad(format!(
                "point {} has y = {} < 0: give the port side (y ≥ 0); starboard is mirrored",
                i + 1,
                p[1]
            )));
        }
        if p[2] <= 0.0 {
            return Err(bad(format!(
                "point {} has z = {} ≤ 0 (at or below the baseline)",
                i + 1,
                p[2]
            )));
        }
        if i > 0 && p[0] <= pts[i - 1][0] {
            return Err(bad(format!(
                "x must increase from aft to forward (point {})",
                i + 1
            )));
        }
    }
    Ok(pts.iter().map(|p| Point3::new(p[0], p[1], p[2])).collect())
}

pub(super) fn check_profile(cx: &Ctx, w: &RawWindage) -> Result<Vec<(f64, f64)>, ShipError> {
    let raw = w.profile.get_ref();
    if let Some(i) = raw.iter().position(|p| p.len() != 2) {
        return Err(cx.err(
            "windage.profile",
            None,
            Some(w.profile.span()),
            format!(
                "point {} has {} numbers; expected [x, z]",
                i + 1,
                raw[i].len()
            ),
        ));
    }
    let pts: Vec<(f64, f64)> = raw.iter().map(|p| (p[0], p[1])).collect();
    match profile_defect(&pts) {
        Some(why) => Err(cx.err("windage.profile", None, Some(w.profile.span()), why)),
        None => Ok(pts),
    }
}
