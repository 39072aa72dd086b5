//! Issue 18, validation 7: the seed's 10-DOF car crossing a simply supported span on the
//! direct track (the wheels ride on the deck), against our own modal reference.
//!
//! Case: one 30 m span, m = 10 t/m, EI = 2.95e10 N·m² (f1 = 3 Hz; 8.1 mm static midspan
//! deflection under the car), Rayleigh deck damping ξ = 1 % on the first two modes (the FMU's
//! default damping model, seed eqs 48–50); the seed car of `Parameters::default()` (seed
//! Table 1), smooth track, rigid contact, gravity on. At t = 0 the leading axle is at the left
//! support and the car stands in static equilibrium on the rigid ground before the span (what
//! the FMU does with `approach_length = 0` on the direct track). Two speeds: 100 km/h, and
//! 129.6 km/h = f1 · 2 l_c, where the bogies, 12 m apart, excite the first mode in phase (a
//! scan of the reference over 60–210 km/h puts the deck's largest response at 140–150 km/h,
//! 1.4 % above this one's; the car's, 0.26 m/s², at 160 km/h).
//!
//! Reference (written here from the physics, no model code): the beam in 30 sine modes,
//! q̈_n + (a0 + a1 ω_n²) q̇_n + ω_n² q_n = (2/(mL)) Σ_h F_h sin(nπ x_h/L); the car body (bounce,
//! pitch) and the two bogies (bounce, pitch) from the suspension energies
//! ½ k_s (y_b − y_c − d θ_c)² and ½ k_p (y_b + e θ_b − y_w)² (dampers alike), not from the
//! seed's printed eqs 33–34 (a non-symmetric lower triangle) nor its factor 2 in eqs 62–63
//! (DESIGN.md §3); the four wheelsets glued to the beam, y_w = w(x_h(t), t), with the total time
//! derivatives ẏ_w = ẇ + v w′, ÿ_w = ẅ + 2v ẇ′ + v² w″ (the FMU's `convective_terms`, on by
//! default); off the span a wheel is on rigid ground. Contact force as the FMU defines
//! `contact_force[h]`: F_h = m_w g + k_p (y_b + e θ_b − y_w) + c_p (…)˙ − m_w ÿ_w; ÿ_w depends
//! on F through the beam, so the four F_h are solved from a 4 × 4 system at every stage.
//! Classical RK4 at h = 10 µs (ω_30 h = 0.17); the static equilibrium at entry is the closed
//! form y_b = (m_b + m_c/2) g / (2 k_p), y_c = y_b + m_c g / (2 k_s). The beam's own weight is
//! applied in neither.
//!
//! Compared over the crossing, from the leading axle's entry to the last axle's exit, all four
//! axles whether on the span or on the ground: the peak |car-body acceleration| (`car_a`, and
//! the envelopes `car_a_max`, `train_car_a_max` that the comfort check reads), the peak midspan
//! deflection, and per axle the largest and the smallest contact force (and the envelopes
//! `contact_force_max`, `contact_force_min`, `unloading_max` that the wheel-unloading check
//! reads). The contact force is dominated by the static wheel load Q0 = (m_c/4 + m_b/2 + m_w) g
//! = 134.8 kN, so its absolute value within 1 % would hide any error in its dynamic part: the
//! test compares the dynamic increments max F − Q0 and Q0 − min F, each within 1 % of itself
//! (1.4 to 3.6 kN here; the test asserts they exceed 1 % of Q0). Measured: within 3.7e-4.
//!
//! Converged: the FMU runs at dt = 0.1 ms with 0.5 m deck elements; `fmu_run_is_converged`
//! halves both and asserts every compared value moves by under 0.1 % (measured 3.8e-4), so the
//! 1 % measures the model, not its discretisation; `reference_is_converged` does the same for
//! the reference (40 modes at h/2: 1.3e-4), `reference_has_the_static_limit` checks it against
//! the closed-form static deflection at a crawl.
//!
//! Why damped: with ξ = 0 the car-body acceleration and the deflection still agree within
//! 1e-5, but every axle's entry sets the undamped high modes ringing under the wheels (±150 N
//! on the contact force for the rest of the crossing), and the peaks of that ringing converge in
//! neither model: halving dt and l_be moves the FMU's increments by up to 3.2 %, 30 → 40 modes
//! the reference's by up to 1.6 %, and the two differ by up to 6.4 %. Rayleigh damping
//! (ξ_n ∝ ω_n above ω2) removes it, as any real deck's damping does.

