//! Roll in regular beam seas and the roll-back angle of MSC.1/Circ.1200 §4
//! (with MSC.1/Circ.1227): the simulated resonant response, φ1 = 0.7·φ1r, the three-step
//! estimate with Bertin's N, and the Table 4.5.1 steepness.
//!
//! Excitation: M(t) = Δ g GM · r · Θ(t), Θ(t) = π s sin ωt (wave slope amplitude k·A =
//! π H/λ = π s), raised with the sin² ramp [10.7] over T_f = 5·T_φ. Each frequency is run until
//! the roll amplitude of successive excitation periods changes by less than 1e-5 over 10
//! periods (at most 4000 periods); the amplitude is half the range of the last period.

use super::{positive, ScenarioError};
use crate::dynamics::damping::BertinPoint;
use crate::dynamics::march::{hermite_extremum, march_roll, Stop};
use crate::dynamics::roll::RollModel;
use crate::dynamics::waves::ramp;
use crate::numeric::LinearTable;
use nalgebra::Vector2;
use serde::Serialize;
use std::f64::consts::PI;
use std::ops::ControlFlow;

#[derive(Debug, Clone, Copy, PartialEq, Serialize, schemars::JsonSchema)]
pub struct ResponsePoint {
    pub omega_ratio: f64,
    /// Half the range of the last excitation period; `None` when the run stopped (`stop`).
    pub amplitude_deg: Option<f64>,
    /// The steady state was reached (see module doc).
    pub converged: bool,
    /// Capsize, or GZ unknown beyond the computed curve, during the run.
    pub stop: Option<Stop>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BeamSeaResult {
    pub steepness: f64,
    pub r: f64,
    pub response: Vec<ResponsePoint>,
    /// `None` when every frequency stopped (capsize or GZ range left).
    pub peak: Option<BeamSeaPeak>,
}

/// Peak of the response curve, refined by golden-section search between the neighbours of
/// the largest computed point (not refined when that point is at an end of the list).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BeamSeaPeak {
    pub amplitude_deg: f64,
    pub omega_ratio: f64,
    pub refined: bool,
    /// φ1 = 0.7·φ1r (Circ.1200 4.1.1).
    pub rollback_deg: f64,
}

/// Steady amplitude at ω = ratio·ω0.
fn steady_amplitude(model: &RollModel, moment_amp: f64, ratio: f64) -> ResponsePoint {
    const PER_PERIOD: usize = 160;
    const MAX_PERIODS: usize = 4000;
    let w0 = model.omega0();
    let w = ratio * w0;
    let t_exc = 2.0 * PI / w;
    let dt = t_exc / PER_PERIOD as f64;
    let t_f = 5.0 * 2.0 * PI / w0;
    let ramp_periods = (t_f / t_exc).ceil() as usize;
    let mut history = [f64::NAN; 11];
    let mut last = f64::NAN;
    let (mut hi, mut lo) = (f64::NEG_INFINITY, f64::INFINITY);
    let mut converged = false;
    let m = march_roll(
        |t, y| model.rhs(y, moment_amp * ramp(t, t_f) * (w * t).sin()),
        &model.restoring,
        0,
        Vector2::new(0.0, 0.0),
        dt,
        MAX_PERIODS * PER_PERIOD,
        |s| {
            let (y, y1) = (s.before, s.after);
            if y[1] * y1[1] < 0.0 {
                let (_, e) = hermite_extremum(s.t_s, s.dt_s, y, y1);
                hi = hi.max(e);
                lo = lo.min(e);
            }
            hi = hi.max(y1[0]);
            lo = lo.min(y1[0]);
            if (s.index + 1) % PER_PERIOD != 0 {
                return ControlFlow::Continue(());
            }
            // the end of excitation period p
            let p = s.index / PER_PERIOD;
            last = 0.5 * (hi - lo);
            (hi, lo) = (f64::NEG_INFINITY, f64::INFINITY);
            history.rotate_left(1);
            history[10] = last;
            converged =
                p > ramp_periods + 10 && ((history[10] - history[0]) / history[10]).abs() < 1e-5;
            if converged {
                ControlFlow::Break(())
            } else {
                ControlFlow::Continue(())
            }
        },
    );
    match m.stop {
        Some(stop) => ResponsePoint {
            omega_ratio: ratio,
            amplitude_deg: None,
            converged: false,
            stop: Some(stop),
        },
        None => ResponsePoint {
            omega_ratio: ratio,
            amplitude_deg: Some(last.to_degrees()).filter(|a| converged || a.is_finite()),
            converged,
            stop: None,
        },
    }
}

