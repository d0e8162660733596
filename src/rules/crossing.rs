//! Reading a GZ curve against a heeling lever: intercepts, the static heel and the maximum
//! over an interval, on the curve's own interpolant (hydrostatics/curve.rs).

use crate::hydrostatics::GzCurve;

/// First heel at or above `from_deg` (up to the curve's end) where `GZ(φ) − lever(φ)` is zero
/// or changes sign; `None` if it does not in the computed range.
pub(crate) fn first_intercept_up(
    curve: &GzCurve,
    from_deg: f64,
    lever: impl Fn(f64) -> f64,
) -> Option<f64> {
    scan(curve, from_deg, lever, false)
}

/// As [`first_intercept_up`], towards decreasing heel.
pub(crate) fn first_intercept_down(
    curve: &GzCurve,
    from_deg: f64,
    lever: impl Fn(f64) -> f64,
) -> Option<f64> {
    scan(curve, from_deg, lever, true)
}

fn scan(curve: &GzCurve, from_deg: f64, lever: impl Fn(f64) -> f64, down: bool) -> Option<f64> {
    curve.first_crossing_with(from_deg, lever, down)
}

/// Heel of static equilibrium nearest upright (GZ = 0): 0 when GZ(0) = 0, otherwise the first
/// zero on the side GZ(0) pushes the ship to. `None` when not in the computed range.
pub(crate) fn static_heel_deg(curve: &GzCurve) -> Option<f64> {
    let g0 = curve.gz_at_deg(0.0)?;
    if g0 == 0.0 {
        Some(0.0)
    } else if g0 < 0.0 {
        first_intercept_up(curve, 0.0, |_| 0.0)
    } else {
        first_intercept_down(curve, 0.0, |_| 0.0)
    }
}

/// The largest GZ on `[from_deg, to_deg]` and where it occurs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct MaxOnInterval {
    pub at_deg: f64,
    pub gz_m: f64,
}

/// Maximum of GZ on `[from_deg, to_deg]` (both inside the curve range).
pub(crate) fn max_on(curve: &GzCurve, from_deg: f64, to_deg: f64) -> Option<MaxOnInterval> {
    let mut xs: Vec<f64> = vec![from_deg];
    for w in curve.heel_deg.windows(2) {
        for j in 0..4 {
            let x = w[0] + (w[1] - w[0]) * j as f64 / 4.0;
            if x > from_deg && x < to_deg {
                xs.push(x);
            }
        }
    }
    xs.push(to_deg);
    let vals: Vec<f64> = xs
        .iter()
        .map(|x| curve.gz_at_deg(*x))
        .collect::<Option<_>>()?;
    let (i, _) =
        vals.iter().enumerate().fold(
            (0, f64::NEG_INFINITY),
            |b, (i, v)| if *v > b.1 { (i, *v) } else { b },
        );
    let (mut a, mut b) = (xs[i.saturating_sub(1)], xs[(i + 1).min(xs.len() - 1)]);
    let g = |x: f64| curve.gz_at_deg(x).unwrap_or(f64::NEG_INFINITY);
    let r = 0.5 * (5f64.sqrt() - 1.0);
    for _ in 0..100 {
        let c = b - r * (b - a);
        let d = a + r * (b - a);
        if g(c) > g(d) {
            b = d;
        } else {
            a = c;
        }
    }
    let x = 0.5 * (a + b);
    Some(if g(x) >= vals[i] {
        MaxOnInterval {
            at_deg: x,
            gz_m: g(x),
        }
    } else {
        MaxOnInterval {
            at_deg: xs[i],
            gz_m: vals[i],
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rules::kinds::testing::sin2_curve;

    #[test]
    fn intercepts_of_a_constant_lever() {
        // 0.5 sin 2φ = 0.25 at φ = 15° and 75°
        let c = sin2_curve(0.5);
        let up = first_intercept_up(&c, 0.0, |_| 0.25).unwrap();
        assert!((up - 15.0).abs() < 1e-5);
        let next = first_intercept_up(&c, up + 1e-6, |_| 0.25).unwrap();
        assert!((next - 75.0).abs() < 1e-5);
        let down = first_intercept_down(&c, 0.0, |_| -0.25).unwrap();
        assert!((down + 15.0).abs() < 1e-5);
        assert_eq!(first_intercept_up(&c, 0.0, |_| 0.6), None);
        assert_eq!(static_heel_deg(&c), Some(0.0));
        let m = max_on(&c, 0.0, 90.0).unwrap();
        assert!((m.at_deg - 45.0).abs() < 1e-3 && (m.gz_m - 0.5).abs() < 1e-6);
    }
}