mod common;

use common::{SsBeam, rel, run};
use railbridge_fmu::model::{GRAVITY, Outputs, Parameters, TrackModel, VehicleModel};
use std::f64::consts::PI;
use std::sync::OnceLock;

const L: f64 = 30.0;
const M: f64 = 1.0e4;
const F1: f64 = 3.0;
/// The deck's E [Pa]; I follows from f1 = (π / 2L²) √(EI/m).
const E: f64 = 40.0e9;
const DT: f64 = 1.0e-4;
const L_BE: f64 = 0.5;
const MODES: usize = 30;
/// RK4 steps per FMU output step (h = DT / 10 = 10 µs).
const SUBSTEPS: usize = 10;
/// Deck damping ratio (Rayleigh on the first two modes, the FMU's default damping model).
const XI: f64 = 0.01;

fn beam() -> SsBeam {
    let ei = (2.0 * L * L * F1 / PI).powi(2) * M;
    SsBeam { l: L, ei, m: M }
}

/// The seed car's data, read from the FMU's default parameters (seed Table 1).
#[derive(Clone, Copy, Debug)]
struct Car {
    m_c: f64,
    i_c: f64,
    l_c: f64,
    l_b: f64,
    k_p: f64,
    c_p: f64,
    k_s: f64,
    c_s: f64,
    m_b: f64,
    i_b: f64,
    m_w: f64,
}

impl Car {
    fn seed() -> Car {
        let p = Parameters::default();
        Car {
            m_c: p.m_c,
            i_c: p.i_c,
            l_c: p.l_c,
            l_b: p.l_b,
            k_p: p.k_p,
            c_p: p.c_p,
            k_s: p.k_s,
            c_s: p.c_s,
            m_b: p.m_b,
            i_b: p.i_b,
            m_w: p.m_w,
        }
    }

    /// Static wheel (axle) load Q0 [N]: a quarter of the body, half a bogie, one wheelset.
    fn q0(&self) -> f64 {
        (self.m_c / 4.0 + self.m_b / 2.0 + self.m_w) * GRAVITY
    }

    /// Axle h's distance behind the leading axle, leading axle first [m].
    fn behind(&self) -> [f64; 4] {
        let (lc, lb) = (self.l_c, self.l_b);
        [0.0, 2.0 * lb, 2.0 * lc, 2.0 * (lc + lb)]
    }

    /// First to last axle [m].
    fn length(&self) -> f64 {
        2.0 * (self.l_c + self.l_b)
    }
}

/// One crossing sampled every output step: time, car-body acceleration, the four contact
/// forces (leading axle first), midspan deflection.
#[derive(Clone, Debug, Default)]
struct Crossing {
    t: Vec<f64>,
    car_a: Vec<f64>,
    force: Vec<[f64; 4]>,
    midspan: Vec<f64>,
}

/// The compared values of one crossing.
#[derive(Clone, Copy, Debug)]
struct Peaks {
    car_a: f64,
    /// Per axle: max F − Q0 and Q0 − min F [N].
    up: [f64; 4],
    down: [f64; 4],
    midspan: f64,
}

impl Crossing {
    fn peaks(&self, q0: f64) -> Peaks {
        let mut p = Peaks {
            car_a: 0.0,
            up: [f64::MIN; 4],
            down: [f64::MIN; 4],
            midspan: f64::MIN,
        };
        for i in 0..self.t.len() {
            p.car_a = p.car_a.max(self.car_a[i].abs());
            for h in 0..4 {
                p.up[h] = p.up[h].max(self.force[i][h] - q0);
                p.down[h] = p.down[h].max(q0 - self.force[i][h]);
            }
            p.midspan = p.midspan.max(self.midspan[i]);
        }
        p
    }
}

