//! `summary.json`: what the run was and how it went, pretty-printed JSON.
//!
//! The content (the resolved case, wall_time_s, steps, rejected_steps,
//! force_evaluations, program version, status, ...) is put together by the caller;
//! this module only writes it, atomically (see [`AtomicFile`]).

use std::io::{self, Write};
use std::path::Path;

use super::atomic::{with_path, AtomicFile};

/// File name of the summary in a results directory.
pub const FILE_NAME: &str = "summary.json";

/// Writes `value` to `path` as pretty JSON with a final newline: under
/// `.NAME.partial` first, renamed to `path` once complete and synced.
pub fn write_summary(path: &Path, value: &serde_json::Value) -> io::Result<()> {
    write_summary_to(AtomicFile::create(path)?, value)
}

/// Writes `value` into `file` as pretty JSON with a final newline and commits it.
pub fn write_summary_to(mut file: AtomicFile, value: &serde_json::Value) -> io::Result<()> {
    serde_json::to_writer_pretty(&mut file, value)
        .map_err(io::Error::from)
        .and_then(|()| file.write_all(b"\n"))
        .map_err(|e| with_path(file.temp_path(), e))?;
    file.commit()
}
