//! One-degree-of-freedom roll in a regular longitudinal wave with the restoring read from a
//! precomputed table GZ(φ, crest position) (Matusiak, Dynamics of a Rigid Ship, §11.2; the roll
//! equation of the averaging method): φ̈ + 2αφ̇ + γφ̇³ + (ω_φ²/GM)·GZ(φ, x_c(t)) = 0.
//!
//! The crest passes the ship at the encounter frequency: head seas x_c = L/2 − (c + V)t,
//! following seas x_c = L/2 + (c − V)t, c = √(gλ/2π). GZ is interpolated by a shape-preserving
//! cubic in heel (odd in φ) and linearly, periodically, in crest position.
//!
//! **Onset** is defined here as the first time |φ| exceeds `onset_threshold_deg`, counted in
//! encounter periods from the start (initial roll `initial_roll_deg`, zero rate). The
//! **steady amplitude** is the largest |φ| over the last `steady_window_periods` periods.

use crate::dynamics::integrate::rk4_step;
use crate::dynamics::waves::{crest_velocity, Heading};
use crate::hydrostatics::in_waves::{SourceError, WaveStability};
use crate::numeric::ShapePreservingCubic;
use nalgebra::Vector2;
use serde::Serialize;
use std::f64::consts::PI;
use thiserror::Error;

#[derive(Debug, Error)]
pub enum OnsetError {
    #[error("input {name} = {value} is not valid: {reason}")]
    BadInput {
        name: &'static str,
        value: f64,
        reason: &'static str,
    },
    #[error("GZ table: {0}")]
    Table(String),
    #[error("GZ in a wave λ = {wave_length_m:.3} m, H = {wave_height_m:.3} m, crest at {crest_from_ap_m:.3} m: {source}")]
    Source {
        wave_length_m: f64,
        wave_height_m: f64,
        crest_from_ap_m: f64,
        source: SourceError,
    },
}

/// GZ in one regular wave at crest positions uniformly spaced over one wave length.
#[derive(Debug, Clone, Serialize)]
pub struct GzWaveTable {
    pub wave_length_m: f64,
    pub wave_height_m: f64,
    /// Crest position k is L/2 + (k/n)·λ from the AP.
    pub crest_count: usize,
    /// Heels ≥ 0, strictly increasing from 0, degrees.
    pub heel_deg: Vec<f64>,
    /// `gz_m[k][j]` at crest position k and heel j.
    pub gz_m: Vec<Vec<f64>>,
    #[serde(skip)]
    rows: Vec<ShapePreservingCubic>,
}

impl GzWaveTable {
    pub fn new(
        wave_length_m: f64,
        wave_height_m: f64,
        heel_deg: Vec<f64>,
        gz_m: Vec<Vec<f64>>,
    ) -> Result<Self, OnsetError> {
        if !wave_length_m.is_finite() || wave_length_m <= 0.0 {
            return Err(OnsetError::BadInput {
                name: "wave_length_m",
                value: wave_length_m,
                reason: "must be positive",
            });
        }
        if heel_deg.first() != Some(&0.0) {
            return Err(OnsetError::Table("heels must start at 0°".into()));
        }
        if gz_m.is_empty() {
            return Err(OnsetError::Table(
                "needs at least one crest position".into(),
            ));
        }
        let rows = gz_m
            .iter()
            .enumerate()
            .map(|(k, row)| {
                ShapePreservingCubic::new(&heel_deg, row).ok_or_else(|| {
                    OnsetError::Table(format!(
                        "crest position {k}: heels must increase and match the GZ values in number"
                    ))
                })
            })
            .collect::<Result<_, _>>()?;
        Ok(Self {
            wave_length_m,
            wave_height_m,
            crest_count: gz_m.len(),
            heel_deg,
            gz_m,
            rows,
        })
    }

    /// Samples `ws` at `crest_count` crest positions and the given heels.
    pub(crate) fn from_wave_stability(
        ws: &dyn WaveStability,
        length_m: f64,
        wave_length_m: f64,
        wave_height_m: f64,
        crest_count: usize,
        heel_deg: Vec<f64>,
    ) -> Result<Self, OnsetError> {
        let gz = (0..crest_count.max(1))
            .map(|k| {
                let x = 0.5 * length_m + k as f64 / crest_count as f64 * wave_length_m;
                ws.gz_in_wave(wave_length_m, wave_height_m, x, &heel_deg)
                    .map_err(|source| OnsetError::Source {
                        wave_length_m,
                        wave_height_m,
                        crest_from_ap_m: x,
                        source,
                    })
            })
            .collect::<Result<_, _>>()?;
        Self::new(wave_length_m, wave_height_m, heel_deg, gz)
    }

