//! The closed loop: plant, controller and its integrator, which sub-steps any communication
//! step.
//!
//! `solver.method` picks the integrator: one of the error-controlled pairs (Bogacki-Shampine
//! 3(2), the default, and Dormand-Prince 5(4), [`solver`]), or the fixed-step RK4. The pairs
//! choose each step from an estimate of its local
//! error, the largest absolute error on any component of the inertial state (m, m/s,
//! quaternion, rad/s) against `solver.tolerance`; steps end exactly on the end of each call (a
//! communication point) and on each control sample, and the step size carries over from one
//! call to the next. A step that the tolerance would shrink below [`solver::MIN_STEP`] is taken
//! at that floor and counted ([`StepReport::floor_steps`]), unless its stages straddle a kink
//! (the bounds that hold change within the step), which is resolved down to
//! [`solver::KINK_STEP`] at most once per [`solver::KINK_SPACING`]. The result depends on how a caller
//! chops time only within the tolerance.
//!
//! With `solver.method` = RK4, a call of length h takes n = ceil(h / solver.step) equal RK4
//! steps. The result does not depend on how a caller chops time when the chops are multiples
//! of the solver step. With `control.period` = 0 the control law is evaluated at every RK4 stage
//! (continuous control, as in the paper's Simulink model); with a period it is sampled at the
//! start of the first RK4 step at or after each multiple of the period and held (zero-order hold).
//!
//! The outputs of a call are evaluated at its end state with its inputs. When the next call
//! starts from the same inputs there (a trajectory stepped natively, or inputs a host left
//! alone), its first stage reuses them: the command with continuous control, the relative
//! coordinates with sampled control: what a fresh evaluation of the same state and inputs gives.

use crate::control::model::RotatorFrameModel;
use crate::control::{
    AllocationReport, Command, ControlLaw, Controller, ControllerError, ControllerState,
    TargetSample,
};
use crate::params::{Method, ParamError, Params, RK4_DEFAULT_STEP};
use crate::plant::kinematics::{Configuration, KinematicsError, Vector12, CABLES};
use crate::plant::{CableLoads, Plant, PlantState, RelativeState, StateVector};
use crate::rotator::{RotatorFrame, RotatorMotion, RotatorTrajectory};
use nalgebra::{Matrix3, Vector3};
use solver::{
    step_factor, Tableau, BS32, DP54, INITIAL_STEP, KINK_SPACING, KINK_STEP, MAX_STAGES, MIN_STEP,
};
use thiserror::Error;

mod outputs;
pub mod solver;
pub mod table;
pub use crate::control::Targets;
use outputs::blank_outputs;
pub use outputs::Outputs;

/// Why a step failed. The simulation's state is left as it was before the step.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum StepError {
    /// The step size is not a finite positive number.
    #[error("step size h = {0} must be finite and positive")]
    BadStepSize(f64),
    /// The step would take more internal steps than [`MAX_SUBSTEPS`] (minutes of computing in
    /// one call: the host would look hung).
    #[error("step size h = {h} s needs up to {substeps:.3e} solver steps of {dt} s (solver.step, or the floor of the error-controlled methods), more than {MAX_SUBSTEPS:.0e} in one call: take shorter communication steps")]
    TooLong {
        /// The step size (s).
        h: f64,
        /// The internal steps it needs.
        substeps: f64,
        /// The solver step (s): solver.step for RK4, the floor for the error-controlled methods.
        dt: f64,
    },
    /// An input is not finite.
    #[error("input {name} = {value} at t = {time} is not finite")]
    NonFiniteInput {
        /// Which input.
        name: &'static str,
        /// The value.
        value: f64,
        /// Simulation time (s).
        time: f64,
    },
    /// The geometry broke down during the step.
    #[error("at t = {time:.6} s: {source}")]
    Geometry {
        /// Simulation time (s).
        time: f64,
        /// What failed.
        source: KinematicsError,
    },
    /// The state became non-finite.
    #[error("the state became non-finite at t = {time:.6} s ({what})")]
    NonFiniteState {
        /// Simulation time (s).
        time: f64,
        /// Which part.
        what: &'static str,
    },
}

/// The most solver steps one call to [`Simulation::step`] takes (about a day of simulated time
/// at 1 ms, a few minutes of computing).
pub const MAX_SUBSTEPS: f64 = 1e8;

