//! `riserdyn study FILE --shard I/N` and `riserdyn study merge DIR...`: a study's cases in
//! disjoint slices, run anywhere (a Slurm job array, several machines sharing a
//! directory), and the report built from their results.
//!
//! A shard runs the cases k (0-based, in study order) with k mod N = I − 1, each into
//! `DIR/<case>/` as `riserdyn study` does, and keeps beside its results what the report
//! needs of the run (`outcome.json`: the collected histories and statistics, the
//! solver's counters, warnings, errors), and `DIR/shard-I-of-N.json` naming the study.
//! The merge reloads the study, takes each case's outcome from the shard that ran it,
//! computes the modal analyses again (they depend on the case only) and writes the
//! report: the same numbers as one `riserdyn study` run, timings aside.

use std::path::{Path, PathBuf};

use riserdyn::post::collect::Collector;
use riserdyn::post::extremes::ExtremesRecorder;
use riserdyn::post::fatigue::FatigueResult;
use riserdyn::{RunReport, Simulation};
use riserdyn_io::study::{load_study, CaseLimit, Study};
use serde::{Deserialize, Serialize};

use crate::forcing::forcing_frequencies;
use crate::study::{CaseOutcome, StudyOutcome};

/// The I-th (1-based) of N slices of a study's cases.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    /// I, 1 to N.
    pub index: usize,
    /// N, at least 1.
    pub count: usize,
}

impl Shard {
    /// Parses `I/N` (1 ≤ I ≤ N).
    pub fn parse(text: &str) -> Result<Self, String> {
        let bad = || format!("--shard {text}: expected I/N with 1 <= I <= N, e.g. 2/3");
        let (i, n) = text.split_once('/').ok_or_else(bad)?;
        let (index, count) = (
            i.trim().parse().map_err(|_| bad())?,
            n.trim().parse().map_err(|_| bad())?,
        );
        if index < 1 || index > count {
            return Err(bad());
        }
        Ok(Self { index, count })
    }

    /// Whether this shard runs the case at 0-based position `k` of its study.
    pub fn takes(&self, k: usize) -> bool {
        k % self.count == self.index - 1
    }

    fn manifest_name(&self) -> String {
        format!("shard-{}-of-{}.json", self.index, self.count)
    }
}

/// What a shard writes beside its cases.
#[derive(Debug, Serialize, Deserialize)]
struct Manifest {
    /// The study as `load_study` takes it: a built-in name or the file's absolute path.
    study: String,
    shard: Shard,
    cases: Vec<String>,
    wall_time_s: f64,
    jobs: usize,
}

/// What the report needs of one case's run.
#[derive(Debug, Serialize, Deserialize)]
struct StoredOutcome {
    name: String,
    collected: Collector,
    report: RunReport,
    error: Option<String>,
    interrupted: bool,
    warnings: Vec<String>,
    wall_time: f64,
    arc_length_node: Vec<f64>,
    laid_length: f64,
    /// The fatigue damage per element and fibre, its window and cycles (None without
    /// `[fatigue]`); the settings come from the case again.
    #[serde(default)]
    fatigue: Option<(Vec<[f64; 2]>, f64, f64)>,
    #[serde(default)]
    extremes: Option<ExtremesRecorder>,
}

/// File of a case's stored outcome, in its results directory.
const OUTCOME_FILE: &str = "outcome.json";

/// The study argument as a merge will find it again: a file's absolute path.
pub fn study_reference(name_or_path: &str) -> String {
    let path = Path::new(name_or_path);
    if path.is_file() {
        if let Ok(p) = path.canonicalize() {
            return p.display().to_string();
        }
    }
    name_or_path.to_string()
}

/// Keeps only the cases of `study` that `shard` runs.
pub fn select(study: &mut Study, shard: Shard) {
    let mut k = 0;
    study.cases.retain(|_| {
        let keep = shard.takes(k);
        k += 1;
        keep
    });
}

/// Writes the outcome of every case of a shard's run and its manifest into `out`.
pub fn write(out: &Path, study: &str, shard: Shard, outcome: &StudyOutcome) -> std::io::Result<()> {
    for c in &outcome.cases {
        let stored = StoredOutcome {
            name: c.name.clone(),
            collected: c.collected.clone(),
            report: c.report,
            error: c.error.clone(),
            interrupted: c.interrupted,
            warnings: c.warnings.clone(),
            wall_time: c.wall_time,
            arc_length_node: c.arc_length_node.clone(),
            laid_length: c.laid_length,
            fatigue: c
                .fatigue
                .as_ref()
                .map(|f| (f.damage.clone(), f.window, f.cycles)),
            extremes: c.extremes.clone(),
        };
        write_json(&out.join(&c.name).join(OUTCOME_FILE), &stored)?;
    }
    let manifest = Manifest {
        study: study.to_string(),
        shard,
        cases: outcome.cases.iter().map(|c| c.name.clone()).collect(),
        wall_time_s: outcome.wall_time,
        jobs: outcome.jobs,
    };
    write_json(&out.join(shard.manifest_name()), &manifest)
}

