//! Sections in several parts (see [`super::offsets`]): the main part runs keel to deck as a
//! one-part section does; every other part is either closed by the centreline (it starts and
//! ends on it, e.g. a bulb below a waterline gap) or a closed loop off the centreline (it
//! repeats its first point, e.g. a skeg, mirrored into a twin skeg). Parts of the same name at
//! consecutive stations are lofted into one closed body, capped where the part begins and
//! ends; the bodies share no vertex, so each is a closed shell and their volumes add. At every
//! station the parts must lie apart: no edge of one meets an edge of another, and none lies
//! inside another.

use nalgebra::Point3;

use super::builder::MeshBuilder;
use super::mesh::Mesh;
use super::offsets::{cap_end, zipper, BuildError, SectionPart, Station};
use super::validate::{validate, ValidationHints};

/// How a part other than the main one is closed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum PartKind {
    /// Starts and ends on the centreline; mirrored into one symmetric body.
    Centreline,
    /// A closed loop at y > 0; mirrored into a pair of bodies.
    Loop,
}

/// A part other than the main one, normalised: a centreline part from its lowest centreline
/// point to its highest; a loop counter-clockwise in (y, z) from its lowest point, not repeated.
#[derive(Debug, Clone)]
pub(super) struct PartSection {
    pub name: String,
    pub kind: PartKind,
    pub line: usize,
    pub pts: Vec<(f64, f64)>,
}

/// A station given in parts: its main part's points as given, and the other parts.
pub(super) struct SplitSection {
    pub main: Vec<(f64, f64)>,
    pub others: Vec<PartSection>,
}

/// One closed polygon of a section, with the part it belongs to.
struct Outline<'a> {
    name: &'a str,
    line: usize,
    pts: Vec<(f64, f64)>,
}

fn at_line(line: usize, message: String) -> BuildError {
    BuildError::AtLine(line, message)
}

/// Splits a station given in parts into its main part's points and the other parts. The main
/// part is the open part (not a loop) whose last point is highest; every other open part must
/// end on the centreline.
pub(super) fn split_parts(st: &Station) -> Result<SplitSection, BuildError> {
    let name = |p: &SectionPart| format!("part '{}' of station x = {:.3} m", p.name, st.x_m);
    let is_loop = |p: &SectionPart| p.points.len() > 1 && p.points.first() == p.points.last();
    let main = st
        .parts
        .iter()
        .enumerate()
        .filter(|(_, p)| !is_loop(p) && !p.points.is_empty())
        .max_by(|a, b| {
            let top = |p: &SectionPart| p.points.last().map_or(f64::NEG_INFINITY, |q| q.1);
            top(a.1).total_cmp(&top(b.1)).then(b.0.cmp(&a.0))
        })
        .map(|(i, _)| i)
        .ok_or_else(|| {
            at_line(
                st.line,
                format!(
                    "station x = {:.3} m has no part running from the keel to the deck (every \
                     part is a closed loop)",
                    st.x_m
                ),
            )
        })?;
    let mut others = Vec::new();
    for (i, p) in st.parts.iter().enumerate() {
        if i == main {
            continue;
        }
        if is_loop(p) {
            others.push(normalise_loop(p, &name(p))?);
            continue;
        }
        let mut pts = p.points.clone();
        pts.dedup();
        if pts.last().is_some_and(|q| q.0 != 0.0) {
            return Err(at_line(
                p.line,
                format!(
                    "{} is not closed: a loop repeats its first point as its last, and a part \
                     below the main part ('{}') ends on the centreline (y = 0)",
                    name(p),
                    st.parts[main].name
                ),
            ));
        }
        if pts[0].0 > 0.0 {
            pts.insert(0, (0.0, pts[0].1));
        }
        let n = pts.len();
        if n < 3 || pts[1..n - 1].iter().any(|q| q.0 <= 0.0) {
            return Err(at_line(
                p.line,
                format!(
                    "{}: between its ends on the centreline every point must have y > 0 (a part \
                     touching the centreline in between is two parts)",
                    name(p)
                ),
            ));
        }
        if let Some(k) = (1..n).find(|&k| pts[k].1 < pts[k - 1].1) {
            return Err(at_line(
                p.line,
                format!(
                    "{}: z = {} is below the previous point's z = {}: a part closed by the \
                     centreline runs from its bottom to its top",
                    name(p),
                    pts[k].1,
                    pts[k - 1].1
                ),
            ));
        }
        others.push(PartSection {
            name: p.name.clone(),
            kind: PartKind::Centreline,
            line: p.line,
            pts,
        });
    }
    Ok(SplitSection {
        main: st.parts[main].points.clone(),
        others,
    })
}

