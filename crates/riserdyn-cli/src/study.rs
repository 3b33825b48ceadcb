//! `riserdyn study`: run every case of a study in parallel (one results directory per
//! case), then write the study's figures and report.
//!
//! Each case runs on one thread from start to end, so its results do not depend on the
//! number of threads (tested: identical files with 1 and 2 jobs).

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::Instant;

use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use riserdyn::model::{Case, Contents, SlugModel};
use riserdyn::output::{RecordError, Recorder, Sample};
use riserdyn::post::collect::{Collector, Tee};
use riserdyn::{RunReport, Simulation};
use riserdyn_io::results::ResultsWriter;
use riserdyn_io::study::{Study, StudyCase};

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
    pub modal: Result<crate::modes_cmd::ModalAnalysis, String>,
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

/// The forcing frequencies of a case: the wave's and the slugs' (U_m / L_s, or the range
/// of model 2), Hz.
pub fn forcing_frequencies(case: &Case) -> Vec<(String, f64)> {
    let mut f = Vec::new();
    if let Some(period) = case.waves.as_ref().and_then(|w| w.peak_period()) {
        f.push(("wave".to_string(), 1.0 / period));
    }
    if let Contents::Slug { model, flow, .. } = &case.contents {
        match model {
            SlugModel::Constant { wavelength } => {
                f.push(("slug".into(), flow.velocity / wavelength))
            }
            SlugModel::Inclination {
                wavelength_min,
                wavelength_max,
                ..
            } => {
                f.push(("slug (slowest)".into(), flow.velocity / wavelength_max));
                f.push(("slug (fastest)".into(), flow.velocity / wavelength_min));
            }
        }
    }
    f
}

/// Advances a shared progress bar by the simulated time.
struct Progress<'a> {
    bar: &'a ProgressBar,
    last: f64,
}

impl Recorder for Progress<'_> {
    fn record(&mut self, s: &Sample<'_>) -> Result<(), RecordError> {
        let step = ((s.time - self.last) * 1e3).round().max(0.0) as u64;
        self.bar.inc(step);
        self.last = s.time;
        Ok(())
    }
}

fn run_case(
    c: &StudyCase,
    sim: &Simulation,
    dir: &Path,
    study: &Study,
    bar: &ProgressBar,
    stop: &AtomicBool,
) -> Result<CaseOutcome, String> {
    let (start_up, snapshots) = (study.start_up, &study.snapshots);
    let case = &c.loaded.case;
    let layout = crate::layout_of(&c.loaded, sim);
    let create = if study.fields {
        ResultsWriter::create
    } else {
        ResultsWriter::create_without_fields
    };
    let writer =
        create(&dir.join(&c.name), &layout).map_err(|e| format!("case {}: {e}", c.name))?;
    let collector = Collector::new(case.riser.element_count(), start_up, snapshots.to_vec());
    let mut recorder = Tee(Tee(writer, collector), Progress { bar, last: 0.0 });
    let start = Instant::now();
    let outcome = sim.run_until(&mut recorder, stop);
    let wall_time = start.elapsed().as_secs_f64();
    let Tee(Tee(writer, collected), _) = recorder;
    let ended = crate::Ended::of(&outcome);
    let summary = crate::summary(&c.loaded, sim, &ended, wall_time);
    writer
        .finish(&summary)
        .map_err(|e| format!("case {}: {e}", c.name))?;
    Ok(CaseOutcome {
        name: c.name.clone(),
        description: c.description.clone(),
        sweep: c.sweep.clone(),
        forcing: forcing_frequencies(case),
        case: case.clone(),
        collected,
        report: ended.report,
        error: ended.error,
        interrupted: ended.status == crate::Status::Interrupted,
        warnings: sim.warnings().iter().map(ToString::to_string).collect(),
        wall_time,
        arc_length_node: sim.arc_lengths(),
        laid_length: sim.catenary().laid_length(),
        modal: if study.modes > 0 && ended.status != crate::Status::Interrupted {
            crate::modes_cmd::analyse(sim, study.modes)
        } else {
            Err("not asked for (modes = 0 in the study file)".into())
        },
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

/// Runs every case of `study` on `jobs` threads, writing `out/<case>/`; shows progress
/// on stderr when it is a terminal. Every case is set up (and its cost checked by
/// [`resources::check`](crate::resources::check)) before the first runs. When `stop`
/// turns true, the running cases stop at their next output time with their files
/// finished, and the cases not yet started are left out of the outcome.
pub fn run_study(
    study: &Study,
    out: &Path,
    jobs: usize,
    quiet: bool,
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
        .map(|(c, sim)| crate::layout_of(&c.loaded, sim))
        .collect();
    let planned: Vec<_> = study
        .cases
        .iter()
        .zip(&sims)
        .zip(&layouts)
        .map(|((c, sim), layout)| crate::planned(&c.loaded, sim, layout, study.fields))
        .collect();
    crate::resources::check(&planned, out, force).map_err(StudyFailure::Refused)?;

    let total_ms: u64 = study
        .cases
        .iter()
        .map(|c| (c.loaded.case.simulation.duration * 1e3).round() as u64)
        .sum();
    let bar = if !quiet && std::io::stderr().is_terminal() {
        let bar = ProgressBar::new(total_ms);
        bar.set_style(
            ProgressStyle::with_template("{bar:40} {msg}  simulated {pos}/{len} ms, ETA {eta}")
                .expect("valid template"),
        );
        bar
    } else {
        ProgressBar::hidden()
    };
    let done = AtomicUsize::new(0);
    let running = AtomicUsize::new(0);
    let n = study.cases.len();
    let message = |done: usize, running: usize| format!("{done}/{n} cases done, {running} running");
    bar.set_message(message(0, 0));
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
                bar.set_message(message(done.load(Ordering::SeqCst), r));
                let outcome = run_case(c, sim, out, study, &bar, stop);
                let r = running.fetch_sub(1, Ordering::SeqCst) - 1;
                let d = done.fetch_add(1, Ordering::SeqCst) + 1;
                bar.set_message(message(d, r));
                Some(outcome)
            })
            .collect()
    });
    bar.finish_and_clear();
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
