//! The master loop of one Co-Simulation run, with fmpy's semantics (`fmpy.simulation
//! .simulateCS` of fmpy 0.3): start values set where the standard allows (first in
//! Instantiated, the rest in InitializationMode), inputs interpolated from a table before
//! every step, outputs recorded at the start and after every step on the grid
//! t_n = start + n·h (computed from n, so no drift accumulates).

use std::io::IsTerminal;
use std::path::Path;
use std::sync::Arc;
use std::time::{Duration, Instant};

use thiserror::Error;

use crate::instance::{
    Fmu, FmuError, Instance, InstanceError, InstanceOptions, StepComplete, StepOutcome,
};
use crate::model_description::{
    Causality, Initial, ModelDescription, ScalarVariable, ValueType, Variability, parse_xml_boolean,
};
use crate::results::{Column, ColumnData, CsvError, CsvTable, SimulationResult, Value};

/// Why a simulation could not run. Each message names the variable, value or call.
#[derive(Debug, Error)]
pub enum SimulationError {
    #[error("unknown variable {0:?}")]
    UnknownVariable(String),
    #[error("bad value {value:?} for {name} ({kind}): {reason}")]
    BadValue {
        name: String,
        kind: ValueType,
        value: String,
        reason: String,
    },
    #[error(
        "{name} cannot be given a start value (causality {causality}, variability {variability}, initial {initial})"
    )]
    NotSettable {
        name: String,
        causality: Causality,
        variability: Variability,
        initial: String,
    },
    #[error("{name} is a String; results record Real, Integer, Boolean and Enumeration only")]
    StringOutput { name: String },
    #[error("input column {name:?} is not an input or tunable variable")]
    NotAnInput { name: String },
    #[error("input table: {0}")]
    InputTable(String),
    #[error("bad experiment: {0}")]
    Experiment(String),
    #[error(transparent)]
    Csv(#[from] CsvError),
    #[error("at t = {time}: {source}")]
    Fmi { time: f64, source: InstanceError },
    #[error("at t = {time}: fmi2DoStep discarded the step of {step} and did not terminate")]
    Discarded { time: f64, step: f64 },
}

pub type Result<T> = std::result::Result<T, SimulationError>;

/// What to keep of the run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Recording {
    /// Every communication point (the results CSV).
    #[default]
    All,
    /// Only the last point (for sweeps: final values and envelopes).
    Final,
}

/// Settings of one run; `None` means the FMU's DefaultExperiment (or fmpy's fallback).
#[derive(Debug, Clone, Default)]
pub struct SimulationOptions {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    /// The communication step h.
    pub step: Option<f64>,
    /// Relative tolerance passed to fmi2SetupExperiment.
    pub tolerance: Option<f64>,
    /// (variable name, value as text in the variable's own unit); later entries win.
    pub start_values: Vec<(String, String)>,
    /// Variables to record; `None`: every output.
    pub outputs: Option<Vec<String>>,
    /// Input signals: first column time, then one column per variable.
    pub input: Option<CsvTable>,
    pub recording: Recording,
    /// Show a progress bar on stderr if the run lasts more than a second and stdout is a terminal.
    pub progress: bool,
    pub instance: InstanceOptions,
}

/// Start, stop and step as they will be used.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Experiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub step: f64,
    pub tolerance: Option<f64>,
}

/// Resolves the experiment: the options, else DefaultExperiment, else fmpy's defaults
/// (start 0, stop start + 1, a step dividing the span into 500–1000 parts).
pub fn experiment(md: &ModelDescription, options: &SimulationOptions) -> Result<Experiment> {
    let default = md.default_experiment.clone().unwrap_or_default();
    let start_time = options.start_time.or(default.start_time).unwrap_or(0.0);
    let stop_time = options
        .stop_time
        .or(default.stop_time)
        .unwrap_or(start_time + 1.0);
    if !start_time.is_finite() || !stop_time.is_finite() {
        return Err(SimulationError::Experiment(format!(
            "start time {start_time} and stop time {stop_time} must be finite"
        )));
    }
    if stop_time < start_time {
        return Err(SimulationError::Experiment(format!(
            "stop time {stop_time} is before start time {start_time}"
        )));
    }
    let step = match options.step.or(default.step_size) {
        Some(step) => step,
        None if stop_time > start_time => auto_interval(stop_time - start_time),
        None => 1.0,
    };
    if !(step.is_finite() && step > 0.0) {
        return Err(SimulationError::Experiment(format!(
            "step {step} must be a positive number"
        )));
    }
    Ok(Experiment {
        start_time,
        stop_time,
        step,
        tolerance: options.tolerance.or(default.tolerance),
    })
}

