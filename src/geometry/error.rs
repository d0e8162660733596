//! Errors of the geometry stage: file reading, parsing and mesh defects, each naming
//! where the problem is (file and line, facet or triangle index, edge end points).

use std::fmt;
use std::path::PathBuf;

use serde::Serialize;

/// A point written as `(x, y, z)` in metres in messages and JSON.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, schemars::JsonSchema)]
pub struct Xyz(pub [f64; 3]);

impl fmt::Display for Xyz {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let [x, y, z] = self.0;
        write!(f, "({x:.6}, {y:.6}, {z:.6})")
    }
}

impl From<nalgebra::Point3<f64>> for Xyz {
    fn from(p: nalgebra::Point3<f64>) -> Self {
        Xyz([p.x, p.y, p.z])
    }
}

/// Why a geometry input could not be turned into a usable hull mesh.
#[derive(Debug, thiserror::Error)]
pub enum GeometryError {
    #[error("cannot read {}: {source}", path.display())]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("cannot decompress {} (gzip): {source}", path.display())]
    Gzip {
        path: PathBuf,
        source: std::io::Error,
    },
    /// Beyond a size limit of the reader (decompressed bytes, triangles).
    #[error("{}: {message}", path.display())]
    TooLarge { path: PathBuf, message: String },
    #[error("{}:{line}: ASCII STL: {message}", path.display())]
    StlParse {
        path: PathBuf,
        line: usize,
        message: String,
    },
    #[error("{}: binary STL: {message}", path.display())]
    StlBinary { path: PathBuf, message: String },
    #[error("{}:{line}: OBJ: {message}", path.display())]
    ObjParse {
        path: PathBuf,
        line: usize,
        message: String,
    },
    /// PLY header or data; `message` names the header line or the element and its number.
    #[error("{}: PLY: {message}", path.display())]
    Ply { path: PathBuf, message: String },
    /// A file name whose extension names no mesh format the readers know.
    #[error("{}: {message}", path.display())]
    UnknownFormat { path: PathBuf, message: String },
    #[error("{}:{line}: offsets table: {message}", path.display())]
    OffsetsParse {
        path: PathBuf,
        line: usize,
        message: String,
    },
    #[error("{}: offsets table: {message}", path.display())]
    Offsets { path: PathBuf, message: String },
    /// Sections given directly (not from a file) that cannot make a hull.
    #[error("hull sections: {message}")]
    Sections { message: String },
    #[error(
        "hull parts {} and {} overlap: the point {at} of one lies {depth_m:.3} m inside the \
         other (parts may touch, not overlap: their volumes are added)",
        a.display(),
        b.display()
    )]
    PartsOverlap {
        a: PathBuf,
        b: PathBuf,
        at: Xyz,
        depth_m: f64,
    },
    #[error("{}: {defect}", path.display())]
    MeshInFile {
        path: PathBuf,
        defect: Box<MeshDefect>,
    },
    #[error(transparent)]
    Mesh(#[from] MeshDefect),
}

/// The first defect that makes a mesh unusable for hydrostatics (it must be
/// watertight, edge-manifold, consistently and outwardly oriented, positive volume).
#[derive(Debug, Clone, PartialEq, thiserror::Error, Serialize)]
pub enum MeshDefect {
    #[error("the mesh has no triangles")]
    Empty,
    #[error(
        "triangle {triangle} refers to vertex {index}, but there are only {vertices} vertices"
    )]
    IndexOutOfRange {
        triangle: usize,
        index: u32,
        vertices: usize,
    },
    #[error("vertex {vertex} has a non-finite coordinate {coords:?}")]
    NonFiniteVertex { vertex: usize, coords: [f64; 3] },
    #[error(
        "{count} degenerate triangle(s) (zero area or a repeated vertex); first is triangle \
         {triangle} with corners {a}, {b}, {c} (area {area_m2:.3e} m²)"
    )]
    DegenerateTriangles {
        count: usize,
        triangle: usize,
        a: Xyz,
        b: Xyz,
        c: Xyz,
        area_m2: f64,
    },
    #[error(
        "the mesh is not closed: {count} open edge(s) (used by one triangle only); for example \
         the edge {a} – {b} of triangle {triangle}"
    )]
    OpenEdges {
        count: usize,
        triangle: usize,
        a: Xyz,
        b: Xyz,
    },
    #[error(
        "{count} non-manifold edge(s) (shared by more than two triangles); for example the edge \
         {a} – {b}, used by {uses} triangles"
    )]
    NonManifoldEdges {
        count: usize,
        a: Xyz,
        b: Xyz,
        uses: usize,
    },
    #[error(
        "inconsistent orientation: {count} edge(s) traversed in the same direction by both of \
         their triangles; for example the edge {a} – {b} of triangles {triangles:?} (one of them \
         is flipped)"
    )]
    InconsistentOrientation {
        count: usize,
        a: Xyz,
        b: Xyz,
        triangles: [usize; 2],
    },
    #[error(
        "the normals point inward: the enclosed volume is negative ({volume_m3:.6e} m³); \
         reverse the vertex order of every triangle"
    )]
    InwardNormals { volume_m3: f64 },
    #[error("the enclosed volume is zero ({volume_m3:.3e} m³): the surface encloses nothing")]
    ZeroVolume { volume_m3: f64 },
    #[error("the size looks wrong: {message}")]
    WrongScale { message: String },
    #[error("the hull does not match the ship's particulars: {message}")]
    ExtentsMismatch { message: String },
}
