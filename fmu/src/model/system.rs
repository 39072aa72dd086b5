//! TEMPORARY STUB of the public API while the physics lands: it advances time and moves the
//! train, nothing else. Replaced by the real coupled model.

use super::parameters::{ParameterError, Parameters};
use thiserror::Error;

/// Spans reported in the `deck_w[k]`/`deck_a[k]` outputs.
pub const MAX_SPANS: usize = 8;

#[derive(Debug, Error)]
pub enum BuildError {
    #[error(transparent)]
    Parameter(#[from] ParameterError),
    #[error("numerical failure while building the model: {0}")]
    Numerical(String),
}

#[derive(Debug, Error)]
pub enum StepError {
    #[error("cannot advance to t = {target} s: the model is already at t = {now} s")]
    Backwards { now: f64, target: f64 },
    #[error("requested time {0} is not finite")]
    NotFinite(f64),
    #[error("numerical failure at t = {t} s: {why}")]
    Numerical { t: f64, why: String },
}

#[derive(Debug, Error)]
pub enum StateError {
    #[error("serialized state is malformed: {0}")]
    Malformed(String),
    #[error("state belongs to a model with {expected} unknowns, this one has {found}")]
    WrongSize { expected: usize, found: usize },
}

/// What the model reports at the current time; signs: downward / compression positive.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Outputs {
    /// Deck deflection at the middle of span k [m] (0 where there is no span k).
    pub deck_w: [f64; MAX_SPANS],
    /// Deck acceleration at the middle of span k [m/s²].
    pub deck_a: [f64; MAX_SPANS],
    /// Rail (direct track: deck) deflection under the first axle [m].
    pub rail_w_front: f64,
    /// Rail (direct track: deck) acceleration under the first axle [m/s²].
    pub rail_a_front: f64,
    /// Car-body vertical acceleration of the first vehicle [m/s²].
    pub car_a: f64,
    /// Contact forces of the first vehicle's axles [N].
    pub contact_force: [f64; 4],
    /// Position of the first (leading) axle [m], x = 0 at the left abutment.
    pub front_x: f64,
    /// Current train speed [m/s].
    pub speed: f64,
    pub deck_w_max: f64,
    pub deck_a_max: f64,
    pub rail_w_max: f64,
    pub car_a_max: f64,
}

/// Everything that evolves in time; with the parameters it determines the run bit for bit.
#[derive(Clone, Debug, PartialEq)]
pub struct State {
    pub(crate) time: f64,
    pub(crate) front_x: f64,
    pub(crate) speed: f64,
    pub(crate) acceleration: f64,
}

impl State {
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut out = Vec::new();
        for v in [self.time, self.front_x, self.speed, self.acceleration] {
            out.extend_from_slice(&v.to_le_bytes());
        }
        out
    }

    pub fn from_bytes(bytes: &[u8]) -> Result<State, StateError> {
        if bytes.len() != 32 {
            return Err(StateError::Malformed(format!("{} bytes", bytes.len())));
        }
        let f = |i: usize| {
            let mut b = [0u8; 8];
            b.copy_from_slice(&bytes[8 * i..8 * i + 8]);
            f64::from_le_bytes(b)
        };
        Ok(State {
            time: f(0),
            front_x: f(1),
            speed: f(2),
            acceleration: f(3),
        })
    }
}

pub struct System {
    params: Parameters,
    state: State,
}

impl System {
    pub fn new(params: Parameters) -> Result<System, BuildError> {
        params.validate()?;
        let state = State {
            time: 0.0,
            front_x: -params.approach_length,
            speed: params.speed_si(),
            acceleration: 0.0,
        };
        Ok(System { params, state })
    }

    pub fn parameters(&self) -> &Parameters {
        &self.params
    }

    pub fn time(&self) -> f64 {
        self.state.time
    }

    /// Sets the train's longitudinal acceleration [m/s²] from now on (braking < 0).
    pub fn set_acceleration(&mut self, a: f64) {
        self.state.acceleration = a;
    }

    /// Integrates exactly to `t`.
    pub fn advance_to(&mut self, t: f64) -> Result<(), StepError> {
        if !t.is_finite() {
            return Err(StepError::NotFinite(t));
        }
        if t < self.state.time {
            return Err(StepError::Backwards { now: self.state.time, target: t });
        }
        let h = t - self.state.time;
        self.state.front_x += self.state.speed * h;
        self.state.time = t;
        Ok(())
    }

    pub fn outputs(&self) -> Outputs {
        Outputs {
            front_x: self.state.front_x,
            speed: self.state.speed,
            ..Outputs::default()
        }
    }

    pub fn state(&self) -> State {
        self.state.clone()
    }

    pub fn restore(&mut self, state: &State) -> Result<(), StateError> {
        self.state = state.clone();
        Ok(())
    }

    /// The deck's first natural frequencies [Hz], lowest first.
    pub fn deck_frequencies(&self) -> &[f64] {
        &[]
    }
}
