//! The coupled train–track–bridge system (seed eq. 13): scenario set-up (geometry, train,
//! track), the static equilibrium at t = 0, Newmark stepping with moving contacts, the
//! outputs, and the state that can be saved and restored bit for bit.
//!
//! Unknowns: deck DOFs, then rail and sleeper DOFs (ballasted track), then vehicle DOFs.
//! Everything in SI; displacements, accelerations and forces positive downward.

use super::beam;
use super::contact::{CapacitanceWork, ContactSolver, Coupling, Gap, ModalContactSolver};
use super::deck::{Deck, ShapeVec};
use super::hertz::{HertzLaw, with_wheels};
use super::irregularity::{Dip, Irregularity, Profile};
use super::modal_deck::{ModalDamping, ModalDeck, VEHICLES_MAX_DOFS};
use super::newmark::Newmark;
use super::parameters::{ParameterError, Parameters};
use super::sparse::{Assembly, CsrPair};
use super::switches::{ContactModel, DampingModel, TrackModel};
use super::track::Track;
use super::train::{TrainError, TrainSpec, load_train};
use super::vehicle::Train;
use thiserror::Error;

/// Spans reported in the `deck_w[k]`/`deck_a[k]` outputs.
pub const MAX_SPANS: usize = 8;

/// Supports reported in `support_rotation_max[j]` (the supports of MAX_SPANS spans).
pub const MAX_SUPPORTS: usize = MAX_SPANS + 1;

/// Track modelled beyond the train's farthest reach at either end [m], so that the free rail
/// ends are far from every wheel (the rail's characteristic length is ~1 m).
const TRACK_MARGIN: f64 = 20.0;

#[derive(Debug, Error)]
pub enum BuildError {
    #[error(transparent)]
    Parameter(#[from] ParameterError),
    #[error("parameter train: {0}")]
    Train(#[from] TrainError),
    #[error("numerical failure while building the model: {0}")]
    Numerical(String),
}

#[derive(Debug, Error)]
pub enum StepError {
    #[error("cannot advance to t = {target} s: the model is already at t = {now} s")]
    Backwards { now: f64, target: f64 },
    #[error("requested time {0} is not finite")]
    NotFinite(f64),
    #[error(
        "at t = {t} s an axle reached x = {x} m, beyond the modelled track ({start} .. {end} m): stop the run earlier or lengthen approach_length"
    )]
    OffTrack {
        t: f64,
        x: f64,
        start: f64,
        end: f64,
    },
    #[error("numerical failure at t = {t} s: {why}")]
    Numerical { t: f64, why: String },
    #[error(
        "at t = {t} s the Hertz contact of axle {axle} (1 = the leading axle) did not converge: residual {residual:e} m after {iterations} Newton iterations"
    )]
    ContactNotConverged {
        t: f64,
        axle: usize,
        residual: f64,
        iterations: usize,
    },
}

/// A wheel leaving or landing on the rail (`contact_model` hertz), for the host's log.
#[derive(Clone, Debug, PartialEq)]
pub struct ContactEvent {
    /// End of the step in which it happened [s].
    pub t: f64,
    /// Axle number, 1 = the train's leading axle.
    pub axle: usize,
    /// Where the axle was [m].
    pub x: f64,
    /// true: the wheel left the rail; false: it landed.
    pub left: bool,
}

/// Events kept for the host between two reads (a run that nobody reads keeps the first ones).
const EVENTS_KEPT: usize = 1000;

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
    /// Running envelopes of |·| over all nodes and the time so far.
    pub deck_w_max: f64,
    pub deck_a_max: f64,
    pub rail_w_max: f64,
    pub car_a_max: f64,
    /// Wheel–rail separations so far over every axle (`contact_model` hertz).
    pub separations: f64,
    /// Time in the air so far, summed over the axles [s] (`contact_model` hertz).
    pub airborne_time: f64,
    /// Running envelopes of |deck deflection| and |deck acceleration| over every deck node and
    /// the middle of span k (0 where there is no span k).
    pub span_w_max: [f64; MAX_SPANS],
    pub span_a_max: [f64; MAX_SPANS],
    /// Running envelope of |car-body acceleration| over every vehicle with a body [m/s²].
    pub train_car_a_max: f64,
    /// Running minimum and maximum of the contact force over every axle [N].
    pub contact_force_min: f64,
    pub contact_force_max: f64,
    /// Running maximum of the wheel unloading (Q0 − Q)/Q0 over every axle [-].
    pub unloading_max: f64,
    /// Running envelopes per span of the bending moment, sagging positive (max) and hogging
    /// negative (min), pier sections included [N·m], and of |shear force| [N].
    pub span_m_max: [f64; MAX_SPANS],
    pub span_m_min: [f64; MAX_SPANS],
    pub span_v_max: [f64; MAX_SPANS],
    /// Running maximum of the kink |θ_right − θ_left| of the deck at support j [rad].
    pub support_rotation_max: [f64; MAX_SUPPORTS],
}

/// Slots of `State::envelopes`: the four original envelopes, then the train's, then per span.
const ENV_DECK_W: usize = 0;
const ENV_DECK_A: usize = 1;
const ENV_RAIL_W: usize = 2;
const ENV_CAR_A: usize = 3;
const ENV_TRAIN_CAR_A: usize = 4;
const ENV_FORCE_MIN: usize = 5;
const ENV_FORCE_MAX: usize = 6;
const ENV_UNLOADING: usize = 7;
const ENV_SPAN_W: usize = 8;
const ENV_SPAN_A: usize = ENV_SPAN_W + MAX_SPANS;
const ENV_SPAN_M_MAX: usize = ENV_SPAN_A + MAX_SPANS;
const ENV_SPAN_M_MIN: usize = ENV_SPAN_M_MAX + MAX_SPANS;
const ENV_SPAN_V: usize = ENV_SPAN_M_MIN + MAX_SPANS;
const ENV_SUPPORT_ROT: usize = ENV_SPAN_V + MAX_SPANS;
const ENVELOPES: usize = ENV_SUPPORT_ROT + MAX_SUPPORTS;

/// Envelopes before the first state: zero, except the minimum (+∞) and the unloading (−∞),
/// which the state at t = 0 sets.
fn initial_envelopes() -> [f64; ENVELOPES] {
    let mut e = [0.0; ENVELOPES];
    e[ENV_FORCE_MIN] = f64::INFINITY;
    e[ENV_FORCE_MAX] = f64::NEG_INFINITY;
    e[ENV_UNLOADING] = f64::NEG_INFINITY;
    e
}

/// Everything that evolves in time; with the parameters it determines the run bit for bit.
#[derive(Clone, Debug, PartialEq)]
pub struct State {
    pub(crate) time: f64,
    pub(crate) front_x: f64,
    pub(crate) speed: f64,
    pub(crate) acceleration: f64,
    /// The running envelopes, slots `ENV_*`.
    pub(crate) envelopes: [f64; ENVELOPES],
    pub(crate) x: Vec<f64>,
    pub(crate) v: Vec<f64>,
    pub(crate) a: Vec<f64>,
    /// Hertz contact: which axles are in the air (empty with the rigid contact), and the
    /// counts behind `separations` and `airborne_time`.
    pub(crate) airborne: Vec<bool>,
    pub(crate) separations: u64,
    pub(crate) airborne_time: f64,
    /// The deck in its own modes (`ModalDeck`): q, q̇, q̈ of the kept modes; empty otherwise.
    pub(crate) modal: Vec<f64>,
}

const STATE_MAGIC: &[u8; 8] = b"RBSTATE3";

impl State {
    pub fn to_bytes(&self) -> Vec<u8> {
        let n = self.x.len();
        let mut out = Vec::with_capacity(16 + 8 * (7 + ENVELOPES + 3 * n + self.airborne.len()));
        out.extend_from_slice(STATE_MAGIC);
        out.extend_from_slice(&(n as u64).to_le_bytes());
        let scalars = [self.time, self.front_x, self.speed, self.acceleration];
        for v in scalars
            .iter()
            .chain(&self.envelopes)
            .chain(&self.x)
            .chain(&self.v)
            .chain(&self.a)
        {
            out.extend_from_slice(&v.to_le_bytes());
        }
        let contact = [
            self.separations as f64,
            self.airborne_time,
            self.airborne.len() as f64,
        ];
        let flags = self.airborne.iter().map(|&b| if b { 1.0 } else { 0.0 });
        for v in contact
            .into_iter()
            .chain(flags)
            .chain(self.modal.iter().copied())
        {
            out.extend_from_slice(&v.to_le_bytes());
        }
        out
    }

    pub fn from_bytes(bytes: &[u8]) -> Result<State, StateError> {
        if bytes.len() < 16 || &bytes[..8] != STATE_MAGIC {
            return Err(StateError::Malformed("not a railbridge model state".into()));
        }
        let mut n_bytes = [0u8; 8];
        n_bytes.copy_from_slice(&bytes[8..16]);
        let n = u64::from_le_bytes(n_bytes) as usize;
        // 4 scalars, the envelopes, x, v, a, 3 contact values, then one flag per axle (counted in
        // them), then the modal state of the deck, if any (the rest).
        let fixed = n
            .checked_mul(3)
            .and_then(|k| k.checked_add(7 + ENVELOPES))
            .and_then(|k| k.checked_mul(8))
            .and_then(|k| k.checked_add(16));
        let stated = fixed.filter(|&f| f <= bytes.len()).map(|f| {
            let mut b = [0u8; 8];
            b.copy_from_slice(&bytes[f - 8..f]);
            f64::from_le_bytes(b)
        });
        let flags = stated
            .filter(|m| m.fract() == 0.0 && *m >= 0.0 && *m <= (bytes.len() / 8) as f64)
            .map(|m| m as usize);
        let modal_bytes = fixed
            .zip(flags)
            .and_then(|(f, m)| bytes.len().checked_sub(f + 8 * m));
        if modal_bytes.is_none_or(|b| b % 8 != 0) {
            return Err(StateError::Malformed(format!(
                "{} bytes for {n} unknowns",
                bytes.len()
            )));
        }
        let values: Vec<f64> = bytes[16..]
            .chunks_exact(8)
            .map(|c| {
                let mut b = [0u8; 8];
                b.copy_from_slice(c);
                f64::from_le_bytes(b)
            })
            .collect();
        let mut envelopes = [0.0; ENVELOPES];
        envelopes.copy_from_slice(&values[4..4 + ENVELOPES]);
        let at = 4 + ENVELOPES;
        Ok(State {
            time: values[0],
            front_x: values[1],
            speed: values[2],
            acceleration: values[3],
            envelopes,
            x: values[at..at + n].to_vec(),
            v: values[at + n..at + 2 * n].to_vec(),
            a: values[at + 2 * n..at + 3 * n].to_vec(),
            separations: values[at + 3 * n] as u64,
            airborne_time: values[at + 3 * n + 1],
            airborne: values[at + 3 * n + 3..at + 3 * n + 3 + flags.unwrap_or(0)]
                .iter()
                .map(|&f| f != 0.0)
                .collect(),
            modal: values[at + 3 * n + 3 + flags.unwrap_or(0)..].to_vec(),
        })
    }

