//! The report's charts, one file per chart, all drawn on the shared [`frame`] with the
//! generic [`plot::Plot`].

pub mod frame;
pub mod gz;
pub mod kg;
pub mod paramroll;
pub mod plot;
pub mod weather;
pub mod weather_sim;

pub use plot::Chart;
