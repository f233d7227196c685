//! The vessel as a dynamic system: wave response, load response, crane-point motion.

use super::{Coefficients, VesselError, VesselParams};
use crate::euler::rotation_zyx;
use crate::rotator::{RotatorFrame, RotatorMotion};
use crate::sea::{Dof, SeaState, ShipMotion, ShipResponse, Term, WaveSynthesis};
use nalgebra::{Complex, Vector3};

/// Length of [`Vessel::state`]: time, deviation x (6), its rate x' (6), the held load's force
/// (3) and moment (3).
pub const STATE_LEN: usize = 19;

/// The load on the vessel at the crane point, in the inertial NED frame N: the robot's
/// `rotator.force.north|east|down` (N) and `rotator.moment.north|east|down` (N m, about the
/// crane point).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CraneLoad {
    /// Force on the vessel at the crane point (N), in N.
    pub force: Vector3<f64>,
    /// Moment on the vessel about the crane point (N m), in N.
    pub moment: Vector3<f64>,
}

impl CraneLoad {
    /// No load.
    pub fn none() -> Self {
        Self::default()
    }

    /// A load of `force` (N) and `moment` (N m about the crane point), both in N.
    pub fn new(force: Vector3<f64>, moment: Vector3<f64>) -> Self {
        Self { force, moment }
    }

    /// A weight of `mass` (kg) hanging from the crane point: force (0, 0, m g) down, no moment.
    pub fn weight(mass: f64) -> Self {
        Self::new(
            Vector3::new(0.0, 0.0, mass * crate::params::GRAVITY),
            Vector3::zeros(),
        )
    }

    /// Errors when a component is not finite, naming the robot's output it comes from.
    pub fn validate(&self) -> Result<(), VesselError> {
        const FORCE: [&str; 3] = [
            "rotator.force.north",
            "rotator.force.east",
            "rotator.force.down",
        ];
        const MOMENT: [&str; 3] = [
            "rotator.moment.north",
            "rotator.moment.east",
            "rotator.moment.down",
        ];
        for (names, v) in [(FORCE, &self.force), (MOMENT, &self.moment)] {
            for (name, x) in names.iter().zip(v.iter()) {
                if !x.is_finite() {
                    return Err(VesselError::Load { name, value: *x });
                }
            }
        }
        Ok(())
    }

    /// Generalized forces about the reference point O for the ship's attitude `attitude`
    /// (roll, pitch, yaw) and the crane point `r` (ship axes): F and M_c + (R r) x F.
    fn generalized(&self, r: &Vector3<f64>, attitude: &Vector3<f64>) -> [f64; 6] {
        let f = self.force;
        let m = if f == Vector3::zeros() {
            self.moment
        } else {
            self.moment + (rotation_zyx(attitude) * r).cross(&f)
        };
        [f.x, f.y, f.z, m.x, m.y, m.z]
    }
}

/// Index of the wave-driven degrees of freedom (down, roll, pitch) in the six.
const WAVE_DOFS: [usize; 3] = [2, 3, 4];

/// A vessel in waves that takes the crane load (module documentation of [`crate::vessel`]).
///
/// It starts at its calm-water equilibrium without load, with the wave motion at its steady
/// state; [`Vessel::settle`] starts it at the static equilibrium under a load instead.
/// [`Vessel::step`] advances it under a load held over the step (the zero-order hold of a
/// co-simulation input); [`Vessel::crane_motion`] is the crane point's motion at the current
/// time, as the robot's `rotator.*` inputs.
#[derive(Debug, Clone, PartialEq)]
pub struct Vessel {
    params: VesselParams,
    coefficients: Coefficients,
    /// The steady-state wave response of (down, roll, pitch): each wave component's complex
    /// amplitudes, summed by the same fast synthesis as [`ShipMotion`].
    waves: WaveSynthesis,
    time: f64,
    /// Deviation x from the wave motion (surge, sway, down, roll, pitch, yaw).
    x: [f64; 6],
    /// Its rate.
    v: [f64; 6],
    /// The load of the last step (for the accelerations at the current time).
    load: CraneLoad,
}

impl Vessel {
    /// Largest RK4 step inside [`Self::step`] (s): steps are cut into equal substeps no longer
    /// than this, under an eightieth of the shortest wave period in sea state 4's band (1.8 s).
    pub const MAX_SUBSTEP: f64 = 0.02;
    /// Largest accepted step (s).
    pub const MAX_STEP: f64 = 3600.0;
    /// Largest accepted difference between a step's start time and the vessel's time (s),
    /// for a host's accumulated rounding; the vessel takes the host's time.
    pub const TIME_TOLERANCE: f64 = 1e-6;

