//! The report in a real browser: Debian's `chromium`, headless, renders the box-barge report
//! (with hand-built dynamic results, so that every kind of chart is on the page) to a PNG that
//! must not be blank, and its DOM (`--dump-dom`) must hold the criteria tables and every chart.
//! Skips with a message when chromium is absent, except in CI (`CI=true`), where it fails.

mod common;

use common::demo;
use intact::assessment::assess_ship;
use intact::report::{render, Extras};
use intact::rules::load_rule_set;
use intact::ship::load_ship;
use std::path::{Path, PathBuf};
use std::process::Command;

fn chromium() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("CHROMIUM") {
        return Some(p.into());
    }
    let path = std::env::var_os("PATH")?;
    ["chromium", "chromium-browser"]
        .iter()
        .flat_map(|n| std::env::split_paths(&path).map(move |d| d.join(n)))
        .find(|p| p.is_file())
}

fn headless(bin: &Path, profile: &Path) -> Command {
    let mut c = Command::new(bin);
    c.args([
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-background-networking",
        "--disable-component-update",
        "--no-first-run",
    ]);
    c.arg(format!("--user-data-dir={}", profile.display()));
    c
}

/// Share of pixels that are not (near) white.
fn inked_fraction(png_path: &Path) -> f64 {
    let dec = png::Decoder::new(std::io::BufReader::new(
        std::fs::File::open(png_path).unwrap(),
    ));
    let mut r = dec.read_info().unwrap();
    let mut buf = vec![0; r.output_buffer_size()];
    let info = r.next_frame(&mut buf).unwrap();
    let ch = info.color_type.samples();
    let px = &buf[..info.buffer_size()];
    let n = px.len() / ch;
    let inked = px
        .chunks(ch)
        .filter(|p| p.iter().take(3).any(|v| *v < 200))
        .count();
    inked as f64 / n as f64
}

#[test]
fn chromium_renders_the_report() {
    let Some(bin) = chromium() else {
        if std::env::var("CI").is_ok_and(|v| v == "true") {
            panic!("chromium is not installed: CI must run the browser check (.ci/run installs Debian's chromium)");
        }
        eprintln!("SKIPPED browser check: chromium not found (apt-get install chromium, or set CHROMIUM=path)");
        return;
    };
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let ship = load_ship(&root.join("ships/box-barge/ship.toml")).unwrap();
    let rules = load_rule_set(&root.join("rules/default.toml")).unwrap();
    let mut a = assess_ship(&ship, &rules, &[]).unwrap();
    a.conditions[0].weather_sim = Some(demo::weather_sim(50.0));
    a.conditions[0].paramroll = Some(demo::paramroll(100.0, a.conditions[0].gz.gm_m));
    let html = render(
        &a,
        &Extras {
            date: "test".into(),
        },
    )
    .unwrap();
    let dir = std::env::temp_dir().join(format!("intact-browser-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let page = dir.join("report.html");
    std::fs::write(&page, &html).unwrap();
    let url = format!("file://{}", page.display());

    let shot = dir.join("report.png");
    let o = headless(&bin, &dir.join("profile-shot"))
        .args(["--window-size=1000,1400", "--hide-scrollbars"])
        .arg(format!("--screenshot={}", shot.display()))
        .arg(&url)
        .output()
        .unwrap();
    assert!(
        o.status.success() && shot.is_file(),
        "screenshot failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let ink = inked_fraction(&shot);
    assert!(
        ink > 0.02,
        "the page looks blank: {:.2}% of pixels inked",
        100.0 * ink
    );

    let o = headless(&bin, &dir.join("profile-dom"))
        .arg("--dump-dom")
        .arg(&url)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let dom = String::from_utf8_lossy(&o.stdout);
    assert_eq!(
        dom.matches("<table class=\"criteria\"").count(),
        a.conditions.len(),
        "criteria tables"
    );
    for c in &a.conditions {
        for cr in &c.criteria {
            assert!(dom.contains(&cr.id));
        }
    }
    let charts = html.matches("<svg").count();
    assert_eq!(charts, 12);
    assert_eq!(
        dom.matches("<svg").count(),
        charts,
        "every chart is in the DOM"
    );
    for id in [
        "gz-design",
        "weather-design",
        "gust-design",
        "beam-sea-design",
        "sway-roll-design",
        "irregular-design",
        "gm-crest-design",
        "ince-strutt-design",
        "onset-design",
        "param-roll-design",
        "gz-light",
        "weather-light",
    ] {
        assert!(
            dom.contains(&format!("id=\"{id}\"")),
            "chart {id} in the DOM"
        );
    }
}
