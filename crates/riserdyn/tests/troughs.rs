//! The largest expected crest of a sea, and the warning of extrapolated kinematics above
//! the mean water level.

mod common;

use common::paper_case;
use riserdyn::model::*;
use riserdyn::plausibility::{largest_amplitude, warnings};
use riserdyn::warning::WarningKind;

#[test]
fn the_largest_amplitude_of_a_sea_follows_rayleigh_and_unstretched_kinematics_above_the_water_are_warned_of(
) {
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
        stretching: Stretching::None,
    });
    let a = largest_amplitude(&case);
    assert!((a - (2.0 * 1000.0_f64.ln()).sqrt()).abs() < 1e-12, "{a}");
    let extrapolated = |c: &Case| {
        warnings(c)
            .iter()
            .any(|w| w.kind == WarningKind::ExtrapolatedKinematics && w.key == "waves.stretching")
    };
    // The top pin below the mean level: nothing of the riser is above it.
    assert!(!extrapolated(&case));
    // Above it, with no stretching: warned of, with the largest expected crest.
    case.ends.top.y = 2.0;
    assert!(extrapolated(&case));
    assert!(warnings(&case).iter().any(|w| w.message.contains("3.72 m")));
    // Stretched: not.
    if let Some(w) = &mut case.waves {
        w.stretching = Stretching::Wheeler;
    }
    assert!(!extrapolated(&case));
}
