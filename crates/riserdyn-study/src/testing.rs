//! Test fixtures shared by the modules' tests: a hand-made study outcome.

use std::f64::consts::PI;

use riserdyn::post::collect::Collector;
use riserdyn::vec2::Vec2;
use riserdyn::RunReport;
use riserdyn_io::study::{load_study_str, CaseLimit, Study};

use crate::forcing::forcing_frequencies;
use crate::study::{CaseOutcome, StudyOutcome};

/// A deterministic pseudo-random sequence, uniform in [-1, 1).
pub fn noise(n: usize, seed: u64) -> Vec<f64> {
    let mut s = seed;
    (0..n)
        .map(|_| {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        })
        .collect()
}

pub fn sine(n: usize, dt: f64, a: f64, f: f64) -> Vec<f64> {
    (0..n)
        .map(|k| a * (2.0 * PI * f * k as f64 * dt).sin())
        .collect()
}

pub fn add(a: &[f64], b: &[f64]) -> Vec<f64> {
    a.iter().zip(b).map(|(x, y)| x + y).collect()
}

const STUDY: &str = r#"
name = "synthetic"
title = "A synthetic study"
start_up = 10.0
snapshots = [0.0, 60.0]
[[case]]
name = "T1"
description = "slug flow"
set = ["contents.slug_wavelength=2.44"]
[[case]]
name = "T5"
description = "slug model 2"
set = ["contents.slug_model=inclination"]
[[case]]
name = "T7"
description = "no contents"
set = ["contents.model=none"]
[[case]]
name = "TB1"
description = "slug flow on the seabed"
set = ["contents.slug_wavelength=2.44", "seabed.depth=555"]
"#;

/// A hand-made outcome of `STUDY`: 60 s of synthetic end tensions at 0.1 s, fields
/// and configurations, no simulation.
pub fn synthetic() -> (Study, StudyOutcome) {
    let study = load_study_str(STUDY, "synthetic.toml", None, CaseLimit::Capped).unwrap();
    let cases = study
        .cases
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let case = c.loaded.case.clone();
            let ne = case.riser.element_count();
            let arc = case.riser.node_arc_lengths();
            let mut col = Collector::new(ne, study.start_up, study.snapshots.clone());
            let level = 1e6 * (1.0 - 0.1 * i as f64);
            for k in 0..=600 {
                let t = k as f64 * 0.1;
                let w = (2.0 * PI * 0.1 * t).sin();
                let s = (2.0 * PI * 2.46 * t).sin() + 0.3 * noise(1, k as u64)[0];
                col.time.push(t);
                col.top_tension.push(level + 3e3 * w + 3e2 * s);
                col.bottom_tension.push(0.6 * level + 2e3 * w + 2e2 * s);
                if t >= study.start_up {
                    let tension: Vec<f64> = (0..ne)
                        .map(|e| level * (0.6 + 0.4 * e as f64 / ne as f64) + 1e3 * w)
                        .collect();
                    let moment: Vec<f64> = (0..=ne)
                        .map(|j| 150.0 * (PI * j as f64 / ne as f64).sin() * (1.0 + 0.1 * s))
                        .collect();
                    col.tension.add(&tension);
                    col.moment.add(&moment);
                }
            }
            for t in [0.0, 60.0] {
                let pos = arc
                    .iter()
                    .map(|s| {
                        Vec2::new(
                            s * 0.85,
                            -555.02 + (s - 300.0 - t).max(0.0).powi(2) / 2200.0,
                        )
                    })
                    .collect();
                col.snapshots.push((t, pos));
            }
            CaseOutcome {
                name: c.name.clone(),
                description: c.description.clone(),
                sweep: c.sweep.clone(),
                forcing: forcing_frequencies(&case),
                case,
                collected: col,
                report: RunReport {
                    outputs: 601,
                    end_time: 60.0,
                    time_step: Some(0.0125),
                    ..Default::default()
                },
                error: (i == 2).then(|| "a synthetic failure".to_string()),
                interrupted: false,
                warnings: vec!["a synthetic warning".into()],
                wall_time: 0.5,
                arc_length_node: arc,
                laid_length: if c.name == "TB1" { 300.0 } else { 0.0 },
                modal: Err("not computed".into()),
                fatigue: None,
                extremes: None,
                occurrence: c.occurrence,
            }
        })
        .collect();
    let outcome = StudyOutcome {
        name: study.name.clone(),
        title: study.title.clone(),
        start_up: study.start_up,
        cases,
        interrupted: false,
        wall_time: 1.5,
        jobs: 2,
    };
    (study, outcome)
}
