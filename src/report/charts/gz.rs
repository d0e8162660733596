//! GZ curve of a condition with its criteria drawn on it: areas shaded between their angle
//! limits (from each area criterion's `details`), the GM0 tangent (GZ = GM·φ, reaching GM at
//! one radian), the deck-edge and down-flooding angles and the angle of maximum GZ.

use super::frame::{nice_range, Axes};
use super::plot::{Chart, Plot, Stroke, BLUE, GREEN, GREY, INK, ORANGE, RED};
use crate::assessment::ConditionResult;
use crate::hydrostatics::GzCurve;

/// Curve samples (φ, GZ) from `from_deg` to `to_deg`, both ends included (interpolated).
pub(crate) fn samples_between(gz: &GzCurve, from_deg: f64, to_deg: f64) -> Vec<(f64, f64)> {
    let mut v = vec![];
    if let Some(g) = gz.gz_at_deg(from_deg) {
        v.push((from_deg, g));
    }
    for (h, g) in gz.heel_deg.iter().zip(&gz.gz_m) {
        if *h > from_deg && *h < to_deg {
            v.push((*h, *g));
        }
    }
    if let Some(g) = gz.gz_at_deg(to_deg) {
        v.push((to_deg, g));
    }
    v
}

/// Polygon between the curve and the axis from `from` to `to`.
fn area_polygon(gz: &GzCurve, from: f64, to: f64) -> Vec<(f64, f64)> {
    let mut p = vec![(from, 0.0)];
    p.extend(samples_between(gz, from, to));
    p.push((to, 0.0));
    p
}

/// The axes of the GZ chart: heel from 0 to the end of the curve, levers padded to round numbers.
pub fn gz_axes(gz: &GzCurve) -> Axes {
    let end = gz.heel_deg.last().copied().unwrap_or(90.0).min(90.0);
    let shown = gz.heel_deg.iter().zip(&gz.gz_m).filter(|(h, _)| **h >= 0.0);
    let (lo, hi) = shown.fold((0.0f64, 0.0f64), |(l, h), (_, g)| (l.min(*g), h.max(*g)));
    let hi = hi.max(gz.gm_m.min(2.0 * hi.max(0.05)));
    Axes::new([0.0, end.max(10.0)], nice_range(lo, hi, true))
}

pub(crate) fn gz_chart(c: &ConditionResult) -> Chart {
    let gz = &c.gz;
    let axes = gz_axes(gz);
    let mut p = Plot::new(
        &format!("gz-{}", c.name),
        &format!("GZ curve — {}", c.name),
        "heel angle φ [deg]",
        "righting lever GZ [m]",
        axes,
    );
    let colors = [BLUE, GREEN, ORANGE];
    let mut k = 0;
    for cr in c.criteria.iter().filter(|cr| cr.kind == "area") {
        if let Some((f, t)) = cr.details.area().map(|d| (d.from_deg, d.to_deg)) {
            if t > f {
                let label = format!("area {f:.0}°–{t:.1}° ({})", cr.id);
                p.shade(&label, area_polygon(gz, f, t), colors[k % colors.len()]);
                k += 1;
            }
        }
    }
    let pts: Vec<(f64, f64)> = gz
        .heel_deg
        .iter()
        .zip(&gz.gz_m)
        .filter(|(h, _)| **h >= axes.x[0] && **h <= axes.x[1])
        .map(|(h, g)| (*h, *g))
        .collect();
    p.line("GZ", pts, INK, Stroke::Solid);
    // Tangent at the origin: GZ = GM0·φ[rad], drawn to where it leaves the plot.
    let phi_end = (axes.y[1] / gz.gm_m.max(1e-9)).to_degrees().min(axes.x[1]);
    if gz.gm_m > 0.0 {
        let tangent = vec![(0.0, 0.0), (phi_end, gz.gm_m * phi_end.to_radians())];
        p.line(
            &format!("GM0 tangent ({:.3} m at 1 rad)", gz.gm_m),
            tangent,
            GREY,
            Stroke::Dashed,
        );
    }
    p.marker(
        &format!("max GZ {:.1}°", gz.angle_max_gz_deg),
        gz.angle_max_gz_deg,
        INK,
    );
    if let Some(d) = gz.deck_edge_immersion_deg {
        p.marker(&format!("deck edge {d:.1}°"), d, BLUE);
    }
    if let Some(d) = gz.downflooding_deg {
        p.marker(&format!("down-flooding {d:.1}°"), d, RED);
    }
    p.draw()
}
