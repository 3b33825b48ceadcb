//! `extremes.csv`: per element the largest and smallest effective tension, wall tension
//! (N) and midpoint bending moment (N m) over the run, with their times (s)
//! ([`riserdyn::post::extremes`]). One row per element, the columns of [`COLUMNS`];
//! numbers as in timeseries.csv ([`super::csv::format_f64`]).

use riserdyn::post::extremes::ExtremesRecorder;

use super::csv::format_f64;

/// File name of the extremes table in a results directory.
pub const FILE_NAME: &str = "extremes.csv";

/// The header row.
pub const COLUMNS: [&str; 14] = [
    "element",
    "arc_length",
    "tension_effective_max",
    "tension_effective_max_time",
    "tension_effective_min",
    "tension_effective_min_time",
    "tension_wall_max",
    "tension_wall_max_time",
    "tension_wall_min",
    "tension_wall_min_time",
    "moment_max",
    "moment_max_time",
    "moment_min",
    "moment_min_time",
];

/// The table's text, with the element midpoints' arc lengths `arc_length_element` (m).
pub fn table(x: &ExtremesRecorder, arc_length_element: &[f64]) -> String {
    let mut text = COLUMNS.join(",") + "\n";
    for (j, s) in arc_length_element.iter().enumerate() {
        text += &j.to_string();
        text.push(',');
        format_f64(&mut text, *s);
        for e in [&x.tension_effective[j], &x.tension_wall[j], &x.moment[j]] {
            for v in [e.max, e.time_of_max, e.min, e.time_of_min] {
                text.push(',');
                format_f64(&mut text, v);
            }
        }
        text.push('\n');
    }
    text
}
