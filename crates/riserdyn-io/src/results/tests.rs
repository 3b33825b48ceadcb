//! Round trips of the results directory: write synthetic samples, read them back.

use std::path::Path;

use netcdf3::{FileReader, Version};
use riserdyn::output::{Recorder, Sample};
use riserdyn::Vec2;
use serde_json::json;

use super::*;

const ELEMENTS: usize = 3;
const NODES: usize = ELEMENTS + 1;
const FINAL_NAMES: [&str; 3] = ["timeseries.csv", "fields.nc", "summary.json"];

/// The arrays behind one synthetic sample, with awkward values (thirds, tiny, huge,
/// negative zero) so that any loss of precision shows.
struct Owned {
    time: f64,
    positions: Vec<Vec2>,
    velocities: Vec<Vec2>,
    tension_effective: Vec<f64>,
    tension_wall: Vec<f64>,
    bending_moment: Vec<f64>,
    internal_pressure: Vec<f64>,
    contents_density: Vec<f64>,
    contents_velocity: Vec<f64>,
    bottom_reaction: Vec2,
    top_reaction: Vec2,
    wave_elevation: f64,
}

impl Owned {
    fn new(k: usize) -> Self {
        let kf = k as f64;
        let n = |i: usize, scale: f64| -> Vec<f64> {
            (0..i)
                .map(|j| scale * (1.0 + kf) / (3.0 + j as f64) + 1e-7 * j as f64)
                .collect()
        };
        Self {
            time: 0.1 * kf,
            positions: (0..NODES)
                .map(|j| {
                    Vec2::new(
                        0.01 * kf / 7.0 + 1e-12 * j as f64,
                        -1000.0 / 3.0 + 250.0 * j as f64,
                    )
                })
                .collect(),
            velocities: (0..NODES).map(|j| Vec2::new(j as f64, -kf)).collect(),
            tension_effective: n(ELEMENTS, 1.234e6),
            tension_wall: n(ELEMENTS, -2.0e5),
            bending_moment: {
                let mut m = n(NODES, 3.3e4);
                m[0] = 0.0;
                m[NODES - 1] = -0.0;
                m
            },
            internal_pressure: n(ELEMENTS, 1.0e7),
            contents_density: n(ELEMENTS, 850.0),
            contents_velocity: n(ELEMENTS, -std::f64::consts::PI),
            bottom_reaction: Vec2::new(1e-300 * kf, 5.0e5 + kf / 3.0),
            top_reaction: Vec2::new(-1.5e-9 * kf, -2.0e6 / 3.0),
            wave_elevation: -2.5 + kf * 1e-7,
        }
    }

    fn sample(&self) -> Sample<'_> {
        Sample {
            time: self.time,
            positions: &self.positions,
            velocities: &self.velocities,
            tension_effective: &self.tension_effective,
            tension_wall: &self.tension_wall,
            bending_moment: &self.bending_moment,
            internal_pressure: &self.internal_pressure,
            contents_density: &self.contents_density,
            contents_velocity: &self.contents_velocity,
            bottom_reaction: self.bottom_reaction,
            top_reaction: self.top_reaction,
            wave_elevation: self.wave_elevation,
        }
    }

    fn csv_row(&self) -> [f64; 10] {
        [
            self.time,
            self.tension_effective[ELEMENTS - 1],
            self.tension_effective[0],
            self.tension_wall[ELEMENTS - 1],
            self.tension_wall[0],
            self.top_reaction.x,
            self.top_reaction.y,
            self.bottom_reaction.x,
            self.bottom_reaction.y,
            self.wave_elevation,
        ]
    }
}

