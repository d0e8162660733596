//! Two-degree-of-freedom sway–roll model for a beam wind (Matusiak, Dynamics of a Rigid Ship,
//! §5.6 cross-flow model, eqs. (5.33)–(5.34), and §11.3). State `[v, φ, φ̇]`, v the sway velocity
//! positive to leeward (the side the wind pushes to, the side a positive heel puts down).
//!
//! * Wind: a horizontal force F_w(t) (leeward) acting at the windage-centroid height z_w.
//! * Water's lateral reaction, acting at z_r above the keel (default 0.65·T, [5.33–5.34]):
//!   quadratic cross-flow drag D = ½ ρ C_D L T v|v| plus the sway added-mass force a22·v̇.
//!   a22 = c_a·ρ π T² L / 2 (strip value of a plate of draught T at the free surface, c_a = 1
//!   unless the caller knows better). Sway–roll added-mass coupling a24 and the roll
//!   velocity's contribution to the cross-flow are neglected; levers are taken upright.
//! * Sway: (m + a22) v̇ = F_w − D.
//! * Roll about G: I φ̈ + b1 φ̇ + b2 φ̇|φ̇| + Δ g GZ(φ) = F_w (z_w − KG) + (D + a22 v̇)(KG − z_r).
//!
//! In steady drift v̇ = 0 and D = F_w, so the heeling moment is F_w·(z_w − z_r): the
//! rule's couple. At the onset of a gust the hull has not yet picked up drift: the reaction
//! is only a22·v̇ = F_w·a22/(m + a22) < F_w, so the moment is smaller until the drift builds up.

use super::march::{hermite_extremum, march_roll, Stop};
use super::roll::RollModel;
use nalgebra::{Vector2, Vector3};
use serde::Serialize;
use std::ops::ControlFlow;
use thiserror::Error;

#[derive(Debug, Clone, PartialEq, Error)]
pub enum SwayRollError {
    #[error("{name} = {value} must be finite and positive")]
    NotPositive { name: &'static str, value: f64 },
}

fn positive(name: &'static str, value: f64) -> Result<f64, SwayRollError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(SwayRollError::NotPositive { name, value })
    }
}

/// The sway–roll model: a roll model plus the lateral particulars.
#[derive(Debug, Clone)]
pub struct SwayRollModel {
    pub roll: RollModel,
    pub kg_m: f64,
    pub draft_m: f64,
    pub lpp_m: f64,
    /// Water density, kg/m³.
    pub rho_kg_m3: f64,
    /// Lateral (cross-flow) drag coefficient on L·T.
    pub drag_coefficient: f64,
    /// Height of the lateral reaction above the keel, m.
    pub reaction_height_m: f64,
    /// Sway added mass, kg.
    pub sway_added_mass_kg: f64,
}

impl SwayRollModel {
    /// Defaults: reaction at 0.65·T, a22 = ρπT²L/2 (c_a = 1).
    pub fn new(
        roll: RollModel,
        kg_m: f64,
        draft_m: f64,
        lpp_m: f64,
        rho_kg_m3: f64,
        drag_coefficient: f64,
    ) -> Result<Self, SwayRollError> {
        let t = positive("draft_m", draft_m)?;
        let l = positive("lpp_m", lpp_m)?;
        let rho = positive("rho_kg_m3", rho_kg_m3)?;
        Ok(Self {
            roll,
            kg_m: positive("kg_m", kg_m)?,
            draft_m: t,
            lpp_m: l,
            rho_kg_m3: rho,
            drag_coefficient: positive("drag_coefficient", drag_coefficient)?,
            reaction_height_m: 0.65 * t,
            sway_added_mass_kg: rho * std::f64::consts::PI * t * t * l / 2.0,
        })
    }

    pub fn mass_kg(&self) -> f64 {
        self.roll.displacement_t * 1000.0
    }

    #[cfg(test)]
    /// Steady heeling lever (m) of a wind force at height `z_wind_m`: F (z_w − z_r)/(Δ g).
    pub fn steady_lever_m(&self, force_n: f64, z_wind_m: f64) -> f64 {
        force_n * (z_wind_m - self.reaction_height_m) / self.roll.weight_n()
    }

    /// Steady drift speed under `force_n`: √(2F/(ρ C_D L T)).
    pub fn steady_drift_m_s(&self, force_n: f64) -> f64 {
        (2.0 * force_n / (self.rho_kg_m3 * self.drag_coefficient * self.lpp_m * self.draft_m))
            .sqrt()
    }

