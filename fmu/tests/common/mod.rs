//! Independent reference solutions for the validation tests: closed forms and small solvers
//! written here from the textbook physics, sharing no code with `railbridge_fmu::model`.
//! Each test file uses a part of it.
#![allow(dead_code)]

use railbridge_fmu::model::{Outputs, Parameters, System};
use std::f64::consts::PI;

// ---------------------------------------------------------------------------------------------
// Running the model
// ---------------------------------------------------------------------------------------------

/// Builds the model and advances it step by step (one internal step `dt` per call) to `t_end`,
/// handing the outputs after every step to `each`. Returns the model at `t_end`.
pub fn run(params: Parameters, t_end: f64, mut each: impl FnMut(f64, &Outputs)) -> System {
    let dt = params.dt;
    let mut system = System::new(params).unwrap_or_else(|e| panic!("cannot build the model: {e}"));
    let steps = (t_end / dt - 1e-9).ceil().max(0.0) as usize;
    for i in 1..=steps {
        let t = (i as f64 * dt).min(t_end);
        system
            .advance_to(t)
            .unwrap_or_else(|e| panic!("cannot advance to {t}: {e}"));
        each(t, &system.outputs());
    }
    system
}

/// Relative difference (a − b)/b.
pub fn rel(a: f64, b: f64) -> f64 {
    (a - b) / b
}

/// Maximum of `f` on [a, b]: a scan of `n` points, then golden-section refinement around the
/// best one (f smooth near its maximum).
pub fn maximize(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> (f64, f64) {
    let h = (b - a) / n as f64;
    let mut best = (a, f(a));
    for i in 1..=n {
        let x = a + h * i as f64;
        let v = f(x);
        if v > best.1 {
            best = (x, v);
        }
    }
    let (mut lo, mut hi) = ((best.0 - h).max(a), (best.0 + h).min(b));
    let g = 0.5 * (5f64.sqrt() - 1.0);
    for _ in 0..80 {
        let x1 = hi - g * (hi - lo);
        let x2 = lo + g * (hi - lo);
        if f(x1) > f(x2) {
            hi = x2;
        } else {
            lo = x1;
        }
    }
    let x = 0.5 * (lo + hi);
    let v = f(x);
    if v > best.1 { (x, v) } else { best }
}

/// A root of `f` in [a, b] where f changes sign, by bisection to machine precision.
pub fn bisect(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    let mut fa = f(a);
    assert!(fa * f(b) <= 0.0, "no sign change in [{a}, {b}]");
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        let fm = f(m);
        if fm == 0.0 || (b - a) < 1e-15 * m.abs() {
            return m;
        }
        if fa * fm < 0.0 {
            b = m;
        } else {
            a = m;
            fa = fm;
        }
    }
    0.5 * (a + b)
}

/// All sign changes of `f` on [a, b] scanned with `n` points, each refined by bisection.
pub fn roots(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> Vec<f64> {
    let h = (b - a) / n as f64;
    let mut out = Vec::new();
    let mut x0 = a;
    let mut f0 = f(a);
    for i in 1..=n {
        let x1 = a + h * i as f64;
        let f1 = f(x1);
        if f0 * f1 < 0.0 {
            out.push(bisect(&f, x0, x1));
        }
        x0 = x1;
        f0 = f1;
    }
    out
}

/// Solves A x = b (dense, Gaussian elimination with partial pivoting).
pub fn solve_dense(mut a: Vec<Vec<f64>>, mut b: Vec<f64>) -> Vec<f64> {
    let n = b.len();
    for col in 0..n {
        let pivot = (col..n)
            .max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))
            .unwrap();
        a.swap(col, pivot);
        b.swap(col, pivot);
        let pivot_row = a[col].clone();
        for row in col + 1..n {
            let f = a[row][col] / pivot_row[col];
            if f != 0.0 {
                for (x, p) in a[row][col..].iter_mut().zip(&pivot_row[col..]) {
                    *x -= f * p;
                }
                b[row] -= f * b[col];
            }
        }
    }
    let mut x = vec![0.0; n];
    for row in (0..n).rev() {
        let s: f64 = (row + 1..n).map(|k| a[row][k] * x[k]).sum();
        x[row] = (b[row] - s) / a[row][row];
    }
    x
}

