//! Coupled heave, roll and pitch of a ship in a longitudinal regular wave, with the hydrostatic
//! and Froude–Krylov loads integrated over the **instantaneous wetted mesh** at every step (the
//! LaiDyn approach of Matusiak, Dynamics of a Rigid Ship, eqs. (7.27) and (10.1)–(10.5)).
//!
//! Coordinates q = (z_G, φ, θ): the earth height of G (up), heel (starboard down) and trim
//! (bow down), body → earth rotation R_y(θ)·R_x(φ) as in [`crate::hydrostatics::pose`]. G stays
//! at fixed horizontal coordinates of a frame moving with the ship's speed; surge, sway and yaw
//! are held (their constraint forces do no work). Lagrange's equations for this constrained
//! rigid body, ω_body = (φ̇, θ̇·cos φ, −θ̇·sin φ), are
//!
//! * (m + A₃₃)·z̈ + A₃₅·θ̈ + B₃₃·ż + B₃₅·θ̇ = F_Z − m·g,
//! * I₄₄·φ̈ − (I_z − I_y)·θ̇²·sin φ·cos φ + I₄₄·(2α·φ̇ + γ·φ̇³) = M_G·(cos θ, 0, −sin θ),
//! * (I_y·cos²φ + I_z·sin²φ + A₅₅)·θ̈ + A₅₃·z̈ + 2(I_z − I_y)·sin φ·cos φ·φ̇·θ̇ + B₅₃·ż + B₅₅·θ̇
//!   = M_G,Y,
//!
//! with F and M_G (about G, earth frame) from [`PreparedHull::pressure_loads`], I₄₄ the roll
//! inertia including added inertia, A and B the linear radiation (added mass and damping) of
//! heave and pitch, and the roll damping in the (α, γ) form (linear plus cubic in the roll
//! velocity). The accelerations come from solving the 2×2 heave–pitch system at each evaluation;
//! time steps are classical RK4 ([`super::integrate`]).

use super::integrate::rk4_step;
use super::roll_setup::RollDamping;
use crate::hydrostatics::froude_krylov::{FkPressure, PressureLoads};
use crate::hydrostatics::pose::FloatingPosition;
use crate::hydrostatics::wave::LongitudinalWave;
use crate::hydrostatics::PreparedHull;
use crate::G_M_S2;
use nalgebra::{Point3, SVector, Vector3};
use serde::Serialize;
use thiserror::Error;

/// State (z_G m, φ rad, θ rad, ż, φ̇, θ̇).
pub(crate) type State3 = SVector<f64, 6>;

#[derive(Debug, Clone, Error, PartialEq)]
pub enum ThreeDofError {
    #[error("3-DOF model input {name} = {value} is not valid: {reason}")]
    BadInput {
        name: &'static str,
        value: f64,
        reason: &'static str,
    },
    #[error("3-DOF simulation: the state is not finite at t = {t_s:.3} s")]
    NotFinite { t_s: f64 },
}

/// Mass properties. The roll inertia includes the roll added inertia (the 1-DOF model's
/// I + A₄₄); pitch and yaw are rigid-body values (added pitch inertia is in [`Radiation`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, schemars::JsonSchema)]
pub struct MassProperties {
    pub mass_kg: f64,
    /// G in the ship frame (x from AP, y to port, z from baseline), m.
    pub gravity_m: [f64; 3],
    pub roll_inertia_kg_m2: f64,
    pub pitch_inertia_kg_m2: f64,
    pub yaw_inertia_kg_m2: f64,
}

/// Linear heave–pitch radiation: index 0 heave (m, up), 1 pitch (rad, bow down).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, schemars::JsonSchema)]
pub struct Radiation {
    /// A₃₃ kg, A₃₅ kg·m / A₅₃, A₅₅ kg·m².
    pub added_mass: [[f64; 2]; 2],
    /// B₃₃ N·s/m, B₃₅ N·s / B₅₃, B₅₅ N·m·s.
    pub damping: [[f64; 2]; 2],
}

/// A regular wave travelling along the ship, seen from the ship moving at its speed: the crest
/// is `crest_at_start_from_ap_m` from the AP (ship upright) at t = 0 and moves at
/// `crest_velocity_m_s` (+ forward) relative to the ship.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TravellingWave {
    pub length_m: f64,
    pub height_m: f64,
    pub crest_at_start_from_ap_m: f64,
    pub crest_velocity_m_s: f64,
    pub pressure: FkPressure,
}

