//! Writes a synthetic results directory, to time the writers and measure their memory.
//!
//! `cargo run --release -p riserdyn-io --example results_bench -- DIR [RECORDS] [ELEMENTS] [STOP]`
//! (defaults: 108000 records = 3 h at 0.1 s, 80 elements; STOP < RECORDS simulates an
//! early stop: only STOP records are written, RECORDS are planned).

use std::path::PathBuf;
use std::time::Instant;

use riserdyn::output::{Recorder, Sample};
use riserdyn::Vec2;
use riserdyn_io::results::{ResultsLayout, ResultsWriter};

fn main() -> Result<(), riserdyn::output::RecordError> {
    let mut args = std::env::args().skip(1);
    let dir = PathBuf::from(
        args.next()
            .ok_or("usage: results_bench DIR [RECORDS] [ELEMENTS] [STOP]")?,
    );
    let planned: usize = args
        .next()
        .map(|a| a.parse())
        .transpose()?
        .unwrap_or(108_000);
    let n: usize = args.next().map(|a| a.parse()).transpose()?.unwrap_or(80);
    let stop: usize = args
        .next()
        .map(|a| a.parse())
        .transpose()?
        .unwrap_or(planned);

    let length = 1000.0;
    let layout = ResultsLayout {
        case_name: "synthetic benchmark".into(),
        arc_length_node: (0..=n).map(|i| length * i as f64 / n as f64).collect(),
        planned_records: planned,
        contents: true,
        fatigue: false,
    };
    let mut positions = vec![Vec2::ZERO; n + 1];
    let velocities = vec![Vec2::ZERO; n + 1];
    let mut te = vec![0.0; n];
    let mut tw = vec![0.0; n];
    let mut bm = vec![0.0; n + 1];
    let mut p = vec![0.0; n];
    let rho = vec![850.0; n];
    let mut u = vec![0.0; n];

    let start = Instant::now();
    let mut w = ResultsWriter::create(&dir, &layout)?;
    for k in 0..stop {
        let t = 0.1 * k as f64;
        for (i, x) in positions.iter_mut().enumerate() {
            let s = i as f64 / n as f64;
            *x = Vec2::new(5.0 * s * (0.3 * t).sin(), length * s);
        }
        for i in 0..n {
            let s = (i as f64 + 0.5) / n as f64;
            te[i] = 1.0e6 * (1.0 + 0.1 * (t + s).sin());
            tw[i] = te[i] + 2.0e5 * s;
            p[i] = 1.0e7 * (1.0 - s);
            u[i] = 3.0 + (0.5 * t).cos();
        }
        for (i, m) in bm.iter_mut().enumerate().take(n).skip(1) {
            *m = 1.0e4 * (i as f64 * 0.1 + t).sin();
        }
        w.record(&Sample {
            time: t,
            positions: &positions,
            velocities: &velocities,
            tension_effective: &te,
            tension_wall: &tw,
            bending_moment: &bm,
            internal_pressure: &p,
            contents_density: &rho,
            contents_velocity: &u,
            bottom_reaction: Vec2::new(-1.0e4, -te[0]),
            top_reaction: Vec2::new(1.0e4, te[n - 1]),
            wave_elevation: 3.0 * (0.6 * t).cos(),
        })?;
    }
    let written = start.elapsed();
    w.finish(&serde_json::json!({"status": if stop < planned { "stopped" } else { "ok" }, "records": stop}))?;
    let total = start.elapsed();
    eprintln!(
        "{stop} records of {n} elements: written in {:.2} s, finished (fsync + rename) in {:.2} s",
        written.as_secs_f64(),
        total.as_secs_f64()
    );
    Ok(())
}
