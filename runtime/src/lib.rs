//! tvdyn runtime: models of serial manipulators whose mass and inertia change in time, controllers that
//! consume them, and the closed-loop simulation that tests them.
//!
//! A model is generated at build time from an annotated URDF and implements [`Model`], the dynamics of the
//! thesis' (2.44): `M(q, φ1) q̈ + C(q, q̇, φ1) q̇ + F(q, φ2) q̇ + g(q, φ1) = τ (+ Q)`, Q the thrust of a link
//! that sheds matter through a port ([`Model::flux_force`]), and its split regressor
//! `Y0 φ0 + Y1 φ1 + Y2 φ2` (3.7):
//!
//! ```
//! use tvdyn::{Model, Vector};
//!
//! #[derive(Clone, Copy, Debug, Default, tvdyn::Model)]
//! #[tvdyn(urdf = "../robots/nsk_two_link.urdf")] // relative to the crate's Cargo.toml
//! pub struct NskTwoLink;
//!
//! let arm = NskTwoLink;
//! // φ1 = [vessel.m, vessel.izz] (NskTwoLink::PHI1_NAMES), φ2 their rates: a vessel draining
//! let (phi1, phi2) = (Vector::<2>::new(3.0, 0.004), Vector::<2>::new(-0.2, -2.7e-4));
//! let (q, qd, qdd) = (Vector::<2>::new(0.3, 1.1), Vector::<2>::new(0.5, -0.7), Vector::<2>::new(1.5, -2.0));
//! let t = arm.terms(&q, &qd, &phi1, &phi2); // M, C, F, g sharing one pass over the chain
//! let q_flux = arm.flux_force(&q, &phi2); // zero here: the vessel's matter leaves at rest (no jet)
//! let tau = t.mass_matrix * qdd + (t.coriolis + t.mass_rate_term) * qd + t.gravity - q_flux;
//! // the regressor at v = q̇, a = q̈ gives the same torque from the parameters
//! let y = arm.regressor(&q, &qd, &qd, &qdd);
//! assert!((y.torque(&arm.phi0(), &phi1, &phi2) - tau).norm() < 1e-9 * tau.norm());
//! // and the forward dynamics invert it
//! let back = arm.forward_dynamics(&q, &qd, &tau, &phi1, &phi2).unwrap();
//! assert!((back - qdd).norm() < 1e-9);
//! ```
//!
//! [`control`] holds the controllers of chapter 3 that consume a model, [`sim`] the closed-loop simulation
//! that tests them, [`Kinematics`] the frames' poses, Jacobians and biases, [`derivatives`] exact partials.
//! The repository's README walks through all of it.

//! Without the default `std` feature the crate is `#![no_std]` (f64's trigonometry from `libm`, f32's its own): the models,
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
    BaseParameters, CenterOfMass, ControlStep, JointLimit, Kinematics, Model, Pose, Regressor,
    Terms,
};
pub use nalgebra;
pub use scalar::{Dual, Real};
/// Derives [`Model`] for a unit struct from an annotated URDF: `#[tvdyn(urdf = "path/relative/to/crate.urdf")]`.
pub use tvdyn_derive::Model;

/// Column vector of static size (of `f64` unless another [`Real`] is named).
pub type Vector<const N: usize, T = f64> = nalgebra::SVector<T, N>;
/// Matrix of static size (of `f64` unless another [`Real`] is named).
pub type Matrix<const R: usize, const C: usize, T = f64> = nalgebra::SMatrix<T, R, C>;
