//! Bending against Euler–Bernoulli beam theory, and bending as a stiffening effect.

mod common;

use riserdyn::assembly::{RiserSystem, Workspace};
use riserdyn::model::*;
use riserdyn::output::MemoryRecorder;
use riserdyn::{Simulation, Vec2};

/// A horizontal pipe 10 m long between pins at y = −100, with nearly no axial
/// stiffness (so only bending and weight act), submerged weight `q` N/m.
fn beam_case(elements: usize, q: f64, length: f64) -> Case {
    let mut case = common::paper_case();
    let d = 0.1;
    let area = std::f64::consts::PI * d * d / 4.0;
    case.riser = Riser {
        length,
        mesh: Mesh::Uniform { elements },
        outer_diameter: d,
        inner_diameter: 0.05,
        mass_per_length: 1000.0 * area + q / 9.81,
        axial_stiffness: 1.0,
        bending_stiffness: 1.0e4,
        poisson_ratio: 0.5,
        damping: AxialDamping::ElementRatio { damping_ratio: 0.0 },
        drag_coefficient: 1.0,
        added_mass_coefficient: 1.0,
    };
    case.sea = Sea {
        density: 1000.0,
        gravity: 9.81,
        depth: 200.0,
    };
    case.ends.bottom = Vec2::new(0.0, -100.0);
    case.ends.top = Vec2::new(10.0, -100.0);
    case.waves = None;
    case
}

/// Solves the dense system `a x = b` by Gaussian elimination with partial pivoting.
fn solve_dense(mut a: Vec<Vec<f64>>, mut b: Vec<f64>) -> Vec<f64> {
    let n = b.len();
    for c in 0..n {
        let p = (c..n)
            .max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs()))
            .unwrap();
        a.swap(c, p);
        b.swap(c, p);
        for r in c + 1..n {
            let f = a[r][c] / a[c][c];
            let (upper, lower) = a.split_at_mut(r);
            for (x, &p) in lower[0][c..].iter_mut().zip(&upper[c][c..]) {
                *x -= f * p;
            }
            b[r] -= f * b[c];
        }
    }
    let mut x = vec![0.0; n];
    for r in (0..n).rev() {
        let s: f64 = (r + 1..n).map(|k| a[r][k] * x[k]).sum();
        x[r] = (b[r] - s) / a[r][r];
    }
    x
}

#[test]
fn simply_supported_beam_under_uniform_load() {
    // The discrete model's static deflection against the simply supported beam
    // (Timoshenko & Gere, Mechanics of Materials): midspan deflection 5 q L⁴ / (384 EJ),
    // midspan moment q L² / 8. The equilibrium is found by Newton's method on the
    // vertical node positions, the tangent by central differences of the model's forces.
    let (span, ej, q, n): (f64, f64, f64, usize) = (10.0, 1.0e4, 0.5, 40);
    let case = beam_case(n, q, span * (1.0 + 1e-9));
    let system = RiserSystem::new(&case, &[]);
    let mut ws = Workspace::new(n);
    let zero = vec![Vec2::ZERO; n + 1];
    let mut nodes: Vec<Vec2> = (0..=n)
        .map(|i| Vec2::new(span * i as f64 / n as f64, -100.0))
        .collect();
    let residual = |nodes: &[Vec2], ws: &mut Workspace| -> Vec<f64> {
        system.evaluate(0.0, nodes, &zero, ws);
        (1..n).map(|i| ws.force[i].y).collect()
    };
    for _ in 0..4 {
        let f0 = residual(&nodes, &mut ws);
        let h = 1e-7;
        let mut jac = vec![vec![0.0; n - 1]; n - 1];
        for c in 0..n - 1 {
            let mut p = nodes.clone();
            p[c + 1].y += h;
            let fp = residual(&p, &mut ws);
            p[c + 1].y -= 2.0 * h;
            let fm = residual(&p, &mut ws);
            for r in 0..n - 1 {
                jac[r][c] = (fp[r] - fm[r]) / (2.0 * h);
            }
        }
        let dy = solve_dense(jac, f0.iter().map(|f| -f).collect());
        for (i, d) in dy.iter().enumerate() {
            nodes[i + 1].y += d;
        }
    }
    let f = residual(&nodes, &mut ws);
    // Converged to rounding: angles of 1e-4 rad on coordinates of 1e2 m.
    assert!(
        f.iter().all(|r| r.abs() < 1e-5 * q * span / n as f64),
        "not converged: {f:?}"
    );
    let sag = -100.0 - nodes[n / 2].y;
    let exact = 5.0 * q * span.powi(4) / (384.0 * ej);
    eprintln!("beam: midspan deflection {sag:.6e} m, Euler-Bernoulli {exact:.6e} m");
    assert!(
        (sag - exact).abs() < 0.02 * exact,
        "midspan deflection {sag} m vs {exact} m"
    );
    let moment = ws.moment[n / 2];
    let exact_moment = q * span * span / 8.0;
    assert!(
        (moment - exact_moment).abs() < 0.01 * exact_moment,
        "{moment} vs {exact_moment}"
    );
    assert_eq!(ws.moment[0], 0.0);
    assert_eq!(ws.moment[n], 0.0);
}

