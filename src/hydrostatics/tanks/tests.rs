//! Analytic checks of the tank engine: rectangular tanks in a box barge (even keel, trim,
//! heel), against independent 2-D clips of the rectangle; a box tank cut by the Wigley hull
//! against the exact integral of the hull's facets projected on the (x, z) plane, and against
//! the analytic hull as the mesh is refined.

use super::*;
use crate::geometry::primitives::{box_mesh, wigley};
use crate::geometry::{clip_to_box, AxisBox, Mesh};

/// Sutherland–Hodgman: the part of the polygon where `g ≤ 0` (g linear).
fn clip2(poly: &[[f64; 2]], g: impl Fn([f64; 2]) -> f64) -> Vec<[f64; 2]> {
    let mut out = Vec::new();
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        let (ga, gb) = (g(a), g(b));
        if ga <= 0.0 {
            out.push(a);
        }
        if (ga < 0.0 && gb > 0.0) || (ga > 0.0 && gb < 0.0) {
            let t = ga / (ga - gb);
            out.push([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]);
        }
    }
    out
}

/// Area and centroid of a polygon (shoelace).
fn area_centroid(p: &[[f64; 2]]) -> (f64, [f64; 2]) {
    let (mut a2, mut cx, mut cy) = (0.0, 0.0, 0.0);
    for i in 0..p.len() {
        let (u, v) = (p[i], p[(i + 1) % p.len()]);
        let c = u[0] * v[1] - v[0] * u[1];
        a2 += c;
        cx += (u[0] + v[0]) * c;
        cy += (u[1] + v[1]) * c;
    }
    (a2 / 2.0, [cx / (3.0 * a2), cy / (3.0 * a2)])
}

/// The rectangle [a0, a1] × [b0, b1] below the line `n·p = lowest + h` (n a unit vector),
/// where `lowest` is the rectangle's minimum of n·p: the liquid's section, and the length of
/// its free surface (the chord of the line inside the rectangle).
fn section(r: [f64; 4], n: [f64; 2], h: f64) -> (f64, [f64; 2], f64) {
    let rect = [[r[0], r[2]], [r[1], r[2]], [r[1], r[3]], [r[0], r[3]]];
    let dot = |p: [f64; 2]| n[0] * p[0] + n[1] * p[1];
    let lowest = rect.iter().map(|p| dot(*p)).fold(f64::INFINITY, f64::min);
    let g = |p: [f64; 2]| dot(p) - lowest - h;
    let poly = clip2(&rect, g);
    let on: Vec<[f64; 2]> = poly
        .iter()
        .copied()
        .filter(|p| g(*p).abs() < 1e-9)
        .collect();
    let chord = on
        .iter()
        .flat_map(|a| {
            on.iter()
                .map(move |b| ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt())
        })
        .fold(0.0, f64::max);
    let (a, c) = area_centroid(&poly);
    (a, c, chord)
}

fn barge_tank(bx: AxisBox, mu: f64, rho: f64) -> TankModel {
    let hull = box_mesh(100.0, 20.0, 10.0, 10, 2, 2);
    let mesh = clip_to_box(&hull, &bx).unwrap();
    TankModel::new("T", &mesh, mu, rho)
}

