//! SIGINT and SIGTERM (Ctrl-C, `kill`, a batch system's time limit) ask the run to stop
//! at its next output time and finish its files; a second one ends the process at once.

use std::io;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Arc;

use signal_hook::consts::{SIGINT, SIGTERM};
use signal_hook::flag;

/// The flag the runs watch, and which signal set it.
pub struct StopSignal {
    requested: Arc<AtomicBool>,
    signal: Arc<AtomicUsize>,
}

impl StopSignal {
    /// Installs the handlers.
    pub fn install() -> io::Result<Self> {
        let requested = Arc::new(AtomicBool::new(false));
        let signal = Arc::new(AtomicUsize::new(0));
        for s in [SIGINT, SIGTERM] {
            // Registered first, so it sees the flag as it was before this signal: the
            // second signal exits with the shell's code for it.
            flag::register_conditional_shutdown(s, exit_code(s).into(), Arc::clone(&requested))?;
            flag::register_usize(s, Arc::clone(&signal), s as usize)?;
            flag::register(s, Arc::clone(&requested))?;
        }
        Ok(Self { requested, signal })
    }

    /// The flag [`riserdyn::Simulation::run_until`] watches.
    pub fn flag(&self) -> &AtomicBool {
        &self.requested
    }

    /// The exit code of the signal received (130 for SIGINT, 143 for SIGTERM: 128 plus
    /// its number, as shells report it), if one was.
    pub fn exit_code(&self) -> Option<u8> {
        match self.signal.load(Ordering::SeqCst) {
            0 => None,
            s => Some(exit_code(s as i32)),
        }
    }
}

fn exit_code(signal: i32) -> u8 {
    (128 + signal) as u8
}