/// The FMU's crossing at `speed` [km/h] with step `dt` and deck elements `l_be`, sampled every
/// step until the last axle leaves the span, and its outputs at the end (the envelopes).
fn fmu_crossing(speed: f64, dt: f64, l_be: f64) -> (Crossing, Outputs) {
    let b = beam();
    let p = Parameters {
        vehicle_model: VehicleModel::Car10Dof,
        track_model: TrackModel::Direct,
        spans: vec![L],
        e_b: E,
        i_be: b.ei / E,
        m_be: M,
        xi_b: XI,
        l_be,
        approach_length: 0.0,
        speed,
        dt,
        ..Parameters::default()
    };
    let t_end = (L + Car::seed().length()) / (speed / 3.6);
    let mut c = Crossing::default();
    let system = run(p, t_end, |t, o| {
        c.t.push(t);
        c.car_a.push(o.car_a);
        c.force.push(o.contact_force);
        c.midspan.push(o.deck_w[0]);
    });
    (c, system.outputs())
}

/// Sine-mode beam + 10-DOF car, RK4 with step `h` = `dt_out` / `substeps`, sampled every
/// `dt_out` until the last axle leaves the span (see the module's comment).
fn reference_crossing(speed: f64, modes: usize, dt_out: f64, substeps: usize) -> Crossing {
    let (beam, car, g) = (beam(), Car::seed(), GRAVITY);
    let v = speed / 3.6;
    let t_end = (L + car.length()) / v;
    let outputs = (t_end / dt_out - 1e-9).ceil() as usize;
    let h = dt_out / substeps as f64;
    let omega2: Vec<f64> = (1..=modes).map(|n| beam.omega(n).powi(2)).collect();
    let kn: Vec<f64> = (1..=modes).map(|n| n as f64 * PI / L).collect();
    // Rayleigh damping a0 M + a1 K (seed eqs 48–50) on the first two frequencies: in the sine
    // modes, a0 + a1 ω_n² per mode.
    let (w1, w2) = (beam.omega(1), beam.omega(2));
    let (a0, a1) = (XI * 2.0 * w1 * w2 / (w1 + w2), XI * 2.0 / (w1 + w2));
    let damping: Vec<f64> = omega2.iter().map(|w2| a0 + a1 * w2).collect();
    let behind = car.behind();
    // Axle h: its bogie (0 front, 1 rear) and its offset from the bogie centre (+ forward).
    let bogie_of = [0, 0, 1, 1];
    let e = [car.l_b, -car.l_b, car.l_b, -car.l_b];
    // Bogie j's offset from the body centre.
    let d = [car.l_c, -car.l_c];
    let inv_gm = 2.0 / (M * L); // 1 / generalized mass of a sine mode
    let nq = 2 * modes;
    let dim = nq + 12;
    // State: [q, q̇, y_c, θ_c, y_b1, θ_b1, y_b2, θ_b2, their velocities].
    // φ_n at each wheel (0 off the span), filled by every evaluation.
    let mut phi = vec![[0.0; 4]; modes];
    let mut rhs = |t: f64, y: &[f64], dy: &mut [f64]| -> (f64, [f64; 4]) {
        let (q, qd) = (&y[..modes], &y[modes..nq]);
        let (u, ud) = (&y[nq..nq + 6], &y[nq + 6..]);
        // Wheel kinematics on the beam (zero on the ground off the span).
        let mut on = [false; 4];
        let (mut yw, mut ydw, mut a_free) = ([0.0; 4], [0.0; 4], [0.0; 4]);
        for w in 0..4 {
            let x = v * t - behind[w];
            on[w] = (0.0..=L).contains(&x);
            let (s1, c1) = (PI * x / L).sin_cos();
            let (mut s, mut c) = (s1, c1);
            for n in 0..modes {
                let k = kn[n];
                let (f, df, ddf) = if on[w] {
                    (s, k * c, -k * k * s)
                } else {
                    (0.0, 0.0, 0.0)
                };
                phi[n][w] = f;
                yw[w] += q[n] * f;
                ydw[w] += qd[n] * f + v * q[n] * df;
                // ÿ_w but for the part the contact forces drive (G F below): the beam's
                // −ω² q − c q̇ under the wheel, plus the convective terms.
                a_free[w] += -(omega2[n] * q[n] + damping[n] * qd[n]) * f
                    + 2.0 * v * qd[n] * df
                    + v * v * q[n] * ddf;
                (s, c) = (s * c1 + c * s1, c * c1 - s * s1);
            }
        }
        // Suspension forces, positive when the spring is stretched: the secondary s_j pulls the
        // body down and bogie j up, the primary P_h bogie up and wheelset h down.
        let (yc, tc) = (u[0], u[1]);
        let (ycd, tcd) = (ud[0], ud[1]);
        let mut sec = [0.0; 2];
        for j in 0..2 {
            let (yb, ybd) = (u[2 + 2 * j], ud[2 + 2 * j]);
            sec[j] = car.k_s * (yb - yc - d[j] * tc) + car.c_s * (ybd - ycd - d[j] * tcd);
        }
        let mut prim = [0.0; 4];
        for w in 0..4 {
            let j = bogie_of[w];
            let (yb, tb) = (u[2 + 2 * j], u[3 + 2 * j]);
            let (ybd, tbd) = (ud[2 + 2 * j], ud[3 + 2 * j]);
            prim[w] = car.k_p * (yb + e[w] * tb - yw[w]) + car.c_p * (ybd + e[w] * tbd - ydw[w]);
        }
        // Contact forces: F = m_w g + P − m_w ÿ_w, ÿ_w = a_free + G F,
        // G_wk = inv_gm Σ_n φ_n(x_w) φ_n(x_k): (I + m_w G) F = m_w g + P − m_w a_free.
        let mut a = [[0.0; 4]; 4];
        let mut f = [0.0; 4];
        for w in 0..4 {
            a[w][w] = 1.0;
            for k in (w..4).filter(|&k| on[w] && on[k]) {
                let gwk: f64 = (0..modes).map(|n| phi[n][w] * phi[n][k]).sum::<f64>() * inv_gm;
                a[w][k] += car.m_w * gwk;
                a[k][w] = a[w][k];
            }
            f[w] = car.m_w * g + prim[w] - car.m_w * a_free[w];
        }
        let force = solve4(a, f);
        for n in 0..modes {
            let load: f64 = (0..4).map(|w| force[w] * phi[n][w]).sum();
            dy[n] = qd[n];
            dy[modes + n] = -omega2[n] * q[n] - damping[n] * qd[n] + inv_gm * load;
        }
        dy[nq..nq + 6].copy_from_slice(ud);
        let acc = &mut dy[nq + 6..];
        acc[0] = g + (sec[0] + sec[1]) / car.m_c;
        acc[1] = (d[0] * sec[0] + d[1] * sec[1]) / car.i_c;
        for j in 0..2 {
            let (fr, re) = (2 * j, 2 * j + 1); // its front and rear axle
            acc[2 + 2 * j] = g - (sec[j] + prim[fr] + prim[re]) / car.m_b;
            acc[3 + 2 * j] = -(e[fr] * prim[fr] + e[re] * prim[re]) / car.i_b;
        }
        (acc[0], force)
    };
    let midspan = |y: &[f64]| -> f64 { (0..modes).map(|n| y[n] * (kn[n] * L / 2.0).sin()).sum() };
    // Static equilibrium on the rigid ground, beam at rest and unloaded.
    let mut y = vec![0.0; dim];
    let yb = (car.m_b + car.m_c / 2.0) * g / (2.0 * car.k_p);
    y[nq] = yb + car.m_c * g / (2.0 * car.k_s);
    y[nq + 2] = yb;
    y[nq + 4] = yb;
    let mut k: [Vec<f64>; 4] = std::array::from_fn(|_| vec![0.0; dim]);
    let mut tmp = vec![0.0; dim];
    let mut out = Crossing::default();
    for i in 0..outputs * substeps {
        let t = i as f64 * h;
        rhs(t, &y, &mut k[0]);
        for s in 1..4 {
            let c = if s == 3 { h } else { 0.5 * h };
            for j in 0..dim {
                tmp[j] = y[j] + c * k[s - 1][j];
            }
            rhs(t + c, &tmp, &mut k[s]);
        }
        for j in 0..dim {
            y[j] += h / 6.0 * (k[0][j] + 2.0 * k[1][j] + 2.0 * k[2][j] + k[3][j]);
        }
        if (i + 1) % substeps == 0 {
            let t = ((i + 1) / substeps) as f64 * dt_out;
            let (car_a, force) = rhs(t, &y, &mut tmp);
            out.t.push(t);
            out.car_a.push(car_a);
            out.force.push(force);
            out.midspan.push(midspan(&y));
        }
    }
    out
}

