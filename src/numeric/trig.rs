//! sin and cos together, for the wave phase at every mesh vertex: Cody–Waite reduction by π/2
//! and Taylor polynomials on [−π/4, π/4] (truncation below 3·10⁻¹⁴ relative), several times
//! cheaper than the library's correctly rounded `sin_cos`. Valid for |x| < 2²⁰·π/2 ≈ 1.6·10⁶
//! (larger arguments fall back to the library).

/// (sin x, cos x).
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    const FRAC_2_PI: f64 = std::f64::consts::FRAC_2_PI;
    // π/2 split: the first 33 bits and the rest (fdlibm's pio2_1, pio2_1t).
    const PIO2_1: f64 = 1.570_796_326_734_125_6;
    const PIO2_1T: f64 = 6.077_100_506_506_192e-11;
    let n = (x * FRAC_2_PI).round();
    if n.abs() > 1_048_576.0 || !x.is_finite() {
        return x.sin_cos();
    }
    let r = (x - n * PIO2_1) - n * PIO2_1T;
    let r2 = r * r;
    let s = r
        * (1.0
            - r2 * (1.0 / 6.0
                - r2 * (1.0 / 120.0
                    - r2 * (1.0 / 5040.0
                        - r2 * (1.0 / 362_880.0
                            - r2 * (1.0 / 39_916_800.0 - r2 * (1.0 / 6_227_020_800.0)))))));
    let c = 1.0
        - r2 * (0.5
            - r2 * (1.0 / 24.0
                - r2 * (1.0 / 720.0
                    - r2 * (1.0 / 40_320.0
                        - r2 * (1.0 / 3_628_800.0
                            - r2 * (1.0 / 479_001_600.0 - r2 * (1.0 / 87_178_291_200.0)))))));
    match (n as i64).rem_euclid(4) {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_the_library_over_many_periods() {
        let mut worst: f64 = 0.0;
        let mut x = -5000.0;
        while x < 5000.0 {
            let (s, c) = sin_cos(x);
            let (s0, c0) = x.sin_cos();
            worst = worst.max((s - s0).abs()).max((c - c0).abs());
            x += 0.012_345_6;
        }
        assert!(worst < 1e-13, "largest difference {worst:e}");
        for x in [
            0.0,
            1e-300,
            -0.0,
            std::f64::consts::FRAC_PI_4,
            1e7,
            f64::NAN,
        ] {
            let (s, c) = sin_cos(x);
            let (s0, c0) = x.sin_cos();
            assert!(
                (s - s0).abs() < 1e-13 || (s.is_nan() && s0.is_nan()),
                "{x}: {s} vs {s0}"
            );
            assert!((c - c0).abs() < 1e-13 || (c.is_nan() && c0.is_nan()));
        }
    }
}
