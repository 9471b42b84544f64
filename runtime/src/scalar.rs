//! The scalar the generated code computes in: `f64` by default, `f32` on a microcontroller, a dual number for
//! exact derivatives ([`crate::derivatives`]).
//!
//! The generated methods of [`crate::Model`] are generic over [`Real`] and use nothing but its operations:
//! `+ − × ÷`, negation, a literal ([`Real::from_f64`]), `sin`, `cos`, `sin_cos`, [`Real::sin_cos_all`] (every
//! joint angle of a method at once), a comparison with zero and [`Real::is_finite`]. Monomorphised for
//! `f64`, every literal is the `f64` itself and every call the inherent method, so that `f64` costs nothing
//! extra (BENCHMARKS.md §8); its `sin_cos_all` is [`crate::trig`]'s vectorised kernel. Without the `std`
//! feature the other trigonometry of `f32` and `f64` comes from `libm`.

use core::fmt::Debug;
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

/// A real scalar for the generated code: a field with the trigonometry of the joint angles.
///
/// The arithmetic bounds are those nalgebra asks of a matrix product (`Scalar`, `Zero`, `One`, the
/// assigning operators), so that `Matrix<N, N, T> * Vector<N, T>` works for every `Real`.
pub trait Real:
    nalgebra::Scalar
    + Copy
    + Debug
    + PartialOrd
    + num_traits::Zero
    + num_traits::One
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
    + DivAssign
{
    /// The constant `x` (rounded for `f32`; a constant, with zero derivatives, for a dual number).
    fn from_f64(x: f64) -> Self;
    /// The value, as an `f64` (a dual number's real part).
    fn to_f64(self) -> f64;
    /// sin x.
    fn sin(self) -> Self;
    /// cos x.
    fn cos(self) -> Self;
    /// (sin x, cos x), in one call where the platform has one.
    fn sin_cos(self) -> (Self, Self);
    /// (sin xᵢ, cos xᵢ) of several angles at once: what a generated function computes first, of its
    /// joint angles. By default [`Real::sin_cos`] of each; `f64` and the dual numbers evaluate all of them
    /// together, vectorised ([`crate::trig`]).
    #[inline(always)]
    fn sin_cos_all<const N: usize>(x: [Self; N]) -> ([Self; N], [Self; N]) {
        let (mut s, mut c) = (x, x);
        for i in 0..N {
            (s[i], c[i]) = x[i].sin_cos();
        }
        (s, c)
    }
    /// [`Real::sin_cos_all`] with its multiply-adds fused where [`Real::fused_mul_add`] fuses: what the
    /// generated code calls in a copy that fuses ([`crate::dispatch::Fused`]), so that its sines round as
    /// its sums do. By default [`Real::sin_cos_all`]; `f64`'s is [`crate::trig::sin_cos_f64_fused`].
    #[inline(always)]
    fn sin_cos_all_fused<const N: usize>(x: [Self; N]) -> ([Self; N], [Self; N]) {
        Self::sin_cos_all(x)
    }
    /// [`Real::sin_cos_all_fused`], the same values, packed for 512-bit vectors
    /// ([`crate::dispatch::Fused512`]): `f64`'s computes them eight to a vector
    /// ([`crate::trig::sin_cos_f64_fused_packed`]). By default [`Real::sin_cos_all_fused`].
    #[inline(always)]
    fn sin_cos_all_fused_packed<const N: usize>(x: [Self; N]) -> ([Self; N], [Self; N]) {
        Self::sin_cos_all_fused(x)
    }
    /// `self · a + b` with one rounding, where the generated code runs in a copy compiled for a CPU with
    /// fused multiply-adds ([`crate::dispatch::MulAdd`] calls it only there: elsewhere `f64::mul_add` is a
    /// library call). By default `self * a + b`; the dual numbers round their value once, as `f64` does.
    #[inline(always)]
    fn fused_mul_add(self, a: Self, b: Self) -> Self {
        self * a + b
    }
    /// √x.
    fn sqrt(self) -> Self;
    /// |x|.
    fn abs(self) -> Self;
    /// tanh x (the smooth compensators).
    fn tanh(self) -> Self;
    /// Neither infinite nor NaN (for a dual number: nor any derivative).
    fn is_finite(self) -> bool;
    /// The gap between 1 and the next value of the type, as an `f64` (f64's by default, f32's for f32):
    /// how far a check of values in this type must allow for their rounding.
    const EPSILON: f64 = f64::EPSILON;
}

