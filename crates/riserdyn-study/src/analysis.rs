//! The numbers of one case of a study, computed from its outcome over the samples from
//! the start-up on, cut to whole wave periods (the analysis window): the spectral lines
//! of the forcing, peaks, the broadband fraction, statistics of the end tensions, the
//! touchdown and the bending moment's jump there ([`analyse`]); and the slug line of
//! any collected history ([`slug_line`], [`line_of`]).

use riserdyn::post::spectrum::{amplitude_spectrum, peaks, welch_psd, Peak, Spectrum};
use riserdyn::post::stats::{summarize, Summary};
use riserdyn::vec2::Vec2;

use crate::study::{CaseOutcome, StudyOutcome};

/// Newtons per kilonewton (the report's unit of force; kN m for moments).
pub const N_PER_KN: f64 = 1e3;
/// Spectral peaks listed per case.
pub const PEAKS: usize = 3;
/// Peaks are looked for above this frequency, Hz (below it: the start-up's slow decay).
pub const PEAK_MIN_FREQUENCY: f64 = 0.02;
/// Peaks closer than this to a larger one are not listed, Hz.
pub const PEAK_SEPARATION: f64 = 0.02;
/// A spectral line is present when its amplitude is at least this many times the median
/// amplitude of its neighbourhood.
pub const LINE_PROMINENCE: f64 = 10.0;
/// The neighbourhood of a line: frequencies within this of it (the line's own ±3 bins
/// excepted), Hz.
pub const NEIGHBOURHOOD: f64 = 0.1;
/// Broadband fraction: a Welch bin is part of a line when it exceeds this many times the
/// median density within ±`LINE_WINDOW` Hz; the line takes its ±2 bins (Hann main lobe).
pub const LINE_FACTOR: f64 = 10.0;
pub const LINE_WINDOW: f64 = 0.25;
/// A node is off the seabed when it is more than this above it, m.
pub const TOUCHDOWN_TOLERANCE: f64 = 0.01;
/// The touchdown region for the bending-moment gradient: within this of the touchdown, m.
pub const TOUCHDOWN_REGION: f64 = 50.0;

/// A forcing frequency looked for in the top tension's amplitude spectrum.
#[derive(Clone, Debug, PartialEq)]
pub struct Line {
    /// What forces it (wave, 2× wave, slug).
    pub what: String,
    /// Frequency, Hz.
    pub frequency: f64,
    /// Largest amplitude within ±1 bin of it, kN.
    pub amplitude: f64,
    /// Amplitude over the median amplitude of its neighbourhood.
    pub prominence: f64,
    /// It is one of the listed largest peaks.
    pub in_peaks: bool,
}

/// What the report says about one case.
#[derive(Clone, Debug)]
pub struct CaseNumbers {
    /// Top and bottom effective tension over the analysis window, kN.
    pub top: Option<Summary>,
    /// See `top`.
    pub bottom: Option<Summary>,
    /// Amplitude spectra of the top and bottom tension over the window, kN.
    pub top_spectrum: Spectrum,
    /// See `top_spectrum`.
    pub bottom_spectrum: Spectrum,
    /// The largest peaks of the top tension's spectrum, kN.
    pub peaks: Vec<Peak>,
    /// The forcing frequencies: (what, Hz), the wave's first harmonic included.
    pub expected: Vec<(String, f64)>,
    /// The top tension's spectrum at each expected frequency.
    pub lines: Vec<Line>,
    /// Fraction of the top tension's variance outside spectral lines.
    pub broadband: Option<f64>,
    /// RMS of the top tension minus its wave-period phase average, kN.
    pub wave_residual: Option<f64>,
    /// Largest max − min effective tension along the riser, kN, and where (arc length, m).
    pub tension_range: Option<(f64, f64)>,
    /// The same beyond the touchdown (the suspended part; the whole riser when free
    /// hanging).
    pub tension_range_suspended: Option<(f64, f64)>,
    /// Largest max − min bending moment along the riser, kN m, and where (m).
    pub moment_range: Option<(f64, f64)>,
    /// Largest mean effective tension along the riser, kN.
    pub mean_tension_max: Option<f64>,
    /// Largest |mean bending moment| along the riser, kN m.
    pub mean_moment_max: Option<f64>,
    /// Arc length of the first node off the seabed in the last configuration, m.
    pub touchdown: Option<f64>,
    /// Largest |dM/ds| of the mean moment within the touchdown region and elsewhere
    /// (end elements excepted), kN m / m.
    pub moment_gradient: Option<(f64, f64)>,
    /// Largest node displacement between the first and the last configuration, m.
    pub displacement: Option<f64>,
}