fn layout(planned: usize) -> ResultsLayout {
    ResultsLayout {
        case_name: "unit test riser".into(),
        arc_length_node: vec![0.0, 100.0 / 3.0, 200.0 / 3.0, 100.0],
        planned_records: planned,
        contents: true,
        fatigue: false,
    }
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

fn assert_no_final_files(dir: &Path) {
    for name in FINAL_NAMES {
        assert!(!dir.join(name).exists(), "{name} exists before finish");
    }
}

fn write_run(dir: &Path, planned: usize, records: usize) -> Vec<Owned> {
    let samples: Vec<Owned> = (0..records).map(Owned::new).collect();
    let fresh = !dir.join("summary.json").exists();
    let mut w = ResultsWriter::create(dir, &layout(planned)).unwrap();
    for (k, s) in samples.iter().enumerate() {
        w.record(&s.sample()).unwrap();
        assert_eq!(w.records(), k + 1);
    }
    if fresh {
        assert_no_final_files(dir);
    }
    w.finish(&json!({"status": "ok", "steps": 42})).unwrap();
    samples
}

/// Checks `fields.nc` in `dir` against `samples` value by value, bit for bit.
fn check_netcdf(dir: &Path, samples: &[Owned], planned: usize) {
    let mut r = FileReader::open(dir.join("fields.nc")).unwrap();
    assert_eq!(r.version(), Version::Offset64Bit);
    let ds = r.data_set();
    let time = ds.get_dim("time").unwrap();
    assert!(time.is_unlimited());
    assert_eq!(time.size(), samples.len());
    assert_eq!(ds.dim_size("node"), Some(NODES));
    assert_eq!(ds.dim_size("element"), Some(ELEMENTS));
    assert_eq!(ds.num_dims(), 3);

    let g = |name: &str| ds.get_global_attr_as_string(name).unwrap();
    assert_eq!(g("title"), "riserdyn results: unit test riser");
    assert_eq!(g("case_name"), "unit test riser");
    assert_eq!(
        g("source"),
        format!("riserdyn {}", env!("CARGO_PKG_VERSION"))
    );
    assert_eq!(g("Conventions"), "CF-1.8");
    assert_eq!(
        ds.get_global_attr_i32("planned_records"),
        Some(&[planned as i32][..])
    );

    let expected_units = [
        ("time", "s", vec!["time"]),
        ("arc_length_node", "m", vec!["node"]),
        ("arc_length_element", "m", vec!["element"]),
        ("x", "m", vec!["time", "node"]),
        ("y", "m", vec!["time", "node"]),
        ("tension_effective", "N", vec!["time", "element"]),
        ("tension_wall", "N", vec!["time", "element"]),
        ("bending_moment", "N m", vec!["time", "node"]),
        ("internal_pressure", "Pa", vec!["time", "element"]),
        ("contents_density", "kg/m3", vec!["time", "element"]),
        ("contents_velocity", "m/s", vec!["time", "element"]),
    ];
    assert_eq!(ds.num_vars(), expected_units.len());
    for (name, units, dims) in &expected_units {
        let var = ds.get_var(name).unwrap();
        assert_eq!(var.data_type(), netcdf3::DataType::F64, "{name}");
        assert_eq!(&var.dim_names(), dims, "{name}");
        assert_eq!(
            var.get_attr_as_string("units").as_deref(),
            Some(*units),
            "{name}"
        );
        let long_name = var.get_attr_as_string("long_name").unwrap();
        assert!(long_name.len() > 5, "{name}: {long_name}");
    }

    let arc = layout(planned).arc_length_node;
    assert_eq!(
        bits(&r.read_var_f64("arc_length_node").unwrap()),
        bits(&arc)
    );
    let mid: Vec<f64> = arc.windows(2).map(|w| 0.5 * (w[0] + w[1])).collect();
    assert_eq!(
        bits(&r.read_var_f64("arc_length_element").unwrap()),
        bits(&mid)
    );

    type Get = fn(&Owned) -> Vec<f64>;
    let fields: [(&str, Get); 9] = [
        ("time", |s| vec![s.time]),
        ("x", |s| s.positions.iter().map(|p| p.x).collect()),
        ("y", |s| s.positions.iter().map(|p| p.y).collect()),
        ("tension_effective", |s| s.tension_effective.clone()),
        ("tension_wall", |s| s.tension_wall.clone()),
        ("bending_moment", |s| s.bending_moment.clone()),
        ("internal_pressure", |s| s.internal_pressure.clone()),
        ("contents_density", |s| s.contents_density.clone()),
        ("contents_velocity", |s| s.contents_velocity.clone()),
    ];
    for (name, get) in fields {
        let want: Vec<f64> = samples.iter().flat_map(get).collect();
        assert_eq!(bits(&r.read_var_f64(name).unwrap()), bits(&want), "{name}");
    }
}

#[test]
fn an_empty_riser_s_fields_leave_the_contents_out() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("out");
    let layout = ResultsLayout {
        contents: false,
        fatigue: false,
        ..layout(3)
    };
    let samples: Vec<Owned> = (0..3).map(Owned::new).collect();
    let mut w = ResultsWriter::create(&dir, &layout).unwrap();
    for s in &samples {
        w.record(&s.sample()).unwrap();
    }
    w.finish(&json!({"status": "ok"})).unwrap();

    let mut r = FileReader::open(dir.join("fields.nc")).unwrap();
    let mut names = r.data_set().get_var_names();
    names.sort();
    assert_eq!(
        names,
        [
            "arc_length_element",
            "arc_length_node",
            "bending_moment",
            "tension_effective",
            "tension_wall",
            "time",
            "x",
            "y"
        ]
    );
    let want: Vec<f64> = samples
        .iter()
        .flat_map(|s| s.bending_moment.clone())
        .collect();
    assert_eq!(
        bits(&r.read_var_f64("bending_moment").unwrap()),
        bits(&want)
    );
    let want: Vec<f64> = samples.iter().map(|s| s.time).collect();
    assert_eq!(bits(&r.read_var_f64("time").unwrap()), bits(&want));
    // The estimate counts the smaller record.
    let on_disk = std::fs::metadata(dir.join("fields.nc")).unwrap().len();
    let with_contents = ResultsLayout {
        contents: true,
        fatigue: false,
        ..layout.clone()
    };
    let saved = with_contents.estimated_bytes(true) - layout.estimated_bytes(true);
    assert_eq!(saved, 3 * 3 * 8 * ELEMENTS as u64);
    assert!(on_disk <= layout.estimated_bytes(true), "{on_disk}");
}

