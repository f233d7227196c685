//! The vessel's parameters: a representative 85 m platform supply vessel, and their checks.
//!
//! # The default vessel
//!
//! Not a specific ship: principal particulars typical of the 80-90 m platform supply vessels
//! (PSV) that serve offshore platforms, with the hydrostatics derived from them by the usual
//! design estimates and the dynamics chosen so the vessel has the natural periods and damping
//! ratios of [`ShipResponse::supply_vessel`] (heave 7 s, roll 11 s, pitch 6.5 s). Waterline
//! length L = 85 m, beam B = 19 m, draught d = 6.5 m, displacement 8,000 t.
//!
//! | parameter | value | unit | source or derivation |
//! | --- | --- | --- | --- |
//! | `water_density` rho | 1025 | kg/m^3 | sea water (ITTC standard value) |
//! | `mass` m | 8.0e6 | kg | displacement 8,000 t; V = m / rho = 7,805 m^3, block coefficient C_B = V / (L B d) = 0.74 |
//! | `waterplane_area` A_wp | 1373 | m^2 | C_wp L B with C_wp = 0.85 (the estimate (1 + 2 C_B) / 3 = 0.83, raised for a PSV's full, wide-transom aft body) |
//! | `gm_transverse` GM_T | 1.95 | m | the GM for which the IMO weather criterion's roll period T = 2 c B / sqrt(GM), c = 0.373 + 0.023 B/d - 0.043 L/100 = 0.404 (IS Code 2008, Part A 2.3.4), is the RAO's 11 s; PSVs load to GM_T 1.5-2.5 m |
//! | `gm_longitudinal` GM_L | 88.5 | m | KB + BM_L - KG: KB = d (5/6 - C_B / (3 C_wp)) = 3.52 m (Morrish), BM_L = C_IL L^3 B / (12 V) = 91.2 m with C_IL = 0.0372 (2 C_wp + 1)^3 = 0.73, KG = KB + BM_T - GM_T = 6.17 m with BM_T = C_IT L B^3 / (12 V) = 4.60 m, C_IT = 0.096 + 0.89 C_wp^2 = 0.74 |
//! | `gyradius` roll, pitch, yaw | 7.03, 21.25, 21.25 | m | dry radii of gyration 0.37 B and 0.25 L, typical of ships (0.30-0.40 B, 0.22-0.28 L) |
//! | `added_mass` surge | 4.0e5 | kg | 5 % of m, the usual few per cent for a ship in surge |
//! | `added_mass` sway | 5.78e6 | kg | strip theory, sectional added mass of a vertical plate of depth d at the free surface, rho pi d^2 / 2, times L (0.72 m) |
//! | `added_mass` heave | 9.136e6 | kg | rho g A_wp (T3 / 2 pi)^2 - m: heave period T3 = 7 s of the RAO (1.14 m, in the 0.8-1.2 m range of ship hulls) |
//! | `added_mass` roll | 7.37e7 | kg m^2 | rho g V GM_T (T4 / 2 pi)^2 - I44: roll period T4 = 11 s (19 % of I44, in the usual 10-30 %) |
//! | `added_mass` pitch | 3.82e9 | kg m^2 | rho g V GM_L (T5 / 2 pi)^2 - I55: pitch period T5 = 6.5 s (1.06 I55) |
//! | `added_mass` yaw | 3.48e9 | kg m^2 | the sway sections along the length: a22 L^2 / 12 |
//! | `damping_ratio` surge, sway, yaw | 0.7 | - | a DP position loop tuned near critical damping |
//! | `damping_ratio` heave, roll, pitch | 0.5, 0.08, 0.5 | - | the RAO's zeta3, zeta4, zeta5 ([`ShipResponse::supply_vessel`]) |
//! | `station_period` surge, sway, yaw | 100, 100, 100 | s | DP or soft-mooring natural period, typically 100-150 s |
//! | `crane_point` | (0, 0, 0) | m | the point [`crate::sea::ShipMotion`] tracks by default (`ship.point.*`) |
//! | `heel_limit` | 15 | deg | beyond the deck-edge immersion angle, atan(2 f / B) = 9-12 deg for a freeboard f of 1.5-2 m, the restoring moment no longer grows linearly |
//!
//! Where the dynamics differ from the RAO model: nowhere in the wave response (same periods,
//! same damping ratios, same quasi-static excitation), but the RAO's heave and pitch damping
//! ratios of 0.5 lump radiation damping with the loss of wave excitation near resonance. In
//! the time domain all of it is damping, so the vessel's free heave and pitch after a load
//! step die out faster than a real hull's would (radiation damping alone gives ratios of about
//! 0.2-0.3 in heave and pitch).
//!
//! [`ShipResponse::supply_vessel`]: crate::sea::ShipResponse::supply_vessel

