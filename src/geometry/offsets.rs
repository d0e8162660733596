//! Offsets tables → closed hull mesh: a closed triangulated hull with deck and transom.
//!
//! File format: a header row `x,y,z`, then one row per point (x from the AP forward, y the
//! half-breadth ≥ 0, z above the baseline), the points of a station from keel to deck, stations
//! grouped by equal consecutive x and ordered aft to forward. Blank lines are skipped.
//!
//! Building rules, applied to each station's port polyline (y, z):
//! 1. consecutive duplicate points are dropped (with a warning);
//! 2. a station that does not start on the centreline gets a keel point (0, z_lowest);
//!    a leading run of centreline points (zero width) is reduced to its highest point;
//! 3. a station whose last point is below the deck is **carried vertically to the deck**:
//!    the point (y_last, depth) is added, with a warning naming the station;
//! 4. the section is closed across the deck to the centreline point (0, depth).
//!
//! A station that gives its own deck (the `deck` column, [`Station::deck_centre_z_m`]) skips
//! rule 3: its last point is the deck at side (sheer, which may rise above the depth), and
//! rule 4 closes it straight to the centreline at its deck height (camber).
//!
//! Between consecutive stations the port side is triangulated by a "zipper" on normalised arc
//! length, using only the station points (the mesh passes exactly through every polyline); the
//! side (keel → deck edge) and the deck (deck edge → centreline) are zipped separately, so the
//! deck-at-side line is a mesh edge line and the deck is flat. The
//! port half is mirrored to starboard (centreline vertices shared), and the first and last
//! stations are closed by planar caps (ear clipping), unless they have zero width (pointed end).
//!
//! Sections in several parts (a last column `part` naming each row's part) follow
//! `offsets_parts`: the main part is built as above, every other part is lofted into a closed
//! body of its own, and the parts of a section must lie apart.

use std::path::Path;

use nalgebra::Point3;

use super::builder::MeshBuilder;
use super::earcut::triangulate;
use super::error::GeometryError;
use super::mesh::Mesh;
use super::offsets_parse::parse_offsets;
use super::offsets_parts::{check_apart, loft_parts, split_parts};
use super::validate::{validate, ValidationHints};

/// How to read and close an offsets table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OffsetsOptions {
    /// Moulded depth to the deck at side, metres; sections are closed at this height.
    pub depth_m: f64,
    /// Factor from file units to metres (1 for m, 0.001 for mm); used by [`read_offsets`].
    pub unit_scale: f64,
}

/// One part of a section as given (port side, metres), in file order.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SectionPart {
    pub name: String,
    /// (y ≥ 0, z) points; a closed loop repeats its first point as its last.
    pub points: Vec<(f64, f64)>,
    /// Line of the part's first row in the file (0 when built in code).
    pub line: usize,
}

/// One transverse section, port side.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Station {
    /// Position from the AP, metres.
    pub x_m: f64,
    /// (half-breadth y ≥ 0, height z above baseline), metres, from keel to deck.
    pub points: Vec<(f64, f64)>,
    /// Height of the deck at the centreline, m, when the station gives its own deck: its last
    /// point is then the deck at side (sheer) and the deck runs straight from there to this
    /// height on the centreline (camber; equal to the last point's z for a flat deck). `None`:
    /// the side is carried vertically to the moulded depth and the deck is flat there.
    pub deck_centre_z_m: Option<f64>,
    /// The section in named parts (then `points` is empty): see `offsets_parts`.
    pub parts: Vec<SectionPart>,
    /// Line of the station's first row in the file (0 when built in code).
    pub line: usize,
}

/// A closed hull built from stations.
#[derive(Debug, Clone)]
pub struct OffsetsHull {
    /// Closed, outward-oriented, validated mesh.
    pub mesh: Mesh,
    /// The stations as given (in metres), before completion to keel and deck.
    pub stations: Vec<Station>,
    /// Port deck-at-side point of every station, aft to forward.
    pub deck_edge: Vec<Point3<f64>>,
    /// Assumptions made while closing the hull (sides carried to the deck, points dropped).
    pub warnings: Vec<String>,
}

