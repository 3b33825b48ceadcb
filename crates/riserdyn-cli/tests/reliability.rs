//! Reliability of the real `riserdyn` binary: what cannot run is refused before it
//! starts, what is odd is warned of, and no run loses or mixes results (concurrent
//! runs, SIGINT, SIGTERM, kill -9, a failing re-run).

mod common;

use std::path::Path;
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

use common::{riserdyn, stderr};

/// `riserdyn run --out r --quiet` with `--set` for each of `sets`.
fn run_with(dir: &Path, sets: &[&str]) -> Output {
    let mut args = vec!["run", "--out", "r", "--quiet"];
    for s in sets {
        args.extend(["--set", s]);
    }
    riserdyn(dir, &args)
}

fn summary(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap()
}

/// A run long enough to be caught in the act (RK4 on 320 elements simulates about 50 s
/// per second of wall time; 2000 s), writing little (one sample a second).
const LONG_RUN: [&str; 4] = [
    "simulation.integrator=rk4",
    "riser.elements=320",
    "simulation.duration=2000",
    "simulation.output_interval=1",
];

fn spawn_long_run(dir: &Path) -> Child {
    let mut args = vec!["run", "--out", "r", "--quiet"];
    for s in LONG_RUN {
        args.extend(["--set", s]);
    }
    Command::new(env!("CARGO_BIN_EXE_riserdyn"))
        .current_dir(dir)
        .args(&args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("starts")
}

/// Waits until `path` exists (at most 60 s).
fn wait_for(path: &Path) {
    let start = Instant::now();
    while !path.exists() {
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "{path:?} never appeared"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
}

#[cfg(unix)]
fn signal(child: &Child, name: &str) {
    let status = Command::new("kill")
        .args([&format!("-{name}"), &child.id().to_string()])
        .status()
        .expect("kill runs");
    assert!(status.success());
}

/// Rows of a CSV file after its header.
fn rows(path: &Path) -> usize {
    std::fs::read_to_string(path).unwrap().lines().count() - 1
}

/// Record count and times of a NetCDF file, read with `netcdf3`.
fn netcdf_times(path: &Path) -> Vec<f64> {
    let mut r = netcdf3::FileReader::open(path).unwrap();
    r.read_var_f64("time").unwrap()
}

/// A run stopped by `name` (INT or TERM) finishes complete files holding what it
/// computed, with status "interrupted", and exits with 128 + the signal's number.
#[cfg(unix)]
fn interrupted_by(name: &str, code: i32) {
    let dir = tempfile::tempdir().unwrap();
    let child = spawn_long_run(dir.path());
    let r = dir.path().join("r");
    wait_for(&r.join(".partial").join("timeseries.csv"));
    std::thread::sleep(Duration::from_millis(500));
    signal(&child, name);
    let o = child.wait_with_output().unwrap();
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(code), "{e}");
    assert!(e.contains("interrupted"), "{e}");
    let s = summary(&r);
    assert_eq!(s["status"], "interrupted");
    let outputs = s["outputs"].as_u64().unwrap() as usize;
    let end = s["end_time_s"].as_f64().unwrap();
    assert!(outputs >= 2 && end > 0.0 && end < 2000.0, "{s}");
    assert_eq!(rows(&r.join("timeseries.csv")), outputs);
    let times = netcdf_times(&r.join("fields.nc"));
    assert_eq!(times.len(), outputs);
    assert_eq!(*times.last().unwrap(), end);
    assert!(!r.join(".partial").exists());
}

#[cfg(unix)]
#[test]
fn sigint_finishes_the_files_with_status_interrupted() {
    interrupted_by("INT", 130);
}

#[cfg(unix)]
#[test]
fn sigterm_finishes_the_files_with_status_interrupted() {
    interrupted_by("TERM", 143);
}

#[cfg(unix)]
#[test]
fn a_second_run_into_a_busy_directory_is_refused_and_the_first_finishes_intact() {
    let dir = tempfile::tempdir().unwrap();
    let first = spawn_long_run(dir.path());
    let r = dir.path().join("r");
    wait_for(&r.join(".partial").join("timeseries.csv"));
    let o = run_with(dir.path(), &["simulation.duration=1"]);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(
        e.contains("being written by another riserdyn process")
            && e.contains(&format!("pid {}", first.id())),
        "{e}"
    );
    signal(&first, "INT");
    let o = first.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(130), "{}", stderr(&o));
    // The first run's files, whole and consistent: no line of the second in them.
    let s = summary(&r);
    assert_eq!(s["case"]["riser"]["elements"], 320);
    let outputs = s["outputs"].as_u64().unwrap() as usize;
    assert_eq!(rows(&r.join("timeseries.csv")), outputs);
    assert_eq!(netcdf_times(&r.join("fields.nc")).len(), outputs);
}

