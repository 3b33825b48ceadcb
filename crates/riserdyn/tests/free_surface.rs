//! A riser that pierces the water surface: statics against the elastic catenary with
//! its weight in air above the surface and its submerged weight below, and the top
//! pin driven through the surface.

mod common;

use common::paper_case;
use riserdyn::assembly::{RiserSystem, Workspace};
use riserdyn::model::*;
use riserdyn::output::MemoryRecorder;
use riserdyn::statics::{solve_statics, static_case, StaticsOptions};
use riserdyn::{Simulation, Vec2};

/// The elastic catenary (Irvine, *Cable Structures*, 1981, ch. 2, in Lagrangian form,
/// strain T/EA) from a lower pin at the origin with horizontal tension `h` and
/// vertical tension `v0` there (N), weight per unstretched length `w_below` (N/m) up to
/// the elevation `y_surface` (m, relative to the lower pin) and `w_above` above it:
/// the upper end's position (m) after the unstretched length `length` (m) and the
/// vertical tension there (N). Written here from the closed form, independently of
/// the model's shooting (`riserdyn::catenary`, one weight, RK4 in s).
fn two_weight_catenary(
    h: f64,
    v0: f64,
    (w_below, w_above): (f64, f64),
    y_surface: f64,
    length: f64,
    ea: f64,
) -> (Vec2, f64) {
    // One segment of weight w from (x_a, y_a) with vertical tension v_a, length l.
    let segment = |start: Vec2, v_a: f64, w: f64, l: f64| {
        let v = v_a + w * l;
        let x = start.x + h * l / ea + h / w * ((v / h).asinh() - (v_a / h).asinh());
        let y = start.y
            + (v_a * l + 0.5 * w * l * l) / ea
            + h / w * ((1.0 + (v / h).powi(2)).sqrt() - (1.0 + (v_a / h).powi(2)).sqrt());
        (Vec2::new(x, y), v)
    };
    let submerged = |l: f64| segment(Vec2::ZERO, v0, w_below, l);
    let (top, v_top) = submerged(length);
    if top.y <= y_surface {
        return (top, v_top);
    }
    // The line rises through the surface once, after its lowest point (V = 0).
    let (mut lo, mut hi) = ((-v0 / w_below).max(0.0), length);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if submerged(mid).0.y < y_surface {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let (cut, v_cut) = submerged(lo);
    segment(cut, v_cut, w_above, length - lo)
}

/// Shoots (H, V0) of [`two_weight_catenary`] onto `target` (m, from the lower pin) by
/// Newton's method with a finite-difference Jacobian, from `guess`.
fn shoot(
    guess: (f64, f64),
    target: Vec2,
    weights: (f64, f64),
    y_surface: f64,
    length: f64,
    ea: f64,
) -> (f64, f64, f64) {
    let (mut h, mut v0) = guess;
    let miss =
        |h: f64, v0: f64| two_weight_catenary(h, v0, weights, y_surface, length, ea).0 - target;
    for _ in 0..50 {
        let r = miss(h, v0);
        if r.norm() < 1e-9 {
            break;
        }
        let d = 1e-3;
        let dh = (miss(h + d, v0) - r) * (1.0 / d);
        let dv = (miss(h, v0 + d) - r) * (1.0 / d);
        let det = dh.x * dv.y - dv.x * dh.y;
        h -= (dv.y * r.x - dv.x * r.y) / det;
        v0 -= (dh.x * r.y - dh.y * r.x) / det;
    }
    assert!(
        miss(h, v0).norm() < 1e-6,
        "reference shooting did not converge"
    );
    let v_top = two_weight_catenary(h, v0, weights, y_surface, length, ea).1;
    (h, v0, v_top)
}

/// The paper's riser, empty, without bending stiffness (a catenary), still water, its
/// top pin `top_y` m above the mean water level.
fn piercing_case(top_y: f64, elements: usize) -> Case {
    let mut case = paper_case();
    case.riser.bending_stiffness = 0.0;
    case.riser.mesh = Mesh::Uniform { elements };
    case.ends.top.y = top_y;
    case.waves = None;
    case
}

/// Pin reactions at rest, |F| of the end nodes (top, bottom), and the horizontal one, N.
fn end_forces(case: &Case, pos: &[Vec2]) -> (f64, f64, f64) {
    let c = static_case(case);
    let system = RiserSystem::new(&c, pos);
    let n = c.riser.element_count();
    let mut ws = Workspace::new(n);
    system.evaluate(0.0, pos, &vec![Vec2::ZERO; n + 1], &mut ws);
    (ws.force[n].norm(), ws.force[0].norm(), -ws.force[n].x)
}

#[test]
fn statics_with_the_top_above_the_water_is_the_two_weight_elastic_catenary() {
    let case = piercing_case(5.0, 160);
    let r = &case.riser;
    let g = case.sea.gravity;
    let in_air = r.mass_per_length * g;
    let submerged = in_air - case.sea.density * r.outer_area() * g;
    let sim = Simulation::new(&case).unwrap();
    let s = solve_statics(&case, sim.initial_positions(), StaticsOptions::default()).unwrap();
    let (top, bottom, horizontal) = end_forces(&case, &s.positions);
    let span = case.ends.top - case.ends.bottom;
    let (h, v0, v_top) = shoot(
        (horizontal, -0.2 * horizontal),
        span,
        (submerged, in_air),
        -case.ends.bottom.y,
        r.length,
        r.axial_stiffness,
    );
    let (want_top, want_bottom) = ((h * h + v_top * v_top).sqrt(), (h * h + v0 * v0).sqrt());
    eprintln!(
        "H {horizontal:.1} / {h:.1}, top {top:.1} / {want_top:.1}, bottom {bottom:.1} / \
         {want_bottom:.1} N ({} iterations)",
        s.iterations
    );
    for (got, want) in [(horizontal, h), (top, want_top), (bottom, want_bottom)] {
        assert!((got / want - 1.0).abs() < 1e-3, "{got} vs {want}");
    }
    // And it is not the submerged catenary: the dry top is heavier by ρ g A_e per metre.
    let (_, _, v_submerged) = shoot(
        (h, v0),
        span,
        (submerged, submerged),
        f64::INFINITY,
        r.length,
        r.axial_stiffness,
    );
    assert!(v_top - v_submerged > 2e3, "{v_top} vs {v_submerged}");
}

/// Runs `case` and returns its recorder.
fn run(case: &Case) -> MemoryRecorder {
    let sim = Simulation::new(case).unwrap();
    let mut rec = MemoryRecorder::default();
    sim.run(&mut rec).unwrap();
    rec
}

#[test]
fn the_top_driven_through_the_surface_carries_the_weight_of_its_dry_length() {
    // The paper's riser, still water, its top pin heaving ±4 m about the mean water
    // level over 60 s (slow against its lowest modes, ~0.1 Hz and up); and the same
    // riser and motion 100 m deeper, always submerged. With ν = 0.5 the effective
    // tension does not see the depth, so the two differ only by the top's dry length
    // l_dry, which weighs ρ_w g A_e more per metre out of the water: at each instant
    // the top pin carries ρ_w g A_e l_dry more (a load at the top end of a line goes to
    // its top pin), and over a cycle the mean tension changes by the mean of it.
    let mut piercing = paper_case();
    piercing.waves = None;
    piercing.ends.top.y = 0.0;
    piercing.ends.top_motion = Some(HarmonicMotion {
        amplitude: Vec2::new(0.0, 4.0),
        period: 60.0,
        phase: 0.0,
        ramp: 60.0,
    });
    piercing.simulation.duration = 240.0;
    piercing.simulation.output_interval = 0.5;
    piercing.sea.depth = 800.0;
    let mut deep = piercing.clone();
    deep.ends.top.y -= 100.0;
    deep.ends.bottom.y -= 100.0;
    let (a, b) = (run(&piercing), run(&deep));
    let r = &piercing.riser;
    let b_per_metre = piercing.sea.density * r.outer_area() * piercing.sea.gravity;
    let n = r.element_count();
    let l0 = r.length / n as f64;
    // The last cycle, 180-240 s.
    let (mut extra, mut dry_weight, mut worst, mut largest) = (0.0, 0.0, 0.0_f64, 0.0_f64);
    let cycle: Vec<usize> = (0..a.time.len()).filter(|&k| a.time[k] >= 180.0).collect();
    for &k in &cycle {
        // The unstretched length of the top element above the water, from its ends'
        // elevations (a straight element).
        let (top, below) = (a.positions[k][n].y, a.positions[k][n - 1].y);
        let l_dry = l0 * (top.max(0.0) / (top - below));
        let expected = b_per_metre * l_dry;
        let got = a.top_reaction[k].y - b.top_reaction[k].y;
        extra += got;
        dry_weight += expected;
        worst = worst.max((got - expected).abs());
        largest = largest.max(expected);
    }
    let count = cycle.len() as f64;
    let (extra, dry_weight) = (extra / count, dry_weight / count);
    eprintln!(
        "mean extra top reaction {extra:.1} N, mean dry weight {dry_weight:.1} N; largest \
         instantaneous difference {worst:.1} N against the largest dry weight {largest:.1} N"
    );
    assert!(
        (extra / dry_weight - 1.0).abs() < 0.01,
        "{extra} vs {dry_weight}"
    );
    assert!(worst < 0.01 * largest, "{worst} vs {largest}");
}

#[test]
fn a_line_between_pins_above_the_water_sagging_into_it_finds_its_equilibrium() {
    // 320 m between pins 10 and 20 m up, 300 m apart: it sags 33 m into the water.
    // From the catenary of the submerged weight, statics steps up the dry part's weight
    // (a continuation); at the end the pins carry the whole weight: in air above the
    // surface, submerged below it.
    let mut case = paper_case();
    case.waves = None;
    case.ends.bottom = Vec2::new(0.0, 10.0);
    case.ends.top = Vec2::new(300.0, 20.0);
    case.riser.length = 320.0;
    let sim = Simulation::new(&case).unwrap();
    let s = solve_statics(&case, sim.initial_positions(), StaticsOptions::default()).unwrap();
    let p = &s.positions;
    let n = case.riser.element_count();
    let c = static_case(&case);
    let system = RiserSystem::new(&c, p);
    let mut ws = Workspace::new(n);
    system.evaluate(0.0, p, &vec![Vec2::ZERO; n + 1], &mut ws);
    let lowest = p.iter().map(|q| q.y).fold(f64::INFINITY, f64::min);
    // The wet unstretched length, element by element, cut where the straight element
    // meets y = 0.
    let l0 = case.riser.length / n as f64;
    let wet: f64 = p
        .windows(2)
        .map(|e| {
            let (a, b) = (e[0].y, e[1].y);
            if a <= 0.0 && b <= 0.0 {
                l0
            } else if a >= 0.0 && b >= 0.0 {
                0.0
            } else {
                l0 * (-a.min(b)) / (a - b).abs()
            }
        })
        .sum();
    let r = &case.riser;
    let g = case.sea.gravity;
    let weight = r.mass_per_length * g * r.length - case.sea.density * r.outer_area() * g * wet;
    // The pins' reactions are minus the loads on the end nodes.
    let carried = -(ws.force[0].y + ws.force[n].y);
    eprintln!(
        "lowest {lowest:.2} m, wet {wet:.1} m; pins carry {carried:.1} N of {weight:.1} N \
         ({} iterations, {} step cuts)",
        s.iterations, s.step_cuts
    );
    assert!(lowest < -20.0 && wet > 200.0 && wet < 300.0);
    assert!(
        (carried / weight - 1.0).abs() < 1e-6,
        "{carried} vs {weight}"
    );
    assert!((ws.force[0].x + ws.force[n].x).abs() < 1e-3);
}
