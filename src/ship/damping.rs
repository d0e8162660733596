//! Measured roll damping in the ship file: `[damping]` for the whole ship and
//! `[condition.damping]` for one condition, in the forms `intact damping fit` prints
//! (from a roll-decay record). One form per table:
//!
//! * `b1_per_inertia_1_s` with `b2_per_inertia` — the linear + quadratic moment per unit total
//!   roll inertia I, M/I = (b1/I)·φ̇ + (b2/I)·φ̇|φ̇|; b1/I in 1/s at full scale, b2/I in 1/rad;
//!   both ≥ 0, not both 0 (an undamped model is `roll_damping_ratio = 0`);
//! * `zeta_table = [[amplitude_deg, zeta], …]` — the equivalent linear ratio against roll
//!   amplitude: at least two rows, amplitudes strictly increasing in (0°, 90°], 0 < ζ < 1. It is
//!   reduced once to its least-squares line ζ(φ) = ζ1 + (4/(3π))·(b2/I)·φ (φ in rad, the
//!   linear + quadratic model by equivalent linearisation, damping.rs), which must have
//!   ζ1 ≥ 0 and a slope ≥ 0;
//! * `source` (optional) — text naming the test, shown wherever the damping is reported.
//!
//! A condition's own table (or its `roll_damping_ratio`) takes precedence over the ship's;
//! a condition may not give both `roll_damping_ratio` and `[condition.damping]`.

use super::ctx::{Ctx, Rule};
use super::error::ShipError;
use super::raw::{RawDamping, S};
use crate::numeric::least_squares_line;
use serde::Serialize;
use std::f64::consts::PI;

/// Which table of the ship file the damping came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum DampingScope {
    /// `[damping]`, for every condition without its own.
    Ship,
    /// `[condition.damping]` of this condition.
    Condition,
}

/// One row of a ζ(φ) table.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, schemars::JsonSchema)]
pub struct ZetaRow {
    pub amplitude_deg: f64,
    pub zeta: f64,
}

/// The measured damping as given.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
#[serde(tag = "form", rename_all = "snake_case")]
pub enum MeasuredForm {
    /// b1/I (1/s, full scale) and b2/I (1/rad).
    LinearQuadratic {
        b1_per_inertia_1_s: f64,
        b2_per_inertia: f64,
    },
    /// ζ(φ) rows and their least-squares line ζ1 + (4/(3π))(b2/I)·φ.
    ZetaTable {
        rows: Vec<ZetaRow>,
        zeta1: f64,
        b2_per_inertia: f64,
    },
}

/// Measured roll damping of a condition, with the table it came from.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct MeasuredDamping {
    pub scope: DampingScope,
    #[serde(flatten)]
    pub form: MeasuredForm,
    /// The ship file's `source` text, if any.
    pub source: Option<String>,
}

impl MeasuredDamping {
    /// The ship-file key of the table (`damping` or `condition.damping`).
    pub fn table_key(&self) -> &'static str {
        match self.scope {
            DampingScope::Ship => "[damping]",
            DampingScope::Condition => "[condition.damping]",
        }
    }
}

