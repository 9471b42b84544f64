//! The sines and cosines of all joint angles of a generated function at once, for `f64`; and an `f32`
//! routine in f32 arithmetic alone ([`sin_cos_f32`]), for a single-precision FPU.
//!
//! Every generated function starts from sin qᵢ and cos qᵢ of its joints. One libm `sincos` call per joint
//! costs about 120 instructions with a rounding-mode save and restore (callgrind, glibc 2.36): on a 7-joint
//! arm half of the gravity vector's instructions and a sixth of the regressor's. Here the angles go through
//! one branch-free reduction and polynomial, written lane by lane over the array so that the compiler
//! evaluates several joints per vector instruction (two with SSE2, four in `tvdyn::dispatch`'s AVX2 copy).
//!
//! The method is fdlibm's (Sun, 1993; also musl's and Rust's `libm`): the angle is reduced by the nearest
//! multiple k of π/2, x = k·π/2 + r with |r| ≤ π/4, by a three-part Cody–Waite subtraction (each part of π/2
//! has 33 significant bits, so that k·part is exact for |k| < 2²⁰); sin r and cos r are its `__kernel_sin`
//! and `__kernel_cos` polynomials, and k mod 4 picks and signs them. Within 1 ulp of libm's result in
//! `tests::agrees_with_libm`'s random angles, within 2 at the rare ones where the reduction's second
//! rounding is lost (29 of 1.2·10⁹ results in a search of |x| ≤ 10⁵, the first at 1,753 rad; `reduced`).
//! Angles beyond ±[`REDUCED_MAX`], infinities and NaN take the scalar path
//! instead (libm's, with its full Payne–Hanek reduction), each on its own.
//!
//! Only `+`, `−`, `×` and bit operations, and the multiply-adds of the polynomials and of the reduction's
//! exact first step given by `mad`: `a * b + c` rounded twice ([`sin_cos_f64`]), so that every build (SSE2,
//! AVX2, a microcontroller's soft float) rounds the same way, or fused ([`sin_cos_f64_fused`], for the
//! copies of `tvdyn::dispatch` that fuse the generated sums' multiply-adds: 14 instructions fewer for four
//! angles, about 28 in each generated function of a six- or seven-joint arm). The reduction's
//! compensated steps and the choice of the quadrant are never fused, so that both variants reduce every
//! angle to the same quadrant; each is within 1 ulp of libm but at those rare angles, 2
//! (`tests::agrees_with_libm`).

// The constants below are fdlibm's, digit for digit as it publishes them (each rounds to the double it
// names), so that they can be checked against the source.
#![allow(clippy::excessive_precision)]

/// Largest |x| reduced here: k < 2¹⁶, far inside the exact range of the three-part reduction.
pub const REDUCED_MAX: f64 = 1.0e5;

/// 2/π.
const FRAC_2_PI: f64 = core::f64::consts::FRAC_2_PI;
/// 1.5·2⁵²: adding it rounds a number below 2⁵¹ in magnitude to an integer, whose low bits it leaves in
/// the mantissa (two's complement for negative numbers).
const SHIFTER: f64 = 6_755_399_441_055_744.0;
/// π/2 in three parts of 33 bits and a tail (fdlibm's `pio2_1`, `pio2_2`, `pio2_3`, `pio2_3t`).
const PIO2_1: f64 = 1.570_796_326_734_125_614_17e0;
const PIO2_2: f64 = 6.077_100_506_303_965_976_60e-11;
const PIO2_3: f64 = 2.022_266_248_711_166_455_80e-21;
const PIO2_3T: f64 = 8.478_427_660_368_899_569_97e-32;

/// fdlibm `__kernel_sin`'s coefficients.
const S1: f64 = -1.666_666_666_666_663_243_48e-1;
const S2: f64 = 8.333_333_333_322_489_461_24e-3;
const S3: f64 = -1.984_126_982_985_794_931_34e-4;
const S4: f64 = 2.755_731_370_707_006_767_89e-6;
const S5: f64 = -2.505_076_025_340_686_341_95e-8;
const S6: f64 = 1.589_690_995_211_550_102_21e-10;
/// fdlibm `__kernel_cos`'s coefficients.
const C1: f64 = 4.166_666_666_666_660_190_37e-2;
const C2: f64 = -1.388_888_888_887_410_957_49e-3;
const C3: f64 = 2.480_158_728_947_672_941_78e-5;
const C4: f64 = -2.755_731_435_139_066_330_35e-7;
const C5: f64 = 2.087_572_321_298_174_827_90e-9;
const C6: f64 = -1.135_964_755_778_819_482_65e-11;

