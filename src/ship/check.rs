//! Semantic checks of a parsed ship file: every number finite and in range, every choice
//! consistent. The first problem found is returned as [`ShipError::Invalid`] with key, condition
//! and line; allowed-but-odd values become warnings.

use super::check_condition::check_condition;
use super::check_features::{check_deck_edge, check_openings, check_profile};
use super::check_loading::{check_lightship, check_parts_condition, check_tanks, is_parts_form};
use super::ctx::{Ctx, Rule};
use super::damping::{check_damping, DampingScope};
use super::derive::{expand_derived, Pending};
use super::error::ShipError;
use super::loading::LoadingSpec;
use super::parse::{HullSource, HullSpec, LengthUnit, ShipFile, SuperstructureSpec};
use super::particulars::Particulars;
use super::raw::{RawHull, RawParticulars, RawShip, RawSuperstructure, S};
use std::collections::HashSet;
use std::path::{Path, PathBuf};

pub(super) fn check(raw: RawShip, text: &str, path: &Path) -> Result<ShipFile, ShipError> {
    let cx = Ctx { path, text };
    let mut warnings = Vec::new();
    let name = raw.name.get_ref().trim().to_string();
    if name.is_empty() {
        return Err(cx.err("name", None, Some(raw.name.span()), "must not be empty"));
    }
    let hull = check_hull(&cx, &raw.hull)?;
    let (identity, assumed) =
        super::identity::check_identity(&cx, raw.identity.as_ref(), &raw.assumed)?;
    let particulars = check_particulars(&cx, &raw.particulars, &mut warnings)?;
    if raw.condition.is_empty() {
        return Err(cx.err(
            "condition",
            None,
            None,
            "no [[condition]] table: give at least one loading condition",
        ));
    }
    let lightship = raw
        .lightship
        .as_ref()
        .map(|l| check_lightship(&cx, l, &particulars))
        .transpose()?;
    let tanks = check_tanks(&cx, &raw.tank)?;
    let mut seen = HashSet::new();
    let mut condition_order = Vec::with_capacity(raw.condition.len());
    let mut conditions = Vec::with_capacity(raw.condition.len());
    let mut pending = Vec::new();
    for rc in &raw.condition {
        let name = if is_parts_form(rc) {
            let (cond, free_surface_given) =
                check_parts_condition(&cx, rc, &particulars, lightship.as_ref(), &tanks)?;
            let name = cond.name.clone();
            pending.push(Pending {
                cond,
                free_surface_given,
                derive_span: rc.derive_from.as_ref().map(|d| d.span()),
            });
            name
        } else {
            let c = check_condition(&cx, rc, &particulars, &mut warnings)?;
            let name = c.name.clone();
            conditions.push(c);
            name
        };
        if !seen.insert(name.clone()) {
            return Err(cx.err(
                "condition.name",
                Some(&name),
                Some(rc.name.span()),
                "the same condition name is used twice",
            ));
        }
        condition_order.push(name);
    }
    let direct_names = conditions.iter().map(|c| c.name.clone()).collect();
    let mut parts = expand_derived(&cx, pending, &direct_names, &tanks, &mut warnings)?;
    // The ship's [damping] serves every condition that gives none of its own.
    if let Some(d) = &raw.damping {
        let ship_damping = check_damping(&cx, d, DampingScope::Ship, None)?;
        for c in conditions
            .iter_mut()
            .filter(|c| c.damping.is_none() && c.roll_damping_ratio.is_none())
        {
            c.damping = Some(ship_damping.clone());
        }
        for s in parts
            .iter_mut()
            .map(|c| &mut c.settings)
            .filter(|s| s.damping.is_none() && s.roll_damping_ratio.is_none())
        {
            s.damping = Some(ship_damping.clone());
        }
    }
    let openings = check_openings(&cx, &raw.opening, &particulars)?;
    for o in &openings {
        for c in &conditions {
            if let super::condition::Loading::Draft { draft_m, trim_m } = c.loading {
                let wl = draft_m + trim_m * (o.x_m / particulars.lpp_m - 0.5);
                if o.z_m <= wl {
                    warnings.push(format!(
                        "opening '{}' (z = {} m) is below the waterline ({wl:.3} m) of condition '{}' upright",
                        o.name, o.z_m, c.name
                    ));
                }
            }
        }
    }
    let deck_edge = raw
        .deck_edge
        .as_ref()
        .map(|d| check_deck_edge(&cx, d))
        .transpose()?;
    let windage_profile = raw
        .windage
        .as_ref()
        .map(|w| check_profile(&cx, w))
        .transpose()?;
    let superstructures = check_superstructures(&cx, &raw.superstructure, hull.units)?;
    if let (Some(_), Some(s)) = (&raw.windage, raw.superstructure.first()) {
        return Err(cx.err(
            "superstructure.mesh",
            None,
            Some(s.mesh.span()),
            "give the windage either as [windage] profile or as [[superstructure]] meshes, not both",
        ));
    }
    if windage_profile.is_some() || !superstructures.is_empty() {
        let with_windage = conditions
            .iter()
            .filter(|c| c.windage.is_some())
            .map(|c| &c.name)
            .chain(
                parts
                    .iter()
                    .filter(|c| c.settings.windage.is_some())
                    .map(|c| &c.name),
            );
        for name in with_windage {
            warnings.push(format!(
                "condition '{name}' gives windage_area_m2 and windage_centroid_above_wl_m; they are used instead of the ship's windage profile or superstructure meshes"
            ));
        }
    }
    Ok(ShipFile {
        name,
        path: path.to_path_buf(),
        hull,
        particulars,
        conditions,
        openings,
        deck_edge,
        windage_profile,
        superstructures,
        warnings,
        loading: LoadingSpec {
            lightship,
            tanks,
            conditions: parts,
            condition_order,
        },
        identity,
        assumed,
    })
}

