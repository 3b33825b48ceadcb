//! The part of a half element below the instantaneous water surface (docs/model.md,
//! "Free surface"): the fraction of its length that the buoyancy, the Morison loads and
//! the added mass act on.
//!
//! A node's share of an element is the half from the node to the element's midpoint.
//! Along it the height above the surface, h = y − η, is taken as linear: between the
//! node's h and the midpoint's, the mean of the two nodes' (the surface linear between
//! the nodes' positions). The wet part is cut exactly where that h is zero.

/// Height (m) of the midpoint of an element above the surface, from those of its two
/// nodes `h_a`, `h_b` (m).
#[inline]
pub fn midpoint_height(h_a: f64, h_b: f64) -> f64 {
    0.5 * (h_a + h_b)
}

/// Fraction (0 to 1) of a segment below the surface, when its height above the surface
/// goes linearly from `h_a` at one end to `h_b` at the other (m; negative: under
/// water). Continuous in both; 1 when the segment lies in the surface (h = 0 along it).
#[inline]
pub fn wet_fraction(h_a: f64, h_b: f64) -> f64 {
    if h_a <= 0.0 && h_b <= 0.0 {
        1.0
    } else if h_a >= 0.0 && h_b >= 0.0 {
        0.0
    } else {
        // One end above and one below: h_a − h_b is non-zero and of the sign of h_a.
        (-h_b.min(h_a)) / (h_a - h_b).abs()
    }
}

/// The derivatives (∂f/∂h_a, ∂f/∂h_b) of [`wet_fraction`] (1/m): zero unless the
/// surface cuts the segment, where f = −h_a/(h_b − h_a) when h_a < 0 < h_b, with
/// ∂f/∂h_a = −h_b/(h_b − h_a)² and ∂f/∂h_b = h_a/(h_b − h_a)², and
/// f = h_b/(h_b − h_a) when h_b < 0 < h_a, with the opposite derivatives.
#[inline]
pub fn wet_fraction_gradient(h_a: f64, h_b: f64) -> (f64, f64) {
    let sign = if h_a < 0.0 && h_b > 0.0 {
        1.0
    } else if h_a > 0.0 && h_b < 0.0 {
        -1.0
    } else {
        return (0.0, 0.0);
    };
    let d2 = (h_b - h_a) * (h_b - h_a);
    (-sign * h_b / d2, sign * h_a / d2)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fraction_of_a_cut_segment_is_where_the_line_meets_the_surface() {
        assert_eq!(wet_fraction(-2.0, -1.0), 1.0);
        assert_eq!(wet_fraction(0.5, 3.0), 0.0);
        // From 1 m under to 3 m above: the lower quarter is wet, either way round.
        assert_eq!(wet_fraction(-1.0, 3.0), 0.25);
        assert_eq!(wet_fraction(3.0, -1.0), 0.25);
        // Continuous where an end crosses the surface.
        assert!(wet_fraction(1e-12, 2.0) < 1e-11);
        assert!(wet_fraction(-1e-12, 2.0) < 1e-11);
        assert!((wet_fraction(-2.0, 1e-12) - 1.0).abs() < 1e-11);
        assert!((wet_fraction(-2.0, -1e-12) - 1.0).abs() < 1e-11);
    }

    #[test]
    fn gradient_is_the_derivative_of_the_fraction() {
        for (a, b) in [(-1.0, 3.0), (2.0, -0.7), (-0.2, 0.1)] {
            let (da, db) = wet_fraction_gradient(a, b);
            let h = 1e-7;
            let fa = (wet_fraction(a + h, b) - wet_fraction(a - h, b)) / (2.0 * h);
            let fb = (wet_fraction(a, b + h) - wet_fraction(a, b - h)) / (2.0 * h);
            assert!((da - fa).abs() < 1e-6 && (db - fb).abs() < 1e-6, "{a} {b}");
        }
        assert_eq!(wet_fraction_gradient(-1.0, -2.0), (0.0, 0.0));
    }
}
