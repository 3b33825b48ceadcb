//! `riserdyn study` on a small study: every case gets its results directory, the study
//! directory gets the report, and the results do not depend on the number of threads.

use std::path::Path;
use std::process::Command;

const STUDY: &str = r#"
name = "small"
base = "default"
set = ["simulation.duration=6"]
start_up = 2.0
snapshots = [0.0, 6.0]

[[case]]
name = "T2"
description = "slug flow, L_s = 5.12 m"

[[case]]
name = "T5"
set = ["contents.slug_model=inclination"]

[[case]]
name = "TB7"
set = ["contents.model=none", "seabed.depth=555"]

[[sweep]]
name = "mesh"
set = ["contents.model=none"]
parameters = [{ key = "riser.elements", values = [40, 60] }]
"#;

fn study(dir: &Path, jobs: &str, out: &str) {
    let o = Command::new(env!("CARGO_BIN_EXE_riserdyn"))
        .current_dir(dir)
        .args([
            "study",
            "small.toml",
            "--out",
            out,
            "--jobs",
            jobs,
            "--quiet",
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

#[test]
fn results_are_identical_whatever_the_number_of_threads() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("small.toml"), STUDY).unwrap();
    study(dir.path(), "1", "one");
    study(dir.path(), "2", "two");
    for case in ["T2", "T5", "TB7", "mesh_elements-40", "mesh_elements-60"] {
        for file in ["timeseries.csv", "fields.nc"] {
            let a = std::fs::read(dir.path().join("one").join(case).join(file)).unwrap();
            let b = std::fs::read(dir.path().join("two").join(case).join(file)).unwrap();
            assert!(a.len() > 100, "{case}/{file} is empty");
            assert!(a == b, "{case}/{file} differs between 1 and 2 threads");
        }
    }
    let report = std::fs::read_to_string(dir.path().join("one/study/report.md")).unwrap();
    assert!(report.contains("mesh_elements-60"));
}

/// Runs `riserdyn study bad.toml --out o` on `text` in a fresh directory.
fn study_of(text: &str) -> (tempfile::TempDir, std::process::Output) {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("bad.toml"), text).unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_riserdyn"))
        .current_dir(dir.path())
        .args(["study", "bad.toml", "--out", "o", "--quiet"])
        .output()
        .unwrap();
    (dir, o)
}

#[test]
fn a_bad_study_is_refused_before_anything_runs() {
    let (dir, o) = study_of(&STUDY.replace("contents.model=none", "contents.model=nothing"));
    let e = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(
        e.contains("case TB7") && e.contains("contents.model"),
        "{e}"
    );
    assert!(!dir.path().join("o").exists());
}

#[test]
fn a_bad_sweep_is_refused_with_its_line_key_and_value() {
    let (dir, o) =
        study_of(&STUDY.replace("values = [40, 60]", "start = 40, stop = 60, step = -10"));
    let e = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(
        e.contains("line 23") && e.contains("riser.elements") && e.contains("step = -10"),
        "{e}"
    );
    assert!(!dir.path().join("o").exists());
}

/// Runs the riserdyn binary in `dir` with `args`, which must succeed.
fn riserdyn_ok(dir: &Path, args: &[&str]) {
    let o = Command::new(env!("CARGO_BIN_EXE_riserdyn"))
        .current_dir(dir)
        .args(args)
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
}

#[test]
fn three_shards_merged_give_the_report_of_one_run() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("small.toml"), STUDY).unwrap();
    study(d, "2", "one");
    for i in 1..=3 {
        let (shard, out) = (format!("{i}/3"), format!("s{i}"));
        riserdyn_ok(
            d,
            &[
                "study",
                "small.toml",
                "--shard",
                &shard,
                "--out",
                &out,
                "--quiet",
            ],
        );
        // A shard writes no report.
        assert!(!d.join(&out).join("study").exists());
    }
    riserdyn_ok(d, &["study", "merge", "s1", "s2", "s3", "--out", "merged"]);
    let summary = |p: &str| -> serde_json::Value {
        serde_json::from_str(
            &std::fs::read_to_string(d.join(p).join("study/summary.json")).unwrap(),
        )
        .unwrap()
    };
    let (mut one, mut merged) = (summary("one"), summary("merged"));
    // Timings aside: each case's wall time, and the finding on speed.
    for s in [&mut one, &mut merged] {
        for c in s["cases"].as_array_mut().unwrap() {
            c.as_object_mut().unwrap().remove("wall_time_s");
        }
        s["findings"]
            .as_array_mut()
            .unwrap()
            .retain(|f| !f["why"].as_str().unwrap().contains("of wall time"));
    }
    assert!(one["findings"].as_array().unwrap().len() >= 5);
    for key in ["cases", "findings", "study", "start_up_s"] {
        assert_eq!(one[key], merged[key], "{key}");
    }
    assert_eq!(one["cases"].as_array().unwrap().len(), 5);
    // Each case ran in exactly one shard, with the files of the single run.
    for (k, case) in ["T2", "T5", "TB7", "mesh_elements-40", "mesh_elements-60"]
        .iter()
        .enumerate()
    {
        let shard = format!("s{}", k % 3 + 1);
        let a = std::fs::read(d.join("one").join(case).join("timeseries.csv")).unwrap();
        let b = std::fs::read(d.join(&shard).join(case).join("timeseries.csv")).unwrap();
        assert!(a == b, "{case}");
        for other in (1..=3).map(|i| format!("s{i}")).filter(|s| *s != shard) {
            assert!(!d.join(other).join(case).exists(), "{case} ran twice");
        }
    }
    // A shard missing, or given twice: refused.
    for dirs in [&["s1", "s2"][..], &["s1", "s1", "s2", "s3"]] {
        let o = Command::new(env!("CARGO_BIN_EXE_riserdyn"))
            .current_dir(d)
            .args(["study", "merge"])
            .args(dirs)
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(2), "{dirs:?}");
        let e = String::from_utf8_lossy(&o.stderr);
        assert!(
            e.contains("shard 3/3 is missing") || e.contains("given twice"),
            "{e}"
        );
    }
}

#[test]
fn occurrences_that_do_not_sum_to_one_are_refused_with_the_sweeps_line() {
    let text = "name = \"scatter\"\n\
                [[sweep]]\n\
                name = \"sea\"\n\
                parameters = [{ key = \"waves.height\", values = [2.0, 4.0] }]\n\
                occurrences = [0.5, 0.3]\n";
    let (dir, o) = study_of(text);
    let e = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(e.contains("the occurrences sum to 0.8"), "{e}");
    let (_, o) = study_of(&text.replace("[0.5, 0.3]", "[1.5, -0.5]"));
    let e = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(
        e.contains("line 2") && e.contains("occurrences[0]") && e.contains("1.5"),
        "{e}"
    );
    assert!(!dir.path().join("o").exists());
}
