//! Tension-feasible allocation: tensions T within [T_min + margin, T_max - margin] that come
//! closest to the commanded wrench w, the end-effector's rows first.
//!
//! # The problem
//!
//! With 12 cables for 12 degrees of freedom the structure matrix J ([`StructureMatrix`]) is
//! square, so T = J^-1 w leaves no freedom: when w asks a cable to push, clipping that tension to
//! zero changes the wrench on the light spreader in an uncontrolled way. [`Allocator::allocate`]
//! solves instead the box-constrained weighted least-squares problem
//!
//! ```text
//! minimize  ||S (J T - w)||^2   subject to   lo <= T_i <= hi   (i = 1..12),
//! S = diag(s_e I6 on the end-effector rows 6-11, s_p I3 on the spreader force rows 0-2,
//!          s_a I3 on the spreader moment rows 3-5),   s_level = sqrt(weight_level),
//! lo = T_min + margin,  hi = T_max - margin.
//! ```
//!
//! With winch drives each cable's bounds narrow further to the tensions its drive can reach
//! ([`Band`], [`Allocator::tensions_within`]); the solver is the same with per-cable bounds.
//!
//! The weights are on the squared residual; the defaults ([`DEFAULT_WEIGHT_EFFECTOR`] = 1e6,
//! [`DEFAULT_WEIGHT_SPREADER_POSITION`] = 1e2, [`DEFAULT_WEIGHT_SPREADER_ATTITUDE`] = 1e4) make
//! one newton of end-effector residual cost as much as 100 N of spreader force residual and
//! 10 N m of spreader moment residual. At the optimum the end-effector's residual is then of
//! order 1e-4 of the spreader's force residual when the end-effector rows can be met. Since J
//! has full rank and every default weight is positive, S J has full column rank, the problem is
//! strictly convex and its optimum is unique.
//!
//! **Why the attitude weight is above the position weight, and the order is still "end-effector
//! first".** The weights act on newtons and newton-metres, but what a residual costs is the
//! acceleration it leaves unmade: a force residual r on a body of mass m is r / m, a moment
//! residual r on a principal inertia I is r / I. In acceleration terms a weight w on the
//! squared residual is therefore w m^2 (per (m/s^2)^2) or w I^2 (per (rad/s^2)^2). With the
//! defaults: end-effector (500 kg; inertia 180-1727 kg m^2) 2.5e11 on its translation and
//! 3e10-3e12 on its rotation; spreader (100 kg; 8.66-41.66 kg m^2) 1e6 on its translation and
//! 7.5e5-1.7e7 on its rotation. The end-effector stays first by more than three orders of
//! magnitude, and the spreader's position and attitude share the second level. With the
//! attitude weight at 1 (attitude last in newtons) the spreader's rotation would weigh 75-1.7e3
//! against 1e6 for its translation, four orders below: the allocation gives up the spreader's
//! moments first, and in sea state 5 the spreader then tips past 60 degrees into a singular
//! pose and control is lost, where a lost position only moves it (docs/control.md).
//!
//! # Exactness where no bound binds
//!
//! The solver first runs the paper's block solve (the operations of [`StructureMatrix::solve`]:
//! cables 7-12 on the end-effector rows, then cables 1-6 on the spreader rows). When that T lies within [lo, hi] it
//! is the unique optimum (residual zero) and is returned as it is, bit for bit: the allocation is
//! not active and the paper scenario is unchanged. Only when a tension leaves the box does the
//! bounded solver run.
//!
//! # The bounded solver, and why this one
//!
//! A primal active-set method for bound-constrained least squares (the scheme of Lawson and
//! Hanson's NNLS and Stark and Parker's BVLS): each cable is free or held at its lower or upper
//! bound; the free cables get the unconstrained least-squares solution with the held ones fixed;
//! when that solution leaves the box the iterate moves toward it as far as the box allows and the
//! cable that stops it is held; when it stays inside, the gradient of the held cables says whether
//! releasing one lowers the objective (Karush-Kuhn-Tucker conditions), and the worst offender is
//! released. The objective never increases and the method ends in finitely many steps; a cap
//! ([`AllocationSettings::max_iterations`], one least-squares solve per iteration) turns any
//! numerical cycling into [`AllocationError::IterationCap`], which carries the best feasible
//! tensions found.
//!
//! * **Warm start.** The [`Allocator`] keeps the set of held cables of its last step and starts
//!   from it, so while a wave group holds the same cables at a bound one least-squares solve is
//!   usually enough. Without a last set (first step, or the last step was exact) it starts from
//!   the exact solution clipped to the box, holding the clipped cables. The result depends only
//!   on the final held set, so a warm start returns the same bits as a cold one whenever both
//!   reach the same set (always, except in degenerate ties).
//! * **Conditioning.** The normal equations (J^T S^2 J) would square the condition number of
//!   the least-squares matrix: cond(J) is about 31 at the set point and the default weights span
//!   1e6, so cond(S J) is up to about 3e4 and the normal equations' near 1e9. Each
//!   least-squares solve here is instead a Householder QR of the weighted rows of the free
//!   columns, with the heavy rows first and column pivoting, the ordering under which Householder
//!   QR is stable for weighted (stiff) least squares (Powell and Reid; Cox and Higham), so the
//!   error grows only with cond(S J), not its square. Columns whose pivot falls to rounding level
//!   (possible only with a zero weight) keep their current value.
//! * **Weighted sum, not a lexicographic hierarchy.** A strict hierarchy (end-effector rows
//!   exactly first, the spreader's levels in what is left) is the limit of large weight ratios.
//!   With bounds it needs one bounded problem per level, each constrained by the optimal face of
//!   the level above, which is harder to make robust at a 1 kHz rate; and, because the
//!   end-effector block of J is square, it would leave the pulley cables no freedom at all to
//!   help the spreader. The weighted sum is one strictly convex problem with a unique, checkable
//!   optimum (KKT conditions), and it trades a small end-effector residual (of order
//!   weight_spreader_position / weight_effector of the spreader's) for the spreader's; the weights are
//!   parameters for exactly that trade.
//! * **Why not a QP crate.** `clarabel` (interior point) and `osqp` (ADMM, C bindings) are on
//!   crates.io, but both allocate on the heap per problem, stop at a tolerance rather than at the
//!   exact vertex of the box (so "exactly J^-1 w where no bound binds" and bit-for-bit warm/cold
//!   agreement would not hold), and are made for large sparse problems; this one has 12
//!   variables and fits in fixed-size stack arrays.
//! * **Block structure.** Cables 1-6 never touch the end-effector rows: the exact path is the
//!   block solve, and the residual, gradient and least-squares right-hand side skip J's zero
//!   block. The QR itself is dense over the free columns (at most 12 x 12).
//!
//! Everything is fixed-size (no heap allocation per call), single-threaded and free of
//! data-dependent randomness, so the result is bit-for-bit reproducible.