/// The median of `v` (None if empty); reorders `v`.
fn median(v: &mut [f64]) -> Option<f64> {
    if v.is_empty() {
        return None;
    }
    v.sort_by(f64::total_cmp);
    Some(v[v.len() / 2])
}

/// The amplitude of `s` at `f` (largest value within ±1 bin) and its prominence (over the
/// median value within ±`NEIGHBOURHOOD` Hz, ±3 bins and the zero bin excepted).
pub fn line_at(s: &Spectrum, f: f64) -> Option<(f64, f64)> {
    let df = *s.frequency.get(1)?;
    let k0 = (f / df).round() as usize;
    if k0 + 1 >= s.value.len() {
        return None;
    }
    let amplitude = s.value[k0.saturating_sub(1)..=k0 + 1]
        .iter()
        .fold(0.0f64, |a, &b| a.max(b));
    let w = ((NEIGHBOURHOOD / df).round() as usize).max(4);
    let mut around: Vec<f64> = (k0.saturating_sub(w).max(1)..=(k0 + w).min(s.value.len() - 1))
        .filter(|k| k.abs_diff(k0) > 3)
        .map(|k| s.value[k])
        .collect();
    let background = median(&mut around)?;
    Some((amplitude, amplitude / background))
}

/// The fraction of the variance in a power spectral density that is not in lines: a bin
/// is a line's when it exceeds `LINE_FACTOR` times the median within ±`LINE_WINDOW` Hz,
/// with its ±2 neighbours; the zero bin is left out.
pub fn broadband_fraction(psd: &Spectrum) -> Option<f64> {
    let v = &psd.value;
    let df = *psd.frequency.get(1)?;
    let n = v.len();
    let w = ((LINE_WINDOW / df).round() as usize).max(3);
    let mut line = vec![false; n];
    for k in 1..n {
        let mut around = v[k.saturating_sub(w).max(1)..=(k + w).min(n - 1)].to_vec();
        if v[k] > LINE_FACTOR * median(&mut around)? {
            line[k.saturating_sub(2).max(1)..=(k + 2).min(n - 1)].fill(true);
        }
    }
    let total: f64 = v[1..].iter().sum();
    let lines: f64 = (1..n).filter(|&k| line[k]).map(|k| v[k]).sum();
    (total > 0.0).then(|| 1.0 - lines / total)
}

/// RMS of `x` minus its phase average over whole periods of `period` samples.
pub fn periodic_residual_rms(x: &[f64], period: usize) -> f64 {
    let mut sum = vec![0.0; period];
    let mut count = vec![0usize; period];
    for (i, v) in x.iter().enumerate() {
        sum[i % period] += v;
        count[i % period] += 1;
    }
    let r2: f64 = x
        .iter()
        .enumerate()
        .map(|(i, v)| (v - sum[i % period] / count[i % period] as f64).powi(2))
        .sum();
    (r2 / x.len() as f64).sqrt()
}

/// Arc length (m) of the first node more than `TOUCHDOWN_TOLERANCE` above a seabed at
/// `depth`, counting from the lower pin; None when the riser does not reach it.
pub fn touchdown(positions: &[Vec2], arc: &[f64], depth: f64) -> Option<f64> {
    let level = -depth + TOUCHDOWN_TOLERANCE;
    if positions.first()?.y > level {
        return None;
    }
    positions
        .iter()
        .position(|p| p.y > level)
        .and_then(|k| arc.get(k).copied())
}

