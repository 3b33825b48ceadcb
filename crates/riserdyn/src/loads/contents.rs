//! The internal flow: contents density, velocity, weight and pressure per element
//! (docs/model.md, "Internal flow"; paper eqs. 24-48).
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
//!   element by element (docs/model.md, "Internal flow": the paper's eq. 46 multiplies by an area and
//!   is dimensionally wrong);
//! * the density ρ and velocity U at the midpoint, for the momentum flux ρ U² A_i of the
//!   effective tension (eq. 11).

use crate::loads::axial::PressureTerms;
use crate::loads::bending::turning_angle;
use crate::model::{Contents, Flow, Riser, SlugModel, SlugPhase};
use crate::trig::sin_cos;
use crate::vec2::Vec2;
use std::f64::consts::{FRAC_PI_2, PI};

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

/// An element's unit tangent in the initial shape and its inclination (rad), the
/// reference from which slug model 2 finds the current inclination without `atan2`.
#[derive(Clone, Copy, Debug)]
struct ReferenceTangent {
    tangent: Vec2,
    inclination: f64,
    /// +1 when the element runs towards +x, −1 towards −x: inclination mirrors the
    /// direction angle of an element running towards −x, so it turns the other way.
    sign: f64,
}

impl ReferenceTangent {
    /// The reference of an element of unit tangent `tangent`; None for a vertical one
    /// (its inclination does not follow its turning continuously).
    fn new(tangent: Vec2) -> Option<Self> {
        (tangent.x != 0.0).then(|| Self {
            tangent,
            inclination: inclination(tangent),
            sign: tangent.x.signum(),
        })
    }

    /// The inclination (rad) of unit tangent `tangent`, as [`inclination`] gives it:
    /// the reference inclination plus (or, towards −x, minus) the turning angle φ from
    /// the reference tangent. The direction angle turns by φ exactly; while the sum
    /// stays inside (−π/2, π/2) the element still runs the reference's way in x, so
    /// the sum is its inclination (to rounding: half an ulp of the sum, a few of φ).
    /// Beyond, `atan2`. For the small φ of a riser in service (|φ| ≤ 5.7°) the turning
    /// angle is an exact series ([`turning_angle`]), several times cheaper than
    /// `atan2`; larger φ fall back to `atan2` inside it.
    fn inclination_of(&self, tangent: Vec2) -> f64 {
        let theta = self.inclination + self.sign * turning_angle(self.tangent, tangent);
        if theta.abs() < FRAC_PI_2 {
            theta
        } else {
            inclination(tangent)
        }
    }
}

/// The density wave's phase functions on one element: sin and cos of k s − ω t at the
/// element's start, midpoint and end.
#[derive(Clone, Copy, Debug, Default)]
struct Phases {
    /// Wave number k, rad/m.
    k: f64,
    /// 1/k, m/rad.
    inv_k: f64,
    sin: [f64; 3],
    cos: [f64; 3],
}

/// Elements per block of [`InternalFlow::evaluate`]: the phases of a block are found
/// first, stage by stage over the whole block, then the block's weights and pressures.
/// Each stage is a long chain of dependent operations per element (slug model 2:
/// inclination, a division for k, sin_cos); run element after element the chains
/// hardly overlap, run as a stage over many elements they do (T5 ran a fifth faster).
const BLOCK: usize = 32;

