//! Loading a ship: parse and check the file, read the hull through the geometry readers,
//! validate the mesh against the particulars.

use super::condition::{Condition, Loading};
use super::error::ShipError;
use super::loading::ShipLoading;
use super::opening::Opening;
use super::parse::{parse_ship_str, HullSource, ShipFile};
use super::particulars::Particulars;
use super::tank_geometry::{build_tanks, check_contents};
use super::windage::{condition_windage, windage_from_meshes, SourcedWindage, WindageSource};
use crate::geometry::mesh_file::read_mesh;
use crate::geometry::offsets::{read_offsets, OffsetsOptions};
use crate::geometry::parts::{check_parts_apart, join_parts, HullPart};
use crate::geometry::validate::{validate, MeshReport, ValidationHints};
use crate::geometry::Mesh;
use nalgebra::Point3;
use std::path::{Path, PathBuf};

/// The hull: a validated closed mesh in metres, ship frame.
#[derive(Debug, Clone)]
pub struct Hull {
    pub mesh: Mesh,
    /// Where it was read from (path resolved against the ship file's folder).
    pub source: HullSource,
    pub report: MeshReport,
}

/// A loaded ship: checked inputs plus its hull.
#[derive(Debug, Clone)]
pub struct Ship {
    pub name: String,
    pub path: PathBuf,
    pub hull: Hull,
    pub particulars: Particulars,
    pub conditions: Vec<Condition>,
    pub openings: Vec<Opening>,
    /// Port deck-at-side line: from `[deck_edge]`, else from the offsets reader, else empty.
    /// The starboard line is its mirror image (see `opening::deck_edge_both_sides`).
    pub deck_edge: Vec<Point3<f64>>,
    pub windage_profile: Option<Vec<(f64, f64)>>,
    /// `[[superstructure]]` meshes, each validated, in metres (paths resolved).
    pub superstructures: Vec<HullPart>,
    pub warnings: Vec<String>,
    /// `[lightship]`, the tanks with their geometry, and the conditions built from them.
    pub loading: ShipLoading,
    /// `[identity]` (all blank when absent) and the keys marked `assumed`.
    pub identity: super::identity::Identity,
    pub assumed: Vec<String>,
}

/// A geometry file a ship file names: its role ("hull geometry", "tank geometry",
/// "superstructure geometry") and its path.
#[derive(Debug, Clone, Copy)]
pub struct GeometryFile<'a> {
    pub role: &'static str,
    pub path: &'a Path,
}

impl Ship {
    /// Every geometry file the ship reads, resolved against the ship file: the hull's, the
    /// tanks' meshes, the superstructures'.
    pub fn geometry_files(&self) -> Vec<GeometryFile<'_>> {
        let tanks = self.loading.tanks.iter();
        geometry_files(
            self.hull.source.paths(),
            tanks.filter_map(|t| t.mesh_path.as_deref()),
            self.superstructures.iter().map(|s| s.path.as_path()),
        )
    }

    /// The condition called `name`; the error lists the names that exist.
    pub fn condition(&self, name: &str) -> Result<&Condition, ShipError> {
        find_condition(&self.conditions, name, &self.path)
    }

    /// Windage of `condition` floating at these end drafts, and its source: the condition's
    /// own A and Z, else the `[windage] profile` (see [`condition_windage`]), else the
    /// silhouette of the hull and the `[[superstructure]]` meshes; `None` means the weather
    /// criterion is not evaluable (no windage data; never defaulted).
    pub fn windage_at(
        &self,
        condition: &Condition,
        draft_aft_m: f64,
        draft_fwd_m: f64,
    ) -> Option<SourcedWindage> {
        let lpp = self.particulars.lpp_m;
        if condition.windage.is_some() || self.windage_profile.is_some() {
            let given = condition.windage.is_some();
            let assumed = given
                && self.assumed.iter().any(|k| {
                    k.ends_with("windage_area_m2") || k.ends_with("windage_centroid_above_wl_m")
                });
            let source = match (given, assumed) {
                (true, true) => WindageSource::Assumed,
                (true, false) => WindageSource::Given,
                _ => WindageSource::Profile,
            };
            return condition_windage(
                condition.windage,
                self.windage_profile.as_deref(),
                lpp,
                draft_aft_m,
                draft_fwd_m,
            )
            .map(|windage| SourcedWindage { windage, source });
        }
        if self.superstructures.is_empty() {
            return None;
        }
        let meshes: Vec<&Mesh> = std::iter::once(&self.hull.mesh)
            .chain(self.superstructures.iter().map(|p| &p.mesh))
            .collect();
        Some(SourcedWindage {
            windage: windage_from_meshes(&meshes, draft_aft_m, draft_fwd_m, lpp),
            source: WindageSource::Meshes,
        })
    }
}

