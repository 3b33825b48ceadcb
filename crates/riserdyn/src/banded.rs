//! A general band matrix and its LU factorisation with partial (row) pivoting, the
//! algorithm of LAPACK's `dgbtf2`/`dgbtrs` (Golub & Van Loan, *Matrix Computations*,
//! 4th ed., 2013, §4.3.5): for a matrix with `kl` sub- and `ku` super-diagonals the
//! factors keep `kl` sub-diagonals in L and `kl + ku` super-diagonals in U, and cost
//! O(n kl (kl + ku)) to compute and O(n (2 kl + ku)) to apply.
//!
//! The pivots are chosen by threshold partial pivoting ([`DIAGONAL_THRESHOLD`]), which
//! keeps the diagonal entry where it is not much smaller than the column's largest. On
//! the riser's Newton matrix (the mass plus stiffness of a chain, close to symmetric
//! positive definite) no row is then interchanged, U keeps only `ku` super-diagonals
//! and the solve runs on contiguous rows of both factors at O(n (kl + ku)).
//!
//! The riser's Newton matrix is such a matrix: a free node couples to the nodes up to two
//! away (through bending), so with (x, y) interleaved kl = ku = 5. For that shape this
//! dense-in-band factorisation runs several times faster than a general sparse LU
//! (`cargo bench -p riserdyn --bench simulation -- newton_matrix`, BENCHMARKS.md).

/// Threshold partial pivoting: the diagonal entry stays the pivot while it is at least
/// this fraction of the largest entry of its column below the diagonal (Duff, Erisman &
/// Reid, *Direct Methods for Sparse Matrices*, 2nd ed., 2017, §4.7: the growth per step
/// is then bounded by 1 + 1/u, and u = 0.1 is their usual choice). Symmetric positive
/// definite matrices, whose LU needs no interchange at all (Golub & Van Loan, §4.2),
/// often have a sub-diagonal entry a hair larger than the diagonal one after
/// elimination; plain partial pivoting would interchange those rows and double U's
/// bandwidth.
pub const DIAGONAL_THRESHOLD: f64 = 0.1;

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
            interchanged: false,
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
    /// Whether any row was interchanged (otherwise `pivot[k] == k` and U has only `ku`
    /// super-diagonals).
    interchanged: bool,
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
        self.interchanged = false;
        for k in 0..n {
            let last_row = (k + kl).min(n - 1);
            let largest = (k..=last_row)
                .max_by(|&r, &s| a[at(r, k)].abs().total_cmp(&a[at(s, k)].abs()))
                .unwrap_or(k);
            let p = if a[at(k, k)].abs() >= DIAGONAL_THRESHOLD * a[at(largest, k)].abs() {
                k
            } else {
                largest
            };
            self.pivot[k] = p;
            if a[at(p, k)] == 0.0 || !a[at(p, k)].is_finite() {
                return Err(SingularMatrix { column: k });
            }
            // Until the first interchange every row i ends at column i + ku, and so do the
            // updates; after it, fill-in may reach kl columns further.
            let last_col = if self.interchanged || p != k {
                (k + kl + ku).min(n - 1)
            } else {
                (k + ku).min(n - 1)
            };
            if p != k {
                self.interchanged = true;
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
        // U's rows scaled by 1 / U_ii, for the back substitution.
        let upper = if self.interchanged { kl + ku } else { ku };
        for i in 0..n {
            let last = (i + upper).min(n - 1);
            let inv = self.inverse_diagonal[i];
            for j in (i + 1)..=last {
                a[at(i, j)] *= inv;
            }
        }
        Ok(())
    }

    /// Solves A x = b in place (`b` becomes x).
    pub fn solve_in_place(&self, b: &mut [f64]) {
        if self.interchanged {
            self.solve_interchanged(b);
        } else {
            self.solve_unpivoted(b);
        }
    }

    /// The solve without interchanges: row i of L holds columns i − kl .. i and row i of
    /// U columns i ..= i + ku, each contiguous.
    fn solve_unpivoted(&self, b: &mut [f64]) {
        match (self.m.kl, self.m.ku) {
            (5, 5) => self.solve_unpivoted_5(b),
            _ => self.solve_unpivoted_any(b),
        }
    }

    /// [`solve_unpivoted`](Self::solve_unpivoted) for kl = ku = 5 (the riser's): the
    /// rows away from the ends, whose band lies wholly inside the matrix, with the five
    /// unknowns solved last held in locals (registers), not read back from `b` right
    /// after being stored (which stalls store-to-load forwarding when the compiler
    /// vectorises the loads); the ends as in the general solve. The same operations in
    /// the same order: the same result to the bit.
    fn solve_unpivoted_5(&self, b: &mut [f64]) {
        const K: usize = 5;
        let n = self.m.n;
        if n <= 2 * K {
            return self.solve_unpivoted_any(b);
        }
        let w = self.m.width();
        let a = &self.m.a;
        let b = &mut b[..n];
        self.forward_rows(b, 1..K);
        let (mut x0, mut x1, mut x2, mut x3, mut x4) = (b[0], b[1], b[2], b[3], b[4]);
        for (bi, row) in b[K..].iter_mut().zip(a[K * w..].chunks_exact(w)) {
            // Columns i − 5 ..= i − 1.
            let s = 0.0 + row[0] * x0 + row[1] * x1 + row[2] * x2 + row[3] * x3;
            let xi = (*bi - s) - row[4] * x4;
            *bi = xi;
            (x0, x1, x2, x3, x4) = (x1, x2, x3, x4, xi);
        }
        self.back_rows(b, K, (n - K..n).rev());
        let (mut x1, mut x2, mut x3, mut x4, mut x5) =
            (b[n - 5], b[n - 4], b[n - 3], b[n - 2], b[n - 1]);
        let rows = a[..(n - K) * w].chunks_exact(w);
        for ((bi, row), inv) in b[..n - K]
            .iter_mut()
            .zip(rows)
            .zip(&self.inverse_diagonal[..n - K])
            .rev()
        {
            // Columns i + 1 ..= i + 5, from K + 1 in the row's storage.
            let u = &row[K + 1..2 * K + 1];
            let s = 0.0 + u[1] * x2 + u[2] * x3 + u[3] * x4 + u[4] * x5;
            let xi = (inv * *bi - s) - u[0] * x1;
            *bi = xi;
            (x1, x2, x3, x4, x5) = (xi, x1, x2, x3, x4);
        }
    }

    /// The solve without interchanges for any bandwidths.
    fn solve_unpivoted_any(&self, b: &mut [f64]) {
        self.forward_rows(b, 1..self.m.n);
        self.back_substitute(b, self.m.ku);
    }

    /// Forward substitution with L (unit diagonal, no interchanges) on rows `rows`,
    /// each row's earlier unknowns already solved.
    fn forward_rows(&self, b: &mut [f64], rows: std::ops::Range<usize>) {
        let kl = self.m.kl;
        let w = self.m.width();
        let a = &self.m.a;
        for i in rows {
            let first = i.saturating_sub(kl);
            let row = &a[i * w + kl - (i - first)..i * w + kl];
            let (near, far) = row.split_last().expect("i ≥ 1");
            b[i] = substitute(b[i], (*near, b[i - 1]), far.iter().zip(&b[first..i - 1]));
        }
    }

    /// The solve with the row interchanges of partial pivoting (LAPACK's `dgbtrs`).
    fn solve_interchanged(&self, b: &mut [f64]) {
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
        self.back_substitute(b, kl + ku);
    }

    /// Solves U x = b in place, U with `upper` super-diagonals, its rows scaled by
    /// 1 / U_ii (row i holds columns i + 1 ..= i + upper contiguously from i w + kl + 1).
    fn back_substitute(&self, b: &mut [f64], upper: usize) {
        self.back_rows(b, upper, (0..self.m.n).rev());
    }

    /// Back substitution with U on rows `rows` (descending), each row's later unknowns
    /// already solved.
    fn back_rows(&self, b: &mut [f64], upper: usize, rows: impl Iterator<Item = usize>) {
        let (n, kl) = (self.m.n, self.m.kl);
        let w = self.m.width();
        let a = &self.m.a;
        for i in rows {
            if i == n - 1 {
                b[i] *= self.inverse_diagonal[i];
                continue;
            }
            let last = (i + upper).min(n - 1);
            let row = &a[i * w + kl + 1..=i * w + kl + (last - i)];
            let (near, far) = row.split_first().expect("i < n − 1");
            let bi = self.inverse_diagonal[i] * b[i];
            b[i] = substitute(bi, (*near, b[i + 1]), far.iter().zip(&b[i + 2..=last]));
        }
    }
}

