//! `intact rules list` and `intact rules show NAME`: the rule sets compiled into the binary.

use crate::cli::config::RulesCommand;
use crate::cli::Outcome;
use intact::paramroll::rules::ParamRollRules;
use intact::rules::builtin::{self, BuiltinKind, BuiltinRuleFile, BUILTIN};
use serde::Serialize;
use std::fmt::Write;

/// One built-in set as `rules list` prints it.
#[derive(Debug, Serialize, schemars::JsonSchema)]
pub(crate) struct Listed {
    /// `builtin:NAME`, the value for `--rules`.
    name: String,
    /// `criteria` or `parametric_roll`.
    kind: &'static str,
    title: String,
    instrument: String,
    paragraphs: Vec<String>,
    /// The built-in sets it includes.
    includes: Vec<String>,
    /// The commands that read it when no `--rules` is given.
    default_for: Vec<&'static str>,
    sha256: String,
}

fn listed(b: &BuiltinRuleFile) -> anyhow::Result<Listed> {
    Ok(match b.kind {
        BuiltinKind::Criteria => {
            let set = b.rule_set()?;
            Listed {
                name: b.label(),
                kind: "criteria",
                title: set.name,
                instrument: set.instrument,
                paragraphs: set.paragraphs,
                includes: set.source_files[1..]
                    .iter()
                    .map(|p| p.display().to_string())
                    .collect(),
                default_for: if b.name == builtin::DEFAULT {
                    vec!["assess", "kg-limit", "report", "weather-sim"]
                } else {
                    vec![]
                },
                sha256: b.sha256(),
            }
        }
        BuiltinKind::ParametricRoll => {
            let r = ParamRollRules::builtin()?;
            Listed {
                name: b.label(),
                kind: "parametric_roll",
                title: r.name,
                instrument: format!(
                    "MSC.1/Circ.1627, second-generation intact stability criteria (status: {})",
                    r.status
                ),
                paragraphs: vec!["parametric roll, Level 1 and Level 2".into()],
                includes: vec![],
                default_for: vec!["paramroll"],
                sha256: b.sha256(),
            }
        }
    })
}

pub fn run(cmd: &RulesCommand) -> anyhow::Result<Outcome> {
    match cmd {
        RulesCommand::Show(b) => {
            let mut warnings = vec![];
            if b.kind == BuiltinKind::Criteria {
                let set = b.rule_set()?;
                let included: Vec<String> = set.source_files[1..]
                    .iter()
                    .filter_map(|p| builtin::of_path(p))
                    .map(|i| format!("{}.toml", i.name))
                    .collect();
                if !included.is_empty() {
                    warnings.push(format!(
                        "{} includes {}: a copy reads them from its own folder, so save them \
                         there (`intact rules show NAME > NAME.toml`), or include them as \
                         `builtin:NAME` instead",
                        b.label(),
                        included.join(", ")
                    ));
                }
            }
            Ok(Outcome::success(b.text.to_string(), warnings))
        }
        RulesCommand::List { json } => {
            let all = BUILTIN
                .iter()
                .map(listed)
                .collect::<anyhow::Result<Vec<_>>>()?;
            if *json {
                return Ok(Outcome::success(
                    crate::cli::json::json_text(
                        "rules list",
                        &[],
                        &[],
                        &crate::cli::json::listed("rule_sets", &all),
                    )? + "\n",
                    vec![],
                ));
            }
            let mut s = String::from(
                "Built-in rule sets: give one with --rules builtin:NAME; \
                 `intact rules show NAME` prints its TOML text.\n",
            );
            for l in &all {
                let _ = writeln!(s, "\n{}  ({})", l.name, l.kind.replace('_', " "));
                let _ = writeln!(s, "  {}", l.title);
                let _ = writeln!(s, "  instrument: {}", l.instrument);
                let _ = writeln!(s, "  paragraphs: {}", l.paragraphs.join(", "));
                if !l.includes.is_empty() {
                    let _ = writeln!(s, "  includes:   {}", l.includes.join(", "));
                }
                if !l.default_for.is_empty() {
                    let _ = writeln!(s, "  default of: {}", l.default_for.join(", "));
                }
                let _ = writeln!(s, "  sha256:     {}", l.sha256);
            }
            Ok(Outcome::success(s, vec![]))
        }
    }
}
