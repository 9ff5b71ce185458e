//! Writers of the conventions' tables: numbers that read back to the same f64, headers and
//! rows, torques, joint loads, energies, kinematics and 3-vector series.
//!
//! The last guard of every output: a writer refuses a NaN or infinite number with
//! [`NonFiniteOutput`] (as an `io::Error` of kind `InvalidData`, so that the stage that owns
//! the file names it and writes nothing): no command ends with exit 0 and a non-finite number
//! in a file.

use std::fmt;
use std::io::{self, Write};

use dh_model::{JOINT_NAMES, JointVector, NUM_AXES, NUM_JOINTS};
use nalgebra::Vector3;

use crate::formats::{names, theta_column, torque_header};

/// A number written so that it reads back to the same f64 (Rust's shortest round-trip
/// form), in scientific notation outside 1e-4 <= |x| < 1e15 so that no cell is hundreds of
/// digits long.
#[derive(Clone, Copy, Debug)]
pub struct Num(pub f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let a = self.0.abs();
        if a == 0.0 || (1e-4..1e15).contains(&a) {
            write!(f, "{}", self.0)
        } else {
            write!(f, "{:e}", self.0)
        }
    }
}

/// A non-finite number offered to a table writer: the first one, by sample and column.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error(
    "sample {sample} (line {line}, time {time} s), column {column} `{column_name}`: value {value} is not finite, so no output is written"
)]
pub struct NonFiniteOutput {
    /// One-based data row.
    pub sample: usize,
    /// The line it would have had (the header is line 1).
    pub line: usize,
    /// Its time stamp, as written.
    pub time: String,
    /// One-based column (time is column 1).
    pub column: usize,
    /// The column's header (empty if unknown).
    pub column_name: String,
    /// The value.
    pub value: f64,
}

/// Writes one line: the header cells joined by commas.
fn write_header(w: &mut dyn Write, header: &[String]) -> io::Result<()> {
    writeln!(w, "{}", header.join(","))
}

/// One data line of sample `sample` (one-based) under `header`: the time, then the values;
/// a non-finite number is refused with [`NonFiniteOutput`].
fn write_checked(
    w: &mut dyn Write,
    sample: usize,
    header: &[String],
    time_s: f64,
    values: impl IntoIterator<Item = f64>,
) -> io::Result<()> {
    let refuse = |column: usize, value: f64| {
        io::Error::new(
            io::ErrorKind::InvalidData,
            NonFiniteOutput {
                sample,
                line: sample + 1,
                time: Num(time_s).to_string(),
                column: column + 1,
                column_name: header.get(column).cloned().unwrap_or_default(),
                value,
            },
        )
    };
    if !time_s.is_finite() {
        return Err(refuse(0, time_s));
    }
    write!(w, "{}", Num(time_s))?;
    for (c, v) in values.into_iter().enumerate() {
        if !v.is_finite() {
            return Err(refuse(c + 1, v));
        }
        write!(w, ",{}", Num(v))?;
    }
    writeln!(w)
}

/// A table being written: the header, then rows counted so that a refused non-finite value
/// is named by its sample, line, time and column ([`NonFiniteOutput`]).
pub struct TableWriter<'a> {
    w: &'a mut dyn Write,
    header: Vec<String>,
    rows: usize,
}

impl<'a> TableWriter<'a> {
    /// Writes `header` and returns the writer of the rows below it.
    pub fn new(w: &'a mut dyn Write, header: Vec<String>) -> io::Result<TableWriter<'a>> {
        write_header(w, &header)?;
        Ok(TableWriter { w, header, rows: 0 })
    }

    /// Writes the next row: the time, then the values (refused if any is not finite).
    pub fn row(&mut self, time_s: f64, values: impl IntoIterator<Item = f64>) -> io::Result<()> {
        self.rows += 1;
        write_checked(self.w, self.rows, &self.header, time_s, values)
    }
}

/// Writes a torque file `time,tau1,...,tau39`.
pub fn write_torques(w: &mut dyn Write, time_s: &[f64], tau: &[JointVector]) -> io::Result<()> {
    let mut t = TableWriter::new(w, torque_header())?;
    for (time, v) in time_s.iter().zip(tau) {
        t.row(*time, v.iter().copied())?;
    }
    Ok(())
}

/// Per joint: the twelve load components, in the order of [`joint_load_header`].
pub type JointLoadRow = [[f64; 12]; NUM_JOINTS];

/// The joint-load header: `time`, then for each joint `J`: `J_fx_world, J_fy_world, J_fz_world,
/// J_mx_world, J_my_world, J_mz_world` (N, N m, world frame), then the same six with suffix
/// `_inferior` (components in the inferior segment's anatomical frame).
pub fn joint_load_header() -> Vec<String> {
    let mut h = vec!["time".to_string()];
    for joint in JOINT_NAMES {
        for frame in ["world", "inferior"] {
            for q in ["fx", "fy", "fz", "mx", "my", "mz"] {
                h.push(format!("{joint}_{q}_{frame}"));
            }
        }
    }
    h
}

/// Writes the joint-load file.
pub fn write_joint_loads(
    w: &mut dyn Write,
    time_s: &[f64],
    loads: &[JointLoadRow],
) -> io::Result<()> {
    let mut t = TableWriter::new(w, joint_load_header())?;
    for (time, row) in time_s.iter().zip(loads) {
        t.row(*time, row.iter().flatten().copied())?;
    }
    Ok(())
}

/// Writes the energy file `time,kinetic,potential` (J).
pub fn write_energies(
    w: &mut dyn Write,
    time_s: &[f64],
    kinetic_j: &[f64],
    potential_j: &[f64],
) -> io::Result<()> {
    let mut t = TableWriter::new(w, names(["time", "kinetic", "potential"]))?;
    for ((time, k), p) in time_s.iter().zip(kinetic_j).zip(potential_j) {
        t.row(*time, [*k, *p])?;
    }
    Ok(())
}

/// The kinematics header `time,theta1,...,theta39`.
pub fn kinematics_header() -> Vec<String> {
    names(std::iter::once("time".to_string()).chain((0..NUM_AXES).map(theta_column)))
}

/// Writes a kinematics file `time,theta1,...,theta39` (s, rad).
pub fn write_kinematics(
    w: &mut dyn Write,
    time_s: &[f64],
    theta: &[JointVector],
) -> io::Result<()> {
    let mut t = TableWriter::new(w, kinematics_header())?;
    for (time, th) in time_s.iter().zip(theta) {
        t.row(*time, th.iter().copied())?;
    }
    Ok(())
}

/// Writes a series of 3-vectors under `header` (`time` and three names, e.g. `fx,fy,fz`).
pub fn write_vectors(
    w: &mut dyn Write,
    header: &[&str],
    time_s: &[f64],
    rows: &[Vector3<f64>],
) -> io::Result<()> {
    let mut t = TableWriter::new(w, names(header))?;
    for (time, v) in time_s.iter().zip(rows) {
        t.row(*time, v.iter().copied())?;
    }
    Ok(())
}
