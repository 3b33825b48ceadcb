//! Axial damping laws (docs/model.md, "Structural damping"): the element-ratio law and
//! a material coefficient c_a = 2 ξ l sqrt(EA m_l) give the same forces on the same
//! mesh (docs/model.md, "Axial damping and the mesh"); a material coefficient damps the lowest axial mode of a
//! taut bar at c_a ω / (2 EA) on any mesh, the element ratio at ξ sqrt(μ) ≈ ξ π / N.

mod common;

use riserdyn::assembly::{RiserSystem, Workspace};
use riserdyn::model::*;
use riserdyn::Vec2;
use std::f64::consts::PI;

/// EA of the bar, N.
const EA: f64 = 1e7;

/// A neutrally buoyant straight bar of `elements` equal elements, unstretched 99.9 m
/// between pins 100 m apart at y = −100 (so taut), with damping `damping`; no drag,
/// no bending. Returns the case and its straight equilibrium.
fn taut_bar(elements: usize, damping: AxialDamping) -> (Case, Vec<Vec2>) {
    let (mut case, pos) = common::straight_line(elements, 99.9);
    case.riser.axial_stiffness = EA;
    case.riser.bending_stiffness = 0.0;
    case.riser.drag_coefficient = 0.0;
    case.riser.damping = damping;
    (case, pos)
}

#[test]
fn element_ratio_and_its_material_coefficient_give_the_same_forces() {
    let mut case = common::paper_case();
    case.contents = common::steady(700.0);
    let (xi, l) = (0.2, 1400.0 / 80.0);
    // The mass per length moving with the pipe: pipe and contents (in the inertia).
    let m_l = case.riser.mass_per_length + 700.0 * case.riser.inner_area();
    let c_a = 2.0 * xi * l * (case.riser.axial_stiffness * m_l).sqrt();
    let pos: Vec<Vec2> = (0..=80)
        .map(|i| {
            let s = i as f64 / 80.0;
            Vec2::new(1200.0 * s + (7.0 * s).sin(), -555.0 + 550.0 * s * s)
        })
        .collect();
    let vel: Vec<Vec2> = (0..=80)
        .map(|i| Vec2::new((i as f64 * 0.37).sin(), (i as f64 * 0.91).cos()))
        .collect();
    let beta = c_a / case.riser.axial_stiffness;
    let mut forces = |damping: AxialDamping| {
        case.riser.damping = damping;
        let system = RiserSystem::new(&case, &pos);
        let mut ws = Workspace::new(80);
        system.evaluate(3.0, &pos, &vel, &mut ws);
        (ws.force.clone(), system.damping_ratio_max())
    };
    let (ratio, ratio_max) = forces(AxialDamping::ElementRatio { damping_ratio: xi });
    let (material, material_max) = forces(AxialDamping::Material { axial_damping: c_a });
    let (rayleigh, _) = forces(AxialDamping::Rayleigh {
        stiffness_coefficient: beta,
    });
    let scale = ratio.iter().map(|f| f.norm()).fold(0.0, f64::max);
    for ((a, b), c) in ratio.iter().zip(&material).zip(&rayleigh) {
        assert!((*a - *b).norm() < 1e-12 * scale, "{a:?} vs {b:?}");
        assert!((*a - *c).norm() < 1e-12 * scale, "{a:?} vs {c:?}");
    }
    assert_eq!(ratio_max, xi);
    assert!((material_max - xi).abs() < 1e-12, "{material_max}");
}

