//! Response amplitude operators (RAOs) of a supply vessel in heave, roll and pitch.
//!
//! A RAO is the complex ratio of a motion to the wave amplitude at the ship's reference point,
//! for a regular wave eta(t) = a cos(omega t + eps) (a in m): the motion is
//! Re[H(omega) a e^{i (omega t + eps)}]. The model here is deliberately simple and smooth: a
//! quasi-static response (the ship rides on the surface) times a depth factor times a
//! second-order dynamic amplification per degree of freedom. With k = omega^2 / g (deep water),
//! beta the wave heading from the bow and
//!
//! ```text
//! D(omega; T, zeta) = 1 / (1 - r^2 + 2 i zeta r),   r = omega T / (2 pi)   (D = 1 when T = 0)
//! ```
//!
//! | motion | RAO | long waves |
//! | --- | --- | --- |
//! | heave (up, m/m) | H3 = e^{-k d} D(omega; T3, zeta3) | 1: the ship follows the surface |
//! | roll (rad/m) | H4 = -i kappa k sin(beta) e^{-k d} D(omega; T4, zeta4) | kappa times the wave slope across the ship |
//! | pitch (rad/m) | H5 = i k cos(beta) e^{-k d} D(omega; T5, zeta5) | the wave slope along the ship |
//!
//! The quasi-static parts come from the surface eta(x, y, t) = a cos(omega t + k (x cos beta +
//! y sin beta) + eps) of a wave from heading beta: heave = eta, pitch (bow up) = d eta / dx,
//! roll (starboard down) = -d eta / dy, at the reference point. So head seas (beta = 0) pitch
//! and do not roll, beam seas (beta = pi/2) roll and do not pitch. The factor e^{-k d} (d the
//! draft) is the decay of the wave pressure down to the keel; it also stands for the averaging
//! of short waves over the hull, so every RAO falls off in waves much shorter than the ship.
//!
//! Typical values for an offshore supply vessel of 80-90 m (length about 85 m, beam about
//! 19 m, draft about 6 m) at zero speed, from the usual figures in Journee & Massie,
//! "Offshore Hydromechanics" (2001), Fossen, "Handbook of Marine Craft Hydrodynamics and Motion
//! Control" (2011) and the IMO weather criterion (effective wave slope coefficient):
//! - heave natural period T3 = 7 s; effective damping ratio zeta3 = 0.5, which lumps the strong
//!   radiation damping in heave and the loss of wave excitation near resonance; with the depth
//!   factor |H3| is 0.96 at 12 s, 0.84 at 8.8 s, 0.61 at 7 s and 0.42 at 6 s;
//! - pitch natural period T5 = 6.5 s, zeta5 = 0.5, for the same reasons;
//! - roll natural period T4 = 11 s (10-12 s is typical for these vessels, longer than the wave
//!   peak periods of sea states 3-5), roll damping ratio zeta4 = 0.08 (0.05 without, 0.1-0.15
//!   with bilge keels or a roll tank), effective wave slope coefficient kappa = 0.75: in beam
//!   seas |H4| peaks at about 5 deg per metre of wave amplitude near 10-11 s;
//! - draft d = 6 m.
//!
//! What it leaves out: forward speed, hydrodynamic coupling between the modes, surge, sway and
//! yaw at wave frequency, and second-order (slow-drift) motion. Replace the RAOs with a
//! vessel's own (e.g. from a panel code) for anything beyond a realistic test input.

use super::{check, SeaError};
use nalgebra::Complex;

/// Standard gravity (m/s^2), as in the rest of the crate.
const G: f64 = 9.81;

/// A degree of freedom with an RAO.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Dof {
    /// Heave: vertical motion, positive up in the RAO (the NED `down` is its negative).
    Heave,
    /// Roll about the forward axis, positive starboard down.
    Roll,
    /// Pitch about the starboard axis, positive bow up.
    Pitch,
}