// ---------------------------------------------------------------------------------------------
// Simply supported beam: modal solutions (Frýba 1972, ch. 1)
// ---------------------------------------------------------------------------------------------

/// Uniform Euler–Bernoulli beam, simply supported at both ends.
#[derive(Clone, Copy, Debug)]
pub struct SsBeam {
    pub l: f64,
    pub ei: f64,
    /// Mass per unit length [kg/m].
    pub m: f64,
}

impl SsBeam {
    /// n-th circular frequency ω_n = (nπ/L)² √(EI/m).
    pub fn omega(&self, n: usize) -> f64 {
        let k = n as f64 * PI / self.l;
        k * k * (self.ei / self.m).sqrt()
    }

    /// f_1 [Hz].
    pub fn f1(&self) -> f64 {
        self.omega(1) / (2.0 * PI)
    }

    /// Midspan deflection at time `t` under a constant force `p` entering at x = 0 at t = 0 with
    /// speed `v`, beam at rest at t = 0, no damping: Frýba's modal series
    /// w(L/2, t) = Σ_n q_n(t) sin(nπ/2), with, while the force is on the beam (t ≤ τ = L/v),
    /// q_n = 2P/(mL) · [sin Ω_n t − (Ω_n/ω_n) sin ω_n t] / (ω_n² − Ω_n²), Ω_n = nπv/L,
    /// and afterwards free vibration from q_n(τ), q̇_n(τ). `modes` odd and even terms summed.
    pub fn fryba_midspan(&self, p: f64, v: f64, t: f64, modes: usize) -> f64 {
        let tau = self.l / v;
        let mut w = 0.0;
        for n in (1..=modes).step_by(2) {
            let om = self.omega(n);
            let big = n as f64 * PI * v / self.l;
            let d = om * om - big * big;
            assert!(d.abs() > 1e-9 * om * om, "resonant mode {n}");
            let a = 2.0 * p / (self.m * self.l) / d;
            let q = |s: f64| a * ((big * s).sin() - big / om * (om * s).sin());
            let qd = |s: f64| a * big * ((big * s).cos() - (om * s).cos());
            let qn = if t <= tau {
                q(t)
            } else {
                let s = t - tau;
                q(tau) * (om * s).cos() + qd(tau) / om * (om * s).sin()
            };
            let sign = if (n / 2) % 2 == 0 { 1.0 } else { -1.0 }; // sin(nπ/2)
            w += sign * qn;
        }
        w
    }