    /// Largest tabulated heel, degrees.
    pub fn max_heel_deg(&self) -> f64 {
        *self.heel_deg.last().unwrap_or(&0.0)
    }

    /// GZ at heel φ (rad, either sign) with the crest at phase `phase` (fraction of λ past
    /// L/2); `None` beyond the table's heel range.
    pub fn gz(&self, phi_rad: f64, phase: f64) -> Option<f64> {
        let n = self.rows.len();
        let p = phase.rem_euclid(1.0) * n as f64;
        let k0 = (p.floor() as usize).min(n - 1);
        let t = p - k0 as f64;
        let k1 = (k0 + 1) % n;
        let h = phi_rad.abs().to_degrees();
        let g = (1.0 - t) * self.rows[k0].eval(h)? + t * self.rows[k1].eval(h)?;
        Some(g * phi_rad.signum())
    }
}

/// Ship data for the roll equation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RollParameters {
    pub gm_m: f64,
    pub roll_period_s: f64,
    pub alpha_per_s: f64,
    pub gamma_s: f64,
}

/// Run length, resolution and the onset definition.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, schemars::JsonSchema)]
pub struct OnsetSettings {
    pub initial_roll_deg: f64,
    pub onset_threshold_deg: f64,
    pub encounter_periods: usize,
    pub steady_window_periods: usize,
    /// RK4 steps per the shorter of the encounter and roll periods.
    pub steps_per_period: usize,
}

impl Default for OnsetSettings {
    fn default() -> Self {
        Self {
            initial_roll_deg: 0.5,
            onset_threshold_deg: 5.0,
            encounter_periods: 300,
            steady_window_periods: 20,
            steps_per_period: 60,
        }
    }
}

/// One time-domain run.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct OnsetRun {
    pub heading: Heading,
    pub speed_m_s: f64,
    pub wave_height_m: f64,
    pub omega_e: f64,
    /// `false` when the wave travels with the ship (ω_e = 0): nothing is simulated.
    pub excited: bool,
    /// Encounter periods to first |φ| > threshold; `None` if never.
    pub onset_encounter_periods: Option<f64>,
    /// `None` if the run left the table (then `left_table_at_s` is set) or was not excited.
    pub steady_amplitude_deg: Option<f64>,
    pub max_roll_deg: f64,
    pub left_table_at_s: Option<f64>,
}

/// Simulates one speed and heading in the wave of `table`.
pub(crate) fn simulate_onset(
    table: &GzWaveTable,
    ship: &RollParameters,
    speed_m_s: f64,
    heading: Heading,
    s: &OnsetSettings,
) -> Result<OnsetRun, OnsetError> {
    simulate_onset_observed(table, ship, speed_m_s, heading, s, &mut |_, _| {})
}

/// [`simulate_onset`], calling `observe(t_s, roll_rad)` at the start and after every step.
pub(crate) fn simulate_onset_observed(
    table: &GzWaveTable,
    ship: &RollParameters,
    speed_m_s: f64,
    heading: Heading,
    s: &OnsetSettings,
    observe: &mut dyn FnMut(f64, f64),
) -> Result<OnsetRun, OnsetError> {
    for (name, v) in [
        ("gm_m", ship.gm_m),
        ("roll_period_s", ship.roll_period_s),
        ("onset_threshold_deg", s.onset_threshold_deg),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err(OnsetError::BadInput {
                name,
                value: v,
                reason: "must be positive",
            });
        }
    }
    let u = crest_velocity(table.wave_length_m, speed_m_s, heading);
    let omega_e = 2.0 * PI * u.abs() / table.wave_length_m;
    let mut run = OnsetRun {
        heading,
        speed_m_s,
        wave_height_m: table.wave_height_m,
        omega_e,
        excited: omega_e > 1e-9,
        onset_encounter_periods: None,
        steady_amplitude_deg: None,
        max_roll_deg: s.initial_roll_deg.abs(),
        left_table_at_s: None,
    };
    if !run.excited {
        return Ok(run);
    }
    let te = 2.0 * PI / omega_e;
    let dt = te.min(ship.roll_period_s) / s.steps_per_period.max(8) as f64;
    let n = (s.encounter_periods as f64 * te / dt).ceil() as usize;
    let t_window = (s.encounter_periods.saturating_sub(s.steady_window_periods)) as f64 * te;
    let k = (2.0 * PI / ship.roll_period_s).powi(2) / ship.gm_m;
    let lam = table.wave_length_m;
    let out_of_table = std::cell::Cell::new(false);
    let mut f = |t: f64, y: &Vector2<f64>| {
        let gz = table.gz(y[0], u * t / lam).unwrap_or_else(|| {
            out_of_table.set(true);
            0.0
        });
        Vector2::new(
            y[1],
            -2.0 * ship.alpha_per_s * y[1] - ship.gamma_s * y[1].powi(3) - k * gz,
        )
    };
    let mut y = Vector2::new(s.initial_roll_deg.to_radians(), 0.0);
    observe(0.0, y[0]);
    let mut steady: f64 = 0.0;
    for i in 0..n {
        let t = i as f64 * dt;
        y = rk4_step(&mut f, t, &y, dt);
        observe(t + dt, y[0]);
        let a = y[0].abs().to_degrees();
        if out_of_table.get() || !a.is_finite() || a > table.max_heel_deg() {
            run.left_table_at_s = Some(t + dt);
            break;
        }
        run.max_roll_deg = run.max_roll_deg.max(a);
        if run.onset_encounter_periods.is_none() && a > s.onset_threshold_deg {
            run.onset_encounter_periods = Some((t + dt) / te);
        }
        if t + dt >= t_window {
            steady = steady.max(a);
        }
    }
    if run.left_table_at_s.is_none() {
        run.steady_amplitude_deg = Some(steady);
    } else if run.onset_encounter_periods.is_none() {
        run.onset_encounter_periods = run.left_table_at_s.map(|t| t / te);
    }
    Ok(run)
}

