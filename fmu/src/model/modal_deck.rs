//! The deck integrated in its own modes (issue 17), as modal moving-load tools do: used where
//! the modal damping's dense matrix would otherwise make every step cost O(n_d²), namely on
//! the direct track, the assessment's runs: with moving loads, and with vehicles on the rigid
//! contact (their couplings solved against the deck's flexibility over a step, which this
//! module gives, by `ModalContactSolver`). Owns the kept modes, their Newmark step and the
//! way back to the deck's DOFs. docs/model.md, "The deck in its own modes", says what it
//! keeps and costs.

use super::deck::DeckModes;
use super::dense::row_sums;
use super::newmark::Newmark;
use super::sparse::{Assembly, Cholesky};

/// Modes kept up to this multiple of `damping_f_max`: the modes up to f_max carry ξ_b exactly,
/// those up to twice it ξ_b ω/ω_max ∈ (ξ_b, 2ξ_b] as in the nodal formulation; above, the
/// modes respond quasi-statically (their static part is kept exactly, see `ModalDeck::step`).
pub const KEPT_MODES_FACTOR: f64 = 2.0;

/// Decks of more DOFs than this carry vehicles in the nodal formulation: the modal one keeps
/// the deck's flexibility over a step dense (n² values per step length, 18 MB at this size).
pub const VEHICLES_MAX_DOFS: usize = 1500;

/// The deck's kept modes and what a step needs of them.
pub struct ModalDeck {
    /// Deck DOFs (the whole system on the direct track with moving loads).
    n: usize,
    /// Kept modes.
    r: usize,
    /// Mode shapes, M-orthonormal, column-major: φ_j on every DOF at `phi[j n .. (j + 1) n]`,
    /// so that both products of a step read it contiguously.
    phi: Vec<f64>,
    omega2: Vec<f64>,
    /// Modal damping coefficient per mode, 2ξ_i ω_i.
    damping: Vec<f64>,
    /// The deck's stiffness factored, for the static part of the modes left out.
    stiffness: Cholesky,
    /// The products with Φ in 256- or 512-bit registers (`Products`), chosen once at run time.
    products: Products,
    /// Scratch of the modes' size: the modal loads, then the static correction's weights.
    p: Vec<f64>,
    /// Φ row by row (every kept mode at DOF i at `rows[i r .. (i + 1) r]`) and K⁻¹ dense,
    /// row-major: what carrying vehicles needs (`carry_vehicles`); empty for moving loads.
    rows: Vec<f64>,
    inverse_stiffness: Vec<f64>,
}

/// The modal state: q, q̇, q̈ of the kept modes, one after the other (3r values).
pub type ModalState = Vec<f64>;

impl ModalDeck {
    /// From every mode of the deck (`Deck::all_modes`), the damping ratio ξ_b and f_max [Hz]
    /// of `damping_model` modal, and the deck's stiffness.
    pub fn new(
        modes: &DeckModes,
        xi: f64,
        f_max: f64,
        stiffness: &Assembly,
    ) -> Result<ModalDeck, String> {
        let (omega, shapes, _, _) = modes;
        let n = shapes.nrows();
        let (w_max, beta) = cut_off(xi, f_max);
        let r = omega
            .iter()
            .take_while(|&&w| w <= KEPT_MODES_FACTOR * w_max)
            .count()
            .max(1)
            .min(n);
        let mut phi = vec![0.0; n * r];
        for j in 0..r {
            for i in 0..n {
                phi[j * n + i] = shapes[(i, j)];
            }
        }
        let omega2 = omega[..r].iter().map(|w| w * w).collect();
        // The nodal formulation's C = βK + Σ_{ω ≤ ω_max} d_i (Mφ_i)(Mφ_i)ᵀ in modal terms.
        let damping = omega[..r]
            .iter()
            .map(|&w| {
                if w <= w_max {
                    2.0 * xi * w
                } else {
                    beta * w * w
                }
            })
            .collect();
        Ok(ModalDeck {
            n,
            r,
            phi,
            omega2,
            damping,
            stiffness: Cholesky::new(&stiffness.to_csr())?,
            products: Products::detect(),
            p: vec![0.0; r],
            rows: Vec::new(),
            inverse_stiffness: Vec::new(),
        })
    }

