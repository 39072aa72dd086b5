//! Issue 10, validation 3: each check's pass/fail on a case built to sit just above and just
//! below its limit. A moving force on a simply supported span is a linear system, so scaling
//! the force scales the deck's acceleration and deflection exactly: one run measures them,
//! then the force is set to put each at 0.995 and 1.005 of its limit and the assessment is run
//! again. (The per-check rule itself, value ≤ limit, is unit-tested for every check in
//! `assess::checks`.)

mod common;

use std::path::Path;

use railbridge_assess::bridge::Bridge;
use railbridge_assess::checks::{Check, verdict};
use railbridge_assess::points;
use railbridge_assess::train::Train;

const SPEED: f64 = 150.0;

fn bridge() -> Bridge {
    let text = common::span_file(20.0, 8.0e9, 1.0e4, 0.02, 1.0);
    Bridge::from_text(&text, Path::new("limits.toml")).unwrap()
}

/// (value, limit) of `check` for the force `p` at SPEED.
fn measure(p: f64, check: Check) -> (f64, f64, bool) {
    let a = common::assess_at(
        &common::runner(),
        &[bridge()],
        &[Train::moving_force(p)],
        &[SPEED],
    );
    let pts = points(&a[0], &a[0].trains[0], check);
    let v = verdict(&pts, (SPEED, SPEED)).unwrap();
    (v.worst.value, v.worst.limit, v.pass)
}

fn just_above_and_below(check: Check) {
    let p0 = 1.0e5;
    let (value, limit, _) = measure(p0, check);
    for (factor, should_pass) in [(0.995, true), (1.005, false)] {
        let p = p0 * limit / value * factor;
        let (v, l, pass) = measure(p, check);
        eprintln!("{check:?}: P {p:.6e} N gives {v:.6} against {l:.6} ({factor} of the limit)");
        assert!((v / l - factor).abs() < 1e-6, "not linear: {v} / {l}");
        assert_eq!(pass, should_pass, "{check:?} at {factor} of its limit");
    }
}

#[test]
fn deck_acceleration_just_above_and_below() {
    just_above_and_below(Check::DeckAcceleration);
}

#[test]
fn deflection_just_above_and_below() {
    just_above_and_below(Check::DeflectionComfort);
}

/// The dynamic factor does not scale with the force, so the case is built on the speed: on a
/// 10 m span (f1 = 5 Hz), 1 + φ'_dyn + φ''/2 rises with the speed parameter up to α ≈ 0.5;
/// bisection on the speed finds two crossings 0.05 km/h apart on either side of Φ2.
#[test]
fn dynamic_factor_just_above_and_below() {
    let (l, m, f1) = (10.0, 1.0e4, 5.0);
    let ei = (2.0 * f1 * l * l / std::f64::consts::PI).powi(2) * m;
    let text = common::span_file(l, ei, m, 0.0, 0.25);
    let bridge = Bridge::from_text(&text, Path::new("phi.toml")).unwrap();
    let runner = common::runner();
    let at = |speed: f64| {
        let a = common::assess_at(
            &runner,
            std::slice::from_ref(&bridge),
            &[Train::moving_force(1.0e5)],
            &[speed],
        );
        let pts = points(&a[0], &a[0].trains[0], Check::DynamicFactor);
        verdict(&pts, (speed, speed)).unwrap()
    };
    let (mut below, mut above) = (40.0, 150.0);
    assert!(at(below).pass && !at(above).pass);
    while above - below > 0.05 {
        let mid = 0.5 * (below + above);
        if at(mid).worst.utilisation() <= 1.0 {
            below = mid;
        } else {
            above = mid;
        }
    }
    let (pass, fail) = (at(below), at(above));
    eprintln!(
        "dynamic factor: {below:.3} km/h gives {:.5} against {:.5}, {above:.3} km/h {:.5}",
        pass.worst.value, pass.worst.limit, fail.worst.value
    );
    assert!(pass.pass && !fail.pass);
    assert!((pass.worst.utilisation() - 1.0).abs() < 1e-3);
    assert!((fail.worst.utilisation() - 1.0).abs() < 1e-3);
}
