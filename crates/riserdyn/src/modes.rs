//! Natural frequencies and mode shapes of the riser about a static equilibrium: the
//! undamped generalised eigenproblem K φ = ω² M φ on the free nodes' degrees of freedom.
//!
//! K is the analytic tangent stiffness ([`crate::stiffness`]) at the static state, a band
//! matrix (a node couples to the nodes up to two away). Its only non-symmetric part comes
//! from the change of the effective tension with the elevation through the pressures
//! (zero for ν = 0.5, below 1e-4 of K's largest entry for the paper's riser with ν = 0);
//! we solve with the symmetric part (K + Kᵀ)/2 and report the relative size of the skew
//! part. M is the nodal mass matrix of the model: pipe, contents at their mean density
//! when they move with the pipe, and the normal added mass. M is block diagonal with
//! positive definite 2×2 blocks, so with M = L Lᵀ (block Cholesky) the problem becomes
//! the standard symmetric L⁻¹ K L⁻ᵀ y = ω² y, whose matrix keeps K's band; its lowest
//! eigenpairs come from Sturm bisection and inverse iteration ([`crate::eigen`]) in
//! O(N) per mode; φ = L⁻ᵀ y.

use crate::assembly::{RiserSystem, Workspace};
use crate::eigen::{EigenError, SymmetricBand};
use crate::model::Case;
use crate::statics::static_case;
use crate::stiffness::{free_tangent_stiffness, FREE_NODE_BANDWIDTH};
use crate::vec2::Vec2;

/// Natural modes, lowest first.
#[derive(Clone, Debug, PartialEq)]
pub struct Modes {
    /// Natural frequencies, Hz.
    pub frequencies: Vec<f64>,
    /// Mode shapes: the displacement of every node (pins zero), scaled to a largest
    /// nodal displacement of 1 m.
    pub shapes: Vec<Vec<Vec2>>,
    /// Modal mass φᵀ M φ of each shape as scaled, kg.
    pub modal_masses: Vec<f64>,
    /// Share of each mode's kinetic energy in motion along the riser (0: transverse,
    /// 1: axial); see [`axial_share`].
    pub axial_shares: Vec<f64>,
    /// Largest |K − Kᵀ|/2 relative to the largest |K| (the part left out).
    pub asymmetry: f64,
}

impl Modes {
    /// The lowest `count` of these modes.
    pub fn lowest(&self, count: usize) -> Modes {
        let k = count.min(self.frequencies.len());
        Modes {
            frequencies: self.frequencies[..k].to_vec(),
            shapes: self.shapes[..k].to_vec(),
            modal_masses: self.modal_masses[..k].to_vec(),
            axial_shares: self.axial_shares[..k].to_vec(),
            asymmetry: self.asymmetry,
        }
    }
}

/// Why the modal analysis failed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ModesError {
    /// The eigensolver failed.
    #[error("the eigensolver failed: {0}")]
    Eigen(#[from] EigenError),
    /// A negative eigenvalue: the state is not a stable equilibrium.
    #[error("mode {index} has ω² = {omega2:.3e} rad²/s² < 0: the configuration is not a stable equilibrium")]
    Unstable {
        /// Mode index (0 = lowest).
        index: usize,
        /// The eigenvalue, rad²/s².
        omega2: f64,
    },
}

/// The lowest `count` natural modes of `case` about the static configuration `pos`
/// (node positions, m).
pub fn natural_modes(case: &Case, pos: &[Vec2], count: usize) -> Result<Modes, ModesError> {
    modes_up_to(case, pos, count, f64::INFINITY)
}

