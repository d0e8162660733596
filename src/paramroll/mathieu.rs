//! Linear damped Mathieu equation φ̈ + 2ζω_φ φ̇ + ω_φ²(1 + h cos ω_e t) φ = 0:
//! Floquet stability from the monodromy matrix over one period 2π/ω_e (RK4), and the
//! Ince–Strutt chart in ship coordinates (x = ω_e/ω_φ, y = h = ΔGM/GM), where a ship's
//! operating point is (encounter/roll frequency, GM variation ratio). The principal region
//! sits at ω_e/ω_φ ≈ 2.
//!
//! Time is scaled so that ω_φ = 1: stability depends only on (ζ, ω_e/ω_φ, h).

use crate::dynamics::integrate::rk4_step;
use nalgebra::Vector4;
#[cfg(test)]
use nalgebra::{SVector, Vector2};
use serde::Serialize;
use std::f64::consts::PI;
use thiserror::Error;

/// RK4 steps per period of the faster of roll and excitation, enough for a 1e-8 multiplier.
pub const DEFAULT_STEPS_PER_SHORTEST_PERIOD: usize = 400;

#[derive(Debug, Error, PartialEq)]
pub enum MathieuError {
    #[error("{name} = {value} is not valid: {reason}")]
    BadInput {
        name: &'static str,
        value: f64,
        reason: &'static str,
    },
}

fn check(
    name: &'static str,
    value: f64,
    ok: bool,
    reason: &'static str,
) -> Result<(), MathieuError> {
    if value.is_finite() && ok {
        Ok(())
    } else {
        Err(MathieuError::BadInput {
            name,
            value,
            reason,
        })
    }
}

#[cfg(test)]
/// Standard-form coordinates (τ = ω_e t): δ = (ω_φ/ω_e)², ε = h·δ.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StandardCoordinates {
    pub delta: f64,
    pub epsilon: f64,
}

#[cfg(test)]
/// Converts a chart point (ω_e/ω_φ, h) to (δ, ε).
pub fn standard_coordinates(frequency_ratio: f64, h: f64) -> StandardCoordinates {
    let delta = 1.0 / (frequency_ratio * frequency_ratio);
    StandardCoordinates {
        delta,
        epsilon: h * delta,
    }
}

/// Parameters of one Mathieu oscillator, scaled to ω_φ = 1.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MathieuPoint {
    pub zeta: f64,
    /// ω_e/ω_φ.
    pub frequency_ratio: f64,
    /// ΔGM/GM.
    pub h: f64,
}

/// Floquet multipliers of one period and the resulting stability.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Floquet {
    pub point: MathieuPoint,
    pub trace: f64,
    /// det M = exp(−2ζ ω_φ T_e) (Liouville); reported as computed.
    pub determinant: f64,
    pub spectral_radius: f64,
    /// |tr M| − (1 + det M): > 0 exactly when a real multiplier lies outside the unit circle.
    pub instability_margin: f64,
    pub unstable: bool,
}

fn rhs(p: &MathieuPoint) -> impl FnMut(f64, &Vector4<f64>) -> Vector4<f64> + '_ {
    move |t, y| {
        let k = 1.0 + p.h * (p.frequency_ratio * t).cos();
        Vector4::new(
            y[1],
            -2.0 * p.zeta * y[1] - k * y[0],
            y[3],
            -2.0 * p.zeta * y[3] - k * y[2],
        )
    }
}

/// Floquet analysis with `steps_per_shortest_period` RK4 steps per min(2π, 2π/ratio).
pub fn floquet(
    p: &MathieuPoint,
    steps_per_shortest_period: usize,
) -> Result<Floquet, MathieuError> {
    check("zeta", p.zeta, p.zeta >= 0.0, "must be ≥ 0")?;
    check(
        "frequency_ratio",
        p.frequency_ratio,
        p.frequency_ratio > 0.0,
        "must be > 0",
    )?;
    check("h", p.h, true, "must be finite")?;
    let period = 2.0 * PI / p.frequency_ratio;
    let shortest = period.min(2.0 * PI);
    let steps = ((period / shortest) * steps_per_shortest_period.max(16) as f64).ceil() as usize;
    let dt = period / steps as f64;
    let mut y = Vector4::new(1.0, 0.0, 0.0, 1.0);
    let mut f = rhs(p);
    for i in 0..steps {
        y = rk4_step(&mut f, i as f64 * dt, &y, dt);
    }
    // columns: solution from (1,0) and from (0,1)
    let (a, b, c, d) = (y[0], y[2], y[1], y[3]);
    let trace = a + d;
    let det = a * d - b * c;
    let disc = trace * trace - 4.0 * det;
    let spectral_radius = if disc >= 0.0 {
        (trace.abs() + disc.sqrt()) / 2.0
    } else {
        det.abs().sqrt()
    };
    let margin = trace.abs() - (1.0 + det);
    Ok(Floquet {
        point: *p,
        trace,
        determinant: det,
        spectral_radius,
        instability_margin: margin,
        unstable: margin > 0.0,
    })
}