fn parse_units(cx: &Ctx, key: &str, u: &S<String>) -> Result<LengthUnit, ShipError> {
    match u.get_ref().as_str() {
        "m" => Ok(LengthUnit::Metre),
        "mm" => Ok(LengthUnit::Millimetre),
        "ft" => Ok(LengthUnit::Foot),
        other => Err(cx.err(
            key,
            None,
            Some(u.span()),
            format!("unit \"{other}\" is not supported; use \"m\", \"mm\" or \"ft\""),
        )),
    }
}

/// `[[superstructure]]` tables: a mesh file each, units defaulting to the hull's.
fn check_superstructures(
    cx: &Ctx,
    raw: &[RawSuperstructure],
    hull_units: LengthUnit,
) -> Result<Vec<SuperstructureSpec>, ShipError> {
    raw.iter()
        .map(|s| {
            Ok(SuperstructureSpec {
                path: non_empty_path(cx, "superstructure.mesh", &s.mesh)?.into(),
                units: match &s.units {
                    Some(u) => parse_units(cx, "superstructure.units", u)?,
                    None => hull_units,
                },
            })
        })
        .collect()
}

fn check_hull(cx: &Ctx, h: &RawHull) -> Result<HullSpec, ShipError> {
    let units = parse_units(cx, "hull.units", &h.units)?;
    if let Some(parts) = &h.part {
        if h.mesh.is_some() || h.offsets.is_some() {
            return Err(cx.err(
                "hull.part",
                None,
                Some(h.units.span()),
                "give the hull as `mesh`, `offsets` or `[[hull.part]]` tables, only one of them",
            ));
        }
        if parts.is_empty() {
            return Err(cx.err(
                "hull.part",
                None,
                Some(h.units.span()),
                "`[[hull.part]]` lists no part",
            ));
        }
        let paths = parts
            .iter()
            .map(|p| non_empty_path(cx, "hull.part.mesh", &p.mesh).map(PathBuf::from))
            .collect::<Result<Vec<_>, _>>()?;
        return Ok(HullSpec {
            source: HullSource::Parts { paths },
            units,
        });
    }
    let source = match (&h.mesh, &h.offsets) {
        (Some(m), None) => HullSource::Stl {
            path: non_empty_path(cx, "hull.mesh", m)?.into(),
        },
        (None, Some(o)) => HullSource::Offsets {
            path: non_empty_path(cx, "hull.offsets", o)?.into(),
        },
        (Some(_), Some(o)) => {
            return Err(cx.err(
                "hull.offsets",
                None,
                Some(o.span()),
                "give either `mesh` or `offsets`, not both",
            ))
        }
        (None, None) => {
            return Err(cx.err(
                "hull",
                None,
                Some(h.units.span()),
                "give the hull as `mesh = \"….stl\"` (or .obj, .ply) or `offsets = \"….csv\"`",
            ))
        }
    };
    Ok(HullSpec { source, units })
}

