//! What the simulation hands to its front ends at each output time.
//!
//! The library streams results through a [`Recorder`]: it never holds the history,
//! so a 3-hour storm needs no more memory than a 10-second run.

use crate::vec2::Vec2;

/// The riser's state and internal forces at one output time. Element quantities are
/// evaluated at the element's midpoint; node 0 is the lower pin, node N the upper one.
#[derive(Clone, Copy, Debug)]
pub struct Sample<'a> {
    /// Simulated time t, s.
    pub time: f64,
    /// Node positions (N + 1), m.
    pub positions: &'a [Vec2],
    /// Node velocities (N + 1), m/s.
    pub velocities: &'a [Vec2],
    /// Effective tension T_eff of each element (N), N (eq. 11).
    pub tension_effective: &'a [f64],
    /// Wall tension T_w of each element (N), N (eq. 10 with docs/model.md, "Axial: wall and effective tension").
    pub tension_wall: &'a [f64],
    /// Bending moment of each node (N + 1), N m (eq. 14; zero at the pins).
    pub bending_moment: &'a [f64],
    /// Internal pressure p_i of each element (N), Pa (zero without contents).
    pub internal_pressure: &'a [f64],
    /// Contents density ρ of each element (N), kg/m³ (zero without contents).
    pub contents_density: &'a [f64],
    /// Contents velocity U of each element (N), m/s (zero without contents).
    pub contents_velocity: &'a [f64],
    /// Force of the lower pin on the riser, N.
    pub bottom_reaction: Vec2,
    /// Force of the upper pin on the riser, N.
    pub top_reaction: Vec2,
    /// Water surface elevation η at the output position (`waves.elevation_x`, default
    /// the top pin's x), m (0 in calm water).
    pub wave_elevation: f64,
}

impl Sample<'_> {
    /// Effective tension of the top element, N.
    pub fn top_tension_effective(&self) -> f64 {
        *self.tension_effective.last().expect("at least one element")
    }

    /// Effective tension of the bottom element, N.
    pub fn bottom_tension_effective(&self) -> f64 {
        self.tension_effective[0]
    }

    /// Wall tension of the top element, N.
    pub fn top_tension_wall(&self) -> f64 {
        *self.tension_wall.last().expect("at least one element")
    }

    /// Wall tension of the bottom element, N.
    pub fn bottom_tension_wall(&self) -> f64 {
        self.tension_wall[0]
    }
}

/// Error type a recorder may return; the simulation stops and passes it on.
pub type RecordError = Box<dyn std::error::Error + Send + Sync>;

/// Receives the results as the run goes, one sample per output time, in time order;
/// the first sample is t = 0.
pub trait Recorder {
    /// Takes one output sample.
    fn record(&mut self, sample: &Sample<'_>) -> Result<(), RecordError>;
}

/// A recorder lent to another (beside it in a [`crate::post::collect::Tee`], say).
impl<R: Recorder + ?Sized> Recorder for &mut R {
    fn record(&mut self, sample: &Sample<'_>) -> Result<(), RecordError> {
        (**self).record(sample)
    }
}

/// An optional recorder: records when present.
impl<R: Recorder> Recorder for Option<R> {
    fn record(&mut self, sample: &Sample<'_>) -> Result<(), RecordError> {
        match self {
            Some(r) => r.record(sample),
            None => Ok(()),
        }
    }
}

/// Keeps every sample in memory: for tests and small runs.
#[derive(Clone, Debug, Default)]
pub struct MemoryRecorder {
    /// Output times, s.
    pub time: Vec<f64>,
    /// Node positions per output time, m.
    pub positions: Vec<Vec<Vec2>>,
    /// Node velocities per output time, m/s.
    pub velocities: Vec<Vec<Vec2>>,
    /// Element effective tensions per output time, N.
    pub tension_effective: Vec<Vec<f64>>,
    /// Element wall tensions per output time, N.
    pub tension_wall: Vec<Vec<f64>>,
    /// Nodal bending moments per output time, N m.
    pub bending_moment: Vec<Vec<f64>>,
    /// Lower pin reaction per output time, N.
    pub bottom_reaction: Vec<Vec2>,
    /// Upper pin reaction per output time, N.
    pub top_reaction: Vec<Vec2>,
}

impl Recorder for MemoryRecorder {
    fn record(&mut self, s: &Sample<'_>) -> Result<(), RecordError> {
        self.time.push(s.time);
        self.positions.push(s.positions.to_vec());
        self.velocities.push(s.velocities.to_vec());
        self.tension_effective.push(s.tension_effective.to_vec());
        self.tension_wall.push(s.tension_wall.to_vec());
        self.bending_moment.push(s.bending_moment.to_vec());
        self.bottom_reaction.push(s.bottom_reaction);
        self.top_reaction.push(s.top_reaction);
        Ok(())
    }
}

impl MemoryRecorder {
    /// Top effective tension history, N.
    pub fn top_tension(&self) -> Vec<f64> {
        self.tension_effective
            .iter()
            .map(|t| *t.last().unwrap())
            .collect()
    }

    /// Bottom effective tension history, N.
    pub fn bottom_tension(&self) -> Vec<f64> {
        self.tension_effective.iter().map(|t| t[0]).collect()
    }
}
