//! Issue 2, validation 3: a sprung mass crossing a simply supported span (the benchmark of
//! Yang & Yau 1997: L = 25 m, E = 2.87e9 Pa, I = 2.9 m⁴, m = 2303 kg/m, M_v = 5750 kg,
//! k_v = 1595 kN/m, v = 100 km/h, direct track, no damping).
//!
//! Reference: our own modal solution (`common::sprung_mass_on_beam`): 30 sine modes of the
//! beam plus the mass, under gravity (the mass weighs M_v g, the beam's own weight is not
//! applied, the mass enters in static equilibrium on its spring), integrated with classical
//! RK4 at h = 5 µs (ω_30 h ≈ 0.14). Peak midspan deflection, peak |mass acceleration| and peak
//! contact force over the crossing: within 0.5 %.

mod common;

use common::{
    BENCH_E, BENCH_I, BENCH_M, Oscillator, SsBeam, direct_deck, rel, run, sprung_mass_on_beam,
};
use railbridge_fmu::model::{GRAVITY, VehicleModel};

const L: f64 = 25.0;

#[test]
fn sprung_mass_crossing_a_simply_supported_span() {
    let beam = SsBeam {
        l: L,
        ei: BENCH_E * BENCH_I,
        m: BENCH_M,
    };
    let (mass, k, v) = (5750.0, 1.595e6, 100.0 / 3.6);
    let mut p = direct_deck(&[L], 0.5);
    p.vehicle_model = VehicleModel::SprungMass;
    p.sm_mass = mass;
    p.sm_k = k;
    p.sm_c = 0.0;
    p.speed = 100.0;
    p.dt = 1e-4;
    let tau = L / v;
    let (mut w_max, mut a_max, mut f_max) = (f64::MIN, 0.0f64, f64::MIN);
    let mut first_force = None;
    run(p, tau, |_, o| {
        w_max = w_max.max(o.deck_w[0]);
        a_max = a_max.max(o.car_a.abs());
        f_max = f_max.max(o.contact_force[0]);
        first_force.get_or_insert(o.contact_force[0]);
    });
    let reference = sprung_mass_on_beam(beam, Oscillator { mass, k, c: 0.0 }, v, GRAVITY, 30, 5e-6);
    let f_ref = reference
        .history
        .iter()
        .map(|&(_, _, _, f)| f)
        .fold(f64::MIN, f64::max);
    let (ew, ea, ef) = (
        rel(w_max, reference.midspan_max),
        rel(a_max, reference.mass_acc_max),
        rel(f_max, f_ref),
    );
    eprintln!(
        "midspan: model {w_max:.6e} m, reference {:.6e} m ({ew:+.2e}); |mass acc|: model \
         {a_max:.6e}, reference {:.6e} m/s2 ({ea:+.2e}); contact force: model {f_max:.6e}, \
         reference {f_ref:.6e} N ({ef:+.2e})",
        reference.midspan_max, reference.mass_acc_max
    );
    assert!(
        ew.abs() < 0.005,
        "midspan {w_max} vs {}",
        reference.midspan_max
    );
    assert!(
        ea.abs() < 0.005,
        "acceleration {a_max} vs {}",
        reference.mass_acc_max
    );
    assert!(ef.abs() < 0.005, "contact force {f_max} vs {f_ref}");
    // Entry in static equilibrium: the first contact force is the weight.
    let f0 = first_force.unwrap();
    assert!(
        rel(f0, mass * GRAVITY).abs() < 1e-3,
        "first contact force {f0}"
    );
}

/// The reference itself: with a very stiff spring and a slow crossing the mass acts as a
/// moving weight, and the peak midspan deflection tends to M g L³ / (48 EI); at α = v/(2 f1 L)
/// ≈ 0.004 the dynamic part is of relative size ~α, hence 1 %.
#[test]
fn modal_reference_has_the_static_limit() {
    let beam = SsBeam {
        l: L,
        ei: BENCH_E * BENCH_I,
        m: BENCH_M,
    };
    let (mass, v) = (5750.0, 1.0);
    let r = sprung_mass_on_beam(
        beam,
        Oscillator {
            mass,
            k: 1e8,
            c: 0.0,
        },
        v,
        GRAVITY,
        15,
        5e-5,
    );
    let w_static = mass * GRAVITY * L.powi(3) / (48.0 * beam.ei);
    let e = rel(r.midspan_max, w_static);
    eprintln!("static limit: {} vs {w_static} ({e:+.2e})", r.midspan_max);
    assert!(e.abs() < 0.01, "{} vs {w_static}", r.midspan_max);
}
