//! Sweeps: many independent cases of one command (ships or hull revisions × conditions ×
//! rule sets × drafts × trims × seeds), planned into shards of balanced cost, run on this
//! machine or as a Slurm job array, and merged into one result.
//!
//! [`file`] reads the sweep file, [`plan`] makes the cases ([`case`]) and their shards
//! ([`shard`]), [`run`] runs a shard's cases into a results folder ([`store`]), [`merge`]
//! gathers the folder into one result, and [`slurm`] writes and submits the job scripts.
//! The command of a case is run by the caller (the command line runs the same code its
//! `--json` does), so this module does not depend on the command line.

pub mod case;
pub mod error;
pub mod file;
pub mod merge;
pub mod plan;
pub mod run;
pub mod shard;
pub mod slurm;
pub mod store;

pub use error::SweepError;
