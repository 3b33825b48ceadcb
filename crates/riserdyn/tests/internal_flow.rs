//! The internal flow (docs/model.md, "Internal flow"): hydrostatics, friction loss, the travelling
//! density wave, the contents' weight, statics with contents, and the slug line in the
//! tension spectrum.

mod common;

use common::{paper_case, slug, steady};
use riserdyn::assembly::{RiserSystem, Workspace};
use riserdyn::model::*;
use riserdyn::output::{RecordError, Recorder, Sample};
use riserdyn::warning::WarningKind;
use riserdyn::{Simulation, Vec2};

const G: f64 = 9.81;

fn inner_area() -> f64 {
    std::f64::consts::PI * 0.305_f64.powi(2) / 4.0
}

/// Evaluates every load on the initial shape at time `t`, velocities zero.
fn evaluate(case: &Case, t: f64) -> (Simulation, Workspace) {
    let sim = Simulation::new(case).unwrap();
    let mut ws = Workspace::new(case.riser.element_count());
    let pos = sim.initial_positions().to_vec();
    sim.system()
        .evaluate(t, &pos, &vec![Vec2::ZERO; pos.len()], &mut ws);
    (sim, ws)
}

#[test]
fn still_contents_pressure_is_the_hydrostatic_column() {
    let mut case = paper_case();
    case.contents = steady(700.0);
    if let Contents::Steady { flow, .. } = &mut case.contents {
        flow.velocity = 0.0;
    }
    let (sim, ws) = evaluate(&case, 0.0);
    let p = sim.initial_positions();
    let inlet = 1024.0 * G * 555.0 + 1e6;
    for j in 0..80 {
        let y = 0.5 * (p[j].y + p[j + 1].y);
        let column = inlet - 700.0 * G * (y + 555.0);
        let c = ws.contents[j];
        assert!(
            (c.pressure - column).abs() <= 1e-9 * column,
            "element {j}: {} vs {column}",
            c.pressure
        );
        assert_eq!((c.density, c.velocity), (700.0, 0.0));
    }
}

#[test]
fn flowing_contents_lose_the_darcy_weisbach_head() {
    // Rough-pipe friction factor (eq. 45) for ε = 4.5e-5 m in D_i = 0.305 m, by hand:
    // 1/√λ = −2 log10(4.5e-5 / (3.71 · 0.305)) = 8.8010, λ = 0.012910;
    // J = λ U² / (2 g D_i) = 0.012910 · 36 / (2 · 9.81 · 0.305) = 0.077667.
    let mut case = paper_case();
    case.contents = steady(700.0);
    let (sim, ws) = evaluate(&case, 0.0);
    let flow = sim.system().flow().unwrap();
    assert!(
        (flow.head_loss() - 0.077667).abs() < 2e-6,
        "J = {}",
        flow.head_loss()
    );
    // Between the first and last element midpoints: hydrostatic head plus the friction
    // loss over the stretched pipe length between them.
    let p = sim.initial_positions();
    let mid = |j: usize| 0.5 * (p[j].y + p[j + 1].y);
    let chord = |j: usize| (p[j + 1] - p[j]).norm();
    let length: f64 = 0.5 * chord(0) + (1..79).map(chord).sum::<f64>() + 0.5 * chord(79);
    let drop = ws.contents[0].pressure - ws.contents[79].pressure;
    let expected = 700.0 * G * (mid(79) - mid(0)) + 700.0 * G * flow.head_loss() * length;
    eprintln!(
        "pressure drop {drop:.1} Pa, of which friction {:.1} Pa over {length:.2} m",
        700.0 * G * flow.head_loss() * length
    );
    assert!(
        (drop - expected).abs() < 1e-6 * expected,
        "{drop} vs {expected}"
    );
}

