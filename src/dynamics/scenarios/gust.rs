//! The gust after roll-back (IS Code 2008 Part A 2.3.1; Matusiak, Dynamics of a Rigid Ship, §11.3):
//! the ship, at rest at the roll-back heel, is hit by the constant gust lever lw2. Simulated with
//! the 1-DOF model, with the 2-DOF sway–roll model, and the classical energy-balance (dynamic
//! lever) angle.

use super::{positive, ScenarioError};
use crate::dynamics::march::Stop;
use crate::dynamics::restoring::{OutOfRange, Restoring};
use crate::dynamics::roll::RollModel;
use crate::dynamics::sway_roll::SwayRollModel;
use serde::Serialize;
use thiserror::Error;

#[derive(Debug, Clone, Serialize)]
pub struct GustResult {
    pub max_heel_deg: f64,
    pub time_of_max_s: f64,
    /// Time of capsize (heel beyond the vanishing angle), if any.
    pub capsized: Option<f64>,
    /// Why the run stopped early (capsize, or GZ unknown beyond the curve).
    pub stop: Option<Stop>,
    pub time_s: Vec<f64>,
    pub heel_deg: Vec<f64>,
}

fn capsize_time(stop: &Option<Stop>) -> Option<f64> {
    match stop {
        Some(Stop::Capsize { time_s, .. }) => Some(*time_s),
        _ => None,
    }
}

/// 1-DOF gust: from `start_heel_deg` at rest under the constant moment Δ g `lever_m`.
pub fn gust_from_rollback(
    model: &RollModel,
    start_heel_deg: f64,
    lever_m: f64,
    duration_s: f64,
    dt: f64,
) -> Result<GustResult, ScenarioError> {
    positive("duration_s", duration_s)?;
    positive("dt", dt)?;
    let m = model.weight_n() * lever_m;
    let run = model.simulate(start_heel_deg.to_radians(), 0.0, duration_s, dt, |_| m, 1);
    Ok(GustResult {
        max_heel_deg: run.max_heel_deg,
        time_of_max_s: run.time_of_max_s,
        capsized: capsize_time(&run.stop),
        stop: run.stop,
        time_s: run.time_s,
        heel_deg: run.heel_deg,
    })
}

/// 2-DOF gust: constant wind force `force_n` at `z_wind_m` above the keel, from
/// `start_heel_deg` at rest in roll and with sway velocity `initial_sway_m_s`.
pub fn gust_sway_roll(
    model: &SwayRollModel,
    start_heel_deg: f64,
    force_n: f64,
    z_wind_m: f64,
    initial_sway_m_s: f64,
    duration_s: f64,
    dt: f64,
) -> Result<GustResult, ScenarioError> {
    positive("duration_s", duration_s)?;
    positive("dt", dt)?;
    let run = model.simulate(
        start_heel_deg.to_radians(),
        initial_sway_m_s,
        z_wind_m,
        duration_s,
        dt,
        |_| force_n,
    );
    Ok(GustResult {
        max_heel_deg: run.max_heel_deg,
        time_of_max_s: run.time_of_max_s,
        capsized: capsize_time(&run.stop),
        stop: run.stop,
        time_s: run.time_s,
        heel_deg: run.heel_deg,
    })
}

