//! # spinedyn-backends: the inverse dynamics backends behind one registry
//!
//! - [`registry`] - [`Backend`], the one list of the backends (names, parsing, construction of
//!   an `InverseDynamics` object for a model);
//! - [`mod@run`] - a [`Trial`] through the chosen backends, results in [`Runs`] keyed by backend;
//! - [`stats`] - R^2 and errors of two torque series, with one rule for flat channels;
//! - [`agreement`] - the pairwise agreement of the backends on a trial (`agreement.json`).
//!
//! The backends themselves (crates `newton-euler`, `lagrange`, `crba`) share no code with
//! each other; this crate only dispatches to them.

#![warn(missing_docs)]

pub mod agreement;
pub mod registry;
pub mod run;
pub mod stats;

pub use agreement::{Agreement, PairAgreement};
pub use registry::{Backend, UnknownBackend};
pub use run::{
    BackendRun, Extra, Runs, Trial, joint_load_row, lagrange_paper_torques, run, run_all, selection,
};
