//! The closed loop's state as one value, [`LoopState`], and its rate, [`LoopRate`], with the one
//! arithmetic every integrator uses (RK4, the error-controlled pairs and ROS34PW2).
//!
//! What evolves in the closed loop between two evaluations of the law:
//!
//! | part | what | integrated | in the FMU state |
//! | --- | --- | --- | --- |
//! | `plant` | the platforms' inertial state ([`PlantState`]) | yes | [`STATE_LEN`] words |
//! | `memory` | the control law's memory ([`LawMemory`]: none, or super-twisting's integrator) | yes, continuous control; at the samples when sampled | its law's words |
//! | `actuators` | the winch drives ([`Drives`], `winch.model` = 1; all zero otherwise) | yes | [`DRIVE_WORDS`] |
//! | `controller` | the feasible allocation's warm start ([`ControllerState`]) | no: moved by the evaluations | [`CONTROLLER_STATE_WORDS`] |
//!
//! A new piece of state (contact, a governor's filter, a predictor) is a field here, its terms in
//! the arithmetic below and its words in [`LoopState::write_words`] and [`LoopState::read_words`]:
//! the integrators and the FMU state follow.
//!
//! Inside the integrators the actuators' part is generic ([`Actuators`]): [`Drives`] with
//! drives, the empty `Ideal` without, so that the ideal robot's steps carry nothing for them.
//! Each part keeps the arithmetic it had when the parts travelled apart (the plant's increments
//! are summed before they are scaled, the memory's and the drives' are added one by one), so
//! that the results are bit for bit those of before.

use super::drive::Actuators;
use super::StepError;
use crate::control::{ControllerState, LawId, LawMemory, CONTROLLER_STATE_WORDS};
use crate::plant::winch::{Drives, DRIVE_WORDS};
use crate::plant::{PlantState, StateVector, STATE_LEN};

/// The closed loop's state at one instant: the platforms, the law's memory, the actuators
/// (`A`: the drives by default, module doc) and the controller's warm start.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoopState<A = Drives> {
    /// The platforms' inertial state.
    pub plant: PlantState,
    /// The control law's memory.
    pub memory: LawMemory,
    /// The winch drives' state (all zero without drives, `winch.model` = 0).
    pub actuators: A,
    /// The controller's warm start: for a stored state, the one the outputs' evaluation
    /// started from (a restore repeats that evaluation bit for bit).
    pub controller: ControllerState,
}

/// A time derivative of the integrated parts of a [`LoopState`]: a stage's rates, an
/// increment or an error estimate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct LoopRate<A> {
    /// The platforms' state derivative.
    pub plant: StateVector,
    /// The law memory's rate.
    pub memory: LawMemory,
    /// The actuators' rate.
    pub actuators: A,
}

// the arithmetic is the integrators' (module crate::sim), whose actuators' trait is theirs
#[allow(private_bounds)]
impl<A: Actuators> LoopRate<A> {
    /// A rate of nothing, for a loop whose law keeps memories shaped like `memory`.
    #[inline(always)]
    pub(super) fn zero(memory: &LawMemory) -> Self {
        Self {
            plant: StateVector::zeros(),
            memory: memory.zero(),
            actuators: A::zero(),
        }
    }

    /// The error estimate of an embedded pair, sum_j e_j k_j over the stages `k`, as its
    /// largest component in the plant's units (m, m/s; NaN wins): the plant's directly, the
    /// memory's by the change its error makes to the plant's rates over the step `dt` (the
    /// memory is an acceleration: module [`crate::control`]), the drives' in their payouts and
    /// line speeds ([`Drives::amax`]). Divided by the tolerance and multiplied by `dt`, it is the
    /// step's error in tolerances.
    #[inline]
    pub(super) fn error_amax(k: &[Self], e: &[f64], dt: f64, radius: f64) -> f64 {
        let mut err = k[0].plant * e[0];
        for j in 1..k.len() {
            if e[j] != 0.0 {
                err += k[j].plant * e[j];
            }
        }
        let mut err_m = k[0].memory.zero();
        let mut err_d = A::zero();
        for j in 0..k.len() {
            if e[j] != 0.0 {
                err_m.add_scaled(e[j], &k[j].memory);
                err_d.add_scaled(e[j], &k[j].actuators);
            }
        }
        let (e, e_m) = (err.amax(), err_m.amax() * dt);
        let e = if e_m > e || e_m.is_nan() { e_m } else { e };
        let e_d = err_d.amax(radius);
        if e_d > e || e_d.is_nan() {
            e_d
        } else {
            e
        }
    }
}

#[allow(private_bounds)]
impl<A: Actuators> LoopState<A> {
    /// The state `self + h k` of an RK4 stage.
    #[inline(always)]
    pub(super) fn offset(&self, k: &LoopRate<A>, h: f64) -> Self {
        let mut next = *self;
        next.plant.x = self.plant.x + k.plant * h;
        next.memory.add_scaled(h, &k.memory);
        next.actuators.add_scaled(h, &k.actuators);
        next
    }

    /// RK4's step: self += dt / 6 (k1 + 2 k2 + 2 k3 + k4), the attitudes renormalized.
    #[inline(always)]
    pub(super) fn advance_rk4(&mut self, k: [&LoopRate<A>; 4], dt: f64) {
        let [k1, k2, k3, k4] = k;
        self.plant.x += (k1.plant + (k2.plant + k3.plant) * 2.0 + k4.plant) * (dt / 6.0);
        self.plant.normalize();
        for (r, w) in [(k1, 1.0), (k2, 2.0), (k3, 2.0), (k4, 1.0)] {
            self.memory.add_scaled(w * dt / 6.0, &r.memory);
        }
        for (r, w) in [(k1, 1.0), (k2, 2.0), (k3, 2.0), (k4, 1.0)] {
            self.actuators.add_scaled(w * dt / 6.0, &r.actuators);
        }
    }

