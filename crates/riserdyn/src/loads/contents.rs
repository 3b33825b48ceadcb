//! The internal flow's contribution to the element loads: pressures, momentum flux and
//! the contents' weight (MODEL-NOTES section 2). The flow models arrive with the next
//! issue; an empty riser (the paper's T7) has none of them.

use crate::loads::axial::PressureTerms;
use crate::model::Contents;

/// The contents of one element at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ContentsState {
    /// Internal pressure p_i at the element midpoint, Pa.
    pub pressure: f64,
    /// Contents density ρ, kg/m³.
    pub density: f64,
    /// Contents velocity U along the pipe, m/s.
    pub velocity: f64,
    /// Weight of the contents of the element, N.
    pub weight: f64,
}

impl ContentsState {
    /// The internal terms of the effective tension (eq. 11): p_i A_i and ρ U² A_i.
    pub fn pressure_terms(&self, external: f64, inner_area: f64) -> PressureTerms {
        PressureTerms {
            external,
            internal: self.pressure * inner_area,
            momentum: self.density * self.velocity * self.velocity * inner_area,
        }
    }
}

/// The contents' mass per unit length carried with the pipe in the nodal inertia, kg/m.
pub fn inertial_mass_per_length(contents: &Contents) -> f64 {
    match contents {
        Contents::None => 0.0,
    }
}

/// Mean weight per unit length of the contents, N/m (enters the catenary start).
pub fn mean_weight_per_length(contents: &Contents) -> f64 {
    match contents {
        Contents::None => 0.0,
    }
}
