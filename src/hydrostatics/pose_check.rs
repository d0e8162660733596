//! A converged equilibrium is not yet a floating position of the hull: every solved pose is
//! checked against the hull before it is used.
//!
//! * Every pose (any heel, calm water or a wave): finite; the hull pierces the surface (a
//!   waterplane of positive area: neither clear of the water nor under it); and the trim
//!   (the difference of the drafts at the perpendiculars, Lpp·tan θ) is at most the diagonal
//!   of the hull's cross-section, the most a section can extend vertically at any heel: a
//!   larger trim alone would take one end wholly out of the water or under it, which is no
//!   ship floating lengthwise (the spurious roots of the balance stand the ship on an end).
//!   Heeled poses may immerse the deck edge, and at deep drafts a whole end: that is what a
//!   GZ curve is for.
//! * Upright in calm water, in addition: the waterline at each perpendicular lies above the
//!   baseline (draft ≥ 0: the keel stays in the water at the ends), and nowhere along the
//!   length above the top of the hull's section (the deck stays dry: checked at the
//!   perpendiculars and at the stations of [`HullModel::deck_profile_m`], so a dip of the
//!   sheer counts too), unless the condition says the deck may immerse. This bounds the trim
//!   to what the hull can float at.

use super::integrals::WettedIntegrals;
use super::model::HullModel;
use super::pose::FloatingPosition;
use std::f64::consts::FRAC_PI_2;
use std::fmt;

/// Relative tolerance (of Lpp) on the end-draft limits: rounding only.
const ROUNDING: f64 = 1e-9;

/// A perpendicular.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum End {
    Aft,
    Fwd,
}

impl fmt::Display for End {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            End::Aft => "the AP",
            End::Fwd => "the FP",
        })
    }
}

/// A place along the hull.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Station {
    Ap,
    Fp,
    /// x from the AP, m.
    X(f64),
}

impl Station {
    pub fn at(x_m: f64, lpp_m: f64) -> Self {
        if x_m == 0.0 {
            Station::Ap
        } else if x_m == lpp_m {
            Station::Fp
        } else {
            Station::X(x_m)
        }
    }
}

impl fmt::Display for Station {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Station::Ap => f.write_str("the AP"),
            Station::Fp => f.write_str("the FP"),
            Station::X(x) => write!(f, "x = {x:.3} m from the AP"),
        }
    }
}

/// Why a solved pose is not a floating position of the hull.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PoseDefect {
    #[error("the position is not finite (depth {depth_m:.3} m, trim angle {trim_rad:.4} rad)")]
    NotFinite { depth_m: f64, trim_rad: f64 },
    #[error("there is no waterplane: the hull is clear of the water or entirely under it")]
    NoWaterplane,
    #[error(
        "the trim would be {trim_m:.3} m (angle {trim_deg:.2}°), more than the {limit_m:.3} m \
         a section of this hull extends at any heel: the ship would stand on an end instead \
         of floating lengthwise"
    )]
    TrimImplausible {
        trim_m: f64,
        trim_deg: f64,
        limit_m: f64,
    },
    #[error(
        "the waterline at {end} lies {:.3} m below the baseline (draft {draft_m:.3} m there): \
         the keel at that end is out of the water", -draft_m
    )]
    BelowBaseline { end: End, draft_m: f64 },
    #[error(
        "the waterline at {at} is at {draft_m:.3} m, above the top of the hull there \
         ({deck_m:.3} m): the deck would be under water"
    )]
    AboveDeck {
        at: Station,
        draft_m: f64,
        deck_m: f64,
    },
}

/// Drafts at the AP and at the FP (body z of the waterplane on the centreline there).
pub fn end_drafts(hull: &HullModel, pos: &FloatingPosition) -> (f64, f64) {
    let pl = pos.placement(hull.reference());
    (pl.draft_at(0.0), pl.draft_at(hull.lpp_m))
}

