//! The parametric-roll section (MSC.1/Circ.1627, parametric rolling Level 1 and 2) as designed
//! tables: the verdict first, then Level 1 per method, C1 per wave case, C2 per speed case
//! with the weighted totals, the time-domain check, the charts. Never a key–value dump: the
//! full data stays in the JSON. Read from the typed stage results of [`ParamRollSummary`].

use crate::paramroll::level1::{CrestGm, Level1Method, Level1Result};
use crate::paramroll::level2::C1Case;
use crate::paramroll::summary::{
    C2CaseSummary, Level1Summary, Level2Checks, Level2Summary, ParamRollSummary, TimeDomainSummary,
};
use crate::paramroll::verdict::{CheckVerdict, DecidedBy, Vulnerability};
use crate::report::charts::paramroll as pr;
use crate::report::dynamic_view::sig4;
use crate::report::view::{anchor, f, vulnerability_word, ChartView};

pub use crate::report::table::{Row, Table};

/// One line of the verdict table.
pub struct VerdictLine {
    pub what: String,
    pub value: String,
    pub required: String,
    pub result: String,
    pub class: &'static str,
}

/// The whole section.
pub struct ParamRollSection {
    pub id: String,
    pub verdict: String,
    pub verdict_class: &'static str,
    pub decided_by: String,
    pub lines: Vec<VerdictLine>,
    pub damping: String,
    pub damping_assumed: bool,
    pub level1: Table,
    pub level1_note: String,
    /// How GM and the GZ curves treat the slack tanks' liquid.
    pub free_surface: String,
    pub c1: Option<Table>,
    pub c2: Option<Table>,
    /// Per C2 case with contributions: its sea states that matter.
    pub c2_sea_states: Vec<Table>,
    pub level2_note: String,
    pub time_domain: Option<Table>,
    pub charts: Vec<ChartView>,
    pub unconfirmed: Vec<String>,
}

fn word(v: &Vulnerability) -> (String, &'static str) {
    let (w, c) = vulnerability_word(v);
    let w = match v {
        Vulnerability::NotAssessed { reason } => format!("{w} ({reason})"),
        _ => w.to_string(),
    };
    (w, c)
}

fn gm_range(c: &[CrestGm]) -> (Option<f64>, Option<f64>) {
    let min = c.iter().map(|x| x.gm_m).reduce(f64::min);
    let max = c.iter().map(|x| x.gm_m).reduce(f64::max);
    (min, max)
}

fn check_line(c: &CheckVerdict) -> VerdictLine {
    let (result, class) = word(&c.verdict);
    VerdictLine {
        what: format!("Level 2, check {}", c.check),
        value: c.value.map_or("—".into(), sig4),
        required: format!("≤ {} ({})", f(Some(c.threshold), 4), c.threshold_name),
        result,
        class,
    }
}

fn method_name(m: Level1Method) -> &'static str {
    match m {
        Level1Method::WaterplaneInertia => "(a) waterplane inertia",
        Level1Method::DirectWave => "(b) direct wave",
    }
}

fn method_row(m: &Level1Result, governing: bool) -> Row {
    let (lo, hi) = gm_range(&m.crest_gm);
    let (lambda, height) = match (m.wave_length_m, m.wave_height_m, m.d_h_m, m.d_l_m) {
        (Some(l), Some(h), _, _) => (f(Some(l), 1), f(Some(h), 3)),
        (_, _, Some(dh), Some(dl)) => ("L".into(), f(Some(dh - dl), 3)),
        _ => ("—".into(), "—".into()),
    };
    let (w, class) = word(&Vulnerability::from_vulnerable(m.vulnerable));
    Row {
        cells: vec![
            format!(
                "{}{}",
                method_name(m.method),
                if governing { " — governs" } else { "" }
            ),
            lambda,
            height,
            f(lo, 3),
            f(hi, 3),
            f(Some(m.delta_gm_m), 3),
            f(Some(m.gm_m), 3),
            format!(
                "{} {} {}",
                f(Some(m.ratio), 3),
                if m.vulnerable { "≥" } else { "<" },
                f(Some(m.r_pr.value), 3)
            ),
            w,
        ],
        class,
    }
}

