//! The liquid moving with the ship (`free_surface = "shift"`): each slack tank holds its
//! volume and its liquid settles below a horizontal free surface at every heel and trim, so
//! its centroid is that of the tank clipped at its own heeled surface. The ship's centre of
//! gravity at an attitude is the solid G plus every liquid's move from where the loading
//! table put it,
//!
//! `G(φ, θ) = G_solid + Σ mᵢ·(cᵢ(φ, θ) − cᵢ,table) / Δ`,
//!
//! whose small-angle limit is the free-surface moment's virtual rise ΣFSM/Δ
//! (IS Code 2008 Part B 3.3).

use super::error::TankError;
use super::loading_table::{LoadingTable, TankTrim};
use super::model::{Attitude, TankModel};
use nalgebra::{Point3, Vector3};

/// One slack tank: its liquid and where the loading table put it.
#[derive(Debug, Clone)]
struct SlackTank {
    model: TankModel,
    volume_m3: f64,
    density_t_m3: f64,
    mass_t: f64,
    centroid_m: Point3<f64>,
    /// Centroid of its free surface where the table put it: where the search for the
    /// heeled surface starts.
    surface_m: Option<[f64; 3]>,
}

/// The slack tanks of a condition, ready to be re-settled at any attitude.
#[derive(Debug, Clone)]
pub struct LiquidShift {
    tanks: Vec<SlackTank>,
    /// ΣFSM of the table, t·m: the condition's virtual rise ΣFSM/Δ is what the shift
    /// replaces.
    pub table_fsm_tm: f64,
}

/// Two shifts are equal when they move the same liquids from the same places.
impl PartialEq for LiquidShift {
    fn eq(&self, other: &Self) -> bool {
        self.table_fsm_tm == other.table_fsm_tm
            && self.tanks.len() == other.tanks.len()
            && self.tanks.iter().zip(&other.tanks).all(|(a, b)| {
                a.model.name == b.model.name
                    && a.volume_m3 == b.volume_m3
                    && a.density_t_m3 == b.density_t_m3
                    && a.mass_t == b.mass_t
                    && a.centroid_m == b.centroid_m
            })
    }
}

/// How exactly [`LiquidShift::gravity_at`] settles the liquid.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Settling {
    /// To round-off ([`TankModel::settled_centroid_near`]).
    Exact,
    /// One clip per tank, its Newton step closed by the slab
    /// ([`TankModel::predicted_centroid_near`]): a prediction to balance the hull on.
    Predicted,
}

/// The centre of gravity at an attitude and its rate of change with the trim.
#[derive(Debug, Clone, PartialEq)]
pub struct MovingGravity {
    /// Ship frame, solid (the liquid at its settled centroid), m.
    pub gravity: Point3<f64>,
    /// dG/dθ at the same heel, ship frame, m/rad.
    pub per_trim_m: Vector3<f64>,
    /// Centroid of each slack tank's free surface, ship frame, in the tanks' order.
    pub surfaces_m: Vec<[f64; 3]>,
}

/// The centre of gravity at an attitude, and the slack tanks' free-surface moment there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShiftedGravity {
    /// Ship frame, solid (the liquid at its settled centroid), m.
    pub gravity: Point3<f64>,
    /// Σρ·μ·i_t of the free surfaces at that attitude, t·m.
    pub fsm_tm: f64,
}

