//! Viscous axial structural damping (paper eqs. 20-21).

use crate::vec2::{outer, scale, Mat2, Vec2};

/// Damping coefficient c = 2 ξ sqrt(k m) of an element, N s/m, with k = EA/L0 its axial
/// spring stiffness (N/m) and m its mass (kg). Eq. 20. The paper does not say which
/// mass; we take the element's own mass (mass per length times L0), which is the mean
/// of its two nodal masses for interior elements.
pub fn damping_coefficient(
    damping_ratio: f64,
    axial_stiffness: f64,
    unstretched: f64,
    mass: f64,
) -> f64 {
    2.0 * damping_ratio * (axial_stiffness / unstretched * mass).sqrt()
}

/// Damping coefficient of an element, N s/m, from a material coefficient c_a (N s) of
/// the damping tension c_a dε/dt (MoorDyn's BA): the strain rate of an element of
/// unstretched length l (m) is its elongation rate over l, so c = c_a / l
/// (docs/model.md, "Structural damping").
pub fn material_damping_coefficient(axial_damping: f64, unstretched: f64) -> f64 {
    axial_damping / unstretched
}

/// Critical damping ratio c / (2 sqrt(k m)) of an element of coefficient c (N s/m),
/// k = EA / L0 (EA in N, L0 in m) and mass m (kg): the inverse of
/// [`damping_coefficient`].
pub fn equivalent_damping_ratio(
    coefficient: f64,
    axial_stiffness: f64,
    unstretched: f64,
    mass: f64,
) -> f64 {
    coefficient / (2.0 * (axial_stiffness / unstretched * mass).sqrt())
}

/// Damping force along the element, N, acting like a tension: c times the rate of
/// elongation (m/s), (v_end − v_start) · t. Eq. 21.
pub fn damping_tension(coefficient: f64, elongation_rate: f64) -> f64 {
    coefficient * elongation_rate
}

/// Damping matrix of an element's damping force, N s/m: the force c ((v_b − v_a)·t) t
/// on node a (eq. 21) has −∂/∂v_a = c t tᵀ, and the pair pattern of
/// [`crate::loads::axial::axial_tangent`]; `coefficient` c (N s/m), `tangent` t.
pub fn damping_tangent(coefficient: f64, tangent: Vec2) -> Mat2 {
    scale(outer(tangent, tangent), coefficient)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn critical_damping_of_one_oscillator() {
        // m x'' + c x' + k x = 0 is critically damped at c = 2 sqrt(k m).
        let (k, m) = (4.0e6, 25.0);
        let c = damping_coefficient(1.0, k * 2.0, 2.0, m);
        assert!((c - 2.0 * (k * m).sqrt()).abs() < 1e-9);
        assert_eq!(damping_tension(c, 0.0), 0.0);
        assert!((equivalent_damping_ratio(c, k * 2.0, 2.0, m) - 1.0).abs() < 1e-12);
        // c_a = 2 ξ l sqrt(EA m_l) (docs/model.md, "Axial damping and the mesh") gives the same element coefficient.
        let (ea, l, m_l, xi): (f64, f64, f64, f64) = (5e8, 17.5, 165.0, 0.2);
        let c_a = 2.0 * xi * l * (ea * m_l).sqrt();
        let c = damping_coefficient(xi, ea, l, m_l * l);
        assert!((material_damping_coefficient(c_a, l) - c).abs() < 1e-9 * c);
    }
}
