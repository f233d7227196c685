//! The rotator's rates and accelerations when a host gives only its pose: where they come from
//! ([`DerivativeSource`]) and the estimate from the pose at the last communication points
//! ([`History`], [`estimate`], [`estimate_window`]).
//!
//! [`estimate`] differentiates the quadratic through the last three points: exact for a
//! quadratic, no lag, but a pose record interpolated linearly between coarser samples (fmpy
//! does so between the rows of an input table) has a kink at every sample, and three points
//! around a kink give an acceleration spike of (change of slope) / step. [`estimate_window`]
//! fits a quadratic by least squares over the poses of the last `window` seconds instead and
//! differentiates it at the newest point: still exact for a quadratic (no lag for motion that
//! is locally quadratic over the window), the kinks averaged over several samples. The price:
//! motion that changes within the window (its third derivative) is smoothed, an error of about
//! jerk * window / 2 in the acceleration, and noise on the newest pose still passes (an
//! endpoint fit). A window of two to five sample intervals of the record suits.
//!
//! [`auto_windows`] chooses that window from the poses themselves (`rotator.window` < 0, the
//! default): per axis, how many communication points lie between the changes the host makes,
//! seen in the history. A pose that changes at a point is an event of order 1 (it differs
//! from the one before), a slope that changes is an event of order 2 (the pose leaves the
//! line through the two before); a record held piecewise constant has order-1 events only at
//! its samples, a record interpolated linearly has order-2 events only at its samples, smooth
//! motion has both at every point. The spacing is the larger of the two orders' median gaps
//! between events; one point (changes at every step) gives window 0 (the three-point estimate,
//! as before), more give [`AUTO_INTERVALS`] times that spacing in seconds, at most
//! [`AUTO_MAX_WINDOW`]. An axis without events (constant or exactly linear over the history)
//! is exact with any window.

#![allow(clippy::needless_range_loop)] // one index runs over the six axes of several arrays

/// How the rotator's rates and accelerations are obtained (`rotator.derivatives`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DerivativeSource {
    /// 0: the rate and acceleration inputs as given (zero when not connected).
    Inputs = 0,
    /// 1: from `fmi2SetRealInputDerivatives` on the pose inputs (orders 1 and 2).
    InputDerivatives = 1,
    /// 2: estimated from the pose inputs at the last three communication points (finite
    /// differences of the quadratic through them).
    History = 2,
    /// 3 (default): per axis, the rate/acceleration inputs when the host has set either,
    /// else input derivatives when set, else the pose history.
    Auto = 3,
}

impl DerivativeSource {
    /// The source with this code; an unknown code is [`Self::Auto`].
    pub fn from_i32(v: i32) -> Self {
        match v {
            0 => Self::Inputs,
            1 => Self::InputDerivatives,
            2 => Self::History,
            _ => Self::Auto,
        }
    }
}

/// How many poses a [`History`] holds at most.
pub const HISTORY_CAPACITY: usize = 128;

/// How many of the input record's sample intervals the automatic window spans.
pub const AUTO_INTERVALS: f64 = 4.0;

/// The automatic window's upper bound (s): `rotator.window`'s maximum.
pub const AUTO_MAX_WINDOW: f64 = 0.1;

/// The change from the pose expected at a point (the one before for order 1, the line
/// through the two before for order 2) that counts as an event, relative to the poses'
/// magnitude: 64 roundings, above the rounding of a host's linear interpolation, far below
/// the change that smooth motion makes in a step (a 1 ms step sees a h^2 = 1e-6 a).
const EVENT_TOLERANCE: f64 = 64.0 * f64::EPSILON;

/// The pose inputs at the last (up to [`HISTORY_CAPACITY`]) communication points, times
/// increasing, with the events each point shows ([`auto_windows`]).
#[derive(Debug, Clone, Copy)]
pub struct History {
    /// The points are `pts[start..start + len]`; new ones are written after them, and the
    /// held ones are moved to the front only when the buffer's end is reached (once per
    /// [`HISTORY_CAPACITY`] points, not at every push).
    buf: [(f64, [f64; 6]); 2 * HISTORY_CAPACITY],
    start: usize,
    len: usize,
    /// Per axis j: events[j] = the points (bit k = the k-th held) whose pose changed (order
    /// 1), events[6 + j] = whose slope changed (order 2), judged from the points before them in
    /// the history when they were added (so the same points pushed again give the same bits
    /// from index 2 on).
    events: [u128; 12],
}

