//! Natural frequencies of a paper case and the modes its slug load drives:
//! `cargo run --release -p riserdyn --example slug_modes -- 7.80 [seabed]`.
#[path = "../tests/common/mod.rs"]
mod common;

use riserdyn::modes::{natural_modes, slug_participation};
use riserdyn::statics::{solve_statics, StaticsOptions};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let wavelength: f64 = args.get(1).map_or(7.80, |a| a.parse().unwrap());
    let mut case = common::paper_case();
    case.contents = common::slug(wavelength);
    if args.iter().any(|a| a == "seabed") {
        case.seabed = Some(common::paper_seabed());
    }
    let sim = riserdyn::Simulation::new(&case).unwrap();
    let t0 = std::time::Instant::now();
    let s = solve_statics(&case, sim.initial_positions(), StaticsOptions::default()).unwrap();
    let t1 = std::time::Instant::now();
    let modes = natural_modes(&case, &s.positions, 158).unwrap();
    let t2 = std::time::Instant::now();
    println!(
        "statics {:.1} ms ({} iterations), modes {:.1} ms, asymmetry {:.1e}",
        (t1 - t0).as_secs_f64() * 1e3,
        s.iterations,
        (t2 - t1).as_secs_f64() * 1e3,
        modes.asymmetry
    );
    println!(
        "lowest: {:?}",
        &modes.frequencies[..10]
            .iter()
            .map(|f| (f * 1e4).round() / 1e4)
            .collect::<Vec<_>>()
    );
    let p = slug_participation(&case, &s.positions, &modes).unwrap();
    println!(
        "slug {:.3} Hz; modes ranked by modal force:",
        6.0 / wavelength
    );
    for q in p.iter().take(10) {
        println!(
            "  mode {:3} {:.4} Hz  force {:.3e}  axial {:.3e}  tension response {:.3e} N",
            q.mode + 1,
            q.frequency,
            q.modal_force,
            q.axial_participation,
            q.tension_response
        );
    }
}
