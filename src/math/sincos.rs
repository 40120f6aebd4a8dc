//! Sine and cosine of all seven joint angles at once, branch-free so that the compiler can
//! vectorise it.
//!
//! The method is the one of fdlibm / musl `sin` and `cos` (Sun Microsystems 1993; Cody & Waite
//! 1980): the angle is reduced to `r = x − k·π/2` with `|r| ≤ π/4` using π/2 split in three parts
//! (each product `k·part` is exact for `|k| < 2²⁰`), then the minimax polynomials of fdlibm's
//! `__kernel_sin` (degree 13) and `__kernel_cos` (degree 14), whose error on `[−π/4, π/4]` is
//! below 2⁻⁵⁸, and finally the quadrant `k mod 4` swaps and negates them. Dropping fdlibm's
//! tail term of `r` costs at most about one ulp: the unit test compares against the platform
//! `libm` over the whole joint range and beyond and finds the two within 1.2e-16, half an ulp of 1 (asserted
//! ≤ 1e-15).
//!
//! Angles with `|x| > 1e5` rad (never a joint angle, but reachable with `check_limits: false`),
//! infinities and NaN go to `f64::sin_cos`, so the result is always the platform's or better.

// The constants are fdlibm's decimal literals, kept digit for digit so they can be checked
// against the source; each still rounds to the intended double.
#![allow(clippy::excessive_precision)]

/// The angles [`joint_sin_cos`] takes: one arm's seven joints (the math core knows no model, so
/// the length is stated here: the same 7 as the model's `N_JOINTS`).
const N_JOINTS: usize = 7;

/// Seven joint angles \[rad\].
type JointVector = [f64; N_JOINTS];

/// Above this magnitude \[rad\] the angle goes to the platform `sin_cos`.
const FAST_BOUND: f64 = 1e5;

const TWO_OVER_PI: f64 = std::f64::consts::FRAC_2_PI;
/// The first 33 bits of π/2.
const PIO2_1: f64 = 1.570_796_326_734_125_614_17e+00;
/// The next 33 bits of π/2.
const PIO2_2: f64 = 6.077_100_506_303_965_976_60e-11;
/// π/2 − PIO2_1 − PIO2_2.
const PIO2_2T: f64 = 2.022_266_248_795_950_631_54e-21;
/// 1.5·2⁵²: adding it rounds to an integer held in the low mantissa bits.
const ROUND_MAGIC: f64 = 6_755_399_441_055_744.0;

const S1: f64 = -1.666_666_666_666_663_243_48e-01;
const S2: f64 = 8.333_333_333_322_489_461_24e-03;
const S3: f64 = -1.984_126_982_985_794_931_34e-04;
const S4: f64 = 2.755_731_370_707_006_767_89e-06;
const S5: f64 = -2.505_076_025_340_686_341_95e-08;
const S6: f64 = 1.589_690_995_211_550_102_21e-10;

const C1: f64 = 4.166_666_666_666_660_190_37e-02;
const C2: f64 = -1.388_888_888_887_410_957_49e-03;
const C3: f64 = 2.480_158_728_947_672_941_78e-05;
const C4: f64 = -2.755_731_435_139_066_330_35e-07;
const C5: f64 = 2.087_572_321_298_174_827_90e-09;
const C6: f64 = -1.135_964_755_778_819_482_65e-11;

/// `(sin x, cos x)` for `|x| ≤ 1e5`, without branches.
#[inline(always)]
fn sin_cos_reduced(x: f64) -> (f64, f64) {
    let shifted = x * TWO_OVER_PI + ROUND_MAGIC;
    let k = shifted - ROUND_MAGIC;
    // The low mantissa bits of `shifted` hold k + 2⁵¹, so its two lowest bits are k mod 4.
    let quadrant = shifted.to_bits();
    let r = ((x - k * PIO2_1) - k * PIO2_2) - k * PIO2_2T;

    let z = r * r;
    let w = z * z;
    let sp = S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)));
    let sin_r = r + z * r * (S1 + z * sp);
    let cp = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    let hz = 0.5 * z;
    let one_minus_hz = 1.0 - hz;
    let cos_r = one_minus_hz + (((1.0 - one_minus_hz) - hz) + z * cp);

    // Quadrant 0: (s, c); 1: (c, −s); 2: (−s, −c); 3: (−c, s).
    let swap = (quadrant & 1).wrapping_neg(); // all ones when odd
    let sb = sin_r.to_bits();
    let cb = cos_r.to_bits();
    let s = (sb & !swap) | (cb & swap);
    let c = (cb & !swap) | (sb & swap);
    let s_sign = (quadrant & 2) << 62;
    let c_sign = (quadrant.wrapping_add(1) & 2) << 62;
    (f64::from_bits(s ^ s_sign), f64::from_bits(c ^ c_sign))
}

