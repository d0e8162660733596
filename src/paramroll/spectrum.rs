//! Two-parameter (Bretschneider/ITTC) wave spectrum in terms of the zero-crossing period Tz,
//! as written for the SGISC Level 2 C2 check (sgisc.md §2.4):
//! S(ω) = (Hs²/4π)(2π/Tz)⁴ ω⁻⁵ exp(−(1/π)(2π/Tz)⁴ ω⁻⁴). Its m0 is Hs²/16.

use serde::Serialize;
use std::f64::consts::PI;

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
}