/// fmpy's `auto_interval`: a round step that divides `span` into 500–1000 parts.
fn auto_interval(span: f64) -> f64 {
    let mut h = 10f64.powf(span.log10().round() - 3.0);
    let n = span / h;
    if n >= 2500.0 {
        h *= 5.0;
    } else if n >= 2000.0 {
        h *= 4.0;
    } else if n >= 1000.0 {
        h *= 2.0;
    } else if n <= 200.0 {
        h /= 5.0;
    } else if n <= 250.0 {
        h /= 4.0;
    } else if n <= 500.0 {
        h /= 2.0;
    }
    h
}

/// Python's `math.isclose` with its defaults (rel_tol 1e-9, abs_tol 0), as fmpy compares times.
fn isclose(a: f64, b: f64) -> bool {
    a == b || (a - b).abs() <= 1e-9 * a.abs().max(b.abs())
}

/// A value for `variable` read from text in its own unit: a number for Real and Integer,
/// true/false/1/0 for Boolean, the text for String, an item name or number for Enumeration.
pub fn parse_value(md: &ModelDescription, variable: &ScalarVariable, text: &str) -> Result<Value> {
    let kind = variable.value_type();
    let bad = |reason: String| SimulationError::BadValue {
        name: variable.name.clone(),
        kind,
        value: text.to_string(),
        reason,
    };
    let trimmed = text.trim();
    match kind {
        ValueType::Real => trimmed
            .parse::<f64>()
            .map(Value::Real)
            .map_err(|_| bad("not a number".into())),
        ValueType::Integer => parse_integer(trimmed)
            .map(Value::Integer)
            .ok_or_else(|| bad("not a 32-bit integer".into())),
        ValueType::Boolean => match trimmed.to_ascii_lowercase().as_str() {
            "true" | "1" => Ok(Value::Boolean(true)),
            "false" | "0" => Ok(Value::Boolean(false)),
            _ => parse_xml_boolean(trimmed)
                .map(Value::Boolean)
                .ok_or_else(|| bad("expected true or false".into())),
        },
        ValueType::String => Ok(Value::String(text.to_string())),
        ValueType::Enumeration => {
            let items = md.enumeration_items(variable).unwrap_or(&[]);
            if let Some(item) = items.iter().find(|i| i.name == trimmed) {
                return Ok(Value::Integer(item.value));
            }
            let value = parse_integer(trimmed).ok_or_else(|| {
                let names: Vec<&str> = items.iter().map(|i| i.name.as_str()).collect();
                bad(format!("expected one of {}", names.join(", ")))
            })?;
            if !items.is_empty() && !items.iter().any(|i| i.value == value) {
                let values: Vec<String> = items
                    .iter()
                    .map(|i| format!("{}={}", i.value, i.name))
                    .collect();
                return Err(bad(format!("expected one of {}", values.join(", "))));
            }
            Ok(Value::Integer(value))
        }
    }
}

/// An i32 from "3", "-3" or an integral real such as "3.0" (a sweep range of reals).
fn parse_integer(text: &str) -> Option<i32> {
    if let Ok(value) = text.parse::<i32>() {
        return Some(value);
    }
    let real: f64 = text.parse().ok()?;
    let in_range =
        real.fract() == 0.0 && real >= f64::from(i32::MIN) && real <= f64::from(i32::MAX);
    in_range.then_some(real as i32)
}

