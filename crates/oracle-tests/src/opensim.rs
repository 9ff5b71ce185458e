//! OpenSim 4.6 as a third oracle: runs `python/osim_oracle.py` (same venv as the Pinocchio /
//! MuJoCo oracle, `opensim==4.6` pinned in `python/requirements.txt`) on the files that the
//! `osim-export` crate writes.
//!
//! One request per process, JSON in and out through a temporary folder ([`TempDir`]); the
//! commands and their fields are documented in the script's docstring. A missing
//! environment is an error ([`OracleError::PythonNotFound`]), never a skip.

use std::path::{Path, PathBuf};

use dh_model::{BaseMotion, JointVector, Model, State};
use serde::Deserialize;
use serde_json::{Value, json};

use crate::error::{OracleError, Result};
use crate::python::{TempDir, find_python, run_script};

/// Format tag of a request.
pub const OSIM_REQUEST_FORMAT: &str = "spinedyn-osim-request/1";
/// Format tag of a result.
pub const OSIM_RESULT_FORMAT: &str = "spinedyn-osim-result/1";

/// The script `crates/oracle-tests/python/osim_oracle.py`.
pub fn osim_oracle_script() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("python/osim_oracle.py")
}

/// Runs one request (`command` plus its fields) and returns the parsed result object.
pub fn run_osim(command: &str, mut fields: Value) -> Result<Value> {
    let python = find_python()?;
    let dir = TempDir::new()?;
    fields["format"] = json!(OSIM_REQUEST_FORMAT);
    fields["command"] = json!(command);
    let req_path = dir.write("osim-request.json", &fields.to_string())?;
    let res_path = dir.path().join("osim-result.json");
    let value: Value = run_script(
        &python,
        &osim_oracle_script(),
        &req_path,
        &res_path,
        command,
    )?;
    if value["format"] != OSIM_RESULT_FORMAT {
        return Err(OracleError::Format {
            path: res_path,
            message: format!("format {}", value["format"]),
        });
    }
    Ok(value)
}

/// Parses a result into a typed value.
fn parse<T: for<'de> Deserialize<'de>>(value: Value, what: &str) -> Result<T> {
    serde_json::from_value(value).map_err(|source| OracleError::Json {
        path: PathBuf::from(format!("<{what} result>")),
        source,
    })
}

/// One body as OpenSim reads it back.
#[derive(Clone, Debug, Deserialize)]
pub struct OsimBody {
    /// Body name.
    pub name: String,
    /// Mass (kg).
    pub mass: f64,
    /// COM in the body frame (m, OpenSim labelling).
    pub mass_center: [f64; 3],
    /// [Ixx Iyy Izz Ixy Ixz Iyz] about the COM (kg m^2, OpenSim labelling).
    pub inertia: [f64; 6],
}

/// The result of OpenSim's model check (`Model(file)`, `initSystem`, read-back).
#[derive(Clone, Debug, Deserialize)]
pub struct ModelCheck {
    /// Gravity (m/s^2, OpenSim ground).
    pub gravity: [f64; 3],
    /// Every body, in the body set's order.
    pub bodies: Vec<OsimBody>,
    /// Coordinate names in the model's order.
    pub coordinates: Vec<String>,
    /// Constraint names.
    pub constraints: Vec<String>,
    /// OpenSim's version string.
    pub opensim: String,
}

/// Loads `osim` in OpenSim, runs `initSystem` and reads the model back.
pub fn model_check(osim: &Path) -> Result<ModelCheck> {
    parse(
        run_osim("model_check", json!({ "model": osim }))?,
        "model_check",
    )
}

/// The exported model's coordinates in OpenSim's order: the six pelvis coordinates, then those
/// of the free and constrained `axes` ([`osim_export::coordinate_axes`]).
fn coordinate_names(axes: &[usize]) -> Vec<String> {
    let pelvis = osim_export::PELVIS_COORDINATES
        .iter()
        .map(|s| s.to_string());
    pelvis
        .chain(axes.iter().map(|&i| osim_export::coordinate_name(i)))
        .collect()
}

/// Splits a row of OpenSim values in [`coordinate_names`] order into the six pelvis values
/// and the 39-vector of the axes (fixed axes, which have no coordinate, 0).
fn split_row(axes: &[usize], row: &[f64]) -> ([f64; 6], JointVector) {
    let mut v = JointVector::zeros();
    for (&i, x) in axes.iter().zip(&row[6..]) {
        v[i] = *x;
    }
    (std::array::from_fn(|j| row[j]), v)
}

