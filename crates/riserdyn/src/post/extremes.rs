//! The extremes along the riser over a run: per element the largest and smallest
//! effective tension, wall tension and bending moment (the mean of its end nodes', as
//! the fatigue's stresses take it, [`crate::post::fatigue`]), with the output times at
//! which they occur, kept as samples arrive (a [`Recorder`] of constant memory).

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
}

impl ExtremesRecorder {
    /// A recorder for a riser of `elements` elements.
    pub fn new(elements: usize) -> Self {
        Self {
            tension_effective: vec![Extreme::default(); elements],
            tension_wall: vec![Extreme::default(); elements],
            moment: vec![Extreme::default(); elements],
        }
    }
}

impl Recorder for ExtremesRecorder {
    fn record(&mut self, s: &Sample<'_>) -> Result<(), RecordError> {
        let t = s.time;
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
}