/// (sin xᵢ, cos xᵢ) for every i: an angle beyond ±[`REDUCED_MAX`], infinite or NaN by `scalar`, so that
/// each angle's result is the same whichever others share the call (a model's `terms` equals its separate
/// methods to the bit) and a NaN reaches the caller as NaN.
#[inline(always)]
pub fn sin_cos_f64<const N: usize>(
    x: [f64; N],
    scalar: impl Fn(f64) -> (f64, f64),
) -> ([f64; N], [f64; N]) {
    sin_cos_with(x, scalar, |a, b, c| a * b + c)
}

/// [`sin_cos_f64`] with the multiply-adds fused (`f64::mul_add`, one `vfmadd` in a copy compiled with FMA;
/// without `std`, the same as [`sin_cos_f64`]).
#[inline(always)]
pub fn sin_cos_f64_fused<const N: usize>(
    x: [f64; N],
    scalar: impl Fn(f64) -> (f64, f64),
) -> ([f64; N], [f64; N]) {
    sin_cos_with(x, scalar, <f64 as crate::Real>::fused_mul_add)
}

/// [`sin_cos_f64_fused`] in arrays of eight lanes, the last padded with zeros: the same results (each lane's
/// operations are the same), which LLVM evaluates in 512-bit vectors built from the angles in registers
/// ([`crate::dispatch::MulAdd::sin_cos_all_packed`]).
#[inline(always)]
pub fn sin_cos_f64_fused_packed<const N: usize>(
    x: [f64; N],
    scalar: impl Fn(f64) -> (f64, f64),
) -> ([f64; N], [f64; N]) {
    let mut s = [0.0; N];
    let mut c = [0.0; N];
    let mut at = 0;
    while at < N {
        let lanes: [f64; PACK] = core::array::from_fn(|l| if at + l < N { x[at + l] } else { 0.0 });
        let (ls, lc) = sin_cos_with(lanes, &scalar, <f64 as crate::Real>::fused_mul_add);
        // Lane by lane, as measured (a slice copy is a `memcpy` of the array to LLVM).
        #[allow(clippy::manual_memcpy)]
        for l in 0..PACK.min(N - at) {
            s[at + l] = ls[l];
            c[at + l] = lc[l];
        }
        at += PACK;
    }
    (s, c)
}

/// The lanes of a 512-bit vector of `f64`.
const PACK: usize = 8;

/// [`sin_cos_f64`] with `mad(a, b, c)` for `a · b + c`.
#[inline(always)]
fn sin_cos_with<const N: usize>(
    x: [f64; N],
    scalar: impl Fn(f64) -> (f64, f64),
    mad: impl Fn(f64, f64, f64) -> f64 + Copy,
) -> ([f64; N], [f64; N]) {
    let mut s = [0.0; N];
    let mut c = [0.0; N];
    for i in 0..N {
        (s[i], c[i]) = reduced(x[i], mad);
    }
    // `!contains` so that NaN is out of range.
    let out = |v: f64| !(-REDUCED_MAX..=REDUCED_MAX).contains(&v);
    if x.iter().any(|&v| out(v)) {
        for i in 0..N {
            if out(x[i]) {
                (s[i], c[i]) = scalar(x[i]);
            }
        }
    }
    (s, c)
}

/// (sin x, cos x) for |x| ≤ [`REDUCED_MAX`].
#[inline(always)]
fn reduced(x: f64, mad: impl Fn(f64, f64, f64) -> f64 + Copy) -> (f64, f64) {
    let shifted = x * FRAC_2_PI + SHIFTER;
    let quadrant = shifted.to_bits();
    let k = shifted - SHIFTER;
    // fdlibm's `__ieee754_rem_pio2`, its third iteration always: x − kπ/2 = r + y, y the low part. The
    // product k · PIO2_1 is exact (33 bits times fewer than 17), so the first step rounds alike fused or not.
    // The rounding error of the subtraction of k · PIO2_2 is not carried into y (fdlibm's branches carry
    // it): r + y may be up to half an ulp of r off, and the result up to 2 ulp of libm's (x =
    // 1753.517725869977) and 1.43 ulp of the correctly rounded value. Carrying it (TwoSum on both
    // subtractions) makes every result within an ulp of libm's, for six more operations an angle: 1.02–1.06
    // × the time of `sin_cos_f64` on seven angles (native build, three rounds), which the methods of a
    // seven-joint arm would pay on their trigonometry, a third to half of M and g.
    let t = mad(-k, PIO2_1, x) - k * PIO2_2;
    let w = k * PIO2_3;
    let r0 = t - w;
    let w = k * PIO2_3T - ((t - r0) - w);
    let r = r0 - w;
    let y = (r0 - r) - w;
    let (sin_r, cos_r) = (kernel_sin(r, y, mad), kernel_cos(r, y, mad));
    // x = kπ/2 + r: sin x = sin r, cos r, −sin r, −cos r and cos x = cos r, −sin r, −cos r, sin r for
    // k = 0, 1, 2, 3 mod 4.
    let odd = quadrant & 1 == 1;
    let (a, b) = if odd { (cos_r, sin_r) } else { (sin_r, cos_r) };
    let sin_sign = (quadrant & 2) << 62;
    let cos_sign = (quadrant.wrapping_add(1) & 2) << 62;
    (
        f64::from_bits(a.to_bits() ^ sin_sign),
        f64::from_bits(b.to_bits() ^ cos_sign),
    )
}