#[test]
fn results_round_trip_csv_netcdf_summary() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("nested").join("out");
    let samples = write_run(&dir, 5, 5);

    // CSV: exact header, then every number bit for bit.
    let text = std::fs::read_to_string(dir.join("timeseries.csv")).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "time,top_tension_effective,bottom_tension_effective,top_tension_wall,\
         bottom_tension_wall,top_reaction_x,top_reaction_y,bottom_reaction_x,bottom_reaction_y,wave_elevation"
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), samples.len());
    assert_eq!(rows[0][0], 0.0);
    for (row, s) in rows.iter().zip(&samples) {
        assert_eq!(bits(row), bits(&s.csv_row()));
    }
    assert!(text.ends_with('\n'));

    check_netcdf(&dir, &samples, 5);

    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary, json!({"status": "ok", "steps": 42}));

    // Only the three final files are left, and the (released) lock file.
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    names.sort();
    assert_eq!(
        names,
        [
            ".riserdyn.lock",
            "fields.nc",
            "summary.json",
            "timeseries.csv"
        ]
    );
}

#[test]
fn results_early_stop_keeps_exactly_the_records_written() {
    let tmp = tempfile::tempdir().unwrap();
    let samples = write_run(tmp.path(), 1000, 3);
    check_netcdf(tmp.path(), &samples, 1000);
    let text = std::fs::read_to_string(tmp.path().join("timeseries.csv")).unwrap();
    assert_eq!(text.lines().count(), 1 + 3);

    // More records than planned are fine too.
    let tmp = tempfile::tempdir().unwrap();
    let samples = write_run(tmp.path(), 2, 7);
    check_netcdf(tmp.path(), &samples, 2);
}

#[test]
fn results_zero_records_is_a_valid_file() {
    let tmp = tempfile::tempdir().unwrap();
    let samples = write_run(tmp.path(), 10, 0);
    check_netcdf(tmp.path(), &samples, 10);
    let text = std::fs::read_to_string(tmp.path().join("timeseries.csv")).unwrap();
    assert_eq!(text.lines().count(), 1);
}

