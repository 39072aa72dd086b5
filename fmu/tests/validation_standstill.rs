//! Issue 2, validation 8: a train (car_10dof) standing still stays still — the model starts in
//! static equilibrium.
//!
//! References: statics. The four contact forces sum to the car's weight (m_c + 2 m_b + 4 m_w) g
//! within 1e-9; by the car's symmetry each is a quarter of it (1e-9). Over 1 s of standing,
//! deflections and contact forces stay at their t = 0 values (within 1e-9 of their size) and the
//! accelerations stay below 1e-6 m/s². On the bridge (direct track: wheels on the deck) the
//! midspan deflections at t = 0 equal our own static influence-line solve under the four axle
//! loads (within 1e-6: Hermite elements are nodally exact under point loads).

mod common;

use common::{girder_static_deflection, rel, run};
use railbridge_fmu::model::{GRAVITY, Outputs, Parameters, System, TrackModel};

fn weight(p: &Parameters) -> f64 {
    (p.m_c + 2.0 * p.m_b + 4.0 * p.m_w) * GRAVITY
}

/// Builds the model, checks the statics at t = 0 and that 1 s later nothing moved.
fn stands_still(p: Parameters) -> Outputs {
    let w = weight(&p);
    let start = System::new(p.clone()).unwrap().outputs();
    let sum: f64 = start.contact_force.iter().sum();
    eprintln!(
        "t = 0: contact forces {:?} N, sum {sum:.9e} vs weight {w:.9e} ({:+.1e}); deck_w {:?}",
        start.contact_force,
        rel(sum, w),
        &start.deck_w[..p.spans.len()]
    );
    assert!(
        rel(sum, w).abs() < 1e-9,
        "contact forces sum to {sum}, weight {w}"
    );
    for f in start.contact_force {
        assert!(
            rel(f, w / 4.0).abs() < 1e-9,
            "contact force {f} vs {}",
            w / 4.0
        );
    }
    let w_scale = start
        .deck_w
        .iter()
        .fold(start.rail_w_front.abs(), |a, b| a.max(b.abs()));
    let (mut dw, mut df, mut acc) = (0.0f64, 0.0f64, 0.0f64);
    run(p, 1.0, |_, o| {
        for k in 0..o.deck_w.len() {
            dw = dw.max((o.deck_w[k] - start.deck_w[k]).abs());
            acc = acc.max(o.deck_a[k].abs());
        }
        dw = dw.max((o.rail_w_front - start.rail_w_front).abs());
        for h in 0..4 {
            df = df.max((o.contact_force[h] - start.contact_force[h]).abs());
        }
        acc = acc.max(o.car_a.abs()).max(o.rail_a_front.abs());
        assert_eq!(o.front_x, start.front_x);
    });
    eprintln!("over 1 s: |dw| {dw:.1e} m, |dF| {df:.1e} N, |a| {acc:.1e} m/s2");
    assert!(dw <= 1e-9 * w_scale, "deflection moved by {dw} m");
    assert!(df <= 1e-9 * w, "contact force moved by {df} N");
    assert!(acc < 1e-6, "acceleration {acc} m/s2");
    start
}

/// Ballasted track: the train stands on the approach with its first axle over the abutment
/// (approach_length = 0).
#[test]
fn train_standing_at_the_abutment_on_ballasted_track() {
    let p = Parameters {
        speed: 0.0,
        approach_length: 0.0,
        spans: vec![25.8, 25.8],
        l_be: 2.58,
        ..Parameters::default()
    };
    stands_still(p);
}

/// Ballasted track, the whole car on the first span (negative approach_length: the first axle
/// stands at x = 20 m); the deck carries it through rail, fasteners, sleepers and ballast.
#[test]
fn train_standing_on_the_bridge_on_ballasted_track() {
    let p = Parameters {
        speed: 0.0,
        approach_length: -20.0,
        spans: vec![25.8, 25.8],
        l_be: 2.58,
        ..Parameters::default()
    };
    let start = stands_still(p);
    assert!(
        start.deck_w[0] > 1e-4,
        "the car must load span 1: {:?}",
        start.deck_w
    );
}

/// Direct track: with a negative approach_length the first axle stands at x = 20 m, the whole
/// car on the first span.
#[test]
fn train_standing_on_the_bridge_on_direct_track() {
    let spans = vec![25.8, 25.8];
    let front = 20.0;
    let p = Parameters {
        speed: 0.0,
        track_model: TrackModel::Direct,
        approach_length: -front,
        spans: spans.clone(),
        l_be: 2.58,
        ..Parameters::default()
    };
    let axles = [
        front,
        front - 2.0 * p.l_b,
        front - 2.0 * p.l_c,
        front - 2.0 * p.l_c - 2.0 * p.l_b,
    ];
    let axle_load = weight(&p) / 4.0;
    let ei = p.e_b * p.i_be;
    let start = stands_still(p);
    let mut x0 = 0.0;
    for (k, span) in spans.iter().enumerate() {
        let mid = x0 + 0.5 * span;
        x0 += span;
        let reference: f64 = axles
            .iter()
            .map(|&a| axle_load * girder_static_deflection(&spans, ei, true, mid, a))
            .sum();
        eprintln!(
            "span {}: static midspan model {:.6e} reference {reference:.6e}",
            k + 1,
            start.deck_w[k]
        );
        assert!(
            rel(start.deck_w[k], reference).abs() < 1e-6,
            "span {}",
            k + 1
        );
    }
}
