//! `intact serve` over real HTTP: the binary is started on a loopback port (port 0, the bound
//! address read from its first line), and every test talks to it with an HTTP client. The
//! expectations are the command line's own outputs (`assess --json` byte for byte, its error
//! messages), the archive rules (traversal, bomb) and the store's survival of a restart.

mod common;

use common::{root, stderr, temp_dir};
use serde_json::Value;
use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};

const TOKEN: &str = "test-token-0123456789";

/// A running `intact serve`, killed when dropped.
struct Server {
    child: Child,
    base: String,
}

impl Server {
    fn start(data: &Path, extra: &[&str]) -> Server {
        let token = data.with_extension("token");
        std::fs::write(&token, format!("{TOKEN}\n")).unwrap();
        let mut child = Command::new(env!("CARGO_BIN_EXE_intact"))
            .args(["serve", "--addr", "127.0.0.1:0", "--data"])
            .arg(data)
            .arg("--token-file")
            .arg(&token)
            .args(extra)
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .expect("starts");
        let mut line = String::new();
        BufReader::new(child.stdout.take().unwrap())
            .read_line(&mut line)
            .unwrap();
        let base = line
            .trim()
            .strip_prefix("intact serve: listening on ")
            .unwrap_or_else(|| panic!("first line: {line:?}"))
            .to_string();
        Server { child, base }
    }

    fn url(&self, path: &str) -> String {
        format!("{}{path}", self.base)
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn agent() -> ureq::Agent {
    ureq::Agent::config_builder()
        .http_status_as_error(false)
        .build()
        .into()
}

/// Status and body text of a response.
fn answer(r: Result<ureq::http::Response<ureq::Body>, ureq::Error>) -> (u16, String) {
    let mut r = r.expect("an HTTP answer");
    let code = r.status().as_u16();
    let text = r
        .body_mut()
        .with_config()
        .limit(256 << 20)
        .read_to_string()
        .unwrap();
    (code, text)
}

fn get(s: &Server, path: &str) -> (u16, String) {
    answer(agent().get(s.url(path)).call())
}

fn post(s: &Server, path: &str, body: &[u8], token: Option<&str>) -> (u16, String) {
    let mut r = agent().post(s.url(path));
    if let Some(t) = token {
        r = r.header("Authorization", format!("Bearer {t}"));
    }
    answer(r.send(body))
}

fn delete(s: &Server, path: &str) -> (u16, String) {
    answer(
        agent()
            .delete(s.url(path))
            .header("Authorization", format!("Bearer {TOKEN}"))
            .call(),
    )
}

fn parsed(text: &str) -> Value {
    serde_json::from_str(text).unwrap_or_else(|e| panic!("not JSON ({e}): {text}"))
}

/// The files of `ships/NAME/`, with `edit` applied to `ship.toml`.
fn sample_files(name: &str, edit: impl Fn(String) -> String) -> Vec<(String, Vec<u8>)> {
    let dir = root().join("ships").join(name);
    let mut files: Vec<(String, Vec<u8>)> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_file())
        .map(|p| {
            let n = p.file_name().unwrap().to_str().unwrap().to_string();
            let mut bytes = std::fs::read(&p).unwrap();
            if n == "ship.toml" {
                bytes = edit(String::from_utf8(bytes).unwrap()).into_bytes();
            }
            (n, bytes)
        })
        .collect();
    files.sort();
    files
}

/// A `.tar.gz` of `files`; every name written into the header as given (`..` included).
fn tar_gz(files: &[(String, Vec<u8>)]) -> Vec<u8> {
    let gz = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::default());
    let mut b = tar::Builder::new(gz);
    for (name, bytes) in files {
        let mut h = tar::Header::new_gnu();
        h.as_gnu_mut().unwrap().name[..name.len()].copy_from_slice(name.as_bytes());
        h.set_size(bytes.len() as u64);
        h.set_mode(0o644);
        h.set_entry_type(tar::EntryType::Regular);
        h.set_cksum();
        b.append(&h, &bytes[..]).unwrap();
    }
    b.into_inner().unwrap().finish().unwrap()
}

