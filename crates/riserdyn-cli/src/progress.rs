//! A recorder wrapper that shows a progress bar (simulated time, rate, ETA) on stderr
//! when stderr is a terminal, and passes every sample on.

use std::io::IsTerminal;

use indicatif::{ProgressBar, ProgressStyle};
use riserdyn::output::{RecordError, Recorder, Sample};

/// Passes samples to `inner` and advances a progress bar in simulated milliseconds.
pub struct WithProgress<R> {
    inner: R,
    bar: Option<ProgressBar>,
}

impl<R: Recorder> WithProgress<R> {
    /// Wraps `inner` for a run of `duration` s; no bar when `quiet` or stderr is not a
    /// terminal.
    pub fn new(inner: R, duration: f64, quiet: bool) -> Self {
        let bar = (!quiet && std::io::stderr().is_terminal()).then(|| {
            let bar = ProgressBar::new((duration * 1e3).round() as u64);
            bar.set_style(
                ProgressStyle::with_template(
                    "{bar:40} t = {msg} s  ({per_sec} simulated ms/s, ETA {eta})",
                )
                .expect("valid template"),
            );
            bar
        });
        Self { inner, bar }
    }

    /// Removes the bar and returns the wrapped recorder.
    pub fn finish(self) -> R {
        if let Some(bar) = self.bar {
            bar.finish_and_clear();
        }
        self.inner
    }
}

impl<R: Recorder> Recorder for WithProgress<R> {
    fn record(&mut self, sample: &Sample<'_>) -> Result<(), RecordError> {
        self.inner.record(sample)?;
        if let Some(bar) = &self.bar {
            bar.set_position((sample.time * 1e3).round() as u64);
            bar.set_message(format!("{:.1}", sample.time));
        }
        Ok(())
    }
}
