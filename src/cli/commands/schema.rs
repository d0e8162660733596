//! `intact schema COMMAND`: the JSON Schema (draft 2020-12) of a command's `--json` output,
//! derived from the types the command serialises (the leading keys of [`crate::cli::json`]
//! and the result's own), so that the schema cannot drift from the output.

use super::check_hull::CheckJson;
use super::gz::GzJson;
use super::gz_wave::{CurveJson, SweepJson};
use super::hydrostatics::HydroJson;
use super::rules::Listed;
use super::tanks::TankTables;
use crate::cli::json::{Envelope, EnvelopeOfAssessment, EnvelopeOwnVersion};
use crate::cli::Outcome;
use intact::assessment::kg_limit::KgLimits;
use intact::assessment::weather_sim::WeatherSimOutput;
use intact::assessment::Assessment;
use intact::dynamics::decay::DecayFit;
use intact::dynamics::in_waves::direct::DirectComparison;
use intact::hydrostatics::table::KnTable;
use intact::paramroll::summary::ParamRollSummary;
use intact::report::compare::ComparisonReport;
use schemars::{JsonSchema, Schema};
use serde_json::Value;

/// Every command with `--json`, named as its output's `command` key.
pub const COMMANDS: [&str; 14] = [
    "assess",
    "check-hull",
    "compare",
    "damping fit",
    "gz",
    "gz-wave",
    "hydrostatics",
    "kg-limit",
    "kn",
    "paramroll",
    "roll3dof",
    "rules list",
    "tanks",
    "weather-sim",
];

/// A list under one key, as `listed` prints it.
#[derive(JsonSchema)]
#[allow(dead_code)]
struct Rows<T> {
    rows: Vec<T>,
}

#[derive(JsonSchema)]
#[allow(dead_code)]
struct Runs<T> {
    runs: Vec<T>,
}

// The outputs of two shapes: each shape a whole output, so that each is closed on its own.

/// `hydrostatics`: one record (a condition or a draft), or a table over drafts.
#[derive(JsonSchema)]
#[serde(untagged)]
#[allow(dead_code)]
enum HydrostaticsOutput {
    One(Envelope<'static, HydroJson>),
    Table(Envelope<'static, Rows<HydroJson>>),
}

/// `gz-wave`: the curve on one crest position, or GM over a sweep of crest positions.
#[derive(JsonSchema)]
#[serde(untagged)]
#[allow(dead_code)]
enum GzWaveOutput {
    Curve(Envelope<'static, CurveJson<'static>>),
    Sweep(Envelope<'static, SweepJson>),
}

/// `roll3dof`: one run, or the runs of a speed sweep.
#[derive(JsonSchema)]
#[serde(untagged)]
#[allow(dead_code)]
enum Roll3dofOutput {
    One(Envelope<'static, DirectComparison>),
    Sweep(Envelope<'static, Runs<DirectComparison>>),
}

/// `rules list`.
#[derive(JsonSchema)]
#[allow(dead_code)]
struct RulesList {
    rule_sets: Vec<Listed>,
}

/// The schema of `command`'s JSON, with `command` fixed to its name; `None` for a command
/// without `--json`.
pub fn schema_of(command: &str) -> Option<Value> {
    fn of<T: JsonSchema>() -> Schema {
        schemars::generate::SchemaSettings::draft2020_12()
            .for_serialize()
            .into_generator()
            .into_root_schema_for::<T>()
    }
    let mut s: Value = match command {
        "assess" => of::<EnvelopeOfAssessment<'static, Assessment>>(),
        "check-hull" => of::<Envelope<'static, CheckJson<'static>>>(),
        "compare" => of::<EnvelopeOwnVersion<'static, ComparisonReport<'static>>>(),
        "damping fit" => of::<Envelope<'static, DecayFit>>(),
        "gz" => of::<Envelope<'static, GzJson<'static>>>(),
        "gz-wave" => of::<GzWaveOutput>(),
        "hydrostatics" => of::<HydrostaticsOutput>(),
        "kg-limit" => of::<Envelope<'static, KgLimits>>(),
        "kn" => of::<Envelope<'static, KnTable>>(),
        "paramroll" => of::<Envelope<'static, ParamRollSummary>>(),
        "roll3dof" => of::<Roll3dofOutput>(),
        "rules list" => of::<Envelope<'static, RulesList>>(),
        "tanks" => of::<Envelope<'static, TankTables<'static>>>(),
        "weather-sim" => of::<Envelope<'static, WeatherSimOutput>>(),
        _ => return None,
    }
    .into();
    // Every object of the output has only the keys its type serialises: closed at the root
    // and in each definition (`unevaluatedProperties` also sees keys of `anyOf` branches
    // and of flattened results).
    close(s.as_object_mut().expect("a root schema is an object"));
    if let Some(defs) = s.get_mut("$defs").and_then(|d| d.as_object_mut()) {
        for d in defs.values_mut().filter_map(|d| d.as_object_mut()) {
            close(d);
        }
    }
    s["title"] = format!("intact {command} --json").into();
    // `command` names the command, in the root or in each shape's definition
    let fix = |o: &mut Value| {
        if let Some(c) = o
            .get_mut("properties")
            .and_then(|p| p.get_mut("command"))
            .and_then(|c| c.as_object_mut())
        {
            c.insert("const".into(), command.into());
        }
    };
    fix(&mut s);
    if let Some(defs) = s.get_mut("$defs").and_then(|d| d.as_object_mut()) {
        defs.values_mut()
            .filter(|d| d.pointer("/properties/all_warnings").is_some())
            .for_each(fix);
    }
    Some(s)
}

/// Refuses keys the object schema `o` does not name, when it names any.
fn close(o: &mut serde_json::Map<String, Value>) {
    if o.contains_key("properties") {
        o.insert("unevaluatedProperties".into(), false.into());
    }
}

/// The schema as `intact schema` prints it (and `docs/schema/` holds it), with a final
/// newline.
pub fn schema_text(command: &str) -> Option<String> {
    schema_of(command)
        .map(|s| serde_json::to_string_pretty(&s).expect("a schema serialises") + "\n")
}

pub fn run(path: &[String]) -> anyhow::Result<Outcome> {
    let command = path.join(" ");
    match schema_text(&command) {
        Some(text) => Ok(Outcome::success(text, vec![])),
        None => anyhow::bail!(
            "no command `intact {command}` with --json; schemas: {}",
            COMMANDS.join(", ")
        ),
    }
}
