//! Rainflow cycle counting after ASTM E1049-85 (2011), §5.4.4, streamed: samples go in
//! one at a time ([`Rainflow::push`]) and each cycle comes out as soon as it closes, so
//! that a long run keeps only the open reversals of each signal, not its history.
//!
//! The series is first reduced to its reversals (points where the slope changes sign;
//! repeated values are one point; the first and last samples count as reversals). With
//! X the range of the last two reversals and Y that of the two before, while X ≥ Y: if
//! Y contains the series' first point it counts as half a cycle and that point is
//! dropped; otherwise Y counts as one cycle and its two points are dropped. At the end
//! every range left between consecutive reversals (the residue) counts as half a cycle.
//! This is the algorithm, reversal rules and output (range, mean, count 1 or ½) of the
//! Python `rainflow` package, against which validation/rainflow.py checks it.

use std::collections::VecDeque;

/// A counted cycle or half cycle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cycle {
    /// Range: the absolute difference of its two reversals (the signal's unit).
    pub range: f64,
    /// Mean of its two reversals.
    pub mean: f64,
    /// 1 for a full cycle, 0.5 for a half cycle.
    pub count: f64,
}

impl Cycle {
    fn between(a: f64, b: f64, count: f64) -> Self {
        Self {
            range: (a - b).abs(),
            mean: 0.5 * (a + b),
            count,
        }
    }
}

/// A streaming rainflow counter of one signal.
#[derive(Clone, Debug, Default)]
pub struct Rainflow {
    /// Samples pushed so far.
    samples: u64,
    /// The first sample.
    first: f64,
    /// The last distinct sample, and the slope from the one before it (0 while the
    /// series has not moved).
    last: f64,
    slope: f64,
    /// Reversals not yet closed into cycles.
    open: VecDeque<f64>,
}

impl Rainflow {
    /// A counter with no samples.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds the next sample `x`; `cycle` receives every cycle it closes.
    pub fn push(&mut self, x: f64, mut cycle: impl FnMut(Cycle)) {
        match self.samples {
            0 => self.first = x,
            1 => {
                (self.last, self.slope) = (x, x - self.first);
                let first = self.first;
                self.reversal(first, &mut cycle);
            }
            _ => {
                if x != self.last {
                    let slope = x - self.last;
                    if self.slope * slope < 0.0 {
                        let turning = self.last;
                        self.reversal(turning, &mut cycle);
                    }
                    (self.last, self.slope) = (x, slope);
                }
            }
        }
        self.samples += 1;
    }

    /// Ends the series: the last sample is a reversal, and the residue counts as half
    /// cycles, all given to `cycle`. A series of fewer than two samples has no cycles.
    pub fn finish(mut self, mut cycle: impl FnMut(Cycle)) {
        if self.samples < 2 {
            return;
        }
        let last = self.last;
        self.reversal(last, &mut cycle);
        while self.open.len() > 1 {
            let a = self.open.pop_front().expect("two or more");
            cycle(Cycle::between(a, self.open[0], 0.5));
        }
    }

    /// Reversals not yet closed (what the counter holds in memory).
    pub fn open_reversals(&self) -> usize {
        self.open.len()
    }

    /// Adds reversal `r` and counts the cycles it closes (the three-point rule).
    fn reversal(&mut self, r: f64, cycle: &mut impl FnMut(Cycle)) {
        let open = &mut self.open;
        open.push_back(r);
        while open.len() >= 3 {
            let n = open.len();
            let (x1, x2, x3) = (open[n - 3], open[n - 2], open[n - 1]);
            if (x3 - x2).abs() < (x2 - x1).abs() {
                break;
            }
            if n == 3 {
                // Y holds the series' first point: half a cycle, and that point goes.
                cycle(Cycle::between(x1, x2, 0.5));
                open.pop_front();
            } else {
                cycle(Cycle::between(x1, x2, 1.0));
                open.truncate(n - 3);
                open.push_back(x3);
            }
        }
    }
}

/// Every cycle of `series` in the order counted (streamed or not, the same).
pub fn cycles(series: &[f64]) -> Vec<Cycle> {
    let mut counter = Rainflow::new();
    let mut out = Vec::new();
    for &x in series {
        counter.push(x, |c| out.push(c));
    }
    counter.finish(|c| out.push(c));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ranges(series: &[f64]) -> Vec<(f64, f64)> {
        cycles(series).iter().map(|c| (c.range, c.count)).collect()
    }

    #[test]
    fn astm_e1049_example() {
        // ASTM E1049-85 (2011), the example of §5.4.4 (Fig. 6): the series -2, 1, -3, 5,
        // -1, 3, -4, 4, -2 counts ranges 3 (½), 4 (1½), 6 (½), 8 (1) and 9 (½).
        let c = ranges(&[-2.0, 1.0, -3.0, 5.0, -1.0, 3.0, -4.0, 4.0, -2.0]);
        let mut by_range = std::collections::BTreeMap::new();
        for (r, n) in c {
            *by_range.entry(r as i64).or_insert(0.0) += n;
        }
        let expected = [(3, 0.5), (4, 1.5), (6, 0.5), (8, 1.0), (9, 0.5)];
        assert_eq!(by_range.into_iter().collect::<Vec<_>>(), expected);
    }

    #[test]
    fn edge_cases() {
        assert!(ranges(&[]).is_empty());
        assert!(ranges(&[1.0]).is_empty());
        assert_eq!(ranges(&[1.0, 1.0]), [(0.0, 0.5)]);
        assert_eq!(ranges(&[0.0, 1.0, 2.0, 3.0]), [(3.0, 0.5)]);
        // Plateaus are one point; the inner cycle closes first, the residue's two
        // half cycles come at the end.
        assert_eq!(
            ranges(&[0.0, 2.0, 2.0, 2.0, 1.0, 1.0, 2.0, 0.0]),
            [(1.0, 1.0), (2.0, 0.5), (2.0, 0.5)]
        );
    }

    #[test]
    fn memory_stays_flat_over_a_long_random_signal() {
        // A million samples of noise (sums of four uniforms): the counter holds only the
        // open reversals of the residue, a few dozen, however long the series.
        let mut state = 0x2545_f491_4f6c_dd1d_u64;
        let mut uniform = || {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut counter = Rainflow::new();
        let (mut most, mut counted) = (0, 0.0);
        for _ in 0..1_000_000 {
            let x = uniform() + uniform() + uniform() + uniform();
            counter.push(x, |c| counted += c.count);
            most = most.max(counter.open_reversals());
        }
        assert!(most < 64, "{most} open reversals");
        assert!(counted > 300_000.0, "{counted}");
    }
}
