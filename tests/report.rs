//! The HTML report: self-contained, every SVG well-formed with a title and axis titles with
//! units, the GZ curve drawn where the axis mapping puts the JSON's numbers, every dynamic
//! section drawn when present, and the `assess` text output pinned by a snapshot.

mod common;

use common::demo;
use intact::assessment::{add_kg_limits, assess_cases, assess_ship, Assessment, ShipModel};
use intact::report::charts::gz::gz_axes;
use intact::report::{render, Extras};
use intact::rules::load_rule_set;
use intact::ship::load_ship;
use std::path::Path;
use std::process::Command;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn barge() -> Assessment {
    let ship = load_ship(&root().join("ships/box-barge/ship.toml")).unwrap();
    let rules = load_rule_set(&root().join("rules/default.toml")).unwrap();
    assess_ship(&ship, &rules, &[]).unwrap()
}

fn svgs(html: &str) -> Vec<&str> {
    let mut out = vec![];
    let mut rest = html;
    while let Some(i) = rest.find("<svg") {
        let j = rest[i..].find("</svg>").expect("unclosed svg") + i + 6;
        out.push(&rest[i..j]);
        rest = &rest[j..];
    }
    out
}

fn with_dynamic(mut a: Assessment) -> Assessment {
    let c = &mut a.conditions[0];
    c.weather_sim = Some(demo::weather_sim(50.0));
    c.paramroll = Some(demo::paramroll(100.0, c.gz.gm_m));
    a
}

#[test]
fn every_svg_parses_and_has_a_title_and_axis_titles_with_units() {
    let html = render(&with_dynamic(barge()), &Extras { date: "d".into() }).unwrap();
    let all = svgs(&html);
    // 2 conditions × (GZ + weather) + gust, beam sea, sway–roll, irregular + 4 parametric.
    assert_eq!(all.len(), 12, "charts in the report");
    for s in all {
        let doc = roxmltree::Document::parse(s)
            .unwrap_or_else(|e| panic!("SVG does not parse: {e}\n{}", &s[..200]));
        let title = doc
            .descendants()
            .find(|n| n.has_tag_name("title"))
            .and_then(|n| n.text());
        assert!(title.is_some_and(|t| !t.is_empty()), "SVG without a title");
        let texts: Vec<&str> = doc
            .descendants()
            .filter(|n| n.has_tag_name("text"))
            .filter_map(|n| n.text())
            .map(str::trim)
            .collect();
        let with_units = texts
            .iter()
            .filter(|t| t.contains(" [") && t.ends_with(']'))
            .count();
        assert!(
            with_units >= 2,
            "{:?}: axis titles with units missing in {texts:?}",
            title
        );
    }
}

#[test]
fn the_report_is_self_contained() {
    let html = render(&with_dynamic(barge()), &Extras::default()).unwrap();
    assert!(!html.contains("<script"), "no script");
    assert!(
        !html.contains("<img")
            && !html.contains("url(")
            && !html.contains("@import")
            && !html.contains("<link")
    );
    let outside = html.replace("http://www.w3.org/2000/svg", "");
    assert!(
        !outside.contains("http://") && !outside.contains("https://"),
        "nothing fetched from the network"
    );
    assert!(
        html.contains("@page") && html.contains("size: A4") && html.contains("break-before: page")
    );
}