    /// The input of an embedded pair's stage, `self + dt sum_j a_j k_j` over the earlier
    /// stages' rates `k` (the row `a` of the tableau; zero coefficients skipped).
    #[inline]
    pub(super) fn stage_input(&self, k: &[LoopRate<A>], a: &[f64], dt: f64) -> Self {
        let mut acc = k[0].plant * a[0];
        for j in 1..k.len() {
            if a[j] != 0.0 {
                acc += k[j].plant * a[j];
            }
        }
        let mut y = *self;
        y.plant.x = self.plant.x + acc * dt;
        for j in 0..k.len() {
            if a[j] != 0.0 {
                y.memory.add_scaled(a[j] * dt, &k[j].memory);
                y.actuators.add_scaled(a[j] * dt, &k[j].actuators);
            }
        }
        y
    }

    /// The new state of a method whose last stage is not it, `self + dt sum_j b_j k_j`, the
    /// actuators' tallies by the positive weights `tally` ([`Drives::add_split`]), the attitudes
    /// renormalized.
    #[inline]
    pub(super) fn solution(&self, k: &[LoopRate<A>], b: &[f64], tally: &[f64], dt: f64) -> Self {
        let mut acc = k[0].plant * b[0];
        for j in 1..k.len() {
            acc += k[j].plant * b[j];
        }
        let mut y = *self;
        y.plant.x = self.plant.x + acc * dt;
        y.plant.normalize();
        for j in 0..k.len() {
            y.memory.add_scaled(b[j] * dt, &k[j].memory);
            y.actuators
                .add_split(b[j] * dt, tally[j] * dt, &k[j].actuators);
        }
        y
    }

    /// Whether every integrated part is finite; the error names the first part that is not,
    /// at simulation time `time`.
    #[inline]
    pub(super) fn check_finite(&self, time: f64) -> Result<(), StepError> {
        let what = if !self.plant.is_finite() {
            "platform state"
        } else if !self.memory.is_finite() {
            "control law memory"
        } else if !self.actuators.is_finite() {
            "winch drives"
        } else {
            return Ok(());
        };
        Err(StepError::NonFiniteState { time, what })
    }

    /// The integrators' view of a stored state: its actuators as `A`.
    #[inline(always)]
    pub(super) fn load(stored: &LoopState) -> Self {
        Self {
            plant: stored.plant,
            memory: stored.memory,
            actuators: A::of(&stored.actuators),
            controller: stored.controller,
        }
    }

    /// Stores this state in `stored` (the actuators' part only where `A` has one).
    #[inline(always)]
    pub(super) fn store(self, stored: &mut LoopState) {
        stored.plant = self.plant;
        stored.memory = self.memory;
        self.actuators.store(&mut stored.actuators);
        stored.controller = self.controller;
    }
}

impl LoopState {
    /// The state's words in the FMU state (format 3), in the order of the module doc's table:
    /// the plant, the law's memory (its word count, then its words; the law is `control.law`
    /// among the saved parameters), the drives and the controller.
    pub fn write_words(&self, out: &mut Vec<f64>) {
        out.extend_from_slice(self.plant.x.as_slice());
        let memory = self.memory.encode();
        out.push(memory.len() as f64);
        out.extend_from_slice(&memory);
        out.extend_from_slice(&self.actuators.words());
        out.extend_from_slice(&self.controller.encode());
    }

    /// The state [`Self::write_words`] wrote of a loop running `law`, and the words after it;
    /// `Err` names what is impossible.
    pub fn read_words(words: &[f64], law: LawId) -> Result<(Self, &[f64]), String> {
        /// The next `N` words of `w`, which moves past them.
        fn take<const N: usize>(w: &mut &[f64], what: &str) -> Result<[f64; N], String> {
            let Some((head, tail)) = w.split_first_chunk::<N>() else {
                return Err(format!(
                    "the loop state ends in its {what}: {N} words wanted, {} left",
                    w.len()
                ));
            };
            *w = tail;
            Ok(*head)
        }
        let mut w = words;
        let plant: [f64; STATE_LEN] = take(&mut w, "platform state")?;
        let [count] = take(&mut w, "law memory's word count")?;
        let n = law.memory_words();
        if count != n as f64 {
            return Err(format!(
                "control law memory of {count} words; control law {} ({}) keeps {n}",
                law.code(),
                law.name(),
            ));
        }
        if w.len() < n {
            return Err(format!(
                "the loop state ends in its law memory: {n} words wanted, {} left",
                w.len()
            ));
        }
        let (memory, rest) = w.split_at(n);
        w = rest;
        let state = Self {
            plant: PlantState {
                x: StateVector::from_column_slice(&plant),
            },
            memory: LawMemory::decode(law, memory)?,
            actuators: Drives::from_words(&take(&mut w, "winch drives")?),
            controller: ControllerState::decode(&take(&mut w, "controller state")?)?,
        };
        Ok((state, w))
    }

    /// Words of the state of a loop running `law`.
    pub fn words(law: LawId) -> usize {
        STATE_LEN + 1 + law.memory_words() + DRIVE_WORDS + CONTROLLER_STATE_WORDS
    }
}
