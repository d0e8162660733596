//! The hydrostatic engine against analytic solutions and invariances (issue: "tests that
//! prove physics"): horizontal cylinder, Wigley hull, translation, re-triangulation and
//! triangle order.

use intact::geometry::primitives::{horizontal_cylinder, retriangulated, wigley};
use intact::geometry::Mesh;
use intact::hydrostatics::gz::{gz_curve, GzOptions, Loading};
use intact::hydrostatics::model::HullModel;
use intact::hydrostatics::pose::FloatingPosition;
use intact::hydrostatics::upright::hydrostatics_at;
use nalgebra::{Point3, Vector3};

fn options(heels: Vec<f64>) -> GzOptions {
    GzOptions {
        heels_deg: heels,
        free_trim: true,
        max_step_deg: 2.0,
        deck_points: vec![],
        openings: vec![],
        water: Default::default(),
    }
}

/// GZ of a circular cylinder is (R − KG)·sin φ at every heel and draft. The n-gon mesh
/// approaches it as O(1/n²): the worst error falls at least about 4× per doubling of n.
#[test]
fn cylinder_gz_is_r_minus_kg_sin_phi_and_converges() {
    let (len, r, kg) = (60.0, 5.0, 3.0);
    let heels: Vec<f64> = (0..=18).map(|i| i as f64 * 5.0).collect();
    let mut errs = Vec::new();
    for n in [24, 48, 96] {
        let mesh = horizontal_cylinder(len, r, n, 6);
        let hull = HullModel::new(&mesh, len, 2.0 * r, 2.0 * r);
        let mut worst: f64 = 0.0;
        for fill in [0.3, 0.5, 0.7] {
            // Immersed volume as a fraction of the n-gon prism's volume.
            let v = fill * mesh.signed_volume();
            let loading = Loading {
                displacement_t: v,
                water_density_t_m3: 1.0,
                gravity: Point3::new(0.5 * len, 0.0, kg),
                deck_immersion_allowed: false,
            };
            let res = gz_curve(&hull, &loading, &options(heels.clone())).unwrap();
            for (h, gz) in res.curve.heel_deg.iter().zip(&res.curve.gz_m) {
                worst = worst.max((gz - (r - kg) * h.to_radians().sin()).abs());
            }
        }
        errs.push(worst);
    }
    assert!(errs[2] < 2e-3, "n = 96 error {} m", errs[2]);
    for w in errs.windows(2) {
        let ratio = w[0] / w[1];
        // At least second order (the sampled heels may fall on the polygon's symmetric
        // positions at the finest mesh, which only makes the error smaller).
        assert!(ratio > 3.0, "convergence ratio {ratio} ({errs:?})");
    }
}

/// Wigley hull: volume (4/9)LBT, KB = 5T/8, BMt = (3/35)B²/T, BMl = (3/40)L²/T in the limit,
/// the discretisation error shrinking with refinement (second order).
#[test]
fn wigley_hydrostatics_converge_to_closed_form() {
    let (l, b, t, d) = (100.0, 10.0, 6.25, 10.0);
    let exact = [
        4.0 / 9.0 * l * b * t,
        5.0 * t / 8.0,
        3.0 / 35.0 * b * b / t,
        3.0 / 40.0 * l * l / t,
    ];
    let mut errors: Vec<[f64; 4]> = Vec::new();
    for (nx, nz) in [(20, 6), (40, 12), (80, 24)] {
        let hull = HullModel::new(&wigley(l, b, t, d, nx, nz), l, b, d);
        let pos = FloatingPosition::upright(t);
        let h = hydrostatics_at(&hull, &pos, &hull.prepared.integrate(&pos), 1.0, None);
        let got = [h.volume_m3, h.kb_m, h.bmt_m, h.bml_m];
        errors.push(std::array::from_fn(|k| {
            ((got[k] - exact[k]) / exact[k]).abs()
        }));
    }
    for k in 0..4 {
        assert!(
            errors[2][k] < 2e-3,
            "quantity {k}: relative error {}",
            errors[2][k]
        );
        let ratio = errors[1][k] / errors[2][k];
        assert!(
            ratio > 3.0,
            "quantity {k}: convergence ratio {ratio} ({:?})",
            errors.iter().map(|e| e[k]).collect::<Vec<_>>()
        );
    }
}

fn s175_like_hull() -> (Mesh, f64) {
    (wigley(100.0, 12.0, 6.0, 9.0, 30, 10), 100.0)
}

fn curve_of(mesh: &Mesh, lpp: f64, g: Point3<f64>) -> Vec<f64> {
    let hull = HullModel::new(mesh, lpp, 12.0, 9.0);
    let v = 0.8 * 4.0 / 9.0 * 100.0 * 12.0 * 6.0;
    let loading = Loading {
        displacement_t: v,
        water_density_t_m3: 1.025,
        gravity: g,
        deck_immersion_allowed: false,
    };
    let heels: Vec<f64> = (-30..=80).step_by(5).map(|h| h as f64).collect();
    gz_curve(&hull, &loading, &options(heels))
        .unwrap()
        .curve
        .gz_m
}

/// Moving the mesh (and G with it), re-triangulating it or reordering its triangles
/// changes nothing beyond rounding.
#[test]
fn invariances_translation_retriangulation_order() {
    let (mesh, lpp) = s175_like_hull();
    let g = Point3::new(48.0, 0.0, 4.5);
    let base = curve_of(&mesh, lpp, g);
    let shift = Vector3::new(3.7, 0.0, 0.9);
    let moved = curve_of(&mesh.translated(shift), lpp, g + shift);
    let refined = curve_of(&retriangulated(&mesh), lpp, g);
    let mut reversed = mesh.clone();
    reversed.triangles.reverse();
    let reordered = curve_of(&reversed, lpp, g);
    for k in 0..base.len() {
        assert!(
            (base[k] - moved[k]).abs() < 1e-8,
            "translation: {} vs {}",
            base[k],
            moved[k]
        );
        assert!(
            (base[k] - refined[k]).abs() < 1e-8,
            "re-triangulation: {} vs {}",
            base[k],
            refined[k]
        );
        assert!(
            (base[k] - reordered[k]).abs() < 1e-10,
            "order: {} vs {}",
            base[k],
            reordered[k]
        );
    }
}
