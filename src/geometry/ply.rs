//! PLY reading (ASCII, binary little- and big-endian) and writing.
//!
//! The header declares elements and their properties; the hull is the `vertex` element's
//! `x`, `y`, `z` and the `face` element's `vertex_indices` (or `vertex_index`) list. Other
//! properties (normals, colours) and elements (edges, materials) are read past: they do not
//! change the surface. Faces of more than three corners are split by
//! [`super::polygon::push_face`]; bitwise-equal vertices are welded, as in the STL reader.
//! Errors name the header line, or the element and its number (and the line in ASCII).

use std::io::Write;
use std::path::Path;

use nalgebra::Point3;

use super::builder::MeshBuilder;
use super::error::GeometryError;
use super::mesh::Mesh;
use super::polygon::push_face;
use super::stl::{MAX_STL_BYTES, MAX_STL_TRIANGLES};
use crate::snippet::quote_token;

#[derive(Debug, Clone, Copy, PartialEq)]
enum Encoding {
    Ascii,
    LittleEndian,
    BigEndian,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Scalar {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    F32,
    F64,
}

impl Scalar {
    fn parse(word: &str) -> Option<Scalar> {
        Some(match word {
            "char" | "int8" => Scalar::I8,
            "uchar" | "uint8" => Scalar::U8,
            "short" | "int16" => Scalar::I16,
            "ushort" | "uint16" => Scalar::U16,
            "int" | "int32" => Scalar::I32,
            "uint" | "uint32" => Scalar::U32,
            "float" | "float32" => Scalar::F32,
            "double" | "float64" => Scalar::F64,
            _ => return None,
        })
    }
    fn name(self) -> &'static str {
        match self {
            Scalar::I8 => "char",
            Scalar::U8 => "uchar",
            Scalar::I16 => "short",
            Scalar::U16 => "ushort",
            Scalar::I32 => "int",
            Scalar::U32 => "uint",
            Scalar::F32 => "float",
            Scalar::F64 => "double",
        }
    }
    fn size(self) -> usize {
        match self {
            Scalar::I8 | Scalar::U8 => 1,
            Scalar::I16 | Scalar::U16 => 2,
            Scalar::I32 | Scalar::U32 | Scalar::F32 => 4,
            Scalar::F64 => 8,
        }
    }
    fn is_integer(self) -> bool {
        !matches!(self, Scalar::F32 | Scalar::F64)
    }
}

#[derive(Debug, Clone)]
enum Property {
    Scalar(Scalar, String),
    List(Scalar, Scalar, String),
}

impl Property {
    fn name(&self) -> &str {
        match self {
            Property::Scalar(_, n) | Property::List(_, _, n) => n,
        }
    }
    /// Fewest bytes one value takes in a binary file.
    fn min_size(&self) -> usize {
        match self {
            Property::Scalar(t, _) => t.size(),
            Property::List(c, _, _) => c.size(),
        }
    }
}

#[derive(Debug, Clone)]
struct Element {
    name: String,
    count: u64,
    properties: Vec<Property>,
    header_line: usize,
}

/// The data section read value by value, in either encoding.
struct Data<'a> {
    bytes: &'a [u8],
    pos: usize,
    encoding: Encoding,
    /// ASCII: line number of the byte at `pos` (1-based, counting the header).
    line: usize,
}

