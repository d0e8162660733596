//! Small numerical tools shared by every stage: shape-preserving interpolation,
//! clamped table look-up, bracketed root finding, a least-squares line and the round-off
//! tolerance of derived coefficients.

pub(crate) mod derived;
pub(crate) mod line_fit;
pub(crate) mod pchip;
pub(crate) mod roots;
pub(crate) mod table;
pub(crate) mod trig;

pub use derived::within_round_off;
pub use line_fit::least_squares_line;
pub use pchip::ShapePreservingCubic;
pub use roots::brent;
pub use table::{LinearTable, TableError};
