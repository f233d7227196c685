//! Elastic cables and winch drives: the rungs above the paper's ideal cables (`cable.model`,
//! `winch.model`; docs/model.md, "Winches and cables").
//!
//! | `cable.model` | `winch.model` | what runs |
//! | --- | --- | --- |
//! | 0 | 0 | the paper's robot: rigid, massless cables on ideal winches |
//! | 1 | 0 | an ideal tension source: the cable carries the commanded tension at once; its unstretched length is the one at which it does (the stretch is an output) |
//! | 1 | 1 | [`Drives`]: twelve drum drives through elastic cables |
//! | 0 | 1 | refused: a drive needs the elastic cable |
//!
//! **The elastic cable.** Cable i has the unstretched length l_i (the winch's payout) and the
//! geometric length L_i of the poses (for cables 7-12 both segments over the pulley, one
//! tension). Its tension is the spring-dashpot of a bar of axial stiffness EA,
//!
//!   T_i = max(0, k_i (L_i - l_i) + c_i (dL_i/dt - dl_i/dt)),  k_i = EA / l_i,
//!   c_i = 2 zeta sqrt(k_i m_i),
//!
//! and nothing at all while L_i <= l_i (a slack cable neither pushes nor damps). This is the
//! form of a winch wire in OrcaFlex (a stiffness term in the strain and a damping term in the
//! strain rate, never negative) and of the OSP `lars` winch, whose damping is given as a ratio
//! of critical damping (0.5 by default, the default of `cable.damping_ratio`). The mass m_i
//! that sets the critical damping 2 sqrt(k m) is the mass whose weight the cable carries at
//! the start: m_i = T_i / g of the first command, at least 1 kg.
//!
//! **The drive.** Drum i has radius r, inertia J (motor and gear reflected to the drum) and
//! viscous friction b. Its speed w is positive hauling in, so that the payout falls,
//! dl/dt = -r w, and the drum obeys J dw/dt = tau - r T - b w. (With w positive paying out,
//! as `dl/dt = r w` reads, the cable's pull r T would have to enter with the other sign: the
//! tension always pulls line off the drum.) The motor torque tau follows its command through a
//! first-order lag of `winch.bandwidth` (Hz). It is held within the torque limit and the power
//! limit |tau w| <= P at every instant (the lag's state may sit beyond them; the torque that
//! acts is clamped), and the command within the band that keeps the line speed r |w| below
//! `winch.speed_max` (a speed governor, critically damped through the lag; a load that
//! overhauls the drum can still overrun it, and the outputs flag it).
//!
//! **The inner loop** turns the law's tension T_d into the torque command
//!
//!   tau_c = r T_d + b w + J k_w (w_f - w) + r (K_p (T_d - T) + K_i z),  dz/dt = T_d - T,
//!
//! where w_f = -(dL/dt) / r is the drum speed that keeps the stretch (the drum's own
//! acceleration toward the cable's speed, at the rate k_w), and z integrates the tension error
//! except while a limit holds (anti-windup). Its gains default, cable by cable, from the
//! drum-cable mode and the bandwidth (see [`WinchConfig::gains`]).

use crate::plant::kinematics::{Vector12, CABLES};
use crate::plant::CableLoads;
use std::f64::consts::TAU;

/// `cable.model`: what a cable is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum CableModel {
    /// Rigid and massless: the paper's cables (default).
    #[default]
    Ideal,
    /// An elastic bar of axial stiffness `cable.ea` with viscous damping.
    Elastic,
}

/// `winch.model`: what turns the law's tensions into cable tensions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum WinchModel {
    /// An ideal tension source: any tension, speed and power at once (default).
    #[default]
    Ideal,
    /// A drum drive with inertia, friction, a torque lag and torque, speed and power limits.
    Drive,
}

/// The cables' material (`cable.*`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CableConfig {
    /// `cable.model`.
    pub model: CableModel,
    /// Axial stiffness EA (N), the same wire on all twelve cables; 0 = not given (an elastic
    /// cable needs it: no wire can be assumed).
    pub ea: f64,
    /// Damping as a ratio of the critical damping of each cable's axial mode.
    pub damping_ratio: f64,
}