fn normalise_loop(p: &SectionPart, name: &str) -> Result<PartSection, BuildError> {
    let mut pts = p.points[..p.points.len() - 1].to_vec();
    pts.dedup();
    if pts.len() < 3 {
        return Err(at_line(
            p.line,
            format!("{name}: a loop needs at least 3 points"),
        ));
    }
    if pts.iter().any(|q| q.0 <= 0.0) {
        return Err(at_line(
            p.line,
            format!(
                "{name}: a closed loop must lie off the centreline (y > 0); a part on the \
                 centreline starts and ends there instead"
            ),
        ));
    }
    if let Some(at) = self_crossing(&pts) {
        return Err(at_line(
            p.line,
            format!(
                "{name}: the loop crosses itself near (y, z) = ({:.3}, {:.3}) m",
                at.0, at.1
            ),
        ));
    }
    if signed_area2(&pts) < 0.0 {
        pts.reverse();
    }
    if signed_area2(&pts) <= 0.0 {
        return Err(at_line(
            p.line,
            format!("{name}: the loop encloses no area"),
        ));
    }
    let start = (0..pts.len())
        .min_by(|&a, &b| {
            (pts[a].1, pts[a].0)
                .partial_cmp(&(pts[b].1, pts[b].0))
                .expect("finite")
        })
        .expect("non-empty");
    pts.rotate_left(start);
    Ok(PartSection {
        name: p.name.clone(),
        kind: PartKind::Loop,
        line: p.line,
        pts,
    })
}

/// Twice the signed area of a closed polygon (counter-clockwise positive).
fn signed_area2(p: &[(f64, f64)]) -> f64 {
    (0..p.len())
        .map(|i| {
            let (a, b) = (p[i], p[(i + 1) % p.len()]);
            a.0 * b.1 - b.0 * a.1
        })
        .sum()
}

fn orient(a: (f64, f64), b: (f64, f64), c: (f64, f64)) -> f64 {
    (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0)
}

/// Whether segments pq and rs meet (crossing or touching).
fn segments_meet(p: (f64, f64), q: (f64, f64), r: (f64, f64), s: (f64, f64)) -> bool {
    let (d1, d2) = (orient(r, s, p), orient(r, s, q));
    let (d3, d4) = (orient(p, q, r), orient(p, q, s));
    if d1 * d2 < 0.0 && d3 * d4 < 0.0 {
        return true;
    }
    let on = |a: (f64, f64), b: (f64, f64), c: (f64, f64), d: f64| {
        d == 0.0
            && c.0 >= a.0.min(b.0)
            && c.0 <= a.0.max(b.0)
            && c.1 >= a.1.min(b.1)
            && c.1 <= a.1.max(b.1)
    };
    on(r, s, p, d1) || on(r, s, q, d2) || on(p, q, r, d3) || on(p, q, s, d4)
}

/// A point near where a closed polygon crosses itself (non-adjacent edges meet).
fn self_crossing(p: &[(f64, f64)]) -> Option<(f64, f64)> {
    let n = p.len();
    for i in 0..n {
        for j in i + 2..n {
            if i == 0 && j == n - 1 {
                continue;
            }
            if segments_meet(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n]) {
                return Some(p[j]);
            }
        }
    }
    None
}

/// Whether `q` is strictly inside the closed polygon `p` (even–odd rule).
fn inside(p: &[(f64, f64)], q: (f64, f64)) -> bool {
    let mut c = false;
    for i in 0..p.len() {
        let (a, b) = (p[i], p[(i + 1) % p.len()]);
        if (a.1 > q.1) != (b.1 > q.1) && q.0 < a.0 + (q.1 - a.1) * (b.0 - a.0) / (b.1 - a.1) {
            c = !c;
        }
    }
    c
}

/// The closed polygons of a part in the full section: one for a centreline part (port, then
/// starboard back down), two for a loop.
fn full_polygons(kind: PartKind, pts: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
    let mirror = |v: &[(f64, f64)]| v.iter().rev().map(|&(y, z)| (-y, z)).collect::<Vec<_>>();
    match kind {
        PartKind::Centreline => {
            let mut full = pts.to_vec();
            full.extend(mirror(&pts[1..pts.len() - 1]));
            vec![full]
        }
        PartKind::Loop => vec![pts.to_vec(), mirror(pts)],
    }
}

