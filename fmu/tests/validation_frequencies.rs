//! Issue 2, validation 5: natural frequencies of the deck against closed forms, within 0.1 %.
//! References: simply supported span f_n = (n²π / 2L²) √(EI/m); equal continuous spans pinned
//! at every support: the roots of the characteristic equation derived in
//! `common::continuous_span_lambdas` (dynamic slope–deflection, f = λ²/(2πL²) √(EI/m)).
//! The FE deck (cubic Hermite elements, consistent mass) converges as (l_be/L)^4; with 40
//! elements per span its error on the first modes is ~1e-5, well inside 0.1 %.

mod common;

use common::{BENCH_E, BENCH_I, BENCH_M, continuous_span_lambdas, direct_deck, rel};
use railbridge_fmu::model::System;
use std::f64::consts::PI;

const L: f64 = 25.0;
const TOL: f64 = 1e-3;

fn frequency_of_lambda(lambda: f64) -> f64 {
    lambda * lambda / (2.0 * PI * L * L) * (BENCH_E * BENCH_I / BENCH_M).sqrt()
}

fn deck_frequencies(spans: &[f64], continuous: bool) -> Vec<f64> {
    let mut p = direct_deck(spans, L / 40.0);
    p.continuous = continuous;
    p.xi_b = 0.02;
    let system = System::new(p).expect("valid deck");
    let f = system.deck_frequencies().to_vec();
    assert!(
        f.len() >= 2,
        "the model reports {} deck frequencies, need >= 2",
        f.len()
    );
    assert!(f.windows(2).all(|w| w[0] <= w[1]), "not ascending: {f:?}");
    f
}

fn compare(label: &str, model: &[f64], reference: &[f64]) {
    for (i, (m, r)) in model.iter().zip(reference).enumerate() {
        let e = rel(*m, *r);
        eprintln!(
            "{label}: mode {} model {m:.6} Hz reference {r:.6} Hz error {e:+.2e}",
            i + 1
        );
        assert!(e.abs() < TOL, "{label} mode {}: {m} Hz vs {r} Hz", i + 1);
    }
}

#[test]
fn simply_supported_span() {
    let model = deck_frequencies(&[L], true);
    let reference: Vec<f64> = (1..=model.len())
        .map(|n| frequency_of_lambda(n as f64 * PI))
        .collect();
    compare("1 span", &model, &reference);
}

/// The derived characteristic equation against values obtained independently: the roots of
/// tan λ = tanh λ (2 spans, symmetric modes: each span clamped–pinned) and, for 3 spans, the
/// zeros of the 12×12 determinant of the full boundary-value problem (4 constants per span;
/// deflection zero at every support, zero moment at the ends, slope and moment continuous over
/// the piers), found with mpmath at 30 digits. Guards the reference before it judges the model.
#[test]
fn characteristic_equation_reproduces_independent_roots() {
    let two = continuous_span_lambdas(2, 7.5);
    let three = continuous_span_lambdas(3, 7.6);
    let close = |got: &[f64], want: &[f64]| {
        assert_eq!(got.len(), want.len(), "{got:?} vs {want:?}");
        for (g, w) in got.iter().zip(want) {
            assert!((g - w).abs() < 1e-4 * w, "{got:?} vs {want:?}");
        }
    };
    close(&two, &[PI, 3.9266, 2.0 * PI, 7.0686]);
    close(&three, &[PI, 3.55641, 4.29753, 2.0 * PI, 6.70760, 7.42954]);
    // One span: only the simply supported family nπ.
    close(&continuous_span_lambdas(1, 10.0), &[PI, 2.0 * PI, 3.0 * PI]);
}

#[test]
fn two_equal_continuous_spans() {
    let model = deck_frequencies(&[L, L], true);
    let reference: Vec<f64> = continuous_span_lambdas(2, 20.0)
        .into_iter()
        .map(frequency_of_lambda)
        .collect();
    assert!(reference.len() >= model.len());
    // First = the single span's (antisymmetric mode, zero moment over the pier).
    assert!(rel(reference[0], frequency_of_lambda(PI)).abs() < 1e-12);
    compare("2 spans", &model, &reference);
}

#[test]
fn three_equal_continuous_spans() {
    let model = deck_frequencies(&[L, L, L], true);
    let reference: Vec<f64> = continuous_span_lambdas(3, 20.0)
        .into_iter()
        .map(frequency_of_lambda)
        .collect();
    assert!(reference.len() >= model.len());
    compare("3 spans", &model, &reference);
}

/// A chain of simply supported spans: every span on its own, so the first frequency repeats
/// once per span.
#[test]
fn chain_of_simply_supported_spans() {
    let model = deck_frequencies(&[L, L, L], false);
    let f1 = frequency_of_lambda(PI);
    let f2 = frequency_of_lambda(2.0 * PI);
    let reference: Vec<f64> = [f1, f1, f1, f2, f2, f2].to_vec();
    compare("3 simply supported spans", &model, &reference);
}
