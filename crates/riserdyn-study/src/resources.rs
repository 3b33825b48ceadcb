//! What a run will take, checked before it starts: output records, disk, memory, work.
//!
//! Refused outright (exit 2), whatever `--force` says: more output records than
//! `fields.nc` can hold, more than [`ABSURD_STEPS`] steps, more results than the disk
//! has room for, more memory than the machine has free. Refused unless `--force`: results above [`LARGE_OUTPUT`]
//! bytes, or work above [`LARGE_WORK`] element evaluations (hours of one core).

use std::path::Path;

use riserdyn::RunEstimate;
use riserdyn_io::results::netcdf::MAX_RECORDS;
use riserdyn_io::results::{available_space, ResultsLayout};

/// Results larger than this need `--force`, bytes (10 GB).
pub const LARGE_OUTPUT: u64 = 10_000_000_000;

/// Work beyond this needs `--force`, element evaluations (force evaluations times
/// elements; at 0.1-0.3 µs each, 3 to 8 hours of one core).
pub const LARGE_WORK: f64 = 1e11;

/// More steps than this are refused even with `--force`: at a microsecond a step (a
/// riser of a few elements) it is eleven days.
pub const ABSURD_STEPS: f64 = 1e12;

/// One run's estimate and where its results go.
pub struct Planned<'a> {
    /// The case's name, for messages.
    pub name: &'a str,
    /// The library's estimate.
    pub estimate: RunEstimate,
    /// The results' layout.
    pub layout: &'a ResultsLayout,
    /// Whether it writes `fields.nc`.
    pub with_fields: bool,
}

impl Planned<'_> {
    /// Bytes of results.
    pub fn output_bytes(&self) -> u64 {
        self.layout.estimated_bytes(self.with_fields)
    }
}

/// Human-readable bytes (kB, MB, GB, TB; powers of 1000).
pub fn bytes(b: u64) -> String {
    let b = b as f64;
    match b {
        b if b < 1e6 => format!("{:.0} kB", (b / 1e3).ceil()),
        b if b < 1e9 => format!("{:.1} MB", b / 1e6),
        b if b < 1e12 => format!("{:.1} GB", b / 1e9),
        b => format!("{:.3e} TB", b / 1e12),
    }
}

/// One line on what a run will take.
pub fn describe(p: &Planned<'_>) -> String {
    let e = &p.estimate;
    format!(
        "about {:.3e} steps, {:.3e} force evaluations of {} elements, {} output samples, \
         {} of results, {} of memory",
        e.steps,
        e.force_evaluations,
        e.elements,
        e.outputs,
        bytes(p.output_bytes()),
        bytes(e.memory_bytes as u64)
    )
}

/// Free memory of the machine, bytes (`MemAvailable` of /proc/meminfo; `None` where
/// there is no such file).
fn available_memory() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = text.lines().find(|l| l.starts_with("MemAvailable:"))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024.0)
}

/// Checks runs that write into `out` (a study's cases, or one run) against the
/// machine and the limits ([`check_plan`], then the free disk space); the error says
/// what was estimated and what to change.
pub fn check(runs: &[Planned<'_>], out: &Path, force: bool) -> Result<(), String> {
    check_plan(runs, force)?;
    let total = total_bytes(runs);
    let free = available_space(out).map_err(|e| format!("cannot tell the free disk space: {e}"))?;
    if total > free {
        return Err(format!(
            "the results would take about {} and {} has {} free: lengthen \
             simulation.output_interval, shorten simulation.duration, or write elsewhere (--out)",
            bytes(total),
            out.display(),
            bytes(free)
        ));
    }
    Ok(())
}

fn total_bytes(runs: &[Planned<'_>]) -> u64 {
    runs.iter()
        .map(Planned::output_bytes)
        .fold(0, u64::saturating_add)
}

/// The checks that need no output directory: records, memory, and (without `force`)
/// the size of the results and the work.
pub fn check_plan(runs: &[Planned<'_>], force: bool) -> Result<(), String> {
    for p in runs {
        if p.with_fields && p.estimate.outputs > MAX_RECORDS as u64 {
            return Err(format!(
                "{}: simulation.duration / simulation.output_interval gives {} output samples; \
                 fields.nc holds at most {MAX_RECORDS}: lengthen simulation.output_interval",
                p.name, p.estimate.outputs
            ));
        }
    }
    let absurd = |s: f64| !s.is_finite() || s > ABSURD_STEPS;
    if let Some(p) = runs.iter().find(|p| absurd(p.estimate.steps)) {
        return Err(format!(
            "{}: the run would take {:.3e} steps (more than {ABSURD_STEPS:e}, weeks of \
             computing): check simulation.duration and simulation.time_step",
            p.name, p.estimate.steps
        ));
    }
    let memory = runs
        .iter()
        .map(|p| p.estimate.memory_bytes)
        .fold(0.0, f64::max);
    if let Some(free) = available_memory() {
        if memory > free {
            return Err(format!(
                "a run needs about {} of memory and the machine has {} free \
                 (riser.elements = {}): use fewer elements",
                bytes(memory as u64),
                bytes(free as u64),
                runs.iter().map(|p| p.estimate.elements).max().unwrap_or(0)
            ));
        }
    }
    let total = total_bytes(runs);
    if force {
        return Ok(());
    }
    if total > LARGE_OUTPUT {
        return Err(format!(
            "the results would take about {} (more than {}): lengthen \
             simulation.output_interval or shorten simulation.duration, or pass --force",
            bytes(total),
            bytes(LARGE_OUTPUT)
        ));
    }
    if let Some(p) = runs
        .iter()
        .find(|p| p.estimate.element_evaluations() > LARGE_WORK)
    {
        return Err(format!(
            "{}: the run would take {} (more than {LARGE_WORK:e} element evaluations, hours \
             of one core): check simulation.duration, simulation.time_step and riser.elements, \
             or pass --force",
            p.name,
            describe(p)
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bytes_read_as_people_write_them() {
        assert_eq!(bytes(1), "1 kB");
        assert_eq!(bytes(25_300_000), "25.3 MB");
        assert_eq!(bytes(51_000_000_000), "51.0 GB");
    }
}
