//! Free-trim (or fixed-trim) GZ curve by equilibrium at every heel (GZ as defined in the
//! crate's conventions, [`crate`]).
//!
//! Each heel is solved from the previous solution (continuation, with sub-steps of at most
//! `max_step_deg` and a linear predictor), so the solution cannot jump to another
//! equilibrium. Heels ≥ 0 and < 0 are two independent chains from the upright solution, run
//! in parallel; each is deterministic, so results are bit-identical from run to run. The
//! angles that end the curve (maximum, vanishing, deck-edge immersion, down-flooding) are
//! refined on the engine itself, not read off the grid.
//!
//! With moving liquid ([`gz_curve_with`], `free_surface = "shift"`) the centre of gravity
//! depends on the attitude: at each heel the liquid is settled at the trim expected, the hull
//! balanced on G's linear model in trim about it (dG/dθ from the free surfaces' inertia), and
//! the liquid settled again at the trim found, until G there is the G balanced on to the
//! lever tolerance. Each tank's search starts from its free surface at the previous
//! attitude of the same chain, so the results stay bit-identical from run to run. The upright
//! G loses the virtual rise ΣFSM/Δ, which the shift replaces.

use super::curve::{GzCurve, ImmersionStatus};
use super::equilibrium::{
    solve_at_heel, solve_upright, Equilibrium, EquilibriumError, Problem, SolverSettings, Target,
    TrimMode,
};
use super::model::HullModel;
use super::pose::FloatingPosition;
use super::pose_check::check_floating;
use super::tanks::{Attitude, LiquidShift, MovingGravity, Settling};
use super::upright::{hydrostatics_at, Hydrostatics};
use super::water::Water;
use crate::numeric::brent;
use nalgebra::Point3;
use serde::Serialize;
use thiserror::Error;

/// A loading condition as the engine needs it.
#[derive(Debug, Clone, PartialEq)]
pub struct Loading {
    pub displacement_t: f64,
    pub water_density_t_m3: f64,
    /// Centre of gravity with the free-surface-corrected height (KG fluid).
    pub gravity: Point3<f64>,
    /// The condition intends the deck to be under water at an end when upright (the
    /// upright balance is then not refused for it; [`super::pose_check`]).
    pub deck_immersion_allowed: bool,
}

/// A named point that floods the hull when it reaches the water (IS Code 2.3 φf).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FloodPoint {
    pub name: String,
    pub point: [f64; 3],
}

#[derive(Debug, Clone, PartialEq)]
pub struct GzOptions {
    pub heels_deg: Vec<f64>,
    pub free_trim: bool,
    /// Largest continuation step between solved heels.
    pub max_step_deg: f64,
    /// Deck-at-side points (both sides) for deck-edge immersion.
    pub deck_points: Vec<Point3<f64>>,
    pub openings: Vec<FloodPoint>,
    /// Calm water, or a wave for GZ in waves.
    pub water: Water,
}

/// One solved heel.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SolvedHeel {
    pub heel_deg: f64,
    pub gz_m: f64,
    pub draft_m: f64,
    pub trim_m: f64,
    pub iterations: usize,
    pub residual_volume_m3: f64,
    pub residual_lever_m: f64,
}

/// The curve, the upright state it starts from, and the solver's record.
#[derive(Debug, Clone)]
pub struct GzResult {
    pub curve: GzCurve,
    pub upright: Hydrostatics,
    pub points: Vec<SolvedHeel>,
    pub max_iterations_used: usize,
}

#[derive(Debug, Clone, Error, PartialEq)]
pub enum GzError {
    #[error("a GZ curve needs at least two distinct heel angles")]
    TooFewHeels,
    #[error("heel angles must lie in [-180°, 180°] and be finite (got {heel_deg})")]
    BadHeel { heel_deg: f64 },
    #[error("upright equilibrium: {0}")]
    Upright(EquilibriumError),
    #[error("{0}")]
    Heel(EquilibriumError),
}

/// Moving liquid: the slack tanks and the centre of gravity they move from.
struct Moving<'a> {
    liquids: &'a LiquidShift,
    /// G with every liquid where the loading table put it, without the virtual rise.
    solid: Point3<f64>,
}

