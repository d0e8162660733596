//! The ship's hull as the parametric-roll checks see it: [`WaveStability`] (GM and GZ in a
//! longitudinal wave, the ship balanced in sinkage and trim at constant displacement,
//! PR Level 1 method (b)) and [`WaterplaneSource`] (calm-water waterplane at a draft and trim,
//! method (a)),
//! both on the hydrostatics engine.
//!
//! **GM in a wave** is KB + BM − KG on the wave-cut hull at the balanced position
//! (PR Level 1 method (b), first reading): KB the body height of the centre of buoyancy, BM = I_T/V
//! with I_T the transverse second moment of the horizontal projection of the cut about its
//! centre. For a wave that does not vary across the ship this is the exact initial slope of
//! GZ: heeling about a longitudinal axis moves each section's wedge about its own waterline
//! at height ζ(X), so the wedge moments add up to I_T δφ (checked against the slope of the
//! engine's GZ in the tests) when the ship floats level; trimmed by θ in the wave, the engine's
//! heel about the trimmed body axis adds an O(θ·k·a) roll–yaw coupling (0.1 % of GM in the
//! test). One balance per crest position instead of two heeled ones.
//!
//! **GZ in a wave** is the engine's free-trim curve with [`Water::Wave`]: the whole curve with
//! its characteristic angles ([`HullInWaves::gz_curve`], `gz_curve`), or a plain continuation
//! in heel for the time-domain tables ([`WaveStability::gz_in_wave`]).

use super::sources::{
    ChainFailure, SourceError, WaterplaneAtDraft, WaterplaneSource, WavePoint, WaveStability,
};
use crate::hydrostatics::equilibrium::{
    solve_at_heel, solve_upright, Equilibrium, EquilibriumError, Problem, SolverSettings, Target,
    TrimMode,
};
use crate::hydrostatics::froude_krylov::FkPressure;
use crate::hydrostatics::gz::{
    gz_curve_with, upright_equilibrium, GzError, GzOptions, GzResult, Loading,
};
use crate::hydrostatics::model::HullModel;
use crate::hydrostatics::pose::FloatingPosition;
use crate::hydrostatics::pose_check::check_floating;
use crate::hydrostatics::tanks::LiquidShift;
use crate::hydrostatics::water::{LongitudinalWave, Water};
use crate::hydrostatics::wave::WaveError;
use rayon::prelude::*;
use serde::Serialize;
use std::sync::Arc;
use thiserror::Error;

