//! tvdyn runtime: models of serial manipulators whose mass and inertia change in time, controllers that
//! consume them, and the closed-loop simulation that tests them.
//!
//! A model is generated at build time from an annotated URDF:
//!
//! ```ignore
//! #[derive(tvdyn::Model)]
//! #[tvdyn(urdf = "robots/nsk_two_link.urdf")]
//! pub struct NskTwoLink;
//! ```
//!
//! and implements [`Model`], the dynamics of the thesis' (2.44):
//! `M(q, φ1) q̈ + C(q, q̇, φ1) q̇ + F(q, φ2) q̇ + g(q, φ1) = τ`.

//! Without the default `std` feature the crate is `#![no_std]` (the trigonometry from `libm`): the models,
//! the controllers and their gains build for a microcontroller (`thumbv7em-none-eabihf`, see README); the
//! closed-loop simulation needs `std`. With the default `dispatch` feature, the large generated functions
//! run, on an x86-64 CPU with AVX2 and FMA, in a copy compiled for them and chosen at run time
//! ([`dispatch`]): a plain `cargo build --release` then times 0.89–1.12 × a `-C target-cpu=native` build in the quietest run
//! (BENCHMARKS.md §1).

#![cfg_attr(not(feature = "std"), no_std)]

// The derive's output names `::tvdyn::...`; this lets it be used inside this crate's own tests too.
#[allow(unused_extern_crates)]
extern crate self as tvdyn;

pub mod control;
pub mod derivatives;
pub mod dispatch;
mod linalg;
pub mod model;
pub mod scalar;
#[cfg(feature = "std")]
pub mod sim;
pub mod trig;

pub use model::{
    BaseParameters, CenterOfMass, ControlStep, Kinematics, Model, Pose, Regressor, Terms,
};
pub use nalgebra;
pub use scalar::{Dual, Real};
/// Derives [`Model`] for a unit struct from an annotated URDF: `#[tvdyn(urdf = "path/relative/to/crate.urdf")]`.
pub use tvdyn_derive::Model;

/// Column vector of static size (of `f64` unless another [`Real`] is named).
pub type Vector<const N: usize, T = f64> = nalgebra::SVector<T, N>;
/// Matrix of static size (of `f64` unless another [`Real`] is named).
pub type Matrix<const R: usize, const C: usize, T = f64> = nalgebra::SMatrix<T, R, C>;
