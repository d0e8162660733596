//! Parametric roll, Level 1 (MSC.1/Circ.1627): ΔGM1/GM ≤ R_PR, with ΔGM1 from the waterplane
//! inertias at d_H and d_L (method a) or from GM in a wave of λ = L (method b).
//! Hull quantities come through [`WaterplaneSource`] and [`WaveStability`].

use super::rules::{Level1Rules, RprTable};
pub use crate::hydrostatics::in_waves::sources::{
    ChainFailure, SourceError, WaterplaneAtDraft, WaterplaneSource, WavePoint, WaveStability,
};
use crate::numeric::within_round_off;
use serde::Serialize;
use thiserror::Error;

/// A regular wave, length and height.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub(crate) struct RegularWave {
    pub wave_length_m: f64,
    pub wave_height_m: f64,
}

#[derive(Debug, Error)]
pub enum Level1Error {
    #[error("input {name} = {value} is not valid: {reason}")]
    BadInput {
        name: &'static str,
        value: f64,
        reason: &'static str,
    },
    #[error("waterplane at draft {draft_m:.4} m, trim {trim_m:.4} m: {source}")]
    Waterplane {
        draft_m: f64,
        trim_m: f64,
        source: SourceError,
    },
    #[error("GM in a wave λ = {wave_length_m:.3} m, H = {wave_height_m:.3} m, crest at {crest_from_ap_m:.3} m from AP: {source}")]
    WaveGm {
        wave_length_m: f64,
        wave_height_m: f64,
        crest_from_ap_m: f64,
        source: SourceError,
    },
}

/// Main particulars used by the R_PR table.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HullForm {
    pub length_m: f64,
    pub breadth_m: f64,
    pub midship_coefficient: f64,
    /// Total projected bilge-keel area, both sides, m².
    pub bilge_keel_area_m2: f64,
    pub sharp_bilge: bool,
}

/// R_PR and how it was obtained.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, schemars::JsonSchema)]
pub struct Rpr {
    /// R_PR, the standard ΔGM/GM is compared with.
    pub value: f64,
    /// 100·Ak/(L·B) before the cap.
    pub bilge_keel_ratio: f64,
    /// True when the ratio was capped.
    pub bilge_keel_ratio_capped: bool,
}

/// R_PR, the bilge-keel ratio capped at `bilge_keel_ratio_cap`.
pub fn r_pr(hull: &HullForm, t: &RprTable) -> Result<Rpr, Level1Error> {
    positive("length_m", hull.length_m)?;
    positive("breadth_m", hull.breadth_m)?;
    // Cm is derived from the hull: round-off beyond 1 is taken as 1 (numeric::derived).
    let cm = match within_round_off(hull.midship_coefficient, 0.0, 1.0) {
        Some(cm) if cm > 0.0 => cm,
        _ => {
            return Err(Level1Error::BadInput {
                name: "midship_coefficient",
                value: hull.midship_coefficient,
                reason: "must lie in (0, 1]",
            })
        }
    };
    if !hull.bilge_keel_area_m2.is_finite() || hull.bilge_keel_area_m2 < 0.0 {
        return Err(Level1Error::BadInput {
            name: "bilge_keel_area_m2",
            value: hull.bilge_keel_area_m2,
            reason: "must be ≥ 0",
        });
    }
    let ratio = 100.0 * hull.bilge_keel_area_m2 / (hull.length_m * hull.breadth_m);
    let x = ratio.min(t.bilge_keel_ratio_cap);
    let value = if hull.sharp_bilge {
        t.sharp_bilge
    } else if cm >= t.cm_upper {
        t.base + t.coef_high * x
    } else if cm <= t.cm_lower {
        t.base + t.coef_low * x
    } else {
        t.base + (t.band_slope * cm + t.band_intercept) * x
    };
    Ok(Rpr {
        value,
        bilge_keel_ratio: ratio,
        bilge_keel_ratio_capped: ratio > t.bilge_keel_ratio_cap,
    })
}

