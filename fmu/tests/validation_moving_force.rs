//! Issue 2, validations 1 and 2: a constant force crossing the deck directly (track_model
//! direct, vehicle_model moving_force).
//!
//! 1. Undamped simply supported span, speed parameter α = v/(2 f1 L) = 0.25, 0.5, 0.75, 1.5:
//!    peak midspan deflection against Frýba's closed-form modal series (forced phase and the
//!    free vibration after the force leaves; 199 modes), within 1 %.
//! 2. Very slow crossing (α ≈ 0.004, ξ = 5 %; the dynamic terms are of relative size ~α):
//!    peak midspan deflections (down, and up where the girder lifts) of every span equal the
//!    extrema of the static influence line (own solve: closed-form simply supported deflections,
//!    interior reactions as redundants), one span, continuous two and three spans, and a chain
//!    of simply supported spans, within 1 %.

mod common;

use common::{
    BENCH_E, BENCH_I, BENCH_M, SsBeam, direct_deck, girder_static_deflection, maximize, rel, run,
};

const L: f64 = 25.0;

fn bench_beam() -> SsBeam {
    SsBeam {
        l: L,
        ei: BENCH_E * BENCH_I,
        m: BENCH_M,
    }
}

/// Peak midspan deflection, model vs Frýba, at speed parameter `alpha`.
fn fryba_case(alpha: f64) {
    let beam = bench_beam();
    let v = alpha * 2.0 * beam.f1() * L;
    let period = 1.0 / beam.f1();
    let mut p = direct_deck(&[L], L / 40.0);
    p.speed = v * 3.6;
    p.dt = period / 1000.0;
    let force = p.p;
    // The run goes through the forced phase and 1.5 periods of free vibration after the force
    // leaves; the model's track ends `approach_length` (+ a margin) past the bridge, so the force
    // starts that far before it, on firm ground, and reaches the abutment at t0.
    let free = 1.5 * period;
    p.approach_length = free * v;
    let t0 = p.approach_length / v;
    let t_end = L / v + free;
    let mut model_peak = f64::MIN;
    let mut model_t = 0.0;
    run(p, t0 + t_end, |t, o| {
        if o.deck_w[0] > model_peak {
            model_peak = o.deck_w[0];
            model_t = t - t0;
        }
    });
    let (ref_t, ref_peak) = maximize(|t| beam.fryba_midspan(force, v, t, 199), 0.0, t_end, 40_000);
    let static_peak = force * L.powi(3) / (48.0 * beam.ei);
    let e = rel(model_peak, ref_peak);
    eprintln!(
        "alpha {alpha}: model {model_peak:.6e} m at {model_t:.4} s, Fryba {ref_peak:.6e} m at \
         {ref_t:.4} s (DAF {:.4}), error {e:+.2e}",
        ref_peak / static_peak
    );
    assert!(e.abs() < 0.01, "alpha {alpha}: {model_peak} vs {ref_peak}");
}

#[test]
fn fryba_alpha_0_25() {
    fryba_case(0.25);
}

#[test]
fn fryba_alpha_0_5() {
    fryba_case(0.5);
}

#[test]
fn fryba_alpha_0_75() {
    fryba_case(0.75);
}

#[test]
fn fryba_alpha_1_5() {
    fryba_case(1.5);
}

/// The reference itself: at vanishing speed Frýba's series is the static midspan deflection
/// PL³/(48EI) with the force at midspan (guards the series before it judges the model).
#[test]
fn fryba_series_has_the_static_limit() {
    let beam = bench_beam();
    let v = 1e-6; // α ≈ 4e-9: the free-vibration terms, of relative size α, vanish
    let w = beam.fryba_midspan(1.0, v, 0.5 * L / v, 199);
    let w_static = L.powi(3) / (48.0 * beam.ei);
    assert!(rel(w, w_static).abs() < 1e-6, "{w} vs {w_static}");
    assert!(rel(beam.static_deflection(L / 2.0, L / 2.0), w_static).abs() < 1e-12);
}

/// Peaks (max and min over time) of the midspan deflection of every span of a slow crossing,
/// against the extrema of the static influence line.
fn quasi_static_case(spans: &[f64], continuous: bool) {
    let mut p = direct_deck(spans, 1.25);
    p.continuous = continuous;
    p.xi_b = 0.05;
    let v = 1.0;
    p.speed = v * 3.6;
    p.dt = 0.005;
    let force = p.p;
    let ei = p.e_b * p.i_be;
    let total: f64 = spans.iter().sum();
    let n = spans.len();
    let mut max = vec![f64::MIN; n];
    let mut min = vec![f64::MAX; n];
    run(p, total / v + 0.5, |_, o| {
        for k in 0..n {
            max[k] = max[k].max(o.deck_w[k]);
            min[k] = min[k].min(o.deck_w[k]);
        }
    });
    let mut x0 = 0.0;
    for k in 0..n {
        let x_mid = x0 + 0.5 * spans[k];
        x0 += spans[k];
        let line = |a: f64| force * girder_static_deflection(spans, ei, continuous, x_mid, a);
        let (_, down) = maximize(line, 0.0, total, 20_000);
        let (_, up) = maximize(|a| -line(a), 0.0, total, 20_000);
        let up = -up;
        let e_down = rel(max[k], down);
        eprintln!(
            "spans {spans:?} continuous {continuous}, span {}: down model {:.6e} static {down:.6e} \
             ({e_down:+.2e}); up model {:.6e} static {up:.6e}",
            k + 1,
            max[k],
            min[k]
        );
        assert!(e_down.abs() < 0.01, "span {}: {} vs {down}", k + 1, max[k]);
        if up < -1e-3 * down {
            let e_up = rel(min[k], up);
            assert!(
                e_up.abs() < 0.01,
                "span {} uplift: {} vs {up}",
                k + 1,
                min[k]
            );
        } else {
            // No uplift in the influence line: the model must not show any beyond 1 % of the peak.
            assert!(min[k] > -0.01 * down, "span {}: uplift {}", k + 1, min[k]);
        }
    }
}

#[test]
fn quasi_static_one_span() {
    quasi_static_case(&[L], true);
}

#[test]
fn quasi_static_two_continuous_spans() {
    quasi_static_case(&[20.0, 20.0], true);
}

#[test]
fn quasi_static_three_continuous_spans() {
    quasi_static_case(&[15.0, 20.0, 15.0], true);
}

#[test]
fn quasi_static_chain_of_simply_supported_spans() {
    quasi_static_case(&[20.0, 15.0], false);
}

/// The reference itself: the flexibility solve reproduces the textbook two-span result, the
/// reaction over the pier of two equal spans under a load at midspan of one is 11P/16, so the
/// midspan deflection there is 23 P L³ / (1536 EI) (L = one span).
#[test]
fn continuous_girder_solve_matches_textbook() {
    let ei = 1.0;
    let l = 10.0;
    let w = girder_static_deflection(&[l, l], ei, true, l / 2.0, l / 2.0);
    let textbook = 23.0 * l.powi(3) / (1536.0 * ei);
    assert!(rel(w, textbook).abs() < 1e-12, "{w} vs {textbook}");
    // Maxwell reciprocity of the influence line.
    let a = girder_static_deflection(&[l, 1.3 * l, l], ei, true, 3.0, 17.0);
    let b = girder_static_deflection(&[l, 1.3 * l, l], ei, true, 17.0, 3.0);
    assert!(rel(a, b).abs() < 1e-12);
}
