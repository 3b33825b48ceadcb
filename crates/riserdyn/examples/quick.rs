use riserdyn::model::*;
use riserdyn::output::MemoryRecorder;
#[path = "../tests/common/mod.rs"]
mod common;

fn main() {
    let mut case = common::paper_case();
    let args: Vec<String> = std::env::args().collect();
    if args.iter().any(|a| a == "still") {
        case.waves = None;
    }
    if args.iter().any(|a| a == "seabed") {
        case.seabed = Some(common::paper_seabed());
    }
    if args.iter().any(|a| a == "dp") {
        case.simulation.integrator = Integrator::DormandPrince {
            rtol: 1e-6,
            atol: 1e-6,
            max_step: 0.05,
        };
    }
    let sim = riserdyn::Simulation::new(&case).unwrap();
    let c = sim.catenary();
    println!(
        "catenary H {:.1} top {:.1} bottom {:.1} laid {:.1}",
        c.horizontal_tension(),
        c.top_tension(),
        c.bottom_tension(),
        c.laid_length()
    );
    println!(
        "dt {:?} wmax {}",
        sim.fixed_time_step(),
        sim.system().max_frequency_bound()
    );
    let mut rec = MemoryRecorder::default();
    let t0 = std::time::Instant::now();
    let rep = sim.run(&mut rec);
    let wall = t0.elapsed().as_secs_f64();
    match &rep {
        Ok(r) => println!("{:?}", r),
        Err(e) => println!("FAIL {e} {:?}", e.report),
    }
    println!("wall {wall:.3} s");
    let top = rec.top_tension();
    let bot = rec.bottom_tension();
    for k in [0usize, 1, 10, 100, 1000, 2000, 3000, top.len() - 1] {
        if k < top.len() {
            println!(
                "t {:6.1} top {:10.1} bot {:10.1} R_top {:?} R_bot {:?}",
                rec.time[k], top[k], bot[k], rec.top_reaction[k], rec.bottom_reaction[k]
            );
        }
    }
    let n = top.len();
    let last = &top[n - 500..];
    if args.iter().any(|a| a == "hist") {
        for k in (0..top.len()).step_by(200) {
            println!(
                "{:6.1} {:10.1} {:10.1} {:10.1}",
                rec.time[k],
                top[k],
                bot[k],
                rec.top_reaction[k].norm()
            );
        }
    }
    println!(
        "top last 50 s: min {:.1} max {:.1}",
        last.iter().cloned().fold(f64::INFINITY, f64::min),
        last.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
    );
}