macro_rules! float {
    ($t:ty, $libm_sqrt:ident, $libm_tanh:ident $(, $all:item)*) => {
        impl Real for $t {
            const EPSILON: f64 = <$t>::EPSILON as f64;
            #[inline(always)]
            fn from_f64(x: f64) -> Self {
                x as $t
            }
            #[inline(always)]
            fn to_f64(self) -> f64 {
                self as f64
            }
            $($all)*
            #[inline(always)]
            fn sqrt(self) -> Self {
                #[cfg(feature = "std")]
                return <$t>::sqrt(self);
                #[cfg(not(feature = "std"))]
                return libm::$libm_sqrt(self);
            }
            #[cfg(feature = "std")]
            #[inline(always)]
            fn fused_mul_add(self, a: Self, b: Self) -> Self {
                <$t>::mul_add(self, a, b)
            }
            #[inline(always)]
            fn abs(self) -> Self {
                <$t>::abs(self)
            }
            #[inline(always)]
            fn tanh(self) -> Self {
                #[cfg(feature = "std")]
                return <$t>::tanh(self);
                #[cfg(not(feature = "std"))]
                return libm::$libm_tanh(self);
            }
            #[inline(always)]
            fn is_finite(self) -> bool {
                <$t>::is_finite(self)
            }
        }
    };
}

float!(
    f64,
    sqrt,
    tanh,
    #[inline(always)]
    fn sin(self) -> Self {
        #[cfg(feature = "std")]
        return f64::sin(self);
        #[cfg(not(feature = "std"))]
        return libm::sin(self);
    },
    #[inline(always)]
    fn cos(self) -> Self {
        #[cfg(feature = "std")]
        return f64::cos(self);
        #[cfg(not(feature = "std"))]
        return libm::cos(self);
    },
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        #[cfg(feature = "std")]
        return f64::sin_cos(self);
        #[cfg(not(feature = "std"))]
        return libm::sincos(self);
    },
    #[inline(always)]
    fn sin_cos_all<const N: usize>(x: [f64; N]) -> ([f64; N], [f64; N]) {
        crate::trig::sin_cos_f64(x, <f64 as Real>::sin_cos)
    },
    #[inline(always)]
    fn sin_cos_all_fused<const N: usize>(x: [f64; N]) -> ([f64; N], [f64; N]) {
        crate::trig::sin_cos_f64_fused(x, <f64 as Real>::sin_cos)
    },
    #[inline(always)]
    fn sin_cos_all_fused_packed<const N: usize>(x: [f64; N]) -> ([f64; N], [f64; N]) {
        crate::trig::sin_cos_f64_fused_packed(x, <f64 as Real>::sin_cos)
    }
);
// f32's trigonometry without std in f32 arithmetic alone (libm's `sincosf` computes in f64: software on a
// single-precision FPU, a Cortex-M4F's); with std the platform's, which on a host with an f64 FPU
// executes fewer instructions (callgrind: the Panda's f32 terms 3.8 % more with this routine).
float!(
    f32,
    sqrtf,
    tanhf,
    #[inline(always)]
    fn sin(self) -> Self {
        #[cfg(feature = "std")]
        return f32::sin(self);
        #[cfg(not(feature = "std"))]
        return crate::trig::sin_cos_f32(self).0;
    },
    #[inline(always)]
    fn cos(self) -> Self {
        #[cfg(feature = "std")]
        return f32::cos(self);
        #[cfg(not(feature = "std"))]
        return crate::trig::sin_cos_f32(self).1;
    },
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        #[cfg(feature = "std")]
        return f32::sin_cos(self);
        #[cfg(not(feature = "std"))]
        return crate::trig::sin_cos_f32(self);
    }
);

/// A dual number with `K` infinitesimal parts: `re + Σ du[k] εₖ` with `εₖ εₗ = 0`. Every operation carries
/// the exact first derivatives along, so that a model evaluated at `q + Σ eₖ εₖ` returns its value and its
/// Jacobian with respect to q in one pass (forward-mode automatic differentiation; see
/// [`crate::derivatives`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dual<const K: usize> {
    /// The value.
    pub re: f64,
    /// The derivatives along the `K` seeded directions.
    pub du: [f64; K],
}

