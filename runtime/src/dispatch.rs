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
//! On a CPU with AVX-512, a third copy compiled for it ([`InstructionSet::Avx512`], the `dispatch-avx512`
//! feature, default): its 32 vector registers hold what AVX2's 16 spill in the longest bodies, where a
//! `-C target-cpu=native` build on such a CPU ran the iiwa 14's `terms()` + `regressor()` and the Gen3's
//! 1.7 × as fast as the AVX2 copy (BENCHMARKS.md §1). It needs Rust 1.89 (the runtime's build script
//! compiles a probe; with an older compiler there is no third copy), and it costs a third compile of each
//! dispatched body, which the generator
//! leaves out of the models whose methods together take more than 50,000 operations, a chain of nine joints
//! or more ([`Kernel::AVX512`]). It evaluates the operations of the AVX2 copy, fused alike, and gives its
//! values to the bit.
//!
//! The baseline copy and the fusing ones compute the same operations in the same order but one: each `acc + a · b` of the generated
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
//! small (`robots/src/bin/dispatch_check.rs` checks it in every copy). [`force_portable`] selects the
//! baseline copy at run time, to measure the difference or to rule it out, and [`limit`] any narrower copy.
//! Without the feature, on other architectures, in a build that already targets AVX2 and FMA (a
//! `-C target-cpu=x86-64-v3` build has no AVX-512 copy either), or one that does not optimise for speed
//! (opt-level 0, 1, s or z, as the runtime crate is built: a debug build would pay three times the compile
//! time of a large model for it), [`run`] is a plain call and nothing is compiled twice.