/// Reads an offsets file and builds the closed hull; lengths in the file are multiplied by
/// `opts.unit_scale`.
pub fn read_offsets(path: &Path, opts: &OffsetsOptions) -> Result<OffsetsHull, GeometryError> {
    let text = crate::read_limit::read_text(path, crate::read_limit::MAX_TABLE_BYTES).map_err(
        |source| GeometryError::Io {
            path: path.to_path_buf(),
            source,
        },
    )?;
    parse_offsets_str(&text, opts, path)
}

/// As [`read_offsets`] on the file's text; `path_for_errors` only labels messages.
pub fn parse_offsets_str(
    text: &str,
    opts: &OffsetsOptions,
    path_for_errors: &Path,
) -> Result<OffsetsHull, GeometryError> {
    let path = path_for_errors;
    if !(opts.unit_scale.is_finite() && opts.unit_scale > 0.0) {
        return Err(GeometryError::Offsets {
            path: path.to_path_buf(),
            message: format!("unit scale {} is not a positive number", opts.unit_scale),
        });
    }
    let stations = parse_offsets(text, opts.unit_scale, path)?;
    build(stations, opts).map_err(|e| match e {
        BuildError::Message(message) => GeometryError::Offsets {
            path: path.to_path_buf(),
            message,
        },
        BuildError::AtLine(line, message) => GeometryError::OffsetsParse {
            path: path.to_path_buf(),
            line,
            message,
        },
        BuildError::Mesh(defect) => GeometryError::MeshInFile {
            path: path.to_path_buf(),
            defect: Box::new(defect),
        },
    })
}

/// Builds the closed hull from stations already in metres (`opts.unit_scale` is not applied).
pub fn hull_from_stations(
    stations: Vec<Station>,
    opts: &OffsetsOptions,
) -> Result<OffsetsHull, GeometryError> {
    build(stations, opts).map_err(|e| match e {
        BuildError::Message(message) | BuildError::AtLine(_, message) => {
            GeometryError::Sections { message }
        }
        BuildError::Mesh(defect) => GeometryError::Mesh(defect),
    })
}

pub(super) enum BuildError {
    Message(String),
    /// A problem of the rows starting at this line of the file.
    AtLine(usize, String),
    Mesh(super::error::MeshDefect),
}

impl From<String> for BuildError {
    fn from(s: String) -> Self {
        BuildError::Message(s)
    }
}

/// A station completed to a port polyline from the centreline at the keel to the deck centre.
struct Completed {
    x: f64,
    pts: Vec<(f64, f64)>,
    zero_width: bool,
    deck_y: f64,
    /// Height of the deck at side, m.
    deck_z: f64,
}

impl Completed {
    /// Index of the deck-at-side point: the last point, or the one before the deck centre.
    fn deck_edge_index(&self) -> usize {
        if self.deck_y > 0.0 || self.pts.last().is_some_and(|p| p.1 > self.deck_z) {
            self.pts.len() - 2
        } else {
            self.pts.len() - 1
        }
    }
}

/// One warning for all stations carried vertically to the deck (rule 3) instead of one per
/// station; other warnings are kept as they are.
fn summarise_extensions(warnings: Vec<String>, stations: &[Station], depth: f64) -> Vec<String> {
    let (ext, mut rest): (Vec<String>, Vec<String>) = warnings
        .into_iter()
        .partition(|w| w.contains("sides carried vertically"));
    if ext.len() < 2 {
        rest.extend(ext);
        return rest;
    }
    let extended: Vec<&Station> = stations
        .iter()
        .filter(|st| st.points.last().is_some_and(|p| p.1 < depth - 1e-9))
        .collect();
    let xs: Vec<String> = extended.iter().map(|st| format!("{:.3}", st.x_m)).collect();
    let tops: Vec<f64> = extended
        .iter()
        .filter_map(|st| st.points.last().map(|p| p.1))
        .collect();
    let (lo, hi) = tops
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), z| {
            (a.min(*z), b.max(*z))
        });
    let from = if (hi - lo).abs() < 1e-9 {
        format!("z = {lo:.3} m")
    } else {
        format!("z = {lo:.3} … {hi:.3} m")
    };
    rest.insert(
        0,
        format!(
            "{} of {} stations stop below the deck (at {from}): their sides are carried vertically to the deck at {depth:.3} m, \
             half-breadth held at each station's last point (x = {} m)",
            ext.len(),
            stations.len(),
            xs.join(", ")
        ),
    );
    rest
}

