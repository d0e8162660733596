//! Hand-built dynamic results (a damped roll, a resonance curve, …) with which tests and the
//! browser check exercise every chart of the report before the simulation stages fill them.
//! Not physics results: the curves are closed forms chosen to look like real ones.

use intact::assessment::dynamic::*;
use intact::dynamics::damping_policy::{DampingSource, ResolvedDamping};
use intact::dynamics::history::TimeHistory;
use intact::paramroll::level1::{Level1Method, Level1Result, Rpr, WaterplanePrecondition};
use intact::paramroll::summary::*;
use intact::paramroll::verdict::{CheckVerdict, Level2Verdict, ParamRollVerdict, Vulnerability};

/// Demo damping: a given linear ζ = 0.05.
fn demo_damping() -> ResolvedDamping {
    ResolvedDamping {
        source: DampingSource::ConditionRatio { zeta: 0.05 },
        assumed: false,
        text: "demo: linear ζ = 0.05".into(),
        omega0_rad_s: std::f64::consts::TAU / 14.0,
    }
}

fn damped(t_end: f64, mean: f64, amp: f64, period: f64, zeta: f64) -> TimeHistory {
    let w = std::f64::consts::TAU / period;
    let time_s: Vec<f64> = (0..=400).map(|i| t_end * i as f64 / 400.0).collect();
    let heel_deg = time_s
        .iter()
        .map(|t| mean - amp * (-zeta * w * t).exp() * (w * t).cos())
        .collect();
    TimeHistory { time_s, heel_deg }
}

fn gust(phi2_deg: f64) -> GustSummary {
    let history = damped(60.0, 8.0, 23.0, 14.0, 0.05);
    let (i, m) =
        history.heel_deg.iter().enumerate().fold(
            (0, f64::MIN),
            |b, (i, h)| if *h > b.1 { (i, *h) } else { b },
        );
    GustSummary {
        max_heel_deg: m,
        time_of_max_s: history.time_s[i],
        classical_max_heel_deg: Some(m + 4.0),
        classical_status: ValueStatus::Computed,
        phi2_deg,
        pass: m < phi2_deg,
        capsize_time_s: None,
        end: RunEnd::Completed,
        start_heel_deg: -15.0,
        damping: "demo: linear ζ = 0.05".into(),
        history,
    }
}

/// A weather simulation summary for a ship whose weather φ2 is `phi2_deg`.
pub fn weather_sim(phi2_deg: f64) -> WeatherSimSummary {
    let zeta: f64 = 0.06;
    let response = (0..=60)
        .map(|i| {
            let r = 0.5 + i as f64 / 60.0;
            let a = 2.0 / ((1.0 - r * r).powi(2) + (2.0 * zeta * r).powi(2)).sqrt();
            ResponsePoint {
                omega_ratio: r,
                amplitude_deg: Some(a.min(30.0)),
                status: ResponseStatus::Steady,
            }
        })
        .collect();
    let peak = 2.0 / (2.0 * zeta * (1.0 - zeta * zeta).sqrt());
    let mut s = WeatherSimSummary {
        gust: Some(gust(phi2_deg)),
        sway_roll: Some(gust(phi2_deg)),
        beam_sea: Some(BeamSeaSummary {
            roll_amplitude_deg: Some(peak.min(30.0)),
            rollback_deg: Some(0.7 * peak.min(30.0)),
            peak_omega_ratio: Some(1.0),
            simulated_rollback: intact::rules::SimulatedRollBack::Computed {
                phi1_deg: 0.7 * peak.min(30.0),
                phi1r_deg: peak.min(30.0),
                peak_omega_ratio: 1.0,
                damping: "demo: linear ζ = 0.06".into(),
                damping_assumed: true,
            },
            rule_rollback_deg: 19.0,
            three_step_rollback_deg: Some(17.5),
            three_step_status: ValueStatus::Computed,
            steepness: 0.0385,
            response,
        }),
        beam_sea_status: ValueStatus::Computed,
        irregular: Some(IrregularSummary {
            realisations: 20,
            duration_s: 3600.0,
            seed: 7,
            max_heel_deg: (0..20).map(|i| 28.0 + 1.3 * ((i * 7) % 20) as f64).collect(),
            runs: vec![RunEnd::Completed; 20],
            exceedances: 0,
            phi2_deg,
            capsizes: 0,
            left_gz_curve: 0,
            hs_m: 6.0,
            t1_s: 10.5,
            wind_speed_m_s: 26.0,
        }),
        findings: vec![],
        comparison: "demo: the classical criterion is more conservative for this ship: its roll-back angle exceeds the simulated one by 2.3°.".into(),
        damping: demo_damping(),
        warnings: vec!["demo values, not a simulation".into()],
    };
    s.findings = intact::assessment::findings::findings(&s);
    s
}