use crate::plant::kinematics::{solve6, StructureMatrix, Vector12, Vector6, CABLES};
use thiserror::Error;

mod settings;

pub use settings::{
    AllocationConfig, AllocationMethod, AllocationSettings, AllocationSettingsError,
    DEFAULT_MARGIN, DEFAULT_MAX_ITERATIONS, DEFAULT_WEIGHT_EFFECTOR,
    DEFAULT_WEIGHT_SPREADER_ATTITUDE, DEFAULT_WEIGHT_SPREADER_POSITION,
};

/// A failed allocation.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
pub enum AllocationError {
    /// A block of the structure matrix is singular (from [`StructureMatrix::solve`]).
    #[error("the structure matrix J is singular in its {block} block (condition number {condition:.3e})")]
    SingularBlock {
        /// "upper" (cables 1-6 on the spreader) or "lower" (cables 7-12 on the end-effector).
        block: &'static str,
        /// Condition number of J (2-norm), `inf` when singular.
        condition: f64,
    },
    /// The wrench or the structure matrix holds a NaN or an infinity.
    #[error("{what}[{index}] = {value} is not finite")]
    NonFiniteInput {
        /// "wrench", "structure.upper", "structure.coupling" or "structure.lower".
        what: &'static str,
        /// Index into the wrench (0-11), or column-major index into the 6x6 block (0-35).
        index: usize,
        /// The value.
        value: f64,
    },
    /// The active-set method did not converge within the cap.
    #[error("the tension allocation did not converge in {iterations} active-set iterations")]
    IterationCap {
        /// Iterations done (= the cap).
        iterations: u32,
        /// The best feasible tensions found (within [lo, hi]), for a caller that flags and goes on.
        best: Vector12,
    },
}

