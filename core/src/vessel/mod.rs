//! A vessel that feels the load: linear seakeeping of a rigid ship in six degrees of freedom.
//!
//! [`crate::sea::ShipMotion`] prescribes the ship's motion from its RAOs; nothing the robot
//! does can change it. [`Vessel`] is the same ship as a dynamic system, driven by the same
//! waves and by the load the robot puts on its crane point (the robot's `rotator.force.*` and
//! `rotator.moment.*` outputs), and giving the crane point's motion back (the robot's
//! `rotator.*` inputs), for two-way coupling.
//!
//! # The model
//!
//! The state is the displacement eta = (surge, sway, down, roll, pitch, yaw) of the ship's
//! reference point O (the centre of flotation on the centreline, at the still waterline, where
//! [`crate::sea::ShipResponse`] applies its RAOs) from its calm-water equilibrium, and its
//! rate. Positions are in the inertial NED frame N (the ship's mean heading is north, so ship
//! axes and N coincide at rest); angles are the zyx Euler angles of [`RotatorMotion`]
//! (roll starboard down, pitch bow up, yaw bow to starboard). Linear seakeeping, one equation
//! per degree of freedom j:
//!
//! ```text
//! (M_jj + A_jj) eta_j'' + B_jj eta_j' + C_jj eta_j = F_wave,j(t) + F_load,j(t, eta)
//! ```
//!
//! - M + A: rigid-body mass and inertia plus constant (frequency-independent) added mass;
//! - C: hydrostatic restoring C33 = rho g A_wp, C44 = rho g V GM_T, C55 = rho g V GM_L, and
//!   station-keeping springs C11, C22, C66 (soft mooring or a DP controller's position loop)
//!   so surge, sway and yaw do not drift;
//! - B: linear damping, given as a ratio of critical, B_jj = 2 zeta_j sqrt(C_jj (M_jj + A_jj)).
//!
//! The matrices are diagonal. About the centre of flotation the hydrostatic heave-pitch
//! coupling C35 vanishes (it is the first moment of the waterplane about that point); the
//! RAO model this one must reproduce has no mode coupling either, and no surge, sway or yaw at
//! wave frequency. What this leaves out (the mass coupling of roll with sway through the height
//! of the centre of gravity, the frequency dependence of added mass and damping, forward speed,
//! slow drift) is what [`crate::sea::ShipResponse`] leaves out too.
//!
//! ## Wave excitation consistent with the RAOs
//!
//! Each RAO of [`crate::sea::ShipResponse`] is a quasi-static part Q_j(omega) (the surface
//! elevation or slope with its depth factor) times a second-order filter
//! D(omega; T_j, zeta_j). The excitation of one regular wave of amplitude a is the stiffness
//! times the quasi-static response, the long-wave (Froude-Krylov) force of the RAO model:
//!
//! ```text
//! X_j(omega) = C_jj Q_j(omega) a,        response = X_j / (C_jj - omega^2 (M_jj + A_jj) + i omega B_jj)
//! ```
//!
//! so the response is Q_j D(omega; T_n,j, zeta_j) with the vessel's own natural period
//! T_n,j = 2 pi sqrt((M_jj + A_jj) / C_jj) and damping ratio. The default parameters
//! ([`VesselParams::supply_vessel`]) have the RAO's periods and damping ratios, so the vessel
//! without load moves exactly as [`crate::sea::ShipMotion`]; a vessel with other damping (bilge
//! keels, a roll tank) or other stiffness feels the same wave forces and answers differently.
//!
//! ## Superposition, and no start-up transient
//!
//! The model is linear in eta except for one term (below), so its motion is the sum of the
//! steady-state response to the waves, eta_w(t), which is a closed-form sum over the wave
//! components (as in [`crate::sea::ShipMotion`]), and a deviation x(t) driven by the load,
//! integrated with the classical fixed-step Runge-Kutta scheme (RK4) in substeps of at
//! most [`Vessel::MAX_SUBSTEP`]. The deviation starts at rest, so the wave motion is
//! at its steady state from the first instant: there is no start-up transient, and the
//! integration error only touches the load's response. The state to save is x, x' and the
//! last load ([`Vessel::state`]).
//!
//! ## The load
//!
//! The force F (N, in N) and moment M_c (N m, in N, about the crane point) act at the crane
//! point P, at the lever arm r from O in ship axes. About O they are F and
//! M_c + (R(eta) r) x F, with R the zyx rotation of the ship's attitude. The rotated lever arm
//! is the one term that is not linear in eta, and it is kept on purpose: a load hanging from a
//! crane acts at the suspension point, so as the ship heels the weight W moves outboard with
//! the crane head, which lowers the effective transverse stiffness by W h (h the height of P
//! above O): the usual free-hanging-load correction of ship stability, GM_eff = GM_T - W h /
//! (rho g V). The static heel under a steady load is therefore M / (rho g V GM_T - W h); the
//! simpler M / (rho g V GM_T) holds where W h is small against rho g V GM_T (1.8 % for 24 t at
//! 12 m on the default vessel). Generalized moments are the components of the moment in N,
//! which is exact to first order in the angles.
//!
//! The crane point's motion is the rigid-body motion of P: p = p_O + R r,
//! v = v_O + R (omega x r), a = a_O + R (alpha x r + omega x (omega x r)), exactly as
//! [`crate::sea::ShipMotion::at`] tracks its point, with the attitude, Euler rates and Euler
//! accelerations of the ship.
//!
//! ## Limits
//!
//! A heel or trim beyond [`VesselParams::heel_limit`] ends the step with
//! [`VesselError::Capsize`], a non-finite state with [`VesselError::NonFinite`]; the vessel
//! keeps the state it had before the step. The linear hydrostatics do not hold beyond the
//! deck-edge immersion angle, so the limit marks the end of the model's validity, which for a
//! load means the load would capsize the vessel or come close.
//!
//! [`RotatorMotion`]: crate::rotator::RotatorMotion