fn non_empty_path<'a>(cx: &Ctx, key: &str, v: &'a S<String>) -> Result<&'a str, ShipError> {
    let s = v.get_ref().trim();
    if s.is_empty() {
        return Err(cx.err(key, None, Some(v.span()), "file name must not be empty"));
    }
    Ok(s)
}

fn check_particulars(
    cx: &Ctx,
    p: &RawParticulars,
    warnings: &mut Vec<String>,
) -> Result<Particulars, ShipError> {
    use Rule::*;
    let k = |name: &str| format!("particulars.{name}");
    let out = Particulars {
        lpp_m: cx.num(&k("lpp"), None, &p.lpp, Positive)?,
        breadth_m: cx.num(&k("breadth"), None, &p.breadth, Positive)?,
        depth_m: cx.num(&k("depth"), None, &p.depth, Positive)?,
        bilge_keel_area_m2: cx.num(
            &k("bilge_keel_area_m2"),
            None,
            &p.bilge_keel_area_m2,
            NonNegative,
        )?,
        sharp_bilge: p.sharp_bilge,
        bar_keel_area_m2: cx
            .opt(
                &k("bar_keel_area_m2"),
                None,
                &p.bar_keel_area_m2,
                NonNegative,
            )?
            .unwrap_or(0.0),
        bilge_keel_length_m: cx.opt(
            &k("bilge_keel_length_m"),
            None,
            &p.bilge_keel_length_m,
            Positive,
        )?,
        bilge_keel_breadth_m: cx.opt(
            &k("bilge_keel_breadth_m"),
            None,
            &p.bilge_keel_breadth_m,
            Positive,
        )?,
        service_speed_kn: cx.opt(
            &k("service_speed_kn"),
            None,
            &p.service_speed_kn,
            NonNegative,
        )?,
        roll_gyradius_m: cx.opt(&k("roll_gyradius_m"), None, &p.roll_gyradius_m, Positive)?,
        pitch_gyradius_m: cx.opt(&k("pitch_gyradius_m"), None, &p.pitch_gyradius_m, Positive)?,
    };
    let bk_dims = p
        .bilge_keel_length_m
        .as_ref()
        .or(p.bilge_keel_breadth_m.as_ref());
    if out.bilge_keel_area_m2 == 0.0 {
        if let Some(s) = bk_dims {
            return Err(cx.err(
                &k("bilge_keel_area_m2"),
                None,
                Some(s.span()),
                "bilge keel dimensions are given but bilge_keel_area_m2 = 0",
            ));
        }
    }
    if let (Some(l), Some(b)) = (out.bilge_keel_length_m, out.bilge_keel_breadth_m) {
        let est = 2.0 * l * b;
        if (est - out.bilge_keel_area_m2).abs() > 0.25 * est {
            warnings.push(format!(
                "bilge_keel_area_m2 = {} differs by more than 25 % from 2 × length × breadth = {est:.2} m²",
                out.bilge_keel_area_m2
            ));
        }
    }
    if let Some(r) = out.roll_gyradius_m {
        if !(0.25..=0.5).contains(&(r / out.breadth_m)) {
            warnings.push(format!(
                "roll_gyradius_m = {r} m is {:.3} B; 0.3–0.45 B is usual",
                r / out.breadth_m
            ));
        }
    }
    if out.breadth_m > out.lpp_m || out.depth_m > out.lpp_m {
        warnings.push("breadth or depth exceeds lpp; check the particulars".into());
    }
    Ok(out)
}
