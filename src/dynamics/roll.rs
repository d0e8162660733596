//! One-degree-of-freedom roll model (Matusiak, Dynamics of a Rigid Ship, eqs. (8.1)–(8.3) applied
//! to roll): `(I_xx + a44)·φ̈ + b1·φ̇ + b2·φ̇|φ̇| + Δ·g·GZ(φ) = M_ext(t)`, Δ in tonnes (×1000 kg),
//! state `[φ, φ̇]` (rad, rad/s), integrated with fixed-step RK4.
//!
//! Inertia (always the total I_xx + a44):
//! * from the natural roll period T: I = Δ g GM (T/2π)²;
//! * from a dry roll gyradius k_xx and an added-inertia fraction: I = (1 + f)·Δ·k_xx². The
//!   added inertia a44 is not computed by this crate; f ≈ 0.10–0.25 is usual for merchant
//!   hulls (a44 ≈ 0.2 I_xx is the estimate used when nothing better is known) — the caller
//!   chooses and it is recorded in the model.

use super::damping::{Damping, DampingError, LinQuad};
use super::march::{hermite_extremum, march_roll, Stop};
use super::restoring::Restoring;
use crate::G_M_S2;
use nalgebra::Vector2;
use serde::Serialize;
use std::ops::ControlFlow;
use thiserror::Error;

#[derive(Debug, Clone, PartialEq, Error)]
pub enum RollError {
    #[error("{name} = {value} must be finite and positive")]
    NotPositive { name: &'static str, value: f64 },
    #[error("added-inertia fraction {0} must be finite and ≥ 0")]
    BadAddedFraction(f64),
    #[error(transparent)]
    Damping(#[from] DampingError),
}

fn positive(name: &'static str, value: f64) -> Result<f64, RollError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(RollError::NotPositive { name, value })
    }
}

/// How the total roll inertia was obtained.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub enum InertiaSource {
    NaturalPeriod {
        period_s: f64,
    },
    Gyradius {
        gyradius_m: f64,
        added_fraction: f64,
    },
}

/// The 1-DOF roll model.
#[derive(Debug, Clone)]
pub struct RollModel {
    pub displacement_t: f64,
    /// Total roll inertia I_xx + a44, kg·m².
    pub inertia_kgm2: f64,
    pub inertia_source: InertiaSource,
    pub restoring: Restoring,
    pub damping: Damping,
    /// `damping` reduced to b1, b2.
    pub lin_quad: LinQuad,
}

/// Output of [`RollModel::simulate`].
#[derive(Debug, Clone, Serialize)]
pub struct RollRun {
    /// Sampled every `record_every` steps (empty when 0).
    pub time_s: Vec<f64>,
    pub heel_deg: Vec<f64>,
    /// Largest heel and the time it occurs, refined between steps (cubic Hermite).
    pub max_heel_deg: f64,
    pub time_of_max_s: f64,
    pub min_heel_deg: f64,
    pub final_state: [f64; 2],
    pub stop: Option<Stop>,
    pub steps: usize,
}

impl RollModel {
    /// Inertia from the natural roll period: I = Δ g GM (T/2π)².
    pub fn from_natural_period(
        displacement_t: f64,
        period_s: f64,
        restoring: Restoring,
        damping: Damping,
    ) -> Result<Self, RollError> {
        let d = positive("displacement_t", displacement_t)?;
        let t = positive("natural roll period", period_s)?;
        let w = 2.0 * std::f64::consts::PI / t;
        let inertia = d * 1000.0 * G_M_S2 * restoring.gm_m / (w * w);
        Self::build(
            d,
            inertia,
            InertiaSource::NaturalPeriod { period_s: t },
            restoring,
            damping,
        )
    }

    /// Inertia from a dry roll gyradius plus added inertia: I = (1 + f) Δ k².
    pub fn from_gyradius(
        displacement_t: f64,
        gyradius_m: f64,
        added_fraction: f64,
        restoring: Restoring,
        damping: Damping,
    ) -> Result<Self, RollError> {
        let d = positive("displacement_t", displacement_t)?;
        let k = positive("roll gyradius", gyradius_m)?;
        if !(added_fraction.is_finite() && added_fraction >= 0.0) {
            return Err(RollError::BadAddedFraction(added_fraction));
        }
        let inertia = (1.0 + added_fraction) * d * 1000.0 * k * k;
        let src = InertiaSource::Gyradius {
            gyradius_m: k,
            added_fraction,
        };
        Self::build(d, inertia, src, restoring, damping)
    }

