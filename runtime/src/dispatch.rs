//! Runtime choice of the instruction set for the large generated functions (issue 14, point 3).
//!
//! A user's `cargo build --release` compiles for the baseline x86-64 (SSE2): two-operand instructions, so
//! the long straight-line bodies of the Coriolis matrix, the regressor and the control step spend a fifth to
//! a quarter of their instructions on register copies and spills (BENCHMARKS.md §1: 1.09–1.33 × the
//! instructions of a `-C target-cpu=native` build, by callgrind), and [`crate::Real::sin_cos_all`] packs
//! two angles to a register where AVX2 packs four. The generated code therefore hands each large body, and
//! each that takes the sines and cosines of three or more joint angles, and every method a dispatched
//! bundle (`terms`, `control_step`) computes, to [`run`] as a [`Kernel`]; with the `dispatch` feature (default) and on an x86-64 CPU that
//! has AVX2 and FMA, [`run`] executes it in a copy compiled with those features (three-operand VEX
//! instructions), found once by `std::is_x86_feature_detected!` and cached.
//!
//! The two copies compute the same operations in the same order but one: each `acc + a · b` of the generated
//! sums is a [`MulAdd`], which the AVX2+FMA copy evaluates fused, rounded once ([`Fused`]), and the baseline
//! copy as a multiplication and an addition ([`Separate`]; Rust never contracts `a * b + c` itself); the
//! sines and cosines go through the same [`MulAdd`] ([`MulAdd::sin_cos_all`]), their polynomials fused
//! or not alike. So the
//! copies agree to rounding, not to the bit: within 1e-13 (f64) and 5e-5 (f32) of each method's largest
//! value, 5.4e-15 and 9.9e-7 measured (test `robots/tests/dispatch.rs`); fusing took 0.82–0.91 × the
//! instructions of the six- and seven-joint arms' C and regressor (BENCHMARKS.md §1). A build for a CPU with
//! FMA (`-C target-cpu=native`) fuses everywhere ([`CompiledMulAdd`]); within one copy every method rounds
//! alike (a product in a sum is fused, or not, alike in every method that computes the sum, whatever each
//! keeps as a temporary: the generator's fusion contract), so `terms()` and `control_step()` still equal the
//! separate methods to the bit: where a bundle is dispatched, every method under the contract is, however
//! small (`robots/src/bin/dispatch_check.rs` checks it in both copies). [`force_portable`] selects the baseline copy at run
//! time, to measure the difference or to rule it out. Without the feature, on other architectures, in a
//! build that already targets AVX2 and FMA, or one that does not optimise for speed (opt-level 0, 1, s or
//! z, as the runtime crate is built: a debug build would pay three times the compile time of a large model
//! for it), [`run`] is a plain call and nothing is compiled twice.

/// A generated function's body with its arguments, so that [`run`] can compile it for the instruction set
/// it selects: the body is `#[inline(always)]`, and is inlined into each variant.
pub trait Kernel {
    /// What the body returns.
    type Output;
    /// Runs the body, its sums of products evaluated by `A`.
    fn run<A: MulAdd>(self) -> Self::Output;
}

/// How a kernel evaluates each `acc + a · b` of its sums (left to right, as the tape adds): [`Fused`], one
/// rounding, in a copy compiled for a CPU with fused multiply-adds; [`Separate`], a multiplication and an
/// addition, elsewhere, where `f64::mul_add` would be a library call.
pub trait MulAdd {
    /// `a · b + c`.
    fn mul_add<T: crate::Real>(a: T, b: T, c: T) -> T;
    /// (sin xᵢ, cos xᵢ) of the function's joint angles, their polynomials' multiply-adds evaluated the same
    /// way: by default [`crate::Real::sin_cos_all`], [`crate::Real::sin_cos_all_fused`] for [`Fused`].
    #[inline(always)]
    fn sin_cos_all<T: crate::Real, const N: usize>(x: [T; N]) -> ([T; N], [T; N]) {
        T::sin_cos_all(x)
    }
}

/// `a · b + c` rounded once ([`crate::Real::fused_mul_add`]).
#[derive(Debug)]
pub enum Fused {}

/// `a · b + c` rounded twice, as written.
#[derive(Debug)]
pub enum Separate {}

impl MulAdd for Fused {
    #[inline(always)]
    fn mul_add<T: crate::Real>(a: T, b: T, c: T) -> T {
        a.fused_mul_add(b, c)
    }
    #[inline(always)]
    fn sin_cos_all<T: crate::Real, const N: usize>(x: [T; N]) -> ([T; N], [T; N]) {
        T::sin_cos_all_fused(x)
    }
}

impl MulAdd for Separate {
    #[inline(always)]
    fn mul_add<T: crate::Real>(a: T, b: T, c: T) -> T {
        a * b + c
    }
}

/// What the compiled copy uses, and every generated function that is not dispatched: [`Fused`] in a build
/// for a CPU with FMA (`-C target-cpu=native` on one), [`Separate`] otherwise.
#[cfg(all(target_arch = "x86_64", target_feature = "fma", feature = "std"))]
pub type CompiledMulAdd = Fused;
/// What the compiled copy uses, and every generated function that is not dispatched: [`Fused`] in a build
/// for a CPU with FMA (`-C target-cpu=native` on one), [`Separate`] otherwise.
#[cfg(not(all(target_arch = "x86_64", target_feature = "fma", feature = "std")))]
pub type CompiledMulAdd = Separate;

