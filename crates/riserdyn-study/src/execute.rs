//! A study run end to end, as `riserdyn study` and the Python package run it: the study
//! loaded by name or file, optionally one shard of it, every case checked, the cases run
//! into `out/<case>/`, then the report written into `out/study/` (a whole study) or the
//! shard's outcomes kept for [`merge`] (a shard).
//!
//! A whole study holds the lock of `out` while it runs. A shard does not: the shards of
//! one study may share `out` (each case's directory is locked by its own writer, and
//! each shard's manifest has its own name), which is how a task scheduler such as Dask
//! runs a study a case at a time (a shard k/N with N the number of cases), and reruns a
//! case whose worker died.

use std::io;
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;

use riserdyn_io::results::lock::DirectoryLock;
use riserdyn_io::study::{load_study, CaseLimit, Study};

use crate::shards::{self, Shard};
use crate::study::{run_study, study_dir, StudyFailure, StudyOutcome, StudyProgress};

/// How to run a study.
#[derive(Clone, Copy, Debug)]
pub struct Options {
    /// Cases run at once (threads), at least 1.
    pub jobs: usize,
    /// Run cases with unusual input, studies past the case cap, runs past the resource
    /// checks.
    pub force: bool,
    /// Only this slice of the cases (None: all).
    pub shard: Option<Shard>,
}

/// How a study run ended.
#[derive(Debug)]
pub enum Finished {
    /// Every case ran; the report is in the directory `report`.
    Report {
        /// The study as run.
        outcome: StudyOutcome,
        /// `out/study`.
        report: PathBuf,
    },
    /// A shard's cases ran; their outcomes are kept for [`merge`].
    Shard {
        /// The shard's cases.
        outcome: StudyOutcome,
        /// Which shard.
        shard: Shard,
    },
    /// A stop request cut the study short; no report.
    Interrupted {
        /// The cases run or cut short (`interrupted` in their outcome).
        outcome: StudyOutcome,
        /// The number of cases the study (or shard) has.
        cases: usize,
    },
}

/// Why a study did not run.
#[derive(Debug, thiserror::Error)]
pub enum ExecuteError {
    /// The study or a case is invalid, or too large to run without `force`.
    #[error("{0}")]
    Refused(String),
    /// A case's input is unusual (see `riserdyn check`); `force` runs it anyway.
    #[error("case {case}: {message}")]
    Unusual {
        /// The case's name.
        case: String,
        /// What is unusual.
        message: String,
    },
    /// A case's results could not be written, or the threads not started.
    #[error("{0}")]
    Failed(String),
    /// The output directory could not be created or locked (another run holds it:
    /// kind `ResourceBusy`), or the report or a shard's outcomes not written.
    #[error("{context}: {source}")]
    Io {
        /// What was being done.
        context: String,
        /// The error.
        source: io::Error,
    },
}

fn io_error(context: String) -> impl FnOnce(io::Error) -> ExecuteError {
    move |source| ExecuteError::Io { context, source }
}

/// Where a study's results go when no directory is given: `study-<name>` (the name in
/// the study file).
pub fn default_out(study: &str) -> Result<PathBuf, ExecuteError> {
    let loaded = load_study(study, CaseLimit::Unlimited)
        .map_err(|e| ExecuteError::Refused(e.to_string()))?;
    Ok(PathBuf::from(format!("study-{}", loaded.name)))
}

/// The names of the cases of `study` (a built-in name or a study file), in study order:
/// what a scheduler hands out as shards k/N of one case each.
pub fn case_names(study: &str, force: bool) -> Result<Vec<String>, ExecuteError> {
    let limit = if force {
        CaseLimit::Unlimited
    } else {
        CaseLimit::Capped
    };
    let loaded = load_study(study, limit).map_err(|e| ExecuteError::Refused(e.to_string()))?;
    Ok(loaded.cases.into_iter().map(|c| c.name).collect())
}

/// Runs the study `study` (a built-in name or a study file) into `out` with `options`,
/// telling `progress` how it goes; `stop` turning true ends the running cases at their
/// next output time (their files finished) and starts no more.
pub fn run(
    study: &str,
    out: &Path,
    options: Options,
    progress: &dyn StudyProgress,
    stop: &AtomicBool,
) -> Result<Finished, ExecuteError> {
    let limit = if options.force {
        CaseLimit::Unlimited
    } else {
        CaseLimit::Capped
    };
    let mut loaded = load_study(study, limit).map_err(|e| ExecuteError::Refused(e.to_string()))?;
    if let Some(shard) = options.shard {
        shards::select(&mut loaded, shard);
    }
    if !options.force {
        for c in &loaded.cases {
            if let Some(message) = c.loaded.unusual_message() {
                return Err(ExecuteError::Unusual {
                    case: c.name.clone(),
                    message,
                });
            }
        }
    }
    std::fs::create_dir_all(out).map_err(io_error(format!("creating {}", out.display())))?;
    let _lock = match options.shard {
        None => Some(
            DirectoryLock::acquire(out).map_err(io_error(format!("locking {}", out.display())))?,
        ),
        Some(_) => None,
    };
    let outcome = run_study(
        &loaded,
        out,
        options.jobs.max(1),
        progress,
        options.force,
        stop,
    )
    .map_err(|e| match e {
        StudyFailure::Refused(e) => ExecuteError::Refused(e),
        StudyFailure::Failed(e) => ExecuteError::Failed(e),
    })?;
    if outcome.interrupted {
        return Ok(Finished::Interrupted {
            outcome,
            cases: loaded.cases.len(),
        });
    }
    if let Some(shard) = options.shard {
        shards::write(out, &shards::study_reference(study), shard, &outcome).map_err(io_error(
            format!("writing the shard's outcomes into {}", out.display()),
        ))?;
        return Ok(Finished::Shard { outcome, shard });
    }
    let report = write_report(out, &loaded, &outcome)?;
    Ok(Finished::Report { outcome, report })
}

/// The report of a study run in shards whose results are in `dirs`, written into
/// `out/study`: its directory and the merged outcome.
pub fn merge(dirs: &[PathBuf], out: &Path) -> Result<(StudyOutcome, PathBuf), ExecuteError> {
    let (study, outcome) = shards::merge(dirs).map_err(ExecuteError::Refused)?;
    std::fs::create_dir_all(out).map_err(io_error(format!("creating {}", out.display())))?;
    let report = write_report(out, &study, &outcome)?;
    Ok((outcome, report))
}

/// Writes the report of `outcome` into `out/study`, returning that directory.
fn write_report(
    out: &Path,
    study: &Study,
    outcome: &StudyOutcome,
) -> Result<PathBuf, ExecuteError> {
    let dir = study_dir(out);
    crate::report::write(&dir, study, outcome).map_err(io_error(format!(
        "writing the report into {}",
        dir.display()
    )))?;
    Ok(dir)
}
