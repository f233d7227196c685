//! Ship motion: the sum of the wave components filtered by the RAOs, or prescribed sinusoids.

use super::synthesis::{phase_at, Term, WaveSynthesis};
use super::{check, Dof, SeaError, SeaState, ShipResponse, WaveSpectrum};
use crate::rotator::{RotatorFrame, RotatorMotion, RotatorTrajectory, SinusoidalMotion};
use nalgebra::{Complex, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Standard gravity (m/s^2), as in the rest of the crate: the deep-water dispersion k = omega^2 / g.
const G: f64 = 9.81;

/// `[sine.north.FIELD, sine.east.FIELD, ..., sine.yaw.FIELD]` as static strings: the names of
/// the ShipMotion FMU's sinusoid parameters.
macro_rules! axis_names {
    ($field:literal) => {
        [
            concat!("sine.north.", $field),
            concat!("sine.east.", $field),
            concat!("sine.down.", $field),
            concat!("sine.roll.", $field),
            concat!("sine.pitch.", $field),
            concat!("sine.yaw.", $field),
        ]
    };
}

/// Simpson intervals per frequency bin when integrating the bin's wave energy.
const BIN_QUADRATURE: usize = 16;
/// Simpson intervals of the theoretical variance integrals over the whole band.
const BAND_QUADRATURE: usize = 40_000;

/// One regular wave and the ship's response to it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaveComponent {
    /// Angular frequency omega_i (rad/s).
    pub omega: f64,
    /// Phase eps_i (rad) of the wave elevation a_i cos(omega_i t + eps_i).
    pub phase: f64,
    /// Wave amplitude a_i (m).
    pub amplitude: f64,
    /// Complex amplitude of the upward heave (m): H3(omega_i) a_i.
    pub heave: Complex<f64>,
    /// Complex amplitude of roll (rad): H4(omega_i) a_i.
    pub roll: Complex<f64>,
    /// Complex amplitude of pitch (rad): H5(omega_i) a_i.
    pub pitch: Complex<f64>,
}

#[derive(Debug, Clone, PartialEq)]
enum Source {
    Waves {
        sea: SeaState,
        response: ShipResponse,
        spectrum: WaveSpectrum,
        components: Vec<WaveComponent>,
        synthesis: WaveSynthesis,
    },
    Sinusoids(SinusoidalMotion),
}

/// The 6-DOF motion of a point on a ship, as a [`RotatorTrajectory`].
///
/// The ship's reference point (where the RAOs apply, e.g. the centre of flotation) rests at
/// the origin of N with the bow to the north. The tracked point sits at `point` in ship axes
/// (x forward, y starboard, z down) from it; its position, velocity and acceleration include
/// the lever arm exactly (p = p0 + R r, v = v0 + R (omega x r),
/// a = a0 + R (alpha x r + omega x (omega x r))). The attitude is that of the ship.
#[derive(Debug, Clone, PartialEq)]
pub struct ShipMotion {
    source: Source,
    point: Vector3<f64>,
    placement: Placement,
}

/// Where a ship lies in the sea: its reference point's mean position in N and its heading.
///
/// The crane ship is at the origin with its bow to the north ([`Placement::default`]); a
/// second ship alongside is placed relative to it. The sea state's wave heading is relative to
/// the crane ship's bow, so a ship with heading psi meets the waves from `heading - psi` off
/// its own bow, and a wave component's phase at its position (north x, east y) is
/// eps + k (x cos beta + y sin beta), k = omega^2 / g (deep water), from the surface
/// eta = a cos(omega t + k (x cos beta + y sin beta) + eps) (`core/src/sea/rao.rs`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Placement {
    /// North of the crane ship's reference point (m).
    pub north: f64,
    /// East of it (m).
    pub east: f64,
    /// Direction of the bow from north, positive towards east (rad): the ship's mean yaw.
    pub heading: f64,
}

