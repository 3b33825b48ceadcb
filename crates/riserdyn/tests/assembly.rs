//! The partial evaluation of an output sample gives the full evaluation's tensions,
//! moments, contents and pin loads.

mod common;

use common::{paper_case, paper_seabed, slug};
use riserdyn::assembly::{RiserSystem, Workspace};
use riserdyn::{Simulation, Vec2};

#[test]
fn internal_forces_and_pin_loads_match_the_full_evaluation() {
    // Every load on the pins' nodes: slug flow (weight, mass, pressure terms), a
    // wave (Morison on the pins' half elements), a seabed under the lower pin
    // (riser.length is long enough for it to rest there), the Coriolis force.
    let mut case = paper_case();
    case.contents = slug(5.12);
    if let riserdyn::model::Contents::Slug { flow, .. } = &mut case.contents {
        flow.coriolis = true;
    }
    case.seabed = Some(paper_seabed());
    let sim = Simulation::new(&case).unwrap();
    let mut pos = sim.initial_positions().to_vec();
    let n = pos.len() - 1;
    pos[0].y -= 0.05; // the lower pin pressed into the seabed
    let vel: Vec<Vec2> = (0..=n)
        .map(|i| Vec2::new(0.1 * (i as f64).sin(), -0.2 * (i as f64 * 0.3).cos()))
        .collect();
    let system = RiserSystem::new(&case, &pos);
    let (mut full, mut part) = (Workspace::new(n), Workspace::new(n));
    for t in [0.0, 1.3, 7.9] {
        system.evaluate(t, &pos, &vel, &mut full);
        system.evaluate_internal_forces(t, &pos, &vel, &mut part);
        assert_eq!(full.tension_effective, part.tension_effective);
        assert_eq!(full.tension_wall, part.tension_wall);
        assert_eq!(full.moment, part.moment);
        assert_eq!(full.contents, part.contents);
        for i in [0, n] {
            assert_eq!(full.force[i], part.force[i], "node {i} at t = {t}");
            assert_eq!(full.mass[i], part.mass[i], "node {i} at t = {t}");
        }
    }
}
