//! The bad-input corpus: every folder under `tests/bad_inputs/` is one defective input with
//! the command that reads it, the exit code it must give and a fragment of its message
//! (`tests/bad_inputs/README.md` describes `case.toml`).
//!
//! Besides the case's own expectations, every case must: finish within its time limit (no
//! hang), not panic, print nothing on standard output when it exits 2 (no number from bad
//! input), never print `NaN` or `inf`, and leave no file at the paths it lists as `absent`.

mod common;

use serde::Deserialize;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Case {
    /// What is wrong with the input (one line, for the failure message).
    about: String,
    /// Arguments after `intact`; `{case}` is this case's folder, `{ships}` the project's
    /// `ships/` folder, `{shared}` the reference data folder (`INTACT_SHARED_DATA`, else
    /// `../shared/data` beside the project), `{tmp}` an empty scratch folder for this case.
    args: Vec<String>,
    /// Expected exit code.
    exit: i32,
    /// Fragments that must all appear in standard error.
    #[serde(default)]
    message: Vec<String>,
    /// Fragments that must not appear in standard error (e.g. the content of a file).
    #[serde(default)]
    not_in_message: Vec<String>,
    /// Paths (with the placeholders above) that must not exist after the run.
    #[serde(default)]
    absent: Vec<String>,
    /// Seconds before the run counts as a hang.
    #[serde(default = "default_timeout")]
    timeout_s: u64,
    /// Standard input fed to the command, if any.
    #[serde(default)]
    stdin: Option<String>,
}

