//! Sparse symmetric matrices: assembly from element blocks, a CSR product for the right-hand
//! sides, and the sparse Cholesky factor (faer, AMD ordering) solved once per time step.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::linalg::cholesky::{
    CholeskySymbolicParams, LltRef, SymbolicCholesky, SymmetricOrdering,
    factorize_symbolic_cholesky,
};
use faer::sparse::{SparseColMat, Triplet};
use faer::{Conj, MatMut, Par, Side};

/// Entries of a symmetric matrix being assembled; duplicates add up.
#[derive(Clone, Debug, Default)]
pub struct Assembly {
    n: usize,
    entries: Vec<(usize, usize, f64)>,
}

impl Assembly {
    pub fn new(n: usize) -> Self {
        Self {
            n,
            entries: Vec::new(),
        }
    }

    pub fn add(&mut self, i: usize, j: usize, v: f64) {
        if v != 0.0 {
            self.entries.push((i, j, v));
        }
    }

    /// Adds `scale · block` at the DOFs `dofs`; `None` marks a constrained DOF (dropped).
    pub fn add_block<const N: usize>(
        &mut self,
        dofs: &[Option<usize>; N],
        block: &[[f64; N]; N],
        scale: f64,
    ) {
        for (a, da) in dofs.iter().enumerate() {
            for (b, db) in dofs.iter().enumerate() {
                if let (Some(i), Some(j)) = (da, db) {
                    self.add(*i, *j, scale * block[a][b]);
                }
            }
        }
    }

    /// Adds `k · v vᵀ` for a sparse vector v given as (dof, coefficient) pairs.
    pub fn add_outer(&mut self, v: &[(usize, f64)], k: f64) {
        for &(i, a) in v {
            for &(j, b) in v {
                self.add(i, j, k * a * b);
            }
        }
    }

    /// Adds every entry of `other` scaled by `scale`.
    pub fn add_scaled(&mut self, other: &Assembly, scale: f64) {
        debug_assert_eq!(self.n, other.n);
        self.entries
            .extend(other.entries.iter().map(|&(i, j, v)| (i, j, scale * v)));
    }

    pub fn to_csr(&self) -> Csr {
        let n = self.n;
        let mut sorted = self.entries.clone();
        sorted.sort_unstable_by_key(|e| (e.0, e.1));
        let mut row_ptr = vec![0usize; n + 1];
        let mut col = Vec::with_capacity(sorted.len());
        let mut val: Vec<f64> = Vec::with_capacity(sorted.len());
        let mut last: Option<(usize, usize)> = None;
        for (i, j, v) in sorted {
            if last == Some((i, j)) {
                if let Some(x) = val.last_mut() {
                    *x += v;
                }
            } else {
                col.push(j);
                val.push(v);
                row_ptr[i + 1] += 1;
                last = Some((i, j));
            }
        }
        for i in 0..n {
            row_ptr[i + 1] += row_ptr[i];
        }
        Csr {
            n,
            row_ptr,
            col,
            val,
        }
    }
}

/// Compressed sparse rows of a square matrix.
#[derive(Clone, Debug)]
pub struct Csr {
    pub n: usize,
    row_ptr: Vec<usize>,
    col: Vec<usize>,
    val: Vec<f64>,
}

impl Csr {
    /// y += A x.
    pub fn mul_add(&self, x: &[f64], y: &mut [f64]) {
        for (i, yi) in y.iter_mut().enumerate().take(self.n) {
            let (s, e) = (self.row_ptr[i], self.row_ptr[i + 1]);
            let mut acc = 0.0;
            for k in s..e {
                acc += self.val[k] * x[self.col[k]];
            }
            *yi += acc;
        }
    }

    pub fn nnz(&self) -> usize {
        self.val.len()
    }

    /// Entry (i, j), 0 if not stored.
    pub fn get(&self, i: usize, j: usize) -> f64 {
        let (s, e) = (self.row_ptr[i], self.row_ptr[i + 1]);
        match self.col[s..e].binary_search(&j) {
            Ok(k) => self.val[s + k],
            Err(_) => 0.0,
        }
    }

    /// Rows as (column, value) pairs.
    pub fn row(&self, i: usize) -> impl Iterator<Item = (usize, f64)> + '_ {
        let (s, e) = (self.row_ptr[i], self.row_ptr[i + 1]);
        self.col[s..e]
            .iter()
            .copied()
            .zip(self.val[s..e].iter().copied())
    }
}

/// Two matrices on one sparsity pattern, so that y += A u + B w is one pass over the
/// indices (the mass and damping products of every Newmark right-hand side).
#[derive(Clone, Debug)]
pub struct CsrPair {
    row_ptr: Vec<usize>,
    col: Vec<u32>,
    a: Vec<f64>,
    b: Vec<f64>,
}