/// The natural modes of `case` about `pos` below `frequency` (Hz), at most `count`.
pub fn modes_up_to(
    case: &Case,
    pos: &[Vec2],
    count: usize,
    frequency: f64,
) -> Result<Modes, ModesError> {
    let case = static_case(case);
    let system = RiserSystem::new(&case, pos);
    let n = system.elements();
    let k = free_tangent_stiffness(&system, pos, 0.0);
    let m = k.order();
    let b = FREE_NODE_BANDWIDTH;
    let mut ws = Workspace::new(n);
    system.evaluate(0.0, pos, &vec![Vec2::ZERO; n + 1], &mut ws);
    // Block Cholesky of each free node's mass: [[a, b], [b, c]] = L Lᵀ, L lower.
    let chol: Vec<[f64; 3]> = (1..n)
        .map(|i| {
            let s = ws.mass[i];
            let l11 = s.xx.sqrt();
            let l21 = s.xy / l11;
            [l11, l21, (s.yy - l21 * l21).sqrt()]
        })
        .collect();
    // z = L⁻¹ [u0, u1] for node p's pair (forward substitution with L).
    let forward = |p: usize, u0: f64, u1: f64| {
        let l = &chol[p];
        let z0 = u0 / l[0];
        (z0, (u1 - l[1] * z0) / l[2])
    };
    // x = L⁻ᵀ y for node p's pair: solve [[l11, l21], [0, l22]] x = y.
    let back = |p: usize, y0: f64, y1: f64| {
        let l = &chol[p];
        let x1 = y1 / l[2];
        ((y0 - l[1] * x1) / l[0], x1)
    };
    // A = L⁻¹ K_sym L⁻ᵀ, block by block: A_pq = L_p⁻¹ K_pq L_q⁻ᵀ for nodes p, q at
    // most two apart.
    let ks = |i: usize, j: usize| 0.5 * (k.get(i, j) + k.get(j, i));
    let mut a = SymmetricBand::zeros(m, b);
    for p in 0..m / 2 {
        for q in p.saturating_sub(2)..=p {
            // K_pq L_q⁻ᵀ = (L_q⁻¹ K_pqᵀ)ᵀ, row by row of K_pq.
            let rows = [0, 1].map(|r| forward(q, ks(2 * p + r, 2 * q), ks(2 * p + r, 2 * q + 1)));
            // Then L_p⁻¹ on each column.
            for c in 0..2 {
                let (top, bottom) =
                    forward(p, [rows[0].0, rows[0].1][c], [rows[1].0, rows[1].1][c]);
                if 2 * q + c <= 2 * p {
                    a.set(2 * p, 2 * q + c, top);
                }
                a.set(2 * p + 1, 2 * q + c, bottom);
            }
        }
    }
    let limit = (2.0 * std::f64::consts::PI * frequency).powi(2);
    let pairs = a.eigenpairs(count.min(m), limit)?;
    let mut modal_masses = Vec::with_capacity(pairs.len());
    let mut frequencies = Vec::with_capacity(pairs.len());
    let mut shapes = Vec::with_capacity(pairs.len());
    let mut axial_shares = Vec::with_capacity(pairs.len());
    for (index, (omega2, y)) in pairs.into_iter().enumerate() {
        if omega2 < 0.0 {
            return Err(ModesError::Unstable { index, omega2 });
        }
        frequencies.push(omega2.sqrt() / (2.0 * std::f64::consts::PI));
        let mut shape = vec![Vec2::ZERO; n + 1];
        for p in 0..chol.len() {
            let (x0, x1) = back(p, y[2 * p], y[2 * p + 1]);
            shape[p + 1] = Vec2::new(x0, x1);
        }
        let largest = shape.iter().map(|v| v.norm()).fold(0.0, f64::max);
        // Sign: the largest component positive, so shapes are reproducible.
        let pivot = shape
            .iter()
            .max_by(|a, b| a.norm().total_cmp(&b.norm()))
            .copied()
            .unwrap_or_default();
        let sign = if pivot.x.abs() >= pivot.y.abs() {
            pivot.x.signum()
        } else {
            pivot.y.signum()
        };
        shape.iter_mut().for_each(|v| *v = *v * (sign / largest));
        modal_masses.push((1..n).map(|i| shape[i].dot(ws.mass[i].mul(shape[i]))).sum());
        axial_shares.push(axial_share(&shape, pos, &ws.mass));
        shapes.push(shape);
    }
    let (mut skew, mut largest) = (0.0_f64, 0.0_f64);
    for i in 0..m {
        for j in i.saturating_sub(b)..=(i + b).min(m - 1) {
            skew = skew.max(0.5 * (k.get(i, j) - k.get(j, i)).abs());
            largest = largest.max(k.get(i, j).abs());
        }
    }
    Ok(Modes {
        frequencies,
        shapes,
        modal_masses,
        axial_shares,
        asymmetry: if largest > 0.0 { skew / largest } else { 0.0 },
    })
}

/// The share of a mode's kinetic energy in motion along the riser: each free node's
/// displacement φ_i split into its part along the node's tangent t_i (the mean of its two
/// elements' directions in `pos`) and the rest, Σ (φ_i·t_i)² t_iᵀM_i t_i over
/// Σ φ_iᵀ M_i φ_i with the nodal mass matrices M_i (kg). The mass of the model is
/// diagonal in (t, n) (pipe and contents alike in every direction, added mass normal
/// only), so the two parts add up to the mode's kinetic energy.
pub fn axial_share(shape: &[Vec2], pos: &[Vec2], mass: &[crate::assembly::Sym2]) -> f64 {
    let n = pos.len() - 1;
    let (mut along, mut total) = (0.0, 0.0);
    for i in 1..n {
        let t = (pos[i + 1] - pos[i - 1]) * (1.0 / (pos[i + 1] - pos[i - 1]).norm());
        let a = shape[i].dot(t);
        along += a * a * t.dot(mass[i].mul(t));
        total += shape[i].dot(mass[i].mul(shape[i]));
    }
    if total > 0.0 {
        along / total
    } else {
        0.0
    }
}

