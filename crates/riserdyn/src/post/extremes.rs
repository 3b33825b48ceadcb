//! The extremes along the riser over a run: per element the largest and smallest
//! effective tension, wall tension and bending moment (the mean of its end nodes', as
//! the fatigue's stresses take it, [`crate::post::fatigue`]), with the output times at
//! which they occur, kept as samples arrive (a [`Recorder`] of constant memory), over
//! the samples from a start time on (the case's `extremes.start_time`: the start-up
//! left out, as OrcaFlex leaves out its build-up stage).

use crate::output::{RecordError, Recorder, Sample};

/// The largest and smallest value of a quantity and when they occurred.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Extreme {
    /// Largest value.
    pub max: f64,
    /// Time of the largest value (its first occurrence), s.
    pub time_of_max: f64,
    /// Smallest value.
    pub min: f64,
    /// Time of the smallest value (its first occurrence), s.
    pub time_of_min: f64,
}

impl Default for Extreme {
    /// No value yet: max −∞ and min +∞, times NaN.
    fn default() -> Self {
        Self {
            max: f64::NEG_INFINITY,
            time_of_max: f64::NAN,
            min: f64::INFINITY,
            time_of_min: f64::NAN,
        }
    }
}

impl Extreme {
    /// Takes value `v` at time `t` (s). A NaN value changes nothing.
    pub fn update(&mut self, v: f64, t: f64) {
        if v > self.max {
            (self.max, self.time_of_max) = (v, t);
        }
        if v < self.min {
            (self.min, self.time_of_min) = (v, t);
        }
    }
}

/// Per element the extremes of the effective tension (N), the wall tension (N) and the
/// midpoint bending moment (N m).
#[derive(Clone, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ExtremesRecorder {
    /// Effective tension of each element, N.
    pub tension_effective: Vec<Extreme>,
    /// Wall tension of each element, N.
    pub tension_wall: Vec<Extreme>,
    /// Bending moment at each element's midpoint, N m.
    pub moment: Vec<Extreme>,
    /// Samples before this time are left out, s.
    pub start_time: f64,
}

impl ExtremesRecorder {
    /// A recorder for a riser of `elements` elements, of the samples from `start_time`
    /// (s) on.
    pub fn new(elements: usize, start_time: f64) -> Self {
        Self {
            tension_effective: vec![Extreme::default(); elements],
            tension_wall: vec![Extreme::default(); elements],
            moment: vec![Extreme::default(); elements],
            start_time,
        }
    }
}

impl Recorder for ExtremesRecorder {
    fn record(&mut self, s: &Sample<'_>) -> Result<(), RecordError> {
        let t = s.time;
        if t < self.start_time {
            return Ok(());
        }
        for (e, &v) in self.tension_effective.iter_mut().zip(s.tension_effective) {
            e.update(v, t);
        }
        for (e, &v) in self.tension_wall.iter_mut().zip(s.tension_wall) {
            e.update(v, t);
        }
        for (e, m) in self.moment.iter_mut().zip(s.bending_moment.windows(2)) {
            e.update(0.5 * (m[0] + m[1]), t);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn extremes_and_their_first_times() {
        let mut e = Extreme::default();
        for (t, v) in [
            (0.0, 1.0),
            (1.0, 3.0),
            (2.0, -2.0),
            (3.0, 3.0),
            (4.0, f64::NAN),
            (5.0, -2.0),
        ] {
            e.update(v, t);
        }
        assert_eq!(
            (e.max, e.time_of_max, e.min, e.time_of_min),
            (3.0, 1.0, -2.0, 2.0)
        );
    }

    #[test]
    fn samples_before_the_start_time_are_left_out() {
        let mut x = ExtremesRecorder::new(1, 2.0);
        let positions = [crate::Vec2::new(0.0, 0.0); 2];
        for (t, tension) in [(0.0, 9.0), (1.0, -9.0), (2.0, 1.0), (3.0, 2.0)] {
            let values = [tension];
            let moments = [0.0, 0.0];
            let sample = Sample {
                time: t,
                positions: &positions,
                velocities: &positions,
                tension_effective: &values,
                tension_wall: &values,
                bending_moment: &moments,
                internal_pressure: &[0.0],
                contents_density: &[0.0],
                contents_velocity: &[0.0],
                bottom_reaction: crate::Vec2::new(0.0, 0.0),
                top_reaction: crate::Vec2::new(0.0, 0.0),
                wave_elevation: 0.0,
            };
            x.record(&sample).unwrap();
        }
        let e = x.tension_effective[0];
        assert_eq!(
            (e.max, e.time_of_max, e.min, e.time_of_min),
            (2.0, 3.0, 1.0, 2.0)
        );
    }
}
