//! The inverse dynamics backends behind `Model.inverse_dynamics(..., backend=...)` (Eq. 2):
//! per-sample backends run the samples of a [`Trial`] in parallel ([`crate::parallel`]); the
//! paper-mode Lagrangian differentiates over the trajectory and runs in order
//! ([`spinedyn_backends::lagrange_paper_torques`]).

use dh_model::{InverseDynamics, JointVector, Model};
use pyo3::PyResult;
use spinedyn_backends::Trial;

use crate::error::fail;
use crate::parallel::map_samples;

/// The registry's backends ([`spinedyn_backends::Backend`]), named as on the
/// `spinedyn inverse --backend` command line.
pub use spinedyn_backends::Backend;

/// The backend called `name`, as a Python `ValueError` naming the accepted names otherwise.
pub fn parse(name: &str) -> PyResult<Backend> {
    Backend::parse(name).map_err(|e| fail(e.to_string()))
}

/// The names of every backend, in the registry's order.
pub fn names() -> Vec<&'static str> {
    Backend::ALL.map(Backend::name).to_vec()
}

/// tau (N m, Eq. 2) of every sample of `trial` by `backend`; `trial.dt_s` is the grid step
/// the paper-mode Lagrangian differentiates with (`dt_given`: the caller gave one).
pub fn torques(
    model: &Model,
    backend: Backend,
    trial: &Trial,
    dt_given: bool,
) -> Result<Vec<JointVector>, String> {
    Ok(match backend {
        Backend::Ne => per_sample(model, trial, || newton_euler::Workspace::new(model)),
        Backend::LagrangeExact => per_sample(model, trial, || lagrange::Exact::new(model)),
        Backend::Crba => per_sample(model, trial, || crba::Workspace::new(model)),
        Backend::Lagrange if !dt_given => {
            return Err(
                "backend `lagrange` (paper mode) differentiates over the trajectory: give dt (s), \
                 or use `lagrange-exact`"
                    .into(),
            );
        }
        Backend::Lagrange => {
            spinedyn_backends::lagrange_paper_torques(model, trial).map_err(|e| e.to_string())?
        }
    })
}

/// A per-sample backend over the trial, one workspace per chunk.
fn per_sample<B: InverseDynamics>(
    model: &Model,
    trial: &Trial,
    init: impl Fn() -> B + Sync,
) -> Vec<JointVector> {
    map_samples(trial.len(), JointVector::zeros(), init, |id, s, tau| {
        trial.sample_torques(id, model, s, tau)
    })
}
