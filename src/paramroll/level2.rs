//! Parametric roll, Level 2 (MSC.1/Circ.1627): not vulnerable if C1 ≤ its threshold or
//! C2 ≤ its threshold. C1 weighs the 16 regular-wave cases by GM variation and the
//! principal-resonance speed (§2.2); C2 weighs the Rec.34 sea states in which the
//! averaging-method roll amplitude in Grim's effective wave exceeds the limit angle (§2.4–2.5).

use super::averaging::{steady_amplitude, AveragingError, AveragingInput};
use super::gzfit::{fit_calm_gz, GzFitError, OddPolynomialFit};
use super::level1::{
    gm_over_crests_grid, r_pr, CrestGm, HullForm, Level1Error, RegularWave, Rpr, WaveStability,
};
use super::rules::{NamedThreshold, ParamRollRules};
use crate::dynamics::roll_setup::RollDamping;
use crate::dynamics::waves::effective::effective_wave_height;
use crate::dynamics::waves::spectrum::TzSpectrum;
use crate::dynamics::waves::{encounter_frequency, Heading};
use crate::hydrostatics::GzCurve;
use crate::numeric::{LinearTable, TableError};
use crate::G_M_S2;
use rayon::prelude::*;
use serde::Serialize;
use std::f64::consts::PI;
use thiserror::Error;

#[derive(Debug, Error)]
pub enum Level2Error {
    #[error("input {name} = {value} is not valid: {reason}")]
    BadInput {
        name: &'static str,
        value: f64,
        reason: &'static str,
    },
    #[error(transparent)]
    Hull(#[from] Level1Error),
    #[error("calm-water GZ fit: {0}")]
    Fit(#[from] GzFitError),
    #[error("GM-in-waves table: {0}")]
    Table(#[from] TableError),
    #[error("sea state Hs {hs_m} m, Tz {tz_s} s, {heading:?} at {speed_m_s:.3} m/s: {source}")]
    Averaging {
        hs_m: f64,
        tz_s: f64,
        heading: Heading,
        speed_m_s: f64,
        source: AveragingError,
    },
    #[error("roll damping for {heading:?} at {speed_m_s:.3} m/s: {message}")]
    Damping {
        heading: Heading,
        speed_m_s: f64,
        message: String,
    },
}

/// What a damping closure is asked for.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DampingQuery {
    pub heading: Heading,
    pub speed_m_s: f64,
    pub omega_e: f64,
}

/// Damping model for C2: a linear ratio ζ (α = ζω_φ, γ = 0; tests only) or a closure
/// (e.g. Ikeda per speed, converted to α, γ by the caller).
pub enum RollDampingInput<'a> {
    #[cfg(test)]
    LinearRatio {
        zeta: f64,
    },
    Closure(&'a dyn Fn(&DampingQuery) -> Result<RollDamping, String>),
}

/// The loading condition as Level 2 needs it.
pub struct Level2Input<'a> {
    pub hull: HullForm,
    /// Calm-water GM, free-surface corrected, m.
    pub gm_m: f64,
    /// Calm-water natural roll period, s.
    pub roll_period_s: f64,
    pub service_speed_m_s: f64,
    pub calm_gz: &'a GzCurve,
    pub damping: RollDampingInput<'a>,
}

/// One C1 wave case.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct C1Case {
    pub tz_s: f64,
    pub weight: f64,
    pub wave_length_m: f64,
    pub wave_height_m: f64,
    pub recalled_unverified: bool,
    pub gm_mean_m: f64,
    pub delta_gm_m: f64,
    /// ΔGM/GM_mean, `None` when GM_mean ≤ 0.
    pub ratio: Option<f64>,
    /// Principal-resonance speed, `None` when GM_mean ≤ 0.
    pub v_pr_m_s: Option<f64>,
    /// (a) GM_mean > 0 and ΔGM/GM_mean < R_PR.
    pub small_variation: bool,
    /// (b) V_PR > Vs.
    pub resonance_out_of_reach: bool,
    pub c: f64,
    pub crest_gm: Vec<CrestGm>,
}

/// GM mean and half-range in the C2 wave (λ = L) at one height.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, schemars::JsonSchema)]
pub struct WaveGmRow {
    pub wave_height_m: f64,
    pub gm_mean_m: f64,
    pub gm_half_range_m: f64,
}

