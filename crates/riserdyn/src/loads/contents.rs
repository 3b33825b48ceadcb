//! The internal flow: contents density, velocity, weight and pressure per element
//! (MODEL-NOTES section 2; paper eqs. 24-48).
//!
//! The contents are a single fluid whose density may travel as a wave,
//! ρ(s, t) = ρ_m + ρ_f sin(k s − ω t) (eqs. 24, 34; s the unstretched arc length from the
//! lower pin), with velocity U = ρ_m U_m / ρ (continuity, eq. 25). Per element the model
//! gives, on the current geometry:
//!
//! * the contents' weight, g A_i times the exact integral of ρ over the element
//!   (eqs. 47-48);
//! * the internal pressure at the element midpoint, p_i = p_s + Δp (eq. 42): the steady
//!   part integrated from the lower pin upwards, p_s = p_in − ρ_m g (y − y_0) − ρ_m g J ℓ
//!   (eq. 43; ℓ the stretched pipe length from the lower pin, J = λ U_m² / (2 g D_i) the
//!   Darcy–Weisbach head loss per length, eq. 44, λ the rough-pipe friction factor of
//!   eq. 45), and the fluctuating part, the weight of the density fluctuation of the
//!   column above, Δp(s) = g ∫_s^L ρ_f sin(k s' − ω t) (dy/ds') ds', integrated exactly
//!   element by element (MODEL-NOTES 2.1: the paper's eq. 46 multiplies by an area and
//!   is dimensionally wrong);
//! * the density ρ and velocity U at the midpoint, for the momentum flux ρ U² A_i of the
//!   effective tension (eq. 11).

use crate::loads::axial::PressureTerms;
use crate::model::{Contents, Flow, Riser, SlugModel};
use crate::vec2::Vec2;

/// The contents of one element at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ContentsState {
    /// Internal pressure p_i at the element midpoint, Pa.
    pub pressure: f64,
    /// Contents density ρ at the midpoint, kg/m³.
    pub density: f64,
    /// Contents velocity U along the pipe at the midpoint, m/s.
    pub velocity: f64,
    /// Weight of the contents of the element, N.
    pub weight: f64,
    /// Mass of the contents of the element carried in the nodal inertia, kg (0 when the
    /// contents are kept out of the inertia, the paper's choice).
    pub mass: f64,
}

impl ContentsState {
    /// The pressure and momentum terms of the effective tension (eq. 11): p_e A_e given,
    /// p_i A_i and ρ U² A_i from the contents.
    pub fn pressure_terms(&self, external: f64, inner_area: f64) -> PressureTerms {
        PressureTerms {
            external,
            internal: self.pressure * inner_area,
            momentum: self.density * self.velocity * self.velocity * inner_area,
        }
    }
}

/// Darcy friction factor of a hydraulically rough pipe, Prandtl–von Kármán (eq. 45):
/// 1/√λ = −2 log10(ε / (3.71 D_i)), roughness ε and bore D_i in m. Zero roughness gives
/// λ = 0 (no friction loss).
pub fn friction_factor(roughness: f64, inner_diameter: f64) -> f64 {
    if roughness <= 0.0 {
        return 0.0;
    }
    let inv_sqrt = -2.0 * (roughness / (3.71 * inner_diameter)).log10();
    1.0 / (inv_sqrt * inv_sqrt)
}

/// Head loss per unit length J = λ U² / (2 g D_i) (Darcy–Weisbach, eq. 44), m/m.
pub fn head_loss_gradient(
    friction_factor: f64,
    velocity: f64,
    inner_diameter: f64,
    gravity: f64,
) -> f64 {
    friction_factor * velocity * velocity / (2.0 * gravity * inner_diameter)
}

/// Steady internal pressure (eq. 43), Pa: `inlet` (Pa) at the lower pin (elevation `y0`,
/// m) less the hydrostatic head of contents of mean density `density` (kg/m³) up to
/// elevation `y` (m) and the friction loss over the pipe length `along` (m) at head-loss
/// gradient `head_loss` (m/m).
pub fn steady_pressure(
    inlet: f64,
    density: f64,
    gravity: f64,
    head_loss: f64,
    y0: f64,
    y: f64,
    along: f64,
) -> f64 {
    inlet - density * gravity * (y - y0) - density * gravity * head_loss * along
}

