//! One case run into a results directory: its layout, its planned cost, how it ended,
//! and its `summary.json`. The command's `riserdyn run` and every case of a study use
//! these, so that a case's files are the same whichever ran it.

use riserdyn::environment::Wave;
use riserdyn::{RunFailure, RunReport, Simulation, SimulationError};
use riserdyn_io::case::LoadedCase;
use riserdyn_io::results::ResultsLayout;
use serde_json::json;

use crate::resources::Planned;

/// The results layout of a run of `sim`.
pub fn layout_of(loaded: &LoadedCase, sim: &Simulation) -> ResultsLayout {
    ResultsLayout {
        case_name: loaded.case.name.clone(),
        arc_length_node: sim.arc_lengths(),
        planned_records: usize::try_from(sim.output_times().total()).unwrap_or(usize::MAX),
        contents: loaded.case.contents.flow().is_some(),
    }
}

/// What a run of `sim` into `layout` will cost ([`crate::resources::check`]), with or
/// without `fields.nc`.
pub fn planned<'a>(
    loaded: &'a LoadedCase,
    sim: &Simulation,
    layout: &'a ResultsLayout,
    with_fields: bool,
) -> Planned<'a> {
    Planned {
        name: &loaded.case.name,
        estimate: sim.estimate(),
        layout,
        with_fields,
    }
}

/// How a run ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    /// It reached its duration.
    Completed,
    /// An error stopped it (divergence, a results file).
    Failed,
    /// A stop request ended it at an output time.
    Interrupted,
}

impl Status {
    /// The name in summary.json: `completed`, `failed`, `interrupted`.
    pub fn name(self) -> &'static str {
        match self {
            Status::Completed => "completed",
            Status::Failed => "failed",
            Status::Interrupted => "interrupted",
        }
    }
}

/// A run's end: its status, its work and the error that stopped it.
#[derive(Clone, Debug)]
pub struct Ended {
    /// How it ended.
    pub status: Status,
    /// The work done and the samples recorded.
    pub report: RunReport,
    /// The error that stopped it, if any.
    pub error: Option<String>,
}

impl Ended {
    /// The end of a run that returned `outcome`.
    pub fn of(outcome: &Result<RunReport, RunFailure>) -> Self {
        match outcome {
            Ok(r) => Self {
                status: Status::Completed,
                report: *r,
                error: None,
            },
            Err(f) => Self {
                status: match f.error {
                    SimulationError::Interrupted { .. } => Status::Interrupted,
                    _ => Status::Failed,
                },
                report: f.report,
                error: Some(f.error.to_string()),
            },
        }
    }
}

/// The `summary.json` of a run of `sim` (case `loaded`) that `ended` after `wall` s of
/// wall time.
pub fn summary(
    loaded: &LoadedCase,
    sim: &Simulation,
    ended: &Ended,
    wall: f64,
) -> serde_json::Value {
    let c = sim.catenary();
    let report = &ended.report;
    json!({
        "program": "riserdyn",
        "version": env!("CARGO_PKG_VERSION"),
        "status": ended.status.name(),
        "error": ended.error,
        "warnings": sim
            .warnings()
            .iter()
            .map(|w| json!({"kind": w.kind.name(), "key": w.key, "message": w.message}))
            .collect::<Vec<_>>(),
        "case_origin": loaded.origin,
        "overrides": loaded.overrides,
        "case": loaded.resolved,
        "elements": sim.system().elements(),
        "wall_time_s": wall,
        "steps": report.statistics.steps,
        "rejected_steps": report.statistics.rejected_steps,
        "force_evaluations": report.statistics.force_evaluations,
        "newton_iterations": report.statistics.newton_iterations,
        "factorizations": report.statistics.factorizations,
        "outputs": report.outputs,
        "end_time_s": report.end_time,
        "time_step_s": report.time_step,
        "timeseries_columns": riserdyn_io::results::csv::COLUMNS
            .iter()
            .zip(riserdyn_io::results::csv::UNITS)
            .map(|(name, unit)| json!({"name": name, "unit": unit}))
            .collect::<Vec<_>>(),
        "initial_catenary": {
            "horizontal_tension_n": c.horizontal_tension(),
            "top_tension_n": c.top_tension(),
            "bottom_tension_n": c.bottom_tension(),
            "laid_length_m": c.laid_length(),
        },
        "irregular_sea": irregular_sea(sim),
    })
}

/// What an irregular sea became (null otherwise): its components, their significant
/// height and frequencies, and the fast kinematics' grid step and lattice spacing.
fn irregular_sea(sim: &Simulation) -> serde_json::Value {
    match sim.system().environment().wave() {
        Some(Wave::Irregular(w)) => {
            let (lo, hi) = w.frequencies();
            json!({
                "components": w.len(),
                "significant_height_of_components_m": w.significant_height(),
                "lowest_frequency_hz": lo,
                "highest_frequency_hz": hi,
                "kinematics_interval_s": w.interval(),
                "kinematics_cell_m": w.cell(),
            })
        }
        _ => serde_json::Value::Null,
    }
}