/// Damping ratio of the free axial decay of the taut bar in its lowest mode, from the
/// logarithmic decrement of the midpoint's displacement over five periods, and the
/// mode's circular frequency ω_1 = 2 sqrt(k/m) sin(π / 2N) (the lumped chain's).
fn decay(elements: usize, damping: AxialDamping) -> (f64, f64) {
    assert!(elements.is_multiple_of(2));
    let (case, rest) = taut_bar(elements, damping);
    let system = RiserSystem::new(&case, &rest);
    let (l, m_l) = (
        case.riser.length / elements as f64,
        case.riser.mass_per_length,
    );
    let omega = 2.0 * (EA / l / (m_l * l)).sqrt() * (PI / (2.0 * elements as f64)).sin();
    // The lowest mode, sin(π s / L) along x: the chain's exact eigenvector.
    let n = elements;
    let mut y: Vec<f64> = (0..=n)
        .map(|i| 1e-3 * (PI * i as f64 / n as f64).sin())
        .chain(std::iter::repeat_n(0.0, n + 1))
        .collect();
    let mut ws = Workspace::new(n);
    let mut rhs = |y: &[f64]| -> Vec<f64> {
        let pos: Vec<Vec2> = (0..=n).map(|i| rest[i] + Vec2::new(y[i], 0.0)).collect();
        let vel: Vec<Vec2> = (0..=n).map(|i| Vec2::new(y[n + 1 + i], 0.0)).collect();
        system.evaluate(0.0, &pos, &vel, &mut ws);
        let mut d = vec![0.0; 2 * (n + 1)];
        for i in 1..n {
            d[i] = y[n + 1 + i];
            d[n + 1 + i] = ws.mass[i].solve(ws.force[i]).x;
        }
        d
    };
    // Classical RK4, 400 steps per period.
    let dt = 2.0 * PI / omega / 400.0;
    let mut mid = vec![y[n / 2]];
    for _ in 0..(400 * 6) {
        let k1 = rhs(&y);
        let at =
            |k: &[f64], h: f64| -> Vec<f64> { y.iter().zip(k).map(|(a, b)| a + h * b).collect() };
        let k2 = rhs(&at(&k1, 0.5 * dt));
        let k3 = rhs(&at(&k2, 0.5 * dt));
        let k4 = rhs(&at(&k3, dt));
        for j in 0..y.len() {
            y[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        }
        mid.push(y[n / 2]);
    }
    let peaks: Vec<f64> = (1..mid.len() - 1)
        .filter(|&k| mid[k] > mid[k - 1] && mid[k] >= mid[k + 1])
        .map(|k| mid[k])
        .collect();
    assert!(peaks.len() >= 5, "{} peaks", peaks.len());
    let decrement = (peaks[0] / peaks[4]).ln() / 4.0;
    let zeta = decrement / (4.0 * PI * PI + decrement * decrement).sqrt();
    (zeta, omega)
}

#[test]
fn material_damping_of_the_lowest_axial_mode_does_not_depend_on_the_mesh() {
    let c_a = 4.5e4;
    let mut measured = Vec::new();
    for elements in [10, 40] {
        let (zeta, omega) = decay(elements, AxialDamping::Material { axial_damping: c_a });
        let expected = c_a * omega / (2.0 * EA);
        eprintln!("material, {elements} elements: ζ = {zeta:.5}, c_a ω / (2 EA) = {expected:.5}");
        assert!((zeta / expected - 1.0).abs() < 0.01, "{zeta} vs {expected}");
        measured.push(zeta);
    }
    assert!(
        (measured[0] / measured[1] - 1.0).abs() < 0.02,
        "{measured:?}"
    );
    // Rayleigh damping with β = c_a / EA is the same law.
    let (zeta, omega) = decay(
        10,
        AxialDamping::Rayleigh {
            stiffness_coefficient: c_a / EA,
        },
    );
    assert!((zeta / (c_a * omega / (2.0 * EA)) - 1.0).abs() < 0.01);
}

#[test]
fn element_ratio_damping_of_the_lowest_axial_mode_halves_when_the_mesh_doubles() {
    let xi = 0.1;
    let mut measured = Vec::new();
    for elements in [10, 20] {
        let (zeta, _) = decay(elements, AxialDamping::ElementRatio { damping_ratio: xi });
        // ζ = ξ sqrt(μ), μ = 4 sin²(π / 2N) (docs/model.md, "Structural damping").
        let expected = 2.0 * xi * (PI / (2.0 * elements as f64)).sin();
        eprintln!("element ratio, {elements} elements: ζ = {zeta:.5}, ξ sqrt(μ) = {expected:.5}");
        assert!((zeta / expected - 1.0).abs() < 0.01, "{zeta} vs {expected}");
        measured.push(zeta);
    }
    let ratio = measured[0] / measured[1];
    assert!((ratio - 2.0).abs() < 0.02, "ratio {ratio}");
}
