//! The worked examples of tvdyn, as a library that their binaries and tests share.
//!
//! [`experiment`] re-creates the thesis experiment of section 4.4 and chapter 5 on the NSK arm;
//! `examples/thesis_experiment.rs` runs it, prints the table and writes the plots, and `tests/experiment.rs`
//! checks chapter 5's findings against it; [`plot`] draws its figures; [`wrappers`] holds the controllers
//! around controllers that some of its variants use. [`task_space`] controls the tool tip of a pouring
//! arm in task space, knowing the pour and not; `examples/task_space.rs` runs it, `tests/task_space.rs`
//! checks it.

pub mod experiment;
pub mod plot;
pub mod task_space;
pub mod wrappers;