/// Solves the 4 × 4 system A x = b (Gaussian elimination, partial pivoting).
fn solve4(mut a: [[f64; 4]; 4], mut b: [f64; 4]) -> [f64; 4] {
    for col in 0..4 {
        let p = (col..4)
            .max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))
            .unwrap_or(col);
        a.swap(col, p);
        b.swap(col, p);
        let pivot = a[col];
        for row in col + 1..4 {
            let f = a[row][col] / pivot[col];
            for (x, p) in a[row][col..].iter_mut().zip(&pivot[col..]) {
                *x -= f * p;
            }
            b[row] -= f * b[col];
        }
    }
    let mut x = [0.0; 4];
    for row in (0..4).rev() {
        let s: f64 = (row + 1..4).map(|c| a[row][c] * x[c]).sum();
        x[row] = (b[row] - s) / a[row][row];
    }
    x
}

/// The compared quantities of one crossing: (name, value).
fn quantities(c: &Crossing, q0: f64) -> Vec<(String, f64)> {
    let p = c.peaks(q0);
    let mut rows = vec![
        ("peak |car_a| [m/s2]".to_string(), p.car_a),
        ("peak midspan deflection [m]".to_string(), p.midspan),
    ];
    for h in 0..4 {
        rows.push((format!("axle {}: max F - Q0 [N]", h + 1), p.up[h]));
        rows.push((format!("axle {}: Q0 - min F [N]", h + 1), p.down[h]));
    }
    rows
}

