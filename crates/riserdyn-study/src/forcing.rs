//! The frequencies that drive a case: what its spectra and modes are read against.

use riserdyn::model::{Case, Contents, SlugModel};

/// The forcing frequencies of a case: the wave's and the slugs' (U_m / L_s, or the range
/// of model 2), Hz.
pub fn forcing_frequencies(case: &Case) -> Vec<(String, f64)> {
    let mut f = Vec::new();
    if let Some(period) = case.waves.as_ref().and_then(|w| w.peak_period()) {
        f.push(("wave".to_string(), 1.0 / period));
    }
    if let Contents::Slug { model, flow, .. } = &case.contents {
        match model {
            SlugModel::Constant { wavelength } => {
                f.push(("slug".into(), flow.velocity / wavelength))
            }
            SlugModel::Inclination {
                wavelength_min,
                wavelength_max,
                ..
            } => {
                f.push(("slug (slowest)".into(), flow.velocity / wavelength_max));
                f.push(("slug (fastest)".into(), flow.velocity / wavelength_min));
            }
        }
    }
    f
}