/// Most solutions of one heel while the liquid settles with the trim.
const MAX_TRIM_PASSES: usize = 50;

/// Most balances of one heel on the liquid's linear model in trim between two settlings.
const MAX_MODEL_SOLVES: usize = 20;

impl Moving<'_> {
    /// G with the liquid settled at (heel, trim), each tank's search starting from its free
    /// surface in `near` (a nearby attitude's) when given.
    fn gravity(
        &self,
        displacement_t: f64,
        heel_rad: f64,
        trim_rad: f64,
        near: Option<&MovingGravity>,
        settling: Settling,
    ) -> Result<MovingGravity, EquilibriumError> {
        let att = Attitude { heel_rad, trim_rad };
        self.liquids
            .gravity_at(self.solid, displacement_t, &att, near, settling)
            .map_err(|e| EquilibriumError::Tank(Box::new(e)))
    }
}

/// A solved heel and the centre of gravity it balances (with the liquid settled there).
#[derive(Debug, Clone)]
struct Solved {
    e: Equilibrium,
    gravity: Point3<f64>,
    /// The moving liquid at the solution, where the next heel's searches start.
    liquid: Option<MovingGravity>,
}

/// Everything needed to re-solve a heel near a known solution.
struct Solver<'a> {
    hull: &'a HullModel,
    target: Target,
    mode_trim: Option<f64>,
    settings: SolverSettings,
    water: Water,
    moving: Option<Moving<'a>>,
    displacement_t: f64,
}

impl Solver<'_> {
    fn solve(
        &self,
        heel_deg: f64,
        guess: FloatingPosition,
        near: Option<&MovingGravity>,
    ) -> Result<Solved, EquilibriumError> {
        let mode = match self.mode_trim {
            Some(trim_rad) => TrimMode::Fixed { trim_rad },
            None => TrimMode::Free,
        };
        let heel_rad = heel_deg.to_radians();
        let solve = |target: &Target, guess: FloatingPosition| {
            let p = Problem {
                hull: &self.hull.prepared,
                target,
                settings: &self.settings,
                length_m: self.hull.lpp_m,
                water: &self.water,
            };
            solve_at_heel(&p, heel_rad, mode, guess)
        };
        let (e, gravity, liquid) = match &self.moving {
            None => (solve(&self.target, guess)?, self.target.gravity, None),
            Some(m) => {
                // Settle the liquid at the trim expected, balance the hull on G's linear
                // model in trim about it (dG/dθ from the free surfaces' inertia), and settle
                // the liquid again at the trim found, until G there is the G balanced on (to
                // the lever tolerance): the balance and G then agree.
                let tol = self.settings.lever_tol_m;
                let mut target = self.target;
                let mut trim = self.mode_trim.unwrap_or(guess.trim_rad);
                // With free trim the first settling only predicts G (one clip per tank):
                // the G accepted is always one settled exactly at the trim found.
                let first = match self.mode_trim {
                    Some(_) => Settling::Exact,
                    None => Settling::Predicted,
                };
                let mut settled = m.gravity(self.displacement_t, heel_rad, trim, near, first)?;
                target.gravity = settled.gravity;
                let mut e = solve(&target, guess)?;
                let mut passes = 1;
                loop {
                    if self.mode_trim.is_some() {
                        break (e, settled.gravity, Some(settled));
                    }
                    for _ in 0..MAX_MODEL_SOLVES {
                        let model =
                            settled.gravity + settled.per_trim_m * (e.position.trim_rad - trim);
                        if (model - target.gravity).norm() <= 0.25 * tol {
                            break;
                        }
                        target.gravity = model;
                        e = solve(&target, e.position)?;
                    }
                    let pos = e.position;
                    let g = m.gravity(
                        self.displacement_t,
                        heel_rad,
                        pos.trim_rad,
                        Some(&settled),
                        Settling::Exact,
                    )?;
                    let moved = (g.gravity - target.gravity).norm();
                    if moved <= tol {
                        break (e, g.gravity, Some(g));
                    }
                    if passes >= MAX_TRIM_PASSES {
                        return Err(EquilibriumError::NoConvergence {
                            heel_deg,
                            iterations: passes,
                            residual_volume_m3: e.residual_volume_m3,
                            residual_lever_m: moved,
                        });
                    }
                    target.gravity = g.gravity;
                    (trim, settled) = (pos.trim_rad, g);
                    e = solve(&target, pos)?;
                    passes += 1;
                }
            }
        };
        check_floating(self.hull, &e.position, &e.integrals)
            .map_err(|defect| EquilibriumError::OutsideHull { heel_deg, defect })?;
        Ok(Solved { e, gravity, liquid })
    }

    fn gz(&self, s: &Solved) -> f64 {
        let pl = s.e.position.placement(self.hull.reference());
        let g = pl.to_earth(&s.gravity);
        g.y - s.e.integrals.centroid().y
    }

    /// Lowest earth height of the given body points.
    fn lowest(&self, s: &Solved, pts: impl Iterator<Item = Point3<f64>>) -> f64 {
        let pl = s.e.position.placement(self.hull.reference());
        pts.map(|p| pl.to_earth(&p).z).fold(f64::INFINITY, f64::min)
    }

    /// Solves a chain of heels in the given order from `start`, with sub-steps.
    fn chain(
        &self,
        heels: &[f64],
        start: &Solved,
        max_step: f64,
    ) -> Result<Vec<Solved>, EquilibriumError> {
        let mut out = Vec::with_capacity(heels.len());
        let mut prev = start.clone();
        // The last solved positions, newest first, for the predictor.
        let mut history: Vec<FloatingPosition> = vec![start.e.position];
        let mut h_prev = start.e.position.heel_rad.to_degrees();
        for &h in heels {
            let n = ((h - h_prev).abs() / max_step).ceil().max(1.0) as usize;
            for k in 1..=n {
                let hk = if k == n {
                    h
                } else {
                    h_prev + (h - h_prev) * k as f64 / n as f64
                };
                let guess = predict(&history, hk);
                let s = self.solve(hk, guess, prev.liquid.as_ref())?;
                history.insert(0, s.e.position);
                history.truncate(3);
                prev = s;
            }
            h_prev = h;
            out.push(prev.clone());
        }
        Ok(out)
    }
}

