//! # riserdyn
//!
//! Time-domain dynamics of a long flexible marine riser in the vertical plane, after
//! Pollio & Mossa, *A comparison between two simple models of a slug flow in a long
//! flexible marine riser*: a lumped-mass model with axial stiffness, bending,
//! structural damping, submerged weight, Morison loads in Airy waves with added mass,
//! seabed contact with friction, and an internal flow (steady, or the paper's two slug
//! models: a travelling density wave).
//!
//! The library knows nothing of files or terminals: a [`model::Case`] goes in, samples
//! stream out through an [`output::Recorder`]. All quantities are SI.
#![warn(missing_docs)]

pub mod assembly;
pub mod banded;
pub mod catenary;
pub mod eigen;
pub mod ends;
pub mod environment;
pub mod integrate;
pub mod loads;
pub mod model;
pub mod modes;
pub mod output;
pub mod plausibility;
pub mod post;
pub mod schema;
pub mod simulation;
pub mod statics;
pub mod stiffness;
mod trig;
pub mod vec2;
pub mod vessel;
pub mod warning;

pub use simulation::{RunEstimate, RunFailure, RunReport, Simulation, SimulationError};
pub use vec2::Vec2;
