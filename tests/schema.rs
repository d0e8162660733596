//! The JSON Schemas of the `--json` outputs: the files in `docs/schema/` are what
//! `intact schema COMMAND` prints (regenerate them with `INTACT_WRITE_SCHEMAS=1 cargo test
//! --test schema`), and every sample's output of every command validates against its
//! schema, which refuses a key the output types do not have.

mod common;

use common::{exited, intact, json, root, stderr, stdout, temp_dir};
use serde_json::Value;
use std::path::PathBuf;

/// Every command with `--json`, as `intact schema` names it.
const COMMANDS: [&str; 14] = [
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

const SAMPLES: [&str; 3] = ["box-barge", "s175", "wigley"];

fn schema_file(command: &str) -> PathBuf {
    root()
        .join("docs/schema")
        .join(format!("{}.json", command.replace(' ', "-")))
}

fn printed_schema(command: &str) -> String {
    let mut args = vec!["schema"];
    args.extend(command.split(' '));
    stdout(&exited(intact(&args), 0))
}

fn validator(command: &str) -> jsonschema::Validator {
    let p = schema_file(command);
    let text = std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    let schema: Value = serde_json::from_str(&text).unwrap();
    jsonschema::validator_for(&schema).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// The schema violations of `v` (at most 10), each with where it is.
fn violations(command: &str, v: &Value) -> Vec<String> {
    validator(command)
        .iter_errors(v)
        .take(10)
        .map(|e| {
            let m: String = e.to_string().chars().take(300).collect();
            format!("{}: {m}", e.instance_path())
        })
        .collect()
}

#[test]
fn committed_schemas_are_what_the_binary_prints() {
    let write = std::env::var_os("INTACT_WRITE_SCHEMAS").is_some();
    let mut stale = Vec::new();
    for c in COMMANDS {
        let printed = printed_schema(c);
        let p = schema_file(c);
        if write {
            std::fs::write(&p, &printed).unwrap();
        }
        if std::fs::read_to_string(&p).ok().as_deref() != Some(printed.as_str()) {
            stale.push(p.display().to_string());
        }
    }
    assert!(
        stale.is_empty(),
        "stale schema files (regenerate: INTACT_WRITE_SCHEMAS=1 cargo test --test schema): {stale:?}"
    );
    // no other file: each one is a command's
    let listed: Vec<String> = std::fs::read_dir(root().join("docs/schema"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| {
            !COMMANDS
                .iter()
                .any(|c| format!("{}.json", c.replace(' ', "-")) == *n)
        })
        .collect();
    assert!(listed.is_empty(), "files of no command: {listed:?}");
}

#[test]
fn a_command_without_json_has_no_schema() {
    for args in [&["schema", "report"][..], &["schema", "nonsense"]] {
        let o = exited(intact(args), 2);
        assert!(stdout(&o).is_empty());
        assert!(
            stderr(&o).contains("schemas: assess, check-hull"),
            "{}",
            stderr(&o)
        );
    }
}

/// The command's JSON (exit 0 or 1: a verdict, not bad input).
fn run(args: &[&str]) -> Value {
    let mut a = args.to_vec();
    a.push("--json");
    let o = intact(&a);
    let code = o.status.code().unwrap();
    assert!(code == 0 || code == 1, "{a:?}: exit {code}: {}", stderr(&o));
    json(&o)
}

#[test]
fn every_samples_output_of_every_command_meets_its_schema() {
    let dir = temp_dir("schema-outputs");
    let mut failures = Vec::new();
    let mut covered = std::collections::BTreeSet::new();
    let mut check = |command: &'static str, args: &[&str]| {
        let v = run(args);
        assert_eq!(v["command"], command, "{args:?}");
        covered.insert(command);
        failures.extend(
            violations(command, &v)
                .into_iter()
                .map(|e| format!("{args:?}: {e}")),
        );
        v
    };
    let mut assessed = Vec::new();
    for sample in SAMPLES {
        let ship = common::ship(sample);
        let ship = ship.to_str().unwrap();
        let design = |cmd: &'static str, extra: &[&'static str]| {
            let mut a = vec![cmd, ship, "--condition", "design"];
            a.extend_from_slice(extra);
            a
        };
        let a = check("assess", &["assess", ship]);
        let file = dir.join(format!("{sample}.json"));
        std::fs::write(&file, serde_json::to_string(&a).unwrap()).unwrap();
        assessed.push(file);
        check("assess", &["assess", ship, "--outside-range", "simulated"]);
        let html = dir.join(format!("{sample}.html"));
        check(
            "assess",
            &["assess", ship, "--html", html.to_str().unwrap()],
        );
        check("check-hull", &["check-hull", ship]);
        check("gz", &design("gz", &["--heels", "0:60:10"]));
        let wave = ["--wave-length", "50", "--wave-height", "1"];
        let mut crest = wave.to_vec();
        crest.extend(["--crest", "25", "--heels", "0:30:10"]);
        check("gz-wave", &design("gz-wave", &crest));
        let mut crests = wave.to_vec();
        crests.extend(["--crests", "4"]);
        check("gz-wave", &design("gz-wave", &crests));
        check("hydrostatics", &design("hydrostatics", &[]));
        let d = a["conditions"][0]["hydrostatics"]["draft_m"]
            .as_f64()
            .unwrap();
        let draft = format!("{:.2}", 0.8 * d);
        let drafts = format!("{:.2}:{:.2}:{:.2}", 0.6 * d, d, 0.2 * d);
        check("hydrostatics", &["hydrostatics", ship, "--draft", &draft]);
        check("hydrostatics", &["hydrostatics", ship, "--drafts", &drafts]);
        check("kg-limit", &["kg-limit", ship, "--drafts", &drafts]);
        let with_kg = check("assess", &["assess", ship, "--kg-drafts", &drafts]);
        assert!(!with_kg["kg_limits"]["limits"]
            .as_array()
            .unwrap()
            .is_empty());
        let disp = a["conditions"][0]["hydrostatics"]["displacement_t"]
            .as_f64()
            .unwrap();
        let disps = format!("{:.0}:{:.0}:{:.0}", 0.8 * disp, disp, 0.2 * disp);
        check(
            "kn",
            &["kn", ship, "--displacements", &disps, "--heels", "0:40:20"],
        );
        check("paramroll", &design("paramroll", &[]));
        check(
            "weather-sim",
            &design("weather-sim", &["--realisations", "2", "--duration", "600"]),
        );
        let roll = ["--heading", "head", "--wave-height", "1", "--periods", "10"];
        let mut one = vec!["--speed", "4"];
        one.extend(roll);
        check("roll3dof", &design("roll3dof", &one));
        let mut sweep = vec!["--speed", "0:8:8"];
        sweep.extend(roll);
        check("roll3dof", &design("roll3dof", &sweep));
    }
    let (a, b) = (assessed[0].to_str().unwrap(), assessed[1].to_str().unwrap());
    check("compare", &["compare", a, b]);
    check("compare", &["compare", a, a]);
    check(
        "damping fit",
        &[
            "damping",
            "fit",
            "tests/data/kvlcc2/model_test_21337.csv",
            "--scale",
            "68",
        ],
    );
    check("tanks", &["tanks", "ships/s175/loading.toml"]);
    check("rules list", &["rules", "list"]);
    std::fs::remove_dir_all(&dir).unwrap();
    assert_eq!(covered.len(), COMMANDS.len(), "{covered:?}");
    assert!(
        failures.is_empty(),
        "{} output(s) break their schema:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

/// The validation can fail: a key the types lack, a missing required key and a wrong type
/// are each refused.
#[test]
fn the_schema_refuses_what_the_types_do_not_serialise() {
    let v = run(&["assess", "ships/box-barge/ship.toml"]);
    assert!(violations("assess", &v).is_empty());
    let mut extra = v.clone();
    extra["conditions"][0]["criteria"][0]["extra"] = Value::from(1);
    assert_eq!(violations("assess", &extra).len(), 1, "an unknown key");
    let mut missing = v.clone();
    missing["conditions"][0]["criteria"][0]
        .as_object_mut()
        .unwrap()
        .remove("id");
    assert!(!violations("assess", &missing).is_empty(), "a missing key");
    let mut typed = v.clone();
    typed["conditions"][0]["pass"] = Value::from("yes");
    assert!(!violations("assess", &typed).is_empty(), "a wrong type");
    let mut top = v;
    top["command"] = Value::from("gz");
    assert!(!violations("assess", &top).is_empty(), "another command");
}