/// Writes `value` as JSON to `path` through a temporary file renamed into place.
fn write_json(path: &Path, value: &impl Serialize) -> std::io::Result<()> {
    let text = serde_json::to_string(value).map_err(std::io::Error::other)?;
    let temp = path.with_extension("json.tmp");
    std::fs::write(&temp, text)?;
    std::fs::rename(&temp, path)
}

fn read_json<T: for<'de> Deserialize<'de>>(path: &Path) -> Result<T, String> {
    let text =
        std::fs::read_to_string(path).map_err(|e| format!("reading {}: {e}", path.display()))?;
    serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))
}

/// The study and its whole outcome from the shards' directories `dirs`: every shard of
/// one N, each once, every case of the study run by one of them.
pub fn merge(dirs: &[PathBuf]) -> Result<(Study, StudyOutcome), String> {
    let mut manifests: Vec<(PathBuf, Manifest)> = Vec::new();
    for dir in dirs {
        let entries =
            std::fs::read_dir(dir).map_err(|e| format!("reading {}: {e}", dir.display()))?;
        for e in entries.flatten() {
            let name = e.file_name().to_string_lossy().to_string();
            if name.starts_with("shard-") && name.ends_with(".json") {
                manifests.push((dir.clone(), read_json(&e.path())?));
            }
        }
    }
    let Some((_, first)) = manifests.first() else {
        return Err(format!(
            "no shard-I-of-N.json in {}: run the study with --shard I/N there first",
            dirs.iter()
                .map(|d| d.display().to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ));
    };
    let (study_name, count) = (first.study.clone(), first.shard.count);
    let mut seen = vec![false; count];
    for (dir, m) in &manifests {
        if m.study != study_name || m.shard.count != count {
            return Err(format!(
                "{}: shard {}/{} of study {} does not belong with shard 1..{count} of {study_name}",
                dir.display(),
                m.shard.index,
                m.shard.count,
                m.study
            ));
        }
        if std::mem::replace(&mut seen[m.shard.index - 1], true) {
            return Err(format!("shard {}/{count} is given twice", m.shard.index));
        }
    }
    if let Some(missing) = seen.iter().position(|s| !s) {
        return Err(format!("shard {}/{count} is missing", missing + 1));
    }
    let study = load_study(&study_name, CaseLimit::Unlimited).map_err(|e| e.to_string())?;
    let mut cases = Vec::with_capacity(study.cases.len());
    for (k, c) in study.cases.iter().enumerate() {
        let (dir, _) = manifests
            .iter()
            .find(|(_, m)| Shard::takes(&m.shard, k))
            .expect("every shard is present");
        let stored: StoredOutcome = read_json(&dir.join(&c.name).join(OUTCOME_FILE))?;
        if stored.name != c.name {
            return Err(format!(
                "{}: the outcome of {}, not {}",
                dir.display(),
                stored.name,
                c.name
            ));
        }
        let case = &c.loaded.case;
        let sim = Simulation::new(case).map_err(|e| format!("case {}: {e}", c.name))?;
        cases.push(CaseOutcome {
            name: c.name.clone(),
            description: c.description.clone(),
            sweep: c.sweep.clone(),
            case: case.clone(),
            forcing: forcing_frequencies(case),
            collected: stored.collected,
            report: stored.report,
            error: stored.error,
            interrupted: stored.interrupted,
            warnings: stored.warnings,
            wall_time: stored.wall_time,
            arc_length_node: stored.arc_length_node,
            laid_length: stored.laid_length,
            modal: if study.modes > 0 && !stored.interrupted {
                crate::modal::analyse(&sim, study.modes)
            } else {
                Err("not asked for (modes = 0 in the study file)".into())
            },
            fatigue: match (stored.fatigue, &case.fatigue) {
                (Some((damage, window, cycles)), Some(f)) => Some(FatigueResult {
                    settings: f.settings(&case.riser),
                    damage,
                    window,
                    cycles,
                }),
                _ => None,
            },
            extremes: stored.extremes,
            occurrence: c.occurrence,
        });
    }
    let outcome = StudyOutcome {
        name: study.name.clone(),
        title: study.title.clone(),
        start_up: study.start_up,
        interrupted: cases.iter().any(|c| c.interrupted),
        cases,
        wall_time: manifests
            .iter()
            .map(|(_, m)| m.wall_time_s)
            .fold(0.0, f64::max),
        jobs: manifests.iter().map(|(_, m)| m.jobs).sum(),
    };
    Ok((study, outcome))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_are_disjoint_and_cover_every_case() {
        for n in 1..6 {
            for k in 0..20 {
                let takers = (1..=n)
                    .filter(|&i| Shard { index: i, count: n }.takes(k))
                    .count();
                assert_eq!(takers, 1);
            }
        }
        assert_eq!(Shard::parse("2/3"), Ok(Shard { index: 2, count: 3 }));
        for bad in ["0/3", "4/3", "3", "a/b", "1/0"] {
            assert!(Shard::parse(bad).is_err(), "{bad}");
        }
    }
}