/// The loading condition as Level 1 needs it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Level1Condition {
    pub hull: HullForm,
    pub depth_m: f64,
    pub draft_m: f64,
    pub full_load_draft_m: f64,
    pub trim_m: f64,
    /// Upright GM, free-surface corrected.
    pub gm_m: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Level1Method {
    /// Method (a): waterplane inertias at two draughts.
    WaterplaneInertia,
    /// Method (b): GM in a wave λ = L at crest positions along it.
    DirectWave,
}

/// Method (a) precondition (V_D − V)/(A_W (D − d)) ≥ required.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, schemars::JsonSchema)]
pub struct WaterplanePrecondition {
    /// (V_D − V)/(A_W (D − d)).
    pub value: f64,
    /// The least value for method (a).
    pub required: f64,
    /// Whether the value reaches it.
    pub met: bool,
    /// Displacement volume V_D at the depth D, m³.
    pub volume_at_depth_m3: f64,
}

/// GM at one crest position (method b).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, schemars::JsonSchema)]
pub struct CrestGm {
    /// Crest position from the AP, m.
    pub crest_from_ap_m: f64,
    /// GM with the crest there, m.
    pub gm_m: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct Level1Result {
    /// The method of this result.
    pub method: Level1Method,
    /// ΔGM1: (I_H − I_L)/(2V) for (a), (GM_max − GM_min)/2 for (b), m.
    pub delta_gm_m: f64,
    /// Calm-water upright GM, free-surface corrected, m.
    pub gm_m: f64,
    /// ΔGM1/GM.
    pub ratio: f64,
    /// R_PR and how it was obtained.
    pub r_pr: Rpr,
    /// True when ΔGM1/GM > R_PR.
    pub vulnerable: bool,
    /// Method (a) drafts and inertias; `None` for method (b).
    pub d_h_m: Option<f64>,
    /// Method (a): d_L = d − min(d − f·d_full, L·S_W/2), m.
    pub d_l_m: Option<f64>,
    /// Method (a): waterplane inertia I_H at d_H, m⁴.
    pub inertia_h_m4: Option<f64>,
    /// Method (a): waterplane inertia I_L at d_L, m⁴.
    pub inertia_l_m4: Option<f64>,
    /// Method (a): displacement volume V at the draught, m³.
    pub volume_m3: Option<f64>,
    /// Always evaluated when a waterplane source is given.
    pub precondition: Option<WaterplanePrecondition>,
    /// Method (b): wave and GM per crest position.
    pub wave_length_m: Option<f64>,
    /// Method (b): wave height H = S_W·L, m.
    pub wave_height_m: Option<f64>,
    /// Method (b): GM at each crest position.
    pub crest_gm: Vec<CrestGm>,
}

fn positive(name: &'static str, value: f64) -> Result<(), Level1Error> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(Level1Error::BadInput {
            name,
            value,
            reason: "must be a positive number",
        })
    }
}

fn check_condition(c: &Level1Condition) -> Result<(), Level1Error> {
    positive("depth_m", c.depth_m)?;
    positive("draft_m", c.draft_m)?;
    positive("full_load_draft_m", c.full_load_draft_m)?;
    positive("gm_m", c.gm_m)?;
    if c.draft_m >= c.depth_m {
        return Err(Level1Error::BadInput {
            name: "draft_m",
            value: c.draft_m,
            reason: "must be below the depth",
        });
    }
    if !c.trim_m.is_finite() {
        return Err(Level1Error::BadInput {
            name: "trim_m",
            value: c.trim_m,
            reason: "must be finite",
        });
    }
    Ok(())
}

fn waterplane(
    src: &dyn WaterplaneSource,
    draft_m: f64,
    trim_m: f64,
) -> Result<WaterplaneAtDraft, Level1Error> {
    src.waterplane_at_draft(draft_m, trim_m)
        .map_err(|source| Level1Error::Waterplane {
            draft_m,
            trim_m,
            source,
        })
}

/// The method (a) precondition.
pub(crate) fn waterplane_precondition(
    c: &Level1Condition,
    rules: &Level1Rules,
    src: &dyn WaterplaneSource,
) -> Result<WaterplanePrecondition, Level1Error> {
    check_condition(c)?;
    let at_d = waterplane(src, c.draft_m, c.trim_m)?;
    let at_depth = waterplane(src, c.depth_m, c.trim_m)?;
    let value = (at_depth.volume_m3 - at_d.volume_m3) / (at_d.area_m2 * (c.depth_m - c.draft_m));
    Ok(WaterplanePrecondition {
        value,
        required: rules.waterplane_method_min_ratio,
        // A wall-sided hull gives exactly the ratio 1: round-off must not decide the method.
        met: value
            >= rules.waterplane_method_min_ratio * (1.0 - crate::numeric::derived::ROUND_OFF),
        volume_at_depth_m3: at_depth.volume_m3,
    })
}

