//! The FMI layer's errors, and the one place that decides what each means for the caller:
//! the `fmi2Status` returned and whether the instance enters the *error* state.

use thiserror::Error;

use super::state_machine::Mode;
use super::types::fmi2Status;
use crate::model::{BuildError, StateError, StepError};

#[derive(Debug, Error)]
pub enum FmiError {
    /// Wrong call order: nothing happened, the instance stays where it was.
    #[error("illegal call in state {mode}{hint}")]
    IllegalCall { mode: Mode, hint: &'static str },
    /// A bad argument (NULL pointer, unknown value reference, wrong type, value out of range):
    /// nothing happened.
    #[error("{0}")]
    Argument(String),
    /// A capability the model description does not declare.
    #[error("not supported by this FMU: {0}")]
    Unsupported(&'static str),
    /// A status the host asked about has no value here.
    #[error("{0}")]
    Discard(String),
    #[error("cannot build the model: {0}")]
    Build(#[from] BuildError),
    #[error("{0}")]
    Step(#[from] StepError),
    #[error("cannot restore the FMU state: {0}")]
    State(#[from] StateError),
    /// A panic caught at the FFI boundary: a bug in the FMU.
    #[error("internal error (please report): {0}")]
    Panic(String),
}

impl FmiError {
    pub fn status(&self) -> fmi2Status {
        match self {
            FmiError::Discard(_) => fmi2Status::fmi2Discard,
            _ => fmi2Status::fmi2Error,
        }
    }

    /// Whether the instance's model can no longer be trusted: only fmi2Reset or
    /// fmi2FreeInstance (and reading values for diagnosis) remain legal.
    pub fn enters_error_state(&self) -> bool {
        matches!(
            self,
            FmiError::Build(_) | FmiError::Step(_) | FmiError::State(_) | FmiError::Panic(_)
        )
    }
}

pub fn argument(message: impl Into<String>) -> FmiError {
    FmiError::Argument(message.into())
}
