//! Study files: a set of cases described as data, each a base case plus overrides.
//!
//! ```toml
//! name = "paper"
//! title = "..."
//! base = "default"            # the embedded default case, or a case file relative to this file
//! set = ["riser.poisson_ratio=0"]   # overrides for every case, before its own
//! start_up = 100.0            # s: statistics, spectra and extremes use t >= start_up
//! snapshots = [0.0, 400.0]    # s: configurations reported
//! modes = 20                  # natural modes per case (0: no modal analysis)
//! fields = true               # each case writes fields.nc (false: time series only)
//!
//! [[case]]
//! name = "T1"
//! description = "slug flow, L_s = 2.44 m"
//! set = ["contents.slug_wavelength=2.44"]
//! ```
//!
//! A study may also sweep parameters: each `[[sweep]]` expands into cases, one per
//! combination of its parameters' values, named by them:
//!
//! ```toml
//! [[sweep]]
//! name = "T3"                      # the cases are T3_elements-80, T3_elements-160, ...
//! description = "T3 on finer meshes"
//! set = ["contents.slug_wavelength=7.80"]   # for every case of the sweep, after the study's
//! combine = "product"              # every combination (default), or "zip": side by side
//! parameters = [
//!   { key = "riser.elements", values = [80, 160, 320] },
//!   # or a range, stop included: start + i step for i = 0, 1, ... while <= stop
//!   { key = "contents.slug_wavelength", label = "Ls", start = 4.0, stop = 10.0, step = 0.5 },
//!   # or values named by tags (one per value) instead of by themselves in the case names
//!   { key = "waves.period", label = "T", values = [8.0, 10.0], tags = ["short", "long"] },
//! ]
//! ```
//!
//! Explicit `[[case]]`s come first, then each sweep's cases in file order, the last
//! parameter varying fastest. A study of more than [`MAX_CASES`] cases is refused unless
//! the caller allows it (`riserdyn study --force`).
//!
//! For fatigue over a scatter of sea states, each case may carry the share of the time
//! its conditions occur: `occurrence = 0.12` (a probability) or `hours_per_year = 1052`
//! in a `[[case]]`, and `occurrences = [...]` or `hours_per_year = [...]` in a
//! `[[sweep]]`, one per case in its order. When any case has one, every case needs one
//! and they must sum to 1 (8766 h) within [`OCCURRENCE_TOLERANCE`]; the report then
//! combines the cases' damage into an annual damage and life along the riser.
//!
//! Every case is loaded and validated before anything runs; an error names the study
//! file and the case (a sweep's errors also the line). Built-in studies (`paper`,
//! `paper-corrected`, `paper-converged`, `resonance`) are the files in `cases/studies/`,
//! embedded in the program.

use std::path::{Path, PathBuf};

use serde::Deserialize;
use toml::Spanned;

use crate::case::{default_case_text, load_case_str, LoadedCase};