#[test]
fn a_rectangular_tank_in_a_box_barge_is_exact_at_every_sounding_and_trim() {
    let bx = AxisBox {
        min: [40.0, 0.5, 0.0],
        max: [55.0, 8.0, 3.5],
    };
    let (l, b, h) = (15.0, 7.5, 3.5);
    let (mu, rho) = (0.98, 0.95);
    let t = barge_tank(bx, mu, rho);
    assert!((t.volume_m3 - l * b * h).abs() < 1e-9);
    // Even keel: V = μ l b s, centroid at mid-length, mid-breadth, s/2; FSM = ρ μ l b³/12.
    for s in [0.0, 0.1, 1.0, 1.75, 3.0, 3.4999, 3.5] {
        let q = t
            .liquid_at_sounding(&Attitude::even_keel(), s, rho)
            .unwrap();
        assert!((q.volume_m3 - mu * l * b * s).abs() < 1e-9, "s {s}");
        assert!((q.mass_t - rho * mu * l * b * s).abs() < 1e-9);
        assert!((q.ullage_m - (h - s)).abs() < 1e-12);
        let fsm = if s > 0.0 && s < h {
            rho * mu * l * b.powi(3) / 12.0
        } else {
            0.0
        };
        assert!((q.fsm_tm - fsm).abs() < 1e-9, "s {s}: {} {fsm}", q.fsm_tm);
        match q.centroid_m {
            None => assert_eq!(s, 0.0),
            Some(c) => {
                for (got, want) in c.iter().zip([47.5, 4.25, s / 2.0]) {
                    assert!((got - want).abs() < 1e-9, "s {s}: {c:?}");
                }
            }
        }
    }
    // Trimmed: the section in the (x, z) plane below the earth-horizontal surface.
    for trim_m in [-2.0, 0.7, 3.0] {
        let att = Attitude::trimmed(trim_m, 100.0);
        let (st, ct) = att.trim_rad.sin_cos();
        // Earth height of a body point (x, z): −sin θ·x + cos θ·z.
        let n = [-st, ct];
        let height = l * st.abs() + h * ct;
        assert!((t.height_m(&att) - height).abs() < 1e-12);
        for frac in [0.01, 0.1, 0.3, 0.5, 0.77, 0.99] {
            let s = frac * height;
            let (area, c, chord) = section([40.0, 55.0, 0.0, 3.5], n, s);
            let q = t.liquid_at_sounding(&att, s, rho).unwrap();
            let got = q.centroid_m.unwrap();
            assert!(
                (q.volume_m3 - mu * area * b).abs() < 1e-9,
                "trim {trim_m} s {s}"
            );
            for (g, w) in got.iter().zip([c[0], 4.25, c[1]]) {
                assert!((g - w).abs() < 1e-9, "trim {trim_m} s {s}: {got:?} {c:?}");
            }
            assert!((q.fsm_tm - rho * mu * chord * b.powi(3) / 12.0).abs() < 1e-9);
            // The same liquid found again from its volume.
            let back = t.liquid_of_volume(&att, q.volume_m3, rho).unwrap();
            assert!((back.sounding_m - s).abs() < 1e-9);
        }
    }
}

