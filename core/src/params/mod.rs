//! Parameters of the robot, its controller and the solver, with the paper's defaults (Table I
//! and Sec. 4), and their validation.
//!
//! Table I is usable as printed: the repeated points are paired attachment
//! points of an octahedral upper stage. Every value can be overridden; [`Params::validate`]
//! rejects values the model cannot run with, naming the parameter and its value.

use crate::plant::kinematics::{
    cable_lengths, structure_matrix, Configuration, KinematicsError, Vector12, MIN_CABLE_LENGTH,
};
pub mod table;

/// The controller's settings, composed of its parts' own config types.
use crate::control;
pub use crate::control::allocation::{AllocationConfig, AllocationMethod};
pub use crate::control::sliding_mode::{Gains, SeaBound, Switching};
pub use crate::plant::contact::{ContactConfig, ContactModel};
use crate::plant::winch::{CableConfig, CableModel, WinchConfig, WinchModel};
use crate::plant::{Body, Geometry, Plant};
use crate::table::Row;
use nalgebra::Vector3;
use thiserror::Error;

/// Standard gravity (m/s^2), +z in the NED frame.
pub const GRAVITY: f64 = 9.81;

/// A rejected parameter set.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ParamError {
    /// A value that must be finite and positive is not.
    #[error("{name} = {value} must be finite and positive")]
    NotPositive {
        /// Parameter name, as in the FMU's variable table.
        name: String,
        /// The rejected value.
        value: f64,
    },
    /// A value that must be finite is not.
    #[error("{name} = {value} must be finite")]
    NotFinite {
        /// Parameter name.
        name: String,
        /// The rejected value.
        value: f64,
    },
    /// A figure the chosen rung of the cable and winch models needs is not given (0) or not
    /// positive.
    #[error("{name} = {value}: {needs} needs it finite and positive (it has no default: give the figure of your wire or drive)")]
    Needed {
        /// Parameter name.
        name: &'static str,
        /// The value.
        value: f64,
        /// What needs it.
        needs: &'static str,
    },
    /// A figure the deck contact (`contact.model` = 1) needs is not given (0) or outside its
    /// range.
    #[error("{name} = {value} is outside {range}: contact.model = 1 (deck) needs it (it has no default: give the figure of your load and deck)")]
    ContactFigure {
        /// Parameter name.
        name: &'static str,
        /// The value.
        value: f64,
        /// The range it needs.
        range: &'static str,
    },
    /// The set-down's hold-down force would carry the whole load: the deck would take none
    /// of its weight.
    #[error("control.setdown_margin = {value} N is outside [0, {max:.6e}) N: with contact.model = 1 the hold-down tension {tension:.6e} N in the end-effector's six pulley cables pulls it up with {hold:.6e} N at the initial state, which must stay below its weight {weight:.6e} N")]
    HoldDownTooHigh {
        /// control.setdown_margin (N).
        value: f64,
        /// The largest margin below the weight (N).
        max: f64,
        /// The hold-down tension (N).
        tension: f64,
        /// The cables' pull up on C (N).
        hold: f64,
        /// The end-effector's weight (N).
        weight: f64,
    },
    /// The cable and winch models do not go together.
    #[error("winch.model = 1 (drive) needs cable.model = 1 (elastic): a drum drive pays out line through an elastic cable, not a rigid one")]
    DriveNeedsElasticCable,
    /// A drive cannot hold the static load of its cable at the start.
    #[error("winch {cable}: torque_max = {torque_max} N m is below r T = {radius} m x {tension:.1} N = {needed:.1} N m, the torque that holds cable {cable}'s tension at the start: the drive cannot hold its load (raise winch.torque_max or the cable's share of the load)")]
    DriveCannotHold {
        /// Cable number (1-based).
        cable: usize,
        /// winch.torque_max (N m).
        torque_max: f64,
        /// winch.drum_radius (m).
        radius: f64,
        /// The tension at the start (N).
        tension: f64,
        /// r T (N m).
        needed: f64,
    },
    /// A control law's config is refused (the message names the row).
    #[error(transparent)]
    Law(#[from] crate::control::LawConfigError),
    /// A value outside its row's range (the range the model description declares).
    #[error("{0}")]
    OutOfRange(crate::table::RowError),
    /// A tolerance the integrator cannot meet in double precision.
    #[error("solver.tolerance = {value:e} is below {MIN_TOLERANCE:e}: a local error that small is at the rounding error of the state, and the steps would shrink to the floor (more than the solver-step limit of one call); use solver.tolerance >= {MIN_TOLERANCE:e}, or solver.method = 0 (fixed RK4)")]
    ToleranceTooTight {
        /// The rejected value.
        value: f64,
    },
    /// The tension limits are in the wrong order.
    #[error("cable.tension_min = {min} N is greater than cable.tension_max = {max} N")]
    TensionLimits {
        /// cable.tension_min (N).
        min: f64,
        /// cable.tension_max (N).
        max: f64,
    },
    /// A cable has zero length at the initial state.
    #[error("at the initial state, {0}")]
    ZeroLengthCable(KinematicsError),
    /// The allocation's parameters are refused (the message names the parameter).
    #[error("{0}")]
    Allocation(String),
    /// The controller or the outputs cannot be evaluated at the initial state with the initial
    /// inputs (a geometry failure, or a non-finite rotator input).
    #[error("at the initial state: {0}")]
    InitialState(String),
    /// The structure matrix at the initial state is singular or too badly conditioned.
    #[error("the structure matrix J at the initial state has condition number {condition:.4e}, above solver.max_condition = {limit:.4e}: the geometry is singular or nearly so")]
    IllConditioned {
        /// Condition number of J (2-norm); infinite when singular.
        condition: f64,
        /// The configured limit.
        limit: f64,
    },
}