/// A sea state of the scatter table and its effective wave (shared by the 7 cases).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct C2SeaState {
    pub hs_m: f64,
    pub tz_s: f64,
    pub weight: f64,
    pub effective_height_m: f64,
    pub gm_mean_m: f64,
    pub gm_amplitude_m: f64,
    /// H_eff lay outside the height grid; the end row was used.
    pub height_clamped: bool,
}

/// Averaging outcome in one sea state for one speed case.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct C2Outcome {
    pub damping: RollDamping,
    pub amplitudes_deg: Vec<f64>,
    /// `None`: upright unstable with no steady amplitude within the GZ-fit range.
    pub max_roll_deg: Option<f64>,
    pub trivial_unstable: bool,
    pub c: f64,
}

/// One of the 7 speed/heading cases.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct C2SpeedCase {
    pub heading: Heading,
    pub speed_factor: f64,
    pub speed_m_s: f64,
    pub froude_number: f64,
    pub omega_e: f64,
    pub c2: f64,
    /// Parallel to `Level2Result::c2_sea_states`.
    pub outcomes: Vec<C2Outcome>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Level2Result {
    pub c1: f64,
    pub c2: f64,
    pub c1_threshold: NamedThreshold,
    pub c2_threshold: NamedThreshold,
    pub vulnerable: bool,
    pub r_pr: Rpr,
    pub omega_phi: f64,
    pub c1_cases: Vec<C1Case>,
    pub c2_wave_length_m: f64,
    pub c2_gm_table: Vec<WaveGmRow>,
    pub gz_fit: OddPolynomialFit,
    pub roll_angle_limit_deg: f64,
    pub c2_sea_states: Vec<C2SeaState>,
    /// Sea states whose H_eff fell outside the height grid (end row used; see each state).
    pub c2_height_clamped_count: usize,
    pub c2_cases: Vec<C2SpeedCase>,
}

fn positive(name: &'static str, value: f64) -> Result<(), Level2Error> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(Level2Error::BadInput {
            name,
            value,
            reason: "must be a positive number",
        })
    }
}

fn mean_and_half_range(g: &[CrestGm]) -> (f64, f64) {
    let mean = g.iter().map(|c| c.gm_m).sum::<f64>() / g.len() as f64;
    let max = g.iter().map(|c| c.gm_m).fold(f64::MIN, f64::max);
    let min = g.iter().map(|c| c.gm_m).fold(f64::MAX, f64::min);
    (mean, 0.5 * (max - min))
}

/// V_PR = |(2λ/T_φ)√(GM_w/GM) − √(gλ/2π)| (encounter period half the roll
/// period in the wave, head seas ω_e = ω + kV); `None` if GM_w ≤ 0.
pub fn resonance_speed_m_s(
    wave_length_m: f64,
    roll_period_s: f64,
    gm_wave_m: f64,
    gm_m: f64,
) -> Option<f64> {
    (gm_wave_m > 0.0).then(|| {
        (2.0 * wave_length_m / roll_period_s * (gm_wave_m / gm_m).sqrt()
            - (G_M_S2 * wave_length_m / (2.0 * PI)).sqrt())
        .abs()
    })
}

/// The first check, C1 = Σ W_i C_i. The 16 cases run as one continuation
/// per crest phase (λ_i and H_i rise from case to case).
pub fn c1_cases(
    input: &Level2Input,
    rules: &ParamRollRules,
    r_pr: f64,
    ws: &dyn WaveStability,
) -> Result<Vec<C1Case>, Level2Error> {
    let l2 = &rules.level2;
    let waves: Vec<RegularWave> = l2
        .wave_cases
        .iter()
        .map(|wc| RegularWave {
            wave_length_m: wc.wave_length_m,
            wave_height_m: wc.wave_height_m,
        })
        .collect();
    let grid = gm_over_crests_grid(
        ws,
        input.hull.length_m,
        &waves,
        l2.crest_step_fraction_of_wave_length,
    )?;
    Ok(l2
        .wave_cases
        .iter()
        .zip(grid)
        .map(|(wc, crest_gm)| {
            let (gm_mean, delta) = mean_and_half_range(&crest_gm);
            let ratio = (gm_mean > 0.0).then(|| delta / gm_mean);
            let v_pr =
                resonance_speed_m_s(wc.wave_length_m, input.roll_period_s, gm_mean, input.gm_m);
            let small_variation = ratio.is_some_and(|r| r < r_pr);
            let resonance_out_of_reach = v_pr.is_some_and(|v| v > input.service_speed_m_s);
            C1Case {
                tz_s: wc.tz_s,
                weight: wc.weight,
                wave_length_m: wc.wave_length_m,
                wave_height_m: wc.wave_height_m,
                recalled_unverified: wc.recalled_unverified,
                gm_mean_m: gm_mean,
                delta_gm_m: delta,
                ratio,
                v_pr_m_s: v_pr,
                small_variation,
                resonance_out_of_reach,
                c: if small_variation || resonance_out_of_reach {
                    0.0
                } else {
                    1.0
                },
                crest_gm,
            }
        })
        .collect())
}