/// The wrench residual J T - w per priority level (norms).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Residuals {
    /// End-effector force rows 6-8 (N): first level.
    pub effector_force: f64,
    /// End-effector moment rows 9-11 (N m): first level.
    pub effector_moment: f64,
    /// Spreader force rows 0-2 (N): second level (its position).
    pub spreader_position: f64,
    /// Spreader moment rows 3-5 (N m): third level (its attitude).
    pub spreader_attitude: f64,
}

impl Residuals {
    /// The residuals of the tensions `t` for the wrench `w`.
    pub fn of(j: &StructureMatrix, t: &Vector12, w: &Vector12) -> Self {
        let r = j.wrench(t) - w;
        let norm3 = |k: usize| (r[k] * r[k] + r[k + 1] * r[k + 1] + r[k + 2] * r[k + 2]).sqrt();
        Self {
            spreader_position: norm3(0),
            spreader_attitude: norm3(3),
            effector_force: norm3(6),
            effector_moment: norm3(9),
        }
    }
}

/// One allocation's result.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AllocationResult {
    /// The tensions (N), cable i at index i - 1.
    pub tensions: Vector12,
    /// True when the exact solution J^-1 w left the bounds and the bounded solver ran.
    pub active: bool,
    /// The wrench residual per level (rounding-level when not active).
    pub residual: Residuals,
    /// Cables held at the lower bound: bit i - 1 for cable i.
    pub at_lower: u16,
    /// Cables held at the upper bound: bit i - 1 for cable i.
    pub at_upper: u16,
    /// Least-squares solves of the bounded solver (0 when not active).
    pub iterations: u32,
    /// The largest |T_i| of the exact solution J^-1 w and its cable index (0-based): how far
    /// the wrench lies from what the bounds allow (a caller checks the conditioning of J when it
    /// is beyond the winches' range).
    pub exact_peak: (usize, f64),
}

impl AllocationResult {
    /// The least margins (min over cables of T - tension_min, min over cables of tension_max - T)
    /// (N).
    pub fn tension_margins(&self, tension_min: f64, tension_max: f64) -> (f64, f64) {
        let low = self.tensions.min() - tension_min;
        let high = tension_max - self.tensions.max();
        (low, high)
    }
}

/// An [`AllocationResult`] without its residuals ([`Allocator::tensions_with`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tensions {
    /// The tensions (N), cable i at index i - 1.
    pub tensions: Vector12,
    /// True when the exact solution J^-1 w left the bounds and the bounded solver ran.
    pub active: bool,
    /// Cables held at the lower bound: bit i - 1 for cable i.
    pub at_lower: u16,
    /// Cables held at the upper bound: bit i - 1 for cable i.
    pub at_upper: u16,
    /// Least-squares solves of the bounded solver (0 when not active).
    pub iterations: u32,
    /// The largest |T_i| of J^-1 w and its cable index (0-based), as in [`AllocationResult`].
    pub exact_peak: (usize, f64),
}

/// Cable i's state in the active-set method, as two bitmasks: the warm start an
/// [`Allocator`] carries from one call to the next (see [`Allocator::allocate_with`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct WarmStart {
    lower: u16,
    upper: u16,
}

type Held = WarmStart;

impl WarmStart {
    /// The cables held at the lower and at the upper bound (bit i - 1 for cable i).
    pub fn masks(&self) -> (u16, u16) {
        (self.lower, self.upper)
    }

    /// A warm start from its masks (as [`WarmStart::masks`] gives them); `None` when a bit
    /// beyond cable 12 is set or a cable is in both.
    pub fn from_masks(lower: u16, upper: u16) -> Option<Self> {
        let all = (1u16 << N) - 1;
        if (lower | upper) & !all != 0 || lower & upper != 0 {
            return None;
        }
        Some(Self { lower, upper })
    }
}

impl Held {
    fn any(&self) -> bool {
        (self.lower | self.upper) != 0
    }
    fn is_free(&self, i: usize) -> bool {
        (self.lower | self.upper) & (1 << i) == 0
    }
}

/// Number of rows and columns of the least-squares problem.
const N: usize = CABLES;
/// Columns (in reordered rows, see [`Weighted`]) as stack arrays.
type Columns = [[f64; N]; N];