    /// Makes the deck ready to carry vehicles (`flexibility`, `free_response`): Φ by rows and
    /// K⁻¹, n solves with the stiffness' factor, symmetric to the last bit.
    pub fn carry_vehicles(&mut self) {
        let (n, r) = (self.n, self.r);
        self.rows = (0..n * r).map(|k| self.phi[(k % r) * n + k / r]).collect();
        let mut inverse = vec![0.0; n * n];
        let mut e = vec![0.0; n];
        for i in 0..n {
            e.fill(0.0);
            e[i] = 1.0;
            self.stiffness.solve_in_place(&mut e);
            inverse[i * n..(i + 1) * n].copy_from_slice(&e);
        }
        for i in 0..n {
            for j in 0..i {
                let v = 0.5 * (inverse[i * n + j] + inverse[j * n + i]);
                inverse[i * n + j] = v;
                inverse[j * n + i] = v;
            }
        }
        self.inverse_stiffness = inverse;
    }

    /// Whether `carry_vehicles` made it ready for vehicles.
    pub fn carries_vehicles(&self) -> bool {
        !self.inverse_stiffness.is_empty()
    }

    /// The deck's flexibility over a step, F = K⁻¹ + Φ (D⁻¹ − Ω⁻²) Φᵀ (D the modes'
    /// `step_stiffness`): the displacements `step` gives at the step's end per unit load
    /// then, the modes' known part apart. Dense, row-major, symmetric to the last bit; needs
    /// `carry_vehicles`.
    pub fn flexibility(&self, nm: &Newmark) -> Vec<f64> {
        let (n, r) = (self.n, self.r);
        let g: Vec<f64> = (0..r)
            .map(|j| {
                1.0 / step_stiffness(nm, self.omega2[j], self.damping[j]) - 1.0 / self.omega2[j]
            })
            .collect();
        let mut f = self.inverse_stiffness.clone();
        let mut t = vec![0.0; r];
        for i in 0..n {
            let row_i = &self.rows[i * r..(i + 1) * r];
            for ((t, p), g) in t.iter_mut().zip(row_i).zip(&g) {
                *t = p * g;
            }
            for e in i..n {
                let row_e = &self.rows[e * r..(e + 1) * r];
                let s: f64 = t.iter().zip(row_e).map(|(a, b)| a * b).sum();
                f[i * n + e] += s;
                if e != i {
                    f[e * n + i] += s;
                }
            }
        }
        f
    }

    /// The deck's displacement at `dofs` at the step's end if no load acted then, the kept
    /// modes' known part x₀ = Φ D⁻¹ (y_m + 2ξω y_c) of the modal state `state` (`step` adds
    /// the load's part, F f), into `x0`; `w` is scratch. Needs `carry_vehicles`.
    pub fn free_response(
        &self,
        nm: &Newmark,
        state: &[f64],
        dofs: &[usize],
        w: &mut Vec<f64>,
        x0: &mut Vec<f64>,
    ) {
        let r = self.r;
        let (q, rest) = state.split_at(r);
        let (qd, qdd) = rest.split_at(r);
        w.clear();
        w.extend((0..r).map(|j| {
            let (ym, yc) = nm.predictor(q[j], qd[j], qdd[j]);
            (ym + self.damping[j] * yc) / step_stiffness(nm, self.omega2[j], self.damping[j])
        }));
        x0.clear();
        x0.resize(dofs.len(), 0.0);
        row_sums(|i| &self.rows[dofs[i] * r..(dofs[i] + 1) * r], w, x0);
    }

    pub fn modes(&self) -> usize {
        self.r
    }

    /// The modal state of the deck at rest in static equilibrium under `f`.
    pub fn statics(&self, f: &[f64]) -> ModalState {
        let mut state = vec![0.0; 3 * self.r];
        let mut p = vec![0.0; self.r];
        self.products.project(&self.phi, self.n, f, &mut p);
        for j in 0..self.r {
            state[j] = p[j] / self.omega2[j];
        }
        state
    }

    /// The modal state of the deck moving in mode `mode` alone with displacement `scale` φ
    /// (at rest, accelerating as the free mode does), or None if the mode is not kept.
    pub fn in_mode(&self, mode: usize, scale: f64) -> Option<ModalState> {
        (mode < self.r).then(|| {
            let mut state = vec![0.0; 3 * self.r];
            state[mode] = scale;
            state[2 * self.r + mode] = -self.omega2[mode] * scale;
            state
        })
    }