/// GM mean and half range in λ = `wave_length_m` at the rule's height grid H_j = s·j·L,
/// one continuation in H per crest phase.
pub fn c2_gm_table(
    input: &Level2Input,
    rules: &ParamRollRules,
    wave_length_m: f64,
    ws: &dyn WaveStability,
) -> Result<Vec<WaveGmRow>, Level2Error> {
    let l2 = &rules.level2;
    let l = input.hull.length_m;
    let waves: Vec<RegularWave> = (0..l2.c2_wave_height_count)
        .map(|j| RegularWave {
            wave_length_m,
            wave_height_m: l2.c2_wave_height_step_fraction_of_length * j as f64 * l,
        })
        .collect();
    let grid = gm_over_crests_grid(ws, l, &waves, l2.crest_step_fraction_of_wave_length)?;
    Ok(waves
        .iter()
        .zip(&grid)
        .map(|(w, g)| {
            let (gm_mean_m, gm_half_range_m) = mean_and_half_range(g);
            WaveGmRow {
                wave_height_m: w.wave_height_m,
                gm_mean_m,
                gm_half_range_m,
            }
        })
        .collect())
}

/// Level 2 assessment.
pub fn assess_level2(
    input: &Level2Input,
    rules: &ParamRollRules,
    ws: &dyn WaveStability,
) -> Result<Level2Result, Level2Error> {
    positive("gm_m", input.gm_m)?;
    positive("roll_period_s", input.roll_period_s)?;
    positive("service_speed_m_s", input.service_speed_m_s)?;
    let l2 = &rules.level2;
    let l = input.hull.length_m;
    let rpr = r_pr(&input.hull, &rules.level1.r_pr)?;
    let omega_phi = 2.0 * PI / input.roll_period_s;

    let c1_cases = c1_cases(input, rules, rpr.value, ws)?;
    let c1 = c1_cases.iter().map(|c| c.weight * c.c).sum();

    let lambda = l2.c2_wave_length_over_ship_length * l;
    let table = c2_gm_table(input, rules, lambda, ws)?;
    let heights: Vec<f64> = table.iter().map(|r| r.wave_height_m).collect();
    let mean_t = LinearTable::new(heights.clone(), table.iter().map(|r| r.gm_mean_m).collect())?;
    let amp_t = LinearTable::new(heights, table.iter().map(|r| r.gm_half_range_m).collect())?;
    let fit = fit_calm_gz(input.calm_gz, l2.gz_fit_order, l2.gz_fit_fix_linear_to_gm)?;

    let sc = &rules.scatter;
    let mut seas = Vec::new();
    for (i, row) in sc.occurrences.iter().enumerate() {
        for (j, &count) in row.iter().enumerate() {
            if count <= 0.0 {
                continue;
            }
            let (hs, tz) = (sc.hs_m[i], sc.tz_s[j]);
            let e = effective_wave_height(&TzSpectrum::new(hs, tz), lambda);
            let m = mean_t.lookup(e.effective_height_m);
            let a = amp_t.lookup(e.effective_height_m);
            seas.push(C2SeaState {
                hs_m: hs,
                tz_s: tz,
                weight: count / sc.total,
                effective_height_m: e.effective_height_m,
                gm_mean_m: m.value,
                gm_amplitude_m: a.value,
                height_clamped: m.clamped || a.clamped,
            });
        }
    }

    let mut cases_spec: Vec<(Heading, f64)> = l2
        .speed_factors
        .iter()
        .map(|k| (Heading::Head, *k))
        .collect();
    cases_spec.push((Heading::ZeroSpeed, 0.0));
    cases_spec.extend(l2.speed_factors.iter().map(|k| (Heading::Following, *k)));
    let mut c2_cases = Vec::with_capacity(cases_spec.len());
    for (heading, k) in cases_spec {
        let v = k * input.service_speed_m_s;
        let omega_e = encounter_frequency(lambda, v, heading);
        let damping = match &input.damping {
            #[cfg(test)]
            RollDampingInput::LinearRatio { zeta } => RollDamping {
                alpha_per_s: zeta * omega_phi,
                gamma_s: 0.0,
            },
            RollDampingInput::Closure(f) => f(&DampingQuery {
                heading,
                speed_m_s: v,
                omega_e,
            })
            .map_err(|message| Level2Error::Damping {
                heading,
                speed_m_s: v,
                message,
            })?,
        };
        let nonlinear = fit.nonlinear();
        let max_amplitude_rad = fit.max_heel_deg.to_radians();
        let (gm_m, limit_deg) = (input.gm_m, l2.roll_angle_limit_deg);
        // Sea states in parallel, collected in order (the first error in order is reported).
        let outcomes: Vec<Result<C2Outcome, Level2Error>> = seas
            .par_iter()
            .map(|s| {
                if omega_e <= 1e-9 {
                    // the wave travels with the ship: no periodic GM variation
                    return Ok(C2Outcome {
                        damping,
                        amplitudes_deg: Vec::new(),
                        max_roll_deg: Some(0.0),
                        trivial_unstable: false,
                        c: 0.0,
                    });
                }
                let avg = AveragingInput {
                    omega_phi,
                    gm_m,
                    gm_mean_m: s.gm_mean_m,
                    gm_amplitude_m: s.gm_amplitude_m,
                    nonlinear_coefficients_m: nonlinear.to_vec(),
                    alpha_per_s: damping.alpha_per_s,
                    gamma_s: damping.gamma_s,
                    omega_e,
                    max_amplitude_rad,
                };
                let r = steady_amplitude(&avg).map_err(|source| Level2Error::Averaging {
                    hs_m: s.hs_m,
                    tz_s: s.tz_s,
                    heading,
                    speed_m_s: v,
                    source,
                })?;
                let exceeds = r.max_roll_deg.is_none_or(|a| a > limit_deg);
                Ok(C2Outcome {
                    damping,
                    amplitudes_deg: r.amplitudes_deg,
                    max_roll_deg: r.max_roll_deg,
                    trivial_unstable: r.trivial_unstable,
                    c: if exceeds { 1.0 } else { 0.0 },
                })
            })
            .collect();
        let outcomes = outcomes.into_iter().collect::<Result<Vec<_>, _>>()?;
        let c2 = seas
            .iter()
            .zip(&outcomes)
            .map(|(s, o)| s.weight * o.c)
            .sum();
        c2_cases.push(C2SpeedCase {
            heading,
            speed_factor: k,
            speed_m_s: v,
            froude_number: v / (G_M_S2 * l).sqrt(),
            omega_e,
            c2,
            outcomes,
        });
    }
    let c2 = c2_cases.iter().map(|c| c.c2).sum::<f64>() / c2_cases.len() as f64;
    let vulnerable = !(c1 <= l2.c1_threshold.value || c2 <= l2.c2_threshold.value);
    Ok(Level2Result {
        c1,
        c2,
        c1_threshold: l2.c1_threshold.clone(),
        c2_threshold: l2.c2_threshold.clone(),
        vulnerable,
        r_pr: rpr,
        omega_phi,
        c1_cases,
        c2_wave_length_m: lambda,
        c2_gm_table: table,
        gz_fit: fit,
        roll_angle_limit_deg: l2.roll_angle_limit_deg,
        c2_height_clamped_count: seas.iter().filter(|s| s.height_clamped).count(),
        c2_sea_states: seas,
        c2_cases,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::paramroll::level1::SourceError;

    /// GM(x_c, H) = gm0 + a·(H/h_ref)·cos(2π(x_c − L/2)/λ) + m·(H/h_ref).
    struct Mock {
        l: f64,
        gm0: f64,
        amp_per_m: f64,
        mean_shift_per_m: f64,
    }
    impl WaveStability for Mock {
        fn gm_in_wave(&self, lam: f64, h: f64, x: f64) -> Result<f64, SourceError> {
            let ph = 2.0 * PI * (x - 0.5 * self.l) / lam;
            Ok(self.gm0 + h * (self.amp_per_m * ph.cos() + self.mean_shift_per_m))
        }
        fn gz_in_wave(
            &self,
            lam: f64,
            h: f64,
            x: f64,
            heels: &[f64],
        ) -> Result<Vec<f64>, SourceError> {
            let gm = self.gm_in_wave(lam, h, x)?;
            Ok(heels.iter().map(|p| gm * p.to_radians()).collect())
        }
    }

    /// Calm GZ = GM(φ − 0.8φ³), vanishing at 1/√0.8 rad = 64.1°.
    fn calm_curve(gm: f64) -> GzCurve {
        let heels: Vec<f64> = (0..=70).map(|i| i as f64).collect();
        let gz = heels
            .iter()
            .map(|h| {
                let p = h.to_radians();
                gm * (p - 0.8 * p.powi(3))
            })
            .collect();
        GzCurve::from_samples(heels, gz, gm, 10.0, 5.0e4).unwrap()
    }

    fn input<'a>(curve: &'a GzCurve, zeta: f64) -> Level2Input<'a> {
        Level2Input {
            hull: HullForm {
                length_m: 250.0,
                breadth_m: 40.0,
                midship_coefficient: 0.98,
                bilge_keel_area_m2: 0.0,
                sharp_bilge: false,
            },
            gm_m: 2.0,
            roll_period_s: 25.0,
            service_speed_m_s: 10.0,
            calm_gz: curve,
            damping: RollDampingInput::LinearRatio { zeta },
        }
    }

    fn rules() -> ParamRollRules {
        ParamRollRules::builtin().unwrap()
    }

    /// Analytic box: GM does not change in waves → C1 = C2 = 0, not vulnerable.
    #[test]
    fn constant_gm_gives_zero_c1_and_c2() {
        let curve = calm_curve(2.0);
        let ws = Mock {
            l: 250.0,
            gm0: 2.0,
            amp_per_m: 0.0,
            mean_shift_per_m: 0.0,
        };
        let r = assess_level2(&input(&curve, 0.02), &rules(), &ws).unwrap();
        assert_eq!(r.c1, 0.0);
        assert_eq!(r.c2, 0.0);
        assert!(!r.vulnerable);
        assert_eq!(r.c2_cases.len(), 7);
        assert!(r
            .c2_cases
            .iter()
            .flat_map(|c| &c.outcomes)
            .all(|o| !o.trivial_unstable));
        serde_json::to_string(&r).unwrap();
    }

    /// GM varies strongly and its mean equals GM, so V_PR = |2λ/T_φ − √(gλ/2π)|. With
    /// T_φ = 25 s and Vs = 10 m/s the hand values are V_PR ≈ 9.2 m/s (i = 13, λ 443.7 m) and
    /// 12.2 m/s (i = 14, λ 502.7 m): exactly cases 14–16 are out of reach. ΔGM = 0.5·H, so
    /// ΔGM/GM = 0.0875 and 0.124 for cases 1–2 (H 0.35, 0.495 m), below R_PR = 0.17, and
    /// ≥ 0.214 from case 3 on: C1 = Σ_{i=3..13} W_i.
    #[test]
    fn c1_counts_cases_with_reachable_resonance() {
        let curve = calm_curve(2.0);
        let ws = Mock {
            l: 250.0,
            gm0: 2.0,
            amp_per_m: 0.5,
            mean_shift_per_m: 0.0,
        };
        let rl = rules();
        let r = assess_level2(&input(&curve, 0.02), &rl, &ws).unwrap();
        let w = |i: usize| rl.level2.wave_cases[i].weight;
        let want: f64 = (2..13).map(w).sum();
        assert!(r.c1_cases[0].small_variation && r.c1_cases[1].small_variation);
        assert!(!r.c1_cases[2].small_variation);
        assert!((r.c1 - want).abs() < 1e-12, "{} vs {want}", r.c1);
        let v13 = r.c1_cases[12].v_pr_m_s.unwrap();
        let v14 = r.c1_cases[13].v_pr_m_s.unwrap();
        assert!(
            (v13 - 9.2).abs() < 0.1 && (v14 - 12.2).abs() < 0.1,
            "{v13} {v14}"
        );
        // Level 2 fails C1 (> 0.06); with ζ = 0.02 C2 is large too → vulnerable
        assert!(r.c2 > 0.025, "{}", r.c2);
        assert!(r.vulnerable);
    }

    /// One C2 cell against the closed-form averaging root for a cubic GZ (l3 = −0.8 GM):
    /// y = (√(r² − (2αω)²) − ω² + ω_φ²GM_m/GM)/(0.6ω_φ²), ω = ω_e/2, r = ω_φ²GM_a/(2GM).
    #[test]
    fn c2_cell_matches_closed_form() {
        let curve = calm_curve(2.0);
        let ws = Mock {
            l: 250.0,
            gm0: 2.0,
            amp_per_m: 0.3,
            mean_shift_per_m: -0.05,
        };
        let inp = input(&curve, 0.01);
        let r = assess_level2(&inp, &rules(), &ws).unwrap();
        let case = &r.c2_cases[3]; // zero speed
        assert_eq!(case.heading, Heading::ZeroSpeed);
        let wphi = 2.0 * PI / 25.0;
        let w = 0.5 * case.omega_e;
        let mut checked = 0;
        for (s, o) in r.c2_sea_states.iter().zip(&case.outcomes) {
            // GM from the mock, linear in H
            assert!((s.gm_amplitude_m - 0.3 * s.effective_height_m).abs() < 1e-9);
            assert!((s.gm_mean_m - (2.0 - 0.05 * s.effective_height_m)).abs() < 1e-9);
            let rr = wphi * wphi * s.gm_amplitude_m / 4.0;
            let d = rr * rr - (2.0 * 0.01 * wphi * w).powi(2);
            if d <= 0.0 {
                continue;
            }
            let y = (d.sqrt() - w * w + wphi * wphi * s.gm_mean_m / 2.0) / (0.6 * wphi * wphi);
            if y > 0.0 && y.sqrt() < 1.1 {
                let a = o.max_roll_deg.unwrap();
                assert!(
                    (a - y.sqrt().to_degrees()).abs() < 1e-3,
                    "{a} vs {}",
                    y.sqrt().to_degrees()
                );
                assert_eq!(o.c, if a > 25.0 { 1.0 } else { 0.0 });
                checked += 1;
            }
        }
        assert!(checked > 10, "{checked}");
        // L = 250 m: grid up to 25 m, H_eff < Hs ≤ 16.5 m, so nothing is clamped
        assert_eq!(r.c2_height_clamped_count, 0);
        assert!(r
            .c2_sea_states
            .iter()
            .all(|s| s.effective_height_m < s.hs_m));
        // a rule-file fit of order 5 recovers l5 ≈ 0
        assert!(r.gz_fit.coefficients[2].abs() < 1e-8);
    }

    #[test]
    fn heavy_damping_clears_c2_and_closure_is_called_per_case() {
        let curve = calm_curve(2.0);
        let ws = Mock {
            l: 250.0,
            gm0: 2.0,
            amp_per_m: 0.3,
            mean_shift_per_m: 0.0,
        };
        let calls = std::cell::Cell::new(0);
        let f = |q: &DampingQuery| {
            calls.set(calls.get() + 1);
            assert!(q.omega_e > 0.0);
            Ok(RollDamping {
                alpha_per_s: 1.0,
                gamma_s: 0.0,
            })
        };
        let mut inp = input(&curve, 0.0);
        inp.damping = RollDampingInput::Closure(&f);
        let r = assess_level2(&inp, &rules(), &ws).unwrap();
        assert_eq!(calls.get(), 7);
        assert_eq!(r.c2, 0.0);
        let fail = |_: &DampingQuery| Err("no Ikeda data".to_string());
        inp.damping = RollDampingInput::Closure(&fail);
        let e = assess_level2(&inp, &rules(), &ws).unwrap_err();
        assert!(e.to_string().contains("no Ikeda data"), "{e}");
    }

    /// GM_mean = 2 − H (m): cases with H ≥ 2 m have no positive GM in the wave, so neither
    /// exemption applies (V_PR undefined) and C_i = 1 even where the resonance is out of reach.
    #[test]
    fn non_positive_wave_gm_counts_as_failed_case() {
        let curve = calm_curve(2.0);
        let ws = Mock {
            l: 250.0,
            gm0: 2.0,
            amp_per_m: 0.0,
            mean_shift_per_m: -1.0,
        };
        let rl = rules();
        let cases = c1_cases(&input(&curve, 0.02), &rl, 0.17, &ws).unwrap();
        for (c, wc) in cases.iter().zip(&rl.level2.wave_cases) {
            let positive_gm = wc.wave_height_m < 2.0;
            assert_eq!(c.v_pr_m_s.is_some(), positive_gm);
            assert_eq!(c.c, if positive_gm { 0.0 } else { 1.0 }, "Tz {}", wc.tz_s);
        }
    }
}
