//! The EN 1991-2 §6.4.6 / EN 1990 A2.4.4 dynamic assessment (`railbridge-assess`): every train
//! at every speed from 40 km/h to 1.2 × the line speed (and on to a chosen top speed) in steps
//! of at most 5 km/h, refined to 1 km/h around each peak, through the FMU and the master (the
//! [`railbridge::jobs`] layer), then every check a 2D model can make, per span.
//!
//! [`bridge`] reads the bridge files, [`train`] describes the trains, [`clauses`] holds the
//! standards' formulas and limits, [`statics`] the static load effects (φ'_dyn, LM71, the design load),
//! [`filter`] the acceleration low-pass, [`checks`] the pass/fail rules, [`output`] writes
//! checks.csv, the envelopes, the plots and report.md.
//!
//! The model of the assessment runs (why it is adequate is in docs/assessment.md): the train's
//! axles straight on the deck (`track_model = direct`), short approaches, and the largest
//! Newmark step that resolves the deck up to the acceleration cut-off of A2.4.4.2.1(4).

pub mod bridge;
pub mod checks;
pub mod clauses;
pub mod command;
pub mod filter;
pub mod output;
pub mod statics;
pub mod train;

use anyhow::Context;
use railbridge::{ModelDescription, Recording, SimulationResult};
use railbridge_fmu::model::{DampingModel, Parameters, System, TrackModel, VehicleModel};

use bridge::Bridge;
use checks::{Check, Point};
use railbridge::jobs::{Job, JobFailure, Progress, Runner};
use statics::Girder;
use train::Train;

/// Lowest speed of every assessment [km/h] (issue 10; EN 1991-2 §6.4.6.2(1) asks for the
/// speeds up to 1.2 × the line speed).
pub const MIN_SPEED: f64 = 40.0;
/// Coarse speed step [km/h].
pub const COARSE_STEP: f64 = 5.0;
/// Refined speed step around each peak [km/h].
pub const FINE_STEP: f64 = 1.0;
/// Peaks refined per bridge and train: the highest local maxima of the deck acceleration's
/// curve, and the highest of every other check's.
pub const ACCELERATION_PEAKS: usize = 2;
pub const OTHER_PEAKS: usize = 1;

/// Newmark steps per period of the acceleration cut-off frequency: the average-acceleration
/// rule then lengthens the period of a mode at the cut-off by 3.3 % and of one at a third of
/// it by 0.4 % ((ω dt)²/12); the finer run of the report bounds what that does to the checks.
pub const STEPS_PER_CUTOFF_PERIOD: f64 = 10.0;
/// Communication step in Newmark steps (the recorded midspan accelerations are sampled at
/// 10 × the cut-off frequency, above the filter's corner at 1.78 × it).
pub const STEPS_PER_SAMPLE: f64 = 1.0;
/// Track on firm ground before and after the bridge [m]: longer than every coach (D ≤ 27 m),
/// so the deck is watched for at least one period of a resonant mode after the train leaves.
pub const APPROACH: f64 = 30.0;
/// Train positions of the static envelopes are this far apart [m].
pub const STATIC_STEP: f64 = 0.25;
/// Elements of the static girder are at most this long [m].
pub const STATIC_ELEMENT: f64 = 1.0;

/// How the assessment runs are set up, per bridge.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Model {
    /// Newmark step [s].
    pub dt: f64,
    /// Communication step [s], a whole number of Newmark steps.
    pub step: f64,
    pub approach: f64,
    /// `damping_f_max` of the runs [Hz]: the acceleration cut-off, so that every mode the
    /// checks include has exactly the damping ratio of EN 1991-2 §6.4.6.3.1.
    pub damping_f_max: f64,
}

impl Model {
    /// The model for a deck whose acceleration must include frequencies up to `cutoff` Hz.
    pub fn for_cutoff(cutoff: f64) -> Model {
        let dt = 1.0 / (STEPS_PER_CUTOFF_PERIOD * cutoff);
        Model {
            dt,
            step: STEPS_PER_SAMPLE * dt,
            approach: APPROACH,
            damping_f_max: cutoff,
        }
    }
}

/// The speeds of an assessment [km/h]: every `COARSE_STEP` from 40, with 1.2 × the line speed
/// itself, then on to `top` (if higher).
pub fn coarse_speeds(line_speed: f64, top: f64) -> Vec<f64> {
    let end = (1.2 * line_speed).max(top);
    let mut speeds = Vec::new();
    let mut n = 0;
    loop {
        let v = MIN_SPEED + COARSE_STEP * f64::from(n);
        if v > end + 1e-9 {
            break;
        }
        speeds.push(v);
        n += 1;
    }
    for v in [1.2 * line_speed, end] {
        if !speeds.iter().any(|s| (s - v).abs() < 1e-9) {
            speeds.push(v);
        }
    }
    speeds.sort_by(f64::total_cmp);
    speeds
}

/// The speeds of the highest `peaks` local maxima of `curve` (speed, value; sorted by speed).
pub fn peaks(curve: &[(f64, f64)], peaks: usize) -> Vec<f64> {
    let mut maxima: Vec<(f64, f64)> = Vec::new();
    for i in 0..curve.len() {
        let left = i == 0 || curve[i - 1].1 <= curve[i].1;
        let right = i + 1 == curve.len() || curve[i + 1].1 < curve[i].1;
        if left && right && curve[i].1.is_finite() {
            maxima.push(curve[i]);
        }
    }
    maxima.sort_by(|a, b| b.1.total_cmp(&a.1));
    maxima.into_iter().take(peaks).map(|m| m.0).collect()
}

/// The refinement of a peak found at coarse speed `v`, in two stages of a discrete search:
/// first v ± 2 km/h, then ± 1 km/h around the best of the three, so the peak is known on a
/// 1 km/h grid with four more runs instead of eight.
pub const REFINE_STAGES: [f64; 2] = [2.0, 1.0];

/// Where the best of `curve` lies among the speeds within `half_width` of `centre`.
fn best_near(curve: &[(f64, f64)], centre: f64, half_width: f64) -> f64 {
    curve
        .iter()
        .filter(|(v, _)| (v - centre).abs() <= half_width + 1e-9)
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .map_or(centre, |(v, _)| *v)
}

/// What the FMU offers beyond the deck outputs every version has.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Available {
    /// `span_w_max[k]`, `span_a_max[k]` (whole-span envelopes).
    pub per_span: bool,
    /// `train_car_a_max`, `unloading_max`, `contact_force_min`.
    pub train: bool,
    /// `support_rotation_max[j]` (issue 17's load effects).
    pub load_effects: bool,
}

