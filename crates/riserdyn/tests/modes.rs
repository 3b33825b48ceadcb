//! Natural frequencies against closed forms, and a free decay at the first frequency.

mod common;

use riserdyn::model::*;
use riserdyn::modes::natural_modes;
use riserdyn::output::MemoryRecorder;
use riserdyn::statics::{solve_statics, StaticsOptions};
use riserdyn::{Simulation, Vec2};

/// A weightless straight line of `elements` elements between pins 100 m apart at
/// y = −100, unstretched length `length`, axial stiffness 1e7 N, bending `ej`.
fn straight(elements: usize, length: f64, ej: f64) -> (Case, Vec<Vec2>) {
    let (mut case, pos) = common::straight_line(elements, length);
    case.riser.axial_stiffness = 1e7;
    case.riser.bending_stiffness = ej;
    (case, pos)
}

/// Transverse mass per length: pipe plus normal added mass (C_a = 1), kg/m.
fn transverse_mass() -> f64 {
    2.0 * 1024.0 * std::f64::consts::PI * 0.396_f64.powi(2) / 4.0
}

#[test]
fn taut_string_frequencies() {
    // f_n = n / (2 L) sqrt(T / m), T = EA ε.
    let (case, pos) = straight(80, 99.9, 0.0);
    let tension = 1e7 * (100.0 / 99.9 - 1.0);
    let modes = natural_modes(&case, &pos, 6).unwrap();
    let string: Vec<f64> = modes.frequencies.iter().copied().take(4).collect();
    for (k, f) in string.iter().enumerate() {
        let exact = (k + 1) as f64 / 200.0 * (tension / transverse_mass()).sqrt();
        eprintln!("string mode {}: {f:.6} Hz, exact {exact:.6} Hz", k + 1);
        assert!(
            (f / exact - 1.0).abs() < 0.01,
            "mode {}: {f} vs {exact}",
            k + 1
        );
        // Transverse: the shape moves in y.
        let s = &modes.shapes[k];
        assert!(s.iter().map(|v| v.x.abs()).fold(0.0, f64::max) < 1e-6);
        assert!(modes.axial_shares[k] < 1e-9, "{}", modes.axial_shares[k]);
    }
}

#[test]
fn axial_modes_of_a_taut_bar_are_found_and_named_axial() {
    // f_1 = 1 / (2 L) sqrt(EA / m') for the bar along the line (the added mass is normal
    // only), on a chain of N lumped masses (N / (π L)) sqrt(EA / m') sin(π / (2 N)).
    let (case, pos) = straight(80, 99.9, 0.0);
    let m = case.riser.mass_per_length;
    let modes = riserdyn::modes::modes_up_to(&case, &pos, usize::MAX, 60.0).unwrap();
    let first = modes
        .axial_shares
        .iter()
        .position(|&s| s > 0.99)
        .expect("an axial mode");
    let n = 80.0;
    let exact = n / (std::f64::consts::PI * 99.9)
        * (1e7 / m).sqrt()
        * (std::f64::consts::PI / (2.0 * n)).sin();
    let f = modes.frequencies[first];
    assert!((f / exact - 1.0).abs() < 2e-3, "{f} vs {exact}");
    // Below 60 Hz: all 79 string modes of the chain, and axial modes; on a straight
    // line each is purely one or the other.
    assert!(modes.frequencies.iter().all(|&f| f < 60.0));
    let transverse = modes.axial_shares.iter().filter(|&&s| s < 1e-6).count();
    let axial = modes
        .axial_shares
        .iter()
        .filter(|&&s| s > 1.0 - 1e-6)
        .count();
    assert_eq!(transverse, 79);
    assert_eq!(transverse + axial, modes.frequencies.len());
}

#[test]
fn pinned_beam_frequencies() {
    // Euler–Bernoulli, pinned-pinned, no tension: f_n = (n π / L)² sqrt(EJ / m) / (2π).
    let (case, pos) = straight(40, 100.0, 1e5);
    let modes = natural_modes(&case, &pos, 4).unwrap();
    for (k, f) in modes.frequencies.iter().take(3).enumerate() {
        let n = (k + 1) as f64;
        let exact = (n * std::f64::consts::PI / 100.0).powi(2) * (1e5 / transverse_mass()).sqrt()
            / (2.0 * std::f64::consts::PI);
        eprintln!("beam mode {}: {f:.6e} Hz, exact {exact:.6e} Hz", k + 1);
        assert!(
            (f / exact - 1.0).abs() < 0.02,
            "mode {}: {f} vs {exact}",
            k + 1
        );
    }
}

