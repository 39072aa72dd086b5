//! railbridge-fmu: the train–track–bridge model of the Wouri paper.
//!
//! - [`model`]: the physics, with no FMI in it.
//! - `fmi2`: the FMI 2.0 Co-Simulation export layer (C types, variable table, state machine,
//!   the `extern "C"` functions); it never sees a matrix.

pub mod fmi2;
pub mod model;
