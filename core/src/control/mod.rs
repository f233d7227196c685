//! The controller: the rotator-frame model it knows ([`model`]), the desired trajectory
//! ([`target`]), and the two stages of a command: a control law ([`ControlLaw`]) asks for a
//! wrench on B and C, and a [`TensionAllocation`] turns that wrench into cable tensions.
//!
//! It reads a robot's parameters through the [`Robot`] trait (the platforms, the geometry,
//! the tension limits, gravity, the initial state and its own [`Config`]), which the parameter
//! table's `Params` implements: the parameters are composed of the parts' configs, and this
//! layer does not depend on the table above it.
//!
//! # The laws
//! `control.law` picks one of the laws listed once, in the `laws!` invocation below: its
//! code, its [`Law`] variant and its type. The parameter's range and documentation, the
//! dispatch, the memory's place in the FMU state and each law's rows all derive from that list.
//! A law is a file of this module with a type that implements [`ControlLaw`]: its own config
//! (its parameter rows `control.<NAME>.*`, [`ControlLaw::rows`], held in [`LawConfigs`]), its
//! own memory ([`ControlLaw::State`]) and its own 12-row signal (what `control.surface_norm`
//! and `/state.surface` report; each law documents what it is). Adding one is that file and
//! one line of the list; nothing in the simulation, the FMI glue, the log or the state codec
//! changes (docs/control.md, "Adding a law").
//!
//! | code | law | signal | memory |
//! |---|---|---|---|
//! | 0 (default) | [`sliding_mode`], the paper's | the sliding surface s (Eq. 27) | none |
//! | 1 | [`super_twisting`] | the same s | the integrator v, 12 reals |
//!
//! # When a law's memory moves
//! A law's memory (an integrator, say) is a state of the closed loop. [`ControlLaw::demand`]
//! reads it and returns its rate rather than writing it: the simulation evaluates the law at
//! every stage of an integrator step, at trial states of steps that may be rejected, so a law
//! that wrote its memory there would integrate it once per stage and keep what rejected steps
//! did. Instead:
//! - continuous control (`control.period` = 0): the memory is integrated with the plant's
//!   state, as extra ODE states through the same stages (RK4, or the error-controlled pairs);
//!   a stage sees its own trial memory, a rejected step's memory is dropped with its plant
//!   state, and the result does not depend on how a host chops time (within the tolerance).
//!   The pairs' error estimate covers the memory by the change its error makes to the plant's
//!   rates within the step (its local error times the step, against `solver.tolerance`): a
//!   law's memory is expected to be an acceleration of the coordinates, or scaled like one.
//! - sampled control (`control.period` > 0): the memory moves at each control sample only, in
//!   [`ControlLaw::sample`], which writes it (`&mut`; by default forward Euler over the period:
//!   the discrete integrator of a digital controller), right after the sample's command is
//!   taken, and is held between samples.
//!
//! The memory is part of the simulation's snapshot and of the FMU state (its words after the
//! simulation's other state, checked against the law `control.law` names).

pub mod allocation;
pub mod governor;
pub mod lean;
pub mod model;
pub mod setdown;
pub mod target;

pub use sliding_mode::{disturbance_bound, SlidingModeController};
pub use super_twisting::SuperTwisting;
pub use target::{TargetSample, Targets};

use crate::plant::kinematics::{KinematicsError, Vector12};
use crate::plant::{Body, Geometry, RelativeState};
use crate::table::Row;
use allocation::{AllocationConfig, AllocationMethod};
use allocation::{
    AllocationError, AllocationSettings, AllocationSettingsError, Allocator, Band, Residuals,
    WarmStart,
};
use model::RotatorFrameModel;
use std::fmt::Debug;
use thiserror::Error;

/// What a control law asks for at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Demand<S> {
    /// The generalized wrench on B and C in A (forces and moments about their origins), the
    /// right-hand side J T of the model M x_ddot + F + D = J T.
    pub wrench: Vector12,
    /// The law's own 12-row signal (`control.surface_norm`, `/state.surface`; each law documents
    /// what it is: the sliding surface s of Eq. 27 for both laws so far).
    pub signal: Vector12,
    /// The time derivative of the law's memory at this instant (what the integrator
    /// integrates under continuous control, and [`ControlLaw::sample`] takes when sampled).
    pub rate: S,
}