impl ShipMotion {
    /// The ship's motion in a sea state.
    ///
    /// The band [lo, hi] of [`SeaState::frequency_range`] is cut into `components` bins of equal
    /// width. Component i gets the frequency omega_i = lo + (i + u_i) d_omega with u_i uniform in
    /// [0, 1) (a frequency anywhere inside its bin), the amplitude a_i = sqrt(2 E_i) with E_i
    /// the spectrum's energy in the bin (so the wave variance is the band's m0 exactly), and a
    /// phase eps_i uniform in [0, 2 pi). u_i and eps_i are drawn in that order from
    /// `ChaCha8Rng::seed_from_u64(seed)`, which yields the same numbers on every platform.
    ///
    /// Why equal bins with jitter: equal bins resolve the RAOs evenly across the band, in
    /// particular the narrow roll resonance (half-power width 2 zeta4 omega4, about 0.09 rad/s),
    /// which lies off the spectral peak and which equal-energy bins (fine at the peak, coarse
    /// elsewhere) would cover with one or two components. Exactly equal spacing would make the
    /// record repeat after 2 pi / d_omega (about 6.5 minutes for sea state 4 with 200
    /// components); the random position inside each bin makes the frequencies incommensurate,
    /// so a 3-hour record does not repeat.
    pub fn new(sea: &SeaState, response: &ShipResponse) -> Result<Self, SeaError> {
        Self::placed(sea, response, Placement::default())
    }

    /// A ship at `at` in the same sea as [`Self::new`]'s (the same components, frequencies and
    /// amplitudes): its RAOs see the waves from `sea.heading - at.heading`, every phase is
    /// taken at its position ([`Placement`]), and its pose carries the mean position and
    /// heading. `placed(sea, response, Placement::default())` is `new(sea, response)`.
    /// Errors when a placement value is not finite.
    pub fn placed(
        sea: &SeaState,
        response: &ShipResponse,
        at: Placement,
    ) -> Result<Self, SeaError> {
        check(
            "receiver.north",
            at.north,
            at.north.is_finite(),
            "finite (m)",
        )?;
        check("receiver.east", at.east, at.east.is_finite(), "finite (m)")?;
        check(
            "receiver.heading",
            at.heading,
            at.heading.is_finite(),
            "finite (rad)",
        )?;
        let spectrum = WaveSpectrum::new(sea)?;
        response.validate()?;
        let (lo, hi) = sea.frequency_range();
        let n = sea.components;
        let width = (hi - lo) / n as f64;
        let mut rng = ChaCha8Rng::seed_from_u64(sea.seed);
        let mut components = Vec::with_capacity(n);
        for i in 0..n {
            let u: f64 = rng.random();
            let phase = std::f64::consts::TAU * rng.random::<f64>();
            let bin_lo = lo + width * i as f64;
            let omega = bin_lo + u * width;
            let energy = spectrum.integrate(bin_lo, bin_lo + width, BIN_QUADRATURE, |_| 1.0);
            let amplitude = (2.0 * energy).sqrt();
            let k = omega * omega / G;
            let phase = if at == Placement::default() {
                phase
            } else {
                (phase + k * (at.north * sea.heading.cos() + at.east * sea.heading.sin()))
                    .rem_euclid(std::f64::consts::TAU)
            };
            let beta = sea.heading - at.heading;
            components.push(WaveComponent {
                omega,
                phase,
                amplitude,
                heave: response.rao(Dof::Heave, omega, beta) * amplitude,
                roll: response.rao(Dof::Roll, omega, beta) * amplitude,
                pitch: response.rao(Dof::Pitch, omega, beta) * amplitude,
            });
        }
        Ok(Self {
            source: Source::Waves {
                sea: sea.clone(),
                response: response.clone(),
                spectrum,
                synthesis: WaveSynthesis::new(&terms(&components)),
                components,
            },
            point: Vector3::zeros(),
            placement: at,
        })
    }

    /// A ship that follows prescribed sinusoids per axis (north, east, down, roll, pitch, yaw)
    /// instead of waves. Errors when an amplitude, frequency, phase or offset is not finite.
    pub fn sinusoidal(motion: SinusoidalMotion) -> Result<Self, SeaError> {
        const OFFSET: [&str; 6] = axis_names!("offset");
        const AMPLITUDE: [&str; 6] = axis_names!("amplitude");
        const OMEGA: [&str; 6] = axis_names!("omega");
        const PHASE: [&str; 6] = axis_names!("phase");
        for axis in 0..6 {
            let offset = motion.offset[axis];
            check(OFFSET[axis], offset, offset.is_finite(), "finite")?;
            for s in &motion.axes[axis] {
                check(
                    AMPLITUDE[axis],
                    s.amplitude,
                    s.amplitude.is_finite(),
                    "finite",
                )?;
                check(OMEGA[axis], s.omega, s.omega.is_finite(), "finite (rad/s)")?;
                check(PHASE[axis], s.phase, s.phase.is_finite(), "finite (rad)")?;
            }
        }
        Ok(Self {
            source: Source::Sinusoids(motion),
            point: Vector3::zeros(),
            placement: Placement::default(),
        })
    }