/// The ship: hull, mass, radiation, roll damping and water density.
#[derive(Debug, Clone, Copy)]
pub struct HeaveRollPitch<'a> {
    pub hull: &'a PreparedHull,
    pub mass: MassProperties,
    pub radiation: Radiation,
    pub roll_damping: RollDamping,
    pub rho_kg_m3: f64,
    /// `None` in calm water.
    pub wave: Option<TravellingWave>,
}

/// Loads at one state and time: F/ρg and M_G/ρg in the earth frame, and the position.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InstantLoads {
    pub position: FloatingPosition,
    pub loads: PressureLoads,
    /// M/ρg about G, earth frame, m⁴.
    pub moment_about_g_m4: [f64; 3],
}

impl<'a> HeaveRollPitch<'a> {
    /// Checks the inputs.
    pub fn validate(&self) -> Result<(), ThreeDofError> {
        let bad = |name, value, reason| {
            Err(ThreeDofError::BadInput {
                name,
                value,
                reason,
            })
        };
        for (name, v) in [
            ("mass_kg", self.mass.mass_kg),
            ("roll_inertia_kg_m2", self.mass.roll_inertia_kg_m2),
            ("pitch_inertia_kg_m2", self.mass.pitch_inertia_kg_m2),
            ("yaw_inertia_kg_m2", self.mass.yaw_inertia_kg_m2),
            ("rho_kg_m3", self.rho_kg_m3),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return bad(name, v, "must be a positive number");
            }
        }
        let a = &self.radiation.added_mass;
        if !(a[0][0] >= 0.0 && a[1][1] >= 0.0) {
            return bad("added mass", a[0][0].min(a[1][1]), "diagonal must be ≥ 0");
        }
        if !(self.roll_damping.alpha_per_s >= 0.0 && self.roll_damping.gamma_s >= 0.0) {
            return bad(
                "roll damping",
                self.roll_damping.alpha_per_s.min(self.roll_damping.gamma_s),
                "α and γ must be ≥ 0",
            );
        }
        if let Some(w) = &self.wave {
            if !(w.length_m.is_finite() && w.length_m > 0.0) {
                return bad("wave length", w.length_m, "must be positive");
            }
            if !(w.height_m.is_finite() && w.height_m >= 0.0) {
                return bad("wave height", w.height_m, "must be ≥ 0");
            }
            if !(w.crest_velocity_m_s.is_finite() && w.crest_at_start_from_ap_m.is_finite()) {
                return bad("crest motion", w.crest_velocity_m_s, "must be finite");
            }
        }
        Ok(())
    }

    fn g_rel(&self) -> Vector3<f64> {
        let g = self.mass.gravity_m;
        Point3::new(g[0], g[1], g[2]) - self.hull.reference
    }

    /// The floating position of state `y`: depth of the reference point such that G is at
    /// earth height z_G.
    pub fn position(&self, y: &State3) -> FloatingPosition {
        let mut pos = FloatingPosition {
            heel_rad: y[1],
            trim_rad: y[2],
            depth_m: 0.0,
        };
        let gr = pos.rotation() * self.g_rel();
        pos.depth_m = gr.z - y[0];
        pos
    }

    /// The state of floating position `pos` at rest.
    pub fn state_at(&self, pos: &FloatingPosition) -> State3 {
        let gr = pos.rotation() * self.g_rel();
        State3::new(
            gr.z - pos.depth_m,
            pos.heel_rad,
            pos.trim_rad,
            0.0,
            0.0,
            0.0,
        )
    }

    /// The surface at time `t` for a ship at `pos` (crest fixed in the frame moving with G).
    fn wave_at(&self, pos: &FloatingPosition, t: f64) -> LongitudinalWave {
        let Some(w) = &self.wave else {
            return LongitudinalWave {
                length_m: 1.0,
                height_m: 0.0,
                crest_x_m: 0.0,
            };
        };
        let gr = pos.rotation() * self.g_rel();
        let upright_gx = self.g_rel().x;
        LongitudinalWave {
            length_m: w.length_m,
            height_m: w.height_m,
            // Reduced to one wave length: the same surface, small phases.
            crest_x_m: (w.crest_at_start_from_ap_m + w.crest_velocity_m_s * t)
                .rem_euclid(w.length_m)
                + (gr.x - upright_gx),
        }
    }

    /// Pressure loads at state `y` and time `t`.
    pub fn loads(&self, y: &State3, t: f64) -> InstantLoads {
        let pos = self.position(y);
        let wave = self.wave_at(&pos, t);
        let model = self.wave.map_or(FkPressure::Hydrostatic, |w| w.pressure);
        let loads = self.hull.pressure_loads(&pos, &wave, model);
        let gr = pos.rotation() * self.g_rel();
        let ge = [gr.x, gr.y, gr.z - pos.depth_m];
        InstantLoads {
            position: pos,
            loads,
            moment_about_g_m4: loads.moment_about(&ge),
        }
    }

    /// Roll generalised force Q_φ = M_G·(cos θ, 0, −sin θ), N·m.
    fn roll_force(&self, l: &InstantLoads, trim_rad: f64) -> f64 {
        let (st, ct) = trim_rad.sin_cos();
        let mg = &l.moment_about_g_m4;
        self.rho_kg_m3 * G_M_S2 * (mg[0] * ct - mg[2] * st)
    }

    /// Instantaneous metacentric height −(∂Q_φ/∂φ)/(m·g) at the heave, pitch and time of `y`,
    /// upright (central difference over ±`delta_rad` of heel), m.
    pub fn upright_gm_m(&self, y: &State3, t: f64, delta_rad: f64) -> f64 {
        let q = |phi: f64| {
            let mut s = *y;
            s[1] = phi;
            self.roll_force(&self.loads(&s, t), s[2])
        };
        -(q(delta_rad) - q(-delta_rad)) / (2.0 * delta_rad) / (self.mass.mass_kg * G_M_S2)
    }

    /// Time derivative of the state.
    pub(crate) fn rhs(&self, t: f64, y: &State3) -> State3 {
        let l = self.loads(y, t);
        let rg = self.rho_kg_m3 * G_M_S2;
        let m = &self.mass;
        let (sp, cp) = y[1].sin_cos();
        let (zd, pd, td) = (y[3], y[4], y[5]);
        let diz = m.yaw_inertia_kg_m2 - m.pitch_inertia_kg_m2;
        let mg = &l.moment_about_g_m4;
        let q_roll = self.roll_force(&l, y[2]);
        let d = &self.roll_damping;
        let roll_acc = (q_roll + diz * td * td * sp * cp) / m.roll_inertia_kg_m2
            - (2.0 * d.alpha_per_s * pd + d.gamma_s * pd * pd * pd);
        let a = &self.radiation.added_mass;
        let b = &self.radiation.damping;
        let f_heave = rg * l.loads.force_m3[2] - m.mass_kg * G_M_S2 - b[0][0] * zd - b[0][1] * td;
        let f_pitch = rg * mg[1] - b[1][0] * zd - b[1][1] * td - 2.0 * diz * sp * cp * pd * td;
        let m11 = m.mass_kg + a[0][0];
        let m22 = m.pitch_inertia_kg_m2 * cp * cp + m.yaw_inertia_kg_m2 * sp * sp + a[1][1];
        let (m12, m21) = (a[0][1], a[1][0]);
        let det = m11 * m22 - m12 * m21;
        let z_acc = (m22 * f_heave - m12 * f_pitch) / det;
        let t_acc = (m11 * f_pitch - m21 * f_heave) / det;
        State3::new(zd, pd, td, z_acc, roll_acc, t_acc)
    }

    /// Runs `steps` RK4 steps of `dt_s` from `y0` at t = 0, calling `observe(t, y)` after the
    /// start and after every step; stops early when `observe` returns `false`.
    pub fn run<O>(
        &self,
        y0: State3,
        dt_s: f64,
        steps: usize,
        mut observe: O,
    ) -> Result<State3, ThreeDofError>
    where
        O: FnMut(f64, &State3) -> bool,
    {
        self.validate()?;
        if !(dt_s.is_finite() && dt_s > 0.0) {
            return Err(ThreeDofError::BadInput {
                name: "time step",
                value: dt_s,
                reason: "must be positive",
            });
        }
        let mut f = |t: f64, y: &State3| self.rhs(t, y);
        let mut y = y0;
        if !observe(0.0, &y) {
            return Ok(y);
        }
        for i in 0..steps {
            let t = i as f64 * dt_s;
            y = rk4_step(&mut f, t, &y, dt_s);
            let t1 = (i + 1) as f64 * dt_s;
            if !y.iter().all(|v| v.is_finite()) {
                return Err(ThreeDofError::NotFinite { t_s: t1 });
            }
            if !observe(t1, &y) {
                break;
            }
        }
        Ok(y)
    }
}

#[cfg(test)]
#[path = "heave_roll_pitch_tests.rs"]
mod tests;
