//! Test support shared by the cross-crate integration tests and the benchmarks: seeded inputs, the property
//! checks every generated model must pass ([`properties`]), the comparison of the kinematics with Pinocchio
//! ([`kinematics`]) and of the dynamics and regressor ([`reference`](mod@reference)), with the library's own evaluation
//! ([`evaluation`]), and the synthetic chains of the scale tests ([`synthetic`]).

pub mod evaluation;
pub mod kinematics;
pub mod properties;
pub mod reference;
pub mod synthetic;
