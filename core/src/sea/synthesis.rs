//! The wave synthesis: sums of regular waves Re[A_i e^{i (omega_i t + eps_i)}] of three degrees of
//! freedom with their first and second time derivatives, exactly (component by component) or
//! fast (a Chebyshev interpolant per window of time, built from the exact sum).
//!
//! Why windows of Chebyshev interpolants: the sum is band-limited (no frequency above the
//! largest omega_i), so on a window of half-width h each of its nine quantities is an entire
//! function whose Chebyshev coefficients fall off like the Bessel functions J_n(omega_max h).
//! With omega_max h = [`BANDWIDTH`] the interpolant of degree [`DEGREE`] at the Chebyshev
//! points reproduces the sum to rounding (|J_25(4.5)| is 4e-17): a Clenshaw sum of 25 terms for
//! the nine quantities at once replaces the sines and cosines of every component, and a window
//! (under 3 s for sea state 4) costs [`NODES`] exact sums once. The windows are fixed in
//! absolute time, [k L, (k + 1) L), so the value at t depends on t alone, not on which times
//! were asked before (a small cache keeps the last two windows).
//!
//! A reader that wants the sum on a uniform grid of instants only (`cablesim reach`: one instant
//! per output interval, 0.1 s, some 30 to a window) takes [`WaveSynthesis::sweep`] instead: the
//! exact sum at each instant, each component's phasor e^{i (omega t + eps)} carried from one
//! instant to the next by a product with e^{i omega dt} and taken afresh every [`SWEEP_SEED`]
//! instants, so a sample costs a complex product per component instead of a sine and a cosine,
//! and no window is built.

use nalgebra::Complex;
use std::sync::{Mutex, OnceLock};
use wide::{f64x2, f64x4};

/// Degree of the interpolant per window.
pub(crate) const DEGREE: usize = 24;
/// Chebyshev points (of the first kind) per window: the degree plus one.
pub(crate) const NODES: usize = DEGREE + 1;
/// omega_max times the half-width of a window.
pub(crate) const BANDWIDTH: f64 = 4.5;

/// Instants of [`WaveSynthesis::sweep`] between two fresh phases: the phasors carried by at most
/// SWEEP_SEED - 1 products, a few ulp each, stay within a few 1e-15 of their modulus.
pub(crate) const SWEEP_SEED: usize = 32;

/// Values, first and second derivatives of the three degrees of freedom: `[q, q', q'']`, each
/// `[dof 0, dof 1, dof 2]`.
pub(crate) type Quantities = [[f64; 3]; 3];

/// The components laid out four at a time for the exact sum: frequency, phase and the complex
/// amplitudes of the three degrees of freedom, one lane per component (the last group padded
/// with components of zero amplitude).
#[derive(Debug, Clone, PartialEq, Default)]
struct Lanes {
    omega: Vec<[f64; 4]>,
    phase: Vec<[f64; 4]>,
    /// re and im of the three degrees of freedom.
    amp: Vec<[[f64; 4]; 6]>,
}

impl Lanes {
    fn new(terms: &[Term]) -> Self {
        let mut lanes = Self::default();
        for group in terms.chunks(4) {
            let mut omega = [0.0; 4];
            let mut phase = [0.0; 4];
            let mut amp = [[0.0; 4]; 6];
            for (j, c) in group.iter().enumerate() {
                omega[j] = c.omega;
                phase[j] = c.phase;
                for (k, a) in c.amplitude.iter().enumerate() {
                    amp[2 * k][j] = a.re;
                    amp[2 * k + 1][j] = a.im;
                }
            }
            lanes.omega.push(omega);
            lanes.phase.push(phase);
            lanes.amp.push(amp);
        }
        lanes
    }