/// The checks every pose must pass (first bullet of the module docs).
pub(crate) fn check_floating(
    hull: &HullModel,
    pos: &FloatingPosition,
    ints: &WettedIntegrals,
) -> Result<(), PoseDefect> {
    if !(pos.depth_m.is_finite() && pos.trim_rad.is_finite() && pos.heel_rad.is_finite()) {
        return Err(PoseDefect::NotFinite {
            depth_m: pos.depth_m,
            trim_rad: pos.trim_rad,
        });
    }
    if !(ints.waterplane_area_m2 > 0.0 && ints.volume_m3 > 0.0) {
        return Err(PoseDefect::NoWaterplane);
    }
    check_trim(hull, pos)
}

/// The trim at most the diagonal of the hull's cross-section (module docs).
fn check_trim(hull: &HullModel, pos: &FloatingPosition) -> Result<(), PoseDefect> {
    let trim_m = hull.lpp_m * pos.trim_rad.tan();
    if !(pos.trim_rad.abs() < FRAC_PI_2 && trim_m.abs() <= hull.section_diagonal_m) {
        return Err(PoseDefect::TrimImplausible {
            trim_m,
            trim_deg: pos.trim_rad.to_degrees(),
            limit_m: hull.section_diagonal_m,
        });
    }
    Ok(())
}

/// The upright checks in calm water: those of [`check_floating`] and the end drafts (second
/// bullet of the module docs), the end drafts before the trim so that the message names
/// the end that leaves the hull.
pub fn check_upright(
    hull: &HullModel,
    pos: &FloatingPosition,
    ints: &WettedIntegrals,
    deck_immersion_allowed: bool,
) -> Result<(), PoseDefect> {
    if !(pos.depth_m.is_finite() && pos.trim_rad.is_finite()) {
        return Err(PoseDefect::NotFinite {
            depth_m: pos.depth_m,
            trim_rad: pos.trim_rad,
        });
    }
    check_end_drafts(hull, pos, deck_immersion_allowed)?;
    check_floating(hull, pos, ints)
}

/// Smallest height of the top of the hull above the upright waterline, over the deck
/// profile, and where (negative: the deck is under water there).
pub fn deck_margin(hull: &HullModel, pos: &FloatingPosition) -> (f64, Station, f64) {
    let pl = pos.placement(hull.reference());
    hull.deck_profile_m
        .iter()
        .map(|&[x, top]| {
            let d = pl.draft_at(x);
            (top - d, Station::at(x, hull.lpp_m), d)
        })
        .fold((f64::INFINITY, Station::Ap, f64::NAN), |m, s| {
            if s.0 < m.0 || s.0.is_nan() {
                s
            } else {
                m
            }
        })
}

