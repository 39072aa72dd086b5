//! The physics of the train–track–bridge model (seed: `shared/seed/wouri-paper.md`), with no
//! FMI in it. The entry point is [`System`]: build it from [`Parameters`], advance it to any
//! time, read [`Outputs`], save and restore its [`State`].

pub mod irregularity;
pub mod parameters;
mod system;

pub use parameters::{
    DEFAULT_DT, GRAVITY, ParameterError, Parameters, Roughness, TrackModel, VehicleModel,
    format_spans, parse_spans,
};
pub use system::{BuildError, Outputs, State, StateError, StepError, System, MAX_SPANS};