    /// The sum at `t` with the sines and cosines of four components at once (`wide`'s
    /// vectorised sin_cos, within a few ulp of the platform's), the phases reduced accurately.
    fn sum(&self, t: f64) -> Quantities {
        let tt = f64x4::splat(t);
        let mut q = [f64x4::ZERO; 3];
        let mut qd = [f64x4::ZERO; 3];
        let mut qdd = [f64x4::ZERO; 3];
        for ((omega, phase), amp) in self.omega.iter().zip(&self.phase).zip(&self.amp) {
            let w = f64x4::from(*omega);
            let (s, co) = reduced_phase(w, tt, f64x4::from(*phase)).sin_cos();
            let w2 = w * w;
            for k in 0..3 {
                let re = f64x4::from(amp[2 * k]);
                let im = f64x4::from(amp[2 * k + 1]);
                let x = re * co - im * s;
                q[k] += x;
                qd[k] -= w * (re * s + im * co);
                qdd[k] -= w2 * x;
            }
        }
        let mut out = [[0.0; 3]; 3];
        for k in 0..3 {
            out[0][k] = q[k].reduce_add();
            out[1][k] = qd[k].reduce_add();
            out[2][k] = qdd[k].reduce_add();
        }
        out
    }
}

/// The sums of a [`Lanes`] at t0 + k dt for k < n, one instant at a time ([`WaveSynthesis::sweep`]):
/// as [`Lanes::sum`] gives them at each instant, but with each component's phasor (sin, cos of
/// its reduced phase) carried from one instant to the next by the rotation through omega dt,
/// and taken afresh from [`reduced_phase`] at every [`SWEEP_SEED`]-th instant.
pub(crate) struct Sweep<'a> {
    lanes: &'a Lanes,
    /// Two components a lane pair: nine accumulators and a component's figures fit the sixteen
    /// vector registers of x86-64 (four at a time they spill).
    carried: Vec<Carried>,
    t0: f64,
    dt: f64,
    k: usize,
    n: usize,
    rates: bool,
}

/// A pair of components as [`Sweep`] carries them: the phasor (sin, cos of the phase), the
/// rotor (sin, cos of omega dt), omega and omega^2, the complex amplitudes (re, im of the
/// three degrees of freedom).
struct Carried {
    phasor: [f64x2; 2],
    rotor: [f64x2; 2],
    omega: [f64x2; 2],
    amp: [f64x2; 6],
}

/// The two halves of four lanes.
fn halves(v: f64x4) -> [f64x2; 2] {
    let a = v.to_array();
    [f64x2::from([a[0], a[1]]), f64x2::from([a[2], a[3]])]
}

impl<'a> Sweep<'a> {
    fn new(lanes: &'a Lanes, t0: f64, dt: f64, n: usize, rates: bool) -> Self {
        let step = f64x4::splat(dt);
        let mut carried = Vec::with_capacity(2 * lanes.omega.len());
        for (omega, amp) in lanes.omega.iter().zip(&lanes.amp) {
            let w = f64x4::from(*omega);
            let (sr, cr) = (w * step).sin_cos();
            let (w, w2, sr, cr) = (halves(w), halves(w * w), halves(sr), halves(cr));
            for h in 0..2 {
                carried.push(Carried {
                    phasor: [f64x2::ZERO; 2],
                    rotor: [sr[h], cr[h]],
                    omega: [w[h], w2[h]],
                    amp: std::array::from_fn(|k| halves(f64x4::from(amp[k]))[h]),
                });
            }
        }
        Self {
            lanes,
            carried,
            t0,
            dt,
            k: 0,
            n,
            rates,
        }
    }

