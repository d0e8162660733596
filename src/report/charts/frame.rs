//! The one chart frame every report chart uses: a fixed SVG size and plot rectangle, and the
//! linear data-to-pixel mapping of plotters' SVG backend (`Axes::px`), so a test can compute
//! where a data point must be drawn.

/// Text width of the printed A4 page (210 mm less 12 mm margins each side), mm: every chart
/// is printed at this width.
pub(crate) const PRINT_WIDTH_MM: f64 = 186.0;
/// Millimetres of print per SVG px.
pub const PRINT_MM_PER_PX: f64 = PRINT_WIDTH_MM / WIDTH as f64;

/// SVG size, px (the plot; a legend strip is added below it).
pub(crate) const WIDTH: u32 = 680;
pub(crate) const HEIGHT: u32 = 340;
/// Space around the plot rectangle: title above, tick labels and axis titles left and below.
pub(crate) const MARGIN_TOP: i32 = 34;
pub(crate) const MARGIN_RIGHT: i32 = 16;
pub(crate) const LABEL_LEFT: i32 = 64;
pub(crate) const LABEL_BOTTOM: i32 = 46;

/// The data ranges of a chart and the pixel rectangle they map to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Axes {
    pub x: [f64; 2],
    pub y: [f64; 2],
    /// Plot rectangle: left..right, top..bottom, end exclusive (plotters' pixel range).
    pub left: i32,
    pub right: i32,
    pub top: i32,
    pub bottom: i32,
}

impl Axes {
    pub fn new(x: [f64; 2], y: [f64; 2]) -> Self {
        Self {
            x,
            y,
            left: LABEL_LEFT,
            right: WIDTH as i32 - MARGIN_RIGHT,
            top: MARGIN_TOP,
            bottom: HEIGHT as i32 - LABEL_BOTTOM,
        }
    }

    /// Pixel of a data point: x grows right over `left..right−1`, y grows up over
    /// `bottom−1..top`, rounded as plotters rounds (floor / ceil with 1e-3 slack).
    pub fn px(&self, x: f64, y: f64) -> (i32, i32) {
        let tx = (x - self.x[0]) / (self.x[1] - self.x[0]);
        let ty = (y - self.y[0]) / (self.y[1] - self.y[0]);
        let wx = (self.right - 1 - self.left) as f64;
        let hy = (self.top - (self.bottom - 1)) as f64;
        (
            self.left + (wx * tx + 1e-3).floor() as i32,
            self.bottom - 1 + (hy * ty - 1e-3).ceil() as i32,
        )
    }
}

/// A range padded and widened to round numbers, from the data's extremes.
pub(crate) fn nice_range(lo: f64, hi: f64, include_zero: bool) -> [f64; 2] {
    let (mut lo, mut hi) = if lo.is_finite() && hi.is_finite() {
        (lo.min(hi), lo.max(hi))
    } else {
        (0.0, 1.0)
    };
    if include_zero {
        lo = lo.min(0.0);
        hi = hi.max(0.0);
    }
    if hi - lo < 1e-12 {
        hi = lo + 1.0;
    }
    let step = nice_step((hi - lo) / 5.0);
    [(lo / step).floor() * step, (hi / step).ceil() * step]
}

/// 1, 2 or 5 × 10ⁿ at or above `raw`.
pub(crate) fn nice_step(raw: f64) -> f64 {
    let p = 10f64.powf(raw.log10().floor());
    let m = raw / p;
    let k = if m <= 1.0 {
        1.0
    } else if m <= 2.0 {
        2.0
    } else if m <= 5.0 {
        5.0
    } else {
        10.0
    };
    k * p
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn corners_map_to_the_plot_rectangle() {
        let a = Axes::new([0.0, 90.0], [-1.0, 2.0]);
        assert_eq!(a.px(0.0, -1.0), (a.left, a.bottom - 1));
        assert_eq!(a.px(90.0, 2.0), (a.right - 1, a.top));
    }

    #[test]
    fn nice_ranges_cover_the_data() {
        assert_eq!(nice_range(0.03, 0.87, true), [0.0, 1.0]);
        assert_eq!(nice_range(-0.3, 2.2, false), [-0.5, 2.5]);
        assert_eq!(nice_step(0.13), 0.2);
    }
}
