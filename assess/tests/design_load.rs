//! Issue 18, validation 1: `design_load_cover` at a crawl on a simply supported span equals the
//! ratio of the static effects, train / (Φ × α × LM71), times 1 + φ''/2, within 1 %, for the
//! sagging moment, the shear and the deflection. The expected values are written from the
//! closed forms of a simply supported beam and the printed formulas (EN 1991-2 §6.3.2 LM71,
//! eq. 6.4 Φ2, Annex C φ''), not read from the code.

mod common;

use std::path::Path;

use railbridge_assess::bridge::Bridge;
use railbridge_assess::checks::{Check, Effect, verdict};
use railbridge_assess::train::Train;
use railbridge_assess::{self as assess, points};

const L: f64 = 40.0;
const EI: f64 = 2.0e11;
const MASS: f64 = 2.0e4;
const P: f64 = 2.0e5;
const CRAWL: f64 = 5.0;

#[test]
fn a_crawling_force_against_lm71_closed_forms() {
    let text = common::span_file(L, EI, MASS, 0.02, 1.0);
    let bridge = Bridge::from_text(&text, Path::new("crawl.toml")).unwrap();
    let a = common::assess_at(
        &common::runner(),
        &[bridge],
        &[Train::moving_force(P)],
        &[CRAWL],
    );

    // Φ2 of eq. 6.4 with L_Φ = L (Table 6.2 case 5.1).
    let phi2 = (1.44 / (L.sqrt() - 0.2) + 0.82).clamp(1.0, 1.67);
    // φ'' of Annex C at the line speed (250 km/h: α = 1), n0 = π/(2L²) √(EI/m).
    let n0 = std::f64::consts::PI / (2.0 * L * L) * (EI / MASS).sqrt();
    let phi_irr = (56.0 * (-(L / 10.0).powi(2)).exp()
        + 50.0 * (n0 * L / 80.0 - 1.0) * (-(L / 20.0).powi(2)).exp())
        / 100.0;
    let factor = 1.0 + phi_irr.max(0.0) / 2.0;

    // LM71 on the span: four 250 kN axles 1.6 m apart, 80 kN/m beyond them (0.8 m past the
    // outer axles), every load where it worsens the effect.
    let (q, axle) = (80e3, 250e3);
    // Sagging moment at midspan (ordinate L/4 − |d|/2 at d from midspan).
    let m_axles: f64 = [0.8_f64, 2.4]
        .iter()
        .map(|d| 2.0 * axle * (L / 4.0 - d / 2.0))
        .sum();
    let m_udl = q * (L * L / 8.0 - 6.4 * (L / 4.0 - 0.8));
    let m_train = P * L / 4.0;
    // Shear at a support (ordinate 1 − x/L), the UDL from x = 5.6 m.
    let v_axles: f64 = [0.0, 1.6, 3.2, 4.8]
        .iter()
        .map(|x| axle * (1.0 - x / L))
        .sum();
    let v_udl = q * (L - 5.6).powi(2) / (2.0 * L);
    let v_train = P;
    // Midspan deflection: a unit load at a ≤ L/2 gives a (3L² − 4a²) / (48 EI); both halves.
    let w_unit = |x: f64| {
        let a = x.min(L - x);
        a * (3.0 * L * L - 4.0 * a * a) / (48.0 * EI)
    };
    let w_axles: f64 = [-2.4, -0.8, 0.8, 2.4]
        .iter()
        .map(|d| axle * w_unit(L / 2.0 + d))
        .sum();
    // ∫0^{L/2 − 3.2} a (3L² − 4a²) da / (48 EI), twice.
    let b = L / 2.0 - 3.2;
    let w_udl = 2.0 * q * (1.5 * L * L * b * b - b.powi(4)) / (48.0 * EI);
    let w_train = P * L.powi(3) / (48.0 * EI);

    for (effect, train, lm71) in [
        (Effect::SaggingMoment, m_train, m_axles + m_udl),
        (Effect::Shear, v_train, v_axles + v_udl),
        (Effect::Deflection, w_train, w_axles + w_udl),
    ] {
        let expected = factor * train / (phi2 * lm71);
        let pts = points(&a[0], &a[0].trains[0], Check::DesignLoadCover(effect));
        let v = verdict(&pts, (CRAWL, CRAWL)).unwrap();
        eprintln!(
            "{effect:?}: {} against {expected} (Φ2 {phi2:.4}, φ'' {phi_irr:.5})",
            v.worst.value
        );
        assert!(
            (v.worst.value / expected - 1.0).abs() < 0.01,
            "{effect:?}: {} against {expected}",
            v.worst.value
        );
        assert_eq!(v.worst.limit, 1.0);
    }
    // No hogging row on a simple span.
    assert!(
        points(
            &a[0],
            &a[0].trains[0],
            Check::DesignLoadCover(Effect::HoggingMoment)
        )
        .is_empty()
    );
}

/// φ'_dyn of the moment and the shear from their own envelopes, on the FMU's sections: a
/// force crawling over a 20 m span meshed in three elements. The FMU's element ends are at
/// L/3 and 2L/3, so its largest sagging moment is P (L/3)(2L/3)/L = 2PL/9, 11 % under the
/// midspan's PL/4 (closed forms of a simply supported beam). φ'_dyn compares it with the static
/// moment at the same sections, so at a crawl it is ≈ 0, and the design-load cover still uses
/// the train's exact PL/4.
#[test]
fn phi_dyn_of_moment_and_shear_from_the_fmus_sections() {
    const L: f64 = 20.0;
    let text = common::span_file(L, EI, MASS, 0.02, L / 3.0);
    let bridge = Bridge::from_text(&text, Path::new("coarse.toml")).unwrap();
    let a = common::assess_at(
        &common::runner(),
        &[bridge],
        &[Train::moving_force(P)],
        &[CRAWL],
    );
    let tr = &a[0].trains[0];
    let r = &tr.responses[0];

    // The FMU's envelopes at its sections, against the closed forms.
    let m_sections = 2.0 * P * L / 9.0;
    assert!(
        (r.span_m_sag[0] / m_sections - 1.0).abs() < 2e-3,
        "span_m_max {} against 2PL/9 = {m_sections}",
        r.span_m_sag[0]
    );
    // The shear next to a support: the whole force.
    assert!(
        (r.span_v[0] / P - 1.0).abs() < 2e-3,
        "span_v_max {} against P",
        r.span_v[0]
    );
    // The train's static moment for the cover is the exact midspan one.
    assert!((tr.static_effects[0].sagging / (P * L / 4.0) - 1.0).abs() < 1e-3);
    for effect in [Effect::SaggingMoment, Effect::Shear, Effect::Deflection] {
        let (phi_dyn, from) = assess::phi_dyn(tr, r, 0, effect);
        eprintln!("{effect:?}: φ'_dyn {phi_dyn:.3e} from {from:?}");
        assert_eq!(from, effect);
        assert!(
            phi_dyn.abs() < 1e-3,
            "{effect:?}: φ'_dyn {phi_dyn} at a crawl"
        );
    }
}
