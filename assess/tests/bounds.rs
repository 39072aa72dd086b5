//! Issue 18, validation 4: the bounds of EN 1991-2 §6.4.6.3.2–3. Every train and speed runs
//! for each variant a bridge file gives, and each check takes its worst. Dividing the mass by
//! r (with the same damping ratio on every mode) leaves M ü + C u̇ + K u = F(x − v t)
//! unchanged under t → t/√r, v → √r v. So the resonant speed rises exactly as √(m / m_lower),
//! and the deck accelerations rise r times. The discrete search finds each peak to within half
//! the refined step (1 km/h), so the two found speeds agree to (1 + √r)/2 km/h.

mod common;

use std::path::Path;

use railbridge::jobs::Progress;
use railbridge_assess::bridge::{Bridge, Variant};
use railbridge_assess::checks::{Check, verdict};
use railbridge_assess::output::{self, merge_variants};
use railbridge_assess::{self as assess, FINE_STEP, SpeedPlan, points, train};

const MASS: f64 = 1.0e4;
/// m / m_lower.
const R: f64 = 1.21;

#[test]
fn a_lower_mass_raises_the_resonant_speed_as_the_root_of_the_mass_ratio() {
    // 15 m simply supported, f1 = π/(2 L²) √(EI/m) = 3.0 Hz: HSLM-A1 (D = 18 m) resonates
    // at f1·D = 194 km/h, and with the lower mass at 1.1 × that.
    let l: f64 = 15.0;
    let ei = (3.0 * 2.0 * l * l / std::f64::consts::PI).powi(2) * MASS;
    let text = format!(
        "name = \"bounds\"\nspans = [{l}]\ncontinuous = false\nE = {ei}\nI = 1.0\nmass = {MASS}\n\
         mass_lower = {}\ndamping = 0.02\ntrack = \"ballasted\"\nline_speed = 200\n\
         element_length = 0.75\n",
        MASS / R
    );
    let bridge = Bridge::from_text(&text, Path::new("bounds.toml")).unwrap();
    assert_eq!(bridge.variants().len(), 2);
    let trains = train::resolve(&["hslm_a1".to_string()]).unwrap();
    let speeds: Vec<f64> = (0..=22).map(|i| 150.0 + 5.0 * f64::from(i)).collect();
    let plan = SpeedPlan {
        top_speed: 0.0,
        only: Some(speeds),
        refine: true,
    };
    let runner = common::runner();
    let progress = Progress::new("test", false);
    let (a, failures) = assess::assess(&runner, &[bridge], &trains, &plan, &progress).unwrap();
    assert!(failures.is_empty(), "{failures:?}");
    assert_eq!(a.len(), 2);
    assert_eq!(a[0].bridge.variant, Variant::Nominal);
    assert_eq!(a[1].bridge.variant, Variant::MassLower);
    let range = (150.0, 260.0);
    let peak = |i: usize| {
        verdict(
            &points(&a[i], &a[i].trains[0], Check::DeckAcceleration),
            range,
        )
        .unwrap()
        .worst
    };
    let (nominal, lower) = (peak(0), peak(1));
    let expected = nominal.speed * R.sqrt();
    eprintln!(
        "resonance: nominal {} km/h ({:.3} m/s2), mass_lower {} km/h ({:.3} m/s2), √r × nominal = \
         {expected:.2} km/h",
        nominal.speed, nominal.value, lower.speed, lower.value
    );
    // The resonance of HSLM-A1 on the 3 Hz span, not some other peak.
    assert!((nominal.speed - 194.4).abs() < 5.0, "{nominal:?}");
    assert!(
        (lower.speed - expected).abs() <= FINE_STEP * (1.0 + R.sqrt()) / 2.0 + 1e-9,
        "{} against {expected}",
        lower.speed
    );
    // The accelerations scale by r (same response, time r^-1/2 as long): at the peaks, found
    // on different grids, within a few per cent.
    assert!((lower.value / nominal.value / R - 1.0).abs() < 0.05);

    // The merged row takes the worst variant, and checks.csv names it and the place last.
    let per_variant: Vec<_> = a.iter().map(|x| output::rows(x, range)).collect();
    let merged = merge_variants(&per_variant);
    let deck = merged
        .iter()
        .find(|r| r.check == Check::DeckAcceleration)
        .unwrap();
    assert_eq!(deck.variant, Variant::MassLower);
    assert_eq!(deck.verdict.worst.speed, lower.speed);
    let path = common::OutDir::new("bounds.csv");
    output::write_checks(&path, &merged).unwrap();
    let csv = std::fs::read_to_string(&path).unwrap();
    let header = csv.lines().next().unwrap();
    assert!(header.ends_with(",pass,variant,location"), "{header}");
    let row = csv
        .lines()
        .find(|l| l.contains(",deck_acceleration,"))
        .unwrap();
    assert!(row.ends_with(",mass_lower,span 1"), "{row}");
}
