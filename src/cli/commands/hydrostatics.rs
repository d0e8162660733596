//! `intact hydrostatics`: particulars of a condition, a draft, or a table over drafts.

use crate::cli::config::HydroMode;
use crate::cli::json::{json_text, listed};
use crate::cli::Outcome;
use intact::assessment::inputs::ship_input_files;
use intact::hydrostatics::condition::{condition_upright, hull_model, resolve};
use intact::hydrostatics::table::hydrostatic_table;
use intact::hydrostatics::tanks::{load_ship, parts_table, tank_models, LoadingTable};
use intact::hydrostatics::upright::Hydrostatics;
use serde::Serialize;
use std::fmt::Write;
use std::path::Path;

/// The JSON record, with exactly the documented keys.
#[derive(Serialize, schemars::JsonSchema)]
pub(crate) struct HydroJson {
    draft_m: f64,
    trim_m: f64,
    displacement_t: f64,
    volume_m3: f64,
    lcb_m: f64,
    tcb_m: f64,
    kb_m: f64,
    waterplane_area_m2: f64,
    lcf_m: f64,
    bmt_m: f64,
    bml_m: f64,
    kmt_m: f64,
    gmt_m: Option<f64>,
    wetted_surface_m2: f64,
    cb: f64,
    cw: f64,
    cm: f64,
    lwl_m: f64,
    bwl_m: f64,
    tpc_t_per_cm: f64,
    mct_tm_per_cm: f64,
    /// The loading table of a condition built from parts.
    #[serde(skip_serializing_if = "Option::is_none")]
    loading: Option<LoadingTable>,
}

impl From<&Hydrostatics> for HydroJson {
    fn from(h: &Hydrostatics) -> Self {
        Self {
            draft_m: h.draft_m,
            trim_m: h.trim_m,
            displacement_t: h.displacement_t,
            volume_m3: h.volume_m3,
            lcb_m: h.lcb_m,
            tcb_m: h.tcb_m,
            kb_m: h.kb_m,
            waterplane_area_m2: h.waterplane_area_m2,
            lcf_m: h.lcf_m,
            bmt_m: h.bmt_m,
            bml_m: h.bml_m,
            kmt_m: h.kmt_m,
            gmt_m: h.gmt_m,
            wetted_surface_m2: h.wetted_surface_m2,
            cb: h.cb,
            cw: h.cw,
            cm: h.cm,
            lwl_m: h.lwl_m,
            bwl_m: h.bwl_m,
            tpc_t_per_cm: h.tpc_t_per_cm,
            mct_tm_per_cm: h.mct_tm_per_cm,
            loading: None,
        }
    }
}

pub fn run(ship_path: &Path, mode: &HydroMode, json: bool) -> anyhow::Result<Outcome> {
    let ship = load_ship(ship_path)?;
    let hull = hull_model(&ship);
    let mut warnings = ship.warnings.clone();
    let mut loading = None;
    let (rows, title) = match mode {
        HydroMode::Condition(name) => {
            let cond = ship.condition(name)?;
            if let Some(parts) = ship.loading.condition(name) {
                loading = Some(parts_table(&ship, &tank_models(&ship), parts)?);
            }
            let rc = resolve(&ship, &hull, cond)?;
            let (h, w) = condition_upright(&hull, cond, &rc)?;
            warnings.extend(w);
            (
                vec![h],
                format!("condition {:?}, free-trim upright equilibrium", cond.name),
            )
        }
        HydroMode::Draft {
            draft_m,
            trim_m,
            density_t_m3,
        } => (
            hydrostatic_table(&hull, &[*draft_m], *trim_m, *density_t_m3, None)?,
            format!("draft {draft_m} m, trim {trim_m} m, water {density_t_m3} t/m³"),
        ),
        HydroMode::Table {
            drafts_m,
            trim_m,
            density_t_m3,
        } => (
            hydrostatic_table(&hull, drafts_m, *trim_m, *density_t_m3, None)?,
            format!("table, trim {trim_m} m, water {density_t_m3} t/m³"),
        ),
    };
    let stdout = if json {
        let recs: Vec<HydroJson> = rows.iter().map(HydroJson::from).collect();
        let inputs = ship_input_files(&ship);
        if let (HydroMode::Table { .. }, _) = (mode, ()) {
            json_text("hydrostatics", &inputs, &warnings, &listed("rows", &recs))?
        } else {
            let mut one = HydroJson::from(&rows[0]);
            one.loading = loading;
            json_text("hydrostatics", &inputs, &warnings, &one)?
        }
    } else if rows.len() == 1 {
        let mut s = single(&ship.name, &title, &rows[0]);
        if let Some(t) = &loading {
            s.push_str(&loading_text(t));
        }
        s
    } else {
        table(&ship.name, &title, &rows)
    };
    Ok(Outcome::success(stdout + "\n", warnings))
}

