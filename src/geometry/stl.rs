//! STL reading (ASCII and binary, optionally gzip-compressed) and writing.
//!
//! Binary STL: 80-byte header, u32 triangle count n, then n records of 50 bytes (normal,
//! three vertices as little-endian f32, u16 attribute); the file size is exactly 84 + 50·n.
//! That size test, not the leading word "solid" (many binary exporters write it too), decides
//! the format. Facet normals in the file are ignored: orientation comes from the vertex order,
//! which [`super::validate`] checks. Bitwise-equal vertices are welded into shared indices.

use std::io::{Read, Write};
use std::path::Path;

use nalgebra::Point3;

use super::builder::MeshBuilder;
use super::error::GeometryError;
use super::mesh::Mesh;
use crate::snippet::quote_token;

/// Largest STL content read, in bytes (after decompression): 256 MiB, about a million
/// triangles in ASCII or five million in binary. A `.gz` that expands beyond it is refused
/// while it is being decompressed, so a small file cannot fill the memory.
pub(crate) const MAX_STL_BYTES: u64 = 256 << 20;
/// Most triangles read from one STL file.
pub(crate) const MAX_STL_TRIANGLES: usize = 5_000_000;

/// Reads an STL file (ASCII or binary; gunzipped first when the name ends in `.gz`).
pub fn read_stl(path: &Path) -> Result<Mesh, GeometryError> {
    let io = |source| GeometryError::Io {
        path: path.to_path_buf(),
        source,
    };
    let size = std::fs::metadata(path).map_err(io)?.len();
    if size > MAX_STL_BYTES {
        return Err(too_large(path, format!("the file is {size} bytes")));
    }
    // Bounded as well: a device or a growing file has no size to check beforehand.
    let raw = crate::read_limit::read_bytes(path, MAX_STL_BYTES).map_err(io)?;
    decode_stl(&raw, path)
}

/// Parses an STL file's bytes as read from disk: gunzipped first (within [`MAX_STL_BYTES`])
/// when `path_for_errors` ends in `.gz`; the path only labels messages otherwise.
pub fn decode_stl(raw: &[u8], path_for_errors: &Path) -> Result<Mesh, GeometryError> {
    let is_gz = path_for_errors
        .file_name()
        .and_then(|n| n.to_str())
        .is_some_and(|n| n.to_ascii_lowercase().ends_with(".gz"));
    if !is_gz {
        return parse_stl_bytes(raw, path_for_errors);
    }
    let bytes = gunzip_within(raw, MAX_STL_BYTES, path_for_errors)?;
    parse_stl_bytes(&bytes, path_for_errors)
}

/// Decompresses gzip members, refusing output beyond `limit` bytes as soon as it is reached.
pub(super) fn gunzip_within(raw: &[u8], limit: u64, path: &Path) -> Result<Vec<u8>, GeometryError> {
    let mut bytes = Vec::with_capacity((raw.len().saturating_mul(6)).min(limit as usize));
    flate2::read::MultiGzDecoder::new(raw)
        .take(limit + 1)
        .read_to_end(&mut bytes)
        .map_err(|source| GeometryError::Gzip {
            path: path.to_path_buf(),
            source,
        })?;
    if bytes.len() as u64 > limit {
        return Err(GeometryError::TooLarge {
            path: path.to_path_buf(),
            message: format!(
                "the {} compressed bytes decompress to more than the {} a mesh file may \
                 hold (MAX_STL_BYTES)",
                raw.len(),
                size_text(limit)
            ),
        });
    }
    Ok(bytes)
}

fn size_text(bytes: u64) -> String {
    if bytes >= 1 << 20 {
        format!("{} MiB", bytes >> 20)
    } else {
        format!("{bytes} bytes")
    }
}

fn too_large(path: &Path, what: String) -> GeometryError {
    GeometryError::TooLarge {
        path: path.to_path_buf(),
        message: format!(
            "{what}, more than the {} an STL may hold (MAX_STL_BYTES)",
            size_text(MAX_STL_BYTES)
        ),
    }
}

