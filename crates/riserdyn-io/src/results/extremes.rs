//! `extremes.csv`: per element the largest and smallest effective tension, wall tension
//! (N) and midpoint bending moment (N m) over the run, with their times (s)
//! ([`riserdyn::post::extremes`]). One row per element, the columns of [`COLUMNS`];
//! numbers as in timeseries.csv ([`super::csv::format_f64`]).

use riserdyn::post::extremes::ExtremesRecorder;

use super::csv::element_table;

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

/// The table's columns after `element`, one value per element: the element midpoints'
/// arc lengths `arc_length_element` (m), then for the effective tension, the wall
/// tension and the moment their max, its time, min and its time.
pub fn columns(x: &ExtremesRecorder, arc_length_element: &[f64]) -> Vec<Vec<f64>> {
    let mut out = vec![arc_length_element.to_vec()];
    for quantity in [&x.tension_effective, &x.tension_wall, &x.moment] {
        out.push(quantity.iter().map(|e| e.max).collect());
        out.push(quantity.iter().map(|e| e.time_of_max).collect());
        out.push(quantity.iter().map(|e| e.min).collect());
        out.push(quantity.iter().map(|e| e.time_of_min).collect());
    }
    out
}

/// The table's text, with the element midpoints' arc lengths `arc_length_element` (m).
pub fn table(x: &ExtremesRecorder, arc_length_element: &[f64]) -> String {
    element_table(&COLUMNS, &columns(x, arc_length_element))
}