/// Slug wavelength of model 2 (eq. 28): linear in the inclination θ (rad), L_s_max at
/// θ_min and L_s_min at θ_max, θ clamped to [θ_min, θ_max], m.
pub fn inclination_wavelength(
    theta: f64,
    theta_min: f64,
    theta_max: f64,
    l_min: f64,
    l_max: f64,
) -> f64 {
    let theta = theta.clamp(theta_min, theta_max);
    (theta - theta_max) / (theta_min - theta_max) * (l_max - l_min) + l_min
}

/// Inclination of a unit tangent above the horizontal, rad, in [−π/2, π/2] whichever way
/// the riser runs in x.
pub fn inclination(tangent: Vec2) -> f64 {
    tangent.y.atan2(tangent.x.abs())
}

/// The density wave's phase functions on one element: sin and cos of k s − ω t at the
/// element's start, midpoint and end.
#[derive(Clone, Copy, Debug)]
struct Phases {
    /// 1/k, m/rad.
    inv_k: f64,
    sin: [f64; 3],
    cos: [f64; 3],
}

/// How the wave number is found for each element.
#[derive(Clone, Debug)]
enum Wave {
    /// No density wave (constant density).
    None,
    /// One wave number; sin, cos of k s at each node and midpoint precomputed
    /// (start, mid, end of element j at `2j`, `2j+1`, `2j+2`).
    Constant {
        k: f64,
        omega: f64,
        sin_ks: Vec<f64>,
        cos_ks: Vec<f64>,
    },
    /// Per element from its current inclination.
    Inclination {
        theta_min: f64,
        theta_max: f64,
        l_min: f64,
        l_max: f64,
        velocity: f64,
    },
}

/// The internal-flow model of a case, ready for evaluation.
#[derive(Clone, Debug)]
pub struct InternalFlow {
    mean_density: f64,
    amplitude: f64,
    flow: Flow,
    inner_area: f64,
    gravity: f64,
    water_density: f64,
    /// Head loss per unit length J, m/m.
    head_loss: f64,
    /// Unstretched element length, m.
    unstretched: f64,
    wave: Wave,
}

impl InternalFlow {
    /// The flow of `contents` in `riser`; `None` for an empty riser. Slug model 2's
    /// inclination limits left to their defaults are set by
    /// [`resolve_inclination_limits`](Self::resolve_inclination_limits) before use.
    pub fn new(
        contents: &Contents,
        riser: &Riser,
        water_density: f64,
        gravity: f64,
    ) -> Option<Self> {
        let flow = contents.flow()?.clone();
        let (n, l0) = (riser.elements, riser.element_length());
        let wave = match contents {
            Contents::None => return None,
            Contents::Steady { .. } => Wave::None,
            Contents::Slug {
                model: SlugModel::Constant { wavelength },
                ..
            } => {
                let k = 2.0 * std::f64::consts::PI / wavelength;
                let (sin_ks, cos_ks) = (0..=2 * n)
                    .map(|h| (k * 0.5 * h as f64 * l0).sin_cos())
                    .unzip();
                Wave::Constant {
                    k,
                    omega: k * flow.velocity,
                    sin_ks,
                    cos_ks,
                }
            }
            Contents::Slug {
                model:
                    SlugModel::Inclination {
                        wavelength_min,
                        wavelength_max,
                        inclination_min,
                        inclination_max,
                    },
                ..
            } => Wave::Inclination {
                theta_min: inclination_min.unwrap_or(f64::NAN),
                theta_max: inclination_max.unwrap_or(f64::NAN),
                l_min: *wavelength_min,
                l_max: *wavelength_max,
                velocity: flow.velocity,
            },
        };
        let lambda = friction_factor(flow.roughness, riser.inner_diameter);
        Some(Self {
            mean_density: contents.mean_density(),
            amplitude: contents.density_amplitude(),
            head_loss: head_loss_gradient(lambda, flow.velocity, riser.inner_diameter, gravity),
            flow,
            inner_area: riser.inner_area(),
            gravity,
            water_density,
            unstretched: l0,
            wave,
        })
    }

    /// Sets slug model 2's inclination limits not given in the case to the least and
    /// greatest element inclination of the shape `initial` (node positions, m).
    pub fn resolve_inclination_limits(&mut self, initial: &[Vec2]) {
        if let Wave::Inclination {
            theta_min,
            theta_max,
            ..
        } = &mut self.wave
        {
            let angles = || initial.windows(2).map(|w| inclination(w[1] - w[0]));
            if theta_min.is_nan() {
                *theta_min = angles().fold(f64::INFINITY, f64::min);
            }
            if theta_max.is_nan() {
                *theta_max = angles().fold(f64::NEG_INFINITY, f64::max);
            }
        }
    }