/// A `.zip` of `files` (deflated).
fn zip_of(files: &[(String, Vec<u8>)]) -> Vec<u8> {
    let mut w = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    for (name, bytes) in files.iter().rev() {
        w.start_file(name.as_str(), opts).unwrap();
        w.write_all(bytes).unwrap();
    }
    w.finish().unwrap().into_inner()
}

fn with_revision(text: String) -> String {
    text + "\n[identity]\nrevision = \"B\"\n"
}

/// The unpacked bundle in a scratch folder, for the command line to read.
fn unpacked(files: &[(String, Vec<u8>)], tag: &str) -> PathBuf {
    let d = temp_dir(tag);
    for (n, b) in files {
        std::fs::write(d.join(n), b).unwrap();
    }
    d
}

/// `intact ARGS` run inside `dir`: (exit code, stdout, stderr).
fn cli_in(dir: &Path, args: &[&str]) -> (i32, String, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_intact"))
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap();
    (
        o.status.code().unwrap(),
        String::from_utf8(o.stdout.clone()).unwrap(),
        stderr(&o),
    )
}

fn fresh_data(tag: &str) -> PathBuf {
    let d = temp_dir(tag).join("data");
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// Polls the job until it leaves queued/running (bounded: a test never hangs).
fn finished(s: &Server, job_id: &str) -> Value {
    for _ in 0..3000 {
        let (code, text) = get(s, &format!("/api/v1/jobs/{job_id}"));
        assert_eq!(code, 200, "{text}");
        let v = parsed(&text);
        let p = v["progress"].as_f64().unwrap();
        assert!((0.0..=1.0).contains(&p), "progress {p}");
        if !matches!(v["status"].as_str(), Some("queued" | "running")) {
            return v;
        }
        std::thread::sleep(std::time::Duration::from_millis(200));
    }
    panic!("job {job_id} did not finish within 600 s");
}

#[test]
fn upload_is_content_addressed_and_assess_is_the_cli_output() {
    let data = fresh_data("serve-upload");
    let s = Server::start(&data, &[]);
    let files = sample_files("box-barge", with_revision);
    let bundle = tar_gz(&files);

    let (code, text) = post(&s, "/api/v1/ships", &bundle, None);
    assert_eq!(code, 401, "{text}");
    let (code, text) = post(&s, "/api/v1/ships", &bundle, Some("wrong"));
    assert_eq!(code, 401, "{text}");
    let (code, text) = post(&s, "/api/v1/ships", &bundle, Some(TOKEN));
    assert_eq!(code, 201, "{text}");
    let ship = parsed(&text);
    let id = ship["ship_id"].as_str().unwrap().to_string();
    assert_eq!(id.len(), 64);
    assert_eq!(ship["name"], "Box barge 100 x 20 x 10");
    assert_eq!(ship["revision"], "B");

    // the same files as a zip, packed in the other order: the same ship, stored once
    let (code, text) = post(&s, "/api/v1/ships", &zip_of(&files), Some(TOKEN));
    assert_eq!(code, 200, "{text}");
    assert_eq!(parsed(&text)["ship_id"], id.as_str());
    let (code, text) = get(&s, "/api/v1/ships");
    assert_eq!(code, 200);
    let list = parsed(&text);
    assert_eq!(list["ships"].as_array().unwrap().len(), 1);
    assert_eq!(list["ships"][0]["revision"], "B");

    // assess: byte for byte the command line's output on the unpacked bundle
    let dir = unpacked(&files, "serve-upload-cli");
    let assess = format!("/api/v1/ships/{id}/assess");
    for (body, args) in [
        ("", vec!["assess", "--json", "ship.toml"]),
        (
            r#"{"condition": "light"}"#,
            vec!["assess", "--json", "--condition", "light", "ship.toml"],
        ),
    ] {
        let (code, text) = post(&s, &assess, body.as_bytes(), Some(TOKEN));
        assert_eq!(code, 200, "{text}");
        let (exit, cli, _) = cli_in(&dir, &args);
        assert!(exit == 0 || exit == 1);
        assert_eq!(text, cli, "{args:?}");
    }
    let (code, text) = post(&s, &assess, br#"{"condition": "nope"}"#, Some(TOKEN));
    let (exit, _, cli_err) = cli_in(
        &dir,
        &["assess", "--json", "--condition", "nope", "ship.toml"],
    );
    assert_eq!((code, exit), (400, 2));
    assert_eq!(
        format!("error: {}\n", parsed(&text)["error"].as_str().unwrap()),
        cli_err
    );
    let (code, _) = post(&s, &assess, br#"{"rules": "no-such"}"#, Some(TOKEN));
    assert_eq!(code, 400);
    let (code, _) = post(&s, "/api/v1/ships/0000/assess", b"", Some(TOKEN));
    assert_eq!(code, 404);
    assert_eq!(get(&s, "/healthz"), (200, "ok\n".into()));
    let (code, doc) = get(&s, "/api/v1/openapi.json");
    assert_eq!(code, 200);
    assert!(parsed(&doc)["paths"]["/api/v1/ships/{id}/jobs"]["post"].is_object());
}

#[test]
fn bad_bundles_are_refused_with_the_cli_message_and_nothing_is_stored() {
    let data = fresh_data("serve-bad");
    let s = Server::start(&data, &["--max-unpacked-mib", "4"]);
    let good = sample_files("box-barge", |t| t);

    let mut traversal = good.clone();
    traversal.push(("../evil.txt".into(), b"x".to_vec()));
    let (code, text) = post(&s, "/api/v1/ships", &tar_gz(&traversal), Some(TOKEN));
    assert_eq!(code, 400, "{text}");
    assert!(text.contains("..") && text.contains("evil.txt"), "{text}");

    // a bomb: 64 MiB of zeros, a few kB packed, past the 4 MiB unpacked limit
    let mut bomb = good.clone();
    bomb.push(("zeros.bin".into(), vec![0u8; 64 << 20]));
    let packed = zip_of(&bomb);
    assert!(packed.len() < 1 << 20);
    let (code, text) = post(&s, "/api/v1/ships", &packed, Some(TOKEN));
    assert_eq!(code, 400, "{text}");
    assert!(text.contains("unpacks to more than"), "{text}");

    // a mesh path outside the bundle
    let outside = sample_files("box-barge", |t| t.replace("\"box.stl\"", "\"../box.stl\""));
    let (code, text) = post(&s, "/api/v1/ships", &tar_gz(&outside), Some(TOKEN));
    assert_eq!(code, 400, "{text}");
    assert!(text.contains("outside the bundle"), "{text}");
    // a superstructure mesh outside the bundle: refused before anything is read
    let outside = sample_files("box-barge", |t| {
        format!("{t}\n[[superstructure]]\nmesh = \"../house.stl\"\n")
    });
    let (code, text) = post(&s, "/api/v1/ships", &tar_gz(&outside), Some(TOKEN));
    assert_eq!(code, 400, "{text}");
    assert!(
        text.contains("superstructure geometry file ../house.stl lies outside the bundle"),
        "{text}"
    );

    // a bad ship file: the command line's message
    let bad = sample_files("box-barge", |t| t.replace("kg = 6.0", "kg = \"six\""));
    let (code, text) = post(&s, "/api/v1/ships", &tar_gz(&bad), Some(TOKEN));
    assert_eq!(code, 400, "{text}");
    let dir = unpacked(&bad, "serve-bad-cli");
    let (exit, _, cli_err) = cli_in(&dir, &["assess", "ship.toml"]);
    assert_eq!(exit, 2);
    assert_eq!(
        format!("error: {}\n", parsed(&text)["error"].as_str().unwrap()),
        cli_err
    );

    // not an archive, no ship file
    let (code, _) = post(&s, "/api/v1/ships", b"plain text", Some(TOKEN));
    assert_eq!(code, 400);
    let (code, text) = post(&s, "/api/v1/ships", &tar_gz(&good[..1]), Some(TOKEN));
    assert_eq!(code, 400, "{text}");

    let (_, text) = get(&s, "/api/v1/ships");
    assert_eq!(parsed(&text)["ships"].as_array().unwrap().len(), 0);
    assert_eq!(std::fs::read_dir(data.join("ships")).unwrap().count(), 0);
    assert_eq!(std::fs::read_dir(data.join("staging")).unwrap().count(), 0);
}

#[test]
fn a_report_job_runs_to_completion_and_survives_a_restart() {
    let data = fresh_data("serve-jobs");
    let files = sample_files("box-barge", |t| t);
    let (id, job_id, result) = {
        let s = Server::start(&data, &[]);
        let (_, text) = post(&s, "/api/v1/ships", &tar_gz(&files), Some(TOKEN));
        let id = parsed(&text)["ship_id"].as_str().unwrap().to_string();
        let jobs = format!("/api/v1/ships/{id}/jobs");
        let body = br#"{"kind": "report", "options": {"conditions": ["design"], "kg_drafts_m": [4.0, 5.0, 6.0]}}"#;
        let (code, _) = post(&s, &jobs, body, None);
        assert_eq!(code, 401);
        let (code, _) = post(&s, &jobs, br#"{"kind": "dance"}"#, Some(TOKEN));
        assert_eq!(code, 400);
        let (code, text) = post(&s, &jobs, body, Some(TOKEN));
        assert_eq!(code, 202, "{text}");
        let job_id = parsed(&text)["job_id"].as_str().unwrap().to_string();
        let v = finished(&s, &job_id);
        assert_eq!(v["status"], "done", "{v}");
        assert_eq!(v["progress"], 1.0);
        // the result is the assessment of the booklet: its design condition, its KG curve
        let result = v["result"].clone();
        assert_eq!(result["command"], "assess");
        assert_eq!(result["conditions"].as_array().unwrap().len(), 1);
        assert_eq!(result["kg_limits"]["limits"].as_array().unwrap().len(), 3);
        let (code, html) = get(&s, &format!("/api/v1/jobs/{job_id}/report.html"));
        assert_eq!(code, 200);
        assert!(html.starts_with("<!DOCTYPE html>") || html.starts_with("<!doctype html>"));
        assert!(html.contains("Box barge 100 x 20 x 10"));
        // the same ship, kind and options: the finished job at once
        let (code, text) = post(&s, &jobs, body, Some(TOKEN));
        assert_eq!(code, 200, "{text}");
        assert_eq!(parsed(&text)["job_id"], job_id.as_str());
        assert_eq!(delete(&s, &format!("/api/v1/jobs/{job_id}")).0, 409);
        (id, job_id, result)
    };
    let s = Server::start(&data, &[]);
    let (_, text) = get(&s, "/api/v1/ships");
    assert_eq!(parsed(&text)["ships"][0]["ship_id"], id.as_str());
    let (code, text) = get(&s, &format!("/api/v1/jobs/{job_id}"));
    assert_eq!(code, 200);
    let v = parsed(&text);
    assert_eq!(v["status"], "done");
    assert_eq!(v["result"], result);
    assert_eq!(
        get(&s, &format!("/api/v1/jobs/{job_id}/report.html")).0,
        200
    );
}

#[test]
fn cancel_and_a_restart_leave_no_job_running() {
    let data = fresh_data("serve-cancel");
    let files = sample_files("s175", |t| t);
    let (job_a, job_b) = {
        let s = Server::start(&data, &["--workers", "1", "--queue", "2"]);
        let (code, text) = post(&s, "/api/v1/ships", &tar_gz(&files), Some(TOKEN));
        assert_eq!(code, 201, "{text}");
        let id = parsed(&text)["ship_id"].as_str().unwrap().to_string();
        let jobs = format!("/api/v1/ships/{id}/jobs");
        let (code, text) = post(&s, &jobs, br#"{"kind": "report"}"#, Some(TOKEN));
        assert_eq!(code, 202, "{text}");
        let a = parsed(&text)["job_id"].as_str().unwrap().to_string();
        let (code, text) = post(&s, &jobs, br#"{"kind": "kg-limit"}"#, Some(TOKEN));
        assert_eq!(code, 202, "{text}");
        let b = parsed(&text)["job_id"].as_str().unwrap().to_string();
        // two jobs queued or running fill the queue of 2
        let (code, text) = post(
            &s,
            &jobs,
            br#"{"kind": "report", "options": {"conditions": ["design"]}}"#,
            Some(TOKEN),
        );
        assert_eq!(code, 429, "{text}");
        // b waits behind a on the one worker: cancelled, it stays cancelled
        let (code, text) = delete(&s, &format!("/api/v1/jobs/{b}"));
        assert_eq!(code, 200, "{text}");
        assert_eq!(parsed(&text)["status"], "cancelled");
        assert_eq!(delete(&s, &format!("/api/v1/jobs/{b}")).0, 409);
        // a is running (or still queued) when the service stops
        let (_, text) = get(&s, &format!("/api/v1/jobs/{a}"));
        let st = parsed(&text)["status"].as_str().unwrap().to_string();
        assert!(st == "running" || st == "queued", "{st}");
        (a, b)
    };
    let s = Server::start(&data, &[]);
    let (_, text) = get(&s, &format!("/api/v1/jobs/{job_a}"));
    let a = parsed(&text);
    assert_eq!(a["status"], "failed", "{a}");
    assert!(a["error"].as_str().unwrap().contains("stopped"));
    let (_, text) = get(&s, &format!("/api/v1/jobs/{job_b}"));
    assert_eq!(parsed(&text)["status"], "cancelled");
}

#[test]
fn fifty_concurrent_requests_are_all_answered_correctly() {
    let data = fresh_data("serve-concurrent");
    let s = Server::start(&data, &[]);
    let files = sample_files("box-barge", |t| t);
    let (_, text) = post(&s, "/api/v1/ships", &tar_gz(&files), Some(TOKEN));
    let id = parsed(&text)["ship_id"].as_str().unwrap().to_string();
    let dir = unpacked(&files, "serve-concurrent-cli");
    let (_, expected, _) = cli_in(
        &dir,
        &["assess", "--json", "--condition", "design", "ship.toml"],
    );
    let wigley = tar_gz(&sample_files("wigley", |t| t));
    let answers: Vec<(usize, u16, String)> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..50)
            .map(|i| {
                let (s, id, wigley) = (&s, &id, &wigley);
                scope.spawn(move || {
                    let (code, text) = match i % 3 {
                        0 => post(
                            s,
                            &format!("/api/v1/ships/{id}/assess"),
                            br#"{"condition": "design"}"#,
                            Some(TOKEN),
                        ),
                        1 => get(s, "/api/v1/ships"),
                        _ => post(s, "/api/v1/ships", wigley, Some(TOKEN)),
                    };
                    (i, code, text)
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    let (_, text) = get(&s, "/api/v1/ships");
    let ships = parsed(&text)["ships"].as_array().unwrap().clone();
    assert_eq!(ships.len(), 2, "box barge and Wigley, each once");
    let wigley_id = ships[1]["ship_id"].as_str().unwrap();
    for (i, code, text) in answers {
        match i % 3 {
            0 => assert_eq!(
                (code, text.as_str()),
                (200, expected.as_str()),
                "request {i}"
            ),
            1 => {
                assert_eq!(code, 200, "request {i}");
                assert!(!parsed(&text)["ships"].as_array().unwrap().is_empty());
            }
            _ => {
                assert!(code == 201 || code == 200, "request {i}: {code} {text}");
                assert_eq!(parsed(&text)["ship_id"], wigley_id);
            }
        }
    }
}

#[test]
fn a_job_past_its_time_limit_fails() {
    let data = fresh_data("serve-time-limit");
    let s = Server::start(&data, &["--job-time-limit", "1"]);
    let (_, text) = post(
        &s,
        "/api/v1/ships",
        &tar_gz(&sample_files("s175", |t| t)),
        Some(TOKEN),
    );
    let id = parsed(&text)["ship_id"].as_str().unwrap().to_string();
    let (code, text) = post(
        &s,
        &format!("/api/v1/ships/{id}/jobs"),
        br#"{"kind": "report"}"#,
        Some(TOKEN),
    );
    assert_eq!(code, 202, "{text}");
    let job_id = parsed(&text)["job_id"].as_str().unwrap().to_string();
    let v = finished(&s, &job_id);
    assert_eq!(v["status"], "failed", "{v}");
    assert_eq!(v["error"], "the job ran past its time limit of 1 s");
    assert!(v["result"].is_null());
}