    /// The sums at the next instant, the phasors moved on to the one after; with `RATES` false
    /// only the values (the rates and accelerations NaN).
    #[inline]
    fn step<const RATES: bool>(&mut self) -> Quantities {
        if self.k.is_multiple_of(SWEEP_SEED) {
            let tt = f64x4::splat(self.t0 + self.k as f64 * self.dt);
            for (pair, (omega, phase)) in self
                .carried
                .chunks_exact_mut(2)
                .zip(self.lanes.omega.iter().zip(&self.lanes.phase))
            {
                let (s, co) = reduced_phase(f64x4::from(*omega), tt, f64x4::from(*phase)).sin_cos();
                let (s, co) = (halves(s), halves(co));
                pair[0].phasor = [s[0], co[0]];
                pair[1].phasor = [s[1], co[1]];
            }
        }
        self.k += 1;
        let mut q = [f64x2::ZERO; 3];
        let mut qd = [f64x2::ZERO; 3];
        let mut qdd = [f64x2::ZERO; 3];
        for c in &mut self.carried {
            let [s, co] = c.phasor;
            let [w, w2] = c.omega;
            for k in 0..3 {
                let re = c.amp[2 * k];
                let im = c.amp[2 * k + 1];
                let x = re * co - im * s;
                q[k] += x;
                if RATES {
                    qd[k] -= w * (re * s + im * co);
                    qdd[k] -= w2 * x;
                }
            }
            let [sr, cr] = c.rotor;
            c.phasor = [s * cr + co * sr, co * cr - s * sr];
        }
        let mut out = [[f64::NAN; 3]; 3];
        for k in 0..3 {
            out[0][k] = q[k].reduce_add();
            if RATES {
                out[1][k] = qd[k].reduce_add();
                out[2][k] = qdd[k].reduce_add();
            }
        }
        out
    }
}

impl Iterator for Sweep<'_> {
    type Item = Quantities;

    fn next(&mut self) -> Option<Quantities> {
        if self.k >= self.n {
            return None;
        }
        Some(if self.rates {
            self.step::<true>()
        } else {
            self.step::<false>()
        })
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let left = self.n - self.k.min(self.n);
        (left, Some(left))
    }
}

impl ExactSizeIterator for Sweep<'_> {}

/// One regular wave's contribution: Re[amplitude_k e^{i (omega t + phase)}] for k = 0, 1, 2.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Term {
    /// Angular frequency (rad/s).
    pub omega: f64,
    /// Phase (rad).
    pub phase: f64,
    /// Complex amplitudes of the three degrees of freedom.
    pub amplitude: [Complex<f64>; 3],
}

/// The Chebyshev coefficients of one window: per degree of freedom k, one vector per
/// coefficient holding those of (q_k, q_k', q_k'', 0). `index` is the window's k (NaN: empty).
#[derive(Clone, Copy)]
struct Window {
    index: f64,
    coefficients: [[f64x4; NODES]; 3],
}

impl Window {
    const EMPTY: Self = Self {
        index: f64::NAN,
        coefficients: [[f64x4::ZERO; NODES]; 3],
    };
}

/// The last two windows used (two, so that steps across a window's end, and rejected steps
/// going back over it, do not rebuild a window at every evaluation).
struct Cache {
    windows: [Window; 2],
    /// The slot used last.
    recent: usize,
}

/// The cache behind a lock: the synthesis stays `Send + Sync`, an uncontended lock costs a
/// few instructions, and what a thread finds in it never changes a value (a window's
/// coefficients depend on its index alone). Boxed: 5 kB, allocated with the synthesis (and
/// with each clone), never while evaluating.
struct WindowCache(Box<Mutex<Cache>>);

impl WindowCache {
    fn new() -> Self {
        Self(Box::new(Mutex::new(Cache {
            windows: [Window::EMPTY; 2],
            recent: 0,
        })))
    }
}

impl Clone for WindowCache {
    fn clone(&self) -> Self {
        Self::new()
    }
}

impl PartialEq for WindowCache {
    /// A cache is not part of the value.
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl std::fmt::Debug for WindowCache {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("WindowCache")
    }
}

