//! `GET /api/v1/openapi.json`: the OpenAPI 3.1 description of the API, its paths from
//! [`ROUTES`] and its bodies' schemas derived from the handlers' types (schemars).

use super::jobs::{JobRequest, JobView, Submitted};
use super::quick::AssessRequest;
use super::store::ShipRow;
use schemars::{schema_for, JsonSchema};
use serde_json::{json, Map, Value};

/// One operation: method, path, summary, request body (schema name, media type), answers.
struct Route {
    method: &'static str,
    path: &'static str,
    summary: &'static str,
    body: Option<(&'static str, &'static str)>,
    answers: &'static [(&'static str, &'static str)],
}

const ROUTES: &[Route] = &[
    Route { method: "get", path: "/healthz", summary: "Liveness: `ok`", body: None, answers: &[("200", "ok")] },
    Route { method: "get", path: "/api/v1/openapi.json", summary: "This document", body: None, answers: &[("200", "OpenAPI 3.1")] },
    Route { method: "get", path: "/api/v1/ships", summary: "Every stored ship: id, name, revision, upload time", body: None, answers: &[("200", "{ships: [ShipRow]}")] },
    Route { method: "post", path: "/api/v1/ships", summary: "Upload a ship bundle (.tar.gz or .zip, ship.toml at its root); the id is the SHA-256 of its normalised contents", body: Some(("", "application/octet-stream")), answers: &[("201", "ShipRow (new)"), ("200", "ShipRow (stored before)"), ("400", "bad bundle or ship file: the command line's message"), ("401", "no or wrong token"), ("413", "upload too large")] },
    Route { method: "post", path: "/api/v1/ships/{id}/assess", summary: "The assessment, byte for byte `intact assess --json`", body: Some(("AssessRequest", "application/json")), answers: &[("200", "the assessment JSON"), ("400", "bad request"), ("404", "no such ship")] },
    Route { method: "post", path: "/api/v1/ships/{id}/jobs", summary: "Queue a long job; a finished job of the same ship, kind, options and version is returned at once", body: Some(("JobRequest", "application/json")), answers: &[("202", "Submitted (queued)"), ("200", "Submitted (finished before)"), ("400", "bad request"), ("404", "no such ship"), ("429", "queue full")] },
    Route { method: "get", path: "/api/v1/jobs/{id}", summary: "A job's status, progress, result or error", body: None, answers: &[("200", "JobView"), ("404", "no such job")] },
    Route { method: "delete", path: "/api/v1/jobs/{id}", summary: "Cancel a queued or running job", body: None, answers: &[("200", "JobView"), ("409", "the job has ended")] },
    Route { method: "get", path: "/api/v1/jobs/{id}/report.html", summary: "A finished report job's booklet (HTML)", body: None, answers: &[("200", "text/html"), ("409", "not done yet")] },
];

fn schema<T: JsonSchema>() -> Value {
    serde_json::to_value(schema_for!(T)).unwrap_or(Value::Null)
}

/// The document.
pub fn document() -> Value {
    let mut paths = Map::new();
    for r in ROUTES {
        let mut op = Map::new();
        op.insert("summary".into(), json!(r.summary));
        if r.path.contains("{id}") {
            op.insert(
                "parameters".into(),
                json!([{"name": "id", "in": "path", "required": true, "schema": {"type": "string"}}]),
            );
        }
        if let Some((name, media)) = r.body {
            let s = if name.is_empty() {
                json!({"type": "string", "format": "binary"})
            } else {
                json!({"$ref": format!("#/components/schemas/{name}")})
            };
            op.insert(
                "requestBody".into(),
                json!({"required": media != "application/json", "content": {media: {"schema": s}}}),
            );
        }
        let answers: Map<String, Value> = r
            .answers
            .iter()
            .map(|(code, what)| (code.to_string(), json!({"description": what})))
            .collect();
        op.insert("responses".into(), Value::Object(answers));
        paths
            .entry(r.path)
            .or_insert_with(|| json!({}))
            .as_object_mut()
            .expect("a path item is an object")
            .insert(r.method.into(), Value::Object(op));
    }
    json!({
        "openapi": "3.1.0",
        "info": {"title": "intact assessment service", "version": env!("CARGO_PKG_VERSION")},
        "paths": paths,
        "components": {"securitySchemes": {"bearer": {"type": "http", "scheme": "bearer"}},
            "schemas": {
                "AssessRequest": schema::<AssessRequest>(),
                "JobRequest": schema::<JobRequest>(),
                "Submitted": schema::<Submitted>(),
                "JobView": schema::<JobView>(),
                "ShipRow": schema::<ShipRow>(),
            }},
    })
}

#[cfg(test)]
mod tests {
    #[test]
    fn every_route_of_the_router_is_described() {
        let doc = super::document();
        let paths = doc["paths"].as_object().unwrap();
        let router = include_str!("routes.rs");
        for line in router.lines().filter(|l| l.contains(".route(\"")) {
            let path = line.split('"').nth(1).unwrap();
            assert!(paths.contains_key(path), "{path} is not in the document");
        }
        assert_eq!(paths.len(), 7);
        assert!(doc["components"]["schemas"]["JobRequest"]["properties"]["kind"].is_object());
    }
}