/// `a · b + c` as [`CompiledMulAdd`] evaluates it: what the generated functions that are not dispatched call.
#[inline(always)]
pub fn mul_add<T: crate::Real>(a: T, b: T, c: T) -> T {
    <CompiledMulAdd as MulAdd>::mul_add(a, b, c)
}

/// The sines and cosines as [`CompiledMulAdd`] evaluates them: what the generated functions that are not
/// dispatched call.
#[inline(always)]
pub fn sin_cos_all<T: crate::Real, const N: usize>(x: [T; N]) -> ([T; N], [T; N]) {
    <CompiledMulAdd as MulAdd>::sin_cos_all(x)
}

/// The instruction set [`run`] uses on this CPU.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InstructionSet {
    /// What the crate was compiled for (the baseline of its target unless `-C target-cpu` or
    /// `-C target-feature` said more).
    Compiled,
    /// x86-64 with AVX2 and FMA, selected at run time.
    Avx2Fma,
}

/// Runs `kernel` in the widest instruction set available: see the module's documentation.
#[inline(always)]
pub fn run<K: Kernel>(kernel: K) -> K::Output {
    #[cfg(dispatch_x86)]
    if x86::use_avx2_fma() {
        // SAFETY: `use_avx2_fma` has just said that the CPU has AVX2 and FMA.
        #[allow(unsafe_code)]
        return unsafe { x86::run_avx2_fma(kernel) };
    }
    kernel.run::<CompiledMulAdd>()
}

/// [`run`] for one segment of a long generated function (a 24-joint chain's Coriolis matrix is seven): the
/// copy for the compiled instruction set is not inlined into its caller either, so that each segment is a
/// function of its own in both copies, which LLVM optimises in time proportional to its length, and on every
/// core, where the function whole took it more than linear time on one.
#[inline(always)]
pub fn run_outlined<K: Kernel>(kernel: K) -> K::Output {
    #[cfg(dispatch_x86)]
    if x86::use_avx2_fma() {
        // SAFETY: `use_avx2_fma` has just said that the CPU has AVX2 and FMA.
        #[allow(unsafe_code)]
        return unsafe { x86::run_avx2_fma(kernel) };
    }
    compiled(kernel)
}

/// [`run_outlined`]'s copy for the compiled instruction set.
#[inline(never)]
fn compiled<K: Kernel>(kernel: K) -> K::Output {
    kernel.run::<CompiledMulAdd>()
}

/// The instruction set [`run`] currently selects.
pub fn instruction_set() -> InstructionSet {
    #[cfg(dispatch_x86)]
    if x86::use_avx2_fma() {
        return InstructionSet::Avx2Fma;
    }
    InstructionSet::Compiled
}

/// With `true`, [`run`] uses the compiled (baseline) copy from now on, in every thread; `false` restores the
/// run-time choice. A no-op where there is nothing to choose. A call running in another thread meanwhile
/// may finish in the other copy: a long function printed in segments ([`run_outlined`]) chooses for each
/// segment, so its values are then within the copies' agreement (rounding), not either copy's bits.
///
/// ```
/// use tvdyn::dispatch::{self, InstructionSet};
/// let chosen = dispatch::instruction_set(); // Avx2Fma in a release build on a CPU with AVX2 and FMA
/// dispatch::force_portable(true);
/// assert_eq!(dispatch::instruction_set(), InstructionSet::Compiled);
/// dispatch::force_portable(false);
/// assert_eq!(dispatch::instruction_set(), chosen);
/// ```
pub fn force_portable(portable: bool) {
    #[cfg(dispatch_x86)]
    x86::PORTABLE.store(portable, core::sync::atomic::Ordering::Relaxed);
    #[cfg(not(dispatch_x86))]
    let _ = portable;
}

#[cfg(dispatch_x86)]
mod x86 {
    use super::Kernel;
    use core::sync::atomic::{AtomicBool, Ordering};

    pub(super) static PORTABLE: AtomicBool = AtomicBool::new(false);

    /// std caches the CPUID answer; this costs two relaxed loads a call.
    #[inline(always)]
    pub(super) fn use_avx2_fma() -> bool {
        !PORTABLE.load(Ordering::Relaxed)
            && std::is_x86_feature_detected!("avx2")
            && std::is_x86_feature_detected!("fma")
    }

    /// `kernel` in the copy compiled for AVX2 and FMA.
    ///
    /// # Safety
    ///
    /// The CPU must have both features ([`use_avx2_fma`] says whether it has).
    #[inline]
    #[allow(unsafe_code)]
    pub(super) unsafe fn run_avx2_fma<K: Kernel>(kernel: K) -> K::Output {
        // SAFETY: `avx2_fma` may only run on a CPU with AVX2 and FMA, this function's own precondition.
        unsafe { avx2_fma(kernel) }
    }

    /// The body compiled with AVX2 and FMA: `Kernel::run` is `#[inline(always)]`, and LLVM inlines a callee
    /// into a caller whose features are a superset of its own, so the whole body is compiled for them.
    #[allow(unsafe_code)]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn avx2_fma<K: Kernel>(kernel: K) -> K::Output {
        kernel.run::<super::Fused>()
    }
}