impl Available {
    pub fn of(md: &ModelDescription) -> Available {
        Available {
            per_span: md.variable("span_w_max[1]").is_some(),
            train: md.variable("unloading_max").is_some(),
            load_effects: md.variable("support_rotation_max[1]").is_some(),
        }
    }
}

/// One crossing reduced to what the checks need.
#[derive(Debug, Clone, PartialEq)]
pub struct Response {
    pub speed: f64,
    /// Largest |deflection| of each span [m]: the FMU's whole-span envelope where it has one,
    /// else the midspan.
    pub span_w: Vec<f64>,
    /// Largest |acceleration| of each span [m/s²], unfiltered, whole span where available.
    pub span_a: Vec<f64>,
    /// Largest |acceleration| at each midspan, unfiltered and filtered to the cut-off [m/s²].
    pub mid_a: Vec<f64>,
    pub mid_a_filtered: Vec<f64>,
    /// Car-body acceleration over every vehicle [m/s²] (10-DOF cars).
    pub car_a: Option<f64>,
    /// Largest ΔQ/Q0 (10-DOF cars).
    pub unloading: Option<f64>,
    /// Smallest contact force over every axle [N].
    pub contact_min: Option<f64>,
    /// Largest kink of the track at each support, left to right [rad] (empty where the FMU
    /// has no `support_rotation_max[j]`).
    pub support_rotation: Vec<f64>,
    /// Largest sagging moment, largest hogging moment (as a magnitude) [N·m] and largest |shear|
    /// [N] of each span, over every element end of the span (`span_m_max[k]`, `−span_m_min[k]`,
    /// `span_v_max[k]`; empty where the FMU has no load effects).
    pub span_m_sag: Vec<f64>,
    pub span_m_hog: Vec<f64>,
    pub span_v: Vec<f64>,
    /// Wall time of the run [s].
    pub wall: f64,
    /// CPU time of the run's worker thread [s] (NaN where unknown).
    pub cpu: f64,
    /// Newmark steps of the run (its stop time over its step; 0 until the run is timed).
    pub steps: f64,
}

/// Everything assessed for one bridge.
#[derive(Debug, Clone)]
pub struct BridgeAssessment {
    pub bridge: Bridge,
    /// The FMU model's deck frequencies [Hz] (direct track, as run).
    pub frequencies: Vec<f64>,
    /// Acceleration cut-off of A2.4.4.2.1(4) [Hz].
    pub cutoff: f64,
    pub model: Model,
    /// Determinant length and Φ of each span.
    pub l_phi: Vec<f64>,
    pub phi: Vec<f64>,
    /// Per train: static span maxima [m] and the crossings, sorted by speed.
    pub trains: Vec<TrainResult>,
    /// LM71 × Φ static deflection of each span [m] (A2.4.4.3.2(3)).
    pub lm71_phi: Vec<f64>,
    /// The design load's static effects of each span, Φ × α × the greater of LM71 and (on a
    /// continuous deck) SW/0, effect by effect, and which model governs each
    /// (EN 1991-2 §6.4.6.5(3), §6.3.2(3), §6.3.3).
    pub design_effects: Vec<DesignEffects>,
    /// The worst deck-acceleration crossing run again with the Newmark step and the deck
    /// elements halved: (train, the run as assessed, the finer run).
    pub convergence: Option<(String, Response, Response)>,
    /// The speeds of a `--speeds` trial [km/h] (`None`: the assessment's own grid).
    pub trial: Option<Vec<f64>>,
}

#[derive(Debug, Clone)]
pub struct TrainResult {
    pub train: Train,
    pub static_span_w: Vec<f64>,
    /// Static load effects of each span under the train (the same girder and positions).
    pub static_effects: Vec<statics::SpanEffects>,
    /// The same train's static effects at the FMU's sections only (the girder meshed as the
    /// FMU's deck, an axle on every node in turn): the static side of every φ'_dyn, so that
    /// the FMU's sampling between nodes cancels in the ratio ([`phi_dyn`]).
    pub section_effects: Vec<statics::SpanEffects>,
    pub responses: Vec<Response>,
    /// The crossings that failed (speed [km/h], why): a train with any is not assessed.
    pub failed: Vec<(f64, String)>,
}

impl TrainResult {
    /// Whether the train's verdict stands: no crossing failed and at least one ran within
    /// `range` [km/h]. A train that is not assessed never counts as a pass.
    pub fn assessed(&self, range: (f64, f64)) -> bool {
        self.failed.is_empty()
            && self
                .responses
                .iter()
                .any(|r| r.speed >= range.0 - 1e-9 && r.speed <= range.1 + 1e-9)
    }
}

/// The FMU's parameters of a bridge's assessment runs, for the physics crate (frequencies).
pub fn physics_parameters(bridge: &Bridge, model: &Model) -> Parameters {
    Parameters {
        vehicle_model: VehicleModel::MovingForce,
        track_model: TrackModel::Direct,
        spans: bridge.spans.clone(),
        continuous: bridge.continuous,
        e_b: bridge.e,
        i_be: bridge.i,
        m_be: bridge.mass,
        xi_b: clauses::run_damping(bridge, true),
        damping_model: DampingModel::Modal,
        damping_f_max: model.damping_f_max,
        l_be: bridge.element_length,
        approach_length: model.approach,
        dt: model.dt,
        ..Parameters::default()
    }
}

/// The deck's natural frequencies [Hz] of the model the assessment runs.
pub fn deck_frequencies(bridge: &Bridge) -> anyhow::Result<Vec<f64>> {
    let params = physics_parameters(bridge, &Model::for_cutoff(30.0));
    let system = System::new(params).with_context(|| {
        format!(
            "{}: the FMU's model cannot be built",
            bridge.source.display()
        )
    })?;
    Ok(system.deck_frequencies().to_vec())
}

/// Communication step of the runs that keep only the final envelopes [s] (about; a whole
/// number of Newmark steps).
pub const ENVELOPE_STEP: f64 = 0.1;

