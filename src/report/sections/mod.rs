//! Sections of the report with a view and a template partial of their own
//! (`templates/sections/`).

pub mod parametric_roll;
