//! The allocation's settings: the method (`control.allocation`), its parameters and their
//! defaults, and the settings checked once per run ([`AllocationSettings`]).

use thiserror::Error;

/// How the controller's wrench becomes tensions (`control.allocation`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum AllocationMethod {
    /// 0: the paper's T = J^-1 w; the plant clips what leaves the limits.
    Exact,
    /// 1 (default): tensions within [tension_min + margin, tension_max - margin] closest to the
    /// wrench, end-effector rows first; exactly J^-1 w where that lies within the bounds.
    #[default]
    Feasible,
}

/// The allocation's own config (its rows `control.allocation`, `control.allocation_margin`,
/// `control.allocation_weights[1..3]`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AllocationConfig {
    /// How the wrench becomes tensions.
    pub method: AllocationMethod,
    /// Margin (N) the feasible allocation keeps from each tension limit.
    pub margin: f64,
    /// Weights of the feasible allocation on the squared wrench residual: end-effector rows,
    /// spreader force rows (position), spreader moment rows (attitude).
    pub weights: [f64; 3],
}

impl Default for AllocationConfig {
    fn default() -> Self {
        Self {
            method: AllocationMethod::default(),
            margin: DEFAULT_MARGIN,
            // end-effector first; the spreader's attitude above its position in newton terms,
            // level with it in acceleration terms (the module doc)
            weights: [
                DEFAULT_WEIGHT_EFFECTOR,
                DEFAULT_WEIGHT_SPREADER_POSITION,
                DEFAULT_WEIGHT_SPREADER_ATTITUDE,
            ],
        }
    }
}

impl AllocationConfig {
    /// The feasible allocation's settings for the winches' tension limits (N).
    pub fn settings(&self, tension_min: f64, tension_max: f64) -> AllocationSettings {
        AllocationSettings {
            margin: self.margin,
            weight_effector: self.weights[0],
            weight_spreader_position: self.weights[1],
            weight_spreader_attitude: self.weights[2],
            ..AllocationSettings::new(tension_min, tension_max)
        }
    }
}

/// Default weight of the end-effector rows (6-11) on the squared residual.
pub const DEFAULT_WEIGHT_EFFECTOR: f64 = 1e6;
/// Default weight of the spreader's force rows (0-2, its position) on the squared residual.
pub const DEFAULT_WEIGHT_SPREADER_POSITION: f64 = 1e2;
/// Default weight of the spreader's moment rows (3-5, its attitude) on the squared residual.
/// Above the position's weight in newton terms, of the same order in acceleration terms (a
/// newton-metre turns the spreader more than a newton moves it: 1 / 8.66 kg m^2 against
/// 1 / 100 kg): the end-effector stays first, and the spreader's attitude is not given up
/// before its position (module documentation).
pub const DEFAULT_WEIGHT_SPREADER_ATTITUDE: f64 = 1e4;
/// Default margin (N) kept from each tension limit: about 3 % of the least static tension of the
/// paper's set point (327 N), so that a cable allocated at its lower bound stays taut.
pub const DEFAULT_MARGIN: f64 = 10.0;
/// Default iteration cap: least-squares solves per call. Twelve cables need at most a few
/// dozen in practice (each hold or release is one); the cap only stops numerical cycling.
pub const DEFAULT_MAX_ITERATIONS: u32 = 64;

/// Parameter names, as the FMU's variable table will spell them.
pub mod names {
    /// The margin kept from each tension limit (N).
    pub const MARGIN: &str = "control.allocation_margin";
    /// The end-effector rows' weight.
    pub const WEIGHT_EFFECTOR: &str = "control.allocation_weight_effector";
    /// The spreader force rows' weight.
    pub const WEIGHT_SPREADER_POSITION: &str = "control.allocation_weight_spreader_position";
    /// The spreader moment rows' weight.
    pub const WEIGHT_SPREADER_ATTITUDE: &str = "control.allocation_weight_spreader_attitude";
    /// The lowest tension a cable can hold (N).
    pub const TENSION_MIN: &str = "cable.tension_min";
    /// The highest tension a winch can apply (N).
    pub const TENSION_MAX: &str = "cable.tension_max";
}

