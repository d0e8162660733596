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
