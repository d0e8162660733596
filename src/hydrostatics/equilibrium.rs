//! Equilibrium in sinkage and trim at a given heel (physics.md §3): displacement held and
//! B on the vertical through G in the longitudinal plane, by Newton's method with the exact
//! waterplane derivatives.
//!
//! With f₁ = V − V_t and f₂ = ∫(X − X_G) dV (earth frame), a sinkage δd and a bow-down
//! rotation δθ about the reference point give the Jacobian
//! `[[A_W, S_X], [S_X − X_G·A_W, I_XX − X_G·S_X + V·(Z_B − Z_G)]]`,
//! where S_X = ∫X dA and I_XX = ∫X² dA over the waterplane (derived in the code comments).

use super::integrals::{PreparedHull, WettedIntegrals};
use super::pose::FloatingPosition;
use super::water::Water;
use crate::numeric::brent;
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
pub enum TrimMode {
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
}

/// Tolerances and limits of the Newton solution.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolverSettings {
    pub max_iterations: usize,
    /// Converged when |V − V_t| ≤ this × V_t.
    pub volume_rel_tol: f64,
    /// Converged when the B–G longitudinal lever ≤ this (m).
    pub lever_tol_m: f64,
    pub max_trim_step_rad: f64,
    pub max_depth_step_m: f64,
}

impl SolverSettings {
    pub fn for_length(length_m: f64) -> Self {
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
pub struct Problem<'a> {
    pub hull: &'a PreparedHull,
    pub target: &'a Target,
    pub settings: &'a SolverSettings,
    /// Length scale of the lever residual (Lpp), m.
    pub length_m: f64,
    pub water: &'a Water,
}

/// Solves sinkage (and trim, when free) at `heel_rad`, starting from `guess`.
pub fn solve_at_heel(
    p: &Problem,
    heel_rad: f64,
    mode: TrimMode,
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
    if let TrimMode::Fixed { trim_rad } = mode {
        pos.trim_rad = trim_rad;
    }
    let mut ints = hull.integrate_in(&pos, water);
    let mut res = residual(hull, &pos, target, &ints, length_m);
    let mut lost = 0;
    for it in 0..=settings.max_iterations {
        let lever = res.f2 / ints.volume_m3.max(f64::MIN_POSITIVE);
        let lever_ok =
            matches!(mode, TrimMode::Fixed { .. }) || lever.abs() <= settings.lever_tol_m;
        if ints.volume_m3 > 0.0
            && res.f1.abs() <= settings.volume_rel_tol * target.volume_m3
            && lever_ok
        {
            return Ok(Equilibrium {
                position: pos,
                integrals: ints,
                iterations: it,
                residual_volume_m3: res.f1,
                residual_lever_m: if matches!(mode, TrimMode::Free) {
                    lever
                } else {
                    0.0
                },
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
        let (mut dd, mut dt) = match mode {
            TrimMode::Fixed { .. } => (-res.f1 / aw, 0.0),
            TrimMode::Free => {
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

/// Upright (zero heel) equilibrium from rest: first the even-keel sinkage by Brent's method
/// on the volume, then Newton in sinkage and trim.
pub fn solve_upright(
    p: &Problem,
    mode: TrimMode,
    z_range: (f64, f64),
) -> Result<Equilibrium, EquilibriumError> {
    let (hull, target, water) = (p.hull, p.target, p.water);
    if target.volume_m3.is_nan() || target.volume_m3 <= 0.0 {
        return Err(EquilibriumError::NonPositive {
            volume_m3: target.volume_m3,
        });
    }
    let start_trim = match mode {
        TrimMode::Fixed { trim_rad } => trim_rad,
        TrimMode::Free => 0.0,
    };
    let (zlo, zhi) = z_range;
    let span = zhi - zlo;
    let vol_at = |d: f64| {
        hull.integrate_in(
            &FloatingPosition {
                heel_rad: 0.0,
                trim_rad: start_trim,
                depth_m: d,
            },
            water,
        )
        .volume_m3
    };
    // The depth range that takes the hull from dry to fully immersed (with margin for trim).
    let (lo, hi) = (zlo - 0.5 * span, zhi + 0.5 * span);
    let capacity = vol_at(hi);
    if target.volume_m3 >= capacity * (1.0 - 1e-12) {
        return Err(EquilibriumError::CannotCarry {
            needed_m3: target.volume_m3,
            capacity_m3: capacity,
        });
    }
    let d0 = brent(
        |d| vol_at(d) - target.volume_m3,
        lo,
        hi,
        1e-6 * span.max(1e-3),
    )
    .map(|r| r.x)
    .unwrap_or(0.5 * (lo + hi));
    let guess = FloatingPosition {
        heel_rad: 0.0,
        trim_rad: start_trim,
        depth_m: d0,
    };
    solve_at_heel(p, 0.0, mode, guess)
}
