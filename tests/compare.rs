//! `intact compare` on two revisions of the box barge: the design condition's KG raised from
//! 6.0 m to 9.1 m (KMt = 9.167 m, so GM0 = 0.067 m < 0.15 m): the GM criterion goes from
//! pass to fail, exit code 1; identical files exit 0; bad input exits 2.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn intact(args: &[&std::ffi::OsStr]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_intact"))
        .current_dir(root())
        .args(args)
        .output()
        .unwrap()
}

/// Writes the box barge with the design KG replaced into `dir`; returns the ship file.
fn revision(dir: &Path, kg: &str) -> PathBuf {
    std::fs::create_dir_all(dir).unwrap();
    std::fs::copy(root().join("ships/box-barge/box.stl"), dir.join("box.stl")).unwrap();
    let text = std::fs::read_to_string(root().join("ships/box-barge/ship.toml")).unwrap();
    let changed = text.replacen("kg = 6.0", &format!("kg = {kg}"), 1);
    assert!(
        text.contains("kg = 6.0\n"),
        "the sample's design KG line moved"
    );
    let p = dir.join("ship.toml");
    std::fs::write(&p, changed).unwrap();
    p
}

fn assess_json(ship: &Path, out: &Path) {
    let o = intact(&[
        "assess".as_ref(),
        ship.as_os_str(),
        "--condition".as_ref(),
        "design".as_ref(),
        "--json".as_ref(),
    ]);
    assert!(
        o.status.code().is_some_and(|c| c <= 1),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    std::fs::write(out, o.stdout).unwrap();
}

#[test]
fn raising_kg_is_reported_as_a_lost_pass() {
    let tmp = std::env::temp_dir().join(format!("intact-compare-{}", std::process::id()));
    let (old, new) = (tmp.join("old.json"), tmp.join("new.json"));
    assess_json(&revision(&tmp.join("r1"), "6.0"), &old);
    assess_json(&revision(&tmp.join("r2"), "9.1"), &new);

    let o = intact(&["compare".as_ref(), old.as_os_str(), new.as_os_str()]);
    let text = String::from_utf8(o.stdout).unwrap();
    assert_eq!(o.status.code(), Some(1), "{text}");
    let gm = text
        .lines()
        .find(|l| l.contains("IS2008-A2.2.4"))
        .expect("GM row");
    assert!(gm.contains("PASS → FAIL"), "{gm}");
    assert!(
        gm.contains("3.1667") && gm.contains("0.0667"),
        "old and new GM0: {gm}"
    );
    // Every criterion of the condition changed (all depend on KG), sorted by margin change
    // relative to the required value; the GM criterion lost most: 3.1 m of 0.15 m.
    assert!(text.contains("7 criteria changed, 0 unchanged"), "{text}");
    let deltas: Vec<f64> = text
        .lines()
        .filter(|l| l.starts_with("design"))
        .map(|l| l.split_whitespace().nth(7).unwrap().parse().unwrap())
        .collect();
    assert_eq!(deltas.len(), 7);
    assert!(
        deltas.windows(2).all(|w| w[0] <= w[1]),
        "sorted by margin change: {deltas:?}"
    );
    assert!(
        (deltas[0] + 3.1 / 0.15).abs() < 1e-3,
        "GM margin fell by 3.1 m: {deltas:?}"
    );
    assert!(gm.split_whitespace().nth(6) == Some("-3.1000"), "{gm}");

    let same = intact(&["compare".as_ref(), old.as_os_str(), old.as_os_str()]);
    assert_eq!(same.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&same.stdout).contains("0 criteria changed, 7 unchanged"));

    // The other way round nothing goes from pass to fail.
    let back = intact(&["compare".as_ref(), new.as_os_str(), old.as_os_str()]);
    assert_eq!(back.status.code(), Some(0));
}

#[test]
fn bad_input_exits_2_naming_the_file() {
    let tmp = std::env::temp_dir().join(format!("intact-compare-bad-{}", std::process::id()));
    std::fs::create_dir_all(&tmp).unwrap();
    let junk = tmp.join("junk.json");
    std::fs::write(&junk, "{\"conditions\": []}").unwrap();
    let missing = tmp.join("missing.json");
    for (a, b, why) in [
        (&junk, &junk, "schema_version"),
        (&missing, &junk, "cannot read"),
    ] {
        let o = intact(&["compare".as_ref(), a.as_os_str(), b.as_os_str()]);
        assert_eq!(o.status.code(), Some(2));
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(
            err.contains(why) && err.contains(a.file_name().unwrap().to_str().unwrap()),
            "{err}"
        );
    }
}

