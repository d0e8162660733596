//! The direct route for a ship that fails Level 2 (MSC.1/Circ.1627 ch. 3, direct
//! stability assessment): heave, roll and
//! pitch coupled ([`crate::dynamics::heave_roll_pitch`]) in a regular head or following wave,
//! with the loads integrated over the instantaneous wetted mesh, beside the 1-DOF roll model
//! with the quasi-static GZ(φ, crest) table in the same wave ([`super::onset`]).
//!
//! Both start from the same state: the ship balanced quasi-statically in the wave with the crest
//! amidships, heeled by `initial_roll_deg`, at rest. Onset and steady amplitude are defined as
//! in [`super::onset`]. Inputs and the choices made where the ship file is silent:
//! * roll inertia I + A₄₄ = Δ·g·GM·(T_φ/2π)² and damping (α, γ) from
//!   [`crate::dynamics::roll_setup`] (the 1-DOF model's values, so the two models differ only in
//!   their restoring);
//! * pitch gyradius: `pitch_gyradius_m`, else 0.25·Lpp (warned); yaw inertia = pitch inertia;
//! * heave–pitch radiation: strip theory with Lewis sections, added mass at ω → ∞ and wave
//!   damping at the encounter frequency ([`crate::dynamics::radiation`]);
//! * G at the free-surface-corrected KG (as the statics use).

use super::onset::{
    simulate_onset_observed, GzWaveTable, OnsetError, OnsetRun, OnsetSettings, RollParameters,
};
use crate::dynamics::damping_policy::ResolvedDamping;
use crate::dynamics::heave_roll_pitch::{
    HeaveRollPitch, MassProperties, Radiation, ThreeDofError, TravellingWave,
};
use crate::dynamics::history::TimeHistory;
use crate::dynamics::radiation::{strip_theory, RadiationError};
use crate::dynamics::roll_setup::{RollDamping, RollSetup, RollSetupError};
use crate::dynamics::waves::{crest_velocity, Heading};
use crate::hydrostatics::condition::{ConditionError, ResolvedCondition};
use crate::hydrostatics::froude_krylov::FkPressure;
use crate::hydrostatics::gz::Loading;
use crate::hydrostatics::in_waves::{HullInWaves, HullWaveError};
use crate::hydrostatics::model::HullModel;
use crate::hydrostatics::pose::FloatingPosition;
use crate::hydrostatics::wave::LongitudinalWave;
use crate::progress::{Progress, Silent};
use crate::ship::{Condition, Particulars, ShipError};
use serde::Serialize;
use std::f64::consts::PI;
use thiserror::Error;

use crate::KNOT_M_S;