/// The vessel's RAO parameters. See the module documentation for the formulas and sources.
#[derive(Debug, Clone, PartialEq, serde::Deserialize, serde::Serialize)]
#[serde(deny_unknown_fields)]
pub struct ShipResponse {
    /// Heave natural period T3 (s); 0 = no dynamics (D = 1).
    pub heave_period: f64,
    /// Heave damping ratio zeta3 (-), > 0.
    pub heave_damping: f64,
    /// Roll natural period T4 (s); 0 = no dynamics.
    pub roll_period: f64,
    /// Roll damping ratio zeta4 (-), > 0.
    pub roll_damping: f64,
    /// Effective wave slope coefficient kappa of roll (-), >= 0.
    pub roll_slope_factor: f64,
    /// Pitch natural period T5 (s); 0 = no dynamics.
    pub pitch_period: f64,
    /// Pitch damping ratio zeta5 (-), > 0.
    pub pitch_damping: f64,
    /// Draft d (m) of the depth factor e^{-k d}, >= 0.
    pub draft: f64,
}

impl Default for ShipResponse {
    /// [`ShipResponse::supply_vessel`].
    fn default() -> Self {
        Self::supply_vessel()
    }
}

impl ShipResponse {
    /// Typical values for an 80-90 m offshore supply vessel at zero speed (module docs).
    pub fn supply_vessel() -> Self {
        Self {
            heave_period: 7.0,
            heave_damping: 0.5,
            roll_period: 11.0,
            roll_damping: 0.08,
            roll_slope_factor: 0.75,
            pitch_period: 6.5,
            pitch_damping: 0.5,
            draft: 6.0,
        }
    }

    /// A small raft that follows the surface exactly: heave RAO 1, roll and pitch equal to
    /// the wave slope (no dynamics, no depth factor). Its heave is the wave elevation.
    pub fn wave_follower() -> Self {
        Self {
            heave_period: 0.0,
            heave_damping: 1.0,
            roll_period: 0.0,
            roll_damping: 1.0,
            roll_slope_factor: 1.0,
            pitch_period: 0.0,
            pitch_damping: 1.0,
            draft: 0.0,
        }
    }

    /// Checks every field; errors name the ShipMotion FMU parameter (`rao.heave_period`, ...).
    pub fn validate(&self) -> Result<(), SeaError> {
        let period =
            |name, v: f64| check(name, v, v.is_finite() && v >= 0.0, "finite and >= 0 (s)");
        let damping = |name, v: f64| check(name, v, v.is_finite() && v > 0.0, "finite and > 0");
        period("rao.heave_period", self.heave_period)?;
        damping("rao.heave_damping", self.heave_damping)?;
        period("rao.roll_period", self.roll_period)?;
        damping("rao.roll_damping", self.roll_damping)?;
        check(
            "rao.roll_slope_factor",
            self.roll_slope_factor,
            self.roll_slope_factor.is_finite() && self.roll_slope_factor >= 0.0,
            "finite and >= 0",
        )?;
        period("rao.pitch_period", self.pitch_period)?;
        damping("rao.pitch_damping", self.pitch_damping)?;
        check(
            "rao.draft",
            self.draft,
            self.draft.is_finite() && self.draft >= 0.0,
            "finite and >= 0 (m)",
        )
    }

    /// The complex RAO of `dof` at wave frequency `omega` (rad/s) for waves from `heading`
    /// (rad from the bow): m/m for heave (up), rad/m for roll and pitch.
    pub fn rao(&self, dof: Dof, omega: f64, heading: f64) -> Complex<f64> {
        let k = omega * omega / G;
        let depth = (-k * self.draft).exp();
        let i = Complex::new(0.0, 1.0);
        match dof {
            Dof::Heave => amplification(omega, self.heave_period, self.heave_damping) * depth,
            Dof::Roll => {
                -i * (self.roll_slope_factor * k * heading.sin() * depth)
                    * amplification(omega, self.roll_period, self.roll_damping)
            }
            Dof::Pitch => {
                i * (k * heading.cos() * depth)
                    * amplification(omega, self.pitch_period, self.pitch_damping)
            }
        }
    }
}

/// D(omega; T, zeta) = 1 / (1 - r^2 + 2 i zeta r), r = omega T / (2 pi); 1 when T = 0.
fn amplification(omega: f64, period: f64, damping: f64) -> Complex<f64> {
    if period == 0.0 {
        return Complex::new(1.0, 0.0);
    }
    let r = omega * period / (2.0 * std::f64::consts::PI);
    Complex::new(1.0, 0.0) / Complex::new(1.0 - r * r, 2.0 * damping * r)
}
