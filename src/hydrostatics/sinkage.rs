//! Robust one-dimensional solves of the equilibrium.
//!
//! * Sinkage at a held heel and trim: the immersed volume V(d) is continuous and
//!   non-decreasing in the depth d of the reference point (dV/dd = A_W ≥ 0), zero when the
//!   hull is clear of the water and the whole capacity when it is under it, so a root of
//!   V(d) = V_t always lies between the two. Newton's method with dV/dd = A_W is kept inside
//!   a bracket that always holds the root and falls back to bisection whenever a step would
//!   leave it or does not halve the previous one; it cannot fail on a closed hull.
//! * Trim at a held heel: with the sinkage solved exactly for every trim, the longitudinal
//!   lever f₂(θ) = V·(X_B − X_G) grows with bow-down trim at the rate V·GM_L > 0, so its root
//!   is bracketed by stepping outward from a guess and found by Brent's method.

use super::equilibrium::{Equilibrium, EquilibriumError, Problem};
use super::integrals::WettedIntegrals;
use super::pose::FloatingPosition;
use crate::numeric::brent;
use std::cell::Cell;

/// Iterations of the bracketed sinkage solve (bisection alone needs ~50 from the whole hull).
const MAX_SINKAGE_ITERATIONS: usize = 200;
/// Largest |trim| the trim search looks at, rad (60°: beyond, no ship floats lengthwise).
const MAX_TRIM_RAD: f64 = 1.047_197_551_196_597_7;

/// Lowest and highest earth height, relative to the reference point, of the hull's vertices
/// at this heel and trim (depth 0).
fn earth_z_extent(p: &Problem, heel_rad: f64, trim_rad: f64) -> (f64, f64) {
    let r = FloatingPosition {
        heel_rad,
        trim_rad,
        depth_m: 0.0,
    }
    .rotation();
    p.hull
        .vertices()
        .iter()
        .map(|v| r[(2, 0)] * v[0] + r[(2, 1)] * v[1] + r[(2, 2)] * v[2])
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), z| {
            (lo.min(z), hi.max(z))
        })
}

/// Sinkage at held heel and trim, from `depth_guess_m` (any value; a good one saves work).
pub fn solve_sinkage(
    p: &Problem,
    heel_rad: f64,
    trim_rad: f64,
    depth_guess_m: f64,
) -> Result<Equilibrium, EquilibriumError> {
    let vt = p.target.volume_m3;
    if vt.is_nan() || vt <= 0.0 {
        return Err(EquilibriumError::NonPositive { volume_m3: vt });
    }
    let (zlo, zhi) = earth_z_extent(p, heel_rad, trim_rad);
    let amp = p.water.max_elevation_m();
    let span = (zhi - zlo).max(1e-9);
    // Depth at which the hull is clear of the water (V = 0) and under it (V = capacity).
    let (mut lo, mut hi) = (zlo - amp - 1e-9 * span, zhi + amp + 1e-9 * span);
    let (mut lo_seen, mut hi_seen) = (false, false);
    let tol = p.settings.volume_rel_tol * vt;
    let x_tol = 4.0 * f64::EPSILON * (lo.abs().max(hi.abs()) + span);
    let at = |d: f64| {
        let pos = FloatingPosition {
            heel_rad,
            trim_rad,
            depth_m: d,
        };
        (pos, p.hull.integrate_in(&pos, p.water))
    };
    let mut x = if depth_guess_m.is_finite() {
        depth_guess_m.clamp(lo, hi)
    } else {
        0.5 * (lo + hi)
    };
    let mut dx = hi - lo;
    let mut best: Option<(f64, FloatingPosition, WettedIntegrals)> = None;
    for it in 1..=MAX_SINKAGE_ITERATIONS {
        let (pos, ints) = at(x);
        let f = ints.volume_m3 - vt;
        if !f.is_finite() {
            break;
        }
        if best.as_ref().is_none_or(|b| f.abs() < b.0.abs()) {
            best = Some((f, pos, ints));
        }
        if f.abs() <= tol && ints.volume_m3 > 0.0 {
            return Ok(sinkage_result(pos, ints, it, f));
        }
        if f < 0.0 {
            lo = x;
            lo_seen = true;
        } else {
            hi = x;
            hi_seen = true;
        }
        if hi - lo <= x_tol {
            // The bracket has shrunk to rounding: either the presumed end was wrong (the
            // hull cannot carry the volume in this water) or this is the best f64 can do.
            if !hi_seen {
                let (pos, i) = at(hi);
                let f = i.volume_m3 - vt;
                if f < 0.0 {
                    return Err(EquilibriumError::CannotCarry {
                        needed_m3: vt,
                        capacity_m3: i.volume_m3,
                    });
                }
                if best.as_ref().is_none_or(|b| f.abs() < b.0.abs()) {
                    best = Some((f, pos, i));
                }
                hi_seen = true;
            }
            let (f, pos, ints) = best.expect("evaluated");
            if lo_seen && hi_seen && f.abs() <= 1e3 * tol {
                return Ok(sinkage_result(pos, ints, it, f));
            }
            break;
        }
        let aw = ints.waterplane_area_m2;
        let newton = x - f / aw;
        let dx_old = std::mem::replace(&mut dx, (newton - x).abs());
        x = if aw > 0.0 && newton > lo && newton < hi && 2.0 * dx <= dx_old {
            newton
        } else {
            dx = 0.5 * (hi - lo);
            0.5 * (lo + hi)
        };
    }
    let f = best.map(|b| b.0).unwrap_or(f64::NAN);
    Err(EquilibriumError::NoConvergence {
        heel_deg: heel_rad.to_degrees(),
        iterations: MAX_SINKAGE_ITERATIONS,
        residual_volume_m3: f,
        residual_lever_m: 0.0,
    })
}

