//! The study runner: every case of a study in parallel (one results directory per
//! case), each collected for the report ([`run_study`]).
//!
//! Each case runs on one thread from start to end, so its results do not depend on the
//! number of threads (tested: identical files with 1 and 2 jobs).

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::Instant;

use rayon::prelude::*;
use riserdyn::model::Case;
use riserdyn::output::{RecordError, Recorder, Sample};
use riserdyn::post::collect::{Collector, Tee};
use riserdyn::post::extremes::ExtremesRecorder;
use riserdyn::post::fatigue::FatigueResult;
use riserdyn::{RunReport, Simulation};
use riserdyn_io::results::ResultsWriter;
use riserdyn_io::study::{Study, StudyCase};

use crate::forcing::forcing_frequencies;
use crate::modal::ModalAnalysis;
use crate::run::{layout_of, planned, run_into};
use riserdyn_io::results::summary::RunStatus;

/// What a study reports while it runs, for a front end to show (a progress bar, a
/// notebook widget); every method does nothing unless overridden. Called from the
/// study's worker threads.
pub trait StudyProgress: Sync {
    /// Before the first case: the number of cases and their total simulated time, s.
    fn begin(&self, _cases: usize, _simulated: f64) {}
    /// Cases finished and running changed.
    fn cases(&self, _done: usize, _running: usize) {}
    /// Some case advanced by `dt` s of simulated time.
    fn simulated(&self, _dt: f64) {}
    /// After the last case.
    fn end(&self) {}
}

/// Progress that shows nothing.
pub struct Silent;

impl StudyProgress for Silent {}

/// What one case of a study produced.
#[derive(Debug)]
pub struct CaseOutcome {
    /// Short name (T1, TB3, ...).
    pub name: String,
    /// Description from the study file.
    pub description: String,
    /// The sweep of the study file it comes from, if any.
    pub sweep: Option<String>,
    /// The case as run.
    pub case: Case,
    /// The forcing frequencies to look for in its spectra: (what, Hz).
    pub forcing: Vec<(String, f64)>,
    /// Histories, statistics along the riser and configurations.
    pub collected: Collector,
    /// Solver statistics.
    pub report: RunReport,
    /// The error that stopped the run early, if any.
    pub error: Option<String>,
    /// Whether a stop signal ended the run early.
    pub interrupted: bool,
    /// Warnings of the simulation.
    pub warnings: Vec<String>,
    /// Wall time of the run, s.
    pub wall_time: f64,
    /// Unstretched arc length of each node, m.
    pub arc_length_node: Vec<f64>,
    /// The initial catenary's laid length on the seabed, m.
    pub laid_length: f64,
    /// Static equilibrium, the lowest natural modes, and (slug model 1) the modes the
    /// slug load drives; or why there are none.
    pub modal: Result<ModalAnalysis, String>,
    /// Its fatigue damage, when the case has `[fatigue]`.
    pub fatigue: Option<FatigueResult>,
    /// The extremes along the riser (None from a shard of an earlier version).
    pub extremes: Option<ExtremesRecorder>,
    /// The share of the time its conditions occur, when the study gives it.
    pub occurrence: Option<f64>,
}

impl CaseOutcome {
    /// Unstretched arc length of each element's midpoint from the lower pin, m.
    pub fn arc_length_element(&self) -> Vec<f64> {
        self.arc_length_node
            .windows(2)
            .map(|w| 0.5 * (w[0] + w[1]))
            .collect()
    }
}

/// A whole study's results.
#[derive(Debug)]
pub struct StudyOutcome {
    /// Name of the study.
    pub name: String,
    /// Title.
    pub title: String,
    /// Start-up time excluded from statistics and spectra, s.
    pub start_up: f64,
    /// The cases, in study order (those run, when interrupted).
    pub cases: Vec<CaseOutcome>,
    /// Whether a stop signal cut the study short.
    pub interrupted: bool,
    /// Wall time of the whole study, s.
    pub wall_time: f64,
    /// Threads used.
    pub jobs: usize,
}

/// Reports each sample's advance in simulated time.
struct Progress<'a> {
    progress: &'a dyn StudyProgress,
    last: f64,
}

impl Recorder for Progress<'_> {
    fn record(&mut self, s: &Sample<'_>) -> Result<(), RecordError> {
        self.progress.simulated((s.time - self.last).max(0.0));
        self.last = s.time;
        Ok(())
    }
}

