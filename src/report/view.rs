//! The report's view model: every number rounded to a string here, the charts drawn here;
//! the template only lays them out. The JSON keeps full precision.

use super::charts::{gz, kg, weather};
use super::dynamic_view::{finding_rows, findings_class, weather_sim_view, FindingRow, SimView};
use super::Extras;
use crate::assessment::dynamic::StageStatus;
use crate::assessment::findings::{summary_line, DynamicFinding};
use crate::assessment::kg_limit::LimitStatus;
use crate::assessment::{Assessment, ConditionResult};
use crate::hydrostatics::curve::{ImmersionStatus, LollStatus, MaxGzStatus, VanishingStatus};
use crate::paramroll::verdict::Vulnerability;
use crate::rules::{CriterionResult, OutsideRange, Verdict};

pub struct Kv {
    pub key: String,
    pub value: String,
}

pub fn kv(key: &str, value: String) -> Kv {
    Kv {
        key: key.into(),
        value,
    }
}

pub struct ChartView {
    pub id: String,
    pub title: String,
    pub svg: String,
}

impl From<super::charts::Chart> for ChartView {
    fn from(c: super::charts::Chart) -> Self {
        Self {
            id: c.id,
            title: c.title,
            svg: c.svg,
        }
    }
}

pub struct CritRow {
    pub id: String,
    pub title: String,
    pub reference: String,
    pub value: String,
    pub required: String,
    pub margin: String,
    pub unit: String,
    pub result: &'static str,
    pub class: &'static str,
    pub reason: String,
    /// What the outside-range policy decided, when it did.
    pub policy: String,
}

pub struct CondView {
    pub name: String,
    pub anchor: String,
    pub result: &'static str,
    pub class: &'static str,
    pub particulars: Vec<Kv>,
    pub particulars_more: Vec<Kv>,
    pub gz: ChartView,
    pub criteria: Vec<CritRow>,
    pub weather: Option<ChartView>,
    pub sim: Option<SimView>,
    /// The simulated weather criterion's verdict line for the cover, e.g. "✗ 3 critical".
    pub sim_line: String,
    pub sim_class: &'static str,
    pub paramroll: Option<super::sections::parametric_roll::ParamRollSection>,
    /// The parametric-roll verdict for the cover, e.g. "✗ VULNERABLE".
    pub pr_line: String,
    pub pr_class: &'static str,
    /// Heel, GZ, KN, draft and trim at the computed heels (`gz-table-<name>`).
    pub gz_table: super::table::Table,
    /// The same, heels across (as printed).
    pub gz_table_wide: super::table::Table,
    /// The weather criterion's inputs (`weather-inputs-<name>`), when the rule set has one.
    pub weather_inputs: Option<super::table::Table>,
    /// The criteria as a table, for the CSV.
    pub criteria_table: super::table::Table,
}

/// A dynamic finding on the cover.
pub struct CoverFinding {
    pub condition: String,
    pub row: FindingRow,
}

pub struct KgRowView {
    pub draft: String,
    pub displacement: String,
    pub kg_max: String,
    pub kg_min: String,
    pub gm: String,
    pub governing: String,
    pub note: String,
}

pub struct KgView {
    pub chart: ChartView,
    pub based_on: String,
    pub method: String,
    /// The outside-range policy every row was computed under.
    pub policy: String,
    pub rows: Vec<KgRowView>,
}

pub struct InputRow {
    pub role: String,
    pub path: String,
    pub sha256: String,
}

pub struct ReportView {
    pub title: String,
    /// Running head of every printed page (ship), as CSS string content.
    pub running_head: String,
    /// Document number and revision of every printed page, as CSS string content.
    pub running_doc: String,
    /// `[identity]` of the ship file; an absent value is an empty string (a line to fill in).
    pub identity: Vec<Kv>,
    /// prepared / checked / approved by, with their names or blank.
    pub signatures: Vec<Kv>,
    /// Ship-file keys marked as assumed.
    pub assumed: Vec<String>,
    pub ship: Vec<Kv>,
    pub rule_name: String,
    pub instrument: String,
    pub paragraphs: Vec<String>,
    pub tool: String,
    pub date: String,
    pub schema_version: u32,
    pub result: &'static str,
    pub class: &'static str,
    /// The outside-range policy line.
    pub policy: String,
    /// The dynamic findings' verdict beside the classical one (`None`: not simulated).
    pub dynamic_result: Option<String>,
    pub dynamic_class: &'static str,
    pub dynamic_findings: Vec<CoverFinding>,
    /// The parametric-roll verdict (`None`: not screened).
    pub paramroll_result: Option<String>,
    pub paramroll_class: &'static str,
    pub inputs: Vec<InputRow>,
    pub conditions: Vec<CondView>,
    pub kg: Option<KgView>,
    pub warnings: Vec<String>,
    /// The ship-level sections (particulars to loading tables).
    pub booklet: super::sections::Booklet,
    /// The cover's contents list.
    pub contents: Vec<super::sections::ContentsEntry>,
}