/// Largest |dM/ds| of `moment` (at the nodes' arc lengths `arc`) within
/// `TOUCHDOWN_REGION` of `td` and elsewhere, the two end elements left out.
pub fn moment_gradient(arc: &[f64], moment: &[f64], td: f64) -> Option<(f64, f64)> {
    let n = arc.len().min(moment.len());
    let (mut near, mut far) = (None::<f64>, None::<f64>);
    for k in 1..n.saturating_sub(2) {
        let g = ((moment[k + 1] - moment[k]) / (arc[k + 1] - arc[k])).abs();
        let mid = 0.5 * (arc[k] + arc[k + 1]);
        let slot = if (mid - td).abs() <= TOUCHDOWN_REGION {
            &mut near
        } else {
            &mut far
        };
        *slot = Some(slot.map_or(g, |v| v.max(g)));
    }
    Some((near?, far?))
}

/// Samples per wave period when the output interval divides it.
fn wave_period_samples(c: &CaseOutcome, dt: f64) -> Option<usize> {
    let period = c.case.waves.as_ref()?.regular_period()?;
    let p = (period / dt).round();
    (p >= 2.0 && (p * dt - period).abs() < 1e-6 * period).then_some(p as usize)
}

/// The largest value of `f(summary)` along the riser and where (at `arc`).
fn largest(arc: &[f64], s: &[Summary], f: impl Fn(&Summary) -> f64) -> Option<(f64, f64)> {
    arc.iter()
        .zip(s)
        .map(|(a, s)| (f(s), *a))
        .max_by(|a, b| a.0.total_cmp(&b.0))
}

/// The numbers of one case, over the samples from `start_up` on.
pub fn analyse(c: &CaseOutcome, start_up: f64) -> CaseNumbers {
    let col = &c.collected;
    let t = &col.time;
    let dt = if t.len() >= 2 {
        t[1] - t[0]
    } else {
        c.case.simulation.output_interval
    };
    let period = wave_period_samples(c, dt);
    let first = t
        .iter()
        .position(|&v| v >= start_up - 1e-9)
        .unwrap_or(t.len());
    let mut n = t.len() - first;
    if let Some(p) = period.filter(|&p| n >= p) {
        n = n / p * p;
    }
    let kn = |x: &[f64]| -> Vec<f64> { x[first..first + n].iter().map(|v| v / N_PER_KN).collect() };
    let (top, bottom) = (kn(&col.top_tension), kn(&col.bottom_tension));
    let spectrum = |x: &[f64]| {
        if x.len() >= 8 {
            amplitude_spectrum(x, dt)
        } else {
            Spectrum {
                frequency: Vec::new(),
                value: Vec::new(),
            }
        }
    };
    let (top_spectrum, bottom_spectrum) = (spectrum(&top), spectrum(&bottom));
    let top_peaks = if top_spectrum.value.len() >= 3 {
        peaks(&top_spectrum, PEAKS, PEAK_MIN_FREQUENCY, PEAK_SEPARATION)
    } else {
        Vec::new()
    };
    let mut expected = c.forcing.clone();
    if let Some(i) = expected.iter().position(|(w, _)| w == "wave") {
        expected.insert(i + 1, ("2× wave".into(), 2.0 * expected[i].1));
    }
    let df = top_spectrum.frequency.get(1).copied().unwrap_or(0.0);
    let lines = expected
        .iter()
        .filter_map(|(what, f)| {
            let (amplitude, prominence) = line_at(&top_spectrum, *f)?;
            Some(Line {
                what: what.clone(),
                frequency: *f,
                amplitude,
                prominence,
                in_peaks: top_peaks
                    .iter()
                    .any(|p| (p.frequency - f).abs() <= 1.5 * df),
            })
        })
        .collect();
    let segment = match period {
        Some(p) => n / 3 / p * p,
        None => n / 3,
    };
    let broadband = (segment >= 8)
        .then(|| broadband_fraction(&welch_psd(&top, dt, segment)))
        .flatten();
    let wave_residual = period
        .filter(|&p| n >= 2 * p)
        .map(|p| periodic_residual_rms(&top, p));
    let (tension, moment) = (col.tension.summary(), col.moment.summary());
    let element_arc = c.arc_length_element();
    let scaled = |v: Option<(f64, f64)>| v.map(|(x, s)| (x / N_PER_KN, s));
    let mean_moment: Vec<f64> = moment.iter().map(|s| s.mean / N_PER_KN).collect();
    let last = col.snapshots.last();
    let touchdown = c
        .case
        .seabed
        .as_ref()
        .zip(last)
        .and_then(|(bed, (_, pos))| touchdown(pos, &c.arc_length_node, bed.depth));
    let from = touchdown.unwrap_or(f64::NEG_INFINITY);
    let (arc, suspended): (Vec<f64>, Vec<Summary>) = element_arc
        .iter()
        .zip(&tension)
        .filter(|(a, _)| **a > from)
        .map(|(a, s)| (*a, *s))
        .unzip();
    CaseNumbers {
        top: summarize(&top),
        bottom: summarize(&bottom),
        top_spectrum,
        bottom_spectrum,
        peaks: top_peaks,
        expected,
        lines,
        broadband,
        wave_residual,
        tension_range: scaled(largest(&element_arc, &tension, Summary::range)),
        tension_range_suspended: scaled(largest(&arc, &suspended, Summary::range)),
        moment_range: scaled(largest(&c.arc_length_node, &moment, Summary::range)),
        mean_tension_max: largest(&element_arc, &tension, |s| s.mean).map(|v| v.0 / N_PER_KN),
        mean_moment_max: largest(&c.arc_length_node, &moment, |s| s.mean.abs())
            .map(|v| v.0 / N_PER_KN),
        touchdown,
        moment_gradient: touchdown
            .and_then(|td| moment_gradient(&c.arc_length_node, &mean_moment, td)),
        displacement: col.snapshots.first().zip(last).map(|((_, a), (_, b))| {
            a.iter()
                .zip(b)
                .map(|(p, q)| (*q - *p).norm())
                .fold(0.0, f64::max)
        }),
    }
}

