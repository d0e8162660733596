//! Wave spectra S(ω), m²·s/rad (Matusiak [6.41–6.44]): the ITTC two-parameter spectrum and
//! JONSWAP (ITTC form) in the mean period T1 ([`WaveSpectrum`]), and the two-parameter
//! (Bretschneider/ITTC) spectrum in the zero-crossing period Tz as MSC.1/Circ.1627 writes it
//! for the Level 2 C2 check ([`TzSpectrum`]): S(ω) = (Hs²/4π)(2π/Tz)⁴ ω⁻⁵
//! exp(−(1/π)(2π/Tz)⁴ ω⁻⁴), whose m0 is Hs²/16. The two are one spectrum written in two
//! periods (T1 = 1.086·Tz), with the constants rounded differently.

use super::{simpson, WaveError};
use serde::Serialize;
use std::f64::consts::PI;

fn positive(name: &'static str, value: f64) -> Result<f64, WaveError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(WaveError::NotPositive { name, value })
    }
}

/// A wave spectrum S(ω), m²·s/rad (Matusiak, Dynamics of a Rigid Ship, eqs. (6.41)–(6.44)).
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

/// A sea state given by significant height and zero-crossing period.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TzSpectrum {
    pub hs_m: f64,
    pub tz_s: f64,
}

impl TzSpectrum {
    pub fn new(hs_m: f64, tz_s: f64) -> Self {
        Self { hs_m, tz_s }
    }

    /// (2π/Tz)⁴ / π, the coefficient of ω⁻⁴ in the exponent.
    fn b(&self) -> f64 {
        (2.0 * PI / self.tz_s).powi(4) / PI
    }

    /// Spectral density S(ω), m²·s.
    pub fn density(&self, omega: f64) -> f64 {
        if omega <= 0.0 {
            return 0.0;
        }
        let a = self.hs_m * self.hs_m / (4.0 * PI) * (2.0 * PI / self.tz_s).powi(4);
        a * omega.powi(-5) * (-self.b() * omega.powi(-4)).exp()
    }

    /// Peak frequency, rad/s: ω_p⁴ = (4/5)·b.
    pub fn peak_frequency(&self) -> f64 {
        (0.8 * self.b()).powf(0.25)
    }

    /// ∫ S(ω)·w(ω) dω by composite Simpson over [0.2 ω_p, 20 ω_p] (the parts outside hold
    /// less than 1e-5 of m0); `intervals` is rounded up to an even number.
    pub fn integrate<F: Fn(f64) -> f64>(&self, weight: F, intervals: usize) -> f64 {
        let n = intervals.max(2).div_ceil(2) * 2;
        let wp = self.peak_frequency();
        let (a, b) = (0.2 * wp, 20.0 * wp);
        let h = (b - a) / n as f64;
        let f = |w: f64| self.density(w) * weight(w);
        let mut s = f(a) + f(b);
        for i in 1..n {
            let w = a + i as f64 * h;
            s += if i % 2 == 1 { 4.0 } else { 2.0 } * f(w);
        }
        s * h / 3.0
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
    fn zeroth_moment_is_hs_squared_over_16() {
        for (hs, tz) in [(1.0, 4.0), (5.5, 9.5), (12.0, 16.5)] {
            let s = TzSpectrum::new(hs, tz);
            let m0 = s.integrate(|_| 1.0, 4000);
            assert!((m0 / (hs * hs / 16.0) - 1.0).abs() < 2e-5, "{m0}");
        }
    }

    /// m2/m0 = b^{1/2}·Γ(1/2) = (2π/Tz)² analytically, i.e. the zero-crossing period is Tz.
    /// The ω⁻³ tail of m2 beyond 20 ω_p (where exp(·) = 1) is added analytically: A/(2W²).
    #[test]
    fn zero_crossing_period_is_tz() {
        let s = TzSpectrum::new(3.0, 8.5);
        let m0 = s.integrate(|_| 1.0, 8000);
        let w_hi = 20.0 * s.peak_frequency();
        let a = s.density(w_hi) * w_hi.powi(5);
        let m2 = s.integrate(|w| w * w, 8000) + a / (2.0 * w_hi * w_hi);
        let tz = 2.0 * PI * (m0 / m2).sqrt();
        assert!((tz / 8.5 - 1.0).abs() < 1e-5, "{tz}");
    }

    #[test]
    fn density_peaks_at_peak_frequency() {
        let s = TzSpectrum::new(2.0, 7.5);
        let wp = s.peak_frequency();
        assert!(s.density(wp) > s.density(wp * 1.01));
        assert!(s.density(wp) > s.density(wp * 0.99));
    }

    /// The ITTC spectrum in T1 and the Tz form are one spectrum: with T1 = 1.086·Tz their
    /// densities agree to the rounding of the ITTC constants (173, 691).
    #[test]
    fn the_two_forms_are_one_spectrum() {
        let (hs, tz) = (4.0, 8.0);
        let a = WaveSpectrum::Ittc {
            hs_m: hs,
            t1_s: 1.086 * tz,
        };
        let b = TzSpectrum::new(hs, tz);
        let wp = b.peak_frequency();
        for f in [0.7, 1.0, 1.5, 2.5] {
            let (x, y) = (a.density(f * wp), b.density(f * wp));
            assert!((x / y - 1.0).abs() < 0.01, "ω = {f}·ω_p: {x} vs {y}");
        }
    }
}
