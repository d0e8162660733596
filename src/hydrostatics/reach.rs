//! The upright free-trim balance in calm water, checked against the hull, and the range of
//! LCG the hull can balance at a displacement when the balance is refused.
//!
//! Reachable range: at a displacement, trim θ is admissible while the waterline at both
//! perpendiculars stays between the baseline and the top of the hull there
//! ([`super::pose_check`]). With the sinkage solved exactly at each trim, the end drafts are
//! monotone in θ (the waterline turns about the centre of flotation), so the admissible trims
//! form one interval [θ_aft, θ_fwd] around even keel, whose ends are found by Brent's method
//! on the smaller of the two end margins. The balance requires B on the earth vertical
//! through G: X_B(θ) = cos θ·(x_G − x_ref) + sin θ·z_G, so the LCG that balances at θ is
//! x_G(θ) = x_ref + (X_B(θ) − sin θ·z_G)/cos θ, and it grows with θ at the rate GM_L/cos θ·dθ.
//! The reachable LCG range is [x_G(θ_aft), x_G(θ_fwd)]; an LCG outside it has no admissible
//! balance, and one inside it is balanced by Brent's method on θ within the interval.

use super::equilibrium::{Equilibrium, EquilibriumError, Problem, SolverSettings, Target};
use super::model::HullModel;
use super::pose::FloatingPosition;
use super::pose_check::{check_upright, deck_margin, end_drafts, End, Station};
use super::sinkage::{solve_sinkage, solve_trim_nested};
use super::water::Water;
use crate::numeric::brent;
use std::cell::Cell;

/// The trims and LCGs at which a displacement floats upright inside the hull.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LcgReach {
    /// Most trim by the stern and by the bow (angles, bow down positive).
    pub trim_aft_rad: f64,
    pub trim_fwd_rad: f64,
    /// LCG from AP balancing at those trims.
    pub lcg_aft_m: f64,
    pub lcg_fwd_m: f64,
    /// What ends the interval by the stern and by the bow.
    pub aft_limit: Limit,
    pub fwd_limit: Limit,
}

/// An LCG no upright balance inside the hull can carry, with the range that can.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "LCG {lcg_m:.3} m lies {:.3} m {} of the LCB range the hull can reach at this \
     displacement: with the waterline inside the hull (above the baseline at both \
     perpendiculars, below the top of the hull along its length) and KG {kg_m:.3} m it \
     balances upright only for LCG \
     {lcg_min_m:.3} … {lcg_max_m:.3} m from AP, at trims {trim_min_m:.3} … {trim_max_m:.3} m; \
     beyond, {}",
    (lcg_m - lcg_max_m).max(lcg_min_m - lcg_m),
    if *lcg_m > *lcg_max_m { "forward" } else { "aft" },
    if *lcg_m > *lcg_max_m { fwd_limit } else { aft_limit }
)]
pub struct OutOfReach {
    pub lcg_m: f64,
    pub kg_m: f64,
    pub lcg_min_m: f64,
    pub lcg_max_m: f64,
    pub trim_min_m: f64,
    pub trim_max_m: f64,
    /// What stops the trim by the stern / by the bow.
    pub aft_limit: Limit,
    pub fwd_limit: Limit,
}

/// The condition that bounds the trim.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Limit {
    /// The keel at this perpendicular comes out of the water.
    KeelOut(End),
    /// The top of the hull reaches the water here.
    DeckUnder(Station),
}

impl std::fmt::Display for Limit {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Limit::KeelOut(e) => write!(f, "the keel at {e} comes out of the water"),
            Limit::DeckUnder(s) => write!(f, "the deck at {s} goes under water"),
        }
    }
}

/// The upright balance problem of a hull in calm water.
struct Upright<'a> {
    hull: &'a HullModel,
    problem: Problem<'a>,
    deck_immersion_allowed: bool,
}

