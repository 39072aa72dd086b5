//! Sparse symmetric matrices: assembly from element blocks, a CSR product for the right-hand
//! sides, and the sparse Cholesky factor (faer, AMD ordering) solved once per time step.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::linalg::cholesky::{
    CholeskySymbolicParams, SymbolicCholesky, SymmetricOrdering, factorize_symbolic_cholesky,
};
use faer::sparse::{SparseColMat, Triplet};
#[cfg(test)]
use faer::{Conj, MatMut, sparse::linalg::cholesky::LltRef};
use faer::{Par, Side};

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
/// indices (the mass and damping products of every Newmark right-hand side). The values are
/// stored in pairs [a, b] and the vectors are read in pairs [u, w]: one index, two 16-byte
/// loads and one two-lane multiply–add per entry.
#[derive(Clone, Debug)]
pub struct CsrPair {
    row_ptr: Vec<u32>,
    col: Vec<u32>,
    ab: Vec<[f64; 2]>,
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
        let mut ab = vec![[0.0; 2]; pattern.nnz()];
        for i in 0..a.n {
            let (s, e) = (pattern.row_ptr[i], pattern.row_ptr[i + 1]);
            for (slot, &j) in ab[s..e].iter_mut().zip(&pattern.col[s..e]) {
                *slot = [ca.get(i, j), cb.get(i, j)];
            }
        }
        // `mul_add` reads the vectors unchecked at these columns, and the indices are u32.
        assert!(
            pattern.col.iter().all(|&j| j < a.n) && pattern.nnz() < u32::MAX as usize,
            "CsrPair: an assembled entry lies outside the matrix"
        );
        CsrPair {
            row_ptr: pattern.row_ptr.iter().map(|&k| k as u32).collect(),
            col: pattern.col.iter().map(|&j| j as u32).collect(),
            ab,
        }
    }

    pub fn n(&self) -> usize {
        self.row_ptr.len() - 1
    }

    /// y += A u + B w, with `uw[j] = [u_j, w_j]`.
    pub fn mul_add(&self, uw: &[[f64; 2]], y: &mut [f64]) {
        let n = self.n();
        assert!(
            uw.len() >= n && y.len() >= n,
            "CsrPair::mul_add: vectors too short"
        );
        for (i, yi) in y.iter_mut().enumerate().take(n) {
            let (s, e) = (self.row_ptr[i] as usize, self.row_ptr[i + 1] as usize);
            let (cols, ab) = (&self.col[s..e], &self.ab[s..e]);
            // Two chains of sums per row (even and odd entries): a row's sum is one chain of
            // adds otherwise, and it is that chain, not the loads, that sets the pace.
            let mut acc = [[0.0; 2]; 2];
            let pairs = cols.chunks_exact(2).zip(ab.chunks_exact(2));
            for (j2, ab2) in pairs {
                for k in 0..2 {
                    // SAFETY: every column index comes from an assembly of this size n, and
                    // uw.len() >= n was asserted above.
                    let [u, w] = unsafe { *uw.get_unchecked(j2[k] as usize) };
                    acc[k][0] += ab2[k][0] * u;
                    acc[k][1] += ab2[k][1] * w;
                }
            }
            if cols.len() % 2 == 1 {
                let last = cols.len() - 1;
                // SAFETY: as above.
                let [u, w] = unsafe { *uw.get_unchecked(cols[last] as usize) };
                acc[0][0] += ab[last][0] * u;
                acc[0][1] += ab[last][1] * w;
            }
            *yi += (acc[0][0] + acc[0][1]) + (acc[1][0] + acc[1][1]);
        }
    }
}

/// The sparse LLᵀ factor of a symmetric positive definite matrix, so a solve allocates
/// nothing. faer orders (AMD) and factors; the solves run on a compact copy (see
/// `CompactFactor`): ~4x fewer instructions than faer's generic multi-column sparse
/// triangular solve on these very sparse factors (counted with callgrind).
///
/// Besides the whole solve it offers the pieces of one, so that a few unknowns can be read
/// from the solution, and a sparse right-hand side added, at the cost of the paths from those
/// unknowns to the root of the elimination tree (`Reach`) instead of a pass over all of them.
pub struct Cholesky {
    n: usize,
    factor: CompactFactor,
    /// Values of L as faer stored them.
    factor_len: usize,
    /// faer's own factor, kept in tests as the reference the compact passes are checked against.
    #[cfg(test)]
    reference: (SymbolicCholesky<usize>, Vec<f64>, MemBuffer),
}

