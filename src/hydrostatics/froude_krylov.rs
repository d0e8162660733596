//! Hydrostatic and Froude–Krylov loads by pressure integration over the instantaneous wetted
//! hull under a longitudinal wave (Matusiak, Dynamics of a Rigid Ship,
//! eq. (7.27)):
//! F = −∫ p n dS, M = −∫ p (r × n) dS over the wetted (sub-)triangles of [`super::wave_cut`].
//!
//! The pressure, divided by ρg, vanishes on the surface Z = ζ(X) so the wetted triangles alone
//! close the integral:
//! * [`FkPressure::Hydrostatic`]: p/ρg = ζ − Z, hydrostatic below the wave profile (the
//!   quasi-static stability rules' model, no Smith effect);
//! * [`FkPressure::Linear`]: p/ρg = ζ·e^{k(Z − ζ)} − Z, the linear deep-water wave pressure
//!   stretched to the surface (Matusiak, eq. (6.31); the Smith effect).
//!
//! The −Z part is integrated in closed form, the ζ part with Radon's 7-point rule on each
//! wetted sub-triangle. In calm water the loads are exactly the buoyancy ρg∇ through B.

use super::integrals::PreparedHull;
use super::pose::FloatingPosition;
use super::wave::LongitudinalWave;
use super::wave_cut::{cut_triangles, Phase, Surface, RULE7};
use serde::Serialize;
use std::f64::consts::PI;

/// Pressure model under the wave.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum FkPressure {
    /// p = ρg(ζ − Z): hydrostatic below the profile, no Smith effect.
    #[default]
    Hydrostatic,
    /// p = ρg(ζ·e^{k(Z−ζ)} − Z): linear wave pressure with stretching (Smith effect).
    Linear,
}

/// Pressure loads divided by ρg, in the earth frame of the floating position (origin at the
/// still-water surface above the hull's reference point).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PressureLoads {
    /// F/ρg, m³.
    pub force_m3: [f64; 3],
    /// M/ρg about the earth origin, m⁴.
    pub moment_m4: [f64; 3],
    /// First moments of the vertical force, ∫X dF_Z/ρg and ∫Y dF_Z/ρg, m⁴: the centre of the
    /// vertical force (the quasi-static "centre of buoyancy" in a wave) is their ratio to F_Z.
    pub vertical_moment_m4: [f64; 2],
}

impl PressureLoads {
    /// Moment M/ρg about the earth point `o`.
    pub(crate) fn moment_about(&self, o: &[f64; 3]) -> [f64; 3] {
        let f = &self.force_m3;
        let m = &self.moment_m4;
        [
            m[0] - (o[1] * f[2] - o[2] * f[1]),
            m[1] - (o[2] * f[0] - o[0] * f[2]),
            m[2] - (o[0] * f[1] - o[1] * f[0]),
        ]
    }
}

