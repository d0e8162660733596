//! Wavefront OBJ reading (geometry only) and writing.
//!
//! Read: `v x y z` (an optional weight `w` must be 1; three colour values after it are
//! accepted), `f` with corners `i`, `i/t`, `i/t/n` or `i//n` (1-based, negative counts back
//! from the last vertex so far), faces of more than three corners split by
//! [`super::polygon::push_face`]. Texture coordinates, normals, groups, objects, smoothing
//! and materials do not change the surface and are passed over; every other statement
//! (free-form curves, lines, points, line continuations) is refused with its line, since
//! leaving it out would change the hull without saying so. All objects in the file make
//! one mesh; bitwise-equal vertices are welded, as in the STL reader.

use std::io::Write;
use std::path::Path;

use nalgebra::Point3;

use super::builder::MeshBuilder;
use super::error::GeometryError;
use super::mesh::Mesh;
use super::polygon::push_face;
use super::stl::{MAX_STL_BYTES, MAX_STL_TRIANGLES};
use crate::snippet::quote_token;

/// Statements that carry no geometry of the closed surface.
const PASSED_OVER: &[&str] = &[
    "vt",
    "vn",
    "g",
    "o",
    "s",
    "usemtl",
    "mtllib",
    "usemap",
    "maplib",
    "lod",
    "shadow_obj",
    "trace_obj",
    "bevel",
    "c_interp",
    "d_interp",
];

/// Parses OBJ content; `path` only labels messages.
pub fn parse_obj_bytes(bytes: &[u8], path: &Path) -> Result<Mesh, GeometryError> {
    let err = |line: usize, message: String| GeometryError::ObjParse {
        path: path.to_path_buf(),
        line,
        message,
    };
    if bytes.len() as u64 > MAX_STL_BYTES {
        return Err(GeometryError::TooLarge {
            path: path.to_path_buf(),
            message: format!(
                "the content is {} bytes, more than the {} MiB a mesh file may hold",
                bytes.len(),
                MAX_STL_BYTES >> 20
            ),
        });
    }
    let text = std::str::from_utf8(bytes).map_err(|e| {
        let line = 1 + bytes[..e.valid_up_to()]
            .iter()
            .filter(|&&c| c == b'\n')
            .count();
        err(line, "not valid text (a binary file?)".into())
    })?;
    let mut b = MeshBuilder::with_capacity(bytes.len() / 80, bytes.len() / 40);
    // OBJ vertex number (0-based) → welded builder index
    let mut welded: Vec<u32> = Vec::new();
    let mut corners: Vec<u32> = Vec::new();
    for (lineno, line) in text.lines().enumerate() {
        let lineno = lineno + 1;
        let line = line.split('#').next().unwrap_or("");
        if line.trim_end().ends_with('\\') {
            return Err(err(
                lineno,
                "line continuations (\\) are not supported".into(),
            ));
        }
        let mut words = line.split_ascii_whitespace();
        let Some(word) = words.next() else { continue };
        match word {
            "v" => {
                let vals = words
                    .map(|w| {
                        w.parse::<f64>()
                            .map_err(|_| format!("{} is not a number", quote_token(w)))
                    })
                    .collect::<Result<Vec<f64>, String>>()
                    .map_err(|m| err(lineno, format!("vertex: {m}")))?;
                if !matches!(vals.len(), 3 | 4 | 6 | 7) {
                    return Err(err(
                        lineno,
                        format!(
                            "vertex: expected x y z (with an optional weight or colour), found {} \
                             numbers",
                            vals.len()
                        ),
                    ));
                }
                if vals.len() == 4 && vals[3] != 1.0 {
                    return Err(err(
                        lineno,
                        format!(
                            "vertex: weight {} (rational vertices are not supported; w must be 1)",
                            vals[3]
                        ),
                    ));
                }
                let (x, y, z) = (vals[0], vals[1], vals[2]);
                if !(x.is_finite() && y.is_finite() && z.is_finite()) {
                    return Err(err(lineno, format!("non-finite vertex ({x}, {y}, {z})")));
                }
                welded.push(b.vertex(Point3::new(x, y, z)));
            }
            "f" => {
                corners.clear();
                for w in words {
                    let i = corner_index(w, welded.len())
                        .map_err(|m| err(lineno, format!("face: {m}")))?;
                    corners.push(welded[i]);
                }
                push_face(&mut b, &corners).map_err(|m| err(lineno, m))?;
                if b.triangle_count() > MAX_STL_TRIANGLES {
                    return Err(GeometryError::TooLarge {
                        path: path.to_path_buf(),
                        message: format!(
                            "more than the {MAX_STL_TRIANGLES} triangles a mesh file may hold \
                             (MAX_STL_TRIANGLES), at line {lineno}"
                        ),
                    });
                }
            }
            w if PASSED_OVER.contains(&w) => {}
            other => {
                return Err(err(
                    lineno,
                    format!(
                        "{} is not supported (only polygonal faces make a hull: v and f)",
                        quote_token(other)
                    ),
                ))
            }
        }
    }
    Ok(b.finish())
}

