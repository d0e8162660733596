//! Tables of a stability booklet: hydrostatics over a range of drafts, and KN cross curves
//! over a range of displacements. Rows are computed in parallel and collected in order.

use super::equilibrium::{solve_upright, Problem, SolverSettings, Target, TrimMode};
use super::gz::{gz_curve, GzError, GzOptions, Loading};
use super::model::HullModel;
use super::pose::FloatingPosition;
use super::pose_check::{check_upright, PoseDefect};
use super::upright::{hydrostatics_at, Hydrostatics};
use super::water::Water;
use nalgebra::Point3;
use rayon::prelude::*;
use serde::Serialize;
use thiserror::Error;

#[derive(Debug, Clone, Error, PartialEq)]
pub enum TableError {
    #[error(
        "draft {draft_m} m is outside the hull (keel at {keel_m:.3} m, deck at {deck_m:.3} m)"
    )]
    DraftOutsideHull {
        draft_m: f64,
        keel_m: f64,
        deck_m: f64,
    },
    #[error("KN at displacement {displacement_t} t: {source}")]
    Kn {
        displacement_t: f64,
        source: GzError,
    },
    #[error(
        "draft {draft_m} m with trim {trim_m} m puts the waterline outside the hull: {defect}"
    )]
    WaterlineOutsideHull {
        draft_m: f64,
        trim_m: f64,
        defect: PoseDefect,
    },
    #[error("even-keel LCB at displacement {displacement_t} t: {message}")]
    Lcb {
        displacement_t: f64,
        message: String,
    },
    #[error(
        "displacement {displacement_t} t floats even keel at a draft of {draft_m:.3} m, beyond \
         the deepest draft of the hull: {defect}"
    )]
    BeyondDeepestDraft {
        displacement_t: f64,
        draft_m: f64,
        defect: PoseDefect,
    },
}

/// Hydrostatics at each draft (at Lpp/2) with a fixed trim in metres, upright.
pub fn hydrostatic_table(
    hull: &HullModel,
    drafts_m: &[f64],
    trim_m: f64,
    density_t_m3: f64,
    kg_fluid_m: Option<f64>,
) -> Result<Vec<Hydrostatics>, TableError> {
    let (keel, deck) = (hull.z_range_m.0, hull.depth_m);
    if let Some(&d) = drafts_m.iter().find(|d| !(**d > keel && **d <= deck)) {
        return Err(TableError::DraftOutsideHull {
            draft_m: d,
            keel_m: keel,
            deck_m: deck,
        });
    }
    drafts_m
        .par_iter()
        .map(|&d| {
            let pos = FloatingPosition::from_draft(d, trim_m, hull.lpp_m);
            let ints = hull.prepared.integrate(&pos);
            check_upright(hull, &pos, &ints, false).map_err(|defect| {
                TableError::WaterlineOutsideHull {
                    draft_m: d,
                    trim_m,
                    defect,
                }
            })?;
            Ok(hydrostatics_at(hull, &pos, &ints, density_t_m3, kg_fluid_m))
        })
        .collect::<Vec<Result<_, _>>>()
        // The first failing draft in order, whatever the thread schedule.
        .into_iter()
        .collect()
}

/// KN cross curves: for each displacement, KN(φ) with G at the keel (KG = 0) and free trim.
#[derive(Debug, Clone, Serialize, PartialEq, schemars::JsonSchema)]
pub struct KnTable {
    pub heel_deg: Vec<f64>,
    pub rows: Vec<KnRow>,
    /// Where the LCG of each row comes from ([`LCG_DEFAULT_POLICY`] or a given LCG).
    pub lcg_basis: &'static str,
    /// How trim is treated at heel.
    pub trim_at_heel: &'static str,
    /// Height of G used for KN, m above the baseline (the keel: KN = GZ at KG = 0).
    pub kg_m: f64,
}

/// The booklet convention used when no LCG is given.
pub(crate) const LCG_DEFAULT_POLICY: &str =
    "LCG = the even-keel LCB at each displacement (the ship floats level upright)";
/// The policy stated when an LCG is given.
pub(crate) const LCG_GIVEN_POLICY: &str = "LCG given, the same at every displacement";

#[derive(Debug, Clone, Serialize, PartialEq, schemars::JsonSchema)]
pub struct KnRow {
    pub displacement_t: f64,
    pub lcg_m: f64,
    /// Upright free-trim draft at Lpp/2 and trim (T_fwd − T_aft) of the row, m.
    pub draft_m: f64,
    pub trim_m: f64,
    pub kn_m: Vec<f64>,
}