/// Prints the rows side by side and returns the largest |relative difference| of a to b.
fn compare(what: &str, a: &[(String, f64)], b: &[(String, f64)]) -> f64 {
    let mut worst = 0.0f64;
    for ((name, x), (_, y)) in a.iter().zip(b) {
        let e = rel(*x, *y);
        eprintln!("{what}: {name}: {x:.6e} vs {y:.6e} ({e:+.2e})");
        worst = worst.max(e.abs());
    }
    worst
}

/// The FMU's crossings at `speeds()` with DT, L_BE, and the reference's with MODES and
/// SUBSTEPS, computed once for the tests that share them.
fn fmu_runs() -> &'static [(Crossing, Outputs); 2] {
    static RUNS: OnceLock<[(Crossing, Outputs); 2]> = OnceLock::new();
    RUNS.get_or_init(|| speeds().map(|v| fmu_crossing(v, DT, L_BE)))
}

fn reference_runs() -> &'static [Crossing; 2] {
    static RUNS: OnceLock<[Crossing; 2]> = OnceLock::new();
    RUNS.get_or_init(|| speeds().map(|v| reference_crossing(v, MODES, DT, SUBSTEPS)))
}

/// Speeds [km/h]: an ordinary one, and f1 · 2 l_c (the bogies excite the first mode in phase).
fn speeds() -> [f64; 2] {
    [100.0, F1 * 2.0 * Car::seed().l_c * 3.6]
}

#[test]
fn car_crossing_matches_the_modal_reference() {
    let q0 = Car::seed().q0();
    assert!((q0 - 134_764.875).abs() < 1e-6, "Q0 = {q0}");
    for (i, speed) in speeds().into_iter().enumerate() {
        let (fmu, end) = &fmu_runs()[i];
        let reference = &reference_runs()[i];
        let (a, b) = (quantities(fmu, q0), quantities(reference, q0));
        let worst = compare(&format!("{speed} km/h, FMU vs reference"), &a, &b);
        assert!(
            worst < 0.01,
            "{speed} km/h: worst relative difference {worst:e}"
        );
        // The envelopes the assessment's checks read (car_body_acceleration: train_car_a_max;
        // wheel unloading: unloading_max; contact_force_min) against the same reference.
        let r = reference.peaks(q0);
        let up = r.up.iter().copied().fold(f64::MIN, f64::max);
        let down = r.down.iter().copied().fold(f64::MIN, f64::max);
        let envelopes = [
            ("car_a_max", end.car_a_max, r.car_a),
            ("train_car_a_max", end.train_car_a_max, r.car_a),
            ("contact_force_max - Q0", end.contact_force_max - q0, up),
            ("Q0 - contact_force_min", q0 - end.contact_force_min, down),
            ("unloading_max", end.unloading_max, down / q0),
        ];
        for (name, x, y) in envelopes {
            let e = rel(x, y);
            eprintln!("{speed} km/h, FMU vs reference: {name}: {x:.6e} vs {y:.6e} ({e:+.2e})");
            assert!(e.abs() < 0.01, "{speed} km/h: {name} {x} vs {y}");
        }
        // The case is dynamic enough for the comparison to mean something: increments of
        // more than 1 % of Q0 and a car-body acceleration above 0.1 m/s².
        assert!(up > 0.01 * q0 && down > 0.01 * q0, "{up} {down}");
        assert!(r.car_a > 0.1, "{}", r.car_a);
    }
}