    /// Static deflection at `x` under a unit downward force at `a` (textbook closed form,
    /// b = L − a: w = b x (L² − b² − x²) / (6 EI L) for x ≤ a, mirrored for x > a).
    pub fn static_deflection(&self, x: f64, a: f64) -> f64 {
        let l = self.l;
        if x <= a {
            let b = l - a;
            b * x * (l * l - b * b - x * x) / (6.0 * self.ei * l)
        } else {
            let (x, a) = (l - x, l - a);
            let b = l - a;
            b * x * (l * l - b * b - x * x) / (6.0 * self.ei * l)
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Continuous girder, static: flexibility method
// ---------------------------------------------------------------------------------------------

/// Static deflection at `x` of a girder over `spans` (pinned at every support), under a unit
/// downward force at `a`. Continuous: the interior support reactions are the redundants of the
/// simply supported beam over the whole length (compatibility: zero deflection at each
/// interior support); otherwise each span is simply supported on its own.
pub fn girder_static_deflection(spans: &[f64], ei: f64, continuous: bool, x: f64, a: f64) -> f64 {
    let total: f64 = spans.iter().sum();
    if !continuous {
        let mut x0 = 0.0;
        for &l in spans {
            if x >= x0 && x <= x0 + l {
                if a < x0 || a > x0 + l {
                    return 0.0;
                }
                return SsBeam { l, ei, m: 1.0 }.static_deflection(x - x0, a - x0);
            }
            x0 += l;
        }
        return 0.0;
    }
    let whole = SsBeam {
        l: total,
        ei,
        m: 1.0,
    };
    let supports: Vec<f64> = spans[..spans.len() - 1]
        .iter()
        .scan(0.0, |s, &l| {
            *s += l;
            Some(*s)
        })
        .collect();
    if supports.is_empty() {
        return whole.static_deflection(x, a);
    }
    let flex: Vec<Vec<f64>> = supports
        .iter()
        .map(|&si| {
            supports
                .iter()
                .map(|&sj| whole.static_deflection(si, sj))
                .collect()
        })
        .collect();
    let rhs: Vec<f64> = supports
        .iter()
        .map(|&si| whole.static_deflection(si, a))
        .collect();
    let reactions = solve_dense(flex, rhs);
    whole.static_deflection(x, a)
        - supports
            .iter()
            .zip(&reactions)
            .map(|(&s, r)| r * whole.static_deflection(x, s))
            .sum::<f64>()
}

// ---------------------------------------------------------------------------------------------
// Natural frequencies of equal continuous spans
// ---------------------------------------------------------------------------------------------

/// Frequency parameters λ = kL (k⁴ = ω² m / EI) of `n_spans` equal spans of a continuous girder
/// pinned at every support, in (0, lambda_max), ascending.
///
/// Derivation: for one span with zero deflection at both ends, the end moments follow from the
/// end rotations through the dynamic slope–deflection coefficients (exact solution of
/// EI w'''' = m ω² w): M_a = (EI/L)(A θ_a + B θ_b), M_b = (EI/L)(B θ_a + A θ_b), with
/// A = λ (cos λ sinh λ − sin λ cosh λ)/(cos λ cosh λ − 1), B = λ (sin λ − sinh λ)/(cos λ cosh λ − 1)
/// (static limits A → 4, B → 2). Moment balance at support i gives
/// B θ_{i−1} + 2A θ_i + B θ_{i+1} = 0 inside and A θ_0 + B θ_1 = 0, B θ_{N−1} + A θ_N = 0 at the
/// pinned ends. θ_i = cos(iμ) solves the interior equation when A + B cos μ = 0, and the end
/// equations when sin μ · sin Nμ = 0: μ = jπ/N, j = 0..N. So the modes are the roots of
/// A + B cos(jπ/N) = 0, i.e. (multiplying by the common denominator, which removes its poles)
/// (cos λ sinh λ − sin λ cosh λ) + cos(jπ/N)(sin λ − sinh λ) = 0, j = 0..N.
/// Checks: N = 1 gives sin λ · (…) = 0, λ = nπ; N = 2, j = 1 gives tan λ = tanh λ (3.9266).
pub fn continuous_span_lambdas(n_spans: usize, lambda_max: f64) -> Vec<f64> {
    let mut all = Vec::new();
    for j in 0..=n_spans {
        let c = (j as f64 * PI / n_spans as f64).cos();
        let g = |l: f64| {
            // Scaled by e^{-λ} so the scan does not overflow and keeps sign changes.
            let e = (-l).exp();
            let (sh, ch) = (0.5 * (1.0 - e * e), 0.5 * (1.0 + e * e));
            (l.cos() * sh - l.sin() * ch) + c * (l.sin() * e - sh)
        };
        all.extend(roots(g, 0.1, lambda_max, 20_000));
    }
    // Where cos λ cosh λ = 1 (the clamped–clamped frequencies) the denominator vanishes too and
    // A² − B² = −2λ² sin λ sinh λ / (cos λ cosh λ − 1) shows Ã = ±B̃ there: the j = 0 and j = N
    // families get spurious roots at exactly those λ. Drop them.
    let clamped = roots(|l: f64| l.cos() - 1.0 / l.cosh(), 0.1, lambda_max, 20_000);
    all.retain(|l| clamped.iter().all(|c| (l - c).abs() > 1e-7 * c));
    all.sort_by(f64::total_cmp);
    all.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
    all
}

// ---------------------------------------------------------------------------------------------
// Sprung mass on a simply supported beam: modal solution integrated by RK4
// ---------------------------------------------------------------------------------------------

/// Result of the sprung-mass reference over the crossing.
#[derive(Clone, Debug)]
pub struct SprungMassPeaks {
    /// max over t of the midspan deflection [m] (downward).
    pub midspan_max: f64,
    /// max over t of |mass acceleration| [m/s²].
    pub mass_acc_max: f64,
    /// (t, midspan deflection, mass acceleration, contact force) every `record_every` steps.
    pub history: Vec<(f64, f64, f64, f64)>,
}

/// A mass on a spring and a damper.
#[derive(Clone, Copy, Debug)]
pub struct Oscillator {
    pub mass: f64,
    pub k: f64,
    pub c: f64,
}

/// A mass `mass` on a spring `k` (and damper `c`) over a massless contact point crossing the
/// beam at speed `v`, entering at t = 0 in static equilibrium, under gravity `g`; the beam's
/// own weight is not applied. Beam: `modes` sine modes, q̈_n + ω_n² q_n = (2/(mL)) F sin(nπvt/L);
/// mass (u downward from its static position): M ü = −f, f = k(u − w_c) + c(u̇ − ẇ_c);
/// contact force F = M g + f. Integrated by classical RK4 with step `h` until the mass leaves.
pub fn sprung_mass_on_beam(
    beam: SsBeam,
    vehicle: Oscillator,
    v: f64,
    g: f64,
    modes: usize,
    h: f64,
) -> SprungMassPeaks {
    let Oscillator { mass, k, c } = vehicle;
    let tau = beam.l / v;
    let omega2: Vec<f64> = (1..=modes).map(|n| beam.omega(n).powi(2)).collect();
    let kn: Vec<f64> = (1..=modes).map(|n| n as f64 * PI / beam.l).collect();
    let dim = 2 * modes + 2;
    // State: [q_1..q_N, q̇_1..q̇_N, u, u̇].
    let rhs = |t: f64, y: &[f64], dy: &mut [f64]| {
        let (mut wc, mut wcd) = (0.0, 0.0);
        for n in 0..modes {
            let (s, co) = (kn[n] * v * t).sin_cos();
            wc += y[n] * s;
            wcd += y[modes + n] * s + y[n] * kn[n] * v * co;
        }
        let (u, ud) = (y[2 * modes], y[2 * modes + 1]);
        let f = k * (u - wc) + c * (ud - wcd);
        let force = mass * g + f;
        for n in 0..modes {
            dy[n] = y[modes + n];
            dy[modes + n] =
                -omega2[n] * y[n] + 2.0 / (beam.m * beam.l) * force * (kn[n] * v * t).sin();
        }
        dy[2 * modes] = ud;
        dy[2 * modes + 1] = -f / mass;
        (force, -f / mass)
    };
    let midspan = |y: &[f64]| -> f64 {
        (0..modes)
            .map(|n| y[n] * (kn[n] * beam.l / 2.0).sin())
            .sum()
    };
    let mut y = vec![0.0; dim];
    let (mut k1, mut k2, mut k3, mut k4, mut tmp) = (
        vec![0.0; dim],
        vec![0.0; dim],
        vec![0.0; dim],
        vec![0.0; dim],
        vec![0.0; dim],
    );
    let steps = (tau / h).round() as usize;
    let h = tau / steps as f64;
    let mut peaks = SprungMassPeaks {
        midspan_max: 0.0,
        mass_acc_max: 0.0,
        history: Vec::new(),
    };
    let record_every = (steps / 2000).max(1);
    for i in 0..=steps {
        let t = i as f64 * h;
        let (force, acc) = rhs(t, &y, &mut k1);
        let w = midspan(&y);
        peaks.midspan_max = peaks.midspan_max.max(w);
        peaks.mass_acc_max = peaks.mass_acc_max.max(acc.abs());
        if i % record_every == 0 {
            peaks.history.push((t, w, acc, force));
        }
        if i == steps {
            break;
        }
        for j in 0..dim {
            tmp[j] = y[j] + 0.5 * h * k1[j];
        }
        rhs(t + 0.5 * h, &tmp, &mut k2);
        for j in 0..dim {
            tmp[j] = y[j] + 0.5 * h * k2[j];
        }
        rhs(t + 0.5 * h, &tmp, &mut k3);
        for j in 0..dim {
            tmp[j] = y[j] + h * k3[j];
        }
        rhs(t + h, &tmp, &mut k4);
        for j in 0..dim {
            y[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        }
    }
    peaks
}

// ---------------------------------------------------------------------------------------------
// Rail on an elastic foundation
// ---------------------------------------------------------------------------------------------

/// Deflection under a point load `p` of an infinite beam `ei` on a Winkler foundation of
/// modulus `k` [N/m²] (Hetényi 1946): w0 = P β / (2k), β = (k / (4 EI))^¼.
pub fn winkler_deflection(p: f64, ei: f64, k: f64) -> f64 {
    let beta = (k / (4.0 * ei)).powf(0.25);
    p * beta / (2.0 * k)
}

/// Static deflection under a point load `p` of a rail `ei` on discrete springs `k_support`
/// every `spacing`, load at `offset` (0 = over a support, 0.5 = mid-way, as a fraction of the
/// spacing), rail of 2·`n_half` bays, by Hermite cubic beam elements between the supports.
/// - `node_at_load = true`: a node at the load too; beam elements loaded at their nodes are
///   exact, so this is the exact deflection of the discretely supported rail.
/// - `node_at_load = false`: nodes at the supports only, the load spread by the consistent
///   load vector and the deflection under it interpolated by the shape functions — what a
///   model with rail elements from sleeper to sleeper computes under a wheel between them.
pub fn discrete_support_deflection(
    p: f64,
    ei: f64,
    k_support: f64,
    spacing: f64,
    offset: f64,
    n_half: usize,
    node_at_load: bool,
) -> f64 {
    let load_x = offset * spacing;
    let mut xs: Vec<f64> = (0..=2 * n_half)
        .map(|i| (i as f64 - n_half as f64) * spacing)
        .collect();
    let on_support = offset.abs() < 1e-12;
    if node_at_load && !on_support {
        xs.insert(n_half + 1, load_x);
    }
    let n = xs.len();
    let dofs = 2 * n;
    let mut k = vec![vec![0.0; dofs]; dofs];
    for e in 0..n - 1 {
        let l = xs[e + 1] - xs[e];
        let c = ei / l.powi(3);
        let ke = [
            [12.0, 6.0 * l, -12.0, 6.0 * l],
            [6.0 * l, 4.0 * l * l, -6.0 * l, 2.0 * l * l],
            [-12.0, -6.0 * l, 12.0, -6.0 * l],
            [6.0 * l, 2.0 * l * l, -6.0 * l, 4.0 * l * l],
        ];
        for a in 0..4 {
            for b in 0..4 {
                k[2 * e + a][2 * e + b] += c * ke[a][b];
            }
        }
    }
    for (i, &x) in xs.iter().enumerate() {
        if ((x / spacing) - (x / spacing).round()).abs() < 1e-9 {
            k[2 * i][2 * i] += k_support;
        }
    }
    // The element holding the load and the Hermite shape functions there.
    let e = xs
        .iter()
        .rposition(|&x| x <= load_x + 1e-12)
        .unwrap()
        .min(n - 2);
    let l = xs[e + 1] - xs[e];
    let t = (load_x - xs[e]) / l;
    let shape = [
        1.0 - 3.0 * t * t + 2.0 * t * t * t,
        l * (t - 2.0 * t * t + t * t * t),
        3.0 * t * t - 2.0 * t * t * t,
        l * (t * t * t - t * t),
    ];
    let mut f = vec![0.0; dofs];
    for (a, na) in shape.iter().enumerate() {
        f[2 * e + a] += p * na;
    }
    let x = solve_dense(k, f);
    shape
        .iter()
        .enumerate()
        .map(|(a, na)| na * x[2 * e + a])
        .sum()
}

// ---------------------------------------------------------------------------------------------
// German PSD and spectral estimation (test 6)
// ---------------------------------------------------------------------------------------------

/// German PSD (seed eqs 1, 2, 4), written here from the constants: one-sided,
/// m²/(rad/m). `gauge` selects eq. 4's extra Ω²/(Ω² + Ω_s²) factor.
pub fn german_psd(a: f64, gauge: bool, omega: f64) -> f64 {
    let (oc, or, os) = (0.8246, 0.0206, 0.4380);
    let w2 = omega * omega;
    let s = a * oc * oc / ((w2 + or * or) * (w2 + oc * oc));
    if gauge { s * w2 / (w2 + os * os) } else { s }
}

/// ∫ f over [a, b] by composite Simpson in ln Ω with `n` (even) intervals.
pub fn integrate_log(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let h = (b / a).ln() / n as f64;
    let g = |i: usize| {
        let w = a * (h * i as f64).exp();
        f(w) * w
    };
    let mut s = g(0) + g(n);
    for i in 1..n {
        s += if i % 2 == 1 { 4.0 } else { 2.0 } * g(i);
    }
    s * h / 3.0
}

/// In-place forward FFT (radix 2), X_k = Σ_j x_j e^{−2πi jk/n}.
pub fn fft(re: &mut [f64], im: &mut [f64]) {
    let n = re.len();
    assert!(n.is_power_of_two());
    let mut j = 0;
    for i in 1..n {
        let mut bit = n >> 1;
        while j & bit != 0 {
            j ^= bit;
            bit >>= 1;
        }
        j |= bit;
        if i < j {
            re.swap(i, j);
            im.swap(i, j);
        }
    }
    let mut len = 2;
    while len <= n {
        let ang = -2.0 * PI / len as f64;
        for start in (0..n).step_by(len) {
            for k in 0..len / 2 {
                let (s, c) = (ang * k as f64).sin_cos();
                let (a, b) = (start + k, start + k + len / 2);
                let tr = re[b] * c - im[b] * s;
                let ti = re[b] * s + im[b] * c;
                re[b] = re[a] - tr;
                im[b] = im[a] - ti;
                re[a] += tr;
                im[a] += ti;
            }
        }
        len *= 2;
    }
}

/// Welch estimate of the one-sided PSD [m²/(rad/m)] of samples `h` at spacing `dx`: Hann
/// windows of `seg` samples, 50 % overlap. Returns (Ω_j = 2π j/(seg·dx), S_j) for j = 1..seg/2.
pub fn welch(h: &[f64], dx: f64, seg: usize) -> Vec<(f64, f64)> {
    let window: Vec<f64> = (0..seg)
        .map(|i| 0.5 - 0.5 * (2.0 * PI * i as f64 / seg as f64).cos())
        .collect();
    let w2: f64 = window.iter().map(|w| w * w).sum();
    let mut acc = vec![0.0; seg / 2 + 1];
    let mut count = 0;
    let mut start = 0;
    while start + seg <= h.len() {
        let mean = h[start..start + seg].iter().sum::<f64>() / seg as f64;
        let mut re: Vec<f64> = (0..seg)
            .map(|i| (h[start + i] - mean) * window[i])
            .collect();
        let mut im = vec![0.0; seg];
        fft(&mut re, &mut im);
        for j in 0..=seg / 2 {
            acc[j] += re[j] * re[j] + im[j] * im[j];
        }
        count += 1;
        start += seg / 2;
    }
    // One-sided density per cycle/m is 2 dx |X|² / Σw²; per rad/m divide by 2π.
    let scale = 2.0 * dx / (w2 * count as f64) / (2.0 * PI);
    (1..=seg / 2)
        .map(|j| (2.0 * PI * j as f64 / (seg as f64 * dx), acc[j] * scale))
        .collect()
}

// ---------------------------------------------------------------------------------------------
// Model set-ups shared by the tests
// ---------------------------------------------------------------------------------------------

/// The classic benchmark girder (Yang & Yau 1997): E = 2.87e9 Pa, I = 2.9 m⁴, m = 2303 kg/m.
pub const BENCH_E: f64 = 2.87e9;
pub const BENCH_I: f64 = 2.9;
pub const BENCH_M: f64 = 2303.0;

/// A bare deck of the benchmark section carrying one moving force directly (no rail, no
/// damping), the force entering at the left abutment at t = 0.
pub fn direct_deck(spans: &[f64], l_be: f64) -> Parameters {
    use railbridge_fmu::model::{TrackModel, VehicleModel};
    Parameters {
        vehicle_model: VehicleModel::MovingForce,
        track_model: TrackModel::Direct,
        spans: spans.to_vec(),
        continuous: true,
        e_b: BENCH_E,
        i_be: BENCH_I,
        m_be: BENCH_M,
        xi_b: 0.0,
        l_be,
        approach_length: 0.0,
        p: 1.0e5,
        ..Parameters::default()
    }
}
