//! The lowest eigenpairs of a real symmetric band matrix: eigenvalues by bisection on
//! the Sturm sequence, eigenvectors by inverse iteration.
//!
//! By Sylvester's law of inertia the number of eigenvalues of A below σ is the number of
//! negative pivots of the factorisation A − σI = L D Lᵀ (Golub & Van Loan, *Matrix
//! Computations*, 4th ed., 2013, §8.4.1; the Sturm-sequence check of structural dynamics
//! codes, Bathe, *Finite Element Procedures*, 2nd ed., 2014, §11.4.3). For a band of
//! half-width b the count costs O(n b²), so bisecting each of the k lowest eigenvalues
//! to machine precision costs O(k n b² log(1/ε)), and their vectors, by inverse
//! iteration on the band LU of A − λI ([`crate::banded`]), O(k n b²): nothing of order
//! n² or n³ is ever formed, so the modes of a riser of thousands of elements take
//! seconds and megabytes, where a dense eigensolver takes minutes and gigabytes.
//!
//! Each eigenvalue is bracketed by bisection to 1e-10 relative, then given by the
//! Rayleigh quotient of its inverse-iteration vector: within a few ε‖A‖ of the exact one
//! (‖A‖ the largest |eigenvalue|), as a dense solver's. A zero pivot is replaced by
//! −ε‖A‖, which moves the count only for an eigenvalue within that of σ.

use crate::banded::BandMatrix;

/// Relative width at which the bisection of an eigenvalue stops: the inverse iteration
/// from its midpoint then damps the other eigenvectors by at least 1e-10 over their
/// relative gap a step, and the Rayleigh quotient gives the value to ε‖A‖. Bisecting on
/// to a few ulps would take 19 more Sturm counts per eigenvalue for the same value.
const BRACKET: f64 = 1e-10;

/// A real symmetric matrix of order `n` with `b` sub-diagonals (and as many super-),
/// stored by rows of its lower band.
#[derive(Clone, Debug, PartialEq)]
pub struct SymmetricBand {
    n: usize,
    b: usize,
    /// Row `i`, column `j` (i − b ≤ j ≤ i) at `i * (b + 1) + (j + b − i)`.
    lower: Vec<f64>,
}

/// The bisection found fewer eigenvalues than asked for, or inverse iteration failed.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum EigenError {
    /// A non-finite entry: no eigenvalues.
    #[error("the matrix has a non-finite entry")]
    NonFinite,
    /// The inverse iteration for eigenvalue `index` met a singular matrix.
    #[error("inverse iteration failed for eigenvalue {index}")]
    InverseIteration {
        /// Index of the eigenvalue, 0 the lowest.
        index: usize,
    },
}

impl SymmetricBand {
    /// The zero matrix of order `n` with half-bandwidth `b`.
    pub fn zeros(n: usize, b: usize) -> Self {
        Self {
            n,
            b,
            lower: vec![0.0; n * (b + 1)],
        }
    }

    /// Order.
    pub fn order(&self) -> usize {
        self.n
    }

    fn index(&self, i: usize, j: usize) -> usize {
        debug_assert!(
            j <= i && i - j <= self.b,
            "({i}, {j}) outside the lower band"
        );
        i * (self.b + 1) + (j + self.b - i)
    }

    /// Entry (i, j) = (j, i); zero outside the band.
    pub fn get(&self, i: usize, j: usize) -> f64 {
        let (i, j) = if i >= j { (i, j) } else { (j, i) };
        if i < self.n && i - j <= self.b {
            self.lower[self.index(i, j)]
        } else {
            0.0
        }
    }

    /// Sets entries (i, j) and (j, i) to `v`; (i, j) must lie in the band.
    pub fn set(&mut self, i: usize, j: usize, v: f64) {
        let (i, j) = if i >= j { (i, j) } else { (j, i) };
        let k = self.index(i, j);
        self.lower[k] = v;
    }

    /// Largest row sum of |entries|: a bound on every |eigenvalue|.
    fn norm_bound(&self) -> f64 {
        (0..self.n)
            .map(|i| {
                let lo = i.saturating_sub(self.b);
                let hi = (i + self.b).min(self.n - 1);
                (lo..=hi).map(|j| self.get(i, j).abs()).sum::<f64>()
            })
            .fold(0.0, f64::max)
    }

    /// Number of eigenvalues below `sigma`: the negative pivots of L D Lᵀ = A − σI.
    /// `work` holds the band being factorised; `tiny` replaces a zero pivot (negated).
    fn count_below(&self, sigma: f64, tiny: f64, work: &mut Vec<f64>) -> usize {
        let (n, b) = (self.n, self.b);
        let w = b + 1;
        work.clear();
        work.extend_from_slice(&self.lower);
        for i in 0..n {
            work[i * w + b] -= sigma;
        }
        let mut negative = 0;
        for k in 0..n {
            let mut d = work[k * w + b];
            if d == 0.0 {
                d = -tiny;
            }
            if d < 0.0 {
                negative += 1;
            }
            let last = (k + b).min(n - 1);
            // Row i of L: l_ik = w_ik / d; the rows below lose l_ik d l_jk.
            for i in k + 1..=last {
                let wik = work[i * w + (k + b - i)];
                if wik == 0.0 {
                    continue;
                }
                let f = wik / d;
                for j in k + 1..=i {
                    let wjk = work[j * w + (k + b - j)];
                    work[i * w + (j + b - i)] -= f * wjk;
                }
            }
        }
        negative
    }