#[cfg(unix)]
#[test]
fn kill_9_keeps_the_earlier_results_and_leaves_a_partial_netcdf_that_opens() {
    let dir = tempfile::tempdir().unwrap();
    let r = dir.path().join("r");
    // Complete earlier results.
    let o = run_with(dir.path(), &["simulation.duration=5"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let earlier: Vec<Vec<u8>> = ["summary.json", "timeseries.csv", "fields.nc"]
        .iter()
        .map(|f| std::fs::read(r.join(f)).unwrap())
        .collect();
    // A re-run killed outright after the header's record count has been updated
    // (every 2 s of writing).
    let mut child = spawn_long_run(dir.path());
    let partial = r.join(".partial").join("fields.nc");
    wait_for(&partial);
    std::thread::sleep(Duration::from_millis(3500));
    child.kill().unwrap();
    child.wait().unwrap();
    for (f, bytes) in ["summary.json", "timeseries.csv", "fields.nc"]
        .iter()
        .zip(&earlier)
    {
        assert_eq!(&std::fs::read(r.join(f)).unwrap(), bytes, "{f} changed");
    }
    // The partial file opens, with the records of all but the last seconds: one a
    // simulated second, about 50 simulated seconds per wall second.
    let times = netcdf_times(&partial);
    assert!(times.len() >= 10, "{} records", times.len());
    for (k, t) in times.iter().enumerate() {
        assert_eq!(*t, k as f64);
    }
    // The next run clears the dead run's staging directory.
    let o = run_with(dir.path(), &["simulation.duration=2"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(!r.join(".partial").exists());
    assert_eq!(summary(&r)["case"]["simulation"]["duration"], 2.0);
}

#[cfg(unix)]
#[test]
fn an_interrupted_study_says_what_ran_and_writes_no_report() {
    let dir = tempfile::tempdir().unwrap();
    let set = LONG_RUN
        .iter()
        .map(|s| format!("{s:?}"))
        .collect::<Vec<_>>()
        .join(", ");
    let study = format!(
        "name = \"long\"\ntitle = \"two long runs\"\nbase = \"default\"\nset = [{set}]\n\
         modes = 0\n[[case]]\nname = \"A\"\n[[case]]\nname = \"B\"\n"
    );
    std::fs::write(dir.path().join("long.toml"), study).unwrap();
    let child = Command::new(env!("CARGO_BIN_EXE_riserdyn"))
        .current_dir(dir.path())
        .args(["study", "long.toml", "--out", "s", "--jobs", "1", "--quiet"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("starts");
    let s = dir.path().join("s");
    wait_for(&s.join("A").join(".partial").join("timeseries.csv"));
    std::thread::sleep(Duration::from_millis(300));
    signal(&child, "INT");
    let o = child.wait_with_output().unwrap();
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(130), "{e}");
    assert!(
        e.contains("0 finished, 1 cut short") && e.contains("1 not started"),
        "{e}"
    );
    assert_eq!(summary(&s.join("A"))["status"], "interrupted");
    assert!(!s.join("B").exists() && !s.join("study").exists());
}

/// `riserdyn run` with `sets` is refused (exit 2) before it writes anything, with a
/// message holding every one of `parts`.
fn assert_refused_before_running(sets: &[&str], parts: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let o = run_with(dir.path(), sets);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{sets:?}: {e}");
    for p in parts {
        assert!(e.contains(p), "{sets:?}: stderr lacks {p:?}: {e}");
    }
    assert!(!dir.path().join("r").exists(), "{sets:?} wrote results");
}

#[test]
fn what_cannot_run_is_refused_with_the_estimate() {
    for (sets, parts) in [
        (
            &["simulation.output_interval=1e-9"][..],
            &["output samples", "fields.nc holds at most 2147483647"][..],
        ),
        (
            &["simulation.duration=1e308"],
            &["output samples", "lengthen simulation.output_interval"],
        ),
        (&["simulation.duration=1e9"], &["output samples"]),
        // 1e7 samples of 81 nodes: about 51 GB.
        (
            &["simulation.duration=1e6"],
            &["the results would take about 5"],
        ),
        // Long, but with little output: the work is refused.
        (
            &[
                "simulation.duration=1e6",
                "simulation.output_interval=100",
                "riser.elements=2000",
            ],
            &["element evaluations", "--force"],
        ),
    ] {
        assert_refused_before_running(sets, parts);
    }
}

#[test]
fn values_no_riser_has_are_refused_with_key_value_and_range() {
    for (sets, parts) in [
        (
            &["riser.elements=100001"][..],
            &["riser.elements = 100001", "[2, 100000]"][..],
        ),
        (
            &["contents.gas_density=0"],
            &["contents.gas_density = 0", "[0.1, 1000] (kg/m^3)"],
        ),
        (
            &["seabed.normal_damping=1e308"],
            &["seabed.normal_damping = 1e308", "[0, 1e9] (N s/m^3)"],
        ),
        (
            &["riser.axial_stiffness=1e308"],
            &["riser.axial_stiffness = 1e308", "(0, 1e12] (N)"],
        ),
        (
            &["riser.drag_coefficient=1e308"],
            &["riser.drag_coefficient = 1e308", "[0, 10]"],
        ),
        (
            &["riser.added_mass_coefficient=1e308"],
            &["riser.added_mass_coefficient = 1e308", "[0, 10]"],
        ),
        (
            &["waves.height=1e308"],
            &["waves.height = 1e308", "[0, 50] (m)"],
        ),
        (
            &["waves.height=1000"],
            &["waves.height = 1000", "[0, 50] (m)"],
        ),
        // A wave of 20 m at 0.1 s, thousands of times steeper than breaking.
        (
            &["waves.height=20", "waves.period=0.1"],
            &["waves.height = 20", "breaking height", "Miche"],
        ),
        (
            &["riser.length=1e6"],
            &["riser.length = 1e6", "(0, 20000] (m)"],
        ),
        (
            &["seabed.depth=600"],
            &["seabed.depth = 600", "at most sea.depth = 555"],
        ),
        (
            &["ends.top=[1200, -5, 3]"],
            &["ends.top", "3 numbers, the wrong length"],
        ),
        (
            &["simulation.integrator=rk4", "simulation.time_step=0.03"],
            &[
                "simulation.time_step = 0.03",
                "stability limit of this riser",
            ],
        ),
    ] {
        assert_refused_before_running(sets, parts);
    }
}

#[test]
fn odd_but_possible_input_is_warned_of() {
    let dir = tempfile::tempdir().unwrap();
    for (sets, warning) in [
        // The default case itself: the paper's free-hanging riser dips below 555 m.
        (&[][..], "hangs 28.5 m below the sea floor"),
        // The default case keeps the paper's unstretched kinematics.
        (&["ends.top=[1200, 2]"], "linear theory extrapolated"),
        (&["waves.height=30"], "above the breaking height"),
        (
            &["simulation.time_step=0.5"],
            "steps per period of the shortest forcing",
        ),
    ] {
        let mut args = vec!["check"];
        for s in sets {
            args.extend(["--set", s]);
        }
        let o = riserdyn(dir.path(), &args);
        let e = stderr(&o);
        assert!(o.status.success(), "{sets:?}: {e}");
        assert!(
            e.contains("warning: ") && e.contains(warning),
            "{sets:?}: {e}"
        );
    }
}

#[test]
fn messages_say_what_is_wrong_once() {
    let dir = tempfile::tempdir().unwrap();
    // Pins one above the other.
    let o = riserdyn(dir.path(), &["check", "--set", "ends.top=[0, -5]"]);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert_eq!(
        e.matches("horizontal span, 0 m, is negligible").count(),
        1,
        "{e}"
    );
    // A case file given to `study`.
    let case = dir.path().join("case.toml");
    std::fs::write(&case, include_str!("../../../cases/default.toml")).unwrap();
    let o = riserdyn(dir.path(), &["study", "case.toml"]);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(e.contains("this is a case file, not a study file"), "{e}");
    // `--out` naming a file.
    std::fs::write(dir.path().join("taken"), "a file").unwrap();
    let o = riserdyn(
        dir.path(),
        &["run", "--out", "taken", "--set", "simulation.duration=1"],
    );
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(e.contains("taken exists and is not a directory"), "{e}");
    assert_eq!(
        std::fs::read_to_string(dir.path().join("taken")).unwrap(),
        "a file"
    );
    // Counts of zero.
    for args in [
        &["modes", "--count", "0"][..],
        &["study", "paper", "--jobs", "0"][..],
    ] {
        let o = riserdyn(dir.path(), args);
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {e}");
        assert!(e.contains("0 is not in 1.."), "{args:?}: {e}");
    }
}

#[test]
fn fine_meshes_check_quickly_and_run() {
    // 5000 elements: statics on the band matrix, no dense allocation.
    let dir = tempfile::tempdir().unwrap();
    let o = riserdyn(dir.path(), &["check", "--set", "riser.elements=5000"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(
        text.contains("valid") && text.contains("A run would take about"),
        "{text}"
    );
    // 100,000 elements: statics converges to the residual rounding allows (and the
    // run is held to 41 samples, the fields of 4001 would be 26 GB).
    let o = riserdyn(
        dir.path(),
        &[
            "check",
            "--set",
            "riser.elements=100000",
            "--set",
            "simulation.output_interval=10",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn summary_records_where_the_case_came_from() {
    let dir = tempfile::tempdir().unwrap();
    let o = run_with(dir.path(), &["simulation.duration=1", "waves.height=2"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let s = summary(&dir.path().join("r"));
    assert_eq!(s["case_origin"], "default case");
    assert_eq!(
        s["overrides"],
        serde_json::json!(["simulation.duration=1", "waves.height=2"])
    );
    let columns: Vec<(String, String)> = s["timeseries_columns"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| {
            (
                c["name"].as_str().unwrap().into(),
                c["unit"].as_str().unwrap().into(),
            )
        })
        .collect();
    let header = std::fs::read_to_string(dir.path().join("r").join("timeseries.csv")).unwrap();
    let names: Vec<&str> = header.lines().next().unwrap().split(',').collect();
    assert_eq!(
        columns.iter().map(|c| c.0.as_str()).collect::<Vec<_>>(),
        names
    );
    assert_eq!(columns[0].1, "s");
    let (last, forces) = columns[1..].split_last().unwrap();
    assert!(forces.iter().all(|c| c.1 == "N"));
    assert_eq!(last, &("wave_elevation".to_string(), "m".to_string()));
}
