//! The tangent stiffness K = −∂F/∂x of the discrete riser at rest, analytic, for statics
//! (Newton–Raphson) and modal analysis. x holds the N + 1 node positions, (x, y)
//! interleaved; F the nodal forces of [`RiserSystem::evaluate`] at zero velocity.
//!
//! Terms:
//! * **Axial**, per element: (∂N/∂L) t tᵀ + (N/L)(I − t tᵀ) between its two nodes, with
//!   ∂N/∂L = EA/L0 and N the effective tension (the second part is the geometric
//!   stiffness of the tension); plus the change of N with the midpoint's elevation
//!   through the pressures, ∂N/∂y_mid = (1 − 2ν)(−ρ_w g A_e + ρ_m g A_i) (MODEL-NOTES 2.0;
//!   zero for ν = 0.5). This last part makes K slightly non-symmetric.
//! * **Bending**: the forces are the exact gradient of E = Σ_m ½ (EJ / l_m) φ_m²
//!   (loads/bending.rs), so K_b = Σ_m (EJ / l_m)(∇φ_m ∇φ_mᵀ + φ_m ∇²φ_m), with φ_m the
//!   difference of the element angles α and, for an element d = r_b − r_a of length L,
//!   ∂α/∂d = n / L and ∂²α/∂d² = −(n tᵀ + t nᵀ) / L².
//! * **Seabed**: k_s D_e l on the vertical of a node below the seabed.
//! * Weight (constant) adds nothing. Left out, so that a Newton iteration built on this
//!   K is a modified Newton for them: the drag of a steady current (it turns with the
//!   element), the dependence of the internal friction loss on the stretched length of
//!   the elements below (39 N per metre of stretch against EA/L0 = 2.9e7 N/m), and seabed
//!   friction (zero at rest).

use crate::assembly::{RiserSystem, Workspace};
use crate::model::Case;
use crate::vec2::Vec2;

/// A dense square matrix, row-major.
#[derive(Clone, Debug, PartialEq)]
pub struct Dense {
    /// Order.
    pub n: usize,
    /// Entries, row-major.
    pub a: Vec<f64>,
}

impl Dense {
    /// The zero matrix of order `n`.
    pub fn zeros(n: usize) -> Self {
        Self {
            n,
            a: vec![0.0; n * n],
        }
    }

    /// Entry (i, j).
    pub fn get(&self, i: usize, j: usize) -> f64 {
        self.a[i * self.n + j]
    }

    fn add(&mut self, i: usize, j: usize, v: f64) {
        self.a[i * self.n + j] += v;
    }

    /// Adds the 2×2 block `b` (rows of node `p`, columns of node `q`).
    fn add_block(&mut self, p: usize, q: usize, b: [[f64; 2]; 2]) {
        for (r, row) in b.iter().enumerate() {
            for (c, v) in row.iter().enumerate() {
                self.add(2 * p + r, 2 * q + c, *v);
            }
        }
    }

    /// The submatrix of the rows and columns in `keep`.
    pub fn restrict(&self, keep: &[usize]) -> Dense {
        let mut out = Dense::zeros(keep.len());
        for (r, &i) in keep.iter().enumerate() {
            for (c, &j) in keep.iter().enumerate() {
                out.a[r * keep.len() + c] = self.get(i, j);
            }
        }
        out
    }

    /// Largest |K − Kᵀ| / 2 relative to the largest |K|.
    pub fn asymmetry(&self) -> f64 {
        let (mut skew, mut size) = (0.0_f64, 0.0_f64);
        for i in 0..self.n {
            for j in 0..self.n {
                skew = skew.max(0.5 * (self.get(i, j) - self.get(j, i)).abs());
                size = size.max(self.get(i, j).abs());
            }
        }
        skew / size
    }
}

fn outer(a: Vec2, b: Vec2) -> [[f64; 2]; 2] {
    [[a.x * b.x, a.x * b.y], [a.y * b.x, a.y * b.y]]
}

fn scale(m: [[f64; 2]; 2], s: f64) -> [[f64; 2]; 2] {
    [[m[0][0] * s, m[0][1] * s], [m[1][0] * s, m[1][1] * s]]
}

fn plus(a: [[f64; 2]; 2], b: [[f64; 2]; 2]) -> [[f64; 2]; 2] {
    [
        [a[0][0] + b[0][0], a[0][1] + b[0][1]],
        [a[1][0] + b[1][0], a[1][1] + b[1][1]],
    ]
}