impl Upright<'_> {
    /// Highest the waterline may reach anywhere.
    fn top(&self) -> f64 {
        if self.deck_immersion_allowed {
            self.hull.z_range_m.1
        } else {
            self.hull
                .deck_profile_m
                .iter()
                .map(|p| p[1])
                .fold(self.hull.depth_m, f64::max)
        }
    }

    /// The margins at a pose (≥ 0 inside), with the limit each one stands for: the keel at
    /// each perpendicular, and the deck along the length (or, when the deck may immerse, the
    /// top of the whole hull at the perpendiculars).
    fn margins(&self, pos: &FloatingPosition) -> Vec<(f64, Limit)> {
        let (aft, fwd) = end_drafts(self.hull, pos);
        let mut m = vec![
            (aft, Limit::KeelOut(End::Aft)),
            (fwd, Limit::KeelOut(End::Fwd)),
        ];
        if self.deck_immersion_allowed {
            let top = self.hull.z_range_m.1;
            m.push((top - aft, Limit::DeckUnder(Station::Ap)));
            m.push((top - fwd, Limit::DeckUnder(Station::Fp)));
        } else {
            let (d, at, _) = deck_margin(self.hull, pos);
            m.push((d, Limit::DeckUnder(at)));
        }
        m
    }

    fn lcg_balanced_m(&self, e: &Equilibrium) -> f64 {
        let th = e.position.trim_rad;
        let zg = self.problem.target.gravity.z - self.hull.reference().z;
        self.hull.reference().x + (e.integrals.centroid().x - th.sin() * zg) / th.cos()
    }

    /// The admissible trim interval and its LCGs.
    fn reach(&self) -> Result<LcgReach, EquilibriumError> {
        let p = &self.problem;
        let depth = Cell::new(0.5 * (self.hull.z_range_m.0 + self.hull.z_range_m.1));
        let at = |trim: f64| -> Result<Equilibrium, EquilibriumError> {
            let e = solve_sinkage(p, 0.0, trim, depth.get())?;
            depth.set(e.position.depth_m);
            Ok(e)
        };
        let level = at(0.0)?;
        check_upright(
            self.hull,
            &level.position,
            &level.integrals,
            self.deck_immersion_allowed,
        )
        .map_err(|defect| EquilibriumError::EvenKeelOutsideHull { defect })?;
        // Beyond this trim the end drafts differ by more than the hull is high.
        let cap = (1.01 * self.top() / self.hull.lpp_m).atan();
        let min_margin = |trim: f64| -> Result<(f64, Limit), EquilibriumError> {
            let e = at(trim)?;
            Ok(self.margins(&e.position).into_iter().fold(
                (f64::INFINITY, Limit::KeelOut(End::Aft)),
                |m, x| {
                    if x.0 < m.0 {
                        x
                    } else {
                        m
                    }
                },
            ))
        };
        let end = |sign: f64| -> Result<(f64, Limit), EquilibriumError> {
            // Even keel exactly at a limit (within the rounding the pose check allows).
            let level = min_margin(0.0)?;
            if level.0 <= 0.0 {
                return Ok((0.0, level.1));
            }
            let mut failure = None;
            let r = brent(
                |t| match min_margin(sign * t) {
                    Ok(m) => m.0,
                    Err(e) => {
                        failure = Some(e);
                        f64::NAN
                    }
                },
                0.0,
                cap,
                1e-13,
            );
            if let Some(e) = failure {
                return Err(e);
            }
            let t = r
                .map(|r| sign * r.x)
                .map_err(|_| EquilibriumError::NoConvergence {
                    heel_deg: 0.0,
                    iterations: 0,
                    residual_volume_m3: f64::NAN,
                    residual_lever_m: f64::NAN,
                })?;
            // Just inside the interval (Brent may stop on either side of the limit).
            let inside = t - sign * 1e-12;
            Ok((inside, min_margin(t)?.1))
        };
        let (trim_fwd_rad, fwd_limit) = end(1.0)?;
        let (trim_aft_rad, aft_limit) = end(-1.0)?;
        let lcg_fwd_m = self.lcg_balanced_m(&at(trim_fwd_rad)?);
        let lcg_aft_m = self.lcg_balanced_m(&at(trim_aft_rad)?);
        Ok(LcgReach {
            trim_aft_rad,
            trim_fwd_rad,
            lcg_aft_m,
            lcg_fwd_m,
            aft_limit,
            fwd_limit,
        })
    }
}

/// The upright free-trim balance in calm water, refused when it leaves the hull: Newton's
/// method from even keel first; when that fails or its pose is refused, the reachable range
/// decides: an LCG outside it is [`EquilibriumError::LcgOutOfReach`], one inside it is
/// balanced by the nested solve within the admissible trims.
pub fn upright_in_hull(
    hull: &HullModel,
    target: &Target,
    deck_immersion_allowed: bool,
) -> Result<Equilibrium, EquilibriumError> {
    let settings = SolverSettings::for_length(hull.lpp_m);
    let problem = Problem {
        hull: &hull.prepared,
        target,
        settings: &settings,
        length_m: hull.lpp_m,
        water: &Water::Calm,
    };
    let up = Upright {
        hull,
        problem,
        deck_immersion_allowed,
    };
    let p = &up.problem;
    let ok = |e: &Equilibrium| {
        check_upright(hull, &e.position, &e.integrals, deck_immersion_allowed).is_ok()
    };
    let level = solve_sinkage(p, 0.0, 0.0, 0.5 * (hull.z_range_m.0 + hull.z_range_m.1))?;
    if let Ok(e) = super::equilibrium::solve_at_heel(
        p,
        0.0,
        super::equilibrium::TrimMode::Free,
        level.position,
    ) {
        if ok(&e) {
            return Ok(e);
        }
    }
    let r = up.reach()?;
    let lcg = target.gravity.x;
    if !(r.lcg_aft_m..=r.lcg_fwd_m).contains(&lcg) {
        return Err(EquilibriumError::LcgOutOfReach(Box::new(OutOfReach {
            lcg_m: lcg,
            kg_m: target.gravity.z,
            lcg_min_m: r.lcg_aft_m,
            lcg_max_m: r.lcg_fwd_m,
            trim_min_m: hull.lpp_m * r.trim_aft_rad.tan(),
            trim_max_m: hull.lpp_m * r.trim_fwd_rad.tan(),
            aft_limit: r.aft_limit,
            fwd_limit: r.fwd_limit,
        })));
    }
    let e = solve_trim_nested(
        p,
        0.0,
        level.position,
        Some((r.trim_aft_rad, r.trim_fwd_rad)),
    )?;
    check_upright(hull, &e.position, &e.integrals, deck_immersion_allowed).map_err(|defect| {
        EquilibriumError::OutsideHull {
            heel_deg: 0.0,
            defect,
        }
    })?;
    Ok(e)
}

