//! Progress bars on stderr when it is a terminal: a run's, a recorder beside the
//! results ([`RunBar`]: simulated time, its rate, ETA), and a study's ([`StudyBar`]).

use std::io::IsTerminal;
use std::time::Instant;

use indicatif::{ProgressBar, ProgressStyle};
use riserdyn::output::{RecordError, Recorder, Sample};
use riserdyn_study::study::StudyProgress;

/// A run's bar: simulated milliseconds, the rate and the ETA; hidden when `quiet` or
/// stderr is not a terminal.
pub struct RunBar {
    bar: Option<ProgressBar>,
    /// Simulated duration, s.
    duration: f64,
    /// Wall-clock start of the run.
    start: Instant,
}

impl RunBar {
    /// A bar for a run of `duration` s.
    pub fn new(duration: f64, quiet: bool) -> Self {
        let bar = (!quiet && std::io::stderr().is_terminal()).then(|| {
            let bar = ProgressBar::new((duration * 1e3).round() as u64);
            bar.set_style(
                ProgressStyle::with_template("{bar:40} {msg}, ETA {eta}").expect("valid template"),
            );
            bar.set_message(format!("t = 0.0 s of {duration} s"));
            bar
        });
        Self {
            bar,
            duration,
            start: Instant::now(),
        }
    }

    /// Removes the bar.
    pub fn finish(self) {
        if let Some(bar) = self.bar {
            bar.finish_and_clear();
        }
    }
}

impl Recorder for RunBar {
    fn record(&mut self, sample: &Sample<'_>) -> Result<(), RecordError> {
        if let Some(bar) = &self.bar {
            bar.set_position((sample.time * 1e3).round() as u64);
            let wall = self.start.elapsed().as_secs_f64();
            let rate = if wall > 0.0 {
                format!(", {:.1} s simulated per s", sample.time / wall)
            } else {
                String::new()
            };
            bar.set_message(format!(
                "t = {:.1} s of {} s{rate}",
                sample.time, self.duration
            ));
        }
        Ok(())
    }
}

/// A study's bar: simulated milliseconds of all its cases, and how many are done and
/// running; hidden when `quiet` or stderr is not a terminal.
pub struct StudyBar {
    bar: ProgressBar,
    cases: std::sync::atomic::AtomicUsize,
}

impl StudyBar {
    pub fn new(quiet: bool) -> Self {
        let bar = if !quiet && std::io::stderr().is_terminal() {
            let bar = ProgressBar::new(0);
            bar.set_style(
                ProgressStyle::with_template("{bar:40} {msg}  simulated {pos}/{len} ms, ETA {eta}")
                    .expect("valid template"),
            );
            bar
        } else {
            ProgressBar::hidden()
        };
        Self {
            bar,
            cases: Default::default(),
        }
    }
}

impl StudyProgress for StudyBar {
    fn begin(&self, cases: usize, simulated: f64) {
        use std::sync::atomic::Ordering;
        self.cases.store(cases, Ordering::Relaxed);
        self.bar.set_length((simulated * 1e3).round() as u64);
        self.cases(0, 0);
    }

    fn cases(&self, done: usize, running: usize) {
        let n = self.cases.load(std::sync::atomic::Ordering::Relaxed);
        self.bar
            .set_message(format!("{done}/{n} cases done, {running} running"));
    }

    fn simulated(&self, dt: f64) {
        self.bar.inc((dt * 1e3).round() as u64);
    }

    fn end(&self) {
        self.bar.finish_and_clear();
    }
}
