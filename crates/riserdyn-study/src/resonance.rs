//! The resonance section of a study report: for each sweep of the slug frequency (a
//! sweep whose cases carry constant-wavelength slugs of distinct frequencies), the
//! response against the slug frequency with the natural modes of the static state
//! marked, the peaks of each curve and the mode each belongs to.
//!
//! The curves are the slug lines (Hann-windowed amplitude at the slug frequency, from the
//! start-up on, [`riserdyn::post::spectrum::line_amplitude`]) of the hang-off load (the
//! top pin's force on the riser) and of the bottom element's effective tension, and the
//! largest range of the bending moment along the riser. The sweep itself is the damped
//! response: its peaks are where the slug load meets a mode it drives, at the damping
//! the model has.

use riserdyn::modes::{modes_up_to, Modes};
use riserdyn::Simulation;

use crate::analysis::{line_of as line, CaseNumbers};
use crate::document::{table, Block};
use crate::figure::{Figure, Panel, Series};
use crate::study::{CaseOutcome, StudyOutcome};

/// A mode is called axial when at least this share of its kinetic energy is along the
/// riser, transverse otherwise.
const AXIAL: f64 = 0.5;
/// Peaks listed per curve.
const PEAKS: usize = 5;
/// A local maximum is a peak when it is at least this many times the median of the
/// curve within [`NEIGHBOURHOOD`] sweep steps of it: a resonance stands out of its
/// neighbourhood, a gentle trend's local maxima do not.
const PROMINENCE: f64 = 1.5;
/// See [`PROMINENCE`].
const NEIGHBOURHOOD: usize = 5;

/// One case of a frequency sweep: its slug frequency (Hz) and responses.
struct Point<'a> {
    case: &'a CaseOutcome,
    frequency: f64,
    /// Slug lines of the hang-off load and the bottom tension, kN; largest moment
    /// range along the riser, kN m.
    values: [Option<f64>; 3],
}

const CURVES: [(&str, &str); 3] = [
    ("hang-off load", "slug line of the hang-off load (kN)"),
    ("bottom tension", "slug line of the bottom tension (kN)"),
    (
        "moment range",
        "largest moment range along the riser (kN m)",
    ),
];

fn slug_frequency(c: &CaseOutcome) -> Option<f64> {
    c.forcing
        .iter()
        .find(|(what, _)| what == "slug")
        .map(|p| p.1)
}

/// The frequency sweeps of a study: per sweep name, its cases sorted by slug frequency
/// (at least three, all of distinct frequencies).
fn sweeps<'a>(
    outcome: &'a StudyOutcome,
    numbers: &'a [CaseNumbers],
) -> Vec<(String, Vec<Point<'a>>)> {
    let mut names: Vec<&str> = outcome
        .cases
        .iter()
        .filter_map(|c| c.sweep.as_deref())
        .collect();
    names.dedup();
    names
        .into_iter()
        .filter_map(|name| {
            let mut points: Vec<Point<'a>> = outcome
                .cases
                .iter()
                .zip(numbers)
                .filter(|(c, _)| c.sweep.as_deref() == Some(name))
                .map(|(c, n)| {
                    let f = slug_frequency(c)?;
                    let s = outcome.start_up;
                    Some(Point {
                        case: c,
                        frequency: f,
                        values: [
                            line(c, f, s, &c.collected.top_reaction),
                            line(c, f, s, &c.collected.bottom_tension),
                            n.moment_range.map(|m| m.0),
                        ],
                    })
                })
                .collect::<Option<Vec<_>>>()?;
            points.sort_by(|a, b| a.frequency.total_cmp(&b.frequency));
            let distinct = points.windows(2).all(|w| w[1].frequency > w[0].frequency);
            (points.len() >= 3 && distinct).then(|| (name.to_string(), points))
        })
        .collect()
}

/// The peaks of `y` over `x`: local maxima (greater than both neighbours; the ends count
/// when greater than their one neighbour) of at least [`PROMINENCE`] times the median of
/// `y` within [`NEIGHBOURHOOD`] points on each side. As (x, y, prominence), largest first,
/// at most `count`.
pub fn peaks(x: &[f64], y: &[Option<f64>], count: usize) -> Vec<(f64, f64, f64)> {
    let n = x.len().min(y.len());
    let mut found: Vec<(f64, f64, f64)> = (0..n)
        .filter_map(|i| {
            let v = y[i]?;
            let left = i == 0 || y[i - 1].is_some_and(|u| v > u);
            let right = i + 1 == n || y[i + 1].is_some_and(|u| v > u);
            if !(left && right) {
                return None;
            }
            let mut around: Vec<f64> = (i.saturating_sub(NEIGHBOURHOOD)
                ..(i + NEIGHBOURHOOD + 1).min(n))
                .filter(|&j| j != i)
                .filter_map(|j| y[j])
                .collect();
            around.sort_by(f64::total_cmp);
            let median = around.get(around.len() / 2).copied()?;
            let prominence = if median > 0.0 {
                v / median
            } else {
                f64::INFINITY
            };
            (prominence >= PROMINENCE).then_some((x[i], v, prominence))
        })
        .collect();
    found.sort_by(|a, b| b.1.total_cmp(&a.1));
    found.truncate(count);
    found
}