fn run_case(
    c: &StudyCase,
    sim: &Simulation,
    dir: &Path,
    study: &Study,
    progress: &dyn StudyProgress,
    stop: &AtomicBool,
) -> Result<CaseOutcome, String> {
    let (start_up, snapshots) = (study.start_up, &study.snapshots);
    let case = &c.loaded.case;
    let layout = layout_of(&c.loaded, sim);
    let create = if study.fields {
        ResultsWriter::create
    } else {
        ResultsWriter::create_without_fields
    };
    let writer =
        create(&dir.join(&c.name), &layout).map_err(|e| format!("case {}: {e}", c.name))?;
    let collector = Collector::new(case.riser.element_count(), start_up, snapshots.to_vec());
    let mut side = Tee(
        collector,
        Progress {
            progress,
            last: 0.0,
        },
    );
    let end = run_into(&c.loaded, sim, writer, &layout, &mut side, stop)
        .map_err(|e| format!("case {}: {e}", c.name))?;
    let Tee(collected, _) = side;
    let (ended, wall_time, fatigue) = (end.ended, end.wall_time, end.fatigue);
    let extremes = Some(end.extremes);
    Ok(CaseOutcome {
        name: c.name.clone(),
        description: c.description.clone(),
        sweep: c.sweep.clone(),
        forcing: forcing_frequencies(case),
        case: case.clone(),
        collected,
        report: ended.report,
        error: ended.error,
        interrupted: ended.status == RunStatus::Interrupted,
        warnings: sim.warnings().iter().map(ToString::to_string).collect(),
        wall_time,
        arc_length_node: sim.arc_lengths(),
        laid_length: sim.catenary().laid_length(),
        modal: if study.modes > 0 && ended.status != RunStatus::Interrupted {
            crate::modal::analyse(sim, study.modes)
        } else {
            Err("not asked for (modes = 0 in the study file)".into())
        },
        fatigue,
        extremes,
        occurrence: c.occurrence,
    })
}

/// Why a study did not run to its end.
#[derive(Debug)]
pub enum StudyFailure {
    /// A case is invalid or has no initial shape, or the study is too large to run
    /// (exit 2).
    Refused(String),
    /// A case's results could not be written, or the threads not started (exit 1).
    Failed(String),
}

/// Runs every case of `study` on `jobs` threads, writing `out/<case>/`, telling
/// `progress` how it goes. Every case is set up (and its cost checked by
/// [`resources::check`](crate::resources::check)) before the first runs. When `stop`
/// turns true, the running cases stop at their next output time with their files
/// finished, and the cases not yet started are left out of the outcome.
pub fn run_study(
    study: &Study,
    out: &Path,
    jobs: usize,
    progress: &dyn StudyProgress,
    force: bool,
    stop: &AtomicBool,
) -> Result<StudyOutcome, StudyFailure> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .map_err(|e| StudyFailure::Failed(e.to_string()))?;
    let sims: Vec<Simulation> = pool
        .install(|| {
            study
                .cases
                .par_iter()
                .map(|c| {
                    Simulation::new(&c.loaded.case).map_err(|e| format!("case {}: {e}", c.name))
                })
                .collect::<Result<Vec<_>, _>>()
        })
        .map_err(StudyFailure::Refused)?;
    let layouts: Vec<_> = study
        .cases
        .iter()
        .zip(&sims)
        .map(|(c, sim)| layout_of(&c.loaded, sim))
        .collect();
    let planned: Vec<_> = study
        .cases
        .iter()
        .zip(&sims)
        .zip(&layouts)
        .map(|((c, sim), layout)| planned(&c.loaded, sim, layout, study.fields))
        .collect();
    crate::resources::check(&planned, out, force).map_err(StudyFailure::Refused)?;

    let n = study.cases.len();
    let simulated = study
        .cases
        .iter()
        .map(|c| c.loaded.case.simulation.duration)
        .sum();
    progress.begin(n, simulated);
    let done = AtomicUsize::new(0);
    let running = AtomicUsize::new(0);
    let start = Instant::now();
    let results: Vec<Option<Result<CaseOutcome, String>>> = pool.install(|| {
        study
            .cases
            .par_iter()
            .zip(&sims)
            .map(|(c, sim)| {
                if stop.load(Ordering::SeqCst) {
                    return None;
                }
                let r = running.fetch_add(1, Ordering::SeqCst) + 1;
                progress.cases(done.load(Ordering::SeqCst), r);
                let outcome = run_case(c, sim, out, study, progress, stop);
                let r = running.fetch_sub(1, Ordering::SeqCst) - 1;
                let d = done.fetch_add(1, Ordering::SeqCst) + 1;
                progress.cases(d, r);
                Some(outcome)
            })
            .collect()
    });
    progress.end();
    let cases = results
        .into_iter()
        .flatten()
        .collect::<Result<Vec<_>, _>>()
        .map_err(StudyFailure::Failed)?;
    Ok(StudyOutcome {
        name: study.name.clone(),
        title: study.title.clone(),
        start_up: study.start_up,
        interrupted: cases.len() < n || cases.iter().any(|c| c.interrupted),
        cases,
        wall_time: start.elapsed().as_secs_f64(),
        jobs,
    })
}

/// The study directory: `out/study`.
pub fn study_dir(out: &Path) -> PathBuf {
    out.join("study")
}