impl ShipFile {
    /// Every geometry file the ship file names, as written (relative to the ship file): the
    /// hull's, the tanks' meshes, the superstructures'.
    pub fn geometry_files(&self) -> Vec<GeometryFile<'_>> {
        let tanks = self.loading.tanks.iter().filter_map(|t| match &t.shape {
            super::tank_spec::TankShape::Mesh { path, .. } => Some(path.as_path()),
            _ => None,
        });
        geometry_files(
            self.hull.source.paths(),
            tanks,
            self.superstructures.iter().map(|s| s.path.as_path()),
        )
    }

    /// The condition called `name`; the error lists the names that exist.
    pub fn condition(&self, name: &str) -> Result<&Condition, ShipError> {
        find_condition(&self.conditions, name, &self.path)
    }
}

/// The hull's, the tanks' and the superstructures' files with their roles, in that order.
fn geometry_files<'a>(
    hull: Vec<&'a Path>,
    tanks: impl Iterator<Item = &'a Path>,
    superstructures: impl Iterator<Item = &'a Path>,
) -> Vec<GeometryFile<'a>> {
    let with = |role| move |path| GeometryFile { role, path };
    hull.into_iter()
        .map(with("hull geometry"))
        .chain(tanks.map(with("tank geometry")))
        .chain(superstructures.map(with("superstructure geometry")))
        .collect()
}

fn find_condition<'a>(
    conditions: &'a [Condition],
    name: &str,
    path: &Path,
) -> Result<&'a Condition, ShipError> {
    conditions
        .iter()
        .find(|c| c.name == name)
        .ok_or_else(|| ShipError::UnknownCondition {
            path: path.to_path_buf(),
            name: name.to_string(),
            available: conditions.iter().map(|c| c.name.clone()).collect(),
        })
}

/// A ship file and its hull mesh as read, before the mesh is validated (for `check-hull`).
#[derive(Debug, Clone)]
pub struct RawHull {
    pub file: ShipFile,
    pub hull_path: PathBuf,
    pub mesh: Mesh,
    /// Deck-at-side points the offsets reader produced (empty for an STL).
    pub reader_deck_edge: Vec<Point3<f64>>,
    pub warnings: Vec<String>,
    /// The parts of a `[[hull.part]]` hull, each validated and apart (empty otherwise).
    pub parts: Vec<HullPart>,
}

impl RawHull {
    /// Size hints for validation from the file's particulars.
    pub fn hints(&self) -> ValidationHints {
        let p = &self.file.particulars;
        ValidationHints {
            expected_length_m: Some(p.lpp_m),
            expected_breadth_m: Some(p.breadth_m),
            expected_depth_m: Some(p.depth_m),
        }
    }
}

/// Reads the ship file at `path` and its hull geometry, without validating the mesh.
pub fn read_hull(path: &Path) -> Result<RawHull, ShipError> {
    let text = crate::read_limit::read_text(path, crate::read_limit::MAX_TOML_BYTES).map_err(
        |source| ShipError::Read {
            path: path.to_path_buf(),
            source,
        },
    )?;
    let file = parse_ship_str(&text, path)?;
    let source = file.hull.source.resolved(path);
    let hull_path = source.path().to_path_buf();
    for p in source.paths() {
        if !p.is_file() {
            return Err(ShipError::HullNotFound {
                path: path.to_path_buf(),
                hull_path: p.to_path_buf(),
            });
        }
    }
    let geometry_err = |source| ShipError::Geometry {
        path: path.to_path_buf(),
        hull_path: hull_path.clone(),
        source: Box::new(source),
    };
    let mut warnings = file.warnings.clone();
    let mut parts = Vec::new();
    let (mesh, reader_deck_edge) = match &source {
        HullSource::Parts { paths } => {
            for p in paths {
                let part_err = |source| ShipError::Geometry {
                    path: path.to_path_buf(),
                    hull_path: p.clone(),
                    source: Box::new(source),
                };
                let mesh = file
                    .hull
                    .units
                    .mesh_in_metres(read_mesh(p).map_err(part_err)?);
                validate(&mesh, &ValidationHints::default()).map_err(|d| ShipError::Mesh {
                    path: path.to_path_buf(),
                    hull_path: p.clone(),
                    source: Box::new(d),
                })?;
                parts.push(HullPart {
                    path: p.clone(),
                    mesh,
                });
            }
            for c in check_parts_apart(&parts).map_err(geometry_err)? {
                let name = |k: usize| relative_name(path, &parts[k].path);
                warnings.push(format!(
                    "hull parts {} and {} touch (e.g. at {}): their volumes add, but the wetted \
                     surface area counts the faces where they touch",
                    name(c.parts[0]),
                    name(c.parts[1]),
                    c.at
                ));
            }
            (join_parts(&parts), Vec::new())
        }
        HullSource::Stl { .. } => {
            let mesh = read_mesh(&hull_path).map_err(geometry_err)?;
            (file.hull.units.mesh_in_metres(mesh), Vec::new())
        }
        HullSource::Offsets { .. } => {
            let options = OffsetsOptions {
                depth_m: file.particulars.depth_m,
                unit_scale: file.hull.units.to_metres(),
            };
            let h = read_offsets(&hull_path, &options).map_err(geometry_err)?;
            warnings.extend(h.warnings.iter().map(|w| format!("offsets: {w}")));
            (h.mesh, h.deck_edge)
        }
    };
    Ok(RawHull {
        file,
        hull_path,
        mesh,
        reader_deck_edge,
        warnings,
        parts,
    })
}

