//! Lateral windage area above a (trimmed) waterline (IS Code 2008 Part A 2.3.2: A and Z).
//!
//! The profile is a closed polygon in the ship's (x, z) plane. Measuring heights from the
//! waterline, h = z − z_wl(x) with z_wl(x) = T_aft + (T_fwd − T_aft)·x/Lpp, is a shear of unit
//! determinant, so area is unchanged and the area-mean of h is the centroid's height above the
//! waterline (IS Code 2008 Part A 2.3.2: A and its centroid at each condition's draught and trim).
//! The sheared polygon is clipped exactly by h ≥ 0 (Sutherland–Hodgman against one line, which is
//! exact for area and moments also for concave polygons).

use serde::Serialize;

use crate::geometry::silhouette::{silhouette_above, LateralWaterline};
use crate::geometry::Mesh;

/// Lateral windage area above the waterline and the height of its centroid above it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Windage {
    pub area_m2: f64,
    pub centroid_above_wl_m: f64,
}

/// Where a condition's A and Z come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum WindageSource {
    /// The condition's `windage_area_m2` and `windage_centroid_above_wl_m`.
    Given,
    /// As `Given`, with the keys listed in the ship file's `assumed`.
    Assumed,
    /// The ship's `[windage] profile` clipped at the waterline.
    Profile,
    /// The silhouette of the hull and the `[[superstructure]]` meshes above the waterline.
    Meshes,
}

impl WindageSource {
    /// Short description, for reports.
    pub fn describe(self) -> &'static str {
        match self {
            WindageSource::Given => "given in the condition",
            WindageSource::Assumed => "given in the condition, marked assumed",
            WindageSource::Profile => "[windage] profile at the waterline",
            WindageSource::Meshes => "computed from the hull and superstructure meshes",
        }
    }
}

/// A condition's windage and where it comes from.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SourcedWindage {
    pub windage: Windage,
    pub source: WindageSource,
}

/// Windage of the union of `meshes` (closed, ship frame) above the waterline through
/// `draft_aft_m` at x = 0 and `draft_fwd_m` at x = `lpp`: the exact lateral silhouette (see
/// `geometry::silhouette`), overlapping projections counted once.
pub fn windage_from_meshes(
    meshes: &[&Mesh],
    draft_aft_m: f64,
    draft_fwd_m: f64,
    lpp: f64,
) -> Windage {
    let s = silhouette_above(
        meshes,
        LateralWaterline {
            z_at_x0_m: draft_aft_m,
            slope: (draft_fwd_m - draft_aft_m) / lpp,
        },
    );
    Windage {
        area_m2: s.area_m2,
        centroid_above_wl_m: s.centroid_above_wl_m(),
    }
}

/// Clip `profile` (x, z) by the waterline through `draft_aft_m` at x = 0 and `draft_fwd_m` at
/// x = `lpp`. The profile may extend below the waterline; only the part above counts. With
/// nothing above the waterline the area is 0 and the centroid height is reported as 0.
pub fn windage_above_waterline(
    profile: &[(f64, f64)],
    draft_aft_m: f64,
    draft_fwd_m: f64,
    lpp: f64,
) -> Windage {
    let slope = (draft_fwd_m - draft_aft_m) / lpp;
    let sheared: Vec<(f64, f64)> = profile
        .iter()
        .map(|&(x, z)| (x, z - draft_aft_m - slope * x))
        .collect();
    let clipped = clip_above_zero(&sheared);
    let (area2, moment6) = signed_area_and_h_moment(&clipped);
    let area = area2 / 2.0;
    if area.abs() < f64::MIN_POSITIVE {
        return Windage {
            area_m2: 0.0,
            centroid_above_wl_m: 0.0,
        };
    }
    // Both sums flip sign with orientation, so their ratio does not depend on it.
    Windage {
        area_m2: area.abs(),
        centroid_above_wl_m: moment6 / 6.0 / area,
    }
}

/// Windage for a condition floating at the given end drafts: the condition's own
/// `windage_area_m2` / `windage_centroid_above_wl_m` if given, else the ship's `[windage]
/// profile` clipped at that waterline, else `None` (weather criterion not evaluable: no
/// windage data; never defaulted).
pub fn condition_windage(
    given: Option<Windage>,
    profile: Option<&[(f64, f64)]>,
    lpp: f64,
    draft_aft_m: f64,
    draft_fwd_m: f64,
) -> Option<Windage> {
    given.or_else(|| profile.map(|p| windage_above_waterline(p, draft_aft_m, draft_fwd_m, lpp)))
}

/// Sutherland–Hodgman clip of a closed polygon to the half-plane h ≥ 0.
fn clip_above_zero(poly: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(poly.len() + 2);
    for i in 0..poly.len() {
        let a = poly[i];
        let b = poly[(i + 1) % poly.len()];
        let (a_in, b_in) = (a.1 >= 0.0, b.1 >= 0.0);
        if a_in {
            out.push(a);
        }
        if a_in != b_in {
            let t = a.1 / (a.1 - b.1);
            out.push((a.0 + t * (b.0 - a.0), 0.0));
        }
    }
    out
}

/// Twice the signed area and six times the signed first moment about h = 0 (shoelace).
fn signed_area_and_h_moment(poly: &[(f64, f64)]) -> (f64, f64) {
    let (mut a2, mut m6) = (0.0, 0.0);
    for i in 0..poly.len() {
        let (x0, h0) = poly[i];
        let (x1, h1) = poly[(i + 1) % poly.len()];
        let cross = x0 * h1 - x1 * h0;
        a2 += cross;
        m6 += (h0 + h1) * cross;
    }
    (a2, m6)
}