/// The factor rewritten as A = Pᵀ U D Uᵀ P with U unit lower triangular (compressed columns,
/// u32 indices, diagonal dropped) and D⁻¹ stored. On these factors AMD leaves an elimination
/// tree close to a path (depth ~1400 of 5000 columns on the Wouri track), so a solve is a long
/// chain of dependent columns and its speed is the latency of one link: a unit diagonal keeps
/// the division (or even a multiplication) out of that chain.
struct CompactFactor {
    u: UnitFactor,
    perm: Vec<u32>,
    /// Position of each original unknown in the factor's order (the inverse of `perm`).
    perm_inv: Vec<u32>,
    /// The vector between the forward and the back pass, in the factor's order.
    mid: Vec<f64>,
    /// Work for the passes restricted to a reach; zero outside them.
    part: Vec<f64>,
}

/// U (by columns, below the diagonal) and D⁻¹: the arithmetic every pass shares, one column
/// at a time.
struct UnitFactor {
    col_ptr: Vec<u32>,
    row_idx: Vec<u32>,
    val: Vec<f64>,
    inv_diag: Vec<f64>,
    /// Per column, the first of its rows where they are a run of at least `DENSE_RUN`
    /// consecutive ones (a dense block, as the modal damping's on the deck makes), else
    /// `u32::MAX`: those columns go through contiguous, vectorised loops.
    run: Vec<u32>,
    /// The same factor as a narrow band, where it is one (the whole passes then use it).
    band: Option<Band>,
}

/// Rows a column needs in one consecutive run to take the dense loops. A banded factor's
/// columns (~6 values) stay far below it, so their passes keep their arithmetic.
const DENSE_RUN: usize = 32;

/// Half-width of the narrow band [`Band`] holds: a beam's two DOFs a node give columns whose
/// rows lie at most 4 below the diagonal (the deck's stiffness, whose solve is the modal
/// deck's static correction in every step of an assessment crossing).
const BAND: usize = 4;

/// U again, when every column's rows lie within `BAND` below its diagonal: column j's entry at
/// row j + o in `l[j][o - 1]`, and whether there is one in `present[j][o - 1]`. The whole passes
/// then carry the band's values from one column to the next in registers. In the general
/// passes each link of the chain (the parent's value, final only once its child has scattered
/// into it) is a store and a load; here it is one multiply and one subtraction. The same
/// operations on the same values in the same order: the same bits.
struct Band {
    l: Vec<[f64; BAND]>,
    present: Vec<[bool; BAND]>,
}

impl Band {
    /// The band of `u`'s columns, or None if a row lies outside it.
    fn of(u: &UnitFactor) -> Option<Band> {
        let n = u.n();
        let mut band = Band {
            l: vec![[0.0; BAND]; n],
            present: vec![[false; BAND]; n],
        };
        for j in 0..n {
            let (rows, vals) = u.column(j);
            for (&r, &v) in rows.iter().zip(vals) {
                let o = (r as usize).checked_sub(j + 1).filter(|&o| o < BAND)?;
                band.l[j][o] = v;
                band.present[j][o] = true;
            }
        }
        Some(band)
    }

    /// y ← U⁻¹ y: for j ascending, y_r −= U_rj y_j on the rows r of column j (`scatter`'s
    /// arithmetic). `w` holds y_j … y_{j+3} as the pass reaches j; y_{j+4}, which no column
    /// before j touches, is read as it enters.
    fn forward(&self, y: &mut [f64]) {
        let n = y.len();
        let at = |y: &[f64], i: usize| if i < n { y[i] } else { 0.0 };
        let mut w = [at(y, 0), at(y, 1), at(y, 2), at(y, 3)];
        for j in 0..n {
            let t_j = w[0];
            y[j] = t_j;
            let (l, p) = (&self.l[j], &self.present[j]);
            let mut w4 = at(y, j + 4);
            let sub = |x: f64, o: usize| if p[o] { x - l[o] * t_j } else { x };
            w[1] = sub(w[1], 0);
            w[2] = sub(w[2], 1);
            w[3] = sub(w[3], 2);
            w4 = sub(w4, 3);
            w = [w[1], w[2], w[3], w4];
        }
    }