/// A law's memory: a few reals that the integrator can carry with the plant's state.
pub trait LawState: Copy + Debug + PartialEq + Default {
    /// How many reals it holds (its words in the FMU state).
    const WORDS: usize;
    /// self += a x.
    fn add_scaled(&mut self, a: f64, x: &Self);
    /// The largest magnitude of its reals (0 for none): its part of the error estimate.
    fn amax(&self) -> f64;
    /// True when every real is finite (true for none).
    fn is_finite(&self) -> bool;
    /// Its reals, [`Self::WORDS`] of them, into `out`.
    fn write(&self, out: &mut [f64]);
    /// The memory [`Self::write`] wrote; `Err` names what is impossible.
    fn read(words: &[f64]) -> Result<Self, String>;
    /// Zeroes its part on the end-effector's six rows (a rate: the memory held there while the
    /// load is set down, module [`setdown`]); nothing for a memory without rows.
    #[inline(always)]
    fn zero_effector_rows(&mut self) {}
}

/// The memory of a law without memory.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct NoMemory;

impl LawState for NoMemory {
    const WORDS: usize = 0;
    #[inline(always)]
    fn add_scaled(&mut self, _: f64, _: &Self) {}
    #[inline(always)]
    fn amax(&self) -> f64 {
        0.0
    }
    #[inline(always)]
    fn is_finite(&self) -> bool {
        true
    }
    fn write(&self, _: &mut [f64]) {}
    fn read(_: &[f64]) -> Result<Self, String> {
        Ok(NoMemory)
    }
}

impl LawState for Vector12 {
    const WORDS: usize = 12;
    #[inline]
    fn add_scaled(&mut self, a: f64, x: &Self) {
        self.axpy(a, x, 1.0);
    }
    #[inline]
    fn amax(&self) -> f64 {
        Vector12::amax(self)
    }
    #[inline]
    fn is_finite(&self) -> bool {
        self.iter().all(|x| x.is_finite())
    }
    fn write(&self, out: &mut [f64]) {
        out.copy_from_slice(self.as_slice());
    }
    fn read(words: &[f64]) -> Result<Self, String> {
        Ok(Vector12::from_column_slice(words))
    }
    #[inline]
    fn zero_effector_rows(&mut self) {
        self.fixed_rows_mut::<6>(6).fill(0.0);
    }
}

/// A control law: from the measured relative state, the target and the law's memory to a
/// demanded wrench and the memory's rate.
pub trait ControlLaw: Sized + Copy + Debug + PartialEq {
    /// Its config: what its rows ([`Self::rows`]) set, held in [`crate::params::Params`] as the field of
    /// [`LawConfigs`] named after its module.
    type Config: Copy + Debug + PartialEq + Default;
    /// Its memory ([`NoMemory`] for none); zero at the start of a run. Its reals are expected
    /// to be accelerations of the coordinates, or scaled like them: the error-controlled
    /// methods count their error so (module doc).
    type State: LawState;
    /// Its name: the `control.law` documentation and the prefix of its rows `control.<NAME>.*`.
    const NAME: &'static str;
    /// What it does, what its signal and its memory are, in a sentence (the `control.law`
    /// documentation).
    const DESCRIPTION: &'static str;

    /// Its parameter rows, in the parameter table after `control.law` (rows of any robot's
    /// parameters `P`, reaching its config through [`Robot::control`]: write them with
    /// [`config_row!`](crate::config_row) and [`config_row_at!`](crate::config_row_at)).
    fn rows<P: Robot>() -> Vec<Row<P>> {
        Vec::new()
    }

    /// Checks its config; the error names the row and the value.
    fn validate(_config: &Self::Config) -> Result<(), LawConfigError> {
        Ok(())
    }

    /// The law for these parameters (gains that depend on the geometry are taken at the
    /// initial state).
    fn new<P: Robot>(params: &P) -> Result<Self, KinematicsError>;

