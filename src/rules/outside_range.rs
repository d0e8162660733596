//! What the weather criterion's verdict rests on when the ship lies outside the range its
//! roll-amplitude tables were fitted to (IS Code 2008 Part A 2.3.5): the rule file's
//! `outside_range` key, which a command option may override. The rule layer does not
//! simulate: under `simulated` the assessment layer computes the roll-back angle
//! (MSC.1/Circ.1200 §4) and hands it in as [`SimulatedRollBack`].

use serde::Serialize;

/// Outside the tables' range, the weather criterion …
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum OutsideRangePolicy {
    /// … is not assessed by the tables, so it fails as "not assessed" (the default).
    Fail,
    /// … uses the tables held at their end rows, and says so.
    Tables,
    /// … takes φ1 from the tool's own simulated roll-back angle: an alternative assessment
    /// the Administration must accept.
    Simulated,
}

/// Names accepted by the rule-file key and the command option.
pub const POLICY_NAMES: [&str; 3] = ["fail", "tables", "simulated"];

impl OutsideRangePolicy {
    pub fn name(self) -> &'static str {
        match self {
            Self::Fail => "fail",
            Self::Tables => "tables",
            Self::Simulated => "simulated",
        }
    }

    pub fn from_name(s: &str) -> Option<Self> {
        match s {
            "fail" => Some(Self::Fail),
            "tables" => Some(Self::Tables),
            "simulated" => Some(Self::Simulated),
            _ => None,
        }
    }
}

/// Who chose the policy.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum PolicySource {
    /// Neither the rule file nor the command line: `fail`.
    Default,
    RuleFile,
    CommandLine,
}

impl PolicySource {
    pub fn describe(self) -> &'static str {
        match self {
            Self::Default => "by default",
            Self::RuleFile => "by the rule file",
            Self::CommandLine => "on the command line",
        }
    }
}

/// The policy in force and who set it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, schemars::JsonSchema)]
pub struct OutsideRange {
    pub policy: OutsideRangePolicy,
    pub set_by: PolicySource,
}

impl Default for OutsideRange {
    fn default() -> Self {
        Self {
            policy: OutsideRangePolicy::Fail,
            set_by: PolicySource::Default,
        }
    }
}

impl OutsideRange {
    /// e.g. "outside-range policy `fail`, set by default".
    pub fn label(&self) -> String {
        format!(
            "outside-range policy `{}`, set {}",
            self.policy.name(),
            self.set_by.describe()
        )
    }
}

/// The roll-back angle from the tool's own resonant beam-sea simulation (MSC.1/Circ.1200
/// §4.1: φ1 = 0.7·φ1r), computed by the assessment layer for the condition.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
#[serde(tag = "status", rename_all = "snake_case")]
pub enum SimulatedRollBack {
    Computed {
        phi1_deg: f64,
        phi1r_deg: f64,
        peak_omega_ratio: f64,
        /// How the roll damping of the simulation was obtained.
        damping: String,
        /// True when the damping was assumed rather than computed or given.
        damping_assumed: bool,
    },
    /// No steady resonant amplitude (capsize, GZ range left, no steady state, undamped).
    Unavailable { reason: String },
}

/// How the outside-range policy bore on one criterion result.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
#[serde(tag = "status", rename_all = "snake_case")]
pub enum PolicyUse {
    /// The criterion kind has no empirical range of validity.
    NotApplicable,
    /// The evaluation stopped before the range could be checked.
    NotReached {
        policy: OutsideRangePolicy,
        set_by: PolicySource,
    },
    /// Inside the range: the tables apply as the Code states.
    InsideRange {
        policy: OutsideRangePolicy,
        set_by: PolicySource,
    },
    /// Outside the range: the policy decided the verdict.
    Applied {
        policy: OutsideRangePolicy,
        set_by: PolicySource,
        outside: Vec<String>,
        statement: String,
    },
}

impl PolicyUse {
    pub fn not_reached(o: OutsideRange) -> Self {
        Self::NotReached {
            policy: o.policy,
            set_by: o.set_by,
        }
    }

    pub fn inside(o: OutsideRange) -> Self {
        Self::InsideRange {
            policy: o.policy,
            set_by: o.set_by,
        }
    }

    /// The statement when the policy decided, for text and report.
    pub fn statement(&self) -> Option<&str> {
        match self {
            Self::Applied { statement, .. } => Some(statement),
            _ => None,
        }
    }

    /// The policy that applied to this result, if the kind has one.
    pub fn policy(&self) -> Option<OutsideRange> {
        match *self {
            Self::NotApplicable => None,
            Self::NotReached { policy, set_by }
            | Self::InsideRange { policy, set_by }
            | Self::Applied { policy, set_by, .. } => Some(OutsideRange { policy, set_by }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for n in POLICY_NAMES {
            assert_eq!(OutsideRangePolicy::from_name(n).unwrap().name(), n);
        }
        assert_eq!(OutsideRangePolicy::from_name("Fail"), None);
        assert_eq!(OutsideRange::default().policy, OutsideRangePolicy::Fail);
    }
}
