//! Seeded irregular realisations of a spectrum [6.37–6.38]: harmonic components drawn in
//! equal frequency bins, and a long-crested irregular sea at the ship.

use super::spectrum::WaveSpectrum;
use super::{wave_number_deep, WaveError};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;
use std::f64::consts::PI;

/// A sum of harmonic components Σ A_i cos(ω_i t − δ_i), frequencies drawn at random inside
/// equal bins of the band and phases uniform in [0, 2π) [6.37–6.38].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Components {
    pub omega: Vec<f64>,
    pub amplitude: Vec<f64>,
    pub phase: Vec<f64>,
    /// Bin width Δω, rad/s.
    pub d_omega: f64,
}

impl Components {
    /// Realises spectrum `density` on `[lo, hi]` with `n` components: A_i = √(2 S(ω_i) Δω).
    /// The generator is ChaCha8 seeded with `seed` on stream `stream` (one stream per
    /// realisation): the same seed and stream give bit-identical components.
    pub fn realise<S: Fn(f64) -> f64>(
        density: S,
        lo: f64,
        hi: f64,
        n: usize,
        seed: u64,
        stream: u64,
    ) -> Result<Self, WaveError> {
        if n == 0 {
            return Err(WaveError::NoComponents);
        }
        if !(lo > 0.0 && hi > lo && hi.is_finite()) {
            return Err(WaveError::BadBand { lo, hi });
        }
        Ok(Self::realise_in(density, lo, hi, n, seed, stream))
    }

    /// As [`Components::realise`] on any finite variable (e.g. ln ω), no sign check.
    pub(crate) fn realise_in<S: Fn(f64) -> f64>(
        density: S,
        lo: f64,
        hi: f64,
        n: usize,
        seed: u64,
        stream: u64,
    ) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        rng.set_stream(stream);
        let dw = (hi - lo) / n as f64;
        let mut c = Components {
            omega: Vec::with_capacity(n),
            amplitude: Vec::with_capacity(n),
            phase: Vec::with_capacity(n),
            d_omega: dw,
        };
        for i in 0..n {
            let w = lo + (i as f64 + rng.gen::<f64>()) * dw;
            c.omega.push(w);
            c.amplitude.push((2.0 * density(w) * dw).sqrt());
            c.phase.push(2.0 * PI * rng.gen::<f64>());
        }
        c
    }

    /// Σ A_i cos(ω_i t − δ_i).
    pub fn value(&self, t: f64) -> f64 {
        let mut s = 0.0;
        for i in 0..self.omega.len() {
            s += self.amplitude[i] * (self.omega[i] * t - self.phase[i]).cos();
        }
        s
    }

    /// Variance of the realisation, Σ A_i²/2.
    pub fn variance(&self) -> f64 {
        self.amplitude.iter().map(|a| 0.5 * a * a).sum()
    }

    /// `n` samples of Σ w_i A_i cos(ω_i t − δ_i), t = k·dt, with per-component weights `w`
    /// (e.g. k_i for wave slope). Rotating phasors keep it fast; they are re-seeded from
    /// exact cos/sin every 256 samples so the result does not drift.
    pub fn sample_weighted(
        &self,
        weights: &[f64],
        dt: f64,
        n: usize,
        phase_shift: f64,
    ) -> Vec<f64> {
        let m = self.omega.len();
        let mut out = vec![0.0; n];
        let (mut re, mut im) = (vec![0.0; m], vec![0.0; m]);
        let rot: Vec<(f64, f64)> = self
            .omega
            .iter()
            .map(|w| ((w * dt).cos(), (w * dt).sin()))
            .collect();
        for (k, o) in out.iter_mut().enumerate() {
            if k % 256 == 0 {
                let t = k as f64 * dt;
                for i in 0..m {
                    let arg = self.omega[i] * t - self.phase[i] + phase_shift;
                    re[i] = weights[i] * self.amplitude[i] * arg.cos();
                    im[i] = weights[i] * self.amplitude[i] * arg.sin();
                }
            }
            let mut s = 0.0;
            for i in 0..m {
                s += re[i];
                let (c, sn) = rot[i];
                let r = re[i] * c - im[i] * sn;
                im[i] = re[i] * sn + im[i] * c;
                re[i] = r;
            }
            *o = s;
        }
        out
    }
}

/// An irregular long-crested sea at the ship (X = 0): elevation and wave slope.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct IrregularSea {
    pub spectrum: WaveSpectrum,
    pub components: Components,
}

impl IrregularSea {
    /// Realisation with `n` components over the band holding all but 0.1 % of m0 each side.
    pub fn new(
        spectrum: WaveSpectrum,
        n: usize,
        seed: u64,
        stream: u64,
    ) -> Result<Self, WaveError> {
        spectrum.validate()?;
        let (lo, hi) = spectrum.energy_band(0.001);
        let components = Components::realise(|w| spectrum.density(w), lo, hi, n, seed, stream)?;
        Ok(Self {
            spectrum,
            components,
        })
    }

    /// Elevation ζ(t) = Σ A_i cos(ω_i t − δ_i) at X = 0.
    pub fn elevation(&self, t: f64) -> f64 {
        self.components.value(t)
    }

    /// Wave slope ∂ζ/∂X at X = 0 for ζ = Σ A cos(kX − ωt + δ): Σ k_i A_i sin(ω_i t − δ_i), rad.
    pub fn slope(&self, t: f64) -> f64 {
        let c = &self.components;
        (0..c.omega.len())
            .map(|i| {
                wave_number_deep(c.omega[i]) * c.amplitude[i] * (c.omega[i] * t - c.phase[i]).sin()
            })
            .sum()
    }