/// fmpy's `settable_in_instantiated`: inputs, and non-constants with initial exact or approx.
fn settable_in_instantiated(v: &ScalarVariable) -> bool {
    v.causality == Causality::Input
        || (v.variability != Variability::Constant
            && matches!(v.initial, Some(Initial::Exact | Initial::Approx)))
}

/// fmpy's `settable_in_initialization_mode`.
fn settable_in_initialization_mode(v: &ScalarVariable) -> bool {
    v.causality == Causality::Input
        || (v.causality != Causality::Parameter && v.variability == Variability::Tunable)
        || (v.variability != Variability::Constant && v.initial == Some(Initial::Exact))
}

/// A start value resolved to its variable.
#[derive(Debug, Clone)]
struct StartValue {
    value_reference: u32,
    value: Value,
    in_instantiated: bool,
}

fn resolve_start_values(
    md: &ModelDescription,
    start_values: &[(String, String)],
) -> Result<Vec<StartValue>> {
    // Later entries win, as in fmpy's dict of start values.
    let mut chosen: Vec<(&str, &str)> = Vec::new();
    for (name, text) in start_values {
        chosen.retain(|(n, _)| n != name);
        chosen.push((name, text));
    }
    chosen
        .into_iter()
        .map(|(name, text)| {
            let variable = md
                .variable(name)
                .ok_or_else(|| SimulationError::UnknownVariable(name.to_string()))?;
            let value = parse_value(md, variable, text)?;
            let in_instantiated = settable_in_instantiated(variable);
            if !in_instantiated && !settable_in_initialization_mode(variable) {
                return Err(SimulationError::NotSettable {
                    name: name.to_string(),
                    causality: variable.causality,
                    variability: variable.variability,
                    initial: variable
                        .initial
                        .map_or("none".to_string(), |i| i.to_string()),
                });
            }
            Ok(StartValue {
                value_reference: variable.value_reference,
                value,
                in_instantiated,
            })
        })
        .collect()
}

fn apply_value<S: crate::instance::CanSet>(
    instance: &mut Instance<S>,
    vr: u32,
    value: &Value,
) -> std::result::Result<(), InstanceError> {
    match value {
        Value::Real(v) => instance.set_real(&[vr], &[*v]),
        Value::Integer(v) => instance.set_integer(&[vr], &[*v]),
        Value::Boolean(v) => instance.set_boolean(&[vr], &[*v]),
        Value::String(v) => instance.set_string(&[vr], &[v.as_str()]),
    }
}

// ---------------------------------------------------------------------------------------------
// Recording

/// The recorded variables grouped by type, in fmpy's column order: Reals, then Integers and
/// Enumerations, then Booleans, each in the model description's order.
struct Recorder {
    real: Vec<u32>,
    integer: Vec<u32>,
    boolean: Vec<u32>,
    result: SimulationResult,
    recording: Recording,
    scratch_real: Vec<f64>,
    scratch_integer: Vec<i32>,
    scratch_boolean: Vec<bool>,
}

impl Recorder {
    fn new(
        md: &ModelDescription,
        outputs: Option<&[String]>,
        recording: Recording,
    ) -> Result<Self> {
        let wanted: Vec<&ScalarVariable> = match outputs {
            None => md
                .outputs()
                .filter(|v| v.value_type() != ValueType::String)
                .collect(),
            Some(names) => names
                .iter()
                .map(|name| {
                    let variable = md
                        .variable(name)
                        .ok_or_else(|| SimulationError::UnknownVariable(name.clone()))?;
                    if variable.value_type() == ValueType::String {
                        return Err(SimulationError::StringOutput { name: name.clone() });
                    }
                    Ok(variable)
                })
                .collect::<Result<_>>()?,
        };
        let mut groups: [Vec<&ScalarVariable>; 3] = Default::default();
        for variable in &md.model_variables {
            // fmpy reserves "time" for the simulation time.
            if variable.name == "time" || !wanted.iter().any(|w| std::ptr::eq(*w, variable)) {
                continue;
            }
            let group = match variable.value_type() {
                ValueType::Real => 0,
                ValueType::Integer | ValueType::Enumeration => 1,
                ValueType::Boolean => 2,
                ValueType::String => continue,
            };
            groups[group].push(variable);
        }
        let mut columns = Vec::new();
        for (group, variables) in groups.iter().enumerate() {
            for variable in variables {
                let data = match group {
                    0 => ColumnData::Real(Vec::new()),
                    1 => ColumnData::Integer(Vec::new()),
                    _ => ColumnData::Boolean(Vec::new()),
                };
                columns.push(Column {
                    name: variable.name.clone(),
                    data,
                });
            }
        }
        let vrs = |g: usize| {
            groups[g]
                .iter()
                .map(|v| v.value_reference)
                .collect::<Vec<_>>()
        };
        let (real, integer, boolean) = (vrs(0), vrs(1), vrs(2));
        Ok(Recorder {
            scratch_real: vec![0.0; real.len()],
            scratch_integer: vec![0; integer.len()],
            scratch_boolean: vec![false; boolean.len()],
            real,
            integer,
            boolean,
            result: SimulationResult {
                time: Vec::new(),
                columns,
            },
            recording,
        })
    }

