//! Simplified Ikeda roll damping (Kawahara, Maekawa & Ikeda 2009; ITTC 7.5-02-07-04.5
//! §4.3): friction (Kato, Tamiya speed correction), wave
//! (regression, Ikeda speed correction), eddy, bilge keel and lift components.
//!
//! Sign convention: the caller gives **KG above the baseline** and the draught d; Ikeda's
//! `OG = d − KG` (waterline *down* to G, positive when G is below the waterline) is computed
//! here. (The IS Code's OG = KG − d has the opposite sign.)
//!
//! Non-dimensional forms: B̂ = B44/(ρ V B²)·√(B/(2g)), ω̂ = ω·√(B/(2g)), V = Cb·L·B·d.
//! B44 is the equivalent linear coefficient at amplitude φa (moment = B44·φ̇).
//! The validity box (ITTC 7.5-02-07-04.5 eqs. (82)–(83)) is checked and every violation is
//! reported; inputs are never clamped (a derived value at a bound within round-off counts as
//! inside).

use super::damping::IkedaDamping;
use crate::numeric::within_round_off;
use crate::G_M_S2;
use serde::Serialize;
use std::f64::consts::PI;
use thiserror::Error;

/// Inputs (SI; angles in degrees at this interface).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, schemars::JsonSchema)]
pub struct IkedaInput {
    pub lpp_m: f64,
    pub beam_m: f64,
    pub draft_m: f64,
    pub cb: f64,
    pub cm: f64,
    /// KG above baseline, m (OG = d − KG is derived).
    pub kg_m: f64,
    /// GM, m: used only for the equivalent ζ = B44·ω/(2 ρ g V GM) (ω taken as ω0).
    pub gm_m: f64,
    pub phi_a_deg: f64,
    pub omega_rad_s: f64,
    /// Bilge keel breadth and length (0 for none), m.
    pub bk_breadth_m: f64,
    pub bk_length_m: f64,
    pub speed_m_s: f64,
    /// Water density kg/m³ and kinematic viscosity m²/s (use full-scale values at full scale).
    pub rho_kg_m3: f64,
    pub nu_m2_s: f64,
}

#[derive(Debug, Clone, PartialEq, Error)]
pub enum IkedaError {
    #[error("Ikeda input {name} = {value} must be finite and positive")]
    NotPositive { name: &'static str, value: f64 },
    #[error("Ikeda input {name} = {value} must be finite and non-negative")]
    Negative { name: &'static str, value: f64 },
    #[error("a linear+quadratic fit needs at least two distinct amplitudes")]
    TooFewAmplitudes,
    #[error(
        "Ikeda fit gives a negative linear part b1 = {b1:.4e} N·m·s (slope {slope:.4e} per rad)"
    )]
    NegativeFit { b1: f64, slope: f64 },
}

/// An input outside the range the regression was fitted on.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Violation {
    pub parameter: &'static str,
    pub value: f64,
    pub lo: f64,
    pub hi: f64,
}

/// One component, dimensional (N·m·s) and non-dimensional.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Component {
    pub b44: f64,
    pub b44_hat: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct IkedaResult {
    pub friction: Component,
    pub wave: Component,
    pub eddy: Component,
    pub bilge_keel: Component,
    pub lift: Component,
    pub total: Component,
    /// Equivalent damping ratio B44·ω/(2 ρ g V GM).
    pub zeta: f64,
    pub omega_hat: f64,
    /// Ikeda's OG = d − KG, m.
    pub og_m: f64,
    pub violations: Vec<Violation>,
}

fn check(v: f64, name: &'static str, positive: bool) -> Result<f64, IkedaError> {
    match (v.is_finite(), positive) {
        (true, true) if v > 0.0 => Ok(v),
        (true, false) if v >= 0.0 => Ok(v),
        (_, true) => Err(IkedaError::NotPositive { name, value: v }),
        (_, false) => Err(IkedaError::Negative { name, value: v }),
    }
}