/// The allocation's parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AllocationSettings {
    /// `cable.tension_min` (N).
    pub tension_min: f64,
    /// `cable.tension_max` (N).
    pub tension_max: f64,
    /// `control.allocation_margin` (N): the bounds are [tension_min + margin, tension_max - margin].
    pub margin: f64,
    /// `control.allocation_weight_effector`: weight of the end-effector rows on the squared residual.
    pub weight_effector: f64,
    /// `control.allocation_weight_spreader_position`: weight of the spreader force rows.
    pub weight_spreader_position: f64,
    /// `control.allocation_weight_spreader_attitude`: weight of the spreader moment rows.
    pub weight_spreader_attitude: f64,
    /// Cap on least-squares solves per call (not a user parameter; see [`DEFAULT_MAX_ITERATIONS`]).
    pub max_iterations: u32,
}

/// A rejected [`AllocationSettings`]; each message names the parameter.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
pub enum AllocationSettingsError {
    /// A value is NaN or infinite.
    #[error("{name} = {value} must be finite")]
    NotFinite {
        /// Parameter name.
        name: &'static str,
        /// The rejected value.
        value: f64,
    },
    /// A value that must be zero or positive is negative.
    #[error("{name} = {value} must not be negative")]
    Negative {
        /// Parameter name.
        name: &'static str,
        /// The rejected value.
        value: f64,
    },
    /// Every weight is zero: the objective would not depend on the tensions.
    #[error("control.allocation_weight_effector, control.allocation_weight_spreader_position and control.allocation_weight_spreader_attitude are all zero: at least one must be positive")]
    AllWeightsZero,
    /// The margin leaves no room between the bounds.
    #[error("control.allocation_margin = {margin} N leaves no room between the bounds: cable.tension_min + margin = {lo} N is not below cable.tension_max - margin = {hi} N")]
    NoRoom {
        /// `control.allocation_margin` (N).
        margin: f64,
        /// tension_min + margin (N).
        lo: f64,
        /// tension_max - margin (N).
        hi: f64,
    },
    /// The iteration cap is zero.
    #[error("the allocation's iteration cap must be at least 1")]
    NoIterations,
}

impl AllocationSettings {
    /// The defaults with the given tension limits (N).
    pub fn new(tension_min: f64, tension_max: f64) -> Self {
        Self {
            tension_min,
            tension_max,
            margin: DEFAULT_MARGIN,
            weight_effector: DEFAULT_WEIGHT_EFFECTOR,
            weight_spreader_position: DEFAULT_WEIGHT_SPREADER_POSITION,
            weight_spreader_attitude: DEFAULT_WEIGHT_SPREADER_ATTITUDE,
            max_iterations: DEFAULT_MAX_ITERATIONS,
        }
    }

    /// The bounds (lo, hi) = (tension_min + margin, tension_max - margin) (N).
    pub fn bounds(&self) -> (f64, f64) {
        (
            self.tension_min + self.margin,
            self.tension_max - self.margin,
        )
    }

    /// Refuses NaN or infinite values, negative weights or margin, all-zero weights, a margin
    /// that leaves lo >= hi, and a zero iteration cap; the error names the parameter.
    pub fn validate(&self) -> Result<(), AllocationSettingsError> {
        let values = [
            (names::TENSION_MIN, self.tension_min),
            (names::TENSION_MAX, self.tension_max),
            (names::MARGIN, self.margin),
            (names::WEIGHT_EFFECTOR, self.weight_effector),
            (
                names::WEIGHT_SPREADER_POSITION,
                self.weight_spreader_position,
            ),
            (
                names::WEIGHT_SPREADER_ATTITUDE,
                self.weight_spreader_attitude,
            ),
        ];
        for (name, value) in values {
            if !value.is_finite() {
                return Err(AllocationSettingsError::NotFinite { name, value });
            }
        }
        for (name, value) in &values[2..] {
            if *value < 0.0 {
                return Err(AllocationSettingsError::Negative {
                    name,
                    value: *value,
                });
            }
        }
        if values[3..].iter().all(|(_, w)| *w == 0.0) {
            return Err(AllocationSettingsError::AllWeightsZero);
        }
        let (lo, hi) = self.bounds();
        if lo.partial_cmp(&hi) != Some(std::cmp::Ordering::Less) {
            return Err(AllocationSettingsError::NoRoom {
                margin: self.margin,
                lo,
                hi,
            });
        }
        if self.max_iterations == 0 {
            return Err(AllocationSettingsError::NoIterations);
        }
        Ok(())
    }
}
