//! Linear waves (Matusiak ch. 6): deep-water Airy relations, headings and the encounter
//! frequency [6.24], the sin² ramp [10.7], the wave spectra ([`spectrum`]), seeded irregular
//! realisations ([`irregular`]) and Grim's effective wave ([`effective`]).

pub mod effective;
pub mod irregular;
pub mod spectrum;

use crate::G_M_S2;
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

/// Heading of the ship relative to the waves of a longitudinal sea.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Heading {
    Head,
    Following,
    /// Zero speed (head and following coincide).
    ZeroSpeed,
}

impl Heading {
    /// "head", "following" or "zero speed".
    pub fn name(self) -> &'static str {
        match self {
            Heading::Head => "head",
            Heading::Following => "following",
            Heading::ZeroSpeed => "zero speed",
        }
    }
}

/// Encounter frequency in a deep-water wave of length λ at ship speed V [6.24]:
/// k = 2π/λ, ω = √(g k); head seas ω + kV, following seas |ω − kV|, zero speed ω.
pub fn encounter_frequency(wave_length_m: f64, speed_m_s: f64, heading: Heading) -> f64 {
    let k = 2.0 * PI / wave_length_m;
    let w = (G_M_S2 * k).sqrt();
    match heading {
        Heading::Head => w + k * speed_m_s,
        Heading::Following => (w - k * speed_m_s).abs(),
        Heading::ZeroSpeed => w,
    }
}

/// Velocity of the crests relative to the ship (signed, +x forward) for a heading: head seas
/// −(c + V), following seas c − V, zero speed −c, with the phase speed c = √(gλ/2π).
pub fn crest_velocity(wave_length_m: f64, speed_m_s: f64, heading: Heading) -> f64 {
    let c = (G_M_S2 * wave_length_m / (2.0 * PI)).sqrt();
    match heading {
        Heading::Head => -(c + speed_m_s),
        Heading::Following => c - speed_m_s,
        Heading::ZeroSpeed => -c,
    }
}

/// Deep-water wave length of the mean period of a sea of zero-crossing period Tz,
/// λ = g(1.0864·Tz)²/2π (MSC.1/Circ.1627 Level 2, the C1 wave cases).
pub fn wave_length_from_tz_m(tz_s: f64) -> f64 {
    let t1 = 1.0864 * tz_s;
    G_M_S2 * t1 * t1 / (2.0 * PI)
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

/// Composite Simpson rule with `n` panels (rounded up to even) on [a, b].
pub(crate) fn simpson<F: Fn(f64) -> f64>(f: F, a: f64, b: f64, n: usize) -> f64 {
    let n = n + n % 2;
    let h = (b - a) / n as f64;
    let mut s = f(a) + f(b);
    for i in 1..n {
        s += if i % 2 == 1 { 4.0 } else { 2.0 } * f(a + i as f64 * h);
    }
    s * h / 3.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn airy_relations_and_encounter() {
        let w = 0.5;
        let lam = wavelength_deep(w);
        assert!((omega_from_wavelength_deep(lam) - w).abs() < 1e-12);
        assert!((phase_speed_deep(w) - lam * w / (2.0 * PI)).abs() < 1e-12);
        // Head seas raise, following seas lower the encounter frequency; k V apart from ω.
        let (k, v) = (wave_number_deep(w), 5.0);
        let head = encounter_frequency(lam, v, Heading::Head);
        assert!((head - (w + k * v)).abs() < 1e-12);
        assert!(
            (encounter_frequency(lam, v, Heading::Following) - (w - k * v).abs()).abs() < 1e-12
        );
        assert!((encounter_frequency(lam, v, Heading::ZeroSpeed) - w).abs() < 1e-12);
        // a ship twice as fast as the waves it follows meets them at |ω − 2kc| = ω
        let c = phase_speed_deep(w);
        assert!((encounter_frequency(lam, 2.0 * c, Heading::Following) - w).abs() < 1e-12);
        // the crests pass at the encounter frequency: |u| = ω_e/k
        assert!((crest_velocity(lam, v, Heading::Head).abs() - head / k).abs() < 1e-9);
        // λ from Tz: deep-water wave length of the period 1.0864·Tz
        assert!(
            (wave_length_from_tz_m(8.0) - wavelength_deep(2.0 * PI / (1.0864 * 8.0))).abs() < 1e-9
        );
        assert_eq!(ramp(0.0, 50.0), 0.0);
        assert!((ramp(25.0, 50.0) - 0.5).abs() < 1e-12);
        assert_eq!(ramp(60.0, 50.0), 1.0);
    }
}
