//! Shape-preserving piecewise-cubic Hermite interpolation.
//!
//! Slopes are the three-point (parabolic) estimates, limited by the Fritsch–Carlson
//! conditions so that the interpolant never overshoots the data between two points: on an
//! interval where the data are monotone the cubic is monotone, and at a local extremum of the
//! data the slope is set to zero. Integrals are exact for the interpolant (Hermite cubic
//! integrated in closed form).

/// A shape-preserving cubic through `(x_i, y_i)`, `x` strictly increasing.
#[derive(Debug, Clone, PartialEq)]
pub struct ShapePreservingCubic {
    x: Vec<f64>,
    y: Vec<f64>,
    slope: Vec<f64>,
}

impl ShapePreservingCubic {
    /// Builds the interpolant. Returns `None` when fewer than two points are given, the
    /// lengths differ, a value is not finite, or `x` is not strictly increasing.
    pub fn new(x: &[f64], y: &[f64]) -> Option<Self> {
        let n = x.len();
        if n < 2 || y.len() != n {
            return None;
        }
        if x.iter().chain(y).any(|v| !v.is_finite()) || x.windows(2).any(|w| w[1] <= w[0]) {
            return None;
        }
        let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
        let d: Vec<f64> = (0..n - 1).map(|i| (y[i + 1] - y[i]) / h[i]).collect();
        let mut m = vec![0.0; n];
        if n == 2 {
            m[0] = d[0];
            m[1] = d[0];
        } else {
            for i in 1..n - 1 {
                m[i] = (h[i] * d[i - 1] + h[i - 1] * d[i]) / (h[i - 1] + h[i]);
            }
            m[0] = ((2.0 * h[0] + h[1]) * d[0] - h[0] * d[1]) / (h[0] + h[1]);
            m[n - 1] = ((2.0 * h[n - 2] + h[n - 3]) * d[n - 2] - h[n - 2] * d[n - 3])
                / (h[n - 2] + h[n - 3]);
        }
        // Fritsch–Carlson limiting.
        for i in 0..n {
            let left = if i > 0 { Some(d[i - 1]) } else { None };
            let right = if i < n - 1 { Some(d[i]) } else { None };
            match (left, right) {
                (Some(l), Some(r)) if l * r <= 0.0 => m[i] = 0.0,
                _ => {}
            }
            for s in [left, right].into_iter().flatten() {
                if s == 0.0 || m[i] * s < 0.0 {
                    m[i] = 0.0;
                } else if m[i] / s > 3.0 {
                    m[i] = 3.0 * s;
                }
            }
        }
        Some(Self {
            x: x.to_vec(),
            y: y.to_vec(),
            slope: m,
        })
    }

    pub fn x(&self) -> &[f64] {
        &self.x
    }

    pub fn y(&self) -> &[f64] {
        &self.y
    }

    /// First and last abscissa.
    pub fn domain(&self) -> (f64, f64) {
        (self.x[0], *self.x.last().unwrap())
    }

    fn interval(&self, t: f64) -> usize {
        match self.x.binary_search_by(|v| v.partial_cmp(&t).unwrap()) {
            Ok(i) => i.min(self.x.len() - 2),
            Err(0) => 0,
            Err(i) => (i - 1).min(self.x.len() - 2),
        }
    }

    /// Value at `t`; `None` outside the domain (no extrapolation).
    pub fn eval(&self, t: f64) -> Option<f64> {
        let (a, b) = self.domain();
        if !(t >= a && t <= b) {
            return None;
        }
        let i = self.interval(t);
        Some(self.eval_in(i, t))
    }

    /// Derivative at `t`; `None` outside the domain.
    pub fn derivative(&self, t: f64) -> Option<f64> {
        let (a, b) = self.domain();
        if !(t >= a && t <= b) {
            return None;
        }
        let i = self.interval(t);
        let h = self.x[i + 1] - self.x[i];
        let s = (t - self.x[i]) / h;
        let (y0, y1, m0, m1) = (self.y[i], self.y[i + 1], self.slope[i], self.slope[i + 1]);
        let dh00 = 6.0 * s * s - 6.0 * s;
        let dh10 = 3.0 * s * s - 4.0 * s + 1.0;
        let dh01 = -dh00;
        let dh11 = 3.0 * s * s - 2.0 * s;
        Some((dh00 * y0 + dh01 * y1) / h + dh10 * m0 + dh11 * m1)
    }

