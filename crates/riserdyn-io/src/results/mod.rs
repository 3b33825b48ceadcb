//! The results directory of one run, written as the run goes.
//!
//! A [`ResultsWriter`] is a [`Recorder`]: hand it to the simulation and every output
//! sample goes straight to disk, nothing of the history stays in memory. It writes
//!
//! - `timeseries.csv`: end tensions and pin reactions per output time ([`csv`]);
//! - `fields.nc`: positions, tensions, moments and contents along the riser per output
//!   time, NetCDF with `time` as record dimension ([`netcdf`]);
//! - `summary.json`: the caller's summary of the run ([`summary`]), written last.
//!
//! Each file is written under a temporary name (`.NAME.partial`) and renamed only
//! when complete ([`atomic`]): a run that crashes or is killed leaves partial files,
//! never a truncated file under a final name. A run that stops early but is still
//! [`finish`](ResultsWriter::finish)ed (say the solution diverged) gets complete,
//! valid files holding the records computed up to the stop. `summary.json` is
//! written after the other two are in place, so its presence means the run's files
//! are complete.

pub mod atomic;
pub mod csv;
pub mod netcdf;
pub mod summary;

use std::io;
use std::path::{Path, PathBuf};

use riserdyn::output::{RecordError, Recorder, Sample};

use self::csv::TimeSeriesCsv;
use self::netcdf::FieldsNetcdf;

/// What a results directory holds, known before the run starts.
#[derive(Clone, Debug, PartialEq)]
pub struct ResultsLayout {
    /// Name of the case (NetCDF global attributes `case_name` and `title`).
    pub case_name: String,
    /// Unstretched arc length of each node from the lower pin (N + 1, at least 2), m.
    /// The element midpoints are derived from it.
    pub arc_length_node: Vec<f64>,
    /// Number of output samples the run is set up for, t = 0 included (NetCDF global
    /// attribute `planned_records`). Informative only: a run may record fewer (an
    /// early stop) or more.
    pub planned_records: usize,
}

/// Writes the CSV time series and the NetCDF fields of one results directory, then
/// the summary (see the module doc).
#[derive(Debug)]
pub struct ResultsWriter {
    dir: PathBuf,
    csv: TimeSeriesCsv,
    /// `None` when the caller asked for the time series only ([`ResultsWriter::create_without_fields`]).
    fields: Option<FieldsNetcdf>,
    nodes: usize,
    last_time: Option<f64>,
    failed: bool,
}

impl ResultsWriter {
    /// Creates `dir` if missing and starts its results files (as `.NAME.partial`).
    /// Results files of an earlier run in `dir` (`summary.json`, `fields.nc`,
    /// `timeseries.csv`) are removed first, so the directory never mixes two runs.
    pub fn create(dir: &Path, layout: &ResultsLayout) -> io::Result<Self> {
        Self::start(dir, layout, true)
    }

    /// As [`create`](Self::create), without `fields.nc`: the time series and the
    /// summary only (a study's sweep, whose report needs no fields, would otherwise
    /// write N × nodes × records numbers per case).
    pub fn create_without_fields(dir: &Path, layout: &ResultsLayout) -> io::Result<Self> {
        Self::start(dir, layout, false)
    }

    fn start(dir: &Path, layout: &ResultsLayout, with_fields: bool) -> io::Result<Self> {
        std::fs::create_dir_all(dir).map_err(|e| atomic::with_path(dir, e))?;
        for name in [summary::FILE_NAME, netcdf::FILE_NAME, csv::FILE_NAME] {
            let path = dir.join(name);
            match std::fs::remove_file(&path) {
                Err(e) if e.kind() != io::ErrorKind::NotFound => {
                    return Err(atomic::with_path(&path, e))
                }
                _ => {}
            }
        }
        let fields = if with_fields {
            Some(FieldsNetcdf::create(&dir.join(netcdf::FILE_NAME), layout)?)
        } else {
            None
        };
        let csv = TimeSeriesCsv::create(&dir.join(csv::FILE_NAME))?;
        Ok(Self {
            dir: dir.to_path_buf(),
            csv,
            fields,
            nodes: layout.arc_length_node.len(),
            last_time: None,
            failed: false,
        })
    }

    /// The results directory.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// Number of samples recorded so far.
    pub fn records(&self) -> usize {
        self.csv.rows()
    }

    /// Commits `timeseries.csv`, then `fields.nc`, then writes `summary.json`.
    /// Fails, leaving the partial files, if an earlier [`record`](Recorder::record)
    /// failed while writing.
    pub fn finish(self, summary: &serde_json::Value) -> io::Result<()> {
        if self.failed {
            return Err(io::Error::other(format!(
                "{}: an earlier write failed, results left incomplete",
                self.dir.display()
            )));
        }
        self.csv.finish()?;
        if let Some(fields) = self.fields {
            fields.finish()?;
        }
        summary::write_summary(&self.dir.join(summary::FILE_NAME), summary)
    }

    fn record_io(&mut self, s: &Sample<'_>) -> io::Result<()> {
        if self.failed {
            return Err(io::Error::other(format!(
                "{}: an earlier write failed",
                self.dir.display()
            )));
        }
        // Checks first: a rejected sample writes nothing.
        netcdf::check_sample(&self.dir, s, self.nodes)?;
        let in_order = match self.last_time {
            None => s.time.is_finite(),
            Some(t) => s.time > t && s.time.is_finite(),
        };
        if !in_order {
            return Err(io::Error::new(
                io::ErrorKind::InvalidInput,
                format!(
                    "{}: sample time {} does not follow {:?}",
                    self.dir.display(),
                    s.time,
                    self.last_time
                ),
            ));
        }
        let r = self.csv.write(s).and_then(|()| match &mut self.fields {
            Some(fields) => fields.write(s),
            None => Ok(()),
        });
        match r {
            Ok(()) => {
                self.last_time = Some(s.time);
                Ok(())
            }
            Err(e) => {
                self.failed = true;
                Err(e)
            }
        }
    }
}

impl Recorder for ResultsWriter {
    fn record(&mut self, sample: &Sample<'_>) -> Result<(), RecordError> {
        self.record_io(sample).map_err(Into::into)
    }
}

#[cfg(test)]
mod tests;