    /// The paper's Sec. 4 motion: heave z_A = 1 m sin(0.5 pi t), nothing else
    /// ([`SinusoidalMotion::paper_heave`]).
    pub fn paper_heave() -> Self {
        Self {
            source: Source::Sinusoids(SinusoidalMotion::paper_heave()),
            point: Vector3::zeros(),
            placement: Placement::default(),
        }
    }

    /// The same ship motion, tracked at `point` (m, ship axes x forward, y starboard, z down,
    /// from the reference point). Errors when a coordinate is not finite.
    pub fn with_point(mut self, point: Vector3<f64>) -> Result<Self, SeaError> {
        check("ship.point.x", point.x, point.x.is_finite(), "finite (m)")?;
        check("ship.point.y", point.y, point.y.is_finite(), "finite (m)")?;
        check("ship.point.z", point.z, point.z.is_finite(), "finite (m)")?;
        self.point = point;
        Ok(self)
    }

    /// The tracked point in ship axes (m).
    pub fn point(&self) -> Vector3<f64> {
        self.point
    }

    /// Where the ship lies ([`Placement`]; the origin for the crane ship).
    pub fn placement(&self) -> Placement {
        self.placement
    }

    /// The wave components (empty for sinusoidal motion).
    pub fn components(&self) -> &[WaveComponent] {
        match &self.source {
            Source::Waves { components, .. } => components,
            Source::Sinusoids(_) => &[],
        }
    }

    /// The sea state this motion was made from (`None` for sinusoidal motion).
    pub fn sea_state(&self) -> Option<&SeaState> {
        match &self.source {
            Source::Waves { sea, .. } => Some(sea),
            Source::Sinusoids(_) => None,
        }
    }

    /// Theoretical variance of `dof` at the reference point (m^2 or rad^2): for waves the
    /// integral of S(omega) |H(omega)|^2 over the components' band (the long-run variance the
    /// motion converges to, as the number of components grows), for sinusoids the sum of
    /// amplitude^2 / 2 of the axis (down, roll or pitch).
    pub fn variance(&self, dof: Dof) -> f64 {
        match &self.source {
            Source::Waves {
                sea,
                response,
                spectrum,
                ..
            } => {
                let (lo, hi) = sea.frequency_range();
                spectrum.integrate(lo, hi, BAND_QUADRATURE, |w| {
                    response.rao(dof, w, sea.heading).norm_sqr()
                })
            }
            Source::Sinusoids(m) => {
                let axis = match dof {
                    Dof::Heave => 2,
                    Dof::Roll => 3,
                    Dof::Pitch => 4,
                };
                m.axes[axis]
                    .iter()
                    .map(|s| 0.5 * s.amplitude * s.amplitude)
                    .sum()
            }
        }
    }

    /// Theoretical heave variance (m^2): [`Self::variance`] of [`Dof::Heave`].
    pub fn heave_variance(&self) -> f64 {
        self.variance(Dof::Heave)
    }

    /// Variance of `dof` of the discrete components, sum of |A_i|^2 / 2 (m^2 or rad^2): the
    /// value a long record converges to for this set of components.
    pub fn discrete_variance(&self, dof: Dof) -> f64 {
        match &self.source {
            Source::Waves { components, .. } => components
                .iter()
                .map(|c| {
                    0.5 * match dof {
                        Dof::Heave => c.heave.norm_sqr(),
                        Dof::Roll => c.roll.norm_sqr(),
                        Dof::Pitch => c.pitch.norm_sqr(),
                    }
                })
                .sum(),
            Source::Sinusoids(_) => self.variance(dof),
        }
    }

    /// Wave elevation (m, up) at the reference point (at its placement): sum of a_i cos(omega_i t + eps_i);
    /// 0 for sinusoidal motion.
    pub fn wave_elevation(&self, t: f64) -> f64 {
        self.components()
            .iter()
            .map(|c| c.amplitude * (c.omega * t + c.phase).cos())
            .sum()
    }