    fn eval_in(&self, i: usize, t: f64) -> f64 {
        let h = self.x[i + 1] - self.x[i];
        let s = (t - self.x[i]) / h;
        let (y0, y1, m0, m1) = (self.y[i], self.y[i + 1], self.slope[i], self.slope[i + 1]);
        let s2 = s * s;
        let s3 = s2 * s;
        (2.0 * s3 - 3.0 * s2 + 1.0) * y0
            + (s3 - 2.0 * s2 + s) * h * m0
            + (-2.0 * s3 + 3.0 * s2) * y1
            + (s3 - s2) * h * m1
    }

    /// ∫ from `x[i]` to `t` within interval `i` of the Hermite cubic, closed form.
    fn partial_integral(&self, i: usize, t: f64) -> f64 {
        let h = self.x[i + 1] - self.x[i];
        let s = (t - self.x[i]) / h;
        let (y0, y1, m0, m1) = (self.y[i], self.y[i + 1], self.slope[i], self.slope[i + 1]);
        let s2 = s * s;
        let s3 = s2 * s;
        let s4 = s3 * s;
        let h00 = 0.5 * s4 - s3 + s;
        let h10 = 0.25 * s4 - 2.0 / 3.0 * s3 + 0.5 * s2;
        let h01 = -0.5 * s4 + s3;
        let h11 = 0.25 * s4 - 1.0 / 3.0 * s3;
        h * (h00 * y0 + h10 * h * m0 + h01 * y1 + h11 * h * m1)
    }

    /// ∫ₐᵇ of the interpolant (exact for the cubic); `None` if a limit is outside the domain.
    /// Reversed limits give the negative integral.
    pub fn integral(&self, a: f64, b: f64) -> Option<f64> {
        if b < a {
            return self.integral(b, a).map(|v| -v);
        }
        let (lo, hi) = self.domain();
        if !(a >= lo && b <= hi) {
            return None;
        }
        let ia = self.interval(a);
        let ib = self.interval(b);
        if ia == ib {
            return Some(self.partial_integral(ia, b) - self.partial_integral(ia, a));
        }
        let mut sum = self.partial_integral(ia, self.x[ia + 1]) - self.partial_integral(ia, a);
        for i in ia + 1..ib {
            sum += self.partial_integral(i, self.x[i + 1]);
        }
        sum += self.partial_integral(ib, b);
        Some(sum)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reproduces_a_parabola_exactly_inside() {
        let x: Vec<f64> = (0..11).map(|i| i as f64 * 0.1).collect();
        let y: Vec<f64> = x.iter().map(|v| v * v).collect();
        let p = ShapePreservingCubic::new(&x, &y).unwrap();
        // Parabolic slopes are exact for a quadratic, so the Hermite cubic is the parabola.
        for k in 0..=100 {
            let t = k as f64 * 0.01;
            assert!((p.eval(t).unwrap() - t * t).abs() < 1e-12, "t = {t}");
        }
        assert!((p.integral(0.0, 1.0).unwrap() - 1.0 / 3.0).abs() < 1e-12);
        assert!(
            (p.integral(0.15, 0.73).unwrap() - (0.73f64.powi(3) - 0.15f64.powi(3)) / 3.0).abs()
                < 1e-12
        );
    }

    #[test]
    fn never_overshoots_a_step() {
        let x = [0.0, 1.0, 2.0, 3.0, 4.0];
        let y = [0.0, 0.0, 1.0, 1.0, 1.0];
        let p = ShapePreservingCubic::new(&x, &y).unwrap();
        for k in 0..=400 {
            let v = p.eval(k as f64 * 0.01).unwrap();
            assert!((-1e-15..=1.0 + 1e-15).contains(&v), "overshoot {v}");
        }
    }

    #[test]
    fn refuses_bad_abscissae_and_extrapolation() {
        assert!(ShapePreservingCubic::new(&[0.0, 0.0], &[1.0, 2.0]).is_none());
        assert!(ShapePreservingCubic::new(&[0.0, 1.0], &[1.0, f64::NAN]).is_none());
        let p = ShapePreservingCubic::new(&[0.0, 1.0], &[1.0, 2.0]).unwrap();
        assert!(p.eval(1.5).is_none());
        assert!(p.integral(-0.1, 0.5).is_none());
    }
}
