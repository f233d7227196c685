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
//! The control law's memory (module [`crate::control`]; the super-twisting law's integrator)
//! is integrated with the plant's state through the same stages under continuous control, and
//! in the error-controlled pairs' estimate; under sampled control it moves at each sample only.
//!
//! The outputs of a call are evaluated at its end state with its inputs. When the next call
//! starts from the same inputs there (a trajectory stepped natively, or inputs a host left
//! alone), its first stage reuses them: the command with continuous control, the relative
//! coordinates with sampled control: what a fresh evaluation of the same state and inputs gives.

use crate::control::allocation::Band;
use crate::control::governor::{
    DriveBand, Governor, GovernorState, DRIVE_MARGIN, PERIOD as GOVERNOR_PERIOD, REASON_GEOMETRY,
};
use crate::control::model::RotatorFrameModel;
use crate::control::setdown::SetDownState;
use crate::control::TensionAllocation;
use crate::control::{
    AllocationReport, Command, Controller, ControllerError, ControllerState, LawMemory,
    TargetSample,
};
use crate::deck::DeckMotion;
use crate::params::{Method, ParamError, Params};
use crate::plant::contact::ContactMonitor;
use crate::plant::kinematics::structure_matrix;
use crate::plant::kinematics::{Configuration, KinematicsError, Vector12, CABLES};
use crate::plant::winch::{
    unstretched_length, CableModel, DriveSet, Drives, WinchModel, DERIVED_WORDS,
};
use crate::plant::{CableLoads, Plant, PlantState, RelativeState};
use crate::rotator::{RotatorFrame, RotatorMotion, RotatorTrajectory};
use implicit::{Explicit, VelocityW};
use nalgebra::{Matrix3, Vector3};
use solver::{BS32, DP54, ROS34PW2};
use thiserror::Error;

mod adaptive;
mod contact;
mod drive;
mod implicit;
mod loop_state;
mod outputs;
mod rk4;
pub mod solver;
pub mod table;
pub use crate::control::Targets;
pub use contact::ContactOutputs;
pub use drive::DriveOutputs;
use drive::{Actuators, Ideal};
use loop_state::LoopRate;
pub use loop_state::LoopState;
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
    /// The geometry broke down during the step: control is lost.
    #[error("at t = {time:.6} s: {source}{}", cause.map_or(String::new(), |c| format!(" (cause: {})", c.describe())))]
    Geometry {
        /// Simulation time (s).
        time: f64,
        /// What failed.
        source: KinematicsError,
        /// Why, checked at that instant ([`LossCause`]); None inside the integrators, set by
        /// [`Simulation::step`].
        cause: Option<LossCause>,
    },
    /// A snapshot holds the memory of another control law than this simulation's.
    #[error("the snapshot holds the memory of control law {found}, this simulation runs {expected} (control.law)")]
    ForeignLawMemory {
        /// The law of this simulation.
        expected: &'static str,
        /// The law of the snapshot's memory.
        found: &'static str,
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

/// The physical reason a loss of control is put down to, checked at the instant of the loss
/// in this order (the first that holds):
/// - **reach**: the set point given needs tensions outside [`cable.tension_min`,
///   `cable.tension_max`] (with drives, their holding torque) there: following it exactly is
///   beyond the cables' wrench set ([`crate::control::governor::tensions_needed`]);
/// - **drive**: a winch was at a limit (`winch[i].limit`, its bits in `limit`) at the last
///   completed step;
/// - **slack**: a cable was slack or carried nothing there;
/// - **geometry**: none of these: the configuration itself became near singular.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LossCause {
    /// Beyond the cables' wrench set.
    Reach,
    /// A drive at its limits; the bits of the limits (1 torque, 2 speed, 4 power) over the
    /// winches.
    Drive {
        /// `winch[i].limit` bits, or-ed over the winches.
        limit: u8,
    },
    /// A slack cable.
    Slack,
    /// A singular geometry.
    Geometry,
}

