//! The binary wherever it is installed: built-in rule sets, no path of the build or of the
//! machine in any output, `-` as standard output, a broken pipe, completions and man pages.

mod common;

use common::{intact, json, root, stderr, stdout, temp_dir};
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

/// A fresh scratch folder (emptied first).
fn scratch(tag: &str) -> PathBuf {
    let d = temp_dir(tag);
    std::fs::remove_dir_all(&d).unwrap();
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Copies the files of `ships/NAME` into `dir`.
fn copy_sample(name: &str, dir: &Path) {
    std::fs::create_dir_all(dir).unwrap();
    for e in std::fs::read_dir(root().join("ships").join(name)).unwrap() {
        let e = e.unwrap();
        std::fs::copy(e.path(), dir.join(e.file_name())).unwrap();
    }
}

/// Runs `exe` with `args` in `dir`, with no variable of the build in its environment.
fn run_in(exe: &Path, dir: &Path, args: &[&str]) -> Output {
    Command::new(exe)
        .args(args)
        .current_dir(dir)
        .env_clear()
        .env("SOURCE_DATE_EPOCH", "1765500000")
        .output()
        .expect("runs")
}

/// The absolute paths no output may contain: the project folder, the folder the binary was
/// built in, and `extra` (the user's folders).
fn forbidden(extra: &[&Path]) -> Vec<String> {
    let exe = PathBuf::from(env!("CARGO_BIN_EXE_intact"));
    let mut v: Vec<String> = vec![
        root().display().to_string(),
        exe.parent().unwrap().display().to_string(),
    ];
    v.extend(extra.iter().map(|p| p.display().to_string()));
    if let Ok(c) = std::fs::canonicalize(root()) {
        v.push(c.display().to_string());
    }
    v
}

fn assert_no_paths(what: &str, text: &str, paths: &[String]) {
    for p in paths {
        assert!(!text.contains(p.as_str()), "{what} names {p}:\n{text}");
    }
}

/// The binary copied to a folder outside the repository, with a copy of the S175 sample and
/// nothing else: `assess` runs from the built-in rule sets, and nothing it prints or writes
/// names the repository, the build or the folder it runs in.
#[test]
fn a_copied_binary_assesses_a_sample_outside_the_repository() {
    let tmp = scratch("installed");
    let bin = tmp.join("bin");
    std::fs::create_dir_all(&bin).unwrap();
    let exe = bin.join("intact");
    std::fs::copy(env!("CARGO_BIN_EXE_intact"), &exe).unwrap();
    let work = tmp.join("work");
    copy_sample("s175", &work.join("s175"));
    let paths = forbidden(&[&tmp]);
    assert!(
        !tmp.starts_with(root()),
        "the scratch folder is inside the repository"
    );

    // relative to the working folder, and absolute
    let abs_ship = work.join("s175/ship.toml").display().to_string();
    for ship in ["s175/ship.toml", abs_ship.as_str()] {
        let o = run_in(&exe, &work, &["assess", ship]);
        assert_eq!(o.status.code(), Some(0), "{ship}: {}", stderr(&o));
        assert!(
            stdout(&o).contains("✓ PASS — every criterion"),
            "{}",
            stdout(&o)
        );
        assert_no_paths("assess text", &stdout(&o), &paths);
        assert_no_paths("assess warnings", &stderr(&o), &paths);

        let o = run_in(&exe, &work, &["assess", ship, "--json", "--html", "r.html"]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        let v = json(&o);
        assert_no_paths("assess JSON", &stdout(&o), &paths);
        let html = std::fs::read_to_string(work.join("r.html")).unwrap();
        assert_no_paths("report HTML", &html, &paths);
        // the inputs: the ship file as given (its name when absolute), the hull relative to
        // it, the rule files built in, each with its SHA-256
        let shown = if ship.starts_with('/') {
            "ship.toml"
        } else {
            ship
        };
        assert_eq!(v["ship"]["file"], shown);
        let inputs: Vec<(String, String)> = v["inputs"]
            .as_array()
            .unwrap()
            .iter()
            .map(|i| {
                let h = i["sha256"].as_str().unwrap();
                assert_eq!(h.len(), 64, "{i}");
                (
                    i["role"].as_str().unwrap().to_string(),
                    i["path"].as_str().unwrap().to_string(),
                )
            })
            .collect();
        let want = [
            ("ship file", shown),
            ("hull geometry", "offsets.csv"),
            ("rule file", "builtin:default"),
            ("rule file", "builtin:is2008-general"),
            ("rule file", "builtin:is2008-weather"),
        ];
        let want: Vec<(String, String)> = want
            .iter()
            .map(|(a, b)| (a.to_string(), b.to_string()))
            .collect();
        assert_eq!(inputs, want);
        assert!(
            html.contains("builtin:is2008-weather") && html.contains("offsets.csv"),
            "the report names its inputs"
        );
        let o = run_in(&exe, &work, &["check-hull", ship]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        assert!(stdout(&o).starts_with("offsets.csv\n"), "{}", stdout(&o));
        assert_no_paths("check-hull", &(stdout(&o) + &stderr(&o)), &paths);
    }
    let o = run_in(&exe, &work, &["rules", "list"]);
    assert_eq!(o.status.code(), Some(0));
    assert_no_paths("rules list", &stdout(&o), &paths);
    std::fs::remove_dir_all(&tmp).unwrap();
}

/// A rule file on disk is named relative to the ship file, with the SHA-256 of its bytes.
#[test]
fn rule_files_on_disk_are_named_relative_to_the_ship_file() {
    let tmp = scratch("rules-relative");
    copy_sample("box-barge", &tmp.join("ship"));
    let text = intact(&["rules", "show", "is2008-general"]);
    std::fs::create_dir_all(tmp.join("rules")).unwrap();
    std::fs::write(tmp.join("rules/mine.toml"), &text.stdout).unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_intact"))
        .args([
            "assess",
            "ship/ship.toml",
            "--json",
            "--rules",
            &tmp.join("rules/mine.toml").display().to_string(),
        ])
        .current_dir(&tmp)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v = json(&o);
    assert_eq!(v["inputs"][2]["path"], "../rules/mine.toml");
    let sha = intact(&["rules", "list", "--json"]);
    let listed = json(&sha);
    let general = listed["rule_sets"]
        .as_array()
        .unwrap()
        .iter()
        .find(|l| l["name"] == "builtin:is2008-general")
        .unwrap();
    // the same bytes as the built-in set, so the same hash
    assert_eq!(v["inputs"][2]["sha256"], general["sha256"]);
    assert_no_paths("assess JSON", &stdout(&o), &forbidden(&[&tmp]));
    std::fs::remove_dir_all(&tmp).unwrap();
}

#[test]
fn rules_list_and_show_print_the_built_in_sets() {
    let o = intact(&["rules", "list"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let t = stdout(&o);
    for name in [
        "builtin:default",
        "builtin:is2008-general",
        "builtin:is2008-weather",
        "builtin:is2008-passenger",
        "builtin:sgisc-parametric-roll",
    ] {
        assert!(t.contains(name), "{name} not listed:\n{t}");
    }
    assert!(t.contains("International Code on Intact Stability, 2008"));
    assert!(t.contains("Part A 2.2.1") && t.contains("Part A 3.1"));
    let v = json(&intact(&["rules", "list", "--json"]));
    let names: Vec<&str> = v["rule_sets"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| l["name"].as_str().unwrap())
        .collect();
    assert_eq!(names.len(), 5);
    // `show` prints the TOML text exactly, byte for byte
    for name in [
        "default",
        "is2008-general",
        "is2008-weather",
        "is2008-passenger",
    ] {
        let o = intact(&["rules", "show", name]);
        assert_eq!(o.status.code(), Some(0));
        let file = std::fs::read(root().join(format!("rules/{name}.toml"))).unwrap();
        assert_eq!(o.stdout, file, "{name}");
    }
    let o = intact(&["rules", "show", "builtin:sgisc-parametric-roll"]);
    let file = std::fs::read(root().join("rules/sgisc-parametric-roll.toml")).unwrap();
    assert_eq!(o.stdout, file);
    // a set with includes says how a copy finds them
    let o = intact(&["rules", "show", "default"]);
    assert!(stderr(&o).contains("is2008-general.toml"), "{}", stderr(&o));
}

/// The built-in set and the same file on disk give the same assessment; a user's file can
/// include a built-in set by name.
#[test]
fn builtin_and_disk_rule_sets_assess_alike() {
    let ship = "ships/box-barge/ship.toml";
    let values = |args: &[&str]| -> Vec<(String, Option<f64>, bool)> {
        let o = intact(args);
        assert!(o.status.code().is_some_and(|c| c <= 1), "{}", stderr(&o));
        json(&o)["conditions"]
            .as_array()
            .unwrap()
            .iter()
            .flat_map(|c| c["criteria"].as_array().unwrap().clone())
            .map(|c| {
                (
                    c["id"].as_str().unwrap().to_string(),
                    c["value"].as_f64(),
                    c["pass"].as_bool().unwrap(),
                )
            })
            .collect()
    };
    let built = values(&["assess", ship, "--json"]);
    let named = values(&["assess", ship, "--json", "--rules", "builtin:default"]);
    let disk = values(&["assess", ship, "--json", "--rules", "rules/default.toml"]);
    // two conditions, seven criteria each
    assert_eq!(built.len(), 14);
    assert_eq!(built, named);
    assert_eq!(built, disk);

    let tmp = scratch("include-builtin");
    let mine = tmp.join("class.toml");
    std::fs::write(
        &mine,
        "name = \"class\"\ninstrument = \"class rules\"\ninclude = [\"builtin:is2008-general\"]\n\n\
         [[criterion]]\nid = \"CLASS-GM\"\ntitle = \"GM at least 1 m\"\nkind = \"initial_gm\"\n\
         reference = \"class rules 1.1\"\nmin_m = 1.0\n",
    )
    .unwrap();
    let m = mine.display().to_string();
    let with = values(&["assess", ship, "--json", "--rules", &m]);
    let general = values(&[
        "assess",
        ship,
        "--json",
        "--rules",
        "builtin:is2008-general",
    ]);
    // per condition: the general criteria, then the class's own
    assert_eq!(with.len(), general.len() + 2);
    let without: Vec<_> = with.iter().filter(|c| c.0 != "CLASS-GM").cloned().collect();
    assert_eq!(without, general);
    // the box barge: GM = KB + BM − KG = 2.5 + 20²/(12·5) − 6 m
    let gm = with.iter().find(|c| c.0 == "CLASS-GM").unwrap();
    assert!(
        (gm.1.unwrap() - (2.5 + 400.0 / 60.0 - 6.0)).abs() < 1e-6,
        "{gm:?}"
    );
    std::fs::remove_dir_all(&tmp).unwrap();
}

/// `-` writes the file to standard output, byte for byte what `--out FILE` writes.
#[test]
fn a_dash_is_standard_output() {
    let tmp = scratch("dash");
    let ship = root().join("ships/box-barge/ship.toml");
    let s = ship.to_str().unwrap();
    let run = |args: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_intact"))
            .args(args)
            .current_dir(&tmp)
            .env("SOURCE_DATE_EPOCH", "1765500000")
            .output()
            .unwrap()
    };
    // the box barge fails the weather criterion (outside the tables): exit 1 either way
    let to_file = run(&["report", s, "--no-kg-limit", "--out", "r.html"]);
    assert_eq!(to_file.status.code(), Some(1), "{}", stderr(&to_file));
    let to_stdout = run(&["report", s, "--no-kg-limit", "--out", "-"]);
    assert_eq!(to_stdout.status.code(), Some(1), "{}", stderr(&to_stdout));
    let file = std::fs::read(tmp.join("r.html")).unwrap();
    assert!(file.starts_with(b"<!DOCTYPE html>"), "not HTML");
    assert_eq!(
        to_stdout.stdout, file,
        "report --out - differs from the file"
    );
    assert!(!tmp.join("-").exists());

    let html = run(&["assess", s, "--html", "-"]);
    assert_eq!(html.status.code(), Some(1));
    assert!(html.stdout.starts_with(b"<!DOCTYPE html>"));

    let sim = [
        "weather-sim",
        s,
        "--condition",
        "design",
        "--realisations",
        "1",
        "--duration",
        "600",
    ];
    let mut a = sim.to_vec();
    a.extend(["--timeseries", "t.csv"]);
    assert_eq!(run(&a).status.code(), Some(0));
    let mut b = sim.to_vec();
    b.extend(["--timeseries", "-"]);
    let o = run(&b);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let csv = std::fs::read(tmp.join("t.csv")).unwrap();
    assert!(csv.starts_with(b"time_s,gust_heel_deg,sway_roll_heel_deg\n"));
    assert_eq!(o.stdout, csv, "--timeseries - differs from the file");

    // both on standard output: refused before any work
    for args in [
        vec!["assess", s, "--json", "--html", "-"],
        [sim.to_vec(), vec!["--json", "--timeseries", "-"]].concat(),
    ] {
        let o = run(&args);
        assert_eq!(o.status.code(), Some(2));
        assert!(
            stderr(&o).contains("would both write to standard output") && o.stdout.is_empty(),
            "{}",
            stderr(&o)
        );
    }
    std::fs::remove_dir_all(&tmp).unwrap();
}

/// Runs `intact args` with its standard output a pipe that is closed before it writes.
fn with_closed_pipe(args: &[&str]) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_intact"))
        .args(args)
        .current_dir(root())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let mut err = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut err)
        .unwrap();
    let status = child.wait().unwrap();
    Output {
        status,
        stdout: vec![],
        stderr: err.into_bytes(),
    }
}

/// A reader that goes away ends the output quietly: no error, and the command's own exit
/// code (0; a failed criterion keeps its 1, so a CI gate behind a pipe still sees it).
#[test]
fn a_broken_pipe_ends_quietly() {
    let ship = "ships/box-barge/ship.toml";
    let o = with_closed_pipe(&["check-hull", ship]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(!stderr(&o).contains("error"), "{}", stderr(&o));
    // several megabytes, far beyond a pipe's buffer
    let o = with_closed_pipe(&["hydrostatics", ship, "--drafts", "0.5:9.5:0.001", "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stderr(&o).is_empty(), "{}", stderr(&o));
    let o = with_closed_pipe(&["report", ship, "--no-kg-limit", "--out", "-"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(!stderr(&o).contains("error"), "{}", stderr(&o));
    // the reader leaves after the first bytes of a large output
    let mut child = Command::new(env!("CARGO_BIN_EXE_intact"))
        .args(["hydrostatics", ship, "--drafts", "0.5:9.5:0.001", "--json"])
        .current_dir(root())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = [0u8; 16];
    child
        .stdout
        .as_mut()
        .unwrap()
        .read_exact(&mut first)
        .unwrap();
    assert_eq!(&first[..1], b"{");
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(out.stderr.is_empty(), "{}", stderr(&out));
}

#[test]
fn completions_for_every_shell_and_man_pages() {
    for shell in ["bash", "zsh", "fish", "elvish", "powershell"] {
        let o = intact(&["completions", shell]);
        assert_eq!(o.status.code(), Some(0), "{shell}: {}", stderr(&o));
        let t = stdout(&o);
        assert!(
            t.contains("intact") && t.contains("fail-on-margin-drop") && t.contains("kg-limit"),
            "{shell}"
        );
    }
    let bad = intact(&["completions", "cmd.exe"]);
    assert_eq!(bad.status.code(), Some(2));

    let page = stdout(&intact(&["man"]));
    assert!(page.starts_with(".ie") || page.starts_with(".TH"), "{page}");
    assert!(page.contains(".TH intact 1"), "{page}");
    for c in ["assess", "kg\\-limit", "rules", "completions"] {
        assert!(page.contains(c), "{c} not in intact(1)");
    }
    let assess = stdout(&intact(&["man", "assess"]));
    assert!(assess.contains(".TH intact-assess 1"), "{assess}");
    assert!(
        assess.contains(concat!("intact ", env!("CARGO_PKG_VERSION"))),
        "{assess}"
    );
    assert!(assess.contains("\\-\\-rules") && assess.contains("builtin:NAME"));
    assert!(
        assess.contains("intact assess ships/s175/ship.toml"),
        "the example"
    );
    let fit = stdout(&intact(&["man", "damping", "fit"]));
    assert!(fit.contains("intact\\-damping\\-fit"), "{fit}");
    let o = intact(&["man", "nosuch"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("no command `intact nosuch`"));
}

/// Every string leaf of `v`.
fn texts(v: &serde_json::Value, out: &mut Vec<String>) {
    match v {
        serde_json::Value::String(s) => out.push(s.clone()),
        serde_json::Value::Array(a) => a.iter().for_each(|x| texts(x, out)),
        serde_json::Value::Object(m) => m.values().for_each(|x| texts(x, out)),
        _ => {}
    }
}

/// Standard error is not a terminal here: the long commands draw no progress, standard error
/// holds the warnings only, one a line; `--quiet` leaves those out too (and changes nothing
/// else), while the JSON still carries every one of them.
#[test]
fn no_progress_off_a_terminal_and_quiet_silences_warnings_not_the_json() {
    let s175 = common::ship("s175");
    let bx = common::ship("box-barge");
    let (s175, bx) = (s175.to_str().unwrap(), bx.to_str().unwrap());
    let cases: [&[&str]; 3] = [
        &["kg-limit", s175, "--drafts", "9:9:1", "--json"],
        &[
            "weather-sim",
            bx,
            "--condition",
            "design",
            "--realisations",
            "2",
            "--duration",
            "600",
            "--json",
        ],
        &[
            "gz",
            s175,
            "--condition",
            "design",
            "--heels",
            "0:30:10",
            "--json",
        ],
    ];
    for args in cases {
        let o = intact(args);
        let err = stderr(&o);
        assert!(!err.is_empty(), "{args:?}: these inputs warn");
        assert!(
            !err.contains('\r') && err.lines().all(|l| l.starts_with("warning: ")),
            "{args:?}: more than warnings on standard error: {err:?}"
        );
        let mut quiet = args.to_vec();
        quiet.push("--quiet");
        let q = intact(&quiet);
        assert_eq!(stderr(&q), "", "{quiet:?}");
        assert_eq!(q.status.code(), o.status.code(), "{quiet:?}");
        assert_eq!(stdout(&q), stdout(&o), "{quiet:?}");
        let mut leaves = vec![];
        texts(&json(&q), &mut leaves);
        for w in err.lines().map(|l| &l["warning: ".len()..]) {
            assert!(
                leaves.iter().any(|t| t == w),
                "{quiet:?}: the JSON does not carry the warning {w:?}"
            );
        }
    }
}

/// Every command that prints a result prints it as JSON with `--json`, under the same leading
/// keys: the schema version, the tool and its version, the command, the files read (each
/// with its SHA-256) and every warning the command gave — exactly the warnings of standard
/// error, in their order.
#[test]
fn every_command_prints_json_under_the_same_leading_keys() {
    let dir = scratch("json-everywhere");
    let bx = "ships/box-barge/ship.toml";
    let s175 = "ships/s175/ship.toml";
    let old = dir.join("old.json");
    let new = dir.join("new.json");
    for (ship, file) in [(bx, &old), (s175, &new)] {
        let o = intact(&["assess", ship, "--json"]);
        std::fs::write(file, &o.stdout).unwrap();
    }
    let (old, new) = (old.to_str().unwrap(), new.to_str().unwrap());
    let decay = "tests/data/kvlcc2/model_test_21337.csv";
    let cases: Vec<(&str, Vec<&str>)> = vec![
        ("hydrostatics", vec!["hydrostatics", bx, "--draft", "2"]),
        (
            "hydrostatics",
            vec!["hydrostatics", bx, "--drafts", "1:3:1"],
        ),
        (
            "hydrostatics",
            vec!["hydrostatics", s175, "--condition", "design"],
        ),
        (
            "gz",
            vec!["gz", s175, "--condition", "design", "--heels", "0:20:10"],
        ),
        (
            "kn",
            vec![
                "kn",
                bx,
                "--displacements",
                "1000:2000:1000",
                "--heels",
                "0:10:10",
            ],
        ),
        ("check-hull", vec!["check-hull", bx]),
        (
            "gz-wave",
            vec![
                "gz-wave",
                bx,
                "--condition",
                "design",
                "--wave-length",
                "50",
                "--wave-height",
                "1",
                "--crest",
                "25",
                "--heels",
                "0:10:5",
            ],
        ),
        (
            "gz-wave",
            vec![
                "gz-wave",
                bx,
                "--condition",
                "design",
                "--wave-length",
                "50",
                "--wave-height",
                "1",
                "--crests",
                "4",
            ],
        ),
        (
            "damping fit",
            vec!["damping", "fit", decay, "--scale", "68"],
        ),
        (
            "tanks",
            vec!["tanks", "ships/s175/loading.toml", "--soundings", "0:1:0.5"],
        ),
        ("rules list", vec!["rules", "list"]),
        ("assess", vec!["assess", bx]),
        ("compare", vec!["compare", old, new]),
        ("kg-limit", vec!["kg-limit", bx, "--drafts", "2:3:1"]),
        (
            "weather-sim",
            vec![
                "weather-sim",
                bx,
                "--condition",
                "design",
                "--realisations",
                "2",
                "--duration",
                "600",
            ],
        ),
        ("paramroll", vec!["paramroll", bx, "--condition", "design"]),
        (
            "roll3dof",
            vec![
                "roll3dof",
                bx,
                "--condition",
                "design",
                "--speed",
                "0",
                "--heading",
                "head",
                "--wave-height",
                "0.5",
                "--periods",
                "10",
            ],
        ),
        (
            "roll3dof",
            vec![
                "roll3dof",
                bx,
                "--condition",
                "design",
                "--speed",
                "0:2:2",
                "--heading",
                "head",
                "--wave-height",
                "0.5",
                "--periods",
                "10",
            ],
        ),
    ];
    for (command, mut args) in cases {
        args.push("--json");
        let o = intact(&args);
        let code = o.status.code().unwrap();
        assert!(
            code == 0 || code == 1,
            "{args:?}: exit {code}: {}",
            stderr(&o)
        );
        let v = json(&o);
        assert_eq!(v["command"], command, "{args:?}");
        let version = match command {
            "compare" => intact::report::compare::COMPARISON_SCHEMA_VERSION,
            _ => intact::assessment::SCHEMA_VERSION,
        };
        assert_eq!(
            v["schema_version"].as_u64(),
            Some(u64::from(version)),
            "{args:?}"
        );
        assert_eq!(v["tool"]["name"], "intact", "{args:?}");
        assert_eq!(v["tool"]["version"], env!("CARGO_PKG_VERSION"), "{args:?}");
        let inputs = v["inputs"]
            .as_array()
            .unwrap_or_else(|| panic!("{args:?}: no inputs"));
        assert_eq!(
            inputs.is_empty(),
            command == "rules list",
            "{args:?}: {inputs:?}"
        );
        for i in inputs {
            let sha = i["sha256"].as_str().unwrap_or_default();
            assert!(sha.len() == 64 && i["path"].is_string(), "{args:?}: {i}");
        }
        let all: Vec<&str> = v["all_warnings"]
            .as_array()
            .unwrap_or_else(|| panic!("{args:?}: no all_warnings"))
            .iter()
            .map(|w| w.as_str().unwrap())
            .collect();
        let err = stderr(&o);
        let printed: Vec<&str> = err
            .lines()
            .map(|l| l.strip_prefix("warning: ").unwrap_or(l))
            .collect();
        if command == "check-hull" {
            // with --json the mesh warnings are in the JSON only
            assert!(err.is_empty(), "{err}");
        } else {
            assert_eq!(all, printed, "{args:?}");
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