/// The job of one crossing; with `histories` it records the midspan accelerations at every
/// Newmark step (for the filter), else only the FMU's final envelopes (where it has them).
pub fn job(
    bridge: &Bridge,
    train: &Train,
    model: &Model,
    speed: f64,
    av: Available,
    histories: bool,
) -> Job {
    let histories = histories || !av.per_span || (train.cars && !av.train);
    let n = bridge.spans.len();
    let mut start_values: Vec<(String, String)> = [
        ("speed", speed.to_string()),
        ("track_model", "direct".to_string()),
        ("spans", bridge.spans_text()),
        ("continuous", bridge.continuous.to_string()),
        ("E_b", bridge.e.to_string()),
        ("I_be", bridge.i.to_string()),
        ("m_be", bridge.mass.to_string()),
        // EN 1991-2 §6.4.6.3.1 takes one damping ratio for every mode: modal damping, ξ_b
        // on every deck mode up to the cut-off (the seed's Rayleigh fit would damp the higher
        // modes more, issue 17).
        ("damping_model", "modal".to_string()),
        ("damping_f_max", model.damping_f_max.to_string()),
        (
            "xi_b",
            clauses::run_damping(bridge, !train.cars).to_string(),
        ),
        ("l_be", bridge.element_length.to_string()),
        ("approach_length", model.approach.to_string()),
        ("dt", model.dt.to_string()),
    ]
    .into_iter()
    .map(|(k, v)| (k.to_string(), v))
    .collect();
    start_values.extend(train.start_values.iter().cloned());
    let mut outputs: Vec<String> = Vec::new();
    if histories {
        outputs.extend((1..=n).map(|k| format!("deck_a[{k}]")));
    }
    if av.per_span {
        outputs.extend((1..=n).map(|k| format!("span_w_max[{k}]")));
        outputs.extend((1..=n).map(|k| format!("span_a_max[{k}]")));
    } else {
        outputs.extend((1..=n).map(|k| format!("deck_w[{k}]")));
    }
    if av.load_effects {
        outputs.extend((1..=n + 1).map(|j| format!("support_rotation_max[{j}]")));
        for k in 1..=n {
            outputs.extend(
                ["span_m_max", "span_m_min", "span_v_max"].map(|name| format!("{name}[{k}]")),
            );
        }
    }
    if av.train && train.cars {
        outputs.extend(["train_car_a_max", "unloading_max", "contact_force_min"].map(String::from));
    } else if train.cars {
        // Without the train outputs: the first (here the only) car's envelope and its four
        // contact forces, whose histories give the unloading.
        outputs.push("car_a_max".to_string());
        outputs.extend((1..=4).map(|h| format!("contact_force[{h}]")));
    }
    // The FMU's natural stop: the last axle at the end of the far approach.
    let distance = 2.0 * model.approach + bridge.length() + train.length();
    let stop = distance / (speed / 3.6);
    let step = if histories {
        model.step
    } else {
        (ENVELOPE_STEP / model.dt).round().max(1.0) * model.dt
    };
    let stop_time = (stop / step * (1.0 + 1e-12)).floor() * step;
    Job {
        label: match bridge.variant {
            bridge::Variant::Nominal => format!("{} {} {speed} km/h", bridge.name, train.name),
            v => format!("{} ({}) {} {speed} km/h", bridge.name, v.key(), train.name),
        },
        start_values,
        stop_time,
        step,
        outputs,
        recording: if histories {
            Recording::All
        } else {
            Recording::Final
        },
        cost: ((stop_time / model.dt) * STEP_WEIGHT).round() as u64,
    }
}

/// What a Newmark step of the assessment's runs (axles on the deck alone, a few hundred
/// unknowns) costs against one of the study's ballasted model, which the progress bar counts
/// in. Measured 2026-12-22 on the Wouri bridges: the study's 147 µs of CPU a step (7.67 M
/// steps in 1128 s of CPU, runs.csv and timing.csv of a whole `scripts/wouri`) against the
/// assessment's 31.2 µs (every train and variant at 60, 150 and 250 km/h: 3.83 M steps; the
/// `assess:` line prints it); a whole fresh-clone `scripts/wouri` the same day gave 32.4 against
/// 162 µs, 0.20. After the assessment's step got cheaper, a fresh-clone `scripts/wouri` of
/// 679a018 (2026-12-25) gave 26.8 against 158 µs (1211 s of CPU for the study's 7.67 M steps),
/// 0.17; runs of 84a9cf9 and 6404e55 (same day, cheaper real-train steps) gave 0.157 and 0.169.
/// Only the bar's estimate of the time left depends on it.
const STEP_WEIGHT: f64 = 0.17;

/// The work the refinement, the histories and the convergence run add to the coarse sweep's,
/// in Newmark steps, reserved on the progress bar ahead. Measured 2026-12-22 on `scripts/wouri`
/// (both Wouri bridges with their bounds, every train): the coarse sweep's 6048 crossings plan
/// 58.99 M steps, the whole assessment's 8175 ran 72.06 M (the `assess:` line), 0.222 more.
const REFINEMENT_SHARE: f64 = 0.22;

fn column<'a>(result: &'a SimulationResult, name: &str) -> Result<&'a [f64], String> {
    match result.column(name).map(|c| &c.data) {
        Some(railbridge::results::ColumnData::Real(v)) => Ok(v),
        _ => Err(format!("the result has no Real column {name}")),
    }
}

fn last(result: &SimulationResult, name: &str) -> Result<f64, String> {
    column(result, name)?
        .last()
        .copied()
        .ok_or_else(|| format!("{name} has no values"))
}

/// Reduces a crossing's recorded table to its [`Response`].
pub fn reduce(
    result: &SimulationResult,
    speed: f64,
    n_spans: usize,
    cutoff: f64,
    step: f64,
    av: Available,
    cars: bool,
) -> Result<Response, String> {
    let mut r = Response {
        speed,
        span_w: Vec::new(),
        span_a: Vec::new(),
        mid_a: Vec::new(),
        mid_a_filtered: Vec::new(),
        car_a: None,
        unloading: None,
        contact_min: None,
        support_rotation: Vec::new(),
        span_m_sag: Vec::new(),
        span_m_hog: Vec::new(),
        span_v: Vec::new(),
        wall: 0.0,
        cpu: f64::NAN,
        steps: 0.0,
    };
    if av.load_effects {
        for j in 1..=n_spans + 1 {
            r.support_rotation
                .push(last(result, &format!("support_rotation_max[{j}]"))?);
        }
        for k in 1..=n_spans {
            r.span_m_sag
                .push(last(result, &format!("span_m_max[{k}]"))?);
            r.span_m_hog
                .push(-last(result, &format!("span_m_min[{k}]"))?);
            r.span_v.push(last(result, &format!("span_v_max[{k}]"))?);
        }
    }
    for k in 1..=n_spans {
        // The midspan history where it was recorded (NaN: not recorded).
        let (mid, filtered) = match column(result, &format!("deck_a[{k}]")) {
            Ok(a) => (
                filter::peak_abs(a),
                filter::peak_abs(&filter::low_pass(a, step, cutoff)),
            ),
            Err(_) if av.per_span => (f64::NAN, f64::NAN),
            Err(e) => return Err(e),
        };
        r.mid_a.push(mid);
        r.mid_a_filtered.push(filtered);
        if av.per_span {
            r.span_w.push(last(result, &format!("span_w_max[{k}]"))?);
            r.span_a.push(last(result, &format!("span_a_max[{k}]"))?);
        } else {
            r.span_w
                .push(filter::peak_abs(column(result, &format!("deck_w[{k}]"))?));
            r.span_a.push(mid);
        }
    }
    if av.train && cars {
        r.car_a = Some(last(result, "train_car_a_max")?);
        r.unloading = Some(last(result, "unloading_max")?);
        r.contact_min = Some(last(result, "contact_force_min")?);
    } else if cars {
        r.car_a = Some(last(result, "car_a_max")?);
        // ΔQ/Q0 of each axle against its force at t = 0 (the static equilibrium).
        let mut unloading = 0.0_f64;
        let mut minimum = f64::INFINITY;
        for h in 1..=4 {
            let q = column(result, &format!("contact_force[{h}]"))?;
            let q0 = q.first().copied().unwrap_or(f64::NAN);
            for &qt in q {
                unloading = unloading.max((q0 - qt) / q0);
                minimum = minimum.min(qt);
            }
        }
        r.unloading = Some(unloading);
        r.contact_min = Some(minimum);
    }
    Ok(r)
}

