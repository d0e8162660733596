//! The one time march of the roll models, with the capsize stop: fixed-step classical RK4
//! ([`rk4_step`]) from t = 0, stopped when the heel passes a vanishing angle of the restoring
//! (capsize) or when GZ is asked for beyond the computed curve (not evaluated further). The
//! 1-DOF roll model, the sway–roll model and the beam-sea response all march through it; what
//! each records of a step is its observer's business.

use super::integrate::rk4_step;
use super::restoring::Restoring;
use nalgebra::{SVector, Vector2};
use serde::Serialize;
use std::cell::Cell;
use std::ops::ControlFlow;

/// Why a run stopped early.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, schemars::JsonSchema)]
pub enum Stop {
    /// Heel beyond the vanishing angle: capsize.
    Capsize { time_s: f64, heel_deg: f64 },
    /// GZ unknown (beyond the computed curve) before any vanishing angle: not evaluated.
    OutOfRange { time_s: f64, heel_deg: f64 },
}

/// One completed step, as an observer sees it.
#[derive(Debug, Clone, Copy)]
pub struct Step<'a, const N: usize> {
    /// Index of the step (0 for the first).
    pub index: usize,
    /// Time at the start of the step, `index · dt`, s.
    pub t_s: f64,
    pub dt_s: f64,
    pub before: &'a SVector<f64, N>,
    pub after: &'a SVector<f64, N>,
    /// The heel at the end of the step lies beyond a vanishing angle: the march stops after
    /// this step with [`Stop::Capsize`].
    pub capsized: bool,
}

impl<const N: usize> Step<'_, N> {
    /// Time at the end of the step, s.
    pub fn end_s(&self) -> f64 {
        self.t_s + self.dt_s
    }
}

/// How a march ended.
#[derive(Debug, Clone, Copy)]
pub struct Marched<const N: usize> {
    /// The state after the last step taken.
    pub state: SVector<f64, N>,
    /// Steps taken.
    pub steps: usize,
    /// Capsize or GZ unknown; `None` when it ran all its steps or the observer stopped it.
    pub stop: Option<Stop>,
}

/// Marches `y' = rhs(t, y)` from `y0` at t = 0 for at most `steps` steps of `dt_s`.
///
/// `rhs` returns `None` where the model is unknown (GZ beyond the computed curve). The heel
/// is component `heel` of the state, in radians. After each step:
/// * when `rhs` was unknown at any stage of it, or the heel is not finite, the march stops
///   with [`Stop::Capsize`] if the heel reached lies beyond a vanishing angle of `restoring`,
///   else [`Stop::OutOfRange`] (the heel reached is that of the step taken with the unknown
///   stages at zero, or the last finite one);
/// * otherwise `observe` sees the step; the march stops with [`Stop::Capsize`] when the heel
///   lies beyond a vanishing angle, or when `observe` breaks.
pub fn march_roll<const N: usize, F, O>(
    mut rhs: F,
    restoring: &Restoring,
    heel: usize,
    y0: SVector<f64, N>,
    dt_s: f64,
    steps: usize,
    mut observe: O,
) -> Marched<N>
where
    F: FnMut(f64, &SVector<f64, N>) -> Option<SVector<f64, N>>,
    O: FnMut(&Step<N>) -> ControlFlow<()>,
{
    let unknown = Cell::new(false);
    let mut f = |t: f64, y: &SVector<f64, N>| match rhs(t, y) {
        Some(d) => d,
        None => {
            unknown.set(true);
            SVector::zeros()
        }
    };
    let mut y = y0;
    for i in 0..steps {
        let t = i as f64 * dt_s;
        let y1 = rk4_step(&mut f, t, &y, dt_s);
        let t1 = t + dt_s;
        if unknown.get() || !y1[heel].is_finite() {
            let h = if y1[heel].is_finite() {
                y1[heel]
            } else {
                y[heel]
            };
            let (time_s, heel_deg) = (t1, h.to_degrees());
            return Marched {
                state: y1,
                steps: i + 1,
                stop: Some(if restoring.beyond_vanishing(h) {
                    Stop::Capsize { time_s, heel_deg }
                } else {
                    Stop::OutOfRange { time_s, heel_deg }
                }),
            };
        }
        let capsized = restoring.beyond_vanishing(y1[heel]);
        let flow = observe(&Step {
            index: i,
            t_s: t,
            dt_s,
            before: &y,
            after: &y1,
            capsized,
        });
        y = y1;
        if capsized {
            return Marched {
                state: y,
                steps: i + 1,
                stop: Some(Stop::Capsize {
                    time_s: t1,
                    heel_deg: y[heel].to_degrees(),
                }),
            };
        }
        if flow.is_break() {
            return Marched {
                state: y,
                steps: i + 1,
                stop: None,
            };
        }
    }
    Marched {
        state: y,
        steps,
        stop: None,
    }
}