fn single(ship: &str, title: &str, h: &Hydrostatics) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "{ship} — hydrostatics, {title}");
    let gm = h
        .gmt_m
        .map(|g| format!("{g:.4} m"))
        .unwrap_or_else(|| "— (no KG)".into());
    let lines: [(&str, String); 21] = [
        ("draft at Lpp/2", format!("{:.4} m", h.draft_m)),
        ("trim (T_fwd − T_aft)", format!("{:.4} m", h.trim_m)),
        ("displacement", format!("{:.2} t", h.displacement_t)),
        ("volume", format!("{:.3} m³", h.volume_m3)),
        ("LCB from AP", format!("{:.4} m", h.lcb_m)),
        ("TCB (+ port)", format!("{:.4} m", h.tcb_m)),
        ("KB", format!("{:.4} m", h.kb_m)),
        ("waterplane area", format!("{:.3} m²", h.waterplane_area_m2)),
        ("LCF from AP", format!("{:.4} m", h.lcf_m)),
        ("BMt", format!("{:.4} m", h.bmt_m)),
        ("BMl", format!("{:.3} m", h.bml_m)),
        ("KMt", format!("{:.4} m", h.kmt_m)),
        ("GMt (fluid)", gm),
        ("wetted surface", format!("{:.2} m²", h.wetted_surface_m2)),
        (
            "Cb / Cw / Cm",
            format!("{:.4} / {:.4} / {:.4}", h.cb, h.cw, h.cm),
        ),
        ("Lwl", format!("{:.3} m", h.lwl_m)),
        ("Bwl", format!("{:.3} m", h.bwl_m)),
        ("TPC", format!("{:.3} t/cm", h.tpc_t_per_cm)),
        ("MCT 1 cm", format!("{:.2} t·m/cm", h.mct_tm_per_cm)),
        ("MCT basis", h.mct_basis.to_string()),
        (
            "drafts aft / fwd",
            format!("{:.4} / {:.4} m", h.draft_aft_m, h.draft_fwd_m),
        ),
    ];
    for (k, v) in lines {
        let _ = writeln!(s, "  {k:<22} {v}");
    }
    s
}

fn table(ship: &str, title: &str, rows: &[Hydrostatics]) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "{ship} — hydrostatic {title}");
    let _ = writeln!(
        s,
        "{:>8} {:>11} {:>10} {:>9} {:>8} {:>9} {:>9} {:>9} {:>8} {:>9} {:>7} {:>7} {:>8} {:>9}",
        "T [m]",
        "Δ [t]",
        "∇ [m³]",
        "LCB [m]",
        "KB [m]",
        "Aw [m²]",
        "LCF [m]",
        "BMt [m]",
        "KMt [m]",
        "BMl [m]",
        "Cb",
        "Cw",
        "TPC",
        "MCT"
    );
    for h in rows {
        let _ = writeln!(
            s,
            "{:>8.3} {:>11.1} {:>10.1} {:>9.3} {:>8.3} {:>9.1} {:>9.3} {:>9.3} {:>8.3} {:>9.2} {:>7.4} {:>7.4} {:>8.2} {:>9.1}",
            h.draft_m, h.displacement_t, h.volume_m3, h.lcb_m, h.kb_m, h.waterplane_area_m2, h.lcf_m, h.bmt_m, h.kmt_m, h.bml_m, h.cb, h.cw,
            h.tpc_t_per_cm, h.mct_tm_per_cm
        );
    }
    s
}

/// The loading table: every weight with its centre of gravity and free-surface moment, and
/// the sums (IS Code 2008 Part B 3.3 for KG fluid).
fn loading_text(t: &LoadingTable) -> String {
    let mut s = String::new();
    let mode = match t.free_surface {
        intact::ship::FreeSurfaceMode::Fsm => "fsm (ΣFSM/Δ added to KG)",
        intact::ship::FreeSurfaceMode::Shift => {
            "shift (the GZ curve moves the liquid; ΣFSM/Δ is its small-angle limit)"
        }
    };
    let at = match t.tank_trim {
        intact::hydrostatics::tanks::TankTrim::EvenKeel => "at even keel".to_string(),
        intact::hydrostatics::tanks::TankTrim::ConditionTrim { trim_m } => {
            format!("at the condition's trim, {trim_m:.3} m")
        }
    };
    let _ = writeln!(
        s,
        "\n  loading table (tank contents {at}), free surface: {mode}"
    );
    let _ = writeln!(
        s,
        "  {:<26} {:>10} {:>9} {:>8} {:>8} {:>10}",
        "item", "mass [t]", "LCG [m]", "TCG [m]", "VCG [m]", "FSM [t·m]"
    );
    let line = |s: &mut String, name: &str, m: f64, c: [Option<f64>; 3], fsm: f64| {
        let _ = writeln!(
            s,
            "  {:<26} {:>10.2} {:>9} {:>8} {:>8} {:>10.2}",
            name,
            m,
            super::opt(c[0], 3),
            super::opt(c[1], 3),
            super::opt(c[2], 3),
            fsm
        );
    };
    for w in std::iter::once(&t.lightship).chain(&t.items) {
        line(
            &mut s,
            &w.name,
            w.mass_t,
            [Some(w.lcg_m), Some(w.tcg_m), Some(w.vcg_m)],
            0.0,
        );
    }
    for r in &t.tanks {
        line(
            &mut s,
            &format!("tank {} ({:.1} %)", r.name, 100.0 * r.fill),
            r.mass_t,
            [r.lcg_m, r.tcg_m, r.vcg_m],
            r.fsm_tm,
        );
    }
    let _ = writeln!(s, "  {:<26} {:>10.2}", "deadweight", t.deadweight_t);
    line(
        &mut s,
        "displacement",
        t.displacement_t,
        [Some(t.lcg_m), Some(t.tcg_m), Some(t.kg_m)],
        t.fsm_tm,
    );
    let _ = writeln!(s, "  {:<26} {:>10.4} m", "KG solid", t.kg_m);
    let _ = writeln!(
        s,
        "  {:<26} {:>10.4} m",
        "KG fluid (KG + ΣFSM/Δ)", t.kg_fluid_m
    );
    s
}
