//! Why a scenario could not be loaded or run.

use crate::params::{ParamError, UnknownParameter};
use crate::sim::StepError;
use std::path::PathBuf;
use thiserror::Error;

/// Why a scenario could not be loaded or run.
#[derive(Debug, Error)]
pub enum ScenarioError {
    /// The file could not be read.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The OS error.
        source: std::io::Error,
    },
    /// The TOML is malformed or has unknown keys.
    #[error("{path}: {source}")]
    Toml {
        /// The file.
        path: PathBuf,
        /// The parser's message.
        source: toml::de::Error,
    },
    /// A value in the scenario is out of range.
    #[error("{path}: {message}")]
    Invalid {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// A parameter override names no parameter.
    #[error("{path}: [params] {source}")]
    UnknownParameter {
        /// The file.
        path: PathBuf,
        /// The name.
        source: UnknownParameter,
    },
    /// The parameters do not validate.
    #[error("{path}: {source}")]
    Params {
        /// The file.
        path: PathBuf,
        /// The validation error.
        source: ParamError,
    },
    /// The motion table could not be read.
    #[error("{path}: {message}")]
    Csv {
        /// The table.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// The simulation failed.
    #[error("{0}")]
    Step(#[from] StepError),
}
