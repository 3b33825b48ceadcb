//! Runs one of the paper's cases for a given simulated time and prints solver statistics
//! and the top tension range: `cargo run --release -p riserdyn --example paper_case -- T5 40`.
#[path = "../tests/common/mod.rs"]
mod common;

use riserdyn::model::*;
use riserdyn::output::MemoryRecorder;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let name = args.get(1).map_or("T7", String::as_str);
    let duration: f64 = args
        .get(2)
        .map_or(400.0, |d| d.parse().expect("duration in s"));
    let mut case = common::paper_case();
    case.simulation.duration = duration;
    let digit = name.trim_start_matches("TB").trim_start_matches('T');
    case.contents = match digit {
        "1" => common::slug(2.44),
        "2" => common::slug(5.12),
        "3" => common::slug(7.80),
        "4" => common::slug(10.5),
        "5" => common::slug_inclination(),
        "6" => common::steady(700.0),
        _ => Contents::None,
    };
    if name.starts_with("TB") {
        case.seabed = Some(common::paper_seabed());
    }
    let sim = riserdyn::Simulation::new(&case).unwrap();
    let mut rec = MemoryRecorder::default();
    let start = std::time::Instant::now();
    let report = sim.run(&mut rec).unwrap();
    let top = rec.top_tension();
    let (lo, hi) = top
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), &v| (a.min(v), b.max(v)));
    println!(
        "{name}: {:?}; wall {:.3} s; top tension {lo:.0} .. {hi:.0} N",
        report.statistics,
        start.elapsed().as_secs_f64()
    );
}
