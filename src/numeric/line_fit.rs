//! Least-squares straight line y = intercept + slope·x.

/// A fitted line.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Line {
    pub intercept: f64,
    pub slope: f64,
}

impl Line {
    #[cfg(test)]
    pub fn at(&self, x: f64) -> f64 {
        self.intercept + self.slope * x
    }
}

/// Ordinary least squares through the points `(x, y)` (normal equations). With every x
/// equal (or a single point) the slope is undefined and the line is flat at the mean of y;
/// `None` for no points.
pub fn least_squares_line(points: &[(f64, f64)]) -> Option<Line> {
    if points.is_empty() {
        return None;
    }
    let k = points.len() as f64;
    let (sx, sy) = points
        .iter()
        .fold((0.0, 0.0), |a, p| (a.0 + p.0, a.1 + p.1));
    let (sxx, sxy) = points
        .iter()
        .fold((0.0, 0.0), |a, p| (a.0 + p.0 * p.0, a.1 + p.0 * p.1));
    let det = k * sxx - sx * sx;
    Some(if det.abs() > 1e-300 {
        Line {
            intercept: (sy * sxx - sx * sxy) / det,
            slope: (k * sxy - sx * sy) / det,
        }
    } else {
        Line {
            intercept: sy / k,
            slope: 0.0,
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_line_is_recovered_and_degenerate_cases_are_flat() {
        let pts: Vec<(f64, f64)> = (0..5).map(|i| (i as f64, 2.0 - 0.5 * i as f64)).collect();
        let l = least_squares_line(&pts).unwrap();
        assert!((l.intercept - 2.0).abs() < 1e-12 && (l.slope + 0.5).abs() < 1e-12);
        assert!((l.at(4.0) - 0.0).abs() < 1e-12);
        // Symmetric scatter about y = 1 + x: residuals cancel.
        let l = least_squares_line(&[(0.0, 1.1), (0.0, 0.9), (1.0, 2.1), (1.0, 1.9)]).unwrap();
        assert!((l.intercept - 1.0).abs() < 1e-12 && (l.slope - 1.0).abs() < 1e-12);
        let flat = least_squares_line(&[(3.0, 1.0), (3.0, 2.0)]).unwrap();
        assert_eq!((flat.intercept, flat.slope), (1.5, 0.0));
        assert!(least_squares_line(&[]).is_none());
    }
}
