//! A general band matrix and its LU factorisation with partial (row) pivoting, the
//! algorithm of LAPACK's `dgbtf2`/`dgbtrs` (Golub & Van Loan, *Matrix Computations*,
//! 4th ed., 2013, §4.3.5): for a matrix with `kl` sub- and `ku` super-diagonals the
//! factors keep `kl` sub-diagonals in L and `kl + ku` super-diagonals in U, and cost
//! O(n kl (kl + ku)) to compute and O(n (2 kl + ku)) to apply.
//!
//! The riser's Newton matrix is such a matrix: a free node couples to the nodes up to two
//! away (through bending), so with (x, y) interleaved kl = ku = 5. For that shape this
//! dense-in-band factorisation runs several times faster than a general sparse LU
//! (`cargo bench -p riserdyn --bench simulation -- newton_matrix`, BENCHMARKS.md).

/// A square band matrix of order `n` with `kl` sub- and `ku` super-diagonals, stored by
/// rows with room for the fill-in of pivoting (each row holds the columns from
/// `i − kl` to `i + ku + kl`).
#[derive(Clone, Debug, PartialEq)]
pub struct BandMatrix {
    n: usize,
    kl: usize,
    ku: usize,
    /// Row `i`, column `j` at `i * width + (j + kl − i)`.
    a: Vec<f64>,
}

/// The matrix is singular to working precision.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[error("the band matrix is singular: zero pivot in column {column}")]
pub struct SingularMatrix {
    /// Column of the zero pivot.
    pub column: usize,
}

impl BandMatrix {
    /// The zero matrix of order `n` with `kl` sub- and `ku` super-diagonals.
    pub fn zeros(n: usize, kl: usize, ku: usize) -> Self {
        Self {
            n,
            kl,
            ku,
            a: vec![0.0; n * (2 * kl + ku + 1)],
        }
    }

    /// Order.
    pub fn order(&self) -> usize {
        self.n
    }

    fn width(&self) -> usize {
        2 * self.kl + self.ku + 1
    }

    fn index(&self, i: usize, j: usize) -> usize {
        i * self.width() + (j + self.kl - i)
    }

    /// Sets every entry to zero.
    pub fn clear(&mut self) {
        self.a.iter_mut().for_each(|v| *v = 0.0);
    }

    /// Whether (i, j) lies in the band.
    pub fn in_band(&self, i: usize, j: usize) -> bool {
        i < self.n && j < self.n && j + self.kl >= i && j <= i + self.ku
    }

    /// Entry (i, j); zero outside the band.
    pub fn get(&self, i: usize, j: usize) -> f64 {
        if self.in_band(i, j) {
            self.a[self.index(i, j)]
        } else {
            0.0
        }
    }

    /// Adds `v` to entry (i, j), which must lie in the band.
    pub fn add(&mut self, i: usize, j: usize, v: f64) {
        debug_assert!(self.in_band(i, j), "({i}, {j}) outside the band");
        let k = self.index(i, j);
        self.a[k] += v;
    }

    /// y = A x.
    pub fn mul(&self, x: &[f64], y: &mut [f64]) {
        for (i, yi) in y.iter_mut().enumerate().take(self.n) {
            let lo = i.saturating_sub(self.kl);
            let hi = (i + self.ku).min(self.n - 1);
            *yi = (lo..=hi).map(|j| self.a[self.index(i, j)] * x[j]).sum();
        }
    }

    /// Factorises A = P L U in place of a copy of `self` (the matrix is kept).
    pub fn factorize(&self) -> Result<BandLu, SingularMatrix> {
        let mut lu = BandLu {
            m: self.clone(),
            pivot: vec![0; self.n],
            inverse_diagonal: vec![0.0; self.n],
        };
        lu.factorize_in_place()?;
        Ok(lu)
    }
}

/// The LU factors of a [`BandMatrix`] with the row interchanges.
#[derive(Clone, Debug, PartialEq)]
pub struct BandLu {
    m: BandMatrix,
    pivot: Vec<usize>,
    /// 1 / U_ii: a multiplication in the back substitution, off its dependency chain.
    inverse_diagonal: Vec<f64>,
}

impl BandLu {
    /// Refactorises with the entries of `a` (same order and bandwidths), reusing storage.
    pub fn refactorize(&mut self, a: &BandMatrix) -> Result<(), SingularMatrix> {
        debug_assert!(a.n == self.m.n && a.kl == self.m.kl && a.ku == self.m.ku);
        self.m.a.copy_from_slice(&a.a);
        self.factorize_in_place()
    }

