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
    }
}