/// Adds `b` at the 2×2 blocks (a, a), (b, b) and −`b` at (a, b), (b, a): the pattern of
/// a two-node element whose forces depend on r_b − r_a.
fn add_pair(k: &mut Dense, a: usize, b: usize, m: [[f64; 2]; 2]) {
    k.add_block(a, a, m);
    k.add_block(b, b, m);
    k.add_block(a, b, scale(m, -1.0));
    k.add_block(b, a, scale(m, -1.0));
}

/// The tangent stiffness (N/m) of every node, free or pinned, of `system` (built from
/// `case`) at rest in the configuration `pos` (m), evaluated at time `t` (s).
pub fn tangent_stiffness(system: &RiserSystem, case: &Case, pos: &[Vec2], t: f64) -> Dense {
    let n = system.elements();
    let r = system.riser();
    let mut ws = Workspace::new(n);
    system.evaluate(t, pos, &vec![Vec2::ZERO; n + 1], &mut ws);
    let mut k = Dense::zeros(2 * (n + 1));
    let l0 = system.unstretched();
    let (rho_w, g) = (case.sea.density, case.sea.gravity);
    let rho_m = system.flow().map_or(0.0, |f| f.mean_density());
    let dn_dy =
        (1.0 - 2.0 * r.poisson_ratio) * (-rho_w * g * r.outer_area() + rho_m * g * r.inner_area());
    for (j, &unstretched) in l0.iter().enumerate() {
        let (tj, len, tension) = (ws.tangent[j], ws.length[j], ws.tension_effective[j]);
        let identity = [[1.0, 0.0], [0.0, 1.0]];
        let ttt = outer(tj, tj);
        let geometric = scale(plus(identity, scale(ttt, -1.0)), tension / len);
        add_pair(
            &mut k,
            j,
            j + 1,
            plus(scale(ttt, r.axial_stiffness / unstretched), geometric),
        );
        // N t on node j and −N t on node j + 1, N depending on y_mid = (y_j + y_{j+1})/2:
        // −∂F/∂y of node j is −t ∂N/∂y / 2 in column y_j and y_{j+1}; node j+1 the opposite.
        for (node, sign) in [(j, -1.0), (j + 1, 1.0)] {
            for col in [j, j + 1] {
                k.add(2 * node, 2 * col + 1, sign * 0.5 * dn_dy * tj.x);
                k.add(2 * node + 1, 2 * col + 1, sign * 0.5 * dn_dy * tj.y);
            }
        }
    }
    if r.bending_stiffness > 0.0 {
        // ∇α_j: −n/L on node j, +n/L on node j+1; ∇²α_j = H on (j+1, j+1), (j, j), −H off.
        let grad = |j: usize| ws.tangent[j].perp() * (1.0 / ws.length[j]);
        let hess = |j: usize| {
            let (t, nn) = (ws.tangent[j], ws.tangent[j].perp());
            scale(
                plus(outer(nn, t), outer(t, nn)),
                -1.0 / (ws.length[j] * ws.length[j]),
            )
        };
        for m in 1..n {
            let lm = 0.5 * (l0[m - 1] + l0[m]);
            let c = r.bending_stiffness / lm;
            let phi = ws.moment[m] / c;
            // φ_m = α_m − α_{m−1}: gradient on nodes m−1, m, m+1.
            let (ga, gb) = (grad(m - 1), grad(m));
            let nodes = [m - 1, m, m + 1];
            let g = [ga, -ga - gb, gb];
            for (p, gp) in nodes.iter().zip(&g) {
                for (q, gq) in nodes.iter().zip(&g) {
                    k.add_block(*p, *q, scale(outer(*gp, *gq), c));
                }
            }
            add_pair(&mut k, m, m + 1, scale(hess(m), c * phi));
            add_pair(&mut k, m - 1, m, scale(hess(m - 1), -c * phi));
        }
    }
    if let Some(b) = &case.seabed {
        for i in 0..=n {
            if pos[i].y < -b.depth {
                let tributary =
                    0.5 * (if i > 0 { l0[i - 1] } else { 0.0 } + if i < n { l0[i] } else { 0.0 });
                k.add(
                    2 * i + 1,
                    2 * i + 1,
                    b.normal_stiffness * r.outer_diameter * tributary,
                );
            }
        }
    }
    k
}

/// Indices of the free degrees of freedom (interior nodes) in the full numbering.
pub fn free_dofs(elements: usize) -> Vec<usize> {
    (2..2 * elements).collect()
}