/// cos(pi n (j + 1/2) / NODES) for n, j < NODES: T_n at the Chebyshev points (with `wide`'s
/// cos, as the sums, so the same on every platform).
fn chebyshev_table() -> &'static [[f64; NODES]; NODES] {
    static TABLE: OnceLock<[[f64; NODES]; NODES]> = OnceLock::new();
    TABLE.get_or_init(|| {
        std::array::from_fn(|n| {
            std::array::from_fn(|j| {
                let angle = std::f64::consts::PI * n as f64 * (j as f64 + 0.5) / NODES as f64;
                f64x4::splat(angle).cos().to_array()[0]
            })
        })
    })
}

/// The sum of a set of regular waves in three degrees of freedom, exact or fast.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct WaveSynthesis {
    lanes: Lanes,
    /// Window length L (s); infinite when there is nothing to sum.
    length: f64,
    cache: WindowCache,
}

impl WaveSynthesis {
    /// The synthesis of `terms`.
    pub fn new(terms: &[Term]) -> Self {
        let omega_max = terms.iter().fold(0.0f64, |m, c| m.max(c.omega.abs()));
        Self {
            lanes: Lanes::new(terms),
            length: 2.0 * BANDWIDTH / omega_max,
            cache: WindowCache::new(),
        }
    }

    /// Window length L (s).
    #[cfg(test)]
    fn window_length(&self) -> f64 {
        self.length
    }

    /// The exact sum at `t`, four components at a time.
    pub fn exact(&self, t: f64) -> Quantities {
        self.lanes.sum(t)
    }

    /// The exact sums at t0 + k dt for k < n, one instant at a time ([`Sweep`]: one complex
    /// product per component and instant, no window), for a reader that wants the sum on a grid
    /// of instants only. Against [`Self::exact`] at the instants t0 + k dt as doubles: within
    /// 1e-13 of each quantity's largest magnitude over the first ten minutes, and within the
    /// windows' 1e-12 hours on, where the rounding of t0 + k dt itself (5e-13 s at an hour) is
    /// what the carried phasors do not follow (tests/sea.rs). With `rates` false the rates and
    /// accelerations are not summed and left NaN.
    pub fn sweep(&self, t0: f64, dt: f64, n: usize, rates: bool) -> Sweep<'_> {
        Sweep::new(&self.lanes, t0, dt, n, rates)
    }

    /// The sum at `t` from the Chebyshev interpolant of t's window: the exact sum to rounding
    /// (tests/sea.rs checks 1e-12 of each quantity's largest magnitude over 3 hours), the same
    /// bits whatever was evaluated before.
    pub fn at(&self, t: f64) -> Quantities {
        if self.lanes.omega.is_empty() {
            return [[0.0; 3]; 3];
        }
        let index = (t / self.length).floor();
        // a time that is not finite, or beyond 2^52 windows: the exact sum
        if !t.is_finite() || index.abs() >= 4.5e15 {
            return self.exact(t);
        }
        let half = 0.5 * self.length;
        let centre = (index + 0.5) * self.length;
        let x = (t - centre) / half;
        let mut cache = self.cache.0.lock().unwrap_or_else(|e| e.into_inner());
        let slot = if cache.windows[cache.recent].index == index {
            cache.recent
        } else if cache.windows[1 - cache.recent].index == index {
            1 - cache.recent
        } else {
            let slot = 1 - cache.recent;
            cache.windows[slot] = self.window(index, centre, half);
            slot
        };
        cache.recent = slot;
        clenshaw(&cache.windows[slot].coefficients, x)
    }

    /// The interpolant of window `index` (centre `centre`, half-width `half`) from the exact
    /// sum at its Chebyshev points c + s_j, s_j = h x_j: each component's phase at the centre,
    /// reduced accurately ([`reduced_phase`]), plus omega s_j (c + s_j rounded to a double
    /// would be off by up to half an ulp of t, times omega).
    fn window(&self, index: f64, centre: f64, half: f64) -> Window {
        let table = chebyshev_table();
        let offsets: [f64x4; NODES] = std::array::from_fn(|j| f64x4::splat(half * table[1][j]));
        let c = f64x4::splat(centre);
        // per point: q, q', q'' of the three degrees of freedom, four components per lane
        let mut sums = [[[f64x4::ZERO; 3]; 3]; NODES];
        for ((omega, phase), amp) in self
            .lanes
            .omega
            .iter()
            .zip(&self.lanes.phase)
            .zip(&self.lanes.amp)
        {
            let w = f64x4::from(*omega);
            let w2 = w * w;
            let r = reduced_phase(w, c, f64x4::from(*phase));
            let re: [f64x4; 3] = std::array::from_fn(|k| f64x4::from(amp[2 * k]));
            let im: [f64x4; 3] = std::array::from_fn(|k| f64x4::from(amp[2 * k + 1]));
            for (sum, s_j) in sums.iter_mut().zip(&offsets) {
                let (s, co) = (r + w * *s_j).sin_cos();
                for k in 0..3 {
                    let x = re[k] * co - im[k] * s;
                    sum[0][k] += x;
                    sum[1][k] -= w * (re[k] * s + im[k] * co);
                    sum[2][k] -= w2 * x;
                }
            }
        }
        let values: [[f64x4; 3]; NODES] = std::array::from_fn(|j| {
            let q = &sums[j];
            std::array::from_fn(|k| {
                f64x4::from([
                    q[0][k].reduce_add(),
                    q[1][k].reduce_add(),
                    q[2][k].reduce_add(),
                    0.0,
                ])
            })
        });
        let scale = f64x4::splat(2.0 / NODES as f64);
        let mut coefficients = [[f64x4::ZERO; NODES]; 3];
        for (k, ck) in coefficients.iter_mut().enumerate() {
            for (n, c) in ck.iter_mut().enumerate() {
                let row = &table[n];
                let mut s = f64x4::ZERO;
                for (j, v) in values.iter().enumerate() {
                    s += v[k] * f64x4::splat(row[j]);
                }
                *c = s * scale;
            }
            ck[0] *= f64x4::splat(0.5);
        }
        Window {
            index,
            coefficients,
        }
    }
}