impl Data<'_> {
    fn where_(&self) -> String {
        if self.encoding == Encoding::Ascii {
            format!(" (line {})", self.line)
        } else {
            format!(" (byte {})", self.pos)
        }
    }

    fn next_token(&mut self) -> Option<&str> {
        while self.pos < self.bytes.len() && self.bytes[self.pos].is_ascii_whitespace() {
            if self.bytes[self.pos] == b'\n' {
                self.line += 1;
            }
            self.pos += 1;
        }
        let start = self.pos;
        while self.pos < self.bytes.len() && !self.bytes[self.pos].is_ascii_whitespace() {
            self.pos += 1;
        }
        (self.pos > start)
            .then(|| std::str::from_utf8(&self.bytes[start..self.pos]).unwrap_or("\u{fffd}"))
    }

    /// One value of type `t` as f64 (every PLY type is exact in f64).
    fn value(&mut self, t: Scalar) -> Result<f64, String> {
        if self.encoding == Encoding::Ascii {
            let Some(tok) = self.next_token() else {
                return Err("the file ends here".into());
            };
            let tok = tok.to_string();
            let bad = |what: &str| format!("{} is not {what}", quote_token(&tok));
            if t.is_integer() {
                let v: i64 = tok.parse().map_err(|_| bad("an integer"))?;
                let (lo, hi) = match t {
                    Scalar::I8 => (i8::MIN as i64, i8::MAX as i64),
                    Scalar::U8 => (0, u8::MAX as i64),
                    Scalar::I16 => (i16::MIN as i64, i16::MAX as i64),
                    Scalar::U16 => (0, u16::MAX as i64),
                    Scalar::I32 => (i32::MIN as i64, i32::MAX as i64),
                    _ => (0, u32::MAX as i64),
                };
                if v < lo || v > hi {
                    return Err(format!("{v} is out of range for its type ({})", t.name()));
                }
                Ok(v as f64)
            } else {
                tok.parse::<f64>().map_err(|_| bad("a number"))
            }
        } else {
            let n = t.size();
            if self.pos + n > self.bytes.len() {
                return Err(format!("the file ends at byte {}", self.bytes.len()));
            }
            let mut b = [0u8; 8];
            b[..n].copy_from_slice(&self.bytes[self.pos..self.pos + n]);
            if self.encoding == Encoding::BigEndian {
                b[..n].reverse();
            }
            self.pos += n;
            Ok(match t {
                Scalar::I8 => b[0] as i8 as f64,
                Scalar::U8 => b[0] as f64,
                Scalar::I16 => i16::from_le_bytes([b[0], b[1]]) as f64,
                Scalar::U16 => u16::from_le_bytes([b[0], b[1]]) as f64,
                Scalar::I32 => i32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
                Scalar::U32 => u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
                Scalar::F32 => f32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
                Scalar::F64 => f64::from_le_bytes(b),
            })
        }
    }
}

struct Header {
    encoding: Encoding,
    elements: Vec<Element>,
    /// Byte offset of the data section.
    data_start: usize,
    /// Lines in the header (the data's first line is the next one).
    lines: usize,
}

