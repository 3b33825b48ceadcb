//! A recorder that keeps what a study reports, as the run goes: the end tension
//! histories, the statistics of tension and moment along the riser after a start-up
//! time, and the configuration at chosen times.

use crate::output::{RecordError, Recorder, Sample};
use crate::post::stats::FieldStatistics;
use crate::vec2::Vec2;

/// Collected results of one run.
#[derive(Clone, Debug)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Collector {
    /// Samples before this time (s) do not enter the field statistics (start-up).
    pub start_up: f64,
    /// Output times, s.
    pub time: Vec<f64>,
    /// Top element effective tension, N.
    pub top_tension: Vec<f64>,
    /// Bottom element effective tension, N.
    pub bottom_tension: Vec<f64>,
    /// Top element wall tension, N.
    pub top_tension_wall: Vec<f64>,
    /// Magnitude of the top pin's force on the riser (the hang-off load), N.
    pub top_reaction: Vec<f64>,
    /// Effective tension per element after the start-up, N.
    pub tension: FieldStatistics,
    /// Bending moment per node after the start-up, N m.
    pub moment: FieldStatistics,
    /// Requested configuration times, s, and the configuration recorded nearest each.
    pub snapshot_times: Vec<f64>,
    /// (time, node positions) for each requested time reached.
    pub snapshots: Vec<(f64, Vec<Vec2>)>,
}

impl Collector {
    /// Collects from a riser of `elements` elements, statistics after `start_up` s,
    /// configurations at (the first output at or after) each of `snapshot_times`.
    pub fn new(elements: usize, start_up: f64, snapshot_times: Vec<f64>) -> Self {
        Self {
            start_up,
            time: Vec::new(),
            top_tension: Vec::new(),
            bottom_tension: Vec::new(),
            top_tension_wall: Vec::new(),
            top_reaction: Vec::new(),
            tension: FieldStatistics::new(elements),
            moment: FieldStatistics::new(elements + 1),
            snapshot_times,
            snapshots: Vec::new(),
        }
    }
}

impl Recorder for Collector {
    fn record(&mut self, s: &Sample<'_>) -> Result<(), RecordError> {
        self.time.push(s.time);
        self.top_tension.push(s.top_tension_effective());
        self.bottom_tension.push(s.bottom_tension_effective());
        self.top_tension_wall.push(s.top_tension_wall());
        self.top_reaction.push(s.top_reaction.norm());
        if s.time >= self.start_up {
            self.tension.add(s.tension_effective);
            self.moment.add(s.bending_moment);
        }
        let taken = self.snapshots.len();
        if let Some(&want) = self.snapshot_times.get(taken) {
            if s.time >= want - 1e-9 {
                self.snapshots.push((s.time, s.positions.to_vec()));
            }
        }
        Ok(())
    }
}

/// Passes each sample to two recorders in turn.
pub struct Tee<A, B>(pub A, pub B);

impl<A: Recorder, B: Recorder> Recorder for Tee<A, B> {
    fn record(&mut self, s: &Sample<'_>) -> Result<(), RecordError> {
        self.0.record(s)?;
        self.1.record(s)
    }
}