impl Default for History {
    fn default() -> Self {
        Self {
            buf: [(0.0, [0.0; 6]); 2 * HISTORY_CAPACITY],
            start: 0,
            len: 0,
            events: [0; 12],
        }
    }
}

/// The events of `p` at `t` after the points `before` (the last up to two, oldest first): bit
/// j of the result for order 1 on axis j, bit 6 + j for order 2.
fn events_of(before: &[(f64, [f64; 6])], t: f64, p: &[f64; 6]) -> u16 {
    let mut bits = 0;
    let n = before.len();
    let Some(&(t1, p1)) = before.last() else {
        return 0;
    };
    for j in 0..6 {
        let scale = p[j].abs().max(p1[j].abs());
        if (p[j] - p1[j]).abs() > EVENT_TOLERANCE * scale {
            bits |= 1 << j;
        }
    }
    if n >= 2 {
        let (t0, p0) = before[n - 2];
        let ratio = (t - t1) / (t1 - t0);
        for j in 0..6 {
            let line = (p1[j] - p0[j]) * ratio;
            let scale = p[j].abs().max(p1[j].abs()).max(p0[j].abs());
            if (p[j] - p1[j] - line).abs() > EVENT_TOLERANCE * scale {
                bits |= 1 << (6 + j);
            }
        }
    }
    bits
}

impl History {
    /// The points held, oldest first.
    pub fn points(&self) -> &[(f64, [f64; 6])] {
        &self.buf[self.start..self.start + self.len]
    }

    /// Drops the oldest `n` points (at most all).
    fn drop_oldest(&mut self, n: usize) {
        let n = n.min(self.len);
        self.start += n;
        self.len -= n;
        for e in &mut self.events {
            *e = e.checked_shr(n as u32).unwrap_or(0);
        }
    }

    /// Adds the pose at `t`, dropping points at or after `t` (a restart or a repeated point).
    pub fn push(&mut self, t: f64, pose: [f64; 6]) {
        let before = self.len;
        while self.len > 0 {
            let tl = self.buf[self.start + self.len - 1].0;
            if tl < t && (t - tl) > 1e-12 * t.abs().max(1.0) {
                break;
            }
            self.len -= 1;
        }
        if self.len < before {
            let held = !(u128::MAX.checked_shl(self.len as u32).unwrap_or(0));
            for e in &mut self.events {
                *e &= held;
            }
        }
        let pts = self.points();
        let bits = events_of(&pts[pts.len().saturating_sub(2)..], t, &pose);
        if self.len == HISTORY_CAPACITY {
            self.start += 1;
            self.len -= 1;
            for e in &mut self.events {
                *e >>= 1;
            }
        }
        if self.start + self.len == self.buf.len() {
            self.buf.copy_within(self.start..self.start + self.len, 0);
            self.start = 0;
        }
        self.buf[self.start + self.len] = (t, pose);
        let mut rest = bits;
        while rest != 0 {
            self.events[rest.trailing_zeros() as usize] |= 1 << self.len;
            rest &= rest - 1;
        }
        self.len += 1;
    }

    /// Drops the points older than `t_min`, keeping at least the newest three.
    pub fn keep_since(&mut self, t_min: f64) {
        let old = self.points().iter().take_while(|(t, _)| *t < t_min).count();
        self.drop_oldest(old.min(self.len.saturating_sub(3)));
    }
}

