//! A rule file's text and path, and the spanned TOML tables read from it: byte spans become
//! line numbers and key-level errors, so a bad value is reported where it is written.

use super::angle::{deg_text, AngleExpr, RULE_HEEL_RANGE_DEG};
use super::error::RuleError;
use crate::numeric::LinearTable;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use toml::Spanned;

/// One TOML table with the span of every key and value.
pub(crate) type RawTable = BTreeMap<Spanned<String>, Spanned<toml::Value>>;

/// A rule file as read.
pub(crate) struct Source {
    pub path: PathBuf,
    pub text: String,
}

impl Source {
    /// 1-based line and column of a byte offset.
    pub fn line_col(&self, offset: usize) -> (usize, usize) {
        let before = &self.text[..offset.min(self.text.len())];
        let line = before.matches('\n').count() + 1;
        let col = before.len() - before.rfind('\n').map(|i| i + 1).unwrap_or(0) + 1;
        (line, col)
    }

    pub fn line(&self, offset: usize) -> usize {
        self.line_col(offset).0
    }
}

/// The keys of one criterion table, read with their lines.
pub(crate) struct Params<'a> {
    pub src: &'a Source,
    pub table: &'a RawTable,
    /// Line of the table header (for missing keys).
    pub line: usize,
    /// "criterion `ID` (kind `area`)", used in messages.
    pub context: String,
}

impl<'a> Params<'a> {
    fn entry(&self, key: &str) -> Option<(&'a Spanned<String>, &'a Spanned<toml::Value>)> {
        self.table.iter().find(|(k, _)| k.get_ref() == key)
    }

    fn bad(&self, key: &str, value: &Spanned<toml::Value>, message: String) -> RuleError {
        RuleError::BadValue {
            path: self.src.path.clone(),
            line: self.src.line(value.span().start),
            key: key.to_string(),
            context: self.context.clone(),
            message,
        }
    }

    fn missing(&self, key: &str) -> RuleError {
        RuleError::MissingKey {
            path: self.src.path.clone(),
            line: self.line,
            key: key.to_string(),
            context: self.context.clone(),
        }
    }

