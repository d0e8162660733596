//! Mesh checks before any hydrostatics by pressure integration: closed, edge-manifold,
//! consistently and outwardly oriented, positive volume, no degenerate triangles,
//! and a size that matches the ship's particulars (millimetres given as metres), and
//! extents that match them to a few per cent ([`extent_check`]).

use std::fmt;

use serde::{Serialize, Serializer};

use super::error::{MeshDefect, Xyz};
use super::fasthash::{fast_map, FastMap};
use super::mesh::{Bounds, Mesh};

/// Relative area below which a triangle counts as degenerate: area < 1e-12·(bbox diagonal)².
pub(crate) const DEGENERATE_REL_AREA: f64 = 1e-12;
/// A bounding box larger than this factor times the expected particular (or smaller than
/// its inverse) is taken as a unit mistake (mm ↔ m is a factor 1000).
const SCALE_FACTOR_LIMIT: f64 = 50.0;
/// Without particulars, a hull longer than this is taken as millimetres given as metres.
const MAX_PLAUSIBLE_SIZE_M: f64 = 2000.0;
/// Without particulars, a hull whose largest extent is below this is taken as too small.
const MIN_PLAUSIBLE_SIZE_M: f64 = 0.002;

/// Extents against the particulars (fractions of Lpp, B or D). A real hull may extend beyond
/// its particulars, one-sidedly: overall length beyond the perpendiculars (overhangs, bulb,
/// transom aft of the AP), flare beyond the waterline breadth, sheer, forecastle and
/// bulwarks above the moulded depth at the ends, sonar domes and bulbs below the baseline.
/// It may not fall short of them.
pub mod tolerance {
    /// The hull must reach both perpendiculars, x = 0 and x = Lpp, to within this × Lpp.
    pub(crate) const PERPENDICULARS: f64 = 0.02;
    /// Overhang accepted beyond each perpendicular, × Lpp (the DTMB 5415 has 7 % forward).
    pub(crate) const OVERHANG: f64 = 0.25;
    /// Greatest breadth of the mesh (its y extent), × B: at least this …
    pub(crate) const BREADTH_MIN: f64 = 0.97;
    /// … and at most this (flare above the waterline: the DTMB 5415 has 8 % over B_WL).
    pub(crate) const BREADTH_MAX: f64 = 1.15;
    /// The centreplane must lie at y = 0: |y_max + y_min|/2 at most this × B.
    pub(crate) const CENTRELINE: f64 = 0.01;
    /// The keel at the baseline: lowest z at most this × D above z = 0 …
    pub(crate) const KEEL_ABOVE: f64 = 0.03;
    /// … and at most this × D below it (domes and bulbs; the DTMB 5415's is at −0.24 D).
    pub(crate) const KEEL_BELOW: f64 = 0.5;
    /// Highest z at least this × D (the hull reaches its moulded depth) …
    pub(crate) const TOP_MIN: f64 = 0.97;
    /// … and at most this × D (sheer, forecastle, bulwarks: the DTMB 5415 reaches 1.3 D).
    pub(crate) const TOP_MAX: f64 = 2.5;
}

/// Particulars from the ship file, used only for the unit-mistake check.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ValidationHints {
    pub expected_length_m: Option<f64>,
    pub expected_breadth_m: Option<f64>,
    pub expected_depth_m: Option<f64>,
}

/// One edge used for a message: end-point indices and coordinates, and the triangles using it.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct EdgeSample {
    pub vertex_indices: [u32; 2],
    pub a: Xyz,
    pub b: Xyz,
    /// How many triangles use the edge.
    pub uses: usize,
    /// The first (up to two) of them.
    pub triangles: Vec<usize>,
}