impl<const K: usize> Dual<K> {
    /// A constant: no derivatives.
    pub const fn constant(re: f64) -> Self {
        Dual { re, du: [0.0; K] }
    }

    /// The `k`-th seeded variable at `re`: derivative 1 along direction k.
    ///
    /// # Panics
    ///
    /// If `k ≥ K`, as indexing past an array does: a direction the dual number does not carry is a
    /// mistake in the caller's seeding, not an input.
    pub fn variable(re: f64, k: usize) -> Self {
        let mut du = [0.0; K];
        du[k] = 1.0;
        Dual { re, du }
    }

    /// `f(re) + f′(re) du`: the chain rule for a function of one variable.
    #[inline]
    fn chain(self, value: f64, slope: f64) -> Self {
        Dual {
            re: value,
            du: self.du.map(|d| slope * d),
        }
    }
}

impl<const K: usize> PartialOrd for Dual<K> {
    /// By value: the generated code compares only pivots with zero. `==` compares the derivatives too, so
    /// two dual numbers of one value and other derivatives are `Equal` here and not `==`: generic code that
    /// needs the two to agree (a sort's dedup) should compare `re`.
    fn partial_cmp(&self, other: &Self) -> Option<core::cmp::Ordering> {
        self.re.partial_cmp(&other.re)
    }
}

impl<const K: usize> Add for Dual<K> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        let mut du = self.du;
        for k in 0..K {
            du[k] += o.du[k];
        }
        Dual {
            re: self.re + o.re,
            du,
        }
    }
}

impl<const K: usize> Sub for Dual<K> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        let mut du = self.du;
        for k in 0..K {
            du[k] -= o.du[k];
        }
        Dual {
            re: self.re - o.re,
            du,
        }
    }
}

impl<const K: usize> Mul for Dual<K> {
    type Output = Self;
    #[inline]
    fn mul(self, o: Self) -> Self {
        let mut du = [0.0; K];
        for k in 0..K {
            du[k] = self.du[k] * o.re + self.re * o.du[k];
        }
        Dual {
            re: self.re * o.re,
            du,
        }
    }
}

impl<const K: usize> Div for Dual<K> {
    type Output = Self;
    #[inline]
    fn div(self, o: Self) -> Self {
        let re = self.re / o.re;
        let mut du = [0.0; K];
        for k in 0..K {
            du[k] = (self.du[k] - re * o.du[k]) / o.re;
        }
        Dual { re, du }
    }
}

impl<const K: usize> Neg for Dual<K> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Dual {
            re: -self.re,
            du: self.du.map(|d| -d),
        }
    }
}

macro_rules! assign {
    ($tr:ident, $f:ident, $op:tt) => {
        impl<const K: usize> $tr for Dual<K> {
            #[inline]
            fn $f(&mut self, o: Self) {
                *self = *self $op o;
            }
        }
    };
}
assign!(AddAssign, add_assign, +);
assign!(SubAssign, sub_assign, -);
assign!(MulAssign, mul_assign, *);
assign!(DivAssign, div_assign, /);

impl<const K: usize> num_traits::Zero for Dual<K> {
    fn zero() -> Self {
        Self::constant(0.0)
    }
    fn is_zero(&self) -> bool {
        self.re == 0.0 && self.du.iter().all(|d| *d == 0.0)
    }
}

impl<const K: usize> num_traits::One for Dual<K> {
    fn one() -> Self {
        Self::constant(1.0)
    }
}

impl<const K: usize> Dual<K> {
    /// sin xᵢ and cos xᵢ with their derivatives, from the values `(s, c)` computed for `x`'s values.
    #[inline]
    fn with_sines<const N: usize>(
        x: [Self; N],
        (s, c): ([f64; N], [f64; N]),
    ) -> ([Self; N], [Self; N]) {
        let (mut ds, mut dc) = (x, x);
        for i in 0..N {
            ds[i] = x[i].chain(s[i], c[i]);
            dc[i] = x[i].chain(c[i], -s[i]);
        }
        (ds, dc)
    }
}

