//! Typed parametric-roll verdicts (MSC.1/Circ.1627 ch. 1–2): each check, each level and the
//! condition as a whole is not vulnerable, vulnerable, or not assessed with the reason. A check
//! that was not evaluated, or that rests on an assumed input, is never "not vulnerable".
//!
//! Combination rules:
//! * Level 2: not vulnerable if C1 or C2 is not vulnerable; vulnerable if
//!   both are vulnerable; otherwise not assessed (one or both checks could not decide).
//! * The condition (MSC.1/Circ.1627 ch. 1): not vulnerable at the first level it passes (Level 1,
//!   else Level 2); else the Level 2 outcome.
//!
//! Exit code of `paramroll` ([`Vulnerability::exit_code`]): 0 not vulnerable, 1 vulnerable or
//! not assessed (a verdict that could not be reached is not a pass), 2 bad input (elsewhere).

use crate::dynamics::damping_policy::ResolvedDamping;
use serde::Serialize;

/// Outcome of a check, a level or a condition.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, schemars::JsonSchema)]
#[serde(tag = "status", rename_all = "snake_case")]
pub enum Vulnerability {
    NotVulnerable,
    Vulnerable,
    NotAssessed { reason: String },
}

impl Vulnerability {
    /// From a computed comparison: vulnerable when `vulnerable`.
    pub fn from_vulnerable(vulnerable: bool) -> Self {
        if vulnerable {
            Vulnerability::Vulnerable
        } else {
            Vulnerability::NotVulnerable
        }
    }

    pub(crate) fn is_not_vulnerable(&self) -> bool {
        matches!(self, Vulnerability::NotVulnerable)
    }

    /// Words for text output and the report.
    pub fn words(&self) -> String {
        match self {
            Vulnerability::NotVulnerable => "not vulnerable".into(),
            Vulnerability::Vulnerable => "VULNERABLE".into(),
            Vulnerability::NotAssessed { reason } => format!("NOT ASSESSED ({reason})"),
        }
    }

    /// 0 not vulnerable; 1 vulnerable or not assessed.
    pub fn exit_code(&self) -> u8 {
        match self {
            Vulnerability::NotVulnerable => 0,
            Vulnerability::Vulnerable | Vulnerability::NotAssessed { .. } => 1,
        }
    }
}

/// One Level 2 check against its threshold.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct CheckVerdict {
    /// `C1` or `C2`.
    pub check: String,
    /// The computed value, when it was computed (also when it rests on an assumed input and
    /// so is shown for information only).
    pub value: Option<f64>,
    pub threshold_name: String,
    pub threshold: f64,
    pub verdict: Vulnerability,
}

/// Level 2: both checks and their combination.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct Level2Verdict {
    pub c1: CheckVerdict,
    pub c2: CheckVerdict,
    pub verdict: Vulnerability,
}

impl Level2Verdict {
    /// Combines C1 and C2 by the rule of the module doc.
    pub fn combine(c1: CheckVerdict, c2: CheckVerdict) -> Self {
        use Vulnerability::*;
        let verdict = match (&c1.verdict, &c2.verdict) {
            (NotVulnerable, _) | (_, NotVulnerable) => NotVulnerable,
            (Vulnerable, Vulnerable) => Vulnerable,
            (NotAssessed { reason: r1 }, NotAssessed { reason: r2 }) if r1 == r2 => {
                NotAssessed { reason: r1.clone() }
            }
            (a, b) => NotAssessed {
                reason: [(&c1.check, a), (&c2.check, b)]
                    .iter()
                    .map(|(name, v)| match v {
                        NotAssessed { reason } => format!("{name} not assessed: {reason}"),
                        _ => format!("{name} {}", v.words()),
                    })
                    .collect::<Vec<_>>()
                    .join("; "),
            },
        };
        Self { c1, c2, verdict }
    }
}

/// Which stage decided the condition's verdict.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum DecidedBy {
    Level1,
    Level2,
}

/// The parametric-roll verdict of one condition, with the damping it rests on.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct ParamRollVerdict {
    pub level1: Vulnerability,
    pub level2: Level2Verdict,
    /// The condition's outcome (module doc) and the level that decided it.
    pub overall: Vulnerability,
    pub decided_by: DecidedBy,
    /// Roll damping of C2 and the time domain, with its provenance (`assumed` flag).
    pub damping: ResolvedDamping,
}

impl ParamRollVerdict {
    pub fn new(level1: Vulnerability, level2: Level2Verdict, damping: ResolvedDamping) -> Self {
        let (overall, decided_by) = if level1.is_not_vulnerable() {
            (Vulnerability::NotVulnerable, DecidedBy::Level1)
        } else {
            (level2.verdict.clone(), DecidedBy::Level2)
        };
        Self {
            level1,
            level2,
            overall,
            decided_by,
            damping,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use Vulnerability::*;

    fn check(name: &str, v: Vulnerability) -> CheckVerdict {
        CheckVerdict {
            check: name.into(),
            value: None,
            threshold_name: "R".into(),
            threshold: 0.06,
            verdict: v,
        }
    }

    fn na(r: &str) -> Vulnerability {
        NotAssessed { reason: r.into() }
    }

    #[test]
    fn level2_is_not_vulnerable_by_either_check_and_never_by_a_missing_one() {
        let l2 = |a, b| Level2Verdict::combine(check("C1", a), check("C2", b)).verdict;
        assert_eq!(l2(NotVulnerable, na("x")), NotVulnerable);
        assert_eq!(l2(Vulnerable, NotVulnerable), NotVulnerable);
        assert_eq!(l2(Vulnerable, Vulnerable), Vulnerable);
        let v = l2(Vulnerable, na("roll damping ASSUMED"));
        assert_eq!(
            v,
            na("C1 VULNERABLE; C2 not assessed: roll damping ASSUMED")
        );
        assert_eq!(v.exit_code(), 1);
        assert_eq!(
            l2(na("a"), na("b")),
            na("C1 not assessed: a; C2 not assessed: b")
        );
        assert_eq!(l2(na("no speed"), na("no speed")), na("no speed"));
        assert_eq!(NotVulnerable.exit_code(), 0);
        assert_eq!(Vulnerable.exit_code(), 1);
    }

    #[test]
    fn the_serialised_form_names_status_and_reason() {
        assert_eq!(
            serde_json::to_value(na("no service speed")).unwrap(),
            serde_json::json!({"status": "not_assessed", "reason": "no service speed"})
        );
        assert_eq!(
            serde_json::to_value(NotVulnerable).unwrap(),
            serde_json::json!({"status": "not_vulnerable"})
        );
    }
}