/// Sinkage and trim at `heel_deg` extrapolated from the last solutions (newest first) by the
/// Lagrange polynomial through up to three of them.
fn predict(history: &[FloatingPosition], heel_deg: f64) -> FloatingPosition {
    let x = heel_deg.to_radians();
    let mut guess = FloatingPosition {
        heel_rad: x,
        ..history[0]
    };
    let pts = &history[..history.len().min(3)];
    if pts.len() < 2
        || pts
            .windows(2)
            .any(|w| (w[0].heel_rad - w[1].heel_rad).abs() < 1e-12)
    {
        return guess;
    }
    let (mut d, mut t) = (0.0, 0.0);
    for (i, pi) in pts.iter().enumerate() {
        let mut w = 1.0;
        for (j, pj) in pts.iter().enumerate() {
            if i != j {
                w *= (x - pj.heel_rad) / (pi.heel_rad - pj.heel_rad);
            }
        }
        d += w * pi.depth_m;
        t += w * pi.trim_rad;
    }
    guess.depth_m = d;
    guess.trim_rad = t;
    guess
}

/// Upright equilibrium (free trim) of a loading condition in calm water.
pub fn upright_equilibrium(
    hull: &HullModel,
    loading: &Loading,
) -> Result<Equilibrium, EquilibriumError> {
    upright_equilibrium_in(hull, loading, &Water::Calm)
}

