//! Studies of riserdyn cases: running a study's cases (in parallel, one results
//! directory each), their per-case numbers and modal analyses, the study's figures and
//! report, and studies run in shards and merged. The command (`riserdyn study`) and the
//! Python package are front ends over this crate, which knows nothing of terminals or
//! command lines: progress goes through [`study::StudyProgress`].
//!
//! Modules, each importing only those above it:
//!
//! - [`figure`]: figures as data and their rendering (PNG, SVG);
//! - [`forcing`]: the frequencies that drive a case;
//! - [`resources`], [`run`]: what a run will cost, and one case run into a results
//!   directory (its layout and `summary.json`);
//! - [`modal`]: static state, natural modes and the modes a slug load drives;
//! - [`study`]: the study runner and its outcome;
//! - [`analysis`]: the numbers of one case;
//! - [`document`]: the report's document model (Markdown, HTML);
//! - [`study_figures`], [`resonance`], [`extremes_report`], [`fatigue_report`]: the
//!   study's figures, and its resonance, extremes and fatigue sections;
//! - [`report`]: the study report and the paper's findings;
//! - [`shards`]: a study in disjoint slices, and their merge;
//! - [`execute`]: a study run end to end (loaded, checked, run, reported or kept as a
//!   shard), as the front ends run it.

pub mod analysis;
pub mod document;
pub mod execute;
pub mod extremes_report;
pub mod fatigue_report;
pub mod figure;
pub mod forcing;
pub mod modal;
pub mod report;
pub mod resonance;
pub mod resources;
pub mod run;
pub mod shards;
pub mod study;
pub mod study_figures;
#[cfg(test)]
mod testing;