impl CsrPair {
    pub fn new(a: &Assembly, b: &Assembly) -> CsrPair {
        let mut both = Assembly::new(a.n);
        both.entries
            .extend(a.entries.iter().map(|&(i, j, _)| (i, j, 1.0)));
        both.entries
            .extend(b.entries.iter().map(|&(i, j, _)| (i, j, 1.0)));
        let pattern = both.to_csr();
        let (ca, cb) = (a.to_csr(), b.to_csr());
        let mut pair = CsrPair {
            row_ptr: pattern.row_ptr.clone(),
            col: pattern.col.iter().map(|&j| j as u32).collect(),
            a: vec![0.0; pattern.nnz()],
            b: vec![0.0; pattern.nnz()],
        };
        for i in 0..a.n {
            for k in pattern.row_ptr[i]..pattern.row_ptr[i + 1] {
                let j = pattern.col[k];
                pair.a[k] = ca.get(i, j);
                pair.b[k] = cb.get(i, j);
            }
        }
        pair
    }

    /// y += A u + B w.
    pub fn mul_add(&self, u: &[f64], w: &[f64], y: &mut [f64]) {
        for (i, yi) in y.iter_mut().enumerate().take(self.row_ptr.len() - 1) {
            let (s, e) = (self.row_ptr[i], self.row_ptr[i + 1]);
            let mut acc = 0.0;
            for ((&j, &a), &b) in self.col[s..e].iter().zip(&self.a[s..e]).zip(&self.b[s..e]) {
                let j = j as usize;
                acc += a * u[j] + b * w[j];
            }
            *yi += acc;
        }
    }
}

/// The sparse LLᵀ factor of a symmetric positive definite matrix, so a solve allocates
/// nothing. faer orders (AMD) and factors; the solve runs on a compact copy of L (u32 indices,
/// diagonal first in each column): ~4x fewer instructions than faer's generic multi-column
/// sparse triangular solve on these very sparse factors (counted with callgrind).
pub struct Cholesky {
    symbolic: SymbolicCholesky<usize>,
    values: Vec<f64>,
    work: MemBuffer,
    n: usize,
    compact: Option<CompactFactor>,
}

/// L in compressed columns with the diagonal first, and the fill-reducing permutation.
struct CompactFactor {
    col_ptr: Vec<u32>,
    row_idx: Vec<u32>,
    val: Vec<f64>,
    perm: Vec<u32>,
    scratch: Vec<f64>,
}

impl CompactFactor {
    fn from_faer(symbolic: &SymbolicCholesky<usize>, values: &[f64]) -> Option<CompactFactor> {
        use faer::sparse::linalg::cholesky::SymbolicCholeskyRaw;
        let SymbolicCholeskyRaw::Simplicial(simplicial) = symbolic.raw() else {
            return None;
        };
        let n = symbolic.nrows();
        let (cp, ri) = (simplicial.col_ptr(), simplicial.row_idx());
        if n >= u32::MAX as usize || ri.len() >= u32::MAX as usize || values.len() != ri.len() {
            return None;
        }
        for j in 0..n {
            if cp[j] >= cp[j + 1] || ri[cp[j]] != j {
                return None; // the diagonal must lead its column
            }
        }
        // `solve` indexes without bounds checks: every index must be in range.
        if cp.len() != n + 1 || cp[n] != ri.len() || ri.iter().any(|&r| r >= n) {
            return None;
        }
        let perm: Vec<u32> = match symbolic.perm() {
            Some(p) => p.arrays().0.iter().map(|&i| i as u32).collect(),
            None => (0..n as u32).collect(),
        };
        Some(CompactFactor {
            col_ptr: cp.iter().map(|&i| i as u32).collect(),
            row_idx: ri.iter().map(|&i| i as u32).collect(),
            val: values.to_vec(),
            perm,
            scratch: vec![0.0; n],
        })
    }

    /// b ← A⁻¹ b with A = Pᵀ L Lᵀ P.
    fn solve(&mut self, b: &mut [f64]) {
        let y = &mut self.scratch;
        for (yi, &p) in y.iter_mut().zip(&self.perm) {
            *yi = b[p as usize];
        }
        let n = y.len();
        for j in 0..n {
            // L y = P b, column by column
            let (s, e) = (self.col_ptr[j] as usize, self.col_ptr[j + 1] as usize);
            let yj = y[j] / self.val[s];
            y[j] = yj;
            for (&r, &l) in self.row_idx[s + 1..e].iter().zip(&self.val[s + 1..e]) {
                // SAFETY: `from_faer` checked every row index < n = y.len().
                unsafe { *y.get_unchecked_mut(r as usize) -= l * yj };
            }
        }
        for j in (0..n).rev() {
            // Lᵀ x = y, row by row of Lᵀ
            let (s, e) = (self.col_ptr[j] as usize, self.col_ptr[j + 1] as usize);
            let mut acc = y[j];
            for (&r, &l) in self.row_idx[s + 1..e].iter().zip(&self.val[s + 1..e]) {
                // SAFETY: `from_faer` checked every row index < n = y.len().
                acc -= l * unsafe { *y.get_unchecked(r as usize) };
            }
            y[j] = acc / self.val[s];
        }
        for (yi, &p) in y.iter().zip(&self.perm) {
            b[p as usize] = *yi;
        }
    }
}