#[derive(Debug, Error)]
pub enum DirectError {
    #[error(transparent)]
    Ship(#[from] ShipError),
    #[error(transparent)]
    Condition(#[from] ConditionError),
    #[error(transparent)]
    Hull(#[from] HullWaveError),
    #[error("1-DOF comparison: {0}")]
    Onset(#[from] OnsetError),
    #[error("radiation coefficients: {0}")]
    Radiation(#[from] RadiationError),
    #[error(transparent)]
    Dynamics(#[from] ThreeDofError),
    #[error("condition {condition:?}: {reason}")]
    NotEvaluable { condition: String, reason: String },
    #[error(
        "condition {condition:?}: {periods} encounter periods of T_e = {te_s:.1} s ({} roll periods \
         of T_φ = {roll_period_s:.2} s each: the wave overtakes the ship very slowly, or is very \
         long) take {steps:.1e} time steps, more than the {MAX_DIRECT_STEPS} a direct run may take: \
         choose another speed or wave length, or fewer periods",
        (te_s / roll_period_s).round()
    )]
    TooLong {
        condition: String,
        periods: usize,
        te_s: f64,
        roll_period_s: f64,
        steps: f64,
    },
    #[error("direct run input {name} = {value} is not valid: {reason}")]
    BadInput {
        name: &'static str,
        value: f64,
        reason: &'static str,
    },
}

/// The wave, speed and run length of one direct run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, schemars::JsonSchema)]
pub struct DirectCase {
    pub speed_kn: f64,
    pub heading: Heading,
    pub wave_length_m: f64,
    pub wave_height_m: f64,
    pub pressure: FkPressure,
    pub onset: OnsetSettings,
    /// Strips of the radiation strip theory.
    pub strips: usize,
}

/// Summary of one model's run.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct RunSummary {
    /// Largest |φ| over the last `steady_window_periods` periods; `None` if the run stopped.
    pub steady_amplitude_deg: Option<f64>,
    pub max_roll_deg: f64,
    pub onset_periods: Option<f64>,
    /// Why and when the run stopped early (left the GZ table, or |φ| past 70°).
    pub stopped: Option<String>,
    /// Mean and half range of the upright GM the model sees over one encounter period: for the
    /// 1-DOF model the quasi-static balanced GM at its table's crest positions, for the 3-DOF
    /// model −∂Q_φ/∂φ/(mg) at its own heave, pitch and time over the last period. `None`
    /// when the run stopped before that period (`stopped` says when).
    pub gm_mean_m: Option<f64>,
    pub gm_half_range_m: Option<f64>,
}

/// Heave and pitch of the 3-DOF run, and its cost.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct ThreeDofSummary {
    #[serde(flatten)]
    pub roll: RunSummary,
    /// Half the range of heave of G over the steady window, m; `None` (as the pitch) when the
    /// run stopped before the window (`roll.stopped` says when).
    pub heave_amplitude_m: Option<f64>,
    pub pitch_amplitude_deg: Option<f64>,
    pub steps: usize,
    pub time_step_s: f64,
    pub simulated_s: f64,
    pub triangles: usize,
}

/// The comparison of the direct 3-DOF run with the 1-DOF model.
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct DirectComparison {
    pub condition: String,
    pub case: DirectCase,
    pub omega_e_rad_s: f64,
    pub roll_period_s: f64,
    pub gm_m: f64,
    pub mass: MassProperties,
    pub radiation: Radiation,
    pub roll_damping: RollDamping,
    /// The damping policy's choice and where it came from (`assumed` flag).
    pub damping_source: ResolvedDamping,
    pub three_dof: ThreeDofSummary,
    pub one_dof: RunSummary,
    /// Roll histories (sampled alike) and the 3-DOF heave (m) and pitch (deg).
    pub history_3dof: TimeHistory,
    pub history_1dof: TimeHistory,
    pub heave_m: Vec<f64>,
    pub pitch_deg: Vec<f64>,
    pub warnings: Vec<String>,
}

/// Heel step of the 3-DOF model's instantaneous GM (central difference), rad.
const GM_HEEL_STEP_RAD: f64 = 1e-3;

/// Mean and half range of `v`; `None` for no values.
fn mean_and_half_range(v: &[f64]) -> (Option<f64>, Option<f64>) {
    if v.is_empty() {
        return (None, None);
    }
    let (lo, hi) = v
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), x| (a.min(*x), b.max(*x)));
    (
        Some(v.iter().sum::<f64>() / v.len() as f64),
        Some(0.5 * (hi - lo)),
    )
}

/// Most time steps of one direct run (under a minute of pressure integration on the S175):
/// the step follows the shorter of T_e and T_φ, so a run of N periods takes
/// N·steps_per_period·max(1, T_e/T_φ) steps, unbounded as the encounter frequency falls to 0.
pub(crate) const MAX_DIRECT_STEPS: usize = 100_000;

/// Largest heel of the 1-DOF GZ table and the 3-DOF run's stop angle, degrees.
const MAX_HEEL_DEG: f64 = 70.0;

fn check_case(c: &DirectCase) -> Result<(), DirectError> {
    let bad = |name, value, reason| {
        Err(DirectError::BadInput {
            name,
            value,
            reason,
        })
    };
    if !(c.speed_kn.is_finite() && c.speed_kn >= 0.0) {
        return bad("speed_kn", c.speed_kn, "must be ≥ 0");
    }
    if !(c.wave_length_m.is_finite() && c.wave_length_m > 0.0) {
        return bad("wave_length_m", c.wave_length_m, "must be positive");
    }
    if !(c.wave_height_m.is_finite() && c.wave_height_m > 0.0) {
        return bad("wave_height_m", c.wave_height_m, "must be positive");
    }
    if c.onset.encounter_periods < 2 || c.onset.steps_per_period < 8 {
        return bad(
            "encounter_periods / steps_per_period",
            c.onset.encounter_periods as f64,
            "need ≥ 2 periods and ≥ 8 steps per period",
        );
    }
    Ok(())
}