// ---- summary.json ----------------------------------------------------------------------

/// The cases of the study's own `[[case]]`s (not of its sweeps), with their numbers:
/// what the paper's findings and figures are about.
pub fn primary<'a>(
    outcome: &'a StudyOutcome,
    numbers: &'a [CaseNumbers],
) -> Vec<(&'a CaseOutcome, &'a CaseNumbers)> {
    outcome
        .cases
        .iter()
        .zip(numbers)
        .filter(|(c, _)| c.sweep.is_none())
        .collect()
}

/// Observed order of convergence from three meshes refined by the ratio `r` each:
/// log(|f1 − f2| / |f2 − f3|) / log r, when the differences shrink monotonically.
pub fn observed_order(f: [f64; 3], r: f64) -> Option<f64> {
    let (d1, d2) = (f[1] - f[0], f[2] - f[1]);
    (d1 * d2 > 0.0 && d2.abs() < d1.abs()).then(|| (d1 / d2).ln() / r.ln())
}

/// The amplitude (kN) of the slug line (slug model 1) in one of a case's collected
/// histories from the start-up on.
pub fn slug_line(c: &CaseOutcome, start_up: f64, history: &[f64]) -> Option<f64> {
    let f = c.forcing.iter().find(|(what, _)| what == "slug")?.1;
    line_of(c, f, start_up, history)
}

