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
    /// Top of the legend strip under the axes, px (the SVG height when there is no legend).
    pub legend_top: i32,
    /// The legend's labels, in order.
    pub legend: Vec<String>,
}

/// Font sizes asked of plotters, px; its SVG backend writes them at 0.806 of this size
/// (`font-size="10.48…"` for 13). At the print width, 1 px of the SVG is
/// [`super::frame::PRINT_MM_PER_PX`] mm.
pub const TICK_FONT: u32 = 14;
pub const TEXT_FONT: u32 = 14;

/// One legend entry's swatch.
#[derive(Debug, Clone, Copy)]
enum Swatch {
    Area(RGBColor),
    Line(RGBColor, Stroke),
    Dot(RGBColor, bool),
}

/// Legend entries laid out in rows under the axes: ((x, y) of the swatch, swatch, label).
type Laid = Vec<((i32, i32), Swatch, String)>;

const LEGEND_ROW: i32 = 18;
/// Legend text width per character, px (generous for 14 px sans-serif as printed).
const LEGEND_CHAR_PX: f64 = 7.6;

fn layout_legend(entries: Vec<(Swatch, String)>, top: i32) -> (Laid, i32) {
    let (mut x, mut y) = (LABEL_LEFT, top + 4);
    let mut out = vec![];
    for (s, label) in entries {
        let w = 26 + (LEGEND_CHAR_PX * label.chars().count() as f64).ceil() as i32 + 14;
        if x > LABEL_LEFT && x + w > WIDTH as i32 - MARGIN_RIGHT {
            x = LABEL_LEFT;
            y += LEGEND_ROW;
        }
        out.push(((x, y), s, label));
        x += w;
    }
    let height = if out.is_empty() {
        0
    } else {
        y - top + LEGEND_ROW
    };
    (out, height)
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
        let mut entries: Vec<(Swatch, String)> = vec![];
        for s in &self.shades {
            entries.push((Swatch::Area(s.color), s.label.clone()));
        }
        for l in self.lines.iter().filter(|l| !l.label.is_empty()) {
            entries.push((Swatch::Line(l.color, l.stroke), l.label.clone()));
        }
        for d in &self.dots {
            entries.push((Swatch::Dot(d.color, d.filled), d.label.clone()));
        }
        let legend: Vec<String> = entries.iter().map(|e| e.1.clone()).collect();
        let (laid, legend_h) = layout_legend(entries, HEIGHT as i32);
        {
            let root = SVGBackend::with_string(&mut buf, (WIDTH, HEIGHT + legend_h as u32))
                .into_drawing_area();
            let r = root
                .fill(&WHITE)
                .map_err(Into::into)
                .and_then(|_| draw_into(self, &root.split_vertically(HEIGHT).0))
                .and_then(|_| draw_legend(&root, &laid))
                .and_then(|_| Ok(root.present()?));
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
            legend_top: HEIGHT as i32,
            legend,
        }
    }
}

type Area<'a> = DrawingArea<SVGBackend<'a>, plotters::coord::Shift>;
type DrawResult = Result<(), Box<dyn std::error::Error + 'static>>;

/// The legend in its strip under the axes, clear of the data.
fn draw_legend(root: &Area<'_>, laid: &Laid) -> DrawResult {
    for ((x, y), s, label) in laid {
        let (x, y) = (*x, *y + LEGEND_ROW / 2);
        match *s {
            Swatch::Area(c) => {
                root.draw(&Rectangle::new(
                    [(x, y - 5), (x + 20, y + 5)],
                    c.mix(0.25).filled(),
                ))?;
            }
            Swatch::Line(c, stroke) => {
                let w = if stroke == Stroke::Solid { 2 } else { 1 };
                let segs: Vec<(i32, i32)> = match stroke {
                    Stroke::Solid => vec![(0, 20)],
                    Stroke::Dashed => vec![(0, 8), (12, 20)],
                    Stroke::Dotted => vec![(0, 2), (6, 8), (12, 14), (18, 20)],
                };
                for (a, b) in segs {
                    root.draw(&PathElement::new(
                        vec![(x + a, y), (x + b, y)],
                        c.stroke_width(w),
                    ))?;
                }
            }
            Swatch::Dot(c, filled) => {
                let style = if filled {
                    c.filled()
                } else {
                    c.stroke_width(1)
                };
                root.draw(&Circle::new((x + 10, y), 4, style))?;
            }
        }
        root.draw(&Text::new(
            label.clone(),
            (x + 26, y - 7),
            ("sans-serif", TEXT_FONT).into_font(),
        ))?;
    }
    Ok(())
}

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
        .label_style(("sans-serif", TICK_FONT))
        .axis_desc_style(("sans-serif", TEXT_FONT))
        .light_line_style(RGBColor(235, 235, 235))
        .bold_line_style(RGBColor(205, 205, 205))
        .x_labels(10)
        .y_labels(8)
        .draw()?;
    for s in &p.shades {
        chart.draw_series(std::iter::once(Polygon::new(
            s.polygon.clone(),
            s.color.mix(0.25).filled(),
        )))?;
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
        match l.stroke {
            Stroke::Solid => chart.draw_series(LineSeries::new(pts, style))?,
            Stroke::Dashed => chart.draw_series(DashedLineSeries::new(pts, 8, 5, style))?,
            Stroke::Dotted => chart.draw_series(DashedLineSeries::new(pts, 2, 4, style))?,
        };
    }
    for d in &p.dots {
        let style = if d.filled {
            d.color.filled()
        } else {
            d.color.stroke_width(1)
        };
        chart.draw_series(d.points.iter().map(|&pt| Circle::new(pt, 4, style)))?;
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
        let y = a.top + 4 + 15 * (i as i32 % 3);
        root.draw(&Text::new(
            m.label.clone(),
            (px + 3, y),
            ("sans-serif", TEXT_FONT).into_font().color(&m.color),
        ))?;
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
