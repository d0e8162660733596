//! The direct 3-DOF heave–roll–pitch simulation on the S175 sample ship (issue 5).

use intact::hydrostatics::froude_krylov::FkPressure;
use intact::hydrostatics::wave::LongitudinalWave;
use intact::paramroll::direct::{DirectCase, DirectSetup};
use intact::paramroll::level2::Heading;
use intact::paramroll::onset::OnsetSettings;
use intact::paramroll::screen::KNOT_M_S;
use intact::ship::load_ship;
use intact::G_M_S2;
use std::f64::consts::PI;
use std::path::Path;

fn s175() -> intact::ship::Ship {
    load_ship(&Path::new(env!("CARGO_MANIFEST_DIR")).join("ships/s175/ship.toml")).unwrap()
}

/// A following wave λ = L, H = 0.0167·L overtaking the ship so slowly (encounter period
/// 2400 s) that heave and pitch follow it quasi-statically: the instantaneous GM of the 3-DOF
/// model, −∂Q_φ/∂φ/(mg) from the pressure integration at its own heave and pitch, must follow
/// the quasi-static balanced GM in the wave (KB + BM − KG from the Newton balance, another
/// code path) as the crest runs from amidships to the trough amidships.
#[test]
fn very_low_encounter_frequency_reproduces_the_quasi_static_gm_variation() {
    let ship = s175();
    let l = ship.particulars.lpp_m;
    let (lam, h, te) = (l, 0.0167 * l, 2400.0);
    let c = (G_M_S2 * lam / (2.0 * PI)).sqrt();
    let case = DirectCase {
        speed_kn: (c - lam / te) / KNOT_M_S,
        heading: Heading::Following,
        wave_length_m: lam,
        wave_height_m: h,
        pressure: FkPressure::Hydrostatic,
        onset: OnsetSettings::default(),
        strips: 40,
    };
    let su = DirectSetup::new(&ship, "design", &case).unwrap();
    assert!((su.omega_e_rad_s - 2.0 * PI / te).abs() < 1e-9);
    let model = su.model();
    let hw = su.in_waves().unwrap();
    let y0 = model.state_at(&su.start);
    let dt = 0.5;
    let mut worst: f64 = 0.0;
    let (mut gmin, mut gmax) = (f64::MAX, f64::MIN);
    let mut samples = 0;
    model
        .run(y0, dt, (0.5 * te / dt) as usize, |t, y| {
            let i = (t / dt).round() as usize;
            if i % 240 == 0 {
                let crest = su.wave.crest_at_start_from_ap_m + su.wave.crest_velocity_m_s * t;
                let qs = hw
                    .gm(&LongitudinalWave::new(lam, h, crest).unwrap())
                    .unwrap()
                    .gm_m;
                let dynamic = model.upright_gm_m(y, t, 1e-3);
                println!("t {t:7.1} s crest {crest:8.2} m: GM 3-DOF {dynamic:.4} m, quasi-static {qs:.4} m");
                worst = worst.max((dynamic - qs).abs());
                gmin = gmin.min(qs);
                gmax = gmax.max(qs);
                samples += 1;
            }
            true
        })
        .unwrap();
    assert!(samples >= 6);
    assert!(gmax - gmin > 0.3, "the wave must vary GM: {gmin}..{gmax}");
    assert!(
        worst < 0.02 * (gmax - gmin),
        "largest difference {worst} m over a GM range {gmin}..{gmax} m"
    );
}