#[test]
fn free_decay_oscillates_at_the_first_natural_frequency() {
    let mut case = common::paper_case();
    case.waves = None;
    case.riser.damping = AxialDamping::ElementRatio { damping_ratio: 0.0 };
    case.riser.drag_coefficient = 0.0;
    case.simulation.duration = 200.0;
    case.simulation.output_interval = 0.1;
    case.simulation.integrator = Integrator::DormandPrince {
        rtol: 1e-9,
        atol: 1e-9,
        max_step: 0.05,
    };
    let mut sim = Simulation::new(&case).unwrap();
    let statics = solve_statics(&case, sim.initial_positions(), StaticsOptions::default()).unwrap();
    let modes = natural_modes(&case, &statics.positions, 3).unwrap();
    let shape = &modes.shapes[0];
    let start: Vec<Vec2> = statics
        .positions
        .iter()
        .zip(shape)
        .map(|(p, s)| *p + *s * 0.2)
        .collect();
    sim.set_initial_positions(start).unwrap();
    let mut rec = MemoryRecorder::default();
    sim.run(&mut rec).unwrap();
    // Modal coordinate: the displacement from statics projected on the shape.
    let q: Vec<f64> = rec
        .positions
        .iter()
        .map(|p| {
            p.iter()
                .zip(&statics.positions)
                .zip(shape)
                .map(|((a, b), s)| (*a - *b).dot(*s))
                .sum()
        })
        .collect();
    let ups: Vec<f64> = (1..q.len())
        .filter(|&k| q[k - 1] < 0.0 && q[k] >= 0.0)
        .map(|k| rec.time[k - 1] + q[k - 1] / (q[k - 1] - q[k]) * 0.1)
        .collect();
    let period = (ups[ups.len() - 1] - ups[0]) / (ups.len() - 1) as f64;
    let f = 1.0 / period;
    eprintln!(
        "free decay: {f:.5} Hz over {} cycles; first natural frequency {:.5} Hz",
        ups.len() - 1,
        modes.frequencies[0]
    );
    assert!(ups.len() >= 5);
    assert!(
        (f / modes.frequencies[0] - 1.0).abs() < 0.01,
        "{f} vs {}",
        modes.frequencies[0]
    );
}

#[test]
fn a_taut_line_built_from_a_case_has_the_string_frequencies() {
    // Pins 1000 m apart at one depth, 999 m unstretched: the start is taut, stretched
    // to the pins at T ≈ EA / 999. Nearly neutrally buoyant (0.1 kg/m of submerged
    // mass: a sag of 0.25 m, Irvine's λ² = (w L / T)² EA / T = 0.004), no waves, no
    // contents, little bending: f_n = n / (2 ℓ) sqrt(T / m) with ℓ the stretched
    // length and m the transverse mass (pipe and added) per stretched length.
    let mut case = common::paper_case();
    case.ends.bottom = Vec2::new(0.0, -300.0);
    case.ends.top = Vec2::new(1000.0, -300.0);
    case.riser.length = 999.0;
    case.riser.mesh = Mesh::Uniform { elements: 100 };
    case.riser.bending_stiffness = 10.0;
    let displaced = case.sea.density * case.riser.outer_area();
    case.riser.mass_per_length = displaced + 0.1;
    case.waves = None;
    case.contents = Contents::None;
    case.simulation.start = Start::Static;
    let sim = Simulation::new(&case).unwrap();
    let tension = sim.catenary().horizontal_tension();
    // EA ε, to the 2e-4 the strain law's external-pressure terms add (Poisson's
    // effect; docs/model.md, "Axial: wall and effective tension").
    let expected_tension = case.riser.axial_stiffness * (1000.0 / 999.0 - 1.0);
    assert!((tension / expected_tension - 1.0).abs() < 1e-3, "{tension}");
    let modes = natural_modes(&case, sim.initial_positions(), 12).unwrap();
    let transverse: Vec<f64> = modes
        .frequencies
        .iter()
        .zip(&modes.axial_shares)
        .filter(|(_, &a)| a < 0.5)
        .map(|(&f, _)| f)
        .take(4)
        .collect();
    let stretched = 1000.0;
    let mass = (case.riser.mass_per_length + displaced) * 999.0 / stretched;
    for (k, f) in transverse.iter().enumerate() {
        let exact = (k + 1) as f64 / (2.0 * stretched) * (tension / mass).sqrt();
        eprintln!("taut line mode {}: {f:.6} Hz, string {exact:.6} Hz", k + 1);
        assert!(
            (f / exact - 1.0).abs() < 0.005,
            "mode {}: {f} vs {exact}",
            k + 1
        );
    }
    assert_eq!(transverse.len(), 4);
}