/// Everything the checks found; [`inspect`] always produces one.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct MeshReport {
    pub vertices: usize,
    pub triangles: usize,
    pub edges: usize,
    pub open_edges: usize,
    pub non_manifold_edges: usize,
    pub inconsistent_edges: usize,
    /// Indices of triangles with near-zero area or a repeated vertex index.
    pub degenerate_triangles: Vec<usize>,
    /// Triangles referring to a vertex that does not exist.
    pub bad_index_triangles: Vec<usize>,
    /// Vertices with a NaN or infinite coordinate.
    pub non_finite_vertices: Vec<usize>,
    pub volume_m3: f64,
    pub surface_area_m2: f64,
    #[serde(serialize_with = "serialize_bounds")]
    #[schemars(with = "BoundsJson")]
    pub bounds: Bounds,
    pub size_warning: Option<String>,
    /// Extents that do not match the particulars ([`extent_check`]).
    pub extent_warning: Option<String>,
    pub sample_open_edge: Option<EdgeSample>,
    pub sample_non_manifold_edge: Option<EdgeSample>,
    pub sample_inconsistent_edge: Option<EdgeSample>,
    /// Euler characteristic V − E + F (2 for one closed shell of genus 0).
    pub euler_characteristic: i64,
    /// The lowest point when the hull reaches below the baseline z = 0 (a sonar dome, a
    /// bulb, a skeg): allowed, and said.
    pub below_baseline: Option<BelowBaseline>,
}

/// How far a hull reaches below the baseline z = 0.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, schemars::JsonSchema)]
pub struct BelowBaseline {
    /// Depth of the lowest point under the baseline, m (positive).
    pub depth_m: f64,
    /// The lowest vertex (the first of the lowest, by index).
    pub lowest_point: Xyz,
}

/// [`Bounds`] as serialised: corners and size, `[x, y, z]` in metres.
#[derive(Serialize, schemars::JsonSchema)]
struct BoundsJson {
    min: [f64; 3],
    max: [f64; 3],
    size: [f64; 3],
}

fn serialize_bounds<S: Serializer>(b: &Bounds, s: S) -> Result<S::Ok, S::Error> {
    let size = b.size();
    BoundsJson {
        min: [b.min.x, b.min.y, b.min.z],
        max: [b.max.x, b.max.y, b.max.z],
        size: [size.x, size.y, size.z],
    }
    .serialize(s)
}

/// Uses of one undirected edge (no allocation per edge: the hot path for 10⁵ triangles).
#[derive(Default, Clone, Copy)]
struct EdgeUse {
    /// Triangles traversing the edge from the lower to the higher vertex index.
    forward: u32,
    /// Triangles traversing it from the higher to the lower index.
    backward: u32,
    /// The first two triangles using it (for messages).
    first: [u32; 2],
}

impl EdgeUse {
    fn count(&self) -> usize {
        (self.forward + self.backward) as usize
    }
    fn add(&mut self, t: usize, forward: bool) {
        let n = self.count();
        if n < 2 {
            self.first[n] = t as u32;
        }
        if forward {
            self.forward += 1;
        } else {
            self.backward += 1;
        }
    }
    fn triangles(&self) -> Vec<usize> {
        self.first[..self.count().min(2)]
            .iter()
            .map(|&t| t as usize)
            .collect()
    }
}

