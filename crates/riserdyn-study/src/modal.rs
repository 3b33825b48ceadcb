//! `riserdyn modes`: static equilibrium, natural frequencies and mode shapes of a case,
//! and (for slug flow of constant wavelength) the modes its slug load drives.

use std::path::Path;

use riserdyn::modes::{modes_up_to, natural_modes, slug_participation, Modes, Participation};
use riserdyn::statics::StaticSolution;
use riserdyn::{Simulation, Vec2};
use riserdyn_io::case::LoadedCase;
use serde_json::json;

/// Everything the command computes.
#[derive(Clone, Debug)]
pub struct ModalAnalysis {
    /// The static state.
    pub statics: StaticSolution,
    /// The lowest modes.
    pub modes: Modes,
    /// The slug load's participation, all computed modes, ranked (slug model 1 only).
    pub participation: Option<Vec<Participation>>,
    /// Slug frequency U_m / L_s, Hz (slug model 1 only).
    pub slug_frequency: Option<f64>,
}

/// Models of up to this many degrees of freedom rank the slug load's participation over
/// all their modes; larger ones over the modes below [`PARTICIPATION_SPAN`] times the
/// highest forcing frequency (finding every mode costs O(N²), 6 s at 1094 elements).
const ALL_MODES_DOFS: usize = 1000;
/// See [`ALL_MODES_DOFS`].
const PARTICIPATION_SPAN: f64 = 2.0;

/// The static equilibrium of `sim`: its own when it starts from it, else solved from
/// the catenary.
pub fn static_state(sim: &Simulation) -> Result<StaticSolution, String> {
    sim.static_state().map_err(|e| e.to_string())
}

/// Statics ([`static_state`]), then the lowest `count` modes; the participation ranking uses every mode
/// of a model of up to [`ALL_MODES_DOFS`] degrees of freedom, so that no driven mode is
/// missed, and of a larger one the modes up to twice the highest forcing frequency.
pub fn analyse(sim: &Simulation, count: usize) -> Result<ModalAnalysis, String> {
    let case = sim.case();
    let statics = static_state(sim)?;
    let dofs = 2 * (case.riser.element_count() - 1);
    let span = if dofs <= ALL_MODES_DOFS {
        f64::INFINITY
    } else {
        crate::forcing::forcing_frequencies(case)
            .iter()
            .map(|(_, f)| PARTICIPATION_SPAN * f)
            .fold(0.0, f64::max)
    };
    let all = modes_up_to(case, &statics.positions, usize::MAX, span).map_err(|e| e.to_string())?;
    let all = if all.frequencies.len() >= count {
        all
    } else {
        natural_modes(case, &statics.positions, count).map_err(|e| e.to_string())?
    };
    let participation = slug_participation(case, &statics.positions, &all);
    let slug_frequency = crate::forcing::forcing_frequencies(case)
        .into_iter()
        .find(|(what, _)| what == "slug")
        .map(|(_, f)| f);
    let modes = all.lowest(count);
    Ok(ModalAnalysis {
        statics,
        modes,
        participation,
        slug_frequency,
    })
}

fn points(p: &[Vec2]) -> Vec<[f64; 2]> {
    p.iter().map(|v| [v.x, v.y]).collect()
}

/// The analysis as JSON: frequencies (Hz), periods (s), shapes ([x, y] per node, m,
/// largest 1 m), the static shape, and the slug participation.
pub fn to_json(loaded: &LoadedCase, a: &ModalAnalysis) -> serde_json::Value {
    json!({
        "program": "riserdyn",
        "version": env!("CARGO_PKG_VERSION"),
        "case": loaded.resolved,
        "statics": {
            "iterations": a.statics.iterations,
            "residual_n": a.statics.residual,
            "positions_m": points(&a.statics.positions),
        },
        "stiffness_asymmetry": a.modes.asymmetry,
        "frequencies_hz": a.modes.frequencies,
        "periods_s": a.modes.frequencies.iter().map(|f| 1.0 / f).collect::<Vec<_>>(),
        "modal_masses_kg": a.modes.modal_masses,
        "shapes_m": a.modes.shapes.iter().map(|s| points(s)).collect::<Vec<_>>(),
        "slug_frequency_hz": a.slug_frequency,
        "slug_participation": a.participation.as_ref().map(|p| p.iter().take(20).map(|q| json!({
            "mode": q.mode + 1,
            "frequency_hz": q.frequency,
            "modal_force_n_per_sqrt_kg": q.modal_force,
            "axial_participation": q.axial_participation,
            "tension_response_n": q.tension_response,
        })).collect::<Vec<_>>()),
    })
}

