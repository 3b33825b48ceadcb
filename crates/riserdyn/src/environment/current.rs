//! A steady horizontal current, piecewise linear in elevation.

use crate::model::Current;

/// Horizontal current velocity (m/s) at elevation `y` (m): linear between the profile's
/// points, constant beyond its first (shallowest) and last (deepest) points.
pub fn current_velocity(current: &Current, y: f64) -> f64 {
    let p = &current.profile;
    let first = p[0];
    let last = p[p.len() - 1];
    if y >= first.0 {
        return first.1;
    }
    if y <= last.0 {
        return last.1;
    }
    for w in p.windows(2) {
        let ((y0, u0), (y1, u1)) = (w[0], w[1]);
        if y <= y0 && y >= y1 {
            return u0 + (u1 - u0) * (y - y0) / (y1 - y0);
        }
    }
    unreachable!("profile sorted by decreasing y (checked by Case::validate)")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_and_extends() {
        let c = Current {
            profile: vec![(0.0, 1.0), (-100.0, 0.5), (-500.0, 0.0)],
        };
        assert_eq!(current_velocity(&c, 5.0), 1.0);
        assert_eq!(current_velocity(&c, -50.0), 0.75);
        assert_eq!(current_velocity(&c, -300.0), 0.25);
        assert_eq!(current_velocity(&c, -900.0), 0.0);
    }
}