    /// v = Φ q̇ of the modal state `state` (a step leaves v alone: nothing in it reads v).
    pub fn velocities(&self, state: &[f64], v: &mut [f64]) {
        let qd = &state[self.r..2 * self.r];
        self.products.expand(&self.phi, self.n, [qd], [v]);
    }

    /// One Newmark step of every kept mode under the deck loads `f` at the step's end, then
    /// the deck's DOFs: x = Φ q + (K⁻¹ f − Φ Ω⁻² Φᵀ f) (the modes left out, statically) and
    /// a = Φ q̈; v = Φ q̇ where asked (vehicles' dampers read it), else on request
    /// (`velocities`). `work` is scratch of the deck's size.
    #[allow(clippy::too_many_arguments)]
    pub fn step(
        &mut self,
        nm: &Newmark,
        f: &[f64],
        state: &mut [f64],
        x: &mut [f64],
        a: &mut [f64],
        v: Option<&mut [f64]>,
        work: &mut Vec<f64>,
    ) {
        let r = self.r;
        let p = &mut self.p;
        self.products.project(&self.phi, self.n, f, p);
        let (q, rest) = state.split_at_mut(r);
        let (qd, qdd) = rest.split_at_mut(r);
        for j in 0..r {
            let (ym, yc) = nm.predictor(q[j], qd[j], qdd[j]);
            let q_new = (p[j] + ym + self.damping[j] * yc)
                / step_stiffness(nm, self.omega2[j], self.damping[j]);
            let a_new = nm.a0 * (q_new - q[j]) - nm.a2 * qd[j] - nm.a3 * qdd[j];
            qd[j] += nm.a6 * qdd[j] + nm.a7 * a_new;
            qdd[j] = a_new;
            q[j] = q_new;
            // The weight of φ_j in x: q minus the static response the correction adds back.
            p[j] = q_new - p[j] / self.omega2[j];
        }
        // x and a (and v) in one pass over Φ (it is read once a step, not twice).
        match v {
            None => self.products.expand(
                &self.phi,
                self.n,
                [&self.p[..], &qdd[..]],
                [&mut *x, &mut *a],
            ),
            Some(v) => self.products.expand(
                &self.phi,
                self.n,
                [&self.p[..], &qdd[..], &qd[..]],
                [&mut *x, &mut *a, v],
            ),
        }
        work.clear();
        work.extend_from_slice(&f[..self.n]);
        self.stiffness.solve_in_place(work);
        for (xi, wi) in x.iter_mut().zip(work.iter()) {
            *xi += wi;
        }
    }
}

/// A mode's effective stiffness over a step, ω² + a0 + a1 · 2ξω (`damping` = 2ξω): what
/// `ModalDeck::step` divides by.
fn step_stiffness(nm: &Newmark, omega2: f64, damping: f64) -> f64 {
    omega2 + nm.a0 + nm.a1 * damping
}

/// The part of the modal damping that is not βK, Σ_{ω_i ≤ ω_max} d_i (Mφ_i)(Mφ_i)ᵀ on the
/// deck's DOFs (`damping_model` modal in the nodal formulation), kept as its factors for the
/// products of a step: 2 n_d r multiply-adds, contiguous, instead of the n_d² of its dense form
/// (which the step's factor still holds).
pub struct ModalDamping {
    /// The deck's first DOF and DOF count.
    first: usize,
    n: usize,
    /// U = M Φ of the modes up to ω_max, column-major (n rows), and their d_i.
    u: Vec<f64>,
    d: Vec<f64>,
    /// β = 2ξ_b/ω_max, the factor of K in C.
    pub beta: f64,
    products: Products,
}

/// ω_max = 2π f_max and β = 2ξ_b/ω_max of `damping_model` modal (docs/model.md).
fn cut_off(xi: f64, f_max: f64) -> (f64, f64) {
    let w_max = 2.0 * std::f64::consts::PI * f_max;
    (w_max, 2.0 * xi / w_max)
}

