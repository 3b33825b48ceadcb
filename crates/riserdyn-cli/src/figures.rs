//! The study's figures, after the paper's Figures 9-19, as PNG and SVG.
//!
//! Every figure is data ([`Figure`]: panels of labelled (x, y) series) drawn by one
//! generic line-chart function; [`study_figures`] builds them from a study's outcome.

use std::io;
use std::path::Path;
use std::sync::Once;

use plotters::coord::ranged1d::ValueFormatter;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::register_font;
use riserdyn::model::Contents;

use crate::report::{CaseNumbers, N_PER_KN};
use crate::study::{CaseOutcome, StudyOutcome};

/// The embedded font (DejaVu Sans, licence in `assets/DejaVu-LICENSE.txt`).
const FONT: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");
const FAMILY: &str = "sans-serif";

/// Ten distinct colours (Tableau 10); cases take them in study order, markers the last.
const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(90, 90, 90),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// Width of every figure, px.
const WIDTH: u32 = 1200;
/// Seconds shown by the close-ups at the end of the histories.
pub const CLOSE_UP: f64 = 50.0;
/// Highest frequency of the spectra shown, Hz.
pub const SPECTRUM_MAX: f64 = 3.0;

/// One line of a panel.
#[derive(Clone, Debug)]
pub struct Series {
    /// Legend text (empty: not in the legend).
    pub label: String,
    /// Index into the palette.
    pub color: usize,
    /// Dashed (for short series only: the dashes follow the points).
    pub dashed: bool,
    /// The points; non-finite ones are skipped.
    pub points: Vec<(f64, f64)>,
}

/// One chart.
#[derive(Clone, Debug)]
pub struct Panel {
    /// Caption above the chart.
    pub title: String,
    /// Horizontal axis: quantity and unit.
    pub x_label: String,
    /// Vertical axis: quantity and unit.
    pub y_label: String,
    /// The lines.
    pub series: Vec<Series>,
    /// Vertical dashed lines across the chart: (x, legend text).
    pub markers: Vec<(f64, String)>,
    /// The vertical axis starts at zero.
    pub y_from_zero: bool,
    /// The vertical axis is logarithmic (values ≤ 0 are drawn at its bottom).
    pub log_y: bool,
}

/// One figure: panels in a grid of `columns` columns.
#[derive(Clone, Debug)]
pub struct Figure {
    /// File name without extension.
    pub file: String,
    /// The paper's figure it follows, e.g. "Figure 10".
    pub paper: String,
    /// Title drawn on top.
    pub title: String,
    /// Caption for the report.
    pub caption: String,
    /// The cases it shows.
    pub cases: Vec<String>,
    /// Columns of the panel grid.
    pub columns: usize,
    /// The panels, row by row.
    pub panels: Vec<Panel>,
}

/// Registers the embedded font with plotters (once per process).
pub fn register_fonts() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        if register_font(FAMILY, FontStyle::Normal, FONT).is_err() {
            panic!("the embedded DejaVu Sans font is valid");
        }
    });
}

/// Writes `dir/<file>.png` and `dir/<file>.svg`.
pub fn render(fig: &Figure, dir: &Path) -> io::Result<()> {
    register_fonts();
    let rows = fig.panels.len().div_ceil(fig.columns.max(1)).max(1) as u32;
    let size = (WIDTH, 100 + rows * if rows == 1 { 600 } else { 430 });
    let png = dir.join(format!("{}.png", fig.file));
    draw(BitMapBackend::new(&png, size).into_drawing_area(), fig).map_err(io::Error::other)?;
    let svg = dir.join(format!("{}.svg", fig.file));
    draw(SVGBackend::new(&svg, size).into_drawing_area(), fig).map_err(io::Error::other)
}

type DrawResult<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

fn draw<DB: DrawingBackend>(root: DrawingArea<DB, Shift>, fig: &Figure) -> DrawResult<DB> {
    root.fill(&WHITE)?;
    let body = root.titled(&fig.title, (FAMILY, 26))?;
    let columns = fig.columns.max(1);
    let rows = fig.panels.len().div_ceil(columns).max(1);
    for (panel, area) in fig.panels.iter().zip(body.split_evenly((rows, columns))) {
        draw_panel(&area, panel)?;
    }
    root.present()
}