fn parse_header(bytes: &[u8]) -> Result<Header, String> {
    if !(bytes.starts_with(b"ply\n") || bytes.starts_with(b"ply\r\n")) {
        return Err("the file does not start with the line \"ply\"".into());
    }
    let mut encoding = None;
    let mut elements: Vec<Element> = Vec::new();
    let mut pos = 0;
    let mut lineno = 0;
    loop {
        let Some(len) = bytes[pos..].iter().position(|&c| c == b'\n') else {
            return Err(format!(
                "the header has no \"end_header\" line (the file ends at header line {})",
                lineno + 1
            ));
        };
        lineno += 1;
        let raw = &bytes[pos..pos + len];
        pos += len + 1;
        let line = std::str::from_utf8(raw)
            .map_err(|_| format!("header line {lineno} is not text"))?
            .trim_end_matches('\r');
        let err = |m: String| format!("header line {lineno}: {m}");
        let mut words = line.split_ascii_whitespace();
        let word = words.next().unwrap_or("");
        match word {
            "ply" if lineno == 1 => {}
            "comment" | "obj_info" | "" => {}
            "format" => {
                let enc = match words.next() {
                    Some("ascii") => Encoding::Ascii,
                    Some("binary_little_endian") => Encoding::LittleEndian,
                    Some("binary_big_endian") => Encoding::BigEndian,
                    other => {
                        return Err(err(format!(
                            "unknown format {} (ascii, binary_little_endian or binary_big_endian)",
                            quote_token(other.unwrap_or(""))
                        )))
                    }
                };
                if words.next() != Some("1.0") {
                    return Err(err("only PLY version 1.0 is known".into()));
                }
                encoding = Some(enc);
            }
            "element" => {
                let (Some(name), Some(count)) = (words.next(), words.next()) else {
                    return Err(err("expected \"element NAME COUNT\"".into()));
                };
                let count: u64 = count.parse().map_err(|_| {
                    err(format!(
                        "element count {} is not a whole number",
                        quote_token(count)
                    ))
                })?;
                elements.push(Element {
                    name: name.to_string(),
                    count,
                    properties: Vec::new(),
                    header_line: lineno,
                });
            }
            "property" => {
                let Some(el) = elements.last_mut() else {
                    return Err(err("a property before any element".into()));
                };
                let ty = |w: Option<&str>| {
                    let w = w.unwrap_or("");
                    Scalar::parse(w)
                        .ok_or_else(|| err(format!("unknown property type {}", quote_token(w))))
                };
                let first = words.next();
                let prop = if first == Some("list") {
                    let count = ty(words.next())?;
                    let item = ty(words.next())?;
                    if !count.is_integer() {
                        return Err(err("a list's count type must be an integer type".into()));
                    }
                    let name = words
                        .next()
                        .ok_or_else(|| err("the list has no name".into()))?;
                    Property::List(count, item, name.to_string())
                } else {
                    let t = ty(first)?;
                    let name = words
                        .next()
                        .ok_or_else(|| err("the property has no name".into()))?;
                    Property::Scalar(t, name.to_string())
                };
                if el.properties.iter().any(|p| p.name() == prop.name()) {
                    return Err(err(format!(
                        "property {} given twice in element {}",
                        quote_token(prop.name()),
                        quote_token(&el.name)
                    )));
                }
                el.properties.push(prop);
            }
            "end_header" => break,
            other => {
                return Err(err(format!(
                    "unknown header keyword {}",
                    quote_token(other)
                )))
            }
        }
    }
    let encoding = encoding.ok_or("the header has no \"format\" line")?;
    if let Some(e) = elements
        .iter()
        .find(|e| e.count > 0 && e.properties.is_empty())
    {
        return Err(format!(
            "header line {}: element {} has no properties",
            e.header_line,
            quote_token(&e.name)
        ));
    }
    Ok(Header {
        encoding,
        elements,
        data_start: pos,
        lines: lineno,
    })
}

/// Where the hull's data are among the elements, checked in the header.
struct Layout {
    vertex: usize,
    xyz: [usize; 3],
    face: usize,
    corners: usize,
}

fn layout(h: &Header) -> Result<Layout, String> {
    let find = |name: &str| {
        h.elements
            .iter()
            .position(|e| e.name == name)
            .ok_or_else(|| format!("the header declares no \"{name}\" element"))
    };
    let vertex = find("vertex")?;
    let face = find("face")?;
    let ve = &h.elements[vertex];
    let mut xyz = [0; 3];
    for (k, axis) in ["x", "y", "z"].iter().enumerate() {
        xyz[k] = match ve.properties.iter().position(|p| p.name() == *axis) {
            Some(i) if matches!(ve.properties[i], Property::Scalar(..)) => i,
            Some(_) => {
                return Err(format!(
                    "header line {}: vertex property {axis} is a list, not a number",
                    ve.header_line
                ))
            }
            None => {
                return Err(format!(
                    "header line {}: the vertex element has no property {axis}",
                    ve.header_line
                ))
            }
        };
    }
    let fe = &h.elements[face];
    let corners = fe
        .properties
        .iter()
        .position(|p| p.name() == "vertex_indices" || p.name() == "vertex_index")
        .ok_or_else(|| {
            format!(
                "header line {}: the face element has no vertex_indices list",
                fe.header_line
            )
        })?;
    match fe.properties[corners] {
        Property::List(_, item, _) if item.is_integer() => {}
        _ => {
            return Err(format!(
                "header line {}: the face's {} must be a list of integers",
                fe.header_line,
                fe.properties[corners].name()
            ))
        }
    }
    if fe.count > MAX_STL_TRIANGLES as u64 || ve.count > 3 * MAX_STL_TRIANGLES as u64 {
        return Err(format!(
            "{} vertices and {} faces, more than a mesh file may hold (MAX_STL_TRIANGLES = \
             {MAX_STL_TRIANGLES})",
            ve.count, fe.count
        ));
    }
    Ok(Layout {
        vertex,
        xyz,
        face,
        corners,
    })
}

