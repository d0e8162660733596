//! Checks of one `[[condition]]` table in the direct form (displacement or draft, KG, LCG),
//! and of the keys every condition shares (water, windage, roll data, damping).

use super::condition::{Condition, Loading};
use super::ctx::{Ctx, Rule};
use super::damping::{check_damping, DampingScope};
use super::error::ShipError;
use super::particulars::Particulars;
use super::raw::RawCondition;
use super::settings::{ConditionSettings, Weight};
use super::windage::Windage;

/// Default sea-water density, t/m³ (`src/lib.rs` conventions).
pub const DEFAULT_WATER_DENSITY_T_M3: f64 = 1.025;

/// The condition's name, trimmed and not empty.
pub(super) fn condition_name(cx: &Ctx, r: &RawCondition) -> Result<String, ShipError> {
    let name = r.name.get_ref().trim().to_string();
    if name.is_empty() {
        return Err(cx.err(
            "condition.name",
            None,
            Some(r.name.span()),
            "must not be empty",
        ));
    }
    Ok(name)
}

/// A condition in the direct form.
pub(super) fn check_condition(
    cx: &Ctx,
    r: &RawCondition,
    p: &Particulars,
    warnings: &mut Vec<String>,
) -> Result<Condition, ShipError> {
    use Rule::*;
    let name = condition_name(cx, r)?;
    let c = Some(name.as_str());
    let k = |key: &str| format!("condition.{key}");
    let name_span = Some(r.name.span());

    let rho = cx
        .opt(&k("water_density"), c, &r.water_density, Within(0.9, 1.1))?
        .unwrap_or(DEFAULT_WATER_DENSITY_T_M3);
    let loading = match (&r.displacement, &r.draft) {
        (Some(_), Some(d)) => {
            return Err(cx.err(
                &k("draft"),
                c,
                Some(d.span()),
                "give `displacement` or `draft`, not both",
            ))
        }
        (None, None) => {
            return Err(cx.err(
                &k("displacement"),
                c,
                name_span,
                "give `displacement` (t) or `draft` (m at Lpp/2)",
            ))
        }
        (Some(disp), None) => {
            if let Some(t) = &r.trim {
                return Err(cx.err(
                    &k("trim"),
                    c,
                    Some(t.span()),
                    "`trim` goes with `draft`; with `displacement` the trim follows from LCG",
                ));
            }
            let displacement_t = cx.num(&k("displacement"), c, disp, Positive)?;
            let block = rho * p.lpp_m * p.breadth_m * p.depth_m;
            if displacement_t > block {
                warnings.push(format!(
                    "condition '{name}': displacement {displacement_t} t exceeds ρ·Lpp·B·D = {block:.0} t"
                ));
            }
            Loading::Displacement { displacement_t }
        }
        (None, Some(d)) => {
            let draft_m = cx.num(&k("draft"), c, d, Positive)?;
            if draft_m > p.depth_m {
                return Err(cx.err(
                    &k("draft"),
                    c,
                    Some(d.span()),
                    format!("draft {draft_m} m is above the depth {} m", p.depth_m),
                ));
            }
            let trim_m = cx.opt(&k("trim"), c, &r.trim, Finite)?.unwrap_or(0.0);
            let (aft, fwd) = (draft_m - trim_m / 2.0, draft_m + trim_m / 2.0);
            if aft.min(fwd) < 0.0 || aft.max(fwd) > p.depth_m {
                warnings.push(format!(
                    "condition '{name}': end drafts aft {aft:.3} m / fwd {fwd:.3} m leave 0 … depth"
                ));
            }
            Loading::Draft { draft_m, trim_m }
        }
    };

    let missing = |key: &str, what: &str| {
        cx.err(
            &k(key),
            c,
            name_span.clone(),
            format!("missing: give `{key}` ({what})"),
        )
    };
    let kg =
        r.kg.as_ref()
            .ok_or_else(|| missing("kg", "m above the baseline"))?;
    let kg_m = cx.num(&k("kg"), c, kg, Positive)?;
    let l = p.lpp_m;
    let lcg = r
        .lcg
        .as_ref()
        .ok_or_else(|| missing("lcg", "m from the AP"))?;
    let lcg_m = cx.num(&k("lcg"), c, lcg, Within(-0.5 * l, 1.5 * l))?;
    if !(0.0..=l).contains(&lcg_m) {
        warnings.push(format!(
            "condition '{name}': LCG {lcg_m} m lies outside 0 … Lpp"
        ));
    }
    let half_b = p.breadth_m / 2.0;
    let tcg_m = cx
        .opt(&k("tcg"), c, &r.tcg, Within(-half_b, half_b))?
        .unwrap_or(0.0);
    let free_surface_moment_tm = cx
        .opt(
            &k("free_surface_moment"),
            c,
            &r.free_surface_moment,
            NonNegative,
        )?
        .unwrap_or(0.0);
    let settings = check_settings(cx, r, &name)?;
    Ok(settings.into_condition(
        name,
        Weight {
            loading,
            kg_m,
            lcg_m,
            tcg_m,
            free_surface_moment_tm,
        },
    ))
}

/// The keys every condition shares, whichever form gives its weight.
pub(super) fn check_settings(
    cx: &Ctx,
    r: &RawCondition,
    name: &str,
) -> Result<ConditionSettings, ShipError> {
    use Rule::*;
    let c = Some(name);
    let k = |key: &str| format!("condition.{key}");
    let water_density_t_m3 = cx
        .opt(&k("water_density"), c, &r.water_density, Within(0.9, 1.1))?
        .unwrap_or(DEFAULT_WATER_DENSITY_T_M3);
    let windage = match (&r.windage_area_m2, &r.windage_centroid_above_wl_m) {
        (Some(a), Some(h)) => Some(Windage {
            area_m2: cx.num(&k("windage_area_m2"), c, a, Positive)?,
            centroid_above_wl_m: cx.num(&k("windage_centroid_above_wl_m"), c, h, Positive)?,
        }),
        (None, None) => None,
        (Some(a), None) => {
            return Err(cx.err(
                &k("windage_centroid_above_wl_m"),
                c,
                Some(a.span()),
                "windage_area_m2 is given without windage_centroid_above_wl_m",
            ))
        }
        (None, Some(h)) => {
            return Err(cx.err(
                &k("windage_area_m2"),
                c,
                Some(h.span()),
                "windage_centroid_above_wl_m is given without windage_area_m2",
            ))
        }
    };
    let roll_damping_ratio = cx.opt(
        &k("roll_damping_ratio"),
        c,
        &r.roll_damping_ratio,
        Within(0.0, 0.999),
    )?;
    let damping = match (&r.damping, &r.roll_damping_ratio) {
        (Some(_), Some(z)) => {
            return Err(cx.err(
                &k("damping"),
                c,
                Some(z.span()),
                "give roll_damping_ratio or [condition.damping], not both",
            ))
        }
        (Some(d), None) => Some(check_damping(cx, d, DampingScope::Condition, c)?),
        (None, _) => None,
    };
    Ok(ConditionSettings {
        water_density_t_m3,
        windage,
        roll_period_s: cx.opt(&k("roll_period_s"), c, &r.roll_period_s, Positive)?,
        roll_damping_ratio,
        service_speed_kn: cx.opt(&k("service_speed_kn"), c, &r.service_speed_kn, NonNegative)?,
        passenger_crowding_moment_tm: cx.opt(
            &k("passenger_crowding_moment_tm"),
            c,
            &r.passenger_crowding_moment_tm,
            NonNegative,
        )?,
        damping,
        deck_immersion_allowed: r.deck_immersion_allowed.unwrap_or(false),
    })
}
