//! Reports: plots, tables and machine-readable output.

pub mod flutter;
pub mod output;
pub mod plot;
