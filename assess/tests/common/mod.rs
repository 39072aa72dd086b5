//! Shared by the assessment's tests: the packaged FMU (built by `scripts/build-fmu` when it
//! is missing or older than its sources; `RAILBRIDGE_FMU` overrides) and a runner on it.

#![allow(dead_code)]

use railbridge::jobs::{Backend, Runner};

#[path = "../../../fmu/tests/fmi2_support/packaged.rs"]
mod packaged;
// Not every test binary uses both.
#[allow(unused_imports)]
pub use packaged::{packaged_fmu, repository_root};

/// A test's output directory under the system's temp dir, emptied first. It is removed when
/// the test passes; a failing test leaves it, and says where, for a look at what it wrote.
pub struct OutDir(std::path::PathBuf);

impl OutDir {
    pub fn new(name: &str) -> OutDir {
        let dir = std::env::temp_dir().join(format!("railbridge-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        OutDir(dir)
    }
}

impl std::ops::Deref for OutDir {
    type Target = std::path::Path;
    fn deref(&self) -> &std::path::Path {
        &self.0
    }
}

impl AsRef<std::path::Path> for OutDir {
    fn as_ref(&self) -> &std::path::Path {
        &self.0
    }
}

impl Drop for OutDir {
    fn drop(&mut self) {
        if std::thread::panicking() {
            eprintln!("the failed test's output is kept in {}", self.0.display());
        } else {
            let _ = std::fs::remove_dir_all(&self.0);
            let _ = std::fs::remove_file(&self.0);
        }
    }
}

pub fn runner() -> Runner {
    Runner::open(packaged_fmu().to_path_buf(), Backend::all_cores()).expect("open the FMU")
}

/// A simply supported span as a bridge file's text.
pub fn span_file(l: f64, ei: f64, mass: f64, damping: f64, element: f64) -> String {
    format!(
        "name = \"span\"\nspans = [{l}]\ncontinuous = false\nE = {ei}\nI = 1.0\nmass = {mass}\n\
         damping = {damping}\ntrack = \"ballasted\"\nline_speed = 250\nelement_length = {element}\n"
    )
}

/// The assessment of `trains` on `bridges` at `speeds` [km/h] alone (a trial, not refined),
/// asserting that no crossing failed.
pub fn assess_at(
    runner: &Runner,
    bridges: &[railbridge_assess::bridge::Bridge],
    trains: &[railbridge_assess::train::Train],
    speeds: &[f64],
) -> Vec<railbridge_assess::BridgeAssessment> {
    let plan = railbridge_assess::SpeedPlan {
        top_speed: 0.0,
        only: Some(speeds.to_vec()),
        refine: false,
    };
    let progress = railbridge::jobs::Progress::new("test", false);
    let (a, failures) =
        railbridge_assess::assess(runner, bridges, trains, &plan, &progress).expect("assess");
    assert!(failures.is_empty(), "{failures:?}");
    a
}