/// Method (a): ΔGM1 = (I_H − I_L)/(2V), d_H = d + min(D − d, L·S_W/2),
/// d_L = d − min(d − f·d_full, L·S_W/2) (method (a)). Evaluated whatever the
/// precondition says; the precondition is recorded in the result.
pub(crate) fn level1_waterplane(
    c: &Level1Condition,
    rules: &Level1Rules,
    src: &dyn WaterplaneSource,
) -> Result<Level1Result, Level1Error> {
    check_condition(c)?;
    let rpr = r_pr(&c.hull, &rules.r_pr)?;
    let half_wave = c.hull.length_m * rules.wave_steepness / 2.0;
    let d_h = c.draft_m + (c.depth_m - c.draft_m).min(half_wave);
    let floor = rules.low_draft_floor_fraction_of_full_load * c.full_load_draft_m;
    if c.draft_m < floor {
        return Err(Level1Error::BadInput {
            name: "draft_m",
            value: c.draft_m,
            reason: "is below the d_L floor (fraction of the full-load draft in the rule file)",
        });
    }
    let d_l = c.draft_m - (c.draft_m - floor).min(half_wave);
    let pre = waterplane_precondition(c, rules, src)?;
    let at_d = waterplane(src, c.draft_m, c.trim_m)?;
    let hi = waterplane(src, d_h, c.trim_m)?;
    let lo = waterplane(src, d_l, c.trim_m)?;
    positive(
        "volume at the draft (from the waterplane source)",
        at_d.volume_m3,
    )?;
    let delta_gm = (hi.transverse_inertia_m4 - lo.transverse_inertia_m4) / (2.0 * at_d.volume_m3);
    let ratio = delta_gm / c.gm_m;
    Ok(Level1Result {
        method: Level1Method::WaterplaneInertia,
        delta_gm_m: delta_gm,
        gm_m: c.gm_m,
        ratio,
        r_pr: rpr,
        vulnerable: ratio > rpr.value,
        d_h_m: Some(d_h),
        d_l_m: Some(d_l),
        inertia_h_m4: Some(hi.transverse_inertia_m4),
        inertia_l_m4: Some(lo.transverse_inertia_m4),
        volume_m3: Some(at_d.volume_m3),
        precondition: Some(pre),
        wave_length_m: None,
        wave_height_m: None,
        crest_gm: Vec::new(),
    })
}

/// Crest positions amidships and then every `step_fraction·λ` over one wave length
/// (method (b)). Positions are not wrapped: the wave is periodic.
pub(crate) fn crest_positions_m(length_m: f64, wave_length_m: f64, step_fraction: f64) -> Vec<f64> {
    let n = (1.0 / step_fraction).round().max(1.0) as usize;
    (0..n)
        .map(|k| 0.5 * length_m + k as f64 * step_fraction * wave_length_m)
        .collect()
}

/// GM at each crest position of a wave.
pub(crate) fn gm_over_crests(
    ws: &dyn WaveStability,
    length_m: f64,
    wave_length_m: f64,
    wave_height_m: f64,
    step_fraction: f64,
) -> Result<Vec<CrestGm>, Level1Error> {
    let wave = RegularWave {
        wave_length_m,
        wave_height_m,
    };
    let mut grid = gm_over_crests_grid(ws, length_m, &[wave], step_fraction)?;
    Ok(grid.pop().unwrap_or_default())
}

