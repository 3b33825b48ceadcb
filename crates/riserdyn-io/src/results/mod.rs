//! The results directory of one run, written as the run goes.
//!
//! A [`ResultsWriter`] is a [`Recorder`]: hand it to the simulation and every output
//! sample goes straight to disk, nothing of the history stays in memory. It writes
//!
//! - `timeseries.csv`: end tensions and pin reactions per output time ([`csv`]);
//! - `fields.nc`: positions, tensions, moments and contents along the riser per output
//!   time, NetCDF with `time` as record dimension ([`netcdf`]);
//! - `extremes.csv`: the tensions' and moments' extremes along the riser, with their
//!   times ([`extremes`]), and `fatigue.csv`: the damage along the riser when the case
//!   asks for it ([`fatigue`]): tables given by the caller before
//!   [`finish`](ResultsWriter::finish) ([`ResultsWriter::set_table`]);
//! - `summary.json`: the caller's summary of the run ([`summary`]), written last.
//!
//! # Nothing lost, nothing mixed
//!
//! - One run at a time per directory: the writer holds an advisory lock
//!   ([`lock::DirectoryLock`]) from [`create`](ResultsWriter::create) until it is
//!   dropped; a second run into the same directory is refused, naming the first.
//! - The files are written into a staging directory, `DIR/.partial/`, and moved into
//!   `DIR` only by [`finish`](ResultsWriter::finish): until then the directory's
//!   earlier results stay as they were, so a run that fails to write (a full disk),
//!   crashes or is killed leaves them intact, with its own partial files in
//!   `DIR/.partial/` until the next run into `DIR`. A run that stops early but is
//!   still finished (it diverged, or it was interrupted) gets complete, valid files
//!   holding the records computed up to the stop.
//! - `finish` removes the old `summary.json` first and writes the new one last, so a
//!   `summary.json` in `DIR` means every other file there belongs to its run.
//! - While records are written, `fields.nc`'s header counts them every two seconds
//!   ([`netcdf`]), so even the partial file of a killed run opens with them.

pub mod atomic;
pub mod csv;
pub mod extremes;
pub mod fatigue;
pub mod lock;
pub mod netcdf;
pub mod summary;

use std::io;
use std::path::{Path, PathBuf};

use riserdyn::output::{RecordError, Recorder, Sample};

use self::atomic::{with_path, AtomicFile};
use self::csv::TimeSeriesCsv;
use self::lock::DirectoryLock;
use self::netcdf::FieldsNetcdf;

/// The tables a run may add to its results ([`ResultsWriter::set_table`]).
pub const TABLES: [&str; 2] = [extremes::FILE_NAME, fatigue::FILE_NAME];

/// Name of the staging directory inside a results directory.
pub const STAGING_DIR: &str = ".partial";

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
    /// Whether the riser carries contents: without them the contents fields
    /// (`internal_pressure`, `contents_density`, `contents_velocity`, identically zero)
    /// are left out of `fields.nc`.
    pub contents: bool,
    /// Whether the run counts fatigue: `fields.nc` then has the damage and life per
    /// element ([`netcdf::FATIGUE_FIELDS`]), written when the run ends.
    pub fatigue: bool,
}

impl ResultsLayout {
    /// Unstretched arc length of each element's midpoint from the lower pin (N), m.
    pub fn arc_length_element(&self) -> Vec<f64> {
        self.arc_length_node
            .windows(2)
            .map(|w| 0.5 * (w[0] + w[1]))
            .collect()
    }

    /// Bytes the run's files will take on disk (within a few kB: headers, summary),
    /// `fields.nc` included or not.
    pub fn estimated_bytes(&self, with_fields: bool) -> u64 {
        let nodes = self.arc_length_node.len() as u64;
        let records = self.planned_records as u64;
        // NetCDF: a record of time, 3 node and 2 element variables, and 3 more element
        // ones with contents, f64; the fixed part: the arc lengths and a header of a
        // few kB.
        let fields = if with_fields {
            let per_element = if self.contents { 5 } else { 2 };
            let record = 8 * (1 + 3 * nodes + per_element * nodes.saturating_sub(1));
            record
                .saturating_mul(records)
                .saturating_add(16 * nodes + 8192)
        } else {
            0
        };
        // CSV: ten numbers of at most 24 characters and their separators a row.
        let csv = (10 * 25_u64).saturating_mul(records).saturating_add(256);
        fields.saturating_add(csv).saturating_add(16384)
    }
}

/// Space available to this user on the file system that holds `path` (or would hold
/// it: the nearest existing ancestor is asked), bytes.
pub fn available_space(path: &Path) -> io::Result<u64> {
    let mut probe = path;
    loop {
        if probe.exists() {
            return fs4::available_space(probe).map_err(|e| with_path(probe, e));
        }
        match probe.parent() {
            Some(p) if !p.as_os_str().is_empty() => probe = p,
            _ => return fs4::available_space(".").map_err(|e| with_path(Path::new("."), e)),
        }
    }
}