/// Upright equilibrium (free trim) of a loading condition in `water`, checked against the
/// hull ([`super::pose_check`]): in calm water the waterline must stay inside the hull at
/// both perpendiculars ([`super::reach`] says how far an LCG outside reach lies); in a wave
/// the ship must still float lengthwise on a waterplane.
pub(crate) fn upright_equilibrium_in(
    hull: &HullModel,
    loading: &Loading,
    water: &Water,
) -> Result<Equilibrium, EquilibriumError> {
    let target = Target {
        volume_m3: loading.displacement_t / loading.water_density_t_m3,
        gravity: loading.gravity,
    };
    if target.volume_m3.is_nan() || target.volume_m3 <= 0.0 {
        return Err(EquilibriumError::NonPositive {
            volume_m3: target.volume_m3,
        });
    }
    if target.volume_m3 >= hull.capacity_m3 {
        return Err(EquilibriumError::CannotCarry {
            needed_m3: target.volume_m3,
            capacity_m3: hull.capacity_m3,
        });
    }
    if let Water::Calm = water {
        return super::reach::upright_in_hull(hull, &target, loading.deck_immersion_allowed);
    }
    let settings = SolverSettings::for_length(hull.lpp_m);
    let p = Problem {
        hull: &hull.prepared,
        target: &target,
        settings: &settings,
        length_m: hull.lpp_m,
        water,
    };
    let e = solve_upright(&p, TrimMode::Free, hull.z_range_m)?;
    check_floating(hull, &e.position, &e.integrals).map_err(|defect| {
        EquilibriumError::OutsideHull {
            heel_deg: 0.0,
            defect,
        }
    })?;
    Ok(e)
}

/// Computes the GZ curve of `loading` at `opts.heels_deg`.
pub fn gz_curve(
    hull: &HullModel,
    loading: &Loading,
    opts: &GzOptions,
) -> Result<GzResult, GzError> {
    gz_curve_with(hull, loading, opts, None)
}

/// As [`gz_curve`], with the liquid of `liquids`' slack tanks settled at every heel and trim
/// (`free_surface = "shift"`): `loading.gravity` is the free-surface-corrected G of the
/// loading table, whose virtual rise ΣFSM/Δ the liquids' own shift replaces. The upright GM
/// is KMt − KG − ΣFSM/Δ with ΣFSM at the upright attitude: the curve's slope at 0.
pub(crate) fn gz_curve_with(
    hull: &HullModel,
    loading: &Loading,
    opts: &GzOptions,
    liquids: Option<&LiquidShift>,
) -> Result<GzResult, GzError> {
    if opts.heels_deg.len() < 2 {
        return Err(GzError::TooFewHeels);
    }
    if let Some(&h) = opts
        .heels_deg
        .iter()
        .find(|h| !h.is_finite() || h.abs() > 180.0)
    {
        return Err(GzError::BadHeel { heel_deg: h });
    }
    let mut heels = opts.heels_deg.clone();
    heels.sort_by(|a, b| a.partial_cmp(b).unwrap());
    heels.dedup();
    if heels.len() < 2 {
        return Err(GzError::TooFewHeels);
    }
    let moving = liquids.map(|l| Moving {
        liquids: l,
        solid: loading.gravity - nalgebra::Vector3::z() * (l.table_fsm_tm / loading.displacement_t),
    });
    let (up, kg) = match &moving {
        None => (
            upright_equilibrium_in(hull, loading, &opts.water).map_err(GzError::Upright)?,
            loading.gravity.z,
        ),
        Some(m) => upright_moving(hull, loading, &opts.water, m)?,
    };
    let target = Target {
        volume_m3: loading.displacement_t / loading.water_density_t_m3,
        gravity: loading.gravity,
    };
    let solver = Solver {
        hull,
        target,
        mode_trim: if opts.free_trim {
            None
        } else {
            Some(up.position.trim_rad)
        },
        settings: SolverSettings::for_length(hull.lpp_m),
        water: opts.water,
        moving,
        displacement_t: loading.displacement_t,
    };
    let start = Solved {
        e: up,
        gravity: solver.target.gravity,
        liquid: None,
    };
    let pos: Vec<f64> = heels.iter().copied().filter(|h| *h >= 0.0).collect();
    let neg: Vec<f64> = heels.iter().rev().copied().filter(|h| *h < 0.0).collect();
    let step = opts.max_step_deg.max(0.1);
    let (rp, rn) = rayon::join(
        || solver.chain(&pos, &start, step),
        || solver.chain(&neg, &start, step),
    );
    let (sp, sn) = (rp.map_err(GzError::Heel)?, rn.map_err(GzError::Heel)?);
    let solved: Vec<Solved> = sn.into_iter().rev().chain(sp).collect();

    let upright = hydrostatics_at(
        hull,
        &up.position,
        &up.integrals,
        loading.water_density_t_m3,
        Some(kg),
    );
    // Draft and trim of a heeled state: keel depth at Lpp/2 below the surface (vertical)
    // over cos θ, and Lpp·tan θ; both equal the moulded draft and T_fwd − T_aft upright and
    // stay finite at 90°.
    let pl_draft = |e: &Equilibrium| {
        let p = e.position;
        (p.depth_m / p.trim_rad.cos(), hull.lpp_m * p.trim_rad.tan())
    };
    let points: Vec<SolvedHeel> = solved
        .iter()
        .map(|s| {
            let e = &s.e;
            let (draft, trim) = pl_draft(e);
            SolvedHeel {
                heel_deg: e.position.heel_rad.to_degrees(),
                gz_m: solver.gz(s),
                draft_m: draft,
                trim_m: trim,
                iterations: e.iterations,
                residual_volume_m3: e.residual_volume_m3,
                residual_lever_m: e.residual_lever_m,
            }
        })
        .collect();
    let gm = upright.gmt_m.unwrap_or(f64::NAN);
    let mut curve = GzCurve::from_samples(
        heels.clone(),
        points.iter().map(|p| p.gz_m).collect(),
        gm,
        kg,
        loading.displacement_t,
    )
    .map_err(|_| GzError::TooFewHeels)?;
    curve.draft_m = points.iter().map(|p| p.draft_m).collect();
    curve.trim_m = points.iter().map(|p| p.trim_m).collect();
    curve.free_trim = opts.free_trim;

    refine_angles(&solver, &solved, &mut curve, opts);
    let max_iterations_used = points.iter().map(|p| p.iterations).max().unwrap_or(0);
    Ok(GzResult {
        curve,
        upright,
        points,
        max_iterations_used,
    })
}

