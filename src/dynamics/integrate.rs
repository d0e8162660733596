//! Time integrators on nalgebra fixed-size state vectors.
//!
//! Classical fourth-order Runge–Kutta: the global error of a fixed-step run falls as h⁴
//! (halving the step divides it by 16).

use nalgebra::SVector;

/// One classical RK4 step of `y' = f(t, y)` from `t` with step `h`.
pub fn rk4_step<const N: usize, F>(
    f: &mut F,
    t: f64,
    y: &SVector<f64, N>,
    h: f64,
) -> SVector<f64, N>
where
    F: FnMut(f64, &SVector<f64, N>) -> SVector<f64, N>,
{
    let k1 = f(t, y);
    let k2 = f(t + 0.5 * h, &(y + k1 * (0.5 * h)));
    let k3 = f(t + 0.5 * h, &(y + k2 * (0.5 * h)));
    let k4 = f(t + h, &(y + k3 * h));
    y + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector2;

    /// Harmonic oscillator x'' = −x from (1, 0): exact x = cos t.
    fn error_at_pi(steps: usize) -> f64 {
        let h = std::f64::consts::PI / steps as f64;
        let mut y = Vector2::new(1.0, 0.0);
        let mut f = |_t: f64, y: &Vector2<f64>| Vector2::new(y[1], -y[0]);
        for i in 0..steps {
            y = rk4_step(&mut f, i as f64 * h, &y, h);
        }
        (y - Vector2::new(-1.0, 0.0)).norm()
    }

    #[test]
    fn halving_the_step_divides_the_error_by_sixteen() {
        let ratio = error_at_pi(50) / error_at_pi(100);
        assert!((ratio - 16.0).abs() < 0.5, "ratio {ratio}");
    }
}