/// GM at each crest position ([`crest_positions_m`]) of each of `waves`: row i is wave i.
/// Evaluated as one chain per crest phase running through the waves in the given order, so
/// neighbouring waves should be close (e.g. rising heights; Level 2 C1 and C2).
pub(crate) fn gm_over_crests_grid(
    ws: &dyn WaveStability,
    length_m: f64,
    waves: &[RegularWave],
    step_fraction: f64,
) -> Result<Vec<Vec<CrestGm>>, Level1Error> {
    let crests: Vec<Vec<f64>> = waves
        .iter()
        .map(|w| crest_positions_m(length_m, w.wave_length_m, step_fraction))
        .collect();
    let n = crests.first().map_or(0, Vec::len);
    let chains: Vec<Vec<WavePoint>> = (0..n)
        .map(|k| {
            waves
                .iter()
                .zip(&crests)
                .map(|(w, x)| WavePoint {
                    wave_length_m: w.wave_length_m,
                    wave_height_m: w.wave_height_m,
                    crest_from_ap_m: x[k],
                })
                .collect()
        })
        .collect();
    let gm = ws.gm_chains(&chains).map_err(|f| {
        let p = chains[f.chain][f.index];
        Level1Error::WaveGm {
            wave_length_m: p.wave_length_m,
            wave_height_m: p.wave_height_m,
            crest_from_ap_m: p.crest_from_ap_m,
            source: f.source,
        }
    })?;
    Ok((0..waves.len())
        .map(|i| {
            (0..n)
                .map(|k| CrestGm {
                    crest_from_ap_m: chains[k][i].crest_from_ap_m,
                    gm_m: gm[k][i],
                })
                .collect()
        })
        .collect())
}

/// Method (b): ΔGM1 = (GM_max − GM_min)/2 in a wave λ = L, H = S_W·L.
pub(crate) fn level1_direct_wave(
    c: &Level1Condition,
    rules: &Level1Rules,
    ws: &dyn WaveStability,
) -> Result<Level1Result, Level1Error> {
    check_condition(c)?;
    let rpr = r_pr(&c.hull, &rules.r_pr)?;
    let l = c.hull.length_m;
    let lambda = rules.wave_length_over_ship_length * l;
    let h = rules.wave_steepness * l;
    let crest_gm = gm_over_crests(ws, l, lambda, h, rules.crest_step_fraction_of_wave_length)?;
    let max = crest_gm.iter().map(|g| g.gm_m).fold(f64::MIN, f64::max);
    let min = crest_gm.iter().map(|g| g.gm_m).fold(f64::MAX, f64::min);
    let delta_gm = 0.5 * (max - min);
    let ratio = delta_gm / c.gm_m;
    Ok(Level1Result {
        method: Level1Method::DirectWave,
        delta_gm_m: delta_gm,
        gm_m: c.gm_m,
        ratio,
        r_pr: rpr,
        vulnerable: ratio > rpr.value,
        d_h_m: None,
        d_l_m: None,
        inertia_h_m4: None,
        inertia_l_m4: None,
        volume_m3: None,
        precondition: None,
        wave_length_m: Some(lambda),
        wave_height_m: Some(h),
        crest_gm,
    })
}

