//! The fatigue section of a study report: each case's worst damage and life, and, when
//! the study gives the cases' occurrences (a scatter of sea states), their damage
//! combined into the annual damage and fatigue life along the riser, with a figure of
//! the life along the arc length and each case's share of the damage at the worst point.
//!
//! The annual damage of element j is D_a(j) = Σ_i p_i D_i(j) / T_i · (one year), with
//! p_i the occurrence of case i, D_i(j) its damage (the larger fibre's) over its counted
//! window T_i; the life is 1 / (DFF · D_a(j)) years, with the largest DFF of the cases.

use riserdyn::post::fatigue::{FatigueResult, SECONDS_PER_YEAR};

use crate::document::{table, Block};
use crate::figure::{Figure, Panel, Series};
use crate::study::{CaseOutcome, StudyOutcome};

/// Worst points labelled on the life figure and listed under it.
const LABELLED: usize = 3;

/// The annual damage along the riser of the cases `with` (case, its fatigue, its
/// occurrence), element by element; None when their meshes differ.
pub fn annual_damage(with: &[(&CaseOutcome, &FatigueResult, f64)]) -> Option<Vec<f64>> {
    let elements = with.first()?.1.damage.len();
    if with.iter().any(|(_, f, _)| f.damage.len() != elements) {
        return None;
    }
    let mut annual = vec![0.0; elements];
    for (_, f, p) in with {
        if f.window > 0.0 {
            for (a, d) in annual.iter_mut().zip(f.damage_max()) {
                *a += p * d / f.window * SECONDS_PER_YEAR;
            }
        }
    }
    Some(annual)
}

fn sci(v: f64) -> String {
    if v.is_finite() {
        format!("{v:.3e}")
    } else {
        "∞".into()
    }
}