/// OpenSim's `InverseDynamicsSolver` on `states` of the exported `osim` of `model` with the
/// pelvis fixed (its six coordinates zero): the generalized force of every coordinate, as a
/// 39-vector (fixed axes, which have no coordinate, are 0). `enforce_constraints` false
/// disables every constraint first.
pub fn id_solver(
    osim: &Path,
    model: &Model,
    states: &[State],
    enforce_constraints: bool,
) -> Result<Vec<JointVector>> {
    let fixed = vec![BaseMotion::fixed(); states.len()];
    Ok(id_solver_with_base(osim, model, states, &fixed, enforce_constraints)?.0)
}

/// As [`id_solver`] with the pelvis moving as `base` says (one per state): the free joint's
/// coordinates, speeds and accelerations of [`osim_export::pelvis_coordinates`]. Returns the
/// 39-vectors and the six pelvis generalized forces (`pelvis_tilt` .. `pelvis_tz`: N m along
/// the rotation axes, N along ground's axes).
pub fn id_solver_with_base(
    osim: &Path,
    model: &Model,
    states: &[State],
    base: &[BaseMotion],
    enforce_constraints: bool,
) -> Result<(Vec<JointVector>, Vec<[f64; 6]>)> {
    let axes = osim_export::coordinate_axes(model);
    let pelvis: Vec<osim_export::PelvisCoordinates> = base
        .iter()
        .map(|b| osim_export::pelvis_coordinates(b).expect("a pelvis away from the gimbal lock"))
        .collect();
    let row = |p: &[f64; 6], v: &JointVector| {
        p.iter()
            .copied()
            .chain(axes.iter().map(|&i| v[i]))
            .collect::<Vec<f64>>()
    };
    let rows = |f: &dyn Fn(&osim_export::PelvisCoordinates, &State) -> Vec<f64>| {
        pelvis
            .iter()
            .zip(states)
            .map(|(p, s)| f(p, s))
            .collect::<Vec<_>>()
    };
    let request = json!({
        "model": osim,
        "enforce_constraints": enforce_constraints,
        "coordinates": coordinate_names(&axes),
        "q": rows(&|p, s| row(&p.q, &s.theta)),
        "u": rows(&|p, s| row(&p.u, &s.theta_dot)),
        "udot": rows(&|p, s| row(&p.u_dot, &s.theta_ddot)),
    });
    #[derive(Deserialize)]
    struct Tau {
        tau: Vec<Vec<f64>>,
    }
    let tau: Tau = parse(run_osim("id_solver", request)?, "id_solver")?;
    Ok(tau
        .tau
        .iter()
        .map(|row| {
            let (pelvis, v) = split_row(&axes, row);
            (v, pelvis)
        })
        .unzip())
}

/// OpenSim's forward dynamics of the exported `osim` of `model` at the default state (every
/// coordinate and speed zero, no actuation, constraints enforced), the pelvis coordinates
/// locked when `lock_pelvis`: the accelerations of the six pelvis coordinates and of the 39
/// axes (fixed axes 0), from `realizeAcceleration`.
pub fn forward_at_rest(
    osim: &Path,
    model: &Model,
    lock_pelvis: bool,
) -> Result<([f64; 6], JointVector)> {
    let axes = osim_export::coordinate_axes(model);
    let names = coordinate_names(&axes);
    let locked = if lock_pelvis { &names[..6] } else { &[] };
    let request = json!({ "model": osim, "locked": locked, "coordinates": names });
    #[derive(Deserialize)]
    struct Udot {
        udot: Vec<f64>,
    }
    let r: Udot = parse(run_osim("forward", request)?, "forward")?;
    Ok(split_row(&axes, &r.udot))
}

/// A table read back by OpenSim (`TimeSeriesTable`).
#[derive(Clone, Debug, Deserialize)]
pub struct OsimTable {
    /// Column labels (without time).
    pub labels: Vec<String>,
    /// Time column (s).
    pub time: Vec<f64>,
    /// One row per time stamp.
    pub data: Vec<Vec<f64>>,
    /// `inDegrees=yes` in the header (read_table only).
    #[serde(default)]
    pub in_degrees: bool,
}

impl OsimTable {
    /// The column labelled `label`, if any.
    pub fn column(&self, label: &str) -> Option<Vec<f64>> {
        let j = self.labels.iter().position(|l| l == label)?;
        Some(self.data.iter().map(|r| r[j]).collect())
    }
}

/// Runs OpenSim's Inverse Dynamics Tool on a setup file and returns its generalized forces.
pub fn id_tool(setup: &Path) -> Result<OsimTable> {
    parse(run_osim("id_tool", json!({ "setup": setup }))?, "id_tool")
}

/// Reads a `.mot` / `.sto` with OpenSim's `TimeSeriesTable`.
pub fn read_table(path: &Path) -> Result<OsimTable> {
    parse(
        run_osim("read_table", json!({ "path": path }))?,
        "read_table",
    )
}