/// Response curve in regular beam waves of steepness `steepness` (H/λ) with effective wave
/// slope coefficient `r`, at the given ω/ω0.
pub fn beam_sea_response(
    model: &RollModel,
    steepness: f64,
    r: f64,
    omega_ratios: &[f64],
) -> Result<BeamSeaResult, ScenarioError> {
    positive("steepness", steepness)?;
    positive("r", r)?;
    if omega_ratios.is_empty() {
        return Err(ScenarioError::NoFrequencies);
    }
    for &q in omega_ratios {
        positive("omega ratio", q)?;
    }
    let m_amp = model.weight_n() * model.restoring.gm_m * r * PI * steepness;
    let response: Vec<ResponsePoint> = omega_ratios
        .iter()
        .map(|&q| steady_amplitude(model, m_amp, q))
        .collect();
    let Some((imax, best_deg, best_ratio)) = response
        .iter()
        .enumerate()
        .filter_map(|(i, p)| p.amplitude_deg.map(|a| (i, a, p.omega_ratio)))
        .max_by(|a, b| a.1.total_cmp(&b.1))
    else {
        return Ok(BeamSeaResult {
            steepness,
            r,
            response,
            peak: None,
        });
    };
    let (mut peak, mut peak_ratio, mut refined) = (best_deg, best_ratio, false);
    // Golden-section refinement on the bracket given by the neighbours (list assumed sorted).
    if imax > 0 && imax + 1 < response.len() {
        let (mut a, mut b) = (
            response[imax - 1].omega_ratio,
            response[imax + 1].omega_ratio,
        );
        let g = 0.5 * (5f64.sqrt() - 1.0);
        let amp = |q: f64| {
            steady_amplitude(model, m_amp, q)
                .amplitude_deg
                .unwrap_or(f64::NEG_INFINITY)
        };
        let (mut c, mut d) = (b - g * (b - a), a + g * (b - a));
        let (mut fc, mut fd) = (amp(c), amp(d));
        for _ in 0..14 {
            if fc > fd {
                b = d;
                d = c;
                fd = fc;
                c = b - g * (b - a);
                fc = amp(c);
            } else {
                a = c;
                c = d;
                fc = fd;
                d = a + g * (b - a);
                fd = amp(d);
            }
        }
        let (q, v) = if fc > fd { (c, fc) } else { (d, fd) };
        if v > peak {
            peak = v;
            peak_ratio = q;
        }
        refined = true;
    }
    Ok(BeamSeaResult {
        steepness,
        r,
        response,
        peak: Some(BeamSeaPeak {
            amplitude_deg: peak,
            omega_ratio: peak_ratio,
            refined,
            rollback_deg: 0.7 * peak,
        }),
    })
}