    /// y ← U⁻ᵀ D⁻¹ y: for j descending, x_j = y_j / D_j − Σ U_rj x_r over the rows r of column j
    /// from the last to the first (`back_value`'s order). `w` holds x_{j+1} … x_{j+4}.
    fn back(&self, inv_diag: &[f64], y: &mut [f64]) {
        let mut w = [0.0; BAND];
        for j in (0..y.len()).rev() {
            let (l, p) = (&self.l[j], &self.present[j]);
            let mut acc = y[j] * inv_diag[j];
            for o in (0..BAND).rev() {
                if p[o] {
                    acc -= l[o] * w[o];
                }
            }
            y[j] = acc;
            w = [acc, w[0], w[1], w[2]];
        }
    }
}

impl UnitFactor {
    fn n(&self) -> usize {
        self.inv_diag.len()
    }

    #[inline(always)]
    fn column(&self, j: usize) -> (&[u32], &[f64]) {
        let (s, e) = (self.col_ptr[j] as usize, self.col_ptr[j + 1] as usize);
        (&self.row_idx[s..e], &self.val[s..e])
    }

    /// j's parent in the elimination tree: the first (smallest) row of its column.
    fn parent(&self, j: usize) -> Option<usize> {
        self.column(j).0.first().map(|&r| r as usize)
    }

    /// The forward pass's step at column j: t_r −= U_rj t_j for the rows r of the column.
    ///
    /// # Safety
    /// `t.len()` must be at least n (the passes give it `mid` or `part`, both of length n).
    #[inline(always)]
    unsafe fn scatter(&self, j: usize, t_j: f64, t: &mut [f64]) {
        debug_assert!(t.len() >= self.n());
        let (rows, vals) = self.column(j);
        if let Some(&first) = self.run.get(j).filter(|&&f| f != u32::MAX) {
            // The same operation on each row as below, on a contiguous stretch.
            let first = first as usize;
            for (t, &l) in t[first..first + vals.len()].iter_mut().zip(vals) {
                *t -= l * t_j;
            }
            return;
        }
        for (&r, &l) in rows.iter().zip(vals) {
            // SAFETY: `from_faer` checked every row index < n, and t.len() >= n.
            unsafe { *t.get_unchecked_mut(r as usize) -= l * t_j };
        }
    }

    /// The back pass's value at j, x_j = y_j / D_j − Σ_r U_rj x_r, from the x of j's
    /// ancestors (already in `x`). The rows are sorted, so going backwards the parent (the
    /// value finished last) comes in last: the sum of the other terms is ready before it.
    ///
    /// # Safety
    /// `x.len()` must be at least n (as for `scatter`).
    #[inline(always)]
    unsafe fn back_value(&self, j: usize, y_j: f64, x: &[f64]) -> f64 {
        debug_assert!(x.len() >= self.n());
        let (rows, vals) = self.column(j);
        let mut acc = y_j * self.inv_diag[j];
        if let Some(&first) = self.run.get(j).filter(|&&f| f != u32::MAX) {
            return acc - dense_dot(vals, &x[first as usize..first as usize + vals.len()]);
        }
        for (&r, &l) in rows.iter().zip(vals).rev() {
            // SAFETY: `from_faer` checked every row index < n, and x.len() >= n.
            acc -= l * unsafe { *x.get_unchecked(r as usize) };
        }
        acc
    }
}

/// Σ a_i b_i in eight interleaved partial sums (the dense columns' back pass).
fn dense_dot(a: &[f64], b: &[f64]) -> f64 {
    let mut acc = [0.0; 8];
    let (ca, cb) = (a.chunks_exact(8), b.chunks_exact(8));
    let tail: f64 = (ca.remainder().iter().zip(cb.remainder())).fold(0.0, |s, (x, y)| s + x * y);
    for (x, y) in ca.zip(cb) {
        for k in 0..8 {
            acc[k] += x[k] * y[k];
        }
    }
    ((acc[0] + acc[4]) + (acc[1] + acc[5])) + ((acc[2] + acc[6]) + (acc[3] + acc[7])) + tail
}

/// Some unknowns of a factored system and every ancestor of theirs in the elimination tree:
/// the only positions the forward pass from those unknowns, or the back pass to them, touches.
#[derive(Clone, Debug, Default)]
pub struct Reach {
    /// The unknowns, sorted, without repeats.
    dofs: Vec<usize>,
    /// Their positions in the factor's order.
    positions: Vec<u32>,
    /// The reach in the factor's order, ascending.
    nodes: Vec<u32>,
}

/// A sparse vector on one path of the elimination tree (positions in the factor's order,
/// ascending): the scaled forward pass from one unknown.
#[derive(Clone, Debug, Default)]
pub struct Path {
    positions: Vec<u32>,
    values: Vec<f64>,
}

impl Reach {
    pub fn dofs(&self) -> &[usize] {
        &self.dofs
    }
}