#[cfg(test)]
/// Roll history of the linear Mathieu equation in physical time.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MathieuHistory {
    pub time_s: Vec<f64>,
    pub roll_rad: Vec<f64>,
}

#[cfg(test)]
/// Time-domain RK4 run of φ̈ + 2ζω_φφ̇ + ω_φ²(1 + h cos ω_e t)φ = 0 from (φ0, 0).
pub fn simulate(
    zeta: f64,
    omega_phi: f64,
    h: f64,
    omega_e: f64,
    phi0_rad: f64,
    duration_s: f64,
    dt_s: f64,
) -> Result<MathieuHistory, MathieuError> {
    check("omega_phi", omega_phi, omega_phi > 0.0, "must be > 0")?;
    check("dt_s", dt_s, dt_s > 0.0, "must be > 0")?;
    check("duration_s", duration_s, duration_s > 0.0, "must be > 0")?;
    let n = (duration_s / dt_s).ceil() as usize;
    let w2 = omega_phi * omega_phi;
    let mut f = |t: f64, y: &Vector2<f64>| {
        Vector2::new(
            y[1],
            -2.0 * zeta * omega_phi * y[1] - w2 * (1.0 + h * (omega_e * t).cos()) * y[0],
        )
    };
    let mut y: SVector<f64, 2> = Vector2::new(phi0_rad, 0.0);
    let mut out = MathieuHistory {
        time_s: Vec::with_capacity(n + 1),
        roll_rad: Vec::with_capacity(n + 1),
    };
    out.time_s.push(0.0);
    out.roll_rad.push(phi0_rad);
    for i in 0..n {
        let t = i as f64 * dt_s;
        y = rk4_step(&mut f, t, &y, dt_s);
        out.time_s.push(t + dt_s);
        out.roll_rad.push(y[0]);
    }
    Ok(out)
}

/// Lowest h in (0, h_max] at which the point is unstable, by a scan of `scan_steps` followed
/// by bisection to `tol`; `None` if stable over the whole range.
pub fn instability_threshold_h(
    zeta: f64,
    frequency_ratio: f64,
    h_max: f64,
    scan_steps: usize,
    tol: f64,
) -> Result<Option<f64>, MathieuError> {
    check("h_max", h_max, h_max > 0.0, "must be > 0")?;
    let steps = DEFAULT_STEPS_PER_SHORTEST_PERIOD;
    let unstable = |h: f64| -> Result<bool, MathieuError> {
        Ok(floquet(
            &MathieuPoint {
                zeta,
                frequency_ratio,
                h,
            },
            steps,
        )?
        .unstable)
    };
    let n = scan_steps.max(1);
    let mut lo = 0.0;
    for k in 1..=n {
        let hi = h_max * k as f64 / n as f64;
        if unstable(hi)? {
            let mut hi = hi;
            while hi - lo > tol {
                let mid = 0.5 * (lo + hi);
                if unstable(mid)? {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            return Ok(Some(0.5 * (lo + hi)));
        }
        lo = hi;
    }
    Ok(None)
}

#[cfg(test)]
/// Edges of the principal instability region at fixed h, in ω_e/ω_φ.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TongueEdges {
    pub h: f64,
    pub lower_ratio: f64,
    pub upper_ratio: f64,
}

#[cfg(test)]
/// Principal-region edges at fixed h by bisection in ω_e/ω_φ on each side of 2; `None` if the
/// point ω_e = 2ω_φ itself is stable (h below the damping threshold).
pub fn first_region_edges(
    zeta: f64,
    h: f64,
    tol: f64,
) -> Result<Option<TongueEdges>, MathieuError> {
    check(
        "h",
        h,
        h > 0.0 && h < 0.45,
        "must lie in (0, 0.45) so that the search interval 2(1 ± h) avoids the second region",
    )?;
    let steps = DEFAULT_STEPS_PER_SHORTEST_PERIOD;
    let unstable = |r: f64| -> Result<bool, MathieuError> {
        Ok(floquet(
            &MathieuPoint {
                zeta,
                frequency_ratio: r,
                h,
            },
            steps,
        )?
        .unstable)
    };
    if !unstable(2.0)? {
        return Ok(None);
    }
    // the undamped tongue lies within 2·√(1 ± h/2) ⊂ 2(1 ± h)
    let bisect = |mut stable: f64, mut unst: f64| -> Result<f64, MathieuError> {
        if unstable(stable)? {
            return Err(MathieuError::BadInput {
                name: "frequency_ratio",
                value: stable,
                reason: "end of the search interval is unstable; the region is wider than 2(1 ± h)",
            });
        }
        while (stable - unst).abs() > tol {
            let mid = 0.5 * (stable + unst);
            if unstable(mid)? {
                unst = mid;
            } else {
                stable = mid;
            }
        }
        Ok(0.5 * (stable + unst))
    };
    Ok(Some(TongueEdges {
        h,
        lower_ratio: bisect(2.0 * (1.0 - h), 2.0)?,
        upper_ratio: bisect(2.0 * (1.0 + h), 2.0)?,
    }))
}

/// One point of the principal-region boundary: the lowest unstable h at a frequency ratio.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BoundaryPoint {
    pub frequency_ratio: f64,
    pub h_min: Option<f64>,
}

