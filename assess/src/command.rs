//! The assessment as one call, for `railbridge-assess` and for `wouri-study --assess`: load the
//! bridge files and trains, run every crossing on a runner under a progress bar that other
//! work may share, and write `checks.csv`, `checks_to_top.csv`, `headline.md`, `failures.txt`
//! and a directory per bridge.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, bail};

use crate::bridge::Bridge;
use crate::train::{self, Train};
use crate::{SpeedPlan, output};
use railbridge::jobs::{Backend, Progress, Runner};

/// The bridges and trains of an assessment, checked before anything runs.
pub struct Subjects {
    pub bridges: Vec<Bridge>,
    pub trains: Vec<Train>,
    /// The Wouri study's assessment: the headline then weighs the seed's claim (220 km/h)
    /// and shows the study's picture. Off for any other bridge.
    pub wouri_study: bool,
}

/// The FMU's place inside a repository (what `scripts/build-fmu` writes).
pub const FMU_IN_REPOSITORY: &str = "target/fmu/TrainTrackBridge.fmu";

/// The FMU next to a `railbridge-assess` at `exe`: in the `target/` above it (the binary is
/// target/release/railbridge-assess, or target/x86_64-unknown-linux-gnu/release/ for the
/// portable build; `fmu/` is in `target/`), else in any directory above it holding target/fmu/.
pub fn fmu_near(exe: &Path) -> Option<PathBuf> {
    exe.ancestors().skip(1).find_map(|dir| {
        [
            dir.join("fmu/TrainTrackBridge.fmu"),
            dir.join(FMU_IN_REPOSITORY),
        ]
        .into_iter()
        .find(|p| p.is_file())
    })
}

/// The default `--fmu`: found from the executable's own place, then in the repository this
/// binary was built from; never relative to the current directory.
pub fn default_fmu() -> anyhow::Result<PathBuf> {
    let exe = std::env::current_exe().ok();
    if let Some(found) = exe.as_deref().and_then(fmu_near) {
        return Ok(found);
    }
    let built_from = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join(FMU_IN_REPOSITORY);
    if built_from.is_file() {
        return Ok(built_from);
    }
    bail!(
        "no TrainTrackBridge.fmu found near {} nor at {}: run scripts/build-fmu in the \
         repository, or give --fmu PATH",
        exe.as_deref()
            .map_or("this executable".into(), |e| e.display().to_string()),
        built_from.display()
    )
}

impl Subjects {
    /// Reads the bridge files and resolves the train names (built-in, `hslm`, train files);
    /// every error names the file and the field, and two bridges may not share a name.
    pub fn load(bridge_files: &[PathBuf], trains: &[String]) -> anyhow::Result<Subjects> {
        let bridges = bridge_files
            .iter()
            .map(|p| Bridge::from_file(p).map_err(anyhow::Error::from))
            .collect::<anyhow::Result<Vec<_>>>()?;
        let mut names = std::collections::HashSet::new();
        for b in &bridges {
            if !names.insert(b.name.clone()) {
                bail!(
                    "{}: bridge name {:?} is used twice",
                    b.source.display(),
                    b.name
                );
            }
        }
        Ok(Subjects {
            bridges,
            trains: train::resolve(trains)?,
            wouri_study: false,
        })
    }
}

