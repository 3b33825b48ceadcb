//! A file that appears under its final name only once it is complete.
//!
//! [`AtomicFile`] writes to a temporary name in the same directory
//! (`dir/.NAME.partial`, or a name of the caller's on the same file system) through a
//! [`BufWriter`]; [`AtomicFile::commit`] flushes,
//! fsyncs and renames it to `dir/NAME`. Dropped without a commit (an error, a panic,
//! a crash), the temporary stays where it is and nothing is ever written under the
//! final name, so a half-written file can never pass for a result. The rename is
//! atomic because both names are in the same directory (same file system).
//!
//! Seeks to the current position are answered without touching the buffer
//! (`BufWriter::seek` always flushes), so a caller that seeks before every write,
//! as the `netcdf3` writer does, still gets buffered, sequential I/O.

use std::fs::File;
use std::io::{self, BufWriter, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

/// Buffer size of the writer, bytes.
const BUFFER_SIZE: usize = 1 << 16;

/// Adds the file name to an I/O error, keeping its kind.
pub(crate) fn with_path(path: &Path, err: io::Error) -> io::Error {
    io::Error::new(err.kind(), format!("{}: {err}", path.display()))
}

/// The temporary name used for `final_path` while it is written: `.NAME.partial`.
pub fn partial_path(final_path: &Path) -> PathBuf {
    let name = final_path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    final_path.with_file_name(format!(".{name}.partial"))
}

/// A buffered, seekable file written under a temporary name and renamed on commit.
#[derive(Debug)]
pub struct AtomicFile {
    final_path: PathBuf,
    temp_path: PathBuf,
    writer: BufWriter<File>,
    /// Logical position of the stream (what a seek to the current position returns).
    pos: u64,
}

impl AtomicFile {
    /// Creates (or truncates) the temporary `.NAME.partial` next to `final_path`.
    /// `final_path` itself is not touched.
    pub fn create(final_path: &Path) -> io::Result<Self> {
        if final_path.file_name().is_none() {
            return Err(io::Error::new(
                io::ErrorKind::InvalidInput,
                format!("{}: not a file name", final_path.display()),
            ));
        }
        Self::create_as(final_path, &partial_path(final_path))
    }

    /// Creates (or truncates) `temp_path`, which becomes `final_path` on commit: a
    /// staging directory's file (the two must be on one file system for the rename
    /// to be atomic, e.g. a hidden directory next to `final_path`).
    pub fn create_as(final_path: &Path, temp_path: &Path) -> io::Result<Self> {
        let temp_path = temp_path.to_path_buf();
        let file = File::create(&temp_path).map_err(|e| with_path(&temp_path, e))?;
        Ok(Self {
            final_path: final_path.to_path_buf(),
            temp_path,
            writer: BufWriter::with_capacity(BUFFER_SIZE, file),
            pos: 0,
        })
    }

    /// The name the file gets on commit.
    pub fn final_path(&self) -> &Path {
        &self.final_path
    }

    /// The name the file has until commit.
    pub fn temp_path(&self) -> &Path {
        &self.temp_path
    }

    /// Flushes the buffer, fsyncs the file, renames it to its final name (replacing
    /// any file of that name) and, on Unix, fsyncs the directory so the rename
    /// itself survives a power cut.
    pub fn commit(self) -> io::Result<()> {
        let Self {
            final_path,
            temp_path,
            writer,
            ..
        } = self;
        let file = writer
            .into_inner()
            .map_err(|e| with_path(&temp_path, e.into_error()))?;
        file.sync_all().map_err(|e| with_path(&temp_path, e))?;
        drop(file);
        std::fs::rename(&temp_path, &final_path).map_err(|e| with_path(&final_path, e))?;
        #[cfg(unix)]
        {
            let dir = match final_path.parent() {
                Some(p) if !p.as_os_str().is_empty() => p,
                _ => Path::new("."),
            };
            File::open(dir)
                .and_then(|d| d.sync_all())
                .map_err(|e| with_path(dir, e))?;
        }
        Ok(())
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        let n = self.writer.write(buf)?;
        self.pos += n as u64;
        Ok(n)
    }

    fn write_all(&mut self, buf: &[u8]) -> io::Result<()> {
        self.writer.write_all(buf)?;
        self.pos += buf.len() as u64;
        Ok(())
    }

    fn flush(&mut self) -> io::Result<()> {
        self.writer.flush()
    }
}

impl Seek for AtomicFile {
    fn seek(&mut self, target: SeekFrom) -> io::Result<u64> {
        let here = match target {
            SeekFrom::Start(p) => p == self.pos,
            SeekFrom::Current(0) => true,
            _ => false,
        };
        if !here {
            self.pos = self.writer.seek(target)?;
        }
        Ok(self.pos)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn results_atomic_file_appears_only_on_commit() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.txt");
        let mut f = AtomicFile::create(&path).unwrap();
        assert_eq!(f.temp_path(), dir.path().join(".a.txt.partial"));
        f.write_all(b"hello world").unwrap();
        assert_eq!(f.stream_position().unwrap(), 11);
        f.seek(SeekFrom::Start(0)).unwrap();
        f.write_all(b"J").unwrap();
        assert_eq!(f.seek(SeekFrom::Start(1)).unwrap(), 1);
        f.seek(SeekFrom::End(0)).unwrap();
        f.write_all(b"!").unwrap();
        assert!(!path.exists());
        f.commit().unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"Jello world!");
        assert!(!dir.path().join(".a.txt.partial").exists());
    }

    #[test]
    fn results_atomic_file_dropped_leaves_only_the_partial() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("b.txt");
        {
            let mut f = AtomicFile::create(&path).unwrap();
            f.write_all(b"half").unwrap();
        }
        assert!(!path.exists());
        assert_eq!(std::fs::read(partial_path(&path)).unwrap(), b"half");
    }
}
