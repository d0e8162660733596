//! Properties that must hold on every sample (box barge, S175, Wigley from `ships/`, and the
//! DTMB 5415 of the shared data when it is present), through the command line as a user runs
//! it:
//!
//! * KN cross curves from light ship to the deepest draft the hull carries: every row runs,
//!   its LCG is the even-keel LCB of `hydrostatics --drafts` at its displacement, and
//!   KN(φ)/sin φ → KMt as φ → 0.
//! * KN does not depend on KG where the trim is held (see
//!   [`gz_is_kn_minus_kg_sin_phi_where_the_trim_is_held`]).
//! * Fixed-trim GZ solves from 0° to 90° and never gives the free-trim curve more righting
//!   energy than the fixed one.
//! * No command prints `NaN`, `inf` or a negative zero, in text, JSON or the files it
//!   writes, and none exits 2 or panics on these valid inputs.
//!
//! Expectations come from other commands (the hydrostatic table), from small-angle stability,
//! from the minimum-energy principle and from the geometry of the balance — never from an
//! earlier output of the command under test.

mod common;

use common::{
    dtmb_ship_with, exited, first_condition_curve, intact, json, non_finite_word, num, sample_copy,
    ship, stderr, stdout, temp_dir, DTMB_NO_BILGE_KEELS, DTMB_WINDAGE_ASSUMED,
};
use intact::hydrostatics::gz::GzResult;
use intact::ship::load_ship;
use serde_json::Value;
use std::path::{Path, PathBuf};

/// A sample and the drafts it floats at.
#[derive(Debug, Clone)]
struct Sample {
    name: &'static str,
    /// `ships/NAME` for a sample of the project.
    folder: Option<&'static str>,
    path: PathBuf,
    lpp_m: f64,
    /// Light ship (a tenth of the depth or so) and the deepest even-keel draft the hull
    /// carries: 5 cm below the deck (at the deck the ship displaces its whole closed volume,
    /// with no reserve buoyancy to heel with, and `kn` refuses it); for the DTMB 10 cm below
    /// the lowest top of its mesh, 10.10 m at x = 32 m from the AP.
    light_draft_m: f64,
    deepest_draft_m: f64,
    /// A draft in the operating range (the design draft).
    design_draft_m: f64,
}

fn samples() -> Vec<Sample> {
    let sample = |name, folder: &'static str, light, deepest, design| {
        let path = ship(folder);
        Sample {
            name,
            folder: Some(folder),
            lpp_m: load_ship(&path).unwrap().particulars.lpp_m,
            path,
            light_draft_m: light,
            deepest_draft_m: deepest,
            design_draft_m: design,
        }
    };
    let mut v = vec![
        sample("box barge", "box-barge", 1.0, 9.95, 5.0),
        sample("S175", "s175", 1.5, 15.35, 9.5),
        sample("Wigley", "wigley", 1.0, 9.95, 6.25),
    ];
    if let Some(path) = dtmb_ship_with("props", 7.55, DTMB_NO_BILGE_KEELS, DTMB_WINDAGE_ASSUMED) {
        v.push(Sample {
            name: "DTMB 5415",
            folder: None,
            lpp_m: 142.0,
            path,
            light_draft_m: 1.25,
            deepest_draft_m: 10.0,
            design_draft_m: 6.15,
        });
    }
    v
}