fn complete(
    st: &Station,
    depth: f64,
    is_end: bool,
    warnings: &mut Vec<String>,
) -> Result<Completed, String> {
    let x = st.x_m;
    let name = format!("station x = {x:.3} m");
    if st.points.is_empty() {
        return Err(format!("{name} has no points"));
    }
    let tol = 1e-9 * depth;
    let mut pts: Vec<(f64, f64)> = Vec::with_capacity(st.points.len() + 3);
    for (k, &(y, z)) in st.points.iter().enumerate() {
        if !(y.is_finite() && z.is_finite()) || y < 0.0 {
            return Err(format!(
                "{name}, point {k}: (y, z) = ({y}, {z}) must be finite with y ≥ 0"
            ));
        }
        if st.deck_centre_z_m.is_none() && z > depth + tol {
            return Err(format!(
                "{name}, point {k}: z = {z:.3} m is above the deck (depth {depth:.3} m); the depth \
                 must be at least the highest offset"
            ));
        }
        if let Some(&(py, pz)) = pts.last() {
            if z < pz {
                return Err(format!(
                    "{name}, point {k}: z = {z:.3} m is below the previous point's z = {pz:.3} m \
                     (points run from keel to deck)"
                ));
            }
            if (py, pz) == (y, z) {
                warnings.push(format!(
                    "{name}: repeated point (y {y:.3}, z {z:.3}) m dropped"
                ));
                continue;
            }
        }
        pts.push((y, z));
    }
    let zero_width = pts.iter().all(|p| p.0 == 0.0);
    if zero_width && !is_end {
        return Err(format!(
            "{name} has zero width everywhere; only the first and last stations may be pointed"
        ));
    }
    if !zero_width {
        let first_wide = pts.iter().position(|p| p.0 > 0.0).expect("not zero width");
        if first_wide == 0 {
            pts.insert(0, (0.0, pts[0].1));
        } else {
            pts.drain(..first_wide - 1);
        }
        if let Some(k) = (1..pts.len()).find(|&k| pts[k].0 == 0.0) {
            return Err(format!(
                "{name}: the section touches the centreline at z = {:.3} m above the keel point; \
                 give a section in several parts with a `part` column",
                pts[k].1
            ));
        }
    }
    let (yt, zt) = *pts.last().expect("at least one point");
    let (deck_z, centre_z) = match st.deck_centre_z_m {
        // the station's own deck: its last point is the deck at side
        Some(zc) => {
            if !zc.is_finite() || zc < zt - tol {
                return Err(format!(
                    "{name}: the deck at the centreline, z = {zc:.3} m, is below the deck at \
                     side, the last point's z = {zt:.3} m (camber runs up to the centreline)"
                ));
            }
            (zt, zc.max(zt))
        }
        None => {
            if zt < depth - tol {
                warnings.push(format!(
                    "{name}: sides carried vertically from z = {zt:.3} to the deck at {depth:.3} m \
                     (half-breadth held at {yt:.3} m)"
                ));
                pts.push((yt, depth));
            }
            (depth, depth)
        }
    };
    if yt > 0.0 || centre_z > deck_z {
        pts.push((0.0, centre_z));
    }
    Ok(Completed {
        x,
        pts,
        zero_width,
        deck_y: yt,
        deck_z,
    })
}

/// Triangulates the band between two station chains (aft `a`, forward `b`, both running
/// keel → deck) by advancing along whichever has the smaller next normalised arc length.
pub(super) fn zipper(
    m: &mut MeshBuilder,
    pa: &[(f64, f64)],
    a: &[u32],
    pb: &[(f64, f64)],
    b: &[u32],
) {
    let (sa, sb) = (arc_fractions(pa), arc_fractions(pb));
    let (mut i, mut j) = (0, 0);
    while i + 1 < a.len() || j + 1 < b.len() {
        let advance_a = if i + 1 == a.len() {
            false
        } else if j + 1 == b.len() {
            true
        } else {
            sa[i + 1] <= sb[j + 1]
        };
        // Port side, chains keel → deck, aft → forward: these windings face outward.
        if advance_a {
            m.triangle(a[i], a[i + 1], b[j]);
            i += 1;
        } else {
            m.triangle(a[i], b[j + 1], b[j]);
            j += 1;
        }
    }
}