/// A generated function's body with its arguments, so that [`run`] can compile it for the instruction set
/// it selects: the body is `#[inline(always)]`, and is inlined into each variant. A kernel written by hand
/// must mark its `run` `#[inline(always)]` too, and everything `run` calls: a body left out of line is
/// compiled once, for the baseline CPU, and every copy calls that (a fused multiply-add there is a call of
/// libm's `fma`).
pub trait Kernel {
    /// What the body returns.
    type Output;
    /// Whether [`run`] compiles a third copy of the body, for AVX-512 ([`InstructionSet::Avx512`]), where the
    /// runtime has one. The generator writes `false` for the kernels of a large model (more than
    /// `tvdyn_codegen`'s `AVX512_MAX_OPERATIONS` in its methods together: a chain of nine joints or more),
    /// whose build would pay a half more for it; their CPUs with AVX-512 run the AVX2+FMA copy.
    const AVX512: bool = true;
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
    /// [`MulAdd::sin_cos_all`], the same values, for the functions whose every sum starts from the sines
    /// and cosines (M and g: the generator's `packed_trig`), so that nothing else can run while they are
    /// computed. [`Fused512`] packs them eight to a vector, the last padded, which LLVM builds from the
    /// angles in registers: an array of seven is stored lane by lane and loaded as one masked vector, a load
    /// no store forwards (BENCHMARKS.md §1, twenty-seventh session: the Gen3's g 61 → 44 ns, its M 121 →
    /// 107). Only there: in the longest functions LLVM then keeps the vectors and takes a lane out at each
    /// use (the Gen3's `control_step`, 1,355 → 1,620 ns native, in a crate of its own with every method
    /// packed), and AVX2's four lanes gain nothing. By default [`MulAdd::sin_cos_all`].
    #[inline(always)]
    fn sin_cos_all_packed<T: crate::Real, const N: usize>(x: [T; N]) -> ([T; N], [T; N]) {
        Self::sin_cos_all(x)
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
    /// Packed as [`Fused512`] packs them in a build for a CPU with AVX-512 (`-C target-cpu=native` on
    /// one), where this is the only copy.
    #[inline(always)]
    fn sin_cos_all_packed<T: crate::Real, const N: usize>(x: [T; N]) -> ([T; N], [T; N]) {
        if cfg!(target_feature = "avx512f") {
            T::sin_cos_all_fused_packed(x)
        } else {
            T::sin_cos_all_fused(x)
        }
    }
}

/// [`Fused`], with the sines and cosines of [`MulAdd::sin_cos_all_packed`] packed eight to a 512-bit vector
/// ([`crate::Real::sin_cos_all_fused_packed`]): the AVX-512 copy's. The same operations as [`Fused`]: the
/// two agree to the bit.
#[derive(Debug)]
pub enum Fused512 {}

impl MulAdd for Fused512 {
    #[inline(always)]
    fn mul_add<T: crate::Real>(a: T, b: T, c: T) -> T {
        <Fused as MulAdd>::mul_add(a, b, c)
    }
    #[inline(always)]
    fn sin_cos_all<T: crate::Real, const N: usize>(x: [T; N]) -> ([T; N], [T; N]) {
        <Fused as MulAdd>::sin_cos_all(x)
    }
    #[inline(always)]
    fn sin_cos_all_packed<T: crate::Real, const N: usize>(x: [T; N]) -> ([T; N], [T; N]) {
        T::sin_cos_all_fused_packed(x)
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

/// [`sin_cos_all`] as [`CompiledMulAdd`] packs it ([`MulAdd::sin_cos_all_packed`]): what M and g call
/// where they are not dispatched.
#[inline(always)]
pub fn sin_cos_all_packed<T: crate::Real, const N: usize>(x: [T; N]) -> ([T; N], [T; N]) {
    <CompiledMulAdd as MulAdd>::sin_cos_all_packed(x)
}

/// A copy of the generated functions: the instruction set [`run`] uses on this CPU, ordered from the
/// narrowest of the copies. More may come (other architectures' copies), hence `non_exhaustive`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
#[non_exhaustive]
pub enum InstructionSet {
    /// What the crate was compiled for: the baseline of its target unless `-C target-cpu` or
    /// `-C target-feature` said more. In a build that already targets AVX2 and FMA (`-C target-cpu=native`
    /// on such a CPU) it is the only copy, and compiled for that CPU: there is no baseline copy to select.
    Compiled = 0,
    /// x86-64 with AVX2 and FMA, selected at run time.
    Avx2Fma = 1,
    /// x86-64 with AVX-512 (F, VL, DQ, BW and CD) besides, selected at run time: its 32 vector registers
    /// spill less of a long body than AVX2's 16, and `sin_cos_all` packs eight angles to a register. Built
    /// with Rust 1.89 or later only, and only for the kernels of models that keep it ([`Kernel::AVX512`]).
    /// It evaluates the same operations as [`InstructionSet::Avx2Fma`], fused alike: the two agree to the
    /// bit. LLVM's generic tuning gives it 512-bit instructions where they pay (`sin_cos_all` of eight
    /// angles), as a build for AMD's Zen 4 does; a build for Intel's Skylake-SP prefers 256-bit ones, since
    /// that CPU lowers its clock for a while after heavy 512-bit work. On such a CPU, [`limit`] it to
    /// [`InstructionSet::Avx2Fma`], or build without the `dispatch-avx512` feature.
    Avx512 = 2,
}

/// Returns `$kernel`'s value from the widest fusing copy the CPU runs ([`Kernel::AVX512`] permitting), if
/// any; falls through to the caller's baseline copy otherwise. A macro, so that [`run`] and [`run_outlined`]
/// return from the copy directly, as before there were two of them.
macro_rules! return_from_a_fused_copy {
    ($k:ty, $kernel:ident) => {
        #[cfg(dispatch_x86)]
        {
            let widest = x86::widest();
            #[cfg(dispatch_avx512)]
            if <$k>::AVX512 && widest == InstructionSet::Avx512 {
                // SAFETY: `widest` has said that the CPU has AVX-512, AVX2 and FMA.
                #[allow(unsafe_code)]
                return unsafe { x86::run_avx512($kernel) };
            }
            if widest >= InstructionSet::Avx2Fma {
                // SAFETY: `widest` has said that the CPU has AVX2 and FMA.
                #[allow(unsafe_code)]
                return unsafe { x86::run_avx2_fma($kernel) };
            }
        }
    };
}

/// Runs `kernel` in the widest instruction set available: see the module's documentation.
#[inline(always)]
pub fn run<K: Kernel>(kernel: K) -> K::Output {
    return_from_a_fused_copy!(K, kernel);
    kernel.run::<CompiledMulAdd>()
}

/// [`run`] for one segment of a long generated function (a 24-joint chain's Coriolis matrix is seven): the
/// copy for the compiled instruction set is not inlined into its caller either, so that each segment is a
/// function of its own in every copy, which LLVM optimises in time proportional to its length, and on every
/// core, where the function whole took it more than linear time on one.
#[inline(always)]
pub fn run_outlined<K: Kernel>(kernel: K) -> K::Output {
    return_from_a_fused_copy!(K, kernel);
    compiled(kernel)
}

/// [`run_outlined`]'s copy for the compiled instruction set.
#[inline(never)]
fn compiled<K: Kernel>(kernel: K) -> K::Output {
    kernel.run::<CompiledMulAdd>()
}

/// The widest instruction set [`run`] currently selects: for a kernel whose model keeps the AVX-512 copy
/// ([`Kernel::AVX512`]); the others run [`InstructionSet::Avx2Fma`] where this says
/// [`InstructionSet::Avx512`].
pub fn instruction_set() -> InstructionSet {
    #[cfg(dispatch_x86)]
    return x86::widest();
    #[cfg(not(dispatch_x86))]
    InstructionSet::Compiled
}

/// The copies this build of the crate has, from the narrowest: `[Compiled]` without the `dispatch` feature,
/// on other architectures and in builds of this crate not optimised for speed; `[Compiled, Avx2Fma]`, and
/// `Avx512` besides with the `dispatch-avx512` feature and Rust 1.89 or later, in an optimised x86-64 build
/// for the baseline CPU.
pub fn compiled_copies() -> &'static [InstructionSet] {
    #[cfg(dispatch_avx512)]
    return &[
        InstructionSet::Compiled,
        InstructionSet::Avx2Fma,
        InstructionSet::Avx512,
    ];
    #[cfg(all(dispatch_x86, not(dispatch_avx512)))]
    return &[InstructionSet::Compiled, InstructionSet::Avx2Fma];
    #[cfg(not(dispatch_x86))]
    &[InstructionSet::Compiled]
}

/// From now on, in every thread, [`run`] uses no copy wider than `widest`: [`InstructionSet::Compiled`]
/// the baseline copy, [`InstructionSet::Avx2Fma`] at most that one (to compare it with the AVX-512 copy,
/// or on a CPU that slows down for 512-bit instructions), [`InstructionSet::Avx512`] the run-time choice
/// again. Returns the limit it replaces, to restore. A no-op returning [`InstructionSet::Avx512`] where
/// there is nothing to choose. A call running in another thread meanwhile may finish in another copy: a
/// long function printed in segments ([`run_outlined`]) chooses for each segment, so its values are then
/// within the copies' agreement (rounding), not either copy's bits.
///
/// ```
/// use tvdyn::dispatch::{self, InstructionSet};
/// let chosen = dispatch::instruction_set(); // Avx512 or Avx2Fma in a release build on a CPU with them
/// let before = dispatch::limit(InstructionSet::Avx2Fma);
/// assert!(dispatch::instruction_set() <= InstructionSet::Avx2Fma);
/// dispatch::limit(InstructionSet::Compiled);
/// assert_eq!(dispatch::instruction_set(), InstructionSet::Compiled);
/// dispatch::limit(before);
/// assert_eq!(dispatch::instruction_set(), chosen);
/// ```
pub fn limit(widest: InstructionSet) -> InstructionSet {
    #[cfg(dispatch_x86)]
    return x86::from_u8(x86::LIMIT.swap(widest as u8, core::sync::atomic::Ordering::Relaxed));
    #[cfg(not(dispatch_x86))]
    {
        let _ = widest;
        InstructionSet::Avx512
    }
}

/// With `true`, [`run`] uses the compiled (baseline) copy from now on, in every thread; `false` lifts every
/// limit, [`limit`]'s included, back to the run-time choice: [`limit`] to [`InstructionSet::Compiled`] or
/// to [`InstructionSet::Avx512`]. In a build that already targets AVX2 and FMA there is one copy, compiled
/// for that CPU, and nothing to select ([`InstructionSet::Compiled`]).
///
/// ```
/// use tvdyn::dispatch::{self, InstructionSet};
/// let chosen = dispatch::instruction_set();
/// dispatch::force_portable(true);
/// assert_eq!(dispatch::instruction_set(), InstructionSet::Compiled);
/// dispatch::force_portable(false);
/// assert_eq!(dispatch::instruction_set(), chosen);
/// ```
pub fn force_portable(portable: bool) {
    let _ = limit(if portable {
        InstructionSet::Compiled
    } else {
        InstructionSet::Avx512
    });
}

#[cfg(dispatch_x86)]
mod x86 {
    use super::{InstructionSet, Kernel};
    use core::sync::atomic::{AtomicU8, Ordering};

