//! The sea around the riser: waves and current, combined into water kinematics.

pub mod current;
pub mod irregular;
pub mod spectrum;
pub mod waves;

use crate::model::{Case, WaveKind};
use crate::vec2::Vec2;
use current::current_velocity;
use irregular::{IrregularWave, WaveCache};
use waves::AiryWave;

/// The waves of a case.
#[derive(Clone, Debug)]
pub enum Wave {
    /// One regular wave.
    Regular(AiryWave),
    /// An irregular sea.
    Irregular(IrregularWave),
}

impl Wave {
    /// Water surface elevation η (m) at horizontal position `x` (m) and time `t` (s).
    pub fn elevation(&self, x: f64, t: f64) -> f64 {
        match self {
            Wave::Regular(w) => w.elevation(x, t),
            Wave::Irregular(w) => w.elevation(x, t),
        }
    }
}

/// Water particle kinematics from the case's waves and current.
#[derive(Clone, Debug)]
pub struct Environment {
    wave: Option<Wave>,
    current: Option<crate::model::Current>,
}

impl Environment {
    /// Builds the environment of `case` (still water when it has no waves or they are
    /// calm).
    pub fn new(case: &Case) -> Self {
        let (g, d) = (case.sea.gravity, case.sea.depth);
        let wave = case
            .waves
            .as_ref()
            .filter(|w| !w.is_calm())
            .map(|w| match &w.kind {
                WaveKind::Regular { .. } => Wave::Regular(AiryWave::new(
                    &w.components()[0],
                    w.theory,
                    w.ramp,
                    w.stretching,
                    g,
                    d,
                )),
                WaveKind::Irregular(sea) => Wave::Irregular(IrregularWave::new(
                    sea,
                    w.theory,
                    w.ramp,
                    w.stretching,
                    g,
                    d,
                )),
            });
        Self {
            wave,
            current: case.current.clone(),
        }
    }

    /// A wave number k_e (rad/m) on whose scale the water changes with position: the
    /// kinematics and the surface elevation at two points δ apart differ by at most
    /// about k_e δ times their largest values. For the waves 3 k_max (k_max the largest
    /// wave number): the velocity gradient of a linear component is √2 k times its
    /// speed at most, times 1 + k a ≤ 1.44 under Wheeler stretching (the surface's own
    /// slope, k a below the breaking limit); for the current its largest shear over its
    /// largest speed (at least 1 cm/s).
    pub fn kinematics_wavenumber(&self) -> f64 {
        let waves = self.wave.as_ref().map_or(0.0, |w| match w {
            Wave::Regular(w) => w.wavenumber(),
            Wave::Irregular(w) => w.largest_wavenumber(),
        });
        let current = self.current.as_ref().map_or(0.0, |c| {
            let (shear, speed) = current::shear_and_speed(c);
            shear / speed.max(0.01)
        });
        3.0 * waves + current
    }

    /// True when the water is still (no waves, no current).
    pub fn is_still(&self) -> bool {
        self.wave.is_none() && self.current.is_none()
    }

    /// The waves (None: calm).
    pub fn wave(&self) -> Option<&Wave> {
        self.wave.as_ref()
    }

    /// Water surface elevation η (m) at horizontal position `x` (m) and time `t` (s);
    /// 0 in calm water.
    pub fn elevation(&self, x: f64, t: f64) -> f64 {
        self.wave.as_ref().map_or(0.0, |w| w.elevation(x, t))
    }

    /// The water at `p` (m) and time `t` (s) (see [`EnvironmentAtTime::water`]); an
    /// irregular sea's by its direct sum over the components.
    pub fn water(&self, p: Vec2, t: f64) -> Water {
        self.at_time(t).water(p)
    }