/// The spacing, in communication points, of the events of `order` (1 or 2) on `axis` in `h`:
/// the median gap between consecutive events; with one event, the longer of the stretches
/// without one before and after it; `None` without events. Only points from index `order` on
/// are looked at (their events do not depend on points that left the history).
fn event_spacing(h: &History, axis: usize, order: usize) -> Option<usize> {
    let n = h.len;
    let bits = h.events[axis + 6 * (order - 1)] & (u128::MAX << order);
    if bits == 0 {
        return None;
    }
    // the common case first: an event at every point looked at
    let held = u128::MAX.checked_shl(n as u32).map_or(u128::MAX, |x| !x);
    if bits == held & (u128::MAX << order) {
        return Some(1);
    }
    let count = bits.count_ones() as usize;
    let first = bits.trailing_zeros() as usize;
    let last = 127 - bits.leading_zeros() as usize;
    if count == 1 {
        return Some((first + 1 - order).max(n - 1 - last));
    }
    // the median (the upper one of an even count) of the m = count - 1 gaps: 1 when more than
    // half of them are 1 (events at consecutive points), counted at once
    let m = count - 1;
    if (bits & (bits >> 1)).count_ones() as usize > m / 2 {
        return Some(1);
    }
    let mut gaps = [0usize; HISTORY_CAPACITY];
    let mut rest = bits >> first; // an event at bit 0
    for g in gaps.iter_mut().take(m) {
        rest >>= 1;
        let z = rest.trailing_zeros() as usize; // the next event is z + 1 points on
        *g = z + 1;
        rest >>= z;
    }
    let (_, median, _) = gaps[..m].select_nth_unstable(m / 2);
    Some(*median)
}

/// The automatic fit window (s) per axis from the events in `h` (see the module's
/// documentation): 0 when the pose changes at every point, else [`AUTO_INTERVALS`] event
/// spacings (at most [`AUTO_MAX_WINDOW`]); `None` for an axis without events.
pub fn auto_windows(h: &History) -> [Option<f64>; 6] {
    let pts = h.points();
    let n = pts.len();
    let mut out = [None; 6];
    if n < 2 {
        return out;
    }
    let step = (pts[n - 1].0 - pts[0].0) / (n - 1) as f64;
    for j in 0..6 {
        if h.events[j] | h.events[6 + j] == 0 {
            continue; // constant over the history (the common case of an unused axis)
        }
        let spacing = event_spacing(h, j, 1).max(event_spacing(h, j, 2));
        out[j] = spacing.map(|k| {
            if k <= 1 {
                0.0
            } else {
                (AUTO_INTERVALS * k as f64 * step).min(AUTO_MAX_WINDOW)
            }
        });
    }
    out
}

/// Rates and accelerations at the newest point of `h` with the windows of [`auto_windows`]:
/// [`estimate_window`] once per distinct window (an axis without events takes the first
/// axis's window that has one, or 0).
pub fn estimate_auto(h: &History) -> ([f64; 6], [f64; 6]) {
    let w = auto_windows(h);
    let fallback = w.iter().flatten().next().copied().unwrap_or(0.0);
    let w = w.map(|x| x.unwrap_or(fallback));
    if w.iter().all(|x| *x == w[0]) {
        return estimate_window(h.points(), w[0]);
    }
    let mut v = [0.0; 6];
    let mut a = [0.0; 6];
    let mut done = [false; 6];
    for j in 0..6 {
        if done[j] {
            continue;
        }
        let (vj, aj) = estimate_window(h.points(), w[j]);
        for k in j..6 {
            if !done[k] && w[k] == w[j] {
                (v[k], a[k], done[k]) = (vj[k], aj[k], true);
            }
        }
    }
    (v, a)
}

/// Rates and accelerations at the newest point of `h` (times increasing): with `window` > 0
/// from the least-squares quadratic through the points of the last `window` seconds (at least
/// three), else (or with fewer than four points in the window) from [`estimate`] of the last
/// three.
pub fn estimate_window(h: &[(f64, [f64; 6])], window: f64) -> ([f64; 6], [f64; 6]) {
    let n = h.len();
    let Some(&(tn, pn)) = h.last() else {
        return ([0.0; 6], [0.0; 6]);
    };
    if window <= 0.0 {
        return estimate(&h[n.saturating_sub(3)..]);
    }
    // the points within the window are a suffix (times increase): counted from the newest
    let inside = h
        .iter()
        .rev()
        .take_while(|(t, _)| tn - *t <= window * (1.0 + 1e-9))
        .count();
    let pts = &h[(n - inside).min(n.saturating_sub(3))..];
    if pts.len() < 4 {
        return estimate(&h[n.saturating_sub(3)..]);
    }
    // p(t) = c0 + c1 s + c2 s^2 with s = (t - tn) / scale, normal equations per axis
    let scale = (tn - pts[0].0).max(f64::MIN_POSITIVE);
    let mut m = nalgebra::Matrix3::<f64>::zeros();
    let mut rhs = nalgebra::Matrix3x6::<f64>::zeros();
    for (t, p) in pts {
        let s = (t - tn) / scale;
        let basis = nalgebra::Vector3::new(1.0, s, s * s);
        m += basis * basis.transpose();
        for j in 0..6 {
            rhs.column_mut(j).axpy(p[j] - pn[j], &basis, 1.0);
        }
    }
    let Some(c) = m.cholesky().map(|ch| ch.solve(&rhs)) else {
        return estimate(&h[n.saturating_sub(3)..]);
    };
    let mut v = [0.0; 6];
    let mut a = [0.0; 6];
    for j in 0..6 {
        v[j] = c[(1, j)] / scale;
        a[j] = 2.0 * c[(2, j)] / (scale * scale);
    }
    (v, a)
}

