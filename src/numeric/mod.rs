//! Small numerical tools shared by every stage: shape-preserving interpolation,
//! clamped table look-up and bracketed root finding.

pub mod pchip;
pub mod roots;
pub mod table;
pub mod trig;

pub use pchip::ShapePreservingCubic;
pub use roots::{brent, RootError};
pub use table::{LinearTable, TableError};