    /// The environment frozen at time `t` (s), for evaluation at many points.
    pub fn at_time(&self, t: f64) -> EnvironmentAtTime<'_> {
        EnvironmentAtTime {
            wave: self.wave.as_ref().map(|w| match w {
                Wave::Regular(w) => WaveNow::Regular(w.at_time(t)),
                Wave::Irregular(w) => WaveNow::Irregular(w, t),
            }),
            current: self.current.as_ref(),
        }
    }

    /// The water at time `t` (s) of the nodes at `pos` (m) whose indices are `nodes`
    /// (see [`EnvironmentAtTime::water`]): the kinematics into `out[i]` and the surface
    /// elevation into `surface[i]`; exact for a regular wave, by the fast evaluation of
    /// [`irregular`] (state kept in `cache`) for an irregular sea.
    pub fn node_kinematics(
        &self,
        t: f64,
        pos: &[Vec2],
        nodes: std::ops::Range<usize>,
        cache: &mut WaveCache,
        out: &mut [(Vec2, Vec2)],
        surface: &mut [f64],
    ) {
        match &self.wave {
            Some(Wave::Irregular(w)) => {
                w.node_kinematics(t, pos, nodes.clone(), cache, out, surface);
                self.add_current(pos, nodes, out, surface);
            }
            Some(Wave::Regular(w)) => {
                w.at_time(t).fill(
                    &pos[nodes.clone()],
                    &mut out[nodes.clone()],
                    &mut surface[nodes.clone()],
                );
                self.add_current(pos, nodes, out, surface);
            }
            None => {
                out[nodes.clone()].fill((Vec2::ZERO, Vec2::ZERO));
                surface[nodes.clone()].fill(0.0);
                self.add_current(pos, nodes, out, surface);
            }
        }
    }
}

impl Environment {
    /// Adds the current's velocity at each node of `nodes` (at its elevation, or the
    /// surface's above it) to `out`.
    fn add_current(
        &self,
        pos: &[Vec2],
        nodes: std::ops::Range<usize>,
        out: &mut [(Vec2, Vec2)],
        surface: &[f64],
    ) {
        let Some(c) = &self.current else { return };
        for ((o, p), eta) in out[nodes.clone()]
            .iter_mut()
            .zip(&pos[nodes.clone()])
            .zip(&surface[nodes])
        {
            o.0.x += current_velocity(c, below_surface(p.y, *eta));
        }
    }
}

/// The water at a point: the surface above or below it and the kinematics there.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Water {
    /// Surface elevation η above or below the point, m (0: still water).
    pub surface: f64,
    /// Water velocity, m/s.
    pub velocity: Vec2,
    /// Water acceleration, m/s².
    pub acceleration: Vec2,
}

/// The elevation `y` (m) of a point brought down to the surface `eta` (m) if above it;
/// NaN stays NaN.
#[inline]
fn below_surface(y: f64, eta: f64) -> f64 {
    if y > eta {
        eta
    } else {
        y
    }
}

/// A wave at one instant.
#[derive(Clone, Copy, Debug)]
enum WaveNow<'a> {
    Regular(waves::WaveAtTime<'a>),
    Irregular(&'a IrregularWave, f64),
}

/// The water kinematics at one instant.
#[derive(Clone, Copy, Debug)]
pub struct EnvironmentAtTime<'a> {
    wave: Option<WaveNow<'a>>,
    current: Option<&'a crate::model::Current>,
}

impl EnvironmentAtTime<'_> {
    /// The water at `p` (m): the surface elevation η above or below it, and the velocity
    /// (m/s) and acceleration (m/s²) there, the wave's by its stretching
    /// ([`waves::kinematics_elevation`]) plus the current's (steady, so it adds no
    /// acceleration) at p's elevation. Above the surface, those of the surface point
    /// below p: the nearest water, which a half element cut by the surface has.
    #[inline]
    pub fn water(&self, p: Vec2) -> Water {
        let (surface, mut velocity, acceleration) = match &self.wave {
            Some(WaveNow::Regular(w)) => w.water(p),
            Some(WaveNow::Irregular(w, t)) => w.water(p, *t),
            None => (0.0, Vec2::ZERO, Vec2::ZERO),
        };
        if let Some(c) = self.current {
            velocity.x += current_velocity(c, below_surface(p.y, surface));
        }
        Water {
            surface,
            velocity,
            acceleration,
        }
    }
}