/// Extremum of φ on [t0, t0+h] from the cubic Hermite through (φ, φ̇) at both step ends,
/// located where the Hermite derivative (a quadratic) vanishes.
pub(crate) fn hermite_extremum(
    t0: f64,
    h: f64,
    y0: &Vector2<f64>,
    y1: &Vector2<f64>,
) -> (f64, f64) {
    let (p0, p1, m0, m1) = (y0[0], y1[0], y0[1] * h, y1[1] * h);
    // p(s) = a s³ + b s² + c s + d
    let a = 2.0 * p0 - 2.0 * p1 + m0 + m1;
    let b = -3.0 * p0 + 3.0 * p1 - 2.0 * m0 - m1;
    let c = m0;
    let eval = |s: f64| ((a * s + b) * s + c) * s + p0;
    // p'(s) = 3a s² + 2b s + c
    let (qa, qb, qc) = (3.0 * a, 2.0 * b, c);
    let mut best = None;
    let mut consider = |s: f64| {
        if (0.0..=1.0).contains(&s) {
            best = Some(s);
        }
    };
    if qa.abs() < 1e-14 * (qb.abs() + qc.abs()) {
        if qb != 0.0 {
            consider(-qc / qb);
        }
    } else {
        let disc = qb * qb - 4.0 * qa * qc;
        if disc >= 0.0 {
            let sq = disc.sqrt();
            let q = -0.5 * (qb + sq.copysign(qb));
            consider(q / qa);
            if q != 0.0 {
                consider(qc / q);
            }
        }
    }
    let s = best.unwrap_or(if p1.abs() > p0.abs() { 1.0 } else { 0.0 });
    (t0 + s * h, eval(s))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// GZ = φ(1 − φ) for φ ≥ 0 (vanishing at 1 rad), GZ = φ below, known on [−0.5, 1.5] rad.
    fn restoring() -> Restoring {
        Restoring::from_closure(
            |x: f64| if x >= 0.0 { x * (1.0 - x) } else { x },
            -0.5f64.to_degrees(),
            1.5f64.to_degrees(),
            1.0,
        )
        .unwrap()
    }

    /// Undriven φ'' = −GZ(φ) from φ = 0 with φ̇0 large enough to pass 1 rad: capsize, at the
    /// first step whose end lies beyond 1 rad; the observer saw every step up to it.
    #[test]
    fn passing_the_vanishing_angle_stops_with_capsize() {
        let r = restoring();
        let (mut seen, mut capsized_at) = (0, None);
        let m = march_roll(
            |_t, y: &Vector2<f64>| r.lever_m(y[0]).ok().map(|g| Vector2::new(y[1], -g)),
            &r,
            0,
            Vector2::new(0.0, 2.0),
            0.01,
            10_000,
            |s| {
                seen += 1;
                if s.capsized {
                    capsized_at.get_or_insert(s.index);
                }
                ControlFlow::Continue(())
            },
        );
        let Some(Stop::Capsize { time_s, heel_deg }) = m.stop else {
            panic!("{:?}", m.stop)
        };
        assert!(
            heel_deg.to_radians() > 1.0 && heel_deg.to_radians() < 1.03,
            "{heel_deg}"
        );
        assert_eq!(m.steps, seen);
        assert_eq!(
            capsized_at,
            Some(seen - 1),
            "only the last step seen is capsized"
        );
        assert!((time_s - 0.01 * m.steps as f64).abs() < 1e-12);
    }

    /// Rolling to the negative side past the curve's end (−0.5 rad, no vanishing angle there):
    /// GZ unknown, the march stops with `OutOfRange` before the observer sees the step.
    #[test]
    fn leaving_the_curve_stops_without_a_capsize() {
        let r = restoring();
        let mut last_seen = 0.0;
        let m = march_roll(
            |_t, y: &Vector2<f64>| r.lever_m(y[0]).ok().map(|g| Vector2::new(y[1], -g)),
            &r,
            0,
            Vector2::new(0.0, -1.0),
            0.01,
            10_000,
            |s| {
                last_seen = s.after[0];
                ControlFlow::Continue(())
            },
        );
        assert!(
            matches!(m.stop, Some(Stop::OutOfRange { .. })),
            "{:?}",
            m.stop
        );
        assert!(last_seen >= -0.5, "{last_seen}");
    }

    /// The observer may stop the march; a march that runs out of steps has no stop.
    #[test]
    fn the_observer_can_stop_it() {
        let r = restoring();
        let rhs = |_t, y: &Vector2<f64>| Some(Vector2::new(y[1], -y[0]));
        let m = march_roll(rhs, &r, 0, Vector2::new(0.1, 0.0), 0.01, 100, |s| {
            if s.index == 9 {
                ControlFlow::Break(())
            } else {
                ControlFlow::Continue(())
            }
        });
        assert_eq!((m.steps, m.stop), (10, None));
        let m = march_roll(rhs, &r, 0, Vector2::new(0.1, 0.0), 0.01, 100, |_| {
            ControlFlow::Continue(())
        });
        assert_eq!((m.steps, m.stop), (100, None));
        // the harmonic oscillator stays on cos t
        assert!((m.state[0] - 0.1 * 1.0f64.cos()).abs() < 1e-9);
    }
}
