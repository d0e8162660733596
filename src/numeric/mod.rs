//! Small numerical tools shared by every stage: shape-preserving interpolation,
//! clamped table look-up, bracketed root finding, a least-squares line and the round-off
//! tolerance of derived coefficients.

pub mod derived;
pub mod line_fit;
pub mod pchip;
pub mod roots;
pub mod table;
pub mod trig;

pub use derived::within_round_off;
pub use line_fit::{least_squares_line, Line};
pub use pchip::ShapePreservingCubic;
pub use roots::{brent, RootError};
pub use table::{LinearTable, TableError};