    /// The vessel in calm water at `start_time` (s).
    pub fn new(params: VesselParams, start_time: f64) -> Result<Self, VesselError> {
        params.validate()?;
        super::check(
            "vessel.start_time",
            start_time,
            start_time.is_finite(),
            "finite (s)",
        )?;
        let coefficients = params.coefficients();
        Ok(Self {
            params,
            coefficients,
            waves: WaveSynthesis::new(&[]),
            time: start_time,
            x: [0.0; 6],
            v: [0.0; 6],
            load: CraneLoad::none(),
        })
    }

    /// The vessel in the waves of `sea`, excited consistently with the RAOs `response`: the
    /// same wave components as `ShipMotion::new(sea, response)` (same seed, frequencies,
    /// phases, amplitudes), each exciting degree of freedom j with C_jj Q_j(omega) a, Q_j the
    /// quasi-static part of the RAO (the RAO with its natural period set to 0). With the
    /// RAO's periods and damping ratios (the defaults), the vessel without load moves exactly
    /// as that `ShipMotion`.
    pub fn in_waves(
        params: VesselParams,
        sea: &SeaState,
        response: &ShipResponse,
        start_time: f64,
    ) -> Result<Self, VesselError> {
        let mut vessel = Self::new(params, start_time)?;
        let ship = ShipMotion::new(sea, response)?;
        let quasi_static = ShipResponse {
            heave_period: 0.0,
            roll_period: 0.0,
            pitch_period: 0.0,
            ..response.clone()
        };
        let c = &vessel.coefficients;
        let terms: Vec<Term> = ship
            .components()
            .iter()
            .map(|w| {
                // Heave is up in the RAO, down here.
                let q = [
                    -quasi_static.rao(Dof::Heave, w.omega, sea.heading),
                    quasi_static.rao(Dof::Roll, w.omega, sea.heading),
                    quasi_static.rao(Dof::Pitch, w.omega, sea.heading),
                ];
                let amplitude = std::array::from_fn(|k| {
                    let j = WAVE_DOFS[k];
                    let excitation = q[k] * (c.stiffness[j] * w.amplitude);
                    let impedance = Complex::new(
                        c.stiffness[j] - w.omega * w.omega * c.inertia[j],
                        w.omega * c.damping[j],
                    );
                    excitation / impedance
                });
                Term {
                    omega: w.omega,
                    phase: w.phase,
                    amplitude,
                }
            })
            .collect();
        vessel.waves = WaveSynthesis::new(&terms);
        Ok(vessel)
    }

    /// The parameters.
    pub fn params(&self) -> &VesselParams {
        &self.params
    }

    /// The coefficients of the equations of motion.
    pub fn coefficients(&self) -> &Coefficients {
        &self.coefficients
    }

    /// The current time (s).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The load held over the last step (none before the first).
    pub fn load(&self) -> CraneLoad {
        self.load
    }

    /// The static displacement (surge, sway, down, roll, pitch, yaw; m and rad) of the
    /// reference point in calm water under a steady `load`: C x = F(x), solved by fixed-point
    /// iteration (the rotated lever arm makes F depend on the attitude). For a weight W at
    /// height h above O it converges when W h < C44, the load's heeling stiffness against
    /// the hydrostatic one; otherwise, or when the heel or trim exceeds the limit, it errs.
    pub fn static_offset(&self, load: &CraneLoad) -> Result<[f64; 6], VesselError> {
        load.validate()?;
        let c = &self.coefficients;
        let r = self.params.crane_point();
        let load_stiffness = load.force.z * (-r.z);
        let restoring = c.stiffness[3].min(c.stiffness[4]);
        if load_stiffness >= restoring {
            return Err(VesselError::NoEquilibrium {
                load_stiffness,
                restoring,
            });
        }
        let mut x = [0.0; 6];
        for _ in 0..200 {
            let g = load.generalized(&r, &Vector3::new(x[3], x[4], x[5]));
            let next: [f64; 6] = std::array::from_fn(|j| g[j] / c.stiffness[j]);
            let change = (0..6).fold(0.0f64, |acc, j| acc.max((next[j] - x[j]).abs()));
            let size = next.iter().fold(0.0f64, |acc, v| acc.max(v.abs()));
            x = next;
            self.check_attitude(x[3], x[4], self.time)?;
            if change <= 1e-13 * size.max(1e-300) {
                return Ok(x);
            }
        }
        Err(VesselError::NoEquilibrium {
            load_stiffness,
            restoring,
        })
    }

