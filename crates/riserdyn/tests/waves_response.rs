//! The riser in the paper's wave and under prescribed end motion.

mod common;

use riserdyn::model::*;
use riserdyn::output::MemoryRecorder;
use riserdyn::{Simulation, Vec2};

#[test]
fn top_tension_spectrum_has_the_wave_line_and_its_harmonics() {
    let case = common::paper_case();
    let sim = Simulation::new(&case).unwrap();
    let mut rec = MemoryRecorder::default();
    sim.run(&mut rec).unwrap();
    // After a 100 s start-up, 300 s = 30 wave periods.
    let top: Vec<f64> = rec.top_tension()[1000..4000].to_vec();
    let line = |f: f64| common::amplitude_at(&top, 0.1, f);
    let (a1, a2, a3) = (line(0.1), line(0.2), line(0.3));
    eprintln!("top tension lines: 0.1 Hz {a1:.1} N, 0.2 Hz {a2:.1} N, 0.3 Hz {a3:.1} N");
    let strongest = a1.max(a2);
    assert!(a1 > 100.0 && a2 > 100.0, "wave lines {a1} N, {a2} N");
    // Between the harmonics there is (almost) nothing: the response is periodic.
    for f in [0.05, 0.15, 0.25, 0.35, 0.5 / 3.0, 1.17] {
        assert!(
            line(f) < 0.05 * strongest,
            "{f} Hz: {} N against {strongest} N",
            line(f)
        );
    }
    // And the record's variance is in those harmonics.
    let harmonics: f64 = (1..=20).map(|h| line(0.1 * h as f64).powi(2) / 2.0).sum();
    let mean = common::mean(&top);
    let variance = top.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / top.len() as f64;
    assert!(
        harmonics > 0.98 * variance,
        "harmonics {harmonics} of variance {variance}"
    );
}

#[test]
fn the_top_pin_follows_its_prescribed_motion() {
    let mut case = common::paper_case();
    case.waves = None;
    case.simulation.duration = 72.0;
    let motion = HarmonicMotion {
        amplitude: Vec2::new(3.0, 1.5),
        period: 12.0,
        phase: 0.5,
        ramp: 12.0,
    };
    case.ends.top_motion = Some(motion.clone());
    let sim = Simulation::new(&case).unwrap();
    let mut rec = MemoryRecorder::default();
    sim.run(&mut rec).unwrap();
    let w = 2.0 * std::f64::consts::PI / motion.period;
    for (k, &t) in rec.time.iter().enumerate() {
        let ramp = if t < motion.ramp {
            0.5 * (1.0 - (std::f64::consts::PI * t / motion.ramp).cos())
        } else {
            1.0
        };
        let expected = case.ends.top + motion.amplitude * (ramp * (w * t + motion.phase).sin());
        assert!((rec.positions[k][80] - expected).norm() < 1e-9, "t = {t}");
        assert_eq!(rec.positions[k][0], case.ends.bottom);
    }
    // The tension responds at the motion's period: after the ramp (4 periods of 48 s),
    // the top tension line at 1/12 Hz is far above the others.
    let top: Vec<f64> = rec.top_tension()[240..720].to_vec();
    let a = common::amplitude_at(&top, 0.1, 1.0 / 12.0);
    eprintln!(
        "top motion: tension line {a:.1} N at 1/12 Hz, {:.1} N at 1/8 Hz",
        common::amplitude_at(&top, 0.1, 1.0 / 8.0)
    );
    assert!(a > 1e4, "response {a} N");
    assert!(common::amplitude_at(&top, 0.1, 1.0 / 8.0) < 0.1 * a);
}
