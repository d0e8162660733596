//! `[identity]` of the ship file (the booklet's cover: IMO number, yard, document number,
//! signatures; every key optional) and `assumed = [...]`, the keys the ship file marks as
//! assumed rather than known.

use super::ctx::Ctx;
use super::error::ShipError;
use super::raw::S;
use serde::{Deserialize, Serialize};

/// The ship's identity and the document's signatures; an absent key is a blank line to fill in.
#[derive(Debug, Clone, Default, PartialEq, Eq, Deserialize, Serialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Identity {
    pub imo_number: Option<String>,
    pub yard: Option<String>,
    pub hull_number: Option<String>,
    pub class_society: Option<String>,
    pub flag: Option<String>,
    pub document_number: Option<String>,
    pub revision: Option<String>,
    pub prepared_by: Option<String>,
    pub checked_by: Option<String>,
    pub approved_by: Option<String>,
}

impl Identity {
    /// No key given.
    pub fn is_blank(&self) -> bool {
        *self == Self::default()
    }

    /// (label, value) of every field in cover order.
    pub fn fields(&self) -> [(&'static str, Option<&str>); 10] {
        [
            ("IMO number", self.imo_number.as_deref()),
            ("yard", self.yard.as_deref()),
            ("hull number", self.hull_number.as_deref()),
            ("class society", self.class_society.as_deref()),
            ("flag", self.flag.as_deref()),
            ("document number", self.document_number.as_deref()),
            ("revision", self.revision.as_deref()),
            ("prepared by", self.prepared_by.as_deref()),
            ("checked by", self.checked_by.as_deref()),
            ("approved by", self.approved_by.as_deref()),
        ]
    }
}

/// Checks `[identity]` (no value blank) and `assumed` (each entry a key written somewhere in
/// the file, e.g. `service_speed_kn` or `particulars.service_speed_kn`).
pub(super) fn check_identity(
    cx: &Ctx<'_>,
    identity: Option<&S<Identity>>,
    assumed: &[S<String>],
) -> Result<(Identity, Vec<String>), ShipError> {
    let id = identity.map(|i| i.get_ref().clone()).unwrap_or_default();
    if let Some(i) = identity {
        for (label, v) in id.fields() {
            if v.is_some_and(|v| v.trim().is_empty()) {
                return Err(cx.err(
                    &format!("identity.{}", label.replace(' ', "_")),
                    None,
                    Some(i.span()),
                    "is blank: leave the key out to get a blank line to fill in",
                ));
            }
        }
    }
    let doc: toml::Table = toml::from_str(cx.text).unwrap_or_default();
    let mut out = Vec::new();
    for a in assumed {
        let key = a.get_ref().trim();
        if key.is_empty() || !names_a_key(&toml::Value::Table(doc.clone()), key) {
            return Err(cx.err(
                "assumed",
                None,
                Some(a.span()),
                format!("{key:?} is not a key of this ship file (give a key written in it, e.g. \"service_speed_kn\" or \"particulars.service_speed_kn\")"),
            ));
        }
        out.push(key.to_string());
    }
    Ok((id, out))
}

/// Whether `key` (a bare key, or a dotted path from the top) is written in `v`.
fn names_a_key(v: &toml::Value, key: &str) -> bool {
    let dotted = |v: &toml::Value| {
        key.split('.')
            .try_fold(v, |v, k| match v {
                toml::Value::Table(t) => t.get(k),
                _ => None,
            })
            .is_some()
    };
    if dotted(v) {
        return true;
    }
    match v {
        toml::Value::Table(t) => t
            .iter()
            .any(|(k, x)| (k == key && !key.contains('.')) || names_a_key(x, key)),
        toml::Value::Array(a) => a.iter().any(|x| names_a_key(x, key)),
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use super::names_a_key;

    #[test]
    fn assumed_keys_are_found_bare_or_dotted() {
        let v: toml::Value = toml::from_str(
            "[particulars]\nservice_speed_kn = 1.0\n[[condition]]\nname = \"a\"\nkg = 2.0\n",
        )
        .unwrap();
        assert!(names_a_key(&v, "service_speed_kn"));
        assert!(names_a_key(&v, "particulars.service_speed_kn"));
        assert!(names_a_key(&v, "kg"));
        assert!(!names_a_key(&v, "lcg"));
        assert!(!names_a_key(&v, "condition.service_speed_kn"));
    }
}
