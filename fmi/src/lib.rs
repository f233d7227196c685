//! # The FMI glue of the two-stage cable robot
//!
//! [`fmi`] wraps the simulation core (the crate `cablerobot_core`) as FMI 2.0 Co-Simulation
//! FMUs: the robot, ShipMotion and Vessel, each a safe [`fmi::model::Model`] behind the
//! FMI-generic [`fmi::instance::Instance`]. Everything here is safe Rust
//! (`forbid(unsafe_code)`): the C ABI that hands instances to a host as raw pointers, the one
//! place with `unsafe`, is the crate `cablerobot` (the package at the repository's root), which
//! re-exports this crate's [`fmi`] as `cablerobot::fmi`.
//!
//! The glue names the core by its crate name (`cablerobot_core::params`,
//! `cablerobot_core::sim`, ...): nothing of the core is re-exported here.

#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod fmi;
