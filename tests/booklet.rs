//! The S175 report as the booklet a surveyor reads: printed to PDF by `intact report --pdf`
//! (headless Chromium) and read back with `pdftotext` (poppler-utils). No line looks like a
//! flattened JSON path, the sections are there, the single-condition booklet fits in 14 A4
//! pages and every page carries "page N of M". The charts: legends outside the plot
//! rectangle, text at least 8 pt at the print width. Skips with a message when chromium or
//! pdftotext is missing, except in CI (`CI=true`), where it fails.

mod common;

use intact::report::charts::frame::PRINT_MM_PER_PX;
use std::path::{Path, PathBuf};
use std::process::Command;

fn on_path(name: &str) -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|d| d.join(name))
        .find(|p| p.is_file())
}

fn tools() -> Option<PathBuf> {
    let chromium = on_path("chromium").or_else(|| on_path("chromium-browser"));
    let pdftotext = on_path("pdftotext");
    if chromium.is_some() && pdftotext.is_some() {
        return pdftotext;
    }
    if std::env::var("CI").is_ok_and(|v| v == "true") {
        panic!("chromium and pdftotext must be installed in CI (Debian's chromium and poppler-utils; .ci/run installs them)");
    }
    eprintln!("SKIPPED booklet check: chromium or pdftotext not found (apt-get install chromium poppler-utils)");
    None
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("intact-booklet-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A flattened JSON path: `a.b.c` identifiers with an underscore, or an array index between
/// identifiers (`c1_cases.3.crest_gm`).
fn looks_like_json_path(line: &str) -> Option<String> {
    for tok in line.split(|c: char| c.is_whitespace() || ",;:()[]\"'".contains(c)) {
        let segs: Vec<&str> = tok.split('.').collect();
        if segs.len() < 2 || segs.iter().any(|s| s.is_empty()) {
            continue;
        }
        let ident = |s: &str| {
            s.chars().next().is_some_and(|c| c.is_ascii_lowercase())
                && s.chars()
                    .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_')
        };
        let index = |s: &str| s.chars().all(|c| c.is_ascii_digit());
        let indexed = segs.len() >= 3
            && segs
                .windows(3)
                .any(|w| ident(w[0]) && index(w[1]) && (ident(w[2]) || index(w[2])));
        let dotted = segs.len() >= 3 && segs.iter().all(|s| ident(s)) && tok.contains('_');
        let keyed = segs.len() == 2 && segs.iter().all(|s| ident(s)) && segs[1].contains('_');
        if indexed || dotted || keyed {
            return Some(tok.to_string());
        }
    }
    None
}

#[test]
fn json_path_detector() {
    assert!(looks_like_json_path("c1_cases.3.crest_gm.4.gm_m 0.993").is_some());
    assert!(looks_like_json_path("level1.direct_wave.ratio: 0.21").is_some());
    assert!(looks_like_json_path("time_domain.roll_amplitude_deg 12").is_some());
    assert!(looks_like_json_path("ships/s175/ship.toml, sgisc.md §2.2, 0.001 m, 0.1.0").is_none());
}

#[test]
fn s175_booklet_prints_as_a_booklet() {
    let Some(pdftotext) = tools() else { return };
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = scratch("s175");
    let (html, pdf) = (dir.join("s175.html"), dir.join("s175.pdf"));
    let o = Command::new(env!("CARGO_BIN_EXE_intact"))
        .arg("report")
        .arg(root.join("ships/s175/ship.toml"))
        .arg("--out")
        .arg(&html)
        .arg("--pdf")
        .arg(&pdf)
        .output()
        .unwrap();
    assert!(
        o.status.code().is_some_and(|c| c <= 1) && pdf.is_file(),
        "report --pdf failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let o = Command::new(&pdftotext)
        .arg("-layout")
        .arg(&pdf)
        .arg("-")
        .output()
        .unwrap();
    assert!(o.status.success());
    let text = String::from_utf8_lossy(&o.stdout);
    let pages: Vec<&str> = text
        .split('\u{c}')
        .filter(|p| !p.trim().is_empty())
        .collect();
    let n = pages.len();
    assert!((1..=14).contains(&n), "{n} pages (at most 14)");
    for (i, p) in pages.iter().enumerate() {
        let want = format!("page {} of {n}", i + 1);
        assert!(p.contains(&want), "page {} lacks {want:?}", i + 1);
        assert!(
            p.contains("S175 containership") && p.contains("revision"),
            "page {} lacks the running head",
            i + 1
        );
    }
    for line in text.lines() {
        assert!(
            looks_like_json_path(line).is_none(),
            "a flattened JSON path in the PDF: {line:?}"
        );
    }
    for heading in [
        "Identity",
        "Contents",
        "Particulars",
        "Down-flooding openings",
        "engine-room ventilator",
        "Assumptions",
        "Defaults the tool chose",
        "Hydrostatic table",
        "Curves of form",
        "KN cross curves",
        "GZ curve “design” every",
        "Weather criterion inputs",
        "Parametric roll",
        "Level 1",
        "C1 = Σ",
        "C2 = mean",
        "Criteria",
        "Limiting KG",
        "Warnings",
    ] {
        assert!(text.contains(heading), "{heading:?} missing from the PDF");
    }
    let page = std::fs::read_to_string(&html).unwrap();
    // The issue's order of the sections.
    let at = |id: &str| {
        page.find(&format!("id=\"{id}\""))
            .unwrap_or_else(|| panic!("section {id}"))
    };
    let order = [
        "cover",
        "particulars",
        "openings",
        "assumptions",
        "hydrostatic-table",
        "cross-curves",
        "condition-design",
        "gz-table-design",
        "weather-inputs-design",
        "dynamic-design",
        "parametric-roll-design",
        "kg-limit",
        "warnings",
    ];
    for id in ["identity", "contents", "signatures"] {
        assert!(page.contains(&format!("id=\"{id}\"")), "section {id}");
    }
    for w in order.windows(2) {
        assert!(at(w[0]) < at(w[1]), "{} before {}", w[0], w[1]);
    }
    // The cover is one page: the first page ends before the particulars.
    assert!(
        pages[0].contains("Contents") && !pages[0].contains("Input files"),
        "the cover spills over page 1"
    );
    // The contents list on the cover gives each section's page: the page that holds its heading.
    let mut last = 0;
    for (entry, heading) in [
        ("Particulars and input files", "Particulars"),
        ("Down-flooding openings", "Down-flooding openings"),
        ("Assumptions and defaults", "Assumptions"),
        ("Hydrostatic table", "Hydrostatic table"),
        ("KN cross curves", "KN cross curves"),
        ("Condition “design”: GZ", "Condition “design” —"),
        ("Parametric roll “design”", "Parametric roll —"),
        ("Limiting KG", "Limiting KG"),
        ("Warnings", "Warnings ("),
    ] {
        let line = pages[0]
            .lines()
            .find(|l| l.contains(entry))
            .unwrap_or_else(|| panic!("contents entry {entry:?} missing on the cover"));
        let n: usize = line
            .split_whitespace()
            .last()
            .and_then(|t| t.parse().ok())
            .unwrap_or_else(|| panic!("no page number for {entry:?}: {line:?}"));
        assert!(n >= last && n <= pages.len(), "{entry:?} on page {n}");
        assert!(
            pages[n - 1]
                .lines()
                .any(|l| l.trim_start().starts_with(heading)),
            "{entry:?}: page {n} lacks {heading:?}"
        );
        last = n;
    }
    // The contents list links every section that follows.
    let contents = &page[page.find("id=\"contents\"").unwrap()..];
    let contents = &contents[..contents.find("</ul>").unwrap()];
    for id in &order[1..] {
        if !id.starts_with("gz-table") && !id.starts_with("weather") && !id.starts_with("dynamic") {
            assert!(
                contents.contains(&format!("href=\"#{id}\"")),
                "contents lacks {id}"
            );
        }
    }
    // The print layout: A4, page numbers, running head, repeated table headers.
    for css in [
        "size: A4",
        "counter(page)",
        "counter(pages)",
        "thead { display: table-header-group; }",
    ] {
        assert!(page.contains(css), "print CSS {css:?}");
    }
    assert!(
        !page.contains(&root.display().to_string()),
        "an absolute path in the report"
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn pdf_without_chromium_is_a_clear_error_and_no_file() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = scratch("nochromium");
    let (html, pdf) = (dir.join("r.html"), dir.join("r.pdf"));
    let o = Command::new(env!("CARGO_BIN_EXE_intact"))
        .arg("report")
        .arg(root.join("ships/box-barge/ship.toml"))
        .args(["--no-kg-limit", "--out"])
        .arg(&html)
        .arg("--pdf")
        .arg(&pdf)
        .env("PATH", "/nonexistent")
        .env_remove("CHROMIUM")
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("package `chromium`"), "{err}");
    assert!(!pdf.exists() && !html.exists());
    std::fs::remove_dir_all(&dir).ok();
}

/// Every chart: the legend below the plot rectangle (so clear of every plotted point, which
/// plotters clips to it), and no text under 8 pt when printed at the text width.
#[test]
fn chart_legends_sit_outside_the_data_and_text_prints_at_8pt() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let ship = intact::ship::load_ship(&root.join("ships/box-barge/ship.toml")).unwrap();
    let rules = intact::rules::load_rule_set(&root.join("rules/default.toml")).unwrap();
    let mut a = intact::assessment::assess_ship(&ship, &rules, &[]).unwrap();
    a.conditions[0].weather_sim = Some(common::demo::weather_sim(50.0));
    a.conditions[0].paramroll = Some(common::demo::paramroll(100.0, 3.0));
    let charts = intact::report::charts_of(&a);
    assert!(charts.len() >= 8, "{} charts", charts.len());
    let pt_per_px = PRINT_MM_PER_PX / 25.4 * 72.0;
    for c in &charts {
        let doc = roxmltree::Document::parse(&c.svg).unwrap();
        let ax = c.axes;
        for t in doc.descendants().filter(|n| n.has_tag_name("text")) {
            let px: f64 = t.attribute("font-size").unwrap().parse().unwrap();
            assert!(
                px * pt_per_px >= 8.0,
                "{}: text {:?} prints at {:.1} pt",
                c.id,
                t.text(),
                px * pt_per_px
            );
            let label = t.text().unwrap_or("").trim();
            if c.legend.iter().any(|l| l == label) && !label.is_empty() {
                let y: f64 = t.attribute("y").unwrap().parse().unwrap();
                assert!(
                    y >= c.legend_top as f64 && y > ax.bottom as f64,
                    "{}: legend {label:?} at y {y} inside the plot (bottom {})",
                    c.id,
                    ax.bottom
                );
            }
        }
        let mut found = 0;
        for l in &c.legend {
            found += doc
                .descendants()
                .filter(|n| n.has_tag_name("text") && n.text().map(str::trim) == Some(l))
                .count()
                .min(1);
        }
        assert_eq!(found, c.legend.len(), "{}: every legend entry drawn", c.id);
        // every plotted point (circles and polylines) above the legend strip
        for n in doc.descendants() {
            let ys: Vec<f64> = if n.has_tag_name("circle") {
                vec![n.attribute("cy").unwrap().parse().unwrap()]
            } else if n.has_tag_name("polyline") {
                n.attribute("points")
                    .unwrap()
                    .split_whitespace()
                    .filter_map(|p| p.split_once(',')?.1.parse().ok())
                    .collect()
            } else {
                vec![]
            };
            let r: f64 = n.attribute("r").and_then(|r| r.parse().ok()).unwrap_or(0.0);
            let top = c.legend_top as f64;
            let above = ys.iter().all(|y| y + r < top);
            let below = ys.iter().all(|y| y - r >= top);
            assert!(
                above || below,
                "{}: a mark at y {ys:?} crosses into the legend strip (y ≥ {top})",
                c.id
            );
        }
    }
}
