//! Study files: a set of cases described as data, each a base case plus overrides.
//!
//! ```toml
//! name = "paper"
//! title = "..."
//! base = "default"            # the embedded default case, or a case file relative to this file
//! set = ["riser.poisson_ratio=0"]   # overrides for every case, before its own
//! start_up = 100.0            # s: statistics and spectra use t >= start_up
//! snapshots = [0.0, 400.0]    # s: configurations reported
//!
//! [[case]]
//! name = "T1"
//! description = "slug flow, L_s = 2.44 m"
//! set = ["contents.slug_wavelength=2.44"]
//! ```
//!
//! Every case is loaded and validated before anything runs; an error names the study
//! file and the case. Built-in studies (`paper`, `paper-corrected`) are the files in
//! `cases/studies/`, embedded in the program.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::case::{default_case_text, load_case_str, LoadedCase};

/// The built-in studies: name and text.
pub const BUILT_IN: [(&str, &str); 2] = [
    ("paper", include_str!("../../../cases/studies/paper.toml")),
    (
        "paper-corrected",
        include_str!("../../../cases/studies/paper-corrected.toml"),
    ),
];

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawStudy {
    name: String,
    #[serde(default)]
    title: Option<String>,
    #[serde(default = "default_base")]
    base: String,
    #[serde(default)]
    set: Vec<String>,
    #[serde(default)]
    start_up: f64,
    #[serde(default)]
    snapshots: Vec<f64>,
    #[serde(rename = "case")]
    cases: Vec<RawCase>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCase {
    name: String,
    #[serde(default)]
    description: String,
    #[serde(default)]
    set: Vec<String>,
}

fn default_base() -> String {
    "default".into()
}

/// One case of a study, loaded and validated.
#[derive(Debug)]
pub struct StudyCase {
    /// Short name (also the name of its results directory).
    pub name: String,
    /// Free-text description.
    pub description: String,
    /// The overrides that make it, study-wide ones first.
    pub overrides: Vec<String>,
    /// The case.
    pub loaded: LoadedCase,
}

/// A study, every case loaded.
#[derive(Debug)]
pub struct Study {
    /// Name of the study.
    pub name: String,
    /// Title for the report.
    pub title: String,
    /// Start-up time excluded from statistics and spectra, s.
    pub start_up: f64,
    /// Times of the configurations to report, s.
    pub snapshots: Vec<f64>,
    /// The cases, in file order.
    pub cases: Vec<StudyCase>,
    /// The study file's text.
    pub text: String,
}

/// Why a study could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    /// The file could not be read.
    #[error("cannot read study file {}: {source}", path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The study file itself is malformed.
    #[error("{origin}: {message}")]
    Format {
        /// Where.
        origin: String,
        /// What.
        message: String,
    },
    /// One of its cases is invalid.
    #[error("{origin}, case {case}: {error}")]
    Case {
        /// Where.
        origin: String,
        /// Which case.
        case: String,
        /// The case error.
        error: Box<crate::case::CaseError>,
    },
}

/// Loads the built-in study `name_or_path` if there is one by that name, else the study
/// file at that path.
pub fn load_study(name_or_path: &str) -> Result<Study, StudyError> {
    if let Some((name, text)) = BUILT_IN.iter().find(|(n, _)| *n == name_or_path) {
        return load_study_str(text, &format!("built-in study {name}"), None);
    }
    let path = Path::new(name_or_path);
    let text = std::fs::read_to_string(path).map_err(|source| StudyError::Read {
        path: path.into(),
        source,
    })?;
    load_study_str(&text, &path.display().to_string(), path.parent())
}

