//! Parsing of the offsets file format (see [`super::offsets`]): header `x,y,z` (or
//! `x,y,z,deck`), one point per row, stations grouped by equal consecutive x in increasing x,
//! points keel to deck. The `deck` column gives a station's deck height at the centreline, on
//! one or more of its rows (the same value) and empty on the others; every station needs it.
//! A last column `part` (`x,y,z,part` or `x,y,z,deck,part`) names the part of the section each
//! row belongs to (see [`super::offsets`]): a part's rows are consecutive within its station.

use std::path::Path;

use super::error::GeometryError;
use super::offsets::{SectionPart, Station};
use crate::snippet::quote_token;

/// Parses the `x,y,z` table into stations (values scaled to metres).
pub(crate) fn parse_offsets(
    text: &str,
    scale: f64,
    path: &Path,
) -> Result<Vec<Station>, GeometryError> {
    let err = |line: usize, message: String| GeometryError::OffsetsParse {
        path: path.to_path_buf(),
        line,
        message,
    };
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim_start_matches('\u{feff}').trim()))
        .filter(|(_, l)| !l.is_empty());
    let Some((hline, header)) = lines.next() else {
        return Err(err(
            1,
            "the file is empty; expected the header \"x,y,z\"".into(),
        ));
    };
    let cols: Vec<&str> = header.split(',').map(str::trim).collect();
    let with_parts = cols.last() == Some(&"part");
    let base_cols = &cols[..cols.len() - usize::from(with_parts)];
    let with_deck = base_cols == ["x", "y", "z", "deck"];
    if base_cols != ["x", "y", "z"] && !with_deck {
        // Not yet known to be an offsets table: its content is not quoted (see `snippet`).
        return Err(err(
            hline,
            format!(
                "the first line is not the header \"x,y,z\" or \"x,y,z,deck\" (optionally with a \
                 last column \"part\"; it has {} comma-separated field(s)): not an offsets table",
                cols.len()
            ),
        ));
    }
    let mut stations: Vec<Station> = Vec::new();
    let mut last_x_raw = f64::NAN;
    let mut last_z_raw = f64::NAN;
    let ncols = cols.len();
    // the first line of the station being read, for a station without its deck height
    let mut station_line = hline;
    let no_deck = |line: usize, st: &Station| {
        err(
            line,
            format!(
                "station x = {} has no deck height: give it in the deck column of one of its \
                 rows",
                st.x_m / scale
            ),
        )
    };
    for (lineno, line) in lines {
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        if fields.len() != ncols {
            return Err(err(
                lineno,
                format!(
                    "expected {ncols} columns {}, found {}",
                    cols.join(","),
                    fields.len()
                ),
            ));
        }
        let mut v = [0.0; 3];
        for (k, (slot, name)) in v.iter_mut().zip(["x", "y", "z"]).enumerate() {
            *slot = fields[k]
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| {
                    err(
                        lineno,
                        format!("{name} = {} is not a number", quote_token(fields[k])),
                    )
                })?;
        }
        let [x, y, z] = v;
        if y < 0.0 {
            return Err(err(
                lineno,
                format!("half-breadth y = {y} is negative (give the port side, y ≥ 0)"),
            ));
        }
        if x == last_x_raw {
            if z < last_z_raw && !with_parts {
                return Err(err(
                    lineno,
                    format!(
                        "z = {z} is below the previous point's z = {last_z_raw} of station \
                         x = {x}: points must run from keel to deck"
                    ),
                ));
            }
        } else {
            if x < last_x_raw {
                return Err(err(
                    lineno,
                    format!(
                        "station x = {x} comes after station x = {last_x_raw}: stations must be \
                         in increasing x (aft to forward), each station's rows together"
                    ),
                ));
            }
            if let Some(st) = stations
                .last()
                .filter(|st| with_deck && st.deck_centre_z_m.is_none())
            {
                return Err(no_deck(station_line, st));
            }
            stations.push(Station {
                x_m: x * scale,
                line: lineno,
                ..Station::default()
            });
            station_line = lineno;
        }
        last_x_raw = x;
        last_z_raw = z;
        let st = stations.last_mut().expect("a station was pushed");
        if with_parts {
            let name = fields[ncols - 1];
            if name.is_empty() {
                return Err(err(lineno, "the part name is empty".into()));
            }
            if st.parts.last().is_none_or(|p| p.name != name) {
                if st.parts.iter().any(|p| p.name == name) {
                    return Err(err(
                        lineno,
                        format!(
                            "part {} of station x = {x} is given again after another part: \
                             keep each part's rows together",
                            quote_token(name)
                        ),
                    ));
                }
                st.parts.push(SectionPart {
                    name: name.to_string(),
                    points: Vec::new(),
                    line: lineno,
                });
            }
            let part = st.parts.last_mut().expect("a part was pushed");
            part.points.push((y * scale, z * scale));
        } else {
            st.points.push((y * scale, z * scale));
        }
        if let Some(field) = fields.get(3).filter(|f| with_deck && !f.is_empty()) {
            let deck = field
                .parse::<f64>()
                .ok()
                .filter(|d| d.is_finite())
                .ok_or_else(|| {
                    err(
                        lineno,
                        format!("deck = {} is not a number", quote_token(field)),
                    )
                })?;
            match st.deck_centre_z_m {
                Some(d) if d != deck * scale => {
                    return Err(err(
                        lineno,
                        format!(
                            "deck = {deck} differs from the deck height {} given above for \
                             station x = {x}",
                            d / scale
                        ),
                    ))
                }
                _ => st.deck_centre_z_m = Some(deck * scale),
            }
        }
    }
    if stations.is_empty() {
        return Err(err(hline, "no points after the header".into()));
    }
    if let Some(st) = stations
        .last()
        .filter(|st| with_deck && st.deck_centre_z_m.is_none())
    {
        return Err(no_deck(station_line, st));
    }
    Ok(stations)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::offsets::{read_offsets, OffsetsOptions};

    fn opts(depth_m: f64) -> OffsetsOptions {
        OffsetsOptions {
            depth_m,
            unit_scale: 1.0,
        }
    }

    fn write_tmp(name: &str, text: &str) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("intact-offsets-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p
    }

    #[test]
    fn parse_errors_name_file_and_line() {
        let cases = [
            ("x,y\n0,1,0\n", 1, "header"),
            ("x,y,z\n0,1,0\n0,1\n", 3, "3 columns"),
            ("x,y,z\n0,1,0\n0,-1,1\n", 3, "negative"),
            ("x,y,z\n0,1,0\n0,abc,1\n", 3, "not a number"),
            ("x,y,z\n0,1,1\n0,1,0\n", 3, "keel to deck"),
            ("x,y,z\n5,1,0\n5,1,1\n\n2,1,0\n", 5, "increasing x"),
            ("x,y,z\n", 1, "no points"),
            ("name = \"secret\"\n", 1, "not the header"),
        ];
        for (k, (text, line, what)) in cases.iter().enumerate() {
            let p = write_tmp(&format!("bad{k}.csv"), text);
            match read_offsets(&p, &opts(2.0)) {
                Err(GeometryError::OffsetsParse {
                    line: l,
                    message,
                    path,
                }) => {
                    assert_eq!((l, path), (*line, p.clone()), "{message}");
                    assert!(message.contains(what), "{message}");
                    assert!(!message.contains("secret"), "{message}");
                }
                other => panic!("case {k}: {other:?}"),
            }
        }
    }

    #[test]
    fn millimetre_file_is_scaled() {
        let text = "x,y,z\n0,1000,0\n0,1000,2000\n5000,1000,0\n5000,1000,2000\n";
        let p = write_tmp("mm.csv", text);
        let hull = read_offsets(
            &p,
            &OffsetsOptions {
                depth_m: 2.0,
                unit_scale: 0.001,
            },
        )
        .unwrap();
        assert!((hull.mesh.signed_volume() - 5.0 * 2.0 * 2.0).abs() < 1e-12);
        assert_eq!(hull.stations[1].x_m, 5.0);
    }

    /// Rectangular sections of half-breadth 5 m, each with its deck at side at `zs[i]` and its
    /// deck `camber` m higher at the centreline, at x = 0, 10, 20, 30.
    fn decked(zs: [f64; 4], camber: f64) -> String {
        let mut t = String::from("x,y,z,deck\n");
        for (i, z) in zs.iter().enumerate() {
            let x = 10.0 * i as f64;
            t += &format!("{x},5,0,\n{x},5,{},{}\n{x},5,{z},\n", z / 2.0, z + camber);
        }
        t
    }

    #[test]
    fn a_deck_column_gives_sheer_and_camber_exactly() {
        // sheer: the deck at side rises 8 → 9 → 9 → 11 m; the volume is the sum of prisms
        // 10 · 10 · (z_a + z_b)/2, and the roof adds 10 · (10 · c / 2) per bay
        let zs = [8.0, 9.0, 9.0, 11.0];
        for camber in [0.0, 0.25] {
            let p = write_tmp(&format!("deck-{camber}.csv"), &decked(zs, camber));
            let hull = read_offsets(&p, &opts(8.0)).unwrap();
            let sides: f64 = zs.windows(2).map(|w| 100.0 * 0.5 * (w[0] + w[1])).sum();
            let roof = 3.0 * 10.0 * (10.0 * camber / 2.0);
            let v = hull.mesh.signed_volume();
            assert!((v - (sides + roof)).abs() < 1e-9, "{camber}: {v}");
            assert!(hull.warnings.is_empty(), "{:?}", hull.warnings);
            let tops: Vec<f64> = hull.deck_edge.iter().map(|p| p.z).collect();
            assert_eq!(tops, zs);
            assert!(hull.deck_edge.iter().all(|p| p.y == 5.0));
            let b = hull.mesh.bounds().unwrap();
            assert_eq!(b.max.z, 11.0 + camber);
        }
    }

    #[test]
    fn a_deck_column_missing_conflicting_or_below_the_side_is_refused() {
        let good = decked([8.0, 9.0, 9.0, 11.0], 0.0);
        let cases = [
            // station x = 10 without any deck value (its rows are lines 5–7)
            (
                good.replacen("10,5,4.5,9", "10,5,4.5,", 1),
                5,
                "station x = 10 has no deck",
            ),
            // the last station without one
            (
                good.replacen("30,5,5.5,11", "30,5,5.5,", 1),
                11,
                "station x = 30 has no deck",
            ),
            (
                good.replacen("20,5,9,", "20,5,9,8", 1),
                10,
                "differs from the deck height 9",
            ),
            (good.replacen("20,5,9,", "20,5,9,x", 1), 10, "not a number"),
            (
                good.replacen("0,5,0,", "0,5,0", 1),
                2,
                "expected 4 columns x,y,z,deck",
            ),
        ];
        for (k, (text, line, what)) in cases.iter().enumerate() {
            let p = write_tmp(&format!("deckbad{k}.csv"), text);
            match read_offsets(&p, &opts(8.0)) {
                Err(GeometryError::OffsetsParse {
                    line: l, message, ..
                }) => {
                    assert_eq!(l, *line, "{message}");
                    assert!(message.contains(what), "{k}: {message}");
                }
                other => panic!("case {k}: {other:?}"),
            }
        }
        // a deck at the centreline below the deck at side
        let p = write_tmp(
            "deckbelow.csv",
            &good.replacen("20,5,4.5,9", "20,5,4.5,8.5", 1),
        );
        let e = read_offsets(&p, &opts(8.0)).unwrap_err().to_string();
        assert!(
            e.contains("station x = 20.000 m") && e.contains("below the deck at side"),
            "{e}"
        );
    }
}