    /// `n` samples of the slope at t = k·dt (sin = cos shifted by −π/2).
    pub fn sample_slope(&self, dt: f64, n: usize) -> Vec<f64> {
        let k: Vec<f64> = self
            .components
            .omega
            .iter()
            .map(|w| wave_number_deep(*w))
            .collect();
        self.components.sample_weighted(&k, dt, n, -0.5 * PI)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn realisation_is_seeded_random_and_carries_the_variance() {
        let s = WaveSpectrum::Ittc {
            hs_m: 4.0,
            t1_s: 8.0,
        };
        let a = IrregularSea::new(s, 300, 42, 0).unwrap();
        let b = IrregularSea::new(s, 300, 42, 0).unwrap();
        let c = IrregularSea::new(s, 300, 42, 1).unwrap();
        assert_eq!(a, b);
        assert_ne!(a.components.phase, c.components.phase);
        // Frequencies are not equally spaced.
        let d: Vec<f64> = a.components.omega.windows(2).map(|w| w[1] - w[0]).collect();
        let spread =
            d.iter().cloned().fold(0.0, f64::max) - d.iter().cloned().fold(f64::INFINITY, f64::min);
        assert!(spread > 0.1 * a.components.d_omega);
        assert!((a.components.variance() / s.moment(0) - 1.0).abs() < 0.01);
        // Time-average variance over 3 h close to m0 (sampling scatter of a few %).
        let dt = 0.5;
        let n = 21_600;
        let z = a.components.sample_weighted(&vec![1.0; 300], dt, n, 0.0);
        let var = z.iter().map(|v| v * v).sum::<f64>() / n as f64;
        assert!((var / s.moment(0) - 1.0).abs() < 0.05, "variance {var}");
        // Phasor sampling equals direct evaluation.
        let sl = a.sample_slope(dt, 1000);
        for k in [0usize, 1, 255, 256, 999] {
            assert!((sl[k] - a.slope(k as f64 * dt)).abs() < 1e-10);
            assert!((z[k] - a.elevation(k as f64 * dt)).abs() < 1e-10);
        }
    }

    /// The realised spectrum of a long record matches the target: the record's m0 (mean of
    /// ζ²) and m2 (mean of ζ̇², ζ̇ sampled exactly as Σ ω_i A_i cos(ω_i t − δ_i + π/2)) lie
    /// within three standard errors of ∫ S and ∫ ω² S over the realised band. The standard
    /// error of a Gaussian record of length T, Var(m̂_k) ≈ (2π/T)·∫ ω^{2k} S² dω, bounds the
    /// scatter of the random-phase sum (whose amplitudes are fixed).
    #[test]
    fn a_long_record_carries_the_target_moments() {
        let s = WaveSpectrum::Ittc {
            hs_m: 4.0,
            t1_s: 8.0,
        };
        let (lo, hi) = s.energy_band(0.001);
        use crate::dynamics::waves::simpson;
        let band = |k: i32| simpson(|w: f64| w.powi(k) * s.density(w), lo, hi, 4000);
        let (dt, n) = (0.25, 43_200);
        let t = dt * n as f64;
        let se = |k: i32| {
            (2.0 * PI / t * simpson(|w: f64| w.powi(2 * k) * s.density(w).powi(2), lo, hi, 4000))
                .sqrt()
        };
        for stream in 0..4 {
            let sea = IrregularSea::new(s, 200, 2008, stream).unwrap();
            let c = &sea.components;
            let z = c.sample_weighted(&vec![1.0; 200], dt, n, 0.0);
            let zdot = c.sample_weighted(&c.omega, dt, n, 0.5 * PI);
            let mean_sq = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64;
            for (k, got) in [(0, mean_sq(&z)), (2, mean_sq(&zdot))] {
                let (want, e) = (band(k), se(k));
                assert!(
                    (got - want).abs() < 3.0 * e,
                    "stream {stream}: m{k} {got} against {want} ± {e}"
                );
            }
            // the exact derivative: central difference of ζ at t = 100 s
            let h = 1e-4;
            let fd = (sea.elevation(100.0 + h) - sea.elevation(100.0 - h)) / (2.0 * h);
            assert!((zdot[400] - fd).abs() < 1e-6, "{} vs {fd}", zdot[400]);
        }
    }

    /// The rotating phasors, re-seeded every 256 samples, stay on the direct sum at every
    /// sample of a long record, for the wave slope and for components with θ = ω dt from 1e-4
    /// to 1.4.
    #[test]
    fn sampling_equals_the_direct_sum() {
        let s = WaveSpectrum::Ittc {
            hs_m: 4.0,
            t1_s: 8.0,
        };
        let sea = IrregularSea::new(s, 203, 5, 1).unwrap();
        let (dt, n) = (0.05, 3000);
        let sl = sea.sample_slope(dt, n);
        for (k, v) in sl.iter().enumerate() {
            let d = sea.slope(k as f64 * dt);
            assert!((v - d).abs() < 1e-11, "sample {k}: {v} vs {d}");
        }
        let c = Components::realise_in(|w| 1.0 / (1.0 + w), 0.002, 28.0, 37, 9, 2);
        let z = c.sample_weighted(&vec![1.0; 37], dt, n, 0.3);
        for (k, v) in z.iter().enumerate() {
            let direct: f64 = (0..37)
                .map(|i| c.amplitude[i] * (c.omega[i] * k as f64 * dt - c.phase[i] + 0.3).cos())
                .sum();
            assert!((v - direct).abs() < 1e-11, "sample {k}: {v} vs {direct}");
        }
    }
}