/// Runs every check and reports the findings; never fails.
pub fn inspect(mesh: &Mesh, hints: &ValidationHints) -> MeshReport {
    let nv = mesh.vertices.len();
    let bounds = mesh.bounds().unwrap_or(Bounds {
        min: nalgebra::Point3::origin(),
        max: nalgebra::Point3::origin(),
    });
    let non_finite_vertices: Vec<usize> = (0..nv)
        .filter(|&i| !mesh.vertices[i].coords.iter().all(|c| c.is_finite()))
        .collect();
    let bad_index_triangles: Vec<usize> = (0..mesh.triangles.len())
        .filter(|&t| mesh.triangles[t].iter().any(|&i| i as usize >= nv))
        .collect();
    let diag2 = bounds.size().norm_squared();
    let min_area = DEGENERATE_REL_AREA * diag2;

    let mut degenerate_triangles = Vec::new();
    let mut edges: FastMap<(u32, u32), EdgeUse> = fast_map(mesh.triangles.len() * 3 / 2 + 16);
    let mut volume6 = 0.0;
    let mut area = 0.0;
    let o = nalgebra::center(&bounds.min, &bounds.max);
    for (t, tri) in mesh.triangles.iter().enumerate() {
        if tri.iter().any(|&i| i as usize >= nv) {
            continue;
        }
        let [a, b, c] = mesh.corners(t);
        let cross = (b - a).cross(&(c - a));
        let tri_area = 0.5 * cross.norm();
        area += tri_area;
        volume6 += (a - o).dot(&(b - o).cross(&(c - o)));
        let repeated = tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2];
        if repeated || tri_area.is_nan() || tri_area < min_area {
            degenerate_triangles.push(t);
        }
        for k in 0..3 {
            let (u, v) = (tri[k], tri[(k + 1) % 3]);
            if u == v {
                continue;
            }
            edges.entry((u.min(v), u.max(v))).or_default().add(t, u < v);
        }
    }

    let sample = |key: &(u32, u32), e: &EdgeUse| EdgeSample {
        vertex_indices: [key.0, key.1],
        a: mesh.vertices[key.0 as usize].into(),
        b: mesh.vertices[key.1 as usize].into(),
        uses: e.count(),
        triangles: e.triangles(),
    };
    // Edges sorted by key so that the sample edge is reproducible.
    let mut keys: Vec<&(u32, u32)> = edges
        .iter()
        .filter(|(_, e)| e.count() != 2 || e.forward != 1)
        .map(|(k, _)| k)
        .collect();
    keys.sort_unstable();
    let (mut open, mut nonman, mut incons) = (0, 0, 0);
    let (mut s_open, mut s_nonman, mut s_incons) = (None, None, None);
    for key in keys {
        let e = &edges[key];
        match e.count() {
            1 => {
                open += 1;
                s_open.get_or_insert_with(|| sample(key, e));
            }
            2 if e.forward != 1 => {
                incons += 1;
                s_incons.get_or_insert_with(|| sample(key, e));
            }
            2 => {}
            _ => {
                nonman += 1;
                s_nonman.get_or_insert_with(|| sample(key, e));
            }
        }
    }

    let size_warning = if mesh.triangles.is_empty() {
        None
    } else {
        size_check(&bounds, hints)
    };
    let extent_warning = if mesh.triangles.is_empty() || size_warning.is_some() {
        None
    } else {
        extent_check(&bounds, hints)
    };
    MeshReport {
        vertices: nv,
        triangles: mesh.triangles.len(),
        edges: edges.len(),
        open_edges: open,
        non_manifold_edges: nonman,
        inconsistent_edges: incons,
        degenerate_triangles,
        bad_index_triangles,
        non_finite_vertices,
        volume_m3: volume6 / 6.0,
        surface_area_m2: area,
        bounds,
        size_warning,
        extent_warning,
        sample_open_edge: s_open,
        sample_non_manifold_edge: s_nonman,
        sample_inconsistent_edge: s_incons,
        euler_characteristic: nv as i64 - edges.len() as i64 + mesh.triangles.len() as i64,
        below_baseline: below_baseline(mesh),
    }
}

/// The lowest vertex if it lies below z = 0 (non-finite vertices are reported elsewhere).
fn below_baseline(mesh: &Mesh) -> Option<BelowBaseline> {
    let lowest = mesh.vertices.iter().filter(|p| p.z.is_finite()).fold(
        None::<&nalgebra::Point3<f64>>,
        |m, p| match m {
            Some(q) if q.z <= p.z => Some(q),
            _ => Some(p),
        },
    )?;
    (lowest.z < 0.0).then(|| BelowBaseline {
        depth_m: -lowest.z,
        lowest_point: (*lowest).into(),
    })
}