#[inline]
fn cross(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Meshes with more triangles than this are integrated in fixed chunks in parallel; the chunk
/// sums are added in chunk order, so the result does not depend on thread scheduling.
const PARALLEL_MIN_TRIANGLES: usize = 3000;

impl PreparedHull {
    /// Loads of the pressure `model` of `wave` on the hull at `pos`.
    pub(crate) fn pressure_loads(
        &self,
        pos: &FloatingPosition,
        wave: &LongitudinalWave,
        model: FkPressure,
    ) -> PressureLoads {
        let s = Surface {
            k: 2.0 * PI / wave.length_m,
            amp: 0.5 * wave.height_m,
            x_c: wave.crest_x_m - self.reference.x,
        };
        let tris = self.triangle_indices();
        if tris.len() < PARALLEL_MIN_TRIANGLES {
            let mut acc = LoadSums::default();
            self.cut_below_wave(
                pos,
                &s,
                |_| {},
                |a, b, c, ph| acc.add(&s, model, a, b, c, ph),
            );
            return acc.finish();
        }
        use rayon::prelude::*;
        // One parallel pass: each chunk moves its own vertices (shared ones twice) and cuts
        // its triangles; the chunk sums are added in chunk order.
        let parts: Vec<LoadSums> = self
            .triangle_chunks()
            .par_iter()
            .map(|chunk| {
                let mut verts = Vec::with_capacity(chunk.vertices.len());
                self.wave_vertices(pos, &s, &mut verts, Some(&chunk.vertices));
                let mut acc = LoadSums::default();
                cut_triangles(
                    &chunk.triangles,
                    &verts,
                    &s,
                    |_| {},
                    |a, b, c, ph| acc.add(&s, model, a, b, c, ph),
                );
                acc
            })
            .collect();
        let mut total = LoadSums::default();
        for p in &parts {
            for k in 0..3 {
                total.f[k] += p.f[k];
                total.m[k] += p.m[k];
            }
            for k in 0..2 {
                total.vm[k] += p.vm[k];
            }
        }
        total.finish()
    }
}

/// Running sums of F/ρg and M/ρg.
#[derive(Default)]
struct LoadSums {
    f: [f64; 3],
    m: [f64; 3],
    vm: [f64; 2],
}

impl LoadSums {
    #[inline]
    fn add(
        &mut self,
        s: &Surface,
        model: FkPressure,
        a: &[f64; 3],
        b: &[f64; 3],
        c: &[f64; 3],
        phase: Option<Phase>,
    ) {
        let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
        let n = cross(&u, &v); // 2·area·n̂
                               // Mean of −Z and of −Z·r over the triangle (exact: (Σ zᵢrᵢ + Σz·Σr)/12).
        let sr = [a[0] + b[0] + c[0], a[1] + b[1] + c[1], a[2] + b[2] + c[2]];
        let mut p_mean = -sr[2] / 3.0;
        let mut pr_mean = [0.0f64; 3];
        for (k, pr) in pr_mean.iter_mut().enumerate() {
            *pr = -(a[2] * a[k] + b[2] * b[k] + c[2] * c[k] + sr[2] * sr[k]) / 12.0;
        }
        if s.amp != 0.0 {
            // Σ_q w_q·p_q·r_q = Σ_i r_i·m_i with m_i = Σ_q w_q·λ_qi·p_q (r is linear).
            let xs = RULE7.map(|(l1, l2, _)| l1 * a[0] + l2 * b[0] + (1.0 - l1 - l2) * c[0]);
            let zeta = s.zeta_rule7(&xs, [a[0], b[0], c[0]], phase);
            let mut mi = [0.0f64; 3];
            for (&(l1, l2, w), e) in RULE7.iter().zip(zeta) {
                let pe = match model {
                    FkPressure::Hydrostatic => e,
                    FkPressure::Linear => {
                        let z = l1 * a[2] + l2 * b[2] + (1.0 - l1 - l2) * c[2];
                        e * (s.k * (z - e)).exp()
                    }
                };
                let we = w * pe;
                mi[0] += l1 * we;
                mi[1] += l2 * we;
                mi[2] += (1.0 - l1 - l2) * we;
            }
            p_mean += mi[0] + mi[1] + mi[2];
            for k in 0..3 {
                pr_mean[k] += mi[0] * a[k] + mi[1] * b[k] + mi[2] * c[k];
            }
        }
        let mr = cross(&pr_mean, &n);
        for k in 0..3 {
            self.f[k] -= 0.5 * n[k] * p_mean;
            self.m[k] -= 0.5 * mr[k];
        }
        self.vm[0] -= 0.5 * n[2] * pr_mean[0];
        self.vm[1] -= 0.5 * n[2] * pr_mean[1];
    }

    fn finish(self) -> PressureLoads {
        PressureLoads {
            force_m3: self.f,
            moment_m4: self.m,
            vertical_moment_m4: self.vm,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::primitives::{box_mesh, wigley};
    use crate::hydrostatics::model::HullModel;

    const L: f64 = 100.0;
    const B: f64 = 20.0;
    const D: f64 = 10.0;
    const T: f64 = 5.0;

    fn rel(a: f64, b: f64, scale: f64) -> f64 {
        (a - b).abs() / scale
    }

    /// Calm water: the pressure integral is the buoyancy ∇ acting up through B, exactly.
    #[test]
    fn calm_water_loads_are_the_buoyancy_through_b() {
        let mesh = wigley(L, B, T, 8.0, 40, 12);
        let hull = HullModel::new(&mesh, L, B, 8.0).prepared;
        let calm = LongitudinalWave::new(L, 0.0, 0.0).unwrap();
        for pos in [
            FloatingPosition::upright(T),
            FloatingPosition {
                heel_rad: 0.5,
                trim_rad: -0.03,
                depth_m: 4.2,
            },
        ] {
            for model in [FkPressure::Hydrostatic, FkPressure::Linear] {
                let p = hull.pressure_loads(&pos, &calm, model);
                let i = hull.integrate(&pos);
                let v = i.volume_m3;
                assert!(rel(p.force_m3[2], v, v) < 1e-12, "{:?}", p.force_m3);
                assert!(p.force_m3[0].abs() < 1e-10 * v && p.force_m3[1].abs() < 1e-10 * v);
                assert!(rel(p.moment_m4[0], i.volume_moment[1], v * L) < 1e-12);
                assert!(rel(p.moment_m4[1], -i.volume_moment[0], v * L) < 1e-12);
                assert!(p.moment_m4[2].abs() < 1e-10 * v * L);
            }
        }
    }

    /// Box upright at draft T under ζ = a·cos(k(X − X_c)), hydrostatic below the profile:
    /// F = ρg∫(−ζ', 0, 1) dV, so with columns from −T to ζ,
    /// F_X = −B[Tζ + ζ²/2], F_Z = B∫(T + ζ)dX, M_Y = −∫X dV − ∫Zζ' dV with
    /// ∫Zζ' dV = (B/2)[ζ³/3 − T²ζ] (brackets: values at the ends X = ±L/2).
    #[test]
    fn box_in_a_wave_matches_the_closed_form_and_converges() {
        let (lam, hgt) = (70.0, 3.0);
        let (a, k) = (0.5 * hgt, 2.0 * PI / lam);
        let xc = 13.0;
        let (x0, x1) = (-0.5 * L, 0.5 * L);
        let z = |x: f64| a * (k * (x - xc)).cos();
        let ends = |f: &dyn Fn(f64) -> f64| f(x1) - f(x0);
        let s1 = |x: f64| (k * (x - xc)).sin() / k;
        let sx = |x: f64| x * (k * (x - xc)).sin() / k + (k * (x - xc)).cos() / (k * k);
        let vol = B * (T * L + a * ends(&s1));
        let fx = -B * ends(&|x| T * z(x) + 0.5 * z(x) * z(x));
        let zz = 0.5 * B * ends(&|x| z(x).powi(3) / 3.0 - T * T * z(x));
        let my = -B * a * ends(&sx) - zz;
        let wave = LongitudinalWave::new(lam, hgt, xc + 0.5 * L).unwrap();
        let mut errs = Vec::new();
        for nx in [25, 50, 100] {
            let hull = HullModel::new(&box_mesh(L, B, D, nx, 4, 4), L, B, D).prepared;
            let p = hull.pressure_loads(
                &FloatingPosition::upright(T),
                &wave,
                FkPressure::Hydrostatic,
            );
            let e = [
                rel(p.force_m3[2], vol, vol),
                rel(p.force_m3[0], fx, vol),
                rel(p.moment_m4[1], my, vol * L),
                rel(p.moment_m4[0], 0.0, vol * B),
                rel(p.force_m3[1], 0.0, vol),
            ];
            errs.push(e.iter().fold(0.0f64, |m, v| m.max(*v)));
        }
        assert!(errs[2] < 2e-5, "errors {errs:?}");
        assert!(
            errs[1] < 0.3 * errs[0] && errs[2] < 0.3 * errs[1],
            "O(Δx²): {errs:?}"
        );
    }

    /// The vertical force and the roll moment are the quasi-static wave integrals' volume and
    /// ∫Y dV on the same cut (identical integrands), for any position.
    #[test]
    fn vertical_force_and_roll_moment_equal_the_wave_integrals() {
        // The second mesh is above the parallel threshold.
        for (nx, nz) in [(40, 12), (80, 24)] {
            let hull = HullModel::new(&wigley(L, B, T, 8.0, nx, nz), L, B, 8.0).prepared;
            let wave = LongitudinalWave::new(L, 2.0, 30.0).unwrap();
            let pos = FloatingPosition {
                heel_rad: 0.3,
                trim_rad: 0.01,
                depth_m: 4.8,
            };
            let p = hull.pressure_loads(&pos, &wave, FkPressure::Hydrostatic);
            let i = hull.integrate_wave(&pos, &wave);
            assert!(rel(p.force_m3[2], i.volume_m3, i.volume_m3) < 1e-12);
            // The vertical force's moments are ∫X dV and ∫Y dV (same integrands).
            assert!(rel(p.vertical_moment_m4[0], i.volume_moment[0], i.volume_m3 * L) < 1e-12);
            assert!(rel(p.vertical_moment_m4[1], i.volume_moment[1], i.volume_m3 * B) < 1e-12);
            // Roll moment: −∫p(Y n_Z − Z n_Y)dS equals ∫Y dV up to the cut's discretisation.
            assert!(rel(p.moment_m4[0], i.volume_moment[1], i.volume_m3 * B) < 1e-4);
            let again = hull.pressure_loads(&pos, &wave, FkPressure::Hydrostatic);
            assert_eq!(p, again, "{} triangles", hull.triangle_count());
        }
    }

    /// Linear pressure with stretching on the upright box: only the bottom (n_Z = −1, Z = −T)
    /// carries a vertical force, F_Z = B∫(T + ζ·e^{−k(T + ζ)})dX, by Simpson's rule here.
    #[test]
    fn smith_effect_reduces_the_wave_part_of_the_vertical_force() {
        let (lam, hgt, xc) = (80.0, 4.0, 10.0);
        let (a, k) = (0.5 * hgt, 2.0 * PI / lam);
        let g = |x: f64| {
            let z = a * (k * (x - xc)).cos();
            B * (T + z * (-k * (T + z)).exp())
        };
        let n = 2000;
        let h = L / n as f64;
        let simpson: f64 = (0..=n)
            .map(|i| {
                let w = if i == 0 || i == n {
                    1.0
                } else if i % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                w * g(-0.5 * L + i as f64 * h)
            })
            .sum::<f64>()
            * h
            / 3.0;
        let hull = HullModel::new(&box_mesh(L, B, D, 100, 4, 4), L, B, D).prepared;
        let wave = LongitudinalWave::new(lam, hgt, xc + 0.5 * L).unwrap();
        let pos = FloatingPosition::upright(T);
        let lin = hull.pressure_loads(&pos, &wave, FkPressure::Linear);
        assert!(
            rel(lin.force_m3[2], simpson, simpson) < 1e-5,
            "{lin:?} vs {simpson}"
        );
        // The variation of the force as crest and trough pass amidships is smaller than
        // without the Smith effect.
        let swing = |model| {
            let f = |crest: f64| {
                let w = LongitudinalWave::new(lam, hgt, crest + 0.5 * L).unwrap();
                hull.pressure_loads(&pos, &w, model).force_m3[2]
            };
            f(0.0) - f(0.5 * lam)
        };
        let (lin, hyd) = (swing(FkPressure::Linear), swing(FkPressure::Hydrostatic));
        assert!(
            lin * hyd > 0.0 && lin.abs() < 0.95 * hyd.abs(),
            "{lin} vs {hyd}"
        );
    }
}
