//! A vessel's motion drives the pins it carries: RAOs times the wave amplitude with the
//! RAO's phase lag, pitch about the reference point as a rigid body, a motion history
//! followed through its samples.

mod common;

use common::paper_case;
use riserdyn::model::*;
use riserdyn::output::MemoryRecorder;
use riserdyn::vessel::VesselPath;
use riserdyn::{Simulation, Vec2};
use std::f64::consts::{PI, TAU};

fn rao(period: f64, surge: (f64, f64), heave: (f64, f64), pitch: (f64, f64)) -> Rao {
    Rao {
        period,
        surge,
        heave,
        pitch,
    }
}

/// The paper's riser hung off a vessel whose reference point is at (1190, 0), 10 m
/// behind and 5 m above the hang-off (1200, −5), in the paper's regular wave without
/// build-up, the motion from `motion`.
fn vessel_case(motion: VesselMotion, offset: f64) -> Case {
    let mut case = paper_case();
    case.simulation.duration = 20.0;
    case.ends.vessel = Some(Vessel {
        reference: Vec2::new(1190.0, 0.0),
        offset,
        carries: CarriedPins::Top,
        motion,
    });
    case
}

#[test]
fn a_regular_wave_moves_the_hang_off_by_the_rao_with_its_phase() {
    // Surge 0.8 m/m lagging 30°, heave 0.5 m/m lagging -60° at 10 s (between rows of 8
    // and 12 s with the same values, so interpolation is exact); no pitch.
    let row = |p| rao(p, (0.8, 30.0), (0.5, -60.0), (0.0, 0.0));
    let case = vessel_case(VesselMotion::Raos(vec![row(8.0), row(12.0)]), 0.0);
    let vessel = case.ends.vessel.clone().unwrap();
    let path = VesselPath::new(&case, &vessel).unwrap();
    let (a, w) = (3.0, TAU / 10.0);
    let k = w * w / 9.81;
    for t in [0.0, 1.7, 6.25, 13.0] {
        // The elevation at the reference point: a cos(ω t − k x_R − φ), φ = 0.
        let theta = w * t - k * 1190.0;
        let [p, v, acc] = path.carry(case.ends.top, t);
        let surge = 0.8 * a * (theta - 30.0_f64.to_radians()).cos();
        let heave = 0.5 * a * (theta + 60.0_f64.to_radians()).cos();
        assert!(
            (p - (case.ends.top + Vec2::new(surge, heave))).norm() < 1e-12,
            "t = {t}"
        );
        let rate = Vec2::new(
            -0.8 * a * w * (theta - 30.0_f64.to_radians()).sin(),
            -0.5 * a * w * (theta + 60.0_f64.to_radians()).sin(),
        );
        assert!((v - rate).norm() < 1e-12);
        assert!((acc + Vec2::new(surge, heave) * (w * w)).norm() < 1e-11);
    }
    // Through the simulation: the top node follows it at every output.
    let sim = Simulation::new(&case).unwrap();
    let mut rec = MemoryRecorder::default();
    sim.run(&mut rec).unwrap();
    for (t, nodes) in rec.time.iter().zip(&rec.positions) {
        let [p, _, _] = path.carry(case.ends.top, *t);
        assert!((nodes[nodes.len() - 1] - p).norm() < 1e-12, "t = {t}");
    }
}

