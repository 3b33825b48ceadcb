//! Statistics of series and of fields along the riser.

/// Mean, minimum, maximum and range (max − min) of a set of values, in their unit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Summary {
    /// Arithmetic mean.
    pub mean: f64,
    /// Smallest value.
    pub min: f64,
    /// Largest value.
    pub max: f64,
}

impl Summary {
    /// max − min.
    pub fn range(&self) -> f64 {
        self.max - self.min
    }
}

/// The summary of `values` (None when empty).
pub fn summarize(values: &[f64]) -> Option<Summary> {
    let mut acc = FieldStatistics::new(1);
    for &v in values {
        acc.add(&[v]);
    }
    acc.summary().pop()
}

/// Running mean, minimum and maximum of each entry of a field (per element or node),
/// updated one sample at a time: no history is kept. The mean is Welford's running
/// mean (Welford 1962), accurate for long records.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct FieldStatistics {
    count: u64,
    mean: Vec<f64>,
    // Before the first sample ±∞, which JSON has no number for.
    #[cfg_attr(feature = "serde", serde(with = "extended"))]
    min: Vec<f64>,
    #[cfg_attr(feature = "serde", serde(with = "extended"))]
    max: Vec<f64>,
}

/// Numbers including ±∞ and NaN: finite ones as themselves, the others as the strings
/// "inf", "-inf", "NaN".
#[cfg(feature = "serde")]
mod extended {
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    #[derive(Serialize, Deserialize)]
    #[serde(untagged)]
    enum Number {
        Finite(f64),
        Named(String),
    }

    pub fn serialize<S: Serializer>(v: &[f64], s: S) -> Result<S::Ok, S::Error> {
        v.iter()
            .map(|&x| {
                if x.is_finite() {
                    Number::Finite(x)
                } else {
                    Number::Named(x.to_string())
                }
            })
            .collect::<Vec<_>>()
            .serialize(s)
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<f64>, D::Error> {
        Vec::<Number>::deserialize(d)?
            .into_iter()
            .map(|n| match n {
                Number::Finite(x) => Ok(x),
                Number::Named(s) => s.parse().map_err(serde::de::Error::custom),
            })
            .collect()
    }
}

impl FieldStatistics {
    /// Statistics of a field with `len` entries.
    pub fn new(len: usize) -> Self {
        Self {
            count: 0,
            mean: vec![0.0; len],
            min: vec![f64::INFINITY; len],
            max: vec![f64::NEG_INFINITY; len],
        }
    }

    /// Adds one sample of the field (`values.len()` must be the field's length).
    pub fn add(&mut self, values: &[f64]) {
        assert_eq!(values.len(), self.mean.len(), "field length");
        self.count += 1;
        let inv = 1.0 / self.count as f64;
        for (i, &v) in values.iter().enumerate() {
            self.mean[i] += (v - self.mean[i]) * inv;
            self.min[i] = self.min[i].min(v);
            self.max[i] = self.max[i].max(v);
        }
    }

    /// Number of samples added.
    pub fn count(&self) -> u64 {
        self.count
    }

    /// Per-entry summaries (empty if no sample was added).
    pub fn summary(&self) -> Vec<Summary> {
        if self.count == 0 {
            return Vec::new();
        }
        (0..self.mean.len())
            .map(|i| Summary {
                mean: self.mean[i],
                min: self.min[i],
                max: self.max[i],
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn statistics_of_a_sine_over_whole_periods() {
        // 3 + 2 sin(2π t / 10) sampled over 4 periods: mean 3, min 1, max 5, range 4.
        let x: Vec<f64> = (0..4000)
            .map(|k| 3.0 + 2.0 * (2.0 * std::f64::consts::PI * k as f64 * 0.01 / 10.0).sin())
            .collect();
        let s = summarize(&x).unwrap();
        assert!((s.mean - 3.0).abs() < 1e-12);
        assert!((s.min - 1.0).abs() < 1e-9 && (s.max - 5.0).abs() < 1e-9);
        assert!((s.range() - 4.0).abs() < 1e-9);
        assert!(summarize(&[]).is_none());
    }

    #[test]
    fn field_statistics_per_entry() {
        let mut f = FieldStatistics::new(2);
        for k in 0..5 {
            f.add(&[k as f64, -(k as f64) * 2.0]);
        }
        let s = f.summary();
        assert_eq!((s[0].mean, s[0].min, s[0].max), (2.0, 0.0, 4.0));
        assert_eq!((s[1].mean, s[1].min, s[1].max), (-4.0, -8.0, 0.0));
        assert_eq!(f.count(), 5);
    }
}