/// Tension limits of the winches.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CableLimits {
    /// Lowest tension a cable can hold (N); 0: cables cannot push.
    pub tension_min: f64,
    /// Highest tension a winch can apply (N).
    pub tension_max: f64,
    /// `cable.breaking_force`: the wire's minimum breaking force (N), for the snatch
    /// criterion; 0 = not given.
    pub breaking_force: f64,
}

/// The integrator of the closed loop (`solver.method`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Method {
    /// Classical fixed-step RK4, steps of `solver.step` (1 ms when it is 0).
    Rk4,
    /// Bogacki-Shampine 3(2), error-controlled, first stage same as last (default).
    #[default]
    Bs32,
    /// Dormand-Prince 5(4), error-controlled, first stage same as last.
    Dp54,
}

/// The default `solver.tolerance`, also the model description's `DefaultExperiment tolerance`.
pub const DEFAULT_TOLERANCE: f64 = 1e-6;

/// The tightest `solver.tolerance` accepted: tighter, the local error would sit at the rounding
/// error of the state (about 1e-15 of 10 m) and the steps would shrink to the floor.
pub const MIN_TOLERANCE: f64 = 1e-12;

/// The fixed RK4 step (s) when `solver.step` is 0 (automatic).
pub const RK4_DEFAULT_STEP: f64 = 1e-3;

/// Integrator settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Solver {
    /// Which integrator.
    pub method: Method,
    /// Local error allowed per step of an error-controlled method (m, m/s, quaternion
    /// components, rad/s: an absolute bound on each component of the inertial state).
    pub tolerance: f64,
    /// The fixed RK4 step, or the largest step of an error-controlled method (s); 0 picks
    /// automatically: 1 ms for RK4, no bound but the communication points, the control samples
    /// and the tolerance for the others.
    pub step: f64,
    /// Largest accepted condition number of J at the initial state.
    pub max_condition: f64,
}

/// Every parameter of the simulation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Params {
    /// Upper spreader B.
    pub spreader: Body,
    /// End-effector C (including its load).
    pub effector: Body,
    /// Cable attachment points.
    pub geometry: Geometry,
    /// Controller.
    pub control: control::Config,
    /// Tension limits.
    pub cable: CableLimits,
    /// The cables' material (`cable.model`, `cable.ea`, `cable.damping_ratio`).
    pub wire: CableConfig,
    /// The winch drives (`winch.*`).
    pub winch: WinchConfig,
    /// Integrator.
    pub solver: Solver,
    /// Initial state relative to A, x_0 = [x_b, Psi_b, x_c, Psi_c], at rest relative to A.
    pub initial: Vector12,
    /// Gravity (m/s^2).
    pub gravity: f64,
    /// Whether a receiving deck is connected (`deck.connected`).
    pub deck: crate::deck::DeckConfig,
    /// The load's contact with the receiving deck (`contact.*`).
    pub contact: ContactConfig,
}