/// The modes within `step` (Hz) of `f`, nearest first, or else the nearest one: index
/// (0 the lowest) and frequency.
fn modes_near(modes: &Modes, f: f64, step: f64) -> Vec<(usize, f64)> {
    let mut all: Vec<(usize, f64)> = modes.frequencies.iter().copied().enumerate().collect();
    all.sort_by(|a, b| (a.1 - f).abs().total_cmp(&(b.1 - f).abs()));
    let within = all
        .iter()
        .take_while(|m| (m.1 - f).abs() <= step + 1e-9)
        .count();
    all.truncate(within.max(1));
    all
}

fn describe(modes: &Modes, near: &[(usize, f64)]) -> String {
    near.iter()
        .map(|&(i, fm)| {
            format!(
                "{} ({fm:.3} Hz, {}, axial share {:.2})",
                i + 1,
                character(modes, i),
                modes.axial_shares[i]
            )
        })
        .collect::<Vec<_>>()
        .join("; ")
}

fn character(modes: &Modes, index: usize) -> &'static str {
    if modes.axial_shares[index] >= AXIAL {
        "axial"
    } else {
        "transverse"
    }
}

/// The modes of the sweep's static state up to a little above its highest frequency.
fn sweep_modes(points: &[Point<'_>]) -> Result<Modes, String> {
    let first = points[0].case;
    let sim = Simulation::new(&first.case).map_err(|e| e.to_string())?;
    let statics = crate::modal::static_state(&sim)?;
    let top = points.last().map_or(0.0, |p| p.frequency);
    modes_up_to(&first.case, &statics.positions, usize::MAX, 1.05 * top).map_err(|e| e.to_string())
}

/// The section's blocks and its figures (one per sweep).
pub fn section(outcome: &StudyOutcome, numbers: &[CaseNumbers]) -> (Vec<Block>, Vec<Figure>) {
    let all = sweeps(outcome, numbers);
    if all.is_empty() {
        return (Vec::new(), Vec::new());
    }
    let mut blocks = vec![
        Block::Heading(2, "Response against the slug frequency".into()),
        Block::Para(
            "For each sweep of the slug frequency f = U_m / L_s: the slug line (the amplitude \
             at f, Hann-windowed, from the start-up on) of the hang-off load (the top pin's \
             force on the riser) and of the bottom element's effective tension, and the largest \
             range of the bending moment along the riser, against f. The natural modes are \
             those of the sweep's static state (the same for every case when only the slug \
             wavelength changes), each called axial when at least half of its kinetic energy \
             is along the riser and transverse otherwise. A peak is attributed to the nearest \
             mode; within one sweep step of it, the peak is that mode's resonance. A peak is \
             a local maximum at least 1.5 times the median of the curve within 5 steps on either \
             side."
                .into(),
        ),
    ];
    let mut figures = Vec::new();
    for (name, points) in &all {
        blocks.push(Block::Heading(3, format!("Sweep {name}")));
        let x: Vec<f64> = points.iter().map(|p| p.frequency).collect();
        let step = x.windows(2).map(|w| w[1] - w[0]).fold(0.0, f64::max);
        let modes = match sweep_modes(points) {
            Ok(m) => m,
            Err(e) => {
                blocks.push(Block::Para(format!("No modal analysis: {e}.")));
                continue;
            }
        };
        let (lo, hi) = (x[0], x[x.len() - 1]);
        let in_range: Vec<usize> = (0..modes.frequencies.len())
            .filter(|&i| modes.frequencies[i] >= lo - step && modes.frequencies[i] <= hi + step)
            .collect();
        let axial: Vec<String> = in_range
            .iter()
            .filter(|&&i| character(&modes, i) == "axial")
            .map(|&i| format!("mode {} at {:.3} Hz", i + 1, modes.frequencies[i]))
            .collect();
        blocks.push(Block::Para(format!(
            "{} cases from {lo:.2} to {hi:.2} Hz (step {step:.3} Hz). {} natural modes lie in \
             that range, {} of them axial ({}); the others are transverse, {:.3} Hz apart on \
             average.",
            points.len(),
            in_range.len(),
            axial.len(),
            if axial.is_empty() {
                "none".to_string()
            } else {
                axial.join(", ")
            },
            (hi - lo) / (in_range.len().max(2) - 1) as f64
        )));
        let mut rows = Vec::new();
        let mut answer = Vec::new();
        let curve = |k: usize| -> Vec<Option<f64>> { points.iter().map(|p| p.values[k]).collect() };
        for (k, (what, _)) in CURVES.iter().enumerate() {
            let found = peaks(&x, &curve(k), PEAKS);
            for (rank, (f, v, prominence)) in found.iter().enumerate() {
                let near = modes_near(&modes, *f, step);
                let within = near.iter().any(|m| (m.1 - f).abs() <= step + 1e-9);
                rows.push(vec![
                    what.to_string(),
                    (rank + 1).to_string(),
                    format!("{f:.2}"),
                    format!("{v:.4}"),
                    format!("{prominence:.1}"),
                    describe(&modes, &near),
                    if within { "yes" } else { "no (nearest)" }.to_string(),
                ]);
            }
            answer.push(match found.first() {
                Some((f, _, prominence)) => format!(
                    "the {what}'s largest peak is at {f:.2} Hz ({prominence:.1} times its \
                     neighbourhood), by mode {}",
                    describe(&modes, &modes_near(&modes, *f, step))
                ),
                None => format!(
                    "the {what} has no peak (its local maxima are within \
                                 {PROMINENCE} times their neighbourhood)"
                ),
            });
        }
        blocks.push(table(
            &[
                "curve",
                "peak",
                "f (Hz)",
                "amplitude",
                "× neighbourhood",
                "modes within a step",
                "within a step",
            ],
            rows,
        ));
        // The paper's question: is T3's slug frequency one of the peaks?
        let question = 6.0 / 7.80;
        let at_question: Vec<String> = CURVES
            .iter()
            .enumerate()
            .map(|(k, (what, _))| {
                let all_peaks = peaks(&x, &curve(k), usize::MAX);
                match all_peaks
                    .iter()
                    .find(|(f, _, _)| (f - question).abs() <= step + 1e-9)
                {
                    Some((f, v, _)) => format!(
                        "{what}: a peak at {f:.2} Hz, {:.0} % of its largest",
                        100.0 * v / all_peaks[0].1
                    ),
                    None => format!("{what}: no peak"),
                }
            })
            .collect();
        blocks.push(Block::Para(format!(
            "Answer: {}. At T3's slug frequency ({question:.3} Hz, within one step): {}.",
            answer.join("; "),
            at_question.join("; ")
        )));
        let file = format!("resonance-{}", name.to_lowercase());
        let markers: Vec<(f64, String)> = in_range
            .iter()
            .filter(|&&i| character(&modes, i) == "axial")
            .map(|&i| (modes.frequencies[i], format!("axial mode {}", i + 1)))
            .collect();
        let panels = CURVES
            .iter()
            .enumerate()
            .map(|(k, (_, label))| Panel {
                title: label.to_string(),
                x_label: "slug frequency (Hz)".into(),
                y_label: label.to_string(),
                series: vec![Series {
                    label: name.clone(),
                    color: 0,
                    dashed: false,
                    points: points
                        .iter()
                        .map(|p| (p.frequency, p.values[k].unwrap_or(f64::NAN)))
                        .collect(),
                }],
                markers: markers.clone(),
                y_from_zero: true,
                log_y: false,
            })
            .collect();
        figures.push(Figure {
            file,
            paper: "Resonance".into(),
            title: format!("Sweep {name}: response against the slug frequency"),
            caption: format!(
                "Sweep {name}: slug lines of the hang-off load and the bottom tension, and the \
                 largest moment range along the riser, against the slug frequency; dashed: the \
                 axial natural modes (the transverse ones, {} in the range, are listed above).",
                in_range.len() - markers.len()
            ),
            cases: points.iter().map(|p| p.case.name.clone()).collect(),
            columns: 1,
            panels,
        });
    }
    (blocks, figures)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn peaks_are_prominent_local_maxima_largest_first() {
        let x = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        let at = |p: Vec<(f64, f64, f64)>| p.iter().map(|q| (q.0, q.1)).collect::<Vec<_>>();
        // Next to a missing value a maximum is no peak on that side.
        let y = [
            Some(1.0),
            Some(3.0),
            Some(1.0),
            Some(1.5),
            None,
            Some(5.0),
            Some(4.0),
        ];
        assert_eq!(at(peaks(&x, &y, 5)), vec![(1.0, 3.0)]);
        let y = [
            Some(1.0),
            Some(3.0),
            Some(1.0),
            Some(1.5),
            Some(0.5),
            Some(5.0),
            Some(1.0),
        ];
        assert_eq!(at(peaks(&x, &y, 2)), vec![(5.0, 5.0), (1.0, 3.0)]);
        // The local maximum 1.5 at x = 3 stands 1.5 times over its neighbourhood's median
        // (1.0) and is a peak; on a gentle rise a local maximum is not.
        assert_eq!(peaks(&x, &y, 5).len(), 3);
        let gentle = [
            Some(1.0),
            Some(1.1),
            Some(1.05),
            Some(1.2),
            Some(1.25),
            Some(1.3),
            Some(1.28),
        ];
        assert!(peaks(&x, &gentle, 5).is_empty());
        // A rising end is a peak.
        let rise = [Some(1.0), Some(1.0), Some(3.0)];
        assert_eq!(at(peaks(&x[..3], &rise, 5)), vec![(2.0, 3.0)]);
    }
}