    pub fn time(&self) -> f64 {
        self.time
    }
}

/// What never changes during a run.
struct Model {
    params: Parameters,
    deck: Deck,
    track: Option<Track>,
    train: Train,
    irregularity: Irregularity,
    /// Track/deck DOFs; vehicle DOFs follow.
    n_t: usize,
    /// M, C, K of the track/deck as assembled (each step length's factor is built from them).
    m_t: Assembly,
    c_t: Assembly,
    k_t: Assembly,
    /// M and C of the track/deck on one pattern, for the right-hand sides; C without the
    /// modal damping's dense part, which `modal_damping` multiplies.
    mc_t: CsrPair,
    modal_damping: Option<ModalDamping>,
    midspans: Vec<ShapeVec>,
    /// Per reported span (up to MAX_SPANS), the free deck y DOFs inside it.
    span_dofs: Vec<Vec<usize>>,
    frequencies_hz: Vec<f64>,
    /// The deck elements of the reported spans, for the load effects.
    load_effects: LoadEffects,
    /// Farthest position any axle may reach.
    x_limit: (f64, f64),
    /// `contact_model` hertz: the law and the wheels that ride on it.
    hertz: Option<Hertz>,
}

/// What the load-effect envelopes read: per deck element of a reported span, its span,
/// element matrices and the sleepers resting on it; per support, its two rotation DOFs.
struct LoadEffects {
    elements: Vec<ElementEffects>,
    /// Per deck mesh element, its place in `elements` (None: not on a reported span).
    of_element: Vec<Option<usize>>,
    /// (rotation DOF left of the support, right of it); None beyond the deck's ends.
    supports: Vec<(Option<usize>, Option<usize>)>,
}

struct ElementEffects {
    /// Index into the deck mesh.
    element: usize,
    span: usize,
    /// K_e and M_e, symmetric to the bit (`beam`), so that row c is also column c: the
    /// element forces are a sum of columns, four rows at a time.
    k: [[f64; 4]; 4],
    m: [[f64; 4]; 4],
    /// Sleepers on this element: (index into the track's sleepers, the element's local shape
    /// functions under it, constrained DOFs included).
    sleepers: Vec<(usize, [f64; 4])>,
}

impl LoadEffects {
    fn new(deck: &Deck, track: Option<&Track>) -> LoadEffects {
        let mut elements: Vec<ElementEffects> = (deck.mesh.elements.iter().enumerate())
            .filter_map(|(i, e)| {
                let x = e.x0 + 0.5 * e.l;
                let span = deck.spans.iter().position(|&(a, b)| a < x && x < b)?;
                (span < MAX_SPANS).then(|| ElementEffects {
                    element: i,
                    span,
                    k: beam::stiffness(deck.ei, e.l),
                    m: beam::mass(deck.m, e.l),
                    sleepers: Vec::new(),
                })
            })
            .collect();
        if let Some(track) = track {
            for (s, sleeper) in track.sleepers.iter().enumerate() {
                if sleeper.deck.is_none() {
                    continue;
                }
                let Some((e, xi)) = deck.mesh.locate(sleeper.x) else {
                    continue;
                };
                // The element `locate` picked (the same the coupling used).
                let index = deck
                    .mesh
                    .elements
                    .iter()
                    .position(|f| std::ptr::eq(f, e))
                    .unwrap_or(0);
                if let Some(ee) = elements.iter_mut().find(|ee| ee.element == index) {
                    ee.sleepers.push((s, beam::shape(xi, e.l)));
                }
            }
        }
        // Supports: the ends of the spans, left to right; the rotation DOF of the element
        // ending there and of the one starting there.
        let mut supports = Vec::new();
        let n_support = (deck.spans.len() + 1).min(MAX_SUPPORTS);
        for j in 0..n_support {
            let x = if j == 0 {
                deck.spans[0].0
            } else {
                deck.spans[j - 1].1
            };
            let tol = 1e-9 * (1.0 + x.abs());
            let left = (deck.mesh.elements.iter())
                .find(|e| (e.x0 + e.l - x).abs() <= tol)
                .and_then(|e| e.dofs[3]);
            let right = (deck.mesh.elements.iter())
                .find(|e| (e.x0 - x).abs() <= tol)
                .and_then(|e| e.dofs[1]);
            supports.push((left, right));
        }
        let mut of_element = vec![None; deck.mesh.elements.len()];
        for (k, ee) in elements.iter().enumerate() {
            of_element[ee.element] = Some(k);
        }
        LoadEffects {
            elements,
            of_element,
            supports,
        }
    }
}

/// The Hertz contact's fixed part: the law and, per axle, its wheel's vehicle DOF (None for
/// axles that stay loads).
struct Hertz {
    law: HertzLaw,
    wheels: Vec<Option<usize>>,
}

/// One axle at one instant: where it touches the track and what the track does there.
#[derive(Default)]
struct Contact {
    /// Shape functions at the contact and their x-derivatives (zero when the convective
    /// terms are off).
    n: ShapeVec,
    dn: ShapeVec,
    ddn: ShapeVec,
    speed: f64,
    accel: f64,
    /// Irregularity and its time derivatives under the wheel.
    r: f64,
    r_dot: f64,
    r_ddot: f64,
    /// Force of the seed's lateral terms (eqs 62–63) on the wheel [N].
    lateral: f64,
}

/// A factored effective stiffness for one step length.
struct StepSolver {
    key: u64,
    newmark: Newmark,
    solver: ContactSolver,
}

/// The same for vehicles on the deck in its modes: the deck's flexibility over a step and the
/// vehicles' blocks, for one step length.
struct ModalStepSolver {
    key: u64,
    newmark: Newmark,
    solver: ModalContactSolver,
}

pub struct System {
    model: Model,
    state: State,
    solvers: Vec<StepSolver>,
    /// The deck in its own modes, where that is exact enough and cheaper (`ModalDeck`).
    modal_deck: Option<ModalDeck>,
    /// Its step solvers when vehicles ride on it.
    modal_solvers: Vec<ModalStepSolver>,
    scratch: Scratch,
    events: Vec<ContactEvent>,
}

/// Work vectors of a step, kept so that stepping does not allocate them.
#[derive(Default)]
struct Scratch {
    ym: Vec<f64>,
    yc: Vec<f64>,
    uw: Vec<[f64; 2]>,
    rhs: Vec<f64>,
    contacts: Vec<Contact>,
    /// The modal step's scratch of the deck's size.
    work: Vec<f64>,
    /// The modal contact solve's.
    capacitance: CapacitanceWork,
    /// The envelopes' wheels on the deck.
    wheels: WheelLoads,
}

/// Scratch of the load effects' envelopes: each wheel on the deck as (x, contact force), and
/// as (reported element, x, force) on the element it stands on.
#[derive(Debug, Default)]
struct WheelLoads {
    at: Vec<(f64, f64)>,
    on: Vec<(usize, f64, f64)>,
}

impl Model {
    fn n(&self) -> usize {
        self.n_t + self.train.n_dofs()
    }

    /// The carrier of the wheels: the rail (ballasted) or the deck (direct).
    fn carrier_shape(&self, x: f64) -> Option<ShapeVec> {
        match &self.track {
            Some(track) => track.rail.shape_at(x),
            None => self.deck.mesh.shape_at(x),
        }
    }

    fn carrier_kinematics(&self, x: f64) -> Option<[ShapeVec; 3]> {
        match &self.track {
            Some(track) => track.rail.kinematics_at(x),
            None => self.deck.mesh.kinematics_at(x),
        }
    }

