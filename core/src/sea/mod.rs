//! Ship motion from a sea state: wave spectra and response amplitude operators (RAOs).
//!
//! The paper drives the rotator with one deterministic sinusoid (1 m heave at 0.25 Hz). Real
//! ship motion at sea is irregular. This module builds it the usual way of linear seakeeping:
//!
//! 1. A [`SeaState`] names the waves: significant wave height Hs, peak period Tp, the
//!    direction the waves come from relative to the bow, and a spectrum shape
//!    ([`Spectrum::Jonswap`] with peak factor gamma, or [`Spectrum::PiersonMoskowitz`]).
//!    [`WaveSpectrum`] evaluates its density S(omega) (m^2 s/rad), normalized so that
//!    4 sqrt(m0) = Hs.
//! 2. The spectrum is cut into `components` equal frequency bins; each bin becomes one regular
//!    wave with amplitude a_i = sqrt(2 * (energy of the bin)), a frequency drawn inside the bin
//!    and a random phase, both from a seeded ChaCha8 generator (see [`ShipMotion::new`] for
//!    why equal bins with jitter).
//! 3. A [`ShipResponse`] maps each regular wave to heave, roll and pitch of the vessel through
//!    complex RAOs (amplitude and phase per metre of wave amplitude): a second-order filter per
//!    degree of freedom over the quasi-static response (heave follows the surface, roll and
//!    pitch follow the wave slope). See [`ShipResponse`] for the formulas and values.
//! 4. [`ShipMotion`] sums the components: pose, Euler rates and accelerations are exact
//!    derivatives of the same sum, at any time, as a [`RotatorTrajectory`] for the robot.
//!    The sum is band-limited, so it is evaluated from Chebyshev interpolants on fixed windows
//!    of a few seconds, each built once from the exact sum at its Chebyshev points: equal to
//!    the exact sum to rounding, at a small fraction of its cost, the value at t a function of
//!    t alone ([`ShipMotion::reference_at`]).
//!    It can also follow prescribed sinusoids, e.g. the paper's heave
//!    ([`ShipMotion::paper_heave`]).
//!
//! Frames and signs (Fossen / SNAME, NED): ship axes x forward, y starboard, z down; roll is
//! positive starboard down, pitch positive bow up. Heave is reported as `down` (positive
//! downwards), i.e. minus the upward heave of the RAO. The vessel keeps station (zero forward
//! speed, as in ship-to-ship cargo transfer), so encounter and wave frequency are equal, and
//! its mean heading is north (yaw 0); the wave heading is relative to the bow anyway.
//!
//! [`SeaConfig`] is the sea state in plain numbers, as the ShipMotion FMU's `sea.*` parameters,
//! and with [`ShipResponse::rows`] the rows of those parameters (module `config`).
//!
//! [`RotatorTrajectory`]: crate::rotator::RotatorTrajectory

mod config;
mod motion;
mod rao;
mod spectrum;
mod synthesis;

pub use config::{SeaConfig, SpectrumShape};
pub use motion::{DesignSea, Placement, ShipMotion, WaveComponent};
pub use rao::{Dof, ShipResponse};
pub use spectrum::{dnv_jonswap_normalization, SeaState, Spectrum, WaveSpectrum};
pub(crate) use synthesis::{Term, WaveSynthesis};

use thiserror::Error;

/// Invalid sea-state, response or motion parameters. Every message names the parameter (with
/// the name the ShipMotion FMU uses for it) and its value.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SeaError {
    /// A real parameter is out of its range.
    #[error("invalid {name} = {value}: must be {rule}")]
    Invalid {
        /// Parameter name, e.g. `sea.hs`.
        name: &'static str,
        /// The offending value.
        value: f64,
        /// The rule it breaks, e.g. "finite and >= 0 (m)".
        rule: &'static str,
    },
    /// The number of wave components is out of range.
    #[error("invalid sea.components = {value}: must be between 1 and {max}")]
    Components {
        /// The offending value.
        value: usize,
        /// The largest accepted value.
        max: usize,
    },
    /// The frequency band of the components is empty or not finite.
    #[error("invalid sea frequency range [{lo}, {hi}] rad/s: must be finite with 0 < lo < hi")]
    FrequencyRange {
        /// Lower end (rad/s).
        lo: f64,
        /// Upper end (rad/s).
        hi: f64,
    },
}

/// `Ok` when `ok`, else [`SeaError::Invalid`] naming `name` and `value`.
pub(crate) fn check(
    name: &'static str,
    value: f64,
    ok: bool,
    rule: &'static str,
) -> Result<(), SeaError> {
    if ok {
        Ok(())
    } else {
        Err(SeaError::Invalid { name, value, rule })
    }
}

/// Composite Simpson rule of `f` over [a, b] with `n` intervals (`n` is rounded up to even).
pub(crate) fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let n = (n.max(2) + 1) & !1;
    let h = (b - a) / n as f64;
    let mut sum = f(a) + f(b);
    for i in 1..n {
        let w = if i % 2 == 1 { 4.0 } else { 2.0 };
        sum += w * f(a + h * i as f64);
    }
    sum * h / 3.0
}
