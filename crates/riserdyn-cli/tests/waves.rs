//! Irregular seas through the real binary: bad input refused with key, value and line;
//! an unusual gamma runs only when forced; a seed gives the same bytes every time; a
//! top pin above the water runs.

mod common;

use common::{riserdyn, stderr};
use std::path::Path;

/// The embedded default case with its `[waves]` section replaced by `waves` (TOML
/// lines) and a short duration, written to `dir/case.toml`.
fn case_with_waves(dir: &Path, waves: &str) -> String {
    let o = riserdyn(dir, &["init", "case.toml", "--force"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(dir.join("case.toml")).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let start = lines
        .iter()
        .position(|l| *l == "[waves]")
        .expect("a [waves] section");
    let end = (start + 1..lines.len())
        .find(|&i| lines[i].starts_with('['))
        .unwrap_or(lines.len());
    let edited = format!(
        "{}\n[waves]\n{waves}\n{}\n",
        lines[..start].join("\n"),
        lines[end..].join("\n")
    )
    .replace("duration = 400.0", "duration = 4.0");
    std::fs::write(dir.join("case.toml"), &edited).unwrap();
    edited
}

/// 1-based line of the first line of `text` that starts with `needle`.
fn line_of(text: &str, needle: &str) -> usize {
    text.lines()
        .position(|l| l.starts_with(needle))
        .map(|i| i + 1)
        .unwrap_or_else(|| panic!("no line starts with {needle:?}"))
}

const JONSWAP: &str = "kind = \"jonswap\"\nsignificant_height = 6.0\npeak_period = 10.0\n";

#[test]
fn bad_irregular_seas_are_refused_with_key_value_and_line() {
    let dir = tempfile::tempdir().unwrap();
    for (waves, needle, parts) in [
        (
            "kind = \"jonswap\"\nsignificant_height = 0.0\npeak_period = 10.0\n",
            "significant_height",
            &["waves.significant_height = 0", "(0, 30] (m)"][..],
        ),
        (
            "kind = \"pierson-moskowitz\"\nsignificant_height = 4.0\npeak_period = -8.0\n",
            "peak_period",
            &["waves.peak_period = -8", "(0, 50] (s)"],
        ),
        (
            &format!("{JONSWAP}seed = 1.5\n"),
            "seed",
            &["waves.seed", "a non-negative integer"],
        ),
        (
            "kind = \"spectrum\"\nspectrum_table = [[0.1, 1.0], [0.05, 2.0], [0.2, 0.0]]\n",
            "spectrum_table",
            &[
                "waves.spectrum_table[1] = [0.05, 2]",
                "above the previous point's 0.1 Hz",
            ],
        ),
        (
            "kind = \"spectrum\"\nspectrum_table = [[0.05, 1.0], [0.1, 2.0], [0.1, 0.0]]\n",
            "spectrum_table",
            &["waves.spectrum_table[2] = [0.1, 0]", "each once"],
        ),
        (
            "kind = \"components\"\ncomponent_table = [[1.0, 10.0, 0.0], [-0.5, 8.0, 0.0]]\n",
            "component_table",
            &["waves.component_table[1].amplitude = -0.5", "[0, 25] (m)"],
        ),
        (
            &format!("{JONSWAP}frequency_range = [0.3, 0.1]\n"),
            "frequency_range",
            &["waves.frequency_range = [0.3, 0.1]", "0 < f_lo < f_hi"],
        ),
        (
            &format!("{JONSWAP}height = 6.0\n"),
            "height",
            &["waves.height = 6", "applies only to kind = \"regular\""],
        ),
        (
            "height = 6.0\nperiod = 10.0\nstretching = \"extrapolated\"\n",
            "stretching",
            &[
                "waves.stretching",
                "extrapolated",
                "one of \"wheeler\", \"vertical\", \"none\"",
            ],
        ),
    ] {
        let text = case_with_waves(dir.path(), waves);
        let o = riserdyn(dir.path(), &["run", "case.toml", "--out", "r", "--quiet"]);
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{waves}: {e}");
        let line = format!("line {}", line_of(&text, needle));
        for p in parts.iter().chain([&line.as_str()]) {
            assert!(e.contains(p), "{waves}: stderr lacks {p:?}: {e}");
        }
        assert!(!dir.path().join("r").exists(), "{waves} wrote results");
    }
}

#[test]
fn an_unusual_gamma_runs_only_when_forced() {
    let dir = tempfile::tempdir().unwrap();
    let text = case_with_waves(dir.path(), &format!("{JONSWAP}gamma = 9.0\n"));
    let o = riserdyn(dir.path(), &["run", "case.toml", "--out", "r", "--quiet"]);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    for p in [
        "waves.gamma = 9",
        "[1, 7]",
        &format!("line {}", line_of(&text, "gamma")),
        "--force",
    ] {
        assert!(e.contains(p), "stderr lacks {p:?}: {e}");
    }
    let o = riserdyn(
        dir.path(),
        &["run", "case.toml", "--out", "r", "--quiet", "--force"],
    );
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn a_seed_gives_the_same_sea_and_its_elevation_is_written() {
    let dir = tempfile::tempdir().unwrap();
    case_with_waves(dir.path(), &format!("{JONSWAP}seed = 7\nramp = 20.0\n"));
    let mut runs = Vec::new();
    for (out, seed) in [("a", "7"), ("b", "7"), ("c", "8")] {
        let set = format!("waves.seed={seed}");
        let o = riserdyn(
            dir.path(),
            &["run", "case.toml", "--out", out, "--quiet", "--set", &set],
        );
        assert!(o.status.success(), "{}", stderr(&o));
        runs.push(std::fs::read_to_string(dir.path().join(out).join("timeseries.csv")).unwrap());
    }
    assert_eq!(runs[0], runs[1]);
    assert_ne!(runs[0], runs[2]);
    let header: Vec<&str> = runs[0].lines().next().unwrap().split(',').collect();
    let column = header.iter().position(|c| *c == "wave_elevation").unwrap();
    let elevation: Vec<f64> = runs[0]
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(column).unwrap().parse().unwrap())
        .collect();
    // Built up over 20 s: zero at t = 0, then moving.
    assert_eq!(elevation[0], 0.0);
    assert!(elevation.iter().any(|&e| e.abs() > 1e-3));
    let summary: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.path().join("a").join("summary.json")).unwrap(),
    )
    .unwrap();
    let waves = &summary["case"]["waves"];
    assert_eq!(waves["kind"], "jonswap");
    assert_eq!(waves["components"], 200);
    assert_eq!(waves["seed"], 7);
    // What the sea became: 200 components over [0.5, 3] / Tp carrying 99 % of the
    // energy (4 sqrt(m0) of DNV's JONSWAP is 1 % below Hs at this gamma).
    let sea = &summary["irregular_sea"];
    assert_eq!(sea["components"], 200);
    let hs = sea["significant_height_of_components_m"].as_f64().unwrap();
    assert!((hs / 6.0 - 1.0).abs() < 0.02, "{hs}");
    assert!(sea["lowest_frequency_hz"].as_f64().unwrap() > 0.05);
    assert!(sea["highest_frequency_hz"].as_f64().unwrap() < 0.3);
    // The default gamma of DNV-RP-C205 for Tp / sqrt(Hs) = 4.08.
    let gamma = waves["gamma"].as_f64().unwrap();
    assert!((gamma - (5.75 - 1.15 * 10.0 / 6.0_f64.sqrt()).exp()).abs() < 1e-12);
}

#[test]
fn a_top_pin_above_the_water_runs_in_a_stretched_wave() {
    let dir = tempfile::tempdir().unwrap();
    let text = case_with_waves(
        dir.path(),
        "height = 6.0\nperiod = 10.0\nramp = 10.0\nstretching = \"wheeler\"\n",
    )
    .replace("top = [1200.0, -5.0]", "top = [1200.0, 5.0]");
    std::fs::write(dir.path().join("case.toml"), text).unwrap();
    let o = riserdyn(dir.path(), &["run", "case.toml", "--out", "r", "--quiet"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let csv = std::fs::read_to_string(dir.path().join("r/timeseries.csv")).unwrap();
    let last: Vec<f64> = csv
        .lines()
        .last()
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    assert!(
        last.iter().all(|v| v.is_finite()) && last[1] > 4e5,
        "{last:?}"
    );
}
