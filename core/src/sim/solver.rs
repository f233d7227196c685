//! The embedded Runge-Kutta pairs of the error-controlled methods, and their step-size control.
//!
//! Both pairs are explicit, with the first stage same as the last (FSAL): the last stage is the
//! derivative at the new state, which is the next step's first stage and, at the end of a
//! communication step, the basis of the outputs. So an accepted step costs `stages - 1`
//! evaluations of the closed loop.

/// The most stages of a tableau here (Dormand-Prince).
pub(crate) const MAX_STAGES: usize = 7;

/// The smallest step an error-controlled method takes (s). Steps at this floor are accepted
/// even when their error estimate is above the tolerance (`sgn` switching chatters at every
/// step; a discontinuous moment would otherwise shrink the step without end), and counted in
/// [`super::StepReport::floor_steps`] so that the caller can warn.
pub const MIN_STEP: f64 = 1e-4;

/// The smallest step taken to resolve a kink (s): a step at [`MIN_STEP`] whose stages do not
/// all clip the same cables (a tension reaching `tension_min` or `tension_max`, or a bound of
/// the feasible allocation starting or ceasing to bind) straddles a kink of the closed loop,
/// where the acceleration's slope jumps. The error there scales with the step squared, so a
/// few more halvings meet the tolerance; each kink costs about ten rejected steps. Only when
/// the error stays above the tolerance at this size, or without a kink at [`MIN_STEP`] (`sgn`
/// switching), is a step accepted at the floor and counted. Kinks are resolved below the floor
/// at most once per [`KINK_SPACING`].
pub const KINK_STEP: f64 = 1e-7;

/// After a kink is resolved below [`MIN_STEP`], the next kink is taken at the floor until this
/// much time has passed (s). When the bounds switch at every step (`sgn` switching, a loop that
/// has lost control), the steps stay bounded: at most about five more per millisecond than at
/// the floor alone.
pub const KINK_SPACING: f64 = 1e-3;

/// The first step tried when nothing is known yet (s): the fixed RK4 step.
pub(crate) const INITIAL_STEP: f64 = 1e-3;

/// An explicit embedded Runge-Kutta pair with FSAL.
#[derive(Debug)]
pub(crate) struct Tableau {
    /// Number of stages, the FSAL stage included.
    pub stages: usize,
    /// Nodes c_i.
    pub c: [f64; MAX_STAGES],
    /// Coefficients a_ij (row i, j < i); the last row is the solution's weights b.
    pub a: [[f64; MAX_STAGES]; MAX_STAGES],
    /// Weights of the error estimate, b - b_hat.
    pub e: [f64; MAX_STAGES],
    /// Order of the embedded (lower-order) solution, q: the step scales with err^(-1/(q+1)).
    pub low_order: i32,
}

