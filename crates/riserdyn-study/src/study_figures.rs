//! The study's figures, after the paper's Figures 9-19: built from a study's outcome
//! and its per-case numbers ([`study_figures`]) as [`Figure`]s for
//! [`crate::figure::render`].

use riserdyn::model::Contents;

use crate::analysis::{CaseNumbers, N_PER_KN};
use crate::figure::{Figure, Panel, Series, CLOSE_UP, SPECTRUM_MAX};
use crate::study::{CaseOutcome, StudyOutcome};

/// A case with its colour (its place among the cases of its group) and numbers.
#[derive(Clone, Copy)]
struct Member<'a> {
    case: &'a CaseOutcome,
    numbers: &'a CaseNumbers,
    color: usize,
}

/// The free-hanging cases and the cases on the seabed, in study order (sweeps' cases
/// left out).
fn groups<'a>(outcome: &'a StudyOutcome, numbers: &'a [CaseNumbers]) -> [Vec<Member<'a>>; 2] {
    let mut g: [Vec<Member<'a>>; 2] = [Vec::new(), Vec::new()];
    for (case, numbers) in crate::analysis::primary(outcome, numbers) {
        let k = usize::from(case.case.seabed.is_some());
        let color = g[k].len();
        g[k].push(Member {
            case,
            numbers,
            color,
        });
    }
    g
}

/// The members named `names` (in that order) if present, else the first `names.len()`.
fn pick<'a>(group: &[Member<'a>], names: &[String]) -> Vec<Member<'a>> {
    let found: Vec<Member<'a>> = names
        .iter()
        .filter_map(|n| group.iter().find(|m| &m.case.name == n).copied())
        .collect();
    if found.is_empty() {
        group.iter().take(names.len()).copied().collect()
    } else {
        found
    }
}

fn series(m: &Member<'_>, points: Vec<(f64, f64)>) -> Series {
    Series {
        label: m.case.name.clone(),
        color: m.color,
        dashed: false,
        points,
    }
}

/// The history of `m`'s top or bottom tension from `from` s, kN.
fn history(m: &Member<'_>, top: bool, from: f64) -> Series {
    let c = &m.case.collected;
    let v = if top {
        &c.top_tension
    } else {
        &c.bottom_tension
    };
    let pts = c.time.iter().zip(v).filter(|(t, _)| **t >= from - 1e-9);
    series(m, pts.map(|(t, v)| (*t, v / N_PER_KN)).collect())
}