/// What happened to the cable tensions during one `step`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepReport {
    /// Solver steps taken (accepted ones for the error-controlled methods).
    pub substeps: u32,
    /// Steps an error-controlled method rejected and retried shorter.
    pub rejected: u32,
    /// Steps taken at the floor [`solver::MIN_STEP`] with an error estimate above the
    /// tolerance: the tolerance was not met there.
    pub floor_steps: u32,
    /// Control evaluations whose commanded tension was below tension_min, summed over cables.
    pub slack_count: u32,
    /// Control evaluations whose commanded tension was above tension_max, summed over cables.
    pub saturated_count: u32,
    /// Cables that went slack at any evaluation in the step.
    pub slack: [bool; CABLES],
    /// Cables that saturated at any evaluation in the step.
    pub saturated: [bool; CABLES],
    /// Control evaluations in the step where the feasible allocation's bounds bound.
    pub allocation_count: u32,
    /// The largest end-effector residual (force and moment norms, N and N m) over the step's
    /// evaluations.
    pub effector_residual: (f64, f64),
    /// Cables held at the lower bound at any evaluation in the step (bit i - 1 for cable i).
    pub at_lower: u16,
    /// Cables held at the upper bound at any evaluation in the step.
    pub at_upper: u16,
}

impl StepReport {
    fn record_allocation(&mut self, a: &AllocationReport) {
        if a.active {
            self.allocation_count += 1;
            self.at_lower |= a.at_lower;
            self.at_upper |= a.at_upper;
        }
        let (f, m) = self.effector_residual;
        self.effector_residual = (
            f.max(a.residual.effector_force),
            m.max(a.residual.effector_moment),
        );
    }

    fn record(&mut self, flags: &Clip) {
        for i in 0..CABLES {
            if flags.slack[i] {
                self.slack[i] = true;
                self.slack_count += 1;
            }
            if flags.saturated[i] {
                self.saturated[i] = true;
                self.saturated_count += 1;
            }
        }
    }

    /// Adds the evaluations of an accepted trial step.
    fn merge(&mut self, other: &StepReport) {
        for i in 0..CABLES {
            self.slack[i] |= other.slack[i];
            self.saturated[i] |= other.saturated[i];
        }
        self.slack_count += other.slack_count;
        self.saturated_count += other.saturated_count;
        self.allocation_count += other.allocation_count;
        self.at_lower |= other.at_lower;
        self.at_upper |= other.at_upper;
        let (f, m) = self.effector_residual;
        self.effector_residual = (
            f.max(other.effector_residual.0),
            m.max(other.effector_residual.1),
        );
    }

    /// True when a tension left [tension_min, tension_max] in this step.
    pub fn clipped(&self) -> bool {
        self.slack_count + self.saturated_count > 0
    }
}

/// The commanded tensions clipped to the limits, and which cables were clipped.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Clip {
    applied: Vector12,
    slack: [bool; CABLES],
    saturated: [bool; CABLES],
}

fn clip(cmd: &Vector12, min: f64, max: f64) -> Clip {
    let mut c = Clip {
        applied: *cmd,
        slack: [false; CABLES],
        saturated: [false; CABLES],
    };
    for i in 0..CABLES {
        if cmd[i] < min {
            c.applied[i] = min;
            c.slack[i] = true;
        } else if cmd[i] > max {
            c.applied[i] = max;
            c.saturated[i] = true;
        }
    }
    c
}

impl Clip {
    /// Which bounds hold at this evaluation, as bits: the clipped cables (low, high) and the
    /// bounds the feasible allocation held. Two evaluations with different patterns lie on
    /// either side of a kink of the closed loop.
    fn pattern(&self, a: &AllocationReport) -> u64 {
        let mut bits = 0u64;
        for i in 0..CABLES {
            bits |= u64::from(self.slack[i]) << i;
            bits |= u64::from(self.saturated[i]) << (CABLES + i);
        }
        if a.active {
            bits |= u64::from(a.at_lower) << (2 * CABLES);
            bits |= u64::from(a.at_upper) << (3 * CABLES);
        }
        bits
    }
}

/// The closed-loop simulation.
#[derive(Debug, Clone)]
pub struct Simulation {
    params: Params,
    plant: Plant,
    controller: Controller,
    state: PlantState,
    time: f64,
    /// Rounding error of `time` (compensated summation), so that many short steps and one long
    /// step reach the same time to the last bit.
    time_lo: f64,
    /// Index of the next controller sample when sampled (period > 0).
    next_sample: u64,
    /// The held command when sampled.
    held: Option<Command>,
    /// The controller's state after the outputs' evaluation (the warm start of the next).
    ctl: ControllerState,
    /// The controller's state the outputs' evaluation started from (what a snapshot keeps, so
    /// that a restore repeats that evaluation bit for bit).
    ctl_out: ControllerState,
    /// The command behind the outputs.
    last: Command,
    outputs: Outputs,
    /// The relative rotations behind `outputs.x` (at `state` and the rotator motion
    /// `outputs.rotator`), so that the next call can start from them.
    configuration: Configuration,
    /// The step an error-controlled method tries next (s); 0 before the first step.
    step_hint: f64,
}