/// Why a windage profile cannot be used, or `None` if it is a proper simple polygon.
pub fn profile_defect(profile: &[(f64, f64)]) -> Option<String> {
    if profile.len() < 3 {
        return Some(format!(
            "needs at least 3 points, has {} (the polygon is closed implicitly)",
            profile.len()
        ));
    }
    if let Some(i) = profile
        .iter()
        .position(|p| !p.0.is_finite() || !p.1.is_finite())
    {
        return Some(format!("point {} is not a finite number", i + 1));
    }
    let n = profile.len();
    for i in 0..n {
        for j in i + 1..n {
            let adjacent = j == i + 1 || (i == 0 && j == n - 1);
            if !adjacent
                && segments_cross(
                    profile[i],
                    profile[(i + 1) % n],
                    profile[j],
                    profile[(j + 1) % n],
                )
            {
                return Some(format!(
                    "edges {}–{} and {}–{} cross (the polygon must not intersect itself)",
                    i + 1,
                    (i + 1) % n + 1,
                    j + 1,
                    (j + 1) % n + 1
                ));
            }
        }
    }
    let (a2, _) = signed_area_and_h_moment(profile);
    if a2.abs() < 1e-12 {
        return Some("encloses no area".into());
    }
    None
}

fn segments_cross(p: (f64, f64), q: (f64, f64), r: (f64, f64), s: (f64, f64)) -> bool {
    let orient = |a: (f64, f64), b: (f64, f64), c: (f64, f64)| {
        (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0)
    };
    let (d1, d2) = (orient(r, s, p), orient(r, s, q));
    let (d3, d4) = (orient(p, q, r), orient(p, q, s));
    d1 * d2 < 0.0 && d3 * d4 < 0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    const RECT: [(f64, f64); 4] = [(0.0, 0.0), (100.0, 0.0), (100.0, 10.0), (0.0, 10.0)];

    #[test]
    fn rectangle_even_keel() {
        let w = windage_above_waterline(&RECT, 5.0, 5.0, 100.0);
        assert!((w.area_m2 - 500.0).abs() < 1e-9);
        assert!((w.centroid_above_wl_m - 2.5).abs() < 1e-12);
    }

    #[test]
    fn rectangle_sloping_waterline() {
        // z_wl = 4 + 0.02 x; h_top = 6 − 0.02 x. A = ∫(6 − 0.02x)dx = 500;
        // ∫h²/2 dx = [(6³ − 4³)/3]/0.02/2 = 1266.67; centroid = 1266.67/500 = 38/15.
        let w = windage_above_waterline(&RECT, 4.0, 6.0, 100.0);
        assert!((w.area_m2 - 500.0).abs() < 1e-9);
        assert!((w.centroid_above_wl_m - 38.0 / 15.0).abs() < 1e-12);
    }

    #[test]
    fn waterline_crossing_the_top_leaves_a_triangle() {
        // z_wl = 8 + 0.04 x meets z = 10 at x = 50: triangle legs 50 and 2 → A = 50, h̄ = 2/3.
        let w = windage_above_waterline(&RECT, 8.0, 12.0, 100.0);
        assert!((w.area_m2 - 50.0).abs() < 1e-9);
        assert!((w.centroid_above_wl_m - 2.0 / 3.0).abs() < 1e-12);
    }

    #[test]
    fn concave_profile_either_orientation() {
        // Hull 100 × 10 with a 20 × 10 deckhouse aft; T = 5 even keel.
        // A = 100·5 + 20·10 = 700; moment = 500·2.5 + 200·10 = 3250 → 4.642857…
        let mut p = vec![
            (0.0, 0.0),
            (100.0, 0.0),
            (100.0, 10.0),
            (20.0, 10.0),
            (20.0, 20.0),
            (0.0, 20.0),
        ];
        for _ in 0..2 {
            let w = windage_above_waterline(&p, 5.0, 5.0, 100.0);
            assert!((w.area_m2 - 700.0).abs() < 1e-9);
            assert!((w.centroid_above_wl_m - 3250.0 / 700.0).abs() < 1e-12);
            p.reverse();
        }
        assert_eq!(profile_defect(&p), None);
    }

    #[test]
    fn given_values_win_over_profile_and_nothing_is_not_defaulted() {
        let given = Windage {
            area_m2: 1.0,
            centroid_above_wl_m: 2.0,
        };
        assert_eq!(
            condition_windage(Some(given), Some(&RECT), 100.0, 5.0, 5.0),
            Some(given)
        );
        let w = condition_windage(None, Some(&RECT), 100.0, 5.0, 5.0).unwrap();
        assert!((w.area_m2 - 500.0).abs() < 1e-9);
        assert_eq!(condition_windage(None, None, 100.0, 5.0, 5.0), None);
    }

    #[test]
    fn fully_submerged_profile_has_no_area() {
        let w = windage_above_waterline(&RECT, 11.0, 11.0, 100.0);
        assert_eq!(w.area_m2, 0.0);
    }

    #[test]
    fn defects_are_found() {
        assert!(profile_defect(&[(0.0, 0.0), (1.0, 1.0)]).is_some());
        let bow_tie = [(0.0, 0.0), (1.0, 1.0), (1.0, 0.0), (0.0, 1.0)];
        assert!(profile_defect(&bow_tie).unwrap().contains("cross"));
        assert!(profile_defect(&[(0.0, 0.0), (1.0, 0.0), (2.0, 0.0)])
            .unwrap()
            .contains("no area"));
    }
}