/// Rates and accelerations at the newest point of `h` (up to 3 points, times increasing) from
/// the quadratic through them.
pub fn estimate(h: &[(f64, [f64; 6])]) -> ([f64; 6], [f64; 6]) {
    let mut v = [0.0; 6];
    let mut a = [0.0; 6];
    match h.len() {
        2 => {
            let (t0, p0) = h[0];
            let (t1, p1) = h[1];
            for j in 0..6 {
                v[j] = (p1[j] - p0[j]) / (t1 - t0);
            }
        }
        3 => {
            let (t0, p0) = h[0];
            let (t1, p1) = h[1];
            let (t2, p2) = h[2];
            for j in 0..6 {
                let d01 = (p1[j] - p0[j]) / (t1 - t0);
                let d12 = (p2[j] - p1[j]) / (t2 - t1);
                let d012 = (d12 - d01) / (t2 - t0);
                a[j] = 2.0 * d012;
                v[j] = d12 + d012 * (t2 - t1);
            }
        }
        _ => {}
    }
    (v, a)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn window_fit_is_exact_for_a_quadratic_and_smooths_kinks() {
        let q = |t: f64| [0.0, 0.0, 1.0 + 2.0 * t + 1.5 * t * t, 0.0, 0.0, 0.0];
        let mut h = History::default();
        for k in 0..60 {
            h.push(k as f64 * 1e-3, q(k as f64 * 1e-3));
        }
        h.keep_since(0.059 - 0.03);
        assert_eq!(h.points().len(), 31);
        let (v, a) = estimate_window(h.points(), 0.03);
        assert!((v[2] - (2.0 + 3.0 * 0.059)).abs() < 1e-9, "{}", v[2]);
        assert!((a[2] - 3.0).abs() < 1e-6, "{}", a[2]);
        // sin(t) sampled every 10 ms, interpolated linearly, seen every 1 ms
        let lin = |t: f64| {
            let k = (t / 0.01).floor();
            let (t0, t1) = (k * 0.01, (k + 1.0) * 0.01);
            t0.sin() + (t1.sin() - t0.sin()) * (t - t0) / 0.01
        };
        let mut worst3 = 0.0_f64;
        let mut worst = 0.0_f64;
        let mut h = History::default();
        for k in 0..2000 {
            let t = 1.0 + k as f64 * 1e-3;
            h.push(t, [lin(t), 0.0, 0.0, 0.0, 0.0, 0.0]);
            h.keep_since(t - 0.04);
            if k > 100 {
                let (_, a3) = estimate(&h.points()[h.points().len() - 3..]);
                let (_, a) = estimate_window(h.points(), 0.04);
                worst3 = worst3.max((a3[0] + t.sin()).abs());
                worst = worst.max((a[0] + t.sin()).abs());
            }
        }
        assert!(worst3 > 1.0, "three points: acceleration error {worst3}");
        assert!(worst < 0.1, "40 ms window: acceleration error {worst}");
    }

    /// A 10 ms record of `f` as a host at 1 ms steps sees it: interpolated linearly like
    /// fmpy (weights of the two rows), or held piecewise constant.
    fn record(f: impl Fn(f64) -> f64, t: f64, linear: bool) -> f64 {
        let k = (t / 0.01 + 1e-9).floor();
        let (t0, t1) = (k * 0.01, (k + 1.0) * 0.01);
        if !linear {
            return f(t0);
        }
        let w1 = (t - t0) / (t1 - t0);
        (1.0 - w1) * f(t0) + w1 * f(t1)
    }

    #[test]
    fn automatic_window_is_zero_for_poses_that_change_at_every_point() {
        // smooth motion on two axes, the others constant, seen every 1 ms: window 0, the
        // three-point estimate bit for bit (what rotator.window = 0 gave)
        let mut h = History::default();
        for k in 0..400 {
            let t = k as f64 * 1e-3;
            h.push(
                t,
                [0.0, 0.3, (1.5 * t).sin(), 0.0, 0.05 * (0.7 * t).cos(), 0.0],
            );
            let w = auto_windows(&h);
            if k >= 2 {
                assert_eq!(w[2], Some(0.0), "t = {t}");
                assert_eq!(w[4], Some(0.0), "t = {t}");
            }
            for j in [0, 1, 3, 5] {
                assert_eq!(w[j], None, "axis {j} is constant");
            }
            let pts = h.points();
            let auto = estimate_auto(&h);
            let three = estimate(&pts[pts.len().saturating_sub(3)..]);
            assert_eq!(format!("{auto:?}"), format!("{three:?}"), "t = {t}");
        }
        assert_eq!(h.points().len(), HISTORY_CAPACITY);
    }

    #[test]
    fn automatic_window_is_four_sample_intervals_of_a_coarser_record() {
        // the paper's heave (offset by 1000 m, so that rounding is relative to a large pose) as
        // a 10 ms record, interpolated or held, at 1 ms steps: 0.04 s once a change was seen
        let heave = |t: f64| 1000.0 + (0.5 * std::f64::consts::PI * t).sin();
        for linear in [true, false] {
            let mut h = History::default();
            let mut worst3 = 0.0_f64;
            let mut worst = 0.0_f64;
            for k in 0..3000 {
                let t = k as f64 * 1e-3;
                h.push(t, [0.0, 0.0, record(heave, t, linear), 0.0, 0.0, 0.0]);
                let w = auto_windows(&h)[2];
                if k > 20 {
                    let w = w.unwrap();
                    assert!((w - 0.04).abs() < 1e-12, "linear {linear}, t = {t}: {w}");
                }
                if k > 100 && linear {
                    // acceleration against the exact -(pi/2)^2 sin
                    let exact = -(0.5 * std::f64::consts::PI).powi(2) * (heave(t) - 1000.0);
                    let (_, a3) = estimate(&h.points()[h.points().len() - 3..]);
                    let (_, a) = estimate_auto(&h);
                    worst3 = worst3.max((a3[2] - exact).abs());
                    worst = worst.max((a[2] - exact).abs());
                }
            }
            if linear {
                assert!(worst3 > 10.0, "three points: acceleration error {worst3}");
                assert!(worst < 0.1, "automatic window: acceleration error {worst}");
            }
        }
    }

    #[test]
    fn automatic_window_takes_the_first_change_and_follows_the_host() {
        // linear from rest: no slope change in the first 10 ms (window 0, exact for a line),
        // the kink at 10 ms seen at 11 ms gives 10 intervals at once
        let f = |t: f64| 2.0 * t * t;
        let mut h = History::default();
        for k in 0..=11 {
            let t = k as f64 * 1e-3;
            h.push(t, [record(f, t, true), 0.0, 0.0, 0.0, 0.0, 0.0]);
            let w = auto_windows(&h)[0];
            match k {
                0 => assert_eq!(w, None),
                1..=10 => assert_eq!(w, Some(0.0), "k = {k}"),
                _ => assert!((w.unwrap() - 0.04).abs() < 1e-12, "{w:?}"),
            }
        }
        // the host then changes the pose at every point: back to 0 within half the history
        let mut k = 12;
        while auto_windows(&h)[0] != Some(0.0) {
            let t = k as f64 * 1e-3;
            h.push(t, [f(t), 0.0, 0.0, 0.0, 0.0, 0.0]);
            k += 1;
            assert!(
                k < 12 + HISTORY_CAPACITY / 2 + 2,
                "still {:?}",
                auto_windows(&h)
            );
        }
        // the same points again (an FMU state restored) give the same windows
        let mut again = History::default();
        for (t, p) in h.points() {
            again.push(*t, *p);
        }
        assert_eq!(auto_windows(&again), auto_windows(&h));
        // a record held over 30 ms at 1 ms steps: 0.1 s at most (4 x 30 ms = 0.12 s)
        let mut h = History::default();
        for k in 0..128 {
            let t = k as f64 * 1e-3;
            let held = ((t / 0.03 + 1e-9).floor() * 0.03).cos();
            h.push(t, [0.0, held, 0.0, 0.0, 0.0, 0.0]);
        }
        assert_eq!(auto_windows(&h)[1], Some(AUTO_MAX_WINDOW));
    }

    /// [`event_spacing`] straight from the points held: the events recomputed from them, the
    /// gaps listed and sorted.
    fn spacing_from_points(h: &History, axis: usize, order: usize) -> Option<usize> {
        let pts = h.points();
        let n = pts.len();
        let ev: Vec<usize> = (order..n)
            .filter(|&k| {
                events_of(&pts[k - order..k], pts[k].0, &pts[k].1) >> (axis + 6 * (order - 1)) & 1
                    == 1
            })
            .collect();
        match ev.len() {
            0 => None,
            1 => Some((ev[0] + 1 - order).max(n - 1 - ev[0])),
            m => {
                let mut gaps: Vec<usize> = ev.windows(2).map(|w| w[1] - w[0]).collect();
                gaps.sort();
                Some(gaps[(m - 1) / 2])
            }
        }
    }

    #[test]
    fn event_bits_follow_the_points_held_through_pushes_restarts_and_drops() {
        // pseudo-random poses: runs held, linear, smooth or jumping, with repeated times
        // (restarts) and drops by keep_since, past several compactions of the buffer
        let mut seed = 12345_u64;
        let mut next = move || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 33) as usize
        };
        let mut h = History::default();
        let mut t = 0.0;
        let mut p = [0.0; 6];
        let mut slope = [0.0; 6];
        let mut full = 0;
        for i in 0..3000 {
            match next() % 200 {
                0..=9 => t -= 0.003 * (next() % 4) as f64, // a restart: drops the points after t
                10 => h.keep_since(t - 1e-3 * (next() % 80) as f64),
                _ => {}
            }
            t += 1e-3;
            for j in 0..6 {
                match (next() >> (4 * j)) % 7 {
                    0 => slope[j] = (next() % 100) as f64 * 1e-3,
                    1 => p[j] += 0.5,
                    2 => p[j] += (t * 7.0).sin() * 1e-4,
                    _ => {}
                }
                if j % 2 == 0 {
                    p[j] += slope[j] * 1e-3;
                }
            }
            h.push(t, p);
            full += usize::from(h.points().len() == HISTORY_CAPACITY);
            for j in 0..6 {
                for order in [1, 2] {
                    assert_eq!(
                        event_spacing(&h, j, order),
                        spacing_from_points(&h, j, order),
                        "push {i}, axis {j}, order {order}"
                    );
                }
            }
        }
        assert!(full > 500, "the history was full at {full} pushes");
    }

    #[test]
    fn automatic_window_is_per_axis() {
        // heave smooth at every point, roll from a 10 ms record: 0 for one, 0.04 s for the other
        let mut h = History::default();
        for k in 0..200 {
            let t = k as f64 * 1e-3;
            h.push(
                t,
                [
                    0.0,
                    0.0,
                    t.sin(),
                    record(|t| 0.1 * t.cos(), t, true),
                    0.0,
                    0.0,
                ],
            );
        }
        let w = auto_windows(&h);
        assert_eq!(w[2], Some(0.0));
        assert!((w[3].unwrap() - 0.04).abs() < 1e-12, "{w:?}");
        let (v, a) = estimate_auto(&h);
        let (v0, a0) = estimate_window(h.points(), 0.0);
        let (v4, a4) = estimate_window(h.points(), w[3].unwrap());
        assert_eq!((v[2], a[2]), (v0[2], a0[2]));
        assert_eq!((v[3], a[3]), (v4[3], a4[3]));
        assert!((a[3] + 0.1 * 0.199_f64.cos()).abs() < 0.01, "{}", a[3]);
    }

    #[test]
    fn history_estimate_is_exact_for_a_quadratic() {
        let p = |t: f64| [0.0, 0.0, 1.0 + 2.0 * t + 1.5 * t * t, 0.0, 0.0, 0.0];
        let h = [(0.0, p(0.0)), (0.1, p(0.1)), (0.25, p(0.25))];
        let (v, a) = estimate(&h);
        assert!((v[2] - (2.0 + 3.0 * 0.25)).abs() < 1e-12);
        assert!((a[2] - 3.0).abs() < 1e-12);
    }
}