/// Cross curves at `displacements_t`; the LCG is `lcg_m` when given, else the even-keel LCB
/// at each displacement (so the ship floats level upright).
pub fn kn_cross_curves(
    hull: &HullModel,
    displacements_t: &[f64],
    heels_deg: &[f64],
    density_t_m3: f64,
    lcg_m: Option<f64>,
) -> Result<KnTable, TableError> {
    let settings = SolverSettings::for_length(hull.lpp_m);
    let rows = displacements_t
        .par_iter()
        .map(|&disp| {
            let lcg = match lcg_m {
                Some(x) => x,
                None => {
                    let t = Target {
                        volume_m3: disp / density_t_m3,
                        gravity: Point3::new(0.5 * hull.lpp_m, 0.0, 0.0),
                    };
                    let p = Problem {
                        hull: &hull.prepared,
                        target: &t,
                        settings: &settings,
                        length_m: hull.lpp_m,
                        water: &Water::Calm,
                    };
                    let e = solve_upright(&p, TrimMode::Fixed { trim_rad: 0.0 }, hull.z_range_m)
                        .map_err(|e| TableError::Lcb {
                            displacement_t: disp,
                            message: e.to_string(),
                        })?;
                    check_upright(hull, &e.position, &e.integrals, false).map_err(|defect| {
                        TableError::BeyondDeepestDraft {
                            displacement_t: disp,
                            draft_m: e
                                .position
                                .placement(hull.reference())
                                .draft_at(0.5 * hull.lpp_m),
                            defect,
                        }
                    })?;
                    e.position
                        .placement(hull.reference())
                        .to_body(&e.integrals.centroid())
                        .x
                }
            };
            let loading = Loading {
                displacement_t: disp,
                water_density_t_m3: density_t_m3,
                gravity: Point3::new(lcg, 0.0, 0.0),
                deck_immersion_allowed: false,
            };
            let opts = GzOptions {
                heels_deg: heels_deg.to_vec(),
                free_trim: true,
                max_step_deg: 2.0,
                deck_points: vec![],
                openings: vec![],
                water: Default::default(),
            };
            let r = gz_curve(hull, &loading, &opts).map_err(|source| TableError::Kn {
                displacement_t: disp,
                source,
            })?;
            Ok(KnRow {
                displacement_t: disp,
                lcg_m: lcg,
                draft_m: r.upright.draft_m,
                trim_m: r.upright.trim_m,
                kn_m: r.curve.gz_m,
            })
        })
        .collect::<Vec<Result<KnRow, TableError>>>()
        // The first failing displacement in order, whatever the thread schedule.
        .into_iter()
        .collect::<Result<Vec<_>, TableError>>()?;
    let mut heel_deg = heels_deg.to_vec();
    heel_deg.sort_by(|a, b| a.partial_cmp(b).unwrap());
    heel_deg.dedup();
    Ok(KnTable {
        heel_deg,
        rows,
        lcg_basis: if lcg_m.is_some() {
            LCG_GIVEN_POLICY
        } else {
            LCG_DEFAULT_POLICY
        },
        trim_at_heel: "free: sinkage and trim solved at every heel (G on the vertical through B)",
        kg_m: 0.0,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hydrostatics::testing::simple_box;

    #[test]
    /// Below deck-edge immersion and bilge emergence (16.7° at 3 m draft) the box is wall-sided.
    fn box_kn_is_wall_sided_with_kg_zero() {
        let hull = HullModel::new(&simple_box(100.0, 20.0, 10.0), 100.0, 20.0, 10.0);
        let t = kn_cross_curves(&hull, &[6000.0, 10000.0], &[0.0, 10.0, 15.0], 1.0, None).unwrap();
        for row in &t.rows {
            let draft = row.displacement_t / 2000.0;
            let bm = 400.0 / (12.0 * draft);
            assert!((row.lcg_m - 50.0).abs() < 1e-9);
            for (h, kn) in t.heel_deg.iter().zip(&row.kn_m) {
                let p = h.to_radians();
                let expect = p.sin() * (draft / 2.0 + bm + 0.5 * bm * p.tan().powi(2));
                assert!(
                    (kn - expect).abs() < 1e-6,
                    "{} t, {h}°: {kn} vs {expect}",
                    row.displacement_t
                );
            }
        }
    }

    #[test]
    fn table_refuses_a_draft_above_the_deck() {
        let hull = HullModel::new(&simple_box(100.0, 20.0, 10.0), 100.0, 20.0, 10.0);
        assert!(matches!(
            hydrostatic_table(&hull, &[5.0, 11.0], 0.0, 1.025, None),
            Err(TableError::DraftOutsideHull { .. })
        ));
    }
}