#[test]
fn results_dropped_writer_leaves_no_final_file() {
    let tmp = tempfile::tempdir().unwrap();
    {
        let mut w = ResultsWriter::create(tmp.path(), &layout(10)).unwrap();
        for k in 0..4 {
            w.record(&Owned::new(k).sample()).unwrap();
        }
        assert_no_final_files(tmp.path());
    }
    assert_no_final_files(tmp.path());
    let staging = tmp.path().join(STAGING_DIR);
    assert!(staging.join("timeseries.csv").exists());
    assert!(staging.join("fields.nc").exists());
}

#[test]
fn results_earlier_run_survives_until_the_new_one_finishes() {
    let tmp = tempfile::tempdir().unwrap();
    let first = write_run(tmp.path(), 3, 3);
    let summary = std::fs::read(tmp.path().join("summary.json")).unwrap();
    // A run that dies (dropped unfinished: a crash, a kill, a failed write) leaves
    // the complete earlier results as they were.
    {
        let mut w = ResultsWriter::create(tmp.path(), &layout(3)).unwrap();
        w.record(&Owned::new(7).sample()).unwrap();
    }
    check_netcdf(tmp.path(), &first, 3);
    assert_eq!(
        std::fs::read(tmp.path().join("summary.json")).unwrap(),
        summary
    );
    let csv = std::fs::read_to_string(tmp.path().join("timeseries.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + first.len());
    // A run that finishes replaces them, and the dead run's staging files go.
    let samples = write_run(tmp.path(), 3, 2);
    check_netcdf(tmp.path(), &samples, 3);
    assert!(!tmp.path().join(STAGING_DIR).exists());
}

#[test]
fn results_second_writer_into_one_directory_is_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let first = ResultsWriter::create(tmp.path(), &layout(3)).unwrap();
    let e = ResultsWriter::create(tmp.path(), &layout(3)).unwrap_err();
    assert_eq!(e.kind(), std::io::ErrorKind::ResourceBusy);
    assert!(e.to_string().contains("pid"), "{e}");
    drop(first);
    write_run(tmp.path(), 3, 1);
}

#[test]
fn results_directory_that_is_a_file_is_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let file = tmp.path().join("out");
    std::fs::write(&file, "not a directory").unwrap();
    let e = ResultsWriter::create(&file, &layout(3)).unwrap_err();
    assert_eq!(e.kind(), std::io::ErrorKind::InvalidInput);
    assert!(e.to_string().contains("is not a directory"), "{e}");
}

#[test]
fn results_bad_samples_are_rejected_without_writing() {
    let tmp = tempfile::tempdir().unwrap();
    let mut w = ResultsWriter::create(tmp.path(), &layout(10)).unwrap();
    let s0 = Owned::new(0);
    let s1 = Owned::new(1);
    w.record(&s0.sample()).unwrap();

    // Wrong number of elements.
    let mut bad = Owned::new(1);
    bad.tension_wall.pop();
    let e = w.record(&bad.sample()).unwrap_err();
    assert!(e.to_string().contains("tension_wall"), "{e}");
    // Time going backwards, or repeated.
    let e = w.record(&s0.sample()).unwrap_err();
    assert!(e.to_string().contains("does not follow"), "{e}");
    assert_eq!(w.records(), 1);

    w.record(&s1.sample()).unwrap();
    w.finish(&json!({})).unwrap();
    check_netcdf(tmp.path(), &[s0, s1], 10);
}

#[test]
fn results_writer_is_send() {
    fn send<T: Send>() {}
    send::<ResultsWriter>();
}

#[test]
fn results_layout_needs_two_nodes() {
    let tmp = tempfile::tempdir().unwrap();
    let mut l = layout(1);
    l.arc_length_node = vec![0.0];
    let e = ResultsWriter::create(tmp.path(), &l).unwrap_err();
    assert_eq!(e.kind(), std::io::ErrorKind::InvalidInput);
    assert!(e.to_string().contains("fields.nc"), "{e}");
}