/// The policy line of cover and limiting-KG page.
pub fn policy_text(o: Option<&OutsideRange>) -> String {
    match o {
        Some(o) => format!(
            "if a condition lies outside the weather tables' range (IS Code 2.3.5): {}",
            o.label()
        ),
        None => "the rule set has no weather criterion (no outside-range policy)".into(),
    }
}

/// `v` with `digits` decimals, or a dash.
pub fn f(v: Option<f64>, digits: usize) -> String {
    match v {
        // A value that rounds to zero reads 0.000, not -0.000.
        Some(x) if x.abs() <= 0.5 * 10f64.powi(-(digits as i32)) => format!("{:.digits$}", 0.0),
        Some(x) if x.is_finite() => format!("{x:.digits$}"),
        _ => "—".into(),
    }
}

/// A value with its status beside it unless it is a plain finding.
fn with_status(v: Option<f64>, found: bool, status: &str) -> String {
    match v {
        Some(_) if found => f(v, 1),
        Some(_) => format!("{} ({status})", f(v, 1)),
        None => format!("— ({status})"),
    }
}

/// An immersion angle with its status ([`with_status`]).
fn immersion(v: Option<f64>, s: ImmersionStatus) -> String {
    with_status(v, s == ImmersionStatus::Found, s.describe())
}

/// Result word with symbol (readable in black and white) and a CSS class.
pub fn verdict(v: &Verdict) -> (&'static str, &'static str) {
    match v {
        Verdict::Pass => ("✓ PASS", "pass"),
        Verdict::Fail { .. } => ("✗ FAIL", "fail"),
        Verdict::NeedsAlternativeAssessment { .. } => ("✗ NOT ASSESSED", "fail"),
        Verdict::NotEvaluable { .. } => ("? NOT EVALUABLE", "warn"),
    }
}

pub fn pass_word(pass: bool) -> (&'static str, &'static str) {
    if pass {
        ("✓ PASS", "pass")
    } else {
        ("✗ FAIL", "fail")
    }
}

fn crit_row(c: &CriterionResult) -> CritRow {
    let (result, class) = verdict(&c.verdict);
    let reason = match &c.verdict {
        Verdict::Fail { reason: Some(r) }
        | Verdict::NeedsAlternativeAssessment { reason: r }
        | Verdict::NotEvaluable { reason: r } => r.clone(),
        _ => String::new(),
    };
    // Rounded as a booklet: levers to the millimetre, angles to 0.1°, areas to 0.0001 m·rad.
    let d = match c.unit {
        "m" => 3,
        "deg" => 1,
        _ => 4,
    };
    CritRow {
        id: c.id.clone(),
        title: c.title.clone(),
        reference: c.reference.clone(),
        value: f(c.value, d),
        required: f(c.required, d),
        margin: f(c.margin, d),
        unit: c.unit.into(),
        result,
        class,
        reason,
        // a "not assessed" reason states the policy already
        policy: match c.verdict {
            Verdict::NeedsAlternativeAssessment { .. } => String::new(),
            _ => c
                .outside_range
                .statement()
                .map(str::to_string)
                .unwrap_or_default(),
        },
    }
}