fn level1_table(id: &str, l1: &Level1Summary) -> (Table, String) {
    let mut t = Table {
        id: format!("{id}-level1"),
        caption: "Level 1 (MSC.1/Circ.1627): ΔGM/GM against R_PR in the Level 1 wave (λ = L)"
            .into(),
        head: [
            "method",
            "λ [m]",
            "H [m]",
            "GM_min [m]",
            "GM_max [m]",
            "ΔGM [m]",
            "GM [m]",
            "ΔGM/GM vs R_PR",
            "verdict",
        ]
        .map(String::from)
        .to_vec(),
        ..Default::default()
    };
    let a_governs = l1.method == Level1Method::WaterplaneInertia;
    if let Some(a) = &l1.waterplane_inertia {
        t.rows.push(method_row(a, a_governs));
    }
    t.rows.push(method_row(&l1.direct_wave, !a_governs));
    let mut note = format!(
        "Method (a) precondition (V_D − V)/(A_W (D − d)) = {} (required ≥ {}): {}. For method (a) H is d_H − d_L and GM_min/GM_max are not computed (ΔGM from the waterplane inertias); for (b) they are the extremes over the crest positions.",
        f(Some(l1.precondition.value), 3),
        f(Some(l1.precondition.required), 3),
        if l1.precondition.met { "met" } else { "not met, method (b) governs" }
    );
    if let Some(e) = &l1.waterplane_inertia_error {
        note.push_str(&format!(" Method (a) could not be evaluated: {e}."));
    }
    (t, note)
}

fn c1_table(id: &str, l2: &Level2Checks) -> Option<Table> {
    if l2.c1_cases.is_empty() {
        return None;
    }
    let rows = l2
        .c1_cases
        .iter()
        .map(|c| {
            let c: &C1Case = c;
            let (lo, hi) = gm_range(&c.crest_gm);
            let why = match (c.small_variation, c.resonance_out_of_reach) {
                (true, true) => " (a, b)",
                (true, false) => " (a)",
                (false, true) => " (b)",
                (false, false) => "",
            };
            Row {
                cells: vec![
                    f(Some(c.tz_s), 1),
                    sig4(c.weight),
                    format!(
                        "{}{}",
                        f(Some(c.wave_length_m), 1),
                        if c.recalled_unverified { " *" } else { "" }
                    ),
                    f(Some(c.wave_height_m), 2),
                    f(lo, 3),
                    f(hi, 3),
                    f(Some(c.gm_mean_m), 3),
                    match c.ratio {
                        Some(r) => f(Some(r), 3),
                        None => "GM_mean ≤ 0".into(),
                    },
                    f(
                        c.v_pr_m_s.map(|v| v / crate::paramroll::screen::KNOT_M_S),
                        1,
                    ),
                    format!("{}{why}", c.c),
                ],
                class: if c.c > 0.0 { "fail" } else { "pass" },
            }
        })
        .collect();
    let total: f64 = l2.c1_cases.iter().map(|c| c.weight * c.c).sum();
    let n_fail = l2.c1_cases.iter().filter(|c| c.c > 0.0).count();
    Some(Table {
        id: format!("{id}-c1"),
        caption: format!(
            "Level 2 check C1 per wave case (MSC.1/Circ.1627 Level 2): Cᵢ = 0 when (a) ΔGM/GM_mean < R_PR = {} or (b) V_PR > Vs = {} kn",
            f(Some(l2.r_pr), 3),
            f(Some(l2.service_speed_kn), 1)
        ),
        head: [
            "Tz [s]",
            "weight Wᵢ",
            "λ [m]",
            "H [m]",
            "GM_min [m]",
            "GM_max [m]",
            "GM_mean [m]",
            "ΔGM/GM_mean",
            "V_PR [kn]",
            "Cᵢ",
        ]
        .map(String::from)
        .to_vec(),
        rows,
        total: format!(
            "C1 = Σ Wᵢ·Cᵢ = {} ({n_fail} of {} cases with Cᵢ = 1)",
            sig4(total),
            l2.c1_cases.len()
        ),
        class: "compact",
        ..Default::default()
    })
}

