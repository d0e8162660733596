//! Parametric roll: GM against the wave-crest position, the Ince–Strutt chart with
//! the ship's operating points, the onset map (speed × wave height) and a roll time history.

use super::frame::{nice_range, Axes};
use super::plot::{Chart, Dots, Plot, Stroke, BLUE, GREY, INK, RED};
use crate::dynamics::history::TimeHistory;
use crate::paramroll::summary::{CrestPoint, InceStruttSummary, OnsetPoint};

fn extent(v: impl Iterator<Item = f64>) -> (f64, f64) {
    let (l, h) = v
        .filter(|x| x.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), x| {
            (l.min(x), h.max(x))
        });
    if h > l {
        (l, h)
    } else if l.is_finite() {
        (l - 1.0, l + 1.0)
    } else {
        (0.0, 1.0)
    }
}

pub fn gm_crest_chart(id: &str, pts: &[CrestPoint]) -> Chart {
    let (x0, x1) = extent(pts.iter().map(|p| p.crest_from_ap_m));
    let (y0, y1) = extent(pts.iter().map(|p| p.gm_m));
    let axes = Axes::new([x0, x1], nice_range(y0, y1, true));
    let mut p = Plot::new(
        id,
        "GM in waves against wave-crest position",
        "crest position from AP [m]",
        "GM [m]",
        axes,
    );
    p.line(
        "GM",
        pts.iter().map(|c| (c.crest_from_ap_m, c.gm_m)).collect(),
        INK,
        Stroke::Solid,
    );
    p.draw()
}

pub fn ince_strutt_chart(id: &str, s: &InceStruttSummary) -> Chart {
    let xs = s
        .boundary
        .iter()
        .map(|b| b[0])
        .chain(s.operating_points.iter().map(|o| o.frequency_ratio));
    let hs = s
        .boundary
        .iter()
        .map(|b| b[1])
        .chain(s.operating_points.iter().map(|o| o.h));
    let (x0, x1) = extent(xs);
    let (_, h1) = extent(hs);
    let axes = Axes::new(nice_range(x0, x1, false), nice_range(0.0, h1, true));
    let title = format!("Ince–Strutt chart, principal region (ζ = {:.3})", s.zeta);
    let mut p = Plot::new(
        id,
        &title,
        "encounter / roll natural frequency ωe/ωφ [–]",
        "GM variation h = ΔGM/GM [–]",
        axes,
    );
    p.line(
        "stability boundary",
        s.boundary.iter().map(|b| (b[0], b[1])).collect(),
        BLUE,
        Stroke::Solid,
    );
    p.dots.push(Dots {
        label: "operating points".into(),
        points: s
            .operating_points
            .iter()
            .map(|o| (o.frequency_ratio, o.h))
            .collect(),
        color: RED,
        filled: true,
    });
    p.draw()
}

/// Filled dots: roll grows (onset found); open dots: no onset.
pub fn onset_chart(id: &str, pts: &[OnsetPoint]) -> Chart {
    let (x0, x1) = extent(pts.iter().map(|p| p.speed_kn));
    let (_, y1) = extent(pts.iter().map(|p| p.wave_height_m));
    let axes = Axes::new(nice_range(x0, x1, true), nice_range(0.0, y1, true));
    let mut p = Plot::new(
        id,
        "Parametric-roll onset map",
        "ship speed [kn]",
        "wave height [m]",
        axes,
    );
    let pick = |onset: bool| {
        pts.iter()
            .filter(|o| o.onset_periods.is_some() == onset)
            .map(|o| (o.speed_kn, o.wave_height_m))
            .collect()
    };
    p.dots.push(Dots {
        label: "no onset".into(),
        points: pick(false),
        color: GREY,
        filled: false,
    });
    p.dots.push(Dots {
        label: "onset of parametric roll".into(),
        points: pick(true),
        color: RED,
        filled: true,
    });
    p.draw()
}

pub fn roll_history_chart(id: &str, title: &str, h: &TimeHistory) -> Chart {
    let (t0, t1) = extent(h.time_s.iter().copied());
    let (y0, y1) = extent(h.heel_deg.iter().copied());
    let axes = Axes::new([t0, t1], nice_range(y0, y1, true));
    let mut p = Plot::new(id, title, "time t [s]", "roll φ [deg]", axes);
    p.line(
        "roll",
        h.time_s
            .iter()
            .copied()
            .zip(h.heel_deg.iter().copied())
            .collect(),
        INK,
        Stroke::Solid,
    );
    p.draw()
}
