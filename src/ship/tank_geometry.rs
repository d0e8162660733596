//! Each tank's geometry built and checked against the hull: a box is cut to the hull (box ∩
//! hull), a mesh is read like the hull and must lie inside it; tanks may touch but not
//! overlap; what a condition puts in a tank must fit in it.

use super::error::ShipError;
use super::loading::LoadingSpec;
use super::parts_condition::TankAmount;
use super::span::LineCol;
use super::tank_spec::{TankShape, TankSpec};
use crate::geometry::containment::{leaves, overlap_point};
use crate::geometry::mesh::Bounds;
use crate::geometry::mesh_file::read_mesh;
use crate::geometry::validate::{validate, ValidationHints};
use crate::geometry::{clip_to_box, AxisBox, Mesh};
use std::path::{Path, PathBuf};

/// How far a tank may reach outside the hull, or into another tank (surfaces that touch, as
/// a tank on the shell or two tanks on one bulkhead do, within modelling accuracy), m.
pub const TANK_TOLERANCE_M: f64 = 0.001;

/// A tank with its geometry: a closed, outward-oriented mesh inside the hull, ship frame, m.
#[derive(Debug, Clone)]
pub struct Tank {
    pub spec: TankSpec,
    pub mesh: Mesh,
    /// The mesh file read, resolved against the ship file's folder (mesh tanks only).
    pub mesh_path: Option<PathBuf>,
    /// Volume enclosed by the mesh (before permeability), m³.
    pub volume_m3: f64,
    pub bounds: Bounds,
}

impl Tank {
    /// Volume the liquid can fill: permeability × enclosed volume, m³.
    pub fn capacity_m3(&self) -> f64 {
        self.spec.permeability * self.volume_m3
    }

    /// Height from its lowest to its highest point at even keel, m.
    pub fn height_m(&self) -> f64 {
        self.bounds.max.z - self.bounds.min.z
    }
}

fn invalid(
    path: &Path,
    key: &str,
    condition: Option<&str>,
    at: Option<LineCol>,
    reason: String,
) -> ShipError {
    ShipError::Invalid {
        path: path.to_path_buf(),
        key: key.to_string(),
        condition: condition.map(str::to_string),
        at,
        reason,
    }
}

fn shape_key(spec: &TankSpec) -> &'static str {
    match spec.shape {
        TankShape::Box { .. } => "tank.box",
        TankShape::Mesh { .. } => "tank.mesh",
    }
}

/// Every tank of `spec` built against `hull`, checked inside it and apart from the others.
pub(super) fn build_tanks(
    ship_path: &Path,
    spec: &LoadingSpec,
    hull: &Mesh,
) -> Result<Vec<Tank>, ShipError> {
    let tanks = spec
        .tanks
        .iter()
        .map(|t| build_tank(ship_path, t, hull))
        .collect::<Result<Vec<_>, _>>()?;
    for (j, b) in tanks.iter().enumerate() {
        for a in &tanks[..j] {
            if let Some(why) = overlap(a, b, hull) {
                return Err(invalid(
                    ship_path,
                    shape_key(&b.spec),
                    None,
                    b.spec.at,
                    format!(
                        "tanks '{}' and '{}' overlap: {why}",
                        a.spec.name, b.spec.name
                    ),
                ));
            }
        }
    }
    Ok(tanks)
}

fn build_tank(ship_path: &Path, spec: &TankSpec, hull: &Mesh) -> Result<Tank, ShipError> {
    let name = &spec.name;
    let key = shape_key(spec);
    let bad = |reason: String| {
        invalid(
            ship_path,
            key,
            None,
            spec.at,
            format!("tank '{name}': {reason}"),
        )
    };
    let (mesh, mesh_path) = match &spec.shape {
        TankShape::Box { bounds } => {
            let m = clip_to_box(hull, bounds)
                .map_err(|e| bad(format!("cutting the box by the hull: {e}")))?;
            if m.triangles.is_empty() {
                return Err(bad(format!(
                    "the box x {} … {}, y {} … {}, z {} … {} m does not meet the hull",
                    bounds.min[0],
                    bounds.max[0],
                    bounds.min[1],
                    bounds.max[1],
                    bounds.min[2],
                    bounds.max[2]
                )));
            }
            validate(&m, &ValidationHints::default()).map_err(|d| {
                bad(format!(
                    "the box cut by the hull is not a valid closed mesh: {d}"
                ))
            })?;
            (m, None)
        }
        TankShape::Mesh { path, units } => {
            let base = ship_path.parent().unwrap_or_else(|| Path::new(""));
            let p = base.join(path);
            if !p.is_file() {
                return Err(bad(format!(
                    "mesh file {} not found (resolved relative to the ship file)",
                    p.display()
                )));
            }
            let m = read_mesh(&p).map_err(|e| bad(e.to_string()))?;
            let m = units.mesh_in_metres(m);
            validate(&m, &ValidationHints::default())
                .map_err(|d| bad(format!("mesh {} is not valid: {d}", p.display())))?;
            if let Some(out) = leaves(&m, hull, TANK_TOLERANCE_M) {
                return Err(bad(format!(
                    "the tank is not inside the hull: at {} it is {:.3} m beyond the hull's \
                     surface (at most {} m is accepted)",
                    out.at, out.depth_m, TANK_TOLERANCE_M
                )));
            }
            (m, Some(p))
        }
    };
    let bounds = mesh.bounds().expect("validated mesh has vertices");
    Ok(Tank {
        spec: spec.clone(),
        volume_m3: mesh.signed_volume(),
        mesh,
        mesh_path,
        bounds,
    })
}

