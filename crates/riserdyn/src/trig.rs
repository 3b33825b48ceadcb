//! A table-driven `sin_cos`, exact to rounding, for the force loop.
//!
//! Every force evaluation needs the sine and cosine of one phase per node (the wave's
//! k x) and of two per element (slug model 2's k s − ω t and k L0 / 2): a few hundred
//! calls, which in libm's `sin_cos` took a third of the run time. Here x (rad) is
//! reduced to r = x − m δ with δ = π/32 and m the nearest integer to x / δ, so that
//! |r| ≤ δ/2 < 0.0491; then, with S_m = sin(m δ) and C_m = cos(m δ) from a table,
//!
//! sin x = S_m + (S_m (cos r − 1) + C_m sin r),  cos x = C_m + (C_m (cos r − 1) − S_m sin r),
//!
//! with sin r and cos r − 1 from their Taylor series (see [`sin_cos`] for the
//! truncation bound). The table and the split of δ are fixed constants: the result is a
//! pure function of x. Beyond |x| = [`TABLE_LIMIT`] (and for NaN, ±∞) libm takes over.

/// sin(j π/32), j = 0..=16, correctly rounded (computed with mpmath at 300 bits); the
/// rest of the circle follows by symmetry.
const QUARTER: [f64; 17] = [
    0.0,
    0.0980171403295606,
    0.19509032201612828,
    0.2902846772544624,
    0.3826834323650898,
    0.47139673682599764,
    0.5555702330196022,
    0.6343932841636455,
    std::f64::consts::FRAC_1_SQRT_2,
    0.773010453362737,
    0.8314696123025452,
    0.881921264348355,
    0.9238795325112867,
    0.9569403357322088,
    0.9807852804032304,
    0.9951847266721969,
    1.0,
];

/// sin(j π/32) for j = 0..64; cos(j π/32) is entry (j + 16) mod 64.
const SIN_TABLE: [f64; 64] = {
    let mut t = [0.0; 64];
    let mut j = 0;
    while j < 64 {
        let i = j % 16;
        t[j] = match j / 16 {
            0 => QUARTER[i],
            1 => QUARTER[16 - i],
            2 => -QUARTER[i],
            _ => -QUARTER[16 - i],
        };
        j += 1;
    }
    t
};

/// 32/π, rad⁻¹ (rounded; it only chooses m, so its rounding moves |r| by < 1e-8 δ at
/// the largest |x|).
const INV_STEP: f64 = 10.185916357881302;
/// δ = π/32 in four parts (Cody–Waite): the first three have 27 significant bits, so
/// their products with m are exact for |m| ≤ 2²⁶; the four add up to π/32 within
/// 1.3e-44 rad.
const STEP_1: f64 = f64::from_bits(0x3fb9_21fb_5400_0000);
const STEP_2: f64 = f64::from_bits(0x3dd1_0b46_1000_0000);
const STEP_3: f64 = f64::from_bits(0x3c1a_6263_3000_0000);
const STEP_4: f64 = f64::from_bits(0x3a54_5c06_e0e6_8948);
/// 1.5 · 2⁵²: adding and subtracting it rounds to the nearest integer (|v| < 2⁵¹), and
/// the sum's low mantissa bits hold that integer modulo 64.
const ROUNDER: f64 = 6_755_399_441_055_744.0;

/// Largest |x| (rad) reduced by the table: |m| ≤ 2²⁶ keeps m·STEP_1..3 exact.
/// (Slug model 2's phase k U t reaches it after about 4·10⁵ s simulated.)
pub const TABLE_LIMIT: f64 = 6.5e6;

