//! The real `riserdyn` binary on case files in temporary directories.

use std::path::Path;
use std::process::{Command, Output};

fn riserdyn(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_riserdyn"))
        .current_dir(dir)
        .args(args)
        .output()
        .expect("runs")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Writes the default case with `from` replaced by `to` and checks it.
fn check_edited(from: &str, to: &str) -> Output {
    let dir = tempfile::tempdir().unwrap();
    let text = include_str!("../../../cases/default.toml");
    assert!(text.contains(from), "the default case has no {from:?}");
    std::fs::write(dir.path().join("bad.toml"), text.replacen(from, to, 1)).unwrap();
    riserdyn(dir.path(), &["check", "bad.toml"])
}

/// The line of `needle` in the default case file, 1-based.
fn line_of(needle: &str) -> usize {
    let text = include_str!("../../../cases/default.toml");
    text.lines()
        .position(|l| l.starts_with(needle))
        .expect("present")
        + 1
}

fn assert_refused(o: &Output, parts: &[&str]) {
    let e = stderr(o);
    assert_eq!(o.status.code(), Some(2), "exit code; stderr: {e}");
    for p in parts {
        assert!(e.contains(p), "stderr lacks {p:?}: {e}");
    }
}

#[test]
fn init_writes_a_case_that_checks() {
    let dir = tempfile::tempdir().unwrap();
    let o = riserdyn(dir.path(), &["init", "my.toml"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = riserdyn(dir.path(), &["check", "my.toml"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(String::from_utf8_lossy(&o.stdout).contains("valid"));
    // init does not overwrite without --force.
    let o = riserdyn(dir.path(), &["init", "my.toml"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(riserdyn(dir.path(), &["init", "my.toml", "--force"])
        .status
        .success());
}

#[test]
fn unknown_key_is_refused_with_its_line() {
    let o = check_edited("length = 1400.0", "lenght = 1400.0");
    assert_refused(
        &o,
        &[
            "riser.lenght",
            "unknown key",
            &format!("line {}", line_of("length = 1400.0")),
        ],
    );
}

#[test]
fn wrong_type_is_refused() {
    let o = check_edited("elements = 80", "elements = \"eighty\"");
    assert_refused(
        &o,
        &[
            "riser.elements",
            "eighty",
            &format!("line {}", line_of("elements = 80")),
        ],
    );
}

#[test]
fn non_positive_length_is_refused() {
    let o = check_edited("length = 1400.0", "length = -1400.0");
    assert_refused(
        &o,
        &[
            "riser.length",
            "-1400",
            "> 0",
            &format!("line {}", line_of("length = 1400.0")),
        ],
    );
}

#[test]
fn zero_elements_are_refused() {
    let o = check_edited("elements = 80", "elements = 0");
    assert_refused(
        &o,
        &[
            "riser.elements",
            "0",
            &format!("line {}", line_of("elements = 80")),
        ],
    );
}

#[test]
fn bad_implicit_integrator_settings_are_refused_with_key_value_and_line() {
    let integrator = "integrator = \"generalized-alpha\"";
    for (key, value, expected) in [
        ("spectral_radius", "1.5", "[0, 1]"),
        ("spectral_radius", "-0.1", "[0, 1]"),
        ("time_step", "0", "> 0 (s)"),
        ("time_step", "-0.01", "> 0 (s)"),
        ("newton_tolerance", "0", "> 0 (m)"),
        ("newton_iterations", "0", "[1, 1000]"),
    ] {
        let o = check_edited(integrator, &format!("{integrator}\n{key} = {value}"));
        assert_refused(
            &o,
            &[
                &format!("simulation.{key}"),
                value,
                expected,
                &format!("line {}", line_of(integrator) + 1),
            ],
        );
    }
    // A key of the implicit integrator with an explicit one, and the reverse.
    let o = check_edited(integrator, "integrator = \"rk4\"\nspectral_radius = 0.5");
    assert_refused(
        &o,
        &["simulation.spectral_radius", "generalized-alpha", "rk4"],
    );
    let o = check_edited(integrator, &format!("{integrator}\ncourant = 0.5"));
    assert_refused(&o, &["simulation.courant", "generalized-alpha"]);
    // A negative iteration count is not an integer count at all.
    let o = check_edited(integrator, &format!("{integrator}\nnewton_iterations = -3"));
    assert_refused(&o, &["simulation.newton_iterations", "-3"]);
}

#[test]
fn non_positive_diameter_is_refused() {
    let o = check_edited("outer_diameter = 0.396", "outer_diameter = 0.0");
    assert_refused(&o, &["riser.outer_diameter", "0", "(m)"]);
}

#[test]
fn inner_diameter_not_below_outer_is_refused() {
    let o = check_edited("inner_diameter = 0.305", "inner_diameter = 0.396");
    assert_refused(
        &o,
        &[
            "riser.inner_diameter",
            "0.396",
            "below riser.outer_diameter",
        ],
    );
}

#[test]
fn riser_shorter_than_its_pins_distance_is_refused() {
    let o = check_edited("length = 1400.0", "length = 1300.0");
    assert_refused(
        &o,
        &[
            "riser.length",
            "1300",
            "distance between the pins",
            "1320.03",
        ],
    );
}

#[test]
fn nan_is_refused() {
    let o = check_edited("mass_per_length = 165.0", "mass_per_length = nan");
    assert_refused(
        &o,
        &[
            "riser.mass_per_length",
            "NaN",
            &format!("line {}", line_of("mass_per_length = 165.0")),
        ],
    );
}

#[test]
fn bad_override_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let o = riserdyn(dir.path(), &["run", "--set", "waves.hieght=1"]);
    assert_refused(&o, &["waves.hieght", "unknown key"]);
    let o = riserdyn(dir.path(), &["run", "--set", "waves.height"]);
    assert_refused(&o, &["waves.height"]);
    assert!(
        !dir.path().join("results").exists(),
        "nothing is written for a refused case"
    );
}

#[test]
fn run_writes_the_three_results_files() {
    let dir = tempfile::tempdir().unwrap();
    let o = riserdyn(
        dir.path(),
        &[
            "run",
            "--out",
            "r",
            "--set",
            "simulation.duration=3",
            "--quiet",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let r = dir.path().join("r");
    let csv = std::fs::read_to_string(r.join("timeseries.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "time,top_tension_effective,bottom_tension_effective,top_tension_wall,bottom_tension_wall,\
         top_reaction_x,top_reaction_y,bottom_reaction_x,bottom_reaction_y"
    );
    assert!(lines.next().unwrap().starts_with("0,"));
    assert_eq!(csv.lines().count(), 1 + 31);
    assert!(r.join("fields.nc").metadata().unwrap().len() > 1000);
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(r.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["status"], "completed");
    for key in [
        "wall_time_s",
        "steps",
        "rejected_steps",
        "force_evaluations",
        "version",
        "case",
    ] {
        assert!(!summary[key].is_null(), "summary lacks {key}");
    }
    assert_eq!(summary["case"]["simulation"]["duration"], 3.0);
    // No partial file is left behind.
    for entry in std::fs::read_dir(&r).unwrap() {
        let name = entry.unwrap().file_name().into_string().unwrap();
        assert!(!name.ends_with(".partial"), "{name}");
    }
}

#[test]
fn a_diverging_run_stops_with_time_and_node_and_keeps_its_results() {
    let dir = tempfile::tempdir().unwrap();
    let o = riserdyn(
        dir.path(),
        &[
            "run",
            "--out",
            "r",
            "--quiet",
            "--set",
            "simulation.duration=20",
            "--set",
            "simulation.integrator=rk4",
            "--set",
            "simulation.time_step=0.03",
        ],
    );
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(e.contains("diverged at t = ") && e.contains("node"), "{e}");
    let r = dir.path().join("r");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(r.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["status"], "failed");
    assert!(summary["error"].as_str().unwrap().contains("diverged"));
    let rows = std::fs::read_to_string(r.join("timeseries.csv"))
        .unwrap()
        .lines()
        .count()
        - 1;
    assert_eq!(rows as u64, summary["outputs"].as_u64().unwrap());
    assert!(rows >= 1);
}

#[test]
fn modes_prints_frequencies_and_writes_the_shapes() {
    let dir = tempfile::tempdir().unwrap();
    let o = riserdyn(dir.path(), &["modes", "--count", "5", "--out", "m"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(
        text.contains("frequency (Hz)") && text.contains("slug load at 1.172 Hz"),
        "{text}"
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("m/modes.json")).unwrap())
            .unwrap();
    let f: Vec<f64> = json["frequencies_hz"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(f.len(), 5);
    assert!(f.windows(2).all(|w| w[0] <= w[1]) && f[0] > 0.0);
    assert_eq!(json["shapes_m"].as_array().unwrap().len(), 5);
    assert_eq!(json["shapes_m"][0].as_array().unwrap().len(), 81);
    let csv = std::fs::read_to_string(dir.path().join("m/modes.csv")).unwrap();
    assert_eq!(csv.lines().count(), 6);
    for figure in ["m/modes.png", "m/modes.svg"] {
        assert!(
            dir.path().join(figure).metadata().unwrap().len() > 10_000,
            "{figure}"
        );
    }
}