/// The built-in studies: name and text.
pub const BUILT_IN: [(&str, &str); 4] = [
    ("paper", include_str!("../../../cases/studies/paper.toml")),
    (
        "paper-corrected",
        include_str!("../../../cases/studies/paper-corrected.toml"),
    ),
    (
        "paper-converged",
        include_str!("../../../cases/studies/paper-converged.toml"),
    ),
    (
        "resonance",
        include_str!("../../../cases/studies/resonance.toml"),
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
    #[serde(default = "default_modes")]
    modes: usize,
    #[serde(default = "default_fields")]
    fields: bool,
    #[serde(rename = "case", default)]
    cases: Vec<Spanned<RawCase>>,
    #[serde(rename = "sweep", default)]
    sweeps: Vec<Spanned<RawSweep>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSweep {
    name: String,
    #[serde(default)]
    description: String,
    #[serde(default)]
    set: Vec<String>,
    #[serde(default)]
    combine: Combine,
    parameters: Vec<Spanned<RawParameter>>,
    #[serde(default)]
    occurrences: Option<Vec<f64>>,
    #[serde(default)]
    hours_per_year: Option<Vec<f64>>,
}

/// How a sweep combines its parameters' values.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
enum Combine {
    /// Every combination (the Cartesian product).
    #[default]
    Product,
    /// The i-th value of every parameter together; all have the same number of values.
    Zip,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawParameter {
    key: String,
    #[serde(default)]
    label: Option<String>,
    #[serde(default)]
    values: Option<Vec<toml::Value>>,
    #[serde(default)]
    tags: Option<Vec<String>>,
    #[serde(default)]
    start: Option<toml::Value>,
    #[serde(default)]
    stop: Option<toml::Value>,
    #[serde(default)]
    step: Option<toml::Value>,
}

/// A study of more cases than this is refused unless the caller allows it.
pub const MAX_CASES: usize = 1000;

/// No sweep expands beyond this many cases, allowed or not (a typo in a range's step
/// must not fill the memory with case names).
const HARD_LIMIT: usize = 1_000_000;

/// Whether a study may have more than [`MAX_CASES`] cases.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CaseLimit {
    /// At most [`MAX_CASES`].
    Capped,
    /// Any number (`--force`).
    Unlimited,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCase {
    name: String,
    #[serde(default)]
    description: String,
    #[serde(default)]
    set: Vec<String>,
    #[serde(default)]
    occurrence: Option<f64>,
    #[serde(default)]
    hours_per_year: Option<f64>,
}

fn default_base() -> String {
    "default".into()
}

fn default_modes() -> usize {
    20
}

fn default_fields() -> bool {
    true
}

/// Whether `name` can name a case (and its results directory).
fn valid_case_name(name: &str) -> bool {
    !name.is_empty()
        && name != "study"
        && name
            .chars()
            .all(|ch| ch.is_ascii_alphanumeric() || "-_.".contains(ch))
}

/// 1-based line of byte `offset` in `text`.
fn line_at(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].matches('\n').count() + 1
}

/// A value as it appears in a case name: integers and strings as they are, floats in
/// their shortest form (7.8, 160, -0.5).
fn name_part(v: &toml::Value) -> String {
    match v {
        toml::Value::String(s) => s.clone(),
        toml::Value::Float(x) => format!("{x}"),
        other => other.to_string(),
    }
}

/// The values of one parameter: its list, or its range start + i step, i = 0, 1, ...
/// up to stop (included, within 1e-9 of a step). A range of integers stays integer;
/// float values are rounded to 12 decimals so that 0.4 + 3 × 0.01 is 0.43.
fn parameter_values(p: &RawParameter) -> Result<Vec<toml::Value>, String> {
    let key = &p.key;
    match (&p.values, &p.start, &p.stop, &p.step) {
        (Some(values), None, None, None) => {
            if values.is_empty() {
                return Err(format!(
                    "parameter {key}: values = []: expected at least one value"
                ));
            }
            Ok(values.clone())
        }
        (None, Some(start), Some(stop), Some(step)) => {
            let number = |what: &str, v: &toml::Value| match v {
                toml::Value::Integer(i) => Ok(*i as f64),
                toml::Value::Float(x) if x.is_finite() => Ok(*x),
                _ => Err(format!(
                    "parameter {key}: {what} = {v}: expected a finite number"
                )),
            };
            let (a, b, h) = (
                number("start", start)?,
                number("stop", stop)?,
                number("step", step)?,
            );
            if h <= 0.0 {
                return Err(format!(
                    "parameter {key}: step = {step}: expected a step > 0"
                ));
            }
            if b < a {
                return Err(format!(
                    "parameter {key}: start = {start}, stop = {stop}: the range is empty (expected stop >= start)"
                ));
            }
            let count = ((b - a) / h + 1e-9).floor() + 1.0;
            if count > HARD_LIMIT as f64 {
                return Err(format!(
                    "parameter {key}: start = {start}, stop = {stop}, step = {step} gives {count} values: expected at most {HARD_LIMIT}"
                ));
            }
            let integers = [start, stop, step].iter().all(|v| v.is_integer());
            Ok((0..count as usize)
                .map(|i| {
                    let x = a + i as f64 * h;
                    if integers {
                        toml::Value::Integer(x.round() as i64)
                    } else {
                        let rounded = format!("{x:.12}").parse::<f64>().unwrap_or(x);
                        toml::Value::Float(rounded)
                    }
                })
                .collect())
        }
        _ => Err(format!(
            "parameter {key}: expected either values = [...] or all of start, stop and step"
        )),
    }
}

/// The cases of one sweep: (name, its overrides), before loading.
fn expand_sweep(sweep: &RawSweep, text: &str) -> Result<Vec<(String, Vec<String>)>, String> {
    if sweep.parameters.is_empty() {
        return Err("parameters = []: a sweep needs at least one parameter".into());
    }
    let mut columns = Vec::with_capacity(sweep.parameters.len());
    for p in &sweep.parameters {
        let at = |m: String| format!("line {}: {m}", line_at(text, p.span().start));
        let values = parameter_values(p.get_ref()).map_err(at)?;
        let label = p.get_ref().label.clone().unwrap_or_else(|| {
            p.get_ref()
                .key
                .rsplit('.')
                .next()
                .unwrap_or_default()
                .to_string()
        });
        let tags = match &p.get_ref().tags {
            None => values.iter().map(name_part).collect(),
            Some(tags) if tags.len() == values.len() => tags.clone(),
            Some(tags) => {
                return Err(at(format!(
                    "parameter {}: {} tags for {} values: expected one tag per value",
                    p.get_ref().key,
                    tags.len(),
                    values.len()
                )))
            }
        };
        columns.push((p.get_ref().key.clone(), label, values, tags));
    }
    let combinations: Vec<Vec<usize>> = match sweep.combine {
        Combine::Zip => {
            let n = columns[0].2.len();
            if let Some((key, _, v, _)) = columns.iter().find(|c| c.2.len() != n) {
                return Err(format!(
                    "combine = \"zip\": parameter {key} has {} values, {} has {n}: expected the same number",
                    v.len(),
                    columns[0].0
                ));
            }
            (0..n).map(|i| vec![i; columns.len()]).collect()
        }
        Combine::Product => {
            let total: f64 = columns.iter().map(|c| c.2.len() as f64).product();
            if total > HARD_LIMIT as f64 {
                return Err(format!(
                    "the product of the parameters' values gives {total} cases: expected at most {HARD_LIMIT}"
                ));
            }
            let mut all = vec![vec![]];
            for (_, _, values, _) in &columns {
                all = all
                    .into_iter()
                    .flat_map(|prefix: Vec<usize>| {
                        (0..values.len()).map(move |i| {
                            let mut next = prefix.clone();
                            next.push(i);
                            next
                        })
                    })
                    .collect();
            }
            all
        }
    };
    Ok(combinations
        .into_iter()
        .map(|indices| {
            let mut name = sweep.name.clone();
            let mut overrides = sweep.set.clone();
            for ((key, label, values, tags), i) in columns.iter().zip(indices) {
                name.push_str(&format!("_{label}-{}", tags[i]));
                overrides.push(format!("{key}={}", values[i]));
            }
            (name, overrides)
        })
        .collect())
}

/// A case before it is loaded: name, description, its own overrides, its sweep, its
/// occurrence.
type Entry = (String, String, Vec<String>, Option<String>, Option<f64>);

/// Hours in a year of 365.25 days: what `hours_per_year` are shares of.
pub const HOURS_PER_YEAR: f64 = 8766.0;

/// How far the occurrences may sum from 1 (or the hours from [`HOURS_PER_YEAR`]),
/// relative: a scatter diagram's rounding.
pub const OCCURRENCE_TOLERANCE: f64 = 1e-3;

/// The occurrence of `what` from its `occurrence` (a probability in [0, 1]) or its
/// `hours_per_year` (in [0, 8766]), not both.
fn occurrence_of(
    what: &str,
    occurrence: Option<f64>,
    hours: Option<f64>,
) -> Result<Option<f64>, String> {
    match (occurrence, hours) {
        (Some(_), Some(_)) => Err(format!(
            "{what}: occurrence and hours_per_year both given; expected one of them"
        )),
        (Some(p), None) if !(0.0..=1.0).contains(&p) => Err(format!(
            "{what}: occurrence = {p}: expected a probability in [0, 1]"
        )),
        (None, Some(h)) if !(0.0..=HOURS_PER_YEAR).contains(&h) => Err(format!(
            "{what}: hours_per_year = {h}: expected hours in [0, {HOURS_PER_YEAR}]"
        )),
        (p, h) => Ok(p.or(h.map(|h| h / HOURS_PER_YEAR))),
    }
}

/// The occurrence of each of a sweep's `count` cases: its `occurrences` or
/// `hours_per_year`, one per case in the sweep's order, or none.
fn sweep_occurrences(sw: &RawSweep, count: usize) -> Result<Vec<Option<f64>>, String> {
    let (values, key) = match (&sw.occurrences, &sw.hours_per_year) {
        (Some(_), Some(_)) => {
            return Err("occurrences and hours_per_year both given; expected one of them".into())
        }
        (Some(v), None) => (v, "occurrences"),
        (None, Some(v)) => (v, "hours_per_year"),
        (None, None) => return Ok(vec![None; count]),
    };
    if values.len() != count {
        return Err(format!(
            "{key} has {} values: expected one per case of the sweep, {count}",
            values.len()
        ));
    }
    values
        .iter()
        .enumerate()
        .map(|(i, &v)| {
            let what = format!("{key}[{i}]");
            if key == "occurrences" {
                occurrence_of(&what, Some(v), None)
            } else {
                occurrence_of(&what, None, Some(v))
            }
        })
        .collect()
}

/// Occurrences, when any case has one: every case has one, and they sum to 1 within
/// [`OCCURRENCE_TOLERANCE`].
fn check_occurrences(entries: &[Entry]) -> Result<(), String> {
    let given: Vec<&Entry> = entries.iter().filter(|e| e.4.is_some()).collect();
    if given.is_empty() {
        return Ok(());
    }
    if let Some(e) = entries.iter().find(|e| e.4.is_none()) {
        return Err(format!(
            "case {:?} has no occurrence while others have: expected one for every case \
             (occurrence or hours_per_year)",
            e.0
        ));
    }
    let sum: f64 = given.iter().filter_map(|e| e.4).sum();
    if (sum - 1.0).abs() > OCCURRENCE_TOLERANCE {
        return Err(format!(
            "the occurrences sum to {sum} (hours: {}): expected 1 ({HOURS_PER_YEAR} h) within \
             {OCCURRENCE_TOLERANCE}",
            sum * HOURS_PER_YEAR
        ));
    }
    Ok(())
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
    /// The sweep it comes from, if any (an explicit `[[case]]` has none).
    pub sweep: Option<String>,
    /// The case.
    pub loaded: LoadedCase,
    /// The share of the time its conditions occur (a probability, 0 to 1), when the
    /// study gives one (`occurrence`, or `hours_per_year` over 8766 h): what weighs its
    /// fatigue damage into the annual damage.
    pub occurrence: Option<f64>,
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
    /// Natural modes computed for each case (0: no modal analysis).
    pub modes: usize,
    /// Each case writes `fields.nc` (false: only `timeseries.csv` and `summary.json`).
    pub fields: bool,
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
pub fn load_study(name_or_path: &str, limit: CaseLimit) -> Result<Study, StudyError> {
    if let Some((name, text)) = BUILT_IN.iter().find(|(n, _)| *n == name_or_path) {
        return load_study_str(text, &format!("built-in study {name}"), None, limit);
    }
    let path = Path::new(name_or_path);
    let text = std::fs::read_to_string(path).map_err(|source| StudyError::Read {
        path: path.into(),
        source,
    })?;
    load_study_str(&text, &path.display().to_string(), path.parent(), limit)
}

/// Whether `text` parses as TOML with a case file's sections and none of a study's.
fn looks_like_a_case(text: &str) -> bool {
    let Ok(table) = text.parse::<toml::Table>() else {
        return false;
    };
    let case_sections = [
        "riser",
        "ends",
        "sea",
        "contents",
        "simulation",
        "waves",
        "seabed",
    ];
    case_sections.iter().any(|k| table.contains_key(*k))
        && !table.contains_key("case")
        && !table.contains_key("sweep")
}

/// Loads a study from its text; `dir` resolves a relative `base` case file.
pub fn load_study_str(
    text: &str,
    origin: &str,
    dir: Option<&Path>,
    limit: CaseLimit,
) -> Result<Study, StudyError> {
    let format = |message: String| StudyError::Format {
        origin: origin.into(),
        message,
    };
    let raw: RawStudy = toml::from_str(text).map_err(|e| {
        if looks_like_a_case(text) {
            format(
                "this is a case file, not a study file (it has case sections such as [riser] \
                 and no [[case]] or [[sweep]]): run it with `riserdyn run FILE`, or name it as \
                 a study's `base`"
                    .into(),
            )
        } else {
            format(e.to_string())
        }
    })?;
    if raw.cases.is_empty() && raw.sweeps.is_empty() {
        return Err(format(
            "no [[case]] and no [[sweep]]: a study needs at least one case".into(),
        ));
    }
    // (name, description, the case's own overrides, its sweep, its occurrence),
    // explicit cases first.
    let mut entries: Vec<Entry> = Vec::new();
    for c in raw.cases {
        let line = line_at(text, c.span().start);
        let c = c.into_inner();
        let what = format!("case {:?} (line {line})", c.name);
        let occurrence = occurrence_of(&what, c.occurrence, c.hours_per_year).map_err(format)?;
        entries.push((c.name, c.description, c.set, None, occurrence));
    }
    for sweep in &raw.sweeps {
        let sw = sweep.get_ref();
        let at_sweep = |m: String| {
            format(format!(
                "sweep {:?} (line {}): {m}",
                sw.name,
                line_at(text, sweep.span().start)
            ))
        };
        let expanded = expand_sweep(sw, text).map_err(at_sweep)?;
        let occurrences = sweep_occurrences(sw, expanded.len()).map_err(at_sweep)?;
        entries.extend(expanded.into_iter().zip(occurrences).map(
            |((name, overrides), occurrence)| {
                (
                    name,
                    sw.description.clone(),
                    overrides,
                    Some(sw.name.clone()),
                    occurrence,
                )
            },
        ));
        if limit == CaseLimit::Capped && entries.len() > MAX_CASES {
            return Err(format(format!(
                "{} cases or more: expected at most {MAX_CASES} (riserdyn study --force runs more)",
                entries.len()
            )));
        }
    }
    check_occurrences(&entries).map_err(format)?;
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
    let mut cases = Vec::with_capacity(entries.len());
    for (name, description, own, sweep, occurrence) in entries {
        if !valid_case_name(&name) {
            return Err(format(format!(
                "case name {name:?}: expected letters, digits, '-', '_' or '.' (it names a directory), not \"study\""
            )));
        }
        if !names.insert(name.clone()) {
            return Err(format(format!("case name {name:?} appears twice")));
        }
        let overrides: Vec<String> = raw.set.iter().chain(&own).cloned().collect();
        let mut loaded =
            load_case_str(&base_text, &base_origin, &overrides).map_err(|e| StudyError::Case {
                origin: origin.into(),
                case: name.clone(),
                error: Box::new(e),
            })?;
        // The case is named by the study: "<study> <case>" in its results.
        loaded.case.name = format!("{} {}", raw.name, name);
        loaded.resolved["name"] = serde_json::Value::String(loaded.case.name.clone());
        // Its extremes count from the study's start-up, as its statistics do, unless
        // it says otherwise.
        if loaded.case.extremes.is_none() && raw.start_up < loaded.case.simulation.duration {
            loaded.case.extremes = Some(riserdyn::model::Extremes {
                start_time: raw.start_up,
            });
            loaded.resolved["extremes"] = serde_json::json!({ "start_time": raw.start_up });
        }
        cases.push(StudyCase {
            name,
            description,
            overrides,
            sweep,
            loaded,
            occurrence,
        });
    }
    Ok(Study {
        title: raw.title.unwrap_or_else(|| raw.name.clone()),
        name: raw.name,
        start_up: raw.start_up,
        snapshots: raw.snapshots,
        modes: raw.modes,
        fields: raw.fields,
        cases,
        text: text.to_string(),
    })
}

#[cfg(test)]
mod tests {

    const OCCURRENCE_STUDY: &str = r#"
name = "scatter"
set = ["simulation.duration=10"]
[[case]]
name = "calm"
occurrence = 0.5
[[sweep]]
name = "sea"
parameters = [{ key = "waves.height", values = [2.0, 4.0] }]
hours_per_year = [2191.5, 2191.5]
"#;

    #[test]
    fn occurrences_and_hours_are_shares_of_the_year() {
        let s = load_study_str(OCCURRENCE_STUDY, "s.toml", None, CaseLimit::Capped).unwrap();
        let o: Vec<Option<f64>> = s.cases.iter().map(|c| c.occurrence).collect();
        assert_eq!(o, [Some(0.5), Some(0.25), Some(0.25)]);
        let load = |t: &str| {
            load_study_str(t, "s.toml", None, CaseLimit::Capped)
                .unwrap_err()
                .to_string()
        };
        for (from, to, part) in [
            (
                "occurrence = 0.5",
                "occurrence = -0.5",
                "case \"calm\" (line 4): occurrence = -0.5: expected a probability in [0, 1]",
            ),
            (
                "occurrence = 0.5",
                "occurrence = 0.4",
                "the occurrences sum to 0.9",
            ),
            ("occurrence = 0.5\n", "", "case \"calm\" has no occurrence"),
            (
                "hours_per_year = [2191.5, 2191.5]",
                "hours_per_year = [2191.5]",
                "hours_per_year has 1 values: expected one per case of the sweep, 2",
            ),
            (
                "hours_per_year = [2191.5, 2191.5]",
                "hours_per_year = [9000, 0]",
                "hours_per_year[0]: hours_per_year = 9000",
            ),
            (
                "occurrence = 0.5",
                "occurrence = 0.5\nhours_per_year = 4383",
                "both given",
            ),
        ] {
            let text = OCCURRENCE_STUDY.replacen(from, to, 1);
            let e = load(&text);
            assert!(e.contains(part), "{e}");
        }
    }

    use super::*;
    use riserdyn::model::{Contents, SlugModel};

    #[test]
    fn built_in_studies_load_with_the_papers_fourteen_cases() {
        for (name, _) in BUILT_IN.iter().filter(|(n, _)| n.starts_with("paper")) {
            let s = load_study(name, CaseLimit::Capped).unwrap();
            let names: Vec<&str> = s.cases.iter().take(14).map(|c| c.name.as_str()).collect();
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
                // The extremes count from the study's start-up, as its statistics.
                assert_eq!(case.extremes_start_time(), s.start_up, "{}", c.name);
                assert_eq!(c.loaded.resolved["extremes"]["start_time"], s.start_up);
                let paper = *name != "paper-corrected";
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
    fn paper_converged_resolves_every_slug_with_the_papers_damping() {
        use riserdyn::model::AxialDamping;
        let s = load_study("paper-converged", CaseLimit::Capped).unwrap();
        let paper = load_study("paper", CaseLimit::Capped).unwrap();
        // c_a = 2 xi l sqrt(EA m') of the paper's mesh (docs/model.md).
        let r = &paper.cases[1].loaded.case.riser;
        let AxialDamping::ElementRatio { damping_ratio } = r.damping else {
            panic!("the paper's damping is a ratio per element")
        };
        let l = r.length / r.element_count() as f64;
        let c_a = 2.0 * damping_ratio * l * (r.axial_stiffness * r.mass_per_length).sqrt();
        let shortest = |case: &riserdyn::model::Case| match &case.contents {
            Contents::Slug {
                model: SlugModel::Constant { wavelength },
                ..
            } => Some(*wavelength),
            Contents::Slug {
                model: SlugModel::Inclination { wavelength_min, .. },
                ..
            } => Some(*wavelength_min),
            _ => None,
        };
        for c in &s.cases {
            let case = &c.loaded.case;
            let AxialDamping::Material { axial_damping } = case.riser.damping else {
                panic!("{}: material damping expected", c.name)
            };
            assert!(
                (axial_damping / c_a - 1.0).abs() < 1e-3,
                "{} {axial_damping}",
                c.name
            );
            let longest = case.riser.element_lengths().into_iter().fold(0.0, f64::max);
            let limit = match (c.name.contains("_elements-"), shortest(case)) {
                (false, Some(ls)) => ls / 4.0,
                (false, None) => 2.0,
                (true, Some(ls)) => ls / 2.0,
                (true, None) => panic!("{}: a mesh sweep without slugs", c.name),
            };
            assert!(
                longest <= limit + 1e-12,
                "{}: {longest} m > {limit} m",
                c.name
            );
        }
        // Three meshes, each half the last, for T2, T3, T5 and their seabed twins.
        for name in ["T2", "T3", "T5", "TB2", "TB3", "TB5", "T5i", "TB5i"] {
            let mut n: Vec<usize> = s
                .cases
                .iter()
                .filter(|c| c.name == name || c.name.starts_with(&format!("{name}_elements-")))
                .map(|c| c.loaded.case.riser.element_count())
                .collect();
            n.sort_unstable();
            assert_eq!(n.len(), 3, "{name}");
            assert!(
                n[1].abs_diff(2 * n[0]) <= 1 && n[2].abs_diff(2 * n[1]) <= 1,
                "{name} {n:?}"
            );
        }
    }

    #[test]
    fn resonance_sweeps_the_slug_frequency_on_a_fixed_flow_and_mesh() {
        let s = load_study("resonance", CaseLimit::Capped).unwrap();
        assert_eq!(s.cases.len(), 202);
        assert_eq!(s.modes, 0);
        // 202 cases of 1307 elements and 3001 records would write 50 GB of fields.
        assert!(!s.fields);
        for (k, c) in s.cases.iter().enumerate() {
            let case = &c.loaded.case;
            let f = 0.40 + 0.01 * (k % 101) as f64;
            let Contents::Slug {
                model: SlugModel::Constant { wavelength },
                flow,
                ..
            } = &case.contents
            else {
                panic!("{}: constant-wavelength slugs expected", c.name)
            };
            // The frequency in the name, f = U_m / L_s to 1e-6 Hz, on one flow and mesh.
            assert!(
                (flow.velocity / wavelength - f).abs() < 1e-6,
                "{} {wavelength}",
                c.name
            );
            assert!(c.name.ends_with(&format!("_f-{f:.2}")), "{}", c.name);
            assert_eq!(flow.velocity, 6.0);
            // Every element at most a quarter of the shortest wavelength, 6 / 1.40 m.
            let longest = case.riser.element_lengths().into_iter().fold(0.0, f64::max);
            assert!(longest <= 6.0 / 1.40 / 4.0, "{} {longest}", c.name);
            assert_eq!(case.seabed.is_some(), k >= 101, "{}", c.name);
            assert!(case.waves.as_ref().is_none_or(|w| w.is_calm()));
        }
    }

    #[test]
    fn a_bad_case_is_named() {
        let text = "name = \"x\"\n[[case]]\nname = \"A\"\nset = [\"riser.length=-1\"]\n";
        let e = load_study_str(text, "s.toml", None, CaseLimit::Capped)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("s.toml, case A") && e.contains("riser.length"),
            "{e}"
        );
        let e = load_study_str(
            "name = \"x\"\ncase = []\n",
            "s.toml",
            None,
            CaseLimit::Capped,
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("no [[case]] and no [[sweep]]"), "{e}");
        let dup = "name = \"x\"\n[[case]]\nname = \"A\"\n[[case]]\nname = \"A\"\n";
        assert!(load_study_str(dup, "s.toml", None, CaseLimit::Capped)
            .unwrap_err()
            .to_string()
            .contains("twice"));
        let unknown = "name = \"x\"\nstartup = 3\n[[case]]\nname = \"A\"\n";
        assert!(load_study_str(unknown, "s.toml", None, CaseLimit::Capped)
            .unwrap_err()
            .to_string()
            .contains("startup"));
    }

    fn sweep_study(sweep: &str) -> Result<Study, StudyError> {
        let text = format!("name = \"s\"\nset = [\"simulation.duration=10\"]\n{sweep}");
        load_study_str(&text, "s.toml", None, CaseLimit::Capped)
    }

    #[test]
    fn a_sweep_expands_into_named_cases_product_and_zip() {
        let s = sweep_study(
            "[[case]]\nname = \"A\"\n[[sweep]]\nname = \"m\"\ndescription = \"d\"\n\
             set = [\"riser.elements=40\"]\nparameters = [\n\
             { key = \"riser.elements\", values = [20, 30] },\n\
             { key = \"contents.slug_wavelength\", label = \"Ls\", start = 4.0, stop = 4.3, step = 0.1 },\n]\n",
        )
        .unwrap();
        let names: Vec<&str> = s.cases.iter().map(|c| c.name.as_str()).collect();
        assert_eq!(
            names,
            [
                "A",
                "m_elements-20_Ls-4",
                "m_elements-20_Ls-4.1",
                "m_elements-20_Ls-4.2",
                "m_elements-20_Ls-4.3",
                "m_elements-30_Ls-4",
                "m_elements-30_Ls-4.1",
                "m_elements-30_Ls-4.2",
                "m_elements-30_Ls-4.3",
            ]
        );
        let c = &s.cases[7];
        assert_eq!(c.description, "d");
        assert_eq!(c.sweep.as_deref(), Some("m"));
        assert_eq!(s.cases[0].sweep, None);
        // The sweep's value wins over its own `set`, which follows the study's.
        assert_eq!(c.loaded.case.riser.element_count(), 30);
        assert_eq!(c.loaded.case.simulation.duration, 10.0);
        assert!(matches!(
            c.loaded.case.contents,
            riserdyn::model::Contents::Slug {
                model: riserdyn::model::SlugModel::Constant { wavelength },
                ..
            } if wavelength == 4.2
        ));
        let z = sweep_study(
            "[[sweep]]\nname = \"z\"\ncombine = \"zip\"\nparameters = [\n\
             { key = \"riser.elements\", start = 20, stop = 40, step = 10 },\n\
             { key = \"waves.height\", values = [1.0, 2.5, 4.0] },\n]\n",
        )
        .unwrap();
        let names: Vec<&str> = z.cases.iter().map(|c| c.name.as_str()).collect();
        assert_eq!(
            names,
            [
                "z_elements-20_height-1",
                "z_elements-30_height-2.5",
                "z_elements-40_height-4"
            ]
        );
        let t = sweep_study(
            "[[sweep]]\nname = \"t\"\nparameters = [\n\
             { key = \"waves.period\", label = \"T\", values = [8.0, 10.0], tags = [\"short\", \"long\"] },\n]\n",
        )
        .unwrap();
        assert_eq!(t.cases[1].name, "t_T-long");
        assert_eq!(
            t.cases[1]
                .loaded
                .case
                .waves
                .as_ref()
                .unwrap()
                .regular_period(),
            Some(10.0)
        );
        let e = sweep_study(
            "[[sweep]]\nname = \"t\"\nparameters = [\n\
             { key = \"waves.period\", values = [8.0, 10.0], tags = [\"short\"] },\n]\n",
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("1 tags for 2 values") && e.contains("line 6"),
            "{e}"
        );
    }

    #[test]
    fn bad_sweeps_are_refused_with_line_key_and_value() {
        let param = |p: &str| {
            sweep_study(&format!(
                "[[sweep]]\nname = \"m\"\nparameters = [\n  {p},\n]\n"
            ))
            .unwrap_err()
            .to_string()
        };
        let e = param("{ key = \"riser.elements\", start = 10, stop = 5, step = 1 }");
        assert!(
            e.contains("line 6") && e.contains("riser.elements") && e.contains("empty"),
            "{e}"
        );
        let e = param("{ key = \"riser.elements\", start = 10, stop = 20, step = 0 }");
        assert!(e.contains("step = 0") && e.contains("> 0"), "{e}");
        let e = param("{ key = \"riser.elements\", values = [] }");
        assert!(e.contains("values = []"), "{e}");
        let e = param("{ key = \"riser.elements\", values = [10], step = 2 }");
        assert!(e.contains("either values"), "{e}");
        let e = param("{ key = \"riser.elemnts\", values = [10] }");
        assert!(
            e.contains("case m_elemnts-10") && e.contains("elemnts"),
            "{e}"
        );
        let e = param("{ key = \"riser.elements\", values = [-3] }");
        assert!(e.contains("riser.elements") && e.contains("-3"), "{e}");
        let e = sweep_study(
            "[[sweep]]\nname = \"z\"\ncombine = \"zip\"\nparameters = [\n\
             { key = \"riser.elements\", values = [20, 30] },\n\
             { key = \"waves.height\", values = [1.0] },\n]\n",
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("zip") && e.contains("waves.height has 1 values"),
            "{e}"
        );
        // Two sweeps making the same case.
        let twice =
            "[[sweep]]\nname = \"m\"\nparameters = [{ key = \"riser.elements\", values = [20] }]\n";
        let e = sweep_study(&format!("{twice}{twice}"))
            .unwrap_err()
            .to_string();
        assert!(e.contains("m_elements-20") && e.contains("twice"), "{e}");
        // Too many cases without --force; a range that would fill the memory, even with.
        let many = "[[sweep]]\nname = \"m\"\nparameters = [\n\
                    { key = \"waves.height\", start = 0.001, stop = 2.0, step = 0.001 }]\n";
        let e = sweep_study(many).unwrap_err().to_string();
        assert!(e.contains("at most 1000") && e.contains("--force"), "{e}");
        let huge = "[[sweep]]\nname = \"m\"\nparameters = [\n\
                    { key = \"waves.height\", start = 0.0, stop = 1.0, step = 1e-9 }]\n";
        let text = format!("name = \"s\"\n{huge}");
        let e = load_study_str(&text, "s.toml", None, CaseLimit::Unlimited)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("1000000000 values") && e.contains("at most 1000000"),
            "{e}"
        );
    }
}
