//! The report's view model: every number rounded to a string here, the charts drawn here;
//! the template only lays them out. The JSON keeps full precision.

use super::charts::{gz, kg, weather};
use super::dynamic_view::{paramroll_view, weather_sim_view, ParamView, SimView};
use super::Extras;
use crate::assessment::{Assessment, ConditionResult};
use crate::hydrostatics::curve::{ImmersionStatus, LollStatus, MaxGzStatus, VanishingStatus};
use crate::rules::{CriterionResult, Verdict};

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
    pub weather_rows: Vec<Kv>,
    pub sim: Option<SimView>,
    pub paramroll: Option<ParamView>,
}

pub struct KgRowView {
    pub draft: String,
    pub displacement: String,
    pub kg_max: String,
    pub gm: String,
    pub governing: String,
    pub note: String,
}

pub struct KgView {
    pub chart: ChartView,
    pub based_on: String,
    pub method: String,
    pub rows: Vec<KgRowView>,
}

pub struct InputRow {
    pub role: String,
    pub path: String,
    pub sha256: String,
}

pub struct ReportView {
    pub title: String,
    pub ship: Vec<Kv>,
    pub rule_name: String,
    pub instrument: String,
    pub paragraphs: Vec<String>,
    pub tool: String,
    pub date: String,
    pub schema_version: u32,
    pub result: &'static str,
    pub class: &'static str,
    pub inputs: Vec<InputRow>,
    pub conditions: Vec<CondView>,
    pub kg: Option<KgView>,
    pub warnings: Vec<String>,
}

/// `v` with `digits` decimals, or a dash.
pub fn f(v: Option<f64>, digits: usize) -> String {
    match v {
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

/// Result word with symbol (readable in black and white) and a CSS class.
pub fn verdict(v: &Verdict) -> (&'static str, &'static str) {
    match v {
        Verdict::Pass => ("✓ PASS", "pass"),
        Verdict::Fail { .. } => ("✗ FAIL", "fail"),
        Verdict::NeedsAlternativeAssessment { .. } => ("? ALTERNATIVE ASSESSMENT", "warn"),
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
    CritRow {
        id: c.id.clone(),
        title: c.title.clone(),
        reference: c.reference.clone(),
        value: f(c.value, 4),
        required: f(c.required, 4),
        margin: f(c.margin, 4),
        unit: c.unit.into(),
        result,
        class,
        reason,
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
            with_status(
                c.gz.deck_edge_immersion_deg,
                c.gz.deck_edge_immersion_status == ImmersionStatus::Found,
                c.gz.deck_edge_immersion_status.describe(),
            ),
        ),
        kv("down-flooding [deg]", {
            let v = with_status(
                c.gz.downflooding_deg,
                c.gz.downflooding_status == ImmersionStatus::Found,
                c.gz.downflooding_status.describe(),
            );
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

fn weather_rows(c: &ConditionResult) -> Vec<Kv> {
    let Some(cr) = c.criteria.iter().find(|cr| cr.kind == "weather") else {
        return vec![];
    };
    let d = &cr.details;
    let n = |k: &str| d.get(k).and_then(serde_json::Value::as_f64);
    vec![
        kv(
            "lw1 / lw2 [m]",
            format!("{} / {}", f(n("lw1_m"), 4), f(n("lw2_m"), 4)),
        ),
        kv("φ0 (steady heel) [deg]", f(n("phi0_deg"), 2)),
        kv("φ1 (roll amplitude) [deg]", f(n("phi1_deg"), 2)),
        kv("φ0 − φ1 (roll-back) [deg]", f(n("phi_rollback_deg"), 2)),
        kv("φ2 [deg]", f(n("phi2_deg"), 2)),
        kv(
            "area a / b [m·rad]",
            format!("{} / {}", f(n("area_a_mrad"), 4), f(n("area_b_mrad"), 4)),
        ),
        kv("roll period T [s]", f(n("roll_period_s"), 2)),
    ]
}

fn condition(c: &ConditionResult) -> CondView {
    let (result, class) = pass_word(c.pass);
    let phi2 = c
        .criteria
        .iter()
        .find(|cr| cr.kind == "weather")
        .and_then(|cr| cr.details.get("phi2_deg")?.as_f64());
    let mut particulars = particulars(c);
    let particulars_more = particulars.split_off(particulars.len().div_ceil(2));
    CondView {
        name: c.name.clone(),
        anchor: anchor(&c.name),
        result,
        class,
        particulars,
        particulars_more,
        gz: gz::gz_chart(c).into(),
        criteria: c.criteria.iter().map(crit_row).collect(),
        weather: weather::weather_chart(c).map(Into::into),
        weather_rows: weather_rows(c),
        sim: c
            .weather_sim
            .as_ref()
            .map(|s| weather_sim_view(&c.name, s, phi2)),
        paramroll: c.paramroll.as_ref().map(|p| paramroll_view(&c.name, p)),
    }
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

fn kg_view(a: &Assessment, x: &Extras) -> Option<KgView> {
    let k = x.kg_limits.as_ref()?;
    let current: Vec<(String, f64, f64)> = a
        .conditions
        .iter()
        .map(|c| (c.name.clone(), c.hydrostatics.draft_m, c.kg_fluid_m))
        .collect();
    Some(KgView {
        chart: kg::kg_chart(k, &current).into(),
        based_on: k.based_on_condition.clone(),
        method: k.method.into(),
        rows: k
            .limits
            .iter()
            .map(|r| KgRowView {
                draft: f(Some(r.draft_m), 3),
                displacement: f(Some(r.displacement_t), 1),
                kg_max: f(r.kg_max_m, 3),
                gm: f(r.gm_at_limit_m, 3),
                governing: r.governing.clone().unwrap_or_else(|| "—".into()),
                note: r.note.clone().unwrap_or_default(),
            })
            .collect(),
    })
}

pub fn build(a: &Assessment, x: &Extras) -> ReportView {
    let (result, class) = pass_word(a.pass);
    let s = &a.ship;
    ReportView {
        title: format!("Intact stability — {}", s.name),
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
        kg: kg_view(a, x),
        warnings: super::warnings::collect(a, x),
    }
}