/// The box barge with its design KG raised from 6.0 m to 6.5 m: every criterion still passes,
/// but GM0 = KB + BM − KG falls by exactly 0.5 m, a drop of 0.5/0.15 = 3.33 times its required
/// 0.15 m. `--fail-on-margin-drop` turns such a drop into exit 1.
#[test]
fn a_margin_drop_beyond_the_limit_fails_even_when_everything_passes() {
    let tmp = std::env::temp_dir().join(format!("intact-compare-drop-{}", std::process::id()));
    let (old, new) = (tmp.join("old.json"), tmp.join("new.json"));
    assess_json(&revision(&tmp.join("r1"), "6.0"), &old);
    assess_json(&revision(&tmp.join("r2"), "6.5"), &new);
    let run = |extra: &[&str]| {
        let mut a: Vec<&std::ffi::OsStr> =
            vec!["compare".as_ref(), old.as_os_str(), new.as_os_str()];
        a.extend(extra.iter().map(std::ffi::OsStr::new));
        intact(&a)
    };
    let plain = run(&[]);
    assert_eq!(
        plain.status.code(),
        Some(0),
        "nothing went from pass to fail"
    );

    let j = run(&["--json"]);
    assert_eq!(j.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&j.stdout).unwrap();
    assert_eq!(v["regressed"], false);
    let gm = v["changes"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["id"] == "IS2008-A2.2.4")
        .expect("GM row");
    let drop = gm["relative_margin_drop"].as_f64().unwrap();
    assert!((drop - 0.5 / 0.15).abs() < 1e-9, "{drop}");
    assert!((gm["margin_change"].as_f64().unwrap() + 0.5).abs() < 1e-9);
    assert_eq!(gm["old"]["pass"], true);
    assert_eq!(gm["new"]["pass"], true);
    // the largest drop of any criterion decides: just above it passes, just below fails
    let largest = v["changes"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|c| c["relative_margin_drop"].as_f64())
        .fold(f64::MIN, f64::max);
    assert!(largest >= drop);
    let above = format!("{}", largest * (1.0 + 1e-6));
    let below = format!("{}", largest * (1.0 - 1e-6));
    assert_eq!(
        run(&["--fail-on-margin-drop", &above]).status.code(),
        Some(0)
    );
    let o = run(&["--fail-on-margin-drop", &below]);
    assert_eq!(o.status.code(), Some(1));
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("← margin drop"), "{text}");
    let o = run(&["--fail-on-margin-drop", "3.3", "--json"]);
    assert_eq!(o.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["regressed"], true);
    assert_eq!(v["fail_on_margin_drop"], 3.3);
    let gm = v["changes"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["id"] == "IS2008-A2.2.4")
        .unwrap();
    assert_eq!(gm["margin_drop_exceeds_limit"], true);
    // the same revision: nothing dropped, whatever the limit
    let same = intact(&[
        "compare".as_ref(),
        old.as_os_str(),
        old.as_os_str(),
        "--fail-on-margin-drop".as_ref(),
        "0".as_ref(),
    ]);
    assert_eq!(same.status.code(), Some(0));
    assert!(
        same.stderr.is_empty(),
        "no warning for one ship against itself"
    );
}

/// Two results of different ships or rule sets are compared, with a warning (stderr and
/// JSON).
#[test]
fn different_ships_and_rule_sets_are_warned() {
    let tmp = std::env::temp_dir().join(format!("intact-compare-warn-{}", std::process::id()));
    std::fs::create_dir_all(&tmp).unwrap();
    let assess = |ship: &str, rules: &str, out: &Path| {
        let o = intact(&[
            "assess".as_ref(),
            ship.as_ref(),
            "--json".as_ref(),
            "--rules".as_ref(),
            rules.as_ref(),
        ]);
        assert!(o.status.code().is_some_and(|c| c <= 1));
        std::fs::write(out, o.stdout).unwrap();
    };
    let (a, b, c) = (tmp.join("a.json"), tmp.join("b.json"), tmp.join("c.json"));
    assess("ships/box-barge/ship.toml", "builtin:default", &a);
    assess("ships/s175/ship.toml", "builtin:default", &b);
    assess("ships/box-barge/ship.toml", "builtin:is2008-general", &c);
    let o = intact(&[
        "compare".as_ref(),
        a.as_os_str(),
        b.as_os_str(),
        "--json".as_ref(),
    ]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("different ships"), "{err}");
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!(v["warnings"][0]
        .as_str()
        .unwrap()
        .contains("different hull geometry"));
    assert_eq!(v["old"]["ship"], "Box barge 100 x 20 x 10");
    let o = intact(&["compare".as_ref(), a.as_os_str(), c.as_os_str()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("different rule sets") && !err.contains("different ships"),
        "{err}"
    );
    // the weather criterion is gone in the new result: a lost pass or fail, listed
    assert!(String::from_utf8_lossy(&o.stdout).contains("IS2008-A2.3"));
}