#[test]
fn the_liquid_held_at_a_heel_matches_a_2d_clip_from_0_to_60_degrees() {
    let bx = AxisBox {
        min: [40.0, -3.0, 1.0],
        max: [55.0, 5.0, 4.0],
    };
    let (l, rho) = (15.0, 1.025);
    let t = barge_tank(bx, 1.0, rho);
    let rect = [-3.0, 5.0, 1.0, 4.0];
    let full = 8.0 * 3.0;
    for fill in [0.15, 0.4, 0.85] {
        for deg in (0..=60).step_by(5) {
            let phi = f64::from(deg).to_radians();
            // Earth height of a body point (y, z) heeled by φ: sin φ·y + cos φ·z.
            let n = [phi.sin(), phi.cos()];
            // The level holding the area, by bisection on the 2-D section.
            let (mut lo, mut hi) = (0.0, 8.0 * phi.sin() + 3.0 * phi.cos());
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if section(rect, n, mid).0 < fill * full {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            let (_, c, chord) = section(rect, n, 0.5 * (lo + hi));
            let att = Attitude {
                heel_rad: phi,
                trim_rad: 0.0,
            };
            let q = t.liquid_of_volume(&att, fill * full * l, rho).unwrap();
            let got = q.centroid_m.unwrap();
            for (g, w) in got.iter().zip([47.5, c[0], c[1]]) {
                assert!(
                    (g - w).abs() < 1e-9,
                    "fill {fill} heel {deg}: {got:?} {c:?}"
                );
            }
            assert!(
                (q.fsm_tm - rho * l * chord.powi(3) / 12.0).abs() < 1e-8,
                "fill {fill} heel {deg}"
            );
        }
    }
}

/// The Wigley hull's port-side facets projected on the (x, z) plane, each with the linear
/// half-breadth y over it, clipped to the rectangle and integrated exactly: the volume and
/// the moments ∫x, ∫y, ∫z of the region 0 ≤ y ≤ Y(x, z) over the rectangle.
fn facet_integrals(hull: &Mesh, r: [f64; 4]) -> (f64, [f64; 3]) {
    let (mut v, mut m) = (0.0, [0.0; 3]);
    for i in 0..hull.triangles.len() {
        let [a, b, c] = hull.corners(i);
        if hull.area_vector(i).y <= 0.0 {
            continue; // starboard side, deck, ends
        }
        // Y as a linear function of (x, z) on the facet.
        let det = (b.x - a.x) * (c.z - a.z) - (c.x - a.x) * (b.z - a.z);
        let gy = [
            ((b.y - a.y) * (c.z - a.z) - (c.y - a.y) * (b.z - a.z)) / det,
            ((c.y - a.y) * (b.x - a.x) - (b.y - a.y) * (c.x - a.x)) / det,
        ];
        let y_at = |p: [f64; 2]| a.y + gy[0] * (p[0] - a.x) + gy[1] * (p[1] - a.z);
        let mut poly = vec![[a.x, a.z], [b.x, b.z], [c.x, c.z]];
        for g in [
            Box::new(|p: [f64; 2]| r[0] - p[0]) as Box<dyn Fn([f64; 2]) -> f64>,
            Box::new(|p: [f64; 2]| p[0] - r[1]),
            Box::new(|p: [f64; 2]| r[2] - p[1]),
            Box::new(|p: [f64; 2]| p[1] - r[3]),
        ] {
            if poly.len() < 3 {
                break;
            }
            poly = clip2(&poly, g);
        }
        // Fan into triangles; ∫uv dA = A/12 (Σ uᵢvᵢ + Σu Σv) for linear u, v.
        for k in 1..poly.len().saturating_sub(1) {
            let p = [poly[0], poly[k], poly[k + 1]];
            let area = 0.5
                * ((p[1][0] - p[0][0]) * (p[2][1] - p[0][1])
                    - (p[2][0] - p[0][0]) * (p[1][1] - p[0][1]));
            let area = area.abs();
            let y = p.map(y_at);
            let x = p.map(|q| q[0]);
            let z = p.map(|q| q[1]);
            let quad = |u: [f64; 3], w: [f64; 3]| {
                area / 12.0
                    * ((0..3).map(|j| u[j] * w[j]).sum::<f64>()
                        + u.iter().sum::<f64>() * w.iter().sum::<f64>())
            };
            v += area * y.iter().sum::<f64>() / 3.0;
            m[0] += quad(x, y);
            m[1] += 0.5 * quad(y, y);
            m[2] += quad(z, y);
        }
    }
    (v, m)
}

#[test]
fn a_box_tank_cut_by_the_wigley_hull_is_exact_for_the_facets_and_converges_to_the_hull() {
    let (lh, bh, th, dh) = (100.0, 10.0, 6.25, 10.0);
    let (x0, x1, z0, z1) = (17.3, 41.9, 0.0, 4.4);
    let bx = AxisBox {
        min: [x0, 0.0, z0],
        max: [x1, 8.0, z1],
    };
    // The analytic hull: Y = (B/2)(1 − ξ²)(1 − ζ²), separable (tcg = ∫∫Y²/2 / ∫∫Y =
    // (B/4)·∫fx²∫fz² / (∫fx ∫fz)); Simpson's rule on the
    // polynomials (degree ≤ 4) with 2 000 intervals is exact to rounding.
    let simpson = |f: &dyn Fn(f64) -> f64, a: f64, b: f64| {
        let n = 2000;
        let hstep = (b - a) / n as f64;
        (0..=n)
            .map(|i| {
                let w = if i == 0 || i == n {
                    1.0
                } else if i % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                w * f(a + i as f64 * hstep)
            })
            .sum::<f64>()
            * hstep
            / 3.0
    };
    let fx = |x: f64| 1.0 - ((2.0 * x - lh) / lh).powi(2);
    let fz = |z: f64| 1.0 - ((th - z) / th).powi(2);
    let ix = simpson(&fx, x0, x1);
    let iz = simpson(&fz, z0, z1);
    let exact_v = 0.5 * bh * ix * iz;
    let exact_c = [
        simpson(&|x| x * fx(x), x0, x1) / ix,
        0.25 * bh * simpson(&|x| fx(x).powi(2), x0, x1) * simpson(&|z| fz(z).powi(2), z0, z1)
            / (ix * iz),
        simpson(&|z| z * fz(z), z0, z1) / iz,
    ];
    let mut errs = Vec::new();
    for n in [8, 16, 32, 64] {
        let hull = wigley(lh, bh, th, dh, 2 * n, n);
        let mesh = clip_to_box(&hull, &bx).unwrap();
        let t = TankModel::new("W", &mesh, 1.0, 1.0);
        let q = t
            .liquid_of_volume(&Attitude::even_keel(), t.capacity_m3(), 1.0)
            .unwrap();
        // Full: the whole box ∩ hull; exact for the facets.
        let (v, m) = facet_integrals(&hull, [x0, x1, z0, z1]);
        assert!(
            (t.volume_m3 - v).abs() < 1e-9 * v,
            "n {n}: {} {v}",
            t.volume_m3
        );
        let c = q.centroid_m.unwrap();
        for k in 0..3 {
            assert!((c[k] - m[k] / v).abs() < 1e-9, "n {n} axis {k}: {c:?}");
        }
        eprintln!("wigley {n}: volume {v} (analytic {exact_v}), centroid {c:?} ({exact_c:?})");
        errs.push(
            ((v - exact_v) / exact_v).abs().max(
                (0..3)
                    .map(|k| (c[k] - exact_c[k]).abs() / 10.0)
                    .fold(0.0, f64::max),
            ),
        );
    }
    for w in errs.windows(2) {
        assert!(w[1] < w[0] / 3.0, "not second order: {errs:?}");
    }
    assert!(errs[3] < 1e-3, "{errs:?}");
}

#[test]
fn default_soundings_are_round_and_end_at_the_top() {
    let s = default_soundings(3.5);
    assert_eq!(s.first(), Some(&0.0));
    assert_eq!(s.last(), Some(&3.5));
    assert!((s[1] - 0.1).abs() < 1e-15, "{s:?}");
    assert_eq!(s.len(), 36);
    let s = default_soundings(12.34);
    assert!((s[1] - 0.5).abs() < 1e-15 && s.last() == Some(&12.34));
}

#[test]
fn the_liquid_is_invariant_under_translating_the_ship_and_retriangulating_the_hull() {
    use crate::geometry::primitives::retriangulated;
    use nalgebra::Vector3;
    let hull = wigley(100.0, 10.0, 6.25, 10.0, 40, 12);
    let bx = AxisBox {
        min: [20.0, 0.5, 0.0],
        max: [45.0, 8.0, 4.0],
    };
    let d = Vector3::new(37.0, -2.5, 5.0);
    let moved = AxisBox {
        min: [bx.min[0] + d.x, bx.min[1] + d.y, bx.min[2] + d.z],
        max: [bx.max[0] + d.x, bx.max[1] + d.y, bx.max[2] + d.z],
    };
    let a = TankModel::new("A", &clip_to_box(&hull, &bx).unwrap(), 0.98, 0.95);
    let b = TankModel::new(
        "B",
        &clip_to_box(&hull.translated(d), &moved).unwrap(),
        0.98,
        0.95,
    );
    let c = TankModel::new(
        "C",
        &clip_to_box(&retriangulated(&hull), &bx).unwrap(),
        0.98,
        0.95,
    );
    for att in [
        Attitude::even_keel(),
        Attitude::trimmed(1.3, 100.0),
        Attitude {
            heel_rad: 20f64.to_radians(),
            trim_rad: 0.5f64.to_radians(),
        },
    ] {
        for fill in [0.2, 0.6, 0.95] {
            let v = fill * a.capacity_m3();
            let qa = a.liquid_of_volume(&att, v, 0.95).unwrap();
            for (q, shift) in [
                (b.liquid_of_volume(&att, v, 0.95).unwrap(), d),
                (c.liquid_of_volume(&att, v, 0.95).unwrap(), Vector3::zeros()),
            ] {
                assert!((q.volume_m3 - qa.volume_m3).abs() < 1e-9 * qa.volume_m3);
                assert!((q.sounding_m - qa.sounding_m).abs() < 1e-9);
                assert!((q.fsm_tm - qa.fsm_tm).abs() < 1e-9 * qa.fsm_tm.max(1.0));
                let (ca, cq) = (qa.centroid_m.unwrap(), q.centroid_m.unwrap());
                for k in 0..3 {
                    assert!(
                        (cq[k] - shift[k] - ca[k]).abs() < 1e-9,
                        "{att:?} {fill}: {ca:?} {cq:?}"
                    );
                }
            }
        }
    }
}

#[test]
fn the_free_surface_moment_is_the_small_heel_limit_of_the_shift() {
    // The liquid's moment about its upright centroid along the earth horizontal: in a
    // wall-sided tank the wedges shift the centroid by i_t tan φ / v across the ship and
    // i_t tan² φ / (2v) up it, so the moment is FSM·sin φ·(1 + tan² φ / 2): FSM·sin φ to
    // second order in φ.
    let t = barge_tank(
        AxisBox {
            min: [40.0, -3.0, 1.0],
            max: [55.0, 5.0, 4.0],
        },
        0.97,
        1.025,
    );
    let v = 0.45 * t.capacity_m3();
    let up = t
        .liquid_of_volume(&Attitude::even_keel(), v, 1.025)
        .unwrap();
    for deg in [0.01, 0.1, 1.0, 5.0] {
        let phi = f64::to_radians(deg);
        let q = t
            .liquid_of_volume(
                &Attitude {
                    heel_rad: phi,
                    trim_rad: 0.0,
                },
                v,
                1.025,
            )
            .unwrap();
        let (c0, c) = (up.centroid_m.unwrap(), q.centroid_m.unwrap());
        // Shift along the earth's Y axis of the heeled ship: Δy cos φ − Δz sin φ.
        let moment = q.mass_t * ((c[1] - c0[1]) * phi.cos() - (c[2] - c0[2]) * phi.sin());
        let want = -up.fsm_tm * phi.sin() * (1.0 + 0.5 * phi.tan().powi(2));
        assert!(
            (moment - want).abs() < 1e-9 * want.abs(),
            "{deg}°: {moment} {want}"
        );
        let first_order = -up.fsm_tm * phi.sin();
        assert!((moment / first_order - 1.0).abs() < phi * phi);
    }
}

/// The moving liquid's centroid (its last Newton step closed by the free surface's slab)
/// equals the fully clipped liquid's, and its rate with the trim equals a central difference
/// of clipped centroids, for a tank cut by the Wigley hull (no wall-sided shortcut) heeled
/// 0–60° and trimmed.
#[test]
fn the_settled_centroid_and_its_trim_rate_match_the_clipped_liquid() {
    let hull = wigley(100.0, 10.0, 6.25, 10.0, 40, 16);
    let bx = AxisBox {
        min: [17.3, 0.0, 0.0],
        max: [41.9, 8.0, 4.4],
    };
    let t = TankModel::new("W", &clip_to_box(&hull, &bx).unwrap(), 0.97, 1.0);
    let v = 0.43 * t.capacity_m3();
    let up = t
        .liquid_of_volume(&Attitude::even_keel(), v, 1.0)
        .unwrap()
        .surface_centroid_m;
    for heel_deg in [0.0, 7.0, 25.0, 60.0] {
        for trim_rad in [0.0, 0.01] {
            let att = Attitude {
                heel_rad: f64::to_radians(heel_deg),
                trim_rad,
            };
            let s = t.settled_centroid_near(&att, v, up).unwrap();
            let exact = t
                .liquid_of_volume(&att, v, 1.0)
                .unwrap()
                .centroid_m
                .unwrap();
            for (k, e) in exact.iter().enumerate() {
                assert!(
                    (s.centroid_m[k] - e).abs() < 1e-10,
                    "heel {heel_deg}, trim {trim_rad}, axis {k}: {} vs {e}",
                    s.centroid_m[k]
                );
            }
            let eps = 1e-5;
            let at = |d: f64| {
                let a = Attitude {
                    trim_rad: trim_rad + d,
                    ..att
                };
                t.liquid_of_volume(&a, v, 1.0).unwrap().centroid_m.unwrap()
            };
            let (p, m) = (at(eps), at(-eps));
            let scale = s.per_trim_m.norm();
            assert!(scale > 1.0, "the liquid moves with the trim");
            for k in 0..3 {
                let fd = (p[k] - m[k]) / (2.0 * eps);
                assert!(
                    (s.per_trim_m[k] - fd).abs() < 1e-5 * scale,
                    "heel {heel_deg}, trim {trim_rad}, axis {k}: {} vs {fd}",
                    s.per_trim_m[k]
                );
            }
        }
    }
}

/// The predicted centroid (one clip from a surface 1–4° of heel away, its Newton step closed by
/// the slab whatever its size) equals the settled one to round-off in a wall-sided tank (the
/// slab is then exact), and in a tank cut by the Wigley hull it is off by less as the hint
/// comes nearer (second order in the step, so fourth in the heel moved).
#[test]
fn the_predicted_centroid_is_exact_for_a_wall_sided_tank_and_close_for_a_curved_one() {
    let boxed = TankModel::new("B", &box_mesh(20.0, 8.0, 4.0, 4, 3, 2), 0.98, 1.0);
    let hull = wigley(100.0, 10.0, 6.25, 10.0, 40, 16);
    let bx = AxisBox {
        min: [17.3, 0.0, 0.0],
        max: [41.9, 8.0, 4.4],
    };
    let curved = TankModel::new("W", &clip_to_box(&hull, &bx).unwrap(), 0.97, 1.0);
    let heel = |deg: f64| Attitude {
        heel_rad: deg.to_radians(),
        trim_rad: 0.0,
    };
    let error = |t: &TankModel, from_deg: f64, to_deg: f64| {
        let v = 0.5 * t.capacity_m3();
        let hint = t.settled_centroid_near(&heel(from_deg), v, None).unwrap();
        let p = t
            .predicted_centroid_near(&heel(to_deg), v, Some(hint.surface_m))
            .unwrap();
        let e = t.settled_centroid_near(&heel(to_deg), v, None).unwrap();
        (p.centroid_m - e.centroid_m).norm()
    };
    for (from, to) in [(0.0, 1.0), (10.0, 12.0), (20.0, 24.0)] {
        let e = error(&boxed, from, to);
        assert!(e < 1e-10, "box {from}° → {to}°: {e}");
    }
    let (far, near) = (error(&curved, 20.0, 24.0), error(&curved, 22.0, 24.0));
    // The step is second order in the heel moved, its slab's error second order in the step:
    // halving the distance divides the error by about 16 (15.5 seen), at least 8 required.
    assert!(
        near < 1e-8 && far > 8.0 * near,
        "{near} (2° away) vs {far} (4° away)"
    );
}
