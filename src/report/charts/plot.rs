//! A chart as data (title, axis titles with units, lines, shaded areas, markers) drawn into
//! an SVG string with plotters' SVG backend on the fixed [`frame`](super::frame).

use super::frame::{Axes, HEIGHT, LABEL_BOTTOM, LABEL_LEFT, MARGIN_RIGHT, MARGIN_TOP, WIDTH};
use plotters::prelude::*;

/// Line styles that stay distinct in black and white.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Stroke {
    Solid,
    Dashed,
    Dotted,
}

#[derive(Debug, Clone)]
pub struct Line {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    pub color: RGBColor,
    pub width: u32,
    pub stroke: Stroke,
}

#[derive(Debug, Clone)]
pub struct Shade {
    pub label: String,
    pub polygon: Vec<(f64, f64)>,
    pub color: RGBColor,
}

/// A vertical marker at `x` with its label written at the top of the plot.
#[derive(Debug, Clone)]
pub struct Marker {
    pub label: String,
    pub x: f64,
    pub color: RGBColor,
}

#[derive(Debug, Clone)]
pub struct Dots {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    pub color: RGBColor,
    pub filled: bool,
}

/// Everything one chart shows.
#[derive(Debug, Clone)]
pub struct Plot {
    pub id: String,
    pub title: String,
    pub x_title: String,
    pub y_title: String,
    pub axes: Axes,
    pub shades: Vec<Shade>,
    pub lines: Vec<Line>,
    pub markers: Vec<Marker>,
    pub dots: Vec<Dots>,
    /// Where the legend goes (chosen per chart to keep clear of the data).
    pub legend: SeriesLabelPosition,
}

pub const INK: RGBColor = RGBColor(20, 20, 20);
pub const BLUE: RGBColor = RGBColor(31, 90, 170);
pub const RED: RGBColor = RGBColor(190, 40, 40);
pub const GREEN: RGBColor = RGBColor(30, 130, 60);
pub const ORANGE: RGBColor = RGBColor(215, 120, 20);
pub const GREY: RGBColor = RGBColor(110, 110, 110);

/// A drawn chart: the SVG and the mapping it was drawn with.
#[derive(Debug, Clone)]
pub struct Chart {
    pub id: String,
    pub title: String,
    pub svg: String,
    pub axes: Axes,
}

impl Plot {
    pub fn new(id: &str, title: &str, x_title: &str, y_title: &str, axes: Axes) -> Self {
        Self {
            id: id.into(),
            title: title.into(),
            x_title: x_title.into(),
            y_title: y_title.into(),
            axes,
            shades: vec![],
            lines: vec![],
            markers: vec![],
            dots: vec![],
            legend: SeriesLabelPosition::UpperRight,
        }
    }

    pub fn line(&mut self, label: &str, points: Vec<(f64, f64)>, color: RGBColor, s: Stroke) {
        self.lines.push(Line {
            label: label.into(),
            points,
            color,
            width: if s == Stroke::Solid { 2 } else { 1 },
            stroke: s,
        });
    }

    pub fn shade(&mut self, label: &str, polygon: Vec<(f64, f64)>, color: RGBColor) {
        self.shades.push(Shade {
            label: label.into(),
            polygon,
            color,
        });
    }

    pub fn marker(&mut self, label: &str, x: f64, color: RGBColor) {
        if x.is_finite() && x >= self.axes.x[0] && x <= self.axes.x[1] {
            self.markers.push(Marker {
                label: label.into(),
                x,
                color,
            });
        }
    }

    /// Draws the chart; a plotters error (none expected for an in-memory SVG) is a bug.
    pub fn draw(&self) -> Chart {
        let mut buf = String::new();
        {
            let root = SVGBackend::with_string(&mut buf, (WIDTH, HEIGHT)).into_drawing_area();
            let r = draw_into(self, &root).and_then(|_| Ok(root.present()?));
            debug_assert!(r.is_ok(), "chart {}: {r:?}", self.id);
        }
        let title = format!("<title>{}</title>", xml_escape(&self.title));
        let svg = match buf.find('>') {
            Some(i) => format!(
                "{} role=\"img\" aria-label=\"{}\">{title}{}",
                &buf[..i],
                xml_escape(&self.title),
                &buf[i + 1..]
            ),
            None => buf,
        };
        Chart {
            id: self.id.clone(),
            title: self.title.clone(),
            svg,
            axes: self.axes,
        }
    }
}

type Area<'a> = DrawingArea<SVGBackend<'a>, plotters::coord::Shift>;
type DrawResult = Result<(), Box<dyn std::error::Error + 'static>>;

