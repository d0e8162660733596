//! Linear heave–pitch radiation coefficients by strip theory on the hull mesh: added masses
//! at infinite frequency and wave damping at a frequency ω, for the 6-DOF (LaiDyn) model
//! (Matusiak, Dynamics of a Rigid Ship, eqs. (7.33)–(7.34) and (10.1)–(10.5): a_ij at ω → ∞,
//! b(ω) for the retardation functions).
//!
//! Each strip is the calm-water transverse section of the mesh ([`HullModel::section_cut`]),
//! fitted by a Lewis form ([`lewis`]) for the added mass, while the damping uses the
//! Haskind–Froude–Krylov estimate of [`lewis::heave_wave_damping_n_s_m2`]. Sections are cut
//! perpendicular to the body x axis (trim enters only through the section shapes).
//!
//! Signs: heave z positive up, pitch θ positive bow down; a section at ξ = x − x_ref moves
//! vertically by z − ξθ, so the vertical force −a(z̈ − ξθ̈) and its bow-down moment −ξ·force
//! give A33 = ∫a, A35 = A53 = −∫a·ξ, A55 = ∫a·ξ², and the same for B with b. Integration by
//! the midpoint rule over `strips` equal strips between the extreme immersed x of the hull.

pub(crate) mod lewis;

use crate::hydrostatics::model::{HullModel, SectionCut};
use crate::hydrostatics::FloatingPosition;
use lewis::{heave_wave_damping_n_s_m2, LewisError, LewisSection};
use thiserror::Error;

/// Fewest strips accepted.
pub const MIN_STRIPS: usize = 4;

#[derive(Debug, Clone, PartialEq, Error)]
pub enum RadiationError {
    #[error("strip theory: {name} = {value} must be {requirement}")]
    BadInput {
        name: &'static str,
        value: f64,
        requirement: &'static str,
    },
    #[error("strip theory: {strips} strips requested, at least {MIN_STRIPS} needed")]
    TooFewStrips { strips: usize },
    #[error("strip theory: no part of the hull is below the water (heel {heel_rad:.4} rad, trim {trim_rad:.4} rad, depth {depth_m:.3} m)")]
    NothingImmersed {
        heel_rad: f64,
        trim_rad: f64,
        depth_m: f64,
    },
}

/// One strip: its section, the Lewis form used (None for a section contributing nothing)
/// and the 2-D coefficients.
#[derive(Debug, Clone, PartialEq)]
pub struct StripCoefficients {
    /// Section cut at the strip's midpoint (body x from AP).
    pub section: SectionCut,
    /// Strip width, m.
    pub width_m: f64,
    /// x − x_ref, m.
    pub xi_m: f64,
    pub lewis: Option<LewisSection>,
    /// 2-D heave added mass at ω → ∞, kg/m.
    pub added_mass_kg_m: f64,
    /// 2-D heave wave damping at ω, N·s/m².
    pub damping_n_s_m2: f64,
}

/// Heave–pitch radiation matrices, index 0 heave (m, up), 1 pitch (rad, bow down), about
/// x_ref. Added mass: kg, kg·m, kg·m²; damping: N·s/m, N·s, N·m·s.
#[derive(Debug, Clone, PartialEq)]
pub struct HeavePitchRadiation {
    pub omega_rad_s: f64,
    pub x_ref_m: f64,
    /// Infinite-frequency added mass.
    pub added_mass: [[f64; 2]; 2],
    /// Wave damping at `omega_rad_s`.
    pub damping: [[f64; 2]; 2],
    pub strips: Vec<StripCoefficients>,
    /// Sections outside the Lewis range (σ moved to the nearest bound) or immersed without
    /// cutting the water plane (ignored), one line each with the station.
    pub warnings: Vec<String>,
}

