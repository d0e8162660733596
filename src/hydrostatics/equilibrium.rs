//! Equilibrium in sinkage and trim at a given heel: displacement held and
//! B on the vertical through G in the longitudinal plane, by Newton's method with the exact
//! waterplane derivatives. At held trim only the sinkage is unknown and the bracketed solve
//! of [`super::sinkage`] is used; a free-trim Newton that fails falls back to the nested
//! solve there (sinkage exact at every trim, trim by Brent's method).
//!
//! With f₁ = V − V_t and f₂ = ∫(X − X_G) dV (earth frame), a sinkage δd and a bow-down
//! rotation δθ about the reference point give the Jacobian
//! `[[A_W, S_X], [S_X − X_G·A_W, I_XX − X_G·S_X + V·(Z_B − Z_G)]]`,
//! where S_X = ∫X dA and I_XX = ∫X² dA over the waterplane (derived in the code comments).

use super::integrals::{PreparedHull, WettedIntegrals};
use super::pose::FloatingPosition;
use super::pose_check::PoseDefect;
pub(crate) use super::reach::OutOfReach;
use super::sinkage::{solve_sinkage, solve_trim_nested};
use super::water::Water;
use nalgebra::Point3;
use thiserror::Error;

/// What must float: the immersed volume and the centre of gravity in the ship frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Target {
    pub volume_m3: f64,
    /// Centre of gravity (free-surface corrected height), ship frame.
    pub gravity: Point3<f64>,
}

/// Whether the trim is solved for or held.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum TrimMode {
    Free,
    Fixed { trim_rad: f64 },
}

/// A converged equilibrium with the work it took.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Equilibrium {
    pub position: FloatingPosition,
    pub integrals: WettedIntegrals,
    pub iterations: usize,
    /// V − V_t at the solution, m³.
    pub residual_volume_m3: f64,
    /// Horizontal longitudinal distance between B and G at the solution, m.
    pub residual_lever_m: f64,
}

#[derive(Debug, Clone, Error, PartialEq)]
pub enum EquilibriumError {
    #[error(
        "equilibrium at heel {heel_deg:.3}° did not converge in {iterations} iterations \
         (volume residual {residual_volume_m3:.3e} m³, B–G lever residual {residual_lever_m:.3e} m)"
    )]
    NoConvergence {
        heel_deg: f64,
        iterations: usize,
        residual_volume_m3: f64,
        residual_lever_m: f64,
    },
    #[error(
        "the hull cannot carry this displacement: it needs {needed_m3:.3} m³ of immersed volume \
         but the whole closed hull holds {capacity_m3:.3} m³"
    )]
    CannotCarry { needed_m3: f64, capacity_m3: f64 },
    #[error("the displacement must be positive (got a volume of {volume_m3} m³)")]
    NonPositive { volume_m3: f64 },
    #[error("at heel {heel_deg:.3}° the hull leaves the water or submerges completely during the solution")]
    LostWaterplane { heel_deg: f64 },
    #[error("the balance at heel {heel_deg:.3}° leaves the hull: {defect}")]
    OutsideHull { heel_deg: f64, defect: PoseDefect },
    #[error("even keel, this displacement already leaves the hull: {defect}")]
    EvenKeelOutsideHull { defect: PoseDefect },
    #[error("{0}")]
    LcgOutOfReach(Box<OutOfReach>),
    /// The liquid of a slack tank could not be settled at a heel (`free_surface = "shift"`).
    #[error("{0}")]
    Tank(Box<super::tanks::TankError>),
}

/// Tolerances and limits of the Newton solution.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SolverSettings {
    pub max_iterations: usize,
    /// Converged when |V − V_t| ≤ this × V_t.
    pub volume_rel_tol: f64,
    /// Converged when the B–G longitudinal lever ≤ this (m).
    pub lever_tol_m: f64,
    pub max_trim_step_rad: f64,
    pub max_depth_step_m: f64,
}

impl SolverSettings {
    pub(crate) fn for_length(length_m: f64) -> Self {
        Self {
            max_iterations: 60,
            volume_rel_tol: 1e-11,
            lever_tol_m: 1e-9 * length_m.max(1.0),
            max_trim_step_rad: 0.08,
            max_depth_step_m: 0.1 * length_m.max(1.0),
        }
    }
}

struct Residual {
    f1: f64,
    f2: f64,
    norm: f64,
}

fn residual(
    hull: &PreparedHull,
    pos: &FloatingPosition,
    t: &Target,
    i: &WettedIntegrals,
    length: f64,
) -> Residual {
    let g = pos.placement(hull.reference).to_earth(&t.gravity);
    let f1 = i.volume_m3 - t.volume_m3;
    let f2 = i.volume_moment[0] - g.x * i.volume_m3;
    let norm = ((f1 / t.volume_m3).powi(2) + (f2 / (t.volume_m3 * length)).powi(2)).sqrt();
    Residual { f1, f2, norm }
}

/// What is being floated, in what water, to what tolerance.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Problem<'a> {
    pub hull: &'a PreparedHull,
    pub target: &'a Target,
    pub settings: &'a SolverSettings,
    /// Length scale of the lever residual (Lpp), m.
    pub length_m: f64,
    pub water: &'a Water,
}

