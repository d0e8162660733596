//! Comparison of two assessment JSON files (two hull revisions): every criterion whose value
//! or verdict changed, sorted by margin change (largest loss first). Reads the JSON as data,
//! so files written by an older build of the same schema version compare too. It says when
//! the two results are of different ships or rule sets, and which criteria lost more margin
//! than a given fraction of their required value ([`Change::relative_margin_drop`]).

use crate::snippet::quote_token;
use serde::Serialize;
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
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct Side {
    pub value: Option<f64>,
    pub margin: Option<f64>,
    pub required: Option<f64>,
    pub pass: bool,
    /// `pass`, `fail`, `needs_alternative_assessment` or `not_evaluable`.
    pub status: String,
}

#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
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

    /// The margin lost as a fraction of the required value, (m_old − m_new)/|required|, with
    /// the old revision's required value (the new one's when the old has none): positive when
    /// the margin fell. `None` when either margin is absent or the required value is absent
    /// or zero (there is then no scale to weigh the drop against).
    pub fn relative_margin_drop(&self) -> Option<f64> {
        let req = self
            .old
            .as_ref()?
            .required
            .or(self.new.as_ref()?.required)?;
        if req == 0.0 {
            return None;
        }
        Some(-self.margin_change()? / req.abs())
    }

    /// The margin fell by more than `limit` of the required value.
    pub fn margin_drop_exceeds(&self, limit: f64) -> bool {
        self.relative_margin_drop().is_some_and(|d| d > limit)
    }

    /// The margin fell but there is no required value to weigh the drop against.
    pub fn unweighable_margin_drop(&self) -> bool {
        self.relative_margin_drop().is_none() && self.margin_change().is_some_and(|d| d < 0.0)
    }

    /// Passed in the old revision and does not in the new one (or disappeared).
    pub fn newly_failed(&self) -> bool {
        self.old.as_ref().is_some_and(|o| o.pass) && !self.new.as_ref().is_some_and(|n| n.pass)
    }
}

/// What a result was computed from, as its JSON records it.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct ResultIdentity {
    /// The JSON file compared.
    pub file: String,
    pub ship: String,
    pub rule_set: String,
    /// The weather criterion's outside-range policy, when the rule set has one.
    pub outside_range_policy: Option<String>,
    pub inputs: Vec<InputHash>,
}

/// One input file of a result and its SHA-256.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct InputHash {
    pub role: String,
    pub path: String,
    pub sha256: Option<String>,
}

impl ResultIdentity {
    fn read(v: &Value, file: &str) -> Self {
        let text = |x: &Value| x.as_str().unwrap_or("?").to_string();
        Self {
            file: file.to_string(),
            ship: text(&v["ship"]["name"]),
            rule_set: text(&v["rule_set"]["name"]),
            outside_range_policy: v["outside_range"]["policy"].as_str().map(str::to_string),
            inputs: v["inputs"]
                .as_array()
                .into_iter()
                .flatten()
                .map(|i| InputHash {
                    role: text(&i["role"]),
                    path: text(&i["path"]),
                    sha256: i["sha256"].as_str().map(str::to_string),
                })
                .collect(),
        }
    }

    /// The hashes of the inputs with this role, sorted.
    fn hashes(&self, role: &str) -> Vec<Option<&str>> {
        let mut h: Vec<Option<&str>> = self
            .inputs
            .iter()
            .filter(|i| i.role == role)
            .map(|i| i.sha256.as_deref())
            .collect();
        h.sort();
        h
    }
}