impl ModalDamping {
    /// From the deck's dense modes (`Deck::all_modes`), ξ_b and f_max [Hz]; the caller adds
    /// the stiffness-proportional part, `beta` K, to C.
    pub fn new(modes: &DeckModes, first: usize, xi: f64, f_max: f64) -> ModalDamping {
        let (omega, phi, m, _) = modes;
        let n = phi.nrows();
        let (w_max, beta) = cut_off(xi, f_max);
        let r = omega.iter().take_while(|&&w| w <= w_max).count();
        let m_phi = m * phi.get(.., ..r);
        let mut u = vec![0.0; n * r];
        for j in 0..r {
            for i in 0..n {
                u[j * n + i] = m_phi[(i, j)];
            }
        }
        let d = omega[..r]
            .iter()
            .map(|&w| 2.0 * xi * w - beta * w * w)
            .collect();
        ModalDamping {
            first,
            n,
            u,
            d,
            beta,
            products: Products::detect(),
        }
    }

    /// Its dense form, symmetric to the last bit, into `c` (for the step's factor).
    pub fn add_dense(&self, c: &mut Assembly) {
        let (n, r) = (self.n, self.d.len());
        let u = faer::Mat::from_fn(n, r, |i, k| self.u[k * n + i]);
        let ud = faer::Mat::from_fn(n, r, |i, k| self.u[k * n + i] * self.d[k]);
        let dense = &ud * u.transpose();
        for i in 0..n {
            for j in 0..n {
                c.add(
                    self.first + i,
                    self.first + j,
                    0.5 * (dense[(i, j)] + dense[(j, i)]),
                );
            }
        }
    }

    /// y += U D Uᵀ w on the deck's DOFs (`w`, `y`: the whole track/deck vectors).
    pub fn mul_add(&self, w: &[f64], y: &mut [f64]) {
        let (n, r) = (self.n, self.d.len());
        let mut p = vec![0.0; r];
        let w = &w[self.first..self.first + n];
        self.products.project(&self.u, n, w, &mut p);
        for (p, d) in p.iter_mut().zip(&self.d) {
            *p *= d;
        }
        let mut out = vec![0.0; n];
        self.products.expand(&self.u, n, [&p], [&mut out]);
        for (y, o) in y[self.first..self.first + n].iter_mut().zip(&out) {
            *y += o;
        }
    }
}

/// The two products of a step with the column-major mode matrix Φ (n rows): p = Φᵀ f and
/// y = Φ z for two z at once, the step's inner loops. Each result is a sum in a fixed order,
/// whatever the register width: `expand` sums every row over the modes one after the other
/// (the vector lanes are rows), `project` every mode over the rows in eight interleaved
/// partial sums. Where the CPU has FMA (x86-64 since 2013) each multiply-add is fused, in
/// 256-bit registers, or in 512-bit ones where it has AVX-512F (twice the multiply-adds a
/// cycle on CPUs with full-width units, the same bits: only more rows and modes are in flight
/// at once); elsewhere it is a multiply then an add. Fused and unfused round differently in
/// the last bits, as faer's eigensolver (which gives Φ) already does between CPUs.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Products {
    Separate,
    Fused256,
    Fused512,
}

/// Rows of `expand` summed together in registers: 16 rows × 2 products are eight 256-bit
/// accumulators (32 rows, eight 512-bit ones), enough independent sums to hide the latency
/// of an add.
const ROWS: usize = 16;
const ROWS_512: usize = 32;
/// Partial sums of each of `project`'s dot products (two 256-bit registers, one 512-bit).
const LANES: usize = 8;
/// Modes `project` takes at once, so that each stretch of f is loaded once for all of them
/// (four modes: eight 256-bit accumulators; eight: eight 512-bit ones).
const MODES: usize = 4;
const MODES_512: usize = 8;

impl Products {
    /// The widest products this CPU runs.
    fn detect() -> Products {
        [Products::Fused512, Products::Fused256]
            .into_iter()
            .find(|p| p.supported())
            .unwrap_or(Products::Separate)
    }

    /// Whether this CPU has every instruction set these products are compiled for.
    fn supported(self) -> bool {
        #[cfg(target_arch = "x86_64")]
        let (fma, avx512) = (
            std::arch::is_x86_feature_detected!("avx2")
                && std::arch::is_x86_feature_detected!("fma"),
            std::arch::is_x86_feature_detected!("avx512f"),
        );
        #[cfg(not(target_arch = "x86_64"))]
        let (fma, avx512) = (false, false);
        match self {
            Products::Separate => true,
            Products::Fused256 => fma,
            Products::Fused512 => fma && avx512,
        }
    }