/// Parses PLY content; `path` only labels messages.
pub fn parse_ply_bytes(bytes: &[u8], path: &Path) -> Result<Mesh, GeometryError> {
    let err = |message: String| GeometryError::Ply {
        path: path.to_path_buf(),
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
    let header = parse_header(bytes).map_err(err)?;
    let lay = layout(&header).map_err(err)?;
    let remaining = (bytes.len() - header.data_start) as u64;
    if header.encoding != Encoding::Ascii {
        let least: u64 = header
            .elements
            .iter()
            .map(|e| {
                e.count
                    .saturating_mul(e.properties.iter().map(|p| p.min_size() as u64).sum())
            })
            .fold(0u64, |a, b| a.saturating_add(b));
        if least > remaining {
            return Err(err(format!(
                "the header's elements need at least {least} bytes of data, but {remaining} \
                 follow it (truncated, or wrong counts)"
            )));
        }
    }
    let mut data = Data {
        bytes: &bytes[header.data_start..],
        pos: 0,
        encoding: header.encoding,
        line: header.lines + 1,
    };
    let nv = header.elements[lay.vertex].count as usize;
    let mut b = MeshBuilder::with_capacity(nv.min(bytes.len() / 8), 0);
    let mut welded: Vec<u32> = Vec::with_capacity(nv.min(bytes.len() / 8));
    // corners as written, resolved once every vertex is known
    let mut faces: Vec<(usize, Vec<i64>)> = Vec::new();
    let mut values = Vec::new();
    for (ei, el) in header.elements.iter().enumerate() {
        for n in 0..el.count {
            let at = |data: &Data, m: String| {
                err(format!("{} {n} (0-based){}: {m}", el.name, data.where_()))
            };
            values.clear();
            for (pi, prop) in el.properties.iter().enumerate() {
                match prop {
                    Property::Scalar(t, _) => {
                        let v = data.value(*t).map_err(|m| at(&data, m))?;
                        values.push(v);
                    }
                    Property::List(ct, it, name) => {
                        let c = data.value(*ct).map_err(|m| at(&data, m))?;
                        if c < 0.0 {
                            return Err(at(&data, format!("list {name} has {c} items")));
                        }
                        let mut items = Vec::new();
                        for _ in 0..c as u64 {
                            items.push(data.value(*it).map_err(|m| at(&data, m))?);
                        }
                        if ei == lay.face && pi == lay.corners {
                            faces.push((n as usize, items.iter().map(|&v| v as i64).collect()));
                        }
                        values.push(f64::NAN);
                    }
                }
            }
            if ei == lay.vertex {
                let [x, y, z] = lay.xyz.map(|k| values[k]);
                if !(x.is_finite() && y.is_finite() && z.is_finite()) {
                    return Err(at(&data, format!("non-finite vertex ({x}, {y}, {z})")));
                }
                welded.push(b.vertex(Point3::new(x, y, z)));
            }
        }
    }
    if data.encoding == Encoding::Ascii {
        if let Some(extra) = data.next_token().map(str::to_string) {
            return Err(err(format!(
                "{} after the last element (line {}): the header's counts are too small",
                quote_token(&extra),
                data.line
            )));
        }
    } else if data.pos < data.bytes.len() {
        return Err(err(format!(
            "{} bytes after the last element: the header's counts or types do not match the data",
            data.bytes.len() - data.pos
        )));
    }
    let mut corners = Vec::new();
    for (n, face) in faces {
        corners.clear();
        for &i in &face {
            if i < 0 || i as usize >= welded.len() {
                return Err(err(format!(
                    "face {n} (0-based): corner index {i}, but there are {} vertices",
                    welded.len()
                )));
            }
            corners.push(welded[i as usize]);
        }
        push_face(&mut b, &corners).map_err(|m| err(format!("face {n} (0-based): {m}")))?;
        if b.triangle_count() > MAX_STL_TRIANGLES {
            return Err(err(format!(
                "more than the {MAX_STL_TRIANGLES} triangles a mesh file may hold"
            )));
        }
    }
    Ok(b.finish())
}

fn header(mesh: &Mesh, format: &str, comment: &str) -> String {
    format!(
        "ply\nformat {format} 1.0\ncomment {comment}\nelement vertex {}\nproperty double x\n\
         property double y\nproperty double z\nelement face {}\n\
         property list uchar uint vertex_indices\nend_header\n",
        mesh.vertices.len(),
        mesh.triangles.len()
    )
}

/// Writes `mesh` as ASCII PLY (coordinates in shortest round-trip form).
pub fn write_ply_ascii(mesh: &Mesh, comment: &str, w: &mut impl Write) -> std::io::Result<()> {
    w.write_all(header(mesh, "ascii", comment).as_bytes())?;
    for p in &mesh.vertices {
        writeln!(w, "{:?} {:?} {:?}", p.x, p.y, p.z)?;
    }
    for t in &mesh.triangles {
        writeln!(w, "3 {} {} {}", t[0], t[1], t[2])?;
    }
    Ok(())
}

/// Writes `mesh` as binary PLY, double coordinates (exact), little- or big-endian.
pub fn write_ply_binary(
    mesh: &Mesh,
    comment: &str,
    little_endian: bool,
    w: &mut impl Write,
) -> std::io::Result<()> {
    let format = if little_endian {
        "binary_little_endian"
    } else {
        "binary_big_endian"
    };
    w.write_all(header(mesh, format, comment).as_bytes())?;
    let mut out = Vec::with_capacity(mesh.vertices.len() * 24 + mesh.triangles.len() * 13);
    for p in &mesh.vertices {
        for c in [p.x, p.y, p.z] {
            out.extend_from_slice(&if little_endian {
                c.to_le_bytes()
            } else {
                c.to_be_bytes()
            });
        }
    }
    for t in &mesh.triangles {
        out.push(3);
        for i in t {
            out.extend_from_slice(&if little_endian {
                i.to_le_bytes()
            } else {
                i.to_be_bytes()
            });
        }
    }
    w.write_all(&out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::primitives::wigley;

    fn p() -> &'static Path {
        Path::new("hull.ply")
    }

    #[test]
    fn every_encoding_round_trips_exactly() {
        let m = wigley(100.0, 10.0, 6.25, 10.0, 12, 6);
        let mut ascii = Vec::new();
        write_ply_ascii(&m, "wigley", &mut ascii).unwrap();
        assert_eq!(parse_ply_bytes(&ascii, p()).unwrap(), m);
        for le in [true, false] {
            let mut bin = Vec::new();
            write_ply_binary(&m, "wigley", le, &mut bin).unwrap();
            assert_eq!(parse_ply_bytes(&bin, p()).unwrap(), m);
        }
    }

    /// A unit cube of float vertices and int quads, with normals and an extra element.
    fn cube_float_le(extra_tail: &[u8]) -> Vec<u8> {
        let mut f =
            b"ply\r\nformat binary_little_endian 1.0\r\ncomment cube\r\nelement vertex 8\r\n\
property float x\r\nproperty float y\r\nproperty float z\r\nproperty uchar red\r\n\
element face 6\r\nproperty list uchar int vertex_index\r\nelement edge 1\r\n\
property int vertex1\r\nproperty int vertex2\r\nend_header\r\n"
                .to_vec();
        let v = [
            [0., 0., 0.],
            [1., 0., 0.],
            [1., 1., 0.],
            [0., 1., 0.],
            [0., 0., 1.],
            [1., 0., 1.],
            [1., 1., 1.],
            [0., 1., 1.],
        ];
        for p in v {
            for c in p {
                f.extend_from_slice(&(c as f32).to_le_bytes());
            }
            f.push(200);
        }
        let quads: [[i32; 4]; 6] = [
            [0, 3, 2, 1],
            [4, 5, 6, 7],
            [0, 1, 5, 4],
            [1, 2, 6, 5],
            [3, 7, 6, 2],
            [3, 0, 4, 7],
        ];
        for q in quads {
            f.push(4);
            for i in q {
                f.extend_from_slice(&i.to_le_bytes());
            }
        }
        f.extend_from_slice(&0i32.to_le_bytes());
        f.extend_from_slice(&1i32.to_le_bytes());
        f.extend_from_slice(extra_tail);
        f
    }

    #[test]
    fn float_quads_with_other_properties_and_elements_give_the_cube() {
        let m = parse_ply_bytes(&cube_float_le(b""), p()).unwrap();
        assert_eq!(m.triangles.len(), 12);
        assert_eq!(m.signed_volume(), 1.0);
        let e = parse_ply_bytes(&cube_float_le(b"xx"), p()).unwrap_err();
        assert!(
            e.to_string().contains("2 bytes after the last element"),
            "{e}"
        );
        let mut short = cube_float_le(b"");
        short.truncate(short.len() - 5);
        let e = parse_ply_bytes(&short, p()).unwrap_err();
        assert!(
            e.to_string()
                .contains("edge 0 (0-based) (byte 206): the file ends at byte 209"),
            "{e}"
        );
        // fewer bytes than 8 vertices of 13, 6 face counts and an edge of 8 need
        short.truncate(short.len() - 100);
        let e = parse_ply_bytes(&short, p()).unwrap_err();
        assert!(
            e.to_string()
                .contains("need at least 118 bytes of data, but 109"),
            "{e}"
        );
    }

    #[test]
    fn defects_are_named_by_header_line_or_element() {
        let head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n\
                    property float z\nelement face 1\nproperty list uchar int vertex_indices\n\
                    end_header\n";
        let verts = "0 0 0\n1 0 0\n0 1 0\n";
        for (text, what) in [
            ("solid x\n".to_string(), "does not start with the line \"ply\""),
            ("ply\nformat ascii 1.0\n".to_string(), "no \"end_header\""),
            ("ply\nformat utf8 1.0\nend_header\n".to_string(), "header line 2: unknown format"),
            ("ply\nformat ascii 1.0\nelement vertex many\nend_header\n".to_string(), "header line 3: element count \"many\""),
            ("ply\nformat ascii 1.0\nproperty float x\nend_header\n".to_string(), "header line 3: a property before"),
            ("ply\nformat ascii 1.0\nelement vertex 0\nproperty real x\nend_header\n".to_string(), "unknown property type \"real\""),
            ("ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nelement face 0\nend_header\n".to_string(), "no property y"),
            ("ply\nformat ascii 1.0\nelement vertex 0\nend_header\n".to_string(), "no \"face\" element"),
            (head.replace("vertex_indices", "corners"), "no vertex_indices"),
            (format!("{head}{verts}3 0 1 3\n"), "face 0 (0-based): corner index 3, but there are 3 vertices"),
            (format!("{head}{verts}3 0 1 -1\n"), "corner index -1"),
            (format!("{head}0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n"), "vertex 1 (0-based) (line 11): \"zero\" is not a number"),
            (format!("{head}{verts}3 0 1\n"), "face 0 (0-based) (line 14): the file ends here"),
            (format!("{head}{verts}3 0 1 2\n3 0 1 2\n"), "\"3\" after the last element (line 14)"),
            ("ply\nformat ascii 1.0\nelement vertex 9\nend_header\n".to_string(), "header line 3: element \"vertex\" has no properties"),
            (format!("{head}{verts}2 0 1\n"), "at least 3 corners"),
            (format!("{head}{verts}3 0 1 2.5\n"), "\"2.5\" is not an integer"),
            (format!("{head}{verts}300 0 1 2\n"), "300 is out of range"),
            (format!("{head}0 0 inf\n1 0 0\n0 1 0\n3 0 1 2\n"), "non-finite vertex"),
        ] {
            let e = parse_ply_bytes(text.as_bytes(), p()).unwrap_err();
            let s = e.to_string();
            assert!(s.starts_with("hull.ply: PLY: "), "{s}");
            assert!(s.contains(what), "{s}\nlacks: {what}");
        }
    }
}
