//! Rest-to-rest time scalings `s(t)`: `s(0) = 0`, `s(T) = 1`, `ṡ(0) = ṡ(T) = 0` (Lynch & Park,
//! *Modern Robotics*, 2017, §9.2).
//!
//! A straight joint-space segment from `q₀` to `q₁` is `q(t) = q₀ + s(t) (q₁ − q₀)`, so every
//! joint shares one scaling: the joints start, peak and stop together (they are synchronised),
//! and joint `k`'s velocity and acceleration are `|Δ_k| ṡ` and `|Δ_k| s̈`. The peaks of `ṡ` and
//! `s̈` are known in closed form for each profile, which makes the shortest duration that
//! respects given velocity and acceleration caps exact:
//!
//! | profile | `s(τ)`, `τ = t/T` | peak `ṡ` | peak `|s̈|` |
//! |---|---|---|---|
//! | cubic | `3τ² − 2τ³` (eq. 9.7) | `3 / (2T)` at `τ = ½` | `6 / T²` at `τ = 0, 1` |
//! | quintic | `10τ³ − 15τ⁴ + 6τ⁵` (eq. 9.9) | `15 / (8T)` at `τ = ½` | `10 / (√3 T²)` at `τ = ½ ∓ √3/6` |
//! | trapezoidal | accelerate at `a` for `t_a`, coast at `v = a t_a`, decelerate (§9.2.2.2) | `v` | `a` |
//!
//! The cubic starts and ends with a jump in acceleration; the quintic also starts and ends at
//! zero acceleration; the trapezoid is the time-optimal profile under the two caps
//! (bang-coast-bang).

/// The shape of a time scaling.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Profile {
    /// Fifth-order polynomial: zero velocity and acceleration at both ends (the default).
    #[default]
    Quintic,
    /// Third-order polynomial: zero velocity at both ends.
    Cubic,
    /// Constant acceleration, constant velocity, constant deceleration (a triangle when the
    /// velocity cap is not reached).
    Trapezoidal,
}

/// Peak `ṡ·T` of the cubic scaling.
pub const CUBIC_PEAK_RATE: f64 = 1.5;
/// Peak `|s̈|·T²` of the cubic scaling.
pub const CUBIC_PEAK_ACCEL: f64 = 6.0;
/// Peak `ṡ·T` of the quintic scaling.
pub const QUINTIC_PEAK_RATE: f64 = 15.0 / 8.0;
/// Peak `|s̈|·T²` of the quintic scaling: `10/√3`.
pub const QUINTIC_PEAK_ACCEL: f64 = 5.773_502_691_896_258;

/// A rest-to-rest scaling of duration `T` from `s = 0` to `s = 1`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimeScaling {
    /// The shape.
    pub profile: Profile,
    /// Duration `T` \[s\] (zero for a segment that does not move).
    pub duration: f64,
    /// Trapezoid only: the acceleration (and deceleration) time `t_a ≤ T/2` \[s\].
    pub accel_time: f64,
}

impl TimeScaling {
    /// A cubic or quintic scaling of duration `duration` \[s\]. For a trapezoid use
    /// [`TimeScaling::trapezoidal`].
    pub fn polynomial(profile: Profile, duration: f64) -> Self {
        Self { profile, duration, accel_time: duration / 3.0 }
    }

    /// A trapezoidal scaling of duration `duration` \[s\] whose acceleration is `accel_cap`
    /// \[1/s²\] (in units of `s`): `t_a (T − t_a) = 1/a`, the smaller root. When `T` is too short
    /// for that (`a T² < 4`) it is the triangle `t_a = T/2` (whose acceleration `4/T²` is then
    /// above the cap). With no cap (`a` infinite or not positive) `t_a = T/3`.
    ///
    /// At the shortest duration of [`TimeScaling::shortest`] this is that time-optimal profile.
    pub fn trapezoidal(duration: f64, accel_cap: f64) -> Self {
        let t = duration;
        let accel_time = if !(accel_cap.is_finite() && accel_cap > 0.0) {
            t / 3.0
        } else {
            let disc = t * t - 4.0 / accel_cap;
            if disc <= 0.0 { 0.5 * t } else { 0.5 * (t - disc.sqrt()) }
        };
        Self { profile: Profile::Trapezoidal, duration, accel_time }
    }