/// Why two results may not be comparable: different ships, rule sets or policies.
fn identity_warnings(old: &ResultIdentity, new: &ResultIdentity) -> Vec<String> {
    let mut w = Vec::new();
    if old.ship != new.ship {
        let hull = if old.hashes("hull geometry") == new.hashes("hull geometry") {
            "the same hull geometry (SHA-256)"
        } else {
            "different hull geometry"
        };
        w.push(format!(
            "the two results are of different ships: {} (old) and {} (new), with {hull}",
            quote_token(&old.ship),
            quote_token(&new.ship)
        ));
    }
    if old.rule_set != new.rule_set {
        w.push(format!(
            "the two results were assessed against different rule sets: {} (old) and {} (new)",
            quote_token(&old.rule_set),
            quote_token(&new.rule_set)
        ));
    } else if old.hashes("rule file") != new.hashes("rule file") {
        w.push(format!(
            "the rule set {} differs between the two results: its rule files have different \
             SHA-256",
            quote_token(&old.rule_set)
        ));
    }
    if old.outside_range_policy != new.outside_range_policy {
        let p = |x: &Option<String>| x.clone().unwrap_or_else(|| "none".into());
        w.push(format!(
            "the weather criterion's outside-range policy differs: {} (old) and {} (new)",
            p(&old.outside_range_policy),
            p(&new.outside_range_policy)
        ));
    }
    w
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Comparison {
    pub old_ship: String,
    pub new_ship: String,
    pub old: ResultIdentity,
    pub new: ResultIdentity,
    pub changes: Vec<Change>,
    /// Criteria present in both revisions and unchanged.
    pub unchanged: usize,
    /// Different ships, rule sets or outside-range policies.
    pub warnings: Vec<String>,
}

impl Comparison {
    pub fn any_newly_failed(&self) -> bool {
        self.changes.iter().any(Change::newly_failed)
    }

    /// True when a criterion went from pass to fail, or (with a limit) lost more margin than
    /// `limit` of its required value.
    pub fn regressed(&self, margin_drop_limit: Option<f64>) -> bool {
        self.any_newly_failed()
            || margin_drop_limit
                .is_some_and(|x| self.changes.iter().any(|c| c.margin_drop_exceeds(x)))
    }

    /// The comparison as JSON output, judged against `margin_drop_limit`.
    pub fn report(&self, margin_drop_limit: Option<f64>) -> ComparisonReport<'_> {
        ComparisonReport {
            schema_version: COMPARISON_SCHEMA_VERSION,
            old: &self.old,
            new: &self.new,
            fail_on_margin_drop: margin_drop_limit,
            regressed: self.regressed(margin_drop_limit),
            changed: self.changes.len(),
            unchanged: self.unchanged,
            changes: self
                .changes
                .iter()
                .map(|c| ChangeReport {
                    change: c,
                    margin_change: c.margin_change(),
                    relative_margin_drop: c.relative_margin_drop(),
                    newly_failed: c.newly_failed(),
                    margin_drop_exceeds_limit: margin_drop_limit
                        .is_some_and(|x| c.margin_drop_exceeds(x)),
                })
                .collect(),
            warnings: &self.warnings,
        }
    }
}

/// Version of the `compare --json` output.
pub const COMPARISON_SCHEMA_VERSION: u32 = 1;

/// `intact compare --json`.
#[derive(Debug, Serialize, schemars::JsonSchema)]
pub struct ComparisonReport<'a> {
    pub schema_version: u32,
    pub old: &'a ResultIdentity,
    pub new: &'a ResultIdentity,
    /// The `--fail-on-margin-drop` limit, a fraction of the required value.
    pub fail_on_margin_drop: Option<f64>,
    /// A criterion went from pass to fail or lost more margin than the limit (exit code 1).
    pub regressed: bool,
    pub changed: usize,
    pub unchanged: usize,
    pub changes: Vec<ChangeReport<'a>>,
    pub warnings: &'a [String],
}