/// Upright equilibrium with the liquid settled at its trim (the trim solved again with G at
/// the trim found until it stays), and the KG that gives its GM: G's height plus the slack
/// tanks' ΣFSM/Δ at that attitude, the small-angle limit of their shift.
fn upright_moving(
    hull: &HullModel,
    loading: &Loading,
    water: &Water,
    m: &Moving,
) -> Result<(Equilibrium, f64), GzError> {
    let tank = |e| GzError::Upright(EquilibriumError::Tank(Box::new(e)));
    let tol = SolverSettings::for_length(hull.lpp_m).lever_tol_m;
    let at = |trim_rad: f64| {
        let att = Attitude {
            heel_rad: 0.0,
            trim_rad,
        };
        m.liquids
            .at(m.solid, loading.displacement_t, &att)
            .map_err(tank)
    };
    let mut l = loading.clone();
    l.gravity = at(0.0)?.gravity;
    for _ in 0..MAX_TRIM_PASSES {
        let up = upright_equilibrium_in(hull, &l, water).map_err(GzError::Upright)?;
        let s = at(up.position.trim_rad)?;
        let moved = (s.gravity - l.gravity).norm();
        if moved <= tol {
            return Ok((up, s.gravity.z + s.fsm_tm / l.displacement_t));
        }
        l.gravity = s.gravity;
    }
    Err(GzError::Upright(EquilibriumError::NoConvergence {
        heel_deg: 0.0,
        iterations: MAX_TRIM_PASSES,
        residual_volume_m3: 0.0,
        residual_lever_m: tol,
    }))
}