/// A plain-text table of the analysis.
pub fn to_text(a: &ModalAnalysis) -> String {
    let mut s = format!(
        "static equilibrium: {} Newton iterations, residual {:.2e} N; stiffness asymmetry {:.1e}\n\n mode   frequency (Hz)   period (s)\n",
        a.statics.iterations, a.statics.residual, a.modes.asymmetry
    );
    for (k, f) in a.modes.frequencies.iter().enumerate() {
        s.push_str(&format!("{:5}   {:14.5}   {:10.3}\n", k + 1, f, 1.0 / f));
    }
    if let (Some(p), Some(fs)) = (&a.participation, a.slug_frequency) {
        s.push_str(&format!(
            "\nslug load at {fs:.3} Hz: the modes it drives most (generalised force, mass-normalised), of all {}:\n mode   frequency (Hz)   modal force (N/kg^0.5)   tension response (N)\n",
            p.len()
        ));
        for q in p.iter().take(10) {
            s.push_str(&format!(
                "{:5}   {:14.4}   {:22.3e}   {:20.3e}\n",
                q.mode + 1,
                q.frequency,
                q.modal_force,
                q.tension_response
            ));
        }
        if let Some(near) = nearest(p, fs) {
            s.push_str(&format!(
                "nearest natural frequency to {fs:.3} Hz: mode {} at {:.4} Hz (modal-force rank {} of {})\n",
                near.1.mode + 1,
                near.1.frequency,
                near.0 + 1,
                p.len()
            ));
        }
    }
    s
}

/// The mode whose frequency is nearest `f` (Hz), with its rank in `p`.
pub fn nearest(p: &[Participation], f: f64) -> Option<(usize, Participation)> {
    p.iter()
        .enumerate()
        .min_by(|a, b| {
            (a.1.frequency - f)
                .abs()
                .total_cmp(&(b.1.frequency - f).abs())
        })
        .map(|(i, q)| (i, *q))
}

/// The first (up to six) mode shapes along the riser: the normal and axial components
/// of each node's modal displacement (largest 1 m) against unstretched arc length.
fn figure(a: &ModalAnalysis, arc: &[f64]) -> crate::figure::Figure {
    use crate::figure::{Figure, Panel, Series};
    let pos = &a.statics.positions;
    let n = pos.len() - 1;
    // Node tangent: along the chord of the neighbours (the element's at the pins).
    let tangent = |i: usize| {
        let d = pos[(i + 1).min(n)] - pos[i.saturating_sub(1)];
        d * (1.0 / d.norm())
    };
    let shown = a.modes.shapes.len().min(6);
    let panel = |normal: bool| Panel {
        title: if normal {
            "Normal (transverse) component"
        } else {
            "Axial component"
        }
        .into(),
        x_label: "Arc length from the lower pin (m)".into(),
        y_label: "Modal displacement (m, largest 1)".into(),
        series: (0..shown)
            .map(|k| Series {
                label: format!("mode {} ({:.4} Hz)", k + 1, a.modes.frequencies[k]),
                color: k,
                dashed: false,
                points: (0..=n)
                    .map(|i| {
                        let (t, u) = (tangent(i), a.modes.shapes[k][i]);
                        (arc[i], if normal { u.dot(t.perp()) } else { u.dot(t) })
                    })
                    .collect(),
            })
            .collect(),
        markers: Vec::new(),
        y_from_zero: false,
        log_y: false,
    };
    Figure {
        file: "modes".into(),
        paper: String::new(),
        title: "Lowest natural modes about the static equilibrium".into(),
        caption: String::new(),
        cases: Vec::new(),
        columns: 1,
        panels: vec![panel(true), panel(false)],
    }
}

/// Writes `modes.json`, `modes.csv` and the figure `modes.png` / `modes.svg` into `dir`.
pub fn write(
    dir: &Path,
    loaded: &LoadedCase,
    a: &ModalAnalysis,
    arc: &[f64],
) -> std::io::Result<()> {
    use std::io::Write;
    std::fs::create_dir_all(dir)?;
    crate::figure::render(&figure(a, arc), dir)?;
    riserdyn_io::results::summary::write_summary(&dir.join("modes.json"), &to_json(loaded, a))?;
    let mut csv = riserdyn_io::results::atomic::AtomicFile::create(&dir.join("modes.csv"))?;
    writeln!(csv, "mode,frequency_hz,period_s")?;
    for (k, f) in a.modes.frequencies.iter().enumerate() {
        writeln!(csv, "{},{},{}", k + 1, f, 1.0 / f)?;
    }
    csv.commit()
}
