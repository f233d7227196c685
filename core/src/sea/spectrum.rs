//! Sea states and wave spectra (JONSWAP, Pierson-Moskowitz).
//!
//! Formulas as in DNV-RP-C205 ("Environmental conditions and environmental loads", Sec. 3.5.5)
//! with omega_p = 2 pi / Tp:
//!
//! - Pierson-Moskowitz (two-parameter form):
//!   S_PM(omega) = 5/16 Hs^2 omega_p^4 omega^-5 exp(-5/4 (omega_p / omega)^4).
//!   Its zeroth moment is exactly Hs^2 / 16.
//! - JONSWAP: S_J(omega) = C(gamma) S_PM(omega) gamma^r,
//!   r = exp(-(omega - omega_p)^2 / (2 sigma^2 omega_p^2)), sigma = 0.07 for omega <= omega_p
//!   and 0.09 above. DNV approximates the normalization by C = 1 - 0.287 ln(gamma)
//!   ([`dnv_jonswap_normalization`]); here C is computed by quadrature so that 4 sqrt(m0) equals
//!   Hs exactly (the two agree within about 1 % for 1 <= gamma <= 7).

use super::{check, simpson, SeaError};

/// The shape of the wave spectrum.
#[derive(Debug, Clone, Copy, PartialEq, serde::Deserialize, serde::Serialize)]
pub enum Spectrum {
    /// JONSWAP (fetch-limited North Sea waves) with peak enhancement factor gamma (1..=10;
    /// 3.3 is the classic mean value, gamma = 1 is Pierson-Moskowitz).
    Jonswap {
        /// Peak enhancement factor gamma (-).
        gamma: f64,
    },
    /// Pierson-Moskowitz (fully developed sea).
    PiersonMoskowitz,
}

impl Default for Spectrum {
    /// JONSWAP with gamma = 3.3.
    fn default() -> Self {
        Spectrum::Jonswap {
            gamma: SeaState::DEFAULT_GAMMA,
        }
    }
}

impl Spectrum {
    /// The peak factor: gamma for JONSWAP, 1 for Pierson-Moskowitz.
    pub fn gamma(&self) -> f64 {
        match *self {
            Spectrum::Jonswap { gamma } => gamma,
            Spectrum::PiersonMoskowitz => 1.0,
        }
    }
}

/// A long-crested irregular sea: one wave direction, one spectrum.
#[derive(Debug, Clone, PartialEq, serde::Deserialize, serde::Serialize)]
pub struct SeaState {
    /// Significant wave height Hs = 4 sqrt(m0) (m), finite and >= 0.
    pub hs: f64,
    /// Peak period Tp (s), finite and > 0.
    pub tp: f64,
    /// Direction the waves come from, relative to the bow, positive towards starboard (rad):
    /// 0 = head seas, pi/2 = beam seas from starboard, pi = following seas.
    pub heading: f64,
    /// Spectrum shape.
    #[serde(default)]
    pub spectrum: Spectrum,
    /// Seed of the ChaCha8 generator that draws the frequencies and phases.
    #[serde(default)]
    pub seed: u64,
    /// Number of regular wave components (1..=100000; default 200).
    #[serde(default = "default_components")]
    pub components: usize,
    /// Frequency band (rad/s) that the components cover; `None` (the default) means
    /// [0.5, 5] * omega_p, which holds 99.8 % of the Pierson-Moskowitz energy.
    #[serde(default)]
    pub omega_range: Option<(f64, f64)>,
}

fn default_components() -> usize {
    SeaState::DEFAULT_COMPONENTS
}

impl SeaState {
    /// Default number of wave components.
    pub const DEFAULT_COMPONENTS: usize = 200;
    /// Largest accepted number of wave components.
    pub const MAX_COMPONENTS: usize = 100_000;
    /// Default JONSWAP peak factor.
    pub const DEFAULT_GAMMA: f64 = 3.3;
    /// Largest accepted JONSWAP peak factor: beyond it the spectrum is a spike that a few
    /// hundred components cannot resolve.
    pub const MAX_GAMMA: f64 = 10.0;
    /// Default band of the components, as multiples of omega_p.
    pub const DEFAULT_RANGE: (f64, f64) = (0.5, 5.0);

    /// A JONSWAP (gamma 3.3) sea with the default seed 0, 200 components and the default band.
    pub fn new(hs: f64, tp: f64, heading: f64) -> Self {
        Self {
            hs,
            tp,
            heading,
            spectrum: Spectrum::default(),
            seed: 0,
            components: Self::DEFAULT_COMPONENTS,
            omega_range: None,
        }
    }

    /// Sea state 4 (WMO code 4, "moderate", Hs 1.25-2.5 m): Hs 1.9 m, Tp 8.8 s, JONSWAP 3.3,
    /// waves from 40 degrees off the starboard bow so that the ship both rolls and pitches by a
    /// few degrees.
    pub fn sea_state_4() -> Self {
        Self::new(1.9, 8.8, 40f64.to_radians())
    }

    /// Sea state 5 (WMO code 5, "rough", Hs 2.5-4 m): Hs 3.25 m, Tp 9.7 s, JONSWAP 3.3,
    /// waves from 40 degrees off the starboard bow.
    pub fn sea_state_5() -> Self {
        Self::new(3.25, 9.7, 40f64.to_radians())
    }

