//! The water kinematics a Newton iteration may keep (docs/model.md, "The water within a
//! step"): the environment's kinematics wave number bounds how fast the water changes
//! with position, and an evaluation that keeps the water differs from a fresh one by no
//! more than that change.

mod common;

use riserdyn::assembly::Workspace;
use riserdyn::environment::Environment;
use riserdyn::model::{Current, Stretching, WaveSpectrum, WaveTheory, Waves};
use riserdyn::{Simulation, Vec2};

/// The largest change of the water's surface, velocity and acceleration over a step
/// `delta` (m) in x or y, against the environment's bound k_e δ times the largest
/// value of each over the same points (which is at most the true largest: the test is
/// the stricter for it).
fn check_bound(label: &str, env: &Environment) {
    let k_e = env.kinematics_wavenumber();
    let delta = 1e-3;
    let (mut change, mut largest) = ([0.0_f64; 3], [0.0_f64; 3]);
    let size = |w: &riserdyn::environment::Water| {
        [w.surface.abs(), w.velocity.norm(), w.acceleration.norm()]
    };
    for t in [13.1, 57.3, 101.9] {
        for i in 0..60 {
            for j in 0..40 {
                let p = Vec2::new(-300.0 + 23.7 * i as f64, 3.0 - 2.9 * j as f64);
                let w = env.water(p, t);
                for (l, s) in largest.iter_mut().zip(size(&w)) {
                    *l = l.max(s);
                }
                for step in [Vec2::new(delta, 0.0), Vec2::new(0.0, delta)] {
                    let q = env.water(p + step, t);
                    let d = [
                        (q.surface - w.surface).abs(),
                        (q.velocity - w.velocity).norm(),
                        (q.acceleration - w.acceleration).norm(),
                    ];
                    for (c, d) in change.iter_mut().zip(d) {
                        *c = c.max(d);
                    }
                }
            }
        }
    }
    for (what, (c, l)) in ["surface", "velocity", "acceleration"]
        .iter()
        .zip(change.iter().zip(largest))
    {
        // (1e-9: the rounding of a bound that a linear current meets exactly.)
        assert!(
            *c <= k_e * delta * l * (1.0 + 1e-9),
            "{label}, {what}: change {c:e} over {delta} m, bound {:e}",
            k_e * delta * l
        );
    }
}

#[test]
fn the_kinematics_wavenumber_bounds_how_fast_the_water_changes() {
    let mut case = common::paper_case();
    check_bound("the paper's wave", &Environment::new(&case));
    let regular = case.waves.clone();
    for (height, period) in [(6.0, 10.0), (2.5, 4.0)] {
        let mut waves = Waves::regular(height, period);
        waves.stretching = Stretching::Wheeler;
        waves.theory = WaveTheory::Finite;
        case.waves = Some(waves);
        check_bound(
            &format!("Wheeler, H {height} m, T {period} s"),
            &Environment::new(&case),
        );
    }
    case.waves = Some(Waves::irregular(WaveSpectrum::jonswap(6.0, 10.0)));
    check_bound("JONSWAP Hs 6 m, Tp 10 s", &Environment::new(&case));
    case.waves = regular;
    case.current = Some(Current {
        profile: vec![(0.0, 1.2), (-50.0, 0.4), (-200.0, 0.1)],
    });
    check_bound(
        "the paper's wave and a sheared current",
        &Environment::new(&case),
    );
    case.waves = None;
    check_bound("the current alone", &Environment::new(&case));
}

#[test]
fn an_evaluation_keeping_the_water_differs_from_a_fresh_one_by_the_water_s_change_only() {
    // The paper's riser in its wave, Wheeler-stretched: the loads at the catenary, then
    // at nodes moved by up to 1 um (a Newton correction's size), with the water kept
    // from the first evaluation and evaluated afresh.
    let mut case = common::paper_case();
    case.waves.as_mut().unwrap().stretching = Stretching::Wheeler;
    let sim = Simulation::new(&case).unwrap();
    let system = sim.system();
    let n = system.elements();
    let pos = sim.initial_positions().to_vec();
    let vel = vec![Vec2::new(0.1, -0.05); n + 1];
    let t = 7.3;
    let mut kept = Workspace::new(n);
    system.evaluate(t, &pos, &vel, &mut kept);
    let before = kept.force.clone();
    // At the same state the kept water is the water: the same loads to the bit.
    system.evaluate_keeping_water(t, &pos, &vel, &mut kept);
    assert_eq!(kept.force, before);
    let moved: Vec<Vec2> = pos
        .iter()
        .enumerate()
        .map(|(i, p)| match i {
            0 => *p,
            i if i == n => *p,
            i => *p + Vec2::new((i as f64).sin(), (i as f64).cos()) * 1e-6,
        })
        .collect();
    system.evaluate_keeping_water(t, &moved, &vel, &mut kept);
    let mut fresh = Workspace::new(n);
    system.evaluate(t, &moved, &vel, &mut fresh);
    let worst = largest_difference(&kept.force, &fresh.force);
    // The water's loads change by at most k_e |Δx| of themselves (twice that for the
    // quadratic drag): against the largest nodal load the wave adds, that of the
    // still-water riser subtracted. Not exactly zero: the water did move.
    let mut calm = case.clone();
    calm.waves = None;
    let still = Simulation::new(&calm).unwrap();
    let mut still_ws = Workspace::new(n);
    still.system().evaluate(t, &moved, &vel, &mut still_ws);
    let wave_load = largest_difference(&fresh.force, &still_ws.force);
    let bound = 2.0 * system.environment().kinematics_wavenumber() * 1e-6 * wave_load;
    assert!(
        worst > 0.0 && worst <= bound,
        "kept and fresh loads differ by {worst} N, bound {bound} N (wave load {wave_load} N)"
    );
    // The element tensions, which do not depend on the water, are the fresh ones.
    assert_eq!(kept.tension_effective, fresh.tension_effective);
}

/// The largest |a_i − b_i| of two sets of nodal forces, N.
fn largest_difference(a: &[Vec2], b: &[Vec2]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(a, b)| (*a - *b).norm())
        .fold(0.0, f64::max)
}