/// The weighted matrix S J with its rows reordered heavy first (end-effector rows 6-11, then
/// spreader force rows 0-2, then spreader moment rows 3-5), stored by columns, and the weighted
/// wrench S w in the same row order.
struct Weighted {
    a: Columns,
    b: [f64; N],
    /// Column 2-norms of `a`.
    col_norm: [f64; N],
}

/// J row of reordered row r.
const ROW_OF: [usize; N] = [6, 7, 8, 9, 10, 11, 0, 1, 2, 3, 4, 5];
/// In reordered rows, columns of cables 1-6 are zero in rows 0-5 (the end-effector rows).
const fn first_row(col: usize) -> usize {
    if col < 6 {
        6
    } else {
        0
    }
}

impl Weighted {
    // index loops over rows and columns of three blocks read clearest as written
    #[allow(clippy::needless_range_loop)]
    fn new(j: &StructureMatrix, w: &Vector12, scale: &[f64; 3]) -> Self {
        let mut a = [[0.0; N]; N];
        let (s_e, s_p, s_a) = (scale[0], scale[1], scale[2]);
        for c in 0..6 {
            for k in 0..3 {
                a[c][6 + k] = s_p * j.upper[(k, c)];
                a[c][9 + k] = s_a * j.upper[(3 + k, c)];
                a[6 + c][6 + k] = s_p * j.coupling[(k, c)];
                a[6 + c][9 + k] = s_a * j.coupling[(3 + k, c)];
            }
            for k in 0..6 {
                a[6 + c][k] = s_e * j.lower[(k, c)];
            }
        }
        let mut b = [0.0; N];
        for (r, br) in b.iter_mut().enumerate() {
            let s = match r {
                0..=5 => s_e,
                6..=8 => s_p,
                _ => s_a,
            };
            *br = s * w[ROW_OF[r]];
        }
        let mut col_norm = [0.0; N];
        for (c, n) in col_norm.iter_mut().enumerate() {
            *n = a[c][first_row(c)..]
                .iter()
                .map(|v| v * v)
                .sum::<f64>()
                .sqrt();
        }
        Self { a, b, col_norm }
    }

    /// The gradient of 1/2 ||A x - b||^2: A^T (A x - b).
    fn gradient(&self, x: &[f64; N]) -> [f64; N] {
        let mut r = self.b.map(|v| -v);
        for (c, xc) in x.iter().enumerate() {
            for (rr, v) in r.iter_mut().zip(self.a[c].iter()).skip(first_row(c)) {
                *rr += v * xc;
            }
        }
        let mut g = [0.0; N];
        for (c, gc) in g.iter_mut().enumerate() {
            let f = first_row(c);
            *gc = self.a[c][f..]
                .iter()
                .zip(r[f..].iter())
                .map(|(a, r)| a * r)
                .sum();
        }
        g
    }