use super::{check, VesselError};
use crate::params::GRAVITY;
use nalgebra::Vector3;
use std::f64::consts::TAU;

/// The vessel's parameters, SI units. Arrays of six are in the order surge, sway, heave, roll,
/// pitch, yaw ([`super::DOF_NAMES`]); arrays of three are (roll, pitch, yaw) or (surge, sway,
/// yaw) as each field says.
#[derive(Debug, Clone, PartialEq, serde::Deserialize, serde::Serialize)]
pub struct VesselParams {
    /// Water density rho (kg/m^3), > 0.
    pub water_density: f64,
    /// Displacement mass m (kg), > 0: the ship with everything aboard except the crane's load.
    pub mass: f64,
    /// Waterplane area A_wp (m^2), > 0.
    pub waterplane_area: f64,
    /// Transverse metacentric height GM_T (m), > 0.
    pub gm_transverse: f64,
    /// Longitudinal metacentric height GM_L (m), > 0.
    pub gm_longitudinal: f64,
    /// Dry radii of gyration about the roll, pitch and yaw axes (m), > 0.
    pub gyradius: [f64; 3],
    /// Constant added mass (kg; surge, sway, heave) and added inertia (kg m^2; roll, pitch,
    /// yaw), >= 0.
    pub added_mass: [f64; 6],
    /// Linear damping of each degree of freedom as a ratio of critical damping (-), >= 0.
    pub damping_ratio: [f64; 6],
    /// Natural periods of the station-keeping springs in surge, sway and yaw (s), > 0.
    pub station_period: [f64; 3],
    /// The crane point P (the rotator's origin) from the reference point O, in ship axes
    /// (x forward, y starboard, z down) (m), finite.
    pub crane_point: [f64; 3],
    /// Largest heel or trim (rad) the step accepts, in (0, pi/2).
    pub heel_limit: f64,
}

impl Default for VesselParams {
    /// [`VesselParams::supply_vessel`].
    fn default() -> Self {
        Self::supply_vessel()
    }
}

/// The diagonal coefficients of the equations of motion, one per degree of freedom.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coefficients {
    /// M_jj + A_jj: mass plus added mass (kg) or inertia plus added inertia (kg m^2).
    pub inertia: [f64; 6],
    /// B_jj (N s/m, N m s/rad).
    pub damping: [f64; 6],
    /// C_jj (N/m, N m/rad): station-keeping springs in surge, sway and yaw, hydrostatics in
    /// heave, roll and pitch.
    pub stiffness: [f64; 6],
}

impl Coefficients {
    /// Undamped natural periods 2 pi sqrt((M_jj + A_jj) / C_jj) (s).
    pub fn natural_periods(&self) -> [f64; 6] {
        std::array::from_fn(|j| TAU * (self.inertia[j] / self.stiffness[j]).sqrt())
    }

    /// Damping ratios B_jj / (2 sqrt(C_jj (M_jj + A_jj))) (-).
    pub fn damping_ratios(&self) -> [f64; 6] {
        std::array::from_fn(|j| {
            self.damping[j] / (2.0 * (self.stiffness[j] * self.inertia[j]).sqrt())
        })
    }

    /// Damped natural periods T_n / sqrt(1 - zeta^2) (s): the period of free oscillation;
    /// infinite at or above critical damping.
    pub fn damped_periods(&self) -> [f64; 6] {
        let (t, z) = (self.natural_periods(), self.damping_ratios());
        std::array::from_fn(|j| {
            if z[j] < 1.0 {
                t[j] / (1.0 - z[j] * z[j]).sqrt()
            } else {
                f64::INFINITY
            }
        })
    }
}

impl VesselParams {
    /// The representative 85 m platform supply vessel of the module documentation.
    pub fn supply_vessel() -> Self {
        Self {
            water_density: 1025.0,
            mass: 8.0e6,
            waterplane_area: 1373.0,
            gm_transverse: 1.95,
            gm_longitudinal: 88.5,
            gyradius: [7.03, 21.25, 21.25],
            added_mass: [4.0e5, 5.78e6, 9.136e6, 7.37e7, 3.82e9, 3.48e9],
            damping_ratio: [0.7, 0.7, 0.5, 0.08, 0.5, 0.7],
            station_period: [100.0, 100.0, 100.0],
            crane_point: [0.0; 3],
            heel_limit: 15f64.to_radians(),
        }
    }

    /// The same vessel with the crane point at `r` (m, ship axes from the reference point).
    pub fn with_crane_point(mut self, r: Vector3<f64>) -> Self {
        self.crane_point = r.into();
        self
    }