    /// The contact of an axle at `x`, into `c`. For a `wheel` (an axle with mass or
    /// suspension) all of it; for an axle load only where it stands and its lateral force, the
    /// rest zero: the shape functions' derivatives and the irregularity enter a load's force
    /// and outputs only through its zero mass and suspension. Written in place: a step sets one
    /// per axle, and moving a 272-byte result into the scratch cost as much as computing it.
    fn contact_into(
        &self,
        x: f64,
        speed: f64,
        accel: f64,
        t: f64,
        wheel: bool,
        c: &mut Contact,
    ) -> Result<(), StepError> {
        let off_track = || StepError::OffTrack {
            t,
            x,
            start: self.x_limit.0,
            end: self.x_limit.1,
        };
        if x < self.x_limit.0 || x > self.x_limit.1 {
            return Err(off_track());
        }
        if wheel {
            match self.carrier_kinematics(x) {
                Some([n, dn, ddn]) => [c.n, c.dn, c.ddn] = [n, dn, ddn],
                None if self.track.is_none() => {
                    [c.n, c.dn, c.ddn] = [ShapeVec::default(); 3]; // rigid ground off the bridge
                }
                None => return Err(off_track()),
            }
        } else {
            c.n = match self.carrier_shape(x) {
                Some(n) => n,
                None if self.track.is_none() => ShapeVec::default(),
                None => return Err(off_track()),
            };
            c.dn = ShapeVec::default();
            c.ddn = ShapeVec::default();
        }
        let p = &self.params;
        if !p.convective_terms {
            c.dn = c.dn.combine(0.0, &c.dn, 0.0);
            c.ddn = c.ddn.combine(0.0, &c.ddn, 0.0);
        }
        let Profile { h, dh_dx, d2h_dx2 } = if wheel {
            self.irregularity.vertical(x)
        } else {
            Profile::default()
        };
        c.lateral = if p.lateral_terms {
            let al = self.irregularity.alignment(x);
            let ga = self.irregularity.gauge(x);
            let w_axle = self.train.axles.first().map_or(0.0, |a| a.static_load);
            w_axle * p.conicity / p.b0 * al.h + p.f22 * speed * (al.dh_dx + 0.5 * ga.dh_dx)
        } else {
            0.0
        };
        c.speed = speed;
        c.accel = accel;
        c.r = h;
        c.r_dot = speed * dh_dx;
        c.r_ddot = speed * speed * d2h_dx2 + accel * dh_dx;
        Ok(())
    }

    fn contacts(
        &self,
        front_x: f64,
        speed: f64,
        accel: f64,
        t: f64,
    ) -> Result<Vec<Contact>, StepError> {
        let mut contacts = Vec::with_capacity(self.train.axles.len());
        self.contacts_into(front_x, speed, accel, t, true, &mut contacts)?;
        Ok(contacts)
    }

    /// The axles' contacts into `out` (`contact_into`); `wheels` false: every axle a load.
    fn contacts_into(
        &self,
        front_x: f64,
        speed: f64,
        accel: f64,
        t: f64,
        wheels: bool,
        out: &mut Vec<Contact>,
    ) -> Result<(), StepError> {
        out.resize_with(self.train.axles.len(), Contact::default);
        for (axle, c) in self.train.axles.iter().zip(out.iter_mut()) {
            self.contact_into(front_x - axle.behind, speed, accel, t, wheels, c)?;
        }
        Ok(())
    }

    /// External forces F (eqs 60–66, derived from the energies): weights, and the irregularity
    /// acting through the primary suspension and the wheelset's inertia.
    fn forces(&self, contacts: &[Contact], dynamic: bool, f: &mut [f64]) {
        f.fill(0.0);
        let (ft, fv) = f.split_at_mut(self.n_t);
        for blk in &self.train.blocks {
            fv[blk.offset..blk.offset + blk.size].copy_from_slice(&blk.weight);
        }
        for (i, (axle, c)) in self.train.axles.iter().zip(contacts).enumerate() {
            // Hertz: the lateral terms act on the wheel, no longer glued to the rail.
            let wheel = self.hertz.as_ref().and_then(|h| h.wheels[i]);
            let lateral = match wheel {
                Some(w) => {
                    fv[w] += c.lateral;
                    0.0
                }
                None => c.lateral,
            };
            let (r_dot, r_ddot) = if dynamic {
                (c.r_dot, c.r_ddot)
            } else {
                (0.0, 0.0)
            };
            let suspension = axle.k * c.r + axle.c * r_dot;
            c.n.axpy(axle.load - suspension - axle.m * r_ddot + lateral, ft);
            for &(d, v) in &axle.b {
                fv[d] += suspension * v;
            }
        }
    }

    /// The Hertz contacts at these positions, one per wheel, with the axle each belongs to.
    fn gaps(&self, hertz: &Hertz, contacts: &[Contact]) -> (Vec<Gap>, Vec<usize>) {
        hertz
            .wheels
            .iter()
            .zip(contacts)
            .enumerate()
            .filter_map(|(i, (w, c))| {
                w.map(|wheel| {
                    (
                        Gap {
                            n: c.n,
                            wheel,
                            r: c.r,
                        },
                        i,
                    )
                })
            })
            .unzip()
    }

    /// Compression of each Hertz contact in state `s` at these positions [m].
    fn compressions(&self, gaps: &[Gap], x: &[f64]) -> Vec<f64> {
        gaps.iter()
            .map(|g| x[self.n_t + g.wheel] - g.n.dot(x) - g.r)
            .collect()
    }

    /// The moving part of the effective stiffness, per axle. With a Newmark step, the
    /// wheel's displacement, velocity and acceleration are linear in the new displacement X:
    /// y_w = N X, ẏ_w = p_v X (+ known), ÿ_w = p_a X (+ known), with p_v = a1 N + v N′ and
    /// p_a = a0 N + 2v a1 N′ + v² N″ + a N′. Without a step (statics) only k_p remains.
    fn couplings(&self, contacts: &[Contact], nm: Option<&Newmark>) -> Vec<Coupling<'_>> {
        self.train
            .axles
            .iter()
            .zip(contacts)
            .map(|(axle, c)| {
                let (k, cp, m) = (axle.k, axle.c, axle.m);
                let Some(nm) = nm else {
                    return Coupling::symmetric(c.n, &axle.b, k, -k);
                };
                let (v, a) = (c.speed, c.accel);
                let p_v = c.n.combine(nm.a1, &c.dn, v);
                let p_a =
                    c.n.combine(nm.a0, &c.dn, 2.0 * v * nm.a1 + a)
                        .combine(1.0, &c.ddn, v * v);
                let spring = c.n.combine(k, &p_v, cp); // k_p N + c_p p_v
                Coupling {
                    r1: spring.combine(1.0, &p_a, m),
                    r2: spring.combine(-1.0, &spring, 0.0),
                    r1_b: -(k + nm.a1 * cp),
                    r2_b: 0.0,
                    n: c.n,
                    b: &axle.b,
                }
            })
            .collect()
    }

    /// y += M u + C w for the whole system at these contacts: the track/deck in one sparse
    /// pass, the vehicles' dense blocks, and the moving wheel terms.
    /// `uw` is scratch for the track parts of u and w read in pairs.
    fn mass_damping_mul_add(
        &self,
        contacts: &[Contact],
        u: &[f64],
        w: &[f64],
        uw: &mut Vec<[f64; 2]>,
        y: &mut [f64],
    ) {
        let (ut, wt) = (&u[..self.n_t], &w[..self.n_t]);
        let yt = &mut y[..self.n_t];
        uw.clear();
        uw.extend(ut.iter().zip(wt).map(|(&u, &w)| [u, w]));
        self.mc_t.mul_add(uw, yt);
        if let Some(md) = &self.modal_damping {
            md.mul_add(wt, yt);
        }
        self.vehicles_mul_add(contacts, u, w, y);
    }

    /// The known part of the wheelsets' convective acceleration on the right-hand side `y`,
    /// 2v N′ẋ with ẋ = a1 X − yc: its −yc part (the a1 X part is in the couplings).
    fn convective_mul_add(&self, contacts: &[Contact], yc: &[f64], y: &mut [f64]) {
        for (axle, c) in self.train.axles.iter().zip(contacts) {
            if axle.m != 0.0 {
                c.n.axpy(2.0 * axle.m * c.speed * c.dn.dot(yc), y);
            }
        }
    }

    /// y += M u + C w of the vehicles' dense blocks and the moving wheel terms: all of
    /// `mass_damping_mul_add` but the track/deck's own M and C (which the deck in its modes
    /// applies in modal terms).
    fn vehicles_mul_add(&self, contacts: &[Contact], u: &[f64], w: &[f64], y: &mut [f64]) {
        let (ut, uv) = u.split_at(self.n_t);
        let (wt, wv) = w.split_at(self.n_t);
        let (yt, yv) = y.split_at_mut(self.n_t);
        for blk in &self.train.blocks {
            let (b, o, m, c) = (blk.size, blk.offset, &blk.m, &blk.c);
            for r in 0..b {
                let mut acc = 0.0;
                for col in 0..b {
                    acc += m[r * b + col] * uv[o + col] + c[r * b + col] * wv[o + col];
                }
                yv[o + r] += acc;
            }
        }
        // Hertz: the wheels are vehicle DOFs, the axles carry no rigid terms.
        let rigid_axles = if self.hertz.is_none() {
            &self.train.axles[..]
        } else {
            &[]
        };
        for (axle, c) in rigid_axles.iter().zip(contacts) {
            // Wheelset mass m N Nᵀ; primary damper c (N·w_t − b·w_v) on the track and
            // −c N·w_t on the vehicle (its c b bᵀ part is in the vehicle block).
            let nw = c.n.dot(wt);
            let bw: f64 = axle.b.iter().map(|&(d, v)| v * wv[d]).sum();
            c.n.axpy(axle.m * c.n.dot(ut) + axle.c * (nw - bw), yt);
            for &(d, v) in &axle.b {
                yv[d] -= axle.c * nw * v;
            }
        }
    }
}

impl System {
    pub fn new(params: Parameters) -> Result<System, BuildError> {
        System::build(params, true)
    }

    /// The system of `params` in the nodal formulation always, even where `new` would
    /// integrate the deck in its own modes: the reference the modal form is tested against.
    #[cfg(test)]
    fn new_nodal(params: Parameters) -> Result<System, BuildError> {
        System::build(params, false)
    }