/// Runs `jobs` of (bridge index, train index, speed) and files the responses; failures come
/// back as text.
fn run_batch(
    runner: &Runner,
    progress: &Progress,
    assessments: &mut [BridgeAssessment],
    wanted: &[(usize, usize, f64)],
    av: Available,
    histories: bool,
) -> anyhow::Result<Vec<JobFailure>> {
    let jobs: Vec<Job> = wanted
        .iter()
        .map(|&(b, t, v)| {
            let a = &assessments[b];
            job(&a.bridge, &a.trains[t].train, &a.model, v, av, histories)
        })
        .collect();
    progress.plan(&jobs);
    let setup: Vec<(usize, f64, f64, f64, bool)> = wanted
        .iter()
        .map(|&(b, t, _)| {
            let a = &assessments[b];
            (
                a.bridge.spans.len(),
                a.cutoff,
                a.model.step,
                a.model.dt,
                a.trains[t].train.cars,
            )
        })
        .collect();
    let results = runner.run_reduced(&jobs, progress, |job, output| {
        // The jobs are in `wanted`'s order; find this one's set-up by its label.
        let i = jobs.iter().position(|j| std::ptr::eq(j, job)).unwrap_or(0);
        let (n, cutoff, step, dt, cars) = setup[i];
        let speed = wanted[i].2;
        reduce(&output.result, speed, n, cutoff, step, av, cars).map(|mut r| {
            r.wall = output.wall.as_secs_f64();
            r.cpu = output.cpu.map_or(f64::NAN, |c| c.as_secs_f64());
            r.steps = (job.stop_time / dt).round();
            r
        })
    })?;
    let mut failures = Vec::new();
    for ((&(b, t, v), job), result) in wanted.iter().zip(&jobs).zip(results) {
        let failure = match result {
            Ok(Ok(response)) => {
                assessments[b].trains[t].responses.push(response);
                continue;
            }
            Ok(Err(message)) => JobFailure {
                label: job.label.clone(),
                message,
            },
            Err(failure) => failure,
        };
        assessments[b].trains[t]
            .failed
            .push((v, failure.message.clone()));
        failures.push(failure);
    }
    for a in assessments.iter_mut() {
        for t in &mut a.trains {
            t.responses.sort_by(|x, y| x.speed.total_cmp(&y.speed));
        }
    }
    Ok(failures)
}

/// Which speeds to run.
#[derive(Debug, Clone, PartialEq)]
pub struct SpeedPlan {
    /// Run on past 1.2 × the line speed up to this speed [km/h].
    pub top_speed: f64,
    /// Only these speeds [km/h] instead of the coarse grid (quick trials, tests).
    pub only: Option<Vec<f64>>,
    /// Refine around the peaks.
    pub refine: bool,
}

impl SpeedPlan {
    /// Rejects speeds no crossing can have: every `--speeds` value and `--top-speed` must be
    /// a finite number, the speeds above 0 km/h.
    pub fn validate(&self) -> anyhow::Result<()> {
        if !(self.top_speed.is_finite() && self.top_speed >= 0.0) {
            anyhow::bail!(
                "--top-speed {}: must be a speed in km/h, 0 (none) or more",
                self.top_speed
            );
        }
        for &v in self.only.iter().flatten() {
            if !(v.is_finite() && v > 0.0) {
                anyhow::bail!(
                    "--speeds {v}: a train speed must be a positive number of km/h (the train \
                     must cross the bridge)"
                );
            }
        }
        if self.only.as_ref().is_some_and(Vec::is_empty) {
            anyhow::bail!("--speeds: give at least one speed in km/h");
        }
        Ok(())
    }

    /// Whether this is a trial at chosen speeds, not the assessment's own grid.
    pub fn is_trial(&self) -> bool {
        self.only.is_some()
    }

    /// The assessment's plan: 40 km/h to 1.2 × the line speed or `top_speed`, refined.
    pub fn full(top_speed: f64) -> SpeedPlan {
        SpeedPlan {
            top_speed,
            only: None,
            refine: true,
        }
    }
}

/// Every bridge with every train before any run: the deck's frequencies, the model of the
/// runs, Φ, the static responses; the bridges (and their variants) on every core at once,
/// each one's work in the same order as alone, so the results do not depend on the cores.
/// The statics read the deck's geometry and stiffness, never its mass: the variants that
/// differ from another in mass alone (the nominal deck and its mass bounds) share them, the
/// same numbers computed once.
fn prepare(
    bridges: &[Bridge],
    trains: &[Train],
    plan: &SpeedPlan,
) -> anyhow::Result<Vec<BridgeAssessment>> {
    // Every variant's frequencies first, so that a deck no bridge has is refused before any
    // static work.
    let runs = parallel_map(bridges, |bridge| {
        let (frequencies, cutoff, model) = model_of_runs(bridge)?;
        plausible_frequency(bridge, &frequencies)?;
        anyhow::Ok((frequencies, cutoff, model))
    })
    .into_iter()
    .collect::<anyhow::Result<Vec<_>>>()?;
    // Each bridge takes the statics of the first of them whose deck differs from its own in
    // mass alone (itself, where none before it does).
    let same_but_mass = |a: &Bridge, b: &Bridge| {
        *a == Bridge {
            mass: a.mass,
            variant: a.variant,
            ..b.clone()
        }
    };
    let mut distinct: Vec<&Bridge> = Vec::new();
    let of: Vec<usize> = bridges
        .iter()
        .map(|b| {
            distinct
                .iter()
                .position(|d| same_but_mass(d, b))
                .unwrap_or_else(|| {
                    distinct.push(b);
                    distinct.len() - 1
                })
        })
        .collect();
    let statics = parallel_map(&distinct, |bridge| BridgeStatics::of(bridge, trains))
        .into_iter()
        .collect::<anyhow::Result<Vec<_>>>()?;
    Ok(bridges
        .iter()
        .zip(runs)
        .zip(of)
        .map(|((bridge, (frequencies, cutoff, model)), k)| {
            let st = &statics[k];
            BridgeAssessment {
                bridge: bridge.clone(),
                frequencies,
                cutoff,
                model,
                l_phi: st.l_phi.clone(),
                phi: st.phi.clone(),
                trains: st.trains.clone(),
                lm71_phi: st.lm71_phi.clone(),
                design_effects: st.design_effects.clone(),
                convergence: None,
                trial: plan.only.clone(),
            }
        })
        .collect())
}