/// How strongly a periodic load drives one mode.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Participation {
    /// Mode index (0 = lowest).
    pub mode: usize,
    /// Its natural frequency, Hz.
    pub frequency: f64,
    /// Amplitude of the generalised force φᵀF̂ of the load's component at the forcing
    /// frequency, for the mode normalised to unit modal mass, N/√kg.
    pub modal_force: f64,
    /// The undamped modal response to it, |φᵀF̂| / |ω_n² − ω²|, times the mode's axial
    /// participation: the largest effective-tension amplitude the mode carries, N
    /// (unbounded at exact resonance, where damping would set it).
    pub tension_response: f64,
    /// The mode's axial participation: the largest element effective-tension change per
    /// unit mass-normalised modal coordinate, N/(m √kg).
    pub axial_participation: f64,
}

/// The modes' participation in the slug load of `case` (slug model 1) at its slug
/// frequency U_m / L_s, about the static configuration `pos`: the nodal force of the
/// density wave (weight, pressure and momentum terms) less that of the mean contents,
/// sampled over one slug period at rest, its Fourier component F̂ at the slug frequency
/// projected on each mass-normalised mode. Ranked by `modal_force`, largest first.
/// `None` unless the case has slug flow of constant wavelength.
pub fn slug_participation(case: &Case, pos: &[Vec2], modes: &Modes) -> Option<Vec<Participation>> {
    let crate::model::Contents::Slug {
        model: crate::model::SlugModel::Constant { wavelength },
        flow,
        ..
    } = &case.contents
    else {
        return None;
    };
    let f_slug = flow.velocity / wavelength;
    if f_slug <= 0.0 {
        return None;
    }
    let mut still = case.clone();
    still.waves = None;
    let slug_system = RiserSystem::new(&still, pos);
    let mean_system = RiserSystem::new(&static_case(case), pos);
    let n = slug_system.elements();
    let zero = vec![Vec2::ZERO; n + 1];
    let mut ws = Workspace::new(n);
    mean_system.evaluate(0.0, pos, &zero, &mut ws);
    let mean_force = ws.force.clone();
    let samples = 64;
    let period = 1.0 / f_slug;
    let (mut re, mut im) = (vec![Vec2::ZERO; n + 1], vec![Vec2::ZERO; n + 1]);
    for k in 0..samples {
        let t = period * k as f64 / samples as f64;
        slug_system.evaluate(t, pos, &zero, &mut ws);
        let w = 2.0 * std::f64::consts::PI * k as f64 / samples as f64;
        for i in 1..n {
            let d = ws.force[i] - mean_force[i];
            re[i] += d * (2.0 * w.cos() / samples as f64);
            im[i] -= d * (2.0 * w.sin() / samples as f64);
        }
    }
    let r = &case.riser;
    let l0 = slug_system.unstretched();
    let omega = 2.0 * std::f64::consts::PI * f_slug;
    let mut out: Vec<Participation> = modes
        .shapes
        .iter()
        .enumerate()
        .map(|(mode, shape)| {
            let norm = 1.0 / modes.modal_masses[mode].sqrt();
            let (fr, fi) = (1..n).fold((0.0, 0.0), |(a, b), i| {
                (
                    a + shape[i].dot(re[i]) * norm,
                    b + shape[i].dot(im[i]) * norm,
                )
            });
            let modal_force = fr.hypot(fi);
            let axial = (0..n)
                .map(|j| {
                    let t = (pos[j + 1] - pos[j]) * (1.0 / (pos[j + 1] - pos[j]).norm());
                    (r.axial_stiffness / l0[j] * t.dot(shape[j + 1] - shape[j]) * norm).abs()
                })
                .fold(0.0, f64::max);
            let wn = 2.0 * std::f64::consts::PI * modes.frequencies[mode];
            Participation {
                mode,
                frequency: modes.frequencies[mode],
                modal_force,
                tension_response: modal_force / (wn * wn - omega * omega).abs() * axial,
                axial_participation: axial,
            }
        })
        .collect();
    out.sort_by(|a, b| b.modal_force.total_cmp(&a.modal_force));
    Some(out)
}