    fn sample(
        &mut self,
        instance: &mut Instance<StepComplete>,
        time: f64,
    ) -> std::result::Result<(), InstanceError> {
        instance.get_real(&self.real, &mut self.scratch_real)?;
        instance.get_integer(&self.integer, &mut self.scratch_integer)?;
        instance.get_boolean(&self.boolean, &mut self.scratch_boolean)?;
        if self.recording == Recording::Final {
            self.result.time.clear();
            self.result.columns.iter_mut().for_each(|c| c.data.clear());
        }
        self.result.time.push(time);
        let (mut r, mut i, mut b) = (0, 0, 0);
        for column in &mut self.result.columns {
            match &mut column.data {
                ColumnData::Real(values) => {
                    values.push(self.scratch_real[r]);
                    r += 1;
                }
                ColumnData::Integer(values) => {
                    values.push(self.scratch_integer[i]);
                    i += 1;
                }
                ColumnData::Boolean(values) => {
                    values.push(self.scratch_boolean[b]);
                    b += 1;
                }
            }
        }
        Ok(())
    }
}

/// The names of the columns a run with `outputs` records, in the result's order.
pub fn recorded_names(md: &ModelDescription, outputs: Option<&[String]>) -> Result<Vec<String>> {
    let recorder = Recorder::new(md, outputs, Recording::Final)?;
    Ok(recorder
        .result
        .columns
        .into_iter()
        .map(|c| c.name)
        .collect())
}

// ---------------------------------------------------------------------------------------------
// Inputs, as fmpy's `Input` class

/// Input signals bound to variables.
struct Input {
    time: Vec<f64>,
    /// Continuous Reals (linearly interpolated).
    continuous: Vec<(u32, Vec<f64>)>,
    /// Discrete Reals, Integers, Enumerations and Booleans (held; values as fmpy casts them).
    discrete: Vec<(u32, ValueType, Vec<f64>)>,
    /// Sorted times of input events (steps in the table), ending with +inf.
    events: Vec<f64>,
}