    /// The same sea with another seed.
    pub fn with_seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }

    /// The same sea with another spectrum shape.
    pub fn with_spectrum(mut self, spectrum: Spectrum) -> Self {
        self.spectrum = spectrum;
        self
    }

    /// The same sea with another number of components.
    pub fn with_components(mut self, components: usize) -> Self {
        self.components = components;
        self
    }

    /// Peak angular frequency omega_p = 2 pi / Tp (rad/s).
    pub fn peak_frequency(&self) -> f64 {
        2.0 * std::f64::consts::PI / self.tp
    }

    /// The band (rad/s) the components cover: `omega_range` or the default
    /// [0.5, 5] * omega_p.
    pub fn frequency_range(&self) -> (f64, f64) {
        self.omega_range.unwrap_or_else(|| {
            let wp = self.peak_frequency();
            (Self::DEFAULT_RANGE.0 * wp, Self::DEFAULT_RANGE.1 * wp)
        })
    }

    /// Checks every field; errors name the field as the ShipMotion FMU does (`sea.hs`, ...).
    pub fn validate(&self) -> Result<(), SeaError> {
        check(
            "sea.hs",
            self.hs,
            self.hs.is_finite() && self.hs >= 0.0,
            "finite and >= 0 (m)",
        )?;
        check(
            "sea.tp",
            self.tp,
            self.tp.is_finite() && self.tp > 0.0,
            "finite and > 0 (s)",
        )?;
        check(
            "sea.heading",
            self.heading,
            self.heading.is_finite(),
            "finite (rad)",
        )?;
        if let Spectrum::Jonswap { gamma } = self.spectrum {
            check(
                "sea.gamma",
                gamma,
                gamma.is_finite() && (1.0..=Self::MAX_GAMMA).contains(&gamma),
                "between 1 and 10",
            )?;
        }
        if self.components == 0 || self.components > Self::MAX_COMPONENTS {
            return Err(SeaError::Components {
                value: self.components,
                max: Self::MAX_COMPONENTS,
            });
        }
        let (lo, hi) = self.frequency_range();
        if !(lo.is_finite() && hi.is_finite() && lo > 0.0 && lo < hi) {
            return Err(SeaError::FrequencyRange { lo, hi });
        }
        Ok(())
    }
}

/// DNV-RP-C205's approximate JONSWAP normalization C(gamma) = 1 - 0.287 ln(gamma).
pub fn dnv_jonswap_normalization(gamma: f64) -> f64 {
    1.0 - 0.287 * gamma.ln()
}

/// A wave spectrum ready to evaluate: S(omega) in m^2 s/rad.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaveSpectrum {
    hs: f64,
    omega_p: f64,
    gamma: f64,
    normalization: f64,
}

impl WaveSpectrum {
    /// The spectrum of a validated sea state.
    pub fn new(sea: &SeaState) -> Result<Self, SeaError> {
        sea.validate()?;
        let gamma = sea.spectrum.gamma();
        let omega_p = sea.peak_frequency();
        Ok(Self {
            hs: sea.hs,
            omega_p,
            gamma,
            normalization: jonswap_normalization(gamma),
        })
    }

    /// Spectral density S(omega) (m^2 s/rad) at angular frequency `omega` (rad/s); 0 for
    /// omega <= 0.
    pub fn density(&self, omega: f64) -> f64 {
        if omega <= 0.0 || !omega.is_finite() {
            return 0.0;
        }
        let x = self.omega_p / omega;
        let pm = 5.0 / 16.0 * self.hs * self.hs * x.powi(4) / omega * (-1.25 * x.powi(4)).exp();
        self.normalization * pm * peak_enhancement(self.gamma, omega / self.omega_p)
    }

    /// The normalization C(gamma) (1 for Pierson-Moskowitz).
    pub fn normalization(&self) -> f64 {
        self.normalization
    }

    /// Peak angular frequency (rad/s).
    pub fn peak_frequency(&self) -> f64 {
        self.omega_p
    }

    /// Zeroth spectral moment m0 = integral of S over (0, inf) (m^2), by quadrature in
    /// log(omega) over [0.2, 200] * omega_p (outside, the density is below 1e-10 of the total).
    pub fn m0(&self) -> f64 {
        let wp = self.omega_p;
        simpson(
            |u| {
                let w = wp * u.exp();
                self.density(w) * w
            },
            0.2f64.ln(),
            200f64.ln(),
            40_000,
        )
    }

    /// Integral of S(omega) * weight(omega) over [lo, hi] (rad/s), composite Simpson with
    /// `n` intervals.
    pub fn integrate(&self, lo: f64, hi: f64, n: usize, weight: impl Fn(f64) -> f64) -> f64 {
        simpson(|w| self.density(w) * weight(w), lo, hi, n)
    }
}

/// gamma^r of JONSWAP at omega / omega_p = `ratio`.
fn peak_enhancement(gamma: f64, ratio: f64) -> f64 {
    if gamma == 1.0 {
        return 1.0;
    }
    let sigma = if ratio <= 1.0 { 0.07 } else { 0.09 };
    let r = (-(ratio - 1.0).powi(2) / (2.0 * sigma * sigma)).exp();
    gamma.powf(r)
}

/// C(gamma) such that C * integral(S_PM gamma^r) = Hs^2 / 16. In x = omega_p / omega the
/// Pierson-Moskowitz integral is 5/16 Hs^2 * integral of x^3 exp(-5/4 x^4) dx = Hs^2 / 16,
/// so C = 0.2 / integral of x^3 exp(-5/4 x^4) gamma^r(1/x) dx over (0, 3].
fn jonswap_normalization(gamma: f64) -> f64 {
    if gamma == 1.0 {
        return 1.0;
    }
    let integral = simpson(
        |x: f64| {
            if x <= 0.0 {
                0.0
            } else {
                x.powi(3) * (-1.25 * x.powi(4)).exp() * peak_enhancement(gamma, 1.0 / x)
            }
        },
        0.0,
        3.0,
        12_000,
    );
    0.2 / integral
}