#[test]
fn contents_weight_is_the_exact_integral_of_the_density() {
    // Σ weights = ρ_m g A_i L + g A_i (ρ_f / k)[cos(−ωt) − cos(kL − ωt)] (model 1).
    let mut case = paper_case();
    case.contents = slug(5.12);
    for t in [0.0, 0.37, 12.9] {
        let (_, ws) = evaluate(&case, t);
        let total: f64 = ws.contents.iter().map(|c| c.weight).sum();
        let k = 2.0 * std::f64::consts::PI / 5.12;
        let w = k * 6.0;
        let exact = 700.0 * G * inner_area() * 1400.0
            + G * inner_area() * 200.0 / k * ((-w * t).cos() - (k * 1400.0 - w * t).cos());
        assert!(
            (total - exact).abs() < 1e-9 * exact,
            "t = {t}: {total} vs {exact}"
        );
    }
}

/// Records the density of every element.
#[derive(Default)]
struct Densities {
    time: Vec<f64>,
    density: Vec<Vec<f64>>,
}

impl Recorder for Densities {
    fn record(&mut self, s: &Sample<'_>) -> Result<(), RecordError> {
        self.time.push(s.time);
        self.density.push(s.contents_density.to_vec());
        Ok(())
    }
}

/// Times of the upward crossings of `level` by `x(t)`, linearly interpolated.
fn upward_crossings(time: &[f64], x: &[f64], level: f64) -> Vec<f64> {
    (1..x.len())
        .filter(|&k| x[k - 1] < level && x[k] >= level)
        .map(|k| time[k - 1] + (level - x[k - 1]) / (x[k] - x[k - 1]) * (time[k] - time[k - 1]))
        .collect()
}

#[test]
fn the_density_wave_travels_up_at_the_mean_velocity() {
    // T1-T4: f = U_m / L_s = 2.46, 1.17, 0.77, 0.57 Hz.
    for (wavelength, frequency) in [(2.44, 2.46), (5.12, 1.17), (7.80, 0.77), (10.5, 0.57)] {
        let mut case = paper_case();
        case.contents = slug(wavelength);
        case.simulation.duration = 8.0;
        case.simulation.output_interval = 0.002;
        let sim = Simulation::new(&case).unwrap();
        let mut rec = Densities::default();
        sim.run(&mut rec).unwrap();
        let series = |j: usize| rec.density.iter().map(|d| d[j]).collect::<Vec<_>>();
        let up40 = upward_crossings(&rec.time, &series(40), 700.0);
        let period = (up40[up40.len() - 1] - up40[0]) / (up40.len() - 1) as f64;
        assert!(
            (1.0 / period - frequency).abs() < 0.006,
            "L_s {wavelength}: {} Hz",
            1.0 / period
        );
        // One element (17.5 m) up, the same density arrives 17.5 / U_m s later (modulo
        // the slug period).
        let up41 = upward_crossings(&rec.time, &series(41), 700.0);
        let lag = (up41.iter().find(|&&t| t > up40[0]).unwrap() - up40[0]).rem_euclid(period);
        let expected = (17.5 / 6.0_f64).rem_euclid(period);
        assert!(
            (lag - expected).abs() < 2e-3,
            "L_s {wavelength}: lag {lag} vs {expected}"
        );
    }
}

#[test]
fn constant_density_contents_settle_to_the_catenary_with_their_weight() {
    // T6 in still water against docs/model.md, "Initial shape", row 2 (w = 883.1 N/m):
    // H 795.7 kN, top 1305.5 kN, bottom 820.8 kN.
    let mut case = paper_case();
    case.contents = steady(700.0);
    case.waves = None;
    case.simulation.duration = 300.0;
    case.simulation.output_interval = 1.0;
    let sim = Simulation::new(&case).unwrap();
    let mut rec = riserdyn::output::MemoryRecorder::default();
    sim.run(&mut rec).unwrap();
    let window = rec.time.len() - 101..rec.time.len();
    let avg = |f: &dyn Fn(usize) -> f64| window.clone().map(f).sum::<f64>() / window.len() as f64;
    let top = avg(&|k| rec.top_reaction[k].norm());
    let bottom = avg(&|k| rec.bottom_reaction[k].norm());
    let horizontal = avg(&|k| rec.top_reaction[k].x);
    eprintln!("T6 settled: H {horizontal:.1} N, top {top:.1} N, bottom {bottom:.1} N");
    assert!((top / 1305.5e3 - 1.0).abs() < 0.01, "top {top}");
    assert!((bottom / 820.8e3 - 1.0).abs() < 0.01, "bottom {bottom}");
    assert!((horizontal / 795.7e3 - 1.0).abs() < 0.01, "H {horizontal}");
}