    /// Puts the vessel at rest at its static equilibrium under `load` (plus the wave motion),
    /// e.g. at the start of a coupled run with the robot's weight on the crane.
    pub fn settle(&mut self, load: &CraneLoad) -> Result<(), VesselError> {
        self.x = self.static_offset(load)?;
        self.v = [0.0; 6];
        self.load = *load;
        Ok(())
    }

    /// Advances the vessel from `t` (its current time, within [`Self::TIME_TOLERANCE`]) to
    /// `t + h` under `load`, held constant over the step.
    ///
    /// Errors leave the vessel as it was: an invalid load or step, a heel or trim beyond the
    /// limit at any substep ([`VesselError::Capsize`]), a non-finite state
    /// ([`VesselError::NonFinite`]).
    pub fn step(&mut self, t: f64, h: f64, load: &CraneLoad) -> Result<(), VesselError> {
        load.validate()?;
        if !t.is_finite()
            || (t - self.time).abs() > Self::TIME_TOLERANCE
            || !h.is_finite()
            || h <= 0.0
            || h > Self::MAX_STEP
        {
            return Err(VesselError::Step {
                t,
                h,
                time: self.time,
                max: Self::MAX_STEP,
            });
        }
        let n = (h / Self::MAX_SUBSTEP).ceil().max(1.0) as usize;
        let dt = h / n as f64;
        let (mut x, mut v) = (self.x, self.v);
        let mut w0 = self.wave_attitude(t);
        for i in 0..n {
            let t0 = t + dt * i as f64;
            let w1;
            (x, v, w1) = self.rk4(t0, dt, &x, &v, load, w0);
            let t1 = t0 + dt;
            if !x.iter().chain(v.iter()).all(|q| q.is_finite()) {
                return Err(VesselError::NonFinite { time: t1 });
            }
            self.check_attitude(w1[0] + x[3], w1[1] + x[4], t1)?;
            w0 = w1;
        }
        self.x = x;
        self.v = v;
        self.time = t + h;
        self.load = *load;
        Ok(())
    }

    /// The reference point's motion at the current time: position (north, east, down) of O,
    /// zyx Euler attitude, their rates and accelerations (the accelerations with the load of
    /// the last step).
    pub fn reference_motion(&self) -> RotatorMotion {
        let t = self.time;
        let (q, qd, qdd) = self.wave_motion(t);
        let a = self.acceleration([q[1], q[2]], &self.x, &self.v, &self.load);
        let mut eta = self.x;
        let mut eta_d = self.v;
        let mut eta_dd = a;
        for (k, &j) in WAVE_DOFS.iter().enumerate() {
            eta[j] += q[k];
            eta_d[j] += qd[k];
            eta_dd[j] += qdd[k];
        }
        let v3 = |a: &[f64; 6], i: usize| Vector3::new(a[i], a[i + 1], a[i + 2]);
        RotatorMotion {
            position: v3(&eta, 0),
            attitude: v3(&eta, 3),
            velocity: v3(&eta_d, 0),
            attitude_rate: v3(&eta_d, 3),
            acceleration: v3(&eta_dd, 0),
            attitude_acc: v3(&eta_dd, 3),
        }
    }

    /// The crane point's motion at the current time, as the robot's `rotator.*` inputs:
    /// position in N, the ship's zyx Euler attitude, their exact first and second time
    /// derivatives (the rigid-body motion of the point at the lever arm, as
    /// [`ShipMotion::at`] computes it).
    pub fn crane_motion(&self) -> RotatorMotion {
        let mut m = self.reference_motion();
        let r = self.params.crane_point();
        if r != Vector3::zeros() {
            let RotatorFrame {
                rotation,
                omega,
                alpha,
                ..
            } = RotatorFrame::new(&m);
            m.position += rotation * r;
            m.velocity += rotation * omega.cross(&r);
            m.acceleration += rotation * (alpha.cross(&r) + omega.cross(&omega.cross(&r)));
        }
        m
    }

    /// The state as plain numbers, for FMI state serialization: time, x (6), x' (6), held
    /// force (3), held moment (3). The wave motion is a function of time and the parameters,
    /// so it is not part of the state.
    pub fn state(&self) -> [f64; STATE_LEN] {
        let mut s = [0.0; STATE_LEN];
        s[0] = self.time;
        s[1..7].copy_from_slice(&self.x);
        s[7..13].copy_from_slice(&self.v);
        s[13..16].copy_from_slice(self.load.force.as_slice());
        s[16..19].copy_from_slice(self.load.moment.as_slice());
        s
    }