    /// The crane point r (m, ship axes from the reference point) as a vector.
    pub fn crane_point(&self) -> Vector3<f64> {
        Vector3::from(self.crane_point)
    }

    /// Displaced volume V = m / rho (m^3).
    pub fn volume(&self) -> f64 {
        self.mass / self.water_density
    }

    /// Checks every field. Errors name the parameter as `vessel.FIELD` (with `.surge`, ...,
    /// `.yaw` or `.x|y|z` for arrays) and carry its value.
    pub fn validate(&self) -> Result<(), VesselError> {
        const GYRADIUS: [&str; 3] = [
            "vessel.gyradius.roll",
            "vessel.gyradius.pitch",
            "vessel.gyradius.yaw",
        ];
        const ADDED: [&str; 6] = [
            "vessel.added_mass.surge",
            "vessel.added_mass.sway",
            "vessel.added_mass.heave",
            "vessel.added_mass.roll",
            "vessel.added_mass.pitch",
            "vessel.added_mass.yaw",
        ];
        const DAMPING: [&str; 6] = [
            "vessel.damping_ratio.surge",
            "vessel.damping_ratio.sway",
            "vessel.damping_ratio.heave",
            "vessel.damping_ratio.roll",
            "vessel.damping_ratio.pitch",
            "vessel.damping_ratio.yaw",
        ];
        const STATION: [&str; 3] = [
            "vessel.station_period.surge",
            "vessel.station_period.sway",
            "vessel.station_period.yaw",
        ];
        const POINT: [&str; 3] = [
            "vessel.crane_point.x",
            "vessel.crane_point.y",
            "vessel.crane_point.z",
        ];
        let positive = |name, v: f64, rule| check(name, v, v.is_finite() && v > 0.0, rule);
        positive(
            "vessel.water_density",
            self.water_density,
            "finite and > 0 (kg/m^3)",
        )?;
        positive("vessel.mass", self.mass, "finite and > 0 (kg)")?;
        positive(
            "vessel.waterplane_area",
            self.waterplane_area,
            "finite and > 0 (m^2)",
        )?;
        positive(
            "vessel.gm_transverse",
            self.gm_transverse,
            "finite and > 0 (m): a vessel with GM_T <= 0 does not float upright",
        )?;
        positive(
            "vessel.gm_longitudinal",
            self.gm_longitudinal,
            "finite and > 0 (m)",
        )?;
        for (name, v) in GYRADIUS.iter().zip(self.gyradius) {
            positive(name, v, "finite and > 0 (m)")?;
        }
        for (name, v) in ADDED.iter().zip(self.added_mass) {
            check(name, v, v.is_finite() && v >= 0.0, "finite and >= 0")?;
        }
        for (name, v) in DAMPING.iter().zip(self.damping_ratio) {
            check(name, v, v.is_finite() && v >= 0.0, "finite and >= 0 (-)")?;
        }
        for (name, v) in STATION.iter().zip(self.station_period) {
            positive(name, v, "finite and > 0 (s)")?;
        }
        for (name, v) in POINT.iter().zip(self.crane_point) {
            check(name, v, v.is_finite(), "finite (m)")?;
        }
        check(
            "vessel.heel_limit",
            self.heel_limit,
            self.heel_limit > 0.0 && self.heel_limit < std::f64::consts::FRAC_PI_2,
            "in (0, pi/2) (rad)",
        )
    }

    /// The coefficients of the equations of motion (module documentation of
    /// [`crate::vessel`]). Call [`Self::validate`] first: invalid parameters give meaningless
    /// coefficients.
    pub fn coefficients(&self) -> Coefficients {
        let m = self.mass;
        let [kxx, kyy, kzz] = self.gyradius;
        let rigid = [m, m, m, m * kxx * kxx, m * kyy * kyy, m * kzz * kzz];
        let inertia: [f64; 6] = std::array::from_fn(|j| rigid[j] + self.added_mass[j]);
        let rho_g = self.water_density * GRAVITY;
        let spring = |j: usize, period: f64| inertia[j] * (TAU / period).powi(2);
        let stiffness = [
            spring(0, self.station_period[0]),
            spring(1, self.station_period[1]),
            rho_g * self.waterplane_area,
            rho_g * self.volume() * self.gm_transverse,
            rho_g * self.volume() * self.gm_longitudinal,
            spring(5, self.station_period[2]),
        ];
        let damping = std::array::from_fn(|j| {
            2.0 * self.damping_ratio[j] * (stiffness[j] * inertia[j]).sqrt()
        });
        Coefficients {
            inertia,
            damping,
            stiffness,
        }
    }
}