/// The unit-mistake check: a bounding box ≳50× the particulars (millimetres read as metres)
/// or ≲1/50 of them (metres scaled as millimetres); without particulars, > 2000 m or < 2 mm.
fn size_check(bounds: &Bounds, hints: &ValidationHints) -> Option<String> {
    let size = bounds.size();
    let checks = [
        ("length (x extent)", size.x, hints.expected_length_m),
        ("breadth (y extent)", size.y, hints.expected_breadth_m),
        ("depth (z extent)", size.z, hints.expected_depth_m),
    ];
    let mut any_hint = false;
    for (name, got, expected) in checks {
        let Some(exp) = expected.filter(|e| e.is_finite() && *e > 0.0) else {
            continue;
        };
        any_hint = true;
        let ratio = got / exp;
        if ratio > SCALE_FACTOR_LIMIT {
            return Some(format!(
                "mesh {name} is {got:.3} m but the ship's is {exp:.3} m ({ratio:.0}× larger): \
                 the mesh looks like millimetres given as metres (scale it by 0.001)"
            ));
        }
        if ratio < 1.0 / SCALE_FACTOR_LIMIT {
            return Some(format!(
                "mesh {name} is {got:.6} m but the ship's is {exp:.3} m ({:.0}× smaller): \
                 the mesh looks scaled down by 1000 (metres read as millimetres?)",
                1.0 / ratio
            ));
        }
    }
    let largest = size.x.max(size.y).max(size.z);
    if !any_hint && largest > MAX_PLAUSIBLE_SIZE_M {
        return Some(format!(
            "the mesh is {largest:.1} m across, more than {MAX_PLAUSIBLE_SIZE_M} m: it looks like \
             millimetres given as metres (scale it by 0.001)"
        ));
    }
    if !any_hint && largest < MIN_PLAUSIBLE_SIZE_M {
        return Some(format!(
            "the mesh is only {largest:.3e} m across: it looks scaled down by 1000"
        ));
    }
    None
}

/// The hull against its particulars (tolerances in [`tolerance`]): it must span 0 … Lpp in x,
/// B in y about the centreplane and the baseline to D in z, and may exceed them only as a
/// real hull does. `None` when they match or no particulars are given.
pub(crate) fn extent_check(bounds: &Bounds, hints: &ValidationHints) -> Option<String> {
    use tolerance::*;
    let (lo, hi) = (bounds.min, bounds.max);
    let valid = |v: Option<f64>| v.filter(|e| e.is_finite() && *e > 0.0);
    if let (Some(l), Some(b), Some(d)) = (
        valid(hints.expected_length_m),
        valid(hints.expected_breadth_m),
        valid(hints.expected_depth_m),
    ) {
        // One factor in every direction: a scaled mesh rather than a mismatch of one extent.
        let size = bounds.size();
        let r = [size.x / l, size.y / b, size.z / d];
        let (rmin, rmax) = (
            r.iter().copied().fold(f64::INFINITY, f64::min),
            r.iter().copied().fold(0.0, f64::max),
        );
        if (rmin > 1.0 + OVERHANG || rmax < BREADTH_MIN) && rmax < 1.3 * rmin {
            return Some(format!(
                "the mesh is {:.2} times the size of its particulars in every direction \
                 ({:.3} × {:.3} × {:.3} m for Lpp {l} × B {b} × D {d} m): is it to scale?",
                (r[0] * r[1] * r[2]).cbrt(),
                size.x,
                size.y,
                size.z
            ));
        }
    }
    if let Some(l) = valid(hints.expected_length_m) {
        if lo.x > PERPENDICULARS * l {
            return Some(format!(
                "the hull starts at x = {:.3} m, forward of the aft perpendicular (x = 0): it \
                 must reach both perpendiculars to within {:.0} % of Lpp = {l:.3} m",
                lo.x,
                100.0 * PERPENDICULARS
            ));
        }
        if hi.x < (1.0 - PERPENDICULARS) * l {
            return Some(format!(
                "the hull ends at x = {:.3} m, short of the forward perpendicular at \
                 Lpp = {l:.3} m: it must reach both perpendiculars to within {:.0} % of Lpp",
                hi.x,
                100.0 * PERPENDICULARS
            ));
        }
        let (aft, fwd) = (-lo.x / l, (hi.x - l) / l);
        if aft.max(fwd) > OVERHANG {
            return Some(format!(
                "the hull extends from x = {:.3} m to {:.3} m, {:.0} % of Lpp = {l:.3} m beyond \
                 the {} perpendicular (at most {:.0} % is accepted): is the mesh to scale, with \
                 x from the AP?",
                lo.x,
                hi.x,
                100.0 * aft.max(fwd),
                if fwd >= aft { "forward" } else { "aft" },
                100.0 * OVERHANG
            ));
        }
    }
    if let Some(b) = valid(hints.expected_breadth_m) {
        let w = hi.y - lo.y;
        if !(BREADTH_MIN * b..=BREADTH_MAX * b).contains(&w) {
            return Some(format!(
                "the hull is {w:.3} m wide (y {:.3} … {:.3} m) but the breadth is {b:.3} m \
                 ({:.3} B; {BREADTH_MIN} … {BREADTH_MAX} B is accepted, the excess for flare)",
                lo.y,
                hi.y,
                w / b
            ));
        }
        let off = 0.5 * (hi.y + lo.y);
        if off.abs() > CENTRELINE * b {
            return Some(format!(
                "the hull's centreplane is at y = {off:.3} m, not at y = 0 (y {:.3} … {:.3} m): \
                 the whole hull, both sides, centred on the centreline is needed",
                lo.y, hi.y
            ));
        }
    }
    if let Some(d) = valid(hints.expected_depth_m) {
        if lo.z > KEEL_ABOVE * d {
            return Some(format!(
                "the lowest point of the hull is at z = {:.3} m, above the baseline z = 0 by more \
                 than {:.0} % of the depth {d:.3} m: z must be measured from the baseline",
                lo.z,
                100.0 * KEEL_ABOVE
            ));
        }
        if lo.z < -KEEL_BELOW * d {
            return Some(format!(
                "the lowest point of the hull is at z = {:.3} m, more than {:.0} % of the depth \
                 {d:.3} m below the baseline: z must be measured from the baseline",
                lo.z,
                100.0 * KEEL_BELOW
            ));
        }
        if !(TOP_MIN * d..=TOP_MAX * d).contains(&hi.z) {
            return Some(format!(
                "the highest point of the hull is at z = {:.3} m ({:.3} D) but the depth is \
                 {d:.3} m ({TOP_MIN} … {TOP_MAX} D is accepted, the excess for sheer and \
                 forecastle)",
                hi.z,
                hi.z / d
            ));
        }
    }
    None
}