/// Refuses parts of one station that meet or overlap; `main` is the completed main part
/// (port, centreline keel to deck centre), `None` for a zero-width end.
pub(super) fn check_apart(
    st: &Station,
    main: Option<&[(f64, f64)]>,
    parts: &[PartSection],
) -> Result<(), BuildError> {
    let main_name = st
        .parts
        .iter()
        .find(|p| parts.iter().all(|q| q.name != p.name))
        .map_or("main", |p| p.name.as_str());
    let mut polys: Vec<Outline> = Vec::new();
    if let Some(m) = main {
        for poly in full_polygons(PartKind::Centreline, m) {
            polys.push(Outline {
                name: main_name,
                line: st.line,
                pts: poly,
            });
        }
    }
    for p in parts {
        for poly in full_polygons(p.kind, &p.pts) {
            polys.push(Outline {
                name: &p.name,
                line: p.line,
                pts: poly,
            });
        }
    }
    for i in 0..polys.len() {
        for j in i + 1..polys.len() {
            let (a, b) = (&polys[i].pts, &polys[j].pts);
            let meet = (0..a.len()).find_map(|k| {
                let (p, q) = (a[k], a[(k + 1) % a.len()]);
                (0..b.len())
                    .find(|&l| segments_meet(p, q, b[l], b[(l + 1) % b.len()]))
                    .map(|l| b[l])
            });
            let (what, at) = match meet {
                Some(at) => ("meet (cross or touch)", at),
                None if inside(a, b[0]) => ("overlap (one lies inside the other)", b[0]),
                None if inside(b, a[0]) => ("overlap (one lies inside the other)", a[0]),
                None => continue,
            };
            let (na, nb) = (polys[i].name, polys[j].name);
            let names = if na == nb {
                format!("the two sides of part '{na}'")
            } else {
                format!("parts '{na}' and '{nb}'")
            };
            return Err(at_line(
                polys[j].line,
                format!(
                    "station x = {:.3} m: {names} {what} near (y, z) = ({:.3}, {:.3}) m; the \
                     parts of a section must lie apart",
                    st.x_m, at.0, at.1
                ),
            ));
        }
    }
    Ok(())
}

/// Lofts every run of a part over consecutive stations into closed, validated bodies.
pub(super) fn loft_parts(xs: &[f64], parts: &[Vec<PartSection>]) -> Result<Vec<Mesh>, BuildError> {
    let mut bodies = Vec::new();
    for (i, here) in parts.iter().enumerate() {
        for p in here {
            let continued_from_aft = i > 0 && parts[i - 1].iter().any(|q| q.name == p.name);
            if continued_from_aft {
                continue;
            }
            let mut run = vec![p];
            for next in &parts[i + 1..] {
                match next.iter().find(|q| q.name == p.name) {
                    Some(q) if q.kind == p.kind => run.push(q),
                    Some(q) => {
                        return Err(at_line(
                            q.line,
                            format!(
                                "part '{}' is a closed loop at one station and closed by the \
                                 centreline at the next: a part keeps its kind",
                                p.name
                            ),
                        ))
                    }
                    None => break,
                }
            }
            if run.len() < 2 {
                return Err(at_line(
                    p.line,
                    format!(
                        "part '{}' appears at station x = {:.3} m only: a part spans two \
                         consecutive stations at least",
                        p.name, xs[i]
                    ),
                ));
            }
            bodies.push(loft(&xs[i..i + run.len()], &run)?);
        }
    }
    Ok(bodies)
}

