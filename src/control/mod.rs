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

use crate::params::{AllocationMethod, Params};
use crate::plant::kinematics::{KinematicsError, Vector12};
use crate::plant::RelativeState;
use allocation::{
    AllocationError, AllocationSettings, AllocationSettingsError, Allocator, Residuals, WarmStart,
};
use model::RotatorFrameModel;
use thiserror::Error;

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
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Allocation {
    /// T = J^-1 w: the one tension set that gives the wrench exactly (12 cables, 12 rows),
    /// whatever its signs; the plant clips it.
    #[default]
    Exact,
    /// Tensions within [tension_min + margin, tension_max - margin] closest to the wrench,
    /// the end-effector's rows first ([`allocation::Allocator`]); exactly J^-1 w where that
    /// lies within the bounds.
    Feasible(Allocator),
}

/// The end-effector force residual (N) above which its rows count as not met: a logger
/// warning and `fmi2Warning` at the step where that begins. About 0.1 % of the end-effector's
/// weight; the feasible allocation's own trade leaves at most about 0.1 N where the rows can be
/// met (module [`allocation`]).
pub const EFFECTOR_RESIDUAL_WARNING: f64 = 5.0;

/// `control.allocation`: 0 = exact, 1 = feasible.
pub const ALLOCATION_EXACT: i32 = 0;
/// `control.allocation`: 0 = exact, 1 = feasible.
pub const ALLOCATION_FEASIBLE: i32 = 1;

/// What the allocation did at one evaluation: the outputs `control.tension_margin_*`,
/// `control.residual_*` and `control.allocation_active` come from it.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AllocationReport {
    /// True when the bounds bound (the feasible allocation ran its bounded solver).
    pub active: bool,
    /// The wrench residual per priority level of the tensions the plant applies (the
    /// commanded ones clipped to [tension_min, tension_max]) (N, N m).
    pub residual: Residuals,
    /// Least T - tension_min over the cables, of the commanded tensions (N; negative: slack).
    pub margin_low: f64,
    /// Least tension_max - T over the cables (N; negative: saturated).
    pub margin_high: f64,
    /// Cables held at the lower bound (bit i - 1 for cable i; feasible only).
    pub at_lower: u16,
    /// Cables held at the upper bound.
    pub at_upper: u16,
    /// The cable (0-based) with the largest |T| of the exact solution J^-1 w, and that T (N).
    pub exact_peak: (usize, f64),
}

impl Allocation {
    /// The tensions (N) that produce `wrench` through the structure matrix of `model`, and
    /// what the allocation did (`limits` = (tension_min, tension_max)). `warm` is the feasible
    /// allocation's warm start, updated (untouched by the exact one).
    #[inline]
    pub fn tensions(
        &self,
        model: &RotatorFrameModel,
        wrench: &Vector12,
        limits: (f64, f64),
        warm: &mut WarmStart,
    ) -> Result<(Vector12, AllocationReport), KinematicsError> {
        let (tension, active, at_lower, at_upper, exact_peak) = match self {
            Allocation::Exact => {
                let t = model.j.solve(wrench)?;
                let peak = t.iamax();
                (t, false, 0, 0, (peak, t[peak]))
            }
            Allocation::Feasible(a) => match a.allocate_with(warm, &model.j, wrench) {
                Ok(r) => (r.tensions, r.active, r.at_lower, r.at_upper, r.exact_peak),
                Err(AllocationError::SingularBlock { block, condition }) => {
                    return Err(KinematicsError::SingularStructure { block, condition })
                }
                // a NaN in the wrench or J: the exact solve carries it to the simulation's
                // non-finite check, as with the exact allocation
                Err(AllocationError::NonFiniteInput { .. }) => {
                    let t = model.j.solve(wrench)?;
                    (t, false, 0, 0, (0, f64::NAN))
                }
                // numerical cycling (never seen): the best feasible tensions, flagged active
                Err(AllocationError::IterationCap { best, .. }) => {
                    let t = model.j.solve(wrench)?;
                    let peak = t.iamax();
                    (best, true, 0, 0, (peak, t[peak]))
                }
            },
        };
        let (min, max) = limits;
        let applied = tension.map(|t| t.clamp(min, max));
        let report = AllocationReport {
            active,
            residual: Residuals::of(&model.j, &applied, wrench),
            margin_low: tension.min() - min,
            margin_high: max - tension.max(),
            at_lower,
            at_upper,
            exact_peak,
        };
        Ok((tension, report))
    }
}

/// Words of [`Command::encode`].
pub const COMMAND_WORDS: usize = 36 + 11;

/// One evaluation of the controller.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Command {
    /// Commanded tensions (N), before any clipping.
    pub tension: Vector12,
    /// The law's signal ([`Demand::signal`]; the sliding surface s for the sliding-mode law).
    pub surface: Vector12,
    /// Tracking error x - x_d.
    pub error: Vector12,
    /// What the allocation did.
    pub allocation: AllocationReport,
}

impl Command {
    /// The command as [`COMMAND_WORDS`] reals, for a saved state (a held sample): tension,
    /// signal, error, then the allocation's report (flags and masks as small integers).
    pub fn encode(&self) -> [f64; COMMAND_WORDS] {
        let mut w = [0.0; COMMAND_WORDS];
        w[..12].copy_from_slice(self.tension.as_slice());
        w[12..24].copy_from_slice(self.surface.as_slice());
        w[24..36].copy_from_slice(self.error.as_slice());
        let a = &self.allocation;
        let r = &a.residual;
        w[36..].copy_from_slice(&[
            f64::from(u8::from(a.active)),
            r.effector_force,
            r.effector_moment,
            r.spreader_position,
            r.spreader_attitude,
            a.margin_low,
            a.margin_high,
            f64::from(a.at_lower),
            f64::from(a.at_upper),
            a.exact_peak.0 as f64,
            a.exact_peak.1,
        ]);
        w
    }

