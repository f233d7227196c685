//! # The simulation core of the two-stage cable robot
//!
//! The physics and the controller in plain safe Rust: [`kinematics`](plant::kinematics),
//! [`plant`] (inertial Newton-Euler with quaternions), [`model`](control::model) (the paper's
//! rotator-frame model), [`control`] and [`sim`] (the closed loop and its integrators); [`log`]
//! writes the MCAP step log that opens in Foxglove; [`sea`] makes ship motion from a wave
//! spectrum, [`vessel`] a vessel that feels the load, [`transfer`] the set point on a second
//! ship's deck; [`runner`] is the native runner behind `cablesim`.
//!
//! This crate knows nothing of FMI: the FMI glue (crate `cablerobot_fmi`, `fmi/`) wraps it as
//! FMUs, the C ABI (crate `cablerobot`, the package at the repository's root) re-exports these
//! modules at its own top level, so `cablerobot::sim` is [`sim`], and the tools (`tools/`) name
//! them by this crate's name. No `unsafe` code here, and none can be added
//! (`forbid(unsafe_code)`).
//!
//! Frames: N is the inertial NED frame (z down, gravity +z); A is the rotator, fixed to the
//! ship; B the upper spreader; C the end-effector. States of B and C are relative to A, in A.

#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod control;
pub mod deck;
pub mod euler;
pub mod log;
pub mod names;
pub mod params;
pub mod plant;
pub mod rotator;
pub mod runner;
pub mod sea;
pub mod sim;
pub mod table;
pub mod transfer;
pub mod vessel;

pub use params::Params;
pub use sim::{Outputs, Simulation, StepError, StepReport, Targets};