/// What the phase reduction needs of a number: f64, or four of them in a vector.
trait Lane:
    Copy + std::ops::Add<Output = Self> + std::ops::Sub<Output = Self> + std::ops::Mul<Output = Self>
{
    fn splat(x: f64) -> Self;
    fn round(self) -> Self;
}

impl Lane for f64 {
    fn splat(x: f64) -> Self {
        x
    }
    fn round(self) -> Self {
        f64::round(self)
    }
}

impl Lane for f64x4 {
    fn splat(x: f64) -> Self {
        f64x4::splat(x)
    }
    fn round(self) -> Self {
        f64x4::round(self)
    }
}

/// (a b, its rounding error) exactly, by Veltkamp's splitting and Dekker's product (plain
/// arithmetic, so the same on every platform; no overflow for |a|, |b| < 1e150).
fn two_product<L: Lane>(a: L, b: L) -> (L, L) {
    let split = |x: L| {
        let c = L::splat(134_217_729.0) * x;
        let hi = c - (c - x);
        (hi, x - hi)
    };
    let p = a * b;
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    let e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
    (p, e)
}

/// omega t + eps reduced by a multiple of 2 pi (to within about [-pi, pi] of eps), with an
/// error of a few ulp of pi however large omega t: the product's rounding error kept, 2 pi
/// taken as the double nearest it plus the remainder. In plain f64, omega t + eps is off by up
/// to half an ulp of omega t (2e-12 rad after 3 hours at 1.5 rad/s).
fn reduced_phase<L: Lane>(omega: L, t: L, phase: L) -> L {
    const TAU: f64 = std::f64::consts::TAU;
    /// 2 pi - TAU.
    const TAU_LO: f64 = 2.449_293_598_294_706_4e-16;
    let (p, e) = two_product(omega, t);
    let n = (p * L::splat(1.0 / TAU)).round();
    let (h, l) = two_product(n, L::splat(TAU));
    // p - h is exact (Sterbenz: h is within a factor of 2 of p, or 0)
    ((p - h) + (e - l)) - n * L::splat(TAU_LO) + phase
}

