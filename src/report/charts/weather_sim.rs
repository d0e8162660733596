//! The weather criterion simulated: the gust roll history with the classical
//! maximum heel marked, the beam-sea response curve with the simulated and the rule roll-back
//! angles, and the maximum heel of each irregular-sea realisation against φ2.

use super::frame::{nice_range, Axes};
use super::plot::{Chart, Dots, Plot, Stroke, BLUE, GREEN, INK, ORANGE, RED};
use crate::assessment::dynamic::{
    BeamSeaSummary, GustSummary, IrregularSummary, ResponseStatus, RunEnd,
};
use crate::rules::SimulatedRollBack;

fn extent(v: impl Iterator<Item = f64>) -> (f64, f64) {
    v.filter(|x| x.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), x| {
            (l.min(x), h.max(x))
        })
}

/// Roll history of a gust scenario; horizontal lines at the classical maximum heel and φ2.
pub fn gust_chart(id: &str, title: &str, g: &GustSummary) -> Chart {
    let h = &g.history;
    let (t0, t1) = extent(h.time_s.iter().copied());
    let refs = [
        Some(g.max_heel_deg),
        g.classical_max_heel_deg,
        Some(g.phi2_deg),
    ];
    let (lo, hi) = extent(
        h.heel_deg
            .iter()
            .copied()
            .chain(refs.iter().flatten().copied()),
    );
    let t1 = if t1 > t0 { t1 } else { t0 + 1.0 };
    let axes = Axes::new([t0.min(0.0), t1], nice_range(lo, hi, true));
    let mut p = Plot::new(id, title, "time t [s]", "heel φ [deg]", axes);
    let pts = h
        .time_s
        .iter()
        .copied()
        .zip(h.heel_deg.iter().copied())
        .collect();
    p.line("simulated roll", pts, INK, Stroke::Solid);
    let span = |y: f64| vec![(axes.x[0], y), (axes.x[1], y)];
    if let Some(c) = g.classical_max_heel_deg {
        p.line(
            &format!("classical max heel {c:.1}°"),
            span(c),
            BLUE,
            Stroke::Dashed,
        );
    }
    p.line(
        &format!("φ2 {:.1}°", g.phi2_deg),
        span(g.phi2_deg),
        RED,
        Stroke::Dotted,
    );
    p.dots.push(Dots {
        label: format!(
            "simulated max {:.1}° at {:.1} s",
            g.max_heel_deg, g.time_of_max_s
        ),
        points: vec![(g.time_of_max_s, g.max_heel_deg)],
        color: ORANGE,
        filled: true,
    });
    p.draw()
}

/// Steady roll amplitude against ω/ωφ with the simulated (0.7·φ1r) and the rule roll-back;
/// frequencies at which the ship capsized or left its GZ curve are marked at the top.
pub fn beam_sea_chart(id: &str, title: &str, b: &BeamSeaSummary) -> Chart {
    let (x0, x1) = extent(b.response.iter().map(|r| r.omega_ratio));
    let (x0, x1) = if x1 > x0 { (x0, x1) } else { (0.5, 1.5) };
    let refs = [
        b.roll_amplitude_deg,
        b.rollback_deg,
        Some(b.rule_rollback_deg),
    ];
    let (_, hi) = extent(
        b.response
            .iter()
            .filter_map(|r| r.amplitude_deg)
            .chain(refs.into_iter().flatten()),
    );
    let axes = Axes::new([x0, x1], nice_range(0.0, hi, true));
    let mut p = Plot::new(
        id,
        title,
        "wave frequency / roll natural frequency ω/ωφ [–]",
        "roll amplitude [deg]",
        axes,
    );
    let pts = b
        .response
        .iter()
        .filter(|r| r.status == ResponseStatus::Steady)
        .filter_map(|r| r.amplitude_deg.map(|a| (r.omega_ratio, a)))
        .collect();
    p.line("steady roll amplitude", pts, INK, Stroke::Solid);
    let stopped: Vec<(f64, f64)> = b
        .response
        .iter()
        .filter(|r| {
            matches!(
                r.status,
                ResponseStatus::Capsized { .. } | ResponseStatus::LeftGzCurve { .. }
            )
        })
        .map(|r| (r.omega_ratio, axes.y[1]))
        .collect();
    if !stopped.is_empty() {
        p.dots.push(Dots {
            label: "capsized or left the GZ curve (no amplitude)".into(),
            points: stopped,
            color: RED,
            filled: true,
        });
    }
    let span = |y: f64| vec![(x0, y), (x1, y)];
    if let Some(r) = b.rollback_deg {
        let bound = match b.simulated_rollback {
            SimulatedRollBack::Computed { .. } => "",
            SimulatedRollBack::Unavailable { .. } => " (lower bound)",
        };
        p.line(
            &format!("simulated roll-back 0.7·φ1r = {r:.1}°{bound}"),
            span(r),
            ORANGE,
            Stroke::Dashed,
        );
    }
    p.line(
        &format!("rule roll-back φ1 = {:.1}°", b.rule_rollback_deg),
        span(b.rule_rollback_deg),
        BLUE,
        Stroke::Dotted,
    );
    p.draw()
}

/// Maximum heel of every realisation (filled: above φ2) against the realisation number.
pub fn irregular_chart(
    id: &str,
    title: &str,
    r: &IrregularSummary,
    phi2_deg: Option<f64>,
) -> Chart {
    let n = r.max_heel_deg.len().max(1) as f64;
    let (_, hi) = extent(r.max_heel_deg.iter().copied().chain(phi2_deg));
    let axes = Axes::new([0.0, n + 1.0], nice_range(0.0, hi, true));
    let mut p = Plot::new(id, title, "realisation [–]", "maximum heel [deg]", axes);
    let stopped = |i: usize| r.runs.get(i).is_some_and(|e| *e != RunEnd::Completed);
    let pts = |above: bool| -> Vec<(f64, f64)> {
        r.max_heel_deg
            .iter()
            .enumerate()
            .filter(|(i, m)| !stopped(*i) && phi2_deg.is_some_and(|p2| **m > p2) == above)
            .map(|(i, m)| ((i + 1) as f64, *m))
            .collect()
    };
    p.dots.push(Dots {
        label: "max heel ≤ φ2".into(),
        points: pts(false),
        color: GREEN,
        filled: false,
    });
    p.dots.push(Dots {
        label: "max heel > φ2".into(),
        points: pts(true),
        color: RED,
        filled: true,
    });
    let ended: Vec<(f64, f64)> = r
        .max_heel_deg
        .iter()
        .enumerate()
        .filter(|(i, _)| stopped(*i))
        .map(|(i, m)| ((i + 1) as f64, *m))
        .collect();
    if !ended.is_empty() {
        p.dots.push(Dots {
            label: "capsized or left the GZ curve (heel when it ended)".into(),
            points: ended,
            color: ORANGE,
            filled: true,
        });
    }
    if let Some(p2) = phi2_deg {
        p.line(
            &format!("φ2 {p2:.1}°"),
            vec![(0.0, p2), (n + 1.0, p2)],
            RED,
            Stroke::Dotted,
        );
    }
    p.draw()
}
