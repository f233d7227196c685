//! What the integrators carry beside the plant and the law's memory: the winch drives' state
//! when `winch.model` = 1 (module [`crate::plant::winch`]), nothing otherwise. The integrators
//! are generic over it, so that the ideal robot's steps compile to what they were without it.

use super::{Clip, Simulation};
use crate::control::allocation::{AllocationMethod, Band};
use crate::plant::contact::StickPoints;
use crate::plant::kinematics::CABLES;
use crate::plant::winch::{DriveSet, Drives};
use crate::plant::{PlantState, StateVector};
use crate::rotator::RotatorFrame;

/// The actuators' state as the integrators see it.
pub(super) trait Actuators: Copy {
    /// Whether the error-controlled methods choose their steps with the PI controller
    /// ([`super::solver::step_factor_pi`]): the drives' stiff modes hold the step at the
    /// stability limit, where the plain controller is rejected about every third step.
    const PI_STEP_CONTROL: bool;
    /// The integrators' view of the stored drives (the drives, or nothing).
    fn of(stored: &Drives) -> Self;
    /// The plant's derivative at `y` and time `t` with the law's clipped command `cmd` (and
    /// the deck's contact, when on, its corners tied to `stick`: [`Simulation::add_contact`]),
    /// and this state's rate.
    fn derivative(
        &self,
        sim: &Simulation,
        y: &PlantState,
        frame: &RotatorFrame,
        t: f64,
        cmd: &Clip,
        stick: &StickPoints,
    ) -> (StateVector, Self);
    /// The tensions the actuators can reach within the control's horizon, for the feasible
    /// allocation ([`crate::plant::winch::DriveSet::band`]); `None` for ideal winches, which
    /// reach any tension at once.
    fn band(&self, sim: &Simulation) -> Option<Band>;
    /// A rate of nothing.
    fn zero() -> Self;
    /// self += a r.
    fn add_scaled(&mut self, a: f64, r: &Self);
    /// self += a r on the dynamic words and t r on the tallies ([`Drives::add_split`]).
    fn add_split(&mut self, a: f64, t: f64, r: &Self);
    /// The largest component of an error estimate, in the plant's units (m, m/s), with drums
    /// of radius `radius`.
    fn amax(&self, radius: f64) -> f64;
    /// Whether it is finite.
    fn is_finite(&self) -> bool;
    /// Stores it in the stored drives (nothing for ideal winches).
    fn store(self, stored: &mut Drives);
}

/// Ideal winches: the plant applies the clipped command itself.
#[derive(Debug, Clone, Copy)]
pub(super) struct Ideal;

impl Actuators for Ideal {
    const PI_STEP_CONTROL: bool = false;
    #[inline(always)]
    fn of(_: &Drives) -> Self {
        Ideal
    }
    #[inline(always)]
    fn derivative(
        &self,
        sim: &Simulation,
        y: &PlantState,
        frame: &RotatorFrame,
        t: f64,
        cmd: &Clip,
        stick: &StickPoints,
    ) -> (StateVector, Self) {
        let mut dx = sim.plant.derivative(y, frame, &cmd.applied);
        sim.add_contact(&mut dx, y, frame, t, stick);
        (dx, Ideal)
    }
    #[inline(always)]
    fn band(&self, _: &Simulation) -> Option<Band> {
        None
    }
    #[inline(always)]
    fn zero() -> Self {
        Ideal
    }
    #[inline(always)]
    fn add_scaled(&mut self, _: f64, _: &Self) {}
    #[inline(always)]
    fn add_split(&mut self, _: f64, _: f64, _: &Self) {}
    #[inline(always)]
    fn amax(&self, _: f64) -> f64 {
        0.0
    }
    #[inline(always)]
    fn is_finite(&self) -> bool {
        true
    }
    #[inline(always)]
    fn store(self, _: &mut Drives) {}
}

impl Actuators for Drives {
    const PI_STEP_CONTROL: bool = true;
    fn of(stored: &Drives) -> Self {
        *stored
    }
    fn derivative(
        &self,
        sim: &Simulation,
        y: &PlantState,
        frame: &RotatorFrame,
        time: f64,
        cmd: &Clip,
        stick: &StickPoints,
    ) -> (StateVector, Self) {
        let set = sim.drive_set();
        // one pass over the geometry: lengths, rates, the elastic tensions and the wrenches
        let (mut dx, t, rate) = sim
            .plant
            .derivative_elastic(y, frame, |i, l, r| set.tension(i, self, l, r));
        sim.add_contact(&mut dx, y, frame, time, stick);
        let (rates, _) = set.rates(self, &cmd.applied, &t, &rate);
        (dx, rates)
    }
    fn band(&self, sim: &Simulation) -> Option<Band> {
        // the exact allocation ignores the band: not worked out at every stage for nothing
        if sim.params.control.allocation.method == AllocationMethod::Exact {
            return None;
        }
        let (lo, hi) = sim.drive_set().band(self, sim.band_horizon());
        Some(Band { lo, hi })
    }
    fn zero() -> Self {
        Drives::zeros()
    }
    fn add_scaled(&mut self, a: f64, r: &Self) {
        Drives::add_scaled(self, a, r);
    }
    fn add_split(&mut self, a: f64, t: f64, r: &Self) {
        Drives::add_split(self, a, t, r);
    }
    fn amax(&self, radius: f64) -> f64 {
        Drives::amax(self, radius)
    }
    fn is_finite(&self) -> bool {
        Drives::is_finite(self)
    }
    fn store(self, stored: &mut Drives) {
        *stored = self;
    }
}

impl Simulation {
    /// The horizon of the drives' reachable band (s): the control period when the control is
    /// sampled, else the torque lag's time constant 1 / (2 pi `winch.bandwidth`).
    pub(super) fn band_horizon(&self) -> f64 {
        let period = self.params.control.period;
        if period > 0.0 {
            period
        } else {
            1.0 / (std::f64::consts::TAU * self.params.winch.bandwidth)
        }
    }

    /// The drives' figures (only called with drives: `winch.model` = 1).
    pub(super) fn drive_set(&self) -> &DriveSet {
        self.drive_set
            .as_ref()
            .expect("drives are built with winch.model = 1")
    }
}

/// The outputs of the cables and winches beyond the paper's (`cable[i].stretch`,
/// `cable[i].carries`, `winch[i].*`, `winch.*`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DriveOutputs {
    /// Geometric length minus payout (m); 0 for rigid cables.
    pub stretch: [f64; CABLES],
    /// The cable is taut and carries tension.
    pub carries: [bool; CABLES],
    /// Payout, the unstretched length (m); 0 for rigid cables.
    pub payout: [f64; CABLES],
    /// Line speed (m/s), positive hauling in; 0 on ideal winches.
    pub speed: [f64; CABLES],
    /// Motor torque at the drum (N m); 0 on ideal winches.
    pub torque: [f64; CABLES],
    /// Mechanical power (W), positive hauling in, negative paying out under load; 0 on ideal
    /// winches.
    pub power: [f64; CABLES],
    /// Limits that hold: 1 torque, 2 speed, 4 power.
    pub limit: [u8; CABLES],
    /// Sum of the twelve powers (W).
    pub power_total: f64,
    /// Energy the motors delivered since the start (J).
    pub energy: f64,
    /// Energy the motors took back (J).
    pub energy_regenerated: f64,
    /// Time with any drive at a limit since the start (s).
    pub limit_time: f64,
}