    /// The scaling of `profile` with duration `duration` \[s\]; `accel_cap` shapes a trapezoid.
    pub fn with_duration(profile: Profile, duration: f64, accel_cap: f64) -> Self {
        match profile {
            Profile::Trapezoidal => Self::trapezoidal(duration, accel_cap),
            p => Self::polynomial(p, duration),
        }
    }

    /// The shortest scaling of `profile` whose `ṡ` stays within `rate_cap` \[1/s\] and `|s̈|`
    /// within `accel_cap` \[1/s²\] (either may be infinite). Both caps infinite give a zero
    /// duration.
    pub fn shortest(profile: Profile, rate_cap: f64, accel_cap: f64) -> Self {
        let by_rate = |peak: f64| if rate_cap.is_finite() { peak / rate_cap } else { 0.0 };
        let by_accel = |peak: f64| if accel_cap.is_finite() { (peak / accel_cap).sqrt() } else { 0.0 };
        match profile {
            Profile::Cubic => {
                Self::polynomial(profile, by_rate(CUBIC_PEAK_RATE).max(by_accel(CUBIC_PEAK_ACCEL)))
            }
            Profile::Quintic => {
                Self::polynomial(profile, by_rate(QUINTIC_PEAK_RATE).max(by_accel(QUINTIC_PEAK_ACCEL)))
            }
            Profile::Trapezoidal => {
                let t = match (rate_cap.is_finite(), accel_cap.is_finite()) {
                    // No acceleration cap: the T/3 blend, whose coast speed is 1.5/T.
                    (_, false) => by_rate(1.5),
                    // Bang-coast-bang when the coast speed is reached (v²/a ≤ 1), else bang-bang.
                    (true, true) if rate_cap * rate_cap <= accel_cap => 1.0 / rate_cap + rate_cap / accel_cap,
                    (_, true) => 2.0 / accel_cap.sqrt(),
                };
                Self::trapezoidal(t, accel_cap)
            }
        }
    }

    /// Peak `ṡ` \[1/s\] (infinite for a zero duration).
    pub fn peak_rate(&self) -> f64 {
        let t = self.duration;
        match self.profile {
            Profile::Cubic => CUBIC_PEAK_RATE / t,
            Profile::Quintic => QUINTIC_PEAK_RATE / t,
            Profile::Trapezoidal => 1.0 / (t - self.accel_time),
        }
    }

    /// Peak `|s̈|` \[1/s²\] (infinite for a zero duration).
    pub fn peak_accel(&self) -> f64 {
        let t = self.duration;
        match self.profile {
            Profile::Cubic => CUBIC_PEAK_ACCEL / (t * t),
            Profile::Quintic => QUINTIC_PEAK_ACCEL / (t * t),
            Profile::Trapezoidal => 1.0 / (self.accel_time * (t - self.accel_time)),
        }
    }

