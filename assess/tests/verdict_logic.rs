//! Issue 18, validation 6: the verdict logic end to end, through `command::run` (checks.csv,
//! checks_to_top.csv, dynamic_factors.csv, headline.md), on bridges built to pass or fail each
//! check by a known margin. The limits are written here from the standards, not read from the
//! code:
//! - deck acceleration, EN 1990 A2.4.4.2.1(4): 3.5 m/s² on ballasted track, 5 m/s² on direct;
//! - comfort deflection, EN 1990 Figure A2.3: L/δ = 1000 for 200 km/h on its plateau (spans up
//!   to about 15 m), × 0.7 for a single span (A2.4.4.3.2(5)), b_v = 1 m/s²: 8 m / 700;
//! - L_Φ of EN 1991-2 Table 6.2 case 5.2 for three continuous spans, 1.3 × the mean span but not
//!   less than the longest, and Φ2 = 1.44 / (√L_Φ − 0.2) + 0.82 (eq. 6.4);
//! - the verdicts cover 40 km/h to 1.2 × the line speed (§6.4.6.2(1)); checks_to_top.csv all.
//!
//! A moving force on a deck is linear: one run measures the acceleration and deflection per
//! newton, and the force is then set to put them at 0.9 or 1.1 of their limits.

mod common;

use std::path::Path;

use railbridge::jobs::Progress;
use railbridge_assess::SpeedPlan;
use railbridge_assess::bridge::Bridge;
use railbridge_assess::command::{self, Subjects};
use railbridge_assess::train::Train;

const SPAN: f64 = 8.0;
const LINE: f64 = 200.0;

fn simple(track: &str) -> Bridge {
    let text = format!(
        "name = \"simple\"\nspans = [{SPAN}]\ncontinuous = false\nE = 2.0e9\nI = 1.0\n\
         mass = 1.0e4\ndamping = 0.02\ntrack = \"{track}\"\nline_speed = {LINE}\n\
         element_length = 0.5\n"
    );
    Bridge::from_text(&text, Path::new("simple.toml")).unwrap()
}

fn continuous() -> Bridge {
    let text = "name = \"three\"\nspans = [20, 25, 20]\ncontinuous = true\nE = 3.0e10\nI = 1.0\n\
                mass = 1.5e4\ndamping = 0.02\ntrack = \"ballasted\"\nline_speed = 200\n\
                element_length = 1.0\n";
    Bridge::from_text(text, Path::new("three.toml")).unwrap()
}

/// Runs `bridges` with one moving force `p` at `speeds` into a fresh directory.
fn run(name: &str, bridges: Vec<Bridge>, p: f64, speeds: &[f64]) -> (common::OutDir, bool) {
    let out = common::OutDir::new(&format!("verdict-logic-{name}"));
    let subjects = Subjects {
        bridges,
        trains: vec![Train::moving_force(p)],
        wouri_study: false,
    };
    let plan = SpeedPlan {
        top_speed: 0.0,
        only: Some(speeds.to_vec()),
        refine: false,
    };
    let progress = Progress::new("test", false);
    let ok = command::run(&common::runner(), &subjects, &plan, &out, &progress).is_ok();
    (out, ok)
}