/// Checks `mesh` and returns its report, or the first defect in this order: empty, bad index,
/// non-finite vertex, degenerate triangles, open edges, non-manifold edges, inconsistent
/// orientation, non-positive volume (inward normals), wrong scale, extents that do not match the particulars.
pub fn validate(mesh: &Mesh, hints: &ValidationHints) -> Result<MeshReport, MeshDefect> {
    let r = inspect(mesh, hints);
    if r.triangles == 0 {
        return Err(MeshDefect::Empty);
    }
    if let Some(&t) = r.bad_index_triangles.first() {
        let index = *mesh.triangles[t]
            .iter()
            .find(|&&i| i as usize >= r.vertices)
            .expect("bad triangle has a bad index");
        return Err(MeshDefect::IndexOutOfRange {
            triangle: t,
            index,
            vertices: r.vertices,
        });
    }
    if let Some(&v) = r.non_finite_vertices.first() {
        let p = mesh.vertices[v];
        return Err(MeshDefect::NonFiniteVertex {
            vertex: v,
            coords: [p.x, p.y, p.z],
        });
    }
    if let Some(&t) = r.degenerate_triangles.first() {
        let [a, b, c] = mesh.corners(t);
        return Err(MeshDefect::DegenerateTriangles {
            count: r.degenerate_triangles.len(),
            triangle: t,
            a: a.into(),
            b: b.into(),
            c: c.into(),
            area_m2: mesh.area_vector(t).norm(),
        });
    }
    if let Some(e) = &r.sample_open_edge {
        return Err(MeshDefect::OpenEdges {
            count: r.open_edges,
            triangle: e.triangles[0],
            a: e.a,
            b: e.b,
        });
    }
    if let Some(e) = &r.sample_non_manifold_edge {
        return Err(MeshDefect::NonManifoldEdges {
            count: r.non_manifold_edges,
            a: e.a,
            b: e.b,
            uses: e.uses,
        });
    }
    if let Some(e) = &r.sample_inconsistent_edge {
        return Err(MeshDefect::InconsistentOrientation {
            count: r.inconsistent_edges,
            a: e.a,
            b: e.b,
            triangles: [e.triangles[0], e.triangles[1]],
        });
    }
    let diag = r.bounds.size().norm();
    if r.volume_m3 < 0.0 && r.volume_m3.abs() > 1e-12 * diag.powi(3) {
        return Err(MeshDefect::InwardNormals {
            volume_m3: r.volume_m3,
        });
    }
    if r.volume_m3 <= 1e-12 * diag.powi(3) {
        return Err(MeshDefect::ZeroVolume {
            volume_m3: r.volume_m3,
        });
    }
    if let Some(message) = &r.size_warning {
        return Err(MeshDefect::WrongScale {
            message: message.clone(),
        });
    }
    if let Some(message) = &r.extent_warning {
        return Err(MeshDefect::ExtentsMismatch {
            message: message.clone(),
        });
    }
    Ok(r)
}