/// The paper's set point x_d = [0, 0, 6, 0, 0, 0, 0, 0, 10, 0, 0, 0] (Sec. 4).
pub fn paper_set_point() -> Vector12 {
    let mut x = Vector12::zeros();
    x[2] = 6.0;
    x[8] = 10.0;
    x
}

/// Default tension_max (N): a winch rating about ten times the largest static tension of the
/// paper's geometry (907 N). The paper gives none.
pub const DEFAULT_TENSION_MAX: f64 = 10_000.0;

impl Default for Params {
    /// Table I and Sec. 4.
    fn default() -> Self {
        let mut initial = Vector12::zeros();
        initial[2] = 5.0;
        initial[8] = 8.0;
        Self {
            spreader: Body {
                mass: 100.0,
                inertia: Vector3::new(33.67, 8.66, 41.66),
            },
            effector: Body {
                mass: 500.0,
                inertia: Vector3::new(1550.0, 180.0, 1727.0),
            },
            geometry: Geometry::table_one(),
            control: control::Config::default(),
            cable: CableLimits {
                tension_min: 0.0,
                tension_max: DEFAULT_TENSION_MAX,
                breaking_force: 0.0,
            },
            wire: CableConfig::default(),
            winch: WinchConfig::default(),
            solver: Solver {
                method: Method::default(),
                tolerance: DEFAULT_TOLERANCE,
                step: 0.0,
                max_condition: 1e4,
            },
            initial,
            gravity: GRAVITY,
            deck: crate::deck::DeckConfig::default(),
            contact: ContactConfig::default(),
        }
    }
}

/// The refusal of `value` for `row`: a value that must be positive, one that must be finite,
/// or one outside the row's range, each naming the row and the value.
fn range_error(row: &crate::table::Row<Params>, value: f64) -> ParamError {
    let name = row.name.to_string();
    if row.min_exclusive && row.min == Some(0.0) && row.max.is_none() {
        ParamError::NotPositive { name, value }
    } else if row.min.is_none() && row.max.is_none() {
        ParamError::NotFinite { name, value }
    } else {
        ParamError::OutOfRange(row.range_error(&crate::table::Value::Real(value)))
    }
}

impl Params {
    /// The inertial plant of these parameters: the bodies, gravity and the geometry.
    pub fn plant(&self) -> Plant {
        Plant::new(self.spreader, self.effector, self.gravity, &self.geometry)
    }

    /// Checks every value; the error names the first bad parameter (FMU variable names).
    pub fn validate(&self) -> Result<(), ParamError> {
        self.validate_in(&table::param_rows())
    }

    /// [`Self::validate`] with the rows of [`table::param_rows`] built once by the caller.
    pub fn validate_in(&self, rows: &[Row<Params>]) -> Result<(), ParamError> {
        // every range is the row's (core/src/params/table.rs), as the model description declares it
        for row in rows {
            let v = row.get(self);
            if !row.in_range(&v) {
                return Err(range_error(row, v.as_f64()));
            }
        }
        crate::control::validate_law(&self.control)?;
        self.validate_drives()?;
        self.contact
            .check()
            .map_err(|e| ParamError::ContactFigure {
                name: e.name,
                value: e.value,
                range: e.range,
            })?;
        if self.cable.tension_min > self.cable.tension_max {
            return Err(ParamError::TensionLimits {
                min: self.cable.tension_min,
                max: self.cable.tension_max,
            });
        }
        if self.solver.tolerance < MIN_TOLERANCE {
            return Err(ParamError::ToleranceTooTight {
                value: self.solver.tolerance,
            });
        }
        let config = Configuration::from_coordinates(&self.initial);
        if let Some((i, &l)) = cable_lengths(&self.geometry, &config)
            .iter()
            .enumerate()
            .find(|(_, &l)| l.is_nan() || l < MIN_CABLE_LENGTH)
        {
            return Err(ParamError::ZeroLengthCable(
                KinematicsError::ZeroLengthCable {
                    cable: i + 1,
                    length: l,
                },
            ));
        }
        let j = structure_matrix(&self.geometry, &config).map_err(ParamError::ZeroLengthCable)?;
        let condition = j.condition_number();
        if condition.is_nan() || condition > self.solver.max_condition {
            return Err(ParamError::IllConditioned {
                condition,
                limit: self.solver.max_condition,
            });
        }
        Ok(())
    }
}