    /// Whether the multiply-adds are fused (one rounding each).
    #[cfg(test)]
    fn fused(self) -> bool {
        self != Products::Separate
    }

    /// p_j = φ_jᵀ f, over the stretch of f that is not zero (the DOFs under the axles).
    fn project(self, phi: &[f64], n: usize, f: &[f64], p: &mut [f64]) {
        let f = &f[..n];
        let lo = f.iter().position(|&v| v != 0.0).unwrap_or(n);
        let hi = f.iter().rposition(|&v| v != 0.0).map_or(lo, |i| i + 1);
        let f = &f[lo..hi];
        match self {
            #[cfg(target_arch = "x86_64")]
            // SAFETY: a Fused512 is only made where `supported` found AVX2, FMA and AVX-512F
            // (by `detect`; in tests after asking it), all that `project_512` needs.
            Products::Fused512 => unsafe { project_512(phi, n, f, lo, p) },
            #[cfg(target_arch = "x86_64")]
            // SAFETY: a Fused256 is only made where `supported` found AVX2 and FMA, all that
            // `project_fma` needs.
            Products::Fused256 => unsafe { project_fma(phi, n, f, lo, p) },
            _ => project_body::<Separate, MODES>(phi, n, f, lo, p),
        }
    }

    /// y[k] = Φ z[k] on every row, for each k.
    fn expand<const K: usize>(self, phi: &[f64], n: usize, z: [&[f64]; K], y: [&mut [f64]; K]) {
        match self {
            #[cfg(target_arch = "x86_64")]
            // SAFETY: as in `project`, this CPU has AVX2, FMA and AVX-512F, all `expand_512` needs.
            Products::Fused512 => unsafe { expand_512(phi, n, z, y) },
            #[cfg(target_arch = "x86_64")]
            // SAFETY: as in `project`, this CPU has AVX2 and FMA, all that `expand_fma` needs.
            Products::Fused256 => unsafe { expand_fma(phi, n, z, y) },
            _ => expand_body::<Separate, K, ROWS>(phi, n, z, y),
        }
    }
}

/// a b + c, fused (one rounding) or not (two).
trait MulAdd {
    fn mul_add(a: f64, b: f64, c: f64) -> f64;
}

struct Fused;
struct Separate;

impl MulAdd for Fused {
    #[inline(always)]
    fn mul_add(a: f64, b: f64, c: f64) -> f64 {
        a.mul_add(b, c)
    }
}