/// Checks one `[damping]` / `[condition.damping]` table.
pub(super) fn check_damping(
    cx: &Ctx,
    raw: &S<RawDamping>,
    scope: DampingScope,
    condition: Option<&str>,
) -> Result<MeasuredDamping, ShipError> {
    let prefix = match scope {
        DampingScope::Ship => "damping",
        DampingScope::Condition => "condition.damping",
    };
    let key = |k: &str| format!("{prefix}.{k}");
    let r = raw.get_ref();
    let source = match &r.source {
        Some(s) if s.get_ref().trim().is_empty() => {
            return Err(cx.err(
                &key("source"),
                condition,
                Some(s.span()),
                "must not be empty",
            ))
        }
        Some(s) => Some(s.get_ref().trim().to_string()),
        None => None,
    };
    let form = match (&r.b1_per_inertia_1_s, &r.b2_per_inertia, &r.zeta_table) {
        (Some(_), _, Some(t)) | (_, Some(_), Some(t)) => {
            return Err(cx.err(
                &key("zeta_table"),
                condition,
                Some(t.span()),
                "give either b1_per_inertia_1_s and b2_per_inertia or zeta_table, not both",
            ))
        }
        (None, None, Some(t)) => zeta_table(cx, &key("zeta_table"), condition, t)?,
        (Some(b1), Some(b2), None) => {
            let b1v = cx.num(&key("b1_per_inertia_1_s"), condition, b1, Rule::NonNegative)?;
            let b2v = *b2.get_ref();
            if b2v.is_finite() && b2v < 0.0 {
                return Err(cx.err(
                    &key("b2_per_inertia"),
                    condition,
                    Some(b2.span()),
                    format!(
                        "must be ≥ 0, got {b2v}: negative quadratic damping feeds energy into large rolls; a negative b2 from a decay fit means the record is not free decay (use `damping fit --from/--to`)"
                    ),
                ));
            }
            let b2v = cx.num(&key("b2_per_inertia"), condition, b2, Rule::NonNegative)?;
            if b1v == 0.0 && b2v == 0.0 {
                return Err(cx.err(
                    &key("b1_per_inertia_1_s"),
                    condition,
                    Some(b1.span()),
                    "b1 and b2 are both 0: write `roll_damping_ratio = 0` in the condition for an undamped model",
                ));
            }
            MeasuredForm::LinearQuadratic {
                b1_per_inertia_1_s: b1v,
                b2_per_inertia: b2v,
            }
        }
        (Some(b1), None, None) => {
            return Err(cx.err(
                &key("b2_per_inertia"),
                condition,
                Some(b1.span()),
                "b1_per_inertia_1_s is given without b2_per_inertia (write b2_per_inertia = 0 for linear damping)",
            ))
        }
        (None, Some(b2), None) => {
            return Err(cx.err(
                &key("b1_per_inertia_1_s"),
                condition,
                Some(b2.span()),
                "b2_per_inertia is given without b1_per_inertia_1_s",
            ))
        }
        (None, None, None) => {
            return Err(cx.err(
                prefix,
                condition,
                Some(raw.span()),
                "the table gives no damping: write b1_per_inertia_1_s and b2_per_inertia, or zeta_table = [[amplitude_deg, zeta], …]",
            ))
        }
    };
    Ok(MeasuredDamping {
        scope,
        form,
        source,
    })
}

fn zeta_table(
    cx: &Ctx,
    key: &str,
    condition: Option<&str>,
    t: &S<Vec<Vec<f64>>>,
) -> Result<MeasuredForm, ShipError> {
    let fail = |why: String| Err(cx.err(key, condition, Some(t.span()), why));
    let rows = t.get_ref();
    if rows.len() < 2 {
        return fail(format!(
            "needs at least two rows [amplitude_deg, zeta], has {}",
            rows.len()
        ));
    }
    let mut out: Vec<ZetaRow> = Vec::with_capacity(rows.len());
    for (i, r) in rows.iter().enumerate() {
        let n = i + 1;
        let &[a, z] = r.as_slice() else {
            return fail(format!(
                "row {n} has {} numbers; each row is [amplitude_deg, zeta]",
                r.len()
            ));
        };
        if !(a.is_finite() && a > 0.0 && a <= 90.0) {
            return fail(format!("row {n}: amplitude {a}° must lie in (0, 90]"));
        }
        if !(z.is_finite() && z > 0.0 && z < 1.0) {
            return fail(format!("row {n}: ζ = {z} must lie in (0, 1)"));
        }
        if let Some(prev) = out.last() {
            if a <= prev.amplitude_deg {
                return fail(format!(
                    "row {n}: amplitude {a}° does not increase (row {i} has {}°); sort the rows by amplitude",
                    prev.amplitude_deg
                ));
            }
        }
        out.push(ZetaRow {
            amplitude_deg: a,
            zeta: z,
        });
    }
    let pts: Vec<(f64, f64)> = out
        .iter()
        .map(|r| (r.amplitude_deg.to_radians(), r.zeta))
        .collect();
    let line = least_squares_line(&pts).expect("two rows or more");
    if line.intercept < 0.0 || line.slope < 0.0 {
        return fail(format!(
            "its least-squares line ζ = {:.5} {:+.5}·φ (φ in rad) has a negative {}: the linear + quadratic model needs ζ1 ≥ 0 and ζ non-decreasing with amplitude; check the rows or give b1/b2",
            line.intercept,
            line.slope,
            if line.slope < 0.0 { "slope (ζ falls with amplitude)" } else { "linear part ζ1" }
        ));
    }
    Ok(MeasuredForm::ZetaTable {
        rows: out,
        zeta1: line.intercept,
        b2_per_inertia: 0.75 * PI * line.slope,
    })
}
