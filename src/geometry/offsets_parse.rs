//! Parsing of the offsets file format (see [`super::offsets`]): header `x,y,z`, one point per
//! row, stations grouped by equal consecutive x in increasing x, points keel to deck.

use std::path::Path;

use super::error::GeometryError;
use super::offsets::Station;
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
    if cols != ["x", "y", "z"] {
        // Not yet known to be an offsets table: its content is not quoted (see `snippet`).
        return Err(err(
            hline,
            format!(
                "the first line is not the header \"x,y,z\" (it has {} comma-separated \
                 field(s)): not an offsets table",
                cols.len()
            ),
        ));
    }
    let mut stations: Vec<Station> = Vec::new();
    let mut last_x_raw = f64::NAN;
    let mut last_z_raw = f64::NAN;
    for (lineno, line) in lines {
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        if fields.len() != 3 {
            return Err(err(
                lineno,
                format!("expected 3 columns x,y,z, found {}", fields.len()),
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
            if z < last_z_raw {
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
            stations.push(Station {
                x_m: x * scale,
                points: Vec::new(),
            });
        }
        last_x_raw = x;
        last_z_raw = z;
        let st = stations.last_mut().expect("a station was pushed");
        st.points.push((y * scale, z * scale));
    }
    if stations.is_empty() {
        return Err(err(hline, "no points after the header".into()));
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
}