/// Everything a direct run needs, resolved from the ship file: the hull, the loading, the
/// roll data and the 3-DOF model's inputs.
#[derive(Debug, Clone)]
pub struct DirectSetup {
    pub hull: HullModel,
    pub loading: Loading,
    pub condition: String,
    pub gm_m: f64,
    pub roll_period_s: f64,
    pub damping: RollDamping,
    pub damping_source: ResolvedDamping,
    pub mass: MassProperties,
    pub radiation: Radiation,
    pub wave: TravellingWave,
    pub omega_e_rad_s: f64,
    /// Balanced upright in the wave with the crest at `wave.crest_at_start_from_ap_m`.
    pub start: FloatingPosition,
    pub warnings: Vec<String>,
}

/// What a direct run reads of a loading condition resolved for the engine.
#[derive(Debug, Clone, Copy)]
pub struct DirectInput<'a> {
    pub hull: &'a HullModel,
    pub particulars: &'a Particulars,
    pub condition: &'a Condition,
    pub resolved: &'a ResolvedCondition,
    /// The case's roll setup (period, damping, inertia), resolved once for every roll model.
    pub roll: &'a Result<RollSetup, RollSetupError>,
    /// The resolution's warnings.
    pub warnings: &'a [String],
}

impl DirectSetup {
    /// Sets up `case` on a resolved condition.
    pub fn new(input: &DirectInput, case: &DirectCase) -> Result<Self, DirectError> {
        check_case(case)?;
        let hull = input.hull.clone();
        let rc = input.resolved;
        let mut warnings = input.warnings.to_vec();
        let mut hw = HullInWaves::new(&hull, rc.loading.clone())?;
        hw.pressure = case.pressure;
        let gm = hw.calm_gm().gm_m;
        let not_evaluable = |reason: String| DirectError::NotEvaluable {
            condition: rc.name.clone(),
            reason,
        };
        if gm.is_nan() || gm <= 0.0 {
            return Err(not_evaluable(format!(
                "upright GM {gm:.4} m is not positive"
            )));
        }
        let p = input.particulars;
        let roll = input
            .roll
            .clone()
            .map_err(|e| not_evaluable(format!("roll period: {e}")))?;
        let speed_m_s = case.speed_kn * KNOT_M_S;
        let damping = roll
            .alpha_gamma(speed_m_s)
            .map_err(|e| not_evaluable(format!("roll damping: {e}")))?;
        if roll.damping.assumed {
            warnings.push(format!("roll damping: {}", roll.damping.text));
        }
        warnings.push(format!(
            "roll period T_φ = {:.2} s from the {}",
            roll.period_s(),
            roll.period.source.describe()
        ));
        let u = crest_velocity(case.wave_length_m, speed_m_s, case.heading);
        let omega_e = 2.0 * PI * u.abs() / case.wave_length_m;
        if omega_e < 1e-9 {
            return Err(not_evaluable(
                "the wave travels with the ship (encounter frequency 0)".into(),
            ));
        }

        // Mass properties.
        let rho = 1000.0 * rc.loading.water_density_t_m3;
        let mass_kg = 1000.0 * rc.loading.displacement_t;
        let k_yy = match p.pitch_gyradius_m {
            Some(k) => k,
            None => {
                warnings.push(format!(
                    "pitch radius of gyration ASSUMED 0.25·Lpp = {:.2} m (no pitch_gyradius_m in [particulars]); yaw inertia taken equal to pitch inertia",
                    0.25 * p.lpp_m
                ));
                0.25 * p.lpp_m
            }
        };
        let g = rc.loading.gravity;
        let mass = MassProperties {
            mass_kg,
            gravity_m: [g.x, g.y, g.z],
            roll_inertia_kg_m2: roll.inertia_for_kgm2(rc.loading.displacement_t),
            pitch_inertia_kg_m2: mass_kg * k_yy * k_yy,
            yaw_inertia_kg_m2: mass_kg * k_yy * k_yy,
        };

        // Start: balanced in the wave, crest amidships.
        let crest0 = 0.5 * p.lpp_m;
        let wave0 = LongitudinalWave::new(case.wave_length_m, case.wave_height_m, crest0)
            .map_err(HullWaveError::from)?;
        let start = hw.balance(&wave0)?.position;
        let rad = strip_theory(&hull, &start, g.x, omega_e, rho, case.strips)?;
        warnings.extend(rad.warnings.iter().map(|w| format!("radiation: {w}")));
        Ok(Self {
            loading: rc.loading.clone(),
            condition: rc.name.clone(),
            gm_m: gm,
            roll_period_s: roll.period_s(),
            damping,
            damping_source: roll.damping.clone(),
            mass,
            radiation: Radiation {
                added_mass: rad.added_mass,
                damping: rad.damping,
            },
            wave: TravellingWave {
                length_m: case.wave_length_m,
                height_m: case.wave_height_m,
                crest_at_start_from_ap_m: crest0,
                crest_velocity_m_s: u,
                pressure: case.pressure,
            },
            omega_e_rad_s: omega_e,
            start,
            warnings,
            hull,
        })
    }