/// `f` of every item, in the items' order, computed on every core (scoped threads taking the
/// items in turn); a panic in `f` goes on in the caller.
fn parallel_map<T: Sync, R: Send>(items: &[T], f: impl Fn(&T) -> R + Sync) -> Vec<R> {
    use std::sync::atomic::{AtomicUsize, Ordering};
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .min(items.len())
        .max(1);
    let next = AtomicUsize::new(0);
    let mut done: Vec<(usize, R)> = std::thread::scope(|scope| {
        let workers: Vec<_> = (0..threads)
            .map(|_| {
                scope.spawn(|| {
                    let mut out = Vec::new();
                    loop {
                        let i = next.fetch_add(1, Ordering::Relaxed);
                        let Some(item) = items.get(i) else { break };
                        out.push((i, f(item)));
                    }
                    out
                })
            })
            .collect();
        workers
            .into_iter()
            .flat_map(|w| w.join().unwrap_or_else(|p| std::panic::resume_unwind(p)))
            .collect()
    });
    done.sort_by_key(|d| d.0);
    done.into_iter().map(|d| d.1).collect()
}

/// What [`prepare`] computes of a bridge without its mass: Φ, the LM71 and design-load
/// effects, every train's static effects (each train's `responses` and `failed` empty).
struct BridgeStatics {
    l_phi: Vec<f64>,
    phi: Vec<f64>,
    lm71_phi: Vec<f64>,
    design_effects: Vec<DesignEffects>,
    trains: Vec<TrainResult>,
}

impl BridgeStatics {
    fn of(bridge: &Bridge, trains: &[Train]) -> anyhow::Result<BridgeStatics> {
        let girder = Girder::new(
            &bridge.spans,
            bridge.ei(),
            bridge.continuous,
            STATIC_ELEMENT,
        );
        let l_phi: Vec<f64> = (0..bridge.spans.len())
            .map(|k| clauses::determinant_length(bridge, k))
            .collect();
        let phi: Vec<f64> = l_phi
            .iter()
            .map(|&l| clauses::phi(bridge.maintenance, l))
            .collect();
        // A2.4.4.3.2(3): LM71 × Φ, α = 1; the governing Φ of the spans.
        let phi_max = phi.iter().copied().fold(1.0, f64::max);
        let lm71_phi = girder.lm71_span_maxima(phi_max);
        plausible_lm71_deflection(bridge, &lm71_phi)?;
        let design_effects = design_effects(&girder, bridge, &phi);
        let sections = Girder::meshed_as_fmu(
            &bridge.spans,
            bridge.ei(),
            bridge.continuous,
            bridge.element_length,
        );
        let trains = trains
            .iter()
            .map(|train| {
                let static_effects = girder.span_effects(&train.axles, STATIC_STEP);
                TrainResult {
                    train: train.clone(),
                    // The same solves as the effects' (`Girder::span_envelope` alone gives the
                    // same numbers).
                    static_span_w: static_effects.iter().map(|e| e.deflection).collect(),
                    static_effects,
                    section_effects: sections.section_effects(&train.axles, STATIC_STEP),
                    responses: Vec::new(),
                    failed: Vec::new(),
                }
            })
            .collect();
        Ok(BridgeStatics {
            l_phi,
            phi,
            lm71_phi,
            design_effects,
            trains,
        })
    }
}

/// The static design load's effects of one span (Φ × α × LM71 or SW/0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DesignEffects {
    pub effects: statics::SpanEffects,
    /// Whether SW/0 governs sagging, hogging, shear, deflection.
    pub sw0_governs: [bool; 4],
}

impl DesignEffects {
    /// The design effect [N·m, N or m; hogging as a magnitude] and whether SW/0 governs it.
    pub fn of(&self, effect: checks::Effect) -> (f64, bool) {
        let e = &self.effects;
        match effect {
            checks::Effect::SaggingMoment => (e.sagging, self.sw0_governs[0]),
            checks::Effect::HoggingMoment => (-e.hogging, self.sw0_governs[1]),
            checks::Effect::Shear => (e.shear, self.sw0_governs[2]),
            checks::Effect::Deflection => (e.deflection, self.sw0_governs[3]),
        }
    }
}

/// Grid of the load models' placements on the influence lines [m].
pub const LOAD_MODEL_GRID: f64 = 0.1;

/// Φ × α × max(LM71, SW/0 on a continuous deck) of each span, effect by effect.
fn design_effects(girder: &Girder, bridge: &Bridge, phi: &[f64]) -> Vec<DesignEffects> {
    let lm71 = girder.load_model_effects(statics::LoadModel::Lm71, LOAD_MODEL_GRID);
    let sw0 = (bridge.continuous && bridge.spans.len() > 1)
        .then(|| girder.load_model_effects(statics::LoadModel::Sw0, LOAD_MODEL_GRID));
    lm71.iter()
        .enumerate()
        .map(|(k, l)| {
            let s = sw0.as_ref().map(|s| s[k]).unwrap_or_default();
            let f = phi[k] * bridge.alpha;
            let pick = |a: f64, b: f64| {
                if b.abs() > a.abs() {
                    (b, true)
                } else {
                    (a, false)
                }
            };
            let (sagging, g0) = pick(l.sagging, s.sagging);
            let (hogging, g1) = pick(l.hogging, s.hogging);
            let (shear, g2) = pick(l.shear, s.shear);
            let (deflection, g3) = pick(l.deflection, s.deflection);
            DesignEffects {
                effects: statics::SpanEffects {
                    deflection: f * deflection,
                    sagging: f * sagging,
                    // A simply supported span does not hog (its −1e-7 is round-off).
                    hogging: if bridge.continuous && bridge.spans.len() > 1 {
                        f * hogging
                    } else {
                        0.0
                    },
                    shear: f * shear,
                },
                sw0_governs: [g0, g1, g2, g3],
            }
        })
        .collect()
}