/// Normalised arc length along a polyline (index fraction if it has zero length).
fn arc_fractions(pts: &[(f64, f64)]) -> Vec<f64> {
    let mut s = vec![0.0; pts.len()];
    for k in 1..pts.len() {
        s[k] = s[k - 1] + (pts[k].0 - pts[k - 1].0).hypot(pts[k].1 - pts[k - 1].1);
    }
    let total = *s.last().unwrap_or(&0.0);
    let n = pts.len().max(2) - 1;
    for (k, v) in s.iter_mut().enumerate() {
        *v = if total > 0.0 {
            *v / total
        } else {
            k as f64 / n as f64
        };
    }
    s
}

fn build(stations: Vec<Station>, opts: &OffsetsOptions) -> Result<OffsetsHull, BuildError> {
    let depth = opts.depth_m;
    if !(depth.is_finite() && depth > 0.0) {
        return Err(format!("depth {depth} m is not a positive number").into());
    }
    if stations.len() < 2 {
        return Err(format!("{} station(s) given; at least 2 are needed", stations.len()).into());
    }
    for w in stations.windows(2) {
        if !(w[0].x_m.is_finite() && w[1].x_m > w[0].x_m) {
            return Err(format!(
                "station x = {} m follows x = {} m: stations must be in strictly increasing x",
                w[1].x_m, w[0].x_m
            )
            .into());
        }
    }
    let mut warnings = Vec::new();
    let last = stations.len() - 1;
    // The main part of every station, and the other parts of those given in parts.
    let mut mains = Vec::with_capacity(stations.len());
    let mut others = Vec::with_capacity(stations.len());
    for st in &stations {
        if st.parts.is_empty() {
            mains.push(st.clone());
            others.push(Vec::new());
        } else {
            let split = split_parts(st)?;
            mains.push(Station {
                points: split.main,
                parts: Vec::new(),
                ..st.clone()
            });
            others.push(split.others);
        }
    }
    let completed: Vec<Completed> = mains
        .iter()
        .enumerate()
        .map(|(i, st)| complete(st, depth, i == 0 || i == last, &mut warnings))
        .collect::<Result<_, _>>()?;
    let warnings = summarise_extensions(warnings, &mains, depth);
    for ((st, c), rest) in stations.iter().zip(&completed).zip(&others) {
        if !st.parts.is_empty() {
            check_apart(st, (!c.zero_width).then_some(&c.pts[..]), rest)?;
        }
    }
    let xs: Vec<f64> = stations.iter().map(|s| s.x_m).collect();
    let bodies = loft_parts(&xs, &others)?;

    let mut b = MeshBuilder::default();
    let ids: Vec<Vec<u32>> = completed
        .iter()
        .map(|c| {
            c.pts
                .iter()
                .map(|&(y, z)| b.vertex(Point3::new(c.x, y, z)))
                .collect()
        })
        .collect();
    for w in 0..last {
        let (ca, cb) = (&completed[w], &completed[w + 1]);
        let (a, bb) = (&ids[w], &ids[w + 1]);
        // Side (keel → deck edge) and deck (deck edge → centre) are zipped separately, so the
        // deck-at-side line is a mesh edge and the deck stays flat.
        let (da, db) = (ca.deck_edge_index(), cb.deck_edge_index());
        zipper(
            &mut b,
            &ca.pts[..=da],
            &a[..=da],
            &cb.pts[..=db],
            &bb[..=db],
        );
        zipper(&mut b, &ca.pts[da..], &a[da..], &cb.pts[db..], &bb[db..]);
    }
    let star = b.mirror_port_to_starboard();
    for (end, forward) in [(0, false), (last, true)] {
        let c = &completed[end];
        if c.zero_width {
            continue;
        }
        // Full section: port keel → deck centre, then starboard back down (centreline shared).
        let port = &ids[end];
        let mut loop_ids: Vec<u32> = port.clone();
        loop_ids.extend(
            port[1..port.len() - 1]
                .iter()
                .rev()
                .map(|&i| star[i as usize]),
        );
        if !cap_end(&mut b, &loop_ids, forward) {
            return Err(format!(
                "station x = {:.3} m: the end section is degenerate or self-intersecting and \
                 cannot be closed",
                c.x
            )
            .into());
        }
    }
    let mut mesh = b.finish();
    validate(&mesh, &ValidationHints::default()).map_err(BuildError::Mesh)?;
    // The other parts' bodies beside the main one, no vertex shared (each its own shell).
    for body in bodies {
        let base = mesh.vertices.len() as u32;
        mesh.vertices.extend_from_slice(&body.vertices);
        mesh.triangles
            .extend(body.triangles.iter().map(|t| t.map(|i| i + base)));
    }
    let deck_edge = completed
        .iter()
        .map(|c| Point3::new(c.x, c.deck_y, c.deck_z))
        .collect();
    Ok(OffsetsHull {
        mesh,
        stations,
        deck_edge,
        warnings,
    })
}