/// fdlibm's `__kernel_sin(x, y, 1)`: sin(x + y) for |x| ≤ π/4, y the tail of x.
#[inline(always)]
fn kernel_sin(x: f64, y: f64, mad: impl Fn(f64, f64, f64) -> f64) -> f64 {
    let z = x * x;
    let v = z * x;
    let r = mad(z, mad(z, mad(z, mad(z, S6, S5), S4), S3), S2);
    // x − ((z · (y/2 − v · r) − y) − v · S1)
    x - mad(-v, S1, mad(z, mad(-v, r, 0.5 * y), -y))
}

/// fdlibm's `__kernel_cos(x, y)`: cos(x + y) for |x| ≤ π/4. fdlibm refines the last step for
/// |x| ≥ 0.3; its plain formula, used here for the whole quadrant, stays within 1 ulp of libm all the same
/// (`tests::agrees_with_libm`).
#[inline(always)]
fn kernel_cos(x: f64, y: f64, mad: impl Fn(f64, f64, f64) -> f64) -> f64 {
    let z = x * x;
    let r = z * mad(z, mad(z, mad(z, mad(z, mad(z, C6, C5), C4), C3), C2), C1);
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    w + (((1.0 - w) - hz) + mad(z, r, -(x * y)))
}

/// Largest |x| [`sin_cos_f32`] reduces itself: k < 2¹³, where k times each part of π/2 but the last is exact.
pub const REDUCED_MAX_F32: f32 = 8192.0;

/// π/2 in three parts for f32 (Cephes' π/4 parts doubled): the first two with 9 and 11 significant bits,
/// so that k·part is exact for |k| < 2¹³.
const PIO2_1F: f32 = 1.570_312_5;
const PIO2_2F: f32 = 4.837_512_969_970_703_125e-4;
const PIO2_3F: f32 = 7.549_789_954_891_882e-8;

/// sin x and cos x of an `f32` in `f32` arithmetic alone: the reduction above with three f32 parts of π/2
/// and Cephes' single-precision polynomials on |r| ≤ π/4 (`sinf`, `cosf` of S. L. Moshier's Cephes
/// library). musl's and Rust's `libm::sincosf` compute in f64, which a single-precision FPU (a
/// Cortex-M4F's) does in software; this is a few dozen f32 operations. Within 2 f32 ulps of 1 of the
/// exact values for |x| ≤ [`REDUCED_MAX_F32`] (`tests::the_f32_routine_agrees_with_f64`); beyond it, and
/// for infinities and NaN, `libm::sincosf`.
#[inline]
pub fn sin_cos_f32(x: f32) -> (f32, f32) {
    // A NaN takes libm's path too.
    if x.abs() > REDUCED_MAX_F32 || x.is_nan() {
        return libm::sincosf(x);
    }
    // k = x · 2/π rounded to the nearest integer by the shifter 1.5 · 2²³ (no `round` without std).
    const SHIFTER_F: f32 = 12_582_912.0;
    let k = (x * core::f32::consts::FRAC_2_PI + SHIFTER_F) - SHIFTER_F;
    let r = ((x - k * PIO2_1F) - k * PIO2_2F) - k * PIO2_3F;
    let z = r * r;
    let sin = ((-1.951_529_589_1e-4 * z + 8.332_160_873_6e-3) * z - 1.666_665_461_1e-1) * z * r + r;
    let cos = ((2.443_315_711_809_948e-5 * z - 1.388_731_625_493_765e-3) * z
        + 4.166_664_568_298_827e-2)
        * z
        * z
        - 0.5 * z
        + 1.0;
    match (k as i32) & 3 {
        0 => (sin, cos),
        1 => (cos, -sin),
        2 => (-sin, -cos),
        _ => (-cos, sin),
    }
}