/// The box shrunk by `by` on every side, if anything is left.
fn shrunk(b: &AxisBox, by: f64) -> Option<AxisBox> {
    let mut s = *b;
    for k in 0..3 {
        s.min[k] += by;
        s.max[k] -= by;
        if s.max[k] <= s.min[k] {
            return None;
        }
    }
    Some(s)
}

/// Why tanks `a` and `b` overlap by more than [`TANK_TOLERANCE_M`], if they do: exactly for
/// a box (the other tank, or the hull, cut to the common box), by the surfaces otherwise.
fn overlap(a: &Tank, b: &Tank, hull: &Mesh) -> Option<String> {
    let volume = |m: &Mesh| m.signed_volume();
    let common = |m: &Mesh, bx: &AxisBox| -> Option<f64> {
        let deep = shrunk(bx, TANK_TOLERANCE_M)?;
        let inner = clip_to_box(m, &deep).ok()?;
        if inner.triangles.is_empty() || volume(&inner) <= 0.0 {
            return None;
        }
        clip_to_box(m, bx).ok().map(|c| volume(&c))
    };
    let text =
        |v: f64| format!("their common volume is {v:.3} m³ (more than {TANK_TOLERANCE_M} m deep)");
    match (&a.spec.shape, &b.spec.shape) {
        (TankShape::Box { bounds: ba }, TankShape::Box { bounds: bb }) => {
            let both = ba.intersection(bb)?;
            common(hull, &both).map(text)
        }
        (TankShape::Box { bounds }, TankShape::Mesh { .. }) => common(&b.mesh, bounds).map(text),
        (TankShape::Mesh { .. }, TankShape::Box { bounds }) => common(&a.mesh, bounds).map(text),
        (TankShape::Mesh { .. }, TankShape::Mesh { .. }) => overlap_point(&a.mesh, &b.mesh, TANK_TOLERANCE_M).map(|p| {
            format!(
                "at {} a point of one is {:.3} m inside the other (at most {TANK_TOLERANCE_M} m is accepted)",
                p.at, p.depth_m
            )
        }),
    }
}

/// What the conditions put in the tanks fits in them: soundings up to the top at even keel,
/// masses up to the capacity.
pub(super) fn check_contents(
    ship_path: &Path,
    spec: &LoadingSpec,
    tanks: &[Tank],
) -> Result<(), ShipError> {
    for c in &spec.conditions {
        for f in &c.tanks {
            let t = tanks
                .iter()
                .find(|t| t.spec.name == f.tank)
                .expect("tank names checked");
            let err =
                |key: &str, reason: String| invalid(ship_path, key, Some(&c.name), f.at, reason);
            match f.amount {
                TankAmount::SoundingM(s) if s > t.height_m() => {
                    return Err(err(
                        "condition.tanks.sounding_m",
                        format!(
                            "sounding {s} m is above the top of tank '{}', {:.3} m above its lowest point at even keel",
                            t.spec.name,
                            t.height_m()
                        ),
                    ))
                }
                TankAmount::MassT(m) => {
                    let rho = f.density_t_m3.unwrap_or(t.spec.density_t_m3);
                    let cap = rho * t.capacity_m3();
                    if m > cap {
                        return Err(err(
                            "condition.tanks.mass_t",
                            format!(
                                "{m} t exceeds the capacity of tank '{}': {cap:.3} t ({:.3} m³ × permeability {} × {rho} t/m³)",
                                t.spec.name,
                                t.volume_m3,
                                t.spec.permeability
                            ),
                        ));
                    }
                }
                _ => {}
            }
        }
    }
    Ok(())
}
