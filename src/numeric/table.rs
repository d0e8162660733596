//! One-dimensional tables interpolated linearly and clamped at their ends, as the IS Code
//! prescribes for its X1, X2, k and s tables (2.3.4: "intermediate values by linear
//! interpolation"). Whether a look-up was clamped is returned, never hidden.

use thiserror::Error;

#[derive(Debug, Error, PartialEq)]
pub enum TableError {
    #[error("table needs at least one row")]
    Empty,
    #[error("argument column must be strictly increasing (row {row})")]
    NotIncreasing { row: usize },
    #[error("table has {args} arguments but {values} values")]
    LengthMismatch { args: usize, values: usize },
    #[error("table entry at row {row} is not a finite number")]
    NotFinite { row: usize },
}

#[derive(Debug, Clone, PartialEq)]
pub struct LinearTable {
    args: Vec<f64>,
    values: Vec<f64>,
}

/// A look-up result: the value, and whether the argument lay outside the table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lookup {
    pub value: f64,
    pub clamped: bool,
}

impl LinearTable {
    pub fn new(args: Vec<f64>, values: Vec<f64>) -> Result<Self, TableError> {
        if args.is_empty() {
            return Err(TableError::Empty);
        }
        if args.len() != values.len() {
            return Err(TableError::LengthMismatch {
                args: args.len(),
                values: values.len(),
            });
        }
        for (row, (a, v)) in args.iter().zip(&values).enumerate() {
            if !a.is_finite() || !v.is_finite() {
                return Err(TableError::NotFinite { row });
            }
        }
        if let Some(row) = args.windows(2).position(|w| w[1] <= w[0]) {
            return Err(TableError::NotIncreasing { row: row + 1 });
        }
        Ok(Self { args, values })
    }

    pub fn args(&self) -> &[f64] {
        &self.args
    }

    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// Linear interpolation, end rows beyond the ends.
    pub fn lookup(&self, x: f64) -> Lookup {
        let n = self.args.len();
        if x <= self.args[0] {
            return Lookup {
                value: self.values[0],
                clamped: x < self.args[0],
            };
        }
        if x >= self.args[n - 1] {
            return Lookup {
                value: self.values[n - 1],
                clamped: x > self.args[n - 1],
            };
        }
        let i = self.args.partition_point(|a| *a <= x) - 1;
        let t = (x - self.args[i]) / (self.args[i + 1] - self.args[i]);
        Lookup {
            value: self.values[i] + t * (self.values[i + 1] - self.values[i]),
            clamped: false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_and_clamps() {
        let t = LinearTable::new(vec![0.45, 0.5, 0.55], vec![0.75, 0.82, 0.89]).unwrap();
        assert!((t.lookup(0.525).value - 0.855).abs() < 1e-12);
        assert_eq!(
            t.lookup(0.3),
            Lookup {
                value: 0.75,
                clamped: true
            }
        );
        assert_eq!(
            t.lookup(0.9),
            Lookup {
                value: 0.89,
                clamped: true
            }
        );
        assert_eq!(
            t.lookup(0.5),
            Lookup {
                value: 0.82,
                clamped: false
            }
        );
    }

    #[test]
    fn refuses_unsorted() {
        assert_eq!(
            LinearTable::new(vec![1.0, 1.0], vec![0.0, 0.0]),
            Err(TableError::NotIncreasing { row: 1 })
        );
    }
}
