//! Comparison of two assessment JSON files (two hull revisions): every criterion whose value
//! or verdict changed, sorted by margin change (largest loss first). Reads the JSON as data,
//! so files written by an older build of the same schema version compare too.

use crate::snippet::quote_token;
use serde_json::Value;
use std::collections::{HashMap, HashSet};
use std::path::Path;

#[derive(Debug, thiserror::Error)]
pub enum CompareError {
    #[error("{file}: {what}")]
    Bad { file: String, what: String },
    #[error("{old} has schema_version {a} but {new} has {b}: the results are not comparable")]
    Schema {
        old: String,
        new: String,
        a: u64,
        b: u64,
    },
}

/// One criterion in one revision.
#[derive(Debug, Clone, PartialEq)]
pub struct Side {
    pub value: Option<f64>,
    pub margin: Option<f64>,
    pub required: Option<f64>,
    pub pass: bool,
    /// `pass`, `fail`, `needs_alternative_assessment` or `not_evaluable`.
    pub status: String,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Change {
    pub condition: String,
    pub id: String,
    pub unit: String,
    pub old: Option<Side>,
    pub new: Option<Side>,
}

impl Change {
    pub fn margin_change(&self) -> Option<f64> {
        Some(self.new.as_ref()?.margin? - self.old.as_ref()?.margin?)
    }

    /// Margin change as a fraction of the (old) required value, so that criteria in different
    /// units sort together.
    pub fn relative_margin_change(&self) -> Option<f64> {
        let req = self
            .old
            .as_ref()?
            .required
            .or(self.new.as_ref()?.required)?;
        Some(self.margin_change()? / req.abs().max(1e-3))
    }