/// The ranges of the axes: the finite points of `p`, padded; (0, 1) when there are none.
/// A logarithmic axis spans `LOG_DECADES` decades below the largest value.
fn bounds(p: &Panel) -> ((f64, f64), (f64, f64)) {
    let (mut x, mut y) = (
        (f64::INFINITY, f64::NEG_INFINITY),
        (f64::INFINITY, f64::NEG_INFINITY),
    );
    for &(a, b) in p.series.iter().flat_map(|s| &s.points) {
        if a.is_finite() && b.is_finite() && (!p.log_y || b > 0.0) {
            x = (x.0.min(a), x.1.max(a));
            y = (y.0.min(b), y.1.max(b));
        }
    }
    for &(m, _) in &p.markers {
        x = (x.0.min(m), x.1.max(m));
    }
    let x = if x.0 < x.1 {
        x
    } else if x.0 == x.1 {
        (x.0 - 1.0, x.0 + 1.0)
    } else {
        (0.0, 1.0)
    };
    if y.0 > y.1 {
        return (x, if p.log_y { (0.1, 1.0) } else { (0.0, 1.0) });
    }
    if p.log_y {
        return (x, (y.0.max(y.1 * 10f64.powi(-LOG_DECADES)), y.1 * 2.0));
    }
    if p.y_from_zero {
        y.0 = y.0.min(0.0);
    }
    let d = if y.1 > y.0 {
        (y.1 - y.0) * 0.06
    } else {
        y.0.abs().max(1.0) * 0.05
    };
    (
        x,
        (
            if p.y_from_zero && y.0 >= 0.0 {
                0.0
            } else {
                y.0 - d
            },
            y.1 + d,
        ),
    )
}

/// Decades shown by a logarithmic axis.
const LOG_DECADES: i32 = 4;

/// A tick label with no more decimals than needed.
fn tick(v: f64) -> String {
    if v != 0.0 && v.abs() < 0.01 {
        return format!("{v:.0e}");
    }
    let s = format!("{v:.3}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".into()
    } else {
        s.to_string()
    }
}

/// The legend corner covering the fewest points; `frac` maps a point to (0..1, 0..1)
/// of the plot, `size` is the legend's size as a fraction of the plot.
fn legend_position(
    series: &[Series],
    frac: impl Fn(f64, f64) -> (f64, f64),
    size: (f64, f64),
) -> SeriesLabelPosition {
    use SeriesLabelPosition::*;
    let (w, h) = (size.0.min(1.0), size.1.min(1.0));
    let boxes = [
        (UpperRight, 1.0 - w, 1.0 - h),
        (UpperLeft, 0.0, 1.0 - h),
        (MiddleRight, 1.0 - w, 0.5 - h / 2.0),
        (LowerRight, 1.0 - w, 0.0),
        (LowerLeft, 0.0, 0.0),
        (MiddleLeft, 0.0, 0.5 - h / 2.0),
        (UpperMiddle, 0.5 - w / 2.0, 1.0 - h),
        (LowerMiddle, 0.5 - w / 2.0, 0.0),
    ];
    // Short series are lines between few points: sample along their segments.
    let samples: Vec<(f64, f64)> = series
        .iter()
        .flat_map(|s| {
            let k = if s.points.len() < 200 { 20 } else { 1 };
            s.points.windows(2).flat_map(move |ab| {
                (0..k).map(move |i| {
                    let t = i as f64 / k as f64;
                    (
                        ab[0].0 + t * (ab[1].0 - ab[0].0),
                        ab[0].1 + t * (ab[1].1 - ab[0].1),
                    )
                })
            })
        })
        .map(|(x, y)| frac(x, y))
        .collect();
    let inside = |&(_, x0, y0): &(SeriesLabelPosition, f64, f64)| {
        samples
            .iter()
            .filter(|(x, y)| *x >= x0 && *x <= x0 + w && *y >= y0 && *y <= y0 + h)
            .count()
    };
    boxes
        .iter()
        .min_by_key(|b| inside(b))
        .map_or(UpperRight, |b| b.0.clone())
}

fn draw_panel<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, p: &Panel) -> DrawResult<DB> {
    let (x, y) = bounds(p);
    let mut builder = ChartBuilder::on(area);
    builder
        .caption(&p.title, (FAMILY, 20))
        .margin(14)
        .x_label_area_size(50)
        .y_label_area_size(85);
    let (w, h) = area.dim_in_pixel();
    let plot = ((w as f64 - 113.0).max(1.0), (h as f64 - 108.0).max(1.0));
    if p.log_y {
        let chart = builder.build_cartesian_2d(x.0..x.1, (y.0..y.1).log_scale())?;
        fill(chart, p, x, y, plot)
    } else {
        let chart = builder.build_cartesian_2d(x.0..x.1, y.0..y.1)?;
        fill(chart, p, x, y, plot)
    }
}