/// Closes an end of a lofted body: the loop `loop_ids` (a section outline in the builder)
/// triangulated in its (y, z) projection. Counter-clockwise in (y, z) faces +x, right for the
/// forward end (`forward`), flipped for the aft one. `false` when the outline is degenerate or
/// crosses itself (nothing is added then).
pub(crate) fn cap_end(b: &mut MeshBuilder, loop_ids: &[u32], forward: bool) -> bool {
    let pts2: Vec<[f64; 2]> = loop_ids
        .iter()
        .map(|&i| {
            let p = b.point(i);
            [p.y, p.z]
        })
        .collect();
    let Some(tris) = triangulate(&pts2) else {
        return false;
    };
    for t in tris {
        let [p, q, r] = t.map(|k| loop_ids[k]);
        if forward {
            b.triangle(p, q, r);
        } else {
            b.triangle(p, r, q);
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::validate::inspect;

    fn opts(depth_m: f64) -> OffsetsOptions {
        OffsetsOptions {
            depth_m,
            unit_scale: 1.0,
        }
    }

    /// Area of the triangles lying in the deck plane z = depth, each checked to face up.
    fn deck_area(mesh: &Mesh, depth: f64) -> f64 {
        (0..mesh.triangles.len())
            .filter(|&t| mesh.corners(t).iter().all(|p| p.z == depth))
            .map(|t| {
                let n = mesh.area_vector(t);
                assert!(n.z > 0.0, "deck triangle {t} faces down");
                n.z
            })
            .sum()
    }

    fn rect_station(x: f64, half_b: f64, top: f64) -> Station {
        Station {
            x_m: x,
            points: vec![(half_b, 0.0), (half_b, top * 0.5), (half_b, top)],
            deck_centre_z_m: None,
            ..Default::default()
        }
    }

    #[test]
    fn rectangular_sections_give_the_box_volume_and_say_they_were_extended() {
        let (l, b, d) = (60.0, 12.0, 8.0);
        let stations: Vec<Station> = (0..=6)
            .map(|i| rect_station(l * i as f64 / 6.0, b / 2.0, 5.0))
            .collect();
        let hull = hull_from_stations(stations, &opts(d)).unwrap();
        let r = inspect(&hull.mesh, &ValidationHints::default());
        assert!(
            (r.volume_m3 - l * b * d).abs() < 1e-12 * l * b * d,
            "{}",
            r.volume_m3
        );
        assert_eq!(r.euler_characteristic, 2);
        assert_eq!(hull.warnings.len(), 1, "{:?}", hull.warnings);
        assert!(hull.warnings[0].contains("7 of 7 stations stop below the deck (at z = 5.000 m)"));
        assert!(hull.warnings[0].contains("carried vertically to the deck at 8.000 m"));
        assert_eq!(hull.deck_edge.len(), 7);
        assert_eq!(hull.deck_edge[3], Point3::new(30.0, 6.0, 8.0));
        let bb = hull.mesh.bounds().unwrap();
        assert_eq!(
            (bb.min.y, bb.max.y, bb.min.z, bb.max.z),
            (-6.0, 6.0, 0.0, 8.0)
        );
    }

    #[test]
    fn pointed_end_stations_close_without_caps() {
        // Zero width at both ends, rectangular section (B 4, D 2) at x = 10: a double wedge
        // with flat bottom, sides and deck, volume 2·(4·2·10/2) = 80.
        let stations = vec![
            Station {
                x_m: 0.0,
                points: vec![(0.0, 0.0), (0.0, 2.0)],
                deck_centre_z_m: None,
                ..Default::default()
            },
            Station {
                x_m: 10.0,
                points: vec![(2.0, 0.0), (2.0, 2.0)],
                deck_centre_z_m: None,
                ..Default::default()
            },
            Station {
                x_m: 20.0,
                points: vec![(0.0, 0.0), (0.0, 1.0)],
                deck_centre_z_m: None,
                ..Default::default()
            },
        ];
        let hull = hull_from_stations(stations, &opts(2.0)).unwrap();
        let r = validate(&hull.mesh, &ValidationHints::default()).unwrap();
        assert!(
            r.volume_m3 <= 80.0 * (1.0 + 1e-12) && r.volume_m3 >= 160.0 / 3.0,
            "{}",
            r.volume_m3
        );
        assert_eq!(r.euler_characteristic, 2);
        // No end caps: every triangle touches the midship station.
        assert!(hull
            .mesh
            .triangles
            .iter()
            .all(|t| t.iter().any(|&i| hull.mesh.vertices[i as usize].x == 10.0)));
        // The forward end stopped below the deck and was carried up, on the centreline.
        assert!(
            hull.warnings.iter().any(|w| w.contains("20.000")),
            "{:?}",
            hull.warnings
        );
    }

    #[test]
    fn single_point_end_gives_a_pyramid() {
        // Apex at the deck line aft, rectangle 4 × 2 at x = 10: volume (1/3)·8·10.
        let stations = vec![
            Station {
                x_m: 0.0,
                points: vec![(0.0, 2.0)],
                deck_centre_z_m: None,
                ..Default::default()
            },
            Station {
                x_m: 10.0,
                points: vec![(2.0, 0.0), (2.0, 2.0)],
                deck_centre_z_m: None,
                ..Default::default()
            },
        ];
        let hull = hull_from_stations(stations, &opts(2.0)).unwrap();
        let v = hull.mesh.signed_volume();
        assert!((v - 80.0 / 3.0).abs() < 1e-12 * v, "{v}");
        assert!(hull.warnings.is_empty());
    }

    #[test]
    fn wedge_sections_integrate_exactly() {
        // V-sections y = z·(B/2)/D, constant along x: volume L·B·D/2, prismatic.
        let (l, b, d) = (30.0, 6.0, 3.0);
        let st = |x: f64| Station {
            x_m: x,
            points: vec![(0.0, 0.0), (1.5, 1.5), (b / 2.0, d)],
            deck_centre_z_m: None,
            ..Default::default()
        };
        let hull = hull_from_stations(vec![st(0.0), st(10.0), st(l)], &opts(d)).unwrap();
        assert!(hull.warnings.is_empty(), "{:?}", hull.warnings);
        let v = hull.mesh.signed_volume();
        assert!((v - l * b * d / 2.0).abs() < 1e-12 * v, "{v}");
    }

    #[test]
    fn bad_stations_are_refused_with_the_station_named() {
        let good = || vec![rect_station(0.0, 1.0, 2.0), rect_station(5.0, 1.0, 2.0)];
        let mut s = good();
        s[1].x_m = 0.0;
        assert!(hull_from_stations(s, &opts(2.0))
            .unwrap_err()
            .to_string()
            .contains("strictly increasing"));
        let mut s = good();
        s[1].points[2].1 = 0.5;
        assert!(hull_from_stations(s, &opts(2.0))
            .unwrap_err()
            .to_string()
            .contains("station x = 5.000 m, point 2"));
        let err = hull_from_stations(good(), &opts(1.0))
            .unwrap_err()
            .to_string();
        assert!(err.contains("above the deck"), "{err}");
        let mut s = good();
        s.insert(
            1,
            Station {
                x_m: 2.0,
                points: vec![(0.0, 0.0), (0.0, 2.0)],
                deck_centre_z_m: None,
                ..Default::default()
            },
        );
        assert!(hull_from_stations(s, &opts(2.0))
            .unwrap_err()
            .to_string()
            .contains("zero width"));
    }

    #[test]
    fn s175_builds_a_valid_closed_hull() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("ships/s175/offsets.csv");
        let hull = read_offsets(&path, &opts(15.4)).unwrap();
        let r = validate(
            &hull.mesh,
            &ValidationHints {
                expected_length_m: Some(175.0),
                expected_breadth_m: Some(25.4),
                expected_depth_m: Some(15.4),
            },
        )
        .unwrap();
        assert_eq!(hull.stations.len(), 24);
        assert_eq!(hull.warnings.len(), 1);
        assert!(
            hull.warnings[0].contains("24 of 24 stations stop below the deck (at z = 11.000 m)")
        );
        let box_v = 175.0 * 25.4 * 15.4;
        let ratio = r.volume_m3 / box_v;
        assert!(
            (0.55..0.75).contains(&ratio),
            "volume {} m³, ratio {ratio}",
            r.volume_m3
        );
        assert!((r.bounds.max.y - 12.7).abs() < 1e-9 && (r.bounds.max.z - 15.4).abs() < 1e-12);
        assert_eq!(r.euler_characteristic, 2);
        // Independent check: trapezoidal rule over x of the section areas (each section
        // carried vertically to the deck) gives 43 637.5 m³; the ruled surfaces between
        // stations differ from it only at second order.
        let section_area = |st: &Station| {
            let mut p = st.points.clone();
            let top = *p.last().unwrap();
            p.push((top.0, 15.4));
            p.windows(2)
                .map(|w| (w[0].0 + w[1].0) * (w[1].1 - w[0].1))
                .sum::<f64>()
        };
        let trapezoid: f64 = hull
            .stations
            .windows(2)
            .map(|w| 0.5 * (section_area(&w[0]) + section_area(&w[1])) * (w[1].x_m - w[0].x_m))
            .sum();
        assert!(
            ((r.volume_m3 - trapezoid) / trapezoid).abs() < 1e-3,
            "{} vs {trapezoid}",
            r.volume_m3
        );
        // The deck is flat and bounded by the deck-edge points: its area is exactly the
        // polygon area Σ (y_i + y_i+1)·Δx over the deck-at-side line.
        let polygon: f64 = hull
            .deck_edge
            .windows(2)
            .map(|w| (w[0].y + w[1].y) * (w[1].x - w[0].x))
            .sum();
        let deck = deck_area(&hull.mesh, 15.4);
        assert!(
            (deck - polygon).abs() < 1e-9 * polygon,
            "{deck} vs {polygon}"
        );
        eprintln!("S175: {r}");
    }

    #[test]
    fn shared_s175_data_matches_the_converted_file() {
        // The project's file must be the shared MSS table re-ordered (keel→deck, aft→fwd).
        let shared = crate::geometry::shared_data_dir().join("s175/offsets.csv");
        let Ok(text) = std::fs::read_to_string(&shared) else {
            eprintln!("skipped: no reference data at {}", shared.display());
            return;
        };
        let mut pts: Vec<(f64, f64, f64)> = text
            .lines()
            .skip(2)
            .filter(|l| !l.trim().is_empty())
            .map(|l| {
                let f: Vec<f64> = l.split(',').map(|v| v.trim().parse().unwrap()).collect();
                (f[2], f[4], f[5])
            })
            .collect();
        let ours = Path::new(env!("CARGO_MANIFEST_DIR")).join("ships/s175/offsets.csv");
        let hull = read_offsets(&ours, &opts(15.4)).unwrap();
        let mut mine: Vec<(f64, f64, f64)> = hull
            .stations
            .iter()
            .flat_map(|s| s.points.iter().map(move |&(y, z)| (s.x_m, y, z)))
            .collect();
        let key = |a: &(f64, f64, f64), b: &(f64, f64, f64)| a.partial_cmp(b).unwrap();
        pts.sort_by(key);
        mine.sort_by(key);
        assert_eq!(pts.len(), mine.len());
        for (a, b) in pts.iter().zip(&mine) {
            assert!(
                (a.0 - b.0).abs() < 1e-6 && (a.1 - b.1).abs() < 1e-6 && (a.2 - b.2).abs() < 1e-6
            );
        }
    }
}