    /// The least-squares values z of the free cables with the held ones fixed at x, by
    /// Householder QR with column pivoting; columns with a rounding-level pivot (only possible
    /// with a zero weight) keep their value in x. Held entries of z are those of x.
    fn solve_free(&self, held: Held, x: &[f64; N]) -> [f64; N] {
        let mut q: Columns = [[0.0; N]; N];
        let mut perm = [0usize; N];
        let mut k = 0;
        let mut c = self.b;
        for (col, xc) in x.iter().enumerate() {
            if held.is_free(col) {
                q[k] = self.a[col];
                perm[k] = col;
                k += 1;
            } else {
                for (cr, v) in c.iter_mut().zip(self.a[col].iter()).skip(first_row(col)) {
                    *cr -= v * xc;
                }
            }
        }
        let mut z = *x;
        let mut rank = k;
        // squared norms of the free columns below the current row, downdated after each step
        // and recomputed where the downdate cancels (as LAPACK's xGEQP3 does)
        let mut norm_sq = [0.0; N];
        for (n, col) in norm_sq.iter_mut().zip(q.iter()).take(k) {
            *n = col.iter().map(|v| v * v).sum();
        }
        let mut full_sq = norm_sq;
        let mut norm0 = 0.0;
        for p in 0..k {
            // pivot: the remaining column of largest norm (first on ties)
            let mut best = p;
            for i in p + 1..k {
                if norm_sq[i] > norm_sq[best] {
                    best = i;
                }
            }
            let sigma_sq: f64 = q[best][p..].iter().map(|v| v * v).sum();
            let sigma = sigma_sq.sqrt();
            if p == 0 {
                norm0 = sigma;
            }
            if sigma <= RANK_TOLERANCE * norm0 || sigma == 0.0 {
                rank = p;
                break;
            }
            q.swap(p, best);
            perm.swap(p, best);
            norm_sq.swap(p, best);
            full_sq.swap(p, best);
            // Householder reflector H = I - v v^T / (sigma (sigma + |x_p|)), v = x - alpha e_p
            let xp = q[p][p];
            let alpha = if xp >= 0.0 { -sigma } else { sigma };
            let mut v = [0.0; N];
            v[p..].copy_from_slice(&q[p][p..]);
            v[p] -= alpha;
            let inv = 1.0 / (sigma * (sigma + xp.abs()));
            for i in p + 1..k {
                let col = &mut q[i];
                let d: f64 = v[p..].iter().zip(col[p..].iter()).map(|(a, b)| a * b).sum();
                let f = d * inv;
                for (cr, vr) in col[p..].iter_mut().zip(v[p..].iter()) {
                    *cr -= f * vr;
                }
                let r = col[p];
                norm_sq[i] -= r * r;
                if norm_sq[i] <= 1e-6 * full_sq[i] {
                    norm_sq[i] = col[p + 1..].iter().map(|v| v * v).sum();
                    full_sq[i] = norm_sq[i];
                }
            }
            let d: f64 = v[p..].iter().zip(c[p..].iter()).map(|(a, b)| a * b).sum();
            let f = d * inv;
            for (cr, vr) in c[p..].iter_mut().zip(v[p..].iter()) {
                *cr -= f * vr;
            }
            q[p][p] = alpha;
        }
        // back substitution R11 y = (Q^T c)_1 - R12 x_deficient; R[i][l] = q[l][i]
        let mut y = [0.0; N];
        for i in (0..rank).rev() {
            let mut acc = c[i];
            for l in i + 1..rank {
                acc -= q[l][i] * y[l];
            }
            for l in rank..k {
                acc -= q[l][i] * x[perm[l]];
            }
            y[i] = acc / q[i][i];
        }
        for i in 0..rank {
            z[perm[i]] = y[i];
        }
        z
    }
}

/// Pivots below this fraction of the first are rank deficiency (possible only with a zero weight).
const RANK_TOLERANCE: f64 = 1e-12;
/// A held cable's gradient must point out of the box by more than this (relative to the
/// column norm times the scale of the objective's gradient) to be released.
const KKT_TOLERANCE: f64 = 1e-10;

/// Per-cable tension bounds (N), cable i at index i - 1: the band a drive can reach within a
/// horizon (`crate::plant::winch::DriveSet::band`), which [`Allocator::tensions_within`]
/// narrows the allocator's own bounds to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Band {
    /// Lower bounds.
    pub lo: [f64; N],
    /// Upper bounds.
    pub hi: [f64; N],
}

/// The least width of a cable's bounds after [`Band`] narrowed them, as a fraction of the
/// allocator's own width: a band wholly outside them leaves this much at the nearer bound.
pub const BAND_MIN_WIDTH: f64 = 0.01;

/// A box of bounds on the tensions, as the solver reads it: one pair for every cable
/// ([`Uniform`], the allocator's own) or one per cable ([`Band`]). Generic, so that the
/// uniform box compiles to what it was before bands existed.
trait Bounds: Copy {
    fn lo(&self, i: usize) -> f64;
    fn hi(&self, i: usize) -> f64;
    /// The largest |bound|: the scale of the tensions, for the release test.
    fn scale(&self) -> f64;
}

/// The same bounds for every cable.
#[derive(Clone, Copy)]
struct Uniform(f64, f64);

impl Bounds for Uniform {
    #[inline(always)]
    fn lo(&self, _: usize) -> f64 {
        self.0
    }
    #[inline(always)]
    fn hi(&self, _: usize) -> f64 {
        self.1
    }
    #[inline(always)]
    fn scale(&self) -> f64 {
        self.0.abs().max(self.1.abs())
    }
}