    fn build(params: Parameters, modal_deck_allowed: bool) -> Result<System, BuildError> {
        params.validate()?;
        let p = &params;
        let spec = if p.train.is_empty() {
            TrainSpec::from_parameters(p)
        } else {
            load_train(&p.train)?
        };
        p.validate_track_length(spec.length())?;
        let numerical = BuildError::Numerical;
        let deck = Deck::new(&p.spans, p.l_be, p.continuous, p.e_b * p.i_be, p.m_be, 0);
        let bridge = deck.length();
        let train_length = spec.length();
        let reach_back = p.ground_approach() + train_length + TRACK_MARGIN;
        let reach_ahead = bridge + p.ground_approach() + train_length + TRACK_MARGIN;
        let track = match p.track_model {
            TrackModel::Ballasted => {
                Some(Track::new(p, &deck, -reach_back, reach_ahead, deck.n_dofs))
            }
            TrackModel::Direct => None,
        };
        let n_t = deck.n_dofs + track.as_ref().map_or(0, |t| t.n_dofs);
        let x_limit = match &track {
            Some(t) => (t.x_start, t.x_end),
            None => (-reach_back, reach_ahead),
        };

        // Deck: mass, stiffness, and its damping: Rayleigh from its own first two modes
        // (eqs 48–50) or modal (ξ_b on every mode up to damping_f_max, docs/model.md).
        let mut m_deck = Assembly::new(n_t);
        let mut k_deck = Assembly::new(n_t);
        deck.assemble_mass(&mut m_deck);
        deck.assemble_stiffness(&mut k_deck);
        let omega = deck.circular_frequencies(8).map_err(numerical)?;
        let mut m = Assembly::new(n_t);
        let mut k = Assembly::new(n_t);
        let mut c = Assembly::new(n_t);
        let mut deck_modes = None;
        let mut modal_damping = None;
        m.add_scaled(&m_deck, 1.0);
        k.add_scaled(&k_deck, 1.0);
        let train = Train::from_spec(&spec);
        // The deck in its own modes (`ModalDeck`) needs no nodal damping matrix: its dense C
        // would cost more to build than the whole crossing.
        let loads_only = moving_loads_only(track.as_ref(), &train, p.contact_model);
        let in_modes = modal_deck_allowed
            && p.damping_model == DampingModel::Modal
            && (loads_only || vehicles_on_modes(track.as_ref(), &deck, p.contact_model));
        match p.damping_model {
            DampingModel::Rayleigh => {
                let (w1, w2) = (omega[0], *omega.get(1).unwrap_or(&omega[0]));
                let ray_m = p.xi_b * 2.0 * w1 * w2 / (w1 + w2);
                let ray_k = p.xi_b * 2.0 / (w1 + w2);
                c.add_scaled(&m_deck, ray_m);
                c.add_scaled(&k_deck, ray_k);
            }
            DampingModel::Modal => {
                let modes = deck.all_modes().map_err(numerical)?;
                if !in_modes {
                    // C = βK + Σ_{ω_i ≤ ω_max} d_i (Mφ_i)(Mφ_i)ᵀ (docs/model.md): βK here, the
                    // rest kept as its factors for the products and added densely to the
                    // factor's matrix below.
                    let md = ModalDamping::new(&modes, deck.first_dof, p.xi_b, p.damping_f_max);
                    c.add_scaled(&k_deck, md.beta);
                    modal_damping = Some(md);
                }
                deck_modes = Some(modes);
            }
        }
        if let Some(track) = &track {
            track.assemble(p, &mut m, &mut c, &mut k);
        }
        let x_span = (x_limit.0 - 1.0, x_limit.1 + 1.0);
        let irregularity = Irregularity::new(
            p.roughness,
            p.seed,
            p.lambda_min,
            p.lambda_max,
            x_span.0,
            x_span.1,
        )
        .with_dip(Dip::of(p));
        let midspans = (0..deck.spans.len().min(MAX_SPANS))
            .filter_map(|k| deck.midspan(k))
            .collect();
        let mut span_dofs = vec![Vec::new(); deck.spans.len().min(MAX_SPANS)];
        for e in &deck.mesh.elements {
            let x = e.x0 + e.l;
            if let Some(d) = e.dofs[2]
                && let Some(k) = deck.spans.iter().position(|&(a, b)| a < x && x < b)
                && k < MAX_SPANS
            {
                span_dofs[k].push(d);
            }
        }
        let load_effects = LoadEffects::new(&deck, track.as_ref());
        let mut model = Model {
            load_effects,
            params: params.clone(),
            deck,
            track,
            train,
            irregularity,
            n_t,
            mc_t: CsrPair::new(&m, &c),
            m_t: m,
            c_t: match &modal_damping {
                Some(md) => {
                    let mut full = c;
                    md.add_dense(&mut full);
                    full
                }
                None => c,
            },
            modal_damping,
            k_t: k,
            midspans,
            span_dofs,
            frequencies_hz: omega
                .iter()
                .map(|w| w / (2.0 * std::f64::consts::PI))
                .collect(),
            x_limit,
            hertz: None,
        };

        // Static equilibrium of the whole system under the train's weight at t = 0.
        let n = model.n();
        let front_x = -p.approach_length;
        let speed = p.speed_si();
        let mut contacts = model
            .contacts(front_x, speed, 0.0, 0.0)
            .map_err(|e| BuildError::Numerical(e.to_string()))?;
        let mut x = vec![0.0; n];
        model.forces(&contacts, false, &mut x);
        let blocks: Vec<_> = model
            .train
            .blocks
            .iter()
            .map(|b| (b.offset, b.size, b.k.clone()))
            .collect();
        let mut statics = ContactSolver::new(&model.k_t.to_csr(), &blocks).map_err(numerical)?;
        statics
            .solve(&model.couplings(&contacts, None), &mut x)
            .map_err(numerical)?;
        let mut airborne = Vec::new();
        if p.contact_model == ContactModel::Hertz {
            let (hx, hertz) = hertz_statics(&mut model, &mut contacts, &mut statics, x)?;
            x = hx;
            airborne = vec![false; hertz.wheels.len()];
            model.hertz = Some(hertz);
        }
        let n = model.n();
        let mut state = State {
            time: 0.0,
            front_x,
            speed,
            acceleration: 0.0,
            envelopes: initial_envelopes(),
            x,
            v: vec![0.0; n],
            a: vec![0.0; n],
            airborne,
            separations: 0,
            airborne_time: 0.0,
            modal: Vec::new(),
        };
        let mut modal_deck = None;
        if let Some(modes) = deck_modes.filter(|_| in_modes) {
            let mut md =
                ModalDeck::new(&modes, p.xi_b, p.damping_f_max, &model.k_t).map_err(numerical)?;
            let mut f = vec![0.0; n];
            if loads_only {
                model.forces(&contacts, false, &mut f);
            } else {
                // The deck's load in the static equilibrium found above, K x: the loads and
                // what the suspensions pass on (so that the modes and the static part of the
                // rest give back that x).
                model
                    .k_t
                    .to_csr()
                    .mul_add(&state.x[..model.n_t], &mut f[..model.n_t]);
                md.carry_vehicles();
            }
            state.modal = md.statics(&f);
            modal_deck = Some(md);
        }
        update_envelopes(&model, &mut state, &contacts, &mut WheelLoads::default());
        Ok(System {
            scratch: Scratch {
                ym: vec![0.0; n],
                yc: vec![0.0; n],
                uw: Vec::with_capacity(n),
                rhs: vec![0.0; n],
                contacts: Vec::new(),
                work: Vec::new(),
                capacitance: CapacitanceWork::default(),
                wheels: WheelLoads::default(),
            },
            model,
            state,
            solvers: Vec::new(),
            modal_deck,
            modal_solvers: Vec::new(),
            events: Vec::new(),
        })
    }

    /// Wheels that left or landed since the last call (`contact_model` hertz).
    pub fn take_contact_events(&mut self) -> Vec<ContactEvent> {
        std::mem::take(&mut self.events)
    }

    /// Compression δ of each axle's Hertz contact [m], leading axle first (empty with the
    /// rigid contact; 0 for axles that stay loads).
    pub fn contact_compressions(&self) -> Vec<f64> {
        let m = &self.model;
        let s = &self.state;
        let Some(hz) = &m.hertz else {
            return Vec::new();
        };
        let Ok(contacts) = m.contacts(s.front_x, s.speed, s.acceleration, s.time) else {
            return Vec::new();
        };
        let (gaps, axles) = m.gaps(hz, &contacts);
        let mut out = vec![0.0; hz.wheels.len()];
        for (d, i) in m.compressions(&gaps, &s.x).into_iter().zip(axles) {
            out[i] = d;
        }
        out
    }

    /// Total mechanical energy with the Hertz contact [J]: kinetic ½vᵀMv, strain ½xᵀKx, the
    /// Hertz springs' (2/5) C_H δ^{5/2}, minus the work of the weights. Conserved when the
    /// train stands still and nothing is damped (energy checks); None with the rigid contact.
    pub fn mechanical_energy(&self) -> Option<f64> {
        let m = &self.model;
        let s = &self.state;
        let hz = m.hertz.as_ref()?;
        let n_t = m.n_t;
        let quadratic = |a: &Assembly, u: &[f64]| {
            let mut au = vec![0.0; n_t];
            a.to_csr().mul_add(&u[..n_t], &mut au);
            0.5 * au.iter().zip(u).map(|(p, q)| p * q).sum::<f64>()
        };
        let mut e = quadratic(&m.m_t, &s.v) + quadratic(&m.k_t, &s.x);
        for blk in &m.train.blocks {
            let (b, o) = (blk.size, n_t + blk.offset);
            let (v, x) = (&s.v[o..o + b], &s.x[o..o + b]);
            for r in 0..b {
                for c in 0..b {
                    e += 0.5 * (blk.m[r * b + c] * v[r] * v[c] + blk.k[r * b + c] * x[r] * x[c]);
                }
            }
        }
        let contacts = m
            .contacts(s.front_x, s.speed, s.acceleration, s.time)
            .ok()?;
        let (gaps, _) = m.gaps(hz, &contacts);
        e += m
            .compressions(&gaps, &s.x)
            .into_iter()
            .map(|d| hz.law.potential(d))
            .sum::<f64>();
        let mut f = vec![0.0; m.n()];
        m.forces(&contacts, false, &mut f);
        Some(e - f.iter().zip(&s.x).map(|(f, x)| f * x).sum::<f64>())
    }

    pub fn parameters(&self) -> &Parameters {
        &self.model.params
    }

    pub fn time(&self) -> f64 {
        self.state.time
    }