impl Cholesky {
    /// Factors `a` (only its lower triangle is read). Fails if `a` is not positive definite.
    pub fn new(a: &Csr) -> Result<Cholesky, String> {
        let n = a.n;
        let mut triplets = Vec::with_capacity(a.nnz());
        for i in 0..n {
            for (j, v) in a.row(i) {
                if i >= j {
                    triplets.push(Triplet::new(i, j, v));
                }
            }
        }
        let mat = SparseColMat::<usize, f64>::try_new_from_triplets(n, n, &triplets)
            .map_err(|e| format!("sparse matrix: {e:?}"))?;
        let symbolic = factorize_symbolic_cholesky(
            mat.symbolic(),
            Side::Lower,
            SymmetricOrdering::Amd,
            CholeskySymbolicParams {
                // Simplicial: these factors (~6 values per column) are too sparse for
                // supernodes to pay; measured 4.6x faster per solve on the Wouri track.
                supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SIMPLICIAL,
                ..Default::default()
            },
        )
        .map_err(|e| format!("symbolic Cholesky: {e:?}"))?;
        let mut values = vec![0.0; symbolic.len_val()];
        let scratch = symbolic
            .factorize_numeric_llt_scratch::<f64>(Par::Seq, Default::default())
            .or(symbolic.solve_in_place_scratch::<f64>(1, Par::Seq));
        let mut work = MemBuffer::try_new(scratch).map_err(|_| "out of memory".to_string())?;
        symbolic
            .factorize_numeric_llt(
                &mut values,
                mat.as_ref(),
                Side::Lower,
                LltRegularization::default(),
                Par::Seq,
                MemStack::new(&mut work),
                Default::default(),
            )
            .map_err(|e| format!("matrix is not positive definite ({e:?})"))?;
        let compact = CompactFactor::from_faer(&symbolic, &values);
        Ok(Cholesky {
            symbolic,
            values,
            work,
            n,
            compact,
        })
    }

    /// Overwrites `b` with A⁻¹ b.
    pub fn solve_in_place(&mut self, b: &mut [f64]) {
        debug_assert_eq!(b.len(), self.n);
        if let Some(compact) = &mut self.compact {
            compact.solve(b);
        } else {
            self.solve_with_faer(b);
        }
    }

    /// faer's own solve: the fallback, and the reference the compact solve is tested against.
    pub fn solve_with_faer(&mut self, b: &mut [f64]) {
        let rhs = MatMut::from_column_major_slice_mut(b, self.n, 1);
        LltRef::new(&self.symbolic, &self.values).solve_in_place_with_conj(
            Conj::No,
            rhs,
            Par::Seq,
            MemStack::new(&mut self.work),
        );
    }

    /// Number of stored values of the factor L (a measure of the cost of one solve).
    pub fn factor_len(&self) -> usize {
        self.values.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cholesky_solves_a_tridiagonal_system() {
        let n = 50;
        let mut a = Assembly::new(n);
        for i in 0..n {
            a.add(i, i, 2.0);
            if i + 1 < n {
                a.add(i, i + 1, -1.0);
                a.add(i + 1, i, -1.0);
            }
        }
        a.add(0, 0, 1.0); // duplicates add up
        let csr = a.to_csr();
        assert_eq!(csr.get(0, 0), 3.0);
        let x: Vec<f64> = (0..n).map(|i| (i as f64).sin()).collect();
        let mut b = vec![0.0; n];
        csr.mul_add(&x, &mut b);
        let mut chol = Cholesky::new(&csr).unwrap();
        assert!(chol.compact.is_some());
        let mut b_faer = b.clone();
        chol.solve_in_place(&mut b);
        chol.solve_with_faer(&mut b_faer);
        for i in 0..n {
            assert!((b[i] - x[i]).abs() < 1e-12);
            assert!((b[i] - b_faer[i]).abs() < 1e-13);
        }
    }

    #[test]
    fn pair_product_equals_the_two_products() {
        let n = 6;
        let (mut a, mut b) = (Assembly::new(n), Assembly::new(n));
        for i in 0..n {
            a.add(i, i, 1.0 + i as f64);
            b.add(i, (i + 2) % n, 0.5 * i as f64);
        }
        let u: Vec<f64> = (0..n).map(|i| i as f64 - 2.0).collect();
        let w: Vec<f64> = (0..n).map(|i| (i as f64).cos()).collect();
        let mut expected = vec![0.0; n];
        a.to_csr().mul_add(&u, &mut expected);
        b.to_csr().mul_add(&w, &mut expected);
        let mut got = vec![0.0; n];
        CsrPair::new(&a, &b).mul_add(&u, &w, &mut got);
        for i in 0..n {
            assert!((got[i] - expected[i]).abs() < 1e-14);
        }
    }

    #[test]
    fn indefinite_matrix_is_an_error_not_a_panic() {
        let mut a = Assembly::new(2);
        a.add(0, 0, 1.0);
        a.add(1, 1, -1.0);
        assert!(Cholesky::new(&a.to_csr()).is_err());
    }
}
