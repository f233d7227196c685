//! The stages of the error-controlled loop ([`super::adaptive`]): explicit, or linearly implicit
//! in the platforms' velocities and the drum speeds (a Rosenbrock-W method,
//! [`super::solver::ROS34PW2`]).
//!
//! With elastic cables on drives the cables' damping makes the light spreader's rotation stiff:
//! on the lab preset the plant's Jacobian has real eigenvalues of -4092, -2908 and -704 per
//! second (the spreader's roll, pitch and yaw rates, overdamped by the twelve dashpots), where
//! the drives and the bounce mode are below 400. An explicit pair is held at its stability
//! limit there (BS 3(2): steps of 0.5 ms, one in six rejected). The W-method solves each
//! stage with W = the dashpots' Jacobian of the accelerations in the twelve velocities and the
//! twelve drum speeds, in closed form ([`VelocityW::at`], once per call), which lifts that
//! limit; the rest of the closed loop (the law, the drives' torques, the positions) is treated
//! explicitly by the same formula, and any W keeps the method's order.

use super::solver::{RosenbrockW, ROS34PW2};
use super::{LoopRate, Simulation};
use crate::plant::kinematics::Matrix12;
use crate::plant::kinematics::CABLES;
use crate::plant::winch::Drives;
use crate::plant::PlantState;
#[cfg(test)]
use crate::plant::StateVector;
use crate::plant::VELOCITIES as VELOCITY;
use crate::rotator::RotatorFrame;
use nalgebra::{SMatrix, SVector, LU, U12};

/// How the loop turns a stage's derivatives (the plant's, the actuators' `A`) into its
/// increment rates.
pub(super) trait StageSolve<A>: Sized {
    /// The stages of a call that starts at the plant's state `y`, the actuators' state `act`
    /// and the rotator's frame `frame`.
    fn begin(sim: &Simulation, y: &PlantState, act: &A, frame: &RotatorFrame) -> Self;
    /// Whether the last stage's input is the new state (first same as last: its derivative
    /// starts the next step, and its command is the outputs').
    const FSAL: bool;
    /// Sets the step size of the stages to come.
    fn prepare(&mut self, dt: f64);
    /// Turns stage `i`'s rates `d` into the stage's increment rates, given the earlier stages'
    /// `k` (explicit: unchanged).
    fn stage(&self, i: usize, d: &mut LoopRate<A>, k: &[LoopRate<A>]);
    /// The solution's weights (only read when not [`Self::FSAL`]).
    fn weights(&self) -> &[f64];
    /// The weights of the tallies, a rule of positive weights (only read when not
    /// [`Self::FSAL`]).
    fn tally_weights(&self) -> &[f64];
}

/// An explicit embedded pair: stages are the derivatives.
pub(super) struct Explicit;

impl<A> StageSolve<A> for Explicit {
    #[inline(always)]
    fn begin(_: &Simulation, _: &PlantState, _: &A, _: &RotatorFrame) -> Self {
        Explicit
    }
    const FSAL: bool = true;
    #[inline(always)]
    fn prepare(&mut self, _: f64) {}
    #[inline(always)]
    fn stage(&self, _: usize, _: &mut LoopRate<A>, _: &[LoopRate<A>]) {}
    #[inline(always)]
    fn weights(&self) -> &[f64] {
        &[]
    }
    #[inline(always)]
    fn tally_weights(&self) -> &[f64] {
        &[]
    }
}

/// A Rosenbrock-W method linearly implicit in the platforms' velocities and the drum speeds,
/// which the cables' dashpots couple.
///
/// W is kept in its factors ([`Self::at`]) and never formed: W v costs twelve dot products,
/// and I - h W (h = gamma dt) is solved through its Schur complement on the twelve velocities,
/// the drums' block being diagonal.
pub(super) struct VelocityW {
    method: &'static RosenbrockW,
    /// g_i, the gradient of cable i's length rate in the velocities nu (column i).
    g: SMatrix<f64, 12, CABLES>,
    /// M^-1, diagonal.
    m_inv: SVector<f64, 12>,
    /// The dashpots c_i (0 on a cable that carries nothing).
    c: [f64; CABLES],
    /// The drum radius r, and a drum's dw'/dT (-r / J) and dw'/dw (-b / J).
    r: f64,
    per_tension: f64,
    per_speed: f64,
    /// The step size the factors are for, the diagonal of the drums' block of I - h W, and the
    /// LU factors of the Schur complement (`None`: this step's stages are explicit).
    dt: f64,
    s: [f64; CABLES],
    lu: Option<LU<f64, U12, U12>>,
}