    /// Steady internal pressure at the lower pin at elevation `y0` (m): the external
    /// pressure there plus the inlet overpressure, Pa.
    pub fn inlet_pressure(&self, y0: f64) -> f64 {
        -self.water_density * self.gravity * y0 + self.flow.inlet_overpressure
    }

    /// Steady internal pressure (Pa) at elevation `y` (m) and pipe length `along` (m)
    /// from a lower pin at elevation `y0` (m).
    pub fn steady_pressure_at(&self, y0: f64, y: f64, along: f64) -> f64 {
        steady_pressure(
            self.inlet_pressure(y0),
            self.mean_density,
            self.gravity,
            self.head_loss,
            y0,
            y,
            along,
        )
    }

    /// Momentum flux of the mean flow, ρ_m U_m² A_i, N.
    pub fn mean_momentum_flux(&self) -> f64 {
        self.mean_density * self.flow.velocity * self.flow.velocity * self.inner_area
    }

    /// Mass flux per unit bore area ρ U = ρ_m U_m (constant by continuity), kg/(m² s).
    pub fn mass_flux(&self) -> f64 {
        self.mean_density * self.flow.velocity
    }

    /// Head loss per unit length J, m/m.
    pub fn head_loss(&self) -> f64 {
        self.head_loss
    }

    /// The inclination limits (θ_min, θ_max) of slug model 2, rad.
    pub fn inclination_limits(&self) -> Option<(f64, f64)> {
        match self.wave {
            Wave::Inclination {
                theta_min,
                theta_max,
                ..
            } => Some((theta_min, theta_max)),
            _ => None,
        }
    }

    /// The flow parameters.
    pub fn flow(&self) -> &Flow {
        &self.flow
    }

    /// Mean density ρ_m, kg/m³.
    pub fn mean_density(&self) -> f64 {
        self.mean_density
    }

    /// Slug wave number k (rad/m) and circular frequency ω (rad/s) of element `j` with
    /// unit tangent `tangent` (None without a density wave).
    pub fn wave_of(&self, tangent: Vec2) -> Option<(f64, f64)> {
        match &self.wave {
            Wave::None => None,
            Wave::Constant { k, omega, .. } => Some((*k, *omega)),
            Wave::Inclination {
                theta_min,
                theta_max,
                l_min,
                l_max,
                velocity,
            } => {
                let ls = inclination_wavelength(
                    inclination(tangent),
                    *theta_min,
                    *theta_max,
                    *l_min,
                    *l_max,
                );
                let k = 2.0 * std::f64::consts::PI / ls;
                Some((k, k * velocity))
            }
        }
    }

    fn phases(&self, j: usize, tangent: Vec2, t: f64, time_trig: (f64, f64)) -> Option<Phases> {
        let (sin_wt, cos_wt) = time_trig;
        match &self.wave {
            Wave::None => None,
            Wave::Constant {
                k, sin_ks, cos_ks, ..
            } => {
                // sin(ks − ωt) = sin ks cos ωt − cos ks sin ωt; cos(ks − ωt) = cos ks cos ωt + sin ks sin ωt.
                let mut p = Phases {
                    inv_k: 1.0 / k,
                    sin: [0.0; 3],
                    cos: [0.0; 3],
                };
                for h in 0..3 {
                    let (s, c) = (sin_ks[2 * j + h], cos_ks[2 * j + h]);
                    p.sin[h] = s * cos_wt - c * sin_wt;
                    p.cos[h] = c * cos_wt + s * sin_wt;
                }
                Some(p)
            }
            Wave::Inclination { .. } => {
                let (k, omega) = self.wave_of(tangent)?;
                // The start's phase, then the midpoint and end by rotating through
                // half an element, k L0 / 2: two sin_cos instead of three.
                let s0 = j as f64 * self.unstretched;
                let (sin0, cos0) = (k * s0 - omega * t).sin_cos();
                let (sin_d, cos_d) = (0.5 * k * self.unstretched).sin_cos();
                let (sin1, cos1) = (sin0 * cos_d + cos0 * sin_d, cos0 * cos_d - sin0 * sin_d);
                let (sin2, cos2) = (sin1 * cos_d + cos1 * sin_d, cos1 * cos_d - sin1 * sin_d);
                Some(Phases {
                    inv_k: 1.0 / k,
                    sin: [sin0, sin1, sin2],
                    cos: [cos0, cos1, cos2],
                })
            }
        }
    }

