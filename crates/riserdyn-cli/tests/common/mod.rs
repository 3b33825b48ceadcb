//! Helpers shared by the tests that drive the real `riserdyn` binary.

use std::path::Path;
use std::process::{Command, Output};

/// Runs `riserdyn ARGS` in `dir` and waits for it.
pub fn riserdyn(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_riserdyn"))
        .current_dir(dir)
        .args(args)
        .output()
        .expect("runs")
}

/// The standard error of a finished run, as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}