impl VelocityW {
    /// The method with W at the plant's state `y`, the drives' state `d` and the rotator's
    /// frame `frame`: the dashpots' share of d(accelerations)/d(velocities), exactly. With g_i
    /// the gradient of cable i's length rate in the bodies' velocities nu
    /// ([`crate::plant::Plant::rate_gradients`]), M the bodies' mass matrix, c_i the cable's
    /// dashpot, r, J and b the drum's radius, inertia and friction, and a tension T_i that acts
    /// as -g_i T_i on the bodies and as -r T_i on drum i, whose speed w_i hauls in at r w_i:
    ///
    /// - d(nu')/d(nu) = -M^-1 sum_i c_i g_i g_i^T,
    /// - d(nu')/d(w_i) = -M^-1 g_i c_i r,
    /// - d(w_i')/d(nu) = -(r c_i / J) g_i^T,
    /// - d(w_i')/d(w_i) = -(r^2 c_i + b) / J.
    ///
    /// Left out, as a W-method allows: the gyroscopic terms, the springs' change with the
    /// geometry and the torque lag (treated explicitly).
    pub(super) fn at(
        method: &'static RosenbrockW,
        sim: &Simulation,
        y: &PlantState,
        d: &Drives,
        frame: &RotatorFrame,
    ) -> Self {
        let (lengths, rates, g) = sim.plant.rate_gradients(y, frame);
        let set = sim.drive_set();
        let w = &sim.params.winch;
        Self {
            method,
            g,
            m_inv: sim.plant.inverse_mass(),
            c: std::array::from_fn(|i| set.dashpot(i, d, lengths[i], rates[i])),
            r: w.drum_radius,
            // the drum's balance J w' = tau - r T - b w
            per_tension: -w.drum_radius / w.inertia,
            per_speed: -w.friction / w.inertia,
            dt: f64::NAN,
            s: [1.0; CABLES],
            lu: None,
        }
    }

    /// W v, for v = (the velocities' part, the drums' part).
    fn times(
        &self,
        v1: &SVector<f64, 12>,
        v2: &[f64; CABLES],
    ) -> (SVector<f64, 12>, [f64; CABLES]) {
        let mut sum = SVector::<f64, 12>::zeros();
        let mut w2 = [0.0; CABLES];
        for i in 0..CABLES {
            let sigma = self.g.column(i).dot(v1);
            w2[i] = self.per_tension * self.c[i] * sigma
                + (self.per_speed + self.per_tension * self.r * self.c[i]) * v2[i];
            sum += self.g.column(i) * (self.c[i] * (sigma + self.r * v2[i]));
        }
        (-self.m_inv.component_mul(&sum), w2)
    }
}

#[allow(clippy::needless_range_loop)] // one index names a cable in several arrays
impl StageSolve<Drives> for VelocityW {
    /// W at the call's start ([`Self::at`]), for [`ROS34PW2`].
    fn begin(sim: &Simulation, y: &PlantState, d: &Drives, frame: &RotatorFrame) -> Self {
        Self::at(&ROS34PW2, sim, y, d, frame)
    }
    const FSAL: bool = false;