    /// The demand at `state` for `target` with the memory `memory`, with the model evaluated
    /// at that state. It reads the memory and returns its rate: an evaluation within an
    /// integrator stage must not move it (the stage may be rejected).
    fn demand(
        &self,
        model: &RotatorFrameModel,
        state: &RelativeState,
        target: &TargetSample,
        memory: &Self::State,
    ) -> Demand<Self::State>;

    /// The law's signal for a tracking error, its rate and the memory (what
    /// [`Demand::signal`] holds).
    fn signal(&self, error: &Vector12, error_rate: &Vector12, memory: &Self::State) -> Vector12;

    /// Moves the memory at a control sample (sampled control): `rate` is the sample's
    /// [`Demand::rate`] and the memory is held for `period` seconds. Forward Euler by default.
    #[inline]
    fn sample(&self, memory: &mut Self::State, rate: &Self::State, period: f64) {
        memory.add_scaled(period, rate);
    }
}

/// The list of laws: `code => Variant(module::Type),` per law. Generates the module
/// declarations, [`LawId`], [`Law`], [`LawMemory`], [`LawConfigs`] and the dispatch; every
/// match below is over this list, so a law is added here and nowhere else.
macro_rules! laws {
    ($($code:literal => $variant:ident($module:ident :: $ty:ident),)+) => {
        $(pub mod $module;)+

        /// Which law `control.law` selects (the first listed is the default).
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
        pub enum LawId {
            #[default]
            $(#[doc = concat!("`control.law` = ", stringify!($code), ": [`", stringify!($module), "::", stringify!($ty), "`].")]
            $variant,)+
        }

        impl LawId {
            /// Every law, in code order.
            pub const ALL: &'static [LawId] = &[$(LawId::$variant,)+];

            /// Its `control.law` code.
            pub fn code(self) -> i32 {
                match self {
                    $(LawId::$variant => $code,)+
                }
            }

            /// The law of a `control.law` code.
            pub fn from_code(code: i32) -> Option<Self> {
                match code {
                    $($code => Some(LawId::$variant),)+
                    _ => None,
                }
            }

            /// Its name ([`ControlLaw::NAME`]).
            pub fn name(self) -> &'static str {
                match self {
                    $(LawId::$variant => <$module::$ty as ControlLaw>::NAME,)+
                }
            }

            /// What it does ([`ControlLaw::DESCRIPTION`]).
            pub fn description(self) -> &'static str {
                match self {
                    $(LawId::$variant => <$module::$ty as ControlLaw>::DESCRIPTION,)+
                }
            }

            /// Words of its memory in the FMU state.
            pub fn memory_words(self) -> usize {
                match self {
                    $(LawId::$variant => <<$module::$ty as ControlLaw>::State as LawState>::WORDS,)+
                }
            }
        }

        /// Each law's config, one field per law named after its module.
        #[derive(Debug, Clone, Copy, PartialEq, Default)]
        pub struct LawConfigs {
            $(#[doc = concat!("The config of [`", stringify!($module), "::", stringify!($ty), "`].")]
            pub $module: <$module::$ty as ControlLaw>::Config,)+
        }

        /// The control laws this controller can run.
        #[derive(Debug, Clone, Copy, PartialEq)]
        pub enum Law {
            $(#[doc = concat!("[`", stringify!($module), "::", stringify!($ty), "`].")]
            $variant($module::$ty),)+
        }

        /// A law's memory, of the law it belongs to.
        #[derive(Debug, Clone, Copy, PartialEq)]
        pub enum LawMemory {
            $(#[doc = concat!("The memory of [`", stringify!($module), "::", stringify!($ty), "`].")]
            $variant(<$module::$ty as ControlLaw>::State),)+
        }

        impl Law {
            /// The law `control.law` selects.
            pub fn new<P: Robot>(params: &P) -> Result<Self, KinematicsError> {
                Ok(match params.control().law {
                    $(LawId::$variant => Law::$variant(<$module::$ty as ControlLaw>::new(params)?),)+
                })
            }

            /// Which law this is.
            pub fn id(&self) -> LawId {
                match self {
                    $(Law::$variant(_) => LawId::$variant,)+
                }
            }

            /// Its memory at the start of a run.
            pub fn initial_memory(&self) -> LawMemory {
                match self {
                    $(Law::$variant(_) => LawMemory::$variant(Default::default()),)+
                }
            }

            /// [`ControlLaw::demand`] of the law, with its memory.
            #[inline]
            pub fn demand(
                &self,
                model: &RotatorFrameModel,
                state: &RelativeState,
                target: &TargetSample,
                memory: &LawMemory,
            ) -> Demand<LawMemory> {
                match (self, memory) {
                    $((Law::$variant(l), LawMemory::$variant(m)) => {
                        let d = l.demand(model, state, target, m);
                        Demand { wrench: d.wrench, signal: d.signal, rate: LawMemory::$variant(d.rate) }
                    })+
                    #[allow(unreachable_patterns)]
                    _ => unreachable!("a law's memory is made by that law"),
                }
            }

            /// [`ControlLaw::signal`] of the law.
            #[inline]
            pub fn signal(&self, error: &Vector12, error_rate: &Vector12, memory: &LawMemory) -> Vector12 {
                match (self, memory) {
                    $((Law::$variant(l), LawMemory::$variant(m)) => l.signal(error, error_rate, m),)+
                    #[allow(unreachable_patterns)]
                    _ => unreachable!("a law's memory is made by that law"),
                }
            }

            /// [`ControlLaw::sample`] of the law.
            #[inline]
            pub fn sample(&self, memory: &mut LawMemory, rate: &LawMemory, period: f64) {
                match (self, memory, rate) {
                    $((Law::$variant(l), LawMemory::$variant(m), LawMemory::$variant(r)) => l.sample(m, r, period),)+
                    #[allow(unreachable_patterns)]
                    _ => unreachable!("a law's memory is made by that law"),
                }
            }
        }

        impl LawMemory {
            /// The zero memory of this memory's law (a rate of nothing).
            #[inline]
            pub fn zero(&self) -> Self {
                match self {
                    $(LawMemory::$variant(_) => LawMemory::$variant(Default::default()),)+
                }
            }

            /// self += a x ([`LawState::add_scaled`]).
            #[inline(always)]
            pub fn add_scaled(&mut self, a: f64, x: &Self) {
                match (self, x) {
                    $((LawMemory::$variant(m), LawMemory::$variant(x)) => m.add_scaled(a, x),)+
                    #[allow(unreachable_patterns)]
                    _ => unreachable!("a law's memory is made by that law"),
                }
            }

            /// [`LawState::zero_effector_rows`].
            #[inline]
            pub fn zero_effector_rows(&mut self) {
                match self {
                    $(LawMemory::$variant(m) => m.zero_effector_rows(),)+
                }
            }

            /// [`LawState::amax`].
            #[inline(always)]
            pub fn amax(&self) -> f64 {
                match self {
                    $(LawMemory::$variant(m) => m.amax(),)+
                }
            }

            /// [`LawState::is_finite`].
            #[inline(always)]
            pub fn is_finite(&self) -> bool {
                match self {
                    $(LawMemory::$variant(m) => m.is_finite(),)+
                }
            }

            /// The law this memory belongs to.
            pub fn id(&self) -> LawId {
                match self {
                    $(LawMemory::$variant(_) => LawId::$variant,)+
                }
            }

            /// Its reals, for a saved state.
            pub fn encode(&self) -> Vec<f64> {
                match self {
                    $(LawMemory::$variant(m) => {
                        let mut w = vec![0.0; <<$module::$ty as ControlLaw>::State as LawState>::WORDS];
                        m.write(&mut w);
                        w
                    })+
                }
            }

            /// The memory of law `id` that [`Self::encode`] wrote; `Err` names what is wrong.
            pub fn decode(id: LawId, words: &[f64]) -> Result<Self, String> {
                if words.len() != id.memory_words() {
                    return Err(format!(
                        "the memory of control law {} ({}) has {} words, not {}",
                        id.code(), id.name(), words.len(), id.memory_words()
                    ));
                }
                match id {
                    $(LawId::$variant => Ok(LawMemory::$variant(
                        <<$module::$ty as ControlLaw>::State as LawState>::read(words)?,
                    )),)+
                }
            }
        }

        /// Every law's parameter rows, in the list's order.
        pub fn law_rows<P: Robot>() -> Vec<Row<P>> {
            let mut rows = Vec::new();
            $(rows.extend(<$module::$ty as ControlLaw>::rows::<P>());)+
            rows
        }

        /// Checks the selected law's config ([`ControlLaw::validate`]).
        pub fn validate_law(config: &Config) -> Result<(), LawConfigError> {
            match config.law {
                $(LawId::$variant => <$module::$ty as ControlLaw>::validate(&config.laws.$module),)+
            }
        }
    };
}

