//! One run at a time per results directory: an advisory lock on `DIR/.riserdyn.lock`.
//!
//! The lock is the operating system's (`flock` on Unix, `LockFileEx` on Windows, through
//! [`std::fs::File::try_lock`]): it is released when the holder exits, however it
//! exits (`kill -9` included), so a stale lock file never blocks a later run. The file
//! holds the holder's process id, which a refused run names in its message.

use std::fs::{File, OpenOptions, TryLockError};
use std::io::{self, Read, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

/// File name of the lock in a results directory.
pub const FILE_NAME: &str = ".riserdyn.lock";

/// An exclusive hold on a results directory, released on drop.
#[derive(Debug)]
pub struct DirectoryLock {
    path: PathBuf,
    /// Held open for the lock's lifetime.
    _file: File,
}

impl DirectoryLock {
    /// Takes the lock of the existing directory `dir`, without waiting: an error of kind
    /// [`io::ErrorKind::ResourceBusy`] naming the process that holds it when another
    /// does.
    pub fn acquire(dir: &Path) -> io::Result<Self> {
        let path = dir.join(FILE_NAME);
        let named = |e: io::Error| io::Error::new(e.kind(), format!("{}: {e}", path.display()));
        let mut file = OpenOptions::new()
            .read(true)
            .write(true)
            .create(true)
            .truncate(false)
            .open(&path)
            .map_err(named)?;
        match file.try_lock() {
            Ok(()) => {}
            Err(TryLockError::WouldBlock) => {
                let mut holder = String::new();
                // Best effort: the holder may be writing its id this very moment.
                let _ = file.read_to_string(&mut holder);
                let holder = holder.trim();
                let who = if holder.is_empty() {
                    "another riserdyn process".to_string()
                } else {
                    format!("another riserdyn process ({holder})")
                };
                return Err(io::Error::new(
                    io::ErrorKind::ResourceBusy,
                    format!(
                        "{} is being written by {who}; wait for it to finish or choose \
                         another output directory",
                        dir.display()
                    ),
                ));
            }
            Err(TryLockError::Error(e)) => return Err(named(e)),
        }
        file.set_len(0)
            .and_then(|()| file.seek(SeekFrom::Start(0)))
            .and_then(|_| writeln!(file, "pid {}", std::process::id()))
            .and_then(|()| file.flush())
            .map_err(named)?;
        Ok(Self { path, _file: file })
    }

    /// The lock file.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn results_lock_refuses_a_second_holder_and_names_the_first() {
        let dir = tempfile::tempdir().unwrap();
        let first = DirectoryLock::acquire(dir.path()).unwrap();
        let e = DirectoryLock::acquire(dir.path()).unwrap_err();
        assert_eq!(e.kind(), io::ErrorKind::ResourceBusy);
        let message = e.to_string();
        assert!(
            message.contains(&format!("pid {}", std::process::id())),
            "{message}"
        );
        drop(first);
        // Released on drop; the file stays and does not block.
        assert!(dir.path().join(FILE_NAME).exists());
        DirectoryLock::acquire(dir.path()).unwrap();
    }
}
