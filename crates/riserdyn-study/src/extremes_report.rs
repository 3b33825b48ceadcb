//! The extremes section of a study report: per case the largest and smallest effective
//! tension along the riser, and the largest bending moment in magnitude, each with
//! where (arc length of the element midpoint) and when (the output time) it occurred
//! ([`riserdyn::post::extremes`]; every element's are in the case's `extremes.csv`).

use riserdyn::post::extremes::{Extreme, ExtremesRecorder};

use crate::analysis::N_PER_KN;
use crate::document::{table, Block};
use crate::study::StudyOutcome;

/// The element of the largest `pick` of `values`, and that extreme.
fn extreme_of(
    values: &[Extreme],
    pick: impl Fn(&Extreme) -> (f64, f64),
) -> Option<(usize, f64, f64)> {
    values
        .iter()
        .enumerate()
        .map(|(j, e)| {
            let (v, t) = pick(e);
            (j, v, t)
        })
        .filter(|(_, v, _)| v.is_finite())
        .max_by(|a, b| a.1.total_cmp(&b.1))
}

/// "value at s (m), t (s)" in kN (or kN m).
fn cell(found: Option<(usize, f64, f64)>, arc: &[f64], sign: f64) -> String {
    found.map_or("—".into(), |(j, v, t)| {
        format!(
            "{:.1} at {:.1} m, {:.1} s",
            sign * v / N_PER_KN,
            arc.get(j).copied().unwrap_or(f64::NAN),
            t
        )
    })
}

/// The section's blocks (none when no case has extremes).
pub fn section(outcome: &StudyOutcome) -> Vec<Block> {
    let rows: Vec<Vec<String>> = outcome
        .cases
        .iter()
        .filter_map(|c| c.extremes.as_ref().map(|x| (c, x)))
        .map(|(c, x): (_, &ExtremesRecorder)| {
            let arc = c.arc_length_element();
            let moment = x
                .moment
                .iter()
                .map(|e| {
                    if e.max.abs() >= e.min.abs() {
                        (e.max.abs(), e.time_of_max)
                    } else {
                        (e.min.abs(), e.time_of_min)
                    }
                })
                .collect::<Vec<_>>();
            let largest_moment = moment
                .iter()
                .enumerate()
                .filter(|(_, (v, _))| v.is_finite())
                .max_by(|a, b| a.1 .0.total_cmp(&b.1 .0))
                .map(|(j, &(v, t))| (j, v, t));
            vec![
                c.name.clone(),
                cell(
                    extreme_of(&x.tension_effective, |e| (e.max, e.time_of_max)),
                    &arc,
                    1.0,
                ),
                cell(
                    extreme_of(&x.tension_effective, |e| (-e.min, e.time_of_min)),
                    &arc,
                    -1.0,
                ),
                cell(largest_moment, &arc, 1.0),
            ]
        })
        .collect();
    if rows.is_empty() {
        return Vec::new();
    }
    vec![
        Block::Heading(2, "Extremes".into()),
        Block::Para(
            "Over each run from its extremes.start_time on (the study's start-up unless \
             the case sets it): the largest and smallest effective tension of any element \
             (kN) and the largest bending moment in magnitude at an element midpoint \
             (kN m), with where and when; every element's in the case's `extremes.csv`."
                .into(),
        ),
        table(
            &[
                "case",
                "largest effective tension",
                "smallest effective tension",
                "largest |moment|",
            ],
            rows,
        ),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_largest_of_each_and_where() {
        let mut x = ExtremesRecorder::new(3, 0.0);
        for (j, (v, t)) in [(5e3, 1.0), (9e3, 2.0), (7e3, 3.0)].into_iter().enumerate() {
            x.tension_effective[j].update(v, t);
            x.tension_effective[j].update(-v, t + 10.0);
        }
        let max = extreme_of(&x.tension_effective, |e| (e.max, e.time_of_max));
        let min = extreme_of(&x.tension_effective, |e| (-e.min, e.time_of_min));
        assert_eq!(max, Some((1, 9e3, 2.0)));
        assert_eq!(min, Some((1, 9e3, 12.0)));
        assert_eq!(cell(min, &[0.5, 1.5, 2.5], -1.0), "-9.0 at 1.5 m, 12.0 s");
    }
}
