//! Natural frequencies and mode shapes of the riser about a static equilibrium: the
//! undamped generalised eigenproblem K φ = ω² M φ on the free nodes' degrees of freedom.
//!
//! K is the analytic tangent stiffness ([`crate::stiffness`]) at the static state. Its
//! only non-symmetric part comes from the change of the effective tension with the
//! elevation through the pressures (zero for ν = 0.5, below 1e-4 of K's largest entry for
//! the paper's riser with ν = 0); we solve with the symmetric part (K + Kᵀ)/2 and report
//! the relative size of the skew part. M is the nodal mass matrix of the model: pipe,
//! contents at their mean density when they move with the pipe, and the normal added
//! mass. M is block diagonal with positive definite 2×2 blocks, so with M = L Lᵀ
//! (block Cholesky) the problem becomes the standard symmetric L⁻¹ K L⁻ᵀ y = ω² y,
//! solved by faer's self-adjoint eigensolver; φ = L⁻ᵀ y.

use faer::{Mat, Side};

use crate::assembly::{RiserSystem, Workspace};
use crate::model::Case;
use crate::statics::static_case;
use crate::stiffness::{free_dofs, tangent_stiffness};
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
    /// Largest |K − Kᵀ|/2 relative to the largest |K| (the part left out).
    pub asymmetry: f64,
}

/// Why the modal analysis failed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ModesError {
    /// The eigensolver did not converge.
    #[error("the eigensolver did not converge")]
    Eigen,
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
    let case = static_case(case);
    let system = RiserSystem::new(&case, pos);
    let n = system.elements();
    let full = tangent_stiffness(&system, pos, 0.0);
    let dofs = free_dofs(n);
    let k = full.restrict(&dofs);
    let m = dofs.len();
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
    // x = L⁻ᵀ y for one node's pair: solve [[l11, l21], [0, l22]] x = y.
    let back = |l: &[f64; 3], y0: f64, y1: f64| {
        let x1 = y1 / l[2];
        ((y0 - l[1] * x1) / l[0], x1)
    };
    // A = L⁻¹ K_sym L⁻ᵀ: columns of K L⁻ᵀ first, then rows by L⁻¹.
    let ks = |i: usize, j: usize| 0.5 * (k.get(i, j) + k.get(j, i));
    let mut kl = Mat::<f64>::zeros(m, m);
    for i in 0..m {
        for p in 0..m / 2 {
            // Row i of K times L⁻ᵀ restricted to node p's two columns.
            let (a0, a1) = (ks(i, 2 * p), ks(i, 2 * p + 1));
            let l = &chol[p];
            // (K L⁻ᵀ)_{i, 2p..} = [a0, a1] L⁻ᵀ: solve Lᵀ-transposed, i.e. z L = [a0, a1] ...
            // [a0 a1] L⁻ᵀ = (L⁻¹ [a0 a1]ᵀ)ᵀ: forward substitution with L.
            let z0 = a0 / l[0];
            let z1 = (a1 - l[1] * z0) / l[2];
            kl[(i, 2 * p)] = z0;
            kl[(i, 2 * p + 1)] = z1;
        }
    }
    let mut a = Mat::<f64>::zeros(m, m);
    for j in 0..m {
        for p in 0..m / 2 {
            let l = &chol[p];
            let z0 = kl[(2 * p, j)] / l[0];
            let z1 = (kl[(2 * p + 1, j)] - l[1] * z0) / l[2];
            a[(2 * p, j)] = z0;
            a[(2 * p + 1, j)] = z1;
        }
    }
    // On a thread of its own: after faer's eigensolver had run on a thread, the time
    // loop on that thread ran four times slower (measured in `riserdyn study paper`,
    // 37 s against 11 s of CPU; results unchanged). We suspect per-thread CPU state
    // left by its runtime-dispatched SIMD kernels (dirty upper vector registers); a
    // scoped thread keeps it away from the caller's.
    let eigen = std::thread::scope(|s| s.spawn(|| a.self_adjoint_eigen(Side::Lower)).join())
        .map_err(|_| ModesError::Eigen)?
        .map_err(|_| ModesError::Eigen)?;
    let (values, vectors) = (eigen.S(), eigen.U());
    let count = count.min(m);
    let mut modal_masses = Vec::with_capacity(count);
    let mut frequencies = Vec::with_capacity(count);
    let mut shapes = Vec::with_capacity(count);
    for index in 0..count {
        let omega2 = values[index];
        if omega2 < 0.0 {
            return Err(ModesError::Unstable { index, omega2 });
        }
        frequencies.push(omega2.sqrt() / (2.0 * std::f64::consts::PI));
        let mut shape = vec![Vec2::ZERO; n + 1];
        for (p, l) in chol.iter().enumerate() {
            let (x0, x1) = back(l, vectors[(2 * p, index)], vectors[(2 * p + 1, index)]);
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
        shapes.push(shape);
    }
    Ok(Modes {
        frequencies,
        shapes,
        modal_masses,
        asymmetry: full.restrict(&dofs).asymmetry(),
    })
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