/// Draws the mesh, the markers, the series and the legend of `p` on `chart`.
fn fill<'a, DB: DrawingBackend + 'a, Y>(
    mut chart: ChartContext<'a, DB, Cartesian2d<RangedCoordf64, Y>>,
    p: &Panel,
    x: (f64, f64),
    y: (f64, f64),
    plot: (f64, f64),
) -> DrawResult<DB>
where
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    chart
        .configure_mesh()
        .x_desc(p.x_label.as_str())
        .y_desc(p.y_label.as_str())
        .label_style((FAMILY, 15))
        .axis_desc_style((FAMILY, 17))
        .bold_line_style(RGBColor(210, 210, 210))
        .light_line_style(RGBColor(240, 240, 240))
        .x_label_formatter(&|v| tick(*v))
        .y_label_formatter(&|v| tick(*v))
        .draw()?;
    let clamp = |(a, b): (f64, f64)| (a, if p.log_y { b.max(y.0) } else { b });
    let finite = |s: &Series| -> Vec<(f64, f64)> {
        s.points
            .iter()
            .copied()
            .filter(|(a, b)| a.is_finite() && b.is_finite())
            .map(clamp)
            .collect()
    };
    // Markers first, thin, so that the data stay visible over them; their legend entries
    // (empty series) after the data's.
    let markers: Vec<Series> = p
        .markers
        .iter()
        .enumerate()
        .map(|(i, (m, label))| Series {
            label: label.clone(),
            color: 7 + i % 3,
            dashed: true,
            points: vec![(*m, y.0), (*m, y.1)],
        })
        .collect();
    let unlabelled = markers.iter().map(|m| Series {
        label: String::new(),
        ..m.clone()
    });
    let legend_only = markers.iter().map(|m| Series {
        points: Vec::new(),
        ..m.clone()
    });
    let all: Vec<Series> = unlabelled
        .chain(p.series.iter().cloned())
        .chain(legend_only)
        .collect();
    for s in &all {
        let width = if s.dashed && s.points.len() == 2 {
            1
        } else {
            2
        };
        let style = PALETTE[s.color % PALETTE.len()].stroke_width(width);
        let anno = if s.dashed {
            chart.draw_series(DashedLineSeries::new(finite(s), 9, 6, style))?
        } else {
            chart.draw_series(LineSeries::new(finite(s), style))?
        };
        if !s.label.is_empty() {
            anno.label(s.label.clone()).legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 22, y)], style.stroke_width(2))
            });
        }
    }
    let labels: Vec<&str> = all
        .iter()
        .map(|s| s.label.as_str())
        .filter(|l| !l.is_empty())
        .collect();
    if labels.is_empty() {
        return Ok(());
    }
    let chars = labels.iter().map(|l| l.chars().count()).max().unwrap_or(0) as f64;
    let size = (
        (chars * 8.5 + 60.0) / plot.0,
        (labels.len() as f64 * 19.0 + 24.0) / plot.1,
    );
    let yf = |v: f64| {
        if p.log_y {
            (v.max(y.0).ln() - y.0.ln()) / (y.1.ln() - y.0.ln())
        } else {
            (v - y.0) / (y.1 - y.0)
        }
    };
    let position = legend_position(&all, |a, b| ((a - x.0) / (x.1 - x.0), yf(b)), size);
    chart
        .configure_series_labels()
        .position(position)
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(150, 150, 150))
        .label_font((FAMILY, 15))
        .draw()
}

