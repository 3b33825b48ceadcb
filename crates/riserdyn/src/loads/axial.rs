//! Axial forces: strain, wall tension and effective tension (paper eqs. 10-11,
//! docs/model.md, "Axial: wall and effective tension"), and their tangent stiffness.

use crate::vec2::{normal_projection, outer, plus, scale, Mat2, Vec2};

/// Axial strain ε = (L − L0)/L0 of an element of stretched length `length` and
/// unstretched length `unstretched` (both m). Paper eq. 10.
pub fn strain(length: f64, unstretched: f64) -> f64 {
    (length - unstretched) / unstretched
}

/// External hydrostatic pressure p_e = −ρ_w g y (Pa) at elevation `y` (m) below the
/// mean water level, 0 (atmospheric, gauge) above it; water density `density` (kg/m³),
/// gravity `gravity` (m/s²). The waves' dynamic pressure acts through the Froude–Krylov
/// force instead (docs/model.md, "Free surface").
pub fn external_pressure(density: f64, gravity: f64, y: f64) -> f64 {
    if y > 0.0 {
        0.0
    } else {
        -density * gravity * y
    }
}

/// The pressure and momentum terms of an element, which turn wall tension into
/// effective tension (eq. 11).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PressureTerms {
    /// External pressure times outer area, p_e A_e, N.
    pub external: f64,
    /// Internal pressure times bore area, p_i A_i, N.
    pub internal: f64,
    /// Momentum flux of the contents, ρ U² A_i, N.
    pub momentum: f64,
}

/// Wall tension T_w = EA ε − 2ν (p_e A_e − p_i A_i), N: the strain of a wall under
/// pressure includes Poisson's effect (docs/model.md, "Axial: wall and effective tension"; OrcaFlex line theory). With
/// ν = 0 this is the paper's eq. 10, T_w = EA ε.
pub fn wall_tension(
    axial_stiffness: f64,
    strain: f64,
    poisson_ratio: f64,
    p: PressureTerms,
) -> f64 {
    axial_stiffness * strain - 2.0 * poisson_ratio * (p.external - p.internal)
}

/// Effective tension T_eff = T_w + p_e A_e − p_i A_i − ρ U² A_i, N (paper eq. 11).
pub fn effective_tension(wall_tension: f64, p: PressureTerms) -> f64 {
    wall_tension + p.external - p.internal - p.momentum
}

/// The strain that carries effective tension `t_eff` (N): the inverse of
/// [`effective_tension`] ∘ [`wall_tension`],
/// ε = (T_eff − (1 − 2ν)(p_e A_e − p_i A_i) + ρ U² A_i) / EA.
pub fn strain_for_effective_tension(
    axial_stiffness: f64,
    poisson_ratio: f64,
    t_eff: f64,
    p: PressureTerms,
) -> f64 {
    (t_eff - (1.0 - 2.0 * poisson_ratio) * (p.external - p.internal) + p.momentum) / axial_stiffness
}

/// Tangent stiffness of an element's axial force, N/m: with N the axial force along the
/// unit tangent t of the element d = r_b − r_a (length L), the force N t on node a
/// has −∂(N t)/∂r_b = −[(∂N/∂L) t tᵀ + (N/L)(I − t tᵀ)], and the same with the opposite
/// sign on node b (the derivative of eqs. 10-11: ∂N/∂L = EA/L0; the second part is the
/// geometric stiffness of the tension; Crisfield, *Non-linear Finite Element Analysis
/// of Solids and Structures* vol. 1, 1991, §3.1). Returned is the block K_bb = K_aa
/// = −K_ab = −K_ba. `axial_stiffness` EA (N), `unstretched` L0 (m), `force` N (N),
/// `length` L (m).
pub fn axial_tangent(
    axial_stiffness: f64,
    unstretched: f64,
    force: f64,
    length: f64,
    tangent: Vec2,
) -> Mat2 {
    plus(
        scale(outer(tangent, tangent), axial_stiffness / unstretched),
        scale(normal_projection(tangent), force / length),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn incompressible_wall_effective_tension_follows_strain() {
        let p = PressureTerms {
            external: 6.86e5,
            internal: 2.0e5,
            momentum: 1.0e3,
        };
        let tw = wall_tension(5e8, 1e-3, 0.5, p);
        let te = effective_tension(tw, p);
        assert!((te - (5e5 - 1.0e3)).abs() < 1e-9);
    }

    #[test]
    fn strain_inverts_effective_tension() {
        let p = PressureTerms {
            external: 6.86e5,
            internal: 2.0e5,
            momentum: 1.0e3,
        };
        for nu in [0.0, 0.3, 0.5] {
            let eps = strain_for_effective_tension(5e8, nu, 3.5e5, p);
            let te = effective_tension(wall_tension(5e8, eps, nu, p), p);
            assert!((te - 3.5e5).abs() < 1e-8, "nu {nu}");
        }
    }

    #[test]
    fn paper_wall_tension_is_ea_strain() {
        let p = PressureTerms {
            external: 6.86e5,
            internal: 0.0,
            momentum: 0.0,
        };
        assert_eq!(wall_tension(5e8, 1e-3, 0.0, p), 5e5);
        // Empty pipe at the paper's bottom pin: p_e A_e ≈ 686 kN.
        let pe = external_pressure(1024.0, 9.81, -555.0) * std::f64::consts::PI * 0.396_f64.powi(2)
            / 4.0;
        assert!((pe - 686.6e3).abs() < 1e3, "{pe}");
    }
}