    /// The lowest `count` eigenvalues (ascending) and their unit eigenvectors.
    pub fn lowest(&self, count: usize) -> Result<Vec<(f64, Vec<f64>)>, EigenError> {
        self.eigenpairs(count.min(self.n), f64::INFINITY)
    }

    /// The eigenvalues below `limit` (ascending), at most `count` of them, with their
    /// unit eigenvectors.
    pub fn eigenpairs(&self, count: usize, limit: f64) -> Result<Vec<(f64, Vec<f64>)>, EigenError> {
        if self.lower.iter().any(|v| !v.is_finite()) {
            return Err(EigenError::NonFinite);
        }
        if self.n == 0 || count == 0 {
            return Ok(Vec::new());
        }
        let norm = self.norm_bound().max(f64::MIN_POSITIVE);
        let tiny = f64::EPSILON * norm;
        let mut work = Vec::with_capacity(self.lower.len());
        // Gershgorin: every eigenvalue lies in [−norm, norm].
        let (mut floor, ceiling) = (-norm * (1.0 + 1e-12), norm * (1.0 + 1e-12));
        let count = if limit < ceiling {
            count.min(self.count_below(limit, tiny, &mut work))
        } else {
            count.min(self.n)
        };
        // Every (σ, ν(σ)) evaluated, to start each bisection from the tightest bracket.
        let mut known: Vec<(f64, usize)> = vec![(floor, 0), (ceiling, self.n)];
        let mut values = Vec::with_capacity(count);
        for k in 0..count {
            let mut lo = known
                .iter()
                .filter(|&&(s, c)| c <= k && s >= floor)
                .map(|&(s, _)| s)
                .fold(floor, f64::max);
            let mut hi = known
                .iter()
                .filter(|&&(_, c)| c > k)
                .map(|&(s, _)| s)
                .fold(ceiling, f64::min);
            // Until the bracket is BRACKET of its ends (or of ‖A‖ near zero) wide: the
            // Rayleigh quotient below finishes the value.
            while hi - lo > BRACKET * (lo.abs().max(hi.abs()) + norm * 1e-3) {
                let mid = 0.5 * (lo + hi);
                if mid <= lo || mid >= hi {
                    break;
                }
                let c = self.count_below(mid, tiny, &mut work);
                known.push((mid, c));
                if c > k {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            values.push((lo, hi));
            floor = lo;
        }
        let mut pairs: Vec<(f64, Vec<f64>)> = Vec::with_capacity(count);
        for (index, &(lo, hi)) in values.iter().enumerate() {
            let vector = self.inverse_iteration(0.5 * (lo + hi), norm, &pairs, index)?;
            // The Rayleigh quotient of the unit vector: its error is of the order of the
            // vector's squared, ε‖A‖ here, within the bracket that holds the eigenvalue.
            let value = self.rayleigh_quotient(&vector).clamp(lo, hi);
            pairs.push((value, vector));
        }
        Ok(pairs)
    }

    /// xᵀ A x for a unit vector `x`.
    fn rayleigh_quotient(&self, x: &[f64]) -> f64 {
        let (n, b) = (self.n, self.b);
        let mut sum = 0.0;
        for i in 0..n {
            let row = i.saturating_sub(b)..i;
            // The lower band's off-diagonal entries count twice (symmetry).
            let off: f64 = row.map(|j| self.get(i, j) * x[j]).sum();
            sum += x[i] * (self.get(i, i) * x[i] + 2.0 * off);
        }
        sum
    }

    /// The unit eigenvector of the eigenvalue `value`: three steps of inverse iteration
    /// (A − λI) x_{k+1} = x_k from a fixed start, orthogonalised against the vectors
    /// `found` of eigenvalues within 1e-6 ‖A‖ of it (a cluster, where inverse iteration
    /// alone would return the same vector twice).
    fn inverse_iteration(
        &self,
        value: f64,
        norm: f64,
        found: &[(f64, Vec<f64>)],
        index: usize,
    ) -> Result<Vec<f64>, EigenError> {
        let (n, b) = (self.n, self.b);
        // Shifted a hair off the eigenvalue, so that the matrix is not exactly singular.
        let shift = value + 8.0 * f64::EPSILON * (value.abs() + norm * 1e-3);
        let mut m = BandMatrix::zeros(n, b, b);
        for i in 0..n {
            for j in i.saturating_sub(b)..=(i + b).min(n - 1) {
                let v = self.get(i, j) - if i == j { shift } else { 0.0 };
                m.add(i, j, v);
            }
        }
        let lu = m
            .factorize()
            .map_err(|_| EigenError::InverseIteration { index })?;
        let cluster: Vec<&Vec<f64>> = found
            .iter()
            .filter(|(v, _)| (v - value).abs() <= 1e-6 * norm)
            .map(|(_, x)| x)
            .collect();
        // A start with a component along every eigenvector (almost surely).
        let mut x: Vec<f64> = (0..n)
            .map(|i| 1.0 + 0.5 * ((i as f64 + 1.0) * 0.618_033_988_75).fract())
            .collect();
        for _ in 0..3 {
            orthogonalise(&mut x, &cluster);
            normalise(&mut x);
            lu.solve_in_place(&mut x);
            if x.iter().any(|v| !v.is_finite()) {
                return Err(EigenError::InverseIteration { index });
            }
        }
        orthogonalise(&mut x, &cluster);
        normalise(&mut x);
        Ok(x)
    }
}

/// Removes from `x` its components along the unit vectors `basis` (Gram-Schmidt).
fn orthogonalise(x: &mut [f64], basis: &[&Vec<f64>]) {
    for q in basis {
        let d: f64 = q.iter().zip(x.iter()).map(|(a, b)| a * b).sum();
        x.iter_mut()
            .zip(q.iter())
            .for_each(|(xi, qi)| *xi -= d * qi);
    }
}

fn normalise(x: &mut [f64]) {
    let s = x.iter().map(|v| v * v).sum::<f64>().sqrt();
    if s > 0.0 {
        x.iter_mut().for_each(|v| *v /= s);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The 1-D Laplacian tridiag(−1, 2, −1) of order n: eigenvalues
    /// 2 − 2 cos(k π / (n + 1)), vectors sin(i k π / (n + 1)).
    #[test]
    fn laplacian_eigenpairs_are_the_analytic_ones() {
        let n = 300;
        let mut a = SymmetricBand::zeros(n, 1);
        for i in 0..n {
            a.set(i, i, 2.0);
            if i > 0 {
                a.set(i, i - 1, -1.0);
            }
        }
        let pairs = a.lowest(12).unwrap();
        let h = std::f64::consts::PI / (n + 1) as f64;
        for (k, (value, vector)) in pairs.iter().enumerate() {
            let exact = 2.0 - 2.0 * ((k + 1) as f64 * h).cos();
            assert!((value - exact).abs() < 1e-14, "{k}: {value} vs {exact}");
            let s: Vec<f64> = (0..n)
                .map(|i| ((i + 1) as f64 * (k + 1) as f64 * h).sin())
                .collect();
            let norm = s.iter().map(|v| v * v).sum::<f64>().sqrt();
            let dot: f64 = s.iter().zip(vector).map(|(a, b)| a * b).sum::<f64>() / norm;
            assert!((dot.abs() - 1.0).abs() < 1e-10, "{k}: {dot}");
        }
        let below = a.eigenpairs(usize::MAX, 0.01).unwrap();
        let expected = (1..=n)
            .filter(|k| 2.0 - 2.0 * (*k as f64 * h).cos() < 0.01)
            .count();
        assert_eq!(below.len(), expected);
    }

    /// A band matrix of half-width 5 against faer's dense self-adjoint eigensolver,
    /// with a pair of equal eigenvalues (a cluster) from a block-diagonal copy.
    #[test]
    fn band_eigenpairs_agree_with_a_dense_solver() {
        let (n, b) = (60, 5);
        let mut s = 777_u64;
        let mut a = SymmetricBand::zeros(2 * n, b);
        for i in 0..n {
            for j in i.saturating_sub(b)..=i {
                s = s
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                let v =
                    (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5 + if i == j { 4.0 } else { 0.0 };
                a.set(i, j, v);
                // The same block again: every eigenvalue twice.
                a.set(n + i, n + j, v);
            }
        }
        let dense = faer::Mat::from_fn(2 * n, 2 * n, |i, j| a.get(i, j));
        let eig = dense.self_adjoint_eigen(faer::Side::Lower).unwrap();
        let pairs = a.lowest(10).unwrap();
        for (k, (value, x)) in pairs.iter().enumerate() {
            let exact = eig.S()[k];
            assert!((value - exact).abs() < 1e-12, "{k}: {value} vs {exact}");
            // A x = λ x.
            let r = (0..2 * n)
                .map(|i| {
                    let ax: f64 = (0..2 * n).map(|j| a.get(i, j) * x[j]).sum();
                    (ax - value * x[i]).abs()
                })
                .fold(0.0, f64::max);
            assert!(r < 1e-9, "{k}: residual {r}");
        }
        // The pairs' vectors are orthogonal.
        for k in (0..10).step_by(2) {
            let d: f64 = pairs[k]
                .1
                .iter()
                .zip(&pairs[k + 1].1)
                .map(|(a, b)| a * b)
                .sum();
            assert!(d.abs() < 1e-8, "{k}: {d}");
        }
    }
}