fn poly(c: &[f64], x: f64) -> f64 {
    // Highest power first.
    c.iter().fold(0.0, |acc, k| acc * x + k)
}

/// Simplified Ikeda damping at the input's amplitude and frequency.
pub fn simplified_ikeda(inp: &IkedaInput) -> Result<IkedaResult, IkedaError> {
    let l = check(inp.lpp_m, "Lpp", true)?;
    let b = check(inp.beam_m, "B", true)?;
    let d = check(inp.draft_m, "d", true)?;
    let cb = check(inp.cb, "Cb", true)?;
    let cm = check(inp.cm, "Cm", true)?;
    check(inp.kg_m, "KG", false)?;
    let gm = check(inp.gm_m, "GM", true)?;
    let phi_deg = check(inp.phi_a_deg, "phi_a", true)?;
    let w = check(inp.omega_rad_s, "omega", true)?;
    let bbk = check(inp.bk_breadth_m, "bilge keel breadth", false)?;
    let lbk = check(inp.bk_length_m, "bilge keel length", false)?;
    let u = check(inp.speed_m_s, "speed", false)?;
    let rho = check(inp.rho_kg_m3, "rho", true)?;
    let nu = check(inp.nu_m2_s, "nu", true)?;

    let og = d - inp.kg_m;
    let phi = phi_deg.to_radians();
    let vol = cb * l * b * d;
    let root = (b / (2.0 * G_M_S2)).sqrt();
    let w_hat = w * root;
    let to_dim = rho * vol * b * b / root; // B44 = B̂ · to_dim
    let (x1, x2, x3) = (b / d, cb, cm);
    let ogd = og / d;
    let x4 = 1.0 - ogd;

    let mut violations = Vec::new();
    // The inputs are derived from the hull: a value at a bound by round-off is inside.
    let mut range = |parameter, value: f64, lo, hi| {
        if within_round_off(value, lo, hi).is_none() {
            violations.push(Violation {
                parameter,
                value,
                lo,
                hi,
            });
        }
    };
    range("Cb", cb, 0.50, 0.85);
    range("B/d", x1, 2.5, 4.5);
    range("Cm", cm, 0.90, 0.99);
    range("OG/d", ogd, -1.5, 0.2);
    range("omega_hat", w_hat, 0.0, 1.0);
    let has_bk = bbk > 0.0 && lbk > 0.0;
    if has_bk {
        range("b_BK/B", bbk / b, 0.01, 0.06);
        range("l_BK/L", lbk / l, 0.05, 0.40);
    }

    // Friction (Kato) with Tamiya's speed correction.
    let r_f = ((0.887 + 0.145 * cb) * (1.7 * d + cb * b) - 2.0 * og) / PI;
    let s_f = l * (1.75 * d + cb * b);
    let period = 2.0 * PI / w;
    let c_f = 1.328 * (3.22 * r_f * r_f * phi * phi / (period * nu)).powf(-0.5);
    let b_f =
        4.0 / (3.0 * PI) * rho * s_f * r_f.powi(3) * phi * w * c_f * (1.0 + 4.1 * u / (w * l));

    // Wave (regression at U = 0) with Ikeda's speed correction.
    let a11 = poly(&[-0.002222, 0.040871, -0.286866, 0.599424], x1) * x2 * x2
        + poly(&[0.010185, -0.161176, 0.904989, -1.641389], x1) * x2
        + poly(&[-0.015422, 0.220371, -1.084987, 1.834167], x1);
    let a12 = poly(
        &[
            poly(
                &[-0.0628667, 0.4989259, 0.52735, -10.7918672, 16.616327],
                x1,
            ),
            poly(
                &[0.1140667, -0.8108963, -2.2186833, 25.1269741, -37.7729778],
                x1,
            ),
            poly(
                &[-0.0589333, 0.2639704, 3.1949667, -21.8126569, 31.4113508],
                x1,
            ),
            poly(
                &[0.0107667, 0.0018704, -1.2494083, 6.9427931, -10.2018992],
                x1,
            ),
        ],
        x2,
    );
    let a13 = poly(
        &[
            poly(&[0.192207, -2.787462, 12.507855, -14.764856], x1),
            poly(&[-0.350563, 5.222348, -23.974852, 29.007851], x1),
            poly(&[0.237096, -3.535062, 16.368376, -20.539908], x1),
            poly(&[-0.067119, 0.966362, -4.407535, 5.894703], x1),
        ],
        x2,
    );
    let aa11 = poly(&[17.945, -166.294, 489.799, -493.142], x1) * x2 * x2
        + poly(&[-25.507, 236.275, -698.683, 701.494], x1) * x2
        + poly(&[9.077, -84.332, 249.983, -250.787], x1);
    let aa12 = poly(&[-16.872, 156.399, -460.689, 463.848], x1) * x2 * x2
        + poly(&[24.015, -222.507, 658.027, -660.665], x1) * x2
        + poly(&[-8.56, 79.549, -235.827, 236.579], x1);
    let aa1 = (aa11 * x3 + aa12) * (1.0 - x4) + 1.0;
    let a1 = (a11 * x4 * x4 + a12 * x4 + a13) * aa1;
    let a2 = poly(&[-1.402, 7.189, -10.993, 9.45], x4);
    const A3: [[f64; 7]; 7] = [
        [
            -7686.0287,
            30131.5678,
            -49048.9664,
            42480.7709,
            -20665.147,
            5355.2035,
            -577.8827,
        ],
        [
            61639.9103,
            -241201.0598,
            392579.5937,
            -340629.4699,
            166348.6917,
            -43358.7938,
            4714.7918,
        ],
        [
            -130677.4903,
            507996.2604,
            -826728.7127,
            722677.104,
            -358360.7392,
            95501.4948,
            -10682.8619,
        ],
        [
            -110034.6584,
            446051.22,
            -724186.4643,
            599411.9264,
            -264294.7189,
            58039.7328,
            -4774.6414,
        ],
        [
            709672.0656,
            -2803850.2395,
            4553780.5017,
            -3888378.9905,
            1839829.259,
            -457313.6939,
            46600.823,
        ],
        [
            -822735.9289,
            3238899.7308,
            -5256636.5472,
            4500543.147,
            -2143487.3508,
            538548.1194,
            -55751.1528,
        ],
        [
            299122.8727,
            -1175773.1606,
            1907356.1357,
            -1634256.8172,
            780020.9393,
            -196679.7143,
            20467.0904,
        ],
    ];
    let a3m: Vec<f64> = A3.iter().map(|row| poly(row, x2)).collect();
    let big_x = x4 - poly(&[-0.0727, 0.7, -1.2818], x1);
    let p9 = poly(
        &[
            -1.05584, 12.688, -63.70534, 172.84571, -274.05701, 257.68705, -141.40915, 44.13177,
            -7.1654, 0.0,
        ],
        big_x,
    );
    let aa3 = poly(&[-0.3767, 3.39, -10.356, 11.588], x1)
        * (poly(&[-17.102, 41.495, -33.234, 8.8007], x2) * x4
            + poly(&[36.566, -89.203, 71.8, -18.108], x2))
        * (p9 - 0.0495 * x1 * x1 + 0.4518 * x1 - 0.61655);
    let a3 = poly(&a3m, x4) + aa3;
    let bw0_hat = a1 / w_hat * (-a2 * (w_hat.ln() - a3).powi(2) / 1.44).exp();
    let wave_speed = if u > 0.0 {
        let xi = w * w * d / G_M_S2;
        let om = u * w / G_M_S2;
        let a1p = 1.0 + xi.powf(-1.2) * (-2.0 * xi).exp();
        let a2p = 0.5 + xi.powi(-1) * (-2.0 * xi).exp();
        0.5 * ((a2p + 1.0)
            + (a2p - 1.0) * (20.0 * (om - 0.3)).tanh()
            + (2.0 * a1p - a2p - 1.0) * (-150.0 * (om - 0.25).powi(2)).exp())
    } else {
        1.0
    };
    let bw_hat = bw0_hat * wave_speed;

    // Eddy at U = 0 with the speed correction.
    let ae = (-0.0182 * cb + 0.0155) * (x1 - 1.8).powi(3)
        + poly(&[-79.414, 215.695, -215.883, 93.894, -14.848], cb);
    let be1 = (-0.2 * x1 + 1.6)
        * (3.98 * cb - 5.1525)
        * ogd
        * ((0.9717 * cb * cb - 1.55 * cb + 0.723) * ogd + 0.04567 * cb + 0.9408);
    let be2 = (0.25 * ogd + 0.95) * ogd + poly(&[-219.2, 443.7, -283.3, 59.6], cb);
    let be3 = (46.5 - 15.0 * x1) * cb + 11.2 * x1 - 28.6;
    let c_r = ae * (be1 + be2 * cm.powf(be3)).exp();
    let be0_hat = 4.0 * w_hat * phi / (3.0 * PI * cb * x1.powi(3)) * c_r;
    let eddy_speed = if u > 0.0 {
        let k = 0.04 * w * l / u;
        k * k / (1.0 + k * k)
    } else {
        1.0
    };
    let be_hat = be0_hat * eddy_speed;

    // Bilge keels (no speed correction in the simplified method); none → exactly zero.
    let bbk_hat = if has_bk {
        let (x6, x7, x8) = (phi_deg, bbk / b, lbk / l);
        let f1 = (-0.3651 * cb + 0.3907) * (x1 - 2.83).powi(2) - 2.21 * cb + 2.632;
        let f2 = 0.00255 * x6 * x6 + 0.122 * x6 + 0.4794;
        let f3 = (-0.8913 * x7 * x7 - 0.0733 * x7) * x8 * x8
            + (5.2857 * x7 * x7 - 0.01185 * x7 + 0.00189) * x8;
        let bk1 = (5.0 * x7 + 0.3 * x1 - 0.2 * x8 + 0.00125 * x6 * x6 - 0.0425 * x6 - 1.86) * ogd;
        let bk2 = -15.0 * x7 + 1.2 * cb - 0.1 * x1 - 0.0657 * ogd * ogd + 0.0586 * ogd + 1.6164;
        let bk3 = 2.5 * ogd + 15.75;
        f1 * f2 * f3 * w_hat * (bk1 + bk2 * cm.powf(bk3)).exp()
    } else {
        0.0
    };

    // Lift (U > 0).
    let kappa = if cm <= 0.92 {
        0.0
    } else if cm <= 0.97 {
        0.1
    } else {
        0.3
    };
    let k_n = 2.0 * PI * d / l + kappa * (4.1 * b / l - 0.045);
    let (l0, lr) = (0.3 * d, 0.5 * d);
    let b_l =
        0.5 * rho * u * l * d * k_n * l0 * lr * (1.0 - 1.4 * og / lr + 0.7 * og * og / (l0 * lr));

    let comp_dim = |b44: f64| Component {
        b44,
        b44_hat: b44 / to_dim,
    };
    let comp_hat = |b44_hat: f64| Component {
        b44: b44_hat * to_dim,
        b44_hat,
    };
    let friction = comp_dim(b_f);
    let wave = comp_hat(bw_hat);
    let eddy = comp_hat(be_hat);
    let bilge_keel = comp_hat(bbk_hat);
    let lift = comp_dim(b_l);
    let total_dim = friction.b44 + wave.b44 + eddy.b44 + bilge_keel.b44 + lift.b44;
    let total = comp_dim(total_dim);
    let zeta = total_dim * w / (2.0 * rho * G_M_S2 * vol * gm);
    Ok(IkedaResult {
        friction,
        wave,
        eddy,
        bilge_keel,
        lift,
        total,
        zeta,
        omega_hat: w_hat,
        og_m: og,
        violations,
    })
}