    /// The command [`Command::encode`] wrote; `Err` names what is impossible.
    pub fn decode(w: &[f64; COMMAND_WORDS]) -> Result<Self, String> {
        let v12 = |o: usize| Vector12::from_column_slice(&w[o..o + 12]);
        let small = |x: f64, max: f64, what: &str| -> Result<f64, String> {
            if x.fract() == 0.0 && (0.0..=max).contains(&x) {
                Ok(x)
            } else {
                Err(format!("held command: {what} = {x} is out of range"))
            }
        };
        let mask = (1u16 << 12) as f64 - 1.0;
        let active = small(w[36], 1.0, "allocation active flag")? == 1.0;
        let at_lower = small(w[43], mask, "cables at the lower bound")? as u16;
        let at_upper = small(w[44], mask, "cables at the upper bound")? as u16;
        let peak = small(w[45], 11.0, "peak cable")? as usize;
        Ok(Self {
            tension: v12(0),
            surface: v12(12),
            error: v12(24),
            allocation: AllocationReport {
                active,
                residual: Residuals {
                    effector_force: w[37],
                    effector_moment: w[38],
                    spreader_position: w[39],
                    spreader_attitude: w[40],
                },
                margin_low: w[41],
                margin_high: w[42],
                at_lower,
                at_upper,
                exact_peak: (peak, w[46]),
            },
        })
    }
}

/// What the controller carries from one evaluation to the next: the feasible allocation's
/// warm start (nothing for the exact one).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ControllerState {
    /// The cables the last bounded allocation held at a bound.
    pub warm: WarmStart,
}

/// Words of [`ControllerState::encode`].
pub const CONTROLLER_STATE_WORDS: usize = 2;

impl ControllerState {
    /// The state as reals, for a saved state.
    pub fn encode(&self) -> [f64; CONTROLLER_STATE_WORDS] {
        let (l, u) = self.warm.masks();
        [f64::from(l), f64::from(u)]
    }

    /// The state [`ControllerState::encode`] wrote; `Err` names what is impossible.
    pub fn decode(w: &[f64; CONTROLLER_STATE_WORDS]) -> Result<Self, String> {
        let ok = |x: f64| x.fract() == 0.0 && (0.0..=f64::from(u16::MAX)).contains(&x);
        if !(ok(w[0]) && ok(w[1])) {
            return Err(format!("allocation warm start {w:?} is not two bitmasks"));
        }
        WarmStart::from_masks(w[0] as u16, w[1] as u16)
            .map(|warm| Self { warm })
            .ok_or_else(|| format!("allocation warm start {w:?} names no valid cable set"))
    }
}

/// The controller: a law and an allocation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Controller {
    /// The control law.
    pub law: Law,
    /// The allocation of its wrench to tensions.
    pub allocation: Allocation,
    /// (cable.tension_min, cable.tension_max) (N), for the allocation's report.
    pub limits: (f64, f64),
}

/// A controller that cannot be built from its parameters.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ControllerError {
    /// The geometry at the initial state (for the gains).
    #[error(transparent)]
    Kinematics(#[from] KinematicsError),
    /// The allocation's parameters.
    #[error(transparent)]
    Allocation(#[from] AllocationSettingsError),
}

impl Controller {
    /// The controller of these parameters: the sliding-mode law and the allocation of
    /// `control.allocation` with its settings.
    pub fn new(params: &Params) -> Result<Self, ControllerError> {
        let c = &params.control;
        // the settings are checked (by name) only when they are used: a margin of 10 N leaves
        // no room with cable.tension_max = 0, which the exact allocation runs with
        let settings = allocation_settings(params);
        let allocation = match c.allocation {
            AllocationMethod::Exact => Allocation::Exact,
            AllocationMethod::Feasible => Allocation::Feasible(Allocator::new(settings)?),
        };
        Ok(Self {
            law: Law::SlidingMode(SlidingModeController::new(params)?),
            allocation,
            limits: (params.cable.tension_min, params.cable.tension_max),
        })
    }

    /// The command at `state` for `target`; `state_c` is the controller's state (the warm
    /// start), updated.
    #[inline]
    pub fn command(
        &self,
        model: &RotatorFrameModel,
        state: &RelativeState,
        target: &TargetSample,
        state_c: &mut ControllerState,
    ) -> Result<Command, KinematicsError> {
        let demand = self.law.demand(model, state, target);
        let (tension, allocation) =
            self.allocation
                .tensions(model, &demand.wrench, self.limits, &mut state_c.warm)?;
        Ok(Command {
            tension,
            surface: demand.signal,
            error: state.x - target.x,
            allocation,
        })
    }
}

/// The allocation settings of these parameters.
pub fn allocation_settings(params: &Params) -> AllocationSettings {
    let c = &params.control;
    AllocationSettings {
        margin: c.allocation_margin,
        weight_effector: c.allocation_weights[0],
        weight_spreader_position: c.allocation_weights[1],
        weight_spreader_attitude: c.allocation_weights[2],
        ..AllocationSettings::new(params.cable.tension_min, params.cable.tension_max)
    }
}
