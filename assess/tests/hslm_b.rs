//! Issue 18, item 4: HSLM-B of EN 1991-2:2003 §6.4.6.1.1 (Figures 6.13–6.14): N point forces
//! of 170 kN at a uniform spacing d. At a crawl on a 5 m simply supported span (Table 6.4: under
//! 7 m) the FMU's largest midspan deflection is the static one of the N forces, written here
//! from the closed form of the influence line, a (3L² − 4a²) / (48 EI) for a force at a ≤ L/2
//! from a support, summed over the forces and maximised over the train's position.

mod common;

use std::path::Path;

use railbridge_assess::bridge::Bridge;
use railbridge_assess::train::{self, Train};

#[test]
fn hslm_b_crawls_as_its_n_forces_d_apart() {
    let (l, ei, n, d) = (5.0_f64, 2.0e9_f64, 12_u32, 3.0_f64);
    let text = common::span_file(l, ei, 1.0e4, 0.02, 0.25);
    let bridge = Bridge::from_text(&text, Path::new("short.toml")).unwrap();
    let trains = train::resolve(&[format!("hslm_b:{n}:{d}")]).unwrap();
    assert_eq!(trains[0].name, "hslm_b_n12_d3");
    assert_eq!(trains[0].axles.len(), n as usize);
    let a = common::assess_at(&common::runner(), &[bridge], &trains, &[5.0]);

    let w_unit = |x: f64| {
        if !(0.0..=l).contains(&x) {
            return 0.0;
        }
        let a = x.min(l - x);
        a * (3.0 * l * l - 4.0 * a * a) / (48.0 * ei)
    };
    // The first force at s on the span, the others d behind it, s on a 1 mm grid.
    let expected = (0..=((l + f64::from(n) * d) * 1000.0) as i64)
        .map(|i| {
            let s = i as f64 / 1000.0;
            (0..n)
                .map(|k| 170e3 * w_unit(s - f64::from(k) * d))
                .sum::<f64>()
        })
        .fold(0.0, f64::max);
    let w = a[0].trains[0].responses[0].span_w[0];
    eprintln!("HSLM-B at 5 km/h: {w:.6e} m against the static {expected:.6e} m");
    assert!((w / expected - 1.0).abs() < 0.01, "{w} against {expected}");
    // The assessment's own static girder agrees too (φ'_dyn from it).
    assert!((a[0].trains[0].static_span_w[0] / expected - 1.0).abs() < 0.01);
}

#[test]
fn hslm_b_outside_figure_6_14_is_refused() {
    for bad in [
        "hslm_b:9:3.0",
        "hslm_b:21:3.0",
        "hslm_b:15:2.4",
        "hslm_b:15:3.6",
        "hslm_b:x",
    ] {
        let e = train::resolve(&[bad.to_string()]).unwrap_err().to_string();
        assert!(e.contains("hslm_b"), "{bad}: {e}");
    }
    assert!(Train::hslm_b(10, 2.5).is_ok() && Train::hslm_b(20, 3.5).is_ok());
}
