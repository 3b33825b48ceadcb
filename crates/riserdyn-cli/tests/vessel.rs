//! A vessel through the real binary: RAO rows and motion files checked with key, value
//! and line (file and row for the CSV), and a run driven by each.

mod common;

use common::{riserdyn, stderr};
use std::path::Path;

/// The embedded default case (4 s) with `vessel` (TOML lines of `[ends.vessel]`), in
/// `dir/case.toml`.
fn case_with_vessel(dir: &Path, vessel: &str) -> String {
    let o = riserdyn(dir, &["init", "case.toml", "--force"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(dir.join("case.toml"))
        .unwrap()
        .replace("duration = 400.0", "duration = 4.0")
        .replace(
            "\n[sea]\n",
            &format!("\n[ends.vessel]\n{vessel}\n\n[sea]\n"),
        );
    std::fs::write(dir.join("case.toml"), &text).unwrap();
    text
}

fn run(dir: &Path) -> (Option<i32>, String) {
    let o = riserdyn(dir, &["run", "case.toml", "--out", "r", "--quiet"]);
    (o.status.code(), stderr(&o))
}

const RAOS: &str =
    "raos = [[4.0, 0.1, 90.0, 0.05, 0.0, 0.1, 90.0], [25.0, 1.0, 90.0, 1.0, 0.0, 0.2, 90.0]]";

#[test]
fn rao_rows_and_motion_files_are_checked() {
    let dir = tempfile::tempdir().unwrap();
    let text = case_with_vessel(
        dir.path(),
        "reference = [1190.0, 0.0]\nraos = [[10.0, 0.5, 0.0, 0.5, 0.0, 0.0, 0.0], [8.0, 0.5, 0.0, 0.5, 0.0, 0.0, 0.0]]",
    );
    let (code, e) = run(dir.path());
    assert_eq!(code, Some(2), "{e}");
    let line = text.lines().position(|l| l.starts_with("raos")).unwrap() + 1;
    for p in [
        "ends.vessel.raos[1].period = 8",
        "above the previous row's 10 s",
        &format!("line {line}"),
    ] {
        assert!(e.contains(p), "stderr lacks {p:?}: {e}");
    }

    for (csv, parts) in [
        (
            "time,x,y\n0,0,0\n1,0.1,0\n1,0.2,0\n10,0,0\n",
            &[
                "motion.csv, row 4: time = 1",
                "after the previous row's 1 s",
            ][..],
        ),
        (
            "time,x,y,pitch\n0,0,0,0\n0.5,NaN,0,0\n10,0,0,0\n",
            &["motion.csv, row 3: x = NaN", "finite"],
        ),
        (
            "time,x,pitch\n0,0,0\n",
            &["motion.csv, row 1", "expected columns time, x, y"],
        ),
        (
            "time,x,y\n0,0,0\n2,0,0\n",
            &["motion_file covers t = 0 to 2 s", "runs from 0 to 4 s"],
        ),
    ] {
        std::fs::write(dir.path().join("motion.csv"), csv).unwrap();
        case_with_vessel(
            dir.path(),
            "reference = [1190.0, 0.0]\nmotion_file = \"motion.csv\"",
        );
        let (code, e) = run(dir.path());
        assert_eq!(code, Some(2), "{csv}: {e}");
        for p in parts {
            assert!(e.contains(p), "{csv}: stderr lacks {p:?}: {e}");
        }
    }

    case_with_vessel(
        dir.path(),
        &format!("reference = [1190.0, 0.0]\n{RAOS}\nmotion_file = \"m.csv\""),
    );
    let (code, e) = run(dir.path());
    assert_eq!(code, Some(2), "{e}");
    assert!(e.contains("both given"), "{e}");
}

#[test]
fn a_vessel_drives_the_top_pin_in_a_run() {
    let dir = tempfile::tempdir().unwrap();
    case_with_vessel(
        dir.path(),
        &format!("reference = [1190.0, 0.0]\noffset = 3.0\n{RAOS}"),
    );
    let (code, e) = run(dir.path());
    assert_eq!(code, Some(0), "{e}");
    let summary: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.path().join("r").join("summary.json")).unwrap(),
    )
    .unwrap();
    let v = &summary["case"]["ends"]["vessel"];
    assert_eq!(v["carries"], "top");
    assert_eq!(v["offset"], 3.0);
    assert_eq!(v["raos"].as_array().unwrap().len(), 2);

    // A motion history, the file beside the case.
    let rows: String = (0..=40)
        .map(|i| {
            format!(
                "{},{},{},{}\n",
                0.1 * i as f64,
                0.01 * i as f64,
                -0.02 * i as f64,
                0.0
            )
        })
        .collect();
    std::fs::write(
        dir.path().join("motion.csv"),
        format!("time,x,y,pitch\n{rows}"),
    )
    .unwrap();
    case_with_vessel(
        dir.path(),
        "reference = [1190.0, 0.0]\nmotion_file = \"motion.csv\"",
    );
    let (code, e) = run(dir.path());
    assert_eq!(code, Some(0), "{e}");
}
