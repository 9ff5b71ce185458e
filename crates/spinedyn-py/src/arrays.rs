//! NumPy arrays in and out: shape and finiteness checks, row-major copies.
//!
//! Every array argument is converted by NumPy to float64 (lists and integer arrays are
//! accepted). An argument documented as `(39,)` or `(N, 39)` is a single item or a batch of
//! `N >= 1` items; results keep that form (a leading `N` axis only for a batch). Matrices are
//! row-major in NumPy (`a[i, j]` is row i, column j), nalgebra stores them column-major: the
//! copies here transpose.

use dh_model::{JointVector, NUM_AXES};
use nalgebra::{Matrix3, SMatrix, Vector3};
use numpy::ndarray::{ArrayD, IxDyn};
use numpy::{AllowTypeChange, IntoPyArray, PyArrayLikeDyn};
use pyo3::prelude::*;

use crate::error::fail;

/// An array argument: anything NumPy converts to a float64 array.
pub type ArrayIn<'py> = PyArrayLikeDyn<'py, f64, AllowTypeChange>;

/// Items read from an argument of shape `item` (single) or `(N, *item)` (batch).
#[derive(Clone, Debug, PartialEq)]
pub struct Stack<T> {
    /// The items, N of them (1 when `single`).
    pub items: Vec<T>,
    /// Whether the argument had no batch axis.
    pub single: bool,
}

impl<T> Stack<T> {
    /// Number of items.
    pub fn len(&self) -> usize {
        self.items.len()
    }

    /// Whether there are no items (never, for a checked argument).
    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }

    /// Fails unless `other` has the same form (single / batch) and length.
    pub fn check_same_form<U>(
        &self,
        name: &str,
        other: &Stack<U>,
        other_name: &str,
    ) -> PyResult<()> {
        check_form(name, self.single, self.len(), other, other_name)
    }
}

/// Fails unless `other` has the form `single` (single / batch) and `len` items of the
/// argument `name`.
pub fn check_form<U>(
    name: &str,
    single: bool,
    len: usize,
    other: &Stack<U>,
    other_name: &str,
) -> PyResult<()> {
    if single != other.single || len != other.len() {
        return Err(fail(format!(
            "{other_name} must have the shape of {name}: {} {len}, got {} {}",
            form(single),
            form(other.single),
            other.len()
        )));
    }
    Ok(())
}

fn form(single: bool) -> &'static str {
    if single { "single item" } else { "batch of" }
}

/// A shape in Python's tuple notation, with `N` for the batch axis: `(39,)`, `(N, 3, 3)`.
pub fn shape_text(batch: bool, item: &[usize]) -> String {
    let mut parts: Vec<String> = item.iter().map(|d| d.to_string()).collect();
    if batch {
        parts.insert(0, "N".into());
    }
    match parts.len() {
        1 => format!("({},)", parts[0]),
        _ => format!("({})", parts.join(", ")),
    }
}

/// The values of an argument of shape `item` or `(N, *item)` in row-major order, with N and
/// whether it was single. Fails on another shape, on N = 0, and on NaN or infinite values
/// (naming the first one's index).
pub fn read_flat(name: &str, a: &ArrayIn<'_>, item: &[usize]) -> PyResult<(Vec<f64>, usize, bool)> {
    let view = a.as_array();
    let shape = view.shape();
    let single = shape == item;
    let batch = shape.len() == item.len() + 1 && &shape[1..] == item;
    if !single && !batch {
        return Err(fail(format!(
            "{name} must have shape {} or {}, got {}",
            shape_text(false, item),
            shape_text(true, item),
            shape_text(false, shape)
        )));
    }
    let n = if single { 1 } else { shape[0] };
    if n == 0 {
        return Err(fail(format!("{name} is an empty batch (N = 0)")));
    }
    let flat: Vec<f64> = view.iter().copied().collect();
    if let Some(p) = flat.iter().position(|x| !x.is_finite()) {
        let per: usize = item.iter().product();
        let at = if single {
            format!("entry {}", p % per)
        } else {
            format!("sample {}, entry {}", p / per, p % per)
        };
        return Err(fail(format!("{name} is not finite at {at}: {}", flat[p])));
    }
    Ok((flat, n, single))
}

/// A `(39,)` or `(N, 39)` argument as joint vectors (rad, rad/s, ... as documented).
pub fn joint_vectors(name: &str, a: &ArrayIn<'_>) -> PyResult<Stack<JointVector>> {
    let (flat, _, single) = read_flat(name, a, &[NUM_AXES])?;
    let items = flat
        .chunks_exact(NUM_AXES)
        .map(JointVector::from_column_slice)
        .collect();
    Ok(Stack { items, single })
}

/// A `(3, 3)` or `(N, 3, 3)` argument as 3 x 3 matrices (row-major in NumPy).
pub fn matrices3(name: &str, a: &ArrayIn<'_>) -> PyResult<Stack<Matrix3<f64>>> {
    let (flat, _, single) = read_flat(name, a, &[3, 3])?;
    let items = flat.chunks_exact(9).map(Matrix3::from_row_slice).collect();
    Ok(Stack { items, single })
}

/// A `(3,)` argument.
pub fn vector3(name: &str, a: &ArrayIn<'_>) -> PyResult<Vector3<f64>> {
    let (flat, _, single) = read_flat(name, a, &[3])?;
    if !single {
        return Err(fail(format!(
            "{name} must have shape (3,), got a batch of {}",
            flat.len() / 3
        )));
    }
    Ok(Vector3::from_column_slice(&flat))
}

/// A NumPy array of shape `item` (when `single`) or `(N, *item)` holding `data` (row-major,
/// N x prod(item) values).
pub fn output<'py>(
    py: Python<'py>,
    single: bool,
    item: &[usize],
    data: Vec<f64>,
) -> Bound<'py, PyAny> {
    let per: usize = item.iter().product();
    let mut shape = item.to_vec();
    if !single {
        shape.insert(0, data.len() / per.max(1));
    }
    ArrayD::from_shape_vec(IxDyn(&shape), data)
        .expect("the data has N x prod(item) values")
        .into_pyarray(py)
        .into_any()
}

/// Matrices (or vectors, C = 1) in NumPy's row-major order, one after another.
pub fn row_major<const R: usize, const C: usize>(items: &[SMatrix<f64, R, C>]) -> Vec<f64> {
    let mut out = Vec::with_capacity(items.len() * R * C);
    for m in items {
        for r in 0..R {
            out.extend((0..C).map(|c| m[(r, c)]));
        }
    }
    out
}

/// Joint vectors as an `(N, 39)` block (or `(39,)` for one).
pub fn joint_output<'py>(
    py: Python<'py>,
    single: bool,
    items: &[JointVector],
) -> Bound<'py, PyAny> {
    let data: Vec<f64> = items.iter().flat_map(|v| v.iter().copied()).collect();
    output(py, single, &[NUM_AXES], data)
}

/// A serde value as Python objects (dicts, lists, floats, strings) through JSON, as the
/// command line's JSON files hold it.
pub fn json_value<'py>(
    py: Python<'py>,
    value: &impl serde::Serialize,
) -> PyResult<Bound<'py, PyAny>> {
    let text = serde_json::to_string(value).map_err(crate::error::rust_error)?;
    py.import("json")?.call_method1("loads", (text,))
}
