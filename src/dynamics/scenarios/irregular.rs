//! The weather criterion's scenario simulated (IS Code 2008 Part A 2.3.1; Matusiak, Dynamics of a
//! Rigid Ship, ch. 6 and §11.3): the dead ship in irregular beam seas and gusty beam wind, many
//! seeded realisations in parallel.
//!
//! Roll moment: M(t) = Δ g GM · r · Θ(t) + M_w · (U(t)/U)², Θ the wave slope at the ship
//! (waves.rs), M_w the moment of the mean wind (Δ g lw1), U(t) a Davenport gust realisation
//! (wind.rs). Each run starts at rest at the static wind heel (Δ g GZ = M_w) and raises the
//! waves and the gust fluctuation with the sin² ramp over `ramp_s`. Realisation i uses the
//! ChaCha8 stream i (waves) and 2⁶³ + i (gusts) of `seed`, so results do not depend on the
//! thread count and come back in realisation order.

use super::{positive, ScenarioError};
use crate::dynamics::march::Stop;
use crate::dynamics::roll::RollModel;
use crate::dynamics::waves::irregular::IrregularSea;
use crate::dynamics::waves::ramp;
use crate::dynamics::waves::spectrum::WaveSpectrum;
use crate::dynamics::wind::Gust;
use rayon::prelude::*;
use serde::Serialize;

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct GustSpec {
    pub mean_wind_m_s: f64,
    /// Heeling moment of the mean wind, N·m (Δ g lw1).
    pub mean_moment_nm: f64,
    pub n_components: usize,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct IrregularInput {
    pub spectrum: WaveSpectrum,
    /// Effective wave slope coefficient.
    pub r: f64,
    pub n_components: usize,
    pub dt_s: f64,
    pub ramp_s: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StopEvent {
    pub realisation: usize,
    pub time_s: f64,
    pub heel_deg: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct IrregularResult {
    pub realisations: usize,
    pub duration_s: f64,
    pub seed: u64,
    pub start_heel_deg: f64,
    /// Largest leeward heel of each realisation (until a stop), deg.
    pub max_heel_deg: Vec<f64>,
    /// Largest windward heel (most negative), deg.
    pub min_heel_deg: Vec<f64>,
    /// Realisations whose leeward maximum exceeds φ2.
    pub exceedances: usize,
    pub phi2_deg: f64,
    pub capsizes: Vec<StopEvent>,
    /// Runs stopped because GZ was unknown (beyond the computed curve).
    pub out_of_range: Vec<StopEvent>,
}

/// Runs `n_realisations` seeded realisations of `duration_s`.
pub fn irregular_beam_sea(
    model: &RollModel,
    input: &IrregularInput,
    gust: Option<&GustSpec>,
    n_realisations: usize,
    duration_s: f64,
    seed: u64,
    phi2_deg: f64,
) -> Result<IrregularResult, ScenarioError> {
    let runs = Realisations {
        count: n_realisations,
        duration_s,
        seed,
    };
    irregular_beam_sea_observed(model, input, gust, &runs, phi2_deg, &|| {})
}

/// How many seeded realisations, of what length.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Realisations {
    pub count: usize,
    pub duration_s: f64,
    pub seed: u64,
}

/// [`irregular_beam_sea`], calling `run_done` (on any thread) as each realisation ends.
pub fn irregular_beam_sea_observed(
    model: &RollModel,
    input: &IrregularInput,
    gust: Option<&GustSpec>,
    runs: &Realisations,
    phi2_deg: f64,
    run_done: &(dyn Fn() + Sync),
) -> Result<IrregularResult, ScenarioError> {
    let Realisations {
        count: n_realisations,
        duration_s,
        seed,
    } = *runs;
    positive("duration_s", duration_s)?;
    positive("dt_s", input.dt_s)?;
    positive("r", input.r)?;
    input.spectrum.validate()?;
    let mean_moment = gust.map(|g| g.mean_moment_nm).unwrap_or(0.0);
    if let Some(g) = gust {
        positive("mean wind speed", g.mean_wind_m_s)?;
        if !g.mean_moment_nm.is_finite() {
            return Err(ScenarioError::NotPositive {
                name: "mean wind moment",
                value: g.mean_moment_nm,
            });
        }
    }
    // Static heel under the mean wind.
    let lever = mean_moment / model.weight_n();
    let start = if lever == 0.0 {
        0.0
    } else {
        let g = |x: f64| {
            model
                .restoring
                .lever_m(x)
                .map(|v| v - lever)
                .unwrap_or(f64::NAN)
        };
        let hi = model
            .restoring
            .vanishing_pos_rad
            .unwrap_or(model.restoring.hi_rad);
        let mut x0 = 0.0;
        let step = 0.1f64.to_radians();
        let mut found = None;
        while x0 < hi {
            let x1 = (x0 + step).min(hi);
            if g(x0) * g(x1) <= 0.0 {
                found = crate::numeric::brent(g, x0, x1, 1e-12).ok().map(|r| r.x);
                break;
            }
            x0 = x1;
        }
        found.ok_or_else(|| {
            ScenarioError::Other(format!("GZ never reaches the mean wind lever {lever} m"))
        })?
    };
    let dt = input.dt_s;
    let n_steps = (duration_s / dt - 1e-9).ceil() as usize;
    let n_samples = 2 * n_steps + 1;
    let half = 0.5 * dt;
    let wave_gain = model.weight_n() * model.restoring.gm_m * input.r;

    type Outcome = Result<(f64, f64, Option<Stop>), ScenarioError>;
    let runs: Vec<Outcome> = (0..n_realisations)
        .into_par_iter()
        .map(|i| {
            let sea = IrregularSea::new(input.spectrum, input.n_components, seed, i as u64)?;
            let slope = sea.sample_slope(half, n_samples);
            let speed = match gust {
                Some(g) => Some(
                    Gust::new(
                        g.mean_wind_m_s,
                        g.n_components,
                        seed,
                        (1u64 << 63) + i as u64,
                    )?
                    .sample_speed(half, n_samples),
                ),
                None => None,
            };
            let mut moment = Vec::with_capacity(n_samples);
            for j in 0..n_samples {
                let t = j as f64 * half;
                let a = ramp(t, input.ramp_s);
                let mut m = wave_gain * a * slope[j];
                if let (Some(u), Some(g)) = (&speed, gust) {
                    let q = u[j] / g.mean_wind_m_s;
                    m += mean_moment * (1.0 + a * (q * q - 1.0));
                }
                moment.push(m);
            }
            let run = model.simulate(
                start,
                0.0,
                duration_s,
                dt,
                |t| moment[((t / half).round() as usize).min(n_samples - 1)],
                0,
            );
            run_done();
            Ok((run.max_heel_deg, run.min_heel_deg, run.stop))
        })
        .collect();
    let mut res = IrregularResult {
        realisations: n_realisations,
        duration_s,
        seed,
        start_heel_deg: start.to_degrees(),
        max_heel_deg: Vec::with_capacity(n_realisations),
        min_heel_deg: Vec::with_capacity(n_realisations),
        exceedances: 0,
        phi2_deg,
        capsizes: Vec::new(),
        out_of_range: Vec::new(),
    };
    for (i, r) in runs.into_iter().enumerate() {
        let (mx, mn, stop) = r?;
        res.max_heel_deg.push(mx);
        res.min_heel_deg.push(mn);
        if mx > phi2_deg {
            res.exceedances += 1;
        }
        match stop {
            Some(Stop::Capsize { time_s, heel_deg }) => res.capsizes.push(StopEvent {
                realisation: i,
                time_s,
                heel_deg,
            }),
            Some(Stop::OutOfRange { time_s, heel_deg }) => res.out_of_range.push(StopEvent {
                realisation: i,
                time_s,
                heel_deg,
            }),
            None => {}
        }
    }
    Ok(res)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::damping::Damping;
    use crate::dynamics::restoring::Restoring;

    fn model() -> RollModel {
        let gm = 1.5;
        let r = Restoring::from_closure(
            move |x| gm * x.sin() * (1.0 - (x / 70f64.to_radians()).powi(2)),
            -80.0,
            80.0,
            gm,
        )
        .unwrap();
        RollModel::from_natural_period(
            10_000.0,
            12.0,
            r,
            Damping::LinearQuadratic {
                b1: 2.0e7,
                b2: 1.0e8,
            },
        )
        .unwrap()
    }

    fn input() -> IrregularInput {
        IrregularInput {
            spectrum: WaveSpectrum::Ittc {
                hs_m: 6.0,
                t1_s: 10.0,
            },
            r: 0.8,
            n_components: 150,
            dt_s: 0.05,
            ramp_s: 50.0,
        }
    }

    #[test]
    fn same_seed_gives_identical_results_and_order() {
        let m = model();
        let gust = GustSpec {
            mean_wind_m_s: 26.0,
            mean_moment_nm: m.weight_n() * 0.05,
            n_components: 200,
        };
        let t0 = std::time::Instant::now();
        let a = irregular_beam_sea(&m, &input(), Some(&gust), 6, 1800.0, 11, 50.0).unwrap();
        eprintln!("6 realisations × 30 min: {:?}", t0.elapsed());
        let b = irregular_beam_sea(&m, &input(), Some(&gust), 6, 1800.0, 11, 50.0).unwrap();
        assert_eq!(a, b);
        assert_eq!(a.max_heel_deg.len(), 6);
        // The first realisation alone is the same as realisation 0 of the batch.
        let one = irregular_beam_sea(&m, &input(), Some(&gust), 1, 1800.0, 11, 50.0).unwrap();
        assert_eq!(one.max_heel_deg[0].to_bits(), a.max_heel_deg[0].to_bits());
        let c = irregular_beam_sea(&m, &input(), Some(&gust), 6, 1800.0, 12, 50.0).unwrap();
        assert_ne!(a.max_heel_deg, c.max_heel_deg);
        // The static heel under the mean wind: GZ(φ0) = lw1.
        let gz = m.restoring.lever_m(a.start_heel_deg.to_radians()).unwrap();
        assert!((gz - 0.05).abs() < 1e-9);
        // Waves and gusts make the ship roll both ways about φ0.
        for (mx, mn) in a.max_heel_deg.iter().zip(&a.min_heel_deg) {
            assert!(*mx > a.start_heel_deg + 1.0 && *mn < a.start_heel_deg - 1.0);
        }
    }

    #[test]
    fn exceedances_count_maxima_above_phi2() {
        let m = model();
        let a = irregular_beam_sea(&m, &input(), None, 4, 600.0, 3, 50.0).unwrap();
        let phi2 = a.max_heel_deg.iter().cloned().fold(f64::INFINITY, f64::min) + 1e-9;
        let b = irregular_beam_sea(&m, &input(), None, 4, 600.0, 3, phi2).unwrap();
        let expect = b.max_heel_deg.iter().filter(|x| **x > phi2).count();
        assert_eq!(b.exceedances, expect);
        assert_eq!(expect, 3);
    }
}
