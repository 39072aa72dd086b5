//! Small dense linear systems (a few axles' contact unknowns), solved in place. The contact
//! solve and the Hertz Newton step both need it; it lives here, below both.

/// Gaussian elimination with partial pivoting on a small dense system; returns x.
pub fn solve_dense(a: &mut [f64], b: &mut [f64], n: usize) -> Option<Vec<f64>> {
    for k in 0..n {
        let p = (k..n).max_by(|&i, &j| a[i * n + k].abs().total_cmp(&a[j * n + k].abs()))?;
        if a[p * n + k] == 0.0 || !a[p * n + k].is_finite() {
            return None;
        }
        if p != k {
            for c in 0..n {
                a.swap(k * n + c, p * n + c);
            }
            b.swap(k, p);
        }
        for i in k + 1..n {
            let f = a[i * n + k] / a[k * n + k];
            if f != 0.0 {
                // Row i less f × row k, on slices (the same operations, without a bounds
                // check each: the loop runs in vector registers).
                let (top, bottom) = a.split_at_mut(i * n);
                let pivot = &top[k * n + k..k * n + n];
                for (x, p) in bottom[k..n].iter_mut().zip(pivot) {
                    *x -= f * p;
                }
                b[i] -= f * b[k];
            }
        }
    }
    let mut x = vec![0.0; n];
    for i in (0..n).rev() {
        let s: f64 = (i + 1..n).map(|c| a[i * n + c] * x[c]).sum();
        x[i] = (b[i] - s) / a[i * n + i];
    }
    Some(x)
}