impl Input {
    fn new(md: &ModelDescription, table: &CsvTable) -> Result<Self> {
        let Some(time) = table.columns.first().cloned() else {
            return Err(SimulationError::InputTable("no time column".into()));
        };
        if let Some(i) = time
            .windows(2)
            .position(|w| w[1].partial_cmp(&w[0]).is_none_or(|o| o.is_lt()))
        {
            return Err(SimulationError::InputTable(format!(
                "time must not decrease (row {}: {} after {})",
                i + 2,
                time[i + 1],
                time[i]
            )));
        }
        for name in &table.names[1..] {
            let variable = md
                .variable(name)
                .ok_or_else(|| SimulationError::UnknownVariable(name.clone()))?;
            if variable.causality != Causality::Input
                && variable.variability != Variability::Tunable
            {
                return Err(SimulationError::NotAnInput { name: name.clone() });
            }
        }
        let mut input = Input {
            events: vec![f64::INFINITY],
            time,
            continuous: Vec::new(),
            discrete: Vec::new(),
        };
        // Duplicate times are steps of continuous signals.
        for w in input.time.windows(2) {
            if w[0] == w[1] {
                input.events.push(w[0]);
            }
        }
        for variable in &md.model_variables {
            if variable.causality != Causality::Input
                && variable.variability != Variability::Tunable
            {
                continue;
            }
            let Some(values) = table.column(&variable.name) else {
                if variable.causality == Causality::Input {
                    eprintln!("warning: no input signal for {}", variable.name);
                }
                continue;
            };
            let kind = variable.value_type();
            let discrete_variability = matches!(
                variable.variability,
                Variability::Discrete | Variability::Tunable
            );
            if kind == ValueType::String {
                return Err(SimulationError::InputTable(format!(
                    "{} is a String; input tables hold numbers",
                    variable.name
                )));
            }
            if discrete_variability && input.time.len() >= 2 {
                for (i, w) in values.windows(2).enumerate() {
                    if w[0] != w[1] {
                        input.events.push(input.time[i + 1]);
                    }
                }
            }
            if kind == ValueType::Real && !discrete_variability {
                input
                    .continuous
                    .push((variable.value_reference, values.to_vec()));
            } else {
                input
                    .discrete
                    .push((variable.value_reference, kind, values.to_vec()));
            }
        }
        input.events.sort_by(f64::total_cmp);
        input.events.dedup();
        Ok(input)
    }

    /// The first input event after `time` (fmpy's `nextEvent`).
    fn next_event(&self, time: f64) -> f64 {
        self.events
            .iter()
            .copied()
            .find(|t| *t > time && !isclose(*t, time))
            .unwrap_or(f64::INFINITY)
    }

    /// The value of one continuous signal at `time` (fmpy's `Input.interpolate`, not discrete).
    fn continuous_value(&self, values: &[f64], time: f64, after_event: bool) -> f64 {
        let t = &self.time;
        if t.len() < 2 {
            return values.first().copied().unwrap_or(0.0);
        }
        let mut i0 = t.partition_point(|x| *x < time);
        if i0 == 0 {
            return values[0];
        }
        if i0 == t.len() {
            return values[t.len() - 1];
        }
        if isclose(time, t[i0]) && i0 < t.len() - 1 && isclose(t[i0], t[i0 + 1]) {
            if after_event {
                while i0 < t.len() - 1 && isclose(t[i0], t[i0 + 1]) {
                    i0 += 1;
                }
            }
            return values[i0];
        }
        let (t0, t1) = (t[i0 - 1], t[i0]);
        let w0 = (t1 - time) / (t1 - t0);
        let w1 = 1.0 - w0;
        w0 * values[i0 - 1] + w1 * values[i0]
    }

    /// The value of one discrete signal at `time` (fmpy's `Input.interpolate`, discrete).
    fn discrete_value(&self, values: &[f64], time: f64, after_event: bool) -> f64 {
        let t = &self.time;
        if t.len() < 2 {
            return values.first().copied().unwrap_or(0.0);
        }
        let i0 = t.partition_point(|x| *x < time);
        if i0 == 0 {
            return values[0];
        }
        if i0 == t.len() {
            return values[t.len() - 1];
        }
        let mut i = i0 - 1;
        if after_event {
            while i + 1 < t.len() && (t[i + 1] < time || isclose(time, t[i + 1])) {
                i += 1;
            }
        }
        values[i]
    }

    fn apply<S: crate::instance::CanSet>(
        &self,
        instance: &mut Instance<S>,
        time: f64,
        after_event: bool,
    ) -> std::result::Result<(), InstanceError> {
        for (vr, values) in &self.continuous {
            let value = self.continuous_value(values, time, after_event);
            instance.set_real(&[*vr], &[value])?;
        }
        for (vr, kind, values) in &self.discrete {
            let value = self.discrete_value(values, time, after_event);
            // fmpy casts the table to the setter's C type: a truncation for integers.
            match kind {
                ValueType::Real => instance.set_real(&[*vr], &[value])?,
                ValueType::Boolean => instance.set_boolean(&[*vr], &[value.trunc() != 0.0])?,
                _ => instance.set_integer(&[*vr], &[value.trunc() as i32])?,
            }
        }
        Ok(())
    }
}