/// One changed criterion with its margin change.
#[derive(Debug, Serialize, schemars::JsonSchema)]
pub struct ChangeReport<'a> {
    #[serde(flatten)]
    pub change: &'a Change,
    /// m_new − m_old, in the criterion's unit.
    pub margin_change: Option<f64>,
    /// (m_old − m_new)/|required| ([`Change::relative_margin_drop`]).
    pub relative_margin_drop: Option<f64>,
    pub newly_failed: bool,
    pub margin_drop_exceeds_limit: bool,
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
    let (old_id, new_id) = (
        ResultIdentity::read(old, old_name),
        ResultIdentity::read(new, new_name),
    );
    Ok(Comparison {
        old_ship: old_id.ship.clone(),
        new_ship: new_id.ship.clone(),
        warnings: identity_warnings(&old_id, &new_id),
        old: old_id,
        new: new_id,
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

    /// GM 0.3 → 0.25 m against 0.15 m: the margin falls from 0.15 to 0.10 m, a third of
    /// the required value, (0.15 − 0.10)/0.15.
    #[test]
    fn margin_drop_relative_to_the_required_value() {
        let c = compare(&doc(0.3, true), &doc(0.25, true), "a", "b").unwrap();
        let gm = &c.changes[0];
        assert!((gm.relative_margin_drop().unwrap() - 1.0 / 3.0).abs() < 1e-12);
        assert!(!c.any_newly_failed() && !c.regressed(None));
        assert!(c.regressed(Some(0.3)) && gm.margin_drop_exceeds(0.3));
        assert!(!c.regressed(Some(0.34)) && !c.regressed(Some(1.0 / 3.0 + 1e-9)));
        // a gain is a negative drop and never exceeds a limit
        let back = compare(&doc(0.25, true), &doc(0.3, true), "b", "a").unwrap();
        assert!((back.changes[0].relative_margin_drop().unwrap() + 1.0 / 3.0).abs() < 1e-12);
        assert!(!back.regressed(Some(0.0)));
        // no required value: no scale, so not weighed, and said so
        let mut a = doc(0.3, true);
        let mut b = doc(0.25, true);
        a["conditions"][0]["criteria"][0]["required"] = json!(0.0);
        b["conditions"][0]["criteria"][0]["required"] = json!(0.0);
        let z = compare(&a, &b, "a", "b").unwrap();
        assert!(z.changes[0].relative_margin_drop().is_none());
        assert!(z.changes[0].unweighable_margin_drop() && !z.regressed(Some(0.0)));
        let j = serde_json::to_value(c.report(Some(0.3))).unwrap();
        assert_eq!(j["regressed"], json!(true));
        assert_eq!(j["changes"][0]["id"], json!("gm"));
        assert_eq!(j["changes"][0]["margin_drop_exceeds_limit"], json!(true));
    }

    #[test]
    fn different_ships_and_rule_sets_are_warned() {
        let mut a = doc(0.3, true);
        a["rule_set"] = json!({"name": "IS 2008"});
        a["inputs"] = json!([{"role": "hull geometry", "path": "h.stl", "sha256": "aa"},
                             {"role": "rule file", "path": "builtin:default", "sha256": "r1"}]);
        let same = compare(&a, &a, "a", "a").unwrap();
        assert!(same.warnings.is_empty(), "{:?}", same.warnings);
        let mut b = a.clone();
        b["ship"]["name"] = json!("other");
        let w = compare(&a, &b, "a", "b").unwrap().warnings;
        assert_eq!(w.len(), 1);
        assert!(
            w[0].contains("different ships") && w[0].contains("the same hull"),
            "{w:?}"
        );
        let mut r = a.clone();
        r["inputs"][1]["sha256"] = json!("r2");
        let w = compare(&a, &r, "a", "r").unwrap().warnings;
        assert!(
            w.len() == 1 && w[0].contains("rule files have different SHA-256"),
            "{w:?}"
        );
        r["rule_set"]["name"] = json!("class rules");
        let w = compare(&a, &r, "a", "r").unwrap().warnings;
        assert!(
            w.len() == 1 && w[0].contains("different rule sets"),
            "{w:?}"
        );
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