/// The train's static effect of span k [hogging as a magnitude].
pub fn train_effect(tr: &TrainResult, k: usize, effect: checks::Effect) -> f64 {
    let e = &tr.static_effects[k];
    match effect {
        checks::Effect::SaggingMoment => e.sagging,
        checks::Effect::HoggingMoment => -e.hogging,
        checks::Effect::Shear => e.shear,
        checks::Effect::Deflection => e.deflection,
    }
}

/// Lowest first deck frequency a bridge file may give [Hz]: far below any railway bridge's
/// (Figure 6.10's lower bound is 1.5 Hz at 100 m); below it a field is in the wrong unit.
pub const MIN_F1: f64 = 0.05;
/// Smallest span / LM71 × Φ deflection a bridge file may give: a deck that sags a tenth of
/// its span under the design load is no bridge (Figure A2.3's limits are L/600 and more).
pub const MIN_SPAN_OVER_LM71_DEFLECTION: f64 = 10.0;

fn plausible_frequency(bridge: &Bridge, frequencies: &[f64]) -> anyhow::Result<()> {
    let f1 = frequencies.first().copied().unwrap_or(f64::NAN);
    // NaN (no frequency) is refused too.
    if f1.is_nan() || f1 < MIN_F1 {
        anyhow::bail!(
            "{}: fields `E` = {} Pa, `I` = {} m^4, `mass` = {} kg/m give a first deck frequency \
             of {f1:.4} Hz, below {MIN_F1} Hz, which no bridge has: is a field in the wrong unit \
             (E in Pa, not GPa; mass in kg/m, not t/m)?",
            bridge.source.display(),
            bridge.e,
            bridge.i,
            bridge.mass
        );
    }
    Ok(())
}

fn plausible_lm71_deflection(bridge: &Bridge, lm71_phi: &[f64]) -> anyhow::Result<()> {
    for (k, (&l, &w)) in bridge.spans.iter().zip(lm71_phi).enumerate() {
        if (l / w).is_nan() || l / w < MIN_SPAN_OVER_LM71_DEFLECTION {
            anyhow::bail!(
                "{}: fields `E` = {} Pa, `I` = {} m^4 give span {} ({l} m) a static deflection of \
                 {:.3} m under LM71 × Φ, L/δ = {:.2}, below {MIN_SPAN_OVER_LM71_DEFLECTION}, which \
                 no bridge has: is `E` or `I` in the wrong unit (E in Pa, I in m^4)?",
                bridge.source.display(),
                bridge.e,
                bridge.i,
                k + 1,
                w,
                l / w
            );
        }
    }
    Ok(())
}

/// A bridge's deck frequencies [Hz], the acceleration cut-off [Hz] and the model of its runs.
fn model_of_runs(bridge: &Bridge) -> anyhow::Result<(Vec<f64>, f64, Model)> {
    let frequencies = deck_frequencies(bridge)?;
    let cutoff = clauses::acceleration_cutoff(&frequencies);
    Ok((frequencies, cutoff, Model::for_cutoff(cutoff)))
}

/// The coarse sweep's (bridge, train, speed) for `trains` trains on every bridge.
fn coarse(bridges: &[Bridge], trains: usize, plan: &SpeedPlan) -> Vec<(usize, usize, f64)> {
    let mut wanted = Vec::new();
    for (b, bridge) in bridges.iter().enumerate() {
        for t in 0..trains {
            let speeds = match &plan.only {
                Some(only) => only.clone(),
                None => coarse_speeds(bridge.line_speed, plan.top_speed),
            };
            for v in speeds {
                wanted.push((b, t, v));
            }
        }
    }
    wanted
}

/// The cost the assessment will put on a progress bar (in the bar's units, [`Job::cost`]):
/// the coarse sweep's, and with the refinement a share for the runs it adds. For a command
/// that runs the assessment after other work under the same bar ([`Progress::reserve`]).
pub fn planned_cost(
    runner: &Runner,
    bridges: &[Bridge],
    trains: &[Train],
    plan: &SpeedPlan,
) -> anyhow::Result<u64> {
    let av = Available::of(runner.fmu.description());
    let bridges = &with_variants(bridges);
    // Only what the jobs need: not the static responses, which the assessment computes.
    let models = bridges
        .iter()
        .map(|b| model_of_runs(b).map(|(_, _, model)| model))
        .collect::<anyhow::Result<Vec<_>>>()?;
    let coarse: u64 = coarse(bridges, trains.len(), plan)
        .iter()
        .map(|&(b, t, v)| job(&bridges[b], &trains[t], &models[b], v, av, false).cost)
        .sum();
    let share = if plan.refine { REFINEMENT_SHARE } else { 0.0 };
    Ok((coarse as f64 * (1.0 + share)).round() as u64)
}

/// Every bridge followed by its bounds' variants ([`Bridge::variants`]).
pub fn with_variants(bridges: &[Bridge]) -> Vec<Bridge> {
    bridges.iter().flat_map(Bridge::variants).collect()
}

/// Assesses every bridge, and each of its bounds' variants (§6.4.6.3.2–3: every train and
/// speed runs per variant), with every train: the coarse sweep, then the refinement around
/// each peak, on `runner`, under one progress bar. One [`BridgeAssessment`] per variant, each
/// bridge's nominal first ([`output::merge_variants`] takes each check's worst).
pub fn assess(
    runner: &Runner,
    bridges: &[Bridge],
    trains: &[Train],
    plan: &SpeedPlan,
    progress: &Progress,
) -> anyhow::Result<(Vec<BridgeAssessment>, Vec<JobFailure>)> {
    let av = Available::of(runner.fmu.description());
    plan.validate()?;
    let bridges = &with_variants(bridges);
    let mut assessments = prepare(bridges, trains, plan)?;
    let wanted = coarse(bridges, trains.len(), plan);
    // The coarse sweep keeps the envelopes only; the runs around the peaks record the
    // midspan histories too, for the filter.
    let mut failures = run_batch(runner, progress, &mut assessments, &wanted, av, false)?;
    if !plan.refine {
        return Ok((assessments, failures));
    }
    // The peaks to refine: (bridge, train, check, coarse speed).
    let mut targets: Vec<(usize, usize, Check, f64)> = Vec::new();
    for (b, a) in assessments.iter().enumerate() {
        for (t, tr) in a.trains.iter().enumerate() {
            for check in Check::ALL {
                let n = if check == Check::DeckAcceleration {
                    ACCELERATION_PEAKS
                } else {
                    OTHER_PEAKS
                };
                for v in peaks(&utilisation_curve(a, tr, check), n) {
                    targets.push((b, t, check, v));
                }
            }
        }
    }
    for offset in REFINE_STAGES {
        let mut wanted: Vec<(usize, usize, f64)> = Vec::new();
        for target in &mut targets {
            let (b, t, check, v) = *target;
            let (a, tr) = (&assessments[b], &assessments[b].trains[t]);
            let curve = utilisation_curve(a, tr, check);
            // The best so far within the last stage's reach (2 × this stage's offset).
            let centre = best_near(&curve, v, 2.0 * offset);
            target.3 = centre;
            let (lo, hi) = speed_range(&curve);
            for s in [centre - offset, centre + offset] {
                let known = curve.iter().any(|c| (c.0 - s).abs() < 1e-6)
                    || wanted
                        .iter()
                        .any(|w| w.0 == b && w.1 == t && (w.2 - s).abs() < 1e-6);
                if s >= lo - 1e-9 && s <= hi + 1e-9 && !known {
                    wanted.push((b, t, s));
                }
            }
        }
        failures.extend(run_batch(
            runner,
            progress,
            &mut assessments,
            &wanted,
            av,
            true,
        )?);
    }
    failures.extend(convergence(runner, progress, &mut assessments, av)?);
    Ok((assessments, failures))
}

