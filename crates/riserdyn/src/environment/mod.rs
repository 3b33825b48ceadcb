//! The sea around the riser: waves and current, combined into water kinematics.

pub mod current;
pub mod waves;

use crate::model::Case;
use crate::vec2::Vec2;
use current::current_velocity;
use waves::AiryWave;

/// Water particle kinematics from the case's waves and current.
#[derive(Clone, Debug)]
pub struct Environment {
    wave: Option<AiryWave>,
    current: Option<crate::model::Current>,
}

impl Environment {
    /// Builds the environment of `case` (still water when it has no waves or height 0).
    pub fn new(case: &Case) -> Self {
        let wave = case
            .waves
            .as_ref()
            .filter(|w| w.height > 0.0)
            .map(|w| AiryWave::new(w, case.sea.gravity, case.sea.depth));
        Self {
            wave,
            current: case.current.clone(),
        }
    }

    /// True when the water is still (no waves, no current).
    pub fn is_still(&self) -> bool {
        self.wave.is_none() && self.current.is_none()
    }

    /// Water velocity (m/s) and acceleration (m/s²) at `p` (m) and time `t` (s):
    /// the wave's plus the current's (steady, so it adds no acceleration).
    pub fn kinematics(&self, p: Vec2, t: f64) -> (Vec2, Vec2) {
        self.at_time(t).kinematics(p)
    }

    /// The environment frozen at time `t` (s), for evaluation at many points.
    pub fn at_time(&self, t: f64) -> EnvironmentAtTime<'_> {
        EnvironmentAtTime {
            wave: self.wave.as_ref().map(|w| w.at_time(t)),
            current: self.current.as_ref(),
        }
    }
}

/// The water kinematics at one instant.
#[derive(Clone, Copy, Debug)]
pub struct EnvironmentAtTime<'a> {
    wave: Option<waves::WaveAtTime<'a>>,
    current: Option<&'a crate::model::Current>,
}

impl EnvironmentAtTime<'_> {
    /// Water velocity (m/s) and acceleration (m/s²) at `p` (m).
    #[inline]
    pub fn kinematics(&self, p: Vec2) -> (Vec2, Vec2) {
        let (mut u, a) = match &self.wave {
            Some(w) => w.kinematics(p),
            None => (Vec2::ZERO, Vec2::ZERO),
        };
        if let Some(c) = self.current {
            u.x += current_velocity(c, p.y);
        }
        (u, a)
    }
}