fn sinkage_result(
    position: FloatingPosition,
    integrals: WettedIntegrals,
    iterations: usize,
    f: f64,
) -> Equilibrium {
    Equilibrium {
        position,
        integrals,
        iterations,
        residual_volume_m3: f,
        residual_lever_m: 0.0,
    }
}

/// Earth-frame longitudinal lever X_B − X_G of a solved sinkage, m.
pub fn lever_m(p: &Problem, e: &Equilibrium) -> f64 {
    let g = e
        .position
        .placement(p.hull.reference)
        .to_earth(&p.target.gravity);
    e.integrals.centroid().x - g.x
}

/// Free trim at `heel_rad` by the nested solve: the sinkage exactly at every trim, the lever's
/// root in trim bracketed outward from `guess` (or inside `bracket_rad` when given) and found
/// by Brent's method.
pub fn solve_trim_nested(
    p: &Problem,
    heel_rad: f64,
    guess: FloatingPosition,
    bracket_rad: Option<(f64, f64)>,
) -> Result<Equilibrium, EquilibriumError> {
    let depth = Cell::new(guess.depth_m);
    let evaluations = Cell::new(0usize);
    let solve = |trim: f64| -> Result<(Equilibrium, f64), EquilibriumError> {
        let e = solve_sinkage(p, heel_rad, trim, depth.get())?;
        depth.set(e.position.depth_m);
        evaluations.set(evaluations.get() + e.iterations);
        let l = lever_m(p, &e);
        Ok((e, l))
    };
    let fail = |lever: f64| EquilibriumError::NoConvergence {
        heel_deg: heel_rad.to_degrees(),
        iterations: evaluations.get(),
        residual_volume_m3: 0.0,
        residual_lever_m: lever,
    };
    let (mut a, mut b) = match bracket_rad {
        Some(br) => br,
        None => {
            let t0 = guess.trim_rad.clamp(-MAX_TRIM_RAD, MAX_TRIM_RAD);
            let (_, l0) = solve(t0)?;
            if l0 == 0.0 {
                (t0, t0)
            } else {
                // The lever grows with bow-down trim: step against its sign.
                let dir = -l0.signum();
                let mut step = 0.01;
                let mut prev = t0;
                loop {
                    let t = (t0 + dir * step).clamp(-MAX_TRIM_RAD, MAX_TRIM_RAD);
                    let (_, l) = solve(t)?;
                    if l.signum() != l0.signum() {
                        break if t < prev { (t, prev) } else { (prev, t) };
                    }
                    if t.abs() >= MAX_TRIM_RAD {
                        return Err(fail(l));
                    }
                    prev = t;
                    step *= 2.0;
                }
            }
        }
    };
    if a > b {
        std::mem::swap(&mut a, &mut b);
    }
    let lever_tol = p.settings.lever_tol_m;
    let mut last_err = None;
    let root = brent(
        |t| match solve(t) {
            Ok((_, l)) => l,
            Err(e) => {
                last_err = Some(e);
                f64::NAN
            }
        },
        a,
        b,
        1e-14,
    );
    if let Some(e) = last_err {
        return Err(e);
    }
    let t = match root {
        Ok(r) => r.x,
        Err(_) => return Err(fail(f64::NAN)),
    };
    let (mut e, l) = solve(t)?;
    if l.abs() > lever_tol * 1e3 || !l.is_finite() {
        return Err(fail(l));
    }
    e.residual_lever_m = l;
    e.iterations = evaluations.get();
    Ok(e)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hydrostatics::equilibrium::{SolverSettings, Target};
    use crate::hydrostatics::testing::simple_box;
    use crate::hydrostatics::water::Water;
    use crate::hydrostatics::PreparedHull;
    use nalgebra::Point3;

    /// What a [`Problem`] on the 100 × 20 × 10 m box borrows: the hull, the target (the
    /// volume of `draft` at even keel, G at `lcg`, KG 4 m) and the settings.
    struct BoxParts {
        hull: PreparedHull,
        target: Target,
        settings: SolverSettings,
    }

    impl BoxParts {
        fn new(draft: f64, lcg: f64) -> Self {
            Self {
                hull: PreparedHull::new(
                    &simple_box(100.0, 20.0, 10.0),
                    Point3::new(50.0, 0.0, 0.0),
                ),
                target: Target {
                    volume_m3: 100.0 * 20.0 * draft,
                    gravity: Point3::new(lcg, 0.0, 4.0),
                },
                settings: SolverSettings::for_length(100.0),
            }
        }

        fn problem(&self) -> Problem<'_> {
            Problem {
                hull: &self.hull,
                target: &self.target,
                settings: &self.settings,
                length_m: 100.0,
                water: &Water::Calm,
            }
        }
    }

    /// A trimmed box: the immersed volume is the prism B·L·T at the draft T at Lpp/2 while
    /// the waterline stays between keel and deck at both ends, so depth = T·cos θ exactly.
    #[test]
    fn sinkage_of_a_trimmed_box_from_any_guess() {
        let parts = BoxParts::new(4.0, 50.0);
        let p = parts.problem();
        let theta = (3.0f64 / 100.0).atan();
        for guess in [-50.0, 0.0, 4.0, 9.9, 1e6, f64::NAN] {
            let e = solve_sinkage(&p, 0.0, theta, guess).unwrap();
            assert!(
                (e.position.depth_m - 4.0 * theta.cos()).abs() < 1e-9,
                "guess {guess}: depth {}",
                e.position.depth_m
            );
            assert!(e.residual_volume_m3.abs() <= 1e-11 * parts.target.volume_m3);
        }
        // Heeled 10° (waterline on both sides: 10·tan 10° < 4 m): the section B × T_c with
        // the centreline draft T_c = depth/cos φ, so depth = T·cos φ again.
        let phi = 10f64.to_radians();
        let e = solve_sinkage(&p, phi, 0.0, 0.0).unwrap();
        assert!((e.position.depth_m - 4.0 * phi.cos()).abs() < 1e-9);
    }

    #[test]
    fn sinkage_refuses_more_than_the_hull_holds() {
        let parts = BoxParts::new(10.5, 50.0);
        let p = parts.problem();
        assert!(matches!(
            solve_sinkage(&p, 0.0, 0.0, 5.0),
            Err(EquilibriumError::CannotCarry { .. })
        ));
    }

    /// Box with G aft of mid-length: the free-trim balance puts the trapezoid's centroid
    /// under G, x_B = L·(T_a + 2T_f)/(3(T_a + T_f)) with T_a + T_f = 2T (KG enters through
    /// the trim angle: the balance is on the earth vertical through G).
    #[test]
    fn nested_trim_balances_a_box_with_g_off_centre() {
        let parts = BoxParts::new(5.0, 45.0);
        let p = parts.problem();
        let e = solve_trim_nested(&p, 0.0, FloatingPosition::upright(5.0), None).unwrap();
        assert!(lever_m(&p, &e).abs() < 1e-9);
        let pl = e.position.placement(parts.hull.reference);
        let b = pl.to_body(&e.integrals.centroid());
        let g = pl.to_earth(&parts.target.gravity);
        assert!((e.integrals.centroid().x - g.x).abs() < 1e-9);
        let (ta, tf) = (pl.draft_at(0.0), pl.draft_at(100.0));
        assert!((0.5 * (ta + tf) - 5.0).abs() < 1e-9, "{ta} {tf}");
        let xb = 100.0 * (ta + 2.0 * tf) / (3.0 * (ta + tf));
        assert!((b.x - xb).abs() < 1e-6, "{} vs {xb}", b.x);
        assert!(tf < ta, "G aft: trimmed by the stern");
    }
}
