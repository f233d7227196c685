//! # Two-stage cable robot
//!
//! A simulation unit of the two-stage parallel cable robot that NIST designed for moving
//! containers between ships at sea ("Dynamic Modeling and Robust Controller Design of a
//! Two-Stage Parallel Cable Robot"), with the paper's sliding-mode controller, the errata fixed.
//!
//! This crate is the C ABI: its one module with `unsafe`, the `extern "C"` functions of FMI 2.0
//! Co-Simulation and the library's destructor, makes the shared library that serves the FMUs
//! (the robot, ShipMotion and Vessel). Everything else is safe Rust in crates of their own, all
//! `forbid(unsafe_code)`: the FMI glue (the crate `cablerobot_fmi`, `fmi/`), the models as FMUs
//! behind a safe interface; the simulation core (the crate `cablerobot_core`, `core/`); and the
//! tools `cablesim` and `fmu-package` (the package `cablerobot-tools`, `tools/`), which link
//! the core and the glue, not this crate.
//!
//! This crate re-exports the core and the glue, so that the tests, the benchmarks and the docs
//! name their modules by one path each: [`fmi`] is the glue's, and the core's modules are here
//! module by module: the physics and the controller, [`kinematics`](plant::kinematics),
//! [`plant`] (inertial Newton-Euler with quaternions), [`model`](control::model) (the paper's
//! rotator-frame model), [`control`] and [`sim`] (the closed loop and its integrators); [`log`]
//! writes the MCAP step log that opens in Foxglove; [`sea`] makes ship motion from a wave
//! spectrum.
//!
//! Frames: N is the inertial NED frame (z down, gravity +z); A is the rotator, fixed to the
//! ship; B the upper spreader; C the end-effector. States of B and C are relative to A, in A.

#![deny(unsafe_code)]
#![deny(unsafe_op_in_unsafe_fn)]
#![warn(missing_docs)]

pub use cablerobot_fmi::fmi;

#[allow(unsafe_code)] // the C ABI: the one module with `unsafe`
mod ffi;

pub use cablerobot_core::{
    control, deck, euler, log, names, params, plant, rotator, runner, sea, sim, table, transfer,
    vessel,
};
pub use cablerobot_core::{row, row_at};
pub use cablerobot_core::{Outputs, Params, Simulation, StepError, StepReport, Targets};