laws! {
    0 => SlidingMode(sliding_mode::SlidingModeController),
    1 => SuperTwisting(super_twisting::SuperTwisting),
}

/// The `control.law` parameter's documentation: every law's code, name and description, in
/// the style of `control.allocation`'s.
pub fn law_parameter_description() -> String {
    let mut s = String::from("Control law:");
    for (i, id) in LawId::ALL.iter().enumerate() {
        let default = if *id == LawId::default() {
            " (default)"
        } else {
            ""
        };
        let sep = if i == 0 { "" } else { ";" };
        s.push_str(&format!(
            "{sep} {} = {}{default}, {}",
            id.code(),
            id.name(),
            id.description()
        ));
    }
    s
}

/// How a demanded wrench becomes cable tensions.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum TensionAllocation {
    /// T = J^-1 w: the one tension set that gives the wrench exactly (12 cables, 12 rows),
    /// whatever its signs; the plant clips it.
    #[default]
    Exact,
    /// Tensions within [tension_min + margin, tension_max - margin] closest to the wrench,
    /// the end-effector's rows first ([`allocation::Allocator`]); exactly J^-1 w where that
    /// lies within the bounds. The default of [`crate::params::Params`] (`control.allocation` = 1).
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

impl TensionAllocation {
    /// The tensions (N) that produce `wrench` through the structure matrix of `model`, and
    /// what the allocation did (`limits` = (tension_min, tension_max)). The feasible allocation
    /// keeps within `band` too, when given (the drives' reachable tensions; the exact one
    /// ignores it). `warm` is the feasible allocation's warm start, updated (untouched by the
    /// exact one).
    #[inline]
    pub fn tensions(
        &self,
        model: &RotatorFrameModel,
        wrench: &Vector12,
        limits: (f64, f64),
        band: Option<&Band>,
        warm: &mut WarmStart,
    ) -> Result<(Vector12, AllocationReport), KinematicsError> {
        let (tension, active, at_lower, at_upper, exact_peak) = match self {
            TensionAllocation::Exact => {
                let t = model.j.solve(wrench)?;
                let peak = t.iamax();
                (t, false, 0, 0, (peak, t[peak]))
            }
            TensionAllocation::Feasible(a) => match match band {
                None => a.tensions_with(warm, &model.j, wrench),
                Some(band) => a.tensions_within(warm, &model.j, wrench, band),
            } {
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
pub const COMMAND_WORDS: usize = 12 + 11;

/// One evaluation of the controller.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Command {
    /// Commanded tensions (N), before any clipping.
    pub tension: Vector12,
    /// What the allocation did.
    pub allocation: AllocationReport,
}

impl Command {
    /// The command as [`COMMAND_WORDS`] reals, for a saved state (a held sample): tension,
    /// then the allocation's report (flags and masks as small integers).
    pub fn encode(&self) -> [f64; COMMAND_WORDS] {
        let mut w = [0.0; COMMAND_WORDS];
        w[..12].copy_from_slice(self.tension.as_slice());
        let a = &self.allocation;
        let r = &a.residual;
        w[12..].copy_from_slice(&[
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
        let small = |x: f64, max: f64, what: &str| -> Result<f64, String> {
            if x.fract() == 0.0 && (0.0..=max).contains(&x) {
                Ok(x)
            } else {
                Err(format!("held command: {what} = {x} is out of range"))
            }
        };
        let mask = (1u16 << 12) as f64 - 1.0;
        let active = small(w[12], 1.0, "allocation active flag")? == 1.0;
        let at_lower = small(w[19], mask, "cables at the lower bound")? as u16;
        let at_upper = small(w[20], mask, "cables at the upper bound")? as u16;
        let peak = small(w[21], 11.0, "peak cable")? as usize;
        Ok(Self {
            tension: Vector12::from_column_slice(&w[..12]),
            allocation: AllocationReport {
                active,
                residual: Residuals {
                    effector_force: w[13],
                    effector_moment: w[14],
                    spreader_position: w[15],
                    spreader_attitude: w[16],
                },
                margin_low: w[17],
                margin_high: w[18],
                at_lower,
                at_upper,
                exact_peak: (peak, w[22]),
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

/// Controller settings, composed of its parts' own configs: the law (`control.law`) and each
/// law's config (the paper's sliding-mode law's is its [`sliding_mode::Gains`]), the allocation's
/// ([`AllocationConfig`]), the spreader's lean and the sample period.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Config {
    /// Which control law runs (`control.law`).
    pub law: LawId,
    /// Each law's own config, one field per law: the paper's sliding-mode gains and design sea
    /// motion (Sec. 3, errata 1-5 (docs/errata.md) fixed) in `laws.sliding_mode`, which the
    /// super-twisting law's surface and automatic gains share on purpose (docs/control.md).
    pub laws: LawConfigs,
    /// Sample period of the controller (s); 0 evaluates it continuously, at every integrator stage.
    pub period: f64,
    /// How the wrench becomes tensions.
    pub allocation: AllocationConfig,
    /// The spreader's lean along x and y: the fraction of the full lean 2 L f_lateral / |f_z|
    /// its set point moves sideways by (module [`lean`]); 0 leaves it.
    pub spreader_lean: [f64; 2],
    /// The reference governor (`control.governor`, module [`governor`]).
    pub governor: governor::GovernorConfig,
    /// The set-down on touchdown (`control.setdown_*`, module [`setdown`]).
    pub setdown: setdown::SetDownConfig,
}

impl Default for Config {
    /// The paper's law and gains (Sec. 4), the feasible allocation, the lean along x.
    fn default() -> Self {
        Self {
            law: LawId::default(),
            laws: LawConfigs::default(),
            period: 0.0,
            allocation: AllocationConfig::default(),
            spreader_lean: lean::DEFAULT_FACTOR,
            governor: governor::GovernorConfig::default(),
            setdown: setdown::SetDownConfig::default(),
        }
    }
}

/// The controller: a law and an allocation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Controller {
    /// The control law.
    pub law: Law,
    /// The allocation of its wrench to tensions.
    pub allocation: TensionAllocation,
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
    /// The controller of these parameters: the law of `control.law` and the allocation of
    /// `control.allocation` with its settings.
    pub fn new<P: Robot>(params: &P) -> Result<Self, ControllerError> {
        let c = params.control();
        // the settings are checked (by name) only when they are used: a margin of 10 N leaves
        // no room with cable.tension_max = 0, which the exact allocation runs with
        let settings = allocation_settings(params);
        let allocation = match c.allocation.method {
            AllocationMethod::Exact => TensionAllocation::Exact,
            AllocationMethod::Feasible => TensionAllocation::Feasible(Allocator::new(settings)?),
        };
        Ok(Self {
            law: Law::new(params)?,
            allocation,
            limits: params.tension_limits(),
        })
    }

    /// The command at `state` for `target` with the law's memory `memory`, and the memory's
    /// rate there; `band` the drives' reachable tensions, if any ([`TensionAllocation::tensions`]);
    /// `state_c` is the controller's state (the warm start), updated.
    #[inline]
    pub fn command(
        &self,
        model: &RotatorFrameModel,
        state: &RelativeState,
        target: &TargetSample,
        memory: &LawMemory,
        band: Option<&Band>,
        state_c: &mut ControllerState,
    ) -> Result<(Command, LawMemory), KinematicsError> {
        self.command_with(model, state, target, memory, band, state_c, None)
    }

    /// [`Self::command`] with the load set down (`setdown`, module [`setdown`]): the demanded
    /// vertical force on C blended to the hold-down force, the memory's rate zero on C's rows.
    /// The caller gives the target that stops the vertical tracking.
    #[inline]
    #[allow(clippy::too_many_arguments)]
    pub fn command_with(
        &self,
        model: &RotatorFrameModel,
        state: &RelativeState,
        target: &TargetSample,
        memory: &LawMemory,
        band: Option<&Band>,
        state_c: &mut ControllerState,
        setdown: Option<&setdown::SetDown>,
    ) -> Result<(Command, LawMemory), KinematicsError> {
        let mut demand = self.law.demand(model, state, target, memory);
        let floored;
        let mut band = band;
        if let Some(s) = setdown {
            demand.wrench[8] = s.blend(&model.j, demand.wrench[8]);
            demand.rate.zero_effector_rows();
            floored = s.floored(band);
            band = Some(&floored);
        }
        let (tension, allocation) = self.allocation.tensions(
            model,
            &demand.wrench,
            self.limits,
            band,
            &mut state_c.warm,
        )?;
        Ok((
            Command {
                tension,
                allocation,
            },
            demand.rate,
        ))
    }
}

/// The allocation settings of these parameters.
pub fn allocation_settings<P: Robot>(params: &P) -> AllocationSettings {
    let (min, max) = params.tension_limits();
    params.control().allocation.settings(min, max)
}

/// What the controller reads of a robot's parameters: the platforms, the cables' geometry and
/// tension limits, gravity, the initial state and its own [`Config`]. The control layer knows
/// parameters only through this trait (`crate::params::Params` implements it), so that it does
/// not depend on the parameter table above it.
pub trait Robot {
    /// The upper spreader B.
    fn spreader(&self) -> &Body;
    /// The end-effector C with its load.
    fn effector(&self) -> &Body;
    /// The cables' attachment points.
    fn geometry(&self) -> &Geometry;
    /// Gravity (m/s2, +down in N).
    fn gravity(&self) -> f64;
    /// (`cable.tension_min`, `cable.tension_max`) (N).
    fn tension_limits(&self) -> (f64, f64);
    /// The initial state relative to A (the gains taken there).
    fn initial(&self) -> &Vector12;
    /// The controller's config.
    fn control(&self) -> &Config;
    /// The controller's config, to set (the rows' setters).
    fn control_mut(&mut self) -> &mut Config;
}

/// A law's config refused by [`ControlLaw::validate`]: the row and why.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("{name} = {value}: {reason}")]
pub struct LawConfigError {
    /// The row (its FMU variable name).
    pub name: String,
    /// The value, as text.
    pub value: String,
    /// What is wrong with it.
    pub reason: String,
}

/// A row of a law's config for any robot's parameters `P:` [`Robot`]: `config_row!(Real,
/// name, "unit", (min, max), description, |c| c.laws.my_law.field)` with `c` the [`Config`]
/// (read through [`Robot::control`], set through [`Robot::control_mut`]).
#[macro_export]
macro_rules! config_row {
    ($kind:ident, $name:expr, $unit:expr, $range:expr, $desc:expr, |$c:ident| $place:expr) => {
        $crate::table::Row::new(
            $name,
            $unit,
            $crate::table::Kind::$kind,
            $range,
            $desc,
            |p: &P, _| {
                let $c = $crate::control::Robot::control(p);
                $crate::table::Value::$kind(::core::clone::Clone::clone(&$place))
            },
            |p: &mut P, _, v| match v {
                $crate::table::Value::$kind(x) => {
                    let $c = $crate::control::Robot::control_mut(p);
                    $place = x;
                    Ok(())
                }
                other => Err(other),
            },
        )
    };
}

/// [`config_row!`] for element `at` of an array field: `|c, i| c.laws.my_law.array[i]`.
#[macro_export]
macro_rules! config_row_at {
    ($kind:ident, $at:expr, $name:expr, $unit:expr, $range:expr, $desc:expr, |$c:ident, $i:tt| $place:expr) => {
        $crate::table::Row::element(
            $at,
            $name,
            $unit,
            $crate::table::Kind::$kind,
            $range,
            $desc,
            |p: &P, $i| {
                let $c = $crate::control::Robot::control(p);
                $crate::table::Value::$kind(::core::clone::Clone::clone(&$place))
            },
            |p: &mut P, $i, v| match v {
                $crate::table::Value::$kind(x) => {
                    let $c = $crate::control::Robot::control_mut(p);
                    $place = x;
                    Ok(())
                }
                other => Err(other),
            },
        )
    };
}
