//! Issue 2, validation 4: the rail under a wheel load standing on the approach, far from the
//! bridge and from the rail's ends (moving_force, ballasted, speed 0).
//!
//! Reference (the issue's): an infinite beam on a Winkler foundation (Hetényi),
//! w0 = P β / (2k), β = (k / 4 E_r I_r)^¼, with k the fastener–sleeper–ballast chain per unit
//! length, k = (k_rs k_sb_ground / (k_rs + k_sb_ground)) / l_sp: within 3 %, with the load over a
//! sleeper and mid-way between two.
//! A sharper reference for the same discrete system (`common::discrete_support_deflection`):
//! the rail on springs at the sleepers, solved exactly (beam elements loaded at their nodes are
//! exact); over a sleeper the model must match it within 1e-4. Mid-way between sleepers the
//! model, whose rail element runs from sleeper to sleeper, reads the deflection under the wheel
//! from the element's cubic shape functions: it matches the same discretisation solved here
//! (within 1e-4), and falls short of the exact discrete value by the fixed-end deflection of
//! one element, P l³/(192 EI) — printed, as it bounds what the model's `rail_w_front` means.

mod common;

use common::{discrete_support_deflection, rel, run, winkler_deflection};
use railbridge_fmu::model::{Parameters, System, TrackModel, VehicleModel};

/// One standing force on the approach, `offset` sleeper spacings past a sleeper.
fn standing_force(offset: f64) -> Parameters {
    let base = Parameters::default();
    Parameters {
        vehicle_model: VehicleModel::MovingForce,
        track_model: TrackModel::Ballasted,
        speed: 0.0,
        spans: vec![25.8],
        l_be: 2.58,
        // Rail nodes and sleepers sit at multiples of l_re = l_sp = 0.645 m from x = 0.
        approach_length: 80.0 * base.l_sp - offset * base.l_sp,
        ..base
    }
}

fn check(offset: f64) {
    let p = standing_force(offset);
    let ei = p.e_r * p.i_r;
    let k_chain = p.k_rs * p.k_sb_ground() / (p.k_rs + p.k_sb_ground());
    let winkler = winkler_deflection(p.p, ei, k_chain / p.l_sp);
    let exact = discrete_support_deflection(p.p, ei, k_chain, p.l_sp, offset, 80, true);
    let same_mesh = discrete_support_deflection(p.p, ei, k_chain, p.l_sp, offset, 80, false);
    let at_start = System::new(p.clone()).unwrap().outputs().rail_w_front;
    // Stays there: 0.5 s of standing still.
    let mut drift = 0.0f64;
    run(p.clone(), 0.5, |_, o| {
        drift = drift.max((o.rail_w_front - at_start).abs());
    });
    let e_w = rel(at_start, winkler);
    eprintln!(
        "load at {offset} spacing past a sleeper: model {at_start:.6e} m, Winkler {winkler:.6e} m \
         ({e_w:+.2e}), discrete exact {exact:.6e} m ({:+.2e}), same mesh {same_mesh:.6e} m \
         ({:+.2e}); fixed-end term P l^3/(192 EI) = {:.3e} m; drift over 0.5 s {drift:.1e} m",
        rel(at_start, exact),
        rel(at_start, same_mesh),
        p.p * p.l_re.powi(3) / (192.0 * ei)
    );
    assert!(e_w.abs() < 0.03, "model {at_start} vs Winkler {winkler}");
    assert!(
        rel(at_start, same_mesh).abs() < 1e-4,
        "model {at_start} vs discrete {same_mesh}"
    );
    assert!(drift < 1e-9 * at_start, "drift {drift}");
}

#[test]
fn rail_under_a_load_over_a_sleeper() {
    check(0.0);
}

#[test]
fn rail_under_a_load_between_sleepers() {
    check(0.5);
}

/// The references themselves: with soft, closely spaced springs the discrete rail tends to the
/// Winkler beam (spacing β ≈ 0.05).
#[test]
fn discrete_support_tends_to_winkler() {
    let (p, ei, k) = (1.0, 1.0e7, 1.0e6); // k per metre; β = 0.1 /m
    let spacing = 0.5;
    let w = discrete_support_deflection(p, ei, k * spacing, spacing, 0.0, 400, true);
    let w_mid = discrete_support_deflection(p, ei, k * spacing, spacing, 0.5, 400, true);
    let winkler = winkler_deflection(p, ei, k);
    assert!(rel(w, winkler).abs() < 1e-3, "{w} vs {winkler}");
    assert!(rel(w_mid, winkler).abs() < 1e-3, "{w_mid} vs {winkler}");
}