/// The section's blocks and figures (none when no case computed fatigue).
pub fn section(outcome: &StudyOutcome) -> (Vec<Block>, Vec<Figure>) {
    let cases: Vec<(&CaseOutcome, &FatigueResult)> = outcome
        .cases
        .iter()
        .filter_map(|c| c.fatigue.as_ref().map(|f| (c, f)))
        .collect();
    if cases.is_empty() {
        return (Vec::new(), Vec::new());
    }
    let mut blocks = vec![
        Block::Heading(2, "Fatigue".into()),
        Block::Para(
            "Miner's damage over each case's counted window at the worst element and fibre \
             (hot-spot stress SCF (T_w/A ± M D_o/2I), rainflow counting after ASTM E1049-85, \
             the case's S-N curve; docs/model.md, \"Fatigue\"); the life is the window over \
             DFF times that damage. Every element's damage is in the case's `fatigue.csv`."
                .into(),
        ),
    ];
    let rows = cases
        .iter()
        .map(|(c, f)| {
            let (j, fibre, d) = f.worst();
            let arc = c.arc_length_element();
            vec![
                c.name.clone(),
                f.settings.curve.name.clone(),
                format!("{}", f.settings.scf),
                format!("{:.0}", f.window),
                format!("{:.1}", arc.get(j).copied().unwrap_or(f64::NAN)),
                riserdyn::post::fatigue::FIBRES[fibre].into(),
                sci(d),
                sci(f.life_years().get(j).copied().unwrap_or(f64::INFINITY)),
                c.occurrence.map_or("—".into(), |p| format!("{p:.4}")),
            ]
        })
        .collect();
    blocks.push(table(
        &[
            "case",
            "S-N curve",
            "SCF",
            "window (s)",
            "worst at s (m)",
            "fibre",
            "damage",
            "life (years)",
            "occurrence",
        ],
        rows,
    ));
    let weighted: Vec<(&CaseOutcome, &FatigueResult, f64)> = cases
        .iter()
        .filter_map(|(c, f)| c.occurrence.map(|p| (*c, *f, p)))
        .collect();
    if weighted.is_empty() {
        return (blocks, Vec::new());
    }
    let Some(annual) = annual_damage(&weighted) else {
        blocks.push(Block::Para(
            "The cases' meshes differ: their damage is not combined into an annual damage.".into(),
        ));
        return (blocks, Vec::new());
    };
    let dff = weighted
        .iter()
        .map(|(_, f, _)| f.settings.dff)
        .fold(1.0, f64::max);
    let arc = weighted[0].0.arc_length_element();
    let life: Vec<f64> = annual.iter().map(|a| 1.0 / (dff * a)).collect();
    let mut order: Vec<usize> = (0..life.len()).collect();
    order.sort_by(|&a, &b| life[a].total_cmp(&life[b]));
    let worst = order[0];
    blocks.push(Block::Heading(3, "Over the scatter of sea states".into()));
    blocks.push(Block::Para(format!(
        "The {} cases weighted by their occurrence (summing to {:.4}): annual damage \
         D_a = Σ p_i D_i / T_i per year at each element, life 1 / (DFF D_a) with DFF = {dff}. \
         The shortest life is {} years at s = {:.1} m (element {worst}).",
        weighted.len(),
        weighted.iter().map(|w| w.2).sum::<f64>(),
        sci(life[worst]),
        arc[worst]
    )));
    let contributions = weighted
        .iter()
        .map(|(c, f, p)| {
            let d = f.damage_max()[worst];
            let share = if f.window > 0.0 {
                p * d / f.window * SECONDS_PER_YEAR
            } else {
                0.0
            };
            vec![
                c.name.clone(),
                format!("{p:.4}"),
                sci(share),
                format!("{:.1}", 100.0 * share / annual[worst]),
            ]
        })
        .collect();
    blocks.push(table(
        &[
            "case",
            "occurrence",
            "annual damage at the worst point",
            "share (%)",
        ],
        contributions,
    ));
    // log10 of the life on a linear axis: plotters' logarithmic axis draws no labels
    // for values of 1e12 years and more, which a mild case reaches.
    let mut panel = Panel::new(
        "",
        "arc length from the lower pin (m)",
        "log10 of the fatigue life (years)",
        vec![Series {
            label: format!("annual, DFF {dff}"),
            color: 0,
            dashed: false,
            points: arc
                .iter()
                .copied()
                .zip(life.iter().map(|l| l.log10()))
                .collect(),
        }],
    );
    panel.markers = order
        .iter()
        .take(LABELLED)
        .map(|&j| (arc[j], format!("{} y at {:.0} m", sci(life[j]), arc[j])))
        .collect();
    let figure = Figure {
        file: "fatigue-life".into(),
        paper: String::new(),
        title: "Fatigue life along the riser over the scatter of sea states".into(),
        caption: format!(
            "Fatigue life along the riser (its log10), from the occurrence-weighted damage \
             of {} cases; the {LABELLED} shortest lives marked.",
            weighted.len()
        ),
        cases: weighted.iter().map(|w| w.0.name.clone()).collect(),
        columns: 1,
        panels: vec![panel],
    };
    blocks.push(Block::Figure(figure.file.clone(), figure.caption.clone()));
    (blocks, vec![figure])
}

#[cfg(test)]
mod tests {
    use super::*;
    use riserdyn::post::fatigue::{FatigueSettings, SnCurve};

    #[test]
    fn annual_damage_is_the_occurrence_weighted_rate() {
        let settings = FatigueSettings {
            curve: SnCurve::dnv("D-air").unwrap(),
            scf: 1.0,
            dff: 3.0,
            start_time: 0.0,
            outer_diameter: 0.4,
            inner_diameter: 0.3,
            steel_area: None,
            section_modulus: None,
        };
        let result = |d: f64, window: f64| FatigueResult {
            settings: settings.clone(),
            damage: vec![[d, 0.5 * d], [2.0 * d, d]],
            window,
            cycles: 1.0,
        };
        let (_, outcome) = crate::testing::synthetic();
        let c = &outcome.cases[0];
        let (a, b) = (result(1e-9, 100.0), result(3e-9, 300.0));
        let annual = annual_damage(&[(c, &a, 0.25), (c, &b, 0.75)]).unwrap();
        let rate = 0.25 * 1e-9 / 100.0 + 0.75 * 3e-9 / 300.0;
        assert!((annual[0] / (rate * SECONDS_PER_YEAR) - 1.0).abs() < 1e-12);
        assert!((annual[1] / (2.0 * rate * SECONDS_PER_YEAR) - 1.0).abs() < 1e-12);
    }
}
