//! Grim's effective wave (MSC.1/Circ.1627, parametric rolling Level 2, C2): the least-squares
//! projection of a wave component onto a cosine of length L with the crest amidships,
//! ρ(ω) = 2u·sin u/(π² − u²), u = ω²L/(2g), and the significant effective wave height
//! H_eff = 4·√(∫ S(ω) ρ(ω)² dω).

use super::spectrum::TzSpectrum;
#[cfg(test)]
use super::wave_length_from_tz_m;
use crate::G_M_S2;
use serde::Serialize;
use std::f64::consts::PI;

/// sin x / x, with the limit 1 at 0.
fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-6 {
        1.0 - x * x / 6.0
    } else {
        x.sin() / x
    }
}

/// Grim's transfer ρ(ω) for a ship of length `length_m`. Written as
/// 2u·sinc(π − u)/(π + u) (since sin u = sin(π − u)), exact through u = π where ρ = 1.
pub fn grim_ratio(omega: f64, length_m: f64) -> f64 {
    let u = omega * omega * length_m / (2.0 * G_M_S2);
    2.0 * u * sinc(PI - u) / (PI + u)
}

/// Effective wave of one sea state.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct EffectiveWave {
    pub hs_m: f64,
    pub tz_s: f64,
    pub length_m: f64,
    pub effective_height_m: f64,
}

/// Significant effective wave height for length `length_m` in the sea state (Hs, Tz).
pub fn effective_wave_height(sea: &TzSpectrum, length_m: f64) -> EffectiveWave {
    let m = sea.integrate(|w| grim_ratio(w, length_m).powi(2), 4000);
    EffectiveWave {
        hs_m: sea.hs_m,
        tz_s: sea.tz_s,
        length_m,
        effective_height_m: 4.0 * m.sqrt(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ratio_is_one_when_wave_length_equals_ship_length() {
        let l = 200.0;
        let omega = (2.0 * PI * G_M_S2 / l).sqrt();
        assert!((grim_ratio(omega, l) - 1.0).abs() < 1e-14);
        // and continuous across it
        assert!((grim_ratio(omega * (1.0 + 1e-7), l) - 1.0).abs() < 1e-5);
    }

    /// Long waves lift the ship bodily (ρ → 0 as u → 0); at u = 2π (λ = L/2) the projection of
    /// a cosine of half the length onto the ship-length cosine vanishes (sin 2π = 0).
    #[test]
    fn ratio_limits() {
        let l = 150.0;
        assert!(grim_ratio(1e-4, l).abs() < 1e-6);
        let omega_half = (4.0 * PI * G_M_S2 / l).sqrt();
        assert!(grim_ratio(omega_half, l).abs() < 1e-12);
    }

    /// Derived check: H_eff/Hs = 0.681 for L = g(1.0864·Tz)²/2π, for any Tz.
    #[test]
    fn effective_height_ratio_at_mean_period_length() {
        for tz in [6.5, 9.5, 13.5] {
            let l = wave_length_from_tz_m(tz);
            let e = effective_wave_height(&TzSpectrum::new(4.0, tz), l);
            let r = e.effective_height_m / 4.0;
            eprintln!("Tz {tz}: H_eff/Hs = {r:.5}");
            assert!((r - 0.681).abs() < 1.5e-3, "Tz {tz}: {r}");
        }
    }
}