/// Snapshot of everything that evolves, for FMU state save and restore.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimulationSnapshot {
    /// Simulation time (s).
    pub time: f64,
    /// Rounding error of `time`.
    pub time_lo: f64,
    /// Plant state vector.
    pub state: StateVector,
    /// Next controller sample index.
    pub next_sample: u64,
    /// Held command when sampled.
    pub held: Option<Command>,
    /// The controller's state (the feasible allocation's warm start) the outputs' evaluation
    /// started from.
    pub controller: ControllerState,
    /// The step an error-controlled method tries next (s); 0 before the first step.
    pub step_hint: f64,
}

impl Simulation {
    /// A simulation starting at `t0` with B and C at `params.initial`, at rest relative to the
    /// rotator, whose motion at `t0` is `rotator`.
    pub fn new(
        params: Params,
        t0: f64,
        rotator: &RotatorMotion,
        targets: &Targets,
    ) -> Result<Self, ParamError> {
        params.validate()?;
        let controller = Controller::new(&params).map_err(|e| match e {
            ControllerError::Kinematics(k) => ParamError::ZeroLengthCable(k),
            ControllerError::Allocation(a) => ParamError::Allocation(a.to_string()),
        })?;
        let frame = RotatorFrame::new(rotator);
        let state = PlantState::at_rest_relative(&params.initial, &frame);
        // replaced by the outputs' below
        let configuration = Configuration::from_coordinates(&params.initial);
        let mut sim = Self {
            plant: params.plant(),
            params,
            controller,
            state,
            time: t0,
            time_lo: 0.0,
            next_sample: 0,
            held: None,
            ctl: ControllerState::default(),
            ctl_out: ControllerState::default(),
            last: blank_command(),
            outputs: blank_outputs(t0),
            configuration,
            step_hint: 0.0,
        };
        if sim.params.control.period > 0.0 {
            sim.next_sample = (t0 / sim.params.control.period - 1e-9).ceil().max(0.0) as u64;
        }
        let target = targets.at(t0);
        let mut ctl = sim.ctl;
        let (cmd, relative) = sim
            .output_basis(&sim.state, t0, &None, &frame, &target, &mut ctl)
            .map_err(|e| ParamError::InitialState(e.to_string()))?;
        sim.write_outputs(&cmd, &relative.0, &frame, &target, None);
        sim.configuration = relative.1;
        sim.ctl = ctl;
        sim.last = cmd;
        Ok(sim)
    }

    /// The parameters.
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// The controller, with its gains.
    pub fn controller(&self) -> &Controller {
        &self.controller
    }

    /// Simulation time (s).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The plant's state.
    pub fn state(&self) -> &PlantState {
        &self.state
    }

    /// The outputs at the current time.
    pub fn outputs(&self) -> &Outputs {
        &self.outputs
    }

    /// Everything that evolves, for save and restore.
    pub fn snapshot(&self) -> SimulationSnapshot {
        SimulationSnapshot {
            time: self.time,
            time_lo: self.time_lo,
            state: self.state.x,
            next_sample: self.next_sample,
            held: self.held,
            controller: self.ctl_out,
            step_hint: self.step_hint,
        }
    }

    /// Restores a snapshot taken from a simulation with the same parameters, and recomputes
    /// the outputs with the given inputs.
    pub fn restore<R: RotatorTrajectory>(
        &mut self,
        snap: &SimulationSnapshot,
        rotator: &R,
        targets: &Targets,
    ) -> Result<(), StepError> {
        let mut next = self.clone();
        next.time = snap.time;
        next.time_lo = snap.time_lo;
        next.state = PlantState { x: snap.state };
        next.next_sample = snap.next_sample;
        next.held = snap.held;
        next.step_hint = snap.step_hint;
        let frame = RotatorFrame::new(&rotator.at(snap.time));
        let target = targets.at(snap.time);
        let mut ctl = snap.controller;
        let (cmd, relative) = next.output_basis(
            &next.state,
            next.time,
            &next.held,
            &frame,
            &target,
            &mut ctl,
        )?;
        next.write_outputs(&cmd, &relative.0, &frame, &target, None);
        next.configuration = relative.1;
        next.ctl_out = snap.controller;
        next.ctl = ctl;
        next.last = cmd;
        *self = next;
        Ok(())
    }

    /// The control law at the relative coordinates `rel` (with their rotations `config`).
    #[inline]
    fn command(
        &self,
        rel: &RelativeState,
        config: &Configuration,
        rotator: &RotatorFrame,
        target: &TargetSample,
        ctl: &mut ControllerState,
    ) -> Result<Command, KinematicsError> {
        let mut model = RotatorFrameModel::zeros();
        model.update(&self.params, config, &rel.x, &rel.x_dot, rotator)?;
        let cmd = self.controller.command(&model, rel, target, ctl)?;
        // exact tensions beyond the winches' range: check that J is not near singular, where
        // they would be meaningless (the SVD runs only in this rare case)
        let (cable, tension) = cmd.allocation.exact_peak;
        if tension.abs() > self.params.cable.tension_max {
            let condition = model.j.condition_number();
            let limit = self.params.solver.max_condition;
            if condition.is_nan() || condition > limit {
                return Err(KinematicsError::IllConditioned {
                    cable: cable + 1,
                    tension,
                    condition,
                    limit,
                });
            }
        }
        Ok(cmd)
    }