#[test]
fn wall_and_effective_tension_differ_by_the_pressure_and_momentum_terms() {
    // T_w − T_eff = −p_e A_e + p_i A_i + ρ U² A_i (eq. 11), element by element.
    let mut case = paper_case();
    case.contents = slug(5.12);
    case.simulation.duration = 2.0;
    let sim = Simulation::new(&case).unwrap();
    struct Check(f64);
    impl Recorder for Check {
        fn record(&mut self, s: &Sample<'_>) -> Result<(), RecordError> {
            let (ae, ai) = (std::f64::consts::PI * 0.396_f64.powi(2) / 4.0, inner_area());
            for j in 0..s.tension_wall.len() {
                let y = 0.5 * (s.positions[j].y + s.positions[j + 1].y);
                let terms = -(-1024.0 * G * y) * ae
                    + s.internal_pressure[j] * ai
                    + s.contents_density[j] * s.contents_velocity[j].powi(2) * ai;
                let gap = s.tension_wall[j] - s.tension_effective[j];
                self.0 = self.0.max((gap - terms).abs() / terms.abs());
            }
            Ok(())
        }
    }
    let mut check = Check(0.0);
    sim.run(&mut check).unwrap();
    assert!(check.0 < 1e-9, "worst relative mismatch {}", check.0);
}

#[test]
fn t2_top_tension_shows_the_wave_and_the_slug_lines() {
    let mut case = paper_case();
    case.contents = slug(5.12);
    let sim = Simulation::new(&case).unwrap();
    let mut rec = riserdyn::output::MemoryRecorder::default();
    sim.run(&mut rec).unwrap();
    // 320 s = 32 wave periods = 375 slug periods (T_s = 64/75 s): both lines are exact.
    let top = &rec.top_tension()[800..4000];
    let line = |f: f64| common::amplitude_at(top, 0.1, f);
    let (wave, slug_line) = (line(0.1), line(6.0 / 5.12));
    eprintln!(
        "T2 top tension: 0.1 Hz {wave:.1} N, 0.2 Hz {:.1} N, 1.1719 Hz {slug_line:.1} N",
        line(0.2)
    );
    assert!(wave > 1e3, "wave line {wave}");
    assert!(
        slug_line > 0.02 * wave,
        "slug line {slug_line} against {wave}"
    );
    for f in [1.0, 1.1, 1.25, 1.35] {
        assert!(
            line(f) < 0.2 * slug_line,
            "{f} Hz: {} against the slug line {slug_line}",
            line(f)
        );
    }
}

