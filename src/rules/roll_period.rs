//! The natural roll period of IS Code 2008 Part A 2.3.4: T = 2·C·B/√GM with
//! C = 0.373 + 0.023·(B/d) − 0.043·(Lwl/100). One formula for the weather criterion (its
//! rule file gives the constants) and for every roll model of the dynamics.

use serde::Serialize;

/// The constants of T = factor·C·B/√GM, C = c_constant + c_b_over_d·(B/d) + c_lwl·(Lwl/100).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RollPeriodFormula {
    pub factor: f64,
    pub c_constant: f64,
    pub c_b_over_d: f64,
    pub c_lwl: f64,
}

impl RollPeriodFormula {
    /// The Code's own constants (IS Code 2008 Part A 2.3.4).
    pub const IS_CODE_2008: Self = Self {
        factor: 2.0,
        c_constant: 0.373,
        c_b_over_d: 0.023,
        c_lwl: -0.043,
    };

    /// C at breadth B, mean moulded draft d and waterline length Lwl (m).
    pub fn c_coefficient(&self, breadth_m: f64, draft_m: f64, lwl_m: f64) -> f64 {
        self.c_constant + self.c_b_over_d * (breadth_m / draft_m) + self.c_lwl * lwl_m / 100.0
    }

    /// T in seconds for C and GM (m); `None` when GM is not positive (the formula needs
    /// GM > 0).
    pub fn period_s(&self, c: f64, breadth_m: f64, gm_m: f64) -> Option<f64> {
        (gm_m > 0.0).then(|| self.factor * c * breadth_m / gm_m.sqrt())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The S175 at its design draft (B 25.4 m, d 9.5 m, Lwl ≈ 177.8 m) with GM 0.99 m:
    /// C = 0.373 + 0.023·2.674 − 0.043·1.778 = 0.35805, T = 2·0.35805·25.4/√0.99 = 18.28 s.
    #[test]
    fn the_code_formula() {
        let f = RollPeriodFormula::IS_CODE_2008;
        let c = f.c_coefficient(25.4, 9.5, 177.8);
        let want_c = 0.373 + 0.023 * 25.4 / 9.5 - 0.043 * 1.778;
        assert!((c - want_c).abs() < 1e-15, "{c}");
        let t = f.period_s(c, 25.4, 0.99).unwrap();
        assert!(
            (t - 2.0 * want_c * 25.4 / 0.99f64.sqrt()).abs() < 1e-12,
            "{t}"
        );
        assert!((t - 18.28).abs() < 0.01, "{t}");
        assert_eq!(f.period_s(c, 25.4, 0.0), None);
        assert_eq!(f.period_s(c, 25.4, f64::NAN), None);
    }
}