// ---------------------------------------------------------------------------------------------
// Progress

/// A progress bar that appears only after a second, and only when stdout is a terminal.
pub(crate) struct Progress {
    bar: Option<indicatif::ProgressBar>,
    started: Instant,
    enabled: bool,
    total: u64,
    unit: &'static str,
}

impl Progress {
    /// A bar to `total` `unit`s (e.g. "steps"), enabled or not.
    pub(crate) fn new(enabled: bool, total: u64, unit: &'static str) -> Self {
        Progress {
            unit,
            bar: None,
            started: Instant::now(),
            enabled: enabled && std::io::stdout().is_terminal() && std::io::stderr().is_terminal(),
            total,
        }
    }

    pub(crate) fn set(&mut self, position: u64) {
        if let Some(bar) = &self.bar {
            bar.set_position(position);
        } else if self.enabled && self.started.elapsed() > Duration::from_secs(1) {
            let bar = indicatif::ProgressBar::new(self.total).with_elapsed(self.started.elapsed());
            let template = format!(
                "{{elapsed_precise}} [{{bar:40}}] {{pos}}/{{len}} {}, eta {{eta}}",
                self.unit
            );
            if let Ok(style) = indicatif::ProgressStyle::with_template(&template) {
                bar.set_style(style.progress_chars("=> "));
            }
            bar.set_position(position);
            self.bar = Some(bar);
        }
    }