    #[inline]
    fn rhs(&self, y: &Vector3<f64>, force: f64, z_w: f64) -> Option<Vector3<f64>> {
        let v = y[0];
        let drag =
            0.5 * self.rho_kg_m3 * self.drag_coefficient * self.lpp_m * self.draft_m * v * v.abs();
        let vdot = (force - drag) / (self.mass_kg() + self.sway_added_mass_kg);
        let m_heel = force * (z_w - self.kg_m)
            + (drag + self.sway_added_mass_kg * vdot) * (self.kg_m - self.reaction_height_m);
        let gz = self.roll.restoring.lever_m(y[1]).ok()?;
        let acc = (m_heel - self.roll.lin_quad.moment(y[2]) - self.roll.weight_n() * gz)
            / self.roll.inertia_kgm2;
        Some(Vector3::new(vdot, y[2], acc))
    }

    /// Integrates from heel `phi0_rad` at rest in roll with sway velocity `v0` under the wind
    /// force `force_n(t)` acting at `z_wind_m` above the keel.
    pub fn simulate<F: FnMut(f64) -> f64>(
        &self,
        phi0_rad: f64,
        v0: f64,
        z_wind_m: f64,
        duration_s: f64,
        dt_s: f64,
        mut force_n: F,
    ) -> SwayRollRun {
        let n = (duration_s / dt_s - 1e-9).ceil().max(0.0) as usize;
        let mut run = SwayRollRun {
            time_s: Vec::with_capacity(n + 1),
            heel_deg: Vec::with_capacity(n + 1),
            sway_m_s: Vec::with_capacity(n + 1),
            max_heel_deg: phi0_rad.to_degrees(),
            time_of_max_s: 0.0,
            stop: None,
        };
        run.time_s.push(0.0);
        run.heel_deg.push(phi0_rad.to_degrees());
        run.sway_m_s.push(v0);
        let m = march_roll(
            |t, y| self.rhs(y, force_n(t), z_wind_m),
            &self.roll.restoring,
            1,
            Vector3::new(v0, phi0_rad, 0.0),
            dt_s,
            n,
            |s| {
                let (y, y1, t1) = (s.before, s.after, s.end_s());
                if y[2] * y1[2] < 0.0 {
                    let (te, pe) = hermite_extremum(
                        s.t_s,
                        s.dt_s,
                        &Vector2::new(y[1], y[2]),
                        &Vector2::new(y1[1], y1[2]),
                    );
                    if pe.to_degrees() > run.max_heel_deg {
                        run.max_heel_deg = pe.to_degrees();
                        run.time_of_max_s = te;
                    }
                }
                if y1[1].to_degrees() > run.max_heel_deg {
                    run.max_heel_deg = y1[1].to_degrees();
                    run.time_of_max_s = t1;
                }
                run.time_s.push(t1);
                run.heel_deg.push(y1[1].to_degrees());
                run.sway_m_s.push(y1[0]);
                ControlFlow::Continue(())
            },
        );
        run.stop = m.stop;
        run
    }
}

/// Output of [`SwayRollModel::simulate`], every step recorded.
#[derive(Debug, Clone, Serialize)]
pub struct SwayRollRun {
    pub time_s: Vec<f64>,
    pub heel_deg: Vec<f64>,
    pub sway_m_s: Vec<f64>,
    pub max_heel_deg: f64,
    pub time_of_max_s: f64,
    pub stop: Option<Stop>,
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::dynamics::damping::Damping;
    use crate::dynamics::restoring::Restoring;

    pub(crate) fn model(zeta: f64) -> SwayRollModel {
        // 10 000 t, GM 1.5 m, T_φ 12 s, L 120 m, T 6 m, KG 7 m; GZ = GM sin φ (1 − (φ/70°)²).
        let gm = 1.5;
        let r = Restoring::from_closure(
            move |x| gm * x.sin() * (1.0 - (x / 70f64.to_radians()).powi(2)),
            -80.0,
            80.0,
            gm,
        )
        .unwrap();
        let roll = RollModel::from_natural_period(10_000.0, 12.0, r, Damping::LinearRatio { zeta })
            .unwrap();
        SwayRollModel::new(roll, 7.0, 6.0, 120.0, 1025.0, 1.0).unwrap()
    }

    #[test]
    fn steady_heel_matches_the_couple_lever() {
        let m = model(0.3);
        let (force, z_w) = (4.0e5, 15.0);
        let lever = m.steady_lever_m(force, z_w);
        let gz = |x: f64| m.roll.restoring.lever_m(x).unwrap() - lever;
        let expect = crate::numeric::brent(gz, 0.0, 0.5, 1e-12)
            .unwrap()
            .x
            .to_degrees();
        let run = m.simulate(0.0, 0.0, z_w, 3000.0, 0.1, |_| force);
        let last = *run.heel_deg.last().unwrap();
        let drift = *run.sway_m_s.last().unwrap();
        assert!(
            (drift / m.steady_drift_m_s(force) - 1.0).abs() < 1e-4,
            "drift {drift}"
        );
        assert!(
            (last - expect).abs() < 1e-3,
            "steady heel {last} vs {expect}"
        );
    }
}
