//! Bending moment and shear from the discrete curvature (paper eqs. 14-19; Ghadimi 1988).
//!
//! At an interior node the riser turns by the angle φ between the tangents of its two
//! elements (positive counter-clockwise). The moment is M = EJ φ / l, l the mean
//! unstretched length of the two elements. The paper's chord form
//! R = 2 |t_k − t_i| / (L_k + L_i) = 2 sin(φ/2) / l differs from φ / l by a relative
//! φ²/24 (below 1e-4 on the paper's riser) and by the elements' strain; we use φ / l0
//! because then the shear forces below are exactly the gradient of the discrete bending
//! energy Σ ½ EJ φ² / l, so bending conserves energy (see docs/model.md).
//!
//! The shear on an element is Q = (M_end − M_start)/L (eq. 19), applied along the
//! element's left normal: +Q n on its end node and −Q n on its start node.

use crate::vec2::{outer, plus, scale, Mat2, Vec2};

/// Signed turning angle φ (rad) from unit tangent `incoming` to unit tangent `outgoing`.
///
/// With s = sin φ (cross product) and c = cos φ (dot product), φ = 2 atan(z) with
/// z = s / (1 + c) = tan(φ/2). For |z| ≤ 0.05 (|φ| ≤ 5.7°, the angles between the
/// elements of a riser in service) the Taylor series of atan to z¹¹ is exact to
/// rounding (the next term is z¹²/13 < 2e-17 relative) and several times cheaper than
/// `atan2`, which takes the rest.
pub fn turning_angle(incoming: Vec2, outgoing: Vec2) -> f64 {
    let (s, c) = (incoming.cross(outgoing), incoming.dot(outgoing));
    let z = s / (1.0 + c);
    if z.abs() <= 0.05 {
        let z2 = z * z;
        let series = 1.0
            - z2 * (1.0 / 3.0 - z2 * (1.0 / 5.0 - z2 * (1.0 / 7.0 - z2 * (1.0 / 9.0 - z2 / 11.0))));
        2.0 * z * series
    } else {
        s.atan2(c)
    }
}

/// Bending moment M = EJ φ / l, N m (eq. 14), with bending stiffness EJ (N m²), turning
/// angle φ (rad) and mean unstretched length l of the two elements (m).
pub fn bending_moment(bending_stiffness: f64, angle: f64, mean_length: f64) -> f64 {
    bending_stiffness * angle / mean_length
}

/// Shear force Q = (M_end − M_start) / L, N (eq. 19), of an element of stretched length
/// L (m) whose end nodes carry moments `m_start`, `m_end` (N m).
pub fn shear_force(m_start: f64, m_end: f64, length: f64) -> f64 {
    (m_end - m_start) / length
}

/// Tangent stiffness of the bending at one interior node, N/m: the 3×3 blocks
/// (nodes m − 1, m, m + 1) of the Hessian of the node's bending energy
/// E = ½ c φ² (c = EJ / l, N m; φ the turning angle, rad), whose gradient the moments and
/// shears of eqs. 14-19 are: K = c (∇φ ∇φᵀ + φ ∇²φ). φ = α_b − α_a for the direction
/// angles α of the incoming element a and outgoing element b; for an element d of
/// length L and unit tangent t (normal n), ∂α/∂d = n / L and
/// ∂²α/∂d² = −(n tᵀ + t nᵀ) / L².
pub fn bending_tangent(
    coefficient: f64,
    angle: f64,
    incoming: (Vec2, f64),
    outgoing: (Vec2, f64),
) -> [[Mat2; 3]; 3] {
    let grad = |(t, l): (Vec2, f64)| t.perp() * (1.0 / l);
    let hess = |(t, l): (Vec2, f64)| {
        let n = t.perp();
        scale(plus(outer(n, t), outer(t, n)), -1.0 / (l * l))
    };
    let (ga, gb) = (grad(incoming), grad(outgoing));
    let g = [ga, -ga - gb, gb];
    let mut k = [[[[0.0; 2]; 2]; 3]; 3];
    for (p, gp) in g.iter().enumerate() {
        for (q, gq) in g.iter().enumerate() {
            k[p][q] = scale(outer(*gp, *gq), coefficient);
        }
    }
    // ∇²α_b on (m, m + 1) with the pair pattern, minus ∇²α_a on (m − 1, m).
    for (first, h) in [
        (1, scale(hess(outgoing), coefficient * angle)),
        (0, scale(hess(incoming), -coefficient * angle)),
    ] {
        let (a, b) = (first, first + 1);
        k[a][a] = plus(k[a][a], h);
        k[b][b] = plus(k[b][b], h);
        k[a][b] = plus(k[a][b], scale(h, -1.0));
        k[b][a] = plus(k[b][a], scale(h, -1.0));
    }
    k
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_angle_series_matches_atan2() {
        for k in -300..=300 {
            let phi = k as f64 * 7e-4;
            let (a, b) = (
                Vec2::new(0.6, 0.8),
                Vec2::new(
                    0.6 * phi.cos() - 0.8 * phi.sin(),
                    0.6 * phi.sin() + 0.8 * phi.cos(),
                ),
            );
            let exact = a.cross(b).atan2(a.dot(b));
            assert!(
                (turning_angle(a, b) - exact).abs() <= 4.0 * f64::EPSILON * exact.abs().max(1e-300),
                "{phi}"
            );
        }
    }

    #[test]
    fn angle_sign_and_size() {
        let a = turning_angle(Vec2::new(1.0, 0.0), Vec2::new(0.0, 1.0));
        assert!((a - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        let t = Vec2::new(0.8, -0.6);
        assert!(turning_angle(Vec2::new(1.0, 0.0), t) < 0.0);
    }
}
