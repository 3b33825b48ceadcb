//! Post-processing of results: statistics over a time window, spectra, and a recorder
//! that collects what a study needs as the run goes (pure functions on numbers: any
//! front end can use them).

pub mod collect;
pub mod extremes;
pub mod fatigue;
pub mod rainflow;
pub mod spectrum;
pub mod stats;