    fn build(
        d: f64,
        inertia: f64,
        src: InertiaSource,
        restoring: Restoring,
        damping: Damping,
    ) -> Result<Self, RollError> {
        let omega0 = (d * 1000.0 * G_M_S2 * restoring.gm_m / inertia).sqrt();
        let lin_quad = damping.resolve(inertia, omega0)?;
        Ok(Self {
            displacement_t: d,
            inertia_kgm2: inertia,
            inertia_source: src,
            restoring,
            damping,
            lin_quad,
        })
    }

    /// Weight Δ·g in newtons.
    pub fn weight_n(&self) -> f64 {
        self.displacement_t * 1000.0 * G_M_S2
    }

    /// Natural frequency ω0 = √(Δ g GM / I), rad/s.
    pub fn omega0(&self) -> f64 {
        (self.weight_n() * self.restoring.gm_m / self.inertia_kgm2).sqrt()
    }

    /// Equivalent linear damping ratio of the b1 part.
    pub fn zeta_linear(&self) -> f64 {
        self.lin_quad.b1 / (2.0 * self.inertia_kgm2 * self.omega0())
    }

    /// Right-hand side [φ̇, φ̈] for external moment `m_ext` (N·m); `None` when GZ is unknown.
    #[inline]
    pub fn rhs(&self, y: &Vector2<f64>, m_ext: f64) -> Option<Vector2<f64>> {
        let gz = self.restoring.lever_m(y[0]).ok()?;
        let acc = (m_ext - self.lin_quad.moment(y[1]) - self.weight_n() * gz) / self.inertia_kgm2;
        Some(Vector2::new(y[1], acc))
    }

    /// Integrates from `phi0_rad`, `phidot0` for `duration_s` with step `dt_s` under the
    /// external moment `m_ext(t)` (N·m), through [`march_roll`]: stops at capsize or when GZ
    /// becomes unknown.
    pub fn simulate<M>(
        &self,
        phi0_rad: f64,
        phidot0: f64,
        duration_s: f64,
        dt_s: f64,
        mut m_ext: M,
        record_every: usize,
    ) -> RollRun
    where
        M: FnMut(f64) -> f64,
    {
        let n = (duration_s / dt_s - 1e-9).ceil().max(0.0) as usize;
        let cap = n.checked_div(record_every).map_or(0, |q| q + 2);
        let mut run = RollRun {
            time_s: Vec::with_capacity(cap),
            heel_deg: Vec::with_capacity(cap),
            max_heel_deg: phi0_rad.to_degrees(),
            time_of_max_s: 0.0,
            min_heel_deg: phi0_rad.to_degrees(),
            final_state: [phi0_rad, phidot0],
            stop: None,
            steps: 0,
        };
        if record_every > 0 {
            run.time_s.push(0.0);
            run.heel_deg.push(phi0_rad.to_degrees());
        }
        let m = march_roll(
            |t, y| self.rhs(y, m_ext(t)),
            &self.restoring,
            0,
            Vector2::new(phi0_rad, phidot0),
            dt_s,
            n,
            |s| {
                let (y, y1, t1) = (s.before, s.after, s.end_s());
                // Extremum inside the step: φ̇ changes sign → refine on the cubic Hermite.
                if y[1] * y1[1] < 0.0 || y1[1] == 0.0 {
                    let (te, pe) = hermite_extremum(s.t_s, s.dt_s, y, y1);
                    note_extreme(&mut run, te, pe);
                }
                note_extreme(&mut run, t1, y1[0]);
                if !s.capsized && record_every > 0 && (s.index + 1) % record_every == 0 {
                    run.time_s.push(t1);
                    run.heel_deg.push(y1[0].to_degrees());
                }
                ControlFlow::Continue(())
            },
        );
        run.steps = m.steps;
        run.stop = m.stop;
        run.final_state = [m.state[0], m.state[1]];
        run
    }
}

