//! The `tanks` section (capacity and sounding tables at even keel, as `intact tanks` computes
//! them) and the `loading-<name>` sections (the loading table of a condition built from parts,
//! as `hydrostatics --condition` prints it).

use crate::hydrostatics::tanks::{LoadingTable, SoundingTable};
use crate::report::table::{col, m3, Table};
use crate::report::view::{anchor, f};

fn opt3(v: Option<f64>) -> String {
    f(v, 3)
}

/// The capacity table (one row per tank) and a sounding table per tank; the reasons of the
/// tanks whose tables could not be computed.
pub fn build(tanks: &[Result<SoundingTable, String>]) -> (Vec<Table>, Vec<String>) {
    if tanks.is_empty() {
        return (vec![], vec![]);
    }
    let mut cap = Table::new(
        "tanks-capacity",
        "Tank capacities (100 % of the usual content, permeability applied)",
        &[
            col("tank", "", "tank"),
            col("content", "", "content"),
            col("ρ", "t/m³", "density_t_m3"),
            col("μ", "", "permeability"),
            col("capacity", "m³", "capacity_m3"),
            col("capacity", "t", "capacity_t"),
            col("height", "m", "height_m"),
        ],
    );
    let mut out = vec![];
    let mut failed = vec![];
    for t in tanks {
        let t = match t {
            Ok(t) => t,
            Err(e) => {
                failed.push(e.clone());
                continue;
            }
        };
        cap.push(vec![
            t.name.clone(),
            t.content.clone().unwrap_or_default(),
            f(Some(t.density_t_m3), 3),
            f(Some(t.permeability), 3),
            f(Some(t.capacity_m3), 1),
            f(Some(t.capacity_t), 1),
            m3(t.height_m),
        ]);
        let mut s = Table::new(
            format!("tank-{}", anchor(&t.name)),
            format!("Sounding table “{}”, even keel", t.name),
            &[
                col("sounding", "m", "sounding_m"),
                col("ullage", "m", "ullage_m"),
                col("volume", "m³", "volume_m3"),
                col("mass", "t", "mass_t"),
                col("LCG", "m", "lcg_m"),
                col("TCG", "m", "tcg_m"),
                col("VCG", "m", "vcg_m"),
                col("FSM", "t·m", "fsm_tm"),
            ],
        );
        for r in &t.rows {
            s.push(vec![
                m3(r.sounding_m),
                m3(r.ullage_m),
                f(Some(r.volume_m3), 2),
                f(Some(r.mass_t), 2),
                opt3(r.lcg_m),
                opt3(r.tcg_m),
                opt3(r.vcg_m),
                f(Some(r.fsm_tm), 1),
            ]);
        }
        out.push(s);
    }
    out.insert(0, cap);
    (out, failed)
}

/// The loading table of condition `name`.
pub fn loading(name: &str, l: &LoadingTable) -> Table {
    let mut t = Table::new(
        format!("loading-{}-rows", anchor(name)),
        format!("Loading table “{name}”"),
        &[
            col("item", "", "item"),
            col("fill", "%", "fill_pct"),
            col("mass", "t", "mass_t"),
            col("LCG", "m", "lcg_m"),
            col("TCG", "m", "tcg_m"),
            col("VCG", "m", "vcg_m"),
            col("FSM", "t·m", "fsm_tm"),
        ],
    );
    let w = |t: &mut Table, r: &crate::hydrostatics::tanks::loading_table::WeightRow| {
        t.push(vec![
            r.name.clone(),
            String::new(),
            f(Some(r.mass_t), 1),
            m3(r.lcg_m),
            m3(r.tcg_m),
            m3(r.vcg_m),
            String::new(),
        ])
    };
    w(&mut t, &l.lightship);
    for r in &l.items {
        w(&mut t, r);
    }
    for r in &l.tanks {
        t.push(vec![
            r.name.clone(),
            f(Some(100.0 * r.fill), 1),
            f(Some(r.mass_t), 1),
            opt3(r.lcg_m),
            opt3(r.tcg_m),
            opt3(r.vcg_m),
            f(Some(r.fsm_tm), 1),
        ]);
    }
    t.push(vec![
        "displacement".into(),
        String::new(),
        f(Some(l.displacement_t), 1),
        m3(l.lcg_m),
        m3(l.tcg_m),
        m3(l.kg_m),
        f(Some(l.fsm_tm), 1),
    ]);
    t.total = format!(
        "deadweight {} t; KG solid {} m + ΣFSM/Δ = KG fluid {} m",
        f(Some(l.deadweight_t), 1),
        m3(l.kg_m),
        m3(l.kg_fluid_m)
    );
    t
}