/// The default damping ratio: the OSP `lars` winch model's wire damping, 0.5 of critical.
pub const DEFAULT_DAMPING_RATIO: f64 = 0.5;

impl Default for CableConfig {
    fn default() -> Self {
        Self {
            model: CableModel::Ideal,
            ea: 0.0,
            damping_ratio: DEFAULT_DAMPING_RATIO,
        }
    }
}

/// The winch drives (`winch.*`). Every figure of a drive is an input: 0 = not given, which a
/// drive refuses by name (no catalogue figure fits every robot).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WinchConfig {
    /// `winch.model`.
    pub model: WinchModel,
    /// Drum radius r (m).
    pub drum_radius: f64,
    /// Drum inertia J with the motor and gear reflected to the drum (kg m2).
    pub inertia: f64,
    /// Viscous friction b (N m s).
    pub friction: f64,
    /// Bandwidth of the torque lag (Hz).
    pub bandwidth: f64,
    /// Torque limit (N m).
    pub torque_max: f64,
    /// Line speed limit (m/s).
    pub speed_max: f64,
    /// Power limit |tau w| (W).
    pub power_max: f64,
    /// K_p, proportional tension gain (dimensionless); 0 = derived.
    pub tension_gain: f64,
    /// K_i, integral tension gain (1/s); 0 = derived.
    pub tension_integral: f64,
    /// k_w, the rate of the drum's speed following the cable (1/s); 0 = derived.
    pub speed_gain: f64,
}

/// The inner loop's gains in use.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InnerLoopGains {
    /// K_p.
    pub tension: f64,
    /// K_i (1/s).
    pub integral: f64,
    /// k_w (1/s).
    pub speed: f64,
}

impl WinchConfig {
    /// The gains in use on a cable of unstretched length `l` and axial stiffness `ea`: each
    /// given one, or its default.
    ///
    /// With the drum and motor held by the speed term alone, the tension follows its command
    /// as a second-order loop, T'' + k_w T' + w_n^2 (1 + K_p) (T - T_d) = 0, of the drum-cable
    /// mode w_n = sqrt(k r^2 / J), k = EA / l (docs/model.md). The defaults put that loop at
    /// w_t = max(sqrt(2) w_n, w_b / 4), a quarter of the torque lag's w_b = 2 pi
    /// `winch.bandwidth` where the mode is slower: K_p = max(1, (w_b / (4 w_n))^2 - 1),
    /// k_w = 2 x 0.7 w_t (damping ratio 0.7) and K_i = w_t / 200, an integral that trims the
    /// steady error far below the loop: faster, its slow mode works against the law's (the
    /// lab preset's spreader swung in roll by 0.23 rad at K_i = 3/s and 0.9 rad at w_t / 10,
    /// 14/s; 1 mrad at w_t / 200, 0.7/s).
    pub fn gains(&self, l: f64, ea: f64) -> InnerLoopGains {
        let wb = TAU * self.bandwidth;
        let wn = (ea / l * self.drum_radius * self.drum_radius / self.inertia).sqrt();
        let wt = (std::f64::consts::SQRT_2 * wn).max(wb / 4.0);
        let or = |v: f64, d: f64| if v > 0.0 { v } else { d };
        let tension = or(self.tension_gain, ((wt / wn).powi(2) - 1.0).max(1.0));
        InnerLoopGains {
            tension,
            integral: or(self.tension_integral, wt / 200.0),
            speed: or(self.speed_gain, 1.4 * wn * (1.0 + tension).sqrt()),
        }
    }