/// `part` as written relative to the ship file's folder, for messages.
fn relative_name(ship: &Path, part: &Path) -> String {
    let base = ship.parent().unwrap_or_else(|| Path::new(""));
    part.strip_prefix(base)
        .unwrap_or(part)
        .display()
        .to_string()
}

/// Read, check and assemble the ship described by the TOML file at `path`. Its conditions
/// must all be given directly (displacement or draft, KG, LCG): a condition built from the
/// lightship, items and tanks needs the tank engine to be resolved, and is refused rather
/// than left out (`hydrostatics::tanks::load_ship` reads and resolves such a file).
pub fn load_ship(path: &Path) -> Result<Ship, ShipError> {
    let ship = load_ship_with_tanks(path)?;
    if let Some(c) = ship.loading.conditions.first() {
        return Err(ShipError::PartsCondition {
            path: path.to_path_buf(),
            condition: c.name.clone(),
            at: c.at,
        });
    }
    Ok(ship)
}

/// As [`load_ship`], also accepting conditions built from the lightship, items and tanks (in
/// [`Ship::loading`]); every tank is built and checked against the hull.
pub fn load_ship_with_tanks(path: &Path) -> Result<Ship, ShipError> {
    let raw = read_hull(path)?;
    let hints = raw.hints();
    let RawHull {
        file,
        hull_path,
        mesh,
        reader_deck_edge,
        mut warnings,
        ..
    } = raw;
    let source = file.hull.source.resolved(path);
    let report = validate(&mesh, &hints).map_err(|source| ShipError::Mesh {
        path: path.to_path_buf(),
        hull_path: hull_path.clone(),
        source: Box::new(source),
    })?;
    check_against_mesh(&file, &mesh, &mut warnings)?;
    let superstructures = read_superstructures(path, &file)?;
    let tanks = build_tanks(path, &file.loading, &mesh)?;
    check_contents(path, &file.loading, &tanks)?;
    let loading = ShipLoading {
        lightship: file.loading.lightship,
        tanks,
        conditions: file.loading.conditions,
        condition_order: file.loading.condition_order,
    };
    Ok(Ship {
        deck_edge: file.deck_edge.unwrap_or(reader_deck_edge),
        name: file.name,
        path: path.to_path_buf(),
        hull: Hull {
            mesh,
            source,
            report,
        },
        particulars: file.particulars,
        conditions: file.conditions,
        openings: file.openings,
        windage_profile: file.windage_profile,
        superstructures,
        warnings,
        loading,
        identity: file.identity,
        assumed: file.assumed,
    })
}

/// Reads and validates every `[[superstructure]]` mesh (path relative to the ship file).
fn read_superstructures(path: &Path, file: &ShipFile) -> Result<Vec<HullPart>, ShipError> {
    let base = path.parent().unwrap_or_else(|| Path::new(""));
    file.superstructures
        .iter()
        .map(|s| {
            let p = base.join(&s.path);
            if !p.is_file() {
                return Err(ShipError::SuperstructureNotFound {
                    path: path.to_path_buf(),
                    mesh_path: p,
                });
            }
            let mesh = read_mesh(&p).map_err(|source| ShipError::SuperstructureGeometry {
                path: path.to_path_buf(),
                mesh_path: p.clone(),
                source: Box::new(source),
            })?;
            let mesh = s.units.mesh_in_metres(mesh);
            validate(&mesh, &ValidationHints::default()).map_err(|d| {
                ShipError::SuperstructureMesh {
                    path: path.to_path_buf(),
                    mesh_path: p.clone(),
                    source: Box::new(d),
                }
            })?;
            Ok(HullPart { path: p, mesh })
        })
        .collect()
}

/// Checks that need the hull: a displacement the whole hull cannot carry is an error
/// (no equilibrium exists); openings far outside the hull are warned about.
fn check_against_mesh(
    file: &ShipFile,
    mesh: &Mesh,
    warnings: &mut Vec<String>,
) -> Result<(), ShipError> {
    let volume_m3 = mesh.signed_volume();
    for c in &file.conditions {
        if let Loading::Displacement { displacement_t } = c.loading {
            let max_t = c.water_density_t_m3 * volume_m3;
            if displacement_t > max_t {
                return Err(ShipError::Invalid {
                    path: file.path.clone(),
                    key: "condition.displacement".into(),
                    condition: Some(c.name.clone()),
                    at: None,
                    reason: format!(
                        "{displacement_t} t exceeds the {max_t:.1} t the whole hull (volume {volume_m3:.1} m³) displaces fully immersed"
                    ),
                });
            }
        }
    }
    if let Some(b) = mesh.bounds() {
        let margin = 0.1 * b.size().norm();
        for o in &file.openings {
            let q = o.position();
            let outside = (0..3).any(|k| q[k] < b.min[k] - margin || q[k] > b.max[k] + margin);
            if outside {
                warnings.push(format!(
                    "opening '{}' at ({}, {}, {}) lies well outside the hull's bounds",
                    o.name, o.x_m, o.y_m, o.z_m
                ));
            }
        }
    }
    Ok(())
}