    fn factorize_in_place(&mut self) -> Result<(), SingularMatrix> {
        let (n, kl, ku) = (self.m.n, self.m.kl, self.m.ku);
        let w = self.m.width();
        let a = &mut self.m.a;
        let at = |i: usize, j: usize| i * w + (j + kl - i);
        // Before pivoting, the fill-in columns i + ku + 1 ..= i + ku + kl of each row are zero.
        for i in 0..n {
            for j in (i + ku + 1)..(i + ku + kl + 1).min(n) {
                a[at(i, j)] = 0.0;
            }
        }
        for k in 0..n {
            let last_row = (k + kl).min(n - 1);
            let last_col = (k + kl + ku).min(n - 1);
            let p = (k..=last_row)
                .max_by(|&r, &s| a[at(r, k)].abs().total_cmp(&a[at(s, k)].abs()))
                .unwrap_or(k);
            self.pivot[k] = p;
            if a[at(p, k)] == 0.0 || !a[at(p, k)].is_finite() {
                return Err(SingularMatrix { column: k });
            }
            if p != k {
                for j in k..=last_col {
                    a.swap(at(k, j), at(p, j));
                }
            }
            let inv = 1.0 / a[at(k, k)];
            self.inverse_diagonal[k] = inv;
            for r in (k + 1)..=last_row {
                let l = a[at(r, k)] * inv;
                a[at(r, k)] = l;
                if l != 0.0 {
                    for j in (k + 1)..=last_col {
                        a[at(r, j)] -= l * a[at(k, j)];
                    }
                }
            }
        }
        Ok(())
    }

    /// Solves A x = b in place (`b` becomes x).
    pub fn solve_in_place(&self, b: &mut [f64]) {
        let (n, kl, ku) = (self.m.n, self.m.kl, self.m.ku);
        let w = self.m.width();
        let a = &self.m.a;
        // L: the multipliers of column k sit in rows k + 1 ..= k + kl, at stride w − 1.
        for k in 0..n {
            b.swap(k, self.pivot[k]);
            let bk = b[k];
            if bk != 0.0 {
                let last = (k + kl).min(n - 1);
                let mut at = (k + 1) * w + kl - 1;
                for br in &mut b[k + 1..=last] {
                    *br -= a[at] * bk;
                    at += w - 1;
                }
            }
        }
        // U: row i holds columns i ..= i + kl + ku contiguously from i w + kl.
        for i in (0..n).rev() {
            let last = (i + kl + ku).min(n - 1);
            let row = &a[i * w + kl..=i * w + kl + (last - i)];
            // Farthest columns first: the term of b[i + 1], solved just before, comes
            // last, so the sum's dependency chain from one row to the next stays short.
            let s: f64 = row[1..]
                .iter()
                .zip(&b[i + 1..=last])
                .rev()
                .fold(0.0, |acc, (u, x)| acc + u * x);
            b[i] = (b[i] - s) * self.inverse_diagonal[i];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A band matrix with entries from a simple deterministic sequence, and a small
    /// diagonal so that pivoting is needed.
    fn sample(n: usize, kl: usize, ku: usize, diagonal: f64) -> BandMatrix {
        let mut m = BandMatrix::zeros(n, kl, ku);
        let mut s = 12345_u64;
        for i in 0..n {
            for j in i.saturating_sub(kl)..=(i + ku).min(n - 1) {
                s = s
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                let v = (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
                m.add(i, j, if i == j { diagonal + v } else { v });
            }
        }
        m
    }

    #[test]
    fn solves_against_a_dense_reference() {
        for (n, kl, ku, d) in [
            (1, 0, 0, 2.0),
            (7, 2, 1, 0.0),
            (40, 5, 5, 0.01),
            (40, 5, 5, 3.0),
        ] {
            let m = sample(n, kl, ku, d);
            let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin() + 0.5).collect();
            let mut b = vec![0.0; n];
            m.mul(&x, &mut b);
            let lu = m.factorize().unwrap();
            lu.solve_in_place(&mut b);
            let err = x
                .iter()
                .zip(&b)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            assert!(err < 1e-10, "n {n} kl {kl} ku {ku}: {err}");
            // The dense solver of faer agrees.
            let dense = faer::Mat::from_fn(n, n, |i, j| m.get(i, j));
            let mut rhs = vec![0.0; n];
            m.mul(&x, &mut rhs);
            let sol = faer::linalg::solvers::Solve::solve(
                &dense.partial_piv_lu(),
                faer::Mat::from_fn(n, 1, |i, _| rhs[i]),
            );
            for i in 0..n {
                assert!((sol[(i, 0)] - b[i]).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn refactorizes_new_entries_and_detects_singularity() {
        let m = sample(20, 3, 2, 1.0);
        let mut lu = m.factorize().unwrap();
        let m2 = sample(20, 3, 2, 4.0);
        lu.refactorize(&m2).unwrap();
        let x = vec![1.0; 20];
        let mut b = vec![0.0; 20];
        m2.mul(&x, &mut b);
        lu.solve_in_place(&mut b);
        assert!(b.iter().all(|v| (v - 1.0).abs() < 1e-10));
        let zero = BandMatrix::zeros(5, 1, 1);
        assert_eq!(zero.factorize().unwrap_err(), SingularMatrix { column: 0 });
    }
}