    /// The command of a control sample at time `t`, taken at the step's `start` frame. The first
    /// sample of a call (`at_call_start`) uses the relative coordinates the outputs were
    /// computed with, when they belong to this rotator motion.
    fn sample_command(
        &self,
        state: &PlantState,
        start: &(RotatorFrame, TargetSample),
        at_call_start: bool,
        t: f64,
        ctl: &mut ControllerState,
    ) -> Result<Command, StepError> {
        let (rel, config) = if at_call_start && self.outputs.rotator == start.0.motion {
            let o = &self.outputs;
            (
                RelativeState {
                    x: o.x,
                    x_dot: o.x_dot,
                },
                self.configuration,
            )
        } else {
            state.relative_with_configuration(&start.0)
        };
        self.command(&rel, &config, &start.0, &start.1, ctl)
            .map_err(|source| StepError::Geometry { time: t, source })
    }

    /// The tension command in force at a stage: the held (or already known) command, or a
    /// fresh evaluation.
    #[inline]
    fn stage_tension(
        &self,
        held: Option<&Command>,
        state: &PlantState,
        rotator: &RotatorFrame,
        target: &TargetSample,
        t: f64,
        ctl: &mut ControllerState,
    ) -> Result<(Clip, AllocationReport), StepError> {
        let cmd = match held {
            Some(c) => *c,
            None => {
                let (rel, config) = state.relative_with_configuration(rotator);
                self.command(&rel, &config, rotator, target, ctl)
                    .map_err(|source| StepError::Geometry { time: t, source })?
            }
        };
        Ok((self.clip(&cmd.tension), cmd.allocation))
    }

    /// The commanded tensions clipped to the winches' range.
    fn clip(&self, cmd: &Vector12) -> Clip {
        clip(
            cmd,
            self.params.cable.tension_min,
            self.params.cable.tension_max,
        )
    }