impl CompactFactor {
    fn from_faer(
        symbolic: &SymbolicCholesky<usize>,
        values: &[f64],
    ) -> Result<CompactFactor, String> {
        use faer::sparse::linalg::cholesky::SymbolicCholeskyRaw;
        let SymbolicCholeskyRaw::Simplicial(simplicial) = symbolic.raw() else {
            return Err("the factor is not simplicial".into());
        };
        let n = symbolic.nrows();
        let (cp, ri) = (simplicial.col_ptr(), simplicial.row_idx());
        if n >= u32::MAX as usize || ri.len() >= u32::MAX as usize || values.len() != ri.len() {
            return Err(format!(
                "the factor is too large for u32 indices ({} values)",
                ri.len()
            ));
        }
        // The passes index without bounds checks: every index must be in range, and each
        // column must hold its (positive) diagonal first and then rows below it.
        let well_formed = cp.len() == n + 1
            && cp[n] == ri.len()
            && (0..n).all(|j| {
                cp[j] < cp[j + 1]
                    && ri[cp[j]] == j
                    && values[cp[j]] > 0.0
                    && ri[cp[j] + 1..cp[j + 1]].iter().all(|&r| r > j && r < n)
            });
        if !well_formed {
            return Err("the factor's structure is not the expected one".into());
        }
        let perm: Vec<u32> = match symbolic.perm() {
            Some(p) => p.arrays().0.iter().map(|&i| i as u32).collect(),
            None => (0..n as u32).collect(),
        };
        let mut perm_inv = vec![0u32; n];
        for (k, &p) in perm.iter().enumerate() {
            perm_inv[p as usize] = k as u32;
        }
        let mut col_ptr = Vec::with_capacity(n + 1);
        let mut row_idx = Vec::with_capacity(ri.len() - n);
        let mut val = Vec::with_capacity(ri.len() - n);
        let mut inv_diag = Vec::with_capacity(n);
        col_ptr.push(0u32);
        for j in 0..n {
            let d = values[cp[j]];
            inv_diag.push(1.0 / (d * d));
            for k in cp[j] + 1..cp[j + 1] {
                row_idx.push(ri[k] as u32);
                val.push(values[k] / d);
            }
            col_ptr.push(row_idx.len() as u32);
        }
        let run = (0..n)
            .map(|j| {
                let rows = &row_idx[col_ptr[j] as usize..col_ptr[j + 1] as usize];
                match (rows.first(), rows.last()) {
                    (Some(&a), Some(&b))
                        if rows.len() >= DENSE_RUN && (b - a) as usize + 1 == rows.len() =>
                    {
                        a
                    }
                    _ => u32::MAX,
                }
            })
            .collect();
        let mut u = UnitFactor {
            col_ptr,
            row_idx,
            val,
            inv_diag,
            run,
            band: None,
        };
        u.band = Band::of(&u);
        Ok(CompactFactor {
            u,
            perm,
            perm_inv,
            mid: vec![0.0; n],
            part: vec![0.0; n],
        })
    }

    /// mid ← U⁻¹ P b.
    fn forward(&mut self, b: &[f64]) {
        for (m, &p) in self.mid.iter_mut().zip(&self.perm) {
            *m = b[p as usize];
        }
        let (u, y) = (&self.u, &mut self.mid);
        if let Some(band) = &u.band {
            band.forward(y);
            return;
        }
        for j in 0..y.len() {
            // SAFETY: mid has length n.
            unsafe { u.scatter(j, y[j], y) };
        }
    }

    /// b ← Pᵀ U⁻ᵀ D⁻¹ mid.
    fn back(&mut self, b: &mut [f64]) {
        let (u, y) = (&self.u, &mut self.mid);
        match &u.band {
            Some(band) => band.back(&u.inv_diag, y),
            None => {
                for j in (0..y.len()).rev() {
                    // SAFETY: mid has length n.
                    y[j] = unsafe { u.back_value(j, y[j], y) };
                }
            }
        }
        for (&m, &p) in self.mid.iter().zip(&self.perm) {
            b[p as usize] = m;
        }
    }

    fn forward_path(&mut self, dof: usize) -> Path {
        let t = &mut self.part;
        let mut positions = Vec::new();
        let mut j = self.perm_inv[dof] as usize;
        t[j] = 1.0;
        loop {
            // Every row of column j is an ancestor of j, so on the path.
            positions.push(j as u32);
            // SAFETY: part has length n.
            unsafe { self.u.scatter(j, t[j], t) };
            match self.u.parent(j) {
                Some(parent) => j = parent,
                None => break,
            }
        }
        let values = positions
            .iter()
            .map(|&p| std::mem::take(&mut t[p as usize]) * self.u.inv_diag[p as usize].sqrt())
            .collect();
        Path { positions, values }
    }