fn c2_table(id: &str, l2: &Level2Checks) -> Option<Table> {
    if l2.c2_cases.is_empty() {
        return None;
    }
    let rows = l2
        .c2_cases
        .iter()
        .map(|c| Row {
            cells: vec![
                c.heading.name().to_string(),
                f(Some(c.speed_factor), 3),
                f(Some(c.speed_kn), 1),
                f(Some(c.froude_number), 3),
                match c.exceeding_sea_states {
                    0 => "none: no sea state exceeds".into(),
                    n => n.to_string(),
                },
                sig4(c.c2),
            ],
            class: "",
        })
        .collect();
    let mean = l2.c2_cases.iter().map(|c| c.c2).sum::<f64>() / l2.c2_cases.len() as f64;
    Some(Table {
        id: format!("{id}-c2"),
        caption: "Level 2 check C2 per speed and heading case (MSC.1/Circ.1627 Level 2): C2ᵢ = Σ over the sea states of W·C, C = 1 where the averaged roll exceeds the 25° limit; the sea states that count follow, all of them in the JSON".into(),
        head: [
            "heading",
            "speed factor",
            "speed [kn]",
            "Fn",
            "sea states exceeding",
            "C2ᵢ",
        ]
        .map(String::from)
        .to_vec(),
        rows,
        total: format!(
            "C2 = mean of the {} cases = {}",
            l2.c2_cases.len(),
            sig4(mean)
        ),
        class: "compact",
        ..Default::default()
    })
}

/// Sea-state rows printed per C2 case; the rest are summed in the total line.
pub const C2_SEA_STATE_ROWS: usize = 8;

fn case_name(c: &C2CaseSummary) -> String {
    format!(
        "{}, speed factor {} ({} kn)",
        c.heading.name(),
        f(Some(c.speed_factor), 3),
        f(Some(c.speed_kn), 1)
    )
}

/// The sea states of one C2 case with W·C > 0 (at most [`C2_SEA_STATE_ROWS`], largest
/// first), their share of the case's C2ᵢ and the weighted total; `None` when none counts.
fn c2_sea_state_table(id: &str, k: usize, c: &C2CaseSummary) -> Option<Table> {
    if c.sea_states.is_empty() {
        return None;
    }
    // the case's C2ᵢ, which its kept Wᵢ·Cᵢ sum to
    let total = c.c2;
    let share = |x: f64| format!("{} %", f(Some(100.0 * x / total), 1));
    let rows = c
        .sea_states
        .iter()
        .take(C2_SEA_STATE_ROWS)
        .map(|s| Row {
            cells: vec![
                f(Some(s.hs_m), 1),
                f(Some(s.tz_s), 1),
                s.max_roll_deg.map_or("unbounded".into(), |a| f(Some(a), 1)),
                sig4(s.weight),
                f(Some(s.c), 0),
                sig4(s.weighted_c),
                share(s.weighted_c),
            ],
            class: "",
        })
        .collect();
    let rest = &c.sea_states[c.sea_states.len().min(C2_SEA_STATE_ROWS)..];
    let more = if rest.is_empty() {
        String::new()
    } else {
        let x: f64 = rest.iter().map(|s| s.weighted_c).sum();
        format!(
            "… and {} more, together {} ({}) of the total; ",
            rest.len(),
            sig4(x),
            share(x)
        )
    };
    Some(Table {
        id: format!("{id}-c2-case{k}"),
        caption: format!(
            "C2 sea states that count, {}: W·C > 0, largest first",
            case_name(c)
        ),
        head: [
            "Hs [m]",
            "Tz [s]",
            "max roll [deg]",
            "Wᵢ",
            "Cᵢ",
            "Wᵢ·Cᵢ",
            "share",
        ]
        .map(String::from)
        .to_vec(),
        rows,
        total: format!(
            "{more}C2ᵢ = Σ Wᵢ·Cᵢ = {} over {} sea states",
            sig4(total),
            c.sea_states.len()
        ),
        class: "compact",
        ..Default::default()
    })
}

