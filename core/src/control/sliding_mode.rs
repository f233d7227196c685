//! The sliding-mode controller of Sec. 3 (Eqs. 27-36), with errata 1-5 and 9 (docs/errata.md) fixed.
//!
//! - Sliding surface (Eq. 27, erratum 1 (docs/errata.md): 12-dimensional): s = (x_dot - x_dot_d) + Lambda (x - x_d).
//! - Control law (Eq. 33, erratum 3 (docs/errata.md): with the desired acceleration, the Lambda x_dot_d term and
//!   the known gravity term):
//!   T = J^-1 [ F + D_gravity + M ( x_ddot_d - Lambda (x_dot - x_dot_d) - K sat(s / Phi) ) ].
//!   Then s_dot = -K sat(s / Phi) - M^-1 D_unknown, so s reaches the boundary layer when
//!   k_i >= sum_j |M^-1_ij| D_bar_j + eta_i (Eq. 31, erratum 4 (docs/errata.md): the sum runs over all 12 j).
//! - Disturbance bound (Eq. 35, erratum 5 (docs/errata.md): omega^2 = (0.5 pi)^2 for the paper's heave):
//!   D_bar = m omega_i^2 A_i on the force rows. For rotator roll, pitch and yaw (beyond the
//!   paper) the bound adds m (alpha_max + omega_max^2) |x_0| on every force row and
//!   I_max (alpha_max + omega_max^2) on every moment row, a conservative reading of the
//!   alpha x x + w x (w x x) and I alpha terms of D, with alpha_max = sum of omega_k^2 A_k,
//!   omega_max = sum of omega_k A_k over the rotation axes and x_0 the initial position.
//!
//! With sat() the tracking error is bounded, not zero (erratum 9 (docs/errata.md)). Nothing in the law keeps the
//! tensions positive: the plant clips them and the step reports it.
//!
//! `control.law` = 0 (the default). Its signal is the sliding surface s of Eq. 27; it has no
//! memory ([`NoMemory`]), and its rows are the paper's, kept as they were: `control.lambda`,
//! `control.eta`, `control.k`, `control.auto_gains`, `control.phi`, `control.switching` and the
//! design sea motion `sea.*` ([`Gains`], the law's config: `laws.sliding_mode` of
//! [`crate::control::Config`]).

use super::model::RotatorFrameModel;
use super::{ControlLaw, Demand, NoMemory, TargetSample};
use super::Robot;
use crate::plant::kinematics::{KinematicsError, Matrix12, Vector12};
use crate::plant::RelativeState;

/// The switching function of the sliding-mode law.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Switching {
    /// Boundary layer sat(s / Phi) of Eq. (32) (default).
    #[default]
    Saturation,
    /// The ideal sgn(s) of Eq. (30): chatters (erratum 9 (docs/errata.md)).
    Sign,
}

/// Amplitudes and angular frequencies of the sea motion the controller is designed for
/// (Sec. 3.2, Eq. 35), per axis north, east, down, roll, pitch, yaw.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeaBound {
    /// Amplitudes (m, m, m, rad, rad, rad).
    pub amplitude: [f64; 6],
    /// Angular frequencies (rad/s).
    pub frequency: [f64; 6],
}

/// The paper's law's own config (its rows `control.lambda`, `control.eta`, `control.phi`,
/// `control.switching`, `control.auto_gains`, `control.k` and the design sea motion `sea.*`):
/// the gains of Sec. 3 and the sea motion they are designed for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gains {
    /// Lambda, the sliding surface slopes (1/s), Eq. (27).
    pub lambda: [f64; 12],
    /// eta, the reaching margins (m/s^2 or rad/s^2), Eq. (31).
    pub eta: [f64; 12],
    /// Boundary layer thickness Phi_o (erratum 8 (docs/errata.md): not given; 0.1 by default).
    pub phi: f64,
    /// sat() or sgn().
    pub switching: Switching,
    /// Derive the gains k_i from the disturbance bound (Eq. 31, 35) when true; use `k` otherwise.
    pub auto_gains: bool,
    /// Gains k_i used when `auto_gains` is false.
    pub k: [f64; 12],
    /// The sea motion behind the disturbance bound D_bar.
    pub sea: SeaBound,
}

impl Default for Gains {
    /// Sec. 4: Lambda = eta = 5, Phi = 0.1, sat(), gains from the bound of the paper's heave
    /// (1 m at 0.5 pi rad/s).
    fn default() -> Self {
        let half_pi = 0.5 * std::f64::consts::PI;
        Self {
            lambda: [5.0; 12],
            eta: [5.0; 12],
            phi: 0.1,
            switching: Switching::Saturation,
            auto_gains: true,
            k: [5.0; 12],
            sea: SeaBound {
                amplitude: [0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
                frequency: [0.0, 0.0, half_pi, 0.0, 0.0, 0.0],
            },
        }
    }
}

/// The sliding-mode controller.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlidingModeController {
    /// Lambda (1/s).
    pub lambda: Vector12,
    /// K, the switching gains.
    pub k: Vector12,
    /// Boundary layer thickness Phi_o.
    pub phi: f64,
    /// sat or sgn.
    pub switching: Switching,
}