/// One closed body from a run of sections of one part.
fn loft(xs: &[f64], run: &[&PartSection]) -> Result<Mesh, BuildError> {
    let mut b = MeshBuilder::default();
    let kind = run[0].kind;
    let ids: Vec<Vec<u32>> = run
        .iter()
        .zip(xs)
        .map(|(p, &x)| {
            let mut v: Vec<u32> = p
                .pts
                .iter()
                .map(|&(y, z)| b.vertex(Point3::new(x, y, z)))
                .collect();
            if kind == PartKind::Loop {
                v.push(v[0]);
            }
            v
        })
        .collect();
    let chain = |p: &PartSection| {
        let mut c = p.pts.clone();
        if kind == PartKind::Loop {
            c.push(c[0]);
        }
        c
    };
    for w in 0..run.len() - 1 {
        zipper(
            &mut b,
            &chain(run[w]),
            &ids[w],
            &chain(run[w + 1]),
            &ids[w + 1],
        );
    }
    let last = run.len() - 1;
    let cap = |b: &mut MeshBuilder, loop_ids: &[u32], forward: bool| -> Result<(), BuildError> {
        if cap_end(b, loop_ids, forward) {
            Ok(())
        } else {
            Err(BuildError::Message(format!(
                "part '{}': an end section cannot be closed",
                run[0].name
            )))
        }
    };
    match kind {
        PartKind::Loop => {
            // Caps of the port loop before mirroring; the mirror flips their winding.
            for (end, forward) in [(0, false), (last, true)] {
                let n = ids[end].len() - 1;
                cap(&mut b, &ids[end][..n], forward)?;
            }
            b.mirror_port_to_starboard();
        }
        PartKind::Centreline => {
            let star = b.mirror_port_to_starboard();
            for (end, forward) in [(0, false), (last, true)] {
                let port = &ids[end];
                let mut loop_ids = port.clone();
                loop_ids.extend(
                    port[1..port.len() - 1]
                        .iter()
                        .rev()
                        .map(|&i| star[i as usize]),
                );
                cap(&mut b, &loop_ids, forward)?;
            }
        }
    }
    let mesh = b.finish();
    validate(&mesh, &ValidationHints::default()).map_err(BuildError::Mesh)?;
    Ok(mesh)
}

#[cfg(test)]
mod tests {
    use crate::geometry::error::GeometryError;
    use crate::geometry::offsets::{parse_offsets_str, OffsetsHull, OffsetsOptions};
    use crate::geometry::validate::{validate, ValidationHints};
    use nalgebra::Vector3;
    use std::path::Path;

    fn read(text: &str) -> Result<OffsetsHull, GeometryError> {
        let opts = OffsetsOptions {
            depth_m: 8.0,
            unit_scale: 1.0,
        };
        parse_offsets_str(text, &opts, Path::new("parts.csv"))
    }

    /// Volume and volume centroid (divergence theorem over the tetrahedra to the origin).
    fn volume_centroid(h: &OffsetsHull) -> (f64, Vector3<f64>) {
        let m = &h.mesh;
        let (mut v, mut c) = (0.0, Vector3::zeros());
        for t in 0..m.triangles.len() {
            let [a, b, d] = m.corners(t);
            let dv = a.coords.dot(&b.coords.cross(&d.coords)) / 6.0;
            v += dv;
            c += dv * (a.coords + b.coords + d.coords) / 4.0;
        }
        (v, c / v)
    }

    /// Rows of one part at each station x.
    fn rows(xs: &[f64], part: &str, pts: &[(f64, f64)]) -> Vec<(f64, String)> {
        xs.iter()
            .flat_map(|&x| {
                pts.iter()
                    .map(move |&(y, z)| (x, format!("{x},{y},{z},{part}")))
            })
            .collect()
    }

    /// The table: rows grouped by station (stable, so each part's rows stay in order).
    fn table(mut parts: Vec<Vec<(f64, String)>>) -> String {
        let mut all: Vec<(f64, String)> = parts.drain(..).flatten().collect();
        all.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut t = String::from("x,y,z,part\n");
        for (_, r) in all {
            t += &r;
            t.push('\n');
        }
        t
    }

    const HULL: [(f64, f64); 2] = [(5.0, 2.0), (5.0, 8.0)];
    /// Port half of a bulb below a 1 m gap: unit square plus a triangle, 1.25 m², centroid
    /// z = 0.5 m (symmetric about it).
    const BULB: [(f64, f64); 5] = [(0.0, 0.0), (1.0, 0.0), (1.5, 0.5), (1.0, 1.0), (0.0, 1.0)];
    /// A skeg 1 × 1.5 m off the centreline, given clockwise from its top inner corner.
    const SKEG: [(f64, f64); 5] = [(2.0, 1.5), (3.0, 1.5), (3.0, 0.0), (2.0, 0.0), (2.0, 1.5)];

    #[test]
    fn a_bulb_below_a_gap_gives_the_exact_area_and_centroid() {
        // Section: hull 10 × 6 (centroid z 5) + bulb 2 · 1.25 (centroid z 0.5) = 62.5 m²,
        // moment 300 + 1.25 = 301.25 m³; prismatic over 10 m.
        let xs = [0.0, 10.0];
        let h = read(&table(vec![
            rows(&xs, "bulb", &BULB),
            rows(&xs, "hull", &HULL),
        ]))
        .unwrap();
        validate(&h.mesh, &ValidationHints::default()).unwrap();
        let (v, c) = volume_centroid(&h);
        assert!((v - 625.0).abs() < 1e-9, "{v}");
        assert!((c.z - 301.25 / 62.5).abs() < 1e-12, "{c}");
        assert!((c.x - 5.0).abs() < 1e-12 && c.y.abs() < 1e-12, "{c}");
        assert!(h.warnings.is_empty(), "{:?}", h.warnings);
    }

