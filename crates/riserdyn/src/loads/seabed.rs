//! Seabed contact: elastic normal reaction with optional damping, and regularised
//! Coulomb friction (paper eq. 23 and Fig. 5).

/// Normal (upward) seabed force on a node, N: k_s D_e δ l + c_s D_e (−ẏ) l while the
/// node penetrates (δ = y_b − y > 0), zero above the seabed; never negative (the soil
/// pushes, it does not pull). `tributary` l is the node's share of unstretched length (m),
/// `penetration` δ (m), `vertical_velocity` ẏ (m/s). Eq. 23 with the paper's e/d written
/// as a stiffness per unit length and per metre of penetration.
pub fn normal_reaction(
    stiffness: f64,
    damping: f64,
    diameter: f64,
    tributary: f64,
    penetration: f64,
    vertical_velocity: f64,
) -> f64 {
    if penetration <= 0.0 {
        return 0.0;
    }
    let elastic = stiffness * diameter * penetration * tributary;
    let viscous = -damping * diameter * vertical_velocity * tributary;
    (elastic + viscous).max(0.0)
}

/// Horizontal friction force on a node, N (paper Fig. 5): −μ R v_x / C_x while
/// |v_x| ≤ C_x, −μ R sign(v_x) beyond, with R the normal reaction (N), v_x the
/// horizontal node velocity (m/s) and C_x the regularisation velocity (m/s). The paper
/// scales by the node's submerged weight; we use the normal reaction, which equals it
/// for a node at rest on the seabed and vanishes smoothly as the node lifts off.
pub fn friction(
    coefficient: f64,
    normal: f64,
    horizontal_velocity: f64,
    friction_velocity: f64,
) -> f64 {
    let slip = (horizontal_velocity / friction_velocity).clamp(-1.0, 1.0);
    -coefficient * normal * slip
}

/// Stiffness (N/m) and damping (N s/m) of the normal reaction on the vertical while the
/// soil pushes (the reaction of [`normal_reaction`] is positive; zero otherwise):
/// −∂R/∂y = k_s D_e l and −∂R/∂ẏ = c_s D_e l, with the arguments of [`normal_reaction`].
pub fn normal_reaction_tangent(
    stiffness: f64,
    damping: f64,
    diameter: f64,
    tributary: f64,
) -> (f64, f64) {
    (
        stiffness * diameter * tributary,
        damping * diameter * tributary,
    )
}

/// The derivatives of [`friction`] F_x = −μ R s(v_x) as tangent entries: with the normal
/// reaction's tangent (k_R, c_R) of [`normal_reaction_tangent`], returns
/// (K_xy, C_xx, C_xy) = (−μ s k_R, μ R / C_x while sliding slower than C_x (else 0),
/// −μ s c_R), the entries of −∂F_x/∂y, −∂F_x/∂v_x and −∂F_x/∂v_y.
pub fn friction_tangent(
    coefficient: f64,
    normal: f64,
    normal_tangent: (f64, f64),
    horizontal_velocity: f64,
    friction_velocity: f64,
) -> (f64, f64, f64) {
    let slip = (horizontal_velocity / friction_velocity).clamp(-1.0, 1.0);
    let c_xx = if horizontal_velocity.abs() < friction_velocity {
        coefficient * normal / friction_velocity
    } else {
        0.0
    };
    (
        -coefficient * slip * normal_tangent.0,
        c_xx,
        -coefficient * slip * normal_tangent.1,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reaction_only_in_contact() {
        assert_eq!(normal_reaction(1e5, 0.0, 0.4, 10.0, -0.1, 0.0), 0.0);
        assert!((normal_reaction(1e5, 0.0, 0.4, 10.0, 0.01, 0.0) - 4000.0).abs() < 1e-9);
        // Damping resists downward motion, and never makes the soil pull.
        assert!(normal_reaction(1e5, 1e4, 0.4, 10.0, 0.01, -0.1) > 4000.0);
        assert_eq!(normal_reaction(1e5, 1e6, 0.4, 10.0, 0.01, 1.0), 0.0);
    }

    #[test]
    fn friction_saturates() {
        assert_eq!(friction(0.5, 100.0, 0.005, 0.01), -25.0);
        assert_eq!(friction(0.5, 100.0, 3.0, 0.01), -50.0);
        assert_eq!(friction(0.5, 100.0, -3.0, 0.01), 50.0);
    }
}
