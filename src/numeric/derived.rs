//! Round-off in derived quantities. A coefficient the tool computes from the hull (Cb, Cm,
//! Cw, ratios of lengths) is not user input: a value that leaves its closed range by a few
//! ulps is round-off, not a defect, and is taken at the bound. A larger excursion is a defect
//! of the calculation and stays an error at the caller.

/// Relative tolerance for round-off in a derived quantity: 10⁻⁹ (far above the ~10⁻¹⁵ of a
/// few floating-point operations, far below any physical difference).
pub const ROUND_OFF: f64 = 1e-9;

/// `value` if it lies in `[lo, hi]`; the nearer bound if it lies outside by no more than
/// [`ROUND_OFF`] of the range's magnitude; `None` otherwise (including NaN).
pub fn within_round_off(value: f64, lo: f64, hi: f64) -> Option<f64> {
    if !value.is_finite() {
        return None;
    }
    if (lo..=hi).contains(&value) {
        return Some(value);
    }
    let tol = ROUND_OFF * lo.abs().max(hi.abs()).max(1.0);
    if value > hi && value - hi <= tol {
        Some(hi)
    } else if value < lo && lo - value <= tol {
        Some(lo)
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_few_ulps_outside_are_the_bound_more_is_not() {
        let one_plus = 1.0 + 2.0 * f64::EPSILON; // 1.0000000000000004
        assert_eq!(within_round_off(1.0000000000000002, 0.0, 1.0), Some(1.0));
        assert_eq!(within_round_off(one_plus, 0.0, 1.0), Some(1.0));
        assert_eq!(within_round_off(-1e-17, 0.0, 1.0), Some(0.0));
        assert_eq!(within_round_off(0.97, 0.0, 1.0), Some(0.97));
        assert_eq!(within_round_off(1.001, 0.0, 1.0), None);
        assert_eq!(within_round_off(f64::NAN, 0.0, 1.0), None);
    }
}