/// The reachable range at `target`'s displacement and KG (for messages and tests).
pub fn lcg_reach(
    hull: &HullModel,
    target: &Target,
    deck_immersion_allowed: bool,
) -> Result<LcgReach, EquilibriumError> {
    let settings = SolverSettings::for_length(hull.lpp_m);
    Upright {
        hull,
        problem: Problem {
            hull: &hull.prepared,
            target,
            settings: &settings,
            length_m: hull.lpp_m,
            water: &Water::Calm,
        },
        deck_immersion_allowed,
    }
    .reach()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hydrostatics::testing::simple_box;
    use nalgebra::Point3;

    /// Box L × B × D at mean draft T: the extreme bow-down trim has T_aft = 0 or
    /// T_fwd = D, i.e. trim t = 2·min(T, D − T); the trapezoid's centroid there is
    /// x_B = L·(T_a + 2T_f)/(3(T_a + T_f)), and x_G = x_ref + (X_B − sin θ·KG)/cos θ with
    /// X_B = cos θ·(x_B − x_ref) + sin θ·z_B, z_B the trapezoid's centroid height.
    #[test]
    fn box_reach_is_the_trapezoid_at_the_limit_trims() {
        let (l, b, d, t, kg) = (100.0, 20.0, 10.0, 3.0, 4.0);
        let hull = HullModel::new(&simple_box(l, b, d), l, b, d);
        let target = Target {
            volume_m3: l * b * t,
            gravity: Point3::new(50.0, 0.0, kg),
        };
        let r = lcg_reach(&hull, &target, false).unwrap();
        let trim = 2.0 * t.min(d - t);
        assert!((l * r.trim_fwd_rad.tan() - trim).abs() < 1e-6);
        assert!((l * r.trim_aft_rad.tan() + trim).abs() < 1e-6);
        assert_eq!(r.fwd_limit, Limit::KeelOut(End::Aft));
        assert_eq!(r.aft_limit, Limit::KeelOut(End::Fwd));
        // Triangle 0 … 2T over the length: centroid at 2L/3 and at height 2T/3 at x … in
        // the body frame: the prism's section is the triangle (0,0), (L,0), (L,2T).
        let th = r.trim_fwd_rad;
        let (xb, zb) = (2.0 * l / 3.0, 2.0 * t / 3.0);
        let xb_earth = th.cos() * (xb - 50.0) + th.sin() * zb;
        let lcg = 50.0 + (xb_earth - th.sin() * kg) / th.cos();
        assert!((r.lcg_fwd_m - lcg).abs() < 1e-6, "{} vs {lcg}", r.lcg_fwd_m);
        assert!((r.lcg_aft_m - (100.0 - lcg)).abs() < 1e-6);
        // Beyond it: refused with the distance; inside it: balanced.
        let far = Target {
            gravity: Point3::new(lcg + 5.0, 0.0, kg),
            ..target
        };
        let e = upright_in_hull(&hull, &far, false).unwrap_err();
        let msg = e.to_string();
        assert!(msg.contains("5.000 m forward of the LCB range"), "{msg}");
        assert!(
            msg.contains("the keel at the AP comes out of the water"),
            "{msg}"
        );
        let near = Target {
            gravity: Point3::new(lcg - 0.5, 0.0, kg),
            ..target
        };
        let e = upright_in_hull(&hull, &near, false).unwrap();
        assert!(check_upright(&hull, &e.position, &e.integrals, false).is_ok());
    }

    #[test]
    fn near_the_deck_the_reach_shrinks_to_even_keel() {
        let hull = HullModel::new(&simple_box(100.0, 20.0, 10.0), 100.0, 20.0, 10.0);
        let target = Target {
            volume_m3: 100.0 * 20.0 * 9.999,
            gravity: Point3::new(50.0, 0.0, 4.0),
        };
        assert!(upright_in_hull(&hull, &target, false).is_ok());
        let target = Target {
            gravity: Point3::new(70.0, 0.0, 4.0),
            ..target
        };
        let e = upright_in_hull(&hull, &target, false).unwrap_err();
        assert!(matches!(e, EquilibriumError::LcgOutOfReach(_)), "{e}");
    }
}