    /// The figures a drive needs, by name, with their values (each must be finite and > 0).
    pub fn required(&self) -> [(&'static str, f64); 6] {
        [
            ("winch.drum_radius", self.drum_radius),
            ("winch.inertia", self.inertia),
            ("winch.bandwidth", self.bandwidth),
            ("winch.torque_max", self.torque_max),
            ("winch.speed_max", self.speed_max),
            ("winch.power_max", self.power_max),
        ]
    }

    /// The highest tension the motor can hold still (N): torque_max / r.
    pub fn holding_tension(&self) -> f64 {
        self.torque_max / self.drum_radius
    }
}

/// Limit bits of `winch[i].limit`.
pub const LIMIT_TORQUE: u8 = 1;
/// The line speed limit holds (or is overrun).
pub const LIMIT_SPEED: u8 = 2;
/// The power limit holds.
pub const LIMIT_POWER: u8 = 4;

/// The tension of an elastic cable of unstretched length `l` (m) and geometric length `big_l`,
/// with the stretch rate `rate` = dL/dt - dl/dt (m/s), stiffness `ea` (N) and damping
/// coefficient per unit sqrt-stiffness `c_sqrt` = 2 zeta sqrt(m): T = max(0, k s + c ds/dt),
/// and 0 while the cable is slack (s <= 0).
#[inline]
pub fn elastic_tension(l: f64, big_l: f64, rate: f64, ea: f64, c_sqrt: f64) -> f64 {
    let s = big_l - l;
    if s <= 0.0 {
        return 0.0;
    }
    let k = ea / l;
    (k * s + c_sqrt * k.sqrt() * rate).max(0.0)
}

/// The unstretched length at which a cable of geometric length `big_l` carries `t` at rest:
/// EA (L - l) / l = T.
pub fn unstretched_length(big_l: f64, t: f64, ea: f64) -> f64 {
    big_l * ea / (ea + t.max(0.0))
}

/// The state of the twelve drives: what the integrators carry beside the plant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Drives {
    /// Payout l_i, the unstretched length (m).
    pub payout: [f64; CABLES],
    /// Drum speed w_i (rad/s), positive hauling in.
    pub speed: [f64; CABLES],
    /// The torque lag's state (N m).
    pub torque: [f64; CABLES],
    /// The tension error's integral z_i (N s).
    pub integral: [f64; CABLES],
    /// Energy the motors delivered (J): the integral of the positive mechanical power.
    pub energy: f64,
    /// Energy the motors took back (J): the integral of the negative mechanical power.
    pub regenerated: f64,
    /// Time with any drive at a limit (s): the integral of 1 while one holds.
    pub limit_time: f64,
}

/// Words of a serialized [`Drives`].
pub const DRIVE_WORDS: usize = 4 * CABLES + 3;

impl Drives {
    /// All zero (a rate of nothing, or a state overwritten before use).
    pub fn zeros() -> Self {
        Self {
            payout: [0.0; CABLES],
            speed: [0.0; CABLES],
            torque: [0.0; CABLES],
            integral: [0.0; CABLES],
            energy: 0.0,
            regenerated: 0.0,
            limit_time: 0.0,
        }
    }

    /// Drives holding the tensions `t` still on cables of geometric lengths `lengths`: the
    /// payout at which each cable carries its tension, the drum at rest, the motor holding
    /// r T_i (plus nothing for friction at rest).
    pub fn holding(lengths: &[f64; CABLES], t: &Vector12, ea: f64, radius: f64) -> Self {
        let mut d = Self::zeros();
        for i in 0..CABLES {
            d.payout[i] = unstretched_length(lengths[i], t[i], ea);
            d.torque[i] = radius * t[i].max(0.0);
        }
        d
    }

    /// Drives carrying the tensions `t` on cables whose lengths and rates are `loads`: the
    /// payout at which each cable carries its tension, the drum turning so that the payout
    /// follows the cable (dl/dt = dL/dt: w = -(dL/dt) / r), the motor holding r T_i + b w.
    pub fn following(
        loads: &CableLoads,
        t: &Vector12,
        ea: f64,
        radius: f64,
        friction: f64,
    ) -> Self {
        let mut d = Self::holding(&loads.length, t, ea, radius);
        for i in 0..CABLES {
            d.speed[i] = -loads.length_rate[i] / radius;
            d.torque[i] += friction * d.speed[i];
        }
        d
    }

    /// self += a r.
    #[inline]
    pub fn add_scaled(&mut self, a: f64, r: &Self) {
        self.add_split(a, a, r);
    }