    /// Refuses any key not in `known`, naming its line and the known keys.
    pub fn check_keys(&self, known: &[&'static str]) -> Result<(), RuleError> {
        for k in self.table.keys() {
            if !known.contains(&k.get_ref().as_str()) {
                return Err(RuleError::UnknownKey {
                    path: self.src.path.clone(),
                    line: self.src.line(k.span().start),
                    key: k.get_ref().clone(),
                    context: self.context.clone(),
                    known: known.to_vec(),
                });
            }
        }
        Ok(())
    }

    pub fn has(&self, key: &str) -> bool {
        self.entry(key).is_some()
    }

    /// Line where `key` is written (or the table header when absent).
    pub fn line_of(&self, key: &str) -> usize {
        self.entry(key)
            .map(|(k, _)| self.src.line(k.span().start))
            .unwrap_or(self.line)
    }

    pub fn opt_string(&self, key: &str) -> Result<Option<String>, RuleError> {
        match self.entry(key) {
            None => Ok(None),
            Some((_, v)) => match v.get_ref() {
                toml::Value::String(s) => Ok(Some(s.clone())),
                other => Err(self.bad(
                    key,
                    v,
                    format!("expected a string, found {}", other.type_str()),
                )),
            },
        }
    }

    pub fn string(&self, key: &str) -> Result<String, RuleError> {
        self.opt_string(key)?.ok_or_else(|| self.missing(key))
    }

    /// A string that must be one of `allowed`.
    pub fn choice(&self, key: &str, allowed: &[&'static str]) -> Result<&'static str, RuleError> {
        let s = self.string(key)?;
        allowed.iter().find(|a| **a == s).copied().ok_or_else(|| {
            let (_, v) = self.entry(key).expect("present");
            self.bad(
                key,
                v,
                format!("`{s}` is not one of: {}", allowed.join(", ")),
            )
        })
    }

    fn number_of(
        &self,
        key: &str,
        v: &Spanned<toml::Value>,
        x: &toml::Value,
    ) -> Result<f64, RuleError> {
        let n = match x {
            toml::Value::Integer(i) => *i as f64,
            toml::Value::Float(f) => *f,
            other => {
                return Err(self.bad(
                    key,
                    v,
                    format!("expected a number, found {}", other.type_str()),
                ))
            }
        };
        if n.is_finite() {
            Ok(n)
        } else {
            Err(self.bad(
                key,
                v,
                "must be a finite number (infinite and not-a-number values are refused)".into(),
            ))
        }
    }

    pub fn opt_f64(&self, key: &str) -> Result<Option<f64>, RuleError> {
        match self.entry(key) {
            None => Ok(None),
            Some((_, v)) => self.number_of(key, v, v.get_ref()).map(Some),
        }
    }

    pub fn f64(&self, key: &str) -> Result<f64, RuleError> {
        self.opt_f64(key)?.ok_or_else(|| self.missing(key))
    }

    /// A number that must be > 0.
    pub fn positive(&self, key: &str) -> Result<f64, RuleError> {
        let x = self.f64(key)?;
        if x > 0.0 {
            Ok(x)
        } else {
            let (_, v) = self.entry(key).expect("present");
            Err(self.bad(key, v, format!("must be greater than zero, found {x}")))
        }
    }

    /// Two numbers `[low, high]` with low ≤ high.
    pub fn range(&self, key: &str) -> Result<[f64; 2], RuleError> {
        let (_, v) = self.entry(key).ok_or_else(|| self.missing(key))?;
        let arr = match v.get_ref() {
            toml::Value::Array(a) if a.len() == 2 => a,
            _ => return Err(self.bad(key, v, "expected two numbers [low, high]".into())),
        };
        let lo = self.number_of(key, v, &arr[0])?;
        let hi = self.number_of(key, v, &arr[1])?;
        if lo > hi {
            return Err(self.bad(key, v, format!("low {lo} is above high {hi}")));
        }
        Ok([lo, hi])
    }

    /// An angle: a number of degrees or an expression string (see `angle.rs`), that can lie
    /// within [`RULE_HEEL_RANGE_DEG`] for some ship.
    pub fn opt_angle(&self, key: &str) -> Result<Option<AngleExpr>, RuleError> {
        let Some((_, v)) = self.entry(key) else {
            return Ok(None);
        };
        let expr = match v.get_ref() {
            toml::Value::String(s) => {
                AngleExpr::parse(s).map_err(|e| self.bad(key, v, e.to_string()))?
            }
            toml::Value::Integer(_) | toml::Value::Float(_) => {
                AngleExpr::degrees(self.number_of(key, v, v.get_ref())?)
            }
            other => {
                return Err(self.bad(
                    key,
                    v,
                    format!(
                        "an angle must be a number of degrees or an expression string such as \
                         \"min(40, flooding)\", found {}",
                        other.type_str()
                    ),
                ))
            }
        };
        let b = expr
            .bounds_deg()
            .map_err(|m| self.bad(key, v, format!("`{expr}` cannot be used: {m}")))?;
        let [lo, hi] = RULE_HEEL_RANGE_DEG;
        if b.constant && !(lo..=hi).contains(&b.lo_deg) {
            return Err(self.bad(
                key,
                v,
                format!(
                    "{}° lies outside {lo}° to {hi}°, the heels a rule may refer to",
                    b.lo_deg
                ),
            ));
        }
        if b.hi_deg < lo || b.lo_deg > hi {
            return Err(self.bad(
                key,
                v,
                format!(
                    "`{expr}` lies between {} and {} for every ship, outside {lo}° to {hi}°, \
                     the heels a rule may refer to",
                    deg_text(b.lo_deg),
                    deg_text(b.hi_deg)
                ),
            ));
        }
        Ok(Some(expr))
    }

    /// Refuses an upper angle that lies below the lower one for every ship, and, unless
    /// `point_allowed` (a GZ read at one heel), two equal constants (an empty interval).
    pub fn check_order(
        &self,
        from_key: &str,
        from: &AngleExpr,
        to_key: &str,
        to: &AngleExpr,
        point_allowed: bool,
    ) -> Result<(), RuleError> {
        let (Ok(f), Ok(t)) = (from.bounds_deg(), to.bounds_deg()) else {
            return Ok(());
        };
        let message = if t.hi_deg < f.lo_deg && f.constant && t.constant {
            format!(
                "{to_key} = {}° is below {from_key} = {}°: the interval is empty",
                t.lo_deg, f.lo_deg
            )
        } else if t.hi_deg < f.lo_deg {
            format!(
                "{to_key} = `{to}` (at most {}) is below {from_key} = `{from}` (at least {}) \
                 for every ship: the interval is empty",
                deg_text(t.hi_deg),
                deg_text(f.lo_deg)
            )
        } else if !point_allowed && f.constant && t.constant && t.lo_deg == f.lo_deg {
            format!(
                "{to_key} equals {from_key} ({}°): the interval is empty",
                f.lo_deg
            )
        } else {
            return Ok(());
        };
        let (_, v) = self.entry(to_key).expect("present");
        Err(self.bad(to_key, v, message))
    }

    /// A number that must be ≥ 0 (a minimum area, lever or GM).
    pub fn non_negative(&self, key: &str) -> Result<f64, RuleError> {
        let x = self.f64(key)?;
        if x >= 0.0 {
            Ok(x)
        } else {
            let (_, v) = self.entry(key).expect("present");
            Err(self.bad(key, v, format!("must not be negative, found {x}")))
        }
    }

    pub fn angle(&self, key: &str) -> Result<AngleExpr, RuleError> {
        self.opt_angle(key)?.ok_or_else(|| self.missing(key))
    }

    /// A table written as rows `[[argument, value], ...]`, arguments strictly increasing.
    pub fn table(&self, key: &str) -> Result<LinearTable, RuleError> {
        let (_, v) = self.entry(key).ok_or_else(|| self.missing(key))?;
        let rows = match v.get_ref() {
            toml::Value::Array(a) if !a.is_empty() => a,
            _ => return Err(self.bad(key, v, "expected rows [[argument, value], ...]".into())),
        };
        let (mut args, mut values) = (Vec::new(), Vec::new());
        for (i, row) in rows.iter().enumerate() {
            match row {
                toml::Value::Array(p) if p.len() == 2 => {
                    args.push(self.number_of(key, v, &p[0])?);
                    values.push(self.number_of(key, v, &p[1])?);
                }
                _ => {
                    return Err(self.bad(
                        key,
                        v,
                        format!("row {} is not a pair [argument, value]", i + 1),
                    ))
                }
            }
        }
        LinearTable::new(args, values).map_err(|e| self.bad(key, v, e.to_string()))
    }
}

impl Params<'_> {
    /// [`Params::table`] with every argument within `args` and every value at least
    /// `min_value`.
    pub fn table_within(
        &self,
        key: &str,
        args: [f64; 2],
        min_value: f64,
    ) -> Result<LinearTable, RuleError> {
        let t = self.table(key)?;
        let (_, v) = self.entry(key).expect("present");
        for (row, (a, y)) in t.args().iter().zip(t.values()).enumerate() {
            if !(args[0]..=args[1]).contains(a) {
                let message = if args[1] == f64::MAX {
                    format!("row {}: argument {a} is below {}", row + 1, args[0])
                } else {
                    format!(
                        "row {}: argument {a} lies outside {} to {}",
                        row + 1,
                        args[0],
                        args[1]
                    )
                };
                return Err(self.bad(key, v, message));
            }
            if *y < min_value {
                let want = if min_value > 0.0 {
                    "positive"
                } else {
                    "at least zero"
                };
                return Err(self.bad(key, v, format!("row {}: value {y} must be {want}", row + 1)));
            }
        }
        Ok(t)
    }
}

/// Reads a file into a [`Source`].
pub(crate) fn read_source(path: &Path) -> Result<Source, RuleError> {
    let text = crate::read_limit::read_text(path, crate::read_limit::MAX_TOML_BYTES).map_err(
        |source| RuleError::Io {
            path: path.to_path_buf(),
            source,
        },
    )?;
    Ok(Source {
        path: path.to_path_buf(),
        text,
    })
}