fn default_timeout() -> u64 {
    60
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn shared() -> PathBuf {
    common::shared_data_dir()
}

fn expand(s: &str, case: &Path, tmp: &Path) -> String {
    s.replace("{case}", &case.display().to_string())
        .replace("{ships}", &root().join("ships").display().to_string())
        .replace("{shared}", &shared().display().to_string())
        .replace("{tmp}", &tmp.display().to_string())
}

struct Run {
    code: Option<i32>,
    stdout: String,
    stderr: String,
    seconds: f64,
    timed_out: bool,
}

fn run(case_dir: &Path, c: &Case, tmp: &Path) -> Run {
    let args: Vec<String> = c.args.iter().map(|a| expand(a, case_dir, tmp)).collect();
    let out_path = tmp.join(".stdout");
    let err_path = tmp.join(".stderr");
    let t0 = Instant::now();
    let mut child = Command::new(env!("CARGO_BIN_EXE_intact"))
        .args(&args)
        .current_dir(case_dir)
        .env_remove("CI")
        .stdin(if c.stdin.is_some() {
            Stdio::piped()
        } else {
            Stdio::null()
        })
        .stdout(std::fs::File::create(&out_path).unwrap())
        .stderr(std::fs::File::create(&err_path).unwrap())
        .spawn()
        .expect("intact runs");
    if let Some(input) = &c.stdin {
        use std::io::Write;
        let mut si = child.stdin.take().unwrap();
        let _ = si.write_all(input.as_bytes());
    }
    let deadline = Duration::from_secs(c.timeout_s);
    let (code, timed_out) = loop {
        if let Some(st) = child.try_wait().unwrap() {
            break (st.code(), false);
        }
        if t0.elapsed() > deadline {
            let _ = child.kill();
            let _ = child.wait();
            break (None, true);
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    Run {
        code,
        stdout: String::from_utf8_lossy(&std::fs::read(&out_path).unwrap()).into_owned(),
        stderr: String::from_utf8_lossy(&std::fs::read(&err_path).unwrap()).into_owned(),
        seconds: t0.elapsed().as_secs_f64(),
        timed_out,
    }
}

fn check(name: &str, case_dir: &Path) -> Result<(), String> {
    let text = std::fs::read_to_string(case_dir.join("case.toml"))
        .map_err(|e| format!("{name}: no case.toml: {e}"))?;
    let c: Case = toml::from_str(&text).map_err(|e| format!("{name}: case.toml: {e}"))?;
    let needs_shared = c.args.iter().any(|a| a.contains("{shared}"));
    if needs_shared && !shared().exists() {
        if std::env::var_os("CI").is_some() {
            return Err(format!(
                "{name}: the reference data folder {} is missing",
                shared().display()
            ));
        }
        eprintln!(
            "skipping {name}: no reference data at {}",
            shared().display()
        );
        return Ok(());
    }
    let tmp = std::env::temp_dir().join(format!("intact-bad-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&tmp);
    std::fs::create_dir_all(&tmp).unwrap();
    let r = run(case_dir, &c, &tmp);
    let mut errs = Vec::new();
    if r.timed_out {
        errs.push(format!("did not finish in {} s (hang)", c.timeout_s));
    } else if r.code != Some(c.exit) {
        errs.push(format!("exit code {:?}, expected {}", r.code, c.exit));
    }
    if r.stderr.contains("panicked") || r.stderr.contains("RUST_BACKTRACE") {
        errs.push("panicked".into());
    }
    for m in &c.message {
        if !r.stderr.contains(m.as_str()) {
            errs.push(format!("message lacks {m:?}"));
        }
    }
    for m in &c.not_in_message {
        if r.stderr.contains(m.as_str()) || r.stdout.contains(m.as_str()) {
            errs.push(format!("output contains {m:?}"));
        }
    }
    if c.exit == 2 && !r.stdout.trim().is_empty() {
        errs.push("printed a result on standard output although the input is bad".into());
    }
    for (stream, t) in [("stdout", &r.stdout), ("stderr", &r.stderr)] {
        if let Some(w) = common::non_finite_word(t) {
            errs.push(format!("{stream} contains {w:?}"));
        }
    }
    for a in &c.absent {
        let p = expand(a, case_dir, &tmp);
        if Path::new(&p).exists() {
            errs.push(format!("left a file at {p}"));
        }
    }
    let _ = std::fs::remove_dir_all(&tmp);
    if errs.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "{name} ({}): {}\n  args: {:?}\n  {:.1} s\n  stdout: {}\n  stderr: {}",
            c.about,
            errs.join("; "),
            c.args,
            r.seconds,
            r.stdout.chars().take(600).collect::<String>(),
            r.stderr.chars().take(1200).collect::<String>()
        ))
    }
}

fn cases() -> Vec<(String, PathBuf)> {
    let dir = root().join("tests/bad_inputs");
    let mut v: Vec<(String, PathBuf)> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.path().join("case.toml").exists())
        .map(|e| (e.file_name().to_string_lossy().into_owned(), e.path()))
        .collect();
    v.sort();
    v
}

#[test]
fn every_bad_input_is_refused_clearly() {
    let all = cases();
    // Two workers, cases collected in a fixed order.
    let chunks: Vec<Vec<(String, PathBuf)>> = (0..2)
        .map(|k| all.iter().skip(k).step_by(2).cloned().collect())
        .collect();
    let failures: Vec<String> = std::thread::scope(|s| {
        let hs: Vec<_> = chunks
            .iter()
            .map(|ch| {
                s.spawn(move || {
                    ch.iter()
                        .filter_map(|(n, p)| check(n, p).err())
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        hs.into_iter().flat_map(|h| h.join().unwrap()).collect()
    });
    assert!(
        failures.is_empty(),
        "{} of {} bad-input cases failed:\n\n{}",
        failures.len(),
        all.len(),
        failures.join("\n\n")
    );
}

#[test]
fn the_corpus_is_large_enough() {
    let n = cases().len();
    assert!(
        n >= 60,
        "only {n} bad-input cases; the corpus must hold at least 60"
    );
}

#[test]
fn the_non_finite_detector_works() {
    let w = common::non_finite_word;
    assert_eq!(w("roll NaN°").as_deref(), Some("nan"));
    assert_eq!(w("GZ inf m").as_deref(), Some("inf"));
    assert_eq!(w("-Infinity").as_deref(), Some("infinity"));
    assert_eq!(w("information, finance, Infant"), None);
    assert_eq!(w("maintenance"), None);
}
