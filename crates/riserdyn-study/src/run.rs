//! One case run into a results directory: its layout, its planned cost, how it ended,
//! and its `summary.json`. The command's `riserdyn run` and every case of a study use
//! these, so that a case's files are the same whichever ran it.

use riserdyn::environment::Wave;
use riserdyn::{RunFailure, RunReport, Simulation, SimulationError};
use riserdyn_io::case::LoadedCase;
use riserdyn_io::results::summary::{
    Column, InitialCatenary, IrregularSea, RunStatus, RunSummary, WarningEntry,
};
use riserdyn_io::results::ResultsLayout;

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

/// A run's end: its status, its work and the error that stopped it.
#[derive(Clone, Debug)]
pub struct Ended {
    /// How it ended.
    pub status: RunStatus,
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
                status: RunStatus::Completed,
                report: *r,
                error: None,
            },
            Err(f) => Self {
                status: match f.error {
                    SimulationError::Interrupted { .. } => RunStatus::Interrupted,
                    _ => RunStatus::Failed,
                },
                report: f.report,
                error: Some(f.error.to_string()),
            },
        }
    }
}

/// The `summary.json` of a run of `sim` (case `loaded`) that `ended` after `wall` s of
/// wall time.
pub fn summary(loaded: &LoadedCase, sim: &Simulation, ended: &Ended, wall: f64) -> RunSummary {
    let c = sim.catenary();
    let report = &ended.report;
    let statistics = report.statistics;
    RunSummary {
        case: loaded.resolved.clone(),
        case_origin: loaded.origin.clone(),
        elements: sim.system().elements(),
        end_time_s: report.end_time,
        error: ended.error.clone(),
        factorizations: statistics.factorizations,
        force_evaluations: statistics.force_evaluations,
        initial_catenary: InitialCatenary {
            bottom_tension_n: c.bottom_tension(),
            horizontal_tension_n: c.horizontal_tension(),
            laid_length_m: c.laid_length(),
            top_tension_n: c.top_tension(),
        },
        irregular_sea: irregular_sea(sim),
        newton_iterations: statistics.newton_iterations,
        outputs: report.outputs,
        overrides: loaded.overrides.clone(),
        program: "riserdyn".into(),
        rejected_steps: statistics.rejected_steps,
        status: ended.status,
        steps: statistics.steps,
        time_step_s: report.time_step,
        timeseries_columns: riserdyn_io::results::csv::COLUMNS
            .iter()
            .zip(riserdyn_io::results::csv::UNITS)
            .map(|(name, unit)| Column {
                name: name.to_string(),
                unit: unit.to_string(),
            })
            .collect(),
        version: env!("CARGO_PKG_VERSION").into(),
        wall_time_s: wall,
        warnings: sim
            .warnings()
            .iter()
            .map(|w| WarningEntry {
                key: w.key.clone(),
                kind: w.kind.name().into(),
                message: w.message.clone(),
            })
            .collect(),
    }
}

/// What an irregular sea became (None otherwise): its components, their significant
/// height and frequencies, and the fast kinematics' grid step and lattice spacing.
fn irregular_sea(sim: &Simulation) -> Option<IrregularSea> {
    match sim.system().environment().wave() {
        Some(Wave::Irregular(w)) => {
            let (lo, hi) = w.frequencies();
            Some(IrregularSea {
                components: w.len(),
                highest_frequency_hz: hi,
                kinematics_cell_m: w.cell(),
                kinematics_interval_s: w.interval(),
                lowest_frequency_hz: lo,
                significant_height_of_components_m: w.significant_height(),
            })
        }
        _ => None,
    }
}