/// b − Σ u_j x_j − u x for the terms `far` of unknowns solved earlier and `near` = (u, x)
/// of the one solved just before, subtracted last: one row's result then waits on the
/// previous row's by one multiplication and one subtraction only.
fn substitute<'a>(b: f64, near: (f64, f64), far: impl Iterator<Item = (&'a f64, &'a f64)>) -> f64 {
    let s = far.fold(0.0, |acc, (u, x)| acc + u * x);
    (b - s) - near.0 * near.1
}

#[cfg(test)]
mod tests {
    use super::*;

    fn max_difference(a: &[f64], b: &[f64]) -> f64 {
        a.iter()
            .zip(b)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max)
    }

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
            (10, 5, 5, 3.0),
            (11, 5, 5, 3.0),
        ] {
            let m = sample(n, kl, ku, d);
            let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin() + 0.5).collect();
            let mut b = vec![0.0; n];
            m.mul(&x, &mut b);
            let lu = m.factorize().unwrap();
            // Both solves are exercised: a dominant diagonal needs no interchange, a
            // small one does.
            if n == 40 {
                assert_eq!(lu.interchanged, d < 0.1, "kl {kl} ku {ku} d {d}");
            }
            let mut general = b.clone();
            lu.solve_in_place(&mut b);
            let err = max_difference(&x, &b);
            assert!(err < 1e-10, "n {n} kl {kl} ku {ku}: {err}");
            // The fixed-bandwidth solve (kl = ku = 5) is the general one to the bit.
            if !lu.interchanged {
                lu.solve_unpivoted_any(&mut general);
                assert!(general
                    .iter()
                    .zip(&b)
                    .all(|(g, b)| g.to_bits() == b.to_bits()));
            }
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
    fn a_stiff_chain_is_factored_without_interchanges() {
        // M + K of a chain of unit springs with small masses, symmetric positive definite:
        // after elimination each pivot is about 1 against a sub-diagonal −1, so plain
        // partial pivoting would interchange rows at near-ties; the threshold keeps the
        // diagonal, and the solve is as accurate.
        let n = 200;
        let mut m = BandMatrix::zeros(n, 1, 1);
        for i in 0..n {
            m.add(i, i, 2.0 + 1e-6);
            if i + 1 < n {
                m.add(i, i + 1, -1.0);
                m.add(i + 1, i, -1.0);
            }
        }
        let lu = m.factorize().unwrap();
        assert!(!lu.interchanged);
        let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.1).cos()).collect();
        let mut b = vec![0.0; n];
        m.mul(&x, &mut b);
        lu.solve_in_place(&mut b);
        let err = max_difference(&x, &b);
        assert!(err < 1e-8, "{err}");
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
