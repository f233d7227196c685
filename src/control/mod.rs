//! The controller: the rotator-frame model it knows ([`model`]), the desired trajectory
//! ([`target`]), and the two stages of a command: a control law ([`ControlLaw`], first
//! implementation [`sliding_mode`]) asks for a wrench on B and C, and an [`Allocation`] turns
//! that wrench into cable tensions.
//!
//! A second law plugs in as a variant of [`Law`] with its own parameters and its own signal
//! (the 12 values it reports through `Command::surface`, the output rows and `/state`); a
//! second allocation (tension limits) as a variant of [`Allocation`]. Neither touches the
//! simulation, the FMI glue, the log or the state codec.

pub mod allocation;
pub mod model;
pub mod sliding_mode;
pub mod target;

pub use sliding_mode::{disturbance_bound, SlidingModeController};
pub use target::{TargetSample, Targets};

use crate::params::Params;
use crate::plant::kinematics::{KinematicsError, Vector12};
use crate::plant::RelativeState;
use model::RotatorFrameModel;

/// What a control law asks for at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Demand {
    /// The generalized wrench on B and C in A (forces and moments about their origins), the
    /// right-hand side J T of the model M x_ddot + F + D = J T.
    pub wrench: Vector12,
    /// The law's own 12-row signal (the sliding surface s for the sliding-mode law).
    pub signal: Vector12,
}

/// A control law: from the measured relative state and the target to a demanded wrench.
pub trait ControlLaw {
    /// The demand at `state` for `target`, with the model evaluated at that state.
    fn demand(
        &self,
        model: &RotatorFrameModel,
        state: &RelativeState,
        target: &TargetSample,
    ) -> Demand;

    /// The law's signal for a tracking error and its rate (what [`Demand::signal`] holds).
    fn signal(&self, error: &Vector12, error_rate: &Vector12) -> Vector12;
}

/// The control laws this controller can run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Law {
    /// The paper's sliding-mode law (Sec. 3).
    SlidingMode(SlidingModeController),
}

impl ControlLaw for Law {
    #[inline]
    fn demand(
        &self,
        model: &RotatorFrameModel,
        state: &RelativeState,
        target: &TargetSample,
    ) -> Demand {
        match self {
            Law::SlidingMode(l) => l.demand(model, state, target),
        }
    }

    #[inline]
    fn signal(&self, error: &Vector12, error_rate: &Vector12) -> Vector12 {
        match self {
            Law::SlidingMode(l) => l.signal(error, error_rate),
        }
    }
}

/// How a demanded wrench becomes cable tensions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Allocation {
    /// T = J^-1 w: the one tension set that gives the wrench exactly (12 cables, 12 rows),
    /// whatever its signs; the plant clips it.
    #[default]
    Exact,
}

impl Allocation {
    /// The tensions (N) that produce `wrench` through the structure matrix of `model`.
    #[inline]
    pub fn tensions(
        &self,
        model: &RotatorFrameModel,
        wrench: &Vector12,
    ) -> Result<Vector12, KinematicsError> {
        match self {
            Allocation::Exact => model.j.solve(wrench),
        }
    }
}

/// One evaluation of the controller.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Command {
    /// Commanded tensions (N), before any clipping.
    pub tension: Vector12,
    /// The law's signal ([`Demand::signal`]; the sliding surface s for the sliding-mode law).
    pub surface: Vector12,
    /// Tracking error x - x_d.
    pub error: Vector12,
}

/// The controller: a law and an allocation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Controller {
    /// The control law.
    pub law: Law,
    /// The allocation of its wrench to tensions.
    pub allocation: Allocation,
}

impl Controller {
    /// The controller of these parameters (today: the sliding-mode law, exact allocation).
    pub fn new(params: &Params) -> Result<Self, KinematicsError> {
        Ok(Self {
            law: Law::SlidingMode(SlidingModeController::new(params)?),
            allocation: Allocation::Exact,
        })
    }

    /// The command at `state` for `target`.
    #[inline]
    pub fn command(
        &self,
        model: &RotatorFrameModel,
        state: &RelativeState,
        target: &TargetSample,
    ) -> Result<Command, KinematicsError> {
        let demand = self.law.demand(model, state, target);
        Ok(Command {
            tension: self.allocation.tensions(model, &demand.wrench)?,
            surface: demand.signal,
            error: state.x - target.x,
        })
    }
}
