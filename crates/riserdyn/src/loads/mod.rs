//! One pure function per load term. The assembly ([`crate::assembly`]) evaluates them
//! per element and per node and sums them into nodal forces.

pub mod axial;
pub mod bending;
pub mod contents;
pub mod damping;
pub mod free_surface;
pub mod morison;
pub mod seabed;
pub mod weight;