#[test]
fn results_partial_netcdf_counts_its_records_as_it_goes() {
    // The header's record count follows the records written (every two seconds in
    // a run; here at every record), so a killed run's partial file opens with them.
    let tmp = tempfile::tempdir().unwrap();
    let samples: Vec<Owned> = (0..3).map(Owned::new).collect();
    {
        let mut w = ResultsWriter::create(tmp.path(), &layout(10)).unwrap();
        w.record(&samples[0].sample()).unwrap();
        w.fields.as_mut().unwrap().count_interval = std::time::Duration::ZERO;
        for s in &samples[1..] {
            w.record(&s.sample()).unwrap();
        }
    }
    let staged = tmp.path().join(STAGING_DIR).join("fields.nc");
    let bytes = std::fs::read(&staged).unwrap();
    assert_eq!(&bytes[..4], b"CDF\x02");
    assert_eq!(&bytes[4..8], &[0, 0, 0, 3]);
    let mut r = FileReader::open(&staged).unwrap();
    assert_eq!(r.data_set().num_records(), Some(3));
    let time = r.read_var_f64("time").unwrap();
    assert_eq!(
        bits(&time),
        bits(&[samples[0].time, samples[1].time, samples[2].time])
    );
}

#[test]
fn results_netcdf_bytes_match_netcdf3_record_writer() {
    // The records are appended by hand; netcdf3's own (slow) record writer must give
    // the very same file.
    let tmp = tempfile::tempdir().unwrap();
    let samples = write_run(tmp.path(), 6, 4);
    let ours = std::fs::read(tmp.path().join("fields.nc")).unwrap();

    let l = layout(6);
    let ds = netcdf::define(&l, NODES, samples.len()).unwrap();
    let reference = tmp.path().join("reference.nc");
    let mut w = netcdf3::FileWriter::create_new(&reference).unwrap();
    w.set_def(&ds, Version::Offset64Bit, 0).unwrap();
    let mid: Vec<f64> = l
        .arc_length_node
        .windows(2)
        .map(|w| 0.5 * (w[0] + w[1]))
        .collect();
    w.write_var_f64("arc_length_node", &l.arc_length_node)
        .unwrap();
    w.write_var_f64("arc_length_element", &mid).unwrap();
    for (i, s) in samples.iter().enumerate() {
        let x: Vec<f64> = s.positions.iter().map(|p| p.x).collect();
        let y: Vec<f64> = s.positions.iter().map(|p| p.y).collect();
        w.write_record_f64("time", i, &[s.time]).unwrap();
        w.write_record_f64("x", i, &x).unwrap();
        w.write_record_f64("y", i, &y).unwrap();
        w.write_record_f64("tension_effective", i, &s.tension_effective)
            .unwrap();
        w.write_record_f64("tension_wall", i, &s.tension_wall)
            .unwrap();
        w.write_record_f64("bending_moment", i, &s.bending_moment)
            .unwrap();
        w.write_record_f64("internal_pressure", i, &s.internal_pressure)
            .unwrap();
        w.write_record_f64("contents_density", i, &s.contents_density)
            .unwrap();
        w.write_record_f64("contents_velocity", i, &s.contents_velocity)
            .unwrap();
    }
    w.close().unwrap();
    let theirs = std::fs::read(&reference).unwrap();
    assert_eq!(ours.len(), theirs.len());
    assert!(
        ours == theirs,
        "fields.nc differs from netcdf3's own output"
    );
}

#[test]
fn results_without_fields_write_the_time_series_and_summary_only() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("out");
    let samples: Vec<Owned> = (0..4).map(Owned::new).collect();
    let mut w = ResultsWriter::create_without_fields(&dir, &layout(4)).unwrap();
    for s in &samples {
        w.record(&s.sample()).unwrap();
    }
    w.finish(&json!({"status": "ok"})).unwrap();
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names, [".riserdyn.lock", "summary.json", "timeseries.csv"]);
    let text = std::fs::read_to_string(dir.join("timeseries.csv")).unwrap();
    assert_eq!(text.lines().count(), 1 + samples.len());
}