/// Bogacki-Shampine 3(2) (1989): 4 stages, 3 evaluations per accepted step.
pub(crate) const BS32: Tableau = Tableau {
    stages: 4,
    c: [0.0, 0.5, 0.75, 1.0, 0.0, 0.0, 0.0],
    a: [
        [0.0; MAX_STAGES],
        [0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [0.0, 0.75, 0.0, 0.0, 0.0, 0.0, 0.0],
        [2.0 / 9.0, 1.0 / 3.0, 4.0 / 9.0, 0.0, 0.0, 0.0, 0.0],
        [0.0; MAX_STAGES],
        [0.0; MAX_STAGES],
        [0.0; MAX_STAGES],
    ],
    e: [
        2.0 / 9.0 - 7.0 / 24.0,
        1.0 / 3.0 - 1.0 / 4.0,
        4.0 / 9.0 - 1.0 / 3.0,
        -1.0 / 8.0,
        0.0,
        0.0,
        0.0,
    ],
    low_order: 2,
};

/// Dormand-Prince 5(4) (1980): 7 stages, 6 evaluations per accepted step.
pub(crate) const DP54: Tableau = Tableau {
    stages: 7,
    c: [0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0],
    a: [
        [0.0; MAX_STAGES],
        [0.2, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0, 0.0],
        [
            19372.0 / 6561.0,
            -25360.0 / 2187.0,
            64448.0 / 6561.0,
            -212.0 / 729.0,
            0.0,
            0.0,
            0.0,
        ],
        [
            9017.0 / 3168.0,
            -355.0 / 33.0,
            46732.0 / 5247.0,
            49.0 / 176.0,
            -5103.0 / 18656.0,
            0.0,
            0.0,
        ],
        [
            35.0 / 384.0,
            0.0,
            500.0 / 1113.0,
            125.0 / 192.0,
            -2187.0 / 6784.0,
            11.0 / 84.0,
            0.0,
        ],
    ],
    e: [
        35.0 / 384.0 - 5179.0 / 57600.0,
        0.0,
        500.0 / 1113.0 - 7571.0 / 16695.0,
        125.0 / 192.0 - 393.0 / 640.0,
        -2187.0 / 6784.0 + 92097.0 / 339200.0,
        11.0 / 84.0 - 187.0 / 2100.0,
        -1.0 / 40.0,
    ],
    low_order: 4,
};

/// A Rosenbrock-W method: an embedded pair (`tab`: the stage inputs' a = alpha, the error
/// weights e = b - b_hat) whose stages solve with a matrix W that approximates the Jacobian,
/// any W keeping the order (the W property):
///
/// ```text
/// (I - h gamma W) K_i = f(y_n + h sum_j a_ij K_j) + h W sum_j gamma_ij K_j,
/// y_n+1 = y_n + h sum_i b_i K_i
/// ```
#[derive(Debug)]
pub(crate) struct RosenbrockW {
    /// The stage inputs, abscissae, error weights and the embedded order.
    pub tab: Tableau,
    /// The solution's weights.
    pub b: [f64; MAX_STAGES],
    /// gamma_ij below the diagonal.
    pub gamma: [[f64; MAX_STAGES]; MAX_STAGES],
    /// The diagonal gamma.
    pub gamma_diag: f64,
    /// A rule of positive weights on the stages for the tallies (energies, time at a limit),
    /// which integrate quantities that are never negative.
    pub tally: [f64; MAX_STAGES],
}

#[allow(clippy::excessive_precision)] // as published
const R_GAMMA: f64 = 0.435_866_521_508_459;
#[allow(clippy::excessive_precision)] // as published
const R_A21: f64 = 0.871_733_043_016_918_01;
#[allow(clippy::excessive_precision)] // as published
const R_A31: f64 = 0.844_570_600_153_694_23;
#[allow(clippy::excessive_precision)] // as published
const R_A32: f64 = -0.112_990_642_364_841_85;
#[allow(clippy::excessive_precision)] // as published
const R_B: [f64; 4] = [
    0.242_123_807_060_953_46,
    -1.223_250_583_904_514_7,
    1.545_260_255_335_102,
    R_GAMMA,
];
#[allow(clippy::excessive_precision)] // as published
const R_B_HAT: [f64; 4] = [
    0.378_109_031_458_193_69,
    -0.096_042_292_212_423_178,
    0.5,
    0.217_933_260_754_229_5,
];

/// ROS34PW2 of Rang and Angermann ("New Rosenbrock W-methods of order 3 for partial
/// differential algebraic equations of index 1", BIT 45, 2005): 4 stages, order 3 with an
/// embedded order 2, L-stable with the exact Jacobian, stiffly accurate (b is the last row of
/// a + gamma). The drives' runs integrate with it ([`super::implicit`]).
#[allow(clippy::excessive_precision)] // as published
pub(crate) const ROS34PW2: RosenbrockW = RosenbrockW {
    tab: Tableau {
        stages: 4,
        c: [0.0, R_A21, R_A31 + R_A32, 1.0, 0.0, 0.0, 0.0],
        a: [
            [0.0; MAX_STAGES],
            [R_A21, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            [R_A31, R_A32, 0.0, 0.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0],
            [0.0; MAX_STAGES],
            [0.0; MAX_STAGES],
            [0.0; MAX_STAGES],
        ],
        e: [
            R_B[0] - R_B_HAT[0],
            R_B[1] - R_B_HAT[1],
            R_B[2] - R_B_HAT[2],
            R_B[3] - R_B_HAT[3],
            0.0,
            0.0,
            0.0,
        ],
        low_order: 2,
    },
    b: [R_B[0], R_B[1], R_B[2], R_B[3], 0.0, 0.0, 0.0],
    gamma: [
        [0.0; MAX_STAGES],
        [-0.871_733_043_016_918_01, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [
            -0.903_380_570_130_440_82,
            0.054_180_672_388_095_326,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
        ],
        [
            0.242_123_807_060_953_46,
            -1.223_250_583_904_514_7,
            0.545_260_255_335_102_14,
            0.0,
            0.0,
            0.0,
            0.0,
        ],
        [0.0; MAX_STAGES],
        [0.0; MAX_STAGES],
        [0.0; MAX_STAGES],
    ],
    gamma_diag: R_GAMMA,
    // the trapezoid on the first stage (at the step's start) and the last (c = 1): order 2,
    // and monotone where b2 < 0 is not
    tally: [0.5, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0],
};

/// The factor by which to scale the step after an error estimate `norm` (in tolerances):
/// 0.9 norm^(-1/(q+1)), between 0.2 and 5 (and at most 1 after a rejection).
pub(crate) fn step_factor(tab: &Tableau, norm: f64, accepted: bool) -> f64 {
    let max = if accepted { 5.0 } else { 1.0 };
    if norm == 0.0 {
        return max;
    }
    if !norm.is_finite() {
        return 0.2;
    }
    (0.9 * norm.powf(-1.0 / f64::from(tab.low_order + 1))).clamp(0.2, max)
}

/// The step factor of a PI step-size controller (Gustafsson's, with the exponents Hairer and
/// Wanner give for explicit methods, 0.7 / q and 0.4 / q with q the lower order plus 1), for
/// runs whose step is held by stability rather than accuracy (the winch drives' stiff modes:
/// `crate::sim::drive`): the error estimate of the previous accepted step `prev` damps the
/// growth, so that the step settles below the stability limit instead of growing into it and
/// being rejected every other time; after a rejection the step does not grow.
pub(crate) fn step_factor_pi(tab: &Tableau, norm: f64, prev: f64, after_reject: bool) -> f64 {
    let max = if after_reject { 1.0 } else { 5.0 };
    if norm == 0.0 {
        return max;
    }
    if !norm.is_finite() {
        return 0.2;
    }
    let q = f64::from(tab.low_order + 1);
    let prev = if prev > 0.0 && prev.is_finite() {
        prev
    } else {
        1.0
    };
    (0.9 * norm.powf(-0.7 / q) * prev.powf(0.4 / q)).clamp(0.2, max)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The PI controller's factor is Gustafsson's 0.9 e^(-0.7/q) e_prev^(0.4/q) (q = 3 for
    /// BS 3(2)): a previous error below 1 damps the growth the present error allows (against
    /// the plain controller's 0.9 e^(-1/q) it is the previous error that holds the step back),
    /// a previous error that is 0 or not finite counts as 1, the factor is clamped to
    /// [0.2, 5] and to at most 1 after a rejection, and a zero error gives the largest growth.
    #[test]
    fn the_pi_step_factor_uses_the_previous_error() {
        let q = 3.0;
        let pi = |e: f64, prev: f64| 0.9 * e.powf(-0.7 / q) * prev.powf(0.4 / q);
        let (e, prev) = (0.5, 0.25);
        assert_eq!(step_factor_pi(&BS32, e, prev, false), pi(e, prev));
        assert!(step_factor_pi(&BS32, e, prev, false) < step_factor_pi(&BS32, e, 1.0, false));
        assert_eq!(step_factor_pi(&BS32, e, 1.0, false), pi(e, 1.0));
        for unknown in [0.0, f64::NAN, f64::INFINITY] {
            assert_eq!(step_factor_pi(&BS32, e, unknown, false), pi(e, 1.0));
        }
        assert_eq!(step_factor_pi(&BS32, 1e-6, 1.0, false), 5.0);
        assert_eq!(step_factor_pi(&BS32, 1e-6, 1.0, true), 1.0);
        assert_eq!(step_factor_pi(&BS32, 1e6, 1.0, false), 0.2);
        assert_eq!(step_factor_pi(&BS32, 0.0, prev, false), 5.0);
        assert_eq!(step_factor_pi(&BS32, f64::NAN, prev, false), 0.2);
    }

    /// Each row of a sums to its node, and the weights b (the last row) and b_hat sum to 1.
    #[test]
    fn tableaus_are_consistent() {
        for tab in [&BS32, &DP54] {
            for i in 0..tab.stages {
                let sum: f64 = tab.a[i].iter().sum();
                assert!(
                    (sum - tab.c[i]).abs() < 1e-14,
                    "row {i}: {sum} vs {}",
                    tab.c[i]
                );
            }
            let e: f64 = tab.e.iter().sum();
            assert!(e.abs() < 1e-14, "error weights sum to {e}");
        }
    }

    /// On y' = y both pairs reach e^h with their orders: errors fall by 2^(p+1) per halving.
    #[test]
    fn ros34pw2_is_consistent_and_stiffly_accurate() {
        let r = &ROS34PW2;
        let tab = &r.tab;
        for i in 0..tab.stages {
            let sum: f64 = tab.a[i].iter().sum();
            assert!((sum - tab.c[i]).abs() < 1e-14, "row {i}");
        }
        assert!((r.b.iter().sum::<f64>() - 1.0).abs() < 1e-14);
        assert!(tab.e.iter().sum::<f64>().abs() < 1e-14);
        // b is the last row of a + gamma (with gamma on the diagonal)
        for j in 0..3 {
            assert!(
                (r.b[j] - (tab.a[3][j] + r.gamma[3][j])).abs() < 1e-14,
                "b{j}"
            );
        }
        assert_eq!(r.b[3], r.gamma_diag);
        // the tallies' rule: positive weights, exact for constants and linears
        assert!(r.tally.iter().all(|&w| w >= 0.0));
        assert!((r.tally.iter().sum::<f64>() - 1.0).abs() < 1e-15);
        let first: f64 = (0..4).map(|i| r.tally[i] * tab.c[i]).sum();
        assert!((first - 0.5).abs() < 1e-15);
    }

    /// One step of y' = lambda y with W = w: the order is 3 for any W (the W property), and
    /// with the exact W a stiff lambda h is damped (L-stability).
    fn ros_step(lambda: f64, w: f64, h: f64) -> (f64, f64) {
        let r = &ROS34PW2;
        let mut k = [0.0; MAX_STAGES];
        for i in 0..r.tab.stages {
            let y = 1.0 + h * (0..i).map(|j| r.tab.a[i][j] * k[j]).sum::<f64>();
            let g: f64 = (0..i).map(|j| r.gamma[i][j] * k[j]).sum();
            k[i] = (lambda * y + h * w * g) / (1.0 - h * r.gamma_diag * w);
        }
        let y = 1.0 + h * (0..4).map(|i| r.b[i] * k[i]).sum::<f64>();
        let e = h * (0..4).map(|i| r.tab.e[i] * k[i]).sum::<f64>();
        (y, e)
    }

    #[test]
    fn ros34pw2_has_order_3_for_any_w_and_damps_stiff_modes() {
        for w in [-1.0, 0.0, -3.0] {
            let err = |h: f64| (ros_step(-1.0, w, h).0 - (-h).exp()).abs();
            // local error O(h^4): halving h divides it by about 16
            let ratio = err(0.02) / err(0.01);
            assert!(ratio > 12.0 && ratio < 20.0, "W = {w}: ratio {ratio}");
        }
        let (y, _) = ros_step(-1e6, -1e6, 0.01);
        assert!(y.abs() < 1e-3, "stiff mode amplified by {y}");
    }

    #[test]
    fn orders_on_the_exponential() {
        for (tab, p) in [(&BS32, 3), (&DP54, 5)] {
            let err = |h: f64| {
                let mut k = [0.0; MAX_STAGES];
                k[0] = 1.0;
                for i in 1..tab.stages {
                    let y = 1.0 + h * (0..i).map(|j| tab.a[i][j] * k[j]).sum::<f64>();
                    k[i] = y;
                }
                (k[tab.stages - 1] - h.exp()).abs()
            };
            let ratio = err(0.1) / err(0.05);
            let expected = 2f64.powi(p + 1);
            assert!(
                (ratio / expected - 1.0).abs() < 0.2,
                "order {p}: ratio {ratio}, expected about {expected}"
            );
        }
    }
}