fn particulars(c: &ConditionResult) -> Vec<Kv> {
    let h = &c.hydrostatics;
    vec![
        kv("displacement Δ [t]", f(Some(c.displacement_t), 1)),
        kv("draft at Lpp/2 [m]", f(Some(h.draft_m), 3)),
        kv(
            "draft aft / fwd [m]",
            format!(
                "{} / {}",
                f(Some(h.draft_aft_m), 3),
                f(Some(h.draft_fwd_m), 3)
            ),
        ),
        kv("trim (fwd − aft) [m]", f(Some(h.trim_m), 3)),
        kv(
            "KG solid / fluid [m]",
            format!(
                "{} / {}",
                f(Some(c.kg_solid_m), 3),
                f(Some(c.kg_fluid_m), 3)
            ),
        ),
        kv(
            "LCG / TCG [m]",
            format!("{} / {}", f(Some(c.lcg_m), 3), f(Some(c.tcg_m), 3)),
        ),
        kv(
            "KB / KMt [m]",
            format!("{} / {}", f(Some(h.kb_m), 3), f(Some(h.kmt_m), 3)),
        ),
        kv("GM0 fluid [m]", f(Some(c.gz.gm_m), 3)),
        kv(
            "LCB / LCF [m]",
            format!("{} / {}", f(Some(h.lcb_m), 3), f(Some(h.lcf_m), 3)),
        ),
        kv(
            "Lwl / Bwl [m]",
            format!("{} / {}", f(Some(h.lwl_m), 2), f(Some(h.bwl_m), 2)),
        ),
        kv(
            "CB / CW / CM",
            format!(
                "{} / {} / {}",
                f(Some(h.cb), 4),
                f(Some(h.cw), 4),
                f(Some(h.cm), 4)
            ),
        ),
        kv(
            "TPC [t/cm] / MCT [t·m/cm]",
            format!(
                "{} / {}",
                f(Some(h.tpc_t_per_cm), 2),
                f(Some(h.mct_tm_per_cm), 1)
            ),
        ),
        kv("max GZ [m] at [deg]", {
            let at = format!(
                "{} at {}",
                f(Some(c.gz.max_gz_m), 3),
                f(Some(c.gz.angle_max_gz_deg), 1)
            );
            match c.gz.max_gz_status {
                MaxGzStatus::Found => at,
                MaxGzStatus::NoPositiveHeels => format!("— ({})", c.gz.max_gz_status.describe()),
                s => format!("{at} ({})", s.describe()),
            }
        }),
        kv(
            "vanishing angle [deg]",
            with_status(
                c.gz.angle_vanishing_deg,
                c.gz.angle_vanishing_status == VanishingStatus::Found,
                c.gz.angle_vanishing_status.describe(),
            ),
        ),
        kv(
            "deck-edge immersion [deg]",
            immersion(
                c.gz.deck_edge_immersion_deg,
                c.gz.deck_edge_immersion_status,
            ),
        ),
        kv("down-flooding [deg]", {
            let v = immersion(c.gz.downflooding_deg, c.gz.downflooding_status);
            match &c.gz.downflooding_opening {
                Some(o) => format!("{v} ({o})"),
                None => v,
            }
        }),
        kv(
            "angle of loll [deg]",
            match (c.gz.loll_status, c.gz.angle_of_loll_deg) {
                (LollStatus::Loll, Some(a)) => {
                    format!("{} (criteria measured from it)", f(Some(a), 2))
                }
                (s, _) => s.describe().to_string(),
            },
        ),
        kv(
            "trim at heel",
            (if c.gz.free_trim { "free" } else { "fixed" }).into(),
        ),
    ]
}

fn condition(c: &ConditionResult) -> CondView {
    let (result, class) = pass_word(c.pass);
    let phi2 = c
        .criteria
        .iter()
        .find(|cr| cr.kind == "weather")
        .and_then(|cr| cr.details.weather()?.phi2_deg);
    let mut particulars = particulars(c);
    let particulars_more = particulars.split_off(particulars.len().div_ceil(2));
    let criteria: Vec<CritRow> = c.criteria.iter().map(crit_row).collect();
    let gz_table = super::sections::gz_table::build(c);
    CondView {
        gz_table_wide: gz_table.transposed(),
        gz_table,
        weather_inputs: super::sections::weather_inputs::build(c),
        criteria_table: super::sections::criteria::criteria(&c.name, &criteria),
        name: c.name.clone(),
        anchor: anchor(&c.name),
        result,
        class,
        particulars,
        particulars_more,
        gz: gz::gz_chart(c).into(),
        criteria,
        weather: weather::weather_chart(c).map(Into::into),
        sim: c
            .weather_sim
            .as_ref()
            .map(|s| weather_sim_view(&c.name, s, phi2)),
        sim_line: match (&c.weather_sim, &c.weather_sim_status) {
            (Some(s), _) => summary_line(&s.findings),
            (None, StageStatus::Failed { reason }) => format!("? not simulated: {reason}"),
            (None, _) => "not simulated".into(),
        },
        sim_class: match (&c.weather_sim, &c.weather_sim_status) {
            (Some(s), _) => findings_class(&s.findings),
            (None, StageStatus::Failed { .. }) => "warn",
            (None, _) => "",
        },
        paramroll: c
            .paramroll
            .as_ref()
            .map(|p| super::sections::parametric_roll::build(&c.name, p)),
        pr_line: match (&c.paramroll, &c.paramroll_status) {
            (Some(p), _) => vulnerability_word(&p.verdict.overall).0.into(),
            (None, StageStatus::Failed { reason }) => format!("? not screened: {reason}"),
            (None, _) => "not screened".into(),
        },
        pr_class: match (&c.paramroll, &c.paramroll_status) {
            (Some(p), _) => vulnerability_word(&p.verdict.overall).1,
            (None, StageStatus::Failed { .. }) => "warn",
            (None, _) => "",
        },
    }
}