#[test]
fn cover_criteria_dynamic_sections_and_warnings_are_present() {
    let a = with_dynamic(barge());
    let html = render(
        &a,
        &Extras {
            date: "2023-11-14 22:13 UTC".into(),
        },
    )
    .unwrap();
    assert!(html.contains("2023-11-14 22:13 UTC"));
    for i in &a.inputs {
        assert!(
            html.contains(i.sha256.as_deref().unwrap()),
            "hash of {}",
            i.path
        );
    }
    for p in &a.rule_set.paragraphs {
        assert!(html.contains(p.as_str()));
    }
    for c in &a.conditions {
        for cr in &c.criteria {
            assert!(html.contains(&cr.id), "criterion {}", cr.id);
        }
    }
    // Pass and fail as words and symbols, not only colour.
    assert!(html.contains("✓ PASS") && html.contains("✗ FAIL") && html.contains("✗ NOT ASSESSED"));
    for id in [
        "gust-design",
        "beam-sea-design",
        "sway-roll-design",
        "irregular-design",
        "gm-crest-design",
        "ince-strutt-design",
        "onset-design",
        "param-roll-design",
        "weather-design",
        "gz-light",
    ] {
        assert!(html.contains(&format!("id=\"{id}\"")), "chart {id}");
    }
    assert!(html.contains("demo: the classical criterion is more conservative"));
    assert!(
        !html.contains("delta_gm_over_gm") && !html.contains("r_pr0"),
        "no key–value dump of the stages' JSON"
    );
    assert!(html.contains("id=\"parametric-roll-design-verdict\""));
    let warn = &html[html.find("id=\"warnings\"").unwrap()..];
    for w in &a.warnings {
        let esc = w
            .replace('&', "&amp;")
            .replace('<', "&lt;")
            .replace('>', "&gt;")
            .replace('"', "&#34;")
            .replace('\'', "&#39;");
        assert!(
            warn.contains(&esc) || warn.contains(w.as_str()),
            "warning {w}"
        );
    }
    assert!(warn.contains("unconfirmed SGISC constant: demo: R_PR constant"));
    assert!(warn.contains("demo values, not a simulation"));
}

fn points(polyline: roxmltree::Node) -> Vec<(i32, i32)> {
    polyline
        .attribute("points")
        .unwrap()
        .split_whitespace()
        .map(|p| {
            let (x, y) = p.split_once(',').unwrap();
            (x.parse().unwrap(), y.parse().unwrap())
        })
        .collect()
}

/// The GZ polyline passes through the JSON's GZ(30°) at the pixel the axis mapping gives, and
/// the y tick labels sit at their own values' pixels (so the reader's scale is the drawn one).
#[test]
fn gz_curve_is_drawn_at_the_json_numbers() {
    let a = barge();
    let json = serde_json::to_value(&a).unwrap();
    let gz = &json["conditions"][0]["gz"];
    let heels: Vec<f64> = serde_json::from_value(gz["heel_deg"].clone()).unwrap();
    let levers: Vec<f64> = serde_json::from_value(gz["gz_m"].clone()).unwrap();
    let i30 = heels.iter().position(|h| *h == 30.0).unwrap();
    let gz30 = levers[i30];
    // Box 20 m wide, 10 m deep at 5 m draft: the waterline passes through the section's centre
    // at any heel (central symmetry), so at 30° the immersed half is a trapezoid with centroid
    // (y, z) = (−3.7500, 3.5566) m and GZ = 3.75·cos30 + (3.5566 − 6)·sin30 = 2.0259 m
    // with KG = 6 m (the deck edge is under water beyond 26.57°).
    assert!((gz30 - 2.0259).abs() < 1e-3, "GZ(30) = {gz30}");
    let html = render(&a, &Extras::default()).unwrap();
    let svg = svgs(&html)
        .into_iter()
        .find(|s| s.contains("GZ curve — design"))
        .unwrap();
    let doc = roxmltree::Document::parse(svg).unwrap();
    let axes = gz_axes(&a.conditions[0].gz);
    let want = axes.px(30.0, gz30);
    let gz_line = doc
        .descendants()
        .filter(|n| n.has_tag_name("polyline") && n.attribute("stroke") == Some("#141414"))
        .max_by_key(|n| points(*n).len())
        .expect("GZ polyline");
    let pts = points(gz_line);
    assert!(
        pts.contains(&want),
        "GZ(30°) = {gz30} m expected at {want:?}"
    );
    // The curve's first point is the origin.
    assert_eq!(
        pts[0],
        axes.px(0.0, levers[heels.iter().position(|h| *h == 0.0).unwrap()])
    );
    let mut checked = 0;
    for t in doc
        .descendants()
        .filter(|n| n.has_tag_name("text") && n.attribute("text-anchor") == Some("end"))
    {
        if let (Some(v), Some(y)) = (
            t.text().and_then(|s| s.trim().parse::<f64>().ok()),
            t.attribute("y"),
        ) {
            let y: i32 = y.parse().unwrap();
            assert!((y - axes.px(0.0, v).1).abs() <= 1, "tick {v} at y {y}");
            checked += 1;
        }
    }
    assert!(checked >= 3, "y tick labels found: {checked}");
}