fn time_domain_table(id: &str, td: &TimeDomainSummary) -> (Option<Table>, String) {
    let w = match (&td.worst, td.evaluated) {
        (Some(w), true) => w,
        _ => {
            let why = td.reason.as_deref().unwrap_or("not run");
            return (None, format!("Time-domain check not evaluated: {why}."));
        }
    };
    let onset = match w.onset_periods {
        Some(p) => f(Some(p), 1),
        None => "no onset".into(),
    };
    let t = Table {
        id: format!("{id}-time-domain"),
        caption: "Time-domain check: the run with the largest roll of the onset map".into(),
        head: [
            "heading",
            "speed [kn]",
            "λ [m]",
            "H [m]",
            "roll amplitude [deg]",
            "onset after [encounter periods]",
            "T_φ [s]",
        ]
        .map(String::from)
        .to_vec(),
        rows: vec![Row {
            cells: vec![
                w.heading.replace('_', " "),
                f(Some(w.speed_kn), 1),
                f(Some(w.wave_length_m), 1),
                f(Some(w.wave_height_m), 2),
                f(Some(w.roll_amplitude_deg), 1),
                onset,
                f(Some(w.roll_period_s), 2),
            ],
            class: "",
        }],
        ..Default::default()
    };
    (Some(t), String::new())
}

/// The Level 2 checks when Level 2 was evaluated.
fn level2_checks(l2: &Level2Summary) -> Option<&Level2Checks> {
    l2.checks.as_ref().filter(|_| l2.evaluated)
}