impl MulAdd for Separate {
    #[inline(always)]
    fn mul_add(a: f64, b: f64, c: f64) -> f64 {
        a * b + c
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn project_fma(phi: &[f64], n: usize, f: &[f64], lo: usize, p: &mut [f64]) {
    project_body::<Fused, MODES>(phi, n, f, lo, p);
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn expand_fma<const K: usize>(phi: &[f64], n: usize, z: [&[f64]; K], y: [&mut [f64]; K]) {
    expand_body::<Fused, K, ROWS>(phi, n, z, y);
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma,avx512f")]
fn project_512(phi: &[f64], n: usize, f: &[f64], lo: usize, p: &mut [f64]) {
    project_body::<Fused, MODES_512>(phi, n, f, lo, p);
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma,avx512f")]
fn expand_512<const K: usize>(phi: &[f64], n: usize, z: [&[f64]; K], y: [&mut [f64]; K]) {
    expand_body::<Fused, K, ROWS_512>(phi, n, z, y);
}

/// p_j = Σ_i φ_j(lo + i) f_i for every mode j, `G` modes at a time; each in `LANES` partial
/// sums combined in one fixed order, so `G` does not change a bit.
#[inline(always)]
fn project_body<M: MulAdd, const G: usize>(
    phi: &[f64],
    n: usize,
    f: &[f64],
    lo: usize,
    p: &mut [f64],
) {
    let len = f.len();
    let full = len - len % LANES;
    let column = |j: usize| &phi[j * n + lo..j * n + lo + len];
    let finish = |acc: &[f64; LANES], col: &[f64]| {
        let tail = (full..len).fold(0.0, |s, i| M::mul_add(col[i], f[i], s));
        ((acc[0] + acc[4]) + (acc[1] + acc[5])) + ((acc[2] + acc[6]) + (acc[3] + acc[7])) + tail
    };
    let mut j = 0;
    while j + G <= p.len() {
        let cols: [&[f64]; G] = std::array::from_fn(|c| column(j + c));
        let mut acc = [[0.0; LANES]; G];
        for i in (0..full).step_by(LANES) {
            let g = &f[i..i + LANES];
            for (acc, col) in acc.iter_mut().zip(&cols) {
                let c = &col[i..i + LANES];
                for k in 0..LANES {
                    acc[k] = M::mul_add(c[k], g[k], acc[k]);
                }
            }
        }
        for (c, acc) in acc.iter().enumerate() {
            p[j + c] = finish(acc, cols[c]);
        }
        j += G;
    }
    for (j, pj) in p.iter_mut().enumerate().skip(j) {
        let col = column(j);
        let mut acc = [0.0; LANES];
        for i in (0..full).step_by(LANES) {
            for k in 0..LANES {
                acc[k] = M::mul_add(col[i + k], f[i + k], acc[k]);
            }
        }
        *pj = finish(&acc, col);
    }
}

/// y[k] = Φ z[k] for each k, `B` rows at a time, each row summed over the modes in order.
#[inline(always)]
fn expand_body<M: MulAdd, const K: usize, const B: usize>(
    phi: &[f64],
    n: usize,
    z: [&[f64]; K],
    y: [&mut [f64]; K],
) {
    let mut y = y;
    let mut i0 = 0;
    while i0 + B <= n {
        expand_block::<M, K, B>(phi, n, &z, &mut y, i0);
        i0 += B;
    }
    if i0 < n && n >= B {
        // The last rows as the block ending at row n: the rows it shares with the one before
        // come out the same, being the same sums in the same order.
        expand_block::<M, K, B>(phi, n, &z, &mut y, n - B);
        return;
    }
    // Fewer rows than a block: one at a time, each summed in the same order as above.
    for i in i0..n {
        let mut s = [0.0; K];
        for (j, phi_j) in phi
            .chunks_exact(n)
            .take(z.first().map_or(0, |z| z.len()))
            .enumerate()
        {
            for (s, z) in s.iter_mut().zip(&z) {
                *s = M::mul_add(phi_j[i], z[j], *s);
            }
        }
        for (y, s) in y.iter_mut().zip(s) {
            y[i] = s;
        }
    }
}

/// Rows `i0 .. i0 + B` of `expand_body`'s products, summed in registers.
#[inline(always)]
fn expand_block<M: MulAdd, const K: usize, const B: usize>(
    phi: &[f64],
    n: usize,
    z: &[&[f64]; K],
    y: &mut [&mut [f64]; K],
    i0: usize,
) {
    let r = z.first().map_or(0, |z| z.len());
    let mut s = [[0.0; B]; K];
    for j in 0..r {
        let col = &phi[j * n + i0..j * n + i0 + B];
        for (s, z) in s.iter_mut().zip(z) {
            let c = z[j];
            for k in 0..B {
                s[k] = M::mul_add(col[k], c, s[k]);
            }
        }
    }
    for (y, s) in y.iter_mut().zip(&s) {
        y[i0..i0 + B].copy_from_slice(s);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A mode matrix of `n` rows and `r` columns with entries of mixed signs and sizes.
    fn matrix(n: usize, r: usize) -> Vec<f64> {
        (0..n * r)
            .map(|k| ((k as f64) * 0.731).sin() * (1.0 + (k % 7) as f64))
            .collect()
    }

    /// Every kernel this CPU has, on every row count around their blocks (so the last rows
    /// as an overlapping block and one at a time too), against the products written out
    /// plainly: the unfused kernel's expansion is the plain sum bit for bit (the same
    /// additions in the same order); its projection and the fused kernels differ only by
    /// rounding; the 256- and 512-bit fused kernels agree to the last bit.
    #[test]
    fn products_equal_the_plain_sums() {
        let kernels: Vec<Products> = [Products::Separate, Products::Fused256, Products::Fused512]
            .into_iter()
            .filter(|p| p.supported())
            .collect();
        assert_eq!(kernels.last(), Some(&Products::detect()));
        let sizes = [
            (1, 1),
            (15, 3),
            (16, 4),
            (17, 5),
            (31, 9),
            (33, 11),
            (40, 9),
            (64, 13),
            (295, 102),
        ];
        for (n, r) in sizes {
            let phi = matrix(n, r);
            let z0: Vec<f64> = (0..r).map(|j| (j as f64 * 0.37).cos()).collect();
            let z1: Vec<f64> = (0..r).map(|j| 1.0 / (1.0 + j as f64)).collect();
            let z2: Vec<f64> = (0..r).map(|j| (j as f64 * 1.3).sin()).collect();
            let f: Vec<f64> = (0..n)
                .map(|i| if i % 3 == 0 { 0.0 } else { i as f64 })
                .collect();
            let plain_y = |z: &[f64]| -> Vec<f64> {
                (0..n)
                    .map(|i| (0..r).fold(0.0, |s, j| s + phi[j * n + i] * z[j]))
                    .collect()
            };
            let plain_p: Vec<f64> = (0..r)
                .map(|j| (0..n).map(|i| phi[j * n + i] * f[i]).sum())
                .collect();
            let scale = |v: &[f64]| v.iter().fold(1.0f64, |m, x| m.max(x.abs()));
            let mut fused_results: Vec<[Vec<f64>; 4]> = Vec::new();
            for &products in &kernels {
                let (mut y0, mut y1) = (vec![0.0; n], vec![0.0; n]);
                products.expand(&phi, n, [&z0, &z1], [&mut y0, &mut y1]);
                let (mut v0, mut v1, mut v2) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
                products.expand(&phi, n, [&z0, &z1, &z2], [&mut v0, &mut v1, &mut v2]);
                assert_eq!((&v0, &v1), (&y0, &y1), "n {n}, r {r}: 2 or 3 at once");
                let mut p = vec![0.0; r];
                products.project(&phi, n, &f, &mut p);
                for (got, want) in [
                    (&y0, plain_y(&z0)),
                    (&y1, plain_y(&z1)),
                    (&v2, plain_y(&z2)),
                    (&p, plain_p.clone()),
                ] {
                    let tol = 1e-13 * scale(&want) * (n.max(r) as f64);
                    for (g, w) in got.iter().zip(&want) {
                        assert!(
                            (g - w).abs() <= tol,
                            "{products:?}, n {n}, r {r}: {g} vs {w}"
                        );
                    }
                }
                if products.fused() {
                    fused_results.push([y0, y1, v2, p]);
                } else {
                    assert_eq!(
                        y0,
                        plain_y(&z0),
                        "n {n}, r {r}: the same sums in the same order"
                    );
                }
            }
            if let [a, b] = &fused_results[..] {
                assert_eq!(
                    a, b,
                    "n {n}, r {r}: 256- and 512-bit kernels, the same bits"
                );
            }
        }
    }

    /// The factored product of the modal damping equals its dense form's.
    #[test]
    fn modal_damping_product_equals_its_dense_form() {
        let deck = super::super::deck::Deck::new(&[12.0, 15.0], 1.5, true, 2.0e9, 4.0e3, 3);
        let modes = deck.all_modes().expect("modes");
        let damping = ModalDamping::new(&modes, deck.first_dof, 0.02, 300.0);
        assert!(
            damping.d.len() > 3,
            "{} modes below 300 Hz",
            damping.d.len()
        );
        let total = deck.first_dof + deck.n_dofs;
        let mut dense = Assembly::new(total);
        damping.add_dense(&mut dense);
        let csr = dense.to_csr();
        let w: Vec<f64> = (0..total).map(|i| (0.4 * i as f64).sin()).collect();
        let mut want = vec![0.5; total];
        csr.mul_add(&w, &mut want);
        let mut got = vec![0.5; total];
        damping.mul_add(&w, &mut got);
        let scale = want.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for (g, x) in got.iter().zip(&want) {
            assert!((g - x).abs() <= 1e-12 * scale, "{g} vs {x}");
        }
        assert_eq!(got[..deck.first_dof], [0.5; 3], "nothing outside the deck");
    }
}