    /// Advances the simulation by `h` seconds. On error the simulation is left unchanged.
    pub fn step<R: RotatorTrajectory>(
        &mut self,
        h: f64,
        rotator: &R,
        targets: &Targets,
    ) -> Result<StepReport, StepError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(StepError::BadStepSize(h));
        }
        match self.params.solver.method {
            Method::Rk4 => self.step_rk4(h, rotator, targets),
            Method::Bs32 => self.step_adaptive(h, rotator, targets, &BS32),
            Method::Dp54 => self.step_adaptive(h, rotator, targets, &DP54),
        }
    }

    /// [`Self::step`] with the fixed-step RK4.
    fn step_rk4<R: RotatorTrajectory>(
        &mut self,
        h: f64,
        rotator: &R,
        targets: &Targets,
    ) -> Result<StepReport, StepError> {
        let dt_max = if self.params.solver.step > 0.0 {
            self.params.solver.step
        } else {
            RK4_DEFAULT_STEP
        };
        let n = ((h / dt_max) - 1e-9).ceil().max(1.0);
        if n > MAX_SUBSTEPS {
            return Err(StepError::TooLong {
                h,
                substeps: n,
                dt: dt_max,
            });
        }
        let n = n as u32;
        let dt = h / n as f64;
        let t_start = self.time;
        let plant = &self.plant;
        let period = self.params.control.period;
        let mut state = self.state;
        let mut held = self.held;
        let mut next_sample = self.next_sample;
        let mut ctl = self.ctl;
        let mut report = StepReport::default();
        let time_at = |k: u32| t_start + (self.time_lo + dt * k as f64);
        let frame_at = |t: f64| -> Result<(RotatorFrame, TargetSample), StepError> {
            let r = rotator.at(t);
            check_rotator(&r, t)?;
            Ok((RotatorFrame::new(&r), targets.at(t)))
        };
        // the frames (rotator and targets) at a step's start, middle and end, written in place
        // (they are large enough for copies to show in a step's cost); `e` and `b` swap roles
        // from one step to the next, the end of one being the start of the next
        let set_frame = |f: &mut (RotatorFrame, TargetSample), t: f64| -> Result<(), StepError> {
            let r = rotator.at(t);
            check_rotator(&r, t)?;
            f.0 = RotatorFrame::new(&r);
            f.1 = targets.at(t);
            Ok(())
        };
        let mut frames = [blank_frame(), blank_frame(), blank_frame()];
        set_frame(&mut frames[0], time_at(0))?;
        let (mut b, mut e) = (0, 2);
        for k in 0..n {
            let t = time_at(k);
            let t_next = time_at(k + 1);
            set_frame(&mut frames[1], t + 0.5 * dt)?;
            set_frame(&mut frames[e], t_next)?;
            let [start, mid, end] = [&frames[b], &frames[1], &frames[e]];
            if period > 0.0 && t >= next_sample as f64 * period - 1e-9 * period {
                // the first sample of a call is taken where the outputs were computed
                held = Some(self.sample_command(&state, start, k == 0, t, &mut ctl)?);
                next_sample = (t / period + 1e-9).floor() as u64 + 1;
            }
            // the held command is clipped once for the four stages
            let sampled = if period > 0.0 {
                held.as_ref().map(|c| (self.clip(&c.tension), c.allocation))
            } else {
                None
            };
            // RK4, with the rotator and the targets evaluated once per distinct stage time
            let stage = |s: &PlantState,
                         (frame, target): &(RotatorFrame, TargetSample),
                         ts: f64,
                         known: Option<&Command>,
                         report: &mut StepReport,
                         ctl: &mut ControllerState|
             -> Result<StateVector, StepError> {
                let fresh;
                let (c, a) = match &sampled {
                    Some((c, a)) => (c, a),
                    None => {
                        fresh = self.stage_tension(known, s, frame, target, ts, ctl)?;
                        (&fresh.0, &fresh.1)
                    }
                };
                report.record(c);
                report.record_allocation(a);
                Ok(plant.derivative(s, frame, &c.applied))
            };
            // continuous control: the first stage of a call is the state, time and inputs the
            // outputs were computed at, unless the host changed the inputs in between
            let known = (k == 0
                && period == 0.0
                && self.outputs.rotator == start.0.motion
                && self.outputs.target == start.1)
                .then_some(&self.last);
            let k1 = stage(&state, start, t, known, &mut report, &mut ctl)?;
            let s2 = PlantState {
                x: state.x + k1 * (0.5 * dt),
            };
            let k2 = stage(&s2, mid, t + 0.5 * dt, None, &mut report, &mut ctl)?;
            let s3 = PlantState {
                x: state.x + k2 * (0.5 * dt),
            };
            let k3 = stage(&s3, mid, t + 0.5 * dt, None, &mut report, &mut ctl)?;
            let s4 = PlantState {
                x: state.x + k3 * dt,
            };
            let k4 = stage(&s4, end, t_next, None, &mut report, &mut ctl)?;
            state.x += (k1 + (k2 + k3) * 2.0 + k4) * (dt / 6.0);
            state.normalize();
            if !state.is_finite() {
                return Err(StepError::NonFiniteState {
                    time: t_next,
                    what: "platform state",
                });
            }
            report.substeps += 1;
            (b, e) = (e, b);
        }
        let start = &frames[b];
        let (t_end, t_end_lo) = two_sum(t_start, self.time_lo + h);
        // the last stage's inputs serve the outputs when n dt rounds to h
        let exact_end;
        let (rot_end, target_end) = if time_at(n) == t_end {
            (&start.0, &start.1)
        } else {
            exact_end = frame_at(t_end)?;
            (&exact_end.0, &exact_end.1)
        };
        let ctl_out = ctl;
        let (cmd, relative) =
            self.output_basis(&state, t_end, &held, rot_end, target_end, &mut ctl)?;
        // nothing fails from here on: commit the step
        self.state = state;
        self.time = t_end;
        self.time_lo = t_end_lo;
        self.next_sample = next_sample;
        self.held = held;
        self.ctl = ctl;
        self.ctl_out = ctl_out;
        self.last = cmd;
        self.write_outputs(&cmd, &relative.0, rot_end, target_end, Some(&report));
        self.configuration = relative.1;
        Ok(report)
    }

    /// [`Self::step`] with an error-controlled embedded pair.
    #[allow(clippy::needless_range_loop)] // stage indices pick tableau rows and columns
    fn step_adaptive<R: RotatorTrajectory>(
        &mut self,
        h: f64,
        rotator: &R,
        targets: &Targets,
        tab: &Tableau,
    ) -> Result<StepReport, StepError> {
        let tol = self.params.solver.tolerance;
        let h_max = if self.params.solver.step > 0.0 {
            self.params.solver.step
        } else {
            f64::INFINITY
        };
        let h_floor = MIN_STEP.min(h_max);
        let kink_floor = KINK_STEP.min(h_floor);
        // elapsed time from which a kink may again be resolved below the floor
        let mut kinks_from = 0.0;
        // the worst case: every step at the floor
        let worst = ((h / h_floor) - 1e-9).ceil().max(1.0);
        if worst > MAX_SUBSTEPS {
            return Err(StepError::TooLong {
                h,
                substeps: worst,
                dt: h_floor,
            });
        }
        let t_start = self.time;
        let t_lo = self.time_lo;
        // elapsed time s within the call -> simulation time; s = h gives the call's end exactly
        let time_at = |s: f64| t_start + (t_lo + s);
        let frame_at = |t: f64| -> Result<(RotatorFrame, TargetSample), StepError> {
            let r = rotator.at(t);
            check_rotator(&r, t)?;
            Ok((RotatorFrame::new(&r), targets.at(t)))
        };
        let plant = &self.plant;
        let period = self.params.control.period;
        let last = tab.stages - 1;
        let mut state = self.state;
        let mut held = self.held;
        let mut next_sample = self.next_sample;
        // the controller's state: advanced by the evaluations of accepted steps only (a
        // rejected step's are discarded with it); `ctl_end` is the state the last accepted
        // step's final stage (the outputs' basis under continuous control) started from
        let mut ctl = self.ctl;
        let mut ctl_end = ctl;
        let mut report = StepReport::default();
        let mut dt = if self.step_hint > 0.0 {
            self.step_hint
        } else {
            INITIAL_STEP
        };
        let mut start = frame_at(time_at(0.0))?;
        // the first stage at the start of the next step, when known
        let mut first: Option<StateVector> = None;
        let mut first_pattern: Option<u64> = None;
        if period == 0.0 && self.outputs.rotator == start.0.motion && self.outputs.target == start.1
        {
            // the outputs were computed at this state, time and inputs
            let c = self.clip(&Vector12::from(self.outputs.tension_cmd));
            first = Some(plant.derivative(&state, &start.0, &c.applied));
        }
        // the command and relative coordinates at the end of the last accepted step
        // (continuous control): the outputs' basis
        let mut end_basis: Option<EndBasis> = None;
        let mut s = 0.0;
        let mut steps = 0.0;
        let mut k = [StateVector::zeros(); MAX_STAGES];
        while s < h {
            let t = time_at(s);
            if period > 0.0 && t >= next_sample as f64 * period - 1e-9 * period {
                held = Some(self.sample_command(&state, &start, s == 0.0, t, &mut ctl)?);
                next_sample = (t / period + 1e-9).floor() as u64 + 1;
                first = None;
            }
            let sampled = if period > 0.0 {
                held.map(|c| (self.clip(&c.tension), c.allocation))
            } else {
                None
            };
            // the step ends at the call's end or at the next control sample, whichever is first
            let mut bound = h;
            if period > 0.0 {
                let e = next_sample as f64 * period - t_start - t_lo;
                if e > s && e < h - 1e-9 * period {
                    bound = e;
                }
            }
            let remaining = bound - s;
            let planned = dt.min(h_max);
            let (try_dt, s_new) = if planned >= remaining * (1.0 - 1e-12) {
                (remaining, bound)
            } else if planned > 0.5 * remaining {
                // two equal steps rather than a long one and a sliver
                (0.5 * remaining, s + 0.5 * remaining)
            } else {
                (planned, s + planned)
            };
            let try_dt = try_dt.max(0.0);
            let t_new = time_at(s_new);
            let eval = |y: &PlantState,
                        frame: &(RotatorFrame, TargetSample),
                        ts: f64,
                        trial: &mut StepReport,
                        keep: bool,
                        ctl: &mut ControllerState|
             -> Result<(StateVector, Option<EndBasis>, u64), StepError> {
                match sampled {
                    Some((c, a)) => {
                        trial.record(&c);
                        trial.record_allocation(&a);
                        Ok((
                            plant.derivative(y, &frame.0, &c.applied),
                            None,
                            c.pattern(&a),
                        ))
                    }
                    None => {
                        let relative = y.relative_with_configuration(&frame.0);
                        let cmd = self
                            .command(&relative.0, &relative.1, &frame.0, &frame.1, ctl)
                            .map_err(|source| StepError::Geometry { time: ts, source })?;
                        let c = self.clip(&cmd.tension);
                        trial.record(&c);
                        trial.record_allocation(&cmd.allocation);
                        let d = plant.derivative(y, &frame.0, &c.applied);
                        let pattern = c.pattern(&cmd.allocation);
                        Ok((d, keep.then_some((cmd, relative)), pattern))
                    }
                }
            };
            let mut trial = StepReport::default();
            let mut trial_ctl = ctl;
            // the bounds that hold at each evaluation: a kink lies inside the step when they
            // differ (the first stage's are those the last step ended with, when known)
            let mut patterns = (u64::MAX, 0u64);
            let mut seen = |p: u64| patterns = (patterns.0 & p, patterns.1 | p);
            k[0] = match first {
                Some(d) => {
                    if let Some(p) = first_pattern {
                        seen(p);
                    }
                    d
                }
                None => {
                    let (d, _, p) = eval(&state, &start, t, &mut trial, false, &mut trial_ctl)?;
                    seen(p);
                    d
                }
            };
            let mut trial_ctl_end = trial_ctl;
            // the remaining stages; the frame at the step's end is evaluated once
            let mut end: Option<(RotatorFrame, TargetSample)> = None;
            let mut y_new = state;
            let mut basis = None;
            let mut end_pattern = None;
            let mut failed: Option<StepError> = None;
            for i in 1..tab.stages {
                let mut acc = k[0] * tab.a[i][0];
                for j in 1..i {
                    if tab.a[i][j] != 0.0 {
                        acc += k[j] * tab.a[i][j];
                    }
                }
                let mut y = PlantState {
                    x: state.x + acc * try_dt,
                };
                let frame;
                let ts;
                if tab.c[i] == 1.0 {
                    if end.is_none() {
                        end = Some(frame_at(t_new)?);
                    }
                    frame = end.as_ref().expect("set above");
                    ts = t_new;
                } else {
                    ts = time_at(s + tab.c[i] * try_dt);
                    // a middle stage's frame is used once
                    let f = frame_at(ts)?;
                    let (d, _, p) = match eval(&y, &f, ts, &mut trial, false, &mut trial_ctl) {
                        Ok(v) => v,
                        Err(e @ StepError::Geometry { .. }) => {
                            failed = Some(e);
                            break;
                        }
                        Err(e) => return Err(e),
                    };
                    k[i] = d;
                    seen(p);
                    continue;
                }
                if i == last {
                    // the new state, renormalized before its derivative (the next first stage)
                    y.normalize();
                    y_new = y;
                    trial_ctl_end = trial_ctl;
                }
                match eval(&y, frame, ts, &mut trial, i == last, &mut trial_ctl) {
                    Ok((d, b, p)) => {
                        k[i] = d;
                        seen(p);
                        if i == last {
                            basis = b;
                            end_pattern = Some(p);
                        }
                    }
                    Err(e @ StepError::Geometry { .. }) => {
                        failed = Some(e);
                        break;
                    }
                    Err(e) => return Err(e),
                }
            }
            steps += 1.0;
            if steps > MAX_SUBSTEPS {
                return Err(StepError::TooLong {
                    h,
                    substeps: steps,
                    dt: try_dt,
                });
            }
            // the error estimate, in tolerances (infinite when a stage failed)
            let norm = if failed.is_some() {
                f64::INFINITY
            } else {
                let mut err = k[0] * tab.e[0];
                for j in 1..tab.stages {
                    if tab.e[j] != 0.0 {
                        err += k[j] * tab.e[j];
                    }
                }
                err.amax() * try_dt / tol
            };
            // below the floor only to resolve a kink (solver::KINK_STEP)
            let kink = patterns.0 != patterns.1 && s >= kinks_from;
            let floor = if kink { kink_floor } else { h_floor };
            let at_floor = try_dt <= floor * (1.0 + 1e-12);
            if norm <= 1.0 || (at_floor && norm.is_finite()) {
                if !y_new.is_finite() {
                    return Err(StepError::NonFiniteState {
                        time: t_new,
                        what: "platform state",
                    });
                }
                if norm > 1.0 {
                    report.floor_steps += 1;
                }
                report.merge(&trial);
                report.substeps += 1;
                if try_dt < h_floor * (1.0 - 1e-12) && s_new < bound {
                    // a kink resolved below the floor
                    kinks_from = s_new + KINK_SPACING;
                }
                let grown = try_dt * step_factor(tab, norm, true);
                // a step cut short to end on a boundary does not shrink the next one
                dt = if try_dt < planned && grown >= try_dt {
                    grown.max(planned)
                } else {
                    grown
                }
                .max(h_floor);
                state = y_new;
                ctl = trial_ctl;
                ctl_end = trial_ctl_end;
                first = Some(k[last]);
                first_pattern = end_pattern;
                end_basis = basis;
                start = end.expect("the last stage is at the step's end");
                s = s_new;
            } else {
                if at_floor {
                    // a stage failed even at the floor
                    return Err(failed.unwrap_or(StepError::NonFiniteState {
                        time: t_new,
                        what: "error estimate",
                    }));
                }
                report.rejected += 1;
                dt = (try_dt * step_factor(tab, norm, false)).max(floor);
            }
        }
        let (t_end, t_end_lo) = two_sum(t_start, self.time_lo + h);
        debug_assert_eq!(time_at(h), t_end);
        let ctl_out;
        let (cmd, relative) = match end_basis {
            Some((cmd, relative)) if period == 0.0 => {
                ctl_out = ctl_end;
                check_finite(&relative.0, &cmd, t_end)?;
                (cmd, relative)
            }
            _ => {
                ctl_out = ctl;
                self.output_basis(&state, t_end, &held, &start.0, &start.1, &mut ctl)?
            }
        };
        // nothing fails from here on: commit the step
        self.state = state;
        self.time = t_end;
        self.time_lo = t_end_lo;
        self.next_sample = next_sample;
        self.held = held;
        self.ctl = ctl;
        self.ctl_out = ctl_out;
        self.last = cmd;
        self.step_hint = dt;
        self.write_outputs(&cmd, &relative.0, &start.0, &start.1, Some(&report));
        self.configuration = relative.1;
        Ok(report)
    }

    /// The command in force at `state` and time `t` and the relative coordinates there: the
    /// fallible part of the outputs. The command is the held sample when the controller is
    /// sampled, a fresh evaluation when it is continuous.
    fn output_basis(
        &self,
        state: &PlantState,
        t: f64,
        held: &Option<Command>,
        rotator: &RotatorFrame,
        target: &TargetSample,
        ctl: &mut ControllerState,
    ) -> Result<(Command, (RelativeState, Configuration)), StepError> {
        let sampled = if self.params.control.period > 0.0 {
            *held
        } else {
            None
        };
        let relative = state.relative_with_configuration(rotator);
        let cmd = match sampled {
            Some(c) => c,
            None => self
                .command(&relative.0, &relative.1, rotator, target, ctl)
                .map_err(|source| StepError::Geometry { time: t, source })?,
        };
        check_finite(&relative.0, &cmd, t)?;
        Ok((cmd, relative))
    }

    /// Writes the outputs at the current state and time from their basis, in place (they are
    /// large enough for copies to show in a step's cost).
    fn write_outputs(
        &mut self,
        cmd: &Command,
        rel: &RelativeState,
        rotator: &RotatorFrame,
        target: &TargetSample,
        report: Option<&StepReport>,
    ) {
        let c = self.clip(&cmd.tension);
        let loads: CableLoads = self.plant.cable_loads(&self.state, rotator, &c.applied);
        let effector_ned = self.state.position(1);
        let o = &mut self.outputs;
        o.time = self.time;
        o.tension = c.applied.into();
        o.tension_cmd = cmd.tension.into();
        o.length = loads.length;
        o.length_rate = loads.length_rate;
        o.slack = c.slack;
        o.saturated = c.saturated;
        (o.slack_count, o.saturated_count) =
            report.map_or((0, 0), |r| (r.slack_count, r.saturated_count));
        if let Some(r) = report {
            for i in 0..CABLES {
                o.slack[i] |= r.slack[i];
                o.saturated[i] |= r.saturated[i];
            }
        }
        o.x = rel.x;
        o.x_dot = rel.x_dot;
        o.effector_ned = effector_ned;
        o.rotator_force = loads.rotator_force;
        o.rotator_moment = loads.rotator_moment;
        o.error = rel.x - target.x;
        o.surface = self
            .controller
            .law
            .signal(&o.error, &(rel.x_dot - target.v));
        o.rotator = rotator.motion;
        o.target = *target;
        let a = &cmd.allocation;
        o.tension_margin_low = a.margin_low;
        o.tension_margin_high = a.margin_high;
        o.residual = a.residual;
        o.allocation_count = report.map_or(0, |r| r.allocation_count);
        o.allocation_active = a.active || o.allocation_count > 0;
    }
}

