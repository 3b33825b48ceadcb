//! Case files and results files for riserdyn.

pub mod case;
pub mod results;
pub mod study;