/// MSC.1/Circ.1200 Table 4.5.1: wave steepness s against the full-scale natural roll period
/// (linear between rows; 0.100 below 6 s and 0.020 above 30 s, as the table states).
pub fn circ1200_steepness(t_phi_s: f64) -> f64 {
    const T: [f64; 13] = [
        6.0, 7.0, 8.0, 12.0, 14.0, 16.0, 18.0, 20.0, 22.0, 24.0, 26.0, 28.0, 30.0,
    ];
    const S: [f64; 13] = [
        0.100, 0.098, 0.093, 0.065, 0.053, 0.044, 0.038, 0.032, 0.028, 0.025, 0.023, 0.021, 0.020,
    ];
    let table = LinearTable::new(T.to_vec(), S.to_vec()).expect("static table is valid");
    table.lookup(t_phi_s).value
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ThreeStepResult {
    pub phi1r_deg: f64,
    /// φ1 = 0.7 φ1r.
    pub phi1_deg: f64,
    /// N at φ1r, 1/deg.
    pub n_per_deg: f64,
    /// Θ = 180·s, deg.
    pub theta_deg: f64,
    pub iterations: usize,
    /// φ1r lies outside the N table: N was taken from the end row (the table's amplitude
    /// range should be extended by further decay tests).
    pub n_clamped: bool,
}

/// Circ.1200 §4.6 three-step estimate (formula reconstructed from the energy balance of Bertin's
/// decrement, not checked against the Circular's text): φ1r = √(π r Θ / (2 N(φ1r))), Θ = 180 s
/// (deg), N(φ) linear in the table, by fixed-point iteration (N depends on the amplitude).
pub fn three_step_rollback(
    r: f64,
    steepness: f64,
    table: &[BertinPoint],
) -> Result<ThreeStepResult, ScenarioError> {
    positive("r", r)?;
    positive("steepness", steepness)?;
    let t = LinearTable::new(
        table.iter().map(|p| p.amplitude_deg).collect(),
        table.iter().map(|p| p.n_per_deg).collect(),
    )?;
    for p in table {
        positive("Bertin N", p.n_per_deg)?;
    }
    let theta = 180.0 * steepness;
    let mut phi = (PI * r * theta / (2.0 * t.lookup(table[0].amplitude_deg).value)).sqrt();
    for it in 1..=200 {
        let n = t.lookup(phi).value;
        let next = (PI * r * theta / (2.0 * n)).sqrt();
        if (next - phi).abs() < 1e-10 {
            let l = t.lookup(next);
            return Ok(ThreeStepResult {
                phi1r_deg: next,
                phi1_deg: 0.7 * next,
                n_per_deg: l.value,
                theta_deg: theta,
                iterations: it,
                n_clamped: l.clamped,
            });
        }
        phi = next;
    }
    Err(ScenarioError::Other(format!(
        "three-step roll-back iteration did not converge (last φ1r {phi}°)"
    )))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::damping::Damping;
    use crate::dynamics::restoring::Restoring;

    fn linear_model(damping: Damping) -> RollModel {
        let gm = 2.0;
        let r = Restoring::from_closure(move |x| gm * x, -90.0, 90.0, gm).unwrap();
        RollModel::from_natural_period(15_000.0, 12.0, r, damping).unwrap()
    }

    #[test]
    fn linear_resonance_peak_matches_transfer_function() {
        let zeta = 0.05;
        let m = linear_model(Damping::LinearRatio { zeta });
        let (s, r) = (0.05, 0.8);
        let ratios = [0.8, 0.9, 0.95, 0.975, 1.0, 1.05, 1.2];
        let res = beam_sea_response(&m, s, r, &ratios).unwrap();
        let static_deg = (r * PI * s).to_degrees();
        for p in &res.response {
            let q = p.omega_ratio;
            let exact = static_deg / ((1.0 - q * q).powi(2) + (2.0 * zeta * q).powi(2)).sqrt();
            assert!(p.converged);
            let a = p.amplitude_deg.unwrap();
            assert!((a / exact - 1.0).abs() < 0.002, "{q}: {a} vs {exact}");
        }
        // Peak of |H|: 1/(2ζ√(1 − ζ²)) at ω/ω0 = √(1 − 2ζ²).
        let peak = static_deg / (2.0 * zeta * (1.0 - zeta * zeta).sqrt());
        let p = res.peak.unwrap();
        assert!(p.refined);
        assert!(
            (p.amplitude_deg / peak - 1.0).abs() < 0.002,
            "{} vs {peak}",
            p.amplitude_deg
        );
        assert!((p.omega_ratio - (1.0 - 2.0 * zeta * zeta).sqrt()).abs() < 0.01);
        assert!((p.rollback_deg - 0.7 * p.amplitude_deg).abs() < 1e-12);
    }

    #[test]
    fn bertin_damped_resonance_matches_three_step_formula() {
        // Pure quadratic (single-row Bertin) damping and linear GZ. Harmonic balance with the
        // equivalent linear damping (8/(3π)) b2 ω φa gives at ω = ω0 exactly the three-step
        // φ1r² = π r Θ / (2N); off resonance A = F/√((ω0² − ω²)² + ((8/(3π)) (b2/I) ω² A)²),
        // whose maximum lies slightly below ω0 (the damping moment grows with ω²).
        let n = 0.012;
        let table = vec![BertinPoint {
            amplitude_deg: 15.0,
            n_per_deg: n,
        }];
        let m = linear_model(Damping::Bertin {
            table: table.clone(),
        });
        let (s, r) = (0.04, 0.75);
        let three = three_step_rollback(r, s, &table).unwrap();
        let sim = beam_sea_response(&m, s, r, &[0.95, 1.0, 1.05]).unwrap();
        let at_resonance = sim.response[1].amplitude_deg.unwrap();
        let sim_peak = sim.peak.unwrap();
        // Harmonic-balance peak by scanning ω (fixed-point iteration for A at each ω).
        let w0 = m.omega0();
        let b2 = 0.75 * n.to_degrees();
        let f = w0 * w0 * r * PI * s;
        let mut hb_peak: f64 = 0.0;
        for i in 0..=2000 {
            let w = w0 * (0.9 + 0.2 * i as f64 / 2000.0);
            let mut a = 0.3;
            for _ in 0..200 {
                a = f
                    / ((w0 * w0 - w * w).powi(2) + (8.0 / (3.0 * PI) * b2 * w * w * a).powi(2))
                        .sqrt();
            }
            hb_peak = hb_peak.max(a.to_degrees());
        }
        eprintln!(
            "three-step {:.3}°, simulated at ω0 {:.3}°; harmonic-balance peak {:.3}°, simulated peak {:.3}° at ω/ω0 {:.4}",
            three.phi1r_deg, at_resonance, hb_peak, sim_peak.amplitude_deg, sim_peak.omega_ratio
        );
        assert!((at_resonance / three.phi1r_deg - 1.0).abs() < 0.005);
        assert!((sim_peak.amplitude_deg / hb_peak - 1.0).abs() < 0.005);
    }

    #[test]
    fn three_step_on_the_circ1227_example() {
        // MSC.1/Circ.1227 example: N table, s = 0.0383, r ≈ 0.73 → φ1r ≈ 27.6° was
        // measured. With N clamped at its 25° value 0.0106: √(π·0.73·6.894/(2·0.0106)) = 27.31°.
        let table = crate::dynamics::damping::tests::circ1227_bertin_table();
        let t = three_step_rollback(0.73, 0.0383, &table).unwrap();
        assert!((t.phi1r_deg - 27.31).abs() < 0.01, "{}", t.phi1r_deg);
        assert!(t.n_clamped);
        assert!((t.phi1_deg - 0.7 * t.phi1r_deg).abs() < 1e-12);
    }

    #[test]
    fn circ1200_table() {
        assert_eq!(circ1200_steepness(5.0), 0.100);
        assert_eq!(circ1200_steepness(20.0), 0.032);
        assert!((circ1200_steepness(10.0) - 0.079).abs() < 1e-12);
        assert_eq!(circ1200_steepness(35.0), 0.020);
    }
}