/// Reruns each bridge's worst deck-acceleration crossing with the Newmark step and the deck
/// elements halved (the communication step kept), and files it beside the run as assessed.
fn convergence(
    runner: &Runner,
    progress: &Progress,
    assessments: &mut [BridgeAssessment],
    av: Available,
) -> anyhow::Result<Vec<JobFailure>> {
    let mut jobs = Vec::new();
    let mut which = Vec::new();
    for (b, a) in assessments.iter().enumerate() {
        // The nominal bridge's: the bounds change the model's parameters, not its resolution.
        if a.bridge.variant != bridge::Variant::Nominal {
            continue;
        }
        let worst = a
            .trains
            .iter()
            .enumerate()
            .flat_map(|(t, tr)| {
                points(a, tr, Check::DeckAcceleration)
                    .into_iter()
                    .map(move |p| (t, p))
            })
            .max_by(|x, y| x.1.utilisation().total_cmp(&y.1.utilisation()));
        let Some((t, point)) = worst else { continue };
        let mut fine_bridge = a.bridge.clone();
        fine_bridge.element_length /= 2.0;
        let fine = Model {
            dt: a.model.dt / 2.0,
            ..a.model
        };
        let mut job = job(
            &fine_bridge,
            &a.trains[t].train,
            &fine,
            point.speed,
            av,
            true,
        );
        job.label.push_str(" (step and elements halved)");
        jobs.push(job);
        which.push((b, t, point.speed));
    }
    progress.plan(&jobs);
    let results = runner.run(&jobs, progress)?;
    let mut failures = Vec::new();
    for ((b, t, speed), result) in which.into_iter().zip(results) {
        let a = &mut assessments[b];
        let n = a.bridge.spans.len();
        let cars = a.trains[t].train.cars;
        let reduced = result.and_then(|out| {
            reduce(&out.result, speed, n, a.cutoff, a.model.step, av, cars).map_err(|message| {
                JobFailure {
                    label: format!("{} convergence run", a.bridge.name),
                    message,
                }
            })
        });
        match reduced {
            Ok(fine) => {
                let coarse = a.trains[t]
                    .responses
                    .iter()
                    .find(|r| (r.speed - speed).abs() < 1e-9)
                    .cloned();
                if let Some(coarse) = coarse {
                    a.convergence = Some((a.trains[t].train.name.clone(), coarse, fine));
                }
            }
            Err(f) => failures.push(f),
        }
    }
    Ok(failures)
}

/// (speed, utilisation) of a check at every speed run, by speed.
fn utilisation_curve(a: &BridgeAssessment, tr: &TrainResult, check: Check) -> Vec<(f64, f64)> {
    points(a, tr, check)
        .iter()
        .map(|p| (p.speed, p.utilisation()))
        .collect()
}

/// The lowest and highest speed of a curve.
fn speed_range(curve: &[(f64, f64)]) -> (f64, f64) {
    (
        curve.first().map_or(0.0, |c| c.0),
        curve.last().map_or(0.0, |c| c.0),
    )
}

/// φ'_dyn of a load effect of span k in the run r (EN 1991-2 §6.4.6.5(3): max |y_dyn / y_stat|
/// − 1 of the effect itself), and the effect it was taken from. The dynamic side is the FMU's
/// envelope of the effect, read at its sections (the deck's nodes and element ends); the static
/// side is the same train's static effect at the same sections
/// ([`TrainResult::section_effects`]), so that the peak between two nodes, which both miss
/// alike, cancels (against the exact moment it would make φ'_dyn 1.9 % low with 5 m elements
/// on 20 m spans). Where the FMU has no moment and shear envelopes, the deflection's φ'_dyn
/// stands for them.
pub fn phi_dyn(
    tr: &TrainResult,
    r: &Response,
    k: usize,
    effect: checks::Effect,
) -> (f64, checks::Effect) {
    use checks::Effect;
    let s = &tr.section_effects[k];
    let from_deflection = (r.span_w[k] / s.deflection - 1.0, Effect::Deflection);
    let (dynamic, stat) = match effect {
        Effect::Deflection => return from_deflection,
        Effect::SaggingMoment => (r.span_m_sag.get(k), s.sagging),
        Effect::HoggingMoment => (r.span_m_hog.get(k), -s.hogging),
        Effect::Shear => (r.span_v.get(k), s.shear),
    };
    match dynamic {
        Some(&d) => (d / stat - 1.0, effect),
        None => from_deflection,
    }
}

/// 1 + φ'_dyn + φ''/2 of a load effect of span k in the run r (EN 1991-2 §6.4.6.5(3)): φ'_dyn
/// from [`phi_dyn`], φ'' of Annex C with its v the maximum permitted speed (the line speed;
/// Annex C's α = v/22 ≤ 1, not the run's speed), n0 the deck's f1 [Hz].
pub fn dynamic_factor(
    a: &BridgeAssessment,
    tr: &TrainResult,
    r: &Response,
    k: usize,
    n0: f64,
    effect: checks::Effect,
) -> f64 {
    let phi_irr = clauses::phi_irregularities(a.l_phi[k], n0, a.bridge.line_speed / 3.6);
    1.0 + phi_dyn(tr, r, k, effect).0 + phi_irr / 2.0
}

