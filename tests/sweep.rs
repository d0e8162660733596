//! Sweeps on this machine: the merged result of N shards is byte-identical to the run of all
//! cases at once (N = 1, 2, 7); a rerun after results were lost (a killed shard) runs only the
//! missing cases; each case's output is the command's own `--json`; the merge refuses a folder
//! with a case missing or a result of another plan.

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::SystemTime;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn intact(args: &[&str], cwd: &Path) -> Output {
    let out = Command::new(env!("CARGO_BIN_EXE_intact"))
        .args(args)
        .current_dir(cwd)
        .env_remove("SLURM_ARRAY_TASK_ID")
        .env_remove("JOB_COMPLETION_INDEX")
        .env_remove("SLURM_ARRAY_TASK_COUNT")
        .output()
        .unwrap();
    assert!(
        !String::from_utf8_lossy(&out.stderr).contains("panicked"),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

fn ok(args: &[&str], cwd: &Path) -> String {
    let out = intact(args, cwd);
    assert!(
        out.status.code() == Some(0) || out.status.code() == Some(1),
        "{args:?}: {:?}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// Two hull revisions of the box barge (rev-b 1 m deeper in the same hull file: KG 6 → 7 m in
/// its design condition) × both conditions × two rule sets: 8 `assess` cases.
fn box_sweep(dir: &Path) -> PathBuf {
    let barge = root().join("ships/box-barge");
    let text = std::fs::read_to_string(barge.join("ship.toml")).unwrap();
    for (rev, kg) in [("rev-a", None), ("rev-b", Some("7.0"))] {
        let d = dir.join("hulls").join(rev);
        std::fs::create_dir_all(&d).unwrap();
        std::fs::copy(barge.join("box.stl"), d.join("box.stl")).unwrap();
        let mut t = text.clone();
        if let Some(kg) = kg {
            let line = t
                .lines()
                .find(|l| l.trim_start().starts_with("kg"))
                .unwrap()
                .to_string();
            t = t.replacen(&line, &format!("kg = {kg}"), 1);
        }
        std::fs::write(d.join("ship.toml"), t).unwrap();
    }
    let sweep = dir.join("SWEEP.toml");
    std::fs::write(
        &sweep,
        "# box-barge revisions\ncommand = \"assess\"\nrevisions = \"hulls\"\nconditions = [\"design\", \"light\"]\nrules = [\"builtin:default\", \"builtin:is2008-general\"]\n",
    )
    .unwrap();
    sweep
}

fn plan(dir: &Path, shards: usize) -> String {
    let name = format!("plan-{shards}.json");
    ok(
        &[
            "sweep",
            "plan",
            "SWEEP.toml",
            "--out",
            &name,
            "--shards",
            &shards.to_string(),
        ],
        dir,
    );
    name
}

fn merged(dir: &Path, results: &str) -> Vec<u8> {
    let out = format!("{results}.merged.json");
    ok(
        &[
            "sweep",
            "merge",
            results,
            "--out",
            &out,
            "--csv",
            &format!("{results}.csv"),
        ],
        dir,
    );
    std::fs::read(dir.join(out)).unwrap()
}

fn result_files(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.file_name().unwrap().len() == 69)
        .collect();
    v.sort();
    v
}

#[test]
fn shards_merge_to_the_single_run_byte_for_byte() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    box_sweep(dir);
    let all = plan(dir, 1);
    ok(&["sweep", "run", &all, "--out", "single"], dir);
    let reference = merged(dir, "single");

    let m: Value = serde_json::from_slice(&reference).unwrap();
    let cases = m["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 8);
    assert_eq!(m["summary"]["cases"], 8);
    // plan order: revision, then condition, then rule set
    let inputs: Vec<(String, String, String)> = cases
        .iter()
        .map(|c| {
            let i = &c["inputs"];
            (
                i["ship"].as_str().unwrap().into(),
                i["condition"].as_str().unwrap().into(),
                i["rules"].as_str().unwrap().into(),
            )
        })
        .collect();
    assert_eq!(
        inputs[0],
        (
            "hulls/rev-a/ship.toml".into(),
            "design".into(),
            "builtin:default".into()
        )
    );
    assert_eq!(
        inputs[3],
        (
            "hulls/rev-a/ship.toml".into(),
            "light".into(),
            "builtin:is2008-general".into()
        )
    );
    assert_eq!(inputs[4].0, "hulls/rev-b/ship.toml");
    // the box's closed form: GM = T/2 + B²/(12 T) − KG, T = 5 m, B = 20 m, KG 6 m (rev-a) and
    // 7 m (rev-b)
    let gm = |t: f64, kg: f64| t / 2.0 + 20.0 * 20.0 / (12.0 * t) - kg;
    let gm_of = |c: &Value| c["output"]["conditions"][0]["gz"]["gm_m"].as_f64().unwrap();
    assert!((gm_of(&cases[0]) - gm(5.0, 6.0)).abs() < 1e-6);
    assert!((gm_of(&cases[4]) - gm(5.0, 7.0)).abs() < 1e-6);

    for n in [1usize, 2, 7] {
        let p = plan(dir, n);
        let results = format!("shards-{n}");
        for i in 0..n {
            ok(
                &[
                    "sweep",
                    "run",
                    &p,
                    "--shard",
                    &format!("{i}/{n}"),
                    "--out",
                    &results,
                ],
                dir,
            );
        }
        assert_eq!(merged(dir, &results), reference, "{n} shards");
        assert_eq!(
            std::fs::read(dir.join(format!("{results}.csv"))).unwrap(),
            std::fs::read(dir.join("single.csv")).unwrap()
        );
    }
    // with 7 shards and 8 cases of equal cost pairs, every shard holds at least one case
    let p7: Value =
        serde_json::from_slice(&std::fs::read(dir.join("plan-7.json")).unwrap()).unwrap();
    assert!(p7["shards"]
        .as_array()
        .unwrap()
        .iter()
        .all(|s| !s["cases"].as_array().unwrap().is_empty()));

    // the shard taken from the batch scheduler's variable is the same shard
    let out = Command::new(env!("CARGO_BIN_EXE_intact"))
        .args(["sweep", "run", "plan-2.json", "--out", "env-2"])
        .current_dir(dir)
        .env("SLURM_ARRAY_TASK_ID", "1")
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    let by_flag = result_files(&dir.join("shards-2"));
    let p2: Value =
        serde_json::from_slice(&std::fs::read(dir.join("plan-2.json")).unwrap()).unwrap();
    let ids: Vec<String> = p2["shards"][1]["cases"]
        .as_array()
        .unwrap()
        .iter()
        .map(|i| {
            p2["cases"][i.as_u64().unwrap() as usize]["id"]
                .as_str()
                .unwrap()
                .to_string()
        })
        .collect();
    let env_files: Vec<String> = result_files(&dir.join("env-2"))
        .iter()
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    let mut ids_sorted = ids.clone();
    ids_sorted.sort();
    assert_eq!(env_files, ids_sorted);
    assert_eq!(by_flag.len(), 8);
}

#[test]
fn each_case_holds_the_commands_own_json() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    std::fs::write(
        dir.join("SWEEP.toml"),
        format!(
            "command = \"kg-limit\"\nships = [{:?}]\ndrafts_m = [8.0, 9.0]\ntrims_m = [0.0, -0.5]\n",
            root().join("ships/s175/ship.toml").display().to_string()
        ),
    )
    .unwrap();
    let p = plan(dir, 2);
    ok(&["sweep", "run", &p, "--out", "r"], dir);
    let m: Value = serde_json::from_slice(&merged(dir, "r")).unwrap();
    let cases = m["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 4);
    let ship = root().join("ships/s175/ship.toml");
    for (c, (draft, trim)) in
        cases
            .iter()
            .zip([("8", "0"), ("8", "-0.5"), ("9", "0"), ("9", "-0.5")])
    {
        let direct = ok(
            &[
                "--quiet",
                "kg-limit",
                ship.to_str().unwrap(),
                "--json",
                &format!("--drafts={draft}:{draft}:1"),
                &format!("--trim={trim}"),
            ],
            dir,
        );
        let direct: Value = serde_json::from_str(&direct).unwrap();
        assert_eq!(c["output"], direct, "draft {draft}, trim {trim}");
    }
    let csv = std::fs::read_to_string(dir.join("r.csv")).unwrap();
    assert_eq!(csv.lines().count(), 5);
    // each row: the case's axis values and the limiting KG its JSON gives
    let mut rows = csv::Reader::from_reader(csv.as_bytes());
    let head = rows.headers().unwrap().clone();
    let col = |name: &str| head.iter().position(|h| h == name).unwrap();
    for (row, c) in rows.records().zip(cases) {
        let row = row.unwrap();
        assert_eq!(&row[col("command")], "kg-limit");
        assert_eq!(
            row[col("draft_m")].parse::<f64>().unwrap(),
            c["inputs"]["draft_m"].as_f64().unwrap()
        );
        assert_eq!(&row[col("key_result")], "kg_max_m");
        // the S175 has a limiting KG at these drafts (a number, not "not found")
        let kg: f64 = row[col("key_value")].parse().unwrap();
        assert_eq!(kg, c["output"]["limits"][0]["kg_max_m"].as_f64().unwrap());
    }
}

#[test]
fn a_rerun_after_a_killed_shard_runs_only_what_is_missing() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    box_sweep(dir);
    let p = plan(dir, 1);
    ok(&["sweep", "run", &p, "--out", "r"], dir);
    let reference = merged(dir, "r");
    let files = result_files(&dir.join("r"));
    assert_eq!(files.len(), 8);
    // a shard killed part-way: three results never written, one temporary file half written
    let mtime = |p: &Path| std::fs::metadata(p).unwrap().modified().unwrap();
    let kept: Vec<(PathBuf, SystemTime)> =
        files[3..].iter().map(|p| (p.clone(), mtime(p))).collect();
    for f in &files[..3] {
        std::fs::remove_file(f).unwrap();
    }
    std::fs::write(dir.join("r/.partial-killed"), b"{\"format\": \"intact-swe").unwrap();
    // the merge refuses the incomplete folder
    let out = intact(&["sweep", "merge", "r", "--out", "incomplete.json"], dir);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("3 of 8 cases have no result"));
    assert!(!dir.join("incomplete.json").exists());

    let again = ok(&["sweep", "run", &p, "--out", "r"], dir);
    assert!(again.contains("ran 3, skipped 5"), "{again}");
    for (f, t) in &kept {
        assert_eq!(mtime(f), *t, "{} was written again", f.display());
    }
    assert_eq!(merged(dir, "r"), reference);
    let third = ok(&["sweep", "run", &p, "--out", "r"], dir);
    assert!(third.contains("ran 0, skipped 8"), "{third}");
}

#[test]
fn the_merge_and_the_run_refuse_what_does_not_belong() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    let sweep = box_sweep(dir);
    let p = plan(dir, 1);
    ok(&["sweep", "run", &p, "--out", "r"], dir);
    // another plan's result in the folder
    std::fs::write(
        &sweep,
        "command = \"gz\"\nrevisions = \"hulls\"\nconditions = [\"design\"]\nheels = \"0:30:10\"\n",
    )
    .unwrap();
    ok(&["sweep", "plan", "SWEEP.toml", "--out", "gz.json"], dir);
    ok(&["sweep", "run", "gz.json", "--out", "g"], dir);
    let stray = result_files(&dir.join("g")).remove(0);
    std::fs::copy(&stray, dir.join("r").join(stray.file_name().unwrap())).unwrap();
    let out = intact(&["sweep", "merge", "r", "--out", "m.json"], dir);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("not in the plan"));
    // another plan's run into the same folder
    let out = intact(&["sweep", "run", "gz.json", "--out", "r"], dir);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("holds the results of another plan"));
    // a ship file changed after the plan: its cases are not run
    let ship = dir.join("hulls/rev-a/ship.toml");
    let t = std::fs::read_to_string(&ship).unwrap();
    std::fs::write(&ship, t + "\n# edited\n").unwrap();
    let out = intact(&["sweep", "run", "gz.json", "--out", "g2"], dir);
    assert_eq!(out.status.code(), Some(2));
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        stdout.contains("ran 1, skipped 0")
            && stdout.contains("changed or unreadable since the plan"),
        "{stdout}"
    );
    // a shard of a count the plan was not made for
    let out = intact(
        &["sweep", "run", "gz.json", "--shard", "0/3", "--out", "g3"],
        dir,
    );
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("the plan has 1 shards"));
}

