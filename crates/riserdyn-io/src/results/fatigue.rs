//! `fatigue.csv`: the fatigue damage of each element at its two fibres over the counted
//! window, and the life it implies ([`riserdyn::post::fatigue`]). One row per element,
//! the columns of [`COLUMNS`]: `element` (0 at the lower pin), `arc_length` of its
//! midpoint (m), `damage_plus` and `damage_minus` (the fibres on the side of the
//! positive bending moment and opposite, -), `damage_max` and `life_years` (the window
//! over DFF times `damage_max`, in years of 365.25 days; `inf` without damage).
//! Numbers as in timeseries.csv ([`super::csv::format_f64`]).

use riserdyn::post::fatigue::FatigueResult;

use super::csv::element_table;

/// File name of the fatigue table in a results directory.
pub const FILE_NAME: &str = "fatigue.csv";

/// The header row.
pub const COLUMNS: [&str; 6] = [
    "element",
    "arc_length",
    "damage_plus",
    "damage_minus",
    "damage_max",
    "life_years",
];

/// The table's columns after `element`, one value per element: the midpoints' arc
/// lengths `arc_length_element` (m), the damage at either fibre, the larger, the life.
pub fn columns(result: &FatigueResult, arc_length_element: &[f64]) -> Vec<Vec<f64>> {
    vec![
        arc_length_element.to_vec(),
        result.damage.iter().map(|d| d[0]).collect(),
        result.damage.iter().map(|d| d[1]).collect(),
        result.damage_max(),
        result.life_years(),
    ]
}

/// The table's text for `result`, with the element midpoints' arc lengths
/// `arc_length_element` (m).
pub fn table(result: &FatigueResult, arc_length_element: &[f64]) -> String {
    element_table(&COLUMNS, &columns(result, arc_length_element))
}
