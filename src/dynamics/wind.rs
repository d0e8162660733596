//! Gusty wind (MSC.1/Circ.1627, dead ship Level 2): Davenport gust spectrum
//! S_v(ω) = 4 K U² X² / (ω (1 + X²)^{4/3}), X = 600 ω/(π U), K = 0.003 (same form as
//! MSC.1/Circ.1200), a seeded realisation U(t) = U + u(t), and a heeling moment ∝ U(t)².
//!
//! The variance of this spectrum is σ_u² = ∫ S_v dω = 6 K U² (substitute X: ∫ X(1+X²)^{-4/3} dX
//! = 3/2), i.e. σ_u/U = √0.018 ≈ 0.134.

use super::waves::irregular::Components;
use super::waves::WaveError;
use serde::Serialize;
use std::f64::consts::PI;

/// Davenport's surface drag coefficient used by the IMO texts.
pub const DAVENPORT_K: f64 = 0.003;

/// Davenport gust spectrum for mean wind speed `mean_m_s`, (m/s)²·s/rad.
pub fn davenport_density(omega: f64, mean_m_s: f64) -> f64 {
    if omega <= 0.0 {
        return 0.0;
    }
    let x = 600.0 * omega / (PI * mean_m_s);
    4.0 * DAVENPORT_K * mean_m_s * mean_m_s * x * x / (omega * (1.0 + x * x).powf(4.0 / 3.0))
}

/// A gust realisation about a mean wind speed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Gust {
    pub mean_m_s: f64,
    pub components: Components,
}

impl Gust {
    /// Band used by [`Gust::new`]: X ∈ [0.02, 200], i.e. ω = X π U/600. It holds 97 % of the
    /// variance: the fraction of 6KU² between X_lo and X_hi is (1+X_lo²)^{-1/3} − (1+X_hi²)^{-1/3},
    /// losing ≈ X_lo²/3 = 0.013 % below and ≈ X_hi^{-2/3} = 2.9 % above (periods of a few
    /// seconds at U = 26 m/s, far faster than roll).
    pub fn band(mean_m_s: f64) -> (f64, f64) {
        let f = PI * mean_m_s / 600.0;
        (0.02 * f, 200.0 * f)
    }

    /// Seeded realisation with `n` components in log-uniform bins of the band (the spectrum
    /// spans four decades): frequencies random within each bin, phases random.
    pub fn new(mean_m_s: f64, n: usize, seed: u64, stream: u64) -> Result<Self, WaveError> {
        if !(mean_m_s.is_finite() && mean_m_s > 0.0) {
            return Err(WaveError::NotPositive {
                name: "mean wind speed",
                value: mean_m_s,
            });
        }
        let (lo, hi) = Self::band(mean_m_s);
        // Realise in s = ln ω, where S_s(s) = ω S_v(ω): equal bins in s.
        if n == 0 {
            return Err(WaveError::NoComponents);
        }
        let mut c = Components::realise_in(
            |s| {
                let w = s.exp();
                w * davenport_density(w, mean_m_s)
            },
            lo.ln(),
            hi.ln(),
            n,
            seed,
            stream,
        );
        for w in c.omega.iter_mut() {
            *w = w.exp();
        }
        Ok(Self {
            mean_m_s,
            components: c,
        })
    }

    #[cfg(test)]
    /// Wind speed U + u(t).
    pub fn speed(&self, t: f64) -> f64 {
        self.mean_m_s + self.components.value(t)
    }

    /// `n` samples of the speed at t = k·dt.
    pub fn sample_speed(&self, dt: f64, n: usize) -> Vec<f64> {
        let w = vec![1.0; self.components.omega.len()];
        let mut v = self.components.sample_weighted(&w, dt, n, 0.0);
        for x in v.iter_mut() {
            *x += self.mean_m_s;
        }
        v
    }
}

#[cfg(test)]
/// Heeling moment for wind speed `u`, given the moment `mean_moment_nm` at the mean speed:
/// M = M_mean (u/U)² (forces ½ρ C A u², Matusiak, Dynamics of a Rigid Ship, eqs. (5.70)–(5.73)).
#[inline]
pub fn heeling_moment(mean_moment_nm: f64, u: f64, mean_m_s: f64) -> f64 {
    let r = u / mean_m_s;
    mean_moment_nm * r * r
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spectrum_variance_is_six_k_u_squared() {
        let u = 26.0;
        // Integrate in ln ω over X ∈ [1e-4, 1e8] (tail above: (1e8)^{-2/3} ≈ 5e-6 of the total).
        let f = PI * u / 600.0;
        let (a, b) = ((1e-4 * f).ln(), (1e8 * f).ln());
        let var = crate::dynamics::waves::simpson(
            |s| {
                let w = s.exp();
                w * davenport_density(w, u)
            },
            a,
            b,
            40_000,
        );
        assert!(
            (var / (6.0 * DAVENPORT_K * u * u) - 1.0).abs() < 1e-3,
            "{var}"
        );
    }

    #[test]
    fn realisation_is_reproducible_and_has_the_band_variance() {
        let g1 = Gust::new(20.0, 400, 7, 3).unwrap();
        let g2 = Gust::new(20.0, 400, 7, 3).unwrap();
        assert_eq!(g1, g2);
        // Σ A²/2 = the band's share of 6KU²: 1 − 200^{-2/3}·… ≈ 0.97 (analytic band fraction
        // (1+X_lo²)^{-1/3} − (1+X_hi²)^{-1/3}).
        let frac =
            (1.0f64 + 0.02 * 0.02).powf(-1.0 / 3.0) - (1.0f64 + 200.0 * 200.0).powf(-1.0 / 3.0);
        let expect = frac * 6.0 * DAVENPORT_K * 400.0;
        assert!((g1.components.variance() / expect - 1.0).abs() < 0.02);
        assert!((heeling_moment(10.0, 30.0, 20.0) - 22.5).abs() < 1e-12);
        let v = g1.sample_speed(0.25, 10);
        assert!((v[3] - g1.speed(0.75)).abs() < 1e-10);
    }
}