fn arg(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// The rows of `hydrostatics --drafts FROM:TO:STEP --json`.
fn hydrostatic_rows(s: &Sample, drafts: &str) -> Vec<Value> {
    let o = exited(
        intact(&["hydrostatics", arg(&s.path), "--drafts", drafts, "--json"]),
        0,
    );
    json(&o)["rows"].as_array().unwrap().clone()
}

/// One row of `kn --displacements Δ --heels HEELS --json` (LCG by the default policy).
fn kn_row(s: &Sample, displacement_t: f64, heels: &str) -> (Vec<f64>, Value) {
    let d = displacement_t.to_string();
    let o = exited(
        intact(&[
            "kn",
            arg(&s.path),
            "--displacements",
            &d,
            "--heels",
            heels,
            "--json",
        ]),
        0,
    );
    let v = json(&o);
    let heel: Vec<f64> = serde_json::from_value(v["heel_deg"].clone()).unwrap();
    (heel, v["rows"][0].clone())
}

fn floats(v: &Value) -> Vec<f64> {
    serde_json::from_value(v.clone()).unwrap_or_else(|e| panic!("{e}: {v}"))
}

/// KN from light ship to the deepest draft on every sample (the S175 failed from 12 000 t
/// without `--lcg`, the DTMB at 8 000 t). Each row's LCG is the even-keel LCB that
/// `hydrostatics --drafts` gives at that displacement (so the ship floats level upright), and
/// KN(0.1°)/sin 0.1° equals KMt: KN = KMt·sin φ + O(φ³) while the waterline cuts both sides
/// (wall-sided: KN/sin φ = KMt + ½·BMt·tan²φ, 1.5·10⁻⁶·BMt at 0.1°); 0.1° lifts the waterline
/// at the side by under 2.2 cm, within the 5 cm of freeboard left at the deepest draft. 20 cm
/// deeper is refused, so the range reaches what the hull can carry.
#[test]
fn kn_from_light_ship_to_the_deepest_draft_on_every_sample() {
    for s in samples() {
        let n = 8;
        let step = (s.deepest_draft_m - s.light_draft_m) / f64::from(n - 1);
        let drafts = format!("{}:{}:{step}", s.light_draft_m, s.deepest_draft_m);
        let rows = hydrostatic_rows(&s, &drafts);
        assert_eq!(rows.len(), n as usize, "{}", s.name);
        let deeper = format!("{}", s.deepest_draft_m + 0.2);
        let o = exited(
            intact(&["hydrostatics", arg(&s.path), "--draft", &deeper]),
            2,
        );
        assert!(stderr(&o).contains("hull"), "{}: {}", s.name, stderr(&o));
        for h in &rows {
            let disp = num(h, "displacement_t");
            let tag = format!("{} at {} m, {disp:.1} t", s.name, num(h, "draft_m"));
            let (heels, row) = kn_row(&s, disp, "0:90:10");
            assert_eq!(heels.len(), 10);
            assert_eq!(num(&row, "displacement_t"), disp, "{tag}");
            let (lcg, lcb) = (num(&row, "lcg_m"), num(h, "lcb_m"));
            assert!((lcg - lcb).abs() < 1e-6, "{tag}: LCG {lcg} vs LCB {lcb}");
            assert!(
                (num(&row, "draft_m") - num(h, "draft_m")).abs() < 1e-6,
                "{tag}"
            );
            assert!(num(&row, "trim_m").abs() < 1e-6, "{tag}");
            let kn = floats(&row["kn_m"]);
            assert!(kn[0].abs() < 1e-9, "{tag}: KN(0°) = {}", kn[0]);
            assert!(
                kn[1..].iter().all(|k| k.is_finite() && *k > 0.0),
                "{tag}: {kn:?}"
            );
            let (_, small) = kn_row(&s, disp, "0:0.1:0.1");
            let km = floats(&small["kn_m"])[1] / 0.1f64.to_radians().sin();
            let kmt = num(h, "kmt_m");
            // Twice the wall-sided ½·BMt·tan²φ (flare adds its own φ² term), and 10⁻⁵ of KMt.
            let tol = 2.0 * 0.5 * num(h, "bmt_m") * 0.1f64.to_radians().tan().powi(2) + 1e-5 * kmt;
            assert!(
                (km - kmt).abs() < tol,
                "{tag}: KN(0.1°)/sin 0.1° = {km} vs KMt {kmt}"
            );
            eprintln!("{tag}: KN(0.1°)/sin 0.1° − KMt = {:.2e} m", km - kmt);
        }
    }
}

/// A loading condition `prop` at displacement Δ, LCG `lcg_m` and KG `kg_m`, added to a copy of
/// the sample.
fn with_condition(s: &Sample, tag: &str, disp: f64, lcg_m: f64, kg_m: f64) -> PathBuf {
    let cond = format!(
        "\n[[condition]]\nname = \"prop\"\ndisplacement = {disp}\nkg = {kg_m}\nlcg = {lcg_m}\n"
    );
    match s.folder {
        Some(f) => sample_copy(f, tag, |t| t + &cond),
        None => {
            let text = std::fs::read_to_string(&s.path).unwrap() + &cond;
            let p = temp_dir(tag).join("ship.toml");
            std::fs::write(&p, text).unwrap();
            p
        }
    }
}

/// `gz SHIP --condition prop --heels 0:90:1 --json`, free or fixed trim: (GZ, trim) per heel.
fn gz_of(path: &Path, fixed: bool) -> (Vec<f64>, Vec<f64>) {
    let mut args = vec![
        "gz",
        arg(path),
        "--condition",
        "prop",
        "--heels",
        "0:90:1",
        "--json",
    ];
    if fixed {
        args.push("--fixed-trim");
    }
    let v = json(&exited(intact(&args), 0));
    (floats(&v["gz_m"]), floats(&v["trim_m"]))
}

/// KN is GZ with G at the keel, so GZ(KG = k) = KN − k·sin φ — but only where the waterline
/// is the same for both, which the balance decides.
///
/// The body-to-earth rotation is R = R_y(θ)·R_x(φ) (heel, then trim), so a point k above the
/// keel lies k·sin φ to starboard of it in the earth frame whatever the trim θ: at one pose,
/// GZ(k) = GZ(0) − k·sin φ exactly. What can differ is the pose:
/// * At fixed trim the pose is heel, the upright trim and the sinkage that holds the volume;
///   none depends on G once the upright trim is zero, which it is for every KG when the LCG
///   is the even-keel LCB (G and B on one vertical at θ = 0). So `gz --fixed-trim` at KG k₁
///   and k₂ gives GZ₁ + k₁ sin φ = GZ₂ + k₂ sin φ at every heel, on every hull.
/// * With free trim the balance puts G on the vertical through B also lengthwise: G's earth
///   x is LCG·cos θ + k·cos φ·sin θ, so once the heel trims the ship (θ(φ) ≠ 0) raising G
///   moves the balance and the waterline with it. GZ(k) = KN − k·sin φ then holds exactly
///   only where the heel does not trim the ship: on a hull symmetric fore and aft (the box),
///   at every heel. On the others θ(φ) is even in φ, θ = O(φ²), and the change of trim that
///   k brings, δθ ≈ k·θ/GM_L, moves B sideways by O(φ)·δθ: the difference is O(k·φ³/GM_L),
///   below 10⁻⁵ m up to 2°. (The Wigley's mesh is not symmetric fore and aft: its LCB is
///   0.26 m forward of mid-length at 1 m draft, so it trims at heel.)
#[test]
fn gz_is_kn_minus_kg_sin_phi_where_the_trim_is_held() {
    for s in samples() {
        for draft in [s.light_draft_m * 2.0, s.design_draft_m] {
            let h = &hydrostatic_rows(&s, &draft.to_string())[0];
            let disp = num(h, "displacement_t");
            let (heels, kn_row) = kn_row(&s, disp, "0:90:1");
            let kn = floats(&kn_row["kn_m"]);
            let lcg = num(&kn_row, "lcg_m");
            let kmt = num(h, "kmt_m");
            let mut fixed = Vec::new();
            for (j, k) in [0.25 * kmt, 0.75 * kmt].into_iter().enumerate() {
                let tag = format!("props-kg-{}-{draft}-{j}", s.name.replace(' ', "-"));
                let path = with_condition(&s, &tag, disp, lcg, k);
                let name = format!("{} at {draft} m, KG {k:.3} m", s.name);
                let (gz_fixed, trim_fixed) = gz_of(&path, true);
                assert!(trim_fixed.iter().all(|t| t.abs() < 1e-6), "{name}");
                fixed.push((k, gz_fixed));
                let (gz_free, trim_free) = gz_of(&path, false);
                let mut small: f64 = 0.0;
                for (i, h_deg) in heels.iter().enumerate() {
                    let d = gz_free[i] + k * h_deg.to_radians().sin() - kn[i];
                    let exact = s.name == "box barge";
                    if exact {
                        assert!(d.abs() < 1e-6, "{name}, {h_deg}°: GZ + k sin φ − KN = {d}");
                    } else if *h_deg <= 2.0 {
                        assert!(d.abs() < 1e-5, "{name}, {h_deg}°: GZ + k sin φ − KN = {d}");
                        small = small.max(d.abs());
                    }
                    if *h_deg == 60.0 {
                        eprintln!(
                            "{name}: GZ + k sin φ − KN up to 2° at most {small:.1e} m; at 60° \
                             (free trim {:.3} m) {d:.1e} m",
                            trim_free[i]
                        );
                    }
                }
            }
            let ((k1, g1), (k2, g2)) = (&fixed[0], &fixed[1]);
            for (i, h_deg) in heels.iter().enumerate() {
                let sin = h_deg.to_radians().sin();
                let d = (g1[i] + k1 * sin) - (g2[i] + k2 * sin);
                assert!(
                    d.abs() < 1e-6,
                    "{} at {draft} m, {h_deg}°: fixed-trim KN at KG {k1} and {k2} differ by {d}",
                    s.name
                );
            }
        }
    }
}

/// Fixed-trim GZ solves at every heel from 0° to 90° on every sample (it failed at 5° on the
/// S175, 3° on the DTMB and 40° on the Wigley), holds the upright trim, and never gives more
/// righting energy to the free-trim curve than to the fixed one: freeing the trim can only
/// lower the energy, ∫₀^φ GZ_free·cos θ dφ ≤ ∫₀^φ GZ_fixed·cos θ₀ dφ at every φ, with the same
/// GM upright.
#[test]
fn fixed_trim_gz_0_to_90_on_every_sample() {
    for s in samples() {
        let name = s.name;
        let fixed = first_condition_curve(&s.path, false);
        let free = first_condition_curve(&s.path, true);
        let t0 = fixed.upright.trim_m;
        for p in &fixed.points {
            assert!(
                (p.trim_m - t0).abs() < 1e-9,
                "{name} {}°: trim {}",
                p.heel_deg,
                p.trim_m
            );
            let v = fixed.upright.volume_m3;
            assert!(
                p.residual_volume_m3.abs() <= 1e-9 * v,
                "{name} {}°",
                p.heel_deg
            );
            assert!(p.gz_m.is_finite(), "{name} {}°", p.heel_deg);
        }
        let (cf, cx) = (&free.curve, &fixed.curve);
        // Same upright state, hence the same initial slope.
        assert!((cf.gm_m - cx.gm_m).abs() < 1e-9, "{name}");
        let slope = |c: &intact::hydrostatics::GzCurve| c.gz_at_deg(1.0).unwrap();
        assert!((slope(cf) - slope(cx)).abs() < 1e-4, "{name}");
        // Energy: ∫ GZ·cos θ from 0 to φ, free ≤ fixed (cos θ from the solved trims).
        let lpp = s.lpp_m;
        let energy = |r: &GzResult, upto: usize| -> f64 {
            let f: Vec<f64> = r
                .points
                .iter()
                .map(|p| p.gz_m * (p.trim_m / lpp).atan().cos())
                .collect();
            // Trapezoidal rule on the 1° grid, the same for both curves.
            (1..=upto)
                .map(|i| 0.5 * (f[i - 1] + f[i]) * 1f64.to_radians())
                .sum()
        };
        for upto in (5..=90).step_by(5) {
            let (ef, ex) = (energy(&free, upto), energy(&fixed, upto));
            assert!(
                ef <= ex + 1e-5 * ex.abs().max(1.0),
                "{name}: free-trim energy {ef} > fixed-trim {ex} up to {upto}°"
            );
        }
    }
}

/// A negative zero as printed (`-0`, `-0.0`, `-0.000`…, standing alone as a number), if any.
fn negative_zero(text: &str) -> Option<String> {
    let c: Vec<char> = text.chars().collect();
    let word =
        |x: Option<&char>| x.is_some_and(|x| x.is_alphanumeric() || matches!(x, '.' | '_' | '-'));
    (0..c.len()).find_map(|i| {
        if c[i] != '-' || (i > 0 && word(c.get(i - 1))) || c.get(i + 1) != Some(&'0') {
            return None;
        }
        let mut j = i + 2;
        if c.get(j) == Some(&'.') && c.get(j + 1) == Some(&'0') {
            j += 1;
            while c.get(j) == Some(&'0') {
                j += 1;
            }
        }
        (!word(c.get(j))).then(|| c[i..j].iter().collect())
    })
}

/// One run of the sweep: its arguments, the files it writes and where to keep its standard
/// output (for `compare`).
struct Run {
    args: Vec<String>,
    files: Vec<PathBuf>,
    keep_stdout: Option<PathBuf>,
}

fn run(args: &[&str]) -> Run {
    Run {
        args: args.iter().map(|a| a.to_string()).collect(),
        files: Vec::new(),
        keep_stdout: None,
    }
}

impl Run {
    fn writes(mut self, f: &Path) -> Self {
        self.files.push(f.to_path_buf());
        self
    }
    fn keeps(mut self, f: &Path) -> Self {
        self.keep_stdout = Some(f.to_path_buf());
        self
    }
}

/// `weather-sim` on the design condition, two realisations of 600 s, with `extra`.
fn weather_sim(ship: &str, extra: &[&str]) -> Run {
    let two = ["--realisations", "2", "--duration", "600"];
    run(&[
        &["weather-sim", ship, "--condition", "design"][..],
        &two,
        extra,
    ]
    .concat())
}

/// `roll3dof` on the design condition with `extra`.
fn roll3dof(ship: &str, extra: &[&str]) -> Run {
    run(&[&["roll3dof", ship, "--condition", "design"][..], extra].concat())
}

/// Every command, in text and JSON, on one sample.
fn sweep_runs(s: &Sample, dir: &Path) -> Vec<Run> {
    let p = arg(&s.path);
    let d = |x: f64| format!("{x}");
    let (design, light, deep) = (s.design_draft_m, s.light_draft_m, s.deepest_draft_m);
    let drafts = format!("{light}:{deep}:{}", (deep - light) / 4.0);
    let kn_range = {
        let rows = hydrostatic_rows(s, &drafts);
        let a = num(&rows[0], "displacement_t").ceil();
        let b = num(&rows[rows.len() - 1], "displacement_t").floor();
        format!("{a}:{b}:{}", ((b - a) / 3.0).floor())
    };
    let lambda = d(s.lpp_m);
    let h_wave = d(s.lpp_m / 40.0);
    let h_roll = d(s.lpp_m / 22.0);
    let crest = d(0.5 * s.lpp_m);
    let f = |name: &str| dir.join(name);
    let (ts, a_html, r_html) = (f("ts.csv"), f("assess.html"), f("report.html"));
    let (a_json, b_json) = (f("assess.json"), f("assess-tables.json"));
    let mut v = vec![
        run(&["hydrostatics", p, "--condition", "design"]),
        run(&["hydrostatics", p, "--condition", "design", "--json"]),
        run(&["hydrostatics", p, "--draft", &d(design)]),
        run(&[
            "hydrostatics",
            p,
            "--draft",
            &d(design),
            "--trim",
            "0.5",
            "--json",
        ]),
        run(&["hydrostatics", p, "--drafts", &drafts]),
        run(&["hydrostatics", p, "--drafts", &drafts, "--json"]),
        run(&["gz", p, "--condition", "design"]),
        run(&["gz", p, "--condition", "design", "--json"]),
        run(&["gz", p, "--condition", "design", "--fixed-trim"]),
        run(&["gz", p, "--condition", "design", "--fixed-trim", "--json"]),
        run(&["gz", p, "--condition", "design", "--heels", "-30:30:10"]),
        run(&["kn", p, "--displacements", &kn_range]),
        run(&["kn", p, "--displacements", &kn_range, "--json"]),
        run(&["check-hull", p]),
        run(&["check-hull", p, "--json"]),
        run(&["assess", p]),
        run(&["assess", p, "--json"]).keeps(&a_json),
        run(&["assess", p, "--outside-range", "tables", "--json"]).keeps(&b_json),
        run(&["assess", p, "--html", arg(&a_html)]).writes(&a_html),
    ];
    let design_text = d(design);
    for policy in ["fail", "tables", "simulated"] {
        for json in [false, true] {
            let mut a = vec![
                "kg-limit",
                p,
                "--drafts",
                &design_text,
                "--outside-range",
                policy,
            ];
            if json {
                a.push("--json");
            }
            v.push(run(&a));
        }
    }
    v.push(weather_sim(p, &["--timeseries", arg(&ts)]).writes(&ts));
    v.push(weather_sim(p, &["--json"]));
    v.push(weather_sim(p, &["--outside-range", "simulated"]));
    let wave = [
        "gz-wave",
        p,
        "--condition",
        "design",
        "--wave-length",
        &lambda,
        "--wave-height",
        &h_wave,
    ];
    for smith in [false, true] {
        for json in [false, true] {
            let mut extra: Vec<&str> = Vec::new();
            if smith {
                extra.push("--smith");
            }
            if json {
                extra.push("--json");
            }
            let curve = [
                &wave[..],
                &["--crest", &crest, "--heels", "0:60:10"],
                &extra,
            ]
            .concat();
            v.push(run(&curve));
            v.push(run(&[&wave[..], &["--crests", "4"], &extra].concat()));
        }
    }
    v.push(run(&["paramroll", p, "--condition", "design"]));
    v.push(run(&["paramroll", p, "--condition", "design", "--json"]));
    let speed = ["--speed", "4", "--wave-height", &h_roll, "--periods", "30"];
    v.push(roll3dof(
        p,
        &[&speed[..], &["--heading", "following"]].concat(),
    ));
    v.push(roll3dof(
        p,
        &[&speed[..], &["--heading", "head", "--json"]].concat(),
    ));
    let smith = ["--heading", "following", "--smith", "--json"];
    v.push(roll3dof(p, &[&speed[..], &smith].concat()));
    v.push(
        run(&[
            "report",
            p,
            "--out",
            arg(&r_html),
            "--kg-drafts",
            &d(design),
        ])
        .writes(&r_html),
    );
    v.push(run(&["compare", arg(&a_json), arg(&b_json)]));
    v
}

/// What is wrong with one run, if anything.
fn check_run(r: &Run) -> Option<String> {
    let args: Vec<&str> = r.args.iter().map(String::as_str).collect();
    let o = intact(&args);
    let (out, err) = (stdout(&o), stderr(&o));
    let mut bad = Vec::new();
    match o.status.code() {
        Some(0 | 1) => {}
        c => bad.push(format!("exit code {c:?}")),
    }
    if err.contains("panicked") {
        bad.push("panicked".into());
    }
    if let Some(k) = &r.keep_stdout {
        std::fs::write(k, &o.stdout).unwrap();
    }
    let mut texts = vec![
        ("stdout".to_string(), out.clone()),
        ("stderr".to_string(), err.clone()),
    ];
    for f in &r.files {
        match std::fs::read_to_string(f) {
            Ok(t) => texts.push((f.display().to_string(), t)),
            Err(e) => bad.push(format!("{} not written: {e}", f.display())),
        }
    }
    for (what, t) in &texts {
        if let Some(w) = non_finite_word(t) {
            bad.push(format!("{what} contains {w:?}"));
        }
        if let Some(z) = negative_zero(t) {
            bad.push(format!("{what} prints a negative zero {z:?}"));
        }
    }
    if args.contains(&"--json") && serde_json::from_str::<Value>(&out).is_err() {
        bad.push("standard output is not JSON".into());
    }
    (!bad.is_empty()).then(|| {
        format!(
            "{}: {}\n  stdout: {}\n  stderr: {}",
            args.join(" "),
            bad.join("; "),
            out.chars().take(400).collect::<String>(),
            err.chars().take(600).collect::<String>()
        )
    })
}

/// Every command in text and JSON on every sample (plus `damping fit` on the KVLCC2 record)
/// exits 0 or 1, never 2, without a panic, and prints no `NaN`, `inf`, `infinity` or negative
/// zero anywhere: standard output, standard error, the HTML and CSV files it writes. Samples
/// run on two workers, the failures collected in a fixed order.
#[test]
fn no_command_prints_a_number_that_was_not_computed_on_any_sample() {
    let all = samples();
    let kvlcc2 = common::root().join("tests/data/kvlcc2/model_test_21337.csv");
    let record = vec![
        run(&["damping", "fit", arg(&kvlcc2), "--scale", "68"]),
        run(&["damping", "fit", arg(&kvlcc2), "--scale", "68", "--json"]),
    ];
    let per_sample: Vec<(String, Vec<Run>)> = all
        .iter()
        .map(|s| {
            let dir = temp_dir(&format!("props-sweep-{}", s.name.replace(' ', "-")));
            (s.name.to_string(), sweep_runs(s, &dir))
        })
        .chain(std::iter::once(("KVLCC2 decay".to_string(), record)))
        .collect();
    // The S175 with KG 10.3 m (GM ≈ 0.25 m): the 3-DOF run in steep following seas capsizes
    // before its last periods, where heave, pitch and GM over them have no value.
    let high_kg = sample_copy("s175", "props-s175-kg-10.3", |t| {
        t.replacen("kg = 9.55", "kg = 10.3", 1)
    });
    let h = arg(&high_kg);
    let steep = [
        "--heading",
        "following",
        "--wave-height",
        "8",
        "--periods",
        "60",
    ];
    let stressed = vec![
        roll3dof(h, &[&["--speed", "4"], &steep[..]].concat()),
        roll3dof(h, &[&["--speed", "4"], &steep[..], &["--json"]].concat()),
        roll3dof(h, &[&["--speed", "2:6:2"], &steep[..]].concat()),
        weather_sim(h, &[]),
        run(&["paramroll", h, "--condition", "design"]),
    ];
    let per_sample: Vec<(String, Vec<Run>)> = per_sample
        .into_iter()
        .chain(std::iter::once(("S175 at KG 10.3 m".to_string(), stressed)))
        .collect();
    let count: usize = per_sample.iter().map(|(_, r)| r.len()).sum();
    let failures: Vec<String> = std::thread::scope(|scope| {
        let workers: Vec<_> = (0..2)
            .map(|k| {
                let mine: Vec<&(String, Vec<Run>)> = per_sample.iter().skip(k).step_by(2).collect();
                scope.spawn(move || {
                    mine.into_iter()
                        .flat_map(|(name, runs)| {
                            runs.iter()
                                .filter_map(|r| check_run(r).map(|e| format!("{name}: {e}")))
                                .collect::<Vec<_>>()
                        })
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        workers
            .into_iter()
            .flat_map(|w| w.join().unwrap())
            .collect()
    });
    assert!(
        failures.is_empty(),
        "{} of {count} runs failed:\n\n{}",
        failures.len(),
        failures.join("\n\n")
    );
}

#[test]
fn the_negative_zero_detector_works() {
    for z in ["-0", "x -0.000 m", "(-0.0)", "-0.00°"] {
        assert!(negative_zero(z).is_some(), "{z}");
    }
    for ok in [
        "0.000", "-0.05", "-0.0001", "1e-0", "a-0.5", "-1.000", "--0",
    ] {
        assert_eq!(negative_zero(ok), None, "{ok}");
    }
}