// ---- The study's figures -------------------------------------------------------------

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
    for (case, numbers) in crate::report::primary(outcome, numbers) {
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

fn panel(title: &str, x_label: &str, y_label: &str, series: Vec<Series>) -> Panel {
    Panel {
        title: title.into(),
        x_label: x_label.into(),
        y_label: y_label.into(),
        series,
        markers: Vec::new(),
        y_from_zero: false,
        log_y: false,
    }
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
        panel(
            &format!("({tag}) last {CLOSE_UP} s{what}"),
            "time (s)",
            &y,
            members
                .iter()
                .map(|m| history(m, top, end - CLOSE_UP))
                .collect(),
        )
    };
    let mut panels = vec![panel(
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

/// Arc length of each element's midpoint, m.
fn element_arc(c: &CaseOutcome) -> Vec<f64> {
    c.arc_length_node
        .windows(2)
        .map(|w| 0.5 * (w[0] + w[1]))
        .collect()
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
                    (element_arc(m.case), c.tension.summary())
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
            panel(
                &format!("(a) {low} of the effective tension"),
                "arc length from the lower pin (m)",
                &format!("{word} effective tension (kN)"),
                field(false),
            ),
            panel(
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
            let mut p = panel(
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
            panel(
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
            panel(
                "(a) T5, whole run",
                "time (s)",
                y,
                vec![history(five, true, 0.0)],
            ),
            panel(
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
    use crate::report::analyse;

    fn line(label: &str, color: usize, points: Vec<(f64, f64)>) -> Series {
        Series {
            label: label.into(),
            color,
            dashed: false,
            points,
        }
    }

    #[test]
    fn a_figure_renders_to_png_and_svg() {
        let sine: Vec<(f64, f64)> = (0..500)
            .map(|k| (k as f64 * 0.1, (k as f64 * 0.1).sin()))
            .collect();
        let spectrum: Vec<(f64, f64)> = (0..300)
            .map(|k| (k as f64 * 0.01, 1.0 / (1.0 + k as f64)))
            .collect();
        let mut log = panel(
            "(b) log",
            "frequency (Hz)",
            "amplitude (kN)",
            vec![line("decay", 1, spectrum)],
        );
        log.log_y = true;
        log.markers = vec![(0.1, "wave 0.10 Hz".into()), (1.17, "slug 1.17 Hz".into())];
        let mut dashed = line("dashed", 3, vec![(0.0, -1.0), (50.0, 1.0)]);
        dashed.dashed = true;
        let fig = Figure {
            file: "test".into(),
            paper: "Figure 0".into(),
            title: "A test".into(),
            caption: String::new(),
            cases: Vec::new(),
            columns: 1,
            panels: vec![
                panel(
                    "(a) lines",
                    "time (s)",
                    "tension (kN)",
                    vec![line("sine", 0, sine), dashed],
                ),
                log,
            ],
        };
        let dir = tempfile::tempdir().unwrap();
        render(&fig, dir.path()).unwrap();
        for ext in ["png", "svg"] {
            let size = std::fs::metadata(dir.path().join(format!("test.{ext}")))
                .unwrap()
                .len();
            assert!(size > 10_000, "{ext}: {size} bytes");
        }
        let svg = std::fs::read_to_string(dir.path().join("test.svg")).unwrap();
        assert!(
            svg.contains("slug 1.17 Hz")
                && svg.contains("frequency (Hz)")
                && svg.contains("A test")
        );
    }

    #[test]
    fn axes_and_legend_keep_clear_of_the_data() {
        let mut p = panel(
            "",
            "",
            "",
            vec![line("a", 0, vec![(0.0, 1.0), (10.0, 3.0)])],
        );
        let ((x0, x1), (y0, y1)) = bounds(&p);
        assert_eq!((x0, x1), (0.0, 10.0));
        assert!(y0 < 1.0 && y1 > 3.0);
        p.log_y = true;
        p.series[0].points.push((5.0, 0.0));
        let (_, (y0, y1)) = bounds(&p);
        assert!(
            (y0 - 1.0).abs() < 1e-12 && (y1 - 6.0).abs() < 1e-12,
            "{y0} {y1}"
        );
        // Data filling the upper third: the legend goes lower.
        let high: Vec<(f64, f64)> = (0..=100)
            .map(|k| (k as f64 / 100.0, 0.7 + 0.3 * (k as f64 / 7.0).sin().abs()))
            .collect();
        let pos = legend_position(&[line("a", 0, high)], |x, y| (x, y), (0.2, 0.2));
        use SeriesLabelPosition::*;
        assert!(matches!(pos, MiddleRight | LowerRight), "{pos:?}");
        assert_eq!(tick(1300.0), "1300");
        assert_eq!(tick(0.25), "0.25");
        assert_eq!(tick(0.0001), "1e-4");
    }

    #[test]
    fn the_study_figures_follow_the_paper() {
        let (_, outcome) = crate::report::tests::synthetic();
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