/// eˣ, for the slope of the dual numbers' tanh.
#[inline]
fn exp(x: f64) -> f64 {
    #[cfg(feature = "std")]
    return x.exp();
    #[cfg(not(feature = "std"))]
    return libm::exp(x);
}

impl<const K: usize> Real for Dual<K> {
    #[inline]
    fn from_f64(x: f64) -> Self {
        Self::constant(x)
    }
    #[inline]
    fn to_f64(self) -> f64 {
        self.re
    }
    #[inline]
    fn sin(self) -> Self {
        let (s, c) = Real::sin_cos(self.re);
        self.chain(s, c)
    }
    #[inline]
    fn cos(self) -> Self {
        let (s, c) = Real::sin_cos(self.re);
        self.chain(c, -s)
    }
    #[inline]
    fn sin_cos(self) -> (Self, Self) {
        let (s, c) = Real::sin_cos(self.re);
        (self.chain(s, c), self.chain(c, -s))
    }
    /// The values by `f64`'s [`Real::sin_cos_all`], so that a model's values in dual numbers are its values
    /// in `f64` to the bit.
    #[inline]
    fn sin_cos_all<const N: usize>(x: [Self; N]) -> ([Self; N], [Self; N]) {
        Self::with_sines(x, <f64 as Real>::sin_cos_all(x.map(|d| d.re)))
    }
    /// The values by `f64`'s [`Real::sin_cos_all_fused`], as [`Real::sin_cos_all`] takes `f64`'s: in a copy
    /// that fuses (`tvdyn::dispatch`), the dual numbers' values are still `f64`'s there to the bit.
    #[inline]
    fn sin_cos_all_fused<const N: usize>(x: [Self; N]) -> ([Self; N], [Self; N]) {
        Self::with_sines(x, <f64 as Real>::sin_cos_all_fused(x.map(|d| d.re)))
    }
    /// The value rounded once, as `f64`'s [`Real::fused_mul_add`] rounds it; the derivatives as
    /// `self * a + b` forms them (d(self · a) + d b).
    #[inline]
    fn fused_mul_add(self, a: Self, b: Self) -> Self {
        let mut du = [0.0; K];
        for (k, d) in du.iter_mut().enumerate() {
            *d = self.du[k] * a.re + self.re * a.du[k] + b.du[k];
        }
        Dual {
            re: <f64 as Real>::fused_mul_add(self.re, a.re, b.re),
            du,
        }
    }
    /// At 0 the slope is infinite: along a direction the argument does not move (its derivative 0, a
    /// constant's every one) the derivative is 0, not ∞ · 0 = NaN (the norm of a zero error vector).
    #[inline]
    fn sqrt(self) -> Self {
        let r = Real::sqrt(self.re);
        let slope = 0.5 / r;
        Dual {
            re: r,
            du: self.du.map(|d| if d == 0.0 { 0.0 } else { slope * d }),
        }
    }
    /// The derivative +1 at 0 (a choice: |x| has none there); the value `f64`'s, +0 at −0.
    #[inline]
    fn abs(self) -> Self {
        if self.re < 0.0 {
            -self
        } else {
            Dual {
                re: Real::abs(self.re),
                du: self.du,
            }
        }
    }
    /// The slope 1/cosh² x, as 4e/(1 + e)² with e = exp(−2|x|): `1 − tanh²` loses its relative accuracy
    /// past |x| ≈ 10 (77 % at 19, 0 from 20 on, where the slope is 1.7e-17).
    #[inline]
    fn tanh(self) -> Self {
        let t = Real::tanh(self.re);
        let e = exp(-2.0 * Real::abs(self.re));
        self.chain(t, 4.0 * e / ((1.0 + e) * (1.0 + e)))
    }
    #[inline]
    fn is_finite(self) -> bool {
        self.re.is_finite() && self.du.iter().all(|d| d.is_finite())
    }
}

#[cfg(test)]
mod tests {
    use super::{Dual, Real};

