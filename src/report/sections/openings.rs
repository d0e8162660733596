//! The `openings` section: every down-flooding point (IS Code 2008 Part A 2.2.1, φf) with
//! its position and the heel at which it reaches the water in each condition (each found by
//! the library's free-trim GZ curve with that opening alone).

use super::ship_tables::OpeningAngles;
use crate::report::table::{deg1, m3, Table};

/// The openings table; `None` when the ship file has no openings.
pub fn build(o: &[OpeningAngles]) -> Option<Table> {
    let first = o.first()?;
    let mut head = vec![
        "opening".to_string(),
        "x from AP [m]".into(),
        "y (+ port) [m]".into(),
        "z above BL [m]".into(),
    ];
    let mut keys = vec![
        "opening".to_string(),
        "x_m".into(),
        "y_m".into(),
        "z_m".into(),
    ];
    for (name, _) in &first.angles {
        head.push(format!("immersed at, “{name}” [deg]"));
        keys.push(format!(
            "immersion_{}_deg",
            crate::report::view::anchor(name).replace('-', "_")
        ));
    }
    let mut t = Table {
        id: "openings-rows".into(),
        caption: "Down-flooding points and the heel at which each reaches the water (free trim)"
            .into(),
        head,
        keys,
        class: "compact",
        ..Default::default()
    };
    for p in o {
        let mut cells = vec![
            p.name.clone(),
            m3(p.point_m[0]),
            m3(p.point_m[1]),
            m3(p.point_m[2]),
        ];
        cells.extend(p.angles.iter().map(|(_, a)| match a {
            Ok(Some(x)) => deg1(*x),
            Ok(None) => "not reached by 90°".into(),
            Err(e) => format!("not computed: {e}"),
        }));
        t.push(cells);
    }
    Some(t)
}