    /// Factors I - h W, h = dt gamma, through its Schur complement on the velocities: with
    /// the drums' diagonal block S_i = 1 - h (dw'/dw + dw'/dT r c_i), it is I + M^-1 sum_i
    /// beta_i g_i g_i^T with beta_i = h c_i + h^2 r (dw'/dT) c_i^2 / S_i, positive for a
    /// dashpot, so that the complement is regular for any step; were it not, the step's
    /// stages are explicit (W = 0 for the whole step, which keeps the order) and the error
    /// control judges it.
    fn prepare(&mut self, dt: f64) {
        if dt == self.dt {
            return;
        }
        let h = dt * self.method.gamma_diag;
        let mut k = Matrix12::zeros();
        for i in 0..CABLES {
            let c = self.c[i];
            self.s[i] = 1.0 - h * (self.per_speed + self.per_tension * self.r * c);
            if c != 0.0 {
                let beta = h * c + h * h * self.r * self.per_tension * c * c / self.s[i];
                let gi = self.g.column(i);
                k.ger(beta, &gi, &gi, 1.0);
            }
        }
        for row in 0..12 {
            k.row_mut(row).scale_mut(self.m_inv[row]);
        }
        k += Matrix12::identity();
        self.lu = Some(k.lu()).filter(|lu| lu.is_invertible());
        self.dt = dt;
    }

    /// Solves (I - h W) x = f + dt W sum_j gamma_ij k_j for the velocities' and drums' part
    /// of stage `i`.
    fn stage(&self, i: usize, rates: &mut LoopRate<Drives>, k: &[LoopRate<Drives>]) {
        let Some(lu) = self.lu.as_ref() else {
            return;
        };
        let (d, dd) = (&mut rates.plant, &mut rates.actuators);
        let gamma = &self.method.gamma[i];
        let mut g1 = SVector::<f64, 12>::zeros();
        let mut g2 = [0.0; CABLES];
        for (j, kj) in k.iter().enumerate() {
            let (kj, kdj) = (&kj.plant, &kj.actuators);
            if gamma[j] != 0.0 {
                for (r, &v) in VELOCITY.iter().enumerate() {
                    g1[r] += gamma[j] * kj[v];
                }
                for c in 0..CABLES {
                    g2[c] += gamma[j] * kdj.speed[c];
                }
            }
        }
        let (mut b1, mut b2) = self.times(&g1, &g2);
        b1 *= self.dt;
        for (r, &v) in VELOCITY.iter().enumerate() {
            b1[r] += d[v];
        }
        for c in 0..CABLES {
            b2[c] = b2[c] * self.dt + dd.speed[c];
        }
        // the Schur complement's right-hand side: b1 - Q S^-1 b2, Q's column i being
        // h M^-1 g_i c_i r
        let h = self.dt * self.method.gamma_diag;
        let mut q = SVector::<f64, 12>::zeros();
        for c in 0..CABLES {
            q += self.g.column(c) * (h * self.c[c] * self.r * b2[c] / self.s[c]);
        }
        let rhs = b1 - self.m_inv.component_mul(&q);
        if let Some(x1) = lu.solve(&rhs) {
            for (r, &v) in VELOCITY.iter().enumerate() {
                d[v] = x1[r];
            }
            // x2 = S^-1 (b2 - R x1), R's row i being -h (dw'/dT) c_i g_i^T
            for c in 0..CABLES {
                let sigma = self.g.column(c).dot(&x1);
                dd.speed[c] = (b2[c] + h * self.per_tension * self.c[c] * sigma) / self.s[c];
            }
        }
    }

    fn weights(&self) -> &[f64] {
        &self.method.b
    }