    /// Each rule of the dual numbers against a central difference of the same expression in f64.
    #[test]
    fn dual_numbers_differentiate_every_operation() {
        fn f<T: Real>(x: T, y: T) -> T {
            let (s, c) = (x * y).sin_cos();
            (s + T::from_f64(2.0)) / (c * c + T::one()) - x.cos() * y.sqrt()
                + (x - y).tanh() * x.abs()
                - (-y).sin()
        }
        let (x, y) = (0.7, 1.3);
        let d = f(Dual::<2>::variable(x, 0), Dual::<2>::variable(y, 1));
        let h = 1e-6;
        let dx = (f(x + h, y) - f(x - h, y)) / (2.0 * h);
        let dy = (f(x, y + h) - f(x, y - h)) / (2.0 * h);
        assert!((d.re - f(x, y)).abs() < 1e-15);
        assert!((d.du[0] - dx).abs() < 1e-8, "{} vs {dx}", d.du[0]);
        assert!((d.du[1] - dy).abs() < 1e-8, "{} vs {dy}", d.du[1]);
    }

    /// Where f64's rules give no derivative or a poor one: √ at 0 moves only along the directions its
    /// argument moves (a constant's derivatives stay 0, not NaN); |−0| is +0 as f64's; tanh's slope keeps its
    /// relative accuracy far out (1/cosh², where 1 − tanh² is 0 from 20 on); a fused multiply-add rounds its
    /// value once, as f64's.
    #[test]
    fn dual_numbers_keep_f64s_contract_at_the_edges() {
        let zero = Dual::<2>::constant(0.0).sqrt();
        assert_eq!((zero.re, zero.du), (0.0, [0.0, 0.0]));
        let moving = Dual::<2>::variable(0.0, 0).sqrt();
        assert_eq!(moving.du[0], f64::INFINITY);
        assert_eq!(moving.du[1], 0.0);
        let x = Dual::<1>::variable(0.0, 0);
        assert_eq!((x * x).sqrt().du, [0.0]);
        assert!(Dual::<1>::variable(-0.0, 0).abs().re.is_sign_positive());
        for x in [0.3, -2.0, 10.0, 19.0, -20.0, 25.0] {
            let exact = 1.0 / (f64::cosh(x) * f64::cosh(x));
            let slope = Dual::<1>::variable(x, 0).tanh().du[0];
            assert!(
                (slope - exact).abs() <= 1e-14 * exact,
                "tanh'({x}) {slope} vs {exact}"
            );
        }
        let (a, b, c) = (0.1, 3.0, -0.3);
        let fused = Dual::<1>::variable(a, 0).fused_mul_add(Dual::constant(b), Dual::constant(c));
        assert_eq!(fused.re.to_bits(), f64::mul_add(a, b, c).to_bits());
        assert_ne!(
            fused.re.to_bits(),
            (a * b + c).to_bits(),
            "a case where one rounding differs"
        );
        assert_eq!(fused.du, [b]);
    }

    /// All angles at once: f64 within 1 ulp of libm (`crate::trig`), the dual numbers its values to the bit
    /// with the derivatives of sin and cos, f32 libm's own.
    #[test]
    fn sin_cos_all_matches_one_angle_at_a_time() {
        let x = [0.3, -2.9, 3.1, 1.0e6, -0.0];
        let (s, c) = <f64 as Real>::sin_cos_all(x);
        for i in 0..x.len() {
            let (ws, wc) = x[i].sin_cos();
            assert!(
                (s[i] - ws).abs() <= 2.3e-16 && (c[i] - wc).abs() <= 2.3e-16,
                "{}",
                x[i]
            );
        }
        let d = x.map(|v| Dual::<1> { re: v, du: [2.0] });
        let (ds, dc) = Real::sin_cos_all(d);
        for i in 0..x.len() {
            assert_eq!(
                (ds[i].re.to_bits(), dc[i].re.to_bits()),
                (s[i].to_bits(), c[i].to_bits())
            );
            assert_eq!((ds[i].du[0], dc[i].du[0]), (2.0 * c[i], -2.0 * s[i]));
        }
        let xf = [0.3f32, -2.9];
        let (sf, cf) = Real::sin_cos_all(xf);
        assert_eq!((sf[1], cf[1]), (-2.9f32).sin_cos());
    }

    #[test]
    fn f32_rounds_literals_and_keeps_the_trigonometry() {
        let x = <f32 as Real>::from_f64(0.1);
        assert_eq!(x, 0.1f32);
        let (s, c) = Real::sin_cos(x);
        assert!((s - 0.1f32.sin()).abs() < 1e-7 && (c - 0.1f32.cos()).abs() < 1e-7);
    }
}