impl LiquidShift {
    /// The slack tanks of `table` (those neither empty nor full), with `models` the tanks it
    /// names and `lpp_m` the length its trim is over. `None` when no tank is slack.
    pub fn new(
        models: &[TankModel],
        table: &LoadingTable,
        lpp_m: f64,
    ) -> Result<Option<Self>, TankError> {
        let mut tanks = Vec::new();
        for r in &table.tanks {
            let model = models
                .iter()
                .find(|m| m.name == r.name)
                .ok_or_else(|| TankError::UnknownTank(r.name.clone()))?;
            let (Some(x), Some(y), Some(z)) = (r.lcg_m, r.tcg_m, r.vcg_m) else {
                continue;
            };
            if r.volume_m3 <= 0.0 || r.volume_m3 >= model.capacity_m3() {
                continue;
            }
            let att = match table.tank_trim {
                TankTrim::EvenKeel => Attitude::even_keel(),
                TankTrim::ConditionTrim { trim_m } => Attitude::trimmed(trim_m, lpp_m),
            };
            let surface_m = model
                .liquid_of_volume(&att, r.volume_m3, r.density_t_m3)?
                .surface_centroid_m;
            tanks.push(SlackTank {
                surface_m,
                model: model.clone(),
                volume_m3: r.volume_m3,
                density_t_m3: r.density_t_m3,
                mass_t: r.mass_t,
                centroid_m: Point3::new(x, y, z),
            });
        }
        Ok((!tanks.is_empty()).then(|| Self {
            tanks,
            table_fsm_tm: table.fsm_tm,
        }))
    }

    /// Number of slack tanks.
    pub fn len(&self) -> usize {
        self.tanks.len()
    }

    pub fn is_empty(&self) -> bool {
        self.tanks.is_empty()
    }

    /// `solid`, the centre of gravity of `displacement_t` with every liquid where the table
    /// put it, with each slack tank's liquid re-settled at `att`, and the slack tanks'
    /// free-surface moment there.
    pub fn at(
        &self,
        solid: Point3<f64>,
        displacement_t: f64,
        att: &Attitude,
    ) -> Result<ShiftedGravity, TankError> {
        let each = self.each(|(_, t)| {
            let l = t
                .model
                .liquid_of_volume_near(att, t.volume_m3, t.density_t_m3, t.surface_m)?;
            let c = l.centroid_m.expect("a slack tank has liquid");
            Ok((t.mass_t * (Point3::from(c) - t.centroid_m), l.fsm_tm))
        })?;
        let (mut moved, mut fsm_tm) = (Vector3::zeros(), 0.0);
        for (m, f) in each {
            moved += m;
            fsm_tm += f;
        }
        Ok(ShiftedGravity {
            gravity: solid + moved / displacement_t,
            fsm_tm,
        })
    }

    /// As [`Self::at`] without the free-surface moments, and with the rate at which G moves
    /// with the trim at that heel ([`TankModel::settled_centroid_near`]): what the GZ curve
    /// needs at every attitude it tries. Each tank's search starts from its free surface in
    /// `near` (found at a nearby attitude) when given, else from the table's.
    pub fn gravity_at(
        &self,
        solid: Point3<f64>,
        displacement_t: f64,
        att: &Attitude,
        near: Option<&MovingGravity>,
        settling: Settling,
    ) -> Result<MovingGravity, TankError> {
        let near = near
            .map(|n| &n.surfaces_m)
            .filter(|s| s.len() == self.tanks.len());
        let each = self.each(|(i, t)| {
            let from = near.map_or(t.surface_m, |s| Some(s[i]));
            match settling {
                Settling::Exact => t.model.settled_centroid_near(att, t.volume_m3, from),
                Settling::Predicted => t.model.predicted_centroid_near(att, t.volume_m3, from),
            }
        })?;
        let (mut moved, mut per_trim) = (Vector3::zeros(), Vector3::zeros());
        for (s, t) in each.iter().zip(&self.tanks) {
            moved += t.mass_t * (s.centroid_m - t.centroid_m);
            per_trim += t.mass_t * s.per_trim_m;
        }
        Ok(MovingGravity {
            gravity: solid + moved / displacement_t,
            per_trim_m: per_trim / displacement_t,
            surfaces_m: each.iter().map(|s| s.surface_m).collect(),
        })
    }

    /// `f` of every slack tank with its index, in the tanks' order (the first error in that
    /// order). Sequential: settling 30 tanks in parallel was slower on the shared 2-core
    /// machine (62 ms against 44 ms for the S175 curve), each tank's work being a few µs.
    fn each<T>(
        &self,
        f: impl Fn((usize, &SlackTank)) -> Result<T, TankError>,
    ) -> Result<Vec<T>, TankError> {
        self.tanks.iter().enumerate().map(f).collect()
    }
}
