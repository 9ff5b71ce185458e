//! Joint constraints (Table 1) in matrix form: theta (39) = S theta_dof (n_dof).

use nalgebra::{DMatrix, DVector};

use crate::names::{JointVector, NUM_AXES};

/// How an axis moves.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AxisMode {
    /// The axis is its own degree of freedom.
    Free,
    /// theta_i = ratio * theta_master; `master` is the zero-based index of a free axis.
    Constrained { master: usize, ratio: f64 },
    /// theta_i = 0.
    Fixed,
}

impl AxisMode {
    /// `free`, `constrained` or `fixed`.
    pub fn as_str(&self) -> &'static str {
        match self {
            AxisMode::Free => "free",
            AxisMode::Constrained { .. } => "constrained",
            AxisMode::Fixed => "fixed",
        }
    }
}

/// The constant map from the DOF angles to the 39 axis angles.
#[derive(Clone, Debug, PartialEq)]
pub struct ConstraintMap {
    /// Zero-based axis index of each DOF, increasing.
    dof_axes: Vec<usize>,
    /// For each axis: (DOF index, coefficient), or None when fixed.
    follows: [Option<(usize, f64)>; NUM_AXES],
    /// S (39 x n_dof).
    s: DMatrix<f64>,
}

impl ConstraintMap {
    /// Builds the map from validated modes (masters are free axes).
    pub fn new(modes: &[AxisMode]) -> ConstraintMap {
        let dof_axes: Vec<usize> = (0..NUM_AXES)
            .filter(|&i| modes[i] == AxisMode::Free)
            .collect();
        let dof_of = |axis: usize| {
            dof_axes
                .iter()
                .position(|&a| a == axis)
                .expect("master is free")
        };
        let follows = std::array::from_fn(|i| match modes[i] {
            AxisMode::Free => Some((dof_of(i), 1.0)),
            AxisMode::Constrained { master, ratio } => Some((dof_of(master), ratio)),
            AxisMode::Fixed => None,
        });
        let mut s = DMatrix::zeros(NUM_AXES, dof_axes.len());
        for (i, f) in follows.iter().enumerate() {
            if let Some((j, c)) = f {
                s[(i, *j)] = *c;
            }
        }
        ConstraintMap {
            dof_axes,
            follows,
            s,
        }
    }

    /// Number of degrees of freedom.
    pub fn n_dof(&self) -> usize {
        self.dof_axes.len()
    }

    /// Zero-based axis index of each DOF.
    pub fn dof_axes(&self) -> &[usize] {
        &self.dof_axes
    }

    /// The key axes of the paper's figures and targets: the FE and LB axes among the DOF axes,
    /// in increasing order (the default constellation: L5-PV FE, L5-PV LB, C7-TH FE, C7-TH LB,
    /// zero-based 0, 2, 18, 20; Section 3.3, Fig. 4).
    pub fn key_axes(&self) -> Vec<usize> {
        self.dof_axes
            .iter()
            .copied()
            .filter(|&a| crate::names::Motion::of_axis(a) != crate::names::Motion::RT)
            .collect()
    }

    /// For axis i: the DOF it follows and the coefficient (1 for a free axis), or None if fixed.
    pub fn follows(&self, axis: usize) -> Option<(usize, f64)> {
        self.follows[axis]
    }

    /// The constraint matrix S (39 x n_dof).
    pub fn s(&self) -> &DMatrix<f64> {
        &self.s
    }

    /// theta = S theta_dof.
    pub fn expand(&self, theta_dof: &[f64]) -> JointVector {
        assert_eq!(
            theta_dof.len(),
            self.n_dof(),
            "theta_dof has one entry per DOF"
        );
        JointVector::from_fn(|i, _| self.follows[i].map_or(0.0, |(j, c)| c * theta_dof[j]))
    }

    /// The DOF angles of a 39-vector that satisfies the constraints (read at the free axes).
    pub fn dof_of(&self, theta: &JointVector) -> DVector<f64> {
        DVector::from_iterator(self.n_dof(), self.dof_axes.iter().map(|&a| theta[a]))
    }

    /// S^T tau: the generalized forces of the constrained system.
    pub fn project(&self, tau: &JointVector) -> DVector<f64> {
        let mut out = DVector::zeros(self.n_dof());
        for (i, f) in self.follows.iter().enumerate() {
            if let Some((j, c)) = f {
                out[*j] += c * tau[i];
            }
        }
        out
    }

    /// Largest violation |theta - S theta_dof| of a 39-vector read at its free axes.
    pub fn violation(&self, theta: &JointVector) -> f64 {
        let back = self.expand(self.dof_of(theta).as_slice());
        (theta - back).abs().max()
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_default_key_axes_are_fe_and_lb_of_the_dof_joints() {
        let model = crate::Model::default_model();
        assert_eq!(model.constraints().key_axes(), [0, 2, 18, 20]);
    }

    use super::*;

    #[test]
    fn paper_constellation_has_six_dof_and_table1_sums() {
        let map = ConstraintMap::new(&crate::Constellation::Paper.modes());
        assert_eq!(map.dof_axes(), &[0, 1, 2, 18, 19, 20]);
        // Column sums of S are the region ratios of the notes: 86/17, 11, 37/3, 111/9, 36, 14.
        let expected = [86.0 / 17.0, 11.0, 37.0 / 3.0, 111.0 / 9.0, 36.0, 14.0];
        for (j, e) in expected.iter().enumerate() {
            let sum: f64 = map.s().column(j).iter().sum();
            assert!((sum - e).abs() < 1e-13, "column {j}: {sum} vs {e}");
        }
    }

    #[test]
    fn projection_is_s_transpose() {
        let map = ConstraintMap::new(&crate::Constellation::Paper.modes());
        let tau = JointVector::from_fn(|i, _| (i as f64 * 0.37).sin());
        let direct = map.s().transpose() * DVector::from_column_slice(tau.as_slice());
        assert!((map.project(&tau) - direct).abs().max() < 1e-14);
    }
}
