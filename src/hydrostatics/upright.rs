//! Hydrostatic particulars of one floating position (the lines of a hydrostatic table).

use super::integrals::WettedIntegrals;
use super::model::HullModel;
use super::pose::FloatingPosition;
use serde::Serialize;

/// Hydrostatic particulars. Form coefficients are on Lpp, the waterline breadth and the draft
/// at Lpp/2: C_B = ∇/(Lpp·B_WL·T), C_W = A_W/(Lpp·B_WL), C_M = A_M/(B_WL·T).
/// MCT 1 cm = Δ·GM_L/(100·Lpp) with GM_L = KB + BM_L − KG (KG when known, else 0 is not
/// assumed: BM_L alone is used and said in `mct_basis`).
#[derive(Debug, Clone, Serialize, PartialEq, schemars::JsonSchema)]
pub struct Hydrostatics {
    pub draft_m: f64,
    pub trim_m: f64,
    pub heel_deg: f64,
    pub displacement_t: f64,
    pub volume_m3: f64,
    pub lcb_m: f64,
    pub tcb_m: f64,
    pub kb_m: f64,
    pub waterplane_area_m2: f64,
    pub lcf_m: f64,
    pub bmt_m: f64,
    pub bml_m: f64,
    pub kmt_m: f64,
    pub kml_m: f64,
    pub gmt_m: Option<f64>,
    pub gml_m: Option<f64>,
    pub wetted_surface_m2: f64,
    pub midship_area_m2: f64,
    pub cb: f64,
    pub cw: f64,
    pub cm: f64,
    pub cp: f64,
    pub lwl_m: f64,
    pub bwl_m: f64,
    pub tpc_t_per_cm: f64,
    pub mct_tm_per_cm: f64,
    pub mct_basis: &'static str,
    pub draft_aft_m: f64,
    pub draft_fwd_m: f64,
}

/// Particulars at `pos` for water of `density_t_m3`; `kg_fluid_m` gives GM when known.
pub fn hydrostatics_at(
    hull: &HullModel,
    pos: &FloatingPosition,
    ints: &WettedIntegrals,
    density_t_m3: f64,
    kg_fluid_m: Option<f64>,
) -> Hydrostatics {
    let pl = pos.placement(hull.reference());
    let lpp = hull.lpp_m;
    let v = ints.volume_m3;
    let b = pl.to_body(&ints.centroid());
    let f = ints.flotation();
    let fb = pl.to_body(&nalgebra::Point3::new(f[0], f[1], 0.0));
    let draft = pl.draft_at(0.5 * lpp);
    let (ta, tf) = (pl.draft_at(0.0), pl.draft_at(lpp));
    let bmt = ints.transverse_inertia_m4() / v;
    let bml = ints.longitudinal_inertia_m4() / v;
    let e = ints.waterline_extent;
    let lwl = e[1] - e[0];
    let bwl = e[3] - e[2];
    let disp = density_t_m3 * v;
    let am = hull.section_area_m2(0.5 * lpp, pos);
    let kmt = b.z + bmt;
    let kml = b.z + bml;
    let (gml, mct_basis) = match kg_fluid_m {
        Some(kg) => (kml - kg, "GM_L = KB + BM_L - KG"),
        None => (bml, "KG unknown: BM_L used for GM_L"),
    };
    Hydrostatics {
        draft_m: draft,
        trim_m: tf - ta,
        heel_deg: pos.heel_rad.to_degrees(),
        displacement_t: disp,
        volume_m3: v,
        lcb_m: b.x,
        tcb_m: b.y,
        kb_m: b.z,
        waterplane_area_m2: ints.waterplane_area_m2,
        lcf_m: fb.x,
        bmt_m: bmt,
        bml_m: bml,
        kmt_m: kmt,
        kml_m: kml,
        gmt_m: kg_fluid_m.map(|kg| kmt - kg),
        gml_m: kg_fluid_m.map(|kg| kml - kg),
        wetted_surface_m2: ints.wetted_surface_m2,
        midship_area_m2: am,
        cb: v / (lpp * bwl * draft),
        cw: ints.waterplane_area_m2 / (lpp * bwl),
        cm: am / (bwl * draft),
        cp: v / (am * lpp),
        lwl_m: lwl,
        bwl_m: bwl,
        tpc_t_per_cm: density_t_m3 * ints.waterplane_area_m2 / 100.0,
        mct_tm_per_cm: disp * gml / (100.0 * lpp),
        mct_basis,
        draft_aft_m: ta,
        draft_fwd_m: tf,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hydrostatics::testing::simple_box;

    /// Box barge 100 × 20 × 10 m at 5 m draft: every particular in closed form.
    #[test]
    fn box_barge_particulars_are_exact() {
        let (l, b, d, t) = (100.0, 20.0, 10.0, 5.0);
        let hull = HullModel::new(&simple_box(l, b, d), l, b, d);
        let pos = FloatingPosition::upright(t);
        let ints = hull.prepared.integrate(&pos);
        let h = hydrostatics_at(&hull, &pos, &ints, 1.025, Some(6.0));
        let rel = |a: f64, e: f64| ((a - e) / e).abs();
        assert!(rel(h.volume_m3, l * b * t) < 1e-12);
        assert!(rel(h.kb_m, t / 2.0) < 1e-12);
        assert!(rel(h.bmt_m, b * b / (12.0 * t)) < 1e-12);
        assert!(rel(h.bml_m, l * l / (12.0 * t)) < 1e-12);
        assert!(rel(h.gmt_m.unwrap(), t / 2.0 + b * b / (12.0 * t) - 6.0) < 1e-12);
        assert!(rel(h.lcb_m, 50.0) < 1e-12 && h.tcb_m.abs() < 1e-12);
        assert!(rel(h.waterplane_area_m2, l * b) < 1e-12);
        assert!(rel(h.lcf_m, 50.0) < 1e-12);
        assert!(rel(h.wetted_surface_m2, l * b + 2.0 * (l + b) * t) < 1e-12);
        assert!(rel(h.midship_area_m2, b * t) < 1e-12);
        assert!(rel(h.cb, 1.0) < 1e-12 && rel(h.cm, 1.0) < 1e-12 && rel(h.cw, 1.0) < 1e-12);
        assert!(rel(h.lwl_m, l) < 1e-12 && rel(h.bwl_m, b) < 1e-12);
        assert!(rel(h.tpc_t_per_cm, 1.025 * l * b / 100.0) < 1e-12);
    }

    /// A trimmed box: volume and LCB of the trapezoidal prism in closed form.
    #[test]
    fn trimmed_box_volume_and_lcb() {
        let (l, b, d) = (100.0, 20.0, 10.0);
        let hull = HullModel::new(&simple_box(l, b, d), l, b, d);
        let pos = FloatingPosition::from_draft(5.0, 2.0, l);
        let ints = hull.prepared.integrate(&pos);
        let h = hydrostatics_at(&hull, &pos, &ints, 1.0, None);
        let (ta, tf) = (4.0, 6.0);
        assert!((h.draft_aft_m - ta).abs() < 1e-12 && (h.draft_fwd_m - tf).abs() < 1e-12);
        assert!((h.volume_m3 - b * l * 0.5 * (ta + tf)).abs() < 1e-9);
        // Centroid of a trapezoid of heights ta, tf over length l.
        let xc = l * (ta + 2.0 * tf) / (3.0 * (ta + tf));
        assert!((h.lcb_m - xc).abs() < 1e-9, "lcb {} vs {}", h.lcb_m, xc);
    }
}