    /// The motion of the reference point at time `t` (s).
    ///
    /// Waves: the sum is band-limited, so on fixed windows of time (a few seconds, aligned to
    /// t = 0) a Chebyshev interpolant of degree 24 of each of the nine quantities (heave, roll,
    /// pitch, their rates and accelerations), built once per window from the exact sum at its
    /// Chebyshev points, reproduces it to rounding: it agrees with the plain sum
    /// [`Self::reference_at_direct`] within 1e-12 of each quantity's largest magnitude over 3
    /// hours (tests/sea.rs), costs a Clenshaw sum instead of the sines and cosines of every
    /// component, and gives the same bits at `t` whatever times were evaluated before (the
    /// last two windows are cached behind a lock, so the motion stays `Send + Sync`).
    pub fn reference_at(&self, t: f64) -> RotatorMotion {
        match &self.source {
            Source::Sinusoids(m) => m.at(t),
            Source::Waves { synthesis, .. } => self.placed_motion(wave_motion(synthesis.at(t))),
        }
    }

    /// [`Self::reference_at`] at the instants t0 + k dt, k < n, for a reader that samples on a
    /// grid only (`cablesim reach`): for waves the exact sums of [`Self::reference_at_direct`]
    /// there, carried from instant to instant by a complex product per component
    /// (`WaveSynthesis::sweep`: within 1e-13 of each quantity's largest magnitude of the
    /// exact sum over the first ten minutes, 1e-12 hours on, as the windows), with no window
    /// built. With `rates` false only the pose is summed: the rates and accelerations of
    /// heave, roll and pitch are NaN (sinusoidal motion has them all).
    pub fn reference_sweep(
        &self,
        t0: f64,
        dt: f64,
        n: usize,
        rates: bool,
    ) -> impl ExactSizeIterator<Item = RotatorMotion> + '_ {
        let mut waves = match &self.source {
            Source::Waves { synthesis, .. } => Some(synthesis.sweep(t0, dt, n, rates)),
            Source::Sinusoids(_) => None,
        };
        // the sweep yields one sum per instant, n of them
        (0..n).map(move |k| match waves.as_mut().and_then(Iterator::next) {
            Some(q) => self.placed_motion(wave_motion(q)),
            None => self.reference_at(t0 + k as f64 * dt),
        })
    }

    /// [`Self::at`] at the instants t0 + k dt, k < n, from [`Self::reference_sweep`] (rates
    /// included).
    pub fn sweep(
        &self,
        t0: f64,
        dt: f64,
        n: usize,
    ) -> impl ExactSizeIterator<Item = RotatorMotion> + '_ {
        self.reference_sweep(t0, dt, n, true)
            .map(|m| self.tracked(m))
    }

    /// The reference point's motion with the mean position and heading of the placement.
    fn placed_motion(&self, mut m: RotatorMotion) -> RotatorMotion {
        if self.placement != Placement::default() {
            m.position.x += self.placement.north;
            m.position.y += self.placement.east;
            m.attitude.z += self.placement.heading;
        }
        m
    }

    /// [`Self::reference_at`] summed component by component with the platform's sin_cos: the
    /// reference the fast synthesis is checked against. The phases omega_i t + eps_i are
    /// reduced modulo 2 pi with the rounding error of the product kept, so they are right to a
    /// few ulp of pi however long the record (in plain f64 they would be off by up to half an
    /// ulp of omega t, 2e-12 rad after 3 hours at 1.5 rad/s, a few 1e-13 of the motion).
    pub fn reference_at_direct(&self, t: f64) -> RotatorMotion {
        match &self.source {
            Source::Sinusoids(m) => m.at(t),
            Source::Waves { components, .. } => {
                // q(t) = Re[A e^{i theta}] = A.re cos(theta) - A.im sin(theta), theta = omega t + eps.
                let mut q = [[0.0; 3]; 3];
                for c in components {
                    let (s, co) = phase_at(c.omega, t, c.phase).sin_cos();
                    for (k, a) in [c.heave, c.roll, c.pitch].iter().enumerate() {
                        let x = a.re * co - a.im * s;
                        q[0][k] += x;
                        q[1][k] -= c.omega * (a.re * s + a.im * co);
                        q[2][k] -= c.omega * c.omega * x;
                    }
                }
                self.placed_motion(wave_motion(q))
            }
        }
    }

    /// The motion of the tracked point at time `t` (s): pose in N (north, east, down; zyx
    /// Euler roll, pitch, yaw), its exact first and second time derivatives.
    pub fn at(&self, t: f64) -> RotatorMotion {
        self.tracked(self.reference_at(t))
    }

    /// The tracked point's motion from the reference point's `m`: the lever arm.
    #[inline]
    fn tracked(&self, mut m: RotatorMotion) -> RotatorMotion {
        if self.point != Vector3::zeros() {
            let r = self.point;
            let RotatorFrame {
                rotation: rot,
                omega: w,
                alpha,
                ..
            } = RotatorFrame::new(&m);
            m.position += rot * r;
            m.velocity += rot * w.cross(&r);
            m.acceleration += rot * (alpha.cross(&r) + w.cross(&w.cross(&r)));
        }
        m
    }
}