fn too_many_triangles(path: &Path, n: u64) -> GeometryError {
    GeometryError::TooLarge {
        path: path.to_path_buf(),
        message: format!(
            "{n} triangles, more than the {MAX_STL_TRIANGLES} an STL may hold \
             (MAX_STL_TRIANGLES)"
        ),
    }
}

/// Parses STL content already in memory; `path_for_errors` only labels messages.
pub fn parse_stl_bytes(bytes: &[u8], path_for_errors: &Path) -> Result<Mesh, GeometryError> {
    if bytes.len() as u64 > MAX_STL_BYTES {
        return Err(too_large(
            path_for_errors,
            format!("the content is {} bytes", bytes.len()),
        ));
    }
    if let Some(n) = binary_count(bytes) {
        if n > MAX_STL_TRIANGLES {
            return Err(too_many_triangles(path_for_errors, n as u64));
        }
        return parse_binary(bytes, n, path_for_errors);
    }
    let starts_solid = {
        let s = bytes.trim_ascii_start();
        s.len() >= 5 && s[..5].eq_ignore_ascii_case(b"solid")
    };
    // A binary file may start with "solid" too; only text (no NUL, valid UTF-8) is ASCII.
    if starts_solid && !bytes.contains(&0) && std::str::from_utf8(bytes).is_ok() {
        return parse_ascii(bytes, path_for_errors);
    }
    let message = if bytes.len() < 84 {
        format!(
            "file is {} bytes, shorter than the 84-byte binary header, and does not start with \
             \"solid\"",
            bytes.len()
        )
    } else {
        let n = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as u64;
        format!(
            "header says {n} triangles, so the file should be 84 + 50·{n} = {} bytes, but it is \
             {} bytes (truncated or not an STL file)",
            84 + 50 * n,
            bytes.len()
        )
    };
    Err(GeometryError::StlBinary {
        path: path_for_errors.to_path_buf(),
        message,
    })
}

/// The triangle count if the size is exactly that of a binary STL with the header's count.
fn binary_count(bytes: &[u8]) -> Option<usize> {
    if bytes.len() < 84 {
        return None;
    }
    let n = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as u64;
    (84 + 50 * n == bytes.len() as u64).then_some(n as usize)
}

fn parse_binary(bytes: &[u8], n: usize, path: &Path) -> Result<Mesh, GeometryError> {
    let mut b = MeshBuilder::with_capacity(n / 2 + 3, n);
    let f = |o: usize| f32::from_le_bytes([bytes[o], bytes[o + 1], bytes[o + 2], bytes[o + 3]]);
    for t in 0..n {
        let rec = 84 + 50 * t;
        let mut idx = [0u32; 3];
        for (k, slot) in idx.iter_mut().enumerate() {
            let o = rec + 12 + 12 * k;
            let (x, y, z) = (f(o), f(o + 4), f(o + 8));
            if !(x.is_finite() && y.is_finite() && z.is_finite()) {
                return Err(GeometryError::StlBinary {
                    path: path.to_path_buf(),
                    message: format!(
                        "facet {t} (0-based), vertex {}: non-finite coordinate ({x}, {y}, {z})",
                        k + 1
                    ),
                });
            }
            *slot = b.vertex(Point3::new(x as f64, y as f64, z as f64));
        }
        // Kept even if degenerate, so that validation can name it by its facet index.
        b.push_raw(idx);
    }
    Ok(b.finish())
}

