//! What the parametric-roll checks ask of the hull: the calm-water waterplane at a draft and
//! trim ([`WaterplaneSource`], PR Level 1 method (a)) and stability in a longitudinal regular
//! wave with the ship balanced in sinkage and trim ([`WaveStability`], method (b) and Level 2).
//! [`super::hull::HullInWaves`] implements both on the engine; tests implement them in closed
//! form.

use serde::Serialize;

/// Boxed error from a hull-quantity source.
pub type SourceError = Box<dyn std::error::Error + Send + Sync>;

/// Waterplane and displacement at a draft (at Lpp/2) and trim, in calm water.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WaterplaneAtDraft {
    /// Second moment of the waterplane about its centreline (x axis), m⁴.
    pub transverse_inertia_m4: f64,
    pub area_m2: f64,
    /// Displaced volume below the waterplane, m³.
    pub volume_m3: f64,
}

/// Calm-water waterplane quantities at a given draft and trim (implemented by the engine).
pub trait WaterplaneSource {
    fn waterplane_at_draft(
        &self,
        draft_m: f64,
        trim_m: f64,
    ) -> Result<WaterplaneAtDraft, SourceError>;
}

/// Stability in a longitudinal regular wave, the ship balanced in sinkage and trim at constant
/// displacement (implemented by the engine; method (b)).
pub trait WaveStability {
    /// GM in the wave, m, with the crest at `crest_from_ap_m`.
    fn gm_in_wave(
        &self,
        wave_length_m: f64,
        wave_height_m: f64,
        crest_from_ap_m: f64,
    ) -> Result<f64, SourceError>;
    /// GZ, m, at each heel of `heels_deg` in the wave.
    fn gz_in_wave(
        &self,
        wave_length_m: f64,
        wave_height_m: f64,
        crest_from_ap_m: f64,
        heels_deg: &[f64],
    ) -> Result<Vec<f64>, SourceError>;
    /// GM at every point of `chains`, in order. The points of one chain are close neighbours
    /// (e.g. rising heights at one crest phase), so an implementation may start each balance
    /// from the previous one; chains are independent and may run in parallel. Each value must
    /// be [`Self::gm_in_wave`] at that point to the balance tolerance. On failure: the first
    /// failing point in (chain, index) order. Default: one `gm_in_wave` per point.
    fn gm_chains(&self, chains: &[Vec<WavePoint>]) -> Result<Vec<Vec<f64>>, ChainFailure> {
        chains
            .iter()
            .enumerate()
            .map(|(chain, points)| {
                points
                    .iter()
                    .enumerate()
                    .map(|(index, p)| {
                        self.gm_in_wave(p.wave_length_m, p.wave_height_m, p.crest_from_ap_m)
                            .map_err(|source| ChainFailure {
                                chain,
                                index,
                                source,
                            })
                    })
                    .collect()
            })
            .collect()
    }
}

/// A regular longitudinal wave with its crest at a position along the ship.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WavePoint {
    pub wave_length_m: f64,
    pub wave_height_m: f64,
    pub crest_from_ap_m: f64,
}

/// The first point of [`WaveStability::gm_chains`] that could not be evaluated.
#[derive(Debug)]
pub struct ChainFailure {
    pub chain: usize,
    pub index: usize,
    pub source: SourceError,
}