/// Short verdict word with symbol and a CSS class.
pub fn vulnerability_word(v: &Vulnerability) -> (&'static str, &'static str) {
    match v {
        Vulnerability::NotVulnerable => ("✓ not vulnerable", "pass"),
        Vulnerability::Vulnerable => ("✗ VULNERABLE", "fail"),
        Vulnerability::NotAssessed { .. } => ("? NOT ASSESSED", "warn"),
    }
}

/// The parametric-roll verdict over every screened condition, for the cover: the worst of
/// them (vulnerable, then not assessed, then not vulnerable) with the conditions it holds for.
fn paramroll_cover(a: &Assessment) -> (Option<String>, &'static str) {
    let screened: Vec<(&str, &Vulnerability)> = a
        .conditions
        .iter()
        .filter_map(|c| {
            c.paramroll
                .as_ref()
                .map(|p| (c.name.as_str(), &p.verdict.overall))
        })
        .collect();
    let failed = a
        .conditions
        .iter()
        .filter(|c| matches!(c.paramroll_status, StageStatus::Failed { .. }))
        .count();
    if screened.is_empty() && failed == 0 {
        return (None, "");
    }
    let names = |pred: fn(&Vulnerability) -> bool| -> Vec<&str> {
        screened
            .iter()
            .filter(|(_, v)| pred(v))
            .map(|(n, _)| *n)
            .collect()
    };
    let vulnerable = names(|v| matches!(v, Vulnerability::Vulnerable));
    let not_assessed = names(|v| matches!(v, Vulnerability::NotAssessed { .. }));
    let of = a.conditions.len();
    if !vulnerable.is_empty() {
        let (w, c) = vulnerability_word(&Vulnerability::Vulnerable);
        return (
            Some(format!(
                "{w} in {} of {of} conditions ({})",
                vulnerable.len(),
                vulnerable.join(", ")
            )),
            c,
        );
    }
    if !not_assessed.is_empty() || failed > 0 {
        let (w, _) = vulnerability_word(&Vulnerability::NotAssessed {
            reason: String::new(),
        });
        return (
            Some(format!(
                "{w} in {} of {of} conditions (see each condition's parametric-roll section)",
                not_assessed.len() + failed
            )),
            "warn",
        );
    }
    let (w, c) = vulnerability_word(&Vulnerability::NotVulnerable);
    (Some(format!("{w} in every condition")), c)
}

/// Text for a CSS string literal in `<style>` (shown with `|safe`): quotes, backslashes,
/// line breaks and `<` escaped as CSS escapes.
pub fn css_string(s: &str) -> String {
    let mut out = String::new();
    for c in s.chars() {
        match c {
            '"' | '\\' | '<' | '>' | '&' | '\n' | '\r' => {
                out.push_str(&format!("\\{:x} ", c as u32))
            }
            c => out.push(c),
        }
    }
    out
}

/// "document D, revision R" of the running head, blank parts shown as a line to fill in.
fn running_doc(id: &crate::ship::Identity) -> String {
    let blank = "________";
    format!(
        "document {} · revision {}",
        id.document_number.as_deref().unwrap_or(blank),
        id.revision.as_deref().unwrap_or(blank)
    )
}

/// A CSS-safe id.
pub fn anchor(s: &str) -> String {
    s.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() {
                c.to_ascii_lowercase()
            } else {
                '-'
            }
        })
        .collect()
}