    /// [`super::limit`]'s bound, as `InstructionSet as u8`.
    pub(super) static LIMIT: AtomicU8 = AtomicU8::new(InstructionSet::Avx512 as u8);

    /// What the CPU has, as `InstructionSet as u8`, plus one; 0 until first asked.
    static DETECTED: AtomicU8 = AtomicU8::new(0);

    /// The widest copy this CPU runs within [`LIMIT`]: two relaxed loads a call once the CPU was asked.
    #[inline(always)]
    pub(super) fn widest() -> InstructionSet {
        let detected = match DETECTED.load(Ordering::Relaxed) {
            0 => detect(),
            known => known - 1,
        };
        from_u8(detected.min(LIMIT.load(Ordering::Relaxed)))
    }

    /// Asks the CPU (std caches its answer too) and remembers it.
    #[cold]
    #[inline(never)]
    fn detect() -> u8 {
        let avx2_fma =
            std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma");
        let avx512 = avx2_fma
            && cfg!(dispatch_avx512)
            && std::is_x86_feature_detected!("avx512f")
            && std::is_x86_feature_detected!("avx512vl")
            && std::is_x86_feature_detected!("avx512dq")
            && std::is_x86_feature_detected!("avx512bw")
            && std::is_x86_feature_detected!("avx512cd");
        let set = if avx512 {
            InstructionSet::Avx512
        } else if avx2_fma {
            InstructionSet::Avx2Fma
        } else {
            InstructionSet::Compiled
        };
        DETECTED.store(set as u8 + 1, Ordering::Relaxed);
        set as u8
    }