/// Level 1 as the rule reads: method (a) if its precondition is met, else method (b).
pub fn assess_level1(
    c: &Level1Condition,
    rules: &Level1Rules,
    src: &dyn WaterplaneSource,
    ws: &dyn WaveStability,
) -> Result<Level1Result, Level1Error> {
    let pre = waterplane_precondition(c, rules, src)?;
    if pre.met {
        level1_waterplane(c, rules, src)
    } else {
        let mut r = level1_direct_wave(c, rules, ws)?;
        r.precondition = Some(pre);
        Ok(r)
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::paramroll::rules::ParamRollRules;

    /// Wall-sided box L × B × D: I = L B³/12 at every draft, V = L B d, A_W = L B.
    pub struct BoxHull {
        pub l: f64,
        pub b: f64,
        pub d: f64,
    }
    impl WaterplaneSource for BoxHull {
        fn waterplane_at_draft(
            &self,
            draft_m: f64,
            _trim: f64,
        ) -> Result<WaterplaneAtDraft, SourceError> {
            if draft_m > self.d {
                return Err("draft above the deck".into());
            }
            Ok(WaterplaneAtDraft {
                transverse_inertia_m4: self.l * self.b.powi(3) / 12.0,
                area_m2: self.l * self.b,
                volume_m3: self.l * self.b * draft_m,
            })
        }
    }

    /// Prism whose half-breadth grows linearly with z (flared sides): b(z) = b0 + 2 s z.
    struct FlaredHull {
        l: f64,
        b0: f64,
        s: f64,
    }
    impl FlaredHull {
        fn b(&self, z: f64) -> f64 {
            self.b0 + 2.0 * self.s * z
        }
    }
    impl WaterplaneSource for FlaredHull {
        fn waterplane_at_draft(&self, z: f64, _t: f64) -> Result<WaterplaneAtDraft, SourceError> {
            Ok(WaterplaneAtDraft {
                transverse_inertia_m4: self.l * self.b(z).powi(3) / 12.0,
                area_m2: self.l * self.b(z),
                volume_m3: self.l * (self.b0 * z + self.s * z * z),
            })
        }
    }

    fn cond(l: f64, b: f64, depth: f64, d: f64) -> Level1Condition {
        Level1Condition {
            hull: HullForm {
                length_m: l,
                breadth_m: b,
                midship_coefficient: 0.98,
                bilge_keel_area_m2: 0.0,
                sharp_bilge: false,
            },
            depth_m: depth,
            draft_m: d,
            full_load_draft_m: d,
            trim_m: 0.0,
            gm_m: 2.0,
        }
    }

    fn rules() -> ParamRollRules {
        ParamRollRules::builtin().unwrap()
    }

    fn rpr_at(cm: f64, ak: f64) -> f64 {
        let hull = HullForm {
            length_m: 100.0,
            breadth_m: 20.0,
            midship_coefficient: cm,
            bilge_keel_area_m2: ak,
            sharp_bilge: false,
        };
        r_pr(&hull, &rules().level1.r_pr).unwrap().value
    }

    #[test]
    fn r_pr_is_continuous_at_band_edges_and_capped() {
        // 100·Ak/(L·B) = 2 for Ak = 40.
        for cm in [0.94, 0.96] {
            let below = rpr_at(cm - 1e-12, 40.0);
            let above = rpr_at(cm + 1e-12, 40.0);
            assert!((below - above).abs() < 1e-9, "Cm {cm}: {below} vs {above}");
        }
        assert!((rpr_at(0.98, 40.0) - (0.17 + 0.425 * 2.0)).abs() < 1e-12);
        assert!((rpr_at(0.90, 40.0) - (0.17 + 0.2125 * 2.0)).abs() < 1e-12);
        // cap at 4: Ak = 80 → 4, Ak = 200 → 10 capped to 4; at the cap R_PR = sharp-bilge value.
        assert_eq!(rpr_at(0.98, 80.0), rpr_at(0.98, 200.0));
        assert!((rpr_at(0.98, 200.0) - 1.87).abs() < 1e-12);
        assert!(rpr_at(0.98, 79.0) < rpr_at(0.98, 80.0));
    }

    /// A box's Cm computed as A_M/(B·T) can come out as 1.0000000000000002: round-off in a
    /// derived coefficient, taken as Cm = 1 (R_PR of the full-section band), while a Cm
    /// clearly above 1 is still refused.
    #[test]
    fn round_off_in_the_derived_midship_coefficient_is_tolerated() {
        let one_plus = 1.0 + f64::EPSILON;
        assert_eq!(one_plus, 1.0000000000000002);
        assert_eq!(rpr_at(one_plus, 40.0), rpr_at(1.0, 40.0));
        assert!((rpr_at(1.0, 40.0) - (0.17 + 0.425 * 2.0)).abs() < 1e-12);
        let hull = |cm| HullForm {
            length_m: 100.0,
            breadth_m: 20.0,
            midship_coefficient: cm,
            bilge_keel_area_m2: 0.0,
            sharp_bilge: false,
        };
        for bad in [1.01, 0.0, f64::NAN] {
            assert!(r_pr(&hull(bad), &rules().level1.r_pr).is_err(), "{bad}");
        }
    }

    #[test]
    fn wall_sided_box_has_zero_delta_gm_by_method_a() {
        let hull = BoxHull {
            l: 100.0,
            b: 20.0,
            d: 12.0,
        };
        let c = cond(100.0, 20.0, 12.0, 6.0);
        let r = level1_waterplane(&c, &rules().level1, &hull).unwrap();
        assert_eq!(r.delta_gm_m, 0.0);
        assert!(!r.vulnerable);
        // d_H = d + L·S_W/2 = 6.835, d_L = 6 − 0.835.
        assert!((r.d_h_m.unwrap() - 6.835).abs() < 1e-12);
        assert!((r.d_l_m.unwrap() - 5.165).abs() < 1e-12);
        // box: (V_D − V)/(A_W (D − d)) = 1 exactly → method (a) applies.
        let p = r.precondition.unwrap();
        assert!((p.value - 1.0).abs() < 1e-12 && p.met);
    }

    #[test]
    fn draft_changes_are_limited_by_depth_and_full_load_draft() {
        let hull = BoxHull {
            l: 200.0,
            b: 20.0,
            d: 10.0,
        };
        let mut c = cond(200.0, 20.0, 10.0, 9.0);
        c.full_load_draft_m = 9.6;
        // L·S_W/2 = 1.67: d_H capped at D = 10; d_L floor 0.25·9.6 = 2.4 not reached.
        let r = level1_waterplane(&c, &rules().level1, &hull).unwrap();
        assert!((r.d_h_m.unwrap() - 10.0).abs() < 1e-12);
        assert!((r.d_l_m.unwrap() - (9.0 - 1.67)).abs() < 1e-12);
        c.draft_m = 3.0;
        let r = level1_waterplane(&c, &rules().level1, &hull).unwrap();
        assert!((r.d_l_m.unwrap() - 2.4).abs() < 1e-12);
        // below the floor the rule's δd_L would be negative: an error, not a clamp
        c.draft_m = 2.0;
        let e = level1_waterplane(&c, &rules().level1, &hull).unwrap_err();
        assert!(e.to_string().contains("d_L floor"), "{e}");
    }

    /// Flared prism: ΔGM1 = L (b(d_H)³ − b(d_L)³)/(24 V), computed here by hand.
    #[test]
    fn flared_prism_matches_hand_formula() {
        let hull = FlaredHull {
            l: 100.0,
            b0: 16.0,
            s: 0.2,
        };
        let c = cond(100.0, 18.4, 14.0, 6.0);
        let r = level1_waterplane(&c, &rules().level1, &hull).unwrap();
        let (dh, dl) = (6.835, 5.165);
        let v = 100.0 * (16.0 * 6.0 + 0.2 * 36.0);
        let want = 100.0 * (hull.b(dh).powi(3) - hull.b(dl).powi(3)) / (24.0 * v);
        assert!(
            (r.delta_gm_m - want).abs() < 1e-12,
            "{} vs {want}",
            r.delta_gm_m
        );
        // flare out: volume above grows faster than the waterplane → precondition met
        assert!(r.precondition.unwrap().value > 1.0);
    }

    /// GM(x_c) = gm0 + a cos(2π (x_c − L/2)/λ): method (b) gives ΔGM1 = a exactly.
    struct CosineGm {
        l: f64,
        gm0: f64,
        a: f64,
    }
    impl WaveStability for CosineGm {
        fn gm_in_wave(&self, lam: f64, _h: f64, x: f64) -> Result<f64, SourceError> {
            let ph = 2.0 * std::f64::consts::PI * (x - 0.5 * self.l) / lam;
            Ok(self.gm0 + self.a * ph.cos())
        }
        fn gz_in_wave(
            &self,
            lam: f64,
            h: f64,
            x: f64,
            heels: &[f64],
        ) -> Result<Vec<f64>, SourceError> {
            let gm = self.gm_in_wave(lam, h, x)?;
            Ok(heels.iter().map(|p| gm * p.to_radians().sin()).collect())
        }
    }

    /// GM = gm0 + a·H·cos(phase), failing above `fail_above_m`.
    struct HeightGm {
        l: f64,
        a: f64,
        fail_above_m: f64,
    }
    impl WaveStability for HeightGm {
        fn gm_in_wave(&self, lam: f64, h: f64, x: f64) -> Result<f64, SourceError> {
            if h > self.fail_above_m {
                return Err("no balance".into());
            }
            let ph = 2.0 * std::f64::consts::PI * (x - 0.5 * self.l) / lam;
            Ok(1.0 + self.a * h * ph.cos())
        }
        fn gz_in_wave(&self, _: f64, _: f64, _: f64, h: &[f64]) -> Result<Vec<f64>, SourceError> {
            Ok(vec![0.0; h.len()])
        }
    }

    /// Row i of the grid is wave i at the crest positions of [`crest_positions_m`]; the
    /// failing point is named by its own wave and crest.
    #[test]
    fn crest_grid_rows_are_the_waves() {
        let ws = HeightGm {
            l: 100.0,
            a: 0.1,
            fail_above_m: 10.0,
        };
        let waves: Vec<RegularWave> = [(80.0, 1.0), (100.0, 2.0), (150.0, 4.0)]
            .iter()
            .map(|&(wave_length_m, wave_height_m)| RegularWave {
                wave_length_m,
                wave_height_m,
            })
            .collect();
        let grid = gm_over_crests_grid(&ws, 100.0, &waves, 0.1).unwrap();
        assert_eq!(grid.len(), 3);
        for (w, row) in waves.iter().zip(&grid) {
            let xs = crest_positions_m(100.0, w.wave_length_m, 0.1);
            assert_eq!(row.len(), xs.len());
            for (g, x) in row.iter().zip(&xs) {
                assert_eq!(g.crest_from_ap_m, *x);
                let ph = 2.0 * std::f64::consts::PI * (x - 50.0) / w.wave_length_m;
                assert!((g.gm_m - (1.0 + 0.1 * w.wave_height_m * ph.cos())).abs() < 1e-15);
            }
        }
        let ws = HeightGm {
            fail_above_m: 3.0,
            ..ws
        };
        match gm_over_crests_grid(&ws, 100.0, &waves, 0.1) {
            Err(Level1Error::WaveGm {
                wave_length_m,
                wave_height_m,
                crest_from_ap_m,
                ..
            }) => {
                assert_eq!((wave_length_m, wave_height_m), (150.0, 4.0));
                assert_eq!(crest_from_ap_m, 50.0);
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn method_b_takes_half_range_over_crest_positions() {
        let ws = CosineGm {
            l: 100.0,
            gm0: 2.0,
            a: 0.5,
        };
        let c = cond(100.0, 20.0, 12.0, 6.0);
        let r = level1_direct_wave(&c, &rules().level1, &ws).unwrap();
        assert_eq!(r.crest_gm.len(), 10);
        assert!((r.crest_gm[0].crest_from_ap_m - 50.0).abs() < 1e-12);
        assert!((r.delta_gm_m - 0.5).abs() < 1e-12);
        assert!((r.wave_height_m.unwrap() - 1.67).abs() < 1e-12);
        // 0.25 > R_PR(0.17, bare hull) → vulnerable
        assert!(r.vulnerable);
    }

    /// A hull narrowing above the waterline fails the precondition → method (b) is used.
    #[test]
    fn failed_precondition_selects_method_b() {
        let hull = FlaredHull {
            l: 100.0,
            b0: 20.0,
            s: -0.2,
        };
        let ws = CosineGm {
            l: 100.0,
            gm0: 2.0,
            a: 0.1,
        };
        let c = cond(100.0, 20.0, 12.0, 6.0);
        let r = assess_level1(&c, &rules().level1, &hull, &ws).unwrap();
        assert_eq!(r.method, Level1Method::DirectWave);
        assert!(!r.precondition.unwrap().met);
    }

    #[test]
    fn bad_input_and_source_errors_are_reported() {
        let hull = BoxHull {
            l: 100.0,
            b: 20.0,
            d: 12.0,
        };
        let mut c = cond(100.0, 20.0, 12.0, 6.0);
        c.gm_m = -0.1;
        let e = level1_waterplane(&c, &rules().level1, &hull).unwrap_err();
        assert!(e.to_string().contains("gm_m"), "{e}");
        // source refusing a draft above its deck
        let short = BoxHull {
            l: 100.0,
            b: 20.0,
            d: 6.5,
        };
        let c = cond(100.0, 20.0, 12.0, 6.0);
        let e = level1_waterplane(&c, &rules().level1, &short).unwrap_err();
        assert!(e.to_string().contains("above the deck"), "{e}");
    }
}
