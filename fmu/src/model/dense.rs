//! Small dense linear systems (a few axles' contact unknowns), solved in place, and the row
//! sums of a dense block against a vector (with the bits of a plain `sum`). The contact
//! solve, the Hertz Newton step and the modal deck need them; they live here, below all three.

/// Gaussian elimination with partial pivoting on a small dense system; returns x. Inlined, so
/// that a caller compiled for wider registers (the contact solve's) runs it in them too.
#[inline(always)]
pub fn solve_dense(a: &mut [f64], b: &mut [f64], n: usize) -> Option<Vec<f64>> {
    let mut x = Vec::new();
    solve_dense_into(a, b, n, &mut x)?;
    Some(x)
}

/// [`solve_dense`] into `x` (resized to n), for a caller that keeps it between solves.
#[inline(always)]
pub fn solve_dense_into(a: &mut [f64], b: &mut [f64], n: usize, x: &mut Vec<f64>) -> Option<()> {
    eliminate(a, b, n, 1)?;
    x.clear();
    x.resize(n, 0.0);
    back_substitute(a, b, n, 1, 0, x);
    Some(())
}

/// Reduces `a` (n × n, row-major) to upper triangular form with partial pivoting, and the
/// `m` right-hand sides `b` (n × m, row-major: row i holds entry i of each) with it; None if a
/// pivot is zero or not finite. One elimination serves [`solve_dense`] (m = 1) and
/// [`invert_dense`] (m = n), so each column of an inverse has the bits of its solve.
#[inline(always)]
fn eliminate(a: &mut [f64], b: &mut [f64], n: usize, m: usize) -> Option<()> {
    for k in 0..n {
        let p = (k..n).max_by(|&i, &j| a[i * n + k].abs().total_cmp(&a[j * n + k].abs()))?;
        if a[p * n + k] == 0.0 || !a[p * n + k].is_finite() {
            return None;
        }
        if p != k {
            for c in 0..n {
                a.swap(k * n + c, p * n + c);
            }
            for c in 0..m {
                b.swap(k * m + c, p * m + c);
            }
        }
        for i in k + 1..n {
            let f = a[i * n + k] / a[k * n + k];
            if f != 0.0 {
                // Row i less f × row k, on slices (the same operations, without a bounds
                // check each: the loops run in vector registers).
                let (top, bottom) = a.split_at_mut(i * n);
                let pivot = &top[k * n + k..k * n + n];
                for (x, p) in bottom[k..n].iter_mut().zip(pivot) {
                    *x -= f * p;
                }
                let (top, bottom) = b.split_at_mut(i * m);
                for (x, p) in bottom[..m].iter_mut().zip(&top[k * m..k * m + m]) {
                    *x -= f * p;
                }
            }
        }
    }
    Some(())
}

/// x = U⁻¹ b_j, for the upper triangle U that [`eliminate`] left in `a` and its column j of
/// the m right-hand sides `b`.
#[inline(always)]
fn back_substitute(a: &[f64], b: &[f64], n: usize, m: usize, j: usize, x: &mut [f64]) {
    for i in (0..n).rev() {
        let s: f64 = (i + 1..n).map(|c| a[i * n + c] * x[c]).sum();
        x[i] = (b[i * m + j] - s) / a[i * n + i];
    }
}

/// out[i] = Σ_k row(i)_k b_k for i < out.len(), each summed term by term from −0.0 as a plain
/// `sum` adds it (so with its bits), four rows at a time: their chains of adds are
/// independent, so the CPU runs them side by side instead of waiting on each in turn.
#[inline(always)]
pub fn row_sums<'a>(row: impl Fn(usize) -> &'a [f64], b: &[f64], out: &mut [f64]) {
    let count = out.len();
    let mut i = 0;
    while i + 4 <= count {
        let rows = [row(i), row(i + 1), row(i + 2), row(i + 3)];
        let mut acc = [-0.0; 4];
        for (k, &bk) in b.iter().enumerate() {
            for t in 0..4 {
                acc[t] += rows[t][k] * bk;
            }
        }
        out[i..i + 4].copy_from_slice(&acc);
        i += 4;
    }
    for (i, o) in out.iter_mut().enumerate().skip(i) {
        *o = row(i).iter().zip(b).map(|(a, b)| a * b).sum();
    }
}

/// Inverse of a small dense matrix (row-major), None if singular: the elimination of
/// `solve_dense` done once for the n columns of I, so that each column of the result has the
/// bits `solve_dense(a, e_j)` gives it.
#[inline(always)]
pub fn invert_dense(a: &[f64], n: usize) -> Option<Vec<f64>> {
    let mut work = InverseWork::default();
    invert_dense_with(a, n, &mut work)?;
    Some(work.inv)
}

/// Scratch of [`invert_dense_with`], kept by a caller that inverts many small blocks.
#[derive(Debug, Default)]
pub struct InverseWork {
    a: Vec<f64>,
    b: Vec<f64>,
    x: Vec<f64>,
    inv: Vec<f64>,
}