#[test]
fn coriolis_force_is_twice_the_mass_flux_times_the_rotation_rate() {
    // Straight horizontal pipe moving transversely with ẇ(x) = V sin(π x / L): the
    // Coriolis force per length of a pipe conveying fluid is −2 ρ U A_i ∂ẇ/∂x
    // (Païdoussis, Fluid-Structure Interactions vol. 1, 1998, ch. 3), applied normal to the pipe.
    let (n, span, v) = (50, 100.0, 0.3);
    let mut case = paper_case();
    case.ends.bottom = Vec2::new(0.0, -100.0);
    case.ends.top = Vec2::new(span, -100.0);
    case.riser.length = span * (1.0 + 1e-9);
    case.riser.mesh = Mesh::Uniform { elements: n };
    case.waves = None;
    let positions: Vec<Vec2> = (0..=n)
        .map(|i| Vec2::new(span * i as f64 / n as f64, -100.0))
        .collect();
    let velocities: Vec<Vec2> = positions
        .iter()
        .map(|p| Vec2::new(0.0, v * (std::f64::consts::PI * p.x / span).sin()))
        .collect();
    let force = |coriolis: bool| {
        let mut c = case.clone();
        c.contents = steady(700.0);
        if let Contents::Steady { flow, .. } = &mut c.contents {
            flow.coriolis = coriolis;
        }
        let system = RiserSystem::new(&c, &positions);
        let mut ws = Workspace::new(n);
        system.evaluate(0.0, &positions, &velocities, &mut ws);
        ws.force
    };
    let (with, without) = (force(true), force(false));
    let l = span / n as f64;
    let flux = 700.0 * 6.0 * inner_area();
    for i in 1..n {
        let x = positions[i].x;
        let expected = -2.0 * flux * l * v * std::f64::consts::PI / span
            * (std::f64::consts::PI * x / span).cos();
        let got = with[i] - without[i];
        assert!(got.x.abs() < 1e-9 * flux, "node {i}: tangential {}", got.x);
        assert!(
            (got.y - expected).abs() < 0.01 * flux * l * v * std::f64::consts::PI / span,
            "node {i}: {} vs {expected}",
            got.y
        );
    }
}

#[test]
fn slugs_shorter_than_two_elements_give_a_resolution_warning() {
    let mut case = paper_case();
    case.contents = slug(5.12);
    let warned = |case: &Case| {
        Simulation::new(case)
            .unwrap()
            .warnings()
            .iter()
            .any(|w| w.kind == WarningKind::AliasedSlugs && w.key == "contents.slug_wavelength")
    };
    assert!(warned(&case), "5.12 m slugs on 17.5 m elements");
    case.contents = slug(40.0);
    assert!(!warned(&case), "40 m slugs on 17.5 m elements are resolved");
    // A graded mesh: the warning names the longest element and the sections too coarse.
    case.contents = slug(10.5);
    let section = |length, element_length| Section {
        length,
        element_length,
    };
    case.riser.mesh = Mesh::Sections(vec![
        section(300.0, 17.5),
        section(100.0, 5.0),
        section(1000.0, 20.0),
    ]);
    let sim = Simulation::new(&case).unwrap();
    let w = sim
        .warnings()
        .iter()
        .find(|w| w.kind == WarningKind::AliasedSlugs)
        .expect("warned");
    assert!(w.message.contains("the longest element is 20.00 m"), "{w}");
    assert!(
        w.message
            .contains("element_length <= 5.25 m in riser.sections[0], riser.sections[2]"),
        "{w}"
    );
    case.riser.mesh = Mesh::Sections(vec![section(1400.0, 5.0)]);
    assert!(!warned(&case), "10.5 m slugs on 5 m elements are resolved");
}

#[test]
fn an_inlet_pressure_below_the_sea_gives_a_warning_naming_the_place() {
    let mut case = paper_case();
    case.contents = slug(5.12);
    let pressure = |sim: &Simulation| {
        sim.warnings()
            .iter()
            .filter(|w| w.kind == WarningKind::NetExternalPressure)
            .map(|w| w.message.clone())
            .collect::<Vec<_>>()
    };
    assert!(
        pressure(&Simulation::new(&case).unwrap()).is_empty(),
        "the paper's margin keeps p_i above p_e"
    );
    if let Contents::Slug { flow, .. } = &mut case.contents {
        flow.inlet_overpressure = -3e6;
    }
    let sim = Simulation::new(&case).unwrap();
    let w = pressure(&sim);
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(
        w[0].contains("contents.inlet_overpressure = -3000000 Pa") && w[0].contains("element"),
        "{}",
        w[0]
    );
}