#[test]
fn a_displaced_node_is_pushed_back() {
    // Straight line, one node lifted by δ: the bending force on it is −6 EJ δ / l³ and
    // +4 EJ δ / l³ on each neighbour (the finite-difference stencil of EJ v''''), so it
    // restores the straight line.
    let (n, ej, delta) = (20, 1.0e4, 1e-4);
    let case = beam_case(n, 0.0, 10.0 + 1e-9);
    let system = RiserSystem::new(&case, &[]);
    let mut straight: Vec<Vec2> = (0..=n)
        .map(|i| Vec2::new(10.0 * i as f64 / n as f64, -100.0))
        .collect();
    let l = 10.0 / n as f64;
    let m = n / 2;
    straight[m].y += delta;
    let mut ws = Workspace::new(n);
    system.evaluate(0.0, &straight, &vec![Vec2::ZERO; n + 1], &mut ws);
    let k = ej * delta / l.powi(3);
    assert!(
        (ws.force[m].y + 6.0 * k).abs() < 1e-3 * 6.0 * k,
        "{} vs {}",
        ws.force[m].y,
        -6.0 * k
    );
    assert!((ws.force[m - 1].y - 4.0 * k).abs() < 1e-3 * 4.0 * k);
    assert!((ws.force[m + 2].y + k).abs() < 1e-3 * k);
}

#[test]
fn a_bump_on_the_paper_riser_oscillates_and_does_not_grow() {
    // A 0.2 m kink at mid-length of the paper's riser in still water: with bending the
    // disturbance stays bounded (a sign slip would make it grow exponentially).
    let mut case = common::paper_case();
    case.waves = None;
    case.simulation.duration = 30.0;
    case.simulation.output_interval = 0.5;
    let reference = Simulation::new(&case).unwrap();
    let mut base = MemoryRecorder::default();
    reference.run(&mut base).unwrap();
    let mut sim = Simulation::new(&case).unwrap();
    let mut p = sim.initial_positions().to_vec();
    let mid = 40;
    let normal = (p[mid + 1] - p[mid - 1]).perp() * (1.0 / (p[mid + 1] - p[mid - 1]).norm());
    p[mid] += normal * 0.2;
    sim.set_initial_positions(p).unwrap();
    let mut bumped = MemoryRecorder::default();
    sim.run(&mut bumped).unwrap();
    let worst = (0..base.time.len())
        .map(|k| {
            (0..=80)
                .map(|i| (bumped.positions[k][i] - base.positions[k][i]).norm())
                .fold(0.0, f64::max)
        })
        .fold(0.0, f64::max);
    assert!(worst < 0.25, "the disturbance grew to {worst} m");
}