mod dynamics;
mod params;

pub use dynamics::{CraneLoad, Vessel, STATE_LEN};
pub use params::{Coefficients, VesselParams};

use crate::sea::SeaError;
use thiserror::Error;

/// Names of the six degrees of freedom, in the order of every `[f64; 6]` of this module.
pub const DOF_NAMES: [&str; 6] = ["surge", "sway", "heave", "roll", "pitch", "yaw"];

/// A refused vessel parameter, input, state or step. Every message carries the value.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum VesselError {
    /// A parameter is out of its range.
    #[error("invalid {name} = {value}: must be {rule}")]
    Invalid {
        /// Parameter name, e.g. `vessel.gm_transverse`.
        name: &'static str,
        /// The offending value.
        value: f64,
        /// The rule it breaks, e.g. "finite and > 0 (m)".
        rule: &'static str,
    },
    /// The sea state or the RAOs the waves are made from are invalid.
    #[error(transparent)]
    Sea(#[from] SeaError),
    /// A load input is not finite.
    #[error("invalid load {name} = {value}: must be finite")]
    Load {
        /// Input name, e.g. `rotator.force.down`.
        name: &'static str,
        /// The offending value.
        value: f64,
    },
    /// The step's start time is not the vessel's time, or its size is out of range.
    #[error(
        "invalid step from t = {t} s with h = {h} s: the vessel is at t = {time} s \
         and h must be finite, > 0 and <= {max} s"
    )]
    Step {
        /// Requested start time (s).
        t: f64,
        /// Requested step size (s).
        h: f64,
        /// The vessel's time (s).
        time: f64,
        /// The largest accepted step (s).
        max: f64,
    },
    /// Heel or trim beyond the limit: the load would capsize the vessel (or the linear model
    /// no longer holds).
    #[error(
        "{dof} = {angle_deg:.2} deg exceeds the vessel's limit of {limit_deg:.2} deg \
         at t = {time:.3} s: the load would capsize the vessel (the linear hydrostatics \
         do not hold beyond the limit)"
    )]
    Capsize {
        /// `roll` or `pitch`.
        dof: &'static str,
        /// The angle reached (deg).
        angle_deg: f64,
        /// [`VesselParams::heel_limit`] (deg).
        limit_deg: f64,
        /// Time at which it was reached (s).
        time: f64,
    },
    /// The state became non-finite.
    #[error("the vessel's state became non-finite at t = {time} s (load too large?)")]
    NonFinite {
        /// Time of the first non-finite state (s).
        time: f64,
    },
    /// The steady load has no upright equilibrium: it capsizes the vessel statically.
    #[error(
        "no upright equilibrium under the load: the load's heeling stiffness {load_stiffness:.4e} \
         N m/rad reaches the vessel's restoring stiffness {restoring:.4e} N m/rad \
         (or the static heel exceeds the limit)"
    )]
    NoEquilibrium {
        /// The load's destabilizing stiffness W h (N m/rad), the larger of roll and pitch.
        load_stiffness: f64,
        /// The hydrostatic stiffness it is compared with (N m/rad).
        restoring: f64,
    },
    /// A saved state has the wrong length or a non-finite value.
    #[error("invalid vessel state: {reason}")]
    State {
        /// What is wrong with it.
        reason: String,
    },
}

/// `Ok` when `ok`, else [`VesselError::Invalid`] naming `name` and `value`.
fn check(name: &'static str, value: f64, ok: bool, rule: &'static str) -> Result<(), VesselError> {
    if ok {
        Ok(())
    } else {
        Err(VesselError::Invalid { name, value, rule })
    }
}
