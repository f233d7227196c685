//! The FMI 2.0 Co-Simulation interface: only the glue between the C ABI and the core, in safe
//! Rust (the crate `cablerobot_fmi`, re-exported by `cablerobot` as `cablerobot::fmi`).
//!
//! - [`model`]: the safe [`model::Model`] trait every FMU model implements.
//! - [`registry`]: the models served by this one shared library (picked by GUID at
//!   `fmi2Instantiate`), above the models [`robot`] and [`ship`].
//! - [`variables`]: the variable table type that drives value references, get/set checks, the
//!   generated XML, the GUID and the documentation.
//! - `rows`: what the models' tables share: a slot per value reference and the models' own
//!   parameters as rows of accessors.
//! - [`instance`]: one FMU instance, the FMI-generic part of every call (phases, checks,
//!   logger, FMU state), which the C ABI calls after turning pointers into slices and strings.
//! - [`unload`]: the tables, built on first use and dropped again when the library is
//!   unloaded.
//!
//! The C ABI itself, every `extern "C"` function and all `unsafe` code, is the crate
//! `cablerobot` (src/ffi/), the shared library's own: this crate cannot hold it, as it
//! forbids `unsafe`.

pub mod docs;
pub mod instance;
pub mod model;
pub mod osp;
pub mod registry;
pub mod robot;
pub(crate) mod rows;
pub mod ship;
pub mod state;
pub mod unload;
pub(crate) use unload::UnloadCell;
pub mod variables;
pub mod vessel;
pub mod xml;