    pub(crate) fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The run

/// Simulates `fmu` once with `options` and returns the recorded table.
pub fn simulate(fmu: &Arc<Fmu>, options: &SimulationOptions) -> Result<SimulationResult> {
    let md = fmu.description();
    let experiment = experiment(md, options)?;
    let start_values = resolve_start_values(md, &options.start_values)?;
    let mut recorder = Recorder::new(md, options.outputs.as_deref(), options.recording)?;
    let input = options
        .input
        .as_ref()
        .map(|table| Input::new(md, table))
        .transpose()?;
    let start = experiment.start_time;
    let at_start = |source| SimulationError::Fmi {
        time: start,
        source,
    };

    let mut instance = Instance::new(fmu, &options.instance).map_err(at_start)?;
    instance
        .setup_experiment(experiment.tolerance, start, Some(experiment.stop_time))
        .map_err(at_start)?;
    for sv in start_values.iter().filter(|s| s.in_instantiated) {
        apply_value(&mut instance, sv.value_reference, &sv.value).map_err(at_start)?;
    }
    let mut instance = instance.enter_initialization_mode().map_err(at_start)?;
    for sv in start_values.iter().filter(|s| !s.in_instantiated) {
        apply_value(&mut instance, sv.value_reference, &sv.value).map_err(at_start)?;
    }
    if let Some(input) = &input {
        input.apply(&mut instance, start, false).map_err(at_start)?;
    }
    let mut instance = instance.exit_initialization_mode().map_err(at_start)?;
    recorder.sample(&mut instance, start).map_err(at_start)?;

    let variable_step = md.co_simulation.can_handle_variable_communication_step_size;
    let h = experiment.step;
    let stop = experiment.stop_time;
    let total_steps = ((stop - start) / h).round().max(0.0) as u64;
    let mut progress = Progress::new(options.progress, total_steps, "steps");
    let mut time = start;
    let mut n_steps: u64 = 0;
    loop {
        if time > stop || isclose(time, stop) {
            break;
        }
        let next_regular = start + (n_steps + 1) as f64 * h;
        let mut next = next_regular;
        let next_event = input
            .as_ref()
            .map_or(f64::INFINITY, |input| input.next_event(time));
        if variable_step && next > next_event && !isclose(next, next_event) {
            next = next_event;
        }
        if next > stop && !isclose(next, stop) {
            if variable_step {
                next = stop;
            } else {
                break;
            }
        }
        let step = next - time;
        if step <= 0.0 {
            // h below the resolution of t: the loop would not advance.
            return Err(SimulationError::Experiment(format!(
                "step {h} is too small to advance time from {time}"
            )));
        }
        let fmi_error = |source| SimulationError::Fmi { time, source };
        if let Some(input) = &input {
            input.apply(&mut instance, time, true).map_err(fmi_error)?;
        }
        match instance.do_step(time, step).map_err(fmi_error)? {
            StepOutcome::Complete => time = next,
            StepOutcome::Terminated {
                last_successful_time,
            } => {
                recorder
                    .sample(&mut instance, last_successful_time)
                    .map_err(fmi_error)?;
                break;
            }
            StepOutcome::Discarded => return Err(SimulationError::Discarded { time, step }),
        }
        recorder
            .sample(&mut instance, time)
            .map_err(|source| SimulationError::Fmi { time, source })?;
        if isclose(time, next_regular) {
            n_steps += 1;
            progress.set(n_steps);
        }
    }
    progress.finish();
    instance
        .terminate()
        .map_err(|source| SimulationError::Fmi { time, source })?;
    Ok(recorder.result)
}

/// Either of the failures of opening an FMU and simulating it.
#[derive(Debug, Error)]
pub enum RunError {
    #[error(transparent)]
    Fmu(#[from] FmuError),
    #[error(transparent)]
    Simulation(#[from] SimulationError),
}

/// Opens the FMU at `path` and simulates it once.
pub fn simulate_file(
    path: &Path,
    options: &SimulationOptions,
) -> std::result::Result<SimulationResult, RunError> {
    let fmu = Fmu::open(path)?;
    Ok(simulate(&fmu, options)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn auto_interval_matches_fmpy() {
        // Values of fmpy.util.auto_interval for the same spans.
        assert_eq!(auto_interval(1.0), 0.002);
        assert_eq!(auto_interval(10.0), 0.02);
        assert_eq!(auto_interval(3.0), 0.005);
    }

    #[test]
    fn isclose_is_pythons() {
        assert!(isclose(1.0, 1.0 + 1e-10));
        assert!(!isclose(1.0, 1.0 + 1e-8));
        assert!(!isclose(0.0, 1e-300));
    }

    fn input_of(time: &[f64], values: &[f64]) -> Input {
        Input {
            time: time.to_vec(),
            continuous: vec![(0, values.to_vec())],
            discrete: Vec::new(),
            events: vec![f64::INFINITY],
        }
    }

    #[test]
    fn continuous_inputs_interpolate_as_fmpy() {
        // The cases of fmpy's own test of Input.interpolate (t = 0..3, y = -1, 0, 1, 2).
        let input = input_of(&[0.0, 1.0, 2.0, 3.0], &[-1.0, 0.0, 1.0, 2.0]);
        let y = &input.continuous[0].1;
        assert_eq!(input.continuous_value(y, -1.0, false), -1.0); // hold left
        assert_eq!(input.continuous_value(y, 1.0, false), 0.0); // hit a sample
        assert_eq!(input.continuous_value(y, 1.5, false), 0.5); // interpolate
        assert_eq!(input.continuous_value(y, 4.0, false), 2.0); // hold right
    }

    #[test]
    fn steps_take_the_left_value_before_and_the_right_after() {
        let input = input_of(&[0.0, 1.0, 1.0, 2.0], &[0.0, 0.0, 3.0, 3.0]);
        let y = &input.continuous[0].1;
        assert_eq!(input.continuous_value(y, 1.0, false), 0.0);
        assert_eq!(input.continuous_value(y, 1.0, true), 3.0);
        assert_eq!(input.discrete_value(y, 1.0, false), 0.0);
        assert_eq!(input.discrete_value(y, 1.0, true), 3.0);
        assert_eq!(input.discrete_value(y, 0.5, true), 0.0);
    }

    #[test]
    fn integers_accept_integral_reals_only() {
        assert_eq!(parse_integer("3"), Some(3));
        assert_eq!(parse_integer("3.0"), Some(3));
        assert_eq!(parse_integer("3.5"), None);
        assert_eq!(parse_integer("1e10"), None);
    }
}