    #[test]
    fn a_twin_skeg_over_part_of_the_length_gives_the_exact_volume_and_centroid() {
        // Hull 60 m² over 25 m; two skegs of 1.5 m² (centroid z 0.75) over x 0…10.
        let xs = [0.0, 10.0, 25.0];
        let h = read(&table(vec![
            rows(&xs, "hull", &HULL),
            rows(&xs[..2], "skeg", &SKEG),
        ]))
        .unwrap();
        validate(&h.mesh, &ValidationHints::default()).unwrap();
        let (v, c) = volume_centroid(&h);
        let (vh, vs) = (60.0 * 25.0, 3.0 * 10.0);
        assert!((v - (vh + vs)).abs() < 1e-9, "{v}");
        assert!(
            (c.z - (vh * 5.0 + vs * 0.75) / (vh + vs)).abs() < 1e-12,
            "{c}"
        );
        assert!(
            (c.x - (vh * 12.5 + vs * 5.0) / (vh + vs)).abs() < 1e-12,
            "{c}"
        );
        assert!(c.y.abs() < 1e-12, "{c}");
    }

    /// Line of the first row of `part` at x = 0 in `text`.
    fn first_line(text: &str, part: &str) -> usize {
        text.lines()
            .position(|l| l.starts_with("0,") && l.ends_with(&format!(",{part}")))
            .unwrap()
            + 1
    }

    #[test]
    fn bad_parts_are_refused_with_file_and_line() {
        let xs = [0.0, 10.0];
        let cases: Vec<(String, &str, &str)> = vec![
            // the bulb reaches through the hull's bottom
            (
                table(vec![
                    rows(
                        &xs,
                        "bulb",
                        &[(0.0, 0.0), (1.0, 0.0), (1.0, 3.0), (0.0, 3.0)],
                    ),
                    rows(&xs, "hull", &HULL),
                ]),
                "bulb",
                "parts 'hull' and 'bulb' meet",
            ),
            // a skeg wholly inside the hull
            (
                table(vec![
                    rows(&xs, "hull", &HULL),
                    rows(
                        &xs,
                        "skeg",
                        &[(2.0, 4.0), (3.0, 4.0), (3.0, 5.0), (2.0, 4.0)],
                    ),
                ]),
                "skeg",
                "overlap",
            ),
            // a loop not closed
            (
                table(vec![
                    rows(&xs, "hull", &HULL),
                    rows(&xs, "skeg", &SKEG[..4]),
                ]),
                "skeg",
                "is not closed",
            ),
            // a loop crossing itself
            (
                table(vec![
                    rows(&xs, "hull", &HULL),
                    rows(
                        &xs,
                        "skeg",
                        &[(2.0, 0.0), (3.0, 1.0), (3.0, 0.0), (2.0, 1.0), (2.0, 0.0)],
                    ),
                ]),
                "skeg",
                "crosses itself",
            ),
            // a skeg wide enough to cross the centreline into its mirror image
            (
                table(vec![
                    rows(&xs, "hull", &HULL),
                    rows(
                        &xs,
                        "skeg",
                        &[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 0.0)],
                    ),
                ]),
                "skeg",
                "off the centreline",
            ),
            // a part at one station only
            (
                table(vec![
                    rows(&xs, "hull", &HULL),
                    rows(&xs[..1], "skeg", &SKEG),
                ]),
                "skeg",
                "appears at station x = 0.000 m only",
            ),
        ];
        for (k, (text, part, what)) in cases.iter().enumerate() {
            match read(text) {
                Err(GeometryError::OffsetsParse {
                    line,
                    message,
                    path,
                    ..
                }) => {
                    assert_eq!(line, first_line(text, part), "case {k}: {message}");
                    assert!(message.contains(what), "case {k}: {message}");
                    assert_eq!(path, Path::new("parts.csv"));
                }
                other => panic!("case {k}: {other:?}"),
            }
        }
        // a part's rows split by another part's
        let split = "x,y,z,part\n0,5,2,hull\n0,0,0,bulb\n0,5,8,hull\n";
        match read(split) {
            Err(GeometryError::OffsetsParse { line, message, .. }) => {
                assert_eq!(line, 4, "{message}");
                assert!(message.contains("given again"), "{message}");
            }
            other => panic!("{other:?}"),
        }
    }
}