fn note_extreme(run: &mut RollRun, t: f64, phi_rad: f64) {
    let d = phi_rad.to_degrees();
    if d > run.max_heel_deg {
        run.max_heel_deg = d;
        run.time_of_max_s = t;
    }
    if d < run.min_heel_deg {
        run.min_heel_deg = d;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    const DISPL_T: f64 = 10_000.0;
    const GM: f64 = 1.5;
    const PERIOD: f64 = 12.0;

    fn linear_model(damping: Damping) -> RollModel {
        let r = Restoring::from_closure(|x| GM * x, -90.0, 90.0, GM).unwrap();
        RollModel::from_natural_period(DISPL_T, PERIOD, r, damping).unwrap()
    }

    #[test]
    fn linear_free_decay_matches_analytic_solution() {
        let zeta = 0.05;
        let m = linear_model(Damping::LinearRatio { zeta });
        let w0 = 2.0 * PI / PERIOD;
        let wd = w0 * (1.0 - zeta * zeta).sqrt();
        let phi0 = 10f64.to_radians();
        let run = m.simulate(phi0, 0.0, 120.0, 0.05, |_| 0.0, 1);
        let mut worst = 0.0f64;
        for (t, h) in run.time_s.iter().zip(&run.heel_deg) {
            // φ = φ0 e^{−ζω0 t} (cos ωd t + ζω0/ωd sin ωd t) for φ(0) = φ0, φ̇(0) = 0.
            let exact =
                phi0 * (-zeta * w0 * t).exp() * ((wd * t).cos() + zeta * w0 / wd * (wd * t).sin());
            worst = worst.max((h.to_radians() - exact).abs());
        }
        assert!(worst < 1e-7 * phi0 * 100.0, "max error {worst} rad");
        assert!(run.stop.is_none());
    }

    /// Steady amplitude and phase lag of φ against M0 sin ωt, from the last 10 periods.
    fn forced_response(ratio: f64) -> (f64, f64) {
        let zeta = 0.1;
        let m = linear_model(Damping::LinearRatio { zeta });
        let w0 = m.omega0();
        let w = ratio * w0;
        let m0 = m.weight_n() * GM * 0.05; // static heel 0.05 rad
        let period = 2.0 * PI / w;
        let dt = period / 400.0;
        let n_per = 400usize;
        let total_periods = 80usize; // transient e^{−ζ ω0 t} decays by > e^{−40}
        let run = m.simulate(
            0.0,
            0.0,
            total_periods as f64 * period + 0.5 * dt,
            dt,
            |t| m0 * (w * t).sin(),
            1,
        );
        let start = (total_periods - 10) * n_per;
        // Fourier projection on sin and cos over 10 full periods (trapezoid on uniform samples).
        let (mut s, mut c) = (0.0, 0.0);
        for k in start..start + 10 * n_per {
            let t = run.time_s[k];
            let phi = run.heel_deg[k].to_radians();
            s += phi * (w * t).sin();
            c += phi * (w * t).cos();
        }
        let n = (10 * n_per) as f64;
        let (a, b) = (2.0 * s / n, 2.0 * c / n);
        // φ = A sin(ωt − ε) = A cos ε sin ωt − A sin ε cos ωt
        ((a * a + b * b).sqrt(), (-b).atan2(a))
    }

    #[test]
    fn forced_linear_response_matches_transfer_function() {
        let zeta = 0.1;
        for ratio in [0.8, 1.0, 1.25] {
            let (amp, lag) = forced_response(ratio);
            let static_heel = 0.05;
            let r2 = (1.0 - ratio * ratio).powi(2) + (2.0 * zeta * ratio).powi(2);
            let amp_exact = static_heel / r2.sqrt();
            let lag_exact = (2.0 * zeta * ratio).atan2(1.0 - ratio * ratio);
            assert!(
                (amp / amp_exact - 1.0).abs() < 0.005,
                "ratio {ratio}: {amp} vs {amp_exact}"
            );
            assert!(
                (lag / lag_exact - 1.0).abs() < 0.005,
                "ratio {ratio}: {lag} vs {lag_exact}"
            );
        }
    }

    fn undamped_energy_error(dt: f64) -> f64 {
        // Nonlinear restoring GZ = GM sin φ (pendulum-like), undamped, 40° release.
        let r = Restoring::from_closure(|x| GM * x.sin(), -170.0, 170.0, GM).unwrap();
        let m = RollModel::from_natural_period(DISPL_T, PERIOD, r, Damping::None).unwrap();
        let energy =
            |phi: f64, p: f64| 0.5 * m.inertia_kgm2 * p * p + m.weight_n() * GM * (1.0 - phi.cos());
        let phi0 = 40f64.to_radians();
        let run = m.simulate(phi0, 0.0, 300.0, dt, |_| 0.0, 0);
        let [phi, p] = run.final_state;
        (energy(phi, p) - energy(phi0, 0.0)).abs() / energy(phi0, 0.0)
    }

    #[test]
    fn undamped_energy_conserved_to_fourth_order() {
        let e1 = undamped_energy_error(0.1);
        let e2 = undamped_energy_error(0.05);
        assert!(e1 < 1e-5, "relative energy drift {e1}");
        let ratio = e1 / e2;
        // RK4's phase error is O(h⁴) but its amplitude (energy) error is one order higher:
        // on an oscillator |R(iν)|² = 1 − ν⁶/72 + …, ν = ωh, i.e. an energy loss per unit time
        // ∝ h⁵, so halving the step should divide the drift by ~2⁵ = 32 (at least the 16 of
        // the integrator's order). Measured: 7.1e-7 → 2.2e-8, ratio 32.2.
        assert!((ratio - 32.0).abs() < 4.0, "ratio {ratio}");
    }

    #[test]
    fn step_halving_shrinks_error_sixteenfold() {
        let zeta = 0.05;
        let m = linear_model(Damping::LinearRatio { zeta });
        let w0 = m.omega0();
        let wd = w0 * (1.0 - zeta * zeta).sqrt();
        let phi0 = 0.2;
        let exact = |t: f64| {
            phi0 * (-zeta * w0 * t).exp() * ((wd * t).cos() + zeta * w0 / wd * (wd * t).sin())
        };
        // Maximum error over the record at the common sample times (every 0.4 s).
        let err = |dt: f64| {
            let every = (0.4 / dt).round() as usize;
            let run = m.simulate(phi0, 0.0, 60.0, dt, |_| 0.0, every);
            run.time_s
                .iter()
                .zip(&run.heel_deg)
                .map(|(t, h)| (h.to_radians() - exact(*t)).abs())
                .fold(0.0, f64::max)
        };
        let ratio = err(0.2) / err(0.1);
        assert!((ratio - 16.0).abs() < 1.5, "ratio {ratio}");
    }

    #[test]
    fn capsize_and_out_of_range_are_reported() {
        // GZ = GM sin φ cos φ /… vanishes at 60°: released at 50° with a big push → capsize.
        let r = Restoring::from_closure(
            |x| GM * x.sin() * (1.0 - (x / 60f64.to_radians()).powi(2)),
            -80.0,
            80.0,
            GM,
        )
        .unwrap();
        let m = RollModel::from_natural_period(DISPL_T, PERIOD, r, Damping::None).unwrap();
        let run = m.simulate(0.0, 0.5, 60.0, 0.05, |_| 0.0, 0);
        match run.stop {
            Some(Stop::Capsize { time_s, heel_deg }) => {
                assert!(heel_deg > 60.0 && time_s > 0.0 && time_s < 60.0);
            }
            other => panic!("expected capsize, got {other:?}"),
        }
        // A curve that ends at 20° with GZ still positive: out of range, not capsize.
        let r = Restoring::from_closure(|x| GM * x, -20.0, 20.0, GM).unwrap();
        let m = RollModel::from_natural_period(DISPL_T, PERIOD, r, Damping::None).unwrap();
        let run = m.simulate(30f64.to_radians(), 0.0, 10.0, 0.05, |_| 0.0, 0);
        assert!(
            matches!(run.stop, Some(Stop::OutOfRange { .. })),
            "{:?}",
            run.stop
        );
    }

    #[test]
    fn inertia_from_gyradius_and_added_fraction() {
        let r = Restoring::from_closure(|x| GM * x, -90.0, 90.0, GM).unwrap();
        let m = RollModel::from_gyradius(DISPL_T, 8.0, 0.2, r, Damping::None).unwrap();
        assert!((m.inertia_kgm2 - 1.2 * DISPL_T * 1000.0 * 64.0).abs() < 1e-3);
        let t = 2.0 * PI / m.omega0();
        // T = 2π k √(1.2) / √(g GM)
        assert!((t - 2.0 * PI * 8.0 * 1.2f64.sqrt() / (G_M_S2 * GM).sqrt()).abs() < 1e-9);
    }

    #[test]
    fn one_hour_timing() {
        // Timing print only (no assertion on time): GZ from a computed-style curve (91 points).
        let heel: Vec<f64> = (0..=90).map(|i| i as f64).collect();
        let gz: Vec<f64> = heel
            .iter()
            .map(|h| GM * (2.0 * h.to_radians()).sin() / 2.0)
            .collect();
        let c = crate::hydrostatics::GzCurve::from_samples(heel, gz, GM, 5.0, DISPL_T).unwrap();
        let r = Restoring::from_curve(&c).unwrap();
        let m = RollModel::from_natural_period(
            DISPL_T,
            PERIOD,
            r,
            Damping::LinearQuadratic { b1: 1e7, b2: 1e8 },
        )
        .unwrap();
        let t0 = std::time::Instant::now();
        let run = m.simulate(0.1, 0.0, 3600.0, 0.05, |t| 1e6 * (0.5 * t).sin(), 0);
        let el = t0.elapsed();
        eprintln!(
            "1-DOF with GzCurve, 1 h at dt 0.05 s ({} steps): {:?}",
            run.steps, el
        );
        assert_eq!(run.steps, 72000);
        assert!(run.stop.is_none());
    }
}