impl LossCause {
    /// Its name: `reach`, `drive`, `slack` or `geometry` (the summary's `control_lost.cause`,
    /// cableops' `loss_cause`).
    pub fn name(&self) -> &'static str {
        match self {
            LossCause::Reach => "reach",
            LossCause::Drive { .. } => "drive",
            LossCause::Slack => "slack",
            LossCause::Geometry => "geometry",
        }
    }

    /// The name with its drive limits, for messages.
    pub fn describe(&self) -> String {
        match self {
            LossCause::Drive { limit } => {
                let names: Vec<&str> = [(1, "torque"), (2, "speed"), (4, "power")]
                    .iter()
                    .filter(|(b, _)| limit & b != 0)
                    .map(|(_, n)| *n)
                    .collect();
                format!("drive at its {} limit", names.join(" and "))
            }
            LossCause::Reach => "the set point needs a wrench beyond the cables' reach".into(),
            LossCause::Slack => "a slack cable".into(),
            LossCause::Geometry => "a near-singular geometry".into(),
        }
    }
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
    /// Evaluations of the closed loop's derivative (the plant's rates with the command in force),
    /// rejected steps' included: RK4 makes 4 a step; the error-controlled pairs one per stage
    /// they evaluate, their first stage reused from the step before when they can.
    pub evaluations: u32,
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
        self.evaluations += other.evaluations;
        self.allocation_count += other.allocation_count;
        self.at_lower |= other.at_lower;
        self.at_upper |= other.at_upper;
        let (f, m) = self.effector_residual;
        self.effector_residual = (
            f.max(other.effector_residual.0),
            m.max(other.effector_residual.1),
        );
    }

    /// Adds the report of a whole call (a governed piece of a step).
    fn add_call(&mut self, other: &StepReport) {
        self.merge(other);
        self.substeps += other.substeps;
        self.rejected += other.rejected;
        self.floor_steps += other.floor_steps;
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

#[inline(always)]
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

/// The closed-loop simulation.
#[derive(Debug, Clone)]
pub struct Simulation {
    params: Params,
    plant: Plant,
    controller: Controller,
    /// The closed loop's state at `time`: the platforms, the law's memory (integrated with the
    /// plant under continuous control, moved at each sample when sampled), the drives (zeros
    /// without drives) and the controller's warm start the outputs' evaluation started from
    /// (what a snapshot keeps, so that a restore repeats that evaluation bit for bit).
    state: LoopState,
    time: f64,
    /// Rounding error of `time` (compensated summation), so that many short steps and one long
    /// step reach the same time to the last bit.
    time_lo: f64,
    /// Index of the next controller sample when sampled (period > 0).
    next_sample: u64,
    /// The held command when sampled.
    held: Option<Command>,
    /// The memory's rate at the outputs' evaluation under continuous control (reused with the
    /// command behind the outputs as the next call's first stage); zero when sampled.
    last_rate: LawMemory,
    /// The controller's state after the outputs' evaluation (the warm start of the next; a
    /// function of `state`, recomputed by a restore).
    ctl: ControllerState,
    /// The command behind the outputs.
    last: Command,
    outputs: Outputs,
    /// The relative rotations behind `outputs.x` (at `state` and the rotator motion
    /// `outputs.rotator`), so that the next call can start from them.
    configuration: Configuration,
    /// The step an error-controlled method tries next (s); 0 before the first step.
    step_hint: f64,
    /// The winch drives with `winch.model` = 1 (their figures and damping), None otherwise.
    drive_set: Option<DriveSet>,
    /// The tension band the command is clipped to (and flagged slack or saturated outside):
    /// [`cable.tension_min`, `cable.tension_max`], with drives at most `winch.torque_max` / r.
    limits: (f64, f64),
    /// The receiving deck's last sample ([`Self::set_deck`]), extrapolated with its rates; None
    /// when no deck is connected.
    deck: Option<DeckMotion>,
    /// The reference governor (`control.governor` = 1), None when off.
    governor: Option<Governor>,
    /// Its state: the governed set point's offset from the given one.
    gov: GovernorState,
    /// The contact monitor (module `contact`), moved at the end of each accepted step.
    contact: ContactMonitor,
    /// The set-down's state ([`crate::control::setdown`]), moved at the end of each call.
    setdown: SetDownState,
}

/// Snapshot of everything that evolves, for FMU state save and restore.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimulationSnapshot {
    /// Simulation time (s).
    pub time: f64,
    /// Rounding error of `time`.
    pub time_lo: f64,
    /// The closed loop's state: the platforms, the law's memory, the drives (zeros without
    /// drives, `winch.model` = 0) and the controller's warm start the outputs' evaluation
    /// started from.
    pub state: LoopState,
    /// Next controller sample index.
    pub next_sample: u64,
    /// Held command when sampled.
    pub held: Option<Command>,
    /// The step an error-controlled method tries next (s); 0 before the first step.
    pub step_hint: f64,
    /// What the drives' start derived from the inputs then (their gains, damping and band,
    /// [`DriveSet::derived`]); None without drives.
    pub drive_derived: Option<[f64; DERIVED_WORDS]>,
    /// The governor's state (zeros when it is off).
    pub governor: GovernorState,
    /// The contact monitor (`contact.state`, ...; all zero without contact).
    pub contact: ContactMonitor,
    /// The deck sample in force ([`Simulation::set_deck`]), which the contact's outputs read.
    pub deck: Option<DeckMotion>,
    /// The set-down's state (tracking, all zero, without contact).
    pub setdown: SetDownState,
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
        Self::start(params, t0, rotator, targets, None)
    }

    /// [`Self::new`] with B and C moving at the coordinates' rates `rates` relative to the
    /// rotator (in A, as the set point's): a case that starts inside a task, the load already
    /// held as the task asks. With drives the drums start at the speeds that keep each cable's
    /// stretch (dl/dt = dL/dt) and the motors hold r T + b w; a rate that is not finite is
    /// refused with its coordinate's name.
    pub fn new_moving(
        params: Params,
        t0: f64,
        rotator: &RotatorMotion,
        targets: &Targets,
        rates: &Vector12,
    ) -> Result<Self, ParamError> {
        if let Some(i) = rates.iter().position(|v| !v.is_finite()) {
            return Err(ParamError::InitialState(format!(
                "the start's rate of {}.{} is {} (finite needed)",
                crate::names::BODIES[i / 6],
                crate::names::POSE_RATES[i % 6],
                rates[i]
            )));
        }
        Self::start(params, t0, rotator, targets, Some(rates))
    }

    fn start(
        params: Params,
        t0: f64,
        rotator: &RotatorMotion,
        targets: &Targets,
        rates: Option<&Vector12>,
    ) -> Result<Self, ParamError> {
        params.validate()?;
        // with drives, the allocation asks no more than the motors can hold: torque_max / r
        let controller_max = if params.winch.model == WinchModel::Drive {
            params.cable.tension_max.min(params.winch.holding_tension())
        } else {
            params.cable.tension_max
        };
        let controller = if controller_max < params.cable.tension_max {
            let mut p = params;
            p.cable.tension_max = controller_max;
            Controller::new(&p)
        } else {
            Controller::new(&params)
        };
        let controller = controller.map_err(|e| match e {
            ControllerError::Kinematics(k) => ParamError::ZeroLengthCable(k),
            ControllerError::Allocation(a) => ParamError::Allocation(a.to_string()),
        })?;
        let frame = RotatorFrame::new(rotator);
        let plant = match rates {
            None => PlantState::at_rest_relative(&params.initial, &frame),
            Some(v) => PlantState::from_relative(
                &RelativeState {
                    x: params.initial,
                    x_dot: *v,
                },
                &frame,
            ),
        };
        // replaced by the outputs' below
        let configuration = Configuration::from_coordinates(&params.initial);
        let memory = controller.law.initial_memory();
        let mut sim = Self {
            plant: params.plant(),
            params,
            controller,
            state: LoopState {
                plant,
                memory,
                actuators: Drives::zeros(),
                controller: ControllerState::default(),
            },
            time: t0,
            time_lo: 0.0,
            next_sample: 0,
            held: None,
            last_rate: memory.zero(),
            ctl: ControllerState::default(),
            last: blank_command(),
            outputs: blank_outputs(t0),
            configuration,
            step_hint: 0.0,
            drive_set: None,
            limits: (params.cable.tension_min, controller_max),
            deck: None,
            governor: None,
            gov: GovernorState::default(),
            contact: ContactMonitor::default(),
            setdown: SetDownState::default(),
        };
        if let Some(v) = rates {
            let share = sim.start_share(&frame, &targets.at(t0).x)?;
            if share < 1.0 {
                sim.state.plant = PlantState::from_relative(
                    &RelativeState {
                        x: sim.params.initial,
                        x_dot: v * share,
                    },
                    &frame,
                );
            }
        }
        if sim.params.contact.enabled() {
            sim.check_hold_down()?;
        }
        sim.governor = sim.params.control.governor.enabled.then(|| {
            let p = &sim.params;
            let (lo, hi) = match sim.controller.allocation {
                TensionAllocation::Feasible(a) => a.bounds(),
                TensionAllocation::Exact => sim.limits,
            };
            let drives = (p.winch.model == WinchModel::Drive).then_some(DriveBand {
                speed_max: p.winch.speed_max,
                power_max: p.winch.power_max,
            });
            Governor::new(
                &p.control.governor,
                (lo, hi),
                controller_max < p.cable.tension_max,
                drives,
                p.solver.max_condition,
            )
        });
        if sim.params.control.period > 0.0 {
            sim.next_sample = (t0 / sim.params.control.period - 1e-9).ceil().max(0.0) as u64;
        }
        let target = targets.at(t0);
        let mut ctl = sim.ctl;
        // the drives start from the first command: none is modelled before
        let (cmd, rate, relative) = sim
            .output_basis(
                &LoopState::<Ideal>::load(&sim.state),
                t0,
                &None,
                &(frame, target),
                &mut ctl,
            )
            .map_err(|e| ParamError::InitialState(e.to_string()))?;
        if sim.params.winch.model == WinchModel::Drive {
            sim.start_drives(&cmd, &frame, &target, rates.is_some())?;
        }
        sim.write_outputs(&cmd, &relative.0, &frame, &target, None);
        sim.configuration = relative.1;
        sim.ctl = ctl;
        sim.last = cmd;
        sim.last_rate = rate;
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
        &self.state.plant
    }

    /// The closed loop's state ([`LoopState`]: the platforms, the law's memory, the drives, the
    /// controller).
    pub fn loop_state(&self) -> &LoopState {
        &self.state
    }

    /// The receiving deck from now on: its sample at a communication point, extrapolated with
    /// its rates until the next (`deck.*`); None when none is connected. A sample that is not
    /// finite is refused by the next [`Self::step`], by the input's name.
    pub fn set_deck(&mut self, deck: Option<DeckMotion>) {
        self.deck = deck;
    }

    /// The receiving deck's last sample, if one is connected.
    pub fn deck(&self) -> Option<&DeckMotion> {
        self.deck.as_ref()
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
            state: self.state,
            next_sample: self.next_sample,
            held: self.held,
            step_hint: self.step_hint,
            drive_derived: self.drive_set.map(|d| d.derived()),
            governor: self.gov,
            contact: self.contact,
            deck: self.deck,
            setdown: self.setdown,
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
        let t = snap.time;
        let tracked = Targets {
            t0: t,
            sample: snap.governor.apply(&targets.at(t)),
        };
        self.restore_tracking(snap, rotator, &tracked)
    }

    /// [`Self::restore`] with the set point the law tracked at the snapshot's time, `tracked`
    /// (the governed one when the governor runs: what `outputs.target` held).
    pub fn restore_tracking<R: RotatorTrajectory>(
        &mut self,
        snap: &SimulationSnapshot,
        rotator: &R,
        tracked: &Targets,
    ) -> Result<(), StepError> {
        if snap.state.memory.id() != self.controller.law.id() {
            return Err(StepError::ForeignLawMemory {
                expected: self.controller.law.id().name(),
                found: snap.state.memory.id().name(),
            });
        }
        let mut next = self.clone();
        next.time = snap.time;
        next.time_lo = snap.time_lo;
        next.state = snap.state;
        next.next_sample = snap.next_sample;
        next.held = snap.held;
        next.step_hint = snap.step_hint;
        next.gov = snap.governor;
        next.contact = snap.contact;
        next.deck = snap.deck;
        next.setdown = snap.setdown;
        if let (Some(set), Some(w)) = (next.drive_set, snap.drive_derived) {
            next.drive_set = Some(set.with_derived(&w));
        }
        let frame = RotatorFrame::new(&rotator.at(snap.time));
        let target = tracked.at(snap.time);
        let mut ctl = snap.state.controller;
        let at = (frame, target);
        let (cmd, rate, relative) = if next.drive_set.is_some() {
            let y = LoopState::<Drives>::load(&next.state);
            next.output_basis(&y, next.time, &next.held, &at, &mut ctl)?
        } else {
            let y = LoopState::<Ideal>::load(&next.state);
            next.output_basis(&y, next.time, &next.held, &at, &mut ctl)?
        };
        next.write_outputs(&cmd, &relative.0, &frame, &target, None);
        next.write_governor_outputs();
        next.configuration = relative.1;
        next.ctl = ctl;
        next.last = cmd;
        next.last_rate = rate;
        *self = next;
        Ok(())
    }

    /// The control law at the relative coordinates `rel` (with their rotations `config`) and
    /// the law's memory `memory`, with the rotator and the targets of `frame`, the feasible
    /// allocation within the drives' reachable `band` if any: the command and the memory's
    /// rate.
    #[inline]
    #[allow(clippy::too_many_arguments)]
    fn command(
        &self,
        rel: &RelativeState,
        config: &Configuration,
        memory: &LawMemory,
        (rotator, target): &(RotatorFrame, TargetSample),
        band: Option<&Band>,
        ctl: &mut ControllerState,
        t: f64,
    ) -> Result<(Command, LawMemory), KinematicsError> {
        let mut model = RotatorFrameModel::zeros();
        model.update(&self.params, config, &rel.x, &rel.x_dot, rotator)?;
        let mut leaned = crate::control::lean::leaned(&self.params, target, rotator);
        let setdown = if self.params.contact.enabled() {
            self.aim_box(&mut leaned);
            self.set_down_at(&mut leaned, rel, t)
        } else {
            None
        };
        let (cmd, rate) = self.controller.command_with(
            &model,
            rel,
            &leaned,
            memory,
            band,
            ctl,
            setdown.as_ref(),
        )?;
        // exact tensions beyond the winches' range: check that J is not near singular, where
        // they would be meaningless (the SVD runs only in this rare case)
        let (cable, tension) = cmd.allocation.exact_peak;
        if tension.abs() > self.limits.1 {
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
        Ok((cmd, rate))
    }

    /// The command of a control sample at time `t` in the loop's state `y`, taken at the step's
    /// `start` frame. The first sample of a call (`at_call_start`) uses the relative
    /// coordinates the outputs were computed with, when they belong to this rotator motion.
    /// With the command, the memory's rate there, which [`crate::control::Law::sample`] takes.
    fn sample_command<A: Actuators>(
        &self,
        y: &LoopState<A>,
        start: &(RotatorFrame, TargetSample),
        at_call_start: bool,
        t: f64,
        ctl: &mut ControllerState,
    ) -> Result<(Command, LawMemory), StepError> {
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
            y.plant.relative_with_configuration(&start.0)
        };
        self.evaluate(y, &(rel, config), start, t, ctl)
    }

    /// The command of a fresh evaluation of the law in the loop's state `y`, at its relative
    /// coordinates `relative` (with their rotations) and the step's `frame`, within the band
    /// its drives reach, and the memory's rate there; a geometry that breaks down is the step's
    /// error at time `t`.
    #[inline]
    fn evaluate<A: Actuators>(
        &self,
        y: &LoopState<A>,
        relative: &(RelativeState, Configuration),
        frame: &(RotatorFrame, TargetSample),
        t: f64,
        ctl: &mut ControllerState,
    ) -> Result<(Command, LawMemory), StepError> {
        let band = y.actuators.band(self);
        self.command(
            &relative.0,
            &relative.1,
            &y.memory,
            frame,
            band.as_ref(),
            ctl,
            t,
        )
        .map_err(|source| StepError::Geometry {
            time: t,
            source,
            cause: None,
        })
    }

    /// The tension command in force at a stage and the law memory's rate there: the already
    /// known command with its rate, or a fresh evaluation in the loop's state `y`, within the
    /// band its drives reach.
    #[inline]
    fn stage_tension<A: Actuators>(
        &self,
        known: Option<(&Command, &LawMemory)>,
        y: &LoopState<A>,
        frame: &(RotatorFrame, TargetSample),
        t: f64,
        ctl: &mut ControllerState,
    ) -> Result<(Clip, AllocationReport, LawMemory), StepError> {
        let (cmd, rate) = match known {
            Some((c, r)) => (*c, *r),
            None => {
                let relative = y.plant.relative_with_configuration(&frame.0);
                self.evaluate(y, &relative, frame, t, ctl)?
            }
        };
        Ok((self.clip(&cmd.tension), cmd.allocation, rate))
    }

    /// The commanded tensions clipped to the winches' range.
    #[inline(always)]
    fn clip(&self, cmd: &Vector12) -> Clip {
        clip(cmd, self.limits.0, self.limits.1)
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
        if let Some((name, value)) = self.deck.as_ref().and_then(DeckMotion::first_non_finite) {
            return Err(StepError::NonFiniteInput {
                name,
                value,
                time: self.time,
            });
        }
        let result = match self.governor {
            None => self.step_with(h, rotator, targets),
            Some(governor) => {
                // on error the simulation is left as it was: the governed sub-steps before
                // the one that failed are undone too
                let before = self.clone();
                let result = self.step_governed(&governor, h, rotator, targets);
                if result.is_err() {
                    *self = before;
                }
                result
            }
        };
        result.map_err(|e| match e {
            StepError::Geometry {
                time,
                source,
                cause: None,
            } => StepError::Geometry {
                time,
                source,
                cause: Some(self.loss_cause(time, rotator, targets)),
            },
            e => e,
        })
    }

    /// Why control was lost at `time` ([`LossCause`]), the simulation at its last completed
    /// step.
    fn loss_cause<R: RotatorTrajectory>(
        &self,
        time: f64,
        rotator: &R,
        targets: &Targets,
    ) -> LossCause {
        let frame = RotatorFrame::new(&rotator.at(time));
        let (lo, hi) = (self.params.cable.tension_min, self.limits.1);
        let beyond =
            crate::control::governor::tensions_needed(&self.params, &targets.at(time), &frame)
                .is_none_or(|t| t.iter().any(|&t| t < lo || t > hi));
        if beyond {
            return LossCause::Reach;
        }
        let limit = self.outputs.drive.limit.iter().fold(0, |a, &b| a | b);
        if limit != 0 {
            return LossCause::Drive { limit };
        }
        let o = &self.outputs;
        if o.slack.iter().any(|&s| s) || o.drive.carries.iter().any(|&c| !c) {
            return LossCause::Slack;
        }
        LossCause::Geometry
    }

    /// [`Self::step`] with the reference governor: the call split at its samples, each piece
    /// stepped toward the governed set point (module [`crate::control::governor`]).
    fn step_governed<R: RotatorTrajectory>(
        &mut self,
        governor: &Governor,
        h: f64,
        rotator: &R,
        targets: &Targets,
    ) -> Result<StepReport, StepError> {
        let mut report = StepReport::default();
        let mut done = 0.0;
        loop {
            let t = self.time;
            let sample_at = self.gov.next_sample as f64 * GOVERNOR_PERIOD;
            if t >= sample_at - 1e-9 * GOVERNOR_PERIOD {
                let r = rotator.at(t);
                check_rotator(&r, t)?;
                let raw = targets.at(t);
                let d = governor.decide(&self.params, &self.gov, &raw, &RotatorFrame::new(&r));
                self.gov.accel = d.accel;
                self.gov.reason = d.reason;
                self.gov.shaped = d.reason & !REASON_GEOMETRY != 0;
                self.gov.next_sample = ((t / GOVERNOR_PERIOD + 1e-9).floor() as u64) + 1;
            }
            let boundary = self.gov.next_sample as f64 * GOVERNOR_PERIOD - t;
            let remaining = h - done;
            // a boundary within a nanosecond of the call's end is the end: no sliver of a step
            let last = boundary >= remaining - 1e-9 * GOVERNOR_PERIOD;
            let piece = if last { remaining } else { boundary };
            let governed = Targets {
                t0: t,
                sample: self.gov.apply(&targets.at(t)),
            };
            let r = self.step_with(piece, rotator, &governed)?;
            report.add_call(&r);
            let deck = self.deck.map(|d| d.frame_at(self.time));
            self.gov.advance(piece, deck.as_ref());
            done += piece;
            if last {
                break;
            }
        }
        self.write_governor_outputs();
        Ok(report)
    }

    /// The governor's outputs from its state.
    fn write_governor_outputs(&mut self) {
        let o = &mut self.outputs;
        o.governor_active = self.gov.active();
        o.governor_reason = self.gov.reason;
        o.governor_offset = self.gov.offset;
        o.governor_offset_rate = self.gov.rate;
    }

    /// [`Self::step`] without the governor: one call of the integrator.
    fn step_with<R: RotatorTrajectory>(
        &mut self,
        h: f64,
        rotator: &R,
        targets: &Targets,
    ) -> Result<StepReport, StepError> {
        let report = self.integrate(h, rotator, targets)?;
        if self.params.contact.enabled() {
            // the set-down reads the contact at the end of each call (module contact)
            self.update_setdown(rotator, targets, &report);
        }
        Ok(report)
    }

    /// One call of the integrator `solver.method` picks.
    fn integrate<R: RotatorTrajectory>(
        &mut self,
        h: f64,
        rotator: &R,
        targets: &Targets,
    ) -> Result<StepReport, StepError> {
        match (self.params.solver.method, self.drive_set.is_some()) {
            (Method::Rk4, false) => self.step_rk4::<R, Ideal>(h, rotator, targets),
            (Method::Bs32, false) => {
                self.step_adaptive::<R, Ideal, Explicit>(h, rotator, targets, &BS32)
            }
            (Method::Dp54, false) => {
                self.step_adaptive::<R, Ideal, Explicit>(h, rotator, targets, &DP54)
            }
            (Method::Rk4, true) => self.step_rk4::<R, Drives>(h, rotator, targets),
            // the cables' damping makes the spreader's rotation stiff: the error-controlled
            // default solves it linearly implicitly (module implicit)
            (Method::Bs32, true) => {
                self.step_adaptive::<R, Drives, VelocityW>(h, rotator, targets, &ROS34PW2.tab)
            }
            (Method::Dp54, true) => {
                self.step_adaptive::<R, Drives, Explicit>(h, rotator, targets, &DP54)
            }
        }
    }

    /// The command in force in the loop's state `y` at time `t` with the rotator and the targets
    /// of `frame`, the memory's rate and the relative coordinates there: the fallible part of
    /// the outputs. The command is the held sample when the controller is sampled (the rate is
    /// then zero: the memory moves at the samples only), a fresh evaluation within the band the
    /// drives reach when it is continuous.
    fn output_basis<A: Actuators>(
        &self,
        y: &LoopState<A>,
        t: f64,
        held: &Option<Command>,
        frame: &(RotatorFrame, TargetSample),
        ctl: &mut ControllerState,
    ) -> Result<(Command, LawMemory, (RelativeState, Configuration)), StepError> {
        let sampled = if self.params.control.period > 0.0 {
            *held
        } else {
            None
        };
        let relative = y.plant.relative_with_configuration(&frame.0);
        let (cmd, rate) = match sampled {
            Some(c) => (c, y.memory.zero()),
            None => self.evaluate(y, &relative, frame, t, ctl)?,
        };
        check_finite(&relative.0, &cmd, t)?;
        Ok((cmd, rate, relative))
    }

    /// Writes the outputs at the current state and time from their basis, in place (they are
    /// large enough for copies to show in a step's cost).
    /// Commits a step that can no longer fail: its end state and time, the controller's and
    /// the sampler's state, and the outputs at `end`.
    fn commit<A: Actuators>(&mut self, end: StepEnd<'_, A>, report: &StepReport) {
        end.state.store(&mut self.state);
        (self.time, self.time_lo) = end.time;
        self.next_sample = end.next_sample;
        self.held = end.held;
        self.last_rate = end.rate;
        self.ctl = end.ctl;
        self.last = *end.cmd;
        if let Some(c) = end.contact {
            self.contact = c;
        }
        self.write_outputs(
            end.cmd,
            &end.relative.0,
            &end.frame.0,
            &end.frame.1,
            Some(report),
        );
        self.configuration = end.relative.1;
    }

    fn write_outputs(
        &mut self,
        cmd: &Command,
        rel: &RelativeState,
        rotator: &RotatorFrame,
        target: &TargetSample,
        report: Option<&StepReport>,
    ) {
        let c = self.clip(&cmd.tension);
        let mut loads: CableLoads = self
            .plant
            .cable_loads(&self.state.plant, rotator, &c.applied);
        let carried = self.write_drive_outputs(&c.applied, &loads);
        if self.drive_set.is_some() {
            loads = self.plant.cable_loads(&self.state.plant, rotator, &carried);
        }
        let effector_ned = self.state.plant.position(1);
        // without contact the outputs' contact part stays the blank one it starts as
        if self.params.contact.enabled() {
            self.outputs.contact = self.contact_outputs(rotator);
        }
        let o = &mut self.outputs;
        o.time = self.time;
        o.tension = carried.into();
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
        o.signal =
            self.controller
                .law
                .signal(&o.error, &(rel.x_dot - target.v), &self.state.memory);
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

impl Simulation {
    /// The tensions that hold both platforms' weights at `x` (J T = -(m g) for each, at their
    /// origins, gravity in A: the rotator may be tilted at the start).
    fn static_tensions(&self, frame: &RotatorFrame, x: &Vector12) -> Result<Vector12, ParamError> {
        let p = &self.params;
        let config = Configuration::from_coordinates(x);
        let g_a = frame.rotation.transpose() * Vector3::new(0.0, 0.0, p.gravity);
        let mut w = Vector12::zeros();
        w.fixed_rows_mut::<3>(0)
            .copy_from(&(-p.spreader.mass * g_a));
        w.fixed_rows_mut::<3>(6)
            .copy_from(&(-p.effector.mass * g_a));
        structure_matrix(&p.geometry, &config)
            .and_then(|j| j.solve(&w))
            .map_err(|e| {
                ParamError::InitialState(format!("the static tensions at the set point: {e}"))
            })
    }

    /// The share of the start's rates the drives carry ([`Self::new_moving`]; the plant holds
    /// the full rates): the largest s <= 1 at which every cable's line speed s |dL/dt| and
    /// power s T |dL/dt| (T its static tension at the set point `x`) stay within the drives'
    /// limits less the governor's margin ([`DRIVE_MARGIN`]), so that no drive starts at a
    /// limit. 1 on ideal winches.
    fn start_share(&self, frame: &RotatorFrame, x: &Vector12) -> Result<f64, ParamError> {
        let p = &self.params;
        if p.winch.model != WinchModel::Drive {
            return Ok(1.0);
        }
        let statics = self.static_tensions(frame, x)?;
        let loads = self
            .plant
            .cable_loads(&self.state.plant, frame, &Vector12::zeros());
        let keep = 1.0 - DRIVE_MARGIN;
        let mut share: f64 = 1.0;
        for (i, rate) in loads.length_rate.iter().enumerate() {
            let speed = rate.abs();
            if speed > 0.0 {
                share = share
                    .min(keep * p.winch.speed_max / speed)
                    .min(keep * p.winch.power_max / (statics[i].abs() * speed));
            }
        }
        Ok(share)
    }

    /// Starts the drives (`winch.model` = 1) holding the first command `cmd` still, after
    /// checking that each can hold its cable's static tension at the set point, which also
    /// sets the mass of each cable's critical damping.
    fn start_drives(
        &mut self,
        cmd: &Command,
        frame: &RotatorFrame,
        target: &TargetSample,
        moving: bool,
    ) -> Result<(), ParamError> {
        let p = &self.params;
        let g = p.gravity;
        let statics = self.static_tensions(frame, &target.x)?;
        let r = p.winch.drum_radius;
        for i in 0..CABLES {
            if r * statics[i] > p.winch.torque_max {
                return Err(ParamError::DriveCannotHold {
                    cable: i + 1,
                    torque_max: p.winch.torque_max,
                    radius: r,
                    tension: statics[i],
                    needed: r * statics[i],
                });
            }
        }
        // the drives' band is the clip's (self.limits): the clipped command is within it
        let band = self.limits;
        let hold = self.clip(&cmd.tension).applied;
        let loads = self
            .plant
            .cable_loads(&self.state.plant, frame, &Vector12::zeros());
        self.state.actuators = if moving {
            Drives::following(&loads, &hold, p.wire.ea, r, p.winch.friction)
        } else {
            Drives::holding(&loads.length, &hold, p.wire.ea, r)
        };
        let set = DriveSet::new(
            p.wire,
            p.winch,
            &statics,
            &self.state.actuators.payout,
            g,
            band,
        );
        self.drive_set = Some(set);
        Ok(())
    }

    /// Writes the cable and winch outputs (`outputs.drive`) in place, and returns the
    /// tensions the cables carry at the current state with the command's clipped tensions
    /// `applied`. `loads` are the cables' lengths and rates there (their tensions do not matter
    /// here). On ideal winches with rigid cables only `carries` is written: the rest stays 0 from
    /// the start.
    #[inline]
    fn write_drive_outputs(&mut self, applied: &Vector12, loads: &CableLoads) -> Vector12 {
        let carried = match &self.drive_set {
            Some(set) => {
                let r = set.radius();
                let d = &self.state.actuators;
                let t = set.tensions(d, &loads.length, &loads.length_rate);
                let (_, reading) = set.rates(d, applied, &t, &loads.length_rate);
                let o = &mut self.outputs.drive;
                for i in 0..CABLES {
                    o.payout[i] = d.payout[i];
                    o.stretch[i] = loads.length[i] - d.payout[i];
                    o.speed[i] = r * d.speed[i];
                    o.torque[i] = reading.torque[i];
                    o.power[i] = reading.torque[i] * d.speed[i];
                    o.limit[i] = reading.limit[i];
                }
                o.energy = d.energy;
                o.energy_regenerated = d.regenerated;
                o.limit_time = d.limit_time;
                o.power_total = o.power.iter().sum();
                t
            }
            None => {
                // no drive is modelled: its speed, torque and power stay 0 (an ideal winch's line
                // speed is -cable[i].length_rate, its power the tension times that)
                if self.params.wire.model == CableModel::Elastic {
                    let o = &mut self.outputs.drive;
                    for i in 0..CABLES {
                        // an ideal tension source: the payout at which the cable carries the
                        // tension
                        let l = loads.length[i];
                        o.payout[i] = unstretched_length(l, applied[i], self.params.wire.ea);
                        o.stretch[i] = l - o.payout[i];
                    }
                }
                *applied
            }
        };
        let o = &mut self.outputs.drive;
        for i in 0..CABLES {
            o.carries[i] = carried[i] > 0.0;
        }
        carried
    }
}

/// A step's end, as [`Simulation::commit`] takes it.
struct StepEnd<'a, A> {
    /// The loop's state at the end, its controller's part the warm start the outputs'
    /// evaluation started from.
    state: LoopState<A>,
    /// The end time as a compensated sum (high, low).
    time: (f64, f64),
    next_sample: u64,
    held: Option<Command>,
    /// The law memory's rate in the outputs' evaluation.
    rate: LawMemory,
    /// The controller's state after the step's evaluations.
    ctl: ControllerState,
    /// The command the outputs show, and the relative coordinates there.
    cmd: &'a Command,
    relative: &'a (RelativeState, Configuration),
    /// The rotator and the targets at the end.
    frame: &'a (RotatorFrame, TargetSample),
    /// The contact monitor after the step's accepted steps (`None` with contact off: it does
    /// not move).
    contact: Option<ContactMonitor>,
}