/// Strip-theory heave–pitch added mass (ω → ∞) and damping (at `omega_rad_s`) of `hull` at
/// `pos` in calm deep water of density `rho_kg_m3`, about x_ref = `lcg_from_ap_m`.
///
/// Sections with B or T below 10⁻⁹ × the immersed length (the pinched ends of the ship)
/// contribute nothing. A section whose σ lies outside the Lewis range for its H0 gets the
/// Lewis form of the same B and T with σ at the nearest bound (a cusped section: the usual
/// practice of strip-theory programs, e.g. Journée's SEAWAY), reported in `warnings`.
pub fn strip_theory(
    hull: &HullModel,
    pos: &FloatingPosition,
    lcg_from_ap_m: f64,
    omega_rad_s: f64,
    rho_kg_m3: f64,
    strips: usize,
) -> Result<HeavePitchRadiation, RadiationError> {
    let check = |name, value: f64, ok: bool, requirement| {
        if ok {
            Ok(())
        } else {
            Err(RadiationError::BadInput {
                name,
                value,
                requirement,
            })
        }
    };
    check(
        "omega_rad_s",
        omega_rad_s,
        omega_rad_s > 0.0 && omega_rad_s.is_finite(),
        "positive and finite",
    )?;
    check(
        "rho_kg_m3",
        rho_kg_m3,
        rho_kg_m3 > 0.0 && rho_kg_m3.is_finite(),
        "positive and finite",
    )?;
    check(
        "lcg_from_ap_m",
        lcg_from_ap_m,
        lcg_from_ap_m.is_finite(),
        "finite",
    )?;
    for (name, v) in [
        ("heel_rad", pos.heel_rad),
        ("trim_rad", pos.trim_rad),
        ("depth_m", pos.depth_m),
    ] {
        check(name, v, v.is_finite(), "finite")?;
    }
    if strips < MIN_STRIPS {
        return Err(RadiationError::TooFewStrips { strips });
    }
    let (x_min, x_max) = immersed_x_range(hull, pos).ok_or(RadiationError::NothingImmersed {
        heel_rad: pos.heel_rad,
        trim_rad: pos.trim_rad,
        depth_m: pos.depth_m,
    })?;
    let width = (x_max - x_min) / strips as f64;
    let tol = 1e-9 * (x_max - x_min);
    let mut warnings = Vec::new();
    let mut out = Vec::with_capacity(strips);
    let (mut a, mut b) = ([0.0; 3], [0.0; 3]);
    for i in 0..strips {
        let x = x_min + (i as f64 + 0.5) * width;
        let section = hull.section_cut(x, pos);
        let (bw, t, area) = (
            section.waterline_breadth_m,
            section.draft_m,
            section.area_m2,
        );
        let xi = x - lcg_from_ap_m;
        let lewis = if bw <= tol || t <= tol || area <= tol * tol {
            if area > 1e6 * tol * tol && bw <= tol {
                warnings.push(format!(
                    "x = {x:.3} m: section immersed (A = {area:.4} m², T = {t:.3} m) but not \
                     cutting the water plane; not represented by strip theory, ignored"
                ));
            }
            None
        } else {
            Some(match LewisSection::fit(bw, t, area) {
                Ok(l) => l,
                Err(LewisError::OutOfRange {
                    h0,
                    sigma,
                    sigma_min,
                    sigma_max,
                    ..
                }) => {
                    let l = LewisSection::fit_nearest_valid(bw, t, sigma);
                    warnings.push(format!(
                        "x = {x:.3} m: B = {bw:.3} m, T = {t:.3} m, σ = {sigma:.4} is outside \
                         the Lewis range [{sigma_min:.4}, {sigma_max:.4}] for H0 = {h0:.3}; \
                         σ = {:.4} (nearest bound) used for the added mass",
                        l.sigma
                    ));
                    l
                }
                // B, T, A are positive and finite here, so this cannot occur; keep the
                // section out rather than panic.
                Err(e @ LewisError::BadSection { .. }) => {
                    warnings.push(format!("x = {x:.3} m: {e}; section ignored"));
                    continue;
                }
            })
        };
        let (a2d, b2d) = match &lewis {
            Some(l) => (
                l.heave_added_mass_kg_m(rho_kg_m3),
                heave_wave_damping_n_s_m2(rho_kg_m3, omega_rad_s, bw, area),
            ),
            None => (0.0, 0.0),
        };
        for (k, w) in [1.0, -xi, xi * xi].into_iter().enumerate() {
            a[k] += a2d * w * width;
            b[k] += b2d * w * width;
        }
        out.push(StripCoefficients {
            section,
            width_m: width,
            xi_m: xi,
            lewis,
            added_mass_kg_m: a2d,
            damping_n_s_m2: b2d,
        });
    }
    let matrix = |m: [f64; 3]| [[m[0], m[1]], [m[1], m[2]]];
    Ok(HeavePitchRadiation {
        omega_rad_s,
        x_ref_m: lcg_from_ap_m,
        added_mass: matrix(a),
        damping: matrix(b),
        strips: out,
        warnings,
    })
}