    /// Sets the train's longitudinal acceleration [m/s²] from now on (braking < 0).
    pub fn set_acceleration(&mut self, a: f64) {
        self.state.acceleration = if a.is_finite() { a } else { 0.0 };
    }

    /// Number of unknowns of the coupled system.
    pub fn dof_count(&self) -> usize {
        self.model.n()
    }

    /// Integrates exactly to `t`, in equal steps no longer than `dt`.
    pub fn advance_to(&mut self, t: f64) -> Result<(), StepError> {
        if !t.is_finite() {
            return Err(StepError::NotFinite(t));
        }
        let now = self.state.time;
        let remaining = t - now;
        let tiny = 1e-12 * t.abs().max(1.0);
        if remaining < -tiny {
            return Err(StepError::Backwards { now, target: t });
        }
        if remaining <= tiny {
            self.state.time = t.max(now);
            return Ok(());
        }
        let dt = self.model.params.dt;
        let steps = newmark_steps(remaining, dt);
        let h = canonical_step(remaining / steps, dt);
        if (self.modal_deck.as_ref()).is_some_and(ModalDeck::carries_vehicles) {
            let solver = self.modal_solver_for(h)?;
            let (Some(md), Some(solver)) = (&mut self.modal_deck, self.modal_solvers.get(solver))
            else {
                return Err(StepError::Numerical {
                    t: now,
                    why: "the modal deck's step solver is missing".into(),
                });
            };
            for i in 0..steps as u64 {
                let t_i = now + (i + 1) as f64 * h;
                modal_vehicle_step(
                    &self.model,
                    md,
                    solver,
                    &mut self.state,
                    &mut self.scratch,
                    t_i,
                )?;
            }
            self.state.time = t;
            return Ok(());
        }
        if let Some(md) = &mut self.modal_deck {
            let p = &self.model.params;
            let nm = Newmark::new(p.newmark_beta, p.newmark_gamma, h);
            for i in 0..steps as u64 {
                let t_i = now + (i + 1) as f64 * h;
                modal_step(
                    &self.model,
                    md,
                    &mut self.state,
                    &nm,
                    &mut self.scratch,
                    t_i,
                )?;
            }
            self.state.time = t;
            return Ok(());
        }
        let solver = self.solver_for(h)?;
        for i in 0..steps as u64 {
            let t_i = now + (i + 1) as f64 * h;
            step(
                &self.model,
                &mut self.state,
                &mut self.solvers[solver],
                &mut self.scratch,
                &mut self.events,
                t_i,
            )?;
        }
        self.state.time = t;
        Ok(())
    }

    /// The modal step solver of step length `h` (vehicles on the deck in its modes).
    fn modal_solver_for(&mut self, h: f64) -> Result<usize, StepError> {
        let key = h.to_bits();
        if let Some(i) = self.modal_solvers.iter().position(|s| s.key == key) {
            return Ok(i);
        }
        let numerical = |why| StepError::Numerical {
            t: self.state.time,
            why,
        };
        let md = (self.modal_deck.as_ref()).ok_or_else(|| numerical("no modal deck".into()))?;
        let p = &self.model.params;
        let nm = Newmark::new(p.newmark_beta, p.newmark_gamma, h);
        let solver = ModalContactSolver::new(
            md.flexibility(&nm),
            self.model.n_t,
            &self.vehicle_blocks(&nm),
        )
        .map_err(numerical)?;
        let entry = ModalStepSolver {
            key,
            newmark: nm,
            solver,
        };
        Ok(keep_two(&mut self.modal_solvers, entry))
    }

    /// Each vehicle's effective stiffness over a step, K + a0 M + a1 C (offset, size, dense).
    fn vehicle_blocks(&self, nm: &Newmark) -> Vec<(usize, usize, Vec<f64>)> {
        (self.model.train.blocks.iter())
            .map(|b| {
                let a = (0..b.k.len())
                    .map(|i| b.k[i] + nm.a0 * b.m[i] + nm.a1 * b.c[i])
                    .collect();
                (b.offset, b.size, a)
            })
            .collect()
    }

    fn solver_for(&mut self, h: f64) -> Result<usize, StepError> {
        let key = h.to_bits();
        if let Some(i) = self.solvers.iter().position(|s| s.key == key) {
            return Ok(i);
        }
        let p = &self.model.params;
        let nm = Newmark::new(p.newmark_beta, p.newmark_gamma, h);
        let mut a_tt = Assembly::new(self.model.n_t);
        a_tt.add_scaled(&self.model.k_t, 1.0);
        a_tt.add_scaled(&self.model.m_t, nm.a0);
        a_tt.add_scaled(&self.model.c_t, nm.a1);
        let a_vv = self.vehicle_blocks(&nm);
        let solver =
            ContactSolver::new(&a_tt.to_csr(), &a_vv).map_err(|why| StepError::Numerical {
                t: self.state.time,
                why,
            })?;
        let entry = StepSolver {
            key,
            newmark: nm,
            solver,
        };
        Ok(keep_two(&mut self.solvers, entry))
    }

    pub fn outputs(&self) -> Outputs {
        let model = &self.model;
        let s = &self.state;
        let mut out = Outputs {
            front_x: s.front_x,
            speed: s.speed,
            deck_w_max: s.envelopes[ENV_DECK_W],
            deck_a_max: s.envelopes[ENV_DECK_A],
            rail_w_max: s.envelopes[ENV_RAIL_W],
            car_a_max: s.envelopes[ENV_CAR_A],
            train_car_a_max: s.envelopes[ENV_TRAIN_CAR_A],
            contact_force_min: s.envelopes[ENV_FORCE_MIN],
            contact_force_max: s.envelopes[ENV_FORCE_MAX],
            unloading_max: s.envelopes[ENV_UNLOADING],
            ..Outputs::default()
        };
        for k in 0..model.midspans.len() {
            out.span_w_max[k] = s.envelopes[ENV_SPAN_W + k];
            out.span_a_max[k] = s.envelopes[ENV_SPAN_A + k];
        }
        out.span_m_max
            .copy_from_slice(&s.envelopes[ENV_SPAN_M_MAX..ENV_SPAN_M_MAX + MAX_SPANS]);
        out.span_m_min
            .copy_from_slice(&s.envelopes[ENV_SPAN_M_MIN..ENV_SPAN_M_MIN + MAX_SPANS]);
        out.span_v_max
            .copy_from_slice(&s.envelopes[ENV_SPAN_V..ENV_SPAN_V + MAX_SPANS]);
        out.support_rotation_max
            .copy_from_slice(&s.envelopes[ENV_SUPPORT_ROT..ENV_SUPPORT_ROT + MAX_SUPPORTS]);
        for (k, mid) in model.midspans.iter().enumerate() {
            out.deck_w[k] = mid.dot(&s.x);
            out.deck_a[k] = mid.dot(&s.a);
        }
        out.car_a = car_acceleration(model, s);
        // The first vehicle's axles; positions are valid for any state the model produced.
        let axles = model.train.axles.iter().filter(|a| a.vehicle == 0).take(4);
        let mut c = Contact::default();
        for (h, axle) in axles.enumerate() {
            let x = s.front_x - axle.behind;
            if model
                .contact_into(x, s.speed, s.acceleration, s.time, true, &mut c)
                .is_err()
            {
                continue;
            }
            if h == 0 {
                out.rail_w_front = c.n.dot(&s.x);
                out.rail_a_front = c.n.dot(&s.a);
            }
            // Axle h of the first vehicle is the train's axle h.
            out.contact_force[h] =
                hertz_force(model, s, h, &c).unwrap_or_else(|| contact_force(model, s, axle, &c));
        }
        out.separations = s.separations as f64;
        out.airborne_time = s.airborne_time;
        out
    }

    pub fn state(&self) -> State {
        let mut state = self.state.clone();
        // The deck in its modes keeps q̇, not v (a step does not need it): v = Φ q̇ here.
        if let Some(md) = &self.modal_deck {
            md.velocities(&state.modal, &mut state.v);
        }
        state
    }

    pub fn restore(&mut self, state: &State) -> Result<(), StateError> {
        let n = self.model.n();
        if state.x.len() != n || state.v.len() != n || state.a.len() != n {
            return Err(StateError::WrongSize {
                expected: state.x.len(),
                found: n,
            });
        }
        let modal = self.modal_deck.as_ref().map_or(0, |md| 3 * md.modes());
        if state.modal.len() != modal {
            return Err(StateError::Malformed(format!(
                "{} values of the deck's modal state where this model has {modal}",
                state.modal.len()
            )));
        }
        self.state = state.clone();
        Ok(())
    }

    /// Puts the deck, at rest, in its natural mode `mode` (0: the lowest, of the deck alone)
    /// scaled to the largest deflection `amplitude` [m], with the acceleration −ω² x that
    /// mode has, everything else untouched: the start of a free decay (validation of the
    /// damping). Returns the mode's frequency [Hz].
    pub fn start_in_deck_mode(&mut self, mode: usize, amplitude: f64) -> Result<f64, String> {
        let deck = &self.model.deck;
        let modes = deck.all_modes()?;
        let (omega, phi, _, _) = &*modes;
        let w = *omega.get(mode).ok_or("no such deck mode")?;
        let f = deck.first_dof;
        let peak = (deck.y_dofs.iter())
            .map(|&d| phi[(d - f, mode)].abs())
            .fold(0.0, f64::max);
        let scale = if peak > 0.0 { amplitude / peak } else { 0.0 };
        for i in 0..deck.n_dofs {
            let x = scale * phi[(i, mode)];
            self.state.x[f + i] = x;
            self.state.v[f + i] = 0.0;
            self.state.a[f + i] = -w * w * x;
        }
        if let Some(md) = &self.modal_deck {
            self.state.modal = md
                .in_mode(mode, scale)
                .ok_or("the mode is above those the deck keeps in its modal integration")?;
        }
        Ok(w / (2.0 * std::f64::consts::PI))
    }