impl fmt::Display for MeshReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = self.bounds.size();
        writeln!(f, "Hull mesh check")?;
        writeln!(
            f,
            "  vertices {}, triangles {}, edges {}, Euler characteristic {}",
            self.vertices, self.triangles, self.edges, self.euler_characteristic
        )?;
        writeln!(
            f,
            "  bounds x {:.3} … {:.3} m, y {:.3} … {:.3} m, z {:.3} … {:.3} m (size {:.3} × {:.3} × {:.3} m)",
            self.bounds.min.x, self.bounds.max.x, self.bounds.min.y, self.bounds.max.y,
            self.bounds.min.z, self.bounds.max.z, s.x, s.y, s.z
        )?;
        writeln!(
            f,
            "  enclosed volume {:.4} m³, surface area {:.4} m²",
            self.volume_m3, self.surface_area_m2
        )?;
        if let Some(b) = &self.below_baseline {
            writeln!(
                f,
                "  below the baseline: the hull reaches {:.3} m under z = 0 (lowest point {})",
                b.depth_m, b.lowest_point
            )?;
        }
        let mut ok = true;
        let mut line = |f: &mut fmt::Formatter<'_>, text: String| {
            ok = false;
            writeln!(f, "  DEFECT: {text}")
        };
        if !self.bad_index_triangles.is_empty() {
            line(
                f,
                format!(
                    "{} triangle(s) with a vertex index out of range (first: triangle {})",
                    self.bad_index_triangles.len(),
                    self.bad_index_triangles[0]
                ),
            )?;
        }
        if !self.non_finite_vertices.is_empty() {
            line(
                f,
                format!(
                    "{} vertex/vertices with NaN or infinite coordinates (first: vertex {})",
                    self.non_finite_vertices.len(),
                    self.non_finite_vertices[0]
                ),
            )?;
        }
        if !self.degenerate_triangles.is_empty() {
            line(
                f,
                format!(
                    "{} degenerate triangle(s) (first: triangle {})",
                    self.degenerate_triangles.len(),
                    self.degenerate_triangles[0]
                ),
            )?;
        }
        let edge_text = |e: &Option<EdgeSample>| {
            e.as_ref().map_or(String::new(), |e| {
                format!(
                    "; e.g. {} – {} (used by {} triangle(s), first {:?})",
                    e.a, e.b, e.uses, e.triangles
                )
            })
        };
        if self.open_edges > 0 {
            line(
                f,
                format!(
                    "{} open edge(s){}",
                    self.open_edges,
                    edge_text(&self.sample_open_edge)
                ),
            )?;
        }
        if self.non_manifold_edges > 0 {
            line(
                f,
                format!(
                    "{} non-manifold edge(s){}",
                    self.non_manifold_edges,
                    edge_text(&self.sample_non_manifold_edge)
                ),
            )?;
        }
        if self.inconsistent_edges > 0 {
            line(
                f,
                format!(
                    "{} inconsistently oriented edge(s){}",
                    self.inconsistent_edges,
                    edge_text(&self.sample_inconsistent_edge)
                ),
            )?;
        }
        if self.triangles > 0 && self.volume_m3 < 0.0 {
            line(f, "negative volume: the normals point inward".to_string())?;
        } else if self.triangles > 0 && self.volume_m3 == 0.0 {
            line(f, "zero volume: the surface encloses nothing".to_string())?;
        }
        if let Some(w) = &self.size_warning {
            line(f, w.clone())?;
        }
        if let Some(w) = &self.extent_warning {
            line(f, w.clone())?;
        }
        if ok && self.triangles > 0 {
            writeln!(f, "  closed, manifold, outward-oriented: OK")?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::primitives::box_mesh;

    fn boxm() -> Mesh {
        box_mesh(100.0, 20.0, 10.0, 10, 2, 2)
    }
    fn none() -> ValidationHints {
        ValidationHints::default()
    }

    #[test]
    fn removed_triangle_gives_open_edges_with_a_sample() {
        let mut m = boxm();
        let removed = m.triangles.remove(7);
        let r = inspect(&m, &none());
        assert_eq!(r.open_edges, 3);
        let e = r.sample_open_edge.clone().unwrap();
        assert!(removed.contains(&e.vertex_indices[0]) && removed.contains(&e.vertex_indices[1]));
        match validate(&m, &none()) {
            Err(d @ MeshDefect::OpenEdges { count: 3, .. }) => {
                let msg = d.to_string();
                assert!(
                    msg.contains("3 open edge") && msg.contains(&e.a.to_string()),
                    "{msg}"
                );
            }
            other => panic!("{other:?}"),
        }
        assert!(r.to_string().contains("3 open edge"));
    }

    #[test]
    fn one_flipped_triangle_is_inconsistent_orientation() {
        let mut m = boxm();
        m.triangles[5].swap(1, 2);
        let r = inspect(&m, &none());
        assert_eq!(r.inconsistent_edges, 3);
        assert_eq!((r.open_edges, r.non_manifold_edges), (0, 0));
        let err = validate(&m, &none()).unwrap_err();
        match &err {
            MeshDefect::InconsistentOrientation {
                count: 3,
                triangles,
                ..
            } => {
                assert!(triangles.contains(&5))
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn all_flipped_is_inward_normals() {
        let mut m = boxm();
        for t in &mut m.triangles {
            t.swap(1, 2);
        }
        let err = validate(&m, &none()).unwrap_err();
        assert!(
            matches!(err, MeshDefect::InwardNormals { volume_m3 } if (volume_m3 + 20_000.0).abs() < 1e-6)
        );
        assert!(err.to_string().contains("normals point inward"));
    }

    #[test]
    fn millimetres_given_as_metres_are_refused() {
        let m = boxm().scaled(1000.0);
        let hints = ValidationHints {
            expected_length_m: Some(100.0),
            expected_breadth_m: Some(20.0),
            expected_depth_m: None,
        };
        let err = validate(&m, &hints).unwrap_err();
        assert!(err.to_string().contains("millimetres"), "{err}");
        // No particulars: 100 km long is still implausible.
        assert!(validate(&m, &none())
            .unwrap_err()
            .to_string()
            .contains("millimetres"));
        // The other way round: metres scaled by 0.001 twice.
        let small = boxm().scaled(0.001);
        let err = validate(&small, &hints).unwrap_err();
        assert!(err.to_string().contains("scaled down by 1000"), "{err}");
        // Right size with hints: fine.
        validate(&boxm(), &hints).unwrap();
    }

    #[test]
    fn degenerate_and_non_manifold_and_empty() {
        assert_eq!(
            validate(&Mesh::default(), &none()).unwrap_err(),
            MeshDefect::Empty
        );
        let mut m = boxm();
        let t = m.triangles[0];
        m.triangles.push([t[0], t[0], t[1]]);
        assert!(matches!(
            validate(&m, &none()),
            Err(MeshDefect::DegenerateTriangles { count: 1, triangle, .. }) if triangle == m.triangles.len() - 1
        ));
        // A duplicated triangle plus a flipped copy: its edges are used 4 times.
        let mut m = boxm();
        m.triangles.push(t);
        m.triangles.push([t[0], t[2], t[1]]);
        assert!(matches!(
            validate(&m, &none()),
            Err(MeshDefect::NonManifoldEdges {
                count: 3,
                uses: 4,
                ..
            })
        ));
        let mut m = boxm();
        m.triangles[0][1] = 10_000;
        assert!(matches!(
            validate(&m, &none()),
            Err(MeshDefect::IndexOutOfRange {
                triangle: 0,
                index: 10_000,
                ..
            })
        ));
    }

    /// A box with the given x, y, z ranges checked against Lpp 100, B 20, D 10.
    fn extents(x: (f64, f64), y: (f64, f64), z: (f64, f64)) -> Option<String> {
        let m = box_mesh(x.1 - x.0, y.1 - y.0, z.1 - z.0, 2, 2, 2)
            .translated(nalgebra::Vector3::new(x.0, 0.5 * (y.0 + y.1), z.0));
        let b = m.bounds().unwrap();
        assert!((b.min.x - x.0).abs() < 1e-9 && (b.max.y - y.1).abs() < 1e-9);
        extent_check(
            &b,
            &ValidationHints {
                expected_length_m: Some(100.0),
                expected_breadth_m: Some(20.0),
                expected_depth_m: Some(10.0),
            },
        )
    }

    #[test]
    fn extents_accept_what_a_real_hull_has_and_refuse_the_rest() {
        // Exact, and what real hulls have: overhangs, flare, a dome, sheer.
        assert_eq!(extents((0.0, 100.0), (-10.0, 10.0), (0.0, 10.0)), None);
        assert_eq!(extents((-20.0, 120.0), (-11.0, 11.0), (-4.0, 15.0)), None);
        assert_eq!(extents((1.9, 98.1), (-9.8, 9.8), (0.29, 9.71)), None);
        // Short of a perpendicular, beyond the overhang, too narrow or wide, off centre,
        // keel off the baseline, top below the depth or far above it, scaled.
        for (x, y, z, want) in [
            (
                (2.5, 100.0),
                (-10.0, 10.0),
                (0.0, 10.0),
                "forward of the aft perpendicular",
            ),
            (
                (0.0, 61.0),
                (-10.0, 10.0),
                (0.0, 10.0),
                "short of the forward perpendicular",
            ),
            (
                (-30.0, 100.0),
                (-10.0, 10.0),
                (0.0, 10.0),
                "beyond the aft perpendicular",
            ),
            ((0.0, 100.0), (-9.6, 9.6), (0.0, 10.0), "wide"),
            ((0.0, 100.0), (-11.6, 11.6), (0.0, 10.0), "wide"),
            ((0.0, 100.0), (-9.5, 10.5), (0.0, 10.0), "centreplane"),
            (
                (0.0, 100.0),
                (-10.0, 10.0),
                (20.0, 30.0),
                "above the baseline",
            ),
            (
                (0.0, 100.0),
                (-10.0, 10.0),
                (-6.0, 10.0),
                "below the baseline",
            ),
            ((0.0, 100.0), (-10.0, 10.0), (0.0, 9.6), "highest point"),
            ((0.0, 100.0), (-10.0, 10.0), (0.0, 26.0), "highest point"),
            (
                (0.0, 1000.0),
                (-100.0, 100.0),
                (0.0, 100.0),
                "10.00 times the size",
            ),
            ((0.0, 50.0), (-5.0, 5.0), (0.0, 5.0), "0.50 times the size"),
        ] {
            let got = extents(x, y, z).unwrap_or_else(|| panic!("{x:?} {y:?} {z:?} accepted"));
            assert!(got.contains(want), "{x:?} {y:?} {z:?}: {got}");
        }
        // validate() refuses it with the defect named.
        let m =
            box_mesh(100.0, 20.0, 10.0, 2, 2, 2).translated(nalgebra::Vector3::new(0.0, 0.0, 20.0));
        let hints = ValidationHints {
            expected_length_m: Some(100.0),
            expected_breadth_m: Some(20.0),
            expected_depth_m: Some(10.0),
        };
        let e = validate(&m, &hints).unwrap_err();
        assert!(matches!(e, MeshDefect::ExtentsMismatch { .. }), "{e}");
        assert!(inspect(&m, &hints).to_string().contains("DEFECT"));
    }

    #[test]
    fn report_serializes_to_json() {
        let r = validate(&boxm(), &none()).unwrap();
        let j = serde_json::to_value(&r).unwrap();
        assert_eq!(j["bounds"]["size"][0], 100.0);
        assert_eq!(j["open_edges"], 0);
        assert!(r.to_string().contains("OK"));
    }
}