    fn tally_weights(&self) -> &[f64] {
        &self.method.tally
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The implicit unknowns: the platforms' twelve velocities and the twelve drum speeds.
    const N: usize = 12 + CABLES;
    type MatrixN = SMatrix<f64, N, N>;
    type VectorN = SVector<f64, N>;

    /// W as a matrix (the tests compare it with finite differences).
    fn dense(lin: &VelocityW) -> MatrixN {
        let mut w = MatrixN::zeros();
        for col in 0..N {
            let mut v1 = SVector::<f64, 12>::zeros();
            let mut v2 = [0.0; CABLES];
            if col < 12 {
                v1[col] = 1.0;
            } else {
                v2[col - 12] = 1.0;
            }
            let (a, b) = lin.times(&v1, &v2);
            for r in 0..12 {
                w[(r, col)] = a[r];
                w[(12 + r, col)] = b[r];
            }
        }
        w
    }
    use crate::rotator::RotatorMotion;
    use crate::runner::scenario::Scenario;

    /// The accelerations W differentiates (the bodies' and the drums'), from the closed loop's
    /// own derivative with a demand of zero.
    fn accelerations(
        sim: &Simulation,
        y: &PlantState,
        d: &Drives,
        frame: &RotatorFrame,
    ) -> VectorN {
        let set = sim.drive_set();
        let (dx, t, rate) = sim
            .plant
            .derivative_elastic(y, frame, |i, l, r| set.tension(i, d, l, r));
        let (rates, _) = set.rates(d, &crate::plant::kinematics::Vector12::zeros(), &t, &rate);
        VectorN::from_fn(|r, _| {
            if r < 12 {
                dx[VELOCITY[r]]
            } else {
                rates.speed[r - 12]
            }
        })
    }

    /// The exact dashpot Jacobian against forward differences of the plant and the drums, on
    /// both presets, away from rest (the bodies turned and moving, the drums running): they
    /// agree to the terms W leaves out (the gyroscopic ones, a few parts in a thousand of the
    /// largest entry here).
    #[test]
    #[allow(clippy::needless_range_loop)] // one index names a column in several arrays
    fn the_dashpots_jacobian_matches_finite_differences() {
        for preset in ["winch-lab", "container"] {
            let s = Scenario::load(preset).unwrap();
            let sim =
                Simulation::new(s.params, 0.0, &RotatorMotion::at_rest(), &s.targets).unwrap();
            let mut y = sim.state.plant;
            for (n, &v) in VELOCITY.iter().enumerate() {
                y.x[v] += 0.05 * (n as f64 - 5.5) / 5.5;
            }
            let mut d = sim.state.actuators;
            for i in 0..CABLES {
                d.speed[i] += 0.1 * (i as f64 - 5.5) / 5.5;
            }
            let frame = RotatorFrame::new(&RotatorMotion::at_rest());
            let w = VelocityW::at(&super::super::solver::ROS34PW2, &sim, &y, &d, &frame);
            let w = dense(&w);
            let a0 = accelerations(&sim, &y, &d, &frame);
            let mut fd = MatrixN::zeros();
            for c in 0..N {
                let (mut yc, mut dc) = (y, d);
                let delta = 1e-7;
                if c < 12 {
                    yc.x[VELOCITY[c]] += delta;
                } else {
                    dc.speed[c - 12] += delta;
                }
                fd.set_column(c, &((accelerations(&sim, &yc, &dc, &frame) - a0) / delta));
            }
            // the Schur complement's solve against the dense one, for a first stage (x = (I -
            // h W)^-1 f) at a step of 2 ms
            let mut lin = VelocityW::at(&super::super::solver::ROS34PW2, &sim, &y, &d, &frame);
            lin.prepare(0.002);
            let mut rates = LoopRate {
                plant: StateVector::zeros(),
                memory: sim.state.memory,
                actuators: Drives::zeros(),
            };
            let (f, fd_) = (&mut rates.plant, &mut rates.actuators);
            let mut rhs = VectorN::zeros();
            for (n, &v) in VELOCITY.iter().enumerate() {
                f[v] = (n as f64 - 3.3).sin();
                rhs[n] = f[v];
            }
            for c in 0..CABLES {
                fd_.speed[c] = (c as f64 * 0.7).cos();
                rhs[12 + c] = fd_.speed[c];
            }
            lin.stage(0, &mut rates, &[]);
            let (f, fd_) = (&rates.plant, &rates.actuators);
            let h = 0.002 * lin.method.gamma_diag;
            let x = (MatrixN::identity() - w * h).lu().solve(&rhs).unwrap();
            for n in 0..N {
                let got = if n < 12 {
                    f[VELOCITY[n]]
                } else {
                    fd_.speed[n - 12]
                };
                assert!(
                    (got - x[n]).abs() < 1e-9 * x.amax(),
                    "{preset}: solve {n}: {got} vs {}",
                    x[n]
                );
            }
            let scale = fd.amax();
            let diff = (w - fd).amax();
            assert!(scale > 100.0, "{preset}: the dashpots are stiff ({scale})");
            assert!(diff < 5e-3 * scale, "{preset}: W off by {diff} of {scale}");
        }
    }
}