fn draw_into(p: &Plot, root: &Area<'_>) -> DrawResult {
    root.fill(&WHITE)?;
    let a = &p.axes;
    root.draw(&Text::new(
        p.title.clone(),
        (LABEL_LEFT, 8),
        ("sans-serif", 16).into_font().style(FontStyle::Bold),
    ))?;
    let mut chart = ChartBuilder::on(root)
        .margin_top(MARGIN_TOP as u32)
        .margin_right(MARGIN_RIGHT as u32)
        .x_label_area_size(LABEL_BOTTOM as u32)
        .y_label_area_size(LABEL_LEFT as u32)
        .build_cartesian_2d(a.x[0]..a.x[1], a.y[0]..a.y[1])?;
    let (fx, fy) = (tick_format(a.x[1] - a.x[0]), tick_format(a.y[1] - a.y[0]));
    chart
        .configure_mesh()
        .x_label_formatter(&fx)
        .y_label_formatter(&fy)
        .x_desc(p.x_title.as_str())
        .y_desc(p.y_title.as_str())
        .label_style(("sans-serif", 13))
        .axis_desc_style(("sans-serif", 14))
        .light_line_style(RGBColor(235, 235, 235))
        .bold_line_style(RGBColor(205, 205, 205))
        .x_labels(10)
        .y_labels(8)
        .draw()?;
    for s in &p.shades {
        chart
            .draw_series(std::iter::once(Polygon::new(
                s.polygon.clone(),
                s.color.mix(0.25).filled(),
            )))?
            .label(s.label.clone())
            .legend(move |(x, y)| {
                Rectangle::new([(x, y - 5), (x + 18, y + 5)], s.color.mix(0.25).filled())
            });
    }
    if a.y[0] < 0.0 && a.y[1] > 0.0 {
        chart.draw_series(LineSeries::new([(a.x[0], 0.0), (a.x[1], 0.0)], GREY))?;
    }
    for l in &p.lines {
        let style = l.color.stroke_width(l.width);
        let pts = l
            .points
            .iter()
            .copied()
            .filter(|(x, y)| x.is_finite() && y.is_finite());
        let c = l.color;
        let drawn = match l.stroke {
            Stroke::Solid => chart.draw_series(LineSeries::new(pts, style))?,
            Stroke::Dashed => chart.draw_series(DashedLineSeries::new(pts, 8, 5, style))?,
            Stroke::Dotted => chart.draw_series(DashedLineSeries::new(pts, 2, 4, style))?,
        };
        if !l.label.is_empty() {
            let dash = l.stroke;
            drawn.label(l.label.clone()).legend(move |(x, y)| {
                let w = if dash == Stroke::Solid { 2 } else { 1 };
                PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(w))
            });
        }
    }
    for d in &p.dots {
        let (c, filled) = (d.color, d.filled);
        let style = if filled {
            c.filled()
        } else {
            c.stroke_width(1)
        };
        chart
            .draw_series(d.points.iter().map(|&pt| Circle::new(pt, 4, style)))?
            .label(d.label.clone())
            .legend(move |(x, y)| {
                Circle::new(
                    (x + 9, y),
                    4,
                    if filled {
                        c.filled()
                    } else {
                        c.stroke_width(1)
                    },
                )
            });
    }
    for (i, m) in p.markers.iter().enumerate() {
        let style = m.color.stroke_width(1);
        chart.draw_series(DashedLineSeries::new(
            [(m.x, a.y[0]), (m.x, a.y[1])],
            3,
            3,
            style,
        ))?;
        let (px, _) = a.px(m.x, a.y[1]);
        let y = a.top + 4 + 14 * (i as i32 % 3);
        root.draw(&Text::new(
            m.label.clone(),
            (px + 3, y),
            ("sans-serif", 12).into_font().color(&m.color),
        ))?;
    }
    if p.lines.iter().any(|l| !l.label.is_empty()) || !p.shades.is_empty() || !p.dots.is_empty() {
        chart
            .configure_series_labels()
            .position(p.legend.clone())
            .background_style(WHITE.mix(0.85))
            .border_style(GREY)
            .label_font(("sans-serif", 12))
            .draw()?;
    }
    Ok(())
}

/// Tick labels with as many decimals as a tenth of the axis span needs; never "-0".
fn tick_format(span: f64) -> impl Fn(&f64) -> String {
    let d = (-(span / 10.0).log10().floor()).max(0.0) as usize;
    move |v: &f64| {
        let s = format!("{v:.d$}");
        if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
            s[1..].to_string()
        } else {
            s
        }
    }
}

/// Escapes text for XML content and attributes.
pub fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}