    /// The deck's first natural frequencies [Hz], lowest first.
    pub fn deck_frequencies(&self) -> &[f64] {
        &self.model.frequencies_hz
    }

    /// Stored values of the track factor, and forward paths computed so far for the DOFs
    /// under the wheels (for the benchmark's accounting).
    pub fn solver_stats(&self) -> (usize, u64) {
        self.solvers.last().map_or((0, 0), |s| {
            (
                s.solver.factor_len(),
                self.solvers.iter().map(|s| s.solver.path_solves).sum(),
            )
        })
    }

    /// The floor of a step: one sparse solve with the track factor plus the M and C products
    /// (for the benchmark). Does not change the state.
    pub fn floor_step(&mut self) -> Result<f64, StepError> {
        let dt = self.model.params.dt;
        let i = self.solver_for(dt)?;
        let n = self.model.n();
        let mut y = vec![0.0; n];
        let contacts =
            self.model
                .contacts(self.state.front_x, self.state.speed, 0.0, self.state.time)?;
        self.model.mass_damping_mul_add(
            &contacts,
            &self.state.x,
            &self.state.v,
            &mut self.scratch.uw,
            &mut y,
        );
        let n_t = self.model.n_t;
        self.solvers[i].solver.solve_track(&mut y[..n_t]);
        Ok(y[0])
    }
}

/// Adds a step length's solver to `cache` and returns its index. Two step lengths are enough:
/// the regular one and a final partial one; the older goes.
fn keep_two<T>(cache: &mut Vec<T>, entry: T) -> usize {
    if cache.len() >= 2 {
        cache.remove(0);
    }
    cache.push(entry);
    cache.len() - 1
}

/// How many Newmark steps integrate a span of time: the fewest no longer than dt.
fn newmark_steps(span: f64, dt: f64) -> f64 {
    ((span / dt) * (1.0 - 1e-12)).ceil().max(1.0)
}

/// The length of the Newmark steps that [`System::advance_to`] takes over a span of time (a
/// communication step): dt when the span is a whole number of dt, else shorter.
pub fn newmark_step(span: f64, dt: f64) -> f64 {
    canonical_step(span / newmark_steps(span, dt), dt)
}

/// h snapped to a grid of dt/2³² so that the same communication step always gets the same
/// factor, whatever rounding produced it (bit-identical reruns and restores).
fn canonical_step(h: f64, dt: f64) -> f64 {
    if h >= dt * (1.0 - 1e-9) {
        return dt;
    }
    let grid = dt / 4_294_967_296.0;
    ((h / grid).round() * grid).max(grid)
}

/// One Newmark step to time `t`.
fn step(
    model: &Model,
    s: &mut State,
    solver: &mut StepSolver,
    scratch: &mut Scratch,
    events: &mut Vec<ContactEvent>,
    t: f64,
) -> Result<(), StepError> {
    let nm = solver.newmark;
    let h = nm.h;
    let accel = move_train(s, h);
    let Scratch {
        ym,
        yc,
        uw,
        rhs,
        contacts,
        wheels,
        ..
    } = scratch;
    model.contacts_into(s.front_x, s.speed, accel, t, true, contacts)?;
    nm.predictors(&s.x, &s.v, &s.a, ym, yc);
    model.forces(contacts, true, rhs);
    model.mass_damping_mul_add(contacts, ym, yc, uw, rhs);
    model.convective_mul_add(contacts, yc, rhs);
    let mut hertz_step = None;
    if let Some(hz) = &model.hertz {
        let (gaps, axles) = model.gaps(hz, contacts);
        // Newton starts from the old state's compressions at the new contact points.
        let mut delta = model.compressions(&gaps, &s.x);
        solver
            .solver
            .solve_hertz(&gaps, &hz.law, &mut delta, rhs)
            .map_err(|e| StepError::ContactNotConverged {
                t,
                axle: axles.get(e.axle).map_or(0, |a| a + 1),
                residual: e.residual,
                iterations: e.iterations,
            })?;
        hertz_step = Some((delta, axles));
    } else {
        let couplings = model.couplings(contacts, Some(&nm));
        solver
            .solver
            .solve(&couplings, rhs)
            .map_err(|why| StepError::Numerical { t, why })?;
    }
    if rhs.iter().any(|v| !v.is_finite()) {
        return Err(StepError::Numerical {
            t,
            why: "the solution is not finite".into(),
        });
    }
    nm.correct(rhs, &mut s.x, &mut s.v, &mut s.a);
    s.time = t;
    update_envelopes(model, s, contacts, wheels);
    if let Some((delta, axles)) = hertz_step {
        for (d, i) in delta.into_iter().zip(axles) {
            let in_air = d <= 0.0;
            if in_air {
                s.airborne_time += h;
            }
            if in_air != s.airborne[i] {
                s.airborne[i] = in_air;
                if in_air {
                    s.separations += 1;
                }
                if events.len() < EVENTS_KEPT {
                    events.push(ContactEvent {
                        t,
                        axle: i + 1,
                        x: s.front_x - model.train.axles[i].behind,
                        left: in_air,
                    });
                }
            }
        }
    }
    Ok(())
}

/// The deck carries nothing but moving loads: the direct track, no vehicle DOFs, no mass,
/// spring or damper at any axle, no Hertz wheel. Then the deck's DOFs are the whole system
/// and it may be integrated in its own modes (`ModalDeck`).
fn moving_loads_only(track: Option<&Track>, train: &Train, contact: ContactModel) -> bool {
    track.is_none()
        && train.n_dofs() == 0
        && contact != ContactModel::Hertz
        && (train.axles.iter()).all(|a| a.m == 0.0 && a.k == 0.0 && a.c == 0.0 && a.b.is_empty())
}

/// Vehicles (masses, springs, dampers at the axles) ride on the deck in its own modes where
/// the deck carries them directly (the direct track), on the rigid contact, and the deck is
/// small enough for its dense flexibility over a step (`ModalContactSolver`).
fn vehicles_on_modes(track: Option<&Track>, deck: &Deck, contact: ContactModel) -> bool {
    track.is_none() && contact != ContactModel::Hertz && deck.n_dofs <= VEHICLES_MAX_DOFS
}

/// Moves the train over a step of length `h` and returns its acceleration at the step's end.
/// Constant acceleration over the step; the train stops, never reverses.
fn move_train(s: &mut State, h: f64) -> f64 {
    let accel = s.acceleration;
    let v_end = s.speed + accel * h;
    if v_end >= 0.0 {
        s.front_x += s.speed * h + 0.5 * accel * h * h;
        s.speed = v_end;
    } else {
        s.front_x += s.speed * s.speed / (2.0 * -accel);
        s.speed = 0.0;
    }
    if s.speed > 0.0 { accel } else { 0.0 }
}

/// One step of the deck in its own modes (`ModalDeck`): the train moves as in `step`, the
/// loads at the step's end drive the kept modes, the deck's DOFs follow from them.
fn modal_step(
    model: &Model,
    md: &mut ModalDeck,
    s: &mut State,
    nm: &Newmark,
    scratch: &mut Scratch,
    t: f64,
) -> Result<(), StepError> {
    let accel = move_train(s, nm.h);
    let Scratch {
        ym,
        rhs,
        contacts,
        wheels,
        ..
    } = scratch;
    model.contacts_into(s.front_x, s.speed, accel, t, false, contacts)?;
    model.forces(contacts, true, rhs);
    md.step(nm, rhs, &mut s.modal, &mut s.x, &mut s.a, None, ym);
    if s.x.iter().any(|v| !v.is_finite()) {
        return Err(StepError::Numerical {
            t,
            why: "the solution is not finite".into(),
        });
    }
    s.time = t;
    update_envelopes(model, s, contacts, wheels);
    Ok(())
}

/// One step of vehicles on the deck in its own modes (`ModalContactSolver`): the right-hand
/// side as in `step` but for the deck's own M and C (the modes carry them), the couplings
/// solved against the deck's flexibility over the step, which gives the load on the deck at
/// the step's end; the modal step turns that load into the deck's motion, and the vehicles
/// take their Newmark update.
fn modal_vehicle_step(
    model: &Model,
    md: &mut ModalDeck,
    solver: &ModalStepSolver,
    s: &mut State,
    scratch: &mut Scratch,
    t: f64,
) -> Result<(), StepError> {
    let nm = solver.newmark;
    let accel = move_train(s, nm.h);
    let Scratch {
        ym,
        yc,
        rhs,
        contacts,
        work,
        capacitance,
        wheels,
        ..
    } = scratch;
    model.contacts_into(s.front_x, s.speed, accel, t, true, contacts)?;
    nm.predictors(&s.x, &s.v, &s.a, ym, yc);
    model.forces(contacts, true, rhs);
    model.vehicles_mul_add(contacts, ym, yc, rhs);
    model.convective_mul_add(contacts, yc, rhs);
    let couplings = model.couplings(contacts, Some(&nm));
    solver
        .solver
        .solve(
            &couplings,
            |dofs, x0| md.free_response(&nm, &s.modal, dofs, work, x0),
            rhs,
            capacitance,
        )
        .map_err(|why| StepError::Numerical { t, why })?;
    if rhs.iter().any(|v| !v.is_finite()) {
        return Err(StepError::Numerical {
            t,
            why: "the solution is not finite".into(),
        });
    }
    let n_t = model.n_t;
    let (xt, xv) = s.x.split_at_mut(n_t);
    let (vt, vv) = s.v.split_at_mut(n_t);
    let (at, av) = s.a.split_at_mut(n_t);
    md.step(&nm, &rhs[..n_t], &mut s.modal, xt, at, Some(vt), work);
    nm.correct(&rhs[n_t..], xv, vv, av);
    s.time = t;
    update_envelopes(model, s, contacts, wheels);
    Ok(())
}