/// Evaluates B44 at each amplitude and fits B44_eq(φa) = c0 + c1·φa (φa in rad) by least
/// squares; b1 = c0 and b2 = (3π/8)·c1/ω (energy per cycle; damping.rs).
pub fn fit_linear_quadratic(
    inp: &IkedaInput,
    amplitudes_deg: &[f64],
) -> Result<IkedaDamping, IkedaError> {
    let mut xs = Vec::with_capacity(amplitudes_deg.len());
    let mut ys = Vec::with_capacity(amplitudes_deg.len());
    for &a in amplitudes_deg {
        let r = simplified_ikeda(&IkedaInput {
            phi_a_deg: a,
            ..*inp
        })?;
        xs.push(a.to_radians());
        ys.push(r.total.b44);
    }
    let n = xs.len() as f64;
    let (sx, sy) = (xs.iter().sum::<f64>(), ys.iter().sum::<f64>());
    let sxx = xs.iter().map(|x| x * x).sum::<f64>();
    let sxy = xs.iter().zip(&ys).map(|(x, y)| x * y).sum::<f64>();
    let det = n * sxx - sx * sx;
    if xs.len() < 2 || det.abs() <= 1e-12 * sxx.max(1e-300) * n {
        return Err(IkedaError::TooFewAmplitudes);
    }
    let c1 = (n * sxy - sx * sy) / det;
    let c0 = (sy - c1 * sx) / n;
    if c0 < 0.0 || c1 < 0.0 {
        return Err(IkedaError::NegativeFit { b1: c0, slope: c1 });
    }
    Ok(IkedaDamping {
        b1: c0,
        b2: 3.0 * PI / 8.0 * c1 / inp.omega_rad_s,
        amplitudes_deg: amplitudes_deg.to_vec(),
        b44_eq: ys,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Kawahara et al. (2009) Fig. 1 hull proportions at L = 100 m:
    /// L/B = 6, B/d = 4, Cb = 0.65, Cm = 0.98, OG/d = −0.2, bilge keels 0.025 B × 0.2 L.
    fn base() -> IkedaInput {
        let (l, b, d) = (100.0, 100.0 / 6.0, 100.0 / 24.0);
        IkedaInput {
            lpp_m: l,
            beam_m: b,
            draft_m: d,
            cb: 0.65,
            cm: 0.98,
            kg_m: d + 0.2 * d, // OG = d − KG = −0.2 d
            gm_m: 1.0,
            phi_a_deg: 10.0,
            omega_rad_s: 0.5 / (b / (2.0 * G_M_S2)).sqrt(), // ω̂ = 0.5
            bk_breadth_m: 0.025 * b,
            bk_length_m: 0.2 * l,
            speed_m_s: 0.0,
            rho_kg_m3: 1025.0,
            nu_m2_s: 1.19e-6,
        }
    }

    #[test]
    fn components_add_up_and_omega_hat_convention() {
        let r = simplified_ikeda(&base()).unwrap();
        let sum = r.friction.b44 + r.wave.b44 + r.eddy.b44 + r.bilge_keel.b44 + r.lift.b44;
        assert!((r.total.b44 - sum).abs() < 1e-9 * sum);
        let sum_hat = r.friction.b44_hat
            + r.wave.b44_hat
            + r.eddy.b44_hat
            + r.bilge_keel.b44_hat
            + r.lift.b44_hat;
        assert!((r.total.b44_hat - sum_hat).abs() < 1e-12);
        // ω̂ = ω √(B/(2g)) was set to 0.5.
        assert!((r.omega_hat - 0.5).abs() < 1e-12);
        // B̂ = B44/(ρ V B²) √(B/(2g)).
        let inp = base();
        let vol = inp.cb * inp.lpp_m * inp.beam_m * inp.draft_m;
        let hat = r.eddy.b44 / (inp.rho_kg_m3 * vol * inp.beam_m.powi(2))
            * (inp.beam_m / (2.0 * G_M_S2)).sqrt();
        assert!((hat - r.eddy.b44_hat).abs() < 1e-15);
        assert!((r.og_m + 0.2 * inp.draft_m).abs() < 1e-12);
        assert!(r.violations.is_empty(), "{:?}", r.violations);
        assert_eq!(r.lift.b44, 0.0);
        // All components of an ordinary hull are positive; bilge keels dominate at 10°.
        for c in [r.friction, r.wave, r.eddy, r.bilge_keel] {
            assert!(c.b44 > 0.0);
        }
        eprintln!(
            "Ikeda Kawahara hull, ω̂ 0.5, 10°: F {:.5} W {:.5} E {:.5} BK {:.5} total {:.5}",
            r.friction.b44_hat,
            r.wave.b44_hat,
            r.eddy.b44_hat,
            r.bilge_keel.b44_hat,
            r.total.b44_hat
        );
    }

    #[test]
    fn no_bilge_keels_gives_zero_and_out_of_range_is_reported() {
        let r = simplified_ikeda(&IkedaInput {
            bk_breadth_m: 0.0,
            ..base()
        })
        .unwrap();
        assert_eq!(r.bilge_keel.b44, 0.0);
        let bad = IkedaInput {
            cb: 0.45,
            kg_m: 0.0,
            bk_breadth_m: 0.1 * base().beam_m,
            ..base()
        };
        let r = simplified_ikeda(&bad).unwrap();
        let names: Vec<&str> = r.violations.iter().map(|v| v.parameter).collect();
        assert!(
            names.contains(&"Cb") && names.contains(&"OG/d") && names.contains(&"b_BK/B"),
            "{names:?}"
        );
        let v = r.violations.iter().find(|v| v.parameter == "OG/d").unwrap();
        assert!((v.value - 1.0).abs() < 1e-12 && v.hi == 0.2); // OG = d − 0 = d
        assert!(simplified_ikeda(&IkedaInput {
            nu_m2_s: 0.0,
            ..base()
        })
        .is_err());
    }

    #[test]
    fn friction_scales_with_root_nu_and_root_omega() {
        let f = |i: IkedaInput| simplified_ikeda(&i).unwrap().friction.b44;
        let b0 = f(base());
        assert!(
            (f(IkedaInput {
                nu_m2_s: 4.0 * base().nu_m2_s,
                ..base()
            }) / b0
                - 2.0)
                .abs()
                < 1e-12
        );
        assert!(
            (f(IkedaInput {
                omega_rad_s: 4.0 * base().omega_rad_s,
                ..base()
            }) / b0
                - 2.0)
                .abs()
                < 1e-12
        );
        // Amplitude-independent at U = 0 (φa cancels against c_f ∝ 1/φa).
        assert!(
            (f(IkedaInput {
                phi_a_deg: 20.0,
                ..base()
            }) / b0
                - 1.0)
                .abs()
                < 1e-12
        );
        // Tamiya speed correction 1 + 4.1 U/(ωL).
        let u = 5.0;
        let w = base().omega_rad_s;
        assert!(
            (f(IkedaInput {
                speed_m_s: u,
                ..base()
            }) / b0
                - (1.0 + 4.1 * u / (w * 100.0)))
                .abs()
                < 1e-12
        );
    }

    #[test]
    fn hand_calculation_friction_and_eddy() {
        // L = 100, B = 16, d = 6, Cb = 0.65, Cm = 0.98, KG = 7 → OG = −1, φa = 10°, ω = 0.5,
        // ν = 1.19e-6, ρ = 1025. Worked by hand (calculator) from ITTC 7.5-02-07-04.5 §4.3:
        //   r_f = [(0.887 + 0.145·0.65)(1.7·6 + 0.65·16) + 2]/π = (0.98125·20.6 + 2)/π = 7.070856
        //   S_f = 100·(1.75·6 + 0.65·16) = 2090 m²
        //   T = 2π/0.5 = 12.5664 s; φa = 0.174533 rad
        //   3.22·r_f²·φa²/(T ν) = 3.22·49.9970·0.0304617/(12.5664·1.19e-6) = 3.27943e5
        //   c_f = 1.328/√3.27943e5 = 2.318992e-3
        //   B_F = 4/(3π)·1025·2090·7.070856³·0.174533·0.5·2.318992e-3 = 6.50461e4 N·m·s
        // Eddy: x1 = B/d = 2.666667, OG/d = −1/6, ω̂ = 0.5·√(16/19.62) = 0.451524
        //   A_E  = (−0.0182·0.65 + 0.0155)·0.866667³ + (−79.414·0.65⁴ + 215.695·0.65³
        //          − 215.883·0.65² + 93.894·0.65 − 14.848) = 0.0023890 + 0.0318765 = 0.0342656
        //   B_E1 = 1.066667·(−2.5655)·(−1/6)·0.949478 = 0.433046
        //   B_E2 = (0.25·(−1/6) + 0.95)·(−1/6) + (−219.2·0.65³ + 443.7·0.65² − 283.3·0.65 + 59.6)
        //        = −0.151389 + 2.720450 = 2.569061
        //   B_E3 = (46.5 − 40)·0.65 + 29.866667 − 28.6 = 5.491667; 0.98^5.491667 = 0.894987
        //   C_R  = 0.0342656·exp(0.433046 + 2.569061·0.894987) = 0.0342656·exp(2.732322) = 0.526611
        //   B̂_E  = 4·0.451524·0.174533/(3π·0.65·18.962963)·0.526611 = 1.428951e-3
        let inp = IkedaInput {
            lpp_m: 100.0,
            beam_m: 16.0,
            draft_m: 6.0,
            cb: 0.65,
            cm: 0.98,
            kg_m: 7.0,
            gm_m: 1.0,
            phi_a_deg: 10.0,
            omega_rad_s: 0.5,
            bk_breadth_m: 0.0,
            bk_length_m: 0.0,
            speed_m_s: 0.0,
            rho_kg_m3: 1025.0,
            nu_m2_s: 1.19e-6,
        };
        let r = simplified_ikeda(&inp).unwrap();
        eprintln!("hand case: B_F {} B̂_E {}", r.friction.b44, r.eddy.b44_hat);
        assert!(
            (r.friction.b44 / HAND_BF - 1.0).abs() < 1e-5,
            "{}",
            r.friction.b44
        );
        assert!(
            (r.eddy.b44_hat / HAND_BE_HAT - 1.0).abs() < 1e-5,
            "{}",
            r.eddy.b44_hat
        );
    }
    const HAND_BF: f64 = 6.50461e4;
    const HAND_BE_HAT: f64 = 1.428951e-3;

    #[test]
    fn linear_quadratic_fit_reproduces_equivalent_linear_values() {
        let inp = base();
        let k = fit_linear_quadratic(&inp, &[5.0, 10.0, 15.0, 20.0]).unwrap();
        assert!(k.b1 > 0.0 && k.b2 > 0.0);
        // At each amplitude, b1 + (8/(3π)) b2 ω φa is close to the Ikeda B44 (near-linear in φa).
        for (a, b44) in k.amplitudes_deg.iter().zip(&k.b44_eq) {
            let eq = k.b1 + 8.0 / (3.0 * PI) * k.b2 * inp.omega_rad_s * a.to_radians();
            assert!((eq / b44 - 1.0).abs() < 0.05);
        }
        assert!(fit_linear_quadratic(&inp, &[10.0]).is_err());
    }
}