/// One check's value and limit at every speed run for a train on a bridge.
pub fn points(a: &BridgeAssessment, tr: &TrainResult, check: Check) -> Vec<Point> {
    let bridge = &a.bridge;
    let n0 = a.frequencies.first().copied().unwrap_or(f64::NAN);
    let per_span = |r: &Response, f: &dyn Fn(usize) -> (f64, f64)| -> Point {
        (0..bridge.spans.len())
            .map(|k| {
                let (value, limit) = f(k);
                Point {
                    speed: r.speed,
                    value,
                    limit,
                    span: k + 1,
                }
            })
            // A span without the effect (NaN) never governs; total_cmp would rank NaN first.
            .filter(|p| p.utilisation().is_finite())
            .max_by(|x, y| x.utilisation().total_cmp(&y.utilisation()))
            .unwrap_or(Point {
                speed: r.speed,
                value: f64::NAN,
                limit: f64::NAN,
                span: 0,
            })
    };
    tr.responses
        .iter()
        .filter_map(|r| match check {
            Check::DeckAcceleration => {
                let limit = clauses::deck_acceleration_limit(bridge.track);
                Some(per_span(r, &|k| (r.span_a[k], limit)))
            }
            Check::DynamicFactor => Some(per_span(r, &|k| {
                (
                    dynamic_factor(a, tr, r, k, n0, checks::Effect::Deflection),
                    a.phi[k],
                )
            })),
            Check::DesignLoadCover(effect) => {
                // Hogging only where the design load hogs (continuous decks).
                let has = (0..bridge.spans.len()).any(|k| a.design_effects[k].of(effect).0 > 0.0);
                has.then(|| {
                    per_span(r, &|k| {
                        let design = a.design_effects[k].of(effect).0;
                        if design > 0.0 {
                            // φ'_dyn of the effect itself.
                            let value = dynamic_factor(a, tr, r, k, n0, effect)
                                * train_effect(tr, k, effect)
                                / design;
                            (value, 1.0)
                        } else {
                            (f64::NAN, 1.0)
                        }
                    })
                })
            }
            Check::DeflectionComfort => Some(per_span(r, &|k| {
                let lim = clauses::deflection_limit(
                    bridge.spans[k],
                    r.speed,
                    bridge.spans.len(),
                    bridge.continuous,
                    bridge.comfort,
                );
                (r.span_w[k] * 1e3, lim.delta * 1e3)
            })),
            Check::DeckEndRotation => {
                // The supports where the track kinks: the abutments, and the piers of a
                // chain of simply supported spans (over a continuous pier there is none).
                let n = bridge.spans.len();
                (r.support_rotation.len() == n + 1).then(|| {
                    (0..=n)
                        .filter(|&j| j == 0 || j == n || !bridge.continuous)
                        .map(|j| Point {
                            speed: r.speed,
                            value: r.support_rotation[j],
                            limit: clauses::deck_end_rotation_limit(bridge.track, j == 0 || j == n),
                            span: j + 1,
                        })
                        .filter(|p| p.utilisation().is_finite())
                        .max_by(|x, y| x.utilisation().total_cmp(&y.utilisation()))
                })?
            }
            Check::CarBodyAcceleration => r.car_a.map(|value| Point {
                speed: r.speed,
                value,
                limit: clauses::car_body_limit(bridge.comfort),
                span: 0,
            }),
            Check::WheelUnloading => r.unloading.map(|value| Point {
                speed: r.speed,
                value,
                limit: clauses::UNLOADING_LIMIT,
                span: 0,
            }),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coarse_speeds_reach_1_2_v_and_the_top() {
        let s = coarse_speeds(220.0, 300.0);
        assert_eq!(s[0], 40.0);
        assert!(s.contains(&264.0) && s.contains(&260.0) && s.contains(&265.0));
        assert_eq!(*s.last().unwrap(), 300.0);
        assert!(s.windows(2).all(|w| w[1] - w[0] <= COARSE_STEP + 1e-9));
        let s = coarse_speeds(160.0, 0.0);
        assert_eq!(*s.last().unwrap(), 192.0);
    }

    #[test]
    fn peaks_are_the_highest_local_maxima() {
        let curve = [
            (40.0, 1.0),
            (45.0, 3.0),
            (50.0, 2.0),
            (55.0, 5.0),
            (60.0, 1.0),
        ];
        assert_eq!(peaks(&curve, 1), vec![55.0]);
        assert_eq!(peaks(&curve, 2), vec![55.0, 45.0]);
        // A rising end is a peak too.
        assert_eq!(peaks(&[(40.0, 1.0), (45.0, 2.0)], 1), vec![45.0]);
        assert_eq!(best_near(&curve, 50.0, 5.0), 55.0);
        assert_eq!(best_near(&curve, 50.0, 2.0), 50.0);
    }

    /// The variants that differ in mass alone share their statics: the shared numbers are, to
    /// the bit, what each variant's own computation gives (the statics do not read the mass),
    /// while each variant keeps its own frequencies, f1 ∝ 1/√m; the stiffness bound gets its
    /// own statics, its LM71 deflection E/E_lower times the nominal's (linear elasticity).
    #[test]
    fn mass_variants_share_the_statics_the_stiffness_bound_has_its_own() {
        let text = "name = \"pair\"\ntitle = \"two 20 m spans\"\nspans = [20, 20]\n\
                    continuous = true\nE = 3.5e10\nI = 1.2\nmass = 15000\n\
                    deck_type = \"prestressed_concrete\"\ntrack = \"ballasted\"\n\
                    line_speed = 160\nmaintenance = \"careful\"\ncomfort = \"very_good\"\n\
                    element_length = 2.0\nmass_lower = 12000\nmass_upper = 18000\n\
                    E_lower = 3.0e10\n";
        let bridge = Bridge::from_text(text, std::path::Path::new("pair.toml")).expect("bridge");
        let variants = bridge.variants();
        assert_eq!(variants.len(), 4);
        let trains = train::resolve(&["hslm_a1".to_string()]).expect("train");
        let plan = SpeedPlan {
            top_speed: 0.0,
            only: Some(vec![100.0]),
            refine: false,
        };
        let prepared = prepare(&variants, &trains, &plan).expect("prepare");
        let nominal = &prepared[0];
        for (v, a) in variants.iter().zip(&prepared).skip(1).take(2) {
            let own = BridgeStatics::of(v, &trains).expect("statics");
            assert_eq!(a.lm71_phi, own.lm71_phi);
            assert_eq!(a.design_effects, own.design_effects);
            assert_eq!(a.trains[0].static_effects, own.trains[0].static_effects);
            assert_eq!(a.trains[0].section_effects, own.trains[0].section_effects);
            let ratio = a.frequencies[0] / nominal.frequencies[0];
            let want = (bridge.mass / v.mass).sqrt();
            assert!((ratio - want).abs() < 1e-9 * want, "{ratio} vs {want}");
        }
        let stiff = &prepared[3];
        assert_eq!(stiff.bridge.variant, bridge::Variant::ELower);
        for (w, w0) in stiff.lm71_phi.iter().zip(&nominal.lm71_phi) {
            let want = w0 * 3.5e10 / 3.0e10;
            assert!((w - want).abs() < 1e-12 * want, "{w} vs {want}");
        }
    }
}
