//! Morison loads normal to an element: drag and fluid inertia (paper eq. 13 and text;
//! Morison et al. 1950). Tangential drag is neglected, as in the paper; along the pipe
//! only the part of the Froude–Krylov force that the effective tension does not carry
//! ([`axial_froude_krylov_per_length`]).

use crate::vec2::{outer, scale, Mat2, Vec2};

/// Component of `v` normal to the unit tangent `t`: v − (v·t) t (paper eq. 4).
pub fn normal_component(v: Vec2, t: Vec2) -> Vec2 {
    v - t * v.dot(t)
}

/// Normal drag per unit length, N/m: ½ ρ_w C_d D_e |u_n| u_n (paper eq. 13), with
/// `relative` the velocity of the water relative to the pipe (m/s) and `tangent` the
/// pipe's unit tangent. In 2-D the normal relative velocity is u_n = w n with
/// n = t⊥ and w = (u − v)·n, so the drag is k |w| w n (k = ½ ρ_w C_d D_e): no square
/// root.
pub fn drag_per_length(
    water_density: f64,
    drag_coefficient: f64,
    diameter: f64,
    relative: Vec2,
    tangent: Vec2,
) -> Vec2 {
    let n = tangent.perp();
    let w = relative.dot(n);
    n * (0.5 * water_density * drag_coefficient * diameter * w.abs() * w)
}

/// Damping matrix of the normal drag per unit length, N s/m²: −∂/∂v of
/// [`drag_per_length`] for a node velocity v (the relative velocity is u − v). In 2-D
/// the normal relative velocity is w n with w = (u − v)·n, so the drag is
/// k |w| w n (k = ½ ρ_w C_d D_e) and its derivative 2 k |w| n nᵀ.
pub fn drag_tangent(
    water_density: f64,
    drag_coefficient: f64,
    diameter: f64,
    relative: Vec2,
    tangent: Vec2,
) -> Mat2 {
    let n = tangent.perp();
    let w = relative.dot(n);
    scale(
        outer(n, n),
        water_density * drag_coefficient * diameter * w.abs(),
    )
}

/// Normal fluid inertia per unit length, N/m: ρ_w C_m A_e a_n with C_m = 1 + C_a
/// (Froude–Krylov plus added mass of the water's own acceleration), `water_normal` the
/// water acceleration normal to the pipe (m/s²). The added mass of the pipe's own
/// acceleration is in the nodal mass matrix (eqs. 5-7).
pub fn inertia_per_length(
    water_density: f64,
    added_mass_coefficient: f64,
    outer_area: f64,
    water_normal: Vec2,
) -> Vec2 {
    water_normal * (water_density * (1.0 + added_mass_coefficient) * outer_area)
}

/// The axial Froude–Krylov force of the waves' dynamic pressure per unit length that
/// the effective-tension formulation leaves out, N/m: 2ν ρ_w A_e (a_w·t) t.
///
/// The pressure of the water on the pipe's lateral surface is the closed-surface force
/// (buoyancy and the full Froude–Krylov vector ρ_w A_e a_w) less the pressure on the
/// cut sections, which the effective tension T_eff = EA ε + (1 − 2ν) p A_e carries
/// (docs/model.md, "Axial: wall and effective tension"). With the hydrostatic p alone in T_eff and only the normal part of
/// the fluid inertia, what is missing along the pipe is ρ_w A_e a_t − (1 − 2ν) ρ_w A_e a_t
/// (since ∂p_d/∂s = −ρ_w a_t in linear waves) = 2ν ρ_w A_e a_t. Zero for ν = 0, the
/// paper's model, which is thus consistent as it stands; for ν = 0.5 this is the whole
/// axial Froude–Krylov force that MoorDyn and OrcaFlex apply (validation/README.md).
pub fn axial_froude_krylov_per_length(
    water_density: f64,
    outer_area: f64,
    poisson_ratio: f64,
    water_acceleration: Vec2,
    tangent: Vec2,
) -> Vec2 {
    tangent * (2.0 * poisson_ratio * water_density * outer_area * water_acceleration.dot(tangent))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axial_froude_krylov_completes_the_inertia_for_an_incompressible_wall() {
        // ν = 0.5: normal (C_a = 0) plus axial parts give the full ρ A a.
        let (t, a) = (Vec2::new(0.6, 0.8), Vec2::new(0.3, -1.1));
        let total = inertia_per_length(1024.0, 0.0, 0.12, normal_component(a, t))
            + axial_froude_krylov_per_length(1024.0, 0.12, 0.5, a, t);
        assert!((total - a * (1024.0 * 0.12)).norm() < 1e-12);
        assert_eq!(
            axial_froude_krylov_per_length(1024.0, 0.12, 0.0, a, t),
            Vec2::ZERO
        );
    }

    #[test]
    fn drag_tangent_is_the_derivative_of_the_drag() {
        let (t, u) = (Vec2::new(0.6, 0.8), Vec2::new(0.7, -0.2));
        let drag = |v: Vec2| drag_per_length(1024.0, 1.1, 0.4, u - v, t);
        let v = Vec2::new(0.1, 0.3);
        let c = drag_tangent(1024.0, 1.1, 0.4, u - v, t);
        let h = 1e-6;
        for (col, dv) in [Vec2::new(h, 0.0), Vec2::new(0.0, h)]
            .into_iter()
            .enumerate()
        {
            let d = (drag(v + dv) - drag(v - dv)) * (-0.5 / h);
            assert!((d.x - c[0][col]).abs() < 1e-5 && (d.y - c[1][col]).abs() < 1e-5);
        }
    }

    #[test]
    fn drag_is_normal_and_quadratic() {
        let t = Vec2::new(0.6, 0.8);
        let u = Vec2::new(1.0, 0.0);
        let f1 = drag_per_length(1024.0, 1.0, 0.4, u, t);
        assert!(f1.dot(t).abs() < 1e-12);
        let f2 = drag_per_length(1024.0, 1.0, 0.4, u * 2.0, t);
        assert!((f2.norm() / f1.norm() - 4.0).abs() < 1e-12);
        // ½ ρ Cd D |u_n| u_n with u_n = u − (u·t) t.
        let un = normal_component(u, t);
        assert!((f1 - un * (0.5 * 1024.0 * 0.4 * un.norm())).norm() < 1e-9);
        // Crossflow on a vertical pipe: ½ ρ Cd D u², along u.
        let f = drag_per_length(1024.0, 1.2, 0.4, u, Vec2::new(0.0, 1.0));
        assert!((f.x - 0.5 * 1024.0 * 1.2 * 0.4).abs() < 1e-9 && f.y == 0.0);
    }
}