/// (sin x, cos x) of `x` (rad), to within a few ulps of libm: over the whole table
/// range the tests find at most 0.71 ε · max(|sin x|, |cos x|) from libm, and 2 ε of
/// each value (ε = 2⁻⁵²).
///
/// The reduction r = x − m δ is correct to about an ulp of r plus 1e-35 rad: the
/// products m·STEP_1..3 are exact, each difference is exact (Sterbenz's lemma, operands
/// within a factor 2) or rounded at the scale of r, and |m·STEP_4| < 7e-20. So next to a
/// zero of sin or cos, where the result is about r, it keeps its relative accuracy. The
/// series stop after r⁹ (sine) and r⁸ (cos − 1); with |r| ≤ 0.0491 the first omitted
/// terms, which bound the error of these alternating series, are r¹¹/11! < 1.1e-22
/// (below 2.1e-21 relative to sin r) and r¹⁰/10! < 2.3e-20 (relative to cos r ≥ 0.998),
/// far below the 1.1e-16 of rounding. |x| > [`TABLE_LIMIT`] and non-finite x go to libm.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    // NaN fails the comparison too.
    if x.abs() <= TABLE_LIMIT {
        table_sin_cos(x)
    } else {
        x.sin_cos()
    }
}

/// The table path of [`sin_cos`], for |x| ≤ [`TABLE_LIMIT`].
#[inline(always)]
fn table_sin_cos(x: f64) -> (f64, f64) {
    let shifted = x * INV_STEP + ROUNDER;
    let m = shifted - ROUNDER;
    // Low bits of the mantissa: m + 2⁵¹, and 2⁵¹ ≡ 0 (mod 64).
    let j = (shifted.to_bits() & 63) as usize;
    let r = (((x - m * STEP_1) - m * STEP_2) - m * STEP_3) - m * STEP_4;
    let r2 = r * r;
    let sin_r = r + r
        * r2
        * (-1.0 / 6.0 + r2 * (1.0 / 120.0 + r2 * (-1.0 / 5040.0 + r2 * (1.0 / 362_880.0))));
    let cos_r_m1 = r2 * (-0.5 + r2 * (1.0 / 24.0 + r2 * (-1.0 / 720.0 + r2 * (1.0 / 40_320.0))));
    let (s, c) = (SIN_TABLE[j], SIN_TABLE[(j + 16) & 63]);
    (
        s + (s * cos_r_m1 + c * sin_r),
        c + (c * cos_r_m1 - s * sin_r),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Distance of `a` from `b` in units of the spacing of doubles at `scale`.
    fn ulps(a: f64, b: f64, scale: f64) -> f64 {
        let ulp = f64::EPSILON * scale.abs().max(f64::MIN_POSITIVE);
        (a - b).abs() / ulp
    }

    /// Compares with libm at `x`: sin and cos to 1.5 ε of the larger one, and each to
    /// 3 ε of itself (ε = 2⁻⁵², 1 to 2 ulps; libm's own error adds to ours).
    fn check(x: f64) -> (f64, f64) {
        let (s, c) = sin_cos(x);
        let (s0, c0) = x.sin_cos();
        let big = s0.abs().max(c0.abs());
        let abs = ulps(s, s0, big).max(ulps(c, c0, big));
        let rel = ulps(s, s0, s0).max(ulps(c, c0, c0));
        assert!(abs <= 1.5, "x = {x:e}: {abs} ulps");
        assert!(rel <= 3.0, "x = {x:e}: {rel} ulps relative");
        (abs, rel)
    }

    /// A deterministic stream of uniform numbers in [0, 1) (xorshift).
    fn uniform(seed: &mut u64) -> f64 {
        *seed ^= *seed << 13;
        *seed ^= *seed >> 7;
        *seed ^= *seed << 17;
        (*seed >> 11) as f64 / (1u64 << 53) as f64
    }

    #[test]
    fn table_is_sin_of_its_angles() {
        // sin(j δ), δ = π/32: with a = j·STEP_1 (exact) and e = j δ − a < 4e-9,
        // sin(a + e) = sin a (1 − e²/2) + cos a (e − e³/6), the next term e⁴/24 < 1e-34.
        for (j, &t) in SIN_TABLE.iter().enumerate() {
            let (a, e) = (j as f64 * STEP_1, j as f64 * (STEP_2 + STEP_3 + STEP_4));
            let exact = a.sin() * (1.0 - 0.5 * e * e) + a.cos() * (e - e * e * e / 6.0);
            assert!(ulps(t, exact, exact) <= 1.0, "{j}: {t} vs {exact}");
        }
        assert_eq!(SIN_TABLE[0], 0.0);
        assert_eq!(SIN_TABLE[32], 0.0);
        assert_eq!(SIN_TABLE[16], 1.0);
        assert_eq!(SIN_TABLE[48], -1.0);
    }

    #[test]
    fn step_parts_are_pi_over_32() {
        // The three leading parts have 27 significant bits (26 trailing zero mantissa
        // bits), and the sum of all four is π/32 to rounding.
        for part in [STEP_1, STEP_2, STEP_3] {
            assert_eq!(part.to_bits() & ((1 << 26) - 1), 0);
        }
        let sum = STEP_1 + (STEP_2 + (STEP_3 + STEP_4));
        assert_eq!(sum, std::f64::consts::PI / 32.0);
        assert!(TABLE_LIMIT * INV_STEP + 1.0 < (1u64 << 26) as f64);
    }

    #[test]
    fn matches_libm_over_the_table_range() {
        let mut seed = 0x9e37_79b9_7f4a_7c15;
        let (mut worst_abs, mut worst_rel) = (0.0f64, 0.0f64);
        // Uniform in |x| on decades from 1e-300 to the limit, both signs.
        for decade in -300..=7 {
            for _ in 0..20_000 {
                let x = (decade as f64 + uniform(&mut seed)).exp2() * 3.0103;
                let x = if uniform(&mut seed) < 0.5 { -x } else { x };
                if x.abs() <= TABLE_LIMIT {
                    let (a, r) = check(x);
                    (worst_abs, worst_rel) = (worst_abs.max(a), worst_rel.max(r));
                }
            }
        }
        // Densely where the force loop uses it (phases up to some thousands of rad).
        for i in 0..2_000_000 {
            let (a, r) = check(-5000.0 + i as f64 * 0.005_000_3);
            (worst_abs, worst_rel) = (worst_abs.max(a), worst_rel.max(r));
        }
        eprintln!("worst {worst_abs} ε of max(|sin|, |cos|), {worst_rel} ε relative");
    }

    #[test]
    fn near_multiples_of_the_step_and_of_pi() {
        // The table's joints (r = ±δ/2), and the zeros of sin and cos (m a multiple of
        // 16) up to the limit.
        let step = std::f64::consts::PI / 32.0;
        let large = (0..6_600i64).map(|k| k * 9_973 + k % 17);
        let moderate = (-200_000i64..200_000).step_by(7);
        let zeros = (0..4_100_000i64).step_by(1_009).map(|q| 16 * q);
        for m in moderate
            .chain(0..200)
            .chain(large.clone())
            .chain(large.map(|m| -m))
            .chain(zeros.clone())
            .chain(zeros.map(|m| -m))
        {
            for x in [(m as f64 + 0.5) * step, m as f64 * step] {
                for x in [x, x.next_up(), x.next_down()] {
                    check(x);
                }
            }
        }
        for x in [TABLE_LIMIT, -TABLE_LIMIT, 1e-310, -0.0, 0.0] {
            check(x);
        }
    }

    #[test]
    fn falls_back_to_libm_beyond_the_limit() {
        for x in [TABLE_LIMIT.next_up(), -1e7, 1e300] {
            assert_eq!(sin_cos(x), x.sin_cos());
        }
        let (s, c) = sin_cos(f64::NAN);
        assert!(s.is_nan() && c.is_nan());
        let (s, c) = sin_cos(f64::INFINITY);
        assert!(s.is_nan() && c.is_nan());
    }
}