/// Static equilibrium with the Hertz contact: the rigid one with each wheel lowered by its
/// compression under its own contact force, δ_h = (Q_h/C_H)^{2/3}, found by fixed-point
/// iteration (Q_h changes with δ_h only through k_p δ_h, a contraction of ~1e-3 for the
/// seed's car); then the wheels become DOFs, at the rail plus irregularity plus δ_h.
fn hertz_statics(
    model: &mut Model,
    contacts: &mut [Contact],
    statics: &mut ContactSolver,
    mut x: Vec<f64>,
) -> Result<(Vec<f64>, Hertz), BuildError> {
    let law = HertzLaw::new(&model.params);
    let n = model.n();
    let base: Vec<f64> = contacts.iter().map(|c| c.r).collect();
    let mut shift = vec![0.0; contacts.len()];
    let suspended: Vec<bool> = model.train.axles.iter().map(|a| !a.b.is_empty()).collect();
    for _ in 0..100 {
        let probe = State {
            time: 0.0,
            front_x: 0.0,
            speed: 0.0,
            acceleration: 0.0,
            envelopes: initial_envelopes(),
            x: x.clone(),
            v: vec![0.0; n],
            a: vec![0.0; n],
            airborne: Vec::new(),
            separations: 0,
            airborne_time: 0.0,
            modal: Vec::new(),
        };
        let next: Vec<f64> = model
            .train
            .axles
            .iter()
            .zip(contacts.iter())
            .zip(&suspended)
            .map(|((axle, c), &on)| {
                if on {
                    law.static_compression(contact_force(model, &probe, axle, c))
                } else {
                    0.0
                }
            })
            .collect();
        let change = next
            .iter()
            .zip(&shift)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        let size = next.iter().fold(0.0, |m: f64, d| m.max(d.abs()));
        shift = next;
        for ((c, r), d) in contacts.iter_mut().zip(&base).zip(&shift) {
            c.r = r + d;
        }
        model.forces(contacts, false, &mut x);
        statics
            .solve(&model.couplings(contacts, None), &mut x)
            .map_err(BuildError::Numerical)?;
        if change <= 1e-14 * size {
            break;
        }
    }
    let (train, wheels, remap) = with_wheels(&model.train);
    let n_t = model.n_t;
    let mut hx = vec![0.0; n_t + train.n_dofs()];
    hx[..n_t].copy_from_slice(&x[..n_t]);
    for (old, &new) in remap.iter().enumerate() {
        hx[n_t + new] = x[n_t + old];
    }
    for ((w, c), r) in wheels.iter().zip(contacts.iter_mut()).zip(base) {
        if let Some(w) = w {
            hx[n_t + w] = c.n.dot(&x) + c.r; // r includes δ_h
        }
        c.r = r;
    }
    model.train = train;
    Ok((hx, Hertz { law, wheels }))
}

/// Car-body acceleration of the first vehicle that has a body (0 for a train of axle loads).
fn car_acceleration(model: &Model, s: &State) -> f64 {
    let body = (model.train.blocks.iter()).find_map(|b| b.body.map(|i| b.offset + i));
    body.map_or(0.0, |d| s.a[model.n_t + d])
}

/// Wheel–rail force of one axle: weight of the wheelset + suspension force − wheelset inertia
/// (+ the lateral terms when on), recovered from the solution.
/// Hertz contact force of axle `i` [N]; None with the rigid contact or for an axle load.
fn hertz_force(model: &Model, s: &State, i: usize, c: &Contact) -> Option<f64> {
    let hz = model.hertz.as_ref()?;
    let w = hz.wheels.get(i).copied().flatten()?;
    Some(hz.law.force(s.x[model.n_t + w] - c.n.dot(&s.x) - c.r))
}

fn contact_force(model: &Model, s: &State, axle: &super::vehicle::Axle, c: &Contact) -> f64 {
    if axle.m == 0.0 && axle.b.is_empty() {
        // An axle load: no suspension, no inertia (what the sum below gives for it, bit for
        // bit, without the wheel's kinematics).
        return axle.load + c.lateral;
    }
    let n_t = model.n_t;
    let (v, a) = (c.speed, c.accel);
    let y_w = c.n.dot(&s.x) + c.r;
    let v_w = c.n.dot(&s.v) + v * c.dn.dot(&s.x) + c.r_dot;
    let a_w = c.n.dot(&s.a)
        + 2.0 * v * c.dn.dot(&s.v)
        + v * v * c.ddn.dot(&s.x)
        + a * c.dn.dot(&s.x)
        + c.r_ddot;
    let by: f64 = axle.b.iter().map(|&(d, v)| v * s.x[n_t + d]).sum();
    let bv: f64 = axle.b.iter().map(|&(d, v)| v * s.v[n_t + d]).sum();
    let suspension = if axle.b.is_empty() {
        0.0
    } else {
        axle.k * (by - y_w) + axle.c * (bv - v_w)
    };
    axle.load + suspension - axle.m * a_w + c.lateral
}

/// Updates the running envelopes with the state `s`, whose axles stand at `contacts`.
fn update_envelopes(model: &Model, s: &mut State, contacts: &[Contact], wheels: &mut WheelLoads) {
    let car_a = car_acceleration(model, s);
    let n_t = model.n_t;
    let mut train_car_a = s.envelopes[ENV_TRAIN_CAR_A];
    for b in &model.train.blocks {
        if let Some(i) = b.body {
            train_car_a = train_car_a.max(s.a[n_t + b.offset + i].abs());
        }
    }
    let (mut f_min, mut f_max, mut unloading) = (
        s.envelopes[ENV_FORCE_MIN],
        s.envelopes[ENV_FORCE_MAX],
        s.envelopes[ENV_UNLOADING],
    );
    let direct = model.track.is_none();
    let wheel_loads = &mut wheels.at;
    wheel_loads.clear();
    for (i, (axle, c)) in model.train.axles.iter().zip(contacts).enumerate() {
        let q = hertz_force(model, s, i, c).unwrap_or_else(|| contact_force(model, s, axle, c));
        if direct && c.n.len > 0 {
            wheel_loads.push((s.front_x - axle.behind, q));
        }
        f_min = f_min.min(q);
        f_max = f_max.max(q);
        if axle.static_load != 0.0 {
            unloading = unloading.max((axle.static_load - q) / axle.static_load);
        }
    }
    let e = &mut s.envelopes;
    e[ENV_TRAIN_CAR_A] = train_car_a;
    e[ENV_FORCE_MIN] = f_min;
    e[ENV_FORCE_MAX] = f_max;
    e[ENV_UNLOADING] = unloading;
    [e[ENV_DECK_W], e[ENV_DECK_A]] = abs_max(
        [e[ENV_DECK_W], e[ENV_DECK_A]],
        &model.deck.y_dofs,
        [&s.x, &s.a],
    );
    for (k, dofs) in model.span_dofs.iter().enumerate() {
        [e[ENV_SPAN_W + k], e[ENV_SPAN_A + k]] =
            abs_max([e[ENV_SPAN_W + k], e[ENV_SPAN_A + k]], dofs, [&s.x, &s.a]);
    }
    // The middle of a span with an odd number of elements is not a node: it counts too, so
    // that a span's envelope bounds its `deck_w[k]`.
    for (k, mid) in model.midspans.iter().enumerate() {
        e[ENV_SPAN_W + k] = e[ENV_SPAN_W + k].max(mid.dot(&s.x).abs());
        e[ENV_SPAN_A + k] = e[ENV_SPAN_A + k].max(mid.dot(&s.a).abs());
    }
    match &model.track {
        Some(track) => {
            for &d in &track.rail_y_dofs {
                e[ENV_RAIL_W] = e[ENV_RAIL_W].max(s.x[d].abs());
            }
        }
        None => {
            if let Some(axle) = model.train.axles.first()
                && let Some(n) = model.carrier_shape(s.front_x - axle.behind)
            {
                e[ENV_RAIL_W] = e[ENV_RAIL_W].max(n.dot(&s.x).abs());
            }
        }
    }
    e[ENV_CAR_A] = e[ENV_CAR_A].max(car_a.abs());
    update_load_effects(model, s, &wheels.at, &mut wheels.on);
}

/// The running maxima `m` of |x[d]| and of |a[d]| taken on over `dofs`, in four chains each
/// (a set's maximum is the same in any order; f64::max passes over NaN either way).
fn abs_max(m: [f64; 2], dofs: &[usize], [x, a]: [&[f64]; 2]) -> [f64; 2] {
    let (mut mx, mut ma) = ([m[0]; 4], [m[1]; 4]);
    let mut chunks = dofs.chunks_exact(4);
    for c in &mut chunks {
        for l in 0..4 {
            mx[l] = mx[l].max(x[c[l]].abs());
            ma[l] = ma[l].max(a[c[l]].abs());
        }
    }
    for &d in chunks.remainder() {
        mx[0] = mx[0].max(x[d].abs());
        ma[0] = ma[0].max(a[d].abs());
    }
    let total = |m: [f64; 4]| m[0].max(m[1]).max(m[2].max(m[3]));
    [total(mx), total(ma)]
}