#[test]
fn pitch_turns_the_hang_off_about_the_reference_point() {
    // Pure pitch 1.5 deg/m, no lag: θ(t) = 1.5° · 3 cos(ω t − k x_R), and the hang-off at
    // r = (10, −5) from the reference moves on a circle about it, plus the mean offset.
    let row = |p| rao(p, (0.0, 0.0), (0.0, 0.0), (1.5, 0.0));
    let case = vessel_case(VesselMotion::Raos(vec![row(5.0), row(20.0)]), 25.0);
    let vessel = case.ends.vessel.clone().unwrap();
    let path = VesselPath::new(&case, &vessel).unwrap();
    let (w, reference) = (TAU / 10.0, Vec2::new(1190.0 + 25.0, 0.0));
    let k = w * w / 9.81;
    let hang_off = case.ends.top + Vec2::new(25.0, 0.0);
    for t in [0.3, 2.5, 7.0] {
        let theta = (1.5 * 3.0_f64).to_radians() * (w * t - k * reference.x).cos();
        let (s, c) = theta.sin_cos();
        let (rx, ry) = (10.0, -5.0);
        let expect = reference + Vec2::new(rx * c - ry * s, rx * s + ry * c);
        let [p, v, _] = path.carry(hang_off, t);
        assert!((p - expect).norm() < 1e-12, "t = {t}: {p:?} vs {expect:?}");
        // The velocity is perpendicular to the arm, of size |r| θ̇.
        let rate = -(1.5 * 3.0_f64).to_radians() * w * (w * t - k * reference.x).sin();
        let arm = expect - reference;
        assert!(v.dot(arm).abs() < 1e-9);
        assert!((v.norm() - arm.norm() * rate.abs()).abs() < 1e-12);
    }
    // The mean offset moves the start: the catenary's top node is the offset hang-off.
    let sim = Simulation::new(&case).unwrap();
    let top = *sim.initial_positions().last().unwrap();
    assert!(
        (top - path.carry(hang_off, 0.0)[0]).norm() < 1e-9,
        "{top:?}"
    );
}

#[test]
fn a_motion_history_is_followed_through_its_samples() {
    // Samples every 0.5 s of a slow surge and heave with a little pitch, irregularly.
    let samples: Vec<MotionSample> = (0..=50)
        .map(|i| {
            let t = 0.5 * i as f64;
            MotionSample {
                time: t,
                surge: 2.0 * (0.4 * t).sin() + 0.3 * (1.1 * t).cos(),
                heave: 1.2 * (0.6 * t + 0.2).sin(),
                pitch: 0.8 * (0.5 * t).sin(),
            }
        })
        .collect();
    let case = vessel_case(
        VesselMotion::History {
            source: "test".into(),
            samples: samples.clone(),
        },
        0.0,
    );
    let vessel = case.ends.vessel.clone().unwrap();
    let path = VesselPath::new(&case, &vessel).unwrap();
    for m in &samples {
        let [p, _, _] = path.carry(Vec2::new(1190.0, 0.0), m.time);
        // The reference point itself: the surge and heave, to 1e-9 m.
        assert!(
            (p - Vec2::new(1190.0 + m.surge, m.heave)).norm() < 1e-9,
            "t = {}",
            m.time
        );
        let s = path.state(m.time);
        assert!((s.pitch[0] - m.pitch * PI / 180.0).abs() < 1e-12);
    }
    // Between samples the spline is smooth: velocity within 1 % of the sampled
    // function's derivative at mid-interval of this slow motion.
    let t: f64 = 7.25;
    let exact = 2.0 * 0.4 * (0.4 * t).cos() - 0.3 * 1.1 * (1.1 * t).sin();
    let got = path.state(t).surge[1];
    assert!(
        (got - exact).abs() < 0.01 * exact.abs().max(0.1),
        "{got} vs {exact}"
    );
    // A history shorter than the run is refused.
    let short = vessel_case(
        VesselMotion::History {
            source: "test".into(),
            samples: samples[..10].to_vec(),
        },
        0.0,
    );
    let e = Simulation::new(&short).err().unwrap().to_string();
    assert!(e.contains("motion_file covers t = 0 to 4.5 s"), "{e}");
}

#[test]
fn waves_outside_the_rao_table_are_refused() {
    let row = |p| rao(p, (1.0, 0.0), (1.0, 0.0), (0.0, 0.0));
    let case = vessel_case(VesselMotion::Raos(vec![row(12.0), row(20.0)]), 0.0);
    let e = Simulation::new(&case).err().unwrap().to_string();
    assert!(
        e.contains("covers periods 12 to 20 s") && e.contains("period 10 s"),
        "{e}"
    );
}