    /// The least margin of internal over external pressure at the element midpoints of
    /// the shape `pos` (node positions, m), over one period of the slowest slug (24
    /// instants): `(margin Pa, element, time s)`. Negative: the bore pressure falls below
    /// the sea's there.
    pub fn least_pressure_margin(&self, pos: &[Vec2]) -> (f64, usize, f64) {
        let n = pos.len() - 1;
        let tangent: Vec<Vec2> = pos
            .windows(2)
            .map(|w| (w[1] - w[0]) * (1.0 / (w[1] - w[0]).norm()))
            .collect();
        let length: Vec<f64> = pos.windows(2).map(|w| (w[1] - w[0]).norm()).collect();
        let period = match &self.wave {
            Wave::None => 0.0,
            Wave::Constant { omega, .. } => 2.0 * std::f64::consts::PI / omega,
            Wave::Inclination {
                l_max, velocity, ..
            } => l_max / velocity,
        };
        let mut out = vec![ContentsState::default(); n];
        let mut worst = (f64::INFINITY, 0, 0.0);
        for step in 0..24 {
            let t = period * step as f64 / 24.0;
            self.evaluate(t, pos, &tangent, &length, &mut out);
            for (j, c) in out.iter().enumerate() {
                let y = 0.5 * (pos[j].y + pos[j + 1].y);
                let margin = c.pressure + self.water_density * self.gravity * y;
                if margin < worst.0 {
                    worst = (margin, j, t);
                }
            }
        }
        worst
    }

    /// Fills `out` with each element's contents at time `t` (s) for node positions `pos`
    /// (m, N + 1), element unit tangents `tangent` and stretched lengths `length` (m).
    pub fn evaluate(
        &self,
        t: f64,
        pos: &[Vec2],
        tangent: &[Vec2],
        length: &[f64],
        out: &mut [ContentsState],
    ) {
        let n = out.len();
        let (g, ai, l0) = (self.gravity, self.inner_area, self.unstretched);
        let (rho_m, rho_f) = (self.mean_density, self.amplitude);
        let mass_flux = rho_m * self.flow.velocity;
        let time_trig = match &self.wave {
            Wave::Constant { omega, .. } => (omega * t).sin_cos(),
            _ => (0.0, 1.0),
        };
        // From the top down: density, weight, and the fluctuating pressure at each
        // midpoint, the weight per area of the fluctuation in the column above it.
        let mut above = 0.0;
        for j in (0..n).rev() {
            let (density, fluctuation, upper_half) = match self.phases(j, tangent[j], t, time_trig)
            {
                None => (rho_m, 0.0, 0.0),
                // ∫ ρ_f sin(k s − ωt) ds = (ρ_f / k)[cos(k s_a − ωt) − cos(k s_b − ωt)].
                Some(p) => (
                    rho_m + rho_f * p.sin[1],
                    rho_f * p.inv_k * (p.cos[0] - p.cos[2]),
                    rho_f * p.inv_k * (p.cos[1] - p.cos[2]),
                ),
            };
            // dy/ds is constant on an element (s unstretched).
            let dy_ds = (pos[j + 1].y - pos[j].y) / l0;
            let weight = g * ai * (rho_m * l0 + fluctuation);
            out[j] = ContentsState {
                pressure: above + g * dy_ds * upper_half,
                density,
                velocity: mass_flux / density,
                weight,
                mass: if self.flow.in_inertia {
                    weight / g
                } else {
                    0.0
                },
            };
            above += g * dy_ds * fluctuation;
        }
        // From the bottom up: the steady pressure, from the external pressure at the
        // lower pin plus the margin, less the hydrostatic head and the friction loss
        // over the stretched length (eq. 43).
        let p_inlet = self.inlet_pressure(pos[0].y);
        let mut run = 0.0;
        for j in 0..n {
            let y_mid = 0.5 * (pos[j].y + pos[j + 1].y);
            let along = run + 0.5 * length[j];
            out[j].pressure +=
                steady_pressure(p_inlet, rho_m, g, self.head_loss, pos[0].y, y_mid, along);
            run += length[j];
        }
    }
}