    /// Restores a state from [`Self::state`] of a vessel with the same parameters and waves.
    /// Errors, leaving the vessel as it was, when the length is not [`STATE_LEN`] or a value
    /// is not finite.
    pub fn set_state(&mut self, state: &[f64]) -> Result<(), VesselError> {
        if state.len() != STATE_LEN {
            return Err(VesselError::State {
                reason: format!("{} values, expected {STATE_LEN}", state.len()),
            });
        }
        if let Some(i) = state.iter().position(|v| !v.is_finite()) {
            return Err(VesselError::State {
                reason: format!("value {i} is {}", state[i]),
            });
        }
        self.time = state[0];
        self.x.copy_from_slice(&state[1..7]);
        self.v.copy_from_slice(&state[7..13]);
        self.load = CraneLoad::new(
            Vector3::from_column_slice(&state[13..16]),
            Vector3::from_column_slice(&state[16..19]),
        );
        Ok(())
    }

    /// Errors when |roll| or |pitch| (rad) exceeds the heel limit.
    fn check_attitude(&self, roll: f64, pitch: f64, time: f64) -> Result<(), VesselError> {
        let limit = self.params.heel_limit;
        for (dof, angle) in [("roll", roll), ("pitch", pitch)] {
            if angle.abs() > limit {
                return Err(VesselError::Capsize {
                    dof,
                    angle_deg: angle.to_degrees(),
                    limit_deg: limit.to_degrees(),
                    time,
                });
            }
        }
        Ok(())
    }

    /// Steady-state wave motion of (down, roll, pitch) at `t`: values, rates, accelerations.
    fn wave_motion(&self, t: f64) -> ([f64; 3], [f64; 3], [f64; 3]) {
        let [q, qd, qdd] = self.waves.at(t);
        (q, qd, qdd)
    }

    /// Roll and pitch of the wave motion at `t` (rad).
    fn wave_attitude(&self, t: f64) -> [f64; 2] {
        let q = self.waves.at(t)[0];
        [q[1], q[2]]
    }

    /// x'' of the deviation: (F_load - B x' - C x) / (M + A), the load's moment taken with
    /// the total attitude, the wave part's roll and pitch being `wave` (rad).
    fn acceleration(
        &self,
        wave: [f64; 2],
        x: &[f64; 6],
        v: &[f64; 6],
        load: &CraneLoad,
    ) -> [f64; 6] {
        let attitude = Vector3::new(wave[0] + x[3], wave[1] + x[4], x[5]);
        let g = load.generalized(&self.params.crane_point(), &attitude);
        let c = &self.coefficients;
        std::array::from_fn(|j| (g[j] - c.damping[j] * v[j] - c.stiffness[j] * x[j]) / c.inertia[j])
    }

    /// One classical Runge-Kutta step of (x, x') from `t` over `dt`, `w0` being the wave
    /// attitude at `t`; also returns the wave attitude at `t + dt`.
    fn rk4(
        &self,
        t: f64,
        dt: f64,
        x: &[f64; 6],
        v: &[f64; 6],
        load: &CraneLoad,
        w0: [f64; 2],
    ) -> ([f64; 6], [f64; 6], [f64; 2]) {
        let add = |a: &[f64; 6], b: &[f64; 6], s: f64| -> [f64; 6] {
            std::array::from_fn(|j| a[j] + s * b[j])
        };
        // The wave attitude only enters through the force's lever arm.
        let lever = load.force != Vector3::zeros();
        let wm = if lever {
            self.wave_attitude(t + 0.5 * dt)
        } else {
            [0.0; 2]
        };
        let w1 = self.wave_attitude(t + dt);
        let a1 = self.acceleration(w0, x, v, load);
        let (x2, v2) = (add(x, v, 0.5 * dt), add(v, &a1, 0.5 * dt));
        let a2 = self.acceleration(wm, &x2, &v2, load);
        let (x3, v3) = (add(x, &v2, 0.5 * dt), add(v, &a2, 0.5 * dt));
        let a3 = self.acceleration(wm, &x3, &v3, load);
        let (x4, v4) = (add(x, &v3, dt), add(v, &a3, dt));
        let a4 = self.acceleration(w1, &x4, &v4, load);
        let xn =
            std::array::from_fn(|j| x[j] + dt / 6.0 * (v[j] + 2.0 * v2[j] + 2.0 * v3[j] + v4[j]));
        let vn =
            std::array::from_fn(|j| v[j] + dt / 6.0 * (a1[j] + 2.0 * a2[j] + 2.0 * a3[j] + a4[j]));
        (xn, vn, w1)
    }
}