impl Bounds for &Band {
    #[inline(always)]
    fn lo(&self, i: usize) -> f64 {
        self.lo[i]
    }
    #[inline(always)]
    fn hi(&self, i: usize) -> f64 {
        self.hi[i]
    }
    fn scale(&self) -> f64 {
        self.lo
            .iter()
            .chain(&self.hi)
            .fold(0.0, |m: f64, b| m.max(b.abs()))
    }
}

/// The tension allocator: settings, bounds, and the warm start (the cables held at a bound in
/// its last step).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Allocator {
    settings: AllocationSettings,
    lo: f64,
    hi: f64,
    /// sqrt of the weights: end-effector, spreader position, spreader attitude.
    scale: [f64; 3],
    warm: Held,
}

impl Allocator {
    /// An allocator for valid settings (see [`AllocationSettings::validate`]).
    pub fn new(settings: AllocationSettings) -> Result<Self, AllocationSettingsError> {
        settings.validate()?;
        let (lo, hi) = settings.bounds();
        Ok(Self {
            settings,
            lo,
            hi,
            scale: [
                settings.weight_effector.sqrt(),
                settings.weight_spreader_position.sqrt(),
                settings.weight_spreader_attitude.sqrt(),
            ],
            warm: Held::default(),
        })
    }

    /// The settings.
    pub fn settings(&self) -> &AllocationSettings {
        &self.settings
    }

    /// The bounds (lo, hi) (N).
    pub fn bounds(&self) -> (f64, f64) {
        (self.lo, self.hi)
    }

    /// The warm start: the cables (lower, upper bitmasks) held at a bound in the last step.
    pub fn warm_start(&self) -> (u16, u16) {
        self.warm.masks()
    }

    /// Forgets the warm start: the next bounded solve starts cold (as after a reset of the FMU).
    pub fn reset(&mut self) {
        self.warm = Held::default();
    }

    /// The tensions within [lo, hi] closest to `wrench` in the weighted sense of the module doc:
    /// exactly [`StructureMatrix::solve`] when that lies within the bounds, the bounded optimum
    /// otherwise. Updates the warm start.
    pub fn allocate(
        &mut self,
        j: &StructureMatrix,
        wrench: &Vector12,
    ) -> Result<AllocationResult, AllocationError> {
        let mut warm = self.warm;
        let r = self.allocate_with(&mut warm, j, wrench);
        self.warm = warm;
        r
    }

    /// [`Allocator::allocate`] with the warm start kept by the caller (a simulation that
    /// threads it through its integrator stages and saves it with its state): starts from
    /// `warm` and leaves there the held set of this call (cleared when exact; unchanged on error).
    pub fn allocate_with(
        &self,
        warm: &mut WarmStart,
        j: &StructureMatrix,
        wrench: &Vector12,
    ) -> Result<AllocationResult, AllocationError> {
        let t = self.tensions_with(warm, j, wrench)?;
        Ok(AllocationResult {
            tensions: t.tensions,
            active: t.active,
            residual: Residuals::of(j, &t.tensions, wrench),
            at_lower: t.at_lower,
            at_upper: t.at_upper,
            iterations: t.iterations,
            exact_peak: t.exact_peak,
        })
    }

    /// [`Allocator::allocate_with`] without the residuals (a caller that computes its own, of
    /// the tensions it applies). Where J^-1 w lies within the bounds this costs the exact
    /// solve, its peak and a bounds check, nothing more: the finiteness of the inputs is
    /// checked only when the solve fails (it fails on any NaN or infinity, see
    /// [`StructureMatrix::solve`]) and the bounded solver's set-up only when a bound binds.
    #[inline]
    pub fn tensions_with(
        &self,
        warm: &mut WarmStart,
        j: &StructureMatrix,
        wrench: &Vector12,
    ) -> Result<Tensions, AllocationError> {
        self.solve_within(warm, j, wrench, Uniform(self.lo, self.hi))
    }

    /// [`Allocator::tensions_with`] within the per-cable `band` as well as the allocator's own
    /// bounds: cable i's bounds are [lo, hi] narrowed to `band`'s, and where the band lies
    /// wholly outside [lo, hi] they are the [`BAND_MIN_WIDTH`] of it at the nearer end.
    pub fn tensions_within(
        &self,
        warm: &mut WarmStart,
        j: &StructureMatrix,
        wrench: &Vector12,
        band: &Band,
    ) -> Result<Tensions, AllocationError> {
        let (lo, hi) = (self.lo, self.hi);
        let min_width = BAND_MIN_WIDTH * (hi - lo);
        let mut b = *band;
        for i in 0..N {
            let l = band.lo[i].clamp(lo, hi - min_width);
            b.lo[i] = l;
            b.hi[i] = band.hi[i].clamp(l + min_width, hi);
        }
        self.solve_within(warm, j, wrench, &b)
    }

