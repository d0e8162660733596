//! Linear waves (physics.md §4): deep-water Airy relations, encounter frequency, the ITTC
//! two-parameter and JONSWAP (ITTC form) spectra, seeded irregular realisations and the
//! sin² ramp [10.7].

use crate::G_M_S2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;
use std::f64::consts::PI;
use thiserror::Error;

/// Deep-water wave number k = ω²/g (rad/m).
pub fn wave_number_deep(omega: f64) -> f64 {
    omega * omega / G_M_S2
}

/// Deep-water wavelength λ = 2πg/ω² (m).
pub fn wavelength_deep(omega: f64) -> f64 {
    2.0 * PI / wave_number_deep(omega)
}

/// Frequency of a deep-water wave of length `lambda_m`: ω = √(2πg/λ).
pub fn omega_from_wavelength_deep(lambda_m: f64) -> f64 {
    (2.0 * PI * G_M_S2 / lambda_m).sqrt()
}

/// Phase speed ω/k = g/ω (deep water).
pub fn phase_speed_deep(omega: f64) -> f64 {
    G_M_S2 / omega
}

/// Group speed, half the phase speed in deep water.
pub fn group_speed_deep(omega: f64) -> f64 {
    0.5 * phase_speed_deep(omega)
}

/// Encounter frequency ω_e = ω − k V cos μ (deep water), μ = heading relative to wave
/// propagation (180° head seas, 0° following) [6.24].
pub fn encounter_frequency(omega: f64, speed_m_s: f64, heading_deg: f64) -> f64 {
    omega - wave_number_deep(omega) * speed_m_s * heading_deg.to_radians().cos()
}

/// Ramp factor sin²(πt/(2T_f)) for t < T_f, 1 afterwards [10.7].
#[inline]
pub fn ramp(t: f64, t_f: f64) -> f64 {
    if t_f <= 0.0 || t >= t_f {
        1.0
    } else if t <= 0.0 {
        0.0
    } else {
        let s = (PI * t / (2.0 * t_f)).sin();
        s * s
    }
}

#[derive(Debug, Clone, PartialEq, Error)]
pub enum WaveError {
    #[error("{name} = {value} must be finite and positive")]
    NotPositive { name: &'static str, value: f64 },
    #[error("frequency band [{lo}, {hi}] rad/s is empty or not positive")]
    BadBand { lo: f64, hi: f64 },
    #[error("a realisation needs at least one component")]
    NoComponents,
}

fn positive(name: &'static str, value: f64) -> Result<f64, WaveError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(WaveError::NotPositive { name, value })
    }
}

/// A wave spectrum S(ω), m²·s/rad (physics.md §4, [6.41–6.44]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum WaveSpectrum {
    /// ITTC/ISSC two-parameter: 173 Hs² T1⁻⁴ ω⁻⁵ exp(−691 T1⁻⁴ ω⁻⁴).
    Ittc { hs_m: f64, t1_s: f64 },
    /// JONSWAP, ITTC form: 155 Hs² T1⁻⁴ ω⁻⁵ exp(−944 T1⁻⁴ ω⁻⁴) 3.3^Y,
    /// Y = exp(−((0.191 ω T1 − 1)/(√2 σ))²), σ = 0.07 for ω ≤ 5.24/T1, else 0.09.
    Jonswap { hs_m: f64, t1_s: f64 },
}

impl WaveSpectrum {
    pub fn validate(&self) -> Result<(), WaveError> {
        let (WaveSpectrum::Ittc { hs_m, t1_s } | WaveSpectrum::Jonswap { hs_m, t1_s }) = *self;
        positive("Hs", hs_m)?;
        positive("T1", t1_s)?;
        Ok(())
    }

    /// Spectral density at ω (rad/s); 0 for ω ≤ 0.
    pub fn density(&self, omega: f64) -> f64 {
        if omega <= 0.0 {
            return 0.0;
        }
        let w4 = omega.powi(4);
        match *self {
            WaveSpectrum::Ittc { hs_m, t1_s } => {
                let t4 = t1_s.powi(4);
                173.0 * hs_m * hs_m / (t4 * w4 * omega) * (-691.0 / (t4 * w4)).exp()
            }
            WaveSpectrum::Jonswap { hs_m, t1_s } => {
                let t4 = t1_s.powi(4);
                let sigma = if omega <= 5.24 / t1_s { 0.07 } else { 0.09 };
                let y = (-((0.191 * omega * t1_s - 1.0) / (std::f64::consts::SQRT_2 * sigma))
                    .powi(2))
                .exp();
                155.0 * hs_m * hs_m / (t4 * w4 * omega)
                    * (-944.0 / (t4 * w4)).exp()
                    * 3.3f64.powf(y)
            }
        }
    }