/// Least and greatest body x (from AP) of the part of the hull below the calm water plane:
/// the immersed vertices and the points where triangle edges cross the plane. None if dry.
fn immersed_x_range(hull: &HullModel, pos: &FloatingPosition) -> Option<(f64, f64)> {
    let n = pos.placement(hull.reference()).earth_axis_in_body(2);
    let h = |p: &[f64]| n.x * p[0] + n.y * p[1] + n.z * p[2] - pos.depth_m;
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for c in hull.prepared.corners() {
        let v = [&c[0..3], &c[3..6], &c[6..9]];
        let hv = [h(v[0]), h(v[1]), h(v[2])];
        for k in 0..3 {
            let (p, q, hp, hq) = (v[k], v[(k + 1) % 3], hv[k], hv[(k + 1) % 3]);
            if hp < 0.0 {
                lo = lo.min(p[0]);
                hi = hi.max(p[0]);
            }
            if (hp < 0.0) != (hq < 0.0) {
                let x = p[0] + hp / (hp - hq) * (q[0] - p[0]);
                lo = lo.min(x);
                hi = hi.max(x);
            }
        }
    }
    let x0 = hull.reference().x;
    (hi > lo).then_some((lo + x0, hi + x0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::builder::MeshBuilder;
    use crate::geometry::primitives::{box_mesh, horizontal_cylinder, wigley};
    use crate::geometry::Mesh;
    use nalgebra::{Point3, Vector3};
    use std::f64::consts::PI;

    const RHO: f64 = 1025.0;

    /// Prism of length L with a V section: keel on the centreline at z = 0, sides to
    /// (±b, D). At draft T: B = 2bT/D, A = bT²/D, σ = 1/2, H0 = b/D.
    fn wedge_prism(l: f64, b: f64, d: f64) -> Mesh {
        let mut m = MeshBuilder::default();
        let mut v = |x: f64, y: f64, z: f64| m.vertex(Point3::new(x, y, z));
        let (k0, p0, s0) = (v(0.0, 0.0, 0.0), v(0.0, b, d), v(0.0, -b, d));
        let (k1, p1, s1) = (v(l, 0.0, 0.0), v(l, b, d), v(l, -b, d));
        let faces = [
            ([k0, p0, s0], Vector3::new(-1.0, 0.0, 0.0)),
            ([k1, p1, s1], Vector3::new(1.0, 0.0, 0.0)),
            ([k0, k1, p1], Vector3::new(0.0, d, -b)),
            ([k0, p1, p0], Vector3::new(0.0, d, -b)),
            ([k0, k1, s1], Vector3::new(0.0, -d, -b)),
            ([k0, s1, s0], Vector3::new(0.0, -d, -b)),
            ([p0, p1, s1], Vector3::z()),
            ([p0, s1, s0], Vector3::z()),
        ];
        for ([a, b, c], n) in faces {
            m.triangle_outward(a, b, c, n);
        }
        m.finish()
    }

    /// Double-ended hull with plane faces: rectangular sections of depth D and breadth
    /// 2b·(1 − |2x/L − 1|), exactly fore–aft symmetric whatever the triangulation.
    fn diamond(l: f64, b: f64, d: f64) -> Mesh {
        let mut m = MeshBuilder::default();
        let mut v = |x: f64, y: f64, z: f64| m.vertex(Point3::new(x, y, z));
        let (s0, s1) = (v(0.0, 0.0, 0.0), v(0.0, 0.0, d));
        let (f0, f1) = (v(l, 0.0, 0.0), v(l, 0.0, d));
        let (p0, p1) = (v(l / 2.0, b, 0.0), v(l / 2.0, b, d));
        let (q0, q1) = (v(l / 2.0, -b, 0.0), v(l / 2.0, -b, d));
        let h = l / 2.0;
        let faces = [
            ([s0, p0, q0], -Vector3::z()),
            ([f0, q0, p0], -Vector3::z()),
            ([s1, p1, q1], Vector3::z()),
            ([f1, q1, p1], Vector3::z()),
            ([s0, p0, p1], Vector3::new(-b, h, 0.0)),
            ([s0, p1, s1], Vector3::new(-b, h, 0.0)),
            ([p0, f0, f1], Vector3::new(b, h, 0.0)),
            ([p0, f1, p1], Vector3::new(b, h, 0.0)),
            ([s0, q0, q1], Vector3::new(-b, -h, 0.0)),
            ([s0, q1, s1], Vector3::new(-b, -h, 0.0)),
            ([q0, f0, f1], Vector3::new(b, -h, 0.0)),
            ([q0, f1, q1], Vector3::new(b, -h, 0.0)),
        ];
        for ([a, b, c], n) in faces {
            m.triangle_outward(a, b, c, n);
        }
        m.finish()
    }

    /// A fore–aft symmetric hull about its midship has no heave–pitch coupling; its sections
    /// are the rectangles B(x) × T.
    #[test]
    fn symmetric_hull_has_no_coupling_about_midship() {
        let (l, b, d, t) = (90.0, 9.0, 10.0, 4.0);
        let hull = HullModel::new(&diamond(l, b, d), l, 2.0 * b, d);
        let rad =
            strip_theory(&hull, &FloatingPosition::upright(t), l / 2.0, 0.6, RHO, 30).unwrap();
        assert!(rad.warnings.is_empty(), "{:?}", rad.warnings);
        for m in [rad.added_mass, rad.damping] {
            assert!(m[0][1].abs() < 1e-12 * m[0][0] * l, "{m:?}");
        }
        for s in &rad.strips {
            let breadth = 2.0 * b * (1.0 - (2.0 * s.section.x_m / l - 1.0).abs());
            assert!((s.section.waterline_breadth_m - breadth).abs() < 1e-9);
            assert!((s.section.area_m2 - breadth * t).abs() < 1e-9);
        }
    }

    fn cylinder_hull(l: f64, r: f64, n_around: usize) -> HullModel {
        HullModel::new(&horizontal_cylinder(l, r, n_around, 4), l, 2.0 * r, 2.0 * r)
    }

    /// Half-immersed circular cylinder: semicircular sections, a33 = ρπR²/2 uniform, so
    /// A33 = ρπR²L/2 and A55 = ρπR²/2·L³/12 about midship; A35 = 0 by symmetry.
    #[test]
    fn half_immersed_cylinder_converges_to_semicircle_strip_values() {
        let (l, r) = (80.0, 5.0);
        let a33 = RHO * PI * r * r / 2.0 * l;
        let a55 = RHO * PI * r * r / 2.0 * l.powi(3) / 12.0;
        let mut errors = Vec::new();
        for (n_around, strips) in [(24, 20), (48, 40), (96, 80)] {
            let hull = cylinder_hull(l, r, n_around);
            let rad = strip_theory(
                &hull,
                &FloatingPosition::upright(r),
                l / 2.0,
                0.5,
                RHO,
                strips,
            )
            .unwrap();
            assert!(rad.warnings.is_empty(), "{:?}", rad.warnings);
            let e33 = (rad.added_mass[0][0] - a33).abs() / a33;
            let e55 = (rad.added_mass[1][1] - a55).abs() / a55;
            assert!(rad.added_mass[0][1].abs() < 1e-9 * a33 * l);
            assert_eq!(rad.added_mass[0][1], rad.added_mass[1][0]);
            errors.push((e33, e55));
        }
        assert!(errors[1].0 < 0.01 && errors[1].1 < 0.01, "{errors:?}");
        for w in errors.windows(2) {
            assert!(
                w[0].0 / w[1].0 > 3.0 && w[0].1 / w[1].1 > 3.0,
                "O(h²): {errors:?}"
            );
        }
    }

    /// Box: uniform sections with B, T* = T, so B33 = ρωB²L·e^{−2kT} (exact for the midpoint
    /// rule), → ρωB²L as ω → 0; B55 = B33·L²/12·(1 − 1/N²) → B33·L²/12.
    #[test]
    fn box_damping_matches_long_wave_haskind_estimate() {
        let (l, b, d, t) = (120.0, 20.0, 12.0, 6.0);
        let hull = HullModel::new(&box_mesh(l, b, d, 12, 4, 4), l, b, d);
        let pos = FloatingPosition::upright(t);
        let w = 1e-4;
        let rad = strip_theory(&hull, &pos, l / 2.0, w, RHO, 40).unwrap();
        assert!((rad.damping[0][0] / (RHO * w * b * b * l) - 1.0).abs() < 1e-7);
        let w = 0.7;
        let k = w * w / crate::G_M_S2;
        let b33 = RHO * w * b * b * l * (-2.0 * k * t).exp();
        let rad = strip_theory(&hull, &pos, l / 2.0, w, RHO, 40).unwrap();
        assert!((rad.damping[0][0] - b33).abs() < 1e-10 * b33);
        // Midpoint rule on ξ²: Σξ_i²Δ = L³/12·(1 − 1/N²) exactly.
        let b55 = b33 * l * l / 12.0;
        assert!((rad.damping[1][1] - b55 * (1.0 - 1.0 / 1600.0)).abs() < 1e-10 * b55);
        assert!(rad.damping[0][1].abs() < 1e-9 * b33 * l);
        // Each strip's fit reproduces the box's σ = 1 and H0 = B/(2T).
        for s in &rad.strips {
            let lw = s.lewis.unwrap();
            assert!((lewis::lewis_area_coefficient(lw.a1, lw.a3) - 1.0).abs() < 1e-9);
            assert!((lewis::lewis_h0(lw.a1, lw.a3) - b / (2.0 * t)).abs() < 1e-9);
        }
    }

    /// Moving x_ref by d: A35' = A35 + d·A33, A55' = A55 + 2d·A35 + d²·A33 (and for B); about
    /// the aft end of a box of uniform a: A35 = −A33·L/2.
    #[test]
    fn reference_shift_follows_parallel_axis_formulas() {
        let (l, b, t) = (100.0, 16.0, 5.0);
        let hull = HullModel::new(&wigley(l, b, t, 1.5 * t, 40, 8), l, b, 1.5 * t);
        let pos = FloatingPosition::upright(t);
        let base = strip_theory(&hull, &pos, 50.0, 0.6, RHO, 60).unwrap();
        let d = 7.5;
        let moved = strip_theory(&hull, &pos, 50.0 + d, 0.6, RHO, 60).unwrap();
        for (m0, m1) in [
            (base.added_mass, moved.added_mass),
            (base.damping, moved.damping),
        ] {
            assert!((m1[0][0] - m0[0][0]).abs() < 1e-12 * m0[0][0]);
            assert!((m1[0][1] - (m0[0][1] + d * m0[0][0])).abs() < 1e-10 * m0[0][0] * l);
            let a55 = m0[1][1] + 2.0 * d * m0[0][1] + d * d * m0[0][0];
            assert!((m1[1][1] - a55).abs() < 1e-10 * a55);
        }
        let boxh = HullModel::new(&box_mesh(l, b, 10.0, 5, 2, 2), l, b, 10.0);
        let aft = strip_theory(&boxh, &pos, 0.0, 0.6, RHO, 16).unwrap();
        let a = aft.added_mass;
        assert!((a[0][1] + a[0][0] * l / 2.0).abs() < 1e-10 * a[0][0] * l);
    }

    /// V sections with H0 = 1/4, σ = 1/2 lie below σ_min = (3π/32)(2 − H0) ≈ 0.515: every
    /// strip is reported, with σ_min used; with H0 = 1 (σ_min ≈ 0.29) none is.
    #[test]
    fn sections_outside_lewis_range_are_reported() {
        let (l, d, t) = (50.0, 8.0, 6.0);
        let narrow = HullModel::new(&wedge_prism(l, 2.0, d), l, 4.0, d);
        let rad = strip_theory(&narrow, &FloatingPosition::upright(t), 25.0, 0.5, RHO, 10).unwrap();
        assert_eq!(rad.warnings.len(), 10, "{:?}", rad.warnings);
        assert!(rad.warnings[0].starts_with("x = 2.500 m: B = 3.000 m, T = 6.000 m, σ = 0.5000"));
        let sigma_min = 3.0 * PI / 32.0 * (2.0 - 0.25);
        for s in &rad.strips {
            assert!((s.lewis.unwrap().sigma - sigma_min).abs() < 1e-12);
            assert!((s.section.area_m2 / (3.0 * 6.0) - 0.5).abs() < 1e-12);
        }
        let wide = HullModel::new(&wedge_prism(l, 8.0, d), l, 16.0, d);
        let rad = strip_theory(&wide, &FloatingPosition::upright(t), 25.0, 0.5, RHO, 10).unwrap();
        assert!(rad.warnings.is_empty(), "{:?}", rad.warnings);
    }

    #[test]
    fn bad_inputs_are_errors() {
        let hull = cylinder_hull(20.0, 2.0, 16);
        let pos = FloatingPosition::upright(2.0);
        for w in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(matches!(
                strip_theory(&hull, &pos, 10.0, w, RHO, 20),
                Err(RadiationError::BadInput {
                    name: "omega_rad_s",
                    ..
                })
            ));
        }
        assert!(matches!(
            strip_theory(&hull, &pos, 10.0, 1.0, RHO, 3),
            Err(RadiationError::TooFewStrips { strips: 3 })
        ));
        assert!(matches!(
            strip_theory(&hull, &pos, f64::NAN, 1.0, RHO, 20),
            Err(RadiationError::BadInput {
                name: "lcg_from_ap_m",
                ..
            })
        ));
        assert!(matches!(
            strip_theory(&hull, &pos, 10.0, 1.0, 0.0, 20),
            Err(RadiationError::BadInput {
                name: "rho_kg_m3",
                ..
            })
        ));
        assert!(matches!(
            strip_theory(&hull, &FloatingPosition::upright(-1.0), 10.0, 1.0, RHO, 20),
            Err(RadiationError::NothingImmersed { .. })
        ));
    }
}