/// A parametric-roll summary.
pub fn paramroll(lpp_m: f64, gm_m: f64) -> ParamRollSummary {
    let gm_vs_crest = (0..=40)
        .map(|i| {
            let x = lpp_m * i as f64 / 40.0;
            CrestPoint {
                crest_from_ap_m: x,
                gm_m: gm_m * (1.0 + 0.4 * (std::f64::consts::TAU * x / lpp_m).cos()),
            }
        })
        .collect();
    let boundary = (0..=40)
        .map(|i| {
            let h = i as f64 / 40.0;
            [2.0 * (1.0 - 0.5 * h).max(0.0).sqrt(), h]
        })
        .chain((0..=40).rev().map(|i| {
            let h = i as f64 / 40.0;
            [2.0 * (1.0 + 0.5 * h).sqrt(), h]
        }))
        .collect();
    let onset_map = (0..5)
        .flat_map(|s| (1..5).map(move |h| (s, h)))
        .map(|(s, h)| OnsetPoint {
            speed_kn: 4.0 * s as f64,
            heading: "head".into(),
            wave_height_m: 2.0 * h as f64,
            roll_amplitude_deg: if s < 2 && h > 2 { 20.0 } else { 1.0 },
            onset_periods: (s < 2 && h > 2).then_some(12.0),
        })
        .collect();
    let check = |name: &str, value: f64, threshold: f64| CheckVerdict {
        check: name.into(),
        value: Some(value),
        threshold_name: format!("demo {name} threshold"),
        threshold,
        verdict: Vulnerability::from_vulnerable(value > threshold),
    };
    ParamRollSummary {
        verdict: ParamRollVerdict::new(
            Vulnerability::Vulnerable,
            Level2Verdict::combine(check("C1", 0.071, 0.06), check("C2", 0.023, 0.025)),
            demo_damping(),
        ),
        level1: demo_level1(),
        level2: Level2Summary {
            evaluated: true,
            reason: None,
            verdict: Vulnerability::Vulnerable,
            checks: Some(Level2Checks {
                c1: 0.071,
                c2: Some(0.023),
                c2_reason: None,
                r_pr0: 0.06,
                r_pr1: 0.025,
                thresholds: vec![],
                r_pr: 0.49,
                service_speed_kn: 22.5,
                roll_period_s: 18.0,
                damping: "demo".into(),
                gz_fit: None,
                c2_wave_length_m: None,
                c2_gm_table: None,
                c2_height_clamped_count: None,
                c1_cases: vec![],
                c2_cases: vec![],
            }),
        },
        time_domain: TimeDomainSummary {
            evaluated: false,
            reason: Some("demo".into()),
            worst: None,
        },
        gm_vs_crest,
        ince_strutt: InceStruttSummary {
            zeta: 0.05,
            boundary,
            operating_points: vec![OperatingPoint {
                label: "head seas 0 kn".into(),
                frequency_ratio: 2.05,
                h: 0.35,
            }],
        },
        onset_map,
        roll_history: TimeHistory {
            time_s: (0..=300).map(|i| i as f64).collect(),
            heel_deg: (0..=300)
                .map(|i| (i as f64 * 0.02).min(1.0) * 20.0 * (i as f64 * 0.25).sin())
                .collect(),
        },
        free_surface: intact::hydrostatics::free_surface_policy::FreeSurfacePolicy {
            fsm_tm: 0.0,
            virtual_rise_m: 0.0,
            gm: intact::hydrostatics::free_surface_policy::LiquidTreatment::None,
            calm_gz: intact::hydrostatics::free_surface_policy::LiquidTreatment::None,
            gz_in_waves: intact::hydrostatics::free_surface_policy::LiquidTreatment::None,
            text: "free surface: none (no free-surface moment)".into(),
        },
        unconfirmed: vec!["demo: R_PR constant".into()],
        warnings: vec![],
    }
}

/// Level 1 of the demo: method (b), ΔGM1/GM = 0.62 against R_PR = 0.49.
fn demo_level1() -> Level1Summary {
    let direct_wave = Level1Result {
        method: Level1Method::DirectWave,
        delta_gm_m: 0.62,
        gm_m: 1.0,
        ratio: 0.62,
        r_pr: Rpr {
            value: 0.49,
            bilge_keel_ratio: 0.0,
            bilge_keel_ratio_capped: false,
        },
        vulnerable: true,
        d_h_m: None,
        d_l_m: None,
        inertia_h_m4: None,
        inertia_l_m4: None,
        volume_m3: None,
        precondition: None,
        wave_length_m: Some(175.0),
        wave_height_m: Some(5.9),
        crest_gm: vec![],
    };
    Level1Summary {
        method: Level1Method::DirectWave,
        delta_gm_m: 0.62,
        gm_m: 1.0,
        ratio: 0.62,
        r_pr: 0.49,
        vulnerable: true,
        precondition: WaterplanePrecondition {
            value: 0.8,
            required: 1.0,
            met: false,
            volume_at_depth_m3: 0.0,
        },
        waterplane_inertia: None,
        waterplane_inertia_error: Some("demo".into()),
        direct_wave,
    }
}