/// Loads a study from its text; `dir` resolves a relative `base` case file.
pub fn load_study_str(text: &str, origin: &str, dir: Option<&Path>) -> Result<Study, StudyError> {
    let format = |message: String| StudyError::Format {
        origin: origin.into(),
        message,
    };
    let raw: RawStudy = toml::from_str(text).map_err(|e| format(e.to_string()))?;
    if raw.cases.is_empty() {
        return Err(format(
            "no [[case]]: a study needs at least one case".into(),
        ));
    }
    if !(raw.start_up.is_finite() && raw.start_up >= 0.0) {
        return Err(format(format!(
            "start_up = {}: expected a finite time >= 0 (s)",
            raw.start_up
        )));
    }
    if let Some(t) = raw
        .snapshots
        .iter()
        .find(|t| !(t.is_finite() && **t >= 0.0))
    {
        return Err(format(format!(
            "snapshots contains {t}: expected finite times >= 0 (s)"
        )));
    }
    let (base_text, base_origin) = if raw.base == "default" {
        (default_case_text().to_string(), "default case".to_string())
    } else {
        let path = dir.map_or_else(|| PathBuf::from(&raw.base), |d| d.join(&raw.base));
        let text = std::fs::read_to_string(&path).map_err(|source| StudyError::Read {
            path: path.clone(),
            source,
        })?;
        (text, path.display().to_string())
    };
    let mut names = std::collections::HashSet::new();
    let mut cases = Vec::with_capacity(raw.cases.len());
    for c in raw.cases {
        let valid_name = !c.name.is_empty()
            && c.name
                .chars()
                .all(|ch| ch.is_ascii_alphanumeric() || "-_.".contains(ch));
        if !valid_name || c.name == "study" {
            return Err(format(format!(
                "case name {:?}: expected letters, digits, '-', '_' or '.' (it names a directory), not \"study\"",
                c.name
            )));
        }
        if !names.insert(c.name.clone()) {
            return Err(format(format!("case name {:?} appears twice", c.name)));
        }
        let overrides: Vec<String> = raw.set.iter().chain(&c.set).cloned().collect();
        let mut loaded =
            load_case_str(&base_text, &base_origin, &overrides).map_err(|e| StudyError::Case {
                origin: origin.into(),
                case: c.name.clone(),
                error: Box::new(e),
            })?;
        // The case is named by the study: "<study> <case>" in its results.
        loaded.case.name = format!("{} {}", raw.name, c.name);
        loaded.resolved["name"] = serde_json::Value::String(loaded.case.name.clone());
        cases.push(StudyCase {
            name: c.name,
            description: c.description,
            overrides,
            loaded,
        });
    }
    Ok(Study {
        title: raw.title.unwrap_or_else(|| raw.name.clone()),
        name: raw.name,
        start_up: raw.start_up,
        snapshots: raw.snapshots,
        cases,
        text: text.to_string(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use riserdyn::model::{Contents, SlugModel};

    #[test]
    fn built_in_studies_load_with_the_papers_fourteen_cases() {
        for (name, _) in BUILT_IN {
            let s = load_study(name).unwrap();
            let names: Vec<&str> = s.cases.iter().map(|c| c.name.as_str()).collect();
            assert_eq!(
                names,
                [
                    "T1", "T2", "T3", "T4", "T5", "T6", "T7", "TB1", "TB2", "TB3", "TB4", "TB5",
                    "TB6", "TB7"
                ]
            );
            for c in &s.cases {
                let case = &c.loaded.case;
                assert_eq!(
                    case.seabed.is_some(),
                    c.name.starts_with("TB"),
                    "{}",
                    c.name
                );
                assert_eq!(case.simulation.duration, 400.0);
                let paper = name == "paper";
                assert_eq!(
                    case.riser.poisson_ratio,
                    if paper { 0.0 } else { 0.5 },
                    "{name} {}",
                    c.name
                );
                if let Some(flow) = case.contents.flow() {
                    assert_eq!(flow.in_inertia, !paper, "{name} {}", c.name);
                    assert!(!flow.coriolis);
                }
            }
            assert_eq!(s.cases[2].loaded.case.name, format!("{name} T3"));
            assert_eq!(s.cases[2].loaded.resolved["name"], format!("{name} T3"));
            let t3 = &s.cases[2].loaded.case;
            assert!(
                matches!(t3.contents, Contents::Slug { model: SlugModel::Constant { wavelength }, .. } if wavelength == 7.80)
            );
            assert!(matches!(
                s.cases[4].loaded.case.contents,
                Contents::Slug {
                    model: SlugModel::Inclination { .. },
                    ..
                }
            ));
            assert!(
                matches!(s.cases[5].loaded.case.contents, Contents::Steady { density, .. } if density == 700.0)
            );
            assert_eq!(s.cases[6].loaded.case.contents, Contents::None);
        }
    }

    #[test]
    fn a_bad_case_is_named() {
        let text = "name = \"x\"\n[[case]]\nname = \"A\"\nset = [\"riser.length=-1\"]\n";
        let e = load_study_str(text, "s.toml", None)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("s.toml, case A") && e.contains("riser.length"),
            "{e}"
        );
        let e = load_study_str("name = \"x\"\ncase = []\n", "s.toml", None)
            .unwrap_err()
            .to_string();
        assert!(e.contains("no [[case]]"), "{e}");
        let dup = "name = \"x\"\n[[case]]\nname = \"A\"\n[[case]]\nname = \"A\"\n";
        assert!(load_study_str(dup, "s.toml", None)
            .unwrap_err()
            .to_string()
            .contains("twice"));
        let unknown = "name = \"x\"\nstartup = 3\n[[case]]\nname = \"A\"\n";
        assert!(load_study_str(unknown, "s.toml", None)
            .unwrap_err()
            .to_string()
            .contains("startup"));
    }
}