    #[inline(always)]
    fn solve_within<B: Bounds>(
        &self,
        warm: &mut WarmStart,
        j: &StructureMatrix,
        wrench: &Vector12,
        bounds: B,
    ) -> Result<Tensions, AllocationError> {
        let Some(exact) = block_solve(j, wrench) else {
            return Err(if all_finite(j, wrench) {
                let block = if solve6(&j.lower, &wrench.fixed_rows::<6>(6).into_owned()).is_none() {
                    "lower"
                } else {
                    "upper"
                };
                AllocationError::SingularBlock {
                    block,
                    condition: j.condition_number(),
                }
            } else {
                first_non_finite(j, wrench)
            });
        };
        let peak = exact.iamax();
        let exact_peak = (peak, exact[peak]);
        if exact
            .iter()
            .enumerate()
            .all(|(i, t)| *t >= bounds.lo(i) && *t <= bounds.hi(i))
        {
            *warm = Held::default();
            return Ok(Tensions {
                tensions: exact,
                active: false,
                at_lower: 0,
                at_upper: 0,
                iterations: 0,
                exact_peak,
            });
        }
        let (t, held, iterations) = self.bounded(*warm, j, wrench, &exact, bounds)?;
        *warm = held;
        Ok(Tensions {
            tensions: t,
            active: true,
            at_lower: held.lower,
            at_upper: held.upper,
            iterations,
            exact_peak,
        })
    }

    /// The active-set method, started from the warm start (or, without one, from the exact
    /// solution clipped to the box).
    fn bounded<B: Bounds>(
        &self,
        warm: Held,
        j: &StructureMatrix,
        wrench: &Vector12,
        exact: &Vector12,
        bounds: B,
    ) -> Result<(Vector12, Held, u32), AllocationError> {
        let ws = Weighted::new(j, wrench, &self.scale);
        // a feasible start: the exact solution clipped, the held cables at their bounds
        let mut x = [0.0; N];
        let mut held = Held::default();
        for i in 0..N {
            let (lo, hi) = (bounds.lo(i), bounds.hi(i));
            x[i] = exact[i].clamp(lo, hi);
            if exact[i] < lo {
                held.lower |= 1 << i;
            } else if exact[i] > hi {
                held.upper |= 1 << i;
            }
        }
        if warm.any() {
            held = warm;
        }
        for (i, xi) in x.iter_mut().enumerate() {
            if held.lower & (1 << i) != 0 {
                *xi = bounds.lo(i);
            } else if held.upper & (1 << i) != 0 {
                *xi = bounds.hi(i);
            }
        }
        // scale of the gradient, for the release test
        let a_norm = ws.col_norm.iter().map(|v| v * v).sum::<f64>().sqrt();
        let b_norm = ws.b.iter().map(|v| v * v).sum::<f64>().sqrt();
        let x_scale = bounds.scale();
        let g_scale = KKT_TOLERANCE * (a_norm * x_scale + b_norm);
        // cables released whose first step went the wrong way: not released again until x moves
        let mut tabu: u16 = 0;
        let mut iterations = 0;
        loop {
            if iterations >= self.settings.max_iterations {
                return Err(AllocationError::IterationCap {
                    iterations,
                    best: Vector12::from(x),
                });
            }
            iterations += 1;
            let z = ws.solve_free(held, &x);
            // the largest step toward z within the box, and the cable that stops it
            let mut alpha = 1.0;
            let mut blocking = N;
            for i in 0..N {
                if !held.is_free(i) {
                    continue;
                }
                let (lo, hi) = (bounds.lo(i), bounds.hi(i));
                let step = if z[i] < lo {
                    (x[i] - lo) / (x[i] - z[i])
                } else if z[i] > hi {
                    (hi - x[i]) / (z[i] - x[i])
                } else {
                    continue;
                };
                // (a step that rounds to 1 but still leaves the box blocks too)
                if blocking == N || step < alpha {
                    alpha = step.min(alpha);
                    blocking = i;
                }
            }
            if blocking == N {
                if z != x {
                    tabu = 0;
                }
                x = z;
                // KKT: release the held cable whose gradient points into the box the most
                let g = ws.gradient(&x);
                let mut release = N;
                let mut worst = 0.0;
                for (i, gi) in g.iter().enumerate() {
                    let bit = 1 << i;
                    if tabu & bit != 0 {
                        continue;
                    }
                    let tol = g_scale * ws.col_norm[i];
                    let violation = if held.lower & bit != 0 && *gi < -tol {
                        -gi
                    } else if held.upper & bit != 0 && *gi > tol {
                        *gi
                    } else {
                        continue;
                    };
                    let v = violation / ws.col_norm[i];
                    if v > worst {
                        worst = v;
                        release = i;
                    }
                }
                if release == N {
                    return Ok((Vector12::from(x), held, iterations));
                }
                held.lower &= !(1 << release);
                held.upper &= !(1 << release);
                tabu |= 1 << release;
                continue;
            }
            let alpha = alpha.max(0.0);
            let mut moved = false;
            for i in 0..N {
                if held.is_free(i) {
                    let xi = x[i] + alpha * (z[i] - x[i]);
                    moved |= xi != x[i];
                    x[i] = xi;
                }
            }
            if moved {
                tabu = 0;
            }
            // hold the blocking cable, and any other that the rounding took to or past a bound
            for i in 0..N {
                if !held.is_free(i) {
                    continue;
                }
                let (lo, hi) = (bounds.lo(i), bounds.hi(i));
                if i == blocking {
                    if z[i] < lo {
                        x[i] = lo;
                        held.lower |= 1 << i;
                    } else {
                        x[i] = hi;
                        held.upper |= 1 << i;
                    }
                } else if x[i] <= lo {
                    x[i] = lo;
                    held.lower |= 1 << i;
                } else if x[i] >= hi {
                    x[i] = hi;
                    held.upper |= 1 << i;
                }
            }
            // `tabu` marks only cables released since x last moved; it keeps a cable whose
            // release went the wrong way from being released again at the same point
        }
    }
}

