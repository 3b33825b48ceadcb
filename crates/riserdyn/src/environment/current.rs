//! A steady horizontal current, piecewise linear in elevation.

use crate::model::Current;

/// Horizontal current velocity (m/s) at elevation `y` (m): linear between the profile's
/// points, constant beyond its first (shallowest) and last (deepest) points. NaN at a
/// NaN elevation (a diverged state), which the integrator then reports.
pub fn current_velocity(current: &Current, y: f64) -> f64 {
    if y.is_nan() {
        return f64::NAN;
    }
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

/// The profile's largest shear |du/dy| (1/s) and largest speed |u| (m/s).
pub fn shear_and_speed(current: &Current) -> (f64, f64) {
    let p = &current.profile;
    let shear = p
        .windows(2)
        .map(|w| ((w[1].1 - w[0].1) / (w[1].0 - w[0].0)).abs())
        .fold(0.0, f64::max);
    let speed = p.iter().map(|(_, u)| u.abs()).fold(0.0, f64::max);
    (shear, speed)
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

    /// A diverged state's NaN elevation gives NaN for the integrator to report; it
    /// matched no interval of the profile and reached `unreachable!` (found by
    /// crates/riserdyn-io/tests/properties.rs: `current.profile=[[-1e2, 1e308]]`).
    #[test]
    fn nan_elevation_gives_nan() {
        for profile in [vec![(-100.0, 1e308)], vec![(0.0, 1.0), (-100.0, 0.5)]] {
            let c = Current { profile };
            assert!(current_velocity(&c, f64::NAN).is_nan());
            assert!(current_velocity(&c, f64::INFINITY).is_finite());
            assert!(current_velocity(&c, f64::NEG_INFINITY).is_finite());
        }
    }
}