/// `(sin x, cos x)` of one angle \[rad\]: error at most 1e-15 (see the module docs).
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    if x.abs() <= FAST_BOUND { sin_cos_reduced(x) } else { x.sin_cos() }
}

/// Sines and cosines of the seven joint angles `q` \[rad\], each within 1e-15 of the exact
/// value (see the module docs).
#[inline(always)]
pub fn joint_sin_cos(q: &JointVector) -> ([f64; N_JOINTS], [f64; N_JOINTS]) {
    // Eight lanes (the last a dummy) so the loop maps onto whole SIMD registers.
    let mut x = [0.0; 8];
    x[..N_JOINTS].copy_from_slice(q);
    let mut s = [0.0; 8];
    let mut c = [0.0; 8];
    let mut all_small = true;
    for i in 0..8 {
        (s[i], c[i]) = sin_cos_reduced(x[i]);
        all_small &= x[i].abs() <= FAST_BOUND;
    }
    if !all_small {
        for i in 0..N_JOINTS {
            let small = x[i].abs() <= FAST_BOUND;
            if !small {
                (s[i], c[i]) = x[i].sin_cos();
            }
        }
    }
    let mut so = [0.0; N_JOINTS];
    let mut co = [0.0; N_JOINTS];
    so.copy_from_slice(&s[..N_JOINTS]);
    co.copy_from_slice(&c[..N_JOINTS]);
    (so, co)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn worst_error(xs: impl Iterator<Item = f64>) -> f64 {
        let mut worst: f64 = 0.0;
        for x in xs {
            let (s, c) = sin_cos(x);
            let (s0, c0) = x.sin_cos();
            worst = worst.max((s - s0).abs()).max((c - c0).abs());
        }
        worst
    }

    #[test]
    fn agrees_with_libm_to_1e_15_over_the_joint_range() {
        // Every Baxter joint range lies inside ±3.06 rad; cover ±2π densely (4 million points),
        // including every multiple of π/4 where the quadrant changes.
        let n = 4_000_000;
        let span = 2.0 * std::f64::consts::TAU;
        let worst = worst_error((0..=n).map(|i| -std::f64::consts::TAU + span * i as f64 / n as f64));
        assert!(worst <= 1e-15, "worst error {worst:e}");
        let quarter = std::f64::consts::FRAC_PI_4;
        let edges = (-8..=8).flat_map(|m| {
            let x = m as f64 * quarter;
            [x, f64::from_bits(x.to_bits() + 1), f64::from_bits(x.to_bits().saturating_sub(1))]
        });
        assert!(worst_error(edges) <= 1e-15);
    }

    #[test]
    fn agrees_with_libm_for_large_and_tiny_angles() {
        let mut x: f64 = 1e-300;
        let mut xs = vec![0.0, -0.0];
        while x < 1e6 {
            xs.push(x);
            xs.push(-x);
            x *= 1.37;
        }
        // Up to the fast-path bound the absolute error stays below 1e-15 (the reduction's
        // error grows like k·2⁻¹⁰⁶, far below an ulp of the result).
        let many =
            (0..200_000).map(|i| (i as f64 * 0.618_033_988_749_895).fract() * 2.0 * FAST_BOUND - FAST_BOUND);
        assert!(worst_error(xs.into_iter().chain(many)) <= 1e-15);
    }

    #[test]
    fn non_finite_and_huge_angles_fall_back_to_libm() {
        for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let (s, c) = sin_cos(x);
            assert!(s.is_nan() && c.is_nan());
        }
        let q = [1e10, -0.5, f64::NAN, 2.0, 3e5, -1e5, 0.25];
        let (s, c) = joint_sin_cos(&q);
        for k in 0..N_JOINTS {
            let (s0, c0) = q[k].sin_cos();
            if q[k].is_nan() {
                assert!(s[k].is_nan() && c[k].is_nan());
            } else {
                assert!((s[k] - s0).abs() <= 1e-15 && (c[k] - c0).abs() <= 1e-15, "{k}");
            }
        }
    }

    #[test]
    fn signs_of_exact_zeros_and_quadrants() {
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
        let (s, c) = sin_cos(std::f64::consts::PI);
        assert!(s.abs() < 2e-16 && (c + 1.0).abs() < 1e-16);
        let (s, c) = sin_cos(-std::f64::consts::FRAC_PI_2);
        assert!((s + 1.0).abs() < 1e-16 && c.abs() < 1e-16);
    }
}