/// The amplitude (kN) at `f` (Hz), Hann-windowed, of one of a case's collected
/// histories (N) from the start-up on.
pub fn line_of(c: &CaseOutcome, f: f64, start_up: f64, history: &[f64]) -> Option<f64> {
    let col = &c.collected;
    let from = col.time.iter().position(|&t| t >= start_up)?;
    let n = history.len().min(col.time.len());
    (n > from + 1).then(|| {
        riserdyn::post::spectrum::line_amplitude(&col.time[from..n], &history[from..n], f)
            / N_PER_KN
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::{add, noise, sine};

    #[test]
    fn a_line_off_the_grid_is_found_with_its_prominence() {
        // 300 s at 0.1 s: 1.171875 Hz falls between bins (df = 1/300 Hz).
        let (n, dt) = (3000, 0.1);
        let x = add(
            &add(&sine(n, dt, 3.0, 0.1), &sine(n, dt, 0.3, 1.171875)),
            &noise(n, 1),
        );
        let s = amplitude_spectrum(&x, dt);
        let (a, p) = line_at(&s, 0.1).unwrap();
        assert!((a - 3.0).abs() < 0.05 && p > 100.0, "{a} {p}");
        let (a, p) = line_at(&s, 1.171875).unwrap();
        assert!(a > 0.3 * 0.6 && a < 0.33 && p > LINE_PROMINENCE, "{a} {p}");
        let (_, p) = line_at(&s, 0.7).unwrap();
        assert!(p < 3.0, "no line at 0.7 Hz: {p}");
        assert!(line_at(&s, 6.0).is_none(), "beyond Nyquist");
    }

    #[test]
    fn broadband_fraction_of_lines_noise_and_both() {
        let (n, dt) = (3000, 0.1);
        let lines = add(&sine(n, dt, 3.0, 0.1), &sine(n, dt, 0.5, 0.77));
        let white = noise(n, 7); // variance 1/3
        let frac = |x: &[f64]| broadband_fraction(&welch_psd(x, dt, 1000)).unwrap();
        assert!(frac(&lines) < 0.01, "{}", frac(&lines));
        assert!(frac(&white) > 0.97, "{}", frac(&white));
        // Variances 4.5 + 0.125 of lines and 1/3 of noise: 0.067 broadband.
        let both = frac(&add(&lines, &white));
        let expected = (1.0 / 3.0) / (4.625 + 1.0 / 3.0);
        assert!((both - expected).abs() < 0.02, "{both} vs {expected}");
    }

    #[test]
    fn periodic_residual_keeps_what_is_not_wave_periodic() {
        let (n, dt) = (3000, 0.1);
        // A 10-s periodic signal of any shape (100 samples) plus 0.5 sin at 1.17 Hz.
        let periodic: Vec<f64> = (0..n).map(|k| ((k % 100) as f64 / 10.0).powi(2)).collect();
        assert!(periodic_residual_rms(&periodic, 100) < 1e-9);
        let r = periodic_residual_rms(&add(&periodic, &sine(n, dt, 0.5, 1.17)), 100);
        assert!((r - 0.5 / 2f64.sqrt()).abs() < 0.02, "{r}");
    }

    #[test]
    fn touchdown_and_moment_jump() {
        let arc: Vec<f64> = (0..31).map(|k| 10.0 * k as f64).collect();
        // On the seabed (555 m) up to s = 140 m, slightly sunk, then rising.
        let pos: Vec<Vec2> = arc
            .iter()
            .map(|&s| Vec2::new(s, -555.02 + (s - 140.0).max(0.0) * 0.05))
            .collect();
        assert_eq!(touchdown(&pos, &arc, 555.0), Some(150.0));
        assert_eq!(touchdown(&pos, &arc, 600.0), None, "riser above the seabed");
        // Moment 0 on the bed, a jump of 1 over 140-150 m, then slowly down.
        let m: Vec<f64> = arc
            .iter()
            .map(|&s| {
                if s <= 140.0 {
                    0.0
                } else {
                    1.0 - (s - 150.0) * 0.001
                }
            })
            .collect();
        let (near, far) = moment_gradient(&arc, &m, 150.0).unwrap();
        assert!((near - 0.1).abs() < 1e-12, "{near}");
        assert!((far - 0.001).abs() < 1e-12, "{far}");
    }

    #[test]
    fn observed_order_of_a_second_order_sequence() {
        // f(h) = 3 + 0.5 h² on h = 4, 2, 1.
        let f = |h: f64| 3.0 + 0.5 * h * h;
        let p = observed_order([f(4.0), f(2.0), f(1.0)], 2.0).unwrap();
        assert!((p - 2.0).abs() < 1e-12, "{p}");
        // First order, from below.
        let g = |h: f64| 3.0 - 0.5 * h;
        let p = observed_order([g(4.0), g(2.0), g(1.0)], 2.0).unwrap();
        assert!((p - 1.0).abs() < 1e-12, "{p}");
        // Oscillating or growing differences have no order.
        assert!(observed_order([1.0, 2.0, 1.5], 2.0).is_none());
        assert!(observed_order([1.0, 1.1, 1.4], 2.0).is_none());
    }
}