/// Onset map over speeds × wave heights (one table per height) for one heading.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OnsetMap {
    pub heading: Heading,
    pub speeds_m_s: Vec<f64>,
    pub wave_heights_m: Vec<f64>,
    pub settings: OnsetSettings,
    /// `cells[i][j]` for wave height i and speed j.
    pub cells: Vec<Vec<OnsetRun>>,
}

pub fn onset_map(
    tables: &[GzWaveTable],
    ship: &RollParameters,
    speeds_m_s: &[f64],
    heading: Heading,
    settings: &OnsetSettings,
) -> Result<OnsetMap, OnsetError> {
    let cells = tables
        .iter()
        .map(|t| {
            speeds_m_s
                .iter()
                .map(|&v| simulate_onset(t, ship, v, heading, settings))
                .collect::<Result<Vec<_>, _>>()
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(OnsetMap {
        heading,
        speeds_m_s: speeds_m_s.to_vec(),
        wave_heights_m: tables.iter().map(|t| t.wave_height_m).collect(),
        settings: *settings,
        cells,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Softening GZ bounds the growth: a steady amplitude inside the table.
    #[test]
    fn softening_table_gives_bounded_steady_roll() {
        let (gm, h, lam) = (1.0, 0.3, 200.0);
        let heels: Vec<f64> = (0..=30).map(|i| 2.0 * i as f64).collect();
        let n = 36;
        let gz = (0..n)
            .map(|k| {
                let c = 1.0 + h * (2.0 * PI * k as f64 / n as f64).cos();
                heels
                    .iter()
                    .map(|d| {
                        let p = d.to_radians();
                        gm * (c * p - 0.8 * p.powi(3))
                    })
                    .collect()
            })
            .collect();
        let table = GzWaveTable::new(lam, 4.0, heels, gz).unwrap();
        // zero speed: ω_e = √(2πg/λ); choose T_φ so that ω_e = 2ω_φ
        let we = (2.0 * PI * crate::G_M_S2 / lam).sqrt();
        let wphi = we / 2.0;
        let ship = RollParameters {
            gm_m: gm,
            roll_period_s: 2.0 * PI / wphi,
            alpha_per_s: 0.01 * wphi,
            gamma_s: 0.0,
        };
        let run = simulate_onset(
            &table,
            &ship,
            0.0,
            Heading::ZeroSpeed,
            &OnsetSettings::default(),
        )
        .unwrap();
        let a = run.steady_amplitude_deg.unwrap();
        eprintln!("table-driven steady amplitude {a:.3}°");
        // averaging value for this equation ([`super::averaging`]) is 28.5°; time domain ≈ 28.9°
        assert!((a - 28.9).abs() < 1.0, "{a}");
        assert!(run.onset_encounter_periods.is_some());
    }

    #[test]
    fn bad_table_is_rejected() {
        assert!(GzWaveTable::new(100.0, 1.0, vec![5.0, 10.0], vec![vec![0.1, 0.2]]).is_err());
        assert!(GzWaveTable::new(100.0, 1.0, vec![0.0, 10.0], vec![vec![0.1]]).is_err());
    }
}