#[derive(Debug, Clone, PartialEq, Error)]
pub enum DynamicLeverError {
    #[error("GZ {gz_m:.4} m at the start heel is not below the lever {lever_m:.4} m: the gust does not heel the ship further")]
    StartAboveLever { gz_m: f64, lever_m: f64 },
    #[error("GZ never reaches the lever {lever_m:.4} m above the start heel within the curve: no static intercept")]
    NoStaticIntercept { lever_m: f64 },
    #[error("the energy of the gust exceeds the reserve up to the second intercept {second_intercept_deg:.2}° (residual {residual_mrad:.4} m·rad): capsize by the energy balance")]
    NoBalance {
        second_intercept_deg: f64,
        residual_mrad: f64,
    },
    #[error("energy not balanced before the end of the GZ curve: {0}")]
    OutOfRange(#[from] OutOfRange),
}

/// The angle φ_d above the static intercept where ∫_{start}^{φ_d} (GZ − lever) dφ = 0.
pub fn dynamic_lever_angle(
    restoring: &Restoring,
    start_heel_deg: f64,
    lever_m: f64,
) -> Result<f64, DynamicLeverError> {
    let a = start_heel_deg.to_radians();
    let g = |x: f64| restoring.lever_m(x).map(|v| v - lever_m);
    let g0 = g(a)?;
    if g0 >= 0.0 {
        return Err(DynamicLeverError::StartAboveLever {
            gz_m: g0 + lever_m,
            lever_m,
        });
    }
    let step = 0.1f64.to_radians();
    let hi = restoring.hi_rad;
    let scan = |from: f64, want_positive: bool| -> Option<f64> {
        let mut x0 = from;
        while x0 < hi {
            let x1 = (x0 + step).min(hi);
            let v1 = g(x1).ok()?;
            if (v1 >= 0.0) == want_positive {
                let v0 = g(x0).ok()?;
                if v0 == 0.0 {
                    return Some(x0);
                }
                return crate::numeric::brent(|x| g(x).unwrap_or(f64::NAN), x0, x1, 1e-12)
                    .ok()
                    .map(|r| r.x);
            }
            x0 = x1;
        }
        None
    };
    let phi_s = scan(a, true).ok_or(DynamicLeverError::NoStaticIntercept { lever_m })?;
    let energy = |x: f64| restoring.area_mrad(a, x).map(|ar| ar - lever_m * (x - a));
    let phi_c = scan(phi_s + 1e-9, false);
    let end = phi_c.unwrap_or(hi);
    let e_end = energy(end)?;
    if e_end < 0.0 {
        return match phi_c {
            Some(c) => Err(DynamicLeverError::NoBalance {
                second_intercept_deg: c.to_degrees(),
                residual_mrad: e_end,
            }),
            None => Err(DynamicLeverError::OutOfRange(OutOfRange {
                heel_deg: hi.to_degrees(),
                lo_deg: restoring.lo_rad.to_degrees(),
                hi_deg: hi.to_degrees(),
            })),
        };
    }
    let r = crate::numeric::brent(|x| energy(x).unwrap_or(f64::NAN), phi_s, end, 1e-12)
        .map_err(|_| DynamicLeverError::NoStaticIntercept { lever_m })?;
    Ok(r.x.to_degrees())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::damping::Damping;
    use crate::hydrostatics::GzCurve;

    fn curve_model(damping: Damping) -> RollModel {
        // A computed-looking curve: GZ = 1.2 sin φ (1 − (φ/75°)²)·…, sampled every 5°.
        let heel: Vec<f64> = (0..=18).map(|i| i as f64 * 5.0).collect();
        let gz: Vec<f64> = heel
            .iter()
            .map(|h| {
                1.2 * h.to_radians().sin() * (1.0 - (h / 75.0).powi(2))
                    + 0.3 * (h / 75.0).powi(2) * h.to_radians().sin()
            })
            .collect();
        let gm = 1.2;
        let c = GzCurve::from_samples(heel, gz, gm, 8.0, 20_000.0).unwrap();
        let r = Restoring::from_curve(&c).unwrap();
        RollModel::from_natural_period(20_000.0, 14.0, r, damping).unwrap()
    }

    #[test]
    fn undamped_gust_reaches_the_dynamic_lever_angle() {
        let m = curve_model(Damping::None);
        let (start, lever) = (-15.0, 0.25);
        let phi_d = dynamic_lever_angle(&m.restoring, start, lever).unwrap();
        let g = gust_from_rollback(&m, start, lever, 30.0, 0.02).unwrap();
        eprintln!(
            "dynamic lever angle {phi_d:.4}°, undamped simulation {:.4}° at {:.2} s",
            g.max_heel_deg, g.time_of_max_s
        );
        assert!((g.max_heel_deg - phi_d).abs() < 0.05);
        assert!(g.capsized.is_none());
        let damped = gust_from_rollback(
            &curve_model(Damping::LinearRatio { zeta: 0.05 }),
            start,
            lever,
            30.0,
            0.02,
        )
        .unwrap();
        assert!(
            damped.max_heel_deg < phi_d - 0.5,
            "damped {}",
            damped.max_heel_deg
        );
    }

    #[test]
    fn too_large_a_gust_capsizes_in_both_views() {
        let m = curve_model(Damping::None);
        let (start, lever) = (-25.0, 0.55);
        assert!(matches!(
            dynamic_lever_angle(&m.restoring, start, lever),
            Err(DynamicLeverError::NoBalance { .. })
        ));
        let g = gust_from_rollback(&m, start, lever, 60.0, 0.02).unwrap();
        assert!(g.capsized.is_some(), "{:?}", g.stop);
        assert!(matches!(
            dynamic_lever_angle(&m.restoring, 30.0, 0.1),
            Err(DynamicLeverError::StartAboveLever { .. })
        ));
    }

    #[test]
    fn sway_roll_gust_heels_less_than_the_lever_model() {
        // Physics: with the lever model the full couple F (z_w − z_r) acts from the first instant.
        // In the sway–roll model the hull is at rest laterally when the gust arrives; the
        // water's reaction at z_r is at first only the added-mass force F·a22/(m + a22) < F,
        // the rest of F accelerates the ship's own mass at G, where it gives no moment about G.
        // So the heeling moment starts at F[(z_w − KG) + a22/(m + a22)(KG − z_r)] and only
        // approaches F (z_w − z_r) as the drift builds up, over a time (m + a22)/(ρ C_D L T v)
        // much longer than half a roll period: the first (largest) heel is smaller.
        let m = crate::dynamics::sway_roll::tests::model(0.05);
        let (force, z_w) = (3.0e5, 20.0); // high windage centroid
        let lever = m.steady_lever_m(force, z_w);
        let one = gust_from_rollback(&m.roll, -10.0, lever, 60.0, 0.02).unwrap();
        let two = gust_sway_roll(&m, -10.0, force, z_w, 0.0, 60.0, 0.02).unwrap();
        eprintln!(
            "lever {lever:.4} m: 1-DOF max {:.3}°, sway–roll max {:.3}°",
            one.max_heel_deg, two.max_heel_deg
        );
        assert!(two.max_heel_deg < one.max_heel_deg - 0.1);
        let initial = force
            * ((z_w - m.kg_m)
                + m.sway_added_mass_kg / (m.mass_kg() + m.sway_added_mass_kg)
                    * (m.kg_m - m.reaction_height_m));
        assert!(initial < force * (z_w - m.reaction_height_m));
    }
}