/// Refines the characteristic angles on the engine between the bracketing solved heels.
fn refine_angles(solver: &Solver, solved: &[Solved], curve: &mut GzCurve, opts: &GzOptions) {
    let heels: Vec<f64> = solved
        .iter()
        .map(|s| s.e.position.heel_rad.to_degrees())
        .collect();
    let nearest = |h: f64| -> &Solved {
        let i = heels
            .iter()
            .enumerate()
            .min_by(|a, b| (a.1 - h).abs().partial_cmp(&(b.1 - h).abs()).unwrap())
            .unwrap()
            .0;
        &solved[i]
    };
    let at = |h: f64| {
        let n = nearest(h);
        solver.solve(
            h,
            FloatingPosition {
                heel_rad: h.to_radians(),
                ..n.e.position
            },
            n.liquid.as_ref(),
        )
    };
    let first_pos = heels.iter().position(|h| *h >= 0.0);

    // Maximum GZ: successive parabolic interpolation on the engine through the largest
    // computed point and its neighbours, kept inside their bracket. The status set by the
    // curve from its points (found / at the end / no positive GZ / no positive heels) holds.
    if let Some(i0) = first_pos {
        let imax = (i0..heels.len())
            .max_by(|a, b| curve.gz_m[*a].partial_cmp(&curve.gz_m[*b]).unwrap())
            .unwrap();
        if imax > i0 && imax + 1 < heels.len() {
            let f = |h: f64| at(h).map(|e| solver.gz(&e)).unwrap_or(f64::NEG_INFINITY);
            let (lo, hi) = (heels[imax - 1], heels[imax + 1]);
            let mut pts = [
                (lo, curve.gz_m[imax - 1]),
                (heels[imax], curve.gz_m[imax]),
                (hi, curve.gz_m[imax + 1]),
            ];
            for _ in 0..12 {
                pts.sort_by(|a, b| a.0.partial_cmp(&b.0).unwrap());
                let [(x0, y0), (x1, y1), (x2, y2)] = pts;
                let num = (x1 - x0).powi(2) * (y1 - y2) - (x1 - x2).powi(2) * (y1 - y0);
                let den = (x1 - x0) * (y1 - y2) - (x1 - x2) * (y1 - y0);
                if den == 0.0 {
                    break;
                }
                let x = (x1 - 0.5 * num / den).clamp(lo, hi);
                let best = pts
                    .iter()
                    .copied()
                    .fold(
                        (f64::NAN, f64::NEG_INFINITY),
                        |b, p| if p.1 > b.1 { p } else { b },
                    );
                if (x - best.0).abs() < 1e-6 || pts.iter().any(|p| p.0 == x) {
                    break;
                }
                let y = f(x);
                // Replace the lowest of the three points.
                let k = (0..3)
                    .min_by(|a, b| pts[*a].1.partial_cmp(&pts[*b].1).unwrap())
                    .unwrap();
                pts[k] = (x, y);
            }
            let best = pts
                .iter()
                .copied()
                .fold(
                    (f64::NAN, f64::NEG_INFINITY),
                    |b, p| if p.1 > b.1 { p } else { b },
                );
            curve.angle_max_gz_deg = best.0;
            curve.max_gz_m = best.1;
        } else {
            curve.angle_max_gz_deg = heels[imax];
            curve.max_gz_m = curve.gz_m[imax];
        }
    }

    // First sign change of `f` at heels ≥ `from`, refined by Brent's method on the engine.
    let refine_root = |from: f64, values: &[f64], f: &dyn Fn(&Solved) -> f64| -> Option<f64> {
        let start = heels.iter().position(|h| *h >= from)?;
        for i in start + 1..heels.len() {
            if values[i - 1] < 0.0 && values[i] >= 0.0 || values[i - 1] > 0.0 && values[i] <= 0.0 {
                let g = |h: f64| at(h).map(|e| f(&e)).unwrap_or(f64::NAN);
                return brent(g, heels[i - 1], heels[i], 1e-6)
                    .ok()
                    .map(|r| r.x)
                    .or(Some(heels[i]));
            }
        }
        None
    };
    // Heel at which points first reach the water (0 when already immersed upright).
    let immersion = |pts: &[Point3<f64>]| -> Option<f64> {
        let f = |s: &Solved| -solver.lowest(s, pts.iter().copied());
        let values: Vec<f64> = solved.iter().map(f).collect();
        let i0 = heels.iter().position(|h| *h >= 0.0)?;
        if heels[i0] == 0.0 && values[i0] >= 0.0 {
            return Some(0.0);
        }
        refine_root(0.0, &values, &f)
    };

    // Vanishing stability: first GZ root beyond the maximum.
    let gz = curve.gz_m.clone();
    curve.angle_vanishing_deg = refine_root(curve.angle_max_gz_deg, &gz, &|e| solver.gz(e));
    curve.set_vanishing_status();

    // Loll: GM ≤ 0 and GZ turning positive further out, refined on the engine.
    let loll = curve.loll_bracket().map(|(lo, hi)| {
        brent(
            |h| at(h).map(|e| solver.gz(&e)).unwrap_or(f64::NAN),
            lo,
            hi,
            1e-6,
        )
        .map(|r| r.x)
        .unwrap_or(hi)
    });
    curve.set_loll(loll);

    let status = |a: Option<f64>| match a {
        Some(0.0) => ImmersionStatus::ImmersedUpright,
        Some(_) => ImmersionStatus::Found,
        None => ImmersionStatus::NotReached,
    };
    // Deck edge: lowest deck point reaches the water.
    if !opts.deck_points.is_empty() {
        curve.deck_edge_immersion_deg = immersion(&opts.deck_points);
        curve.deck_edge_immersion_status = status(curve.deck_edge_immersion_deg);
    } else {
        curve.deck_edge_immersion_deg = None;
        curve.deck_edge_immersion_status = ImmersionStatus::NoDeckEdge;
    }

    // Down-flooding: the first opening to reach the water at a positive heel.
    let mut best: Option<(f64, String)> = None;
    for o in &opts.openings {
        if let Some(a) = immersion(&[Point3::from(o.point)]) {
            if best.as_ref().is_none_or(|b| a < b.0) {
                best = Some((a, o.name.clone()));
            }
        }
    }
    if let Some((a, n)) = best {
        curve.downflooding_deg = Some(a);
        curve.downflooding_opening = Some(n);
    }
    curve.downflooding_status = if opts.openings.is_empty() {
        ImmersionStatus::NoOpenings
    } else {
        status(curve.downflooding_deg)
    };
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hydrostatics::testing::simple_box;

    const L: f64 = 100.0;
    const B: f64 = 20.0;
    const D: f64 = 10.0;
    const T: f64 = 5.0;
    const KG: f64 = 6.0;

    fn box_loading(tcg: f64) -> Loading {
        Loading {
            displacement_t: L * B * T,
            water_density_t_m3: 1.0,
            gravity: Point3::new(50.0, tcg, KG),
            deck_immersion_allowed: false,
        }
    }

    fn box_options(heels: Vec<f64>) -> GzOptions {
        let h = 0.5 * B;
        let deck_points = vec![
            Point3::new(0.0, h, D),
            Point3::new(L, h, D),
            Point3::new(0.0, -h, D),
            Point3::new(L, -h, D),
        ];
        GzOptions {
            heels_deg: heels,
            free_trim: true,
            max_step_deg: 2.0,
            deck_points,
            openings: vec![],
            water: Default::default(),
        }
    }

    /// Independent 2-D reference: rectangle section heeled by φ, waterline found by bisection
    /// on the clipped area, GZ from the clipped polygon's centroid.
    fn section_gz(phi: f64) -> f64 {
        let h = 0.5 * B;
        let rect = [(-h, 0.0), (h, 0.0), (h, D), (-h, D)];
        let (s, c) = phi.sin_cos();
        // Earth coordinates (y to port, z up) of the heeled section: starboard down for φ > 0.
        let rot: Vec<(f64, f64)> = rect
            .iter()
            .map(|&(y, z)| (c * y - s * z, s * y + c * z))
            .collect();
        let clip = |level: f64| -> (f64, f64) {
            let mut out = Vec::new();
            for k in 0..rot.len() {
                let a = rot[k];
                let b = rot[(k + 1) % rot.len()];
                let (ia, ib) = (a.1 < level, b.1 < level);
                if ia {
                    out.push(a);
                }
                if ia != ib {
                    let t = (level - a.1) / (b.1 - a.1);
                    out.push((a.0 + t * (b.0 - a.0), level));
                }
            }
            let (mut area, mut my) = (0.0, 0.0);
            for k in 0..out.len() {
                let (p, q) = (out[k], out[(k + 1) % out.len()]);
                let cr = p.0 * q.1 - q.0 * p.1;
                area += 0.5 * cr;
                my += cr * (p.0 + q.0) / 6.0;
            }
            (area, my / area)
        };
        let (mut lo, mut hi) = (-2.0 * D, 2.0 * D);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if clip(mid).0 < B * T {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let yb = clip(0.5 * (lo + hi)).1;
        let yg = c * 0.0 - s * KG;
        yg - yb
    }

    #[test]
    fn box_barge_matches_wall_sided_formula_then_exact_section() {
        let hull = HullModel::new(&simple_box(L, B, D), L, B, D);
        let heels: Vec<f64> = (0..=90).map(|i| i as f64).collect();
        let r = gz_curve(&hull, &box_loading(0.0), &box_options(heels)).unwrap();
        let bm = B * B / (12.0 * T);
        let gm = T / 2.0 + bm - KG;
        assert!((r.curve.gm_m - gm).abs() < 1e-9 * gm);
        let deck_edge = (2.0 * (D - T) / B).atan().to_degrees();
        for (h, gz) in r.curve.heel_deg.iter().zip(&r.curve.gz_m) {
            let phi = h.to_radians();
            if *h <= deck_edge {
                let wall = phi.sin() * (gm + 0.5 * bm * phi.tan().powi(2));
                assert!(
                    (gz - wall).abs() < 1e-6,
                    "heel {h}: {gz} vs wall-sided {wall}"
                );
            }
            let exact = section_gz(phi);
            assert!(
                (gz - exact).abs() < 1e-6,
                "heel {h}: {gz} vs section {exact}"
            );
        }
        assert!((r.curve.deck_edge_immersion_deg.unwrap() - deck_edge).abs() < 1e-5);
        // Maximum and vanishing angle, refined on the engine, against the 2-D section.
        let (mut a, mut b) = (30.0f64, 60.0f64);
        for _ in 0..100 {
            let (c, d) = (a + (b - a) / 3.0, b - (b - a) / 3.0);
            if section_gz(c.to_radians()) > section_gz(d.to_radians()) {
                b = d;
            } else {
                a = c;
            }
        }
        assert!(
            (r.curve.angle_max_gz_deg - a).abs() < 2e-3,
            "max at {} vs {a}",
            r.curve.angle_max_gz_deg
        );
        assert!((r.curve.max_gz_m - section_gz(a.to_radians())).abs() < 1e-7);
        let (mut lo, mut hi) = (60.0f64, 90.0f64);
        if section_gz(hi.to_radians()) < 0.0 {
            for _ in 0..100 {
                let m = 0.5 * (lo + hi);
                if section_gz(m.to_radians()) > 0.0 {
                    lo = m
                } else {
                    hi = m
                }
            }
            assert!((r.curve.angle_vanishing_deg.unwrap() - lo).abs() < 1e-4);
        }
        // Free trim stays level for a box loaded at mid-length.
        assert!(r.curve.trim_m.iter().all(|t| t.abs() < 1e-7));
    }

    #[test]
    fn both_sides_symmetric_and_tcg_breaks_symmetry() {
        let hull = HullModel::new(&simple_box(L, B, D), L, B, D);
        let heels: Vec<f64> = (-60..=60).step_by(5).map(|i| i as f64).collect();
        let sym = gz_curve(&hull, &box_loading(0.0), &box_options(heels.clone())).unwrap();
        for (h, gz) in sym.curve.heel_deg.iter().zip(&sym.curve.gz_m) {
            let mirror = sym.curve.gz_at_deg(-h).unwrap();
            assert!((gz + mirror).abs() < 1e-9, "heel {h}");
        }
        // G 0.5 m to port: GZ(φ) = GZ_sym(φ) + tcg·cos φ exactly for this prismatic box.
        let asym = gz_curve(&hull, &box_loading(0.5), &box_options(heels)).unwrap();
        for ((h, a), s) in asym
            .curve
            .heel_deg
            .iter()
            .zip(&asym.curve.gz_m)
            .zip(&sym.curve.gz_m)
        {
            let expect = s + 0.5 * h.to_radians().cos();
            assert!((a - expect).abs() < 1e-9, "heel {h}: {a} vs {expect}");
        }
    }

    #[test]
    fn cannot_carry_more_than_the_hull_holds() {
        let hull = HullModel::new(&simple_box(L, B, D), L, B, D);
        let mut l = box_loading(0.0);
        l.displacement_t = 1.01 * L * B * D;
        let e = gz_curve(&hull, &l, &box_options(vec![0.0, 10.0])).unwrap_err();
        assert!(
            matches!(e, GzError::Upright(EquilibriumError::CannotCarry { .. })),
            "{e}"
        );
    }
}