fn kg_view(a: &Assessment) -> Option<KgView> {
    let k = a.kg_limits.as_ref()?;
    let current: Vec<(String, f64, f64)> = a
        .conditions
        .iter()
        .map(|c| (c.name.clone(), c.hydrostatics.draft_m, c.kg_fluid_m))
        .collect();
    Some(KgView {
        chart: kg::kg_chart(k, &current).into(),
        based_on: k.based_on_condition.clone(),
        method: k.method.into(),
        policy: policy_text(k.outside_range.as_ref()),
        rows: k
            .limits
            .iter()
            .map(|r| KgRowView {
                draft: f(Some(r.draft_m), 3),
                displacement: f(Some(r.displacement_t), 1),
                kg_max: match r.status {
                    LimitStatus::NoPassingKg => "none passes".into(),
                    _ => f(r.kg_max_m, 3),
                },
                kg_min: match (r.kg_min_m, &r.governing_below) {
                    (Some(x), g) => format!(
                        "{} ({} fails below)",
                        f(Some(x), 3),
                        g.as_deref().unwrap_or("—")
                    ),
                    (None, _) => "KB".into(),
                },
                gm: f(r.gm_at_limit_m, 3),
                governing: r.governing.clone().unwrap_or_else(|| "—".into()),
                note: r.note.clone().unwrap_or_default(),
            })
            .collect(),
    })
}

/// The dynamic findings of every simulated condition, for the cover.
fn dynamic_cover(a: &Assessment) -> (Option<String>, &'static str, Vec<CoverFinding>) {
    let sims: Vec<_> = a
        .conditions
        .iter()
        .filter_map(|c| c.weather_sim.as_ref().map(|s| (c.name.as_str(), s)))
        .collect();
    if sims.is_empty() {
        return (None, "", vec![]);
    }
    let all: Vec<DynamicFinding> = sims
        .iter()
        .flat_map(|(_, s)| s.findings.iter().cloned())
        .collect();
    let rows = sims
        .iter()
        .flat_map(|(name, s)| {
            finding_rows(&s.findings)
                .into_iter()
                .map(move |row| CoverFinding {
                    condition: name.to_string(),
                    row,
                })
        })
        .collect();
    (Some(summary_line(&all)), findings_class(&all), rows)
}

/// The view with the ship-level tables `st` (see [`super::ShipTablesArg`]).
pub fn build_with(a: &Assessment, x: &Extras, st: super::ShipTablesArg) -> ReportView {
    let (result, class) = pass_word(a.pass);
    let (dynamic_result, dynamic_class, dynamic_findings) = dynamic_cover(a);
    let (paramroll_result, paramroll_class) = paramroll_cover(a);
    let s = &a.ship;
    let mut v = ReportView {
        booklet: super::sections::booklet(a, st),
        contents: vec![],
        title: format!("Intact stability — {}", s.name),
        running_head: css_string(&format!("Intact stability — {}", s.name)),
        running_doc: css_string(&running_doc(&s.identity)),
        identity: s.identity.fields()[..7]
            .iter()
            .map(|(k, v)| kv(k, v.unwrap_or_default().to_string()))
            .collect(),
        signatures: s.identity.fields()[7..]
            .iter()
            .map(|(k, v)| kv(k, v.unwrap_or_default().to_string()))
            .collect(),
        assumed: s.assumed.clone(),
        ship: vec![
            kv("ship", s.name.clone()),
            kv("ship file", s.file.clone()),
            kv(
                "Lpp × B × D [m]",
                format!(
                    "{} × {} × {}",
                    f(Some(s.lpp_m), 2),
                    f(Some(s.breadth_m), 2),
                    f(Some(s.depth_m), 2)
                ),
            ),
            kv("hull mesh [triangles]", s.triangles.to_string()),
            kv("bilge keels [m²]", f(Some(s.bilge_keel_area_m2), 2)),
            kv(
                "conditions",
                a.conditions
                    .iter()
                    .map(|c| c.name.as_str())
                    .collect::<Vec<_>>()
                    .join(", "),
            ),
        ],
        rule_name: a.rule_set.name.clone(),
        instrument: a.rule_set.instrument.clone(),
        paragraphs: a.rule_set.paragraphs.clone(),
        tool: format!("{} {}", a.tool.name, a.tool.version),
        date: x.date.clone(),
        schema_version: a.schema_version,
        result,
        class,
        policy: policy_text(a.outside_range.as_ref()),
        dynamic_result,
        dynamic_class,
        dynamic_findings,
        paramroll_result,
        paramroll_class,
        inputs: a
            .inputs
            .iter()
            .map(|i| InputRow {
                role: i.role.into(),
                path: i.path.clone(),
                sha256: i
                    .sha256
                    .clone()
                    .unwrap_or_else(|| "(file could not be read)".into()),
            })
            .collect(),
        conditions: a.conditions.iter().map(condition).collect(),
        kg: kg_view(a),
        warnings: super::warnings::collect(a, x),
    };
    v.contents = super::sections::contents(&v);
    v
}