/// How the wave number is found for each element.
#[derive(Clone, Debug)]
enum Wave {
    /// No density wave (constant density).
    None,
    /// One wave number; sin, cos of k s at each node and midpoint precomputed
    /// (start, mid, end of element j at `2j`, `2j+1`, `2j+2`, s the unstretched arc
    /// length of the mesh).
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
        /// Per element, the initial tangent, set with the limits by
        /// [`InternalFlow::resolve_inclination_limits`] (empty before: `atan2` then;
        /// None for a vertical element).
        reference: Vec<Option<ReferenceTangent>>,
        /// The phase law.
        phase: SlugPhase,
        /// [`SlugPhase::Integrated`]: the one slug frequency ω = k_0 U_m (rad/s) of the
        /// lowest element in the initial shape, set with the limits (NaN before).
        omega: f64,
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
    /// Unstretched element lengths, m.
    unstretched: Vec<f64>,
    /// Unstretched arc length of each node from the lower pin, m.
    arc_length: Vec<f64>,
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
        let (l0, arc) = (riser.element_lengths(), riser.node_arc_lengths());
        let wave = match contents {
            Contents::None => return None,
            Contents::Steady { .. } => Wave::None,
            Contents::Slug {
                model: SlugModel::Constant { wavelength },
                ..
            } => {
                let k = 2.0 * std::f64::consts::PI / wavelength;
                // Each node, then the midpoint of the element it starts.
                let (sin_ks, cos_ks) = arc
                    .iter()
                    .zip(l0.iter().map(Some).chain([None]))
                    .flat_map(|(&s, l)| std::iter::once(s).chain(l.map(|l| s + 0.5 * l)))
                    .map(|s| (k * s).sin_cos())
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
                        phase,
                    },
                ..
            } => Wave::Inclination {
                theta_min: inclination_min.unwrap_or(f64::NAN),
                theta_max: inclination_max.unwrap_or(f64::NAN),
                l_min: *wavelength_min,
                l_max: *wavelength_max,
                velocity: flow.velocity,
                reference: Vec::new(),
                phase: *phase,
                omega: f64::NAN,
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
            arc_length: arc,
            wave,
        })
    }

    /// Sets slug model 2's inclination limits not given in the case to the least and
    /// greatest element inclination of the shape `initial` (node positions, m), and
    /// keeps that shape's element tangents as the references from which
    /// [`evaluate`](Self::evaluate) finds the current inclinations (a fixed setting:
    /// the result is the same to rounding from any reference, only cheaper from a near
    /// one).
    pub fn resolve_inclination_limits(&mut self, initial: &[Vec2]) {
        if let Wave::Inclination {
            theta_min,
            theta_max,
            l_min,
            l_max,
            velocity,
            reference,
            omega,
            ..
        } = &mut self.wave
        {
            // The unit tangent as the force evaluation computes it.
            *reference = initial
                .windows(2)
                .map(|w| {
                    let d = w[1] - w[0];
                    ReferenceTangent::new(d * (1.0 / d.norm()))
                })
                .collect();
            let angles = || initial.windows(2).map(|w| inclination(w[1] - w[0]));
            if theta_min.is_nan() {
                *theta_min = angles().fold(f64::INFINITY, f64::min);
            }
            if theta_max.is_nan() {
                *theta_max = angles().fold(f64::NEG_INFINITY, f64::max);
            }
            if let Some(first) = angles().next() {
                let ls = inclination_wavelength(first, *theta_min, *theta_max, *l_min, *l_max);
                *omega = 2.0 * PI / ls * *velocity;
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

    /// Slug wave number k (rad/m) and circular frequency ω (rad/s) of an element with
    /// unit tangent `tangent` (None without a density wave). For model 2 this takes the
    /// inclination from `atan2`; [`evaluate`](Self::evaluate) finds the same, to
    /// rounding, from the element's initial tangent.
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
                phase,
                omega,
                ..
            } => {
                let ls = inclination_wavelength(
                    inclination(tangent),
                    *theta_min,
                    *theta_max,
                    *l_min,
                    *l_max,
                );
                let k = 2.0 * std::f64::consts::PI / ls;
                Some((
                    k,
                    match phase {
                        SlugPhase::Paper => k * velocity,
                        SlugPhase::Integrated => *omega,
                    },
                ))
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
        match &self.wave {
            Wave::None => self.fill(pos, length, out, None::<fn(usize, &mut [Phases])>),
            Wave::Constant {
                k,
                omega,
                sin_ks,
                cos_ks,
            } => {
                let (sin_wt, cos_wt) = (omega * t).sin_cos();
                let (k, inv_k) = (*k, 1.0 / k);
                let (sin_ks, cos_ks) = (&sin_ks[..2 * n + 1], &cos_ks[..2 * n + 1]);
                let phases = |lo: usize, block: &mut [Phases]| {
                    for (j, p) in (lo..).zip(block.iter_mut()) {
                        // sin(ks − ωt) = sin ks cos ωt − cos ks sin ωt;
                        // cos(ks − ωt) = cos ks cos ωt + sin ks sin ωt.
                        let (sin_ks, cos_ks) =
                            (&sin_ks[2 * j..2 * j + 3], &cos_ks[2 * j..2 * j + 3]);
                        *p = Phases {
                            k,
                            inv_k,
                            sin: [0, 1, 2].map(|h| sin_ks[h] * cos_wt - cos_ks[h] * sin_wt),
                            cos: [0, 1, 2].map(|h| cos_ks[h] * cos_wt + sin_ks[h] * sin_wt),
                        };
                    }
                };
                self.fill(pos, length, out, Some(phases))
            }
            Wave::Inclination {
                theta_min,
                theta_max,
                l_min,
                l_max,
                velocity,
                reference,
                phase,
                omega,
            } => {
                let tangent = &tangent[..n];
                let (l0, arc) = (&self.unstretched[..n], &self.arc_length[..n]);
                let (th_min, th_max) = (*theta_min, *theta_max);
                // Eq. 28 as L_s = (θ − θ_max) · slope + L_s_min: one division per call.
                let slope = (l_max - l_min) / (th_min - th_max);
                // Element j's wave number and its inverse, from its current inclination.
                let wave_number = |j: usize, tj: Vec2| {
                    let theta = match reference.get(j) {
                        Some(Some(r)) => r.inclination_of(tj),
                        _ => inclination(tj),
                    };
                    let ls = (theta.clamp(th_min, th_max) - th_max) * slope + l_min;
                    (2.0 * PI / ls, ls * (0.5 / PI))
                };
                // Integrated phase: each element's (k, 1/k) and Φ at its start, ∫ k ds
                // from the lower pin, so every wave number is found first (from the bottom
                // up), once.
                let integrated: Vec<(f64, f64, f64)> = match phase {
                    SlugPhase::Paper => Vec::new(),
                    SlugPhase::Integrated => {
                        let mut at = 0.0;
                        (0..n)
                            .map(|j| {
                                let (k, inv_k) = wave_number(j, tangent[j]);
                                let start = at;
                                at += k * l0[j];
                                (k, inv_k, start)
                            })
                            .collect()
                    }
                };
                // The phase at element j's start, of wave number k.
                let start_phase = |j: usize, k: f64| match phase {
                    SlugPhase::Paper => k * arc[j] - k * velocity * t,
                    SlugPhase::Integrated => integrated[j].2 - omega * t,
                };
                let phases = |lo: usize, block: &mut [Phases]| {
                    // Stage 1: each element's wave number from its current inclination
                    // (integrated: already found).
                    let tangent = &tangent[lo..lo + block.len()];
                    for ((j, p), &tj) in (lo..).zip(block.iter_mut()).zip(tangent) {
                        (p.k, p.inv_k) = match integrated.get(j) {
                            Some(&(k, inv_k, _)) => (k, inv_k),
                            None => wave_number(j, tj),
                        };
                    }
                    // Stage 2: the start's phase, then the midpoint and end by rotating
                    // through half an element, k L0 / 2: two sin_cos instead of three.
                    for (j, p) in (lo..).zip(block.iter_mut()) {
                        let k = p.k;
                        let (sin0, cos0) = sin_cos(start_phase(j, k));
                        let (sin_d, cos_d) = sin_cos(0.5 * k * l0[j]);
                        let (sin1, cos1) =
                            (sin0 * cos_d + cos0 * sin_d, cos0 * cos_d - sin0 * sin_d);
                        let (sin2, cos2) =
                            (sin1 * cos_d + cos1 * sin_d, cos1 * cos_d - sin1 * sin_d);
                        (p.sin, p.cos) = ([sin0, sin1, sin2], [cos0, cos1, cos2]);
                    }
                };
                self.fill(pos, length, out, Some(phases))
            }
        }
    }

    /// [`evaluate`](Self::evaluate) with the density wave's phases: `phases(lo, block)`
    /// fills `block[i]` with those of element `lo + i` (None: constant density). Inlined
    /// into each wave model's call, so each model's loops are compiled apart with no
    /// per-element dispatch.
    #[inline(always)]
    fn fill(
        &self,
        pos: &[Vec2],
        length: &[f64],
        out: &mut [ContentsState],
        phases: Option<impl Fn(usize, &mut [Phases])>,
    ) {
        let n = out.len();
        let (pos, length, l0) = (&pos[..=n], &length[..n], &self.unstretched[..n]);
        let (g, ai) = (self.gravity, self.inner_area);
        let inv_g = 1.0 / g;
        let (rho_m, rho_f) = (self.mean_density, self.amplitude);
        let mass_flux = rho_m * self.flow.velocity;
        // From the top down, a block at a time: density, weight, and the fluctuating
        // pressure at each midpoint, the weight per area of the fluctuation in the column
        // above it.
        let mut block = [Phases::default(); BLOCK];
        let mut above = 0.0;
        let mut hi = n;
        while hi > 0 {
            let lo = hi.saturating_sub(BLOCK);
            let block = &mut block[..hi - lo];
            if let Some(phases) = &phases {
                phases(lo, block);
            }
            for j in (lo..hi).rev() {
                let (density, fluctuation, upper_half) = match phases {
                    None => (rho_m, 0.0, 0.0),
                    // ∫ ρ_f sin(k s − ωt) ds = (ρ_f / k)[cos(k s_a − ωt) − cos(k s_b − ωt)].
                    Some(_) => {
                        let p = &block[j - lo];
                        (
                            rho_m + rho_f * p.sin[1],
                            rho_f * p.inv_k * (p.cos[0] - p.cos[2]),
                            rho_f * p.inv_k * (p.cos[1] - p.cos[2]),
                        )
                    }
                };
                // dy/ds is constant on an element (s unstretched).
                let dy_ds = (pos[j + 1].y - pos[j].y) / l0[j];
                let weight = g * ai * (rho_m * l0[j] + fluctuation);
                out[j] = ContentsState {
                    pressure: above + g * dy_ds * upper_half,
                    density,
                    velocity: mass_flux / density,
                    weight,
                    mass: if self.flow.in_inertia {
                        weight * inv_g
                    } else {
                        0.0
                    },
                };
                above += g * dy_ds * fluctuation;
            }
            hi = lo;
        }
        // From the bottom up: the steady pressure, from the external pressure at the
        // lower pin plus the margin, less the hydrostatic head and the friction loss
        // over the stretched length (eq. 43).
        let p_inlet = self.inlet_pressure(pos[0].y);
        let mut run = 0.0;
        for ((c, w), &l) in out.iter_mut().zip(pos.windows(2)).zip(length) {
            let y_mid = 0.5 * (w[0].y + w[1].y);
            let along = run + 0.5 * l;
            c.pressure +=
                steady_pressure(p_inlet, rho_m, g, self.head_loss, pos[0].y, y_mid, along);
            run += l;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{AxialDamping, Contents, Flow, Mesh, Riser, SlugModel, SlugPhase};

    /// Unit vector at direction angle `a` (rad).
    fn unit(a: f64) -> Vec2 {
        Vec2::new(a.cos(), a.sin())
    }

    #[test]
    fn inclination_from_a_reference_matches_atan2() {
        let turns = [
            0.0, 1e-9, -3e-7, 1e-4, -2e-3, 0.013, -0.049, 0.09, -0.099, 0.3, -0.7, 1.6, -2.5,
        ];
        for i in -314..=314 {
            let a0 = i as f64 * 0.01;
            let Some(r) = ReferenceTangent::new(unit(a0)) else {
                continue;
            };
            for phi in turns {
                let t = unit(a0 + phi);
                let (ours, exact) = (r.inclination_of(t), inclination(t));
                // Half an ulp of the sum, a few of φ, and the rounding of the vectors.
                let tol = 4.0 * f64::EPSILON * (r.inclination.abs() + phi.abs() + exact.abs());
                assert!(
                    (ours - exact).abs() <= tol,
                    "a0 {a0}, φ {phi}: {ours} vs {exact}"
                );
            }
        }
        assert!(ReferenceTangent::new(Vec2::new(0.0, 1.0)).is_none());
    }

    /// Slug model 2 on a 1400 m, 80-element riser with the given inclination limits.
    fn model_2(limits: Option<(f64, f64)>) -> (Contents, Riser) {
        model_2_phase(limits, SlugPhase::Paper)
    }

    fn model_2_phase(limits: Option<(f64, f64)>, phase: SlugPhase) -> (Contents, Riser) {
        let contents = Contents::Slug {
            liquid_density: 900.0,
            gas_density: 500.0,
            model: SlugModel::Inclination {
                wavelength_min: 2.44,
                wavelength_max: 10.5,
                inclination_min: limits.map(|l| l.0),
                inclination_max: limits.map(|l| l.1),
                phase,
            },
            flow: Flow {
                velocity: 6.0,
                inlet_overpressure: 1e6,
                roughness: 4.5e-5,
                in_inertia: true,
                coriolis: false,
            },
        };
        let riser = Riser {
            length: 1400.0,
            mesh: Mesh::Uniform { elements: 80 },
            outer_diameter: 0.396,
            inner_diameter: 0.305,
            mass_per_length: 165.0,
            axial_stiffness: 5e8,
            bending_stiffness: 1.208e5,
            poisson_ratio: 0.5,
            damping: AxialDamping::ElementRatio { damping_ratio: 0.2 },
            drag_coefficient: 1.0,
            added_mass_coefficient: 1.0,
        };
        (contents, riser)
    }

    #[test]
    fn contents_from_reference_tangents_match_atan2() {
        // A sagging shape, and the same moved by a few metres (elements turned by up to
        // a few degrees, beyond the series of the turning angle at the sharpest bends).
        let shape = |bend: f64| -> Vec<Vec2> {
            (0..=80)
                .map(|i| {
                    let s = i as f64 / 80.0;
                    Vec2::new(1200.0 * s, -555.0 + 550.0 * s * s + bend * (9.0 * s).sin())
                })
                .collect()
        };
        let (initial, moved) = (shape(0.0), shape(6.0));
        let (contents, riser) = model_2(Some((-0.2, 1.2)));
        let plain = InternalFlow::new(&contents, &riser, 1024.0, 9.81).unwrap();
        let mut referenced = plain.clone();
        referenced.resolve_inclination_limits(&initial);
        assert_eq!(referenced.inclination_limits(), Some((-0.2, 1.2)));
        let tangent: Vec<Vec2> = moved
            .windows(2)
            .map(|w| (w[1] - w[0]) * (1.0 / (w[1] - w[0]).norm()))
            .collect();
        let length: Vec<f64> = moved.windows(2).map(|w| (w[1] - w[0]).norm()).collect();
        let mut a = vec![ContentsState::default(); 80];
        let mut b = a.clone();
        for t in [0.0, 3.7, 123.4] {
            plain.evaluate(t, &moved, &tangent, &length, &mut a);
            referenced.evaluate(t, &moved, &tangent, &length, &mut b);
            for (a, b) in a.iter().zip(&b) {
                // The phase k s − ω t is thousands of radians: an ulp of the inclination
                // moves the density by ~1e-13 of itself.
                assert!((a.density - b.density).abs() <= 1e-11 * a.density);
                assert!((a.weight - b.weight).abs() <= 1e-11 * a.weight.abs());
                assert!((a.pressure - b.pressure).abs() <= 1e-11 * a.pressure.abs());
            }
        }
    }

    /// Unit tangents and lengths of a shape's elements.
    fn geometry(shape: &[Vec2]) -> (Vec<Vec2>, Vec<f64>) {
        let t = shape
            .windows(2)
            .map(|w| (w[1] - w[0]) * (1.0 / (w[1] - w[0]).norm()))
            .collect();
        (t, shape.windows(2).map(|w| (w[1] - w[0]).norm()).collect())
    }

    #[test]
    fn integrated_phase_is_the_papers_where_the_inclination_is_one() {
        // A straight riser 1400 m long at 0.5 rad, unstretched: one k everywhere, so
        // ∫ k ds = k s and ω = k U_m, as in the paper's law.
        let a = 0.5_f64;
        let shape: Vec<Vec2> = (0..=80)
            .map(|i| Vec2::new(a.cos(), a.sin()) * (17.5 * i as f64))
            .collect();
        let (tangent, length) = geometry(&shape);
        let flow = |phase| {
            let (contents, riser) = model_2_phase(Some((-0.2, 1.2)), phase);
            let mut f = InternalFlow::new(&contents, &riser, 1024.0, 9.81).unwrap();
            f.resolve_inclination_limits(&shape);
            f
        };
        let (paper, integrated) = (flow(SlugPhase::Paper), flow(SlugPhase::Integrated));
        let mut x = vec![ContentsState::default(); 80];
        let mut y = x.clone();
        for t in [0.0, 1.3, 77.7] {
            paper.evaluate(t, &shape, &tangent, &length, &mut x);
            integrated.evaluate(t, &shape, &tangent, &length, &mut y);
            for (p, q) in x.iter().zip(&y) {
                assert!((p.density - q.density).abs() <= 1e-9 * p.density);
                assert!((p.weight - q.weight).abs() <= 1e-9 * p.weight.abs());
            }
        }
    }

    #[test]
    fn integrated_phase_weights_a_continuous_wave_exactly() {
        // Two straight parts of 40 elements, at 0.1 and 0.9 rad: k_1 on the first, k_2 on
        // the second. The integrated wave sin(Φ(s) − ωt) with Φ continuous at the kink
        // s_k: each element's contents weight is g A_i times ∫ ρ ds of that wave
        // (closed form), and the wave is continuous across the kink.
        let (a1, a2, l) = (0.1_f64, 0.9_f64, 17.5);
        let mut shape = vec![Vec2::ZERO];
        for i in 0..80 {
            let a = if i < 40 { a1 } else { a2 };
            shape.push(shape[i] + Vec2::new(a.cos(), a.sin()) * l);
        }
        let (tangent, length) = geometry(&shape);
        let (contents, riser) = model_2_phase(Some((0.1, 0.9)), SlugPhase::Integrated);
        let mut f = InternalFlow::new(&contents, &riser, 1024.0, 9.81).unwrap();
        f.resolve_inclination_limits(&shape);
        let Contents::Slug {
            liquid_density,
            gas_density,
            flow,
            ..
        } = &contents
        else {
            unreachable!()
        };
        let (rho_m, rho_f) = (
            0.5 * (liquid_density + gas_density),
            0.5 * (liquid_density - gas_density),
        );
        // L_s = 10.5 m at the flattest (0.1 rad), 2.44 m at the steepest (0.9 rad).
        let (k1, k2) = (2.0 * PI / 10.5, 2.0 * PI / 2.44);
        let omega = k1 * flow.velocity;
        let sk = 40.0 * l;
        let phi = |s: f64| {
            if s <= sk {
                k1 * s
            } else {
                k1 * sk + k2 * (s - sk)
            }
        };
        let area = riser.inner_area();
        let mut out = vec![ContentsState::default(); 80];
        for t in [0.0, 2.1, 55.5] {
            f.evaluate(t, &shape, &tangent, &length, &mut out);
            for (j, c) in out.iter().enumerate() {
                let (sa, sb) = (j as f64 * l, (j + 1) as f64 * l);
                let k = if j < 40 { k1 } else { k2 };
                let exact = 9.81
                    * area
                    * (rho_m * l
                        + rho_f / k * ((phi(sa) - omega * t).cos() - (phi(sb) - omega * t).cos()));
                assert!(
                    (c.weight - exact).abs() <= 1e-7 * exact.abs(),
                    "element {j}: {} vs {exact}",
                    c.weight
                );
                let mid = rho_m + rho_f * (phi(0.5 * (sa + sb)) - omega * t).sin();
                assert!((c.density - mid).abs() <= 1e-9 * mid, "element {j}");
            }
        }
    }
}