fn parse_ascii(bytes: &[u8], path: &Path) -> Result<Mesh, GeometryError> {
    let err = |line: usize, message: String| GeometryError::StlParse {
        path: path.to_path_buf(),
        line,
        message,
    };
    let text = std::str::from_utf8(bytes).map_err(|e| {
        let line = 1 + bytes[..e.valid_up_to()]
            .iter()
            .filter(|&&c| c == b'\n')
            .count();
        err(line, "not valid text".into())
    })?;
    #[derive(PartialEq, Clone, Copy, Debug)]
    enum State {
        Outside,
        InSolid,
        InFacet,
        InLoop(usize),
        LoopDone,
    }
    let mut state = State::Outside;
    let mut b = MeshBuilder::with_capacity(bytes.len() / 500, bytes.len() / 250);
    let mut corners = [0u32; 3];
    let mut facet_line = 0;
    let mut last_line = 0;
    let mut triangles = 0usize;
    for (lineno, line) in text.lines().enumerate() {
        let lineno = lineno + 1;
        last_line = lineno;
        let mut words = line.split_ascii_whitespace();
        let Some(word) = words.next() else { continue };
        let expect = |what: &str| {
            err(
                lineno,
                format!("expected {what}, found {}", quote_token(word)),
            )
        };
        match (state, word) {
            (State::Outside, "solid") => state = State::InSolid,
            (State::Outside, _) => return Err(expect("\"solid\"")),
            (State::InSolid, "facet") => {
                if words.next() != Some("normal") {
                    return Err(expect("\"facet normal nx ny nz\""));
                }
                parse_xyz(&mut words).map_err(|m| err(lineno, format!("facet normal: {m}")))?;
                facet_line = lineno;
                state = State::InFacet;
            }
            (State::InSolid, "endsolid") => state = State::Outside,
            (State::InSolid, _) => return Err(expect("\"facet\" or \"endsolid\"")),
            (State::InFacet, "outer") => {
                if words.next() != Some("loop") {
                    return Err(expect("\"outer loop\""));
                }
                state = State::InLoop(0);
            }
            (State::InFacet, _) => return Err(expect("\"outer loop\"")),
            (State::InLoop(k), "vertex") => {
                if k == 3 {
                    return Err(err(
                        lineno,
                        format!("facet starting at line {facet_line} has more than 3 vertices"),
                    ));
                }
                let [x, y, z] =
                    parse_xyz(&mut words).map_err(|m| err(lineno, format!("vertex: {m}")))?;
                if !(x.is_finite() && y.is_finite() && z.is_finite()) {
                    return Err(err(lineno, format!("non-finite vertex ({x}, {y}, {z})")));
                }
                corners[k] = b.vertex(Point3::new(x, y, z));
                state = State::InLoop(k + 1);
            }
            (State::InLoop(3), "endloop") => state = State::LoopDone,
            (State::InLoop(k), "endloop") => {
                return Err(err(
                    lineno,
                    format!("facet starting at line {facet_line} has {k} vertices, not 3"),
                ))
            }
            (State::InLoop(_), _) => return Err(expect("\"vertex x y z\" or \"endloop\"")),
            (State::LoopDone, "endfacet") => {
                triangles += 1;
                if triangles > MAX_STL_TRIANGLES {
                    return Err(too_many_triangles(path, triangles as u64));
                }
                b.push_raw(corners);
                state = State::InSolid;
            }
            (State::LoopDone, _) => return Err(expect("\"endfacet\"")),
        }
    }
    match state {
        State::Outside | State::InSolid => Ok(b.finish()),
        _ => Err(err(
            last_line,
            format!("file ends inside the facet starting at line {facet_line}"),
        )),
    }
}

fn parse_xyz<'a>(words: &mut impl Iterator<Item = &'a str>) -> Result<[f64; 3], String> {
    let mut v = [0.0; 3];
    for (k, slot) in v.iter_mut().enumerate() {
        let w = words
            .next()
            .ok_or_else(|| format!("expected 3 numbers, found {k}"))?;
        *slot = w
            .parse::<f64>()
            .map_err(|_| format!("{} is not a number", quote_token(w)))?;
    }
    if let Some(extra) = words.next() {
        return Err(format!("unexpected {} after 3 numbers", quote_token(extra)));
    }
    Ok(v)
}

fn unit_normal(mesh: &Mesh, t: usize) -> [f64; 3] {
    let n = mesh.area_vector(t);
    let len = n.norm();
    if len > 0.0 {
        [n.x / len, n.y / len, n.z / len]
    } else {
        [0.0; 3]
    }
}