#[derive(Debug, Error)]
pub enum HullWaveError {
    #[error(transparent)]
    Wave(#[from] WaveError),
    #[error("calm-water upright equilibrium: {0}")]
    Calm(EquilibriumError),
    #[error("balance in the wave λ = {wave_length_m:.3} m, H = {wave_height_m:.3} m, crest at {crest_x_m:.3} m from AP: {source}")]
    Balance {
        wave_length_m: f64,
        wave_height_m: f64,
        crest_x_m: f64,
        source: EquilibriumError,
    },
    #[error("GZ in the wave: {0}")]
    Gz(#[from] GzError),
    #[error("heels for a GZ table must be ≥ 0 and increasing (got {heel_deg}°)")]
    BadHeels { heel_deg: f64 },
    #[error("waterplane at draft {draft_m} m: {reason}")]
    BadDraft { draft_m: f64, reason: &'static str },
}

/// The balance that ended a [`HullInWaves::gm_chain`]: its index in the chain.
#[derive(Debug)]
pub struct ChainBalanceError {
    pub index: usize,
    pub source: HullWaveError,
}

/// GM of the balanced ship in one water (calm or a wave).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, schemars::JsonSchema)]
pub struct BalancedGm {
    /// Crest position from AP (`None` in calm water).
    pub crest_from_ap_m: Option<f64>,
    pub gm_m: f64,
    pub kb_m: f64,
    pub bm_m: f64,
    /// Draft at Lpp/2 and trim T_fwd − T_aft of the balanced position.
    pub draft_m: f64,
    pub trim_m: f64,
    pub iterations: usize,
}

/// The hull and loading condition, with the calm upright equilibrium as starting point.
#[derive(Debug, Clone)]
pub struct HullInWaves<'a> {
    pub hull: &'a HullModel,
    pub loading: Loading,
    calm: Equilibrium,
    settings: SolverSettings,
    /// Largest heel step of the GZ continuation, degrees.
    pub max_heel_step_deg: f64,
    /// Pressure below the wave: hydrostatic below the profile (default) or with the Smith
    /// effect; with the latter GM is the slope of GZ (±[`SMITH_GM_HEEL_RAD`]), KB and BM NaN.
    pub pressure: FkPressure,
    /// Slack tanks whose liquid [`Self::gz_curve`] settles at every heel and trim
    /// (`free_surface = "shift"`; the liquid's surface stays level, as in calm water). Every
    /// GM here, and [`WaveStability::gz_in_wave`], keep `loading.gravity`, the
    /// free-surface-corrected G of IS Code 2008 Part B 3.3.
    pub liquids: Option<Arc<LiquidShift>>,
}

/// Heel of the central difference that gives GM with the Smith effect, rad.
pub const SMITH_GM_HEEL_RAD: f64 = 0.01;

impl<'a> HullInWaves<'a> {
    pub fn new(hull: &'a HullModel, loading: Loading) -> Result<Self, HullWaveError> {
        let calm = upright_equilibrium(hull, &loading).map_err(HullWaveError::Calm)?;
        Ok(Self {
            hull,
            loading,
            calm,
            settings: SolverSettings::for_length(hull.lpp_m),
            max_heel_step_deg: 2.5,
            pressure: FkPressure::Hydrostatic,
            liquids: None,
        })
    }

    /// The water of `wave` under this pressure model.
    pub fn water(&self, wave: &LongitudinalWave) -> Water {
        match self.pressure {
            FkPressure::Hydrostatic => Water::Wave(*wave),
            FkPressure::Linear => Water::WaveSmith(*wave),
        }
    }

    fn target(&self) -> Target {
        Target {
            volume_m3: self.loading.displacement_t / self.loading.water_density_t_m3,
            gravity: self.loading.gravity,
        }
    }

    /// Solves at `heel_rad` in `water` from `guess`.
    fn solve(
        &self,
        water: &Water,
        heel_rad: f64,
        guess: FloatingPosition,
    ) -> Result<Equilibrium, EquilibriumError> {
        let target = self.target();
        let p = Problem {
            hull: &self.hull.prepared,
            target: &target,
            settings: &self.settings,
            length_m: self.hull.lpp_m,
            water,
        };
        let e = solve_at_heel(&p, heel_rad, TrimMode::Free, guess).or_else(|e| {
            if heel_rad == 0.0 {
                solve_upright(&p, TrimMode::Free, self.hull.z_range_m)
            } else {
                Err(e)
            }
        })?;
        // A converged balance in a wave is still checked against the hull.
        check_floating(self.hull, &e.position, &e.integrals).map_err(|defect| {
            EquilibriumError::OutsideHull {
                heel_deg: heel_rad.to_degrees(),
                defect,
            }
        })?;
        Ok(e)
    }

    /// Upright balance (free trim, displacement held) in `wave`, from the calm position.
    pub fn balance(&self, wave: &LongitudinalWave) -> Result<Equilibrium, HullWaveError> {
        self.balance_from(wave, self.calm.position)
    }

    /// Upright balance in `wave` from `guess`; if Newton fails from there, from the calm
    /// position (and then from rest). Converges to the same tolerances as [`Self::balance`].
    pub fn balance_from(
        &self,
        wave: &LongitudinalWave,
        guess: FloatingPosition,
    ) -> Result<Equilibrium, HullWaveError> {
        let water = self.water(wave);
        let up = FloatingPosition {
            heel_rad: 0.0,
            ..guess
        };
        let r = if up == self.calm.position {
            self.solve(&water, 0.0, up)
        } else {
            self.solve(&water, 0.0, up)
                .or_else(|_| self.solve(&water, 0.0, self.calm.position))
        };
        r.map_err(|source| HullWaveError::Balance {
            wave_length_m: wave.length_m,
            wave_height_m: wave.height_m,
            crest_x_m: wave.crest_x_m,
            source,
        })
    }

    /// GM along a chain of nearby waves (e.g. rising heights at one crest phase): each balance
    /// starts from the previous ones, extrapolated linearly in the wave height when it
    /// changes (a predictor only: every balance converges to the solver tolerances). The
    /// first failure ends the chain with its index.
    pub fn gm_chain(
        &self,
        waves: &[LongitudinalWave],
    ) -> Result<Vec<BalancedGm>, ChainBalanceError> {
        let mut out = Vec::with_capacity(waves.len());
        let mut path = ContinuationPath::new(2);
        for (i, w) in waves.iter().enumerate() {
            let guess = path.predict(w.height_m, 0.0).unwrap_or(self.calm.position);
            let e = self
                .balance_from(w, guess)
                .map_err(|source| ChainBalanceError { index: i, source })?;
            out.push(
                self.gm_of(&e, Some(w))
                    .map_err(|source| ChainBalanceError { index: i, source })?,
            );
            path.push(w.height_m, &e.position);
        }
        Ok(out)
    }

    fn gm_of(
        &self,
        e: &Equilibrium,
        wave: Option<&LongitudinalWave>,
    ) -> Result<BalancedGm, HullWaveError> {
        let pl = e.position.placement(self.hull.reference());
        let (kb, bm, gm) = match (wave, self.pressure) {
            (Some(w), FkPressure::Linear) => {
                let water = self.water(w);
                let gz = |heel: f64| -> Result<f64, HullWaveError> {
                    let h = self.solve(&water, heel, e.position).map_err(|source| {
                        HullWaveError::Balance {
                            wave_length_m: w.length_m,
                            wave_height_m: w.height_m,
                            crest_x_m: w.crest_x_m,
                            source,
                        }
                    })?;
                    let hp = h.position.placement(self.hull.reference());
                    Ok(hp.to_earth(&self.loading.gravity).y - h.integrals.centroid().y)
                };
                let d = SMITH_GM_HEEL_RAD;
                let gm = (gz(d)? - gz(-d)?) / (2.0 * d.sin());
                (f64::NAN, f64::NAN, gm)
            }
            _ => {
                let kb = pl.to_body(&e.integrals.centroid()).z;
                let bm = e.integrals.transverse_inertia_m4() / e.integrals.volume_m3;
                (kb, bm, kb + bm - self.loading.gravity.z)
            }
        };
        let lpp = self.hull.lpp_m;
        Ok(BalancedGm {
            crest_from_ap_m: wave.map(|w| w.crest_x_m),
            gm_m: gm,
            kb_m: kb,
            bm_m: bm,
            draft_m: pl.draft_at(0.5 * lpp),
            trim_m: pl.draft_at(lpp) - pl.draft_at(0.0),
            iterations: e.iterations,
        })
    }

    /// Calm-water upright GM by the same formula (KB + I_T/V − KG).
    pub fn calm_gm(&self) -> BalancedGm {
        self.gm_of(&self.calm, None)
            .expect("calm GM is a formula on the calm balance")
    }

    /// GM in `wave`, balanced.
    pub fn gm(&self, wave: &LongitudinalWave) -> Result<BalancedGm, HullWaveError> {
        let e = self.balance(wave)?;
        self.gm_of(&e, Some(wave))
    }

    /// The engine's whole free-trim GZ curve in `wave` (characteristic angles refined), the
    /// liquid of [`Self::liquids`] settled at every heel and trim.
    pub fn gz_curve(
        &self,
        wave: &LongitudinalWave,
        base: &GzOptions,
    ) -> Result<GzResult, HullWaveError> {
        let opts = GzOptions {
            water: self.water(wave),
            ..base.clone()
        };
        Ok(gz_curve_with(
            self.hull,
            &self.loading,
            &opts,
            self.liquids.as_deref(),
        )?)
    }

    /// GZ at increasing heels ≥ 0 by continuation from the balanced upright position (sub-steps
    /// of at most `max_heel_step_deg`, previous solution as the guess).
    pub fn gz_table(
        &self,
        wave: &LongitudinalWave,
        heels_deg: &[f64],
    ) -> Result<Vec<f64>, HullWaveError> {
        let mut prev_h = 0.0;
        for &h in heels_deg {
            if !(h.is_finite() && h >= prev_h) {
                return Err(HullWaveError::BadHeels { heel_deg: h });
            }
            prev_h = h;
        }
        let water = self.water(wave);
        let up = self.balance(wave)?;
        let mut prev = up;
        let mut h_prev = 0.0;
        let mut out = Vec::with_capacity(heels_deg.len());
        let err = |source| HullWaveError::Balance {
            wave_length_m: wave.length_m,
            wave_height_m: wave.height_m,
            crest_x_m: wave.crest_x_m,
            source,
        };
        let mut path = ContinuationPath::new(2);
        path.push(0.0, &up.position);
        for &h in heels_deg {
            let n = ((h - h_prev) / self.max_heel_step_deg).ceil().max(1.0) as usize;
            for k in 1..=n {
                let hk = h_prev + (h - h_prev) * k as f64 / n as f64;
                let guess = path.predict(hk, hk.to_radians()).unwrap_or(prev.position);
                prev = self
                    .solve(&water, hk.to_radians(), guess)
                    .or_else(|_| self.solve(&water, hk.to_radians(), prev.position))
                    .map_err(err)?;
                path.push(hk, &prev.position);
            }
            h_prev = h;
            let pl = prev.position.placement(self.hull.reference());
            out.push(pl.to_earth(&self.loading.gravity).y - prev.integrals.centroid().y);
        }
        Ok(out)
    }
}

/// The last solutions (depth, trim) of a continuation in a parameter s (heel, wave height),
/// for a polynomial predictor of the next one.
#[derive(Debug)]
struct ContinuationPath {
    /// Degree of the extrapolating polynomial (0: the last solution).
    order: usize,
    /// (s, depth, trim), oldest first, at most `order + 1` entries with distinct s.
    points: Vec<[f64; 3]>,
}

impl ContinuationPath {
    fn new(order: usize) -> Self {
        Self {
            order,
            points: Vec::with_capacity(order + 1),
        }
    }

    fn push(&mut self, s: f64, p: &FloatingPosition) {
        if self.points.last().is_some_and(|q| q[0] == s) {
            self.points.pop();
        }
        if self.points.len() > self.order {
            self.points.remove(0);
        }
        self.points.push([s, p.depth_m, p.trim_rad]);
    }

    /// Lagrange extrapolation of depth and trim to `s`, at heel `heel_rad`; `None` before the
    /// first solution.
    fn predict(&self, s: f64, heel_rad: f64) -> Option<FloatingPosition> {
        if self.points.is_empty() {
            return None;
        }
        let mut depth = 0.0;
        let mut trim = 0.0;
        for (i, pi) in self.points.iter().enumerate() {
            let mut w = 1.0;
            for (j, pj) in self.points.iter().enumerate() {
                if i != j {
                    w *= (s - pj[0]) / (pi[0] - pj[0]);
                }
            }
            depth += w * pi[1];
            trim += w * pi[2];
        }
        Some(FloatingPosition {
            heel_rad,
            trim_rad: trim,
            depth_m: depth,
        })
    }
}

impl WaveStability for HullInWaves<'_> {
    fn gm_in_wave(
        &self,
        wave_length_m: f64,
        wave_height_m: f64,
        crest_from_ap_m: f64,
    ) -> Result<f64, SourceError> {
        let w = LongitudinalWave::new(wave_length_m, wave_height_m, crest_from_ap_m)?;
        Ok(self.gm(&w)?.gm_m)
    }

    fn gz_in_wave(
        &self,
        wave_length_m: f64,
        wave_height_m: f64,
        crest_from_ap_m: f64,
        heels_deg: &[f64],
    ) -> Result<Vec<f64>, SourceError> {
        let w = LongitudinalWave::new(wave_length_m, wave_height_m, crest_from_ap_m)?;
        Ok(self.gz_table(&w, heels_deg)?)
    }

    /// Chains in parallel (collected in order, so the results do not depend on the thread
    /// count), each by [`HullInWaves::gm_chain`].
    fn gm_chains(&self, chains: &[Vec<WavePoint>]) -> Result<Vec<Vec<f64>>, ChainFailure> {
        let results: Vec<Result<Vec<f64>, ChainFailure>> = chains
            .par_iter()
            .enumerate()
            .map(|(chain, points)| {
                let fail = |index, source| ChainFailure {
                    chain,
                    index,
                    source,
                };
                let waves = points
                    .iter()
                    .enumerate()
                    .map(|(i, p)| {
                        LongitudinalWave::new(p.wave_length_m, p.wave_height_m, p.crest_from_ap_m)
                            .map_err(|e| fail(i, e.into()))
                    })
                    .collect::<Result<Vec<_>, _>>()?;
                let gm = self
                    .gm_chain(&waves)
                    .map_err(|e| fail(e.index, e.source.into()))?;
                Ok(gm.iter().map(|g| g.gm_m).collect())
            })
            .collect();
        results.into_iter().collect()
    }
}

impl WaterplaneSource for HullInWaves<'_> {
    /// Calm water, upright, at `draft_m` (at Lpp/2) and `trim_m`: I_T about the centreline
    /// axis through the centre of flotation, A_W and V.
    fn waterplane_at_draft(
        &self,
        draft_m: f64,
        trim_m: f64,
    ) -> Result<WaterplaneAtDraft, SourceError> {
        if !(draft_m.is_finite() && draft_m > 0.0 && trim_m.is_finite()) {
            return Err(Box::new(HullWaveError::BadDraft {
                draft_m,
                reason: "draft must be positive and trim finite",
            }));
        }
        let pos = FloatingPosition::from_draft(draft_m, trim_m, self.hull.lpp_m);
        let i = self.hull.prepared.integrate(&pos);
        if i.waterplane_area_m2.is_nan() || i.waterplane_area_m2 <= 0.0 {
            return Err(Box::new(HullWaveError::BadDraft {
                draft_m,
                reason: "the hull has no waterplane there",
            }));
        }
        Ok(WaterplaneAtDraft {
            transverse_inertia_m4: i.transverse_inertia_m4(),
            area_m2: i.waterplane_area_m2,
            volume_m3: i.volume_m3,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::primitives::wigley;
    use nalgebra::Point3;

    fn wigley_in_waves(hull: &HullModel) -> HullInWaves<'_> {
        let (l, b, t) = (100.0, 10.0, 6.25);
        HullInWaves::new(
            hull,
            Loading {
                displacement_t: 4.0 / 9.0 * l * b * t,
                water_density_t_m3: 1.0,
                gravity: Point3::new(0.5 * l, 0.0, 3.5),
                deck_immersion_allowed: false,
            },
        )
        .unwrap()
    }

    /// A warm-started chain over heights gives the cold balances' GM to the Newton tolerance
    /// in fewer iterations; the parallel chains are the chains one by one, bit for bit.
    #[test]
    fn gm_chain_matches_cold_balances() {
        let hull = HullModel::new(&wigley(100.0, 10.0, 6.25, 10.0, 80, 16), 100.0, 10.0, 10.0);
        let s = wigley_in_waves(&hull);
        let mut chains = Vec::new();
        let (mut warm, mut cold) = (0, 0);
        for crest in [50.0, 75.0, 100.0] {
            let waves: Vec<LongitudinalWave> = (0..8)
                .map(|j| LongitudinalWave::new(100.0, 0.5 * j as f64, crest).unwrap())
                .collect();
            let g = s.gm_chain(&waves).unwrap();
            for (w, gw) in waves.iter().zip(&g) {
                let gc = s.gm(w).unwrap();
                assert!(
                    (gw.gm_m - gc.gm_m).abs() < 1e-8,
                    "{} vs {}",
                    gw.gm_m,
                    gc.gm_m
                );
                warm += gw.iterations;
                cold += gc.iterations;
            }
            chains.push(
                waves
                    .iter()
                    .map(|w| WavePoint {
                        wave_length_m: w.length_m,
                        wave_height_m: w.height_m,
                        crest_from_ap_m: w.crest_x_m,
                    })
                    .collect::<Vec<_>>(),
            );
            let par = s.gm_chains(&chains).unwrap();
            let last: Vec<f64> = g.iter().map(|b| b.gm_m).collect();
            assert_eq!(par.last().unwrap(), &last);
            assert_eq!(s.gm_chains(&chains).unwrap(), par);
        }
        assert!(warm < cold, "warm {warm} vs cold {cold} Newton iterations");
    }

    /// The predictor-started heel continuation gives the engine's free-trim GZ curve in the
    /// same wave (its own continuation from the balanced upright) to the solver tolerance.
    #[test]
    fn gz_table_matches_engine_curve_in_wave() {
        let hull = HullModel::new(&wigley(100.0, 10.0, 6.25, 10.0, 80, 16), 100.0, 10.0, 10.0);
        let s = wigley_in_waves(&hull);
        let heels: Vec<f64> = (0..=16).map(|i| 2.5 * i as f64).collect();
        let w = LongitudinalWave::new(100.0, 3.0, 75.0).unwrap();
        let table = s.gz_table(&w, &heels).unwrap();
        let r = s
            .gz_curve(
                &w,
                &GzOptions {
                    heels_deg: heels.clone(),
                    free_trim: true,
                    max_step_deg: 2.5,
                    deck_points: vec![],
                    openings: vec![],
                    water: Water::Calm,
                },
            )
            .unwrap();
        for ((h, a), b) in heels.iter().zip(&table).zip(&r.curve.gz_m) {
            assert!((a - b).abs() < 1e-8, "heel {h}: table {a} vs curve {b}");
        }
    }

    /// GM in a wave equals the initial slope of the engine's GZ in the same wave:
    /// (GZ(+δ) − GZ(−δ))/(2 sin δ) at δ = 0.2° (error O(BM·δ²) ≈ 1e-5 m), on a Wigley hull
    /// (not wall-sided) with the crest and the trough amidships and at a quarter.
    #[test]
    fn gm_in_wave_is_the_initial_gz_slope() {
        let (l, b, t, d) = (100.0, 10.0, 6.25, 10.0);
        let hull = HullModel::new(&wigley(l, b, t, d, 80, 16), l, b, d);
        let vol = 4.0 / 9.0 * l * b * t;
        let s = HullInWaves::new(
            &hull,
            Loading {
                displacement_t: vol,
                water_density_t_m3: 1.0,
                gravity: Point3::new(0.5 * l, 0.0, 3.5),
                deck_immersion_allowed: false,
            },
        )
        .unwrap();
        let dlt: f64 = 0.2;
        for crest in [0.5 * l, 0.75 * l, l] {
            let w = LongitudinalWave::new(l, 3.0, crest).unwrap();
            let gm = s.gm(&w).unwrap().gm_m;
            let trim_rad = s.balance(&w).unwrap().position.trim_rad;
            let up = s.gz_table(&w, &[0.0, dlt]).unwrap();
            let r = s
                .gz_curve(
                    &w,
                    &GzOptions {
                        heels_deg: vec![-dlt, 0.0, dlt],
                        free_trim: true,
                        max_step_deg: 2.0,
                        deck_points: vec![],
                        openings: vec![],
                        water: Water::Calm,
                    },
                )
                .unwrap();
            let (gp, gn) = (r.curve.gz_m[2], r.curve.gz_m[0]);
            let slope = (gp - gn) / (2.0 * dlt.to_radians().sin());
            // Level (crest or trough amidships): the two agree to the difference quotient's
            // error. Trimmed: heeling about the trimmed body axis adds a yaw −δφ·sin θ that
            // shifts the wave across the waterplane, an O(θ·k·a) coupling (0.1 % here, with
            // θ = 2.5° and k·a = 0.094) that KB + BM − KG leaves out.
            let tol = if trim_rad.abs() < 1e-3 {
                1e-4
            } else {
                2e-3 * gm
            };
            assert!(
                (slope - gm).abs() < tol,
                "crest {crest}: slope {slope} vs GM {gm} (trim {trim_rad} rad)"
            );
            assert!((up[1] - gp).abs() < 1e-9, "table and curve agree");
        }
    }

    /// With the Smith effect GM is the slope of GZ: in a wave of zero height it equals the
    /// calm KB + BM − KG formula; in λ = L it moves the GM swing between crest and trough
    /// amidships (its agreement with the pressure-integrated 3-DOF restoring is checked in
    /// `tests/direct_3dof.rs`).
    #[test]
    fn smith_effect_gm_is_the_gz_slope_and_changes_the_swing() {
        let (l, b, t, d) = (100.0, 10.0, 6.25, 10.0);
        let hull = HullModel::new(&wigley(l, b, t, d, 50, 16), l, b, d);
        let pos = FloatingPosition::upright(t);
        let i = hull.prepared.integrate(&pos);
        let cb = pos.placement(hull.reference()).to_body(&i.centroid());
        let loading = Loading {
            displacement_t: 1.025 * i.volume_m3,
            water_density_t_m3: 1.025,
            gravity: Point3::new(cb.x, 0.0, 3.0),
            deck_immersion_allowed: false,
        };
        let hyd = HullInWaves::new(&hull, loading.clone()).unwrap();
        let mut smith = hyd.clone();
        smith.pressure = FkPressure::Linear;
        let calm = hyd.calm_gm().gm_m;
        let flat = smith
            .gm(&LongitudinalWave::new(l, 0.0, 50.0).unwrap())
            .unwrap();
        assert!(
            (flat.gm_m - calm).abs() < 3e-4 * calm,
            "{} vs {calm}",
            flat.gm_m
        );
        assert!(flat.kb_m.is_nan() && flat.bm_m.is_nan());
        let swing = |h: &HullInWaves| {
            let gm = |x: f64| {
                h.gm(&LongitudinalWave::new(l, l / 30.0, x).unwrap())
                    .unwrap()
                    .gm_m
            };
            gm(0.5 * l) - gm(0.0)
        };
        let (s_hyd, s_smith) = (swing(&hyd), swing(&smith));
        assert!(s_hyd.abs() > 0.01, "swing {s_hyd}");
        let ratio = s_smith / s_hyd;
        assert!((ratio - 1.0).abs() > 0.02 && ratio > 0.0, "ratio {ratio}");
    }
}