/// A design sea motion from a record's components: per axis north, east, down, roll, pitch,
/// yaw, an amplitude and an angular frequency ([`ShipMotion::design_sea`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DesignSea {
    /// Amplitudes (m, m, m, rad, rad, rad).
    pub amplitude: [f64; 6],
    /// Angular frequencies (rad/s).
    pub frequency: [f64; 6],
}

impl ShipMotion {
    /// The design sea motion of the tracked point, from the components of this record.
    ///
    /// Each axis of the point's motion (north, east, down at the lever arm, linearised:
    /// (0, 0, -heave) + (roll, pitch, 0) x point; roll; pitch; yaw, which the RAOs leave at
    /// rest) is a sum of components with complex amplitudes c_i at omega_i. With the spectral
    /// moments m_n = sum omega_i^n |c_i|^2 / 2, the amplitude is the significant amplitude
    /// 2 sqrt(m0) and the frequency (m4 / m0)^(1/4): A omega^2 is then exactly the significant
    /// amplitude 2 sqrt(m4) of the axis's acceleration, which is what the disturbance bound of
    /// Eq. 35 sums, and A omega is at least the velocity's 2 sqrt(m2) (m2^2 <= m0 m4). An axis
    /// that does not move gets 0 and 0, and so does every axis of sinusoidal motion (no
    /// components: give its design sea as parameters).
    pub fn design_sea(&self) -> DesignSea {
        let mut m0 = [0.0; 6];
        let mut m4 = [0.0; 6];
        let r = self.point;
        for c in self.components() {
            // complex amplitudes of north, east, down, roll, pitch, yaw at the point
            let axes = [
                c.pitch * r.z,
                -c.roll * r.z,
                -c.heave + c.roll * r.y - c.pitch * r.x,
                c.roll,
                c.pitch,
                Complex::new(0.0, 0.0),
            ];
            let w4 = c.omega.powi(4);
            for (k, a) in axes.iter().enumerate() {
                let e = 0.5 * a.norm_sqr();
                m0[k] += e;
                m4[k] += w4 * e;
            }
        }
        let mut d = DesignSea {
            amplitude: [0.0; 6],
            frequency: [0.0; 6],
        };
        for k in 0..6 {
            if m0[k] > 0.0 {
                d.amplitude[k] = 2.0 * m0[k].sqrt();
                d.frequency[k] = (m4[k] / m0[k]).sqrt().sqrt();
            }
        }
        d
    }
}

/// The components as the synthesis's terms (heave up, roll, pitch).
fn terms(components: &[WaveComponent]) -> Vec<Term> {
    components
        .iter()
        .map(|c| Term {
            omega: c.omega,
            phase: c.phase,
            amplitude: [c.heave, c.roll, c.pitch],
        })
        .collect()
}

/// Heave (up), roll, pitch with their rates and accelerations as the reference point's motion.
fn wave_motion([q, qd, qdd]: [[f64; 3]; 3]) -> RotatorMotion {
    RotatorMotion {
        position: Vector3::new(0.0, 0.0, -q[0]),
        attitude: Vector3::new(q[1], q[2], 0.0),
        velocity: Vector3::new(0.0, 0.0, -qd[0]),
        attitude_rate: Vector3::new(qd[1], qd[2], 0.0),
        acceleration: Vector3::new(0.0, 0.0, -qdd[0]),
        attitude_acc: Vector3::new(qdd[1], qdd[2], 0.0),
    }
}

impl RotatorTrajectory for ShipMotion {
    fn at(&self, t: f64) -> RotatorMotion {
        ShipMotion::at(self, t)
    }
}