    /// `(s, ṡ, s̈)` at time `t` \[s\] from the segment start; `t` is clamped to `[0, T]`, and a
    /// zero-duration scaling is `(1, 0, 0)`.
    #[inline]
    pub fn eval(&self, t: f64) -> (f64, f64, f64) {
        let big_t = self.duration;
        if big_t.is_nan() || big_t <= 0.0 {
            return (1.0, 0.0, 0.0);
        }
        let t = t.clamp(0.0, big_t);
        match self.profile {
            Profile::Cubic => {
                let u = t / big_t;
                (u * u * (3.0 - 2.0 * u), 6.0 * u * (1.0 - u) / big_t, (6.0 - 12.0 * u) / (big_t * big_t))
            }
            Profile::Quintic => {
                let u = t / big_t;
                let u2 = u * u;
                let s = u2 * u * (10.0 + u * (-15.0 + 6.0 * u));
                let sd = 30.0 * u2 * (1.0 - u) * (1.0 - u) / big_t;
                let sdd = 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u) / (big_t * big_t);
                (s, sd, sdd)
            }
            Profile::Trapezoidal => {
                let ta = self.accel_time;
                let v = 1.0 / (big_t - ta);
                let a = v / ta;
                if t < ta {
                    (0.5 * a * t * t, a * t, a)
                } else if t <= big_t - ta {
                    (0.5 * a * ta * ta + v * (t - ta), v, 0.0)
                } else {
                    let r = big_t - t;
                    (1.0 - 0.5 * a * r * r, a * r, -a)
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const ALL: [Profile; 3] = [Profile::Quintic, Profile::Cubic, Profile::Trapezoidal];

    fn scan(ts: &TimeScaling, n: usize) -> (f64, f64) {
        let mut rate = 0.0f64;
        let mut acc = 0.0f64;
        for i in 0..=n {
            let (_, sd, sdd) = ts.eval(ts.duration * i as f64 / n as f64);
            rate = rate.max(sd.abs());
            acc = acc.max(sdd.abs());
        }
        (rate, acc)
    }

    #[test]
    fn rest_to_rest_from_zero_to_one() {
        for p in ALL {
            let ts = TimeScaling::with_duration(p, 2.0, 3.0);
            let (s0, v0, _) = ts.eval(0.0);
            let (s1, v1, _) = ts.eval(2.0);
            assert_eq!((s0, v0), (0.0, 0.0), "{p:?}");
            assert!((s1 - 1.0).abs() < 1e-15 && v1.abs() < 1e-15, "{p:?}: {s1} {v1}");
        }
    }

    #[test]
    fn derivatives_match_finite_differences() {
        for p in ALL {
            let ts = TimeScaling::with_duration(p, 1.7, 5.0);
            let h = 1e-6;
            for i in 1..40 {
                let t = 1.7 * i as f64 / 40.0 + 0.003;
                let (sm, vm, _) = ts.eval(t - h);
                let (_, v, a) = ts.eval(t);
                let (sp, vp, _) = ts.eval(t + h);
                assert!(((sp - sm) / (2.0 * h) - v).abs() < 1e-6, "{p:?} velocity at {t}");
                assert!(((vp - vm) / (2.0 * h) - a).abs() < 1e-4, "{p:?} acceleration at {t}");
            }
        }
    }

    #[test]
    fn closed_form_peaks_are_the_sampled_peaks() {
        for p in ALL {
            let ts = TimeScaling::with_duration(p, 1.3, 4.0);
            let (rate, acc) = scan(&ts, 200_000);
            assert!((rate - ts.peak_rate()).abs() < 1e-6 * ts.peak_rate(), "{p:?} rate {rate}");
            assert!((acc - ts.peak_accel()).abs() < 1e-6 * ts.peak_accel(), "{p:?} accel {acc}");
        }
    }

    #[test]
    fn shortest_meets_a_cap_exactly_and_violates_none() {
        for p in ALL {
            for (rate_cap, accel_cap) in
                [(0.5, 100.0), (5.0, 0.7), (2.0, 4.0), (f64::INFINITY, 3.0), (1.0, f64::INFINITY)]
            {
                let ts = TimeScaling::shortest(p, rate_cap, accel_cap);
                let (r, a) = (ts.peak_rate(), ts.peak_accel());
                assert!(r <= rate_cap * (1.0 + 1e-12), "{p:?} rate {r} > {rate_cap}");
                if p != Profile::Trapezoidal || accel_cap.is_finite() {
                    assert!(a <= accel_cap * (1.0 + 1e-12), "{p:?} accel {a} > {accel_cap}");
                }
                // Tight: one of the caps is active, so no shorter duration respects both.
                let active = (r / rate_cap - 1.0).abs() < 1e-12 || (a / accel_cap - 1.0).abs() < 1e-12;
                assert!(active, "{p:?} ({rate_cap}, {accel_cap}): neither cap active ({r}, {a})");
                let shorter = TimeScaling::with_duration(p, ts.duration * 0.999, accel_cap);
                assert!(
                    shorter.peak_rate() > rate_cap || shorter.peak_accel() > accel_cap * (1.0 + 1e-12),
                    "{p:?}: a shorter profile also fits"
                );
            }
        }
    }

    #[test]
    fn quintic_peak_acceleration_constant() {
        assert!((QUINTIC_PEAK_ACCEL - 10.0 / 3f64.sqrt()).abs() < 1e-15);
    }
}