/// Runs the assessment of `subjects` on `runner` under `progress` and writes it into `out`
/// (emptied first). Returns the number of crossings run; fails, after writing everything, if
/// any crossing failed.
pub fn run(
    runner: &Runner,
    subjects: &Subjects,
    plan: &SpeedPlan,
    out: &Path,
    progress: &Progress,
) -> anyhow::Result<usize> {
    let started = Instant::now();
    if out.exists() {
        std::fs::remove_dir_all(out).with_context(|| format!("cannot empty {}", out.display()))?;
    }
    std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    let runs_before = progress.runs();
    let (assessments, failures) =
        crate::assess(runner, &subjects.bridges, &subjects.trains, plan, progress)?;
    let runs = progress.runs() - runs_before;
    let runs_wall = started.elapsed().as_secs_f64();
    let responses = || {
        assessments
            .iter()
            .flat_map(|a| a.trains.iter().flat_map(|t| t.responses.iter()))
    };
    let filed = responses().count().max(1) as f64;
    // `+ 0.0`: an empty sum of f64 is −0.0, printed "-0.00".
    let cpu: f64 = responses()
        .map(|r| r.cpu)
        .filter(|c| c.is_finite())
        .sum::<f64>()
        + 0.0;
    let wall: f64 = responses().map(|r| r.wall).sum::<f64>() + 0.0;
    // Per Newmark step too: what the progress bar's `STEP_WEIGHT` is calibrated from.
    let steps: f64 = responses().map(|r| r.steps).sum::<f64>() + 0.0;
    let timed_steps: f64 = responses()
        .filter(|r| r.cpu.is_finite())
        .map(|r| r.steps)
        .sum::<f64>()
        + 0.0;
    // A worker's CPU time does not come back from a cluster.
    let per_crossing = match &runner.backend {
        Backend::Threads { .. } => format!(
            "{:.2} s of a worker's CPU, {:.2} s of its wall time; {:.2} M Newmark steps, {:.1} µs \
             of CPU a step",
            cpu / filed,
            wall / filed,
            steps / 1e6,
            cpu / timed_steps.max(1.0) * 1e6
        ),
        Backend::Dask { .. } => format!(
            "{:.2} s of a worker's wall time; {:.2} M Newmark steps, {:.1} µs of wall time a step",
            wall / filed,
            steps / 1e6,
            wall / steps.max(1.0) * 1e6
        ),
    };
    progress.println(&format!(
        "assess: {runs} crossings in {runs_wall:.1} s wall; per crossing {per_crossing}"
    ));
    for f in &failures {
        progress.println(&format!("assess: failed: {f}"));
    }

    let mut all_rows = Vec::new();
    let mut all_extended = Vec::new();
    // Per bridge: its variants' rows merged (each check its worst variant), and the nominal
    // assessment for the report, the plots and the headline, carrying every variant's
    // failed crossings (a train not assessed in one variant is not assessed).
    let mut nominals: Vec<crate::BridgeAssessment> = Vec::new();
    for bridge in &subjects.bridges {
        let group: Vec<&crate::BridgeAssessment> = assessments
            .iter()
            .filter(|a| a.bridge.name == bridge.name)
            .collect();
        let Some(&first) = group.first() else {
            continue;
        };
        let per_range = |range: Option<(f64, f64)>| {
            let per_variant: Vec<Vec<output::Row>> = group
                .iter()
                .map(|a| output::rows(a, range.unwrap_or_else(|| output::assessment_range(a))))
                .collect();
            output::merge_variants(&per_variant)
        };
        let rows = per_range(None);
        let extended = per_range(Some((crate::MIN_SPEED, f64::INFINITY)));
        let mut a = first.clone();
        for v in &group[1..] {
            for (t, tr) in v.trains.iter().enumerate() {
                a.trains[t].failed.extend(
                    tr.failed
                        .iter()
                        .map(|(s, m)| (*s, format!("{} variant: {m}", v.bridge.variant.key()))),
                );
            }
        }
        let mut notes = match &runner.backend {
            Backend::Threads { workers } => format!(
                "\nRuns: {runs} crossings for all bridges in {runs_wall:.0} s wall on {workers} workers; a \
                 crossing took {:.2} s of a worker thread's CPU time on average ({:.2} s of wall time).\n",
                cpu / filed,
                wall / filed
            ),
            // A worker's CPU time does not come back from the cluster.
            Backend::Dask { scheduler, .. } => format!(
                "\nRuns: {runs} crossings for all bridges in {runs_wall:.0} s wall on the Dask \
                 cluster at {scheduler}; a crossing took {:.2} s of wall time on its worker on \
                 average.\n",
                wall / filed
            ),
        };
        notes.push_str(&output::variants_section(&group));
        let report = output::write_bridge(&out.join(&a.bridge.name), &a, &rows, &extended, &notes)?;
        progress.println(&format!("assess: {}", report.display()));
        all_rows.extend(rows);
        all_extended.extend(extended);
        nominals.push(a);
    }
    output::write_checks(&out.join("checks.csv"), &all_rows)?;
    let factors: String = assessments
        .iter()
        .map(output::dynamic_factor_rows)
        .collect();
    std::fs::write(
        out.join("dynamic_factors.csv"),
        format!("{}\n{factors}", output::DYNAMIC_FACTORS_HEADER),
    )
    .context("cannot write dynamic_factors.csv")?;
    output::write_checks(&out.join("checks_to_top.csv"), &all_extended)?;
    std::fs::write(
        out.join("headline.md"),
        output::headline(&nominals, &all_rows, runs, runs_wall, subjects.wouri_study),
    )?;
    std::fs::write(
        out.join("failures.txt"),
        failures
            .iter()
            .map(|f| f.to_string())
            .collect::<Vec<_>>()
            .join("\n"),
    )?;
    progress.println(&format!(
        "assess: done in {:.1} s; {}",
        started.elapsed().as_secs_f64(),
        out.join("checks.csv").display()
    ));
    let unassessed: Vec<String> = assessments
        .iter()
        .flat_map(|a| {
            let range = output::assessment_range(a);
            a.trains
                .iter()
                .filter(move |t| !t.assessed(range))
                .map(|t| {
                    format!(
                        "{} on {} ({})",
                        t.train.name,
                        a.bridge.name,
                        a.bridge.variant.key()
                    )
                })
        })
        .collect();
    if !unassessed.is_empty() {
        progress.println(&format!(
            "assess: NOT ASSESSED (no verdict; never a pass): {}",
            unassessed.join(", ")
        ));
    }
    if !failures.is_empty() || !unassessed.is_empty() {
        bail!(
            "{} crossings failed (failures.txt); {} train(s) not assessed: {}",
            failures.len(),
            unassessed.len(),
            unassessed.join(", ")
        );
    }
    Ok(runs)
}