    /// Passed in the old revision and does not in the new one (or disappeared).
    pub fn newly_failed(&self) -> bool {
        self.old.as_ref().is_some_and(|o| o.pass) && !self.new.as_ref().is_some_and(|n| n.pass)
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Comparison {
    pub old_ship: String,
    pub new_ship: String,
    pub changes: Vec<Change>,
    /// Criteria present in both revisions and unchanged.
    pub unchanged: usize,
}

impl Comparison {
    pub fn any_newly_failed(&self) -> bool {
        self.changes.iter().any(Change::newly_failed)
    }
}

/// Reads an assessment JSON file.
pub fn read(path: &Path) -> Result<Value, CompareError> {
    let file = path.display().to_string();
    let bytes =
        crate::read_limit::read_bytes(path, crate::read_limit::MAX_TABLE_BYTES).map_err(|e| {
            CompareError::Bad {
                file: file.clone(),
                what: format!("cannot read: {e}"),
            }
        })?;
    parse(&bytes, &file)
}

/// Parses an assessment JSON document from bytes; `file` names it in errors. A file that is
/// not UTF-8 JSON is refused without quoting it (serde_json's messages give line and column
/// only).
pub fn parse(bytes: &[u8], file: &str) -> Result<Value, CompareError> {
    let bad = |what: String| CompareError::Bad {
        file: file.to_string(),
        what,
    };
    let text = std::str::from_utf8(bytes).map_err(|e| {
        bad(format!(
            "not JSON: not UTF-8 text (byte {})",
            e.valid_up_to() + 1
        ))
    })?;
    let v: Value = serde_json::from_str(text).map_err(|e| bad(format!("not JSON: {e}")))?;
    if v.get("schema_version").and_then(Value::as_u64).is_none() {
        return Err(bad(
            "no schema_version: not an `intact assess --json` result".into(),
        ));
    }
    if !v.get("conditions").is_some_and(Value::is_array) {
        return Err(bad("no conditions array".into()));
    }
    Ok(v)
}

/// A criterion's key: (condition name, criterion id).
type Key = (String, String);
/// Criteria in file order, with their unit.
type Keyed = Vec<(Key, (String, Side))>;

fn criteria(file: &str, v: &Value) -> Result<Keyed, CompareError> {
    let bad = |what: String| CompareError::Bad {
        file: file.into(),
        what,
    };
    let mut out = vec![];
    let mut seen: HashMap<Key, usize> = HashMap::new();
    for (i, c) in v["conditions"].as_array().into_iter().flatten().enumerate() {
        let name = c["name"]
            .as_str()
            .ok_or_else(|| bad(format!("conditions[{i}] has no name")))?;
        for (j, cr) in c["criteria"].as_array().into_iter().flatten().enumerate() {
            let id = cr["id"]
                .as_str()
                .ok_or_else(|| bad(format!("conditions[{i}].criteria[{j}] has no id")))?;
            let pass = cr["pass"].as_bool().ok_or_else(|| {
                bad(format!(
                    "{} / {}: no boolean pass",
                    quote_token(name),
                    quote_token(id)
                ))
            })?;
            let side = Side {
                value: cr["value"].as_f64(),
                margin: cr["margin"].as_f64(),
                required: cr["required"].as_f64(),
                pass,
                status: cr["verdict"]["status"].as_str().unwrap_or("?").into(),
            };
            let unit = cr["unit"].as_str().unwrap_or("").to_string();
            let key = (name.to_string(), id.to_string());
            if let Some(first) = seen.insert(key.clone(), i) {
                return Err(bad(format!(
                    "criterion {} of condition {} appears twice (conditions[{first}] and \
                     conditions[{i}]): the comparison would be ambiguous",
                    quote_token(id),
                    quote_token(name)
                )));
            }
            out.push((key, (unit, side)));
        }
    }
    Ok(out)
}

fn same(a: Option<f64>, b: Option<f64>) -> bool {
    match (a, b) {
        (Some(x), Some(y)) => (x - y).abs() <= 1e-12 * x.abs().max(y.abs()).max(1.0),
        (None, None) => true,
        _ => false,
    }
}

/// The criteria whose value or verdict differ, largest relative margin loss first
/// ([`Change::relative_margin_change`]); criteria without a margin change (added, removed,
/// not evaluable) after them.
pub fn compare(
    old: &Value,
    new: &Value,
    old_name: &str,
    new_name: &str,
) -> Result<Comparison, CompareError> {
    let (a, b) = (
        old["schema_version"].as_u64(),
        new["schema_version"].as_u64(),
    );
    if a != b {
        return Err(CompareError::Schema {
            old: old_name.into(),
            new: new_name.into(),
            a: a.unwrap_or(0),
            b: b.unwrap_or(0),
        });
    }
    let o = criteria(old_name, old)?;
    let n = criteria(new_name, new)?;
    // One hash look-up per criterion: linear in the number of criteria.
    let new_by_key: HashMap<&Key, &Side> = n.iter().map(|(k, (_, s))| (k, s)).collect();
    let old_keys: HashSet<&Key> = o.iter().map(|(k, _)| k).collect();
    let mut changes = vec![];
    let mut unchanged = 0;
    for (key, (unit, os)) in &o {
        let ns = new_by_key.get(key).map(|s| (*s).clone());
        let changed = ns.as_ref().is_none_or(|ns| {
            !same(os.value, ns.value) || os.pass != ns.pass || os.status != ns.status
        });
        if changed {
            changes.push(Change {
                condition: key.0.clone(),
                id: key.1.clone(),
                unit: unit.clone(),
                old: Some(os.clone()),
                new: ns,
            });
        } else {
            unchanged += 1;
        }
    }
    for (key, (unit, ns)) in n.iter().filter(|(k, _)| !old_keys.contains(k)) {
        changes.push(Change {
            condition: key.0.clone(),
            id: key.1.clone(),
            unit: unit.clone(),
            old: None,
            new: Some(ns.clone()),
        });
    }
    changes.sort_by(
        |x, y| match (x.relative_margin_change(), y.relative_margin_change()) {
            (Some(p), Some(q)) => p.total_cmp(&q),
            (Some(_), None) => std::cmp::Ordering::Less,
            (None, Some(_)) => std::cmp::Ordering::Greater,
            (None, None) => std::cmp::Ordering::Equal,
        },
    );
    let ship = |v: &Value| v["ship"]["name"].as_str().unwrap_or("?").to_string();
    Ok(Comparison {
        old_ship: ship(old),
        new_ship: ship(new),
        changes,
        unchanged,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn doc(v: f64, pass: bool) -> Value {
        json!({"schema_version": 1, "ship": {"name": "s"}, "conditions": [{"name": "c", "criteria": [
            {"id": "gm", "unit": "m", "value": v, "required": 0.15, "margin": v - 0.15, "pass": pass, "verdict": {"status": if pass {"pass"} else {"fail"}}},
            {"id": "area", "unit": "m·rad", "value": 0.1, "required": 0.055, "margin": 0.045, "pass": true, "verdict": {"status": "pass"}}
        ]}]})
    }

    #[test]
    fn a_lost_pass_is_found_and_sorted_first() {
        let c = compare(&doc(0.3, true), &doc(0.1, false), "a", "b").unwrap();
        assert_eq!(c.changes.len(), 1);
        assert_eq!(c.unchanged, 1);
        assert!(c.any_newly_failed());
        assert!((c.changes[0].margin_change().unwrap() + 0.2).abs() < 1e-12);
    }

    #[test]
    fn identical_files_have_no_changes() {
        let c = compare(&doc(0.3, true), &doc(0.3, true), "a", "b").unwrap();
        assert!(c.changes.is_empty() && !c.any_newly_failed());
    }

    #[test]
    fn added_removed_and_duplicated_criteria() {
        let a = doc(0.3, true);
        let mut b = doc(0.3, true);
        b["conditions"][0]["criteria"][1]["id"] = json!("area-2");
        let c = compare(&a, &b, "a", "b").unwrap();
        // `area` removed (a lost pass), `area-2` added
        assert_eq!(c.changes.len(), 2);
        assert_eq!(c.unchanged, 1);
        assert!(c.any_newly_failed());
        let ids: Vec<&str> = c.changes.iter().map(|x| x.id.as_str()).collect();
        assert_eq!(ids, ["area", "area-2"]);
        let mut d = doc(0.3, true);
        d["conditions"][0]["criteria"][1]["id"] = json!("gm");
        let e = compare(&a, &d, "a", "d").unwrap_err().to_string();
        assert!(e.contains("appears twice") && e.starts_with("d:"), "{e}");
    }

    #[test]
    fn binary_and_non_json_files_are_refused_without_quoting_them() {
        for bytes in [
            &b"\x89PNG\r\n\x1a\n\0\0secret"[..],
            b"secret text, not JSON",
        ] {
            let e = parse(bytes, "f.json").unwrap_err().to_string();
            assert!(
                e.starts_with("f.json: not JSON") && !e.contains("secret"),
                "{e}"
            );
        }
        assert!(parse(b"{\"conditions\": []}", "f.json").is_err());
        assert!(parse(b"{\"schema_version\": 1, \"conditions\": []}", "f.json").is_ok());
    }

    #[test]
    fn different_schemas_are_refused() {
        let mut b = doc(0.3, true);
        b["schema_version"] = json!(2);
        assert!(matches!(
            compare(&doc(0.3, true), &b, "a", "b"),
            Err(CompareError::Schema { .. })
        ));
    }
}