/// The FMU's discretisation: dt and l_be halved move every compared value by under 0.1 %.
#[test]
fn fmu_run_is_converged() {
    let q0 = Car::seed().q0();
    for (i, speed) in speeds().into_iter().enumerate() {
        let (coarse, _) = &fmu_runs()[i];
        let (fine, _) = fmu_crossing(speed, DT / 2.0, L_BE / 2.0);
        // The fine run's samples at the coarse run's times (every second one).
        let fine = Crossing {
            t: fine.t.iter().skip(1).step_by(2).copied().collect(),
            car_a: fine.car_a.iter().skip(1).step_by(2).copied().collect(),
            force: fine.force.iter().skip(1).step_by(2).copied().collect(),
            midspan: fine.midspan.iter().skip(1).step_by(2).copied().collect(),
        };
        let worst = compare(
            &format!("{speed} km/h, FMU dt {DT} s, l_be {L_BE} m vs both halved"),
            &quantities(coarse, q0),
            &quantities(&fine, q0),
        );
        assert!(
            worst < 1e-3,
            "{speed} km/h: halving moved a value by {worst:e}"
        );
    }
}

/// The reference's truncation: 40 modes at h/2 move every compared value by under 0.1 %.
#[test]
fn reference_is_converged() {
    let q0 = Car::seed().q0();
    for (i, speed) in speeds().into_iter().enumerate() {
        let worst = compare(
            &format!("{speed} km/h, reference {MODES} modes vs 40 modes at h/2"),
            &quantities(&reference_runs()[i], q0),
            &quantities(&reference_crossing(speed, 40, DT, 2 * SUBSTEPS), q0),
        );
        assert!(
            worst < 1e-3,
            "{speed} km/h: refinement moved a value by {worst:e}"
        );
    }
}

/// The reference itself at a crawl (1 m/s, α = v/(2 f1 L) = 0.006): every contact force stays
/// at the static wheel load Q0, and the peak midspan deflection is the static one under four
/// loads Q0, max over the car's position of Σ_h Q0 δ(L/2; x_h) (closed-form influence line),
/// within 1 % (the dynamic part is of relative size ~α).
#[test]
fn reference_has_the_static_limit() {
    let (car, b) = (Car::seed(), beam());
    let q0 = car.q0();
    let r = reference_crossing(3.6, 10, 2e-3, 10);
    let p = r.peaks(q0);
    let behind = car.behind();
    let static_mid = |front: f64| -> f64 {
        (behind.iter())
            .map(|d| front - d)
            .filter(|x| (0.0..=L).contains(x))
            .map(|x| q0 * b.static_deflection(L / 2.0, x))
            .sum()
    };
    let (_, w_static) = common::maximize(static_mid, 0.0, L + car.length(), 2000);
    let e = rel(p.midspan, w_static);
    eprintln!(
        "crawl: midspan {:.6e} vs static {w_static:.6e} ({e:+.2e}); contact force within \
         +{:.1} / -{:.1} N of Q0 = {q0:.1} N",
        p.midspan,
        p.up.iter().copied().fold(f64::MIN, f64::max),
        p.down.iter().copied().fold(f64::MIN, f64::max)
    );
    assert!(e.abs() < 0.01, "{} vs {w_static}", p.midspan);
    for h in 0..4 {
        assert!(
            p.up[h].abs() < 1e-3 * q0 && p.down[h].abs() < 1e-3 * q0,
            "{p:?}"
        );
    }
}
