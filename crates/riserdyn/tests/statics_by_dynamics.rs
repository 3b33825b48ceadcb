//! Still water, started from the elastic catenary: the damped run settles, and its end
//! reactions agree with the catenary (docs/model.md, "Initial shape") within 1 %; with the
//! seabed the settled touchdown lies within one element of the catenary's.

mod common;

use common::{paper_case, paper_seabed};
use riserdyn::output::MemoryRecorder;
use riserdyn::Simulation;

fn settle(case: &riserdyn::model::Case) -> (Simulation, MemoryRecorder) {
    let sim = Simulation::new(case).unwrap();
    let mut rec = MemoryRecorder::default();
    sim.run(&mut rec).unwrap();
    (sim, rec)
}

fn still(duration: f64) -> riserdyn::model::Case {
    let mut case = paper_case();
    case.waves = None;
    case.simulation.duration = duration;
    case.simulation.output_interval = 1.0;
    case
}

#[test]
fn free_hanging_run_settles_to_the_catenary_reactions() {
    let (sim, rec) = settle(&still(400.0));
    let cat = sim.catenary();
    // Transverse modes of the catenary are damped by drag only, which is weak at small
    // amplitude: judge the settled state by the mean over the last 100 s.
    let window = rec.time.len() - 101..rec.time.len();
    let mean_of =
        |f: &dyn Fn(usize) -> f64| window.clone().map(f).sum::<f64>() / window.len() as f64;
    let top = mean_of(&|k| rec.top_reaction[k].norm());
    let bottom = mean_of(&|k| rec.bottom_reaction[k].norm());
    let top_x = mean_of(&|k| rec.top_reaction[k].x);
    let bottom_x = mean_of(&|k| rec.bottom_reaction[k].x);
    eprintln!(
        "settled: top {top:.1} N (catenary {:.1}), bottom {bottom:.1} N ({:.1}), H {top_x:.1} N ({:.1})",
        cat.top_tension(),
        cat.bottom_tension(),
        cat.horizontal_tension()
    );
    // Force of the pin on the riser: the catenary's end tension, pointing outwards.
    let rel = |a: f64, b: f64| (a - b).abs() / b;
    assert!(
        rel(top, cat.top_tension()) < 0.01,
        "top {top} vs {}",
        cat.top_tension()
    );
    assert!(
        rel(bottom, cat.bottom_tension()) < 0.01,
        "bottom {bottom} vs {}",
        cat.bottom_tension()
    );
    assert!(rel(top_x, cat.horizontal_tension()) < 0.01);
    assert!(rel(-bottom_x, cat.horizontal_tension()) < 0.01);
    // Settled: what is left of the start-up transient moves the top reaction by less
    // than 1 % over the window.
    let (lo, hi) = window
        .clone()
        .map(|k| rec.top_reaction[k].norm())
        .fold((f64::MAX, f64::MIN), |(a, b), v| (a.min(v), b.max(v)));
    assert!((hi - lo) / top < 0.01, "still moving: {lo} .. {hi}");
    // Vertical equilibrium of the whole riser: on average the pins carry its submerged
    // weight (what remains is the mean inertia of the residual motion).
    let weight = sim.system().effective_weight_per_length() * 1400.0;
    let carried = mean_of(&|k| rec.top_reaction[k].y + rec.bottom_reaction[k].y);
    assert!(rel(carried, weight) < 1e-3, "{carried} vs {weight}");
}

#[test]
fn laid_run_keeps_the_catenary_touchdown() {
    let mut case = still(300.0);
    case.seabed = Some(paper_seabed());
    let (sim, rec) = settle(&case);
    let cat = sim.catenary();
    let arc = sim.arc_lengths();
    let last = rec.positions.last().unwrap();
    // Touchdown: the first node from the bottom that is clear of the seabed (no
    // penetration), less half an element.
    let seabed = -case.seabed.as_ref().unwrap().depth;
    let first_free = last
        .iter()
        .position(|p| p.y > seabed + 1e-6 && p.x > 1.0)
        .unwrap();
    let touchdown = 0.5 * (arc[first_free - 1] + arc[first_free]);
    eprintln!(
        "touchdown {touchdown:.1} m, catenary laid length {:.1} m",
        cat.laid_length()
    );
    assert!(
        (touchdown - cat.laid_length()).abs() < arc[first_free] - arc[first_free - 1],
        "touchdown {touchdown} m vs catenary {} m",
        cat.laid_length()
    );
    let top = *rec.top_reaction.last().unwrap();
    assert!((top.norm() - cat.top_tension()).abs() / cat.top_tension() < 0.01);
}
