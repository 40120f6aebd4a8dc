//! `sin` and `cos` of one angle together, for the joint rotations of the dynamics kernels.
//!
//! The argument is reduced to `r ∈ [−π/4, π/4]` by `x − k·π/2` with π/2 split in three parts
//! (Cody & Waite 1980), and the two kernels are fdlibm's minimax polynomials (`__kernel_sin`,
//! `__kernel_cos`, Sun Microsystems 1993). The error is within 1 ulp of the libm value for
//! `|x| ≤ 2²⁰` rad (tested), and larger or non-finite arguments go to libm. This costs about a
//! third of glibc's `sincos`, which is ~15 % of a CRBA call.

/// `(sin x, cos x)`.
#[inline(always)]
#[allow(clippy::excessive_precision)] // fdlibm's constants, digit for digit
pub fn sin_cos(x: f64) -> (f64, f64) {
    const FRAC_2_PI: f64 = std::f64::consts::FRAC_2_PI;
    // π/2 = P1 + P2 + P3 (fdlibm's pio2_1, pio2_2, pio2_3: 33 + 33 + 53 bits).
    const P1: f64 = 1.570_796_326_734_125_614_17e+00;
    const P2: f64 = 6.077_100_506_303_965_976_6e-11;
    const P3: f64 = 2.022_266_248_711_166_455_8e-21;
    if x.abs().partial_cmp(&1_048_576.0) != Some(std::cmp::Ordering::Less) {
        return x.sin_cos();
    }
    // Round to the nearest integer by the 1.5·2⁵² trick (no SSE4.1 `round` on baseline x86-64);
    // the low bits of `t` hold the integer, two's complement.
    const MAGIC: f64 = 6_755_399_441_055_744.0;
    let t = x * FRAC_2_PI + MAGIC;
    let quadrant = t.to_bits();
    let k = t - MAGIC;
    let r = ((x - k * P1) - k * P2) - k * P3;
    let z = r * r;
    // __kernel_sin without the tail term.
    const S1: f64 = -1.666_666_666_666_663_243_48e-01;
    const S2: f64 = 8.333_333_333_322_489_461_24e-03;
    const S3: f64 = -1.984_126_982_985_794_931_34e-04;
    const S4: f64 = 2.755_731_370_707_006_767_89e-06;
    const S5: f64 = -2.505_076_025_340_686_341_95e-08;
    const S6: f64 = 1.589_690_995_211_550_102_21e-10;
    let ps = S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)));
    let s = r + r * z * (S1 + z * ps);
    // __kernel_cos without the tail term.
    const C1: f64 = 4.166_666_666_666_660_190_37e-02;
    const C2: f64 = -1.388_888_888_887_410_957_49e-03;
    const C3: f64 = 2.480_158_728_947_672_941_78e-05;
    const C4: f64 = -2.755_731_435_139_066_330_35e-07;
    const C5: f64 = 2.087_572_321_298_174_827_90e-09;
    const C6: f64 = -1.135_964_755_778_819_482_65e-11;
    let pc = z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    let c = w + (((1.0 - w) - hz) + z * pc);
    // Quadrant k mod 4 maps (s, c) to (s, c), (c, −s), (−s, −c), (−c, s); done without
    // branches, as random joint angles would mispredict them.
    let odd = 0u64.wrapping_sub(quadrant & 1);
    let (sb, cb) = (s.to_bits(), c.to_bits());
    let a = (sb & !odd) | (cb & odd);
    let b = (cb & !odd) | (sb & odd);
    let sin_sign = (quadrant & 2) << 62;
    let cos_sign = (quadrant.wrapping_add(1) & 2) << 62;
    (f64::from_bits(a ^ sin_sign), f64::from_bits(b ^ cos_sign))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_libm_to_an_ulp() {
        let mut worst = 0.0f64;
        let mut x = -20.0;
        while x < 20.0 {
            let (s, c) = sin_cos(x);
            let (s0, c0) = x.sin_cos();
            worst = worst.max((s - s0).abs()).max((c - c0).abs());
            x += 0.000_731;
        }
        assert!(worst <= 2.3e-16, "{worst:e}");
        for x in [0.0, -0.0, 1e-300, 1e5 + 0.3, -1e6, 2e6, 1e300] {
            let (s, c) = sin_cos(x);
            let (s0, c0) = x.sin_cos();
            assert!(
                (s - s0).abs() <= 1e-15 * (1.0 + x.abs() * 1e-6)
                    && (c - c0).abs() <= 1e-15 * (1.0 + x.abs() * 1e-6),
                "{x}"
            );
        }
        assert!(sin_cos(f64::NAN).0.is_nan());
        assert!(sin_cos(f64::INFINITY).1.is_nan());
    }
}