/// Solves sinkage (and trim, when free) at `heel_rad`, starting from `guess`.
pub(crate) fn solve_at_heel(
    p: &Problem,
    heel_rad: f64,
    mode: TrimMode,
    guess: FloatingPosition,
) -> Result<Equilibrium, EquilibriumError> {
    match mode {
        TrimMode::Fixed { trim_rad } => solve_sinkage(p, heel_rad, trim_rad, guess.depth_m),
        TrimMode::Free => newton_free(p, heel_rad, guess).or_else(|e| match e {
            EquilibriumError::NonPositive { .. } | EquilibriumError::CannotCarry { .. } => Err(e),
            _ => solve_trim_nested(p, heel_rad, FloatingPosition { heel_rad, ..guess }, None),
        }),
    }
}

/// Newton's method in sinkage and trim, with backtracking on the residual norm.
fn newton_free(
    p: &Problem,
    heel_rad: f64,
    guess: FloatingPosition,
) -> Result<Equilibrium, EquilibriumError> {
    let (hull, target, settings, length_m, water) =
        (p.hull, p.target, p.settings, p.length_m, p.water);
    if target.volume_m3.is_nan() || target.volume_m3 <= 0.0 {
        return Err(EquilibriumError::NonPositive {
            volume_m3: target.volume_m3,
        });
    }
    let mut pos = FloatingPosition { heel_rad, ..guess };
    let mut ints = hull.integrate_in(&pos, water);
    let mut res = residual(hull, &pos, target, &ints, length_m);
    let mut lost = 0;
    for it in 0..=settings.max_iterations {
        let lever = res.f2 / ints.volume_m3.max(f64::MIN_POSITIVE);
        if ints.volume_m3 > 0.0
            && res.f1.abs() <= settings.volume_rel_tol * target.volume_m3
            && lever.abs() <= settings.lever_tol_m
        {
            return Ok(Equilibrium {
                position: pos,
                integrals: ints,
                iterations: it,
                residual_volume_m3: res.f1,
                residual_lever_m: lever,
            });
        }
        if it == settings.max_iterations {
            break;
        }
        let aw = ints.waterplane_area_m2;
        if aw.is_nan() || aw <= 0.0 {
            // Fully above or below the water: move towards the target volume.
            lost += 1;
            if lost > 40 {
                return Err(EquilibriumError::LostWaterplane {
                    heel_deg: heel_rad.to_degrees(),
                });
            }
            let s = if res.f1 < 0.0 { 1.0 } else { -1.0 };
            pos.depth_m += s * settings.max_depth_step_m * 0.5;
            ints = hull.integrate_in(&pos, water);
            res = residual(hull, &pos, target, &ints, length_m);
            continue;
        }
        let (mut dd, mut dt) = {
            let g = pos.placement(hull.reference).to_earth(&target.gravity);
            let b = ints.centroid();
            let sx = ints.waterplane_moment[0];
            let ixx = ints.waterplane_second[0];
            let v = ints.volume_m3;
            let j11 = aw;
            let j12 = sx;
            let j21 = sx - g.x * aw;
            let j22 = ixx - g.x * sx + v * (b.z - g.z);
            let det = j11 * j22 - j12 * j21;
            if det.abs() < f64::MIN_POSITIVE || !det.is_finite() {
                (-res.f1 / aw, 0.0)
            } else {
                (
                    (-res.f1 * j22 + res.f2 * j12) / det,
                    (-j11 * res.f2 + j21 * res.f1) / det,
                )
            }
        };
        let scale = (settings.max_depth_step_m / dd.abs().max(f64::MIN_POSITIVE))
            .min(settings.max_trim_step_rad / dt.abs().max(f64::MIN_POSITIVE))
            .min(1.0);
        dd *= scale;
        dt *= scale;
        // Backtracking: accept the first step that does not increase the residual.
        let mut accepted = false;
        for _ in 0..12 {
            let trial = FloatingPosition {
                depth_m: pos.depth_m + dd,
                trim_rad: pos.trim_rad + dt,
                ..pos
            };
            let ti = hull.integrate_in(&trial, water);
            let tr = residual(hull, &trial, target, &ti, length_m);
            if tr.norm <= res.norm {
                pos = trial;
                ints = ti;
                res = tr;
                accepted = true;
                break;
            }
            dd *= 0.5;
            dt *= 0.5;
        }
        if !accepted {
            break;
        }
    }
    Err(EquilibriumError::NoConvergence {
        heel_deg: heel_rad.to_degrees(),
        iterations: settings.max_iterations,
        residual_volume_m3: res.f1,
        residual_lever_m: res.f2 / ints.volume_m3.max(f64::MIN_POSITIVE),
    })
}

/// Upright (zero heel) equilibrium from rest: first the sinkage at the start trim (even keel
/// for free trim) by the bracketed solve, from the middle of `z_range` (the hull's lowest and
/// highest z), then sinkage and trim.
pub(crate) fn solve_upright(
    p: &Problem,
    mode: TrimMode,
    z_range: (f64, f64),
) -> Result<Equilibrium, EquilibriumError> {
    let start_trim = match mode {
        TrimMode::Fixed { trim_rad } => trim_rad,
        TrimMode::Free => 0.0,
    };
    let start = solve_sinkage(p, 0.0, start_trim, 0.5 * (z_range.0 + z_range.1))?;
    match mode {
        TrimMode::Fixed { .. } => Ok(start),
        TrimMode::Free => solve_at_heel(p, 0.0, mode, start.position),
    }
}