    /// self += a r on the dynamic words and t r on the tallies (the energies and the time at a
    /// limit): the tallies integrate a quantity that is never negative, which a method with
    /// negative weights (ROS34PW2's) would let fall; the solver gives them a rule of positive
    /// weights instead.
    #[inline]
    pub fn add_split(&mut self, a: f64, t: f64, r: &Self) {
        for i in 0..CABLES {
            self.payout[i] += a * r.payout[i];
            self.speed[i] += a * r.speed[i];
            self.torque[i] += a * r.torque[i];
            self.integral[i] += a * r.integral[i];
        }
        self.energy += t * r.energy;
        self.regenerated += t * r.regenerated;
        self.limit_time += t * r.limit_time;
    }

    /// The largest error measure of a rate or an error estimate for the error-controlled
    /// integrators, in the units of the plant's (m, m/s): the payouts and the line speeds
    /// r w (the torque lag and the integral act through them; the energies are tallies).
    #[inline]
    pub fn amax(&self, radius: f64) -> f64 {
        let mut m = 0.0f64;
        for i in 0..CABLES {
            let v = self.payout[i].abs().max((radius * self.speed[i]).abs());
            // NaN wins
            m = if v > m || v.is_nan() { v } else { m };
        }
        m
    }

    /// Whether every word is finite.
    pub fn is_finite(&self) -> bool {
        self.words().iter().all(|v| v.is_finite())
    }

    /// The state as [`DRIVE_WORDS`] reals: payouts, speeds, torques, integrals, energies, the
    /// time at a limit.
    pub fn words(&self) -> [f64; DRIVE_WORDS] {
        let mut w = [0.0; DRIVE_WORDS];
        w[..CABLES].copy_from_slice(&self.payout);
        w[CABLES..2 * CABLES].copy_from_slice(&self.speed);
        w[2 * CABLES..3 * CABLES].copy_from_slice(&self.torque);
        w[3 * CABLES..4 * CABLES].copy_from_slice(&self.integral);
        w[4 * CABLES] = self.energy;
        w[4 * CABLES + 1] = self.regenerated;
        w[4 * CABLES + 2] = self.limit_time;
        w
    }

    /// The state of [`Self::words`].
    pub fn from_words(w: &[f64; DRIVE_WORDS]) -> Self {
        let part = |k: usize| -> [f64; CABLES] {
            w[k * CABLES..(k + 1) * CABLES]
                .try_into()
                .unwrap_or([0.0; CABLES])
        };
        Self {
            payout: part(0),
            speed: part(1),
            torque: part(2),
            integral: part(3),
            energy: w[4 * CABLES],
            regenerated: w[4 * CABLES + 1],
            limit_time: w[4 * CABLES + 2],
        }
    }
}

/// What the drives do at one instant, beside their rates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DriveReading {
    /// The torque that acts (N m), within the torque and power limits.
    pub torque: [f64; CABLES],
    /// Which limits hold ([`LIMIT_TORQUE`], [`LIMIT_SPEED`], [`LIMIT_POWER`]).
    pub limit: [u8; CABLES],
}

/// The drives of one robot: the cable and winch figures, with the damping coefficients of
/// each cable (2 zeta sqrt(m_i)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DriveSet {
    cable: CableConfig,
    winch: WinchConfig,
    /// The inner loop's gains, cable by cable.
    gains: [InnerLoopGains; CABLES],
    /// 2 zeta sqrt(m_i) per cable (sqrt(kg)).
    c_sqrt: [f64; CABLES],
    /// The tension the law may ask of each cable: [tension_min, min(tension_max, torque_max / r)].
    band: (f64, f64),
}

/// Words of [`DriveSet::derived`]: each cable's three gains and damping coefficient.
pub const DERIVED_WORDS: usize = 4 * CABLES;

impl DriveSet {
    /// What the start derived from the inputs then (the gains from the payouts, the damping
    /// from the static tensions), as [`DERIVED_WORDS`] reals (the band follows from the
    /// parameters): what a snapshot keeps
    /// so that a restored run continues with the drives it had, whatever the inputs are now.
    pub fn derived(&self) -> [f64; DERIVED_WORDS] {
        let mut w = [0.0; DERIVED_WORDS];
        for i in 0..CABLES {
            let g = &self.gains[i];
            w[4 * i..4 * i + 4].copy_from_slice(&[g.tension, g.integral, g.speed, self.c_sqrt[i]]);
        }
        w
    }