/// Last output time of a group, s.
fn end_time(group: &[Member<'_>]) -> f64 {
    group
        .iter()
        .filter_map(|m| m.case.collected.time.last())
        .fold(0.0, |a, &b| a.max(b))
}

/// Figure: an end tension of every case of a group, whole run and close-up (the cases
/// without contents in a close-up of their own: their tension is far lower).
fn tension_histories(
    group: &[Member<'_>],
    top: bool,
    file: &str,
    paper: &str,
    what: &str,
) -> Figure {
    let end = end_time(group);
    let which = if top { "Top" } else { "Bottom" };
    let y = format!("{which} effective tension (kN)");
    let (full, empty): (Vec<Member<'_>>, Vec<Member<'_>>) = group
        .iter()
        .partition(|m| m.case.case.contents != Contents::None);
    let close_up = |tag: &str, members: &[Member<'_>], what: &str| {
        Panel::new(
            &format!("({tag}) last {CLOSE_UP} s{what}"),
            "time (s)",
            &y,
            members
                .iter()
                .map(|m| history(m, top, end - CLOSE_UP))
                .collect(),
        )
    };
    let mut panels = vec![Panel::new(
        "(a) whole run",
        "time (s)",
        &y,
        group.iter().map(|m| history(m, top, 0.0)).collect(),
    )];
    let parts = if full.is_empty() || empty.is_empty() {
        panels.push(close_up("b", group, ""));
        String::new()
    } else {
        panels.push(close_up("b", &full, ", with contents"));
        panels.push(close_up("c", &empty, ", without contents"));
        format!(" ((b) {}, (c) {})", names(&full), names(&empty))
    };
    Figure {
        file: file.into(),
        paper: paper.into(),
        title: format!("{which} effective tension, {what}"),
        caption: format!(
            "{which} effective tension history of {} (a) over the whole run and (b) over the last \
             {CLOSE_UP} s{parts}; after the paper's {paper}.",
            names(group)
        ),
        cases: list(group),
        columns: 1,
        panels,
    }
}

fn list(group: &[Member<'_>]) -> Vec<String> {
    group.iter().map(|m| m.case.name.clone()).collect()
}

fn names(group: &[Member<'_>]) -> String {
    list(group).join(", ")
}

/// Figure: a statistic of tension and moment along the riser for every case of a group.
fn along_riser(group: &[Member<'_>], range: bool, file: &str, paper: &str, what: &str) -> Figure {
    let stat = |s: &riserdyn::post::stats::Summary| if range { s.range() } else { s.mean };
    let (word, caption) = if range {
        ("Max-min range", "max-min range (after the start-up)")
    } else {
        ("Mean", "mean (after the start-up)")
    };
    let field = |moment: bool| -> Vec<Series> {
        group
            .iter()
            .map(|m| {
                let c = &m.case.collected;
                let (s, f) = if moment {
                    (m.case.arc_length_node.clone(), c.moment.summary())
                } else {
                    (m.case.arc_length_element(), c.tension.summary())
                };
                series(
                    m,
                    s.into_iter()
                        .zip(f.iter().map(|v| stat(v) / N_PER_KN))
                        .collect(),
                )
            })
            .collect()
    };
    let low = word.to_lowercase();
    Figure {
        file: file.into(),
        paper: paper.into(),
        title: format!("{word} of effective tension and bending moment along the riser, {what}"),
        caption: format!(
            "{caption} of (a) the effective tension and (b) the bending moment along the \
             riser for {}; after the paper's {paper}.",
            names(group)
        ),
        cases: list(group),
        columns: 1,
        panels: vec![
            Panel::new(
                &format!("(a) {low} of the effective tension"),
                "arc length from the lower pin (m)",
                &format!("{word} effective tension (kN)"),
                field(false),
            ),
            Panel::new(
                &format!("(b) {low} of the bending moment"),
                "arc length from the lower pin (m)",
                &format!("{word} bending moment (kN m)"),
                field(true),
            ),
        ],
    }
}

/// One panel per member: spectra of the top and bottom tension, forcing frequencies marked.
fn spectra(members: &[Member<'_>], file: &str, what: &str) -> Figure {
    let panels = members
        .iter()
        .map(|m| {
            let n = m.numbers;
            let line = |s: &riserdyn::post::spectrum::Spectrum, label: &str, color| Series {
                label: label.into(),
                color,
                dashed: false,
                points: s
                    .frequency
                    .iter()
                    .zip(&s.value)
                    .filter(|(f, _)| **f <= SPECTRUM_MAX)
                    .map(|(f, v)| (*f, *v))
                    .collect(),
            };
            let mut p = Panel::new(
                &format!("{}: {}", m.case.name, m.case.description),
                "frequency (Hz)",
                "amplitude (kN, log scale)",
                vec![
                    line(&n.top_spectrum, "top", 0),
                    line(&n.bottom_spectrum, "bottom", 3),
                ],
            );
            p.markers = n
                .expected
                .iter()
                .filter(|(_, f)| *f <= SPECTRUM_MAX)
                .map(|(w, f)| (*f, format!("{w} {f:.2} Hz")))
                .collect();
            p.log_y = true;
            p
        })
        .collect();
    Figure {
        file: file.into(),
        paper: "Figure 13".into(),
        title: format!("Amplitude spectra of the end effective tensions, {what}"),
        caption: format!(
            "One-sided amplitude spectra (0-{SPECTRUM_MAX} Hz) of the top and bottom effective \
             tension after the start-up of {}, the forcing frequencies dashed; after the \
             paper's Figure 13.",
            names(members)
        ),
        cases: list(members),
        columns: 1,
        panels,
    }
}

/// Figure 9: configurations at the first and last snapshot of a free and a laid case.
fn configurations(members: &[Member<'_>]) -> Figure {
    let panels = members
        .iter()
        .zip(["(a)", "(b)"])
        .map(|(m, tag)| {
            let snaps = &m.case.collected.snapshots;
            let mut s: Vec<Series> = snaps
                .iter()
                .enumerate()
                .map(|(i, (t, pos))| Series {
                    label: format!("t = {t:.0} s"),
                    color: if i == 0 { 0 } else { 3 },
                    dashed: i > 0,
                    points: pos.iter().map(|p| (p.x, p.y)).collect(),
                })
                .collect();
            if let Some(bed) = &m.case.case.seabed {
                let xs = snaps.iter().flat_map(|(_, p)| p.iter().map(|q| q.x));
                let (lo, hi) = xs.fold((0.0f64, 0.0f64), |(a, b), x| (a.min(x), b.max(x)));
                s.push(Series {
                    label: format!("seabed ({} m)", bed.depth),
                    color: 5,
                    dashed: false,
                    points: vec![(lo, -bed.depth), (hi, -bed.depth)],
                });
            }
            Panel::new(
                &format!("{tag} {}: {}", m.case.name, m.case.description),
                "horizontal position x (m)",
                "elevation y (m)",
                s,
            )
        })
        .collect();
    Figure {
        file: "fig09-configuration".into(),
        paper: "Figure 9".into(),
        title: "Riser configuration at the start and at the end of the run".into(),
        caption: format!(
            "Configuration of {} at the start (solid) and at the end (dashed) of the run; \
             after the paper's Figure 9.",
            names(members)
        ),
        cases: list(members),
        columns: 1,
        panels,
    }
}

/// Figure 12: T5's top tension, whole run, and against T1 and T6 at the end.
fn irregular(free: &[Member<'_>]) -> Option<Figure> {
    let five = free.iter().find(|m| m.case.name == "T5")?;
    let others = pick(free, &["T5".into(), "T1".into(), "T6".into()]);
    let end = end_time(free);
    let y = "Top effective tension (kN)";
    Some(Figure {
        file: "fig12-T5".into(),
        paper: "Figure 12".into(),
        title: "Top effective tension of T5 (slug model 2) against T1 and T6".into(),
        caption: format!(
            "Top effective tension of T5 (a) over the whole run and (b) with the other cases \
             shown, {}, over the last {CLOSE_UP} s; after the paper's Figure 12.",
            names(&others)
        ),
        cases: list(&others),
        columns: 1,
        panels: vec![
            Panel::new(
                "(a) T5, whole run",
                "time (s)",
                y,
                vec![history(five, true, 0.0)],
            ),
            Panel::new(
                &format!("(b) last {CLOSE_UP} s"),
                "time (s)",
                y,
                others
                    .iter()
                    .map(|m| history(m, true, end - CLOSE_UP))
                    .collect(),
            ),
        ],
    })
}

/// The figures of a study (those whose cases it has), in the paper's order.
pub fn study_figures(outcome: &StudyOutcome, numbers: &[CaseNumbers]) -> Vec<Figure> {
    let [free, bed] = groups(outcome, numbers);
    let s = |v: &[&str]| v.iter().map(|x| x.to_string()).collect::<Vec<_>>();
    let mut figs = Vec::new();
    let mut config = pick(&free, &s(&["T1"]));
    config.extend(pick(&bed, &s(&["TB5"])));
    if !config.is_empty() {
        figs.push(configurations(&config));
    }
    let specs: [(&str, bool, &[Member<'_>]); 2] = [
        ("free hanging", false, &free),
        ("on the seabed", true, &bed),
    ];
    for (what, seabed, group) in specs {
        if group.is_empty() {
            continue;
        }
        let n = |a: usize, b: usize| if seabed { b } else { a };
        let tag = if seabed { "TBi" } else { "Ti" };
        let fig = |k: usize| format!("Figure {k}");
        let what = format!("{what} ({tag})");
        figs.push(tension_histories(
            group,
            true,
            &format!("fig{}-top-tension", n(10, 16)),
            &fig(n(10, 16)),
            &what,
        ));
        figs.push(tension_histories(
            group,
            false,
            &format!("fig{}-bottom-tension", n(11, 17)),
            &fig(n(11, 17)),
            &what,
        ));
        if !seabed {
            figs.extend(irregular(group));
        }
        let pre = if seabed { "TB" } else { "T" };
        let chosen = pick(
            group,
            &s(&[&format!("{pre}6"), &format!("{pre}2"), &format!("{pre}3")]),
        );
        figs.push(spectra(
            &chosen,
            &format!("fig13-spectra-{}", if seabed { "TB" } else { "T" }),
            &what,
        ));
        figs.push(along_riser(
            group,
            false,
            &format!("fig{}-mean-along", n(14, 18)),
            &fig(n(14, 18)),
            &what,
        ));
        figs.push(along_riser(
            group,
            true,
            &format!("fig{}-range-along", n(15, 19)),
            &fig(n(15, 19)),
            &what,
        ));
    }
    figs.sort_by(|a, b| a.file.cmp(&b.file));
    figs
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::analyse;

    #[test]
    fn the_study_figures_follow_the_paper() {
        let (_, outcome) = crate::testing::synthetic();
        let numbers: Vec<CaseNumbers> = outcome
            .cases
            .iter()
            .map(|c| analyse(c, outcome.start_up))
            .collect();
        let files: Vec<String> = study_figures(&outcome, &numbers)
            .into_iter()
            .map(|f| f.file)
            .collect();
        let expected = [
            "fig09-configuration",
            "fig10-top-tension",
            "fig11-bottom-tension",
            "fig12-T5",
            "fig13-spectra-T",
            "fig13-spectra-TB",
            "fig14-mean-along",
            "fig15-range-along",
            "fig16-top-tension",
            "fig17-bottom-tension",
            "fig18-mean-along",
            "fig19-range-along",
        ];
        assert_eq!(files, expected);
    }
}
