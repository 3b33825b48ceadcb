//! Figures as data ([`Figure`]: panels of labelled (x, y) series) and the one generic
//! line chart that draws them as PNG and SVG ([`render`]). What a figure shows is built
//! elsewhere: the study's figures in [`crate::study_figures`], the modes' in
//! [`crate::modal`], the resonance sweeps' in [`crate::resonance`].

use std::io;
use std::path::Path;
use std::sync::Once;

use plotters::coord::ranged1d::ValueFormatter;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::register_font;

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

impl Panel {
    /// A linear chart of `series` with its title and axis labels, no markers.
    pub fn new(title: &str, x_label: &str, y_label: &str, series: Vec<Series>) -> Self {
        Self {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            series,
            markers: Vec::new(),
            y_from_zero: false,
            log_y: false,
        }
    }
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
    if v != 0.0 && (v.abs() < 0.01 || v.abs() >= 1e6) {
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

#[cfg(test)]
mod tests {
    use super::*;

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
        let mut log = Panel::new(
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
                Panel::new(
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
        let mut p = Panel::new(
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
        assert_eq!(tick(2e12), "2e12");
    }
}
