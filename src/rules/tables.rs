//! The four tables of the roll-amplitude formula (IS Code 2008 Part A 2.3.4: X1 against
//! B/d, X2 against CB, k against Ak·100/(Lwl·B), s against T), read from the rule file.
//! Linear between rows, end rows beyond the ends; every look-up reports whether it clamped.

use super::error::RuleError;
use super::source::Params;
use crate::numeric::LinearTable;
use serde::Serialize;

/// The rule file's tables.
#[derive(Debug, Clone, PartialEq)]
pub struct RollTables {
    pub x1: LinearTable,
    pub x2: LinearTable,
    pub k: LinearTable,
    pub s: LinearTable,
}

/// Rule-file keys of the tables, rows `[[argument, value], ...]`.
pub const TABLE_KEYS: [&str; 4] = ["x1_table", "x2_table", "k_table", "s_table"];

/// One look-up as reported: argument, value and whether the argument lay outside the table.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, schemars::JsonSchema)]
pub struct TableLookup {
    pub argument: f64,
    pub value: f64,
    pub clamped: bool,
}

pub(crate) fn lookup(table: &LinearTable, argument: f64) -> TableLookup {
    let l = table.lookup(argument);
    TableLookup {
        argument,
        value: l.value,
        clamped: l.clamped,
    }
}

impl RollTables {
    pub(crate) fn from_params(p: &Params) -> Result<Self, RuleError> {
        // Every argument (B/d, CB, Ak ratio, T) is non-negative, every factor positive.
        let factors = |key| p.table_within(key, [0.0, f64::MAX], f64::MIN_POSITIVE);
        Ok(Self {
            x1: factors("x1_table")?,
            x2: factors("x2_table")?,
            k: factors("k_table")?,
            s: factors("s_table")?,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// IS Code 2008 Part A 2.3.4 table s, typed here.
    fn s_table() -> LinearTable {
        LinearTable::new(
            vec![6.0, 7.0, 8.0, 12.0, 14.0, 16.0, 18.0, 20.0],
            vec![0.100, 0.098, 0.093, 0.065, 0.053, 0.044, 0.038, 0.035],
        )
        .unwrap()
    }

    #[test]
    fn interpolates_between_rows_and_clamps_at_ends() {
        let t = s_table();
        // T = 10 s: halfway between 8 s (0.093) and 12 s (0.065)
        let l = lookup(&t, 10.0);
        assert!((l.value - 0.079).abs() < 1e-12 && !l.clamped);
        assert_eq!(lookup(&t, 4.0).value, 0.100);
        assert!(lookup(&t, 4.0).clamped);
        assert_eq!(lookup(&t, 25.0).value, 0.035);
        assert!(lookup(&t, 25.0).clamped);
        // exactly on the end rows is not a clamp
        assert!(!lookup(&t, 20.0).clamped && !lookup(&t, 6.0).clamped);
    }
}