#[test]
fn an_edited_include_of_a_rule_file_changes_the_case_id() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    let general = ok(&["rules", "show", "is2008-general"], dir);
    std::fs::write(dir.join("general.toml"), &general).unwrap();
    std::fs::write(
        dir.join("top.toml"),
        "name = \"mine\"\ninstrument = \"test\"\ninclude = [\"general.toml\"]\n",
    )
    .unwrap();
    std::fs::write(
        dir.join("SWEEP.toml"),
        format!(
            "command = \"assess\"\nships = [{:?}]\nconditions = [\"design\"]\nrules = [\"top.toml\"]\n",
            root().join("ships/box-barge/ship.toml").display().to_string()
        ),
    )
    .unwrap();
    let id = |dir: &Path| {
        ok(&["sweep", "plan", "SWEEP.toml", "--out", "p.json"], dir);
        let p: Value = serde_json::from_slice(&std::fs::read(dir.join("p.json")).unwrap()).unwrap();
        let roles: Vec<&str> = p["cases"][0]["files"]
            .as_array()
            .unwrap()
            .iter()
            .map(|f| f["role"].as_str().unwrap())
            .collect();
        assert_eq!(
            roles,
            ["ship file", "hull geometry", "rule file", "rule file"]
        );
        p["cases"][0]["id"].as_str().unwrap().to_string()
    };
    let before = id(dir);
    assert_eq!(id(dir), before, "the same inputs give the same id");
    std::fs::write(dir.join("general.toml"), general + "\n# edited\n").unwrap();
    assert_ne!(id(dir), before);
}