/// A command of nothing yet (replaced by the first evaluation).
fn blank_command() -> Command {
    Command {
        tension: Vector12::zeros(),
        allocation: AllocationReport::default(),
    }
}

/// A frame of zeros, overwritten before use: a constant, so that the integrators' frame arrays
/// are filled with zeros in place rather than built and copied.
const BLANK_FRAME: (RotatorFrame, TargetSample) = {
    const Z3: Vector3<f64> = Vector3::new(0.0, 0.0, 0.0);
    const Z12: Vector12 = Vector12::from_array_storage(nalgebra::ArrayStorage([[0.0; 12]; 1]));
    (
        RotatorFrame {
            motion: RotatorMotion {
                position: Z3,
                attitude: Z3,
                velocity: Z3,
                attitude_rate: Z3,
                acceleration: Z3,
                attitude_acc: Z3,
            },
            rotation: Matrix3::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
            omega: Z3,
            alpha: Z3,
        },
        TargetSample {
            x: Z12,
            v: Z12,
            a: Z12,
        },
    )
};

/// Writes the rotator's frame and the targets at `t` into `slot`, in place (a frame is about
/// 550 bytes, large enough for copies to show in a step's cost); a rotator motion that is not
/// finite is refused by name.
fn set_frame<R: RotatorTrajectory>(
    slot: &mut (RotatorFrame, TargetSample),
    rotator: &R,
    targets: &Targets,
    t: f64,
) -> Result<(), StepError> {
    let r = rotator.at(t);
    check_rotator(&r, t)?;
    slot.0 = RotatorFrame::new(&r);
    slot.1 = targets.at(t);
    Ok(())
}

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
    // in the order of RotatorMotion::fields
    const NAMES: [&str; 6] = [
        "rotator position",
        "rotator attitude",
        "rotator velocity",
        "rotator attitude rate",
        "rotator acceleration",
        "rotator attitude acceleration",
    ];
    for (name, v) in NAMES.into_iter().zip(r.fields()) {
        if let Some(&value) = v.iter().find(|x| !x.is_finite()) {
            return Err(StepError::NonFiniteInput { name, value, time });
        }
    }
    Ok(())
}