/// A checks.csv row as (worst_value, limit, critical_speed_kmh, pass, variant, location); the
/// clause is quoted and holds commas.
fn row(
    csv: &str,
    bridge: &str,
    train: &str,
    check: &str,
) -> (f64, f64, f64, String, String, String) {
    let line = csv
        .lines()
        .find(|l| l.starts_with(&format!("{bridge},{train},{check},")))
        .unwrap_or_else(|| panic!("no {bridge} {train} {check} row in\n{csv}"));
    let after = line.rsplit('"').next().unwrap();
    let c: Vec<&str> = after.trim_start_matches(',').split(',').collect();
    (
        c[0].parse().unwrap(),
        c[1].parse().unwrap(),
        c[3].parse().unwrap(),
        c[4].to_string(),
        c[5].to_string(),
        c[6].to_string(),
    )
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn each_check_passes_or_fails_by_its_margin_end_to_end() {
    let p0 = 1.0e5;
    // 260 km/h is beyond 1.2 × 200 = 240 km/h: in checks_to_top.csv, never in checks.csv.
    let (out, ok) = run(
        "measure",
        vec![simple("ballasted"), continuous()],
        p0,
        &[200.0, 260.0],
    );
    assert!(ok);
    let checks = read(&out.join("checks.csv"));
    let mf = "moving_force";
    let (acc, acc_limit, acc_speed, _, variant, location) =
        row(&checks, "simple", mf, "deck_acceleration");
    assert_eq!(acc_limit, 3.5);
    assert_eq!((variant.as_str(), location.as_str()), ("nominal", "span 1"));
    let (defl, defl_limit, defl_speed, ..) = row(&checks, "simple", mf, "deflection_comfort");
    assert!(
        (defl_limit - SPAN / 700.0 * 1e3).abs() < 1e-9,
        "{defl_limit} mm"
    );
    // Only speeds within 40 km/h to 1.2 V in the verdicts.
    assert_eq!((acc_speed, defl_speed), (200.0, 200.0));
    let to_top = read(&out.join("checks_to_top.csv"));
    assert!(
        to_top
            .lines()
            .any(|l| l.starts_with("simple,") && l.contains(",260,")),
        "{to_top}"
    );

    // Table 6.2 case 5.2, n = 3: 1.3 × 65/3 = 28.1667 m ≥ 25 m; eq. 6.4.
    let l_phi: f64 = 1.3 * 65.0 / 3.0;
    let phi2 = 1.44 / (l_phi.sqrt() - 0.2) + 0.82;
    let factors = read(&out.join("dynamic_factors.csv"));
    let phi_column: Vec<f64> = factors
        .lines()
        .filter(|l| l.starts_with("three,"))
        .map(|l| l.split(',').nth(7).unwrap().parse().unwrap())
        .collect();
    assert!(!phi_column.is_empty());
    assert!(
        phi_column.iter().all(|&p| (p - phi2).abs() < 1e-12),
        "{phi_column:?} vs {phi2}"
    );
    assert!(
        read(&out.join("three/report.md"))
            .contains(&format!("L_Φ = {l_phi:.1} / {l_phi:.1} / {l_phi:.1} m"))
    );

    // Forces that put both checks at 0.9 and at 1.1 of their limits.
    let p_acc = p0 * 3.5 / acc;
    let p_defl = p0 * (SPAN / 700.0 * 1e3) / defl;
    let (out, ok) = run(
        "pass",
        vec![simple("ballasted")],
        0.9 * p_acc.min(p_defl),
        &[200.0],
    );
    assert!(ok);
    let checks = read(&out.join("checks.csv"));
    for check in ["deck_acceleration", "deflection_comfort"] {
        let (v, l, _, pass, ..) = row(&checks, "simple", mf, check);
        assert!(v <= 0.9 * l * (1.0 + 1e-6), "{check}: {v} against {l}");
        assert_eq!(pass, "true", "{check}");
    }
    let headline = read(&out.join("headline.md"));
    assert!(headline.contains("0 of 1 trains fail"), "{headline}");

    let (out, _) = run(
        "fail",
        vec![simple("ballasted")],
        1.1 * p_acc.max(p_defl),
        &[200.0],
    );
    let checks = read(&out.join("checks.csv"));
    for check in ["deck_acceleration", "deflection_comfort"] {
        let (v, l, _, pass, ..) = row(&checks, "simple", mf, check);
        assert!(v >= 1.1 * l * (1.0 - 1e-6), "{check}: {v} against {l}");
        assert_eq!(pass, "false", "{check}");
    }
    let headline = read(&out.join("headline.md"));
    assert!(headline.contains("1 of 1 trains fail"), "{headline}");

    // 1.1 × the ballasted limit, 3.85 m/s², is within the direct track's 5 m/s².
    let (out, _) = run("direct", vec![simple("direct")], 1.1 * p_acc, &[200.0]);
    let checks = read(&out.join("checks.csv"));
    let (v, l, _, pass, ..) = row(&checks, "simple", mf, "deck_acceleration");
    assert_eq!(l, 5.0);
    assert!((v / 3.85 - 1.0).abs() < 1e-6, "{v}");
    assert_eq!(pass, "true");
}