    /// These drives with the derived figures `w` of [`Self::derived`].
    pub fn with_derived(&self, w: &[f64; DERIVED_WORDS]) -> Self {
        let mut d = *self;
        for i in 0..CABLES {
            d.gains[i] = InnerLoopGains {
                tension: w[4 * i],
                integral: w[4 * i + 1],
                speed: w[4 * i + 2],
            };
            d.c_sqrt[i] = w[4 * i + 3];
        }
        d
    }

    /// The drives of `cable` and `winch`, with the damping masses from the static tensions
    /// `t0` (m_i = T_i / g, at least 1 kg), the inner loop's gains from the payouts `l0` at the
    /// start, and the law's tension band `band` ([`cable.tension_min`, `cable.tension_max`] within
    /// what the motors hold, [`WinchConfig::holding_tension`]).
    pub fn new(
        cable: CableConfig,
        winch: WinchConfig,
        t0: &Vector12,
        l0: &[f64; CABLES],
        gravity: f64,
        band: (f64, f64),
    ) -> Self {
        let mut c_sqrt = [0.0; CABLES];
        for i in 0..CABLES {
            let m = (t0[i] / gravity.abs().max(1e-9)).max(1.0);
            c_sqrt[i] = 2.0 * cable.damping_ratio * m.sqrt();
        }
        Self {
            cable,
            winch,
            gains: std::array::from_fn(|i| winch.gains(l0[i], cable.ea)),
            c_sqrt,
            band,
        }
    }

    /// The drum radius (m).
    pub fn radius(&self) -> f64 {
        self.winch.drum_radius
    }

    /// The tension of cable `i` with the drives in state `d`, at the geometric length `big_l`
    /// changing at `rate` (m/s).
    #[inline(always)]
    pub fn tension(&self, i: usize, d: &Drives, big_l: f64, rate: f64) -> f64 {
        // dl/dt = -r w
        let stretch_rate = rate + self.winch.drum_radius * d.speed[i];
        elastic_tension(
            d.payout[i],
            big_l,
            stretch_rate,
            self.cable.ea,
            self.c_sqrt[i],
        )
    }

    /// The dashpot of cable `i` at drives' state `d`, geometric length `big_l` and length rate
    /// `rate`: dT/d(dL/dt) = c (0 when the cable carries nothing; dT/dw = r c, with the payout
    /// rate -r w), for the linearly implicit stages of the solver.
    pub fn dashpot(&self, i: usize, d: &Drives, big_l: f64, rate: f64) -> f64 {
        if self.tension(i, d, big_l, rate) > 0.0 {
            self.c_sqrt[i] * (self.cable.ea / d.payout[i]).sqrt()
        } else {
            0.0
        }
    }

    /// The tensions the cables carry with the drives in state `d`, on cables of geometric
    /// lengths `big_l` changing at `rate` (m/s): [`Self::tension`] of each.
    #[inline]
    pub fn tensions(&self, d: &Drives, big_l: &[f64; CABLES], rate: &[f64; CABLES]) -> Vector12 {
        Vector12::from_fn(|i, _| self.tension(i, d, big_l[i], rate[i]))
    }

    /// The tensions the drives in state `d` can reach within `horizon` seconds (lower, upper;
    /// N), for the feasible allocation: the torque lag moves the torque from its state toward
    /// any command by the share 1 - exp(-w_b horizon) of the way, and the command is within the
    /// torque and power limits at the present drum speed, |tau| <= min(torque_max,
    /// power_max / |w|). A torque tau holds the tension (tau - b w) / r at that speed (the
    /// drum's balance without acceleration). The speed limit is left to the drive's governor:
    /// it limits how fast the line moves, not the tension, and a bound at the present tension
    /// while a drum runs at it starved the other cables (measured on the winch-lab preset).
    pub fn band(&self, d: &Drives, horizon: f64) -> ([f64; CABLES], [f64; CABLES]) {
        let w = &self.winch;
        let (r, b) = (w.drum_radius, w.friction);
        let reach = -(-TAU * w.bandwidth * horizon).exp_m1();
        let (mut lo, mut hi) = ([0.0; CABLES], [0.0; CABLES]);
        for i in 0..CABLES {
            let (omega, tau) = (d.speed[i], d.torque[i]);
            let cap = w.torque_max.min(w.power_max / omega.abs().max(1e-300));
            let hold = |c: f64| (tau + reach * (c - tau) - b * omega) / r;
            lo[i] = hold(-cap);
            hi[i] = hold(cap);
        }
        (lo, hi)
    }