#[cfg(all(test, feature = "std"))]
mod tests {
    use super::{
        sin_cos_f32, sin_cos_f64, sin_cos_f64_fused, sin_cos_f64_fused_packed, REDUCED_MAX,
        REDUCED_MAX_F32,
    };

    /// Against f64's sine and cosine of the same f32 angle, in f32 ulps of 1 (2⁻²³): a sample of every
    /// binade of [−8192, 8192] by the angles' bits, and the f32 angles nearest the multiples of π/4, where
    /// r is smallest: at most 2. Beyond, and for infinities and NaN, libm's result itself.
    #[test]
    fn the_f32_routine_agrees_with_f64() {
        let ulp = f64::from(f32::EPSILON);
        let mut worst = 0.0f64;
        let mut check = |x: f32| {
            let (s, c) = sin_cos_f32(x);
            let (es, ec) = (f64::from(x)).sin_cos();
            let e = ((f64::from(s) - es).abs()).max((f64::from(c) - ec).abs()) / ulp;
            assert!(
                e <= 2.0,
                "x = {x:e}: sin {s:e} against {es:e}, cos {c:e} against {ec:e}: {e} ulps"
            );
            worst = worst.max(e);
        };
        let top = REDUCED_MAX_F32.to_bits();
        for bits in (0..=top).step_by(97) {
            let x = f32::from_bits(bits);
            check(x);
            check(-x);
        }
        for k in 0..(4.0 * f64::from(REDUCED_MAX_F32) / core::f64::consts::PI) as i64 {
            let x = (k as f64 * core::f64::consts::FRAC_PI_4) as f32;
            check(x);
            check(f32::from_bits(x.to_bits() + 1));
        }
        eprintln!("f32 sine and cosine within {worst} f32 ulps of 1");
        assert!(worst > 0.1, "{worst}: the check compares something");
        for x in [8192.5f32, -1e6, 3.0e38, f32::INFINITY, f32::NAN] {
            let (s, c) = sin_cos_f32(x);
            let (ls, lc) = libm::sincosf(x);
            assert!(
                s.to_bits() == ls.to_bits() && c.to_bits() == lc.to_bits(),
                "{x}"
            );
        }
    }

    /// A variant of the sines and cosines of `N` angles, given libm's for the angles out of range.
    type SinCos<const N: usize = 7> = fn([f64; N], fn(f64) -> (f64, f64)) -> ([f64; N], [f64; N]);

    /// Both variants, separate and fused multiply-adds.
    const VARIANTS: [(&str, SinCos); 2] = [
        ("separate", sin_cos_f64::<7>),
        ("fused", sin_cos_f64_fused::<7>),
    ];

    /// Distance in units in the last place of `want`, counting the sign.
    fn ulps(got: f64, want: f64) -> f64 {
        let ulp = if want == 0.0 {
            f64::MIN_POSITIVE
        } else {
            let e = want.abs().log2().floor();
            (e - 52.0).exp2()
        };
        (got - want).abs() / ulp
    }

    /// Seeded, uniform in ±`span`.
    fn angles(seed: u64, span: f64, count: usize) -> Vec<f64> {
        let mut s = seed;
        (0..count)
            .map(|_| {
                s = s.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1);
                ((s >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0) * span
            })
            .collect()
    }

    /// The rule: within 1 ulp of libm (glibc's correctly rounded in practice) for random joint angles, and
    /// for random angles up to the edge of the fast path, where the reduction's error grows with k; within
    /// 2 at the rare angles where the reduction's lost rounding shows (`reduced`).
    #[test]
    fn agrees_with_libm() {
        for (variant, sin_cos) in VARIANTS {
            for (seed, span) in [(1, std::f64::consts::PI), (2, 20.0), (3, REDUCED_MAX)] {
                let xs = angles(seed, span, 200_000);
                let mut worst: f64 = 0.0;
                for chunk in xs.chunks_exact(7) {
                    let x: [f64; 7] = chunk.try_into().unwrap();
                    let (s, c) = sin_cos(x, f64::sin_cos);
                    for i in 0..7 {
                        let (ws, wc) = x[i].sin_cos();
                        worst = worst.max(ulps(s[i], ws)).max(ulps(c[i], wc));
                    }
                }
                assert!(worst <= 1.0, "{variant}, span {span}: {worst} ulp");
            }
            // Angles where the reduction's lost rounding shows (a search of 1.2e9 results found 29 such 2 ulp
            // off libm; 200,000 random draws meet one with about 1 % chance): within 2 ulp, the bound.
            let hard = [
                0x409b_6612_26ba_ff61u64,
                0x40a4_e019_7691_ae7d,
                0x40d3_814b_3cfe_8e39,
            ]
            .map(f64::from_bits);
            let x = [
                hard[0],
                hard[1],
                hard[2],
                -hard[0],
                -hard[1],
                -hard[2],
                1.068_023_259_391_282_8,
            ];
            let (s, c) = sin_cos(x, f64::sin_cos);
            for i in 0..7 {
                let (ws, wc) = x[i].sin_cos();
                assert!(
                    ulps(s[i], ws) <= 2.0 && ulps(c[i], wc) <= 2.0,
                    "{variant} at {}",
                    x[i]
                );
            }
        }
    }

