//! Waves whose troughs reach the top pin are warned of: the model holds the riser
//! submerged.

mod common;

use common::paper_case;
use riserdyn::model::*;
use riserdyn::plausibility::{largest_amplitude, warnings};

#[test]
fn the_largest_amplitude_of_a_sea_follows_rayleigh_and_deep_troughs_are_warned_of() {
    // Explicit components: σ² = Σ a²/2 = 1; 1000 waves of the largest one's period.
    let list = vec![
        WaveComponent {
            amplitude: 1.0,
            period: 10.0,
            phase: 0.0,
        },
        WaveComponent {
            amplitude: 1.0,
            period: 7.0,
            phase: 1.0,
        },
    ];
    let mut case = paper_case();
    case.simulation.duration = 10_000.0;
    case.waves = Some(Waves {
        kind: WaveKind::Irregular(IrregularSea {
            spectrum: WaveSpectrum::Components(list),
            components: 2,
            frequency_range: (0.05, 0.3),
            discretisation: Discretisation::EqualEnergy,
            seed: 1,
        }),
        theory: WaveTheory::Deep,
        ramp: 0.0,
        elevation_x: None,
    });
    let a = largest_amplitude(&case);
    assert!((a - (2.0 * 1000.0_f64.ln()).sqrt()).abs() < 1e-12, "{a}");
    // 3.7 m against the top pin 5 m down: no warning; 2 m down: a warning.
    let reaches = |c: &Case| {
        warnings(c)
            .iter()
            .any(|w| w.contains("reaches the top pin"))
    };
    assert!(!reaches(&case));
    case.ends.top.y = -2.0;
    assert!(reaches(&case));
    // The paper's regular wave (3 m) stays clear of its 5 m deep top pin.
    assert!(!reaches(&paper_case()));
}
