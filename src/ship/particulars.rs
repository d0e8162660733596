//! Main particulars of the ship (`[particulars]` table).

use serde::Serialize;

/// Main particulars, ship frame, metres (AP at x = 0).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Particulars {
    /// Length between perpendiculars; the FP is at x = `lpp_m`.
    pub lpp_m: f64,
    /// Moulded breadth.
    pub breadth_m: f64,
    /// Moulded depth (baseline to deck at side).
    pub depth_m: f64,
    /// Ak of IS Code 2008 Part A 2.3.4 for bilge keels: total over both sides, m².
    pub bilge_keel_area_m2: f64,
    /// Sharp-bilged hull: k = 0.7 in IS Code 2.3.4.
    pub sharp_bilge: bool,
    /// Lateral projected area of a bar keel, m² (added to Ak in IS Code 2.3.4); 0 if not given.
    pub bar_keel_area_m2: f64,
    /// Length of one bilge keel, m (simplified Ikeda damping, ITTC 7.5-02-07-04.5 §4.3).
    pub bilge_keel_length_m: Option<f64>,
    /// Breadth (depth of the plate) of one bilge keel, m (ITTC 7.5-02-07-04.5 §4.3).
    pub bilge_keel_breadth_m: Option<f64>,
    /// Service speed, knots (turning criterion, Ikeda speed terms, parametric roll).
    pub service_speed_kn: Option<f64>,
    /// Roll radius of gyration about the centre of gravity, m.
    pub roll_gyradius_m: Option<f64>,
    /// Pitch radius of gyration about the centre of gravity, m (3-DOF direct simulation).
    pub pitch_gyradius_m: Option<f64>,
}

impl Particulars {
    /// Ak of IS Code 2008 Part A 2.3.4: bilge keels plus bar keel, m².
    pub fn ak_total_m2(&self) -> f64 {
        self.bilge_keel_area_m2 + self.bar_keel_area_m2
    }
}
