//! `spinedyn.singularity(...)` (Appendix B) and `spinedyn.sensitivity(...)` (Appendix C,
//! Table 3 and Monte Carlo), as `spinedyn singularity` and `spinedyn sensitivity` compute them
//! (crate analyses; trials from [`spinedyn_app::analysis_trials`], settings from
//! [`spinedyn_app::setup`]); the reports come back as dicts (the fields of the commands'
//! JSON files) instead of folders.

use std::path::PathBuf;

use analyses::grid::wide_region_grid;
use analyses::{analyze_grid, analyze_samples};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use spinedyn_app::setup::{
    WIDE_REGION_DEG, dof_samples, observed_region_grid, sensitivity_options, singularity_options,
};
use spinedyn_app::{TrialFiles, analysis_trials};

use crate::arrays::json_value;
use crate::error::{app_error, lib_error};
use crate::model::{PyModel, subject_model_arg};

/// Appendix B: the reduced head Jacobian J* = J_39 S on every sample of the trials (the
/// kinematics files, else the simulated trials of `directions`, default all eight), on a grid
/// of `spacing_deg` between the observed extremes (`grid`), and over wide anatomical ranges
/// (`wide`). Returns a dict `samples`, `grid`, `wide` of reports (None where not run).
#[pyfunction]
#[pyo3(signature = (*, kinematics = Vec::new(), forces = Vec::new(), directions = None, spacing_deg = 5.0, grid = true, wide = false, tolerance = None, scaled = false, model = None, height_m = None, body_mass_kg = None))]
#[allow(clippy::too_many_arguments)]
pub fn singularity<'py>(
    py: Python<'py>,
    kinematics: Vec<PathBuf>,
    forces: Vec<PathBuf>,
    directions: Option<Vec<f64>>,
    spacing_deg: f64,
    grid: bool,
    wide: bool,
    tolerance: Option<f64>,
    scaled: bool,
    model: Option<PyRef<'py, PyModel>>,
    height_m: Option<f64>,
    body_mass_kg: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let model = subject_model_arg(model, height_m, body_mass_kg)?;
    let files = TrialFiles {
        kinematics,
        force: forces,
        directions_deg: directions,
    };
    let opts = singularity_options(&model, tolerance, scaled);
    let run = || -> PyResult<_> {
        let trials = analysis_trials(
            &model,
            &files,
            &perturbed_sitting::perturbation::DIRECTIONS_DEG,
        )
        .map_err(lib_error)?;
        let samples = dof_samples(&model, &trials);
        let per_sample = analyze_samples(&model, &samples, &opts).map_err(lib_error)?;
        let on_grid = match grid {
            false => None,
            true => {
                let g = observed_region_grid(&model, &samples, spacing_deg).map_err(app_error)?;
                Some(analyze_grid(&model, &g, &opts).map_err(lib_error)?)
            }
        };
        let wide = match wide {
            false => None,
            true => {
                let g = wide_region_grid(&model, &WIDE_REGION_DEG).map_err(lib_error)?;
                Some(analyze_grid(&model, &g, &opts).map_err(lib_error)?)
            }
        };
        Ok((per_sample, on_grid, wide))
    };
    let (per_sample, on_grid, wide) = py.detach(run)?;
    let d = PyDict::new(py);
    d.set_item("samples", json_value(py, &per_sample)?)?;
    d.set_item("grid", on_grid.map(|g| json_value(py, &g)).transpose()?)?;
    d.set_item("wide", wide.map(|g| json_value(py, &g)).transpose()?)?;
    Ok(d)
}

/// Appendix C: Table 3's ten parameter sets on each trial (the kinematics files, else the
/// simulated 315 deg trials), peak FE and LB torques at C7-TH and L5-PV as ratios to the
/// original parameters with the ordering check, on each of `backends` (per-sample backends or
/// "all"); with `monte_carlo` = N also N random sets drawn from `distribution`. Returns one dict
/// per trial: `name`, `table3` (the report) and `monte_carlo` (a report or None).
#[pyfunction]
#[pyo3(signature = (*, kinematics = Vec::new(), forces = Vec::new(), directions = None, backends = vec!["all".to_string()], seed = 2026, monte_carlo = None, distribution = "uniform:0.1", model = None, height_m = None, body_mass_kg = None))]
#[allow(clippy::too_many_arguments)]
pub fn sensitivity<'py>(
    py: Python<'py>,
    kinematics: Vec<PathBuf>,
    forces: Vec<PathBuf>,
    directions: Option<Vec<f64>>,
    backends: Vec<String>,
    seed: u64,
    monte_carlo: Option<usize>,
    distribution: &str,
    model: Option<PyRef<'py, PyModel>>,
    height_m: Option<f64>,
    body_mass_kg: Option<f64>,
) -> PyResult<Vec<Bound<'py, PyDict>>> {
    let model = subject_model_arg(model, height_m, body_mass_kg)?;
    let (opts, mc_opts) =
        sensitivity_options(&backends, seed, monte_carlo, distribution).map_err(app_error)?;
    let files = TrialFiles {
        kinematics,
        force: forces,
        directions_deg: directions,
    };
    let run = || -> PyResult<Vec<_>> {
        let trials = analysis_trials(&model, &files, &[315.0]).map_err(lib_error)?;
        let mut out = Vec::new();
        for (name, trial) in &trials {
            let table3 = analyses::table3_analysis(&model, trial, &opts).map_err(lib_error)?;
            let mc = mc_opts
                .as_ref()
                .map(|o| analyses::monte_carlo(&model, trial, o))
                .transpose()
                .map_err(lib_error)?;
            out.push((name.clone(), table3, mc));
        }
        Ok(out)
    };
    let reports = py.detach(run)?;
    reports
        .into_iter()
        .map(|(name, table3, mc)| {
            let d = PyDict::new(py);
            d.set_item("name", name)?;
            d.set_item("table3", json_value(py, &table3)?)?;
            d.set_item("monte_carlo", mc.map(|m| json_value(py, &m)).transpose()?)?;
            Ok(d)
        })
        .collect()
}