/// Writes the CSV time series and the NetCDF fields of one results directory, then
/// the summary (see the module doc).
#[derive(Debug)]
pub struct ResultsWriter {
    dir: PathBuf,
    staging: PathBuf,
    csv: TimeSeriesCsv,
    /// `None` when the caller asked for the time series only ([`ResultsWriter::create_without_fields`]).
    fields: Option<FieldsNetcdf>,
    nodes: usize,
    last_time: Option<f64>,
    /// The first write error, whole (path and the operating system's reason).
    failure: Option<String>,
    /// Held until the writer is dropped, after `finish` has moved the files.
    lock: DirectoryLock,
    /// The tables given for `finish` ([`ResultsWriter::set_table`]): name, text.
    tables: Vec<(&'static str, String)>,
}

impl ResultsWriter {
    /// Creates `dir` if missing, takes its lock and starts the results files in its
    /// staging directory (see the module doc). Earlier results in `dir` are left
    /// alone until [`finish`](Self::finish). Errors: `dir` is a file
    /// ([`io::ErrorKind::InvalidInput`]), another run holds it
    /// ([`io::ErrorKind::ResourceBusy`]), or the file system's own.
    pub fn create(dir: &Path, layout: &ResultsLayout) -> io::Result<Self> {
        Self::start(dir, layout, true)
    }

    /// As [`create`](Self::create), without `fields.nc`: the time series and the
    /// summary only (a study's sweep, whose report needs no fields, would otherwise
    /// write N × nodes × records numbers per case). A `fields.nc` of an earlier run
    /// is removed on `finish`, so the directory never mixes two runs.
    pub fn create_without_fields(dir: &Path, layout: &ResultsLayout) -> io::Result<Self> {
        Self::start(dir, layout, false)
    }

    fn start(dir: &Path, layout: &ResultsLayout, with_fields: bool) -> io::Result<Self> {
        if dir.exists() && !dir.is_dir() {
            return Err(io::Error::new(
                io::ErrorKind::InvalidInput,
                format!(
                    "{} exists and is not a directory; name a directory for the results",
                    dir.display()
                ),
            ));
        }
        std::fs::create_dir_all(dir).map_err(|e| with_path(dir, e))?;
        let lock = DirectoryLock::acquire(dir)?;
        let staging = dir.join(STAGING_DIR);
        // What is there is a dead run's: the lock says no live one writes here.
        match std::fs::remove_dir_all(&staging) {
            Err(e) if e.kind() != io::ErrorKind::NotFound => return Err(with_path(&staging, e)),
            _ => {}
        }
        std::fs::create_dir(&staging).map_err(|e| with_path(&staging, e))?;
        let staged = |name: &str| AtomicFile::create_as(&dir.join(name), &staging.join(name));
        let fields = if with_fields {
            Some(FieldsNetcdf::create(staged(netcdf::FILE_NAME)?, layout)?)
        } else {
            None
        };
        let csv = TimeSeriesCsv::create(staged(csv::FILE_NAME)?)?;
        Ok(Self {
            dir: dir.to_path_buf(),
            staging,
            csv,
            fields,
            nodes: layout.arc_length_node.len(),
            last_time: None,
            failure: None,
            lock,
            tables: Vec::new(),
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

    /// Gives the damage per element at the two fibres and the life, for `fields.nc`'s
    /// fatigue variables (without fields or fatigue in the layout, nothing).
    pub fn set_fatigue_fields(&mut self, plus: &[f64], minus: &[f64], life: &[f64]) {
        if let Some(fields) = &mut self.fields {
            fields.set_fatigue(plus, minus, life);
        }
    }

    /// Gives a table computed over the run (one of [`TABLES`]), written by
    /// [`finish`](Self::finish); a table not given is removed there (an earlier run's).
    pub fn set_table(&mut self, name: &'static str, text: String) {
        debug_assert!(TABLES.contains(&name), "{name} is not a results table");
        self.tables.retain(|(n, _)| *n != name);
        self.tables.push((name, text));
    }

    /// Moves the run's files into the directory: removes the earlier `summary.json`
    /// (and a `fields.nc` this run does not write), commits `timeseries.csv` and
    /// `fields.nc`, writes `summary.json`, removes the staging directory. Fails,
    /// leaving the earlier results and the staged files, if a
    /// [`record`](Recorder::record) failed while writing.
    pub fn finish(self, summary: &impl serde::Serialize) -> io::Result<()> {
        if let Some(failure) = &self.failure {
            return Err(io::Error::other(format!(
                "writing results failed ({failure}); the earlier results in {} are kept, \
                 this run's partial files are in {}",
                self.dir.display(),
                self.staging.display()
            )));
        }
        let remove = |name: &str| {
            let path = self.dir.join(name);
            match std::fs::remove_file(&path) {
                Err(e) if e.kind() != io::ErrorKind::NotFound => Err(with_path(&path, e)),
                _ => Ok(()),
            }
        };
        remove(summary::FILE_NAME)?;
        if self.fields.is_none() {
            remove(netcdf::FILE_NAME)?;
        }
        self.csv.finish()?;
        if let Some(fields) = self.fields {
            fields.finish()?;
        }
        for name in TABLES {
            match self.tables.iter().find(|(n, _)| *n == name) {
                Some((_, text)) => {
                    let mut file =
                        AtomicFile::create_as(&self.dir.join(name), &self.staging.join(name))?;
                    std::io::Write::write_all(&mut file, text.as_bytes())
                        .map_err(|e| with_path(file.temp_path(), e))?;
                    file.commit()?;
                }
                None => remove(name)?,
            }
        }
        let name = summary::FILE_NAME;
        let file = AtomicFile::create_as(&self.dir.join(name), &self.staging.join(name))?;
        summary::write_summary_to(file, summary)?;
        std::fs::remove_dir(&self.staging).map_err(|e| with_path(&self.staging, e))?;
        drop(self.lock);
        Ok(())
    }

    fn record_io(&mut self, s: &Sample<'_>) -> io::Result<()> {
        if let Some(failure) = &self.failure {
            return Err(io::Error::other(format!(
                "an earlier write failed: {failure}"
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
                self.failure = Some(e.to_string());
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
