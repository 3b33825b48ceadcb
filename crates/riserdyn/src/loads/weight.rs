//! Weight and buoyancy (paper eq. 12).

/// Submerged weight per unit length of the empty pipe, N/m (positive downwards):
/// (m_s − ρ_w A_e) g, with structural mass per length `mass_per_length` (kg/m), water
/// density `water_density` (kg/m³), outer area `outer_area` (m²). Eq. 12: the buoyancy
/// is that of the whole outer volume, consistent with the effective tension of eq. 11.
pub fn submerged_weight_per_length(
    mass_per_length: f64,
    water_density: f64,
    outer_area: f64,
    gravity: f64,
) -> f64 {
    (mass_per_length - water_density * outer_area) * gravity
}

/// Buoyancy per unit length of pipe under water, N/m (positive upwards): ρ_w g A_e,
/// the weight of the water the outer volume displaces (Archimedes; eq. 12's second
/// term). A half element cut by the surface has it on its wet part only, the in-air
/// weight m_s g everywhere.
pub fn buoyancy_per_length(water_density: f64, outer_area: f64, gravity: f64) -> f64 {
    water_density * outer_area * gravity
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_riser_weight() {
        // docs/model.md, "Initial shape": 381.4 N/m for the empty riser.
        let a = std::f64::consts::PI * 0.396_f64.powi(2) / 4.0;
        let w = submerged_weight_per_length(165.0, 1024.0, a, 9.81);
        assert!((w - 381.4).abs() < 0.05, "{w}");
    }
}