    /// (A⁻¹ e_dof) at the unknowns `first .. first + out.len()`: the forward pass from the
    /// unknown on its path, then a whole back pass. Every value is a function of the factor and
    /// `dof` alone (the back pass always runs over every column, whatever is read).
    fn inverse_column(&mut self, dof: usize, first: usize, out: &mut [f64]) {
        let t = &mut self.part;
        let mut j = self.perm_inv[dof] as usize;
        t[j] = 1.0;
        loop {
            // SAFETY: part has length n.
            unsafe { self.u.scatter(j, t[j], t) };
            match self.u.parent(j) {
                Some(parent) => j = parent,
                None => break,
            }
        }
        for j in (0..t.len()).rev() {
            // SAFETY: part has length n.
            t[j] = unsafe { self.u.back_value(j, t[j], t) };
        }
        for (o, &p) in out.iter_mut().zip(&self.perm_inv[first..]) {
            *o = t[p as usize];
        }
        t.fill(0.0);
    }

    fn reach(&self, dofs: &[usize]) -> Reach {
        let mut dofs = dofs.to_vec();
        dofs.sort_unstable();
        dofs.dedup();
        let positions: Vec<u32> = dofs.iter().map(|&d| self.perm_inv[d]).collect();
        let mut nodes = Vec::new();
        let mut seen = vec![false; self.perm.len()];
        for &p in &positions {
            // Up the tree until a node already collected: the rest of the path is in.
            let mut j = Some(p as usize);
            while let Some(k) = j.filter(|&k| !seen[k]) {
                seen[k] = true;
                nodes.push(k as u32);
                j = self.u.parent(k);
            }
        }
        nodes.sort_unstable();
        Reach {
            dofs,
            positions,
            nodes,
        }
    }

    /// (A⁻¹ b) at the reach's unknowns, given mid = U⁻¹ P b: the back pass on the reach only
    /// (every row of a column is an ancestor, so the reach is closed under the pass).
    fn solution_at(&mut self, reach: &Reach, out: &mut [f64]) {
        let x = &mut self.part;
        for &j in reach.nodes.iter().rev() {
            let j = j as usize;
            // SAFETY: part has length n.
            x[j] = unsafe { self.u.back_value(j, self.mid[j], x) };
        }
        for (o, &p) in out.iter_mut().zip(&reach.positions) {
            *o = x[p as usize];
        }
        for &j in &reach.nodes {
            x[j as usize] = 0.0;
        }
    }