/// The phase omega t + eps of a component at `t`, reduced accurately ([`reduced_phase`]).
pub(crate) fn phase_at(omega: f64, t: f64, phase: f64) -> f64 {
    reduced_phase(omega, t, phase)
}

/// sum_n c_n T_n(x) by Clenshaw's recurrence, for the nine quantities at once.
fn clenshaw(c: &[[f64x4; NODES]; 3], x: f64) -> Quantities {
    let mut out = [[0.0; 3]; 3];
    for (k, c) in c.iter().enumerate() {
        let v = clenshaw1(c, x).to_array();
        out[0][k] = v[0];
        out[1][k] = v[1];
        out[2][k] = v[2];
    }
    out
}

/// sum_n c_n T_n(x) for one vector of coefficients, two terms per turn (so that b_{n+1} and
/// b_{n+2} trade places without a copy).
#[inline(always)]
fn clenshaw1(c: &[f64x4; NODES], x: f64) -> f64x4 {
    const _: () = assert!(
        DEGREE.is_multiple_of(2),
        "the loop takes the terms 1..=DEGREE in pairs"
    );
    let x = f64x4::splat(x);
    let x2 = x + x;
    // p = b_{n+1}, q = b_{n+2}
    let (mut p, mut q) = (f64x4::ZERO, f64x4::ZERO);
    for pair in c[1..].rchunks_exact(2) {
        q = pair[1] + x2 * p - q;
        p = pair[0] + x2 * q - p;
    }
    c[0] + x * p - q
}

#[cfg(test)]
mod tests {
    use super::*;

    fn terms() -> Vec<Term> {
        (0..37)
            .map(|i| {
                let f = i as f64;
                Term {
                    omega: 0.3 + 0.09 * f,
                    phase: 0.7 * f,
                    amplitude: [
                        Complex::new(1.0 / (1.0 + f), 0.1),
                        Complex::new(0.01, -0.02 * f),
                        Complex::new(-0.5, 0.3 / (1.0 + f)),
                    ],
                }
            })
            .collect()
    }

    #[test]
    fn windows_reproduce_the_exact_sum_and_do_not_depend_on_the_order() {
        let s = WaveSynthesis::new(&terms());
        assert!((s.window_length() - 9.0 / (0.3 + 0.09 * 36.0)).abs() < 1e-12);
        let times: Vec<f64> = (0..400).map(|i| 1e4 - 3.7 * i as f64).collect();
        let mut size = [[0.0f64; 3]; 3];
        let mut diff = [[0.0f64; 3]; 3];
        for &t in &times {
            let (a, e) = (s.at(t), s.exact(t));
            for i in 0..3 {
                for k in 0..3 {
                    size[i][k] = size[i][k].max(e[i][k].abs());
                    diff[i][k] = diff[i][k].max((a[i][k] - e[i][k]).abs());
                }
            }
            // a fresh cache gives the same bits
            assert_eq!(WaveSynthesis::new(&terms()).at(t), s.at(t));
        }
        for i in 0..3 {
            for k in 0..3 {
                assert!(
                    diff[i][k] < 1e-13 * size[i][k],
                    "{i} {k}: {diff:?} {size:?}"
                );
            }
        }
    }

    #[test]
    fn nothing_to_sum_is_zero_and_a_bad_time_is_not_finite() {
        assert_eq!(WaveSynthesis::new(&[]).at(3.0), [[0.0; 3]; 3]);
        let s = WaveSynthesis::new(&terms());
        assert!(s.at(f64::NAN)[0][0].is_nan());
    }
}
