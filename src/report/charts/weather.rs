//! The weather criterion's diagram (IS Code 2008 Part A 2.3.1, fig. 2.3.1) from the
//! criterion's `WeatherDetails`: GZ, the steady lever lw1 and the gust lever lw2, area a
//! (between lw2 and GZ from the roll-back angle φ0 − φ1 to the intercept) and area b (between
//! GZ and lw2 from the intercept to φ2) shaded, and φ0, φ0 − φ1, φ2 marked.

use super::frame::{nice_range, Axes};
use super::gz::samples_between;
use super::plot::{Chart, Plot, Stroke, BLUE, GREEN, INK, ORANGE, RED};
use crate::assessment::ConditionResult;

/// The diagram, when the condition has a weather criterion evaluated far enough to draw it.
pub fn weather_chart(c: &ConditionResult) -> Option<Chart> {
    let cr = c.criteria.iter().find(|cr| cr.kind == "weather")?;
    let d = cr.details.weather()?;
    let (lw1, lw2) = (d.lw1_m?, d.lw2_m?);
    let back = d.phi_rollback_deg?;
    let phi0 = d.phi0_deg;
    let cross = d.phi_lw2_deg;
    let phi2 = d.phi2_deg;
    let gz = &c.gz;
    let first = gz.heel_deg.first().copied().unwrap_or(back);
    let x0 = (back - 5.0).max(first).floor();
    let x1 = phi2
        .map_or(60.0, |p| p + 10.0)
        .min(*gz.heel_deg.last()?)
        .ceil();
    let pts = samples_between(gz, x0, x1);
    let (lo, hi) = pts
        .iter()
        .fold((lw2, lw2), |(l, h), (_, g)| (l.min(*g), h.max(*g)));
    let axes = Axes::new([x0, x1], nice_range(lo, hi, true));
    let mut p = Plot::new(
        &format!("weather-{}", c.name),
        &format!("Weather criterion (IS Code 2.3) — {}", c.name),
        "heel angle φ [deg]",
        "lever [m]",
        axes,
    );
    if let Some(x) = cross {
        let mut a = vec![(back, lw2), (x, lw2)];
        a.extend(samples_between(gz, back, x).into_iter().rev());
        p.shade(&format!("area a = {}", fmt(d.area_a_mrad)), a, RED);
        if let Some(p2) = phi2.filter(|p2| *p2 > x) {
            let mut b = samples_between(gz, x, p2);
            b.extend([(p2, lw2), (x, lw2)]);
            p.shade(&format!("area b = {}", fmt(d.area_b_mrad)), b, GREEN);
        }
    }
    p.line("GZ", pts, INK, Stroke::Solid);
    p.line(
        &format!("lw1 = {lw1:.3} m"),
        vec![(x0, lw1), (x1, lw1)],
        BLUE,
        Stroke::Dashed,
    );
    p.line(
        &format!("lw2 = {lw2:.3} m"),
        vec![(x0, lw2), (x1, lw2)],
        ORANGE,
        Stroke::Solid,
    );
    if let Some(v) = phi0 {
        p.marker(&format!("φ0 {v:.1}°"), v, BLUE);
    }
    p.marker(&format!("φ0−φ1 {back:.1}°"), back, RED);
    if let Some(v) = phi2 {
        p.marker(&format!("φ2 {v:.1}°"), v, GREEN);
    }
    Some(p.draw())
}

fn fmt(v: Option<f64>) -> String {
    v.map_or("—".into(), |x| format!("{x:.4} m·rad"))
}