/// The 0-based vertex number of one face corner `i[/t[/n]]`, checked against the `n`
/// vertices defined so far.
fn corner_index(word: &str, n: usize) -> Result<usize, String> {
    let first = word.split('/').next().unwrap_or("");
    let i: i64 = first
        .parse()
        .map_err(|_| format!("{} is not a vertex index", quote_token(word)))?;
    let resolved = if i > 0 {
        i - 1
    } else if i < 0 {
        n as i64 + i
    } else {
        return Err("vertex index 0 (OBJ indices start at 1)".into());
    };
    if resolved < 0 || resolved >= n as i64 {
        return Err(format!(
            "vertex index {i} refers to no vertex: {n} are defined before this line"
        ));
    }
    Ok(resolved as usize)
}

/// Writes `mesh` as OBJ: coordinates in shortest round-trip form (read back bitwise equal).
pub fn write_obj(mesh: &Mesh, comment: &str, w: &mut impl Write) -> std::io::Result<()> {
    writeln!(w, "# {comment}")?;
    for p in &mesh.vertices {
        writeln!(w, "v {:?} {:?} {:?}", p.x, p.y, p.z)?;
    }
    for t in &mesh.triangles {
        writeln!(w, "f {} {} {}", t[0] + 1, t[1] + 1, t[2] + 1)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::primitives::{box_mesh, wigley};

    fn p() -> &'static Path {
        Path::new("hull.obj")
    }

    #[test]
    fn round_trip_is_exact() {
        let m = wigley(100.0, 10.0, 6.25, 10.0, 12, 6);
        let mut buf = Vec::new();
        write_obj(&m, "wigley", &mut buf).unwrap();
        assert_eq!(parse_obj_bytes(&buf, p()).unwrap(), m);
    }

    #[test]
    fn quads_negative_indices_and_slashes_give_the_box() {
        // unit cube from quads, corners written in every accepted form
        let text = "# cube\no cube\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\n\
                    v 1 1 1\nv 0 1 1\nvt 0 0\nvn 0 0 1\ns off\n\
                    f 1 4 3 2\nf 5/1 6/1 7/1 8/1\nf 1//1 2//1 6//1 5//1\n\
                    f 2/1/1 3/1/1 7/1/1 6/1/1\nf -5 -1 -2 -6\nf 4 1 5 8\n";
        let m = parse_obj_bytes(text.as_bytes(), p()).unwrap();
        assert_eq!(m.triangles.len(), 12);
        assert_eq!(m.signed_volume(), 1.0);
        let r = crate::geometry::validate(&m, &Default::default()).unwrap();
        assert_eq!(r.volume_m3, 1.0);
        let b = box_mesh(2.0, 2.0, 2.0, 1, 1, 1);
        let mut buf = Vec::new();
        write_obj(&b, "box", &mut buf).unwrap();
        assert_eq!(parse_obj_bytes(&buf, p()).unwrap().signed_volume(), 8.0);
    }

    #[test]
    fn defects_are_named_by_line() {
        let v = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
        for (text, line, what) in [
            ("v 0 0\n".to_string(), 1, "found 2 numbers"),
            ("v 0 zero 0\n".to_string(), 1, "\"zero\" is not a number"),
            ("v 0 0 0 2\n".to_string(), 1, "weight 2"),
            ("v 0 0 nan\n".to_string(), 1, "non-finite"),
            (
                format!("{v}f 1 2 4\n"),
                4,
                "vertex index 4 refers to no vertex: 3",
            ),
            (format!("{v}f 1 2 0\n"), 4, "index 0"),
            (format!("{v}f 1 2 -4\n"), 4, "vertex index -4"),
            (format!("{v}f 1 2\n"), 4, "at least 3 corners"),
            (format!("{v}f 1 a 3\n"), 4, "\"a\" is not a vertex index"),
            (format!("{v}l 1 2\n"), 4, "\"l\" is not supported"),
            (format!("{v}curv 0 1 1 2\n"), 4, "\"curv\""),
            (format!("{v}f 1 2 \\\n3\n"), 4, "continuation"),
        ] {
            match parse_obj_bytes(text.as_bytes(), p()) {
                Err(GeometryError::ObjParse {
                    line: l, message, ..
                }) => {
                    assert_eq!(l, line, "{message}");
                    assert!(message.contains(what), "{message} lacks {what}");
                }
                other => panic!("{text}: expected a parse error, got {other:?}"),
            }
        }
        let e = parse_obj_bytes(b"v 0 0 0\n\xff\xfe\n", p()).unwrap_err();
        assert!(e.to_string().contains("hull.obj:2"), "{e}");
    }
}