/// A command of nothing yet (replaced by the first evaluation).
fn blank_command() -> Command {
    Command {
        tension: Vector12::zeros(),
        surface: Vector12::zeros(),
        error: Vector12::zeros(),
        allocation: AllocationReport::default(),
    }
}

/// A frame of zeros, overwritten before use (cheaper to make than a copy of a real one).
fn blank_frame() -> (RotatorFrame, TargetSample) {
    (
        RotatorFrame {
            motion: RotatorMotion::default(),
            rotation: Matrix3::zeros(),
            omega: Vector3::zeros(),
            alpha: Vector3::zeros(),
        },
        TargetSample {
            x: Vector12::zeros(),
            v: Vector12::zeros(),
            a: Vector12::zeros(),
        },
    )
}

/// The command and the relative coordinates (with their rotations) at a step's end: the
/// outputs' basis.
type EndBasis = (Command, (RelativeState, Configuration));

/// Knuth's TwoSum: s + e == a + b exactly.
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    let e = (a - (s - bb)) + (b - bb);
    (s, e)
}

/// The outputs' basis at `time` is finite: the relative state and the tension command.
fn check_finite(rel: &RelativeState, cmd: &Command, time: f64) -> Result<(), StepError> {
    if rel.x.iter().chain(rel.x_dot.iter()).all(|v| v.is_finite())
        && cmd.tension.iter().all(|v| v.is_finite())
    {
        Ok(())
    } else {
        Err(StepError::NonFiniteState {
            time,
            what: "relative state or tension command",
        })
    }
}

fn check_rotator(r: &RotatorMotion, time: f64) -> Result<(), StepError> {
    if r.is_finite() {
        return Ok(());
    }
    let fields: [(&'static str, &Vector3<f64>); 6] = [
        ("rotator position", &r.position),
        ("rotator attitude", &r.attitude),
        ("rotator velocity", &r.velocity),
        ("rotator attitude rate", &r.attitude_rate),
        ("rotator acceleration", &r.acceleration),
        ("rotator attitude acceleration", &r.attitude_acc),
    ];
    for (name, v) in fields {
        if let Some(&value) = v.iter().find(|x| !x.is_finite()) {
            return Err(StepError::NonFiniteInput { name, value, time });
        }
    }
    Ok(())
}