/// The disturbance bound D_bar (Eq. 35, generalized as in the module doc), without gravity.
pub fn disturbance_bound<P: Robot>(params: &P) -> Vector12 {
    let sea = &params.control().laws.sliding_mode.sea;
    let mut alpha_max = 0.0;
    let mut omega_max = 0.0;
    for axis in 3..6 {
        alpha_max += sea.frequency[axis].powi(2) * sea.amplitude[axis];
        omega_max += sea.frequency[axis] * sea.amplitude[axis];
    }
    let rotation = alpha_max + omega_max * omega_max;
    let mut d = Vector12::zeros();
    for (k, body) in [params.spreader(), params.effector()].into_iter().enumerate() {
        let o = 6 * k;
        let x0 = params.initial().fixed_rows::<3>(o).norm();
        for axis in 0..3 {
            d[o + axis] =
                body.mass * (sea.frequency[axis].powi(2) * sea.amplitude[axis] + rotation * x0);
            d[o + 3 + axis] = body.inertia.max() * rotation;
        }
    }
    d
}

impl SlidingModeController {
    /// The controller for these parameters. With `control.auto_gains`, k_i = sum_j |M^-1_ij|
    /// D_bar_j + eta_i with M at the initial state (Eq. 31); the paper's case gives
    /// k = (0.5 pi)^2 + 5 on the two z rows and 5 elsewhere (Eq. 36).
    pub fn new<P: Robot>(params: &P) -> Result<Self, KinematicsError> {
        let gains = &params.control().laws.sliding_mode;
        let k = if gains.auto_gains {
            reaching_bound(
                params,
                Vector12::from_column_slice(&gains.eta),
                &disturbance_bound(params),
            )?
        } else {
            Vector12::from_column_slice(&gains.k)
        };
        Ok(Self::with_gains(gains, k))
    }

    /// The law of `gains` with the switching gains `k` (the rows of K).
    pub fn with_gains(gains: &Gains, k: Vector12) -> Self {
        Self {
            lambda: Vector12::from_column_slice(&gains.lambda),
            k,
            phi: gains.phi,
            switching: gains.switching,
        }
    }
}

/// start_i + sum_j |M^-1_ij| bound_j with M at the initial state at rest (Eq. 31's sum): what
/// a disturbance of at most `bound` (N, N m, or their rates) does to each coordinate's
/// acceleration (or its rate), plus `start`.
pub fn reaching_bound<P: Robot>(
    params: &P,
    start: Vector12,
    bound: &Vector12,
) -> Result<Vector12, KinematicsError> {
    let model = RotatorFrameModel::new(
        params,
        params.initial(),
        &Vector12::zeros(),
        &crate::rotator::RotatorFrame::new(&crate::rotator::RotatorMotion::at_rest()),
    )?;
    // M is invertible away from pitch = +-90 deg (Euler gimbal lock)
    let m_inv = model.m().try_inverse().unwrap_or_else(Matrix12::zeros);
    let mut k = start;
    for i in 0..12 {
        for j in 0..12 {
            k[i] += m_inv[(i, j)].abs() * bound[j];
        }
    }
    Ok(k)
}

impl ControlLaw for SlidingModeController {
    /// The paper's gains and design sea motion. Their rows keep the paper's names
    /// (`control.lambda[i]`, `control.eta[i]`, `control.phi`, `sea.*`, ...: module doc) and
    /// their place in the parameter table, outside `control.sliding_mode.*`.
    type Config = Gains;
    type State = NoMemory;
    const NAME: &'static str = "sliding_mode";
    const DESCRIPTION: &'static str = "the paper's sliding-mode law (Sec. 3, Eq. 33): -K sat(s/Phi) on the sliding surface s (Eq. 27), which is its signal, and no memory";

    fn new<P: Robot>(params: &P) -> Result<Self, KinematicsError> {
        SlidingModeController::new(params)
    }

    /// Eq. 33 with errata 1-5 (docs/errata.md): the wrench
    /// F + D_gravity + M (x_ddot_d - Lambda (x_dot - x_dot_d) - K sat(s / Phi)).
    #[inline]
    fn demand(
        &self,
        model: &RotatorFrameModel,
        state: &RelativeState,
        target: &TargetSample,
        _memory: &NoMemory,
    ) -> Demand<NoMemory> {
        let error = state.x - target.x;
        let error_rate = state.x_dot - target.v;
        let surface = error_rate + self.lambda.component_mul(&error);
        let switch = surface.map(|s| match self.switching {
            Switching::Saturation => (s / self.phi).clamp(-1.0, 1.0),
            Switching::Sign => {
                if s > 0.0 {
                    1.0
                } else if s < 0.0 {
                    -1.0
                } else {
                    0.0
                }
            }
        });
        let accel =
            target.a - self.lambda.component_mul(&error_rate) - self.k.component_mul(&switch);
        Demand {
            wrench: model.f + model.d_gravity + model.m_mul(&accel),
            signal: surface,
            rate: NoMemory,
        }
    }

    /// The sliding surface s = (x_dot - x_dot_d) + Lambda (x - x_d) (Eq. 27).
    #[inline]
    fn signal(&self, error: &Vector12, error_rate: &Vector12, _memory: &NoMemory) -> Vector12 {
        error_rate + self.lambda.component_mul(error)
    }
}
