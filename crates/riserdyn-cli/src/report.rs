//! The study report (placeholder: being written).

use std::path::Path;

use riserdyn_io::study::Study;

use crate::study::StudyOutcome;

/// Writes the study's figures and report into `dir`.
pub fn write(dir: &Path, _study: &Study, outcome: &StudyOutcome) -> std::io::Result<()> {
    std::fs::create_dir_all(dir)?;
    let mut md = format!("# {}\n\n", outcome.title);
    for c in &outcome.cases {
        md.push_str(&format!(
            "- {} ({}): {} steps, after {} s\n",
            c.name, c.description, c.report.statistics.steps, outcome.start_up
        ));
    }
    std::fs::write(dir.join("report.md"), md)
}