    #[inline(always)]
    pub(super) fn from_u8(set: u8) -> InstructionSet {
        match set {
            0 => InstructionSet::Compiled,
            1 => InstructionSet::Avx2Fma,
            _ => InstructionSet::Avx512,
        }
    }

    /// `kernel` in the copy compiled for AVX2 and FMA.
    ///
    /// # Safety
    ///
    /// The CPU must have both features ([`widest`] says whether it has).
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

    /// `kernel` in the copy compiled for AVX-512.
    ///
    /// # Safety
    ///
    /// The CPU must have AVX-512 F, VL, DQ, BW and CD, AVX2 and FMA ([`widest`] says whether it has).
    #[cfg(dispatch_avx512)]
    #[inline]
    #[allow(unsafe_code)]
    pub(super) unsafe fn run_avx512<K: Kernel>(kernel: K) -> K::Output {
        // SAFETY: `avx512` may only run on a CPU with these features, this function's own precondition.
        unsafe { avx512(kernel) }
    }

    /// The body compiled with AVX-512 (the subset every AVX-512 CPU since Skylake-SP has), AVX2 and FMA.
    #[cfg(dispatch_avx512)]
    #[allow(unsafe_code)]
    #[target_feature(enable = "avx512f,avx512vl,avx512dq,avx512bw,avx512cd,avx2,fma")]
    unsafe fn avx512<K: Kernel>(kernel: K) -> K::Output {
        kernel.run::<super::Fused512>()
    }
}