#[test]
fn limiting_kg_curve_is_drawn_with_its_governing_criteria() {
    let ship = load_ship(&root().join("ships/box-barge/ship.toml")).unwrap();
    let rules = load_rule_set(&root().join("rules/is2008-general.toml")).unwrap();
    let model = ShipModel::new(&ship);
    let cases = model.cases(&[]).unwrap();
    let mut a = assess_cases(&model, &rules, &cases);
    add_kg_limits(&model, &rules, &cases, &[3.0, 5.0, 7.0], &mut a).unwrap();
    let k = a.kg_limits.clone().unwrap();
    let html = render(&a, &Extras::default()).unwrap();
    assert!(html.contains("id=\"kg-limit\""));
    for r in &k.limits {
        assert!(html.contains(&format!("{:.3}", r.kg_max_m.unwrap())));
        assert!(html.contains(r.governing.as_deref().unwrap()));
    }
}

#[test]
fn rendering_takes_milliseconds() {
    let a = with_dynamic(barge());
    let x = Extras::default();
    let _ = render(&a, &x).unwrap();
    let t = std::time::Instant::now();
    let n = 5;
    for _ in 0..n {
        std::hint::black_box(render(&a, &x).unwrap());
    }
    let ms = t.elapsed().as_secs_f64() * 1e3 / n as f64;
    eprintln!("render: {ms:.2} ms per report (2 conditions, 12 charts)");
    assert!(ms < 250.0, "render took {ms} ms");
}

/// The `assess` text table of the samples, compared exactly with the committed snapshot
/// (`UPDATE_SNAPSHOTS=1 cargo test --test report` rewrites it after a reviewed change).
#[test]
fn assess_text_snapshots() {
    for (name, ship) in [
        ("box-barge", "ships/box-barge/ship.toml"),
        ("s175", "ships/s175/ship.toml"),
    ] {
        let out = Command::new(env!("CARGO_BIN_EXE_intact"))
            .current_dir(root())
            .args(["assess", ship])
            .output()
            .unwrap();
        assert!(
            out.status.code().is_some_and(|c| c <= 1),
            "{name}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let got = String::from_utf8(out.stdout).unwrap();
        let path = root().join(format!("tests/snapshots/assess-{name}.txt"));
        if std::env::var_os("UPDATE_SNAPSHOTS").is_some() {
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            std::fs::write(&path, &got).unwrap();
            continue;
        }
        let want = std::fs::read_to_string(&path)
            .unwrap_or_else(|_| panic!("missing {}: run with UPDATE_SNAPSHOTS=1", path.display()));
        assert_eq!(
            got, want,
            "{name}: the assess output changed; review and run with UPDATE_SNAPSHOTS=1"
        );
    }
}

#[test]
fn report_command_writes_a_reproducible_file() {
    let dir = std::env::temp_dir().join(format!("intact-report-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let run = |out: &Path| {
        Command::new(env!("CARGO_BIN_EXE_intact"))
            .current_dir(root())
            .env("SOURCE_DATE_EPOCH", "1700000000")
            .args([
                "report",
                "ships/box-barge/ship.toml",
                "--condition",
                "design",
                "--kg-drafts",
                "4:6:1",
                "--out",
            ])
            .arg(out)
            .output()
            .unwrap()
    };
    let (p1, p2) = (dir.join("a.html"), dir.join("b.html"));
    let o = run(&p1);
    assert_eq!(
        o.status.code(),
        Some(1),
        "the box barge needs an alternative weather assessment"
    );
    run(&p2);
    let (a, b) = (
        std::fs::read_to_string(&p1).unwrap(),
        std::fs::read_to_string(&p2).unwrap(),
    );
    assert_eq!(a, b, "same inputs and SOURCE_DATE_EPOCH give the same file");
    assert!(a.contains("2023-11-14 22:13 UTC") && a.contains("id=\"kg-limit\""));
    let bad = Command::new(env!("CARGO_BIN_EXE_intact"))
        .current_dir(root())
        .args([
            "report",
            "ships/box-barge/ship.toml",
            "--kg-drafts",
            "6:4:1",
            "--out",
        ])
        .arg(dir.join("c.html"))
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("--kg-drafts"));
}