/// Writes `mesh` as ASCII STL; coordinates in shortest round-trip form, so reading the file
/// back gives bitwise the same vertices.
pub fn write_stl_ascii(mesh: &Mesh, name: &str, w: &mut impl Write) -> std::io::Result<()> {
    writeln!(w, "solid {name}")?;
    for (t, tri) in mesh.triangles.iter().enumerate() {
        let [nx, ny, nz] = unit_normal(mesh, t);
        writeln!(w, "  facet normal {nx:e} {ny:e} {nz:e}\n    outer loop")?;
        for &i in tri {
            let p = mesh.vertices[i as usize];
            writeln!(w, "      vertex {:?} {:?} {:?}", p.x, p.y, p.z)?;
        }
        writeln!(w, "    endloop\n  endfacet")?;
    }
    writeln!(w, "endsolid {name}")
}

/// Writes `mesh` as binary STL (coordinates rounded to f32); `header` is cut or padded to 80 bytes.
pub fn write_stl_binary(mesh: &Mesh, header: &str, w: &mut impl Write) -> std::io::Result<()> {
    let mut h = [b' '; 80];
    let hb = header.as_bytes();
    h[..hb.len().min(80)].copy_from_slice(&hb[..hb.len().min(80)]);
    w.write_all(&h)?;
    w.write_all(&(mesh.triangles.len() as u32).to_le_bytes())?;
    for (t, tri) in mesh.triangles.iter().enumerate() {
        let mut rec = Vec::with_capacity(50);
        for c in unit_normal(mesh, t) {
            rec.extend_from_slice(&(c as f32).to_le_bytes());
        }
        for &i in tri {
            for c in mesh.vertices[i as usize].coords.iter() {
                rec.extend_from_slice(&(*c as f32).to_le_bytes());
            }
        }
        rec.extend_from_slice(&[0, 0]);
        w.write_all(&rec)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::primitives::{box_mesh, wigley};
    use crate::geometry::validate::{validate, ValidationHints};

    fn p() -> &'static Path {
        Path::new("test.stl")
    }

    #[test]
    fn ascii_round_trip_is_exact() {
        let m = wigley(100.0, 10.0, 6.25, 10.0, 12, 6);
        let mut buf = Vec::new();
        write_stl_ascii(&m, "wigley", &mut buf).unwrap();
        let back = parse_stl_bytes(&buf, p()).unwrap();
        assert_eq!(back, m);
    }

    #[test]
    fn binary_round_trip_with_a_header_starting_with_solid() {
        // Coordinates exactly representable in f32, so the round trip is exact.
        let m = box_mesh(64.0, 16.0, 8.0, 8, 4, 2);
        let mut buf = Vec::new();
        write_stl_binary(&m, "solid box written by a binary exporter", &mut buf).unwrap();
        assert!(buf.starts_with(b"solid"));
        assert_eq!(buf.len(), 84 + 50 * m.triangles.len());
        let back = parse_stl_bytes(&buf, p()).unwrap();
        assert_eq!(back, m);
        let r = validate(&back, &ValidationHints::default()).unwrap();
        assert_eq!(r.volume_m3, 64.0 * 16.0 * 8.0);
    }

    #[test]
    fn hand_written_binary_tetrahedron() {
        let v = [
            [0.0f32, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
        ];
        let tris = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]];
        let mut buf = b"solid this is really binary".to_vec();
        buf.resize(80, 0);
        buf.extend_from_slice(&4u32.to_le_bytes());
        for t in tris {
            buf.extend_from_slice(&[0u8; 12]);
            for i in t {
                for c in v[i] {
                    buf.extend_from_slice(&c.to_le_bytes());
                }
            }
            buf.extend_from_slice(&[0, 0]);
        }
        let m = parse_stl_bytes(&buf, p()).unwrap();
        assert_eq!((m.vertices.len(), m.triangles.len()), (4, 4));
        assert!((m.signed_volume() - 1.0 / 6.0).abs() < 1e-15);
        // Truncated: named as a size mismatch.
        let e = parse_stl_bytes(&buf[..buf.len() - 3], p()).unwrap_err();
        let msg = e.to_string();
        assert!(
            msg.contains("84 + 50·4 = 284") && msg.contains("281 bytes"),
            "{msg}"
        );
    }

    #[test]
    fn ascii_errors_carry_line_numbers() {
        let good = "solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 1 0\n  endloop\n endfacet\nendsolid t\n";
        assert_eq!(
            parse_stl_bytes(good.as_bytes(), p())
                .unwrap()
                .triangles
                .len(),
            1
        );
        let cases = [
            (
                good.replace("vertex 1 0 0", "vertex 1 x 0"),
                5,
                "\"x\" is not a number",
            ),
            (good.replace("   vertex 0 1 0\n", ""), 6, "2 vertices"),
            (good.replace("endfacet", "endfacets"), 8, "endfacet"),
            (
                good.replace("vertex 0 0 0", "vertex 0 0"),
                4,
                "expected 3 numbers",
            ),
            (
                good.replace("vertex 0 0 0", "vertex 0 0 nan"),
                4,
                "non-finite",
            ),
            (
                good.replace(" endfacet\nendsolid t\n", ""),
                7,
                "file ends inside",
            ),
        ];
        for (text, line, what) in cases {
            match parse_stl_bytes(text.as_bytes(), p()) {
                Err(GeometryError::StlParse {
                    line: l, message, ..
                }) => {
                    assert_eq!(l, line, "{message}");
                    assert!(message.contains(what), "{message}");
                }
                other => panic!("expected a parse error, got {other:?}"),
            }
        }
        let e = parse_stl_bytes(b"hello", p()).unwrap_err();
        assert!(matches!(e, GeometryError::StlBinary { .. }), "{e}");
    }

    #[test]
    fn degenerate_facet_is_named_by_its_index() {
        let mut m = box_mesh(10.0, 4.0, 2.0, 2, 2, 2);
        let t = m.triangles[5];
        m.triangles[5] = [t[0], t[1], t[1]];
        let mut buf = Vec::new();
        write_stl_ascii(&m, "bad", &mut buf).unwrap();
        let back = parse_stl_bytes(&buf, p()).unwrap();
        assert_eq!(back.triangles.len(), m.triangles.len());
        match validate(&back, &ValidationHints::default()) {
            Err(crate::geometry::MeshDefect::DegenerateTriangles {
                count: 1,
                triangle: 5,
                ..
            }) => {}
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn gz_file_is_read_transparently() {
        let m = box_mesh(10.0, 4.0, 2.0, 2, 2, 2);
        let dir = std::env::temp_dir().join(format!("intact-stl-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("box.stl.gz");
        let mut enc = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::fast());
        write_stl_ascii(&m, "box", &mut enc).unwrap();
        std::fs::write(&path, enc.finish().unwrap()).unwrap();
        assert_eq!(read_stl(&path).unwrap(), m);
        let missing = read_stl(&dir.join("missing.stl")).unwrap_err();
        assert!(missing.to_string().contains("missing.stl"), "{missing}");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_gzip_bomb_is_stopped_at_the_limit() {
        let mut enc = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::best());
        enc.write_all(&vec![0u8; 1 << 20]).unwrap();
        let bomb = enc.finish().unwrap();
        assert!(bomb.len() < 4096, "{}", bomb.len());
        let e = gunzip_within(&bomb, 1000, p()).unwrap_err();
        assert!(matches!(e, GeometryError::TooLarge { .. }), "{e}");
        assert!(e.to_string().contains("more than the 1000 bytes"), "{e}");
        // within the limit it decompresses whole
        assert_eq!(gunzip_within(&bomb, 1 << 20, p()).unwrap().len(), 1 << 20);
    }

    /// Reference hulls from the shared data folder (`INTACT_SHARED_DATA`, else
    /// `../shared/data`; not part of the project): run with
    /// `cargo test --release --lib stl -- --ignored --nocapture`.
    #[test]
    #[ignore]
    fn shared_reference_hulls() {
        let shared = crate::geometry::shared_data_dir();
        for path in ["dtmb5415/dtmb5415.stl", "dtc/DTC-scaled.stl.gz"] {
            let path = shared.join(path);
            let path = path.as_path();
            if !path.exists() {
                eprintln!("skipping {}: not found", path.display());
                continue;
            }
            let t0 = std::time::Instant::now();
            let m = read_stl(path).unwrap();
            let read_s = t0.elapsed().as_secs_f64();
            let raw = std::fs::read(path).unwrap();
            let t2 = std::time::Instant::now();
            let mut text = Vec::new();
            if path.extension().is_some_and(|e| e == "gz") {
                flate2::read::MultiGzDecoder::new(raw.as_slice())
                    .read_to_end(&mut text)
                    .unwrap();
            } else {
                text = raw;
            }
            let gunzip_s = t2.elapsed().as_secs_f64();
            let t3 = std::time::Instant::now();
            assert_eq!(parse_stl_bytes(&text, path).unwrap(), m);
            let parse_s = t3.elapsed().as_secs_f64();
            eprintln!("gunzip {gunzip_s:.3} s, parse {parse_s:.3} s");
            let t1 = std::time::Instant::now();
            let report = crate::geometry::validate::inspect(&m, &ValidationHints::default());
            let check_s = t1.elapsed().as_secs_f64();
            eprintln!(
                "{}: read in {read_s:.3} s, checked in {check_s:.3} s\n{report}",
                path.display()
            );
            eprintln!(
                "validate: {:?}",
                validate(&m, &ValidationHints::default()).err()
            );
        }
    }

    fn ship_file(rel: &str) -> std::path::PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join(rel)
    }

    /// Regenerates the sample hulls: `cargo test --lib regenerate_sample_hull_files -- --ignored`.
    #[test]
    #[ignore]
    fn regenerate_sample_hull_files() {
        let boxm = box_mesh(100.0, 20.0, 10.0, 20, 4, 4);
        let mut f = std::io::BufWriter::new(
            std::fs::File::create(ship_file("ships/box-barge/box.stl")).unwrap(),
        );
        write_stl_ascii(&boxm, "box-barge 100 x 20 x 10 m", &mut f).unwrap();
        drop(f);
        let w = wigley(100.0, 10.0, 6.25, 10.0, 40, 10);
        let mut f = std::io::BufWriter::new(
            std::fs::File::create(ship_file("ships/wigley/wigley.stl")).unwrap(),
        );
        write_stl_binary(
            &w,
            "wigley L 100 B 10 T 6.25 D 10 m, nx 40 nz 10 (intact primitives::wigley)",
            &mut f,
        )
        .unwrap();
    }

    #[test]
    fn sample_ship_files_are_valid_with_known_volumes() {
        let hints = |l, b, d| ValidationHints {
            expected_length_m: Some(l),
            expected_breadth_m: Some(b),
            expected_depth_m: Some(d),
        };
        let m = read_stl(&ship_file("ships/box-barge/box.stl")).unwrap();
        let r = validate(&m, &hints(100.0, 20.0, 10.0)).unwrap();
        assert!((r.volume_m3 - 20_000.0).abs() < 1e-12 * 20_000.0);
        let m = read_stl(&ship_file("ships/wigley/wigley.stl")).unwrap();
        let r = validate(&m, &hints(100.0, 10.0, 10.0)).unwrap();
        let exact = 4.0 / 9.0 * 100.0 * 10.0 * 6.25 + 2.0 / 3.0 * 100.0 * 10.0 * 3.75;
        assert!(
            ((r.volume_m3 - exact) / exact).abs() < 2e-3,
            "{}",
            r.volume_m3
        );
    }
}