    /// The 3-DOF model.
    pub fn model(&self) -> HeaveRollPitch<'_> {
        HeaveRollPitch {
            hull: &self.hull.prepared,
            mass: self.mass,
            radiation: self.radiation,
            roll_damping: self.damping,
            rho_kg_m3: 1000.0 * self.loading.water_density_t_m3,
            wave: Some(self.wave),
        }
    }

    /// The quasi-static view of the same hull and loading.
    pub fn in_waves(&self) -> Result<HullInWaves<'_>, HullWaveError> {
        let mut hw = HullInWaves::new(&self.hull, self.loading.clone())?;
        hw.pressure = self.wave.pressure;
        Ok(hw)
    }
}

/// Runs `case` on a resolved condition with both models.
pub(crate) fn direct_comparison(
    input: &DirectInput,
    case: &DirectCase,
) -> Result<DirectComparison, DirectError> {
    let su = DirectSetup::new(input, case)?;
    let model = su.model();
    let hw = su.in_waves()?;
    let omega_e = su.omega_e_rad_s;
    let roll_period_s = su.roll_period_s;
    let speed_m_s = case.speed_kn * KNOT_M_S;
    let lpp_m = input.particulars.lpp_m;
    let s = &case.onset;
    let te = 2.0 * PI / omega_e;
    let dt = te.min(roll_period_s) / s.steps_per_period as f64;
    let steps_f = (s.encounter_periods as f64 * te / dt).ceil();
    if !steps_f.is_finite() || steps_f > MAX_DIRECT_STEPS as f64 {
        return Err(DirectError::TooLong {
            condition: su.condition.clone(),
            periods: s.encounter_periods,
            te_s: te,
            roll_period_s,
            steps: steps_f,
        });
    }
    let steps = steps_f as usize;
    let t_window = s.encounter_periods.saturating_sub(s.steady_window_periods) as f64 * te;
    let stride = (steps / 2000).max(1);

    let mut y0 = model.state_at(&su.start);
    y0[1] = s.initial_roll_deg.to_radians();
    let mut hist3 = TimeHistory::default();
    let (mut heave, mut pitch) = (Vec::new(), Vec::new());
    let mut roll3 = RunSummary {
        steady_amplitude_deg: None,
        max_roll_deg: s.initial_roll_deg.abs(),
        onset_periods: None,
        stopped: None,
        gm_mean_m: None,
        gm_half_range_m: None,
    };
    let t_last = (s.encounter_periods - 1) as f64 * te;
    let gm_stride = (s.steps_per_period / 24).max(1);
    let mut gm3 = Vec::new();
    let (mut steady, mut zr, mut tr) = (0.0f64, [f64::MAX, f64::MIN], [f64::MAX, f64::MIN]);
    let mut i = 0usize;
    let mut taken = 0usize;
    model.run(y0, dt, steps, |t, y| {
        let a = y[1].abs().to_degrees();
        if i % stride == 0 {
            hist3.time_s.push(t);
            hist3.heel_deg.push(y[1].to_degrees());
            heave.push(y[0] - y0[0]);
            pitch.push(y[2].to_degrees());
        }
        i += 1;
        taken = i - 1;
        if a > MAX_HEEL_DEG {
            roll3.stopped = Some(format!("|φ| passed {MAX_HEEL_DEG}° at t = {t:.1} s"));
            return false;
        }
        roll3.max_roll_deg = roll3.max_roll_deg.max(a);
        if roll3.onset_periods.is_none() && a > s.onset_threshold_deg {
            roll3.onset_periods = Some(t / te);
        }
        if t >= t_window && t > 0.0 {
            steady = steady.max(a);
            zr = [zr[0].min(y[0]), zr[1].max(y[0])];
            tr = [tr[0].min(y[2]), tr[1].max(y[2])];
        }
        if t >= t_last && (i - 1) % gm_stride == 0 {
            gm3.push(model.upright_gm_m(y, t, GM_HEEL_STEP_RAD));
        }
        true
    })?;
    let (m3, h3) = mean_and_half_range(&gm3);
    roll3.gm_mean_m = m3;
    roll3.gm_half_range_m = h3;
    if roll3.stopped.is_none() {
        roll3.steady_amplitude_deg = Some(steady);
    }
    let amp = |r: [f64; 2]| (r[1] >= r[0]).then(|| 0.5 * (r[1] - r[0]));
    let three_dof = ThreeDofSummary {
        roll: roll3,
        heave_amplitude_m: amp(zr),
        pitch_amplitude_deg: amp(tr).map(f64::to_degrees),
        steps: taken,
        time_step_s: dt,
        simulated_s: taken as f64 * dt,
        triangles: su.hull.prepared.triangle_count(),
    };

    // The 1-DOF model in the same wave.
    let heels: Vec<f64> = (0..=28).map(|i| 2.5 * i as f64).collect();
    let table = GzWaveTable::from_wave_stability(
        &hw,
        lpp_m,
        case.wave_length_m,
        case.wave_height_m,
        10,
        heels,
    )?;
    let ship_roll = RollParameters {
        gm_m: su.gm_m,
        roll_period_s,
        alpha_per_s: su.damping.alpha_per_s,
        gamma_s: su.damping.gamma_s,
    };
    let mut hist1 = TimeHistory::default();
    let mut j = 0usize;
    let r1: OnsetRun = simulate_onset_observed(
        &table,
        &ship_roll,
        speed_m_s,
        case.heading,
        s,
        &mut |t, phi| {
            if j % stride == 0 && phi.is_finite() {
                hist1.time_s.push(t);
                hist1.heel_deg.push(phi.to_degrees());
            }
            j += 1;
        },
    )?;
    let qs_gm = (0..10)
        .map(|k| {
            let crest = 0.5 * lpp_m + k as f64 / 10.0 * case.wave_length_m;
            let w = LongitudinalWave::new(case.wave_length_m, case.wave_height_m, crest)
                .map_err(HullWaveError::from)?;
            Ok(hw.gm(&w)?.gm_m)
        })
        .collect::<Result<Vec<f64>, DirectError>>()?;
    let (m1, h1) = mean_and_half_range(&qs_gm);
    let one_dof = RunSummary {
        gm_mean_m: m1,
        gm_half_range_m: h1,
        steady_amplitude_deg: r1.steady_amplitude_deg,
        max_roll_deg: r1.max_roll_deg,
        onset_periods: r1.onset_encounter_periods,
        stopped: r1
            .left_table_at_s
            .map(|t| format!("left the GZ table (|φ| > {MAX_HEEL_DEG}°) at t = {t:.1} s")),
    };
    Ok(DirectComparison {
        condition: su.condition.clone(),
        case: *case,
        omega_e_rad_s: omega_e,
        roll_period_s,
        gm_m: su.gm_m,
        mass: su.mass,
        radiation: su.radiation,
        roll_damping: model.roll_damping,
        damping_source: su.damping_source.clone(),
        three_dof,
        one_dof,
        history_3dof: hist3,
        history_1dof: hist1,
        heave_m: heave,
        pitch_deg: pitch,
        warnings: su.warnings.clone(),
    })
}

/// [`direct_comparison`] for each of `cases`, in parallel, results in the order of `cases`.
pub fn direct_sweep(
    input: &DirectInput,
    cases: &[DirectCase],
) -> Result<Vec<DirectComparison>, DirectError> {
    direct_sweep_observed(input, cases, &Silent)
}

/// [`direct_sweep`], telling `progress` of each case done (one stage, a step per case).
pub(crate) fn direct_sweep_observed(
    input: &DirectInput,
    cases: &[DirectCase],
    progress: &dyn Progress,
) -> Result<Vec<DirectComparison>, DirectError> {
    use rayon::prelude::*;
    progress.begin(
        &format!("direct 3-DOF runs, condition {:?}", input.condition.name),
        cases.len() as u64,
    );
    cases
        .par_iter()
        .map(|c| {
            let run = direct_comparison(input, c);
            progress.step();
            run
        })
        .collect()
}