impl Params {
    /// The rungs of the cable and winch models, and the figures each needs.
    fn validate_drives(&self) -> Result<(), ParamError> {
        let elastic = self.wire.model == CableModel::Elastic;
        let drive = self.winch.model == WinchModel::Drive;
        if drive && !elastic {
            return Err(ParamError::DriveNeedsElasticCable);
        }
        let ok = |v: f64| v.is_finite() && v > 0.0;
        if elastic && !ok(self.wire.ea) {
            return Err(ParamError::Needed {
                name: "cable.ea",
                value: self.wire.ea,
                needs: "cable.model = 1 (elastic)",
            });
        }
        if drive {
            if let Some(&(name, value)) = self.winch.required().iter().find(|(_, v)| !ok(*v)) {
                return Err(ParamError::Needed {
                    name,
                    value,
                    needs: "winch.model = 1 (drive)",
                });
            }
        }
        Ok(())
    }
}

/// The controller reads the parameters through [`crate::control::Robot`].
impl crate::control::Robot for Params {
    #[inline(always)]
    fn spreader(&self) -> &Body {
        &self.spreader
    }
    #[inline(always)]
    fn effector(&self) -> &Body {
        &self.effector
    }
    #[inline(always)]
    fn geometry(&self) -> &Geometry {
        &self.geometry
    }
    #[inline(always)]
    fn gravity(&self) -> f64 {
        self.gravity
    }
    #[inline(always)]
    fn tension_limits(&self) -> (f64, f64) {
        (self.cable.tension_min, self.cable.tension_max)
    }
    #[inline(always)]
    fn initial(&self) -> &Vector12 {
        &self.initial
    }
    #[inline(always)]
    fn control(&self) -> &control::Config {
        &self.control
    }
    #[inline(always)]
    fn control_mut(&mut self) -> &mut control::Config {
        &mut self.control
    }
}

/// A parameter name that [`Params::set`] does not know.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[error("unknown parameter {0:?}")]
pub struct UnknownParameter(pub String);

/// Why [`Params::set`] refused.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SetError {
    /// No parameter has this name.
    #[error(transparent)]
    Unknown(#[from] UnknownParameter),
    /// The value is not one the parameter takes: an enumeration's option, a flag's 0 or 1.
    #[error("{name} = {value} {expected}")]
    Value {
        /// The parameter.
        name: String,
        /// The value given.
        value: f64,
        /// What it takes.
        expected: String,
    },
}

impl Params {
    /// Sets a parameter by its FMU variable name (`spreader.mass`, `anchor.rotator[3].x`,
    /// `control.lambda[7]`, `initial.effector.z`, ...): a row of [`table::param_rows`].
    /// Flags take 0 or 1, enumerations an integer among their options (`solver.method` = 2
    /// is Dormand-Prince 5(4)); anything else is refused with the name. The value is not
    /// validated further here: call [`Params::validate`] when done.
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), SetError> {
        self.set_in(&table::param_rows(), name, value)
    }

    /// [`Self::set`] with the rows of [`table::param_rows`] built once by the caller (the table
    /// is built on each call of `param_rows`, so a caller setting many values keeps it).
    pub fn set_in(&mut self, rows: &[Row<Params>], name: &str, value: f64) -> Result<(), SetError> {
        let row = rows
            .iter()
            .find(|r| r.name == name)
            .ok_or_else(|| UnknownParameter(name.to_string()))?;
        let refused = |expected| SetError::Value {
            name: name.to_string(),
            value,
            expected,
        };
        let v = row.value_from_f64(value).map_err(refused)?;
        row.set_checked(self, v).map_err(|e| refused(e.rule))
    }
}
