//! The sea state and the vessel's RAOs as configuration rows: the ShipMotion FMU's `sea.*` and
//! `rao.*` parameters, named, ranged and described here once ([`SeaConfig::rows`],
//! [`ShipResponse::rows`]).

use super::{SeaState, ShipResponse, Spectrum};
use crate::table::{part_choice, part_row, Choice, Part, Row, NO_RANGE};

/// The shape of the wave spectrum (`sea.spectrum`), its peak factor apart ([`SeaConfig::gamma`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SpectrumShape {
    /// 0: JONSWAP, with the peak enhancement factor `sea.gamma`.
    Jonswap,
    /// 1: Pierson-Moskowitz.
    PiersonMoskowitz,
}

impl Choice for SpectrumShape {
    const ALL: &'static [Self] = &[Self::Jonswap, Self::PiersonMoskowitz];

    fn name(self) -> &'static str {
        match self {
            Self::Jonswap => "JONSWAP",
            Self::PiersonMoskowitz => "Pierson-Moskowitz",
        }
    }
}

/// The sea state in plain numbers, as the ShipMotion FMU's `sea.*` parameters give it: the
/// spectrum's shape ([`SpectrumShape`]) with a peak factor of its own, a seed and a number
/// of components that fit an FMI Integer, and a frequency band whose ends default (0) to those
/// of [`SeaState::frequency_range`]. [`SeaConfig::sea_state`] makes the [`SeaState`].
#[derive(Debug, Clone, PartialEq)]
pub struct SeaConfig {
    /// Significant wave height Hs (m).
    pub hs: f64,
    /// Peak period Tp (s).
    pub tp: f64,
    /// Direction the waves come from, relative to the bow (rad).
    pub heading: f64,
    /// The spectrum's shape.
    pub spectrum: SpectrumShape,
    /// JONSWAP peak enhancement factor.
    pub gamma: f64,
    /// Seed of the wave frequencies and phases.
    pub seed: i32,
    /// Number of regular wave components.
    pub components: i32,
    /// Lower end of the band (rad/s); 0 = the default's.
    pub omega_min: f64,
    /// Upper end of the band (rad/s); 0 = the default's.
    pub omega_max: f64,
}

impl Default for SeaConfig {
    /// Sea state 4 ([`SeaState::sea_state_4`]).
    fn default() -> Self {
        let sea = SeaState::sea_state_4();
        Self {
            hs: sea.hs,
            tp: sea.tp,
            heading: sea.heading,
            spectrum: SpectrumShape::Jonswap,
            gamma: sea.spectrum.gamma(),
            seed: 0,
            components: sea.components as i32,
            omega_min: 0.0,
            omega_max: 0.0,
        }
    }
}

impl SeaConfig {
    /// The sea state. `omega_min` / `omega_max` equal to 0 take the default band [0.5, 5]
    /// omega_p.
    pub fn sea_state(&self) -> SeaState {
        let spectrum = match self.spectrum {
            SpectrumShape::PiersonMoskowitz => Spectrum::PiersonMoskowitz,
            SpectrumShape::Jonswap => Spectrum::Jonswap { gamma: self.gamma },
        };
        let mut sea = SeaState::new(self.hs, self.tp, self.heading).with_spectrum(spectrum);
        sea.seed = u64::from(self.seed.max(0) as u32);
        sea.components = usize::try_from(self.components).unwrap_or(0);
        if self.omega_min != 0.0 || self.omega_max != 0.0 {
            let (lo, hi) = sea.frequency_range();
            sea.omega_range = Some((
                if self.omega_min != 0.0 {
                    self.omega_min
                } else {
                    lo
                },
                if self.omega_max != 0.0 {
                    self.omega_max
                } else {
                    hi
                },
            ));
        }
        sea
    }