/// [`invert_dense`] in `work`'s vectors; returns the inverse, which stays in `work`.
#[inline(always)]
pub fn invert_dense_with<'w>(a: &[f64], n: usize, work: &'w mut InverseWork) -> Option<&'w [f64]> {
    let InverseWork { a: lu, b, x, inv } = work;
    lu.clear();
    lu.extend_from_slice(a);
    b.clear();
    b.resize(n * n, 0.0);
    for i in 0..n {
        b[i * n + i] = 1.0;
    }
    eliminate(lu, b, n, n)?;
    inv.clear();
    inv.resize(n * n, 0.0);
    x.clear();
    x.resize(n, 0.0);
    for j in 0..n {
        back_substitute(lu, b, n, n, j, x);
        for i in 0..n {
            inv[i * n + j] = x[i];
        }
    }
    Some(inv)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each column of the inverse has the bits of the solve against that column of I (the
    /// vehicles' blocks and the contact solve's results rest on it), and A A⁻¹ = I.
    #[test]
    fn the_inverse_is_the_solves_of_the_identity_to_the_bit() {
        let n = 5;
        // Diagonally weak, with a zero pivot to swap past and entries of mixed scales.
        let a: Vec<f64> = (0..n * n)
            .map(|k| {
                let (i, j) = (k / n, k % n);
                if i == 0 && j == 0 {
                    0.0
                } else {
                    ((i * 7 + j * 3) % 11) as f64 * 10f64.powi((i as i32 - j as i32) % 3) - 4.5
                }
            })
            .collect();
        let inv = invert_dense(&a, n).expect("regular");
        for j in 0..n {
            let mut e = vec![0.0; n];
            e[j] = 1.0;
            let x = solve_dense(&mut a.clone(), &mut e, n).expect("regular");
            for i in 0..n {
                assert_eq!(inv[i * n + j].to_bits(), x[i].to_bits(), "entry ({i}, {j})");
            }
        }
        for i in 0..n {
            for j in 0..n {
                let p: f64 = (0..n).map(|k| a[i * n + k] * inv[k * n + j]).sum();
                let want = if i == j { 1.0 } else { 0.0 };
                assert!((p - want).abs() < 1e-9, "(A A⁻¹)({i}, {j}) = {p}");
            }
        }
        assert!(invert_dense(&[1.0, 2.0, 2.0, 4.0], 2).is_none(), "singular");
    }

    /// Scratch kept from a larger inversion or solve (here full of NaN) changes no bit.
    #[test]
    fn kept_scratch_changes_no_bit() {
        let n = 4;
        let a: Vec<f64> = (0..n * n)
            .map(|k| {
                if k % (n + 1) == 0 {
                    5.0
                } else {
                    ((k * 7) % 5) as f64 - 2.2
                }
            })
            .collect();
        let inv = invert_dense(&a, n).expect("regular");
        let mut work = InverseWork {
            a: vec![f64::NAN; 50],
            b: vec![f64::NAN; 50],
            x: vec![f64::NAN; 9],
            inv: vec![f64::NAN; 50],
        };
        let again = invert_dense_with(&a, n, &mut work).expect("regular");
        assert_eq!(again.len(), n * n);
        for (x, y) in again.iter().zip(&inv) {
            assert_eq!(x.to_bits(), y.to_bits());
        }
        let b: Vec<f64> = (0..n).map(|i| i as f64 - 1.5).collect();
        let x = solve_dense(&mut a.clone(), &mut b.clone(), n).expect("regular");
        let mut kept = vec![f64::NAN; 9];
        solve_dense_into(&mut a.clone(), &mut b.clone(), n, &mut kept).expect("regular");
        assert_eq!(kept.len(), n);
        for (x, y) in kept.iter().zip(&x) {
            assert_eq!(x.to_bits(), y.to_bits());
        }
    }

    /// The interleaved row sums have the bits of a plain `sum` per row, for counts that do
    /// and do not fill the groups of four (terms of mixed signs and scales, so that the order
    /// of the adds shows in the last bits).
    #[test]
    fn row_sums_are_the_plain_sums_to_the_bit() {
        let len = 37;
        let b: Vec<f64> = (0..len)
            .map(|k| ((k * 13) % 7) as f64 - 3.1 + 1e-3 * k as f64)
            .collect();
        for count in [0, 1, 4, 7, 9] {
            let a: Vec<f64> = (0..count * len)
                .map(|k| (((k * 31) % 17) as f64 - 8.3) * 10f64.powi((k % 5) as i32 - 2))
                .collect();
            let mut out = vec![f64::NAN; count];
            row_sums(|i| &a[i * len..(i + 1) * len], &b, &mut out);
            for (i, o) in out.iter().enumerate() {
                let want: f64 = a[i * len..(i + 1) * len]
                    .iter()
                    .zip(&b)
                    .map(|(x, y)| x * y)
                    .sum();
                assert_eq!(o.to_bits(), want.to_bits(), "row {i} of {count}");
            }
        }
    }
}