    fn t1(&self) -> f64 {
        let (WaveSpectrum::Ittc { t1_s, .. } | WaveSpectrum::Jonswap { t1_s, .. }) = *self;
        t1_s
    }

    /// Spectral moment m_k = ∫ ω^k S dω, composite Simpson with 20 000 panels over
    /// ω·T1 ∈ [0.5, 60] (the ω⁻⁵ tail beyond it is 691/60⁴ ≈ 5e-5 of m0 for the ITTC spectrum).
    pub fn moment(&self, k: i32) -> f64 {
        let t1 = self.t1();
        let (a, b) = (0.5 / t1, 60.0 / t1);
        simpson(|w| w.powi(k) * self.density(w), a, b, 20_000)
    }

    /// Frequencies below and above which `tail` of m0 lies, each side (e.g. 0.001).
    pub fn energy_band(&self, tail: f64) -> (f64, f64) {
        let t1 = self.t1();
        let (a, b) = (0.5 / t1, 60.0 / t1);
        let n = 20_000;
        let h = (b - a) / n as f64;
        let mut cum = Vec::with_capacity(n + 1);
        let mut s = 0.0;
        cum.push(0.0);
        for i in 0..n {
            let (w0, w1) = (a + i as f64 * h, a + (i + 1) as f64 * h);
            s += 0.5 * h * (self.density(w0) + self.density(w1));
            cum.push(s);
        }
        let total = s;
        let lo = cum.iter().position(|c| *c >= tail * total).unwrap_or(0);
        let hi = cum
            .iter()
            .position(|c| *c >= (1.0 - tail) * total)
            .unwrap_or(n);
        (a + lo as f64 * h, a + hi as f64 * h)
    }
}

pub(crate) fn simpson<F: Fn(f64) -> f64>(f: F, a: f64, b: f64, n: usize) -> f64 {
    let n = n + n % 2;
    let h = (b - a) / n as f64;
    let mut s = f(a) + f(b);
    for i in 1..n {
        s += if i % 2 == 1 { 4.0 } else { 2.0 } * f(a + i as f64 * h);
    }
    s * h / 3.0
}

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
    fn spectra_reproduce_hs_and_t1() {
        for s in [
            WaveSpectrum::Ittc {
                hs_m: 5.0,
                t1_s: 9.0,
            },
            WaveSpectrum::Jonswap {
                hs_m: 5.0,
                t1_s: 9.0,
            },
            WaveSpectrum::Ittc {
                hs_m: 1.5,
                t1_s: 5.0,
            },
            WaveSpectrum::Jonswap {
                hs_m: 12.0,
                t1_s: 14.0,
            },
        ] {
            let (m0, m1) = (s.moment(0), s.moment(1));
            let (WaveSpectrum::Ittc { hs_m, t1_s } | WaveSpectrum::Jonswap { hs_m, t1_s }) = s;
            let hs = 4.0 * m0.sqrt();
            let t1 = 2.0 * PI * m0 / m1;
            assert!((hs / hs_m - 1.0).abs() < 0.01, "{s:?}: Hs {hs}");
            assert!((t1 / t1_s - 1.0).abs() < 0.01, "{s:?}: T1 {t1}");
        }
        // Closed form for ITTC: m0 = 173 Hs²/(4·691); the grid stops at ω T1 = 60, leaving out
        // the tail 691/60⁴ = 5.3e-5 of m0.
        let s = WaveSpectrum::Ittc {
            hs_m: 2.0,
            t1_s: 7.0,
        };
        let r = s.moment(0) / (173.0 * 4.0 / 2764.0);
        assert!((r - (1.0 - 691.0 / 60f64.powi(4))).abs() < 2e-6, "{r}");
    }

    #[test]
    fn airy_relations_and_encounter() {
        let w = 0.5;
        let lam = wavelength_deep(w);
        assert!((omega_from_wavelength_deep(lam) - w).abs() < 1e-12);
        assert!((phase_speed_deep(w) - lam * w / (2.0 * PI)).abs() < 1e-12);
        // Head seas raise, following seas lower the encounter frequency.
        assert!(encounter_frequency(w, 5.0, 180.0) > w && encounter_frequency(w, 5.0, 0.0) < w);
        assert!((encounter_frequency(w, 5.0, 90.0) - w).abs() < 1e-12);
        assert_eq!(ramp(0.0, 50.0), 0.0);
        assert!((ramp(25.0, 50.0) - 0.5).abs() < 1e-12);
        assert_eq!(ramp(60.0, 50.0), 1.0);
    }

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
}