/// Bending moment and shear at both ends of every deck element of a reported span, from its
/// end forces f = K_e u + M_e ü − Σ N_eᵀ P (the loads of the sleepers, or of the wheels on a
/// direct track, that rest on it), and the kink at every support. Sagging positive: with y
/// downward, M(0) = f₁ and M(l) = −f₃ (docs/model.md).
fn update_load_effects(
    model: &Model,
    s: &mut State,
    wheel_loads: &[(f64, f64)],
    on: &mut Vec<(usize, f64, f64)>,
) {
    let le = &model.load_effects;
    let mesh = &model.deck.mesh;
    let read = |dofs: &[Option<usize>; 4], x: &[f64]| dofs.map(|d| d.map_or(0.0, |d| x[d]));
    // Each wheel on the element it stands on (the elements ascend in x), in the wheels' order.
    on.clear();
    on.extend(wheel_loads.iter().filter_map(|&(x, q)| {
        // The mesh element under x, if it is on a reported span.
        let j = mesh.index_at(x)?;
        let k = le.of_element[j]?;
        let el = &mesh.elements[j];
        (x < el.x0 + el.l).then_some((k, x, q))
    }));
    // Stable: wheels on one element keep their order (and the sums their bits).
    on.sort_by_key(|w| w.0);
    let mut next = 0;
    for (index, ee) in le.elements.iter().enumerate() {
        let el = &mesh.elements[ee.element];
        let (u, a) = (read(&el.dofs, &s.x), read(&el.dofs, &s.a));
        // f[r] = Σ_c (K[r][c] u[c] + M[r][c] ü[c]), summed in c's order from −0 as
        // `Iterator::sum` does, a column at a time.
        let mut f = [-0.0; 4];
        for ((k_c, m_c), (u_c, a_c)) in (ee.k.iter().zip(&ee.m)).zip(u.iter().zip(&a)) {
            for ((f, k), m) in f.iter_mut().zip(k_c).zip(m_c) {
                *f += k * u_c + m * a_c;
            }
        }
        if let Some(track) = &model.track {
            let v = read(&el.dofs, &s.v);
            for &(i, n) in &ee.sleepers {
                let sl = &track.sleepers[i];
                let nu: f64 = (0..4).map(|c| n[c] * u[c]).sum();
                let nv: f64 = (0..4).map(|c| n[c] * v[c]).sum();
                let load =
                    model.params.k_sb * (s.x[sl.dof] - nu) + model.params.c_sb * (s.v[sl.dof] - nv);
                for c in 0..4 {
                    f[c] -= n[c] * load;
                }
            }
        }
        while next < on.len() && on[next].0 == index {
            let (_, x, q) = on[next];
            let n = beam::shape((x - el.x0) / el.l, el.l);
            for c in 0..4 {
                f[c] -= n[c] * q;
            }
            next += 1;
        }
        let e = &mut s.envelopes;
        let k = ee.span;
        for m in [f[1], -f[3]] {
            e[ENV_SPAN_M_MAX + k] = e[ENV_SPAN_M_MAX + k].max(m);
            e[ENV_SPAN_M_MIN + k] = e[ENV_SPAN_M_MIN + k].min(m);
        }
        e[ENV_SPAN_V + k] = e[ENV_SPAN_V + k].max(f[0].abs()).max(f[2].abs());
    }
    for (j, &(l, r)) in le.supports.iter().enumerate() {
        let theta = |d: Option<usize>| d.map_or(0.0, |d| s.x[d]);
        let kink = match (l, r) {
            (Some(a), Some(b)) if a == b => 0.0,
            _ => (theta(r) - theta(l)).abs(),
        };
        let e = &mut s.envelopes[ENV_SUPPORT_ROT + j];
        *e = e.max(kink);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::train::crossing_time;
    use crate::model::{Roughness, TrackModel, VehicleModel};

    /// The deck in its own modes (kept to 2 f_max, the rest statically) against the nodal
    /// formulation of the same modal damping (every mode, the dense C of `ModalDamping`),
    /// on a crossing that excites modes above the second: HSLM-A1 at 168 km/h over three
    /// continuous 30 m spans (f1 = 3 Hz). The nodal run keeps every mode of the mesh, so it is
    /// the reference for what the static treatment of the modes above 2 f_max leaves out of
    /// deflections, moments, shears and rotations (within 0.5 %, 2 % for the shear). Not of
    /// the accelerations: the nodal run's also carry the mesh's modes above 2 f_max = 60 Hz,
    /// resolved by fewer than five steps a period (2–5 % here); validation 2
    /// (tests/validation_modal_superposition.rs) checks them against modes to 30 Hz.
    #[test]
    fn the_deck_in_its_modes_matches_the_nodal_modal_damping() {
        let p = Parameters {
            vehicle_model: VehicleModel::MovingForce,
            train: "hslm_a1".into(),
            speed: 168.0,
            ..three_30m_spans()
        };
        let (fast, a, b) = modal_and_nodal(&p);
        assert!(fast.modal_deck.is_some(), "moving loads on a direct track");
        deck_effects_agree("", &a, &b);
    }

    /// The direct track on three continuous 30 m spans, f1 = 3 Hz, 1 m elements, ξ_b = 1 % on
    /// every mode (`damping_model` modal), the assessment's step, 10 m approaches.
    fn three_30m_spans() -> Parameters {
        let (l, m, f1) = (30.0, 1.5e4, 3.0);
        let ei = (2.0 * l * l * f1 / std::f64::consts::PI).powi(2) * m;
        Parameters {
            track_model: TrackModel::Direct,
            spans: vec![l; 3],
            continuous: true,
            e_b: 40.0e9,
            i_be: ei / 40.0e9,
            m_be: m,
            xi_b: 0.01,
            l_be: 1.0,
            approach_length: 10.0,
            damping_model: DampingModel::Modal,
            dt: 1.0 / 300.0,
            ..Parameters::default()
        }
    }

    /// The same crossing with the deck in its own modes (`System::new`) and in the nodal
    /// formulation of the same damping (`System::new_nodal`), each run to its natural stop:
    /// the first system, and the two systems' outputs.
    fn modal_and_nodal(p: &Parameters) -> (System, Outputs, Outputs) {
        let mut fast = System::new(p.clone()).expect("model");
        let mut nodal = System::new_nodal(p.clone()).expect("model");
        assert!(nodal.modal_deck.is_none());
        let stop = crossing_time(p);
        fast.advance_to(stop).expect("fast");
        nodal.advance_to(stop).expect("nodal");
        let (a, b) = (fast.outputs(), nodal.outputs());
        (fast, a, b)
    }

    /// `x` (modes) within `tol` of `y` (nodal), relatively; `case` names the run.
    fn agrees(case: &str, what: &str, x: f64, y: f64, tol: f64) {
        let e = (x - y) / y;
        eprintln!("{case}{what}: modes {x:.6e}, nodal {y:.6e} ({e:+.2e})");
        assert!(e.abs() < tol, "{case}{what}: {x} vs {y}");
    }

    /// What the deck carries over three spans, modes against nodal: deflections, moments and
    /// end rotations within 0.5 %, shears within 2 %.
    fn deck_effects_agree(case: &str, a: &Outputs, b: &Outputs) {
        agrees(case, "deck_w_max", a.deck_w_max, b.deck_w_max, 0.005);
        for k in 0..3 {
            agrees(case, "span_w_max", a.span_w_max[k], b.span_w_max[k], 0.005);
            agrees(case, "span_m_max", a.span_m_max[k], b.span_m_max[k], 0.005);
            agrees(case, "span_m_min", a.span_m_min[k], b.span_m_min[k], 0.005);
            agrees(case, "span_v_max", a.span_v_max[k], b.span_v_max[k], 0.02);
        }
        for j in [0, 3] {
            let (x, y) = (a.support_rotation_max[j], b.support_rotation_max[j]);
            agrees(case, "support_rotation_max", x, y, 0.005);
        }
    }

    /// Vehicles on the deck in its own modes (`modal_vehicle_step`) against the nodal
    /// formulation of the same modal damping, which keeps every mode of the mesh: ICE 3 (eight
    /// 10-DOF cars) at 200 km/h over three continuous 30 m spans (f1 = 3 Hz), on a smooth and
    /// on a rough track. What the deck carries within 0.5 % (2 % for the shear, as for moving
    /// loads above); what the cars feel within 1 %: car-body accelerations and contact forces
    /// (measured: 4e-4 at most, 3e-3 for the shear). Not the deck's accelerations, for the
    /// reason the test above gives.
    #[test]
    fn vehicles_on_the_deck_in_its_modes_match_the_nodal_modal_damping() {
        for roughness in [Roughness::Smooth, Roughness::GermanLow] {
            let p = Parameters {
                train: "ice3_velaro_e".into(),
                speed: 200.0,
                roughness,
                ..three_30m_spans()
            };
            let (fast, a, b) = modal_and_nodal(&p);
            assert!(
                (fast.modal_deck.as_ref()).is_some_and(ModalDeck::carries_vehicles),
                "cars on a direct track"
            );
            let case = format!("{roughness:?} ");
            deck_effects_agree(&case, &a, &b);
            agrees(&case, "car_a_max", a.car_a_max, b.car_a_max, 0.01);
            let (x, y) = (a.train_car_a_max, b.train_car_a_max);
            agrees(&case, "train_car_a_max", x, y, 0.01);
            let (x, y) = (a.contact_force_min, b.contact_force_min);
            agrees(&case, "contact_force_min", x, y, 0.01);
            let (x, y) = (a.contact_force_max, b.contact_force_max);
            agrees(&case, "contact_force_max", x, y, 0.01);
        }
    }

    /// The modal state travels with the rest: saved, restored into a fresh system and run on,
    /// the deck in its modes continues bit for bit; a state without it is refused.
    #[test]
    fn the_modal_state_is_saved_and_restored() {
        for vehicle_model in [VehicleModel::MovingForce, VehicleModel::Car10Dof] {
            modal_state_saved_and_restored(vehicle_model);
        }
    }

    fn modal_state_saved_and_restored(vehicle_model: VehicleModel) {
        let p = Parameters {
            vehicle_model,
            track_model: TrackModel::Direct,
            spans: vec![20.0, 25.0],
            l_be: 1.0,
            damping_model: DampingModel::Modal,
            approach_length: 5.0,
            ..Parameters::default()
        };
        let mut a = System::new(p.clone()).expect("model");
        a.advance_to(0.4).expect("step");
        let saved = State::from_bytes(&a.state().to_bytes()).expect("state");
        assert!(!saved.modal.is_empty());
        a.advance_to(0.8).expect("step");
        let mut b = System::new(p).expect("model");
        b.restore(&saved).expect("restore");
        b.advance_to(0.8).expect("step");
        assert_eq!(a.state().to_bytes(), b.state().to_bytes());
        let mut without = saved.clone();
        without.modal.clear();
        assert!(b.restore(&without).is_err());
    }
}
