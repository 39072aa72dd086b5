//! Issue 18, item 1 and validation 5–6 (in part): the verdict logic cannot lie. A crossing
//! that fails (a speed outside the FMU's declared range, 0 to 600 km/h) leaves its train "not
//! assessed" in the headline, the report, checks.csv and the exit status, never a pass; bad
//! speeds and implausible bridge files are refused naming what is wrong; the headline of a
//! bridge other than the Wouri study's says nothing of the seed's claim.

mod common;

use std::path::Path;

use railbridge::jobs::Progress;
use railbridge_assess::bridge::Bridge;
use railbridge_assess::command::{self, Subjects};
use railbridge_assess::train::Train;
use railbridge_assess::{self as assess, SpeedPlan};

/// A 20 m simply supported span with f1 of about 5.7 Hz (EI 8e9 N·m², 10 t/m).
fn bridge() -> Bridge {
    let text = common::span_file(20.0, 8.0e9, 1.0e4, 0.02, 1.0);
    Bridge::from_text(&text, Path::new("verdicts.toml")).unwrap()
}

fn trial(speeds: &[f64]) -> SpeedPlan {
    SpeedPlan {
        top_speed: 0.0,
        only: Some(speeds.to_vec()),
        refine: false,
    }
}

fn out_dir(name: &str) -> common::OutDir {
    common::OutDir::new(&format!("verdicts-{name}"))
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn a_failed_crossing_is_not_assessed_loudly_never_a_pass() {
    let runner = common::runner();
    let subjects = Subjects {
        bridges: vec![bridge()],
        trains: vec![Train::moving_force(1.0e5)],
        wouri_study: false,
    };
    let out = out_dir("failed");
    let progress = Progress::new("test", false);
    // 700 km/h is above the FMU's declared maximum of `speed` (600 km/h): the run fails.
    let result = command::run(&runner, &subjects, &trial(&[700.0]), &out, &progress);
    let error = result.expect_err("a failed crossing must fail the command (exit status)");
    assert!(error.to_string().contains("not assessed"), "{error}");
    let headline = read(&out.join("headline.md"));
    assert!(headline.contains("NOT ASSESSED"), "{headline}");
    assert!(
        headline.contains("1 of 1 trains NOT ASSESSED"),
        "{headline}"
    );
    assert!(!headline.contains("| yes |"), "{headline}");
    let report = read(&out.join("span/report.md"));
    assert!(report.contains("**NOT ASSESSED**"), "{report}");
    assert!(!report.contains("every check passes"), "{report}");
    let checks = read(&out.join("checks.csv"));
    let train_rows: Vec<&str> = checks
        .lines()
        .skip(1)
        .filter(|l| !l.contains("LM71"))
        .collect();
    assert!(!train_rows.is_empty(), "{checks}");
    for row in train_rows {
        let cols: Vec<&str> = row.split(',').collect();
        // pass is the 9th column of the contract's header.
        assert_eq!(cols[cols.len() - 3], "not_assessed", "{row}");
    }
    assert!(read(&out.join("failures.txt")).contains("700"));
}

#[test]
fn a_trial_is_headed_as_one_and_the_report_has_no_repeated_table() {
    let runner = common::runner();
    let subjects = Subjects {
        bridges: vec![bridge()],
        trains: vec![Train::moving_force(1.0e5)],
        wouri_study: false,
    };
    let out = out_dir("trial");
    let progress = Progress::new("test", false);
    command::run(&runner, &subjects, &trial(&[150.0]), &out, &progress).unwrap();
    let report = read(&out.join("span/report.md"));
    assert!(
        report.contains("## Verdict, a trial at 150 km/h only"),
        "{report}"
    );
    assert!(!report.contains("Verdict, 40 to"), "{report}");
    assert_eq!(
        report.matches("| train | check | clause |").count(),
        1,
        "{report}"
    );
    // The element length of the bridge file (1 m) is stated.
    assert!(report.contains("deck elements 1 m long"), "{report}");
    // The critical crossing, reproducible from the report alone.
    assert!(
        report.contains("cargo run --release -- simulate"),
        "{report}"
    );
    assert!(report.contains("--set speed=150"), "{report}");
    assert!(report.contains("| `E_b` | `8000000000` |"), "{report}");
    // EN 1991-2 §6.4.6.3.1's one damping ratio on every mode (the file's 2 %).
    assert!(report.contains("| `damping_model` | `modal` |"), "{report}");
    assert!(report.contains("| `xi_b` | `0.02` |"), "{report}");
    assert!(report.contains("--set damping_model=modal"), "{report}");
    let headline = read(&out.join("headline.md"));
    assert!(!headline.contains("seed's claim"), "{headline}");
    assert!(
        !headline.contains("assessment-deck-acceleration.png"),
        "{headline}"
    );
    assert!(headline.contains("at 150 km/h only"), "{headline}");
    // The Wouri study's own headline does weigh the claim.
    let wouri = Subjects {
        wouri_study: true,
        ..subjects
    };
    let out = out_dir("wouri");
    command::run(&runner, &wouri, &trial(&[150.0]), &out, &progress).unwrap();
    let headline = read(&out.join("headline.md"));
    assert!(headline.contains("seed's claim"), "{headline}");
    assert!(
        headline.contains("assessment-deck-acceleration.png"),
        "{headline}"
    );
}

#[test]
fn speeds_no_train_can_cross_at_are_refused_by_name() {
    for v in [0.0, -50.0, f64::NAN, f64::INFINITY] {
        let message = trial(&[100.0, v]).validate().unwrap_err().to_string();
        assert!(message.starts_with("--speeds"), "{message}");
        assert!(message.contains("positive"), "{message}");
    }
    assert!(trial(&[]).validate().is_err());
    assert!(trial(&[40.0, 300.0]).validate().is_ok());
    let mut plan = SpeedPlan::full(-1.0);
    assert!(
        plan.validate()
            .unwrap_err()
            .to_string()
            .contains("--top-speed")
    );
    plan.top_speed = 300.0;
    assert!(plan.validate().is_ok());
}

#[test]
fn an_e_in_gpa_is_refused_naming_the_file_and_the_field() {
    // E = 36 (GPa typed for Pa): no deck has a Young's modulus of 36 Pa.
    let text = common::span_file(20.0, 36.0, 1.0e4, 0.02, 1.0);
    let message = Bridge::from_text(&text, Path::new("bridges/gpa.toml"))
        .unwrap_err()
        .to_string();
    assert!(
        message.starts_with("bridges/gpa.toml: field `E` = 36"),
        "{message}"
    );
    // A mass in t/m (10 for 10 t/m) likewise.
    let text = common::span_file(20.0, 8.0e9, 10.0, 0.02, 1.0);
    let message = Bridge::from_text(&text, Path::new("bridges/t.toml"))
        .unwrap_err()
        .to_string();
    assert!(message.contains("field `mass` = 10"), "{message}");
}

fn prepare_error(text: &str) -> String {
    let runner = common::runner();
    let bridge = Bridge::from_text(text, Path::new("bridges/soft.toml")).unwrap();
    let progress = Progress::new("test", false);
    match assess::assess(
        &runner,
        &[bridge],
        &[Train::moving_force(1.0e5)],
        &trial(&[100.0]),
        &progress,
    ) {
        Ok(_) => panic!("a deck no bridge has was assessed"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn a_deck_below_0_05_hz_is_refused_naming_its_fields() {
    // 100 m, EI = 1e9 × 1e-4 = 1e5 N·m², 1000 t/m: f1 = π/(2 L²) √(EI/m) = 5e-5 Hz.
    let text = "name = \"soft\"\nspans = [100]\ncontinuous = false\nE = 1e9\nI = 1e-4\n\
                mass = 1e6\ndamping = 0.01\ntrack = \"ballasted\"\nline_speed = 100\n";
    let message = prepare_error(text);
    assert!(message.starts_with("bridges/soft.toml: "), "{message}");
    assert!(
        message.contains("`E`") && message.contains("`mass`"),
        "{message}"
    );
    assert!(message.contains("0.05 Hz"), "{message}");
}

#[test]
fn a_deck_sagging_a_tenth_of_its_span_under_lm71_is_refused() {
    // 20 m, EI = 1e7 N·m², 10 t/m: f1 = π/(2·400) √(1e3) = 0.124 Hz (above 0.05 Hz), but
    // LM71's 80 kN/m alone sags it 5 q L⁴ / (384 EI) = 16.7 m: L/δ ≈ 1.
    let text = "name = \"soft\"\nspans = [20]\ncontinuous = false\nE = 1e9\nI = 1e-2\n\
                mass = 1e4\ndamping = 0.01\ntrack = \"ballasted\"\nline_speed = 100\n\
                element_length = 1\n";
    let message = prepare_error(text);
    assert!(message.starts_with("bridges/soft.toml: "), "{message}");
    assert!(
        message.contains("`E`") && message.contains("`I`"),
        "{message}"
    );
    assert!(message.contains("L/δ"), "{message}");
}

#[test]
fn the_default_fmu_is_found_from_the_executable_not_the_working_directory() {
    let root = out_dir("tree");
    let release = root.join("target/release");
    std::fs::create_dir_all(&release).unwrap();
    std::fs::create_dir_all(root.join("target/fmu")).unwrap();
    let fmu = root.join("target/fmu/TrainTrackBridge.fmu");
    std::fs::write(&fmu, b"stand-in").unwrap();
    let exe = release.join("railbridge-assess");
    assert_eq!(command::fmu_near(&exe), Some(fmu.clone()));
    // A copy of the binary elsewhere in the tree (e.g. target/release/deps) finds it too.
    assert_eq!(
        command::fmu_near(&release.join("deps/x")),
        Some(fmu.clone())
    );
    // The portable build's place (scripts/build-fmu's explicit --target).
    let portable = root.join("target/x86_64-unknown-linux-gnu/release/railbridge-assess");
    assert_eq!(command::fmu_near(&portable), Some(fmu));
    assert_eq!(
        command::fmu_near(Path::new("/nonexistent/bin/railbridge-assess")),
        None
    );
}
