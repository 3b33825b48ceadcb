//! `fatigue.csv`: the fatigue damage of each element at its two fibres over the counted
//! window, and the life it implies ([`riserdyn::post::fatigue`]). One row per element,
//! the columns of [`COLUMNS`]: `element` (0 at the lower pin), `arc_length` of its
//! midpoint (m), `damage_plus` and `damage_minus` (the fibres on the side of the
//! positive bending moment and opposite, -), `damage_max` and `life_years` (the window
//! over DFF times `damage_max`, in years of 365.25 days; `inf` without damage).
//! Numbers as in timeseries.csv ([`super::csv::format_f64`]).

use riserdyn::post::fatigue::FatigueResult;

use super::csv::format_f64;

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

/// The table's text for `result`, with the element midpoints' arc lengths
/// `arc_length_element` (m).
pub fn table(result: &FatigueResult, arc_length_element: &[f64]) -> String {
    let mut text = COLUMNS.join(",") + "\n";
    let (max, life) = (result.damage_max(), result.life_years());
    for (j, ((d, s), (m, l))) in result
        .damage
        .iter()
        .zip(arc_length_element)
        .zip(max.iter().zip(&life))
        .enumerate()
    {
        text += &j.to_string();
        for v in [*s, d[0], d[1], *m, *l] {
            text.push(',');
            format_f64(&mut text, v);
        }
        text.push('\n');
    }
    text
}
