//! Lateral windage for the wind heeling lever (IS Code 2008 Part A 2.3.2): the projected
//! area above the waterline, its centroid, and the reference point of the lever Z.

use serde::Serialize;

/// Where the lever Z is measured to (Part A 2.3.2: either is allowed; the report says which).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "to", rename_all = "snake_case")]
pub enum LeverReference {
    /// Approximation: a point at half the mean draft.
    HalfDraft,
    /// Centre of the underwater lateral area, `depth_below_wl_m` below the waterline.
    UnderwaterCentroid { depth_below_wl_m: f64 },
}

/// Windage at the condition's draft.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WindageInput {
    /// Projected lateral area A above the waterline, ship and deck cargo (m²).
    pub area_m2: f64,
    /// Height of the centroid of A above the waterline (m).
    pub centroid_above_wl_m: f64,
    pub lever_reference: LeverReference,
}

/// Why a profile polygon gives no windage.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum WindageError {
    #[error("a profile polygon needs at least three finite points")]
    BadPolygon,
    #[error("no part of the profile lies above the waterline at z = {waterline_z_m} m")]
    NothingAboveWater { waterline_z_m: f64 },
    #[error("no part of the profile lies below the waterline at z = {waterline_z_m} m")]
    NothingBelowWater { waterline_z_m: f64 },
}

/// Area and centroid height of a polygon (shoelace formula).
#[derive(Debug, Clone, Copy, PartialEq)]
struct AreaCentroid {
    area_m2: f64,
    centroid_z_m: f64,
}

/// Keeps the part of the polygon with `keep_above == (z ≥ zc)` (Sutherland–Hodgman).
fn clip(points: &[[f64; 2]], zc: f64, keep_above: bool) -> Vec<[f64; 2]> {
    let inside = |p: &[f64; 2]| if keep_above { p[1] >= zc } else { p[1] <= zc };
    let mut out = Vec::new();
    for i in 0..points.len() {
        let a = points[i];
        let b = points[(i + 1) % points.len()];
        if inside(&a) {
            out.push(a);
        }
        if inside(&a) != inside(&b) {
            let t = (zc - a[1]) / (b[1] - a[1]);
            out.push([a[0] + t * (b[0] - a[0]), zc]);
        }
    }
    out
}

fn area_centroid(p: &[[f64; 2]]) -> AreaCentroid {
    let (mut a2, mut mz) = (0.0, 0.0);
    for i in 0..p.len() {
        let (x0, z0) = (p[i][0], p[i][1]);
        let (x1, z1) = (p[(i + 1) % p.len()][0], p[(i + 1) % p.len()][1]);
        let cross = x0 * z1 - x1 * z0;
        a2 += cross;
        mz += (z0 + z1) * cross;
    }
    let area = 0.5 * a2;
    AreaCentroid {
        area_m2: area.abs(),
        centroid_z_m: if area != 0.0 {
            mz / (6.0 * area)
        } else {
            f64::NAN
        },
    }
}

impl WindageInput {
    /// From a closed side-profile polygon `[x, z]` (z from baseline, either orientation)
    /// clipped at a level waterline `waterline_z_m` (the condition's draft). With
    /// `underwater_centroid` the lever is taken to the centroid of the profile's underwater
    /// part; otherwise to half the draft.
    pub fn from_profile(
        points_xz_m: &[[f64; 2]],
        waterline_z_m: f64,
        underwater_centroid: bool,
    ) -> Result<Self, WindageError> {
        if points_xz_m.len() < 3 || points_xz_m.iter().flatten().any(|v| !v.is_finite()) {
            return Err(WindageError::BadPolygon);
        }
        let above = area_centroid(&clip(points_xz_m, waterline_z_m, true));
        if above.area_m2.is_nan() || above.area_m2 <= 0.0 {
            return Err(WindageError::NothingAboveWater { waterline_z_m });
        }
        let lever_reference = if underwater_centroid {
            let below = area_centroid(&clip(points_xz_m, waterline_z_m, false));
            if below.area_m2.is_nan() || below.area_m2 <= 0.0 {
                return Err(WindageError::NothingBelowWater { waterline_z_m });
            }
            LeverReference::UnderwaterCentroid {
                depth_below_wl_m: waterline_z_m - below.centroid_z_m,
            }
        } else {
            LeverReference::HalfDraft
        };
        Ok(Self {
            area_m2: above.area_m2,
            centroid_above_wl_m: above.centroid_z_m - waterline_z_m,
            lever_reference,
        })
    }

    /// The lever Z (m) for a mean draft `draft_m`.
    pub fn lever_z_m(&self, draft_m: f64) -> f64 {
        self.centroid_above_wl_m
            + match self.lever_reference {
                LeverReference::HalfDraft => 0.5 * draft_m,
                LeverReference::UnderwaterCentroid { depth_below_wl_m } => depth_below_wl_m,
            }
    }

    /// Short name of the lever reference, for reports.
    pub fn reference_name(&self) -> &'static str {
        match self.lever_reference {
            LeverReference::HalfDraft => "half the mean draft",
            LeverReference::UnderwaterCentroid { .. } => "centre of the underwater lateral area",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Hull 100 m long, 10 m deep, plus a deckhouse 20 m × 5 m on deck at x = 10..30.
    fn profile() -> Vec<[f64; 2]> {
        vec![
            [0.0, 0.0],
            [100.0, 0.0],
            [100.0, 10.0],
            [30.0, 10.0],
            [30.0, 15.0],
            [10.0, 15.0],
            [10.0, 10.0],
            [0.0, 10.0],
        ]
    }

    #[test]
    fn clipped_profile_area_and_centroid() {
        let w = WindageInput::from_profile(&profile(), 4.0, false).unwrap();
        // above water: 100 × 6 (centroid 3 m above WL) + 20 × 5 (centroid 8.5 m above WL)
        let area = 600.0 + 100.0;
        let zc = (600.0 * 3.0 + 100.0 * 8.5) / area;
        assert!((w.area_m2 - area).abs() < 1e-9);
        assert!((w.centroid_above_wl_m - zc).abs() < 1e-9);
        assert!((w.lever_z_m(4.0) - (zc + 2.0)).abs() < 1e-9);
        // reversed orientation gives the same
        let mut rev = profile();
        rev.reverse();
        let r = WindageInput::from_profile(&rev, 4.0, true).unwrap();
        assert!((r.area_m2 - area).abs() < 1e-9);
        assert_eq!(
            r.lever_reference,
            LeverReference::UnderwaterCentroid {
                depth_below_wl_m: 2.0
            }
        );
    }

    #[test]
    fn refuses_submerged_profile() {
        assert_eq!(
            WindageInput::from_profile(&profile(), 20.0, false),
            Err(WindageError::NothingAboveWater {
                waterline_z_m: 20.0
            })
        );
        assert_eq!(
            WindageInput::from_profile(&[[0.0, 0.0], [1.0, 1.0]], 0.5, false),
            Err(WindageError::BadPolygon)
        );
    }
}