    /// The drives' rates in state `d` with the law's tensions `demand` (clipped here to the
    /// band), the carried tensions `t` and the cables' length rates `rate`: the rate of every
    /// state word, and what acts.
    pub fn rates(
        &self,
        d: &Drives,
        demand: &Vector12,
        t: &Vector12,
        rate: &[f64; CABLES],
    ) -> (Drives, DriveReading) {
        let w = &self.winch;
        let (r, j, b) = (w.drum_radius, w.inertia, w.friction);
        let wb = TAU * w.bandwidth;
        let w_max = w.speed_max / r;
        let mut dd = Drives::zeros();
        let mut reading = DriveReading {
            torque: [0.0; CABLES],
            limit: [0; CABLES],
        };
        for i in 0..CABLES {
            let g = &self.gains[i];
            let omega = d.speed[i];
            let t_d = demand[i].clamp(self.band.0, self.band.1);
            let err = t_d - t[i];
            // the drum speed at which the stretch holds: dl/dt = dL/dt
            let w_follow = -rate[i] / r;
            let cmd = r * t_d
                + b * omega
                + j * g.speed * (w_follow - omega)
                + r * (g.tension * err + g.integral * d.integral[i]);
            // the torque that acts: the lag's state within the torque and power limits
            let cap = w.torque_max.min(w.power_max / omega.abs().max(1e-300));
            let tau = d.torque[i].clamp(-cap, cap);
            let mut limit = 0u8;
            if d.torque[i].abs() >= w.torque_max {
                limit |= LIMIT_TORQUE;
            }
            if d.torque[i].abs() >= cap && cap < w.torque_max {
                limit |= LIMIT_POWER;
            }
            // the speed governor: the command that keeps |w| <= w_max, the drum's acceleration
            // toward the limit at a quarter of the bandwidth, so that through the torque lag
            // the speed settles on the limit without overshoot (u'' + w_b u' + w_b^2 / 4 u = 0
            // for u = w - w_max: critically damped)
            let base = r * t[i] + b * omega;
            let kg = 0.25 * wb;
            let (lo, hi) = (
                base + j * kg * (-w_max - omega),
                base + j * kg * (w_max - omega),
            );
            let mut c = cmd;
            if c > hi {
                c = hi;
                limit |= LIMIT_SPEED;
            } else if c < lo {
                c = lo;
                limit |= LIMIT_SPEED;
            }
            if omega.abs() > w_max {
                limit |= LIMIT_SPEED;
            }
            if c.abs() > cap {
                limit |= if cap < w.torque_max {
                    LIMIT_POWER
                } else {
                    LIMIT_TORQUE
                };
                c = c.clamp(-cap, cap);
            }
            dd.payout[i] = -r * omega;
            dd.speed[i] = (tau - r * t[i] - b * omega) / j;
            dd.torque[i] = wb * (c - d.torque[i]);
            dd.integral[i] = if limit == 0 { err } else { 0.0 };
            let p = tau * omega;
            if p > 0.0 {
                dd.energy += p;
            } else {
                dd.regenerated -= p;
            }
            reading.torque[i] = tau;
            reading.limit[i] = limit;
        }
        if reading.limit.iter().any(|&l| l != 0) {
            dd.limit_time = 1.0;
        }
        (dd, reading)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Drives that follow their cables at the start keep each stretch: the payout's rate
    /// -r w is the cable's length rate, and the motor holds the tension plus the friction.
    #[test]
    fn following_drives_keep_the_stretch() {
        let mut loads = CableLoads {
            length: [10.0; CABLES],
            length_rate: [0.0; CABLES],
            rotator_force: nalgebra::Vector3::zeros(),
            rotator_moment: nalgebra::Vector3::zeros(),
        };
        for i in 0..CABLES {
            loads.length_rate[i] = 0.1 * i as f64 - 0.5;
        }
        let t = Vector12::from_fn(|i, _| 1e4 + 1e3 * i as f64);
        let (ea, r, b) = (1e8, 0.5, 10.0);
        let d = Drives::following(&loads, &t, ea, r, b);
        let still = Drives::holding(&loads.length, &t, ea, r);
        for i in 0..CABLES {
            assert_eq!(d.payout[i], still.payout[i]);
            assert!((-r * d.speed[i] - loads.length_rate[i]).abs() < 1e-15);
            assert!((d.torque[i] - (r * t[i] + b * d.speed[i])).abs() < 1e-9);
        }
    }

    #[test]
    fn a_slack_cable_carries_nothing_and_a_taut_one_its_spring_force() {
        assert_eq!(elastic_tension(10.0, 9.999, 1.0, 1e6, 10.0), 0.0);
        assert_eq!(elastic_tension(10.0, 10.0, 1.0, 1e6, 10.0), 0.0);
        let t = elastic_tension(10.0, 10.001, 0.0, 1e6, 10.0);
        assert!((t - 100.0).abs() < 1e-9, "{t}");
        // compression by damping is cut at zero
        assert_eq!(elastic_tension(10.0, 10.001, -1e3, 1e6, 10.0), 0.0);
    }

    #[test]
    fn the_unstretched_length_carries_the_tension() {
        let l = unstretched_length(8.0, 900.0, 2.6e6);
        let t = elastic_tension(l, 8.0, 0.0, 2.6e6, 0.0);
        assert!((t - 900.0).abs() < 1e-6, "{t}");
    }

    /// The tension error's integral grows by the error while a drive is within its limits and
    /// stands still while it is at one (no wind-up): cable 1 free, cable 2 at its torque limit,
    /// cable 3 over its speed limit.
    #[test]
    fn the_tension_integral_runs_within_the_limits_and_stands_at_them() {
        let cable = CableConfig {
            model: CableModel::Elastic,
            ea: 1e8,
            damping_ratio: DEFAULT_DAMPING_RATIO,
        };
        let winch = WinchConfig {
            model: WinchModel::Drive,
            drum_radius: 0.5,
            inertia: 50.0,
            friction: 10.0,
            bandwidth: 10.0,
            torque_max: 4.0e4,
            speed_max: 2.0,
            power_max: 1e9,
            ..WinchConfig::default()
        };
        let t0 = Vector12::repeat(1e4);
        let set = DriveSet::new(cable, winch, &t0, &[10.0; CABLES], 9.81, (100.0, 7.9e4));
        let mut d = Drives::zeros();
        d.torque = [0.5 * 1e4; CABLES];
        d.torque[1] = 4.0e4; // at its torque limit
        d.speed[2] = -2.0 * 2.0 / 0.5; // paying out at twice the line speed limit
        let demand = Vector12::repeat(1.2e4);
        let carried = Vector12::repeat(1e4);
        let (dd, reading) = set.rates(&d, &demand, &carried, &[0.0; CABLES]);
        assert_eq!(reading.limit[0], 0);
        assert_eq!(dd.integral[0], 2e3, "the error, 12 kN less 10 kN");
        assert_ne!(reading.limit[1] & LIMIT_TORQUE, 0, "{:?}", reading.limit);
        assert_ne!(reading.limit[2] & LIMIT_SPEED, 0, "{:?}", reading.limit);
        assert_eq!((dd.integral[1], dd.integral[2]), (0.0, 0.0));
    }

    #[test]
    fn words_round_trip() {
        let mut d = Drives::zeros();
        d.payout[3] = 1.5;
        d.speed[11] = -2.0;
        d.torque[0] = 7.0;
        d.integral[5] = 0.25;
        d.energy = 3.0;
        d.regenerated = 4.0;
        d.limit_time = 0.5;
        assert_eq!(Drives::from_words(&d.words()), d);
    }
}