/// The section of condition `cond`.
pub fn build(cond: &str, p: &ParamRollSummary) -> ParamRollSection {
    let id = format!("parametric-roll-{}", anchor(cond));
    let v = &p.verdict;
    let (verdict, verdict_class) = word(&v.overall);
    let (l1w, l1c) = word(&v.level1);
    let (l2w, l2c) = word(&v.level2.verdict);
    let l1 = &p.level1;
    let l2: Option<&Level2Checks> = level2_checks(&p.level2);
    let (level1, level1_note) = level1_table(&id, l1);
    let l1_value = Some({
        let g = match (&l1.waterplane_inertia, l1.method) {
            (Some(a), Level1Method::WaterplaneInertia) => a,
            _ => &l1.direct_wave,
        };
        (g.ratio, g.r_pr.value)
    });
    let lines = vec![
        VerdictLine {
            what: "Level 1, ΔGM/GM".into(),
            value: f(l1_value.map(|x| x.0), 3),
            required: match l1_value {
                Some((_, r)) => format!("< {} (R_PR)", f(Some(r), 3)),
                None => "—".into(),
            },
            result: l1w,
            class: l1c,
        },
        check_line(&v.level2.c1),
        check_line(&v.level2.c2),
        VerdictLine {
            what: "Level 2 (C1 or C2 not vulnerable)".into(),
            value: String::new(),
            required: String::new(),
            result: l2w,
            class: l2c,
        },
    ];
    let level2_note = match l2 {
        None => format!(
            "Level 2 not shown: {}.",
            p.level2.reason.as_deref().unwrap_or("not evaluated")
        ),
        Some(l) => {
            let mut s = format!(
                "Service speed Vs = {} kn, roll period T_φ = {} s. Cases marked * carry recalled, unverified λ/H values.",
                f(Some(l.service_speed_kn), 1),
                f(Some(l.roll_period_s), 2)
            );
            if let Some(r) = &l.c2_reason {
                s.push_str(&format!(" C2 not computed: {r}."));
            }
            s
        }
    };
    let (time_domain, td_note) = time_domain_table(&id, &p.time_domain);
    let chart_id = |k: &str| format!("{k}-{}", anchor(cond));
    let mut charts: Vec<ChartView> = vec![];
    if !p.gm_vs_crest.is_empty() {
        charts.push(pr::gm_crest_chart(&chart_id("gm-crest"), &p.gm_vs_crest).into());
    }
    if !p.ince_strutt.boundary.is_empty() || !p.ince_strutt.operating_points.is_empty() {
        charts.push(pr::ince_strutt_chart(&chart_id("ince-strutt"), &p.ince_strutt).into());
    }
    if !p.onset_map.is_empty() {
        charts.push(pr::onset_chart(&chart_id("onset"), &p.onset_map).into());
    }
    if !p.roll_history.time_s.is_empty() {
        charts.push(
            pr::roll_history_chart(
                &chart_id("param-roll"),
                "Parametric roll time history",
                &p.roll_history,
            )
            .into(),
        );
    }
    ParamRollSection {
        verdict,
        verdict_class,
        decided_by: match v.decided_by {
            DecidedBy::Level1 => "decided by Level 1".into(),
            DecidedBy::Level2 => "decided by Level 2".into(),
        },
        lines,
        damping: v.damping.text.clone(),
        damping_assumed: v.damping.assumed,
        level1,
        level1_note,
        free_surface: p.free_surface.text.clone(),
        c1: l2.and_then(|l| c1_table(&id, l)),
        c2: l2.and_then(|l| c2_table(&id, l)),
        c2_sea_states: l2.map_or(vec![], |l| {
            l.c2_cases
                .iter()
                .enumerate()
                .filter_map(|(k, c)| c2_sea_state_table(&id, k, c))
                .collect()
        }),
        id,
        level2_note: if td_note.is_empty() {
            level2_note
        } else {
            format!("{level2_note} {td_note}")
        },
        time_domain,
        charts,
        unconfirmed: p.unconfirmed.clone(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::waves::Heading;
    use crate::paramroll::summary::C2SeaStateContribution;

    /// Sea states of weights 10, 9, …, 1 (× 1/64, exact in binary): C2ᵢ = 55/64; the 8
    /// largest are printed with their share, the last two (2 + 1 = 3/64) are summed.
    fn case(n: usize) -> C2CaseSummary {
        let sea_states: Vec<C2SeaStateContribution> = (0..n)
            .map(|i| {
                let w = (n - i) as f64 / 64.0;
                C2SeaStateContribution {
                    hs_m: 10.5 + i as f64,
                    tz_s: 9.5,
                    weight: w,
                    max_roll_deg: if i == 0 { None } else { Some(30.0) },
                    c: 1.0,
                    weighted_c: w,
                }
            })
            .collect();
        C2CaseSummary {
            heading: Heading::Head,
            speed_factor: 0.5,
            speed_kn: 10.0,
            froude_number: 0.1,
            omega_e: 1.0,
            alpha_per_s: 0.01,
            gamma_s: 0.0,
            c2: sea_states.iter().map(|s| s.weighted_c).sum(),
            exceeding_sea_states: n,
            sea_states,
        }
    }

    #[test]
    fn c2_sea_states_print_the_largest_and_sum_the_rest() {
        let t = c2_sea_state_table("pr", 0, &case(10)).unwrap();
        assert_eq!(t.rows.len(), C2_SEA_STATE_ROWS);
        assert_eq!(t.rows[0].cells[0], "10.5");
        assert_eq!(t.rows[0].cells[2], "unbounded");
        // 10/55 = 18.18 %
        assert_eq!(t.rows[0].cells[6], "18.2 %");
        // 3/55 = 5.45 %, C2ᵢ = 55/64 = 0.859375
        assert!(
            t.total
                .starts_with("… and 2 more, together 0.04688 (5.5 %) of the total; "),
            "{}",
            t.total
        );
        assert!(
            t.total.ends_with("= 0.8594 over 10 sea states"),
            "{}",
            t.total
        );
        let t = c2_sea_state_table("pr", 1, &case(3)).unwrap();
        assert_eq!(t.rows.len(), 3);
        assert!(t.total.starts_with("C2ᵢ = Σ"), "{}", t.total);
        assert!(c2_sea_state_table("pr", 2, &case(0)).is_none());
    }
}
