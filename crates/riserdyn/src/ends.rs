//! The pins' prescribed paths: fixed, a harmonic motion about the mean position
//! with a smooth build-up, r(t) = r0 + ρ(t) A sin(Ω t + φ), Ω = 2π / period, ρ the
//! ramp of [`crate::environment::waves::ramp_factor`], or carried by a vessel
//! ([`crate::vessel`]).

use crate::environment::waves::ramp_factor;
use crate::model::HarmonicMotion;
use crate::vec2::Vec2;
use crate::vessel::VesselPath;

/// Position, velocity and acceleration of a pin at one instant (m, m/s, m/s²).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PinState {
    /// Position, m.
    pub position: Vec2,
    /// Velocity, m/s.
    pub velocity: Vec2,
    /// Acceleration, m/s².
    pub acceleration: Vec2,
}

/// The path of one pin.
#[derive(Clone, Debug, PartialEq)]
pub struct PinPath {
    /// Mean position, m.
    pub mean: Vec2,
    /// Harmonic motion about it (None: fixed).
    pub motion: Option<HarmonicMotion>,
    /// The vessel carrying the pin at `mean` (None: not carried).
    pub vessel: Option<std::sync::Arc<VesselPath>>,
}

impl PinPath {
    /// The pin's state at time `t` (s), derivatives exact (product rule on ramp × sine).
    pub fn at(&self, t: f64) -> PinState {
        if let Some(v) = &self.vessel {
            let [position, velocity, acceleration] = v.carry(self.mean, t);
            return PinState {
                position,
                velocity,
                acceleration,
            };
        }
        let Some(m) = &self.motion else {
            return PinState {
                position: self.mean,
                ..PinState::default()
            };
        };
        let w = 2.0 * std::f64::consts::PI / m.period;
        let (r, dr, ddr) = ramp_factor(t, m.ramp);
        let (s, c) = (w * t + m.phase).sin_cos();
        PinState {
            position: self.mean + m.amplitude * (r * s),
            velocity: m.amplitude * (dr * s + r * w * c),
            acceleration: m.amplitude * (ddr * s + 2.0 * dr * w * c - r * w * w * s),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivatives_match_finite_differences() {
        let path = PinPath {
            mean: Vec2::new(1200.0, -5.0),
            motion: Some(HarmonicMotion {
                amplitude: Vec2::new(3.0, 1.5),
                period: 10.0,
                phase: 0.4,
                ramp: 20.0,
            }),
            vessel: None,
        };
        for t in [1e-3, 3.0, 19.9, 25.0] {
            let h = 1e-5;
            let (a, b) = (path.at(t + h), path.at(t - h));
            let dt = 2.0 * h;
            let s = path.at(t);
            assert!(((a.position - b.position) * (1.0 / dt) - s.velocity).norm() < 1e-7);
            assert!(((a.velocity - b.velocity) * (1.0 / dt) - s.acceleration).norm() < 1e-6);
        }
        assert_eq!(path.at(0.0).position, path.mean);
        let late = path.at(31.0);
        let expect = Vec2::new(1200.0, -5.0)
            + Vec2::new(3.0, 1.5) * (0.2 * std::f64::consts::PI * 31.0 + 0.4).sin();
        assert!((late.position - expect).norm() < 1e-12);
    }
}
