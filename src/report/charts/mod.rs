//! The report's charts, one file per chart, all drawn on the shared [`frame`] with the
//! generic [`plot::Plot`].

pub mod frame;
pub mod gz;
pub(crate) mod kg;
pub(crate) mod paramroll;
pub(crate) mod plot;
pub(crate) mod weather;
pub(crate) mod weather_sim;

pub use plot::Chart;