/// The waterline above the baseline at both perpendiculars and below the top of the hull
/// along the whole length.
pub(crate) fn check_end_drafts(
    hull: &HullModel,
    pos: &FloatingPosition,
    deck_immersion_allowed: bool,
) -> Result<(), PoseDefect> {
    let (aft, fwd) = end_drafts(hull, pos);
    let not_finite = || PoseDefect::NotFinite {
        depth_m: pos.depth_m,
        trim_rad: pos.trim_rad,
    };
    for (end, draft_m) in [(End::Aft, aft), (End::Fwd, fwd)] {
        if !draft_m.is_finite() {
            return Err(not_finite());
        }
        if draft_m < -ROUNDING * hull.lpp_m {
            return Err(PoseDefect::BelowBaseline { end, draft_m });
        }
    }
    if !deck_immersion_allowed {
        let (margin, at, draft_m) = deck_margin(hull, pos);
        if margin.is_nan() {
            return Err(not_finite());
        }
        if margin < -ROUNDING * hull.lpp_m {
            return Err(PoseDefect::AboveDeck {
                at,
                draft_m,
                deck_m: draft_m + margin,
            });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hydrostatics::testing::simple_box;

    fn boxh() -> HullModel {
        HullModel::new(&simple_box(100.0, 20.0, 10.0), 100.0, 20.0, 10.0)
    }

    #[test]
    fn deck_heights_at_the_ends_of_a_box_are_its_depth() {
        let h = boxh();
        assert!(h.deck_profile_m.iter().all(|p| p[1] == 10.0));
        assert_eq!(h.deck_profile_m.first().unwrap()[0], 0.0);
        assert_eq!(h.deck_profile_m.last().unwrap()[0], 100.0);
    }

    /// A deck that dips amidships (the box's deck vertex row at mid-length lowered to 8 m):
    /// a waterline above the dip is refused there, one below it is not.
    #[test]
    fn a_dip_of_the_sheer_amidships_counts() {
        let mut m = crate::geometry::primitives::box_mesh(100.0, 20.0, 10.0, 4, 2, 2);
        for v in &mut m.vertices {
            if v.z == 10.0 && v.x == 50.0 {
                v.z = 8.0;
            }
        }
        let h = HullModel::new(&m, 100.0, 20.0, 10.0);
        let pos = FloatingPosition::upright(9.0);
        let e = check_upright(&h, &pos, &h.prepared.integrate(&pos), false).unwrap_err();
        assert!(
            matches!(e, PoseDefect::AboveDeck { at: Station::X(x), deck_m, .. }
                if (x - 50.0).abs() < 1.0 && deck_m < 8.1),
            "{e}"
        );
        let low = FloatingPosition::upright(7.9);
        assert_eq!(
            check_upright(&h, &low, &h.prepared.integrate(&low), false),
            Ok(())
        );
    }

    #[test]
    fn upright_box_limits_are_keel_and_deck_at_the_ends() {
        let h = boxh();
        let ok = |draft: f64, trim: f64| {
            let pos = FloatingPosition::from_draft(draft, trim, 100.0);
            check_upright(&h, &pos, &h.prepared.integrate(&pos), false)
        };
        assert_eq!(ok(5.0, 0.0), Ok(()));
        assert_eq!(
            ok(5.0, 10.0),
            Ok(()),
            "0 m aft, 10 m forward: both limits touched"
        );
        assert!(matches!(
            ok(5.0, 10.2),
            Err(PoseDefect::BelowBaseline { end: End::Aft, .. })
        ));
        assert!(matches!(
            ok(6.0, 9.0),
            Err(PoseDefect::AboveDeck {
                at: Station::Fp,
                ..
            })
        ));
        let e = ok(5.0, 1e6).unwrap_err();
        assert!(e.to_string().contains("below the baseline"), "{e}");
        let pos = FloatingPosition::from_draft(6.0, 9.0, 100.0);
        assert_eq!(
            check_upright(&h, &pos, &h.prepared.integrate(&pos), true),
            Ok(())
        );
        let dry = FloatingPosition::upright(-1.0);
        assert!(matches!(
            check_upright(&h, &dry, &h.prepared.integrate(&dry), false),
            Err(PoseDefect::BelowBaseline { draft_m, .. }) if draft_m == -1.0
        ));
        let heeled_dry = FloatingPosition {
            heel_rad: 0.3,
            trim_rad: 0.0,
            depth_m: -12.0,
        };
        assert_eq!(
            check_floating(&h, &heeled_dry, &h.prepared.integrate(&heeled_dry)),
            Err(PoseDefect::NoWaterplane)
        );
    }

    /// The box's section diagonal is √(20² + 10²) = 22.36 m: a heeled box trimmed by less
    /// floats; one standing on its end (trim angle 80°) does not.
    #[test]
    fn a_box_standing_on_its_end_does_not_float_lengthwise() {
        let h = boxh();
        assert!((h.section_diagonal_m - 500f64.sqrt()).abs() < 1e-12);
        let pose = |trim_rad: f64, depth_m: f64| FloatingPosition {
            heel_rad: 1.0,
            trim_rad,
            depth_m,
        };
        let ok = |p: FloatingPosition| check_floating(&h, &p, &h.prepared.integrate(&p));
        assert_eq!(ok(pose(0.0, 3.0)), Ok(()));
        assert_eq!(ok(pose((22.0f64 / 100.0).atan(), 3.0)), Ok(()));
        let e = ok(pose(80f64.to_radians(), 0.0)).unwrap_err();
        assert!(matches!(e, PoseDefect::TrimImplausible { .. }), "{e}");
    }
}