    /// mid ← mid − U⁻¹ P q, with q nonzero only at the reach's unknowns (`q[k]` at
    /// `reach.dofs[k]`): the forward pass on the reach only.
    fn subtract_forward(&mut self, reach: &Reach, q: &[f64]) {
        let t = &mut self.part;
        for (&p, &v) in reach.positions.iter().zip(q) {
            t[p as usize] = v;
        }
        for &j in &reach.nodes {
            let j = j as usize;
            let t_j = std::mem::take(&mut t[j]); // nothing writes to j any more: only descendants do
            if t_j != 0.0 {
                // SAFETY: part has length n.
                unsafe { self.u.scatter(j, t_j, t) };
                self.mid[j] -= t_j;
            }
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
        let factor = CompactFactor::from_faer(&symbolic, &values)?;
        Ok(Cholesky {
            n,
            factor,
            factor_len: values.len(),
            #[cfg(test)]
            reference: (symbolic, values, work),
        })
    }

    /// Overwrites `b` with A⁻¹ b.
    pub fn solve_in_place(&mut self, b: &mut [f64]) {
        debug_assert_eq!(b.len(), self.n);
        self.factor.forward(b);
        self.factor.back(b);
    }

    /// The forward pass from unknown `dof` alone, scaled: D^(-1/2) U⁻¹ P e_dof, so that
    /// (A⁻¹)_{de} is the dot product of two such vectors. Nonzero only on the path from the
    /// unknown's position to the root.
    pub fn forward_path(&mut self, dof: usize) -> Path {
        self.factor.forward_path(dof)
    }

    /// (A⁻¹)_{de} from the paths of d and e: the dot product of their common positions.
    /// Two paths to the root of a tree share exactly a tail, from where they meet to the root.
    /// Symmetric to the last bit: the entry does not depend on which unknown came first.
    pub fn inverse_entry(&self, d: &Path, e: &Path) -> f64 {
        // Once the paths have met they agree to the root: the length of the shared tail is
        // found by bisection on "the k-th position from the end agrees".
        let (pd, pe) = (&d.positions, &e.positions);
        let agrees = |k: usize| pd[pd.len() - k] == pe[pe.len() - k];
        let (mut lo, mut hi) = (0, pd.len().min(pe.len())); // agrees(lo) (or lo = 0); hi bounds
        while lo < hi {
            let mid = (lo + hi).div_ceil(2);
            if agrees(mid) {
                lo = mid;
            } else {
                hi = mid - 1;
            }
        }
        let shared = lo;
        let a = &d.values[d.values.len() - shared..];
        let b = &e.values[e.values.len() - shared..];
        // Four partial sums (the tails run to ~1400 terms), in a fixed order.
        let mut acc = [0.0; 4];
        let (a4, b4) = (a.chunks_exact(4), b.chunks_exact(4));
        let (ra, rb) = (a4.remainder(), b4.remainder());
        for (x, y) in a4.zip(b4) {
            for k in 0..4 {
                acc[k] += x[k] * y[k];
            }
        }
        for (k, (x, y)) in ra.iter().zip(rb).enumerate() {
            acc[k] += x * y;
        }
        (acc[0] + acc[1]) + (acc[2] + acc[3])
    }

    /// A piece of one column of A⁻¹: `out[k]` = (A⁻¹)_{first + k, dof}, from one forward pass
    /// on the unknown's path and one whole back pass (the cost of half a solve). The values do
    /// not depend on `first` or `out.len()`; `first + out.len()` must not exceed n.
    pub fn inverse_column(&mut self, dof: usize, first: usize, out: &mut [f64]) {
        assert!(
            dof < self.n && first + out.len() <= self.n,
            "inverse_column: unknowns out of range"
        );
        self.factor.inverse_column(dof, first, out);
    }

    /// The reach of `dofs` (any order, repeats allowed), for `solution_at`/`subtract_forward`.
    pub fn reach(&self, dofs: &[usize]) -> Reach {
        self.factor.reach(dofs)
    }

    /// First half of a solve: keeps U⁻¹ P b inside, for `solution_at`, `subtract_forward`
    /// and `finish_solve`.
    pub fn start_solve(&mut self, b: &[f64]) {
        debug_assert_eq!(b.len(), self.n);
        self.factor.forward(b);
    }

    /// (A⁻¹ b') at the reach's unknowns, `out[k]` at `reach.dofs()[k]`, where b' is the
    /// right-hand side as it stands (after any `subtract_forward`).
    pub fn solution_at(&mut self, reach: &Reach, out: &mut [f64]) {
        debug_assert_eq!(out.len(), reach.dofs.len());
        self.factor.solution_at(reach, out);
    }

    /// Subtracts q from the right-hand side of the started solve, q nonzero only at the
    /// reach's unknowns (`q[k]` at `reach.dofs()[k]`).
    pub fn subtract_forward(&mut self, reach: &Reach, q: &[f64]) {
        debug_assert_eq!(q.len(), reach.dofs.len());
        self.factor.subtract_forward(reach, q);
    }

    /// Second half of the started solve: `b` ← A⁻¹ b'.
    pub fn finish_solve(&mut self, b: &mut [f64]) {
        debug_assert_eq!(b.len(), self.n);
        self.factor.back(b);
    }

    /// faer's own solve: the reference the compact passes are tested against.
    #[cfg(test)]
    fn solve_with_faer(&mut self, b: &mut [f64]) {
        let (symbolic, values, work) = &mut self.reference;
        let rhs = MatMut::from_column_major_slice_mut(b, self.n, 1);
        LltRef::new(symbolic, values).solve_in_place_with_conj(
            Conj::No,
            rhs,
            Par::Seq,
            MemStack::new(work),
        );
    }

    /// Number of stored values of the factor L (a measure of the cost of one solve).
    pub fn factor_len(&self) -> usize {
        self.factor_len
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
        let mut b_faer = b.clone();
        chol.solve_in_place(&mut b);
        chol.solve_with_faer(&mut b_faer);
        for i in 0..n {
            assert!((b[i] - x[i]).abs() < 1e-12);
            assert!((b[i] - b_faer[i]).abs() < 1e-13);
        }
    }

    /// A shifted Laplacian on a side × side grid: SPD, and AMD reorders it thoroughly.
    fn grid_laplacian(side: usize) -> Assembly {
        let n = side * side;
        let mut a = Assembly::new(n);
        for i in 0..side {
            for j in 0..side {
                let k = i * side + j;
                a.add(k, k, 4.5 + 0.01 * k as f64);
                for (di, dj) in [(0, 1), (1, 0)] {
                    if i + di < side && j + dj < side {
                        let m = (i + di) * side + j + dj;
                        a.add(k, m, -1.0);
                        a.add(m, k, -1.0);
                    }
                }
            }
        }
        a
    }

    /// A banded matrix with a dense block, as the modal damping makes of the deck: the dense
    /// columns take the contiguous loops, and the solves and inverse entries still equal
    /// faer's.
    #[test]
    fn a_dense_block_takes_the_dense_loops_and_solves_alike() {
        let (band, block) = (40, 60);
        let n = band + block;
        let mut a = Assembly::new(n);
        for i in 0..n {
            a.add(
                i,
                i,
                4.0 + 0.01 * i as f64 + if i >= band { block as f64 } else { 0.0 },
            );
            if i + 1 < n {
                a.add(i, i + 1, -1.0);
                a.add(i + 1, i, -1.0);
            }
        }
        for i in band..n {
            for j in band..n {
                if i != j {
                    a.add(i, j, 0.5 / (1.0 + (i as f64 - j as f64).abs()));
                }
            }
        }
        let mut chol = Cholesky::new(&a.to_csr()).unwrap();
        let dense = chol.factor.u.run.iter().filter(|&&r| r != u32::MAX).count();
        assert!(dense >= block - DENSE_RUN - 1, "{dense} dense columns");
        let b: Vec<f64> = (0..n).map(|i| (0.3 * i as f64).cos()).collect();
        let (mut x, mut x_faer) = (b.clone(), b.clone());
        chol.solve_in_place(&mut x);
        chol.solve_with_faer(&mut x_faer);
        for i in 0..n {
            assert!(
                (x[i] - x_faer[i]).abs() < 1e-14,
                "{i}: {} vs {}",
                x[i],
                x_faer[i]
            );
        }
        let paths: Vec<Path> = (0..n).map(|d| chol.forward_path(d)).collect();
        inverse_entries_match_faer(&mut chol, &paths, [0, band - 1, band, n - 1]);
    }

    /// A continuous beam's stiffness (two DOFs a node, pinned at three supports), as the modal
    /// deck factors for its static correction: its factor is a narrow band, whose passes give
    /// the general passes' bits and faer's solution; a grid's factor is no band.
    #[test]
    fn a_beams_factor_takes_the_band_passes_with_the_general_passes_bits() {
        let elements = 60;
        let n_nodes = elements + 1;
        // Node i: w at 2i, θ at 2i + 1; w held at the ends and at the middle support.
        let held = [0, elements / 2, elements];
        let mut dof = vec![None; 2 * n_nodes];
        let mut n = 0;
        for (k, d) in dof.iter_mut().enumerate() {
            if !(k % 2 == 0 && held.contains(&(k / 2))) {
                *d = Some(n);
                n += 1;
            }
        }
        let mut a = Assembly::new(n);
        for e in 0..elements {
            // Unequal lengths and stiffnesses, so that no two columns are alike.
            let l = 2.0 + 0.05 * e as f64;
            let ei = 3.0e9 * (1.0 + 0.1 * (e as f64).sin());
            let dofs = [dof[2 * e], dof[2 * e + 1], dof[2 * e + 2], dof[2 * e + 3]];
            a.add_block(&dofs, &crate::model::beam::stiffness(ei, l), 1.0);
        }
        let mut chol = Cholesky::new(&a.to_csr()).unwrap();
        assert!(chol.factor.u.band.is_some(), "a beam's factor is a band");
        let b: Vec<f64> = (0..n).map(|i| 1e3 * (0.7 * i as f64).cos()).collect();
        let mut banded = b.clone();
        chol.solve_in_place(&mut banded);
        let mut faer = b.clone();
        chol.solve_with_faer(&mut faer);
        let band = chol.factor.u.band.take();
        let mut general = b.clone();
        chol.solve_in_place(&mut general);
        chol.factor.u.band = band;
        let scale = faer.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        for i in 0..n {
            assert_eq!(banded[i].to_bits(), general[i].to_bits(), "unknown {i}");
            assert!((banded[i] - faer[i]).abs() <= 1e-12 * scale, "unknown {i}");
        }
        let grid = Cholesky::new(&grid_laplacian(12).to_csr()).unwrap();
        assert!(grid.factor.u.band.is_none(), "a grid's factor is no band");
    }

    /// Every entry A⁻¹(d, e), for each column e given, from the forward paths equals faer's
    /// full solve, both ways round.
    fn inverse_entries_match_faer(
        chol: &mut Cholesky,
        paths: &[Path],
        columns: impl IntoIterator<Item = usize>,
    ) {
        let n = paths.len();
        for e in columns {
            let mut column = vec![0.0; n];
            column[e] = 1.0;
            chol.solve_with_faer(&mut column);
            for d in 0..n {
                let entry = chol.inverse_entry(&paths[d], &paths[e]);
                assert!((entry - column[d]).abs() < 1e-14, "({d}, {e})");
                assert_eq!(entry, chol.inverse_entry(&paths[e], &paths[d]));
            }
        }
    }

    /// Entries of A⁻¹ from forward paths equal faer's full solves, both ways round.
    #[test]
    fn inverse_entries_equal_full_solves() {
        let n = 81;
        let a = grid_laplacian(9);
        let mut chol = Cholesky::new(&a.to_csr()).unwrap();
        let perm = &chol.factor.perm;
        assert!(perm.iter().enumerate().any(|(k, &p)| p as usize != k));
        let paths: Vec<Path> = (0..n).map(|d| chol.forward_path(d)).collect();
        assert!(
            chol.factor.part.iter().all(|&v| v == 0.0),
            "work vector left clean"
        );
        inverse_entries_match_faer(&mut chol, &paths, 0..n);
    }

    /// Pieces of columns of A⁻¹ equal faer's full solves, whatever piece is read.
    #[test]
    fn inverse_columns_equal_full_solves() {
        let n = 81;
        let mut chol = Cholesky::new(&grid_laplacian(9).to_csr()).unwrap();
        for d in [0, 17, 40, 80] {
            let mut column = vec![0.0; n];
            column[d] = 1.0;
            chol.solve_with_faer(&mut column);
            let mut whole = vec![0.0; n];
            chol.inverse_column(d, 0, &mut whole);
            assert!(
                chol.factor.part.iter().all(|&v| v == 0.0),
                "work left clean"
            );
            for e in 0..n {
                assert!((whole[e] - column[e]).abs() < 1e-14, "({e}, {d})");
            }
            let mut piece = vec![0.0; 7];
            chol.inverse_column(d, 30, &mut piece);
            assert_eq!(piece[..], whole[30..37]);
        }
    }

    /// Reading a few unknowns of a solution and subtracting a sparse right-hand side through
    /// the reach gives what whole solves give.
    #[test]
    fn passes_on_a_reach_equal_whole_solves() {
        let a = grid_laplacian(9);
        let n = 81;
        let mut chol = Cholesky::new(&a.to_csr()).unwrap();
        let dofs = [40, 3, 77, 41, 3];
        let reach = chol.reach(&dofs);
        assert_eq!(reach.dofs(), &[3, 40, 41, 77]);
        assert!(
            reach.nodes.len() < n,
            "a reach this small must not cover the grid"
        );
        let b: Vec<f64> = (0..n).map(|i| (0.3 * i as f64).sin()).collect();
        let q = [0.5, -1.0, 2.0, 0.25];
        let mut expected = b.clone();
        chol.solve_with_faer(&mut expected);
        chol.start_solve(&b);
        let mut at = [0.0; 4];
        chol.solution_at(&reach, &mut at);
        for (k, &d) in reach.dofs().iter().enumerate() {
            assert!((at[k] - expected[d]).abs() < 1e-14, "unknown {d}");
        }
        chol.subtract_forward(&reach, &q);
        let mut x = vec![0.0; n];
        chol.finish_solve(&mut x);
        let mut expected = b.clone();
        for (k, &d) in reach.dofs().iter().enumerate() {
            expected[d] -= q[k];
        }
        chol.solve_with_faer(&mut expected);
        for i in 0..n {
            assert!((x[i] - expected[i]).abs() < 1e-14, "row {i}");
        }
        // The work vector is left clean: a second use gives the same answer.
        chol.start_solve(&b);
        chol.subtract_forward(&reach, &q);
        let mut again = vec![0.0; n];
        chol.finish_solve(&mut again);
        assert_eq!(x, again);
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
        let uw: Vec<[f64; 2]> = u.iter().zip(&w).map(|(&u, &w)| [u, w]).collect();
        CsrPair::new(&a, &b).mul_add(&uw, &mut got);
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