    /// The rows `sea.*` of any configuration that holds a sea state.
    pub fn rows<P: Part<SeaConfig>>() -> Vec<Row<P>> {
        vec![
            part_row!(SeaConfig, Real, "sea.hs", "m", (Some(0.0), None), "Significant wave height Hs = 4 sqrt(m0) (default: sea state 4)", |c| c.hs),
            part_row!(SeaConfig, Real, "sea.tp", "s", (Some(0.0), None), "Peak period Tp of the wave spectrum (> 0)", |c| c.tp),
            part_row!(SeaConfig, Real, "sea.heading", "rad", NO_RANGE, "Direction the waves come from, relative to the bow, positive to starboard: 0 = head seas, pi/2 = beam seas from starboard, pi = following seas", |c| c.heading),
            part_choice!(SeaConfig, SpectrumShape, "sea.spectrum", "Wave spectrum: 0 = JONSWAP with peak factor sea.gamma, 1 = Pierson-Moskowitz", |c| c.spectrum),
            part_row!(SeaConfig, Real, "sea.gamma", "", (Some(1.0), Some(SeaState::MAX_GAMMA)), "JONSWAP peak enhancement factor gamma (1 = Pierson-Moskowitz shape)", |c| c.gamma),
            part_row!(SeaConfig, Integer, "sea.seed", "", (Some(0.0), Some(i32::MAX as f64)), "Seed of the ChaCha8 generator of the wave frequencies and phases: the same seed gives the same motion", |c| c.seed),
            part_row!(SeaConfig, Integer, "sea.components", "", (Some(1.0), Some(SeaState::MAX_COMPONENTS as f64)), "Number of regular wave components (equal frequency bins, a random frequency inside each)", |c| c.components),
            part_row!(SeaConfig, Real, "sea.omega_min", "rad/s", (Some(0.0), None), "Lower end of the components' frequency band; 0 = 0.5 omega_p", |c| c.omega_min),
            part_row!(SeaConfig, Real, "sea.omega_max", "rad/s", (Some(0.0), None), "Upper end of the components' frequency band; 0 = 5 omega_p", |c| c.omega_max),
        ]
    }
}

impl ShipResponse {
    /// The rows `rao.*` of any configuration that holds a vessel's RAOs.
    pub fn rows<P: Part<ShipResponse>>() -> Vec<Row<P>> {
        vec![
            part_row!(
                ShipResponse,
                Real,
                "rao.heave_period",
                "s",
                (Some(0.0), None),
                "Heave natural period T3 of the RAO's second-order filter (0 = none)",
                |c| c.heave_period
            ),
            part_row!(
                ShipResponse,
                Real,
                "rao.heave_damping",
                "",
                (Some(0.0), None),
                "Heave damping ratio zeta3 (> 0)",
                |c| c.heave_damping
            ),
            part_row!(
                ShipResponse,
                Real,
                "rao.roll_period",
                "s",
                (Some(0.0), None),
                "Roll natural period T4 (0 = none)",
                |c| c.roll_period
            ),
            part_row!(
                ShipResponse,
                Real,
                "rao.roll_damping",
                "",
                (Some(0.0), None),
                "Roll damping ratio zeta4 (> 0)",
                |c| c.roll_damping
            ),
            part_row!(
                ShipResponse,
                Real,
                "rao.roll_slope_factor",
                "",
                (Some(0.0), None),
                "Effective wave slope coefficient kappa of roll",
                |c| c.roll_slope_factor
            ),
            part_row!(
                ShipResponse,
                Real,
                "rao.pitch_period",
                "s",
                (Some(0.0), None),
                "Pitch natural period T5 (0 = none)",
                |c| c.pitch_period
            ),
            part_row!(
                ShipResponse,
                Real,
                "rao.pitch_damping",
                "",
                (Some(0.0), None),
                "Pitch damping ratio zeta5 (> 0)",
                |c| c.pitch_damping
            ),
            part_row!(
                ShipResponse,
                Real,
                "rao.draft",
                "m",
                (Some(0.0), None),
                "Draft d of the depth factor exp(-k d) of every RAO",
                |c| c.draft
            ),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::table::Value;

    #[test]
    fn the_default_is_sea_state_4_and_the_rows_reach_their_fields() {
        let c = SeaConfig::default();
        assert_eq!(c.sea_state(), SeaState::sea_state_4());
        let mut c = c;
        let rows = SeaConfig::rows::<SeaConfig>();
        let hs = rows.iter().find(|r| r.name == "sea.hs").unwrap();
        hs.set(&mut c, Value::Real(3.25)).unwrap();
        assert_eq!(c.sea_state().hs, 3.25);
        let spectrum = rows.iter().find(|r| r.name == "sea.spectrum").unwrap();
        assert_eq!((spectrum.min, spectrum.max), (Some(0.0), Some(1.0)));
        spectrum.set(&mut c, Value::Integer(1)).unwrap();
        assert_eq!(spectrum.get(&c), Value::Integer(1));
        // a code of no option is handed back, and the choice kept
        assert_eq!(
            spectrum.set(&mut c, Value::Integer(2)),
            Err(Value::Integer(2))
        );
        assert_eq!(c.spectrum, SpectrumShape::PiersonMoskowitz);
        c.omega_min = 0.4;
        let sea = c.sea_state();
        assert_eq!(sea.spectrum, Spectrum::PiersonMoskowitz);
        assert_eq!(sea.omega_range.map(|r| r.0), Some(0.4));
        let mut r = ShipResponse::supply_vessel();
        let rows = ShipResponse::rows::<ShipResponse>();
        rows[7].set(&mut r, Value::Real(4.0)).unwrap();
        assert_eq!(r.draft, 4.0);
    }
}