/// Ince–Strutt chart on a grid: `unstable[i][j]` for `h_values[i]`, `frequency_ratios[j]`,
/// with the lowest-h boundary at each ratio (for ratios near 2 this is the principal region).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct InceStruttChart {
    pub zeta: f64,
    pub frequency_ratios: Vec<f64>,
    pub h_values: Vec<f64>,
    pub unstable: Vec<Vec<bool>>,
    pub spectral_radius: Vec<Vec<f64>>,
    pub boundary: Vec<BoundaryPoint>,
}

/// Builds the chart; the boundary is searched up to the largest h of the grid.
pub fn ince_strutt_chart(
    zeta: f64,
    frequency_ratios: &[f64],
    h_values: &[f64],
) -> Result<InceStruttChart, MathieuError> {
    let h_max = h_values.iter().cloned().fold(0.0, f64::max);
    let steps = DEFAULT_STEPS_PER_SHORTEST_PERIOD;
    let mut unstable = Vec::with_capacity(h_values.len());
    let mut radius = Vec::with_capacity(h_values.len());
    for &h in h_values {
        let row: Vec<Floquet> = frequency_ratios
            .iter()
            .map(|&r| {
                floquet(
                    &MathieuPoint {
                        zeta,
                        frequency_ratio: r,
                        h,
                    },
                    steps,
                )
            })
            .collect::<Result<_, _>>()?;
        unstable.push(row.iter().map(|f| f.unstable).collect());
        radius.push(row.iter().map(|f| f.spectral_radius).collect());
    }
    let boundary = frequency_ratios
        .iter()
        .map(|&r| {
            Ok(BoundaryPoint {
                frequency_ratio: r,
                h_min: if h_max > 0.0 {
                    instability_threshold_h(zeta, r, h_max, 20, 1e-4 * h_max)?
                } else {
                    None
                },
            })
        })
        .collect::<Result<_, MathieuError>>()?;
    Ok(InceStruttChart {
        zeta,
        frequency_ratios: frequency_ratios.to_vec(),
        h_values: h_values.to_vec(),
        unstable,
        spectral_radius: radius,
        boundary,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Largest |φ| over the last roll period of a run.
    fn last_amplitude(hist: &MathieuHistory, period_s: f64) -> f64 {
        let t_end = *hist.time_s.last().unwrap();
        hist.time_s
            .iter()
            .zip(&hist.roll_rad)
            .filter(|(t, _)| **t >= t_end - period_s)
            .map(|(_, p)| p.abs())
            .fold(0.0, f64::max)
    }

    /// Onset at exact tuning: at ω_e = 2ω_φ the roll grows for h = 4ζ·1.1, decays for 4ζ·0.9.
    #[test]
    fn time_domain_growth_either_side_of_four_zeta() {
        let (zeta, wphi) = (0.05, 2.0 * PI / 20.0);
        let t_phi = 2.0 * PI / wphi;
        for (factor, grows) in [(1.1, true), (0.9, false)] {
            let h = 4.0 * zeta * factor;
            let hist = simulate(zeta, wphi, h, 2.0 * wphi, 0.01, 100.0 * t_phi, 0.05).unwrap();
            let a = last_amplitude(&hist, t_phi);
            assert_eq!(a > 0.01, grows, "factor {factor}: final amplitude {a}");
            // growth rate ≈ ω_φ(h/4 − ζ) from harmonic balance → e^{±π} over 100 periods
            let want = 0.01 * (wphi * (h / 4.0 - zeta) * 100.0 * t_phi).exp();
            assert!(
                (a / want).ln().abs() < 0.5,
                "factor {factor}: {a} vs {want}"
            );
            // Floquet agrees
            let f = floquet(
                &MathieuPoint {
                    zeta,
                    frequency_ratio: 2.0,
                    h,
                },
                400,
            )
            .unwrap();
            assert_eq!(f.unstable, grows);
        }
    }

    #[test]
    fn determinant_obeys_liouville() {
        let p = MathieuPoint {
            zeta: 0.07,
            frequency_ratio: 1.7,
            h: 0.3,
        };
        let f = floquet(&p, 400).unwrap();
        let want = (-2.0 * p.zeta * 2.0 * PI / p.frequency_ratio).exp();
        assert!(
            (f.determinant - want).abs() < 1e-9,
            "{} vs {want}",
            f.determinant
        );
    }

    /// Undamped edges: ω_e/(2ω_φ) = √(1 ± h/2) (first order) within a few % of
    /// the width h/2.
    #[test]
    fn undamped_first_region_edges() {
        for h in [0.05, 0.1] {
            let e = first_region_edges(0.0, h, 1e-7).unwrap().unwrap();
            let (lo, hi) = (e.lower_ratio / 2.0, e.upper_ratio / 2.0);
            let (lo_w, hi_w) = ((1.0 - h / 2.0).sqrt(), (1.0 + h / 2.0).sqrt());
            let width = hi_w - lo_w;
            eprintln!("h {h}: edges {lo:.6} {hi:.6}, first order {lo_w:.6} {hi_w:.6}");
            assert!(
                (lo - lo_w).abs() < 0.03 * width,
                "h {h}: lower {lo} vs {lo_w}"
            );
            assert!(
                (hi - hi_w).abs() < 0.03 * width,
                "h {h}: upper {hi} vs {hi_w}"
            );
        }
    }

    /// The damped boundary at exact tuning is h = 4ζ to first order; away from tuning it rises.
    #[test]
    fn chart_boundary_has_its_minimum_near_tuning() {
        let zeta = 0.02;
        let ratios = [1.9, 1.95, 2.0, 2.05, 2.1];
        let chart = ince_strutt_chart(zeta, &ratios, &[0.05, 0.1, 0.2, 0.4]).unwrap();
        let h_at = |i: usize| chart.boundary[i].h_min.unwrap();
        assert!((h_at(2) / (4.0 * zeta) - 1.0).abs() < 0.03, "{}", h_at(2));
        assert!(h_at(0) > h_at(1) && h_at(1) > h_at(2) && h_at(4) > h_at(3) && h_at(3) > h_at(2));
        // grid flags agree with the boundary
        for (i, &h) in chart.h_values.iter().enumerate() {
            for (j, b) in chart.boundary.iter().enumerate() {
                let want = b.h_min.is_some_and(|hm| h > hm * 1.001);
                if b.h_min.is_some_and(|hm| (h - hm).abs() > 0.002) || b.h_min.is_none() {
                    assert_eq!(
                        chart.unstable[i][j], want,
                        "h {h}, ratio {}",
                        b.frequency_ratio
                    );
                }
            }
        }
    }

    /// Undamped, δ = 1/4 ± ε/2 − ε²/8 (second order) at ε = 0.05: edges in standard form.
    #[test]
    fn undamped_edges_in_standard_coordinates() {
        let h = 0.2;
        let e = first_region_edges(0.0, h, 1e-9).unwrap().unwrap();
        for (r, sign) in [(e.lower_ratio, 1.0), (e.upper_ratio, -1.0)] {
            let c = standard_coordinates(r, h);
            let eps = c.epsilon;
            let want = 0.25 + sign * eps / 2.0 - eps * eps / 8.0 - sign * eps.powi(3) / 32.0;
            assert!((c.delta - want).abs() < 2e-5, "{} vs {want}", c.delta);
        }
    }

    #[test]
    fn bad_input_is_an_error() {
        let p = MathieuPoint {
            zeta: 0.0,
            frequency_ratio: 0.0,
            h: 0.1,
        };
        assert!(floquet(&p, 100).is_err());
    }
}