/// [`StructureMatrix::solve`] (the same operations, so the same bits) without its error
/// report: `None` when a block is singular or the inputs are not finite (a NaN or an infinity
/// anywhere in J or w spreads to the solution, which [`solve6`] checks).
#[inline]
fn block_solve(j: &StructureMatrix, w: &Vector12) -> Option<Vector12> {
    let w_c: Vector6 = w.fixed_rows::<6>(6).into_owned();
    let t_pulley = solve6(&j.lower, &w_c)?;
    let w_b: Vector6 = w.fixed_rows::<6>(0).into_owned() - j.coupling * t_pulley;
    let t_direct = solve6(&j.upper, &w_b)?;
    let mut t = Vector12::zeros();
    t.fixed_rows_mut::<6>(0).copy_from(&t_direct);
    t.fixed_rows_mut::<6>(6).copy_from(&t_pulley);
    Some(t)
}

/// True when every entry of J's blocks and of w is finite (NaN * 0 and inf * 0 are NaN).
#[inline]
fn all_finite(j: &StructureMatrix, w: &Vector12) -> bool {
    let mut s = 0.0;
    for v in j
        .upper
        .iter()
        .chain(j.coupling.iter())
        .chain(j.lower.iter())
        .chain(w.iter())
    {
        s += v * 0.0;
    }
    s == 0.0
}

/// The first non-finite input, as an error (called only when [`all_finite`] is false).
fn first_non_finite(j: &StructureMatrix, w: &Vector12) -> AllocationError {
    let sources: [(&'static str, &[f64]); 4] = [
        ("wrench", w.as_slice()),
        ("structure.upper", j.upper.as_slice()),
        ("structure.coupling", j.coupling.as_slice()),
        ("structure.lower", j.lower.as_slice()),
    ];
    for (what, values) in sources {
        if let Some((index, value)) = values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return AllocationError::NonFiniteInput {
                what,
                index,
                value: *value,
            };
        }
    }
    AllocationError::NonFiniteInput {
        what: "wrench",
        index: 0,
        value: f64::NAN,
    }
}
