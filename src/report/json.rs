//! The one top-level shape of every command's JSON: the same leading keys —
//! `schema_version`, `tool` (name and version), `command`, `inputs` (the files read, each
//! with its SHA-256) and `all_warnings` (every warning the command gave, printed on standard
//! error unless `--quiet`) — then the result's own keys. An assessment carries the
//! schema version, the tool and the inputs itself, a comparison its own schema version.

use crate::assessment::inputs::{sha256_hex, shown_path, InputFile};
use crate::assessment::{Assessment, ToolInfo, SCHEMA_VERSION};
use schemars::JsonSchema;
use serde::Serialize;
use std::path::Path;

/// The leading keys of a command whose result carries none of its own.
#[derive(Serialize, JsonSchema)]
pub struct Envelope<'a, T: ?Sized> {
    pub schema_version: u32,
    pub tool: ToolInfo,
    pub command: &'a str,
    pub inputs: &'a [InputFile],
    pub all_warnings: &'a [String],
    #[serde(flatten)]
    pub result: &'a T,
}

/// The leading keys of a result that carries its own `schema_version` (a comparison).
#[derive(Serialize, JsonSchema)]
pub struct EnvelopeOwnVersion<'a, T: ?Sized> {
    pub tool: ToolInfo,
    pub command: &'a str,
    pub inputs: &'a [InputFile],
    pub all_warnings: &'a [String],
    #[serde(flatten)]
    pub result: &'a T,
}

/// The leading keys of a result that carries the schema version, the tool and the inputs
/// itself (an assessment).
#[derive(Serialize, JsonSchema)]
pub struct EnvelopeOfAssessment<'a, T: ?Sized> {
    pub command: &'a str,
    pub all_warnings: &'a [String],
    #[serde(flatten)]
    pub result: &'a T,
}

fn tool() -> ToolInfo {
    ToolInfo {
        name: "intact",
        version: env!("CARGO_PKG_VERSION"),
    }
}

/// Pretty JSON of `result` (a struct or map) under the leading keys, without a final newline.
pub fn json_text<T: Serialize + ?Sized>(
    command: &str,
    inputs: &[InputFile],
    warnings: &[String],
    result: &T,
) -> serde_json::Result<String> {
    serde_json::to_string_pretty(&Envelope {
        schema_version: SCHEMA_VERSION,
        tool: tool(),
        command,
        inputs,
        all_warnings: warnings,
        result,
    })
}

/// [`json_text`] for a result that carries its own `schema_version` (a comparison).
pub fn json_text_own_version<T: Serialize + ?Sized>(
    command: &str,
    inputs: &[InputFile],
    warnings: &[String],
    result: &T,
) -> serde_json::Result<String> {
    serde_json::to_string_pretty(&EnvelopeOwnVersion {
        tool: tool(),
        command,
        inputs,
        all_warnings: warnings,
        result,
    })
}

/// [`json_text`] for a result that already carries the schema version, the tool and the
/// inputs (an assessment).
pub fn json_text_of_assessment<T: Serialize + ?Sized>(
    command: &str,
    warnings: &[String],
    result: &T,
) -> serde_json::Result<String> {
    serde_json::to_string_pretty(&EnvelopeOfAssessment {
        command,
        all_warnings: warnings,
        result,
    })
}

/// The standard output of `intact assess --json`: [`json_text_of_assessment`] with a final
/// newline and no number printed as a negative zero ([`super::negative_zero`]). The command
/// line and the service print this one text.
pub fn assess_json_text(warnings: &[String], a: &Assessment) -> serde_json::Result<String> {
    let text = json_text_of_assessment("assess", warnings, a)? + "\n";
    Ok(super::negative_zero::without_negative_zeros(&text))
}

/// A file read by a command, named as given (its file name when absolute).
pub fn input_file(role: &'static str, path: &Path) -> InputFile {
    InputFile {
        role,
        path: shown_path(path),
        sha256: sha256_hex(path),
    }
}

/// A list result under one key (`{name: items}`), for the leading keys to sit beside it.
pub fn listed<'a, T: Serialize>(
    name: &'static str,
    items: &'a [T],
) -> std::collections::BTreeMap<&'static str, &'a [T]> {
    [(name, items)].into_iter().collect()
}