    /// Near the multiples of π/2 the result is tiny and the reduction's cancellation is exact: the error
    /// stays far below 1e-16 absolute.
    #[test]
    fn near_multiples_of_half_pi() {
        for k in (-64i32..=64).filter(|&k| k != 0) {
            let base = f64::from(k) * std::f64::consts::FRAC_PI_2;
            for step in -3i64..=3 {
                let x = f64::from_bits((base.to_bits() as i64 + step) as u64);
                let (ws, wc) = x.sin_cos();
                for (variant, sin_cos) in VARIANTS {
                    let (s, c) = sin_cos([x; 7], f64::sin_cos);
                    assert!(
                        (s[0] - ws).abs() <= 1e-31 + 2.3e-16 * ws.abs(),
                        "{variant} sin {x}"
                    );
                    assert!(
                        (c[0] - wc).abs() <= 1e-31 + 2.3e-16 * wc.abs(),
                        "{variant} cos {x}"
                    );
                }
            }
        }
    }

    /// Signed zero, a value past the fast path, infinity and NaN: the same as libm's.
    #[test]
    fn edges_take_the_scalar_path() {
        let (s, c) = sin_cos_f64([-0.0, 0.0], f64::sin_cos);
        assert_eq!(s[0].to_bits(), (-0.0f64).to_bits());
        assert_eq!((s[1].to_bits(), c[0], c[1]), (0.0f64.to_bits(), 1.0, 1.0));
        let far = [0.5, 3.0e7];
        let (s, c) = sin_cos_f64(far, f64::sin_cos);
        assert_eq!((s[1], c[1]), far[1].sin_cos());
        assert_eq!(
            (s[0], c[0]),
            far[0].sin_cos(),
            "an angle in range keeps the vectorised path beside one that takes libm's"
        );
        let (s, c) = sin_cos_f64([1.0, f64::NAN, f64::INFINITY], f64::sin_cos);
        assert!(s[1].is_nan() && c[1].is_nan() && s[2].is_nan() && c[2].is_nan());
        assert_eq!((s[0], c[0]), 1.0f64.sin_cos());
    }

    /// `packed` against `plain` on `x`, bit for bit.
    fn same_bits<const N: usize>(x: [f64; N], plain: SinCos<N>, packed: SinCos<N>) {
        let (ps, pc) = plain(x, f64::sin_cos);
        let (ks, kc) = packed(x, f64::sin_cos);
        for i in 0..N {
            assert_eq!(
                (ks[i].to_bits(), kc[i].to_bits()),
                (ps[i].to_bits(), pc[i].to_bits()),
                "lane {i} of {N}, at {}",
                x[i]
            );
        }
    }

    /// The packed variant is the fused one's lanes in other arrays: the same bits for every count of angles
    /// (one vector, several, the last partly padding), random angles of every span, the edges (signed
    /// zeros, past the fast path, infinities, NaN) among them. Fails if a lane's operations differ.
    #[test]
    fn the_packed_variant_gives_the_fused_bits() {
        let mut xs = angles(4, std::f64::consts::PI, 60_000);
        xs.extend(angles(5, REDUCED_MAX, 20_000));
        xs.extend(angles(6, 1.0e9, 2_000));
        let edges = [-0.0, 0.0, 3.0e7, f64::INFINITY, f64::NEG_INFINITY, f64::NAN];
        for (k, e) in edges.into_iter().enumerate() {
            xs[k * 997] = e;
        }
        macro_rules! each_count {
            ($($n:literal)*) => {$(
                for chunk in xs.chunks_exact($n) {
                    let x: [f64; $n] = chunk.try_into().unwrap();
                    same_bits(x, sin_cos_f64_fused::<$n>, sin_cos_f64_fused_packed::<$n>);
                }
            )*};
        }
        each_count!(1 2 3 5 6 7 8 9 12 16 17 24 25);
    }
}
