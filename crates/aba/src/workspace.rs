//! The per-model scratch space of every algorithm of this crate, allocated once.

use nalgebra::{Matrix3, Vector3};

use dh_model::{ConstraintMap, Model, NUM_AXES, NUM_SEGMENTS, SpdSolver};

use crate::joint::Joint;
use crate::spatial::Inertia;

/// Constants of segment k read from the model once (segment frame, about the joint centre k).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Body {
    /// I_k: the segment's rigid-body spatial inertia.
    pub(crate) inertia: Inertia,
    /// r_k: the joint centre k in the inferior frame (zero for L5, whose parent is the pelvis).
    pub(crate) joint_in_inferior_m: Vector3<f64>,
}

impl Body {
    fn of(model: &Model, k: usize) -> Body {
        let s = model.segment(k);
        Body {
            inertia: Inertia::rigid_body(s.mass_kg(), &s.com_m(), &s.inertia_com_kg_m2()),
            joint_in_inferior_m: model.inferior_joint_m(k),
        }
    }
}

/// Everything the articulated-body algorithm and the reduced system need besides the model
/// and the state: the segment constants (read once by [`Workspace::new`]), fixed-size buffers
/// for the 13 segments, and, for the constrained form, buffers sized by the model's number of
/// degrees of freedom and faer's work memory. No function of this crate allocates after
/// `new`.
///
/// A workspace belongs to the model it was made for (segment parameters and constellation);
/// pass that model to every call. The reduced functions check the DOF count
/// ([`crate::AbaError::Reduced`], `WorkspaceMismatch`); debug builds check everything ([`Workspace::is_for`]).
///
/// ```
/// use dh_model::{JointVector, Model};
/// let model = Model::default_model();
/// let mut ws = aba::Workspace::new(&model);
/// let mut qdd = JointVector::zeros();
/// let z = JointVector::zeros();
/// aba::forward_dynamics(&model, &mut ws, &z, &z, &z, &[], &mut qdd).unwrap();
/// assert!(qdd[0] != 0.0); // unactuated, the trunk falls from neutral
/// ```
pub struct Workspace {
    /// Segment constants, bottom-up.
    pub(crate) bodies: [Body; NUM_SEGMENTS],
    /// The model's constraint map (theta = S theta_dof), for the check and the reduced form.
    pub(crate) map: ConstraintMap,
    /// For each axis: the DOF it follows and the coefficient, or None when fixed (S by rows).
    pub(crate) follows: [Option<(usize, f64)>; NUM_AXES],
    /// The joints at the current posture.
    pub(crate) joints: [Joint; NUM_SEGMENTS],
    /// R_k, world from segment k (only filled when external forces are given).
    pub(crate) world_from_segment: [Matrix3<f64>; NUM_SEGMENTS],
    /// c_k = c_J + v_k x v_J, angular and linear parts (RBDA Table 7.1).
    pub(crate) c_w: [Vector3<f64>; NUM_SEGMENTS],
    pub(crate) c_v: [Vector3<f64>; NUM_SEGMENTS],
    /// Articulated inertia I^A_k.
    pub(crate) ia: [Inertia; NUM_SEGMENTS],
    /// Articulated bias force p^A_k = (n, f) (N m, N).
    pub(crate) pa_n: [Vector3<f64>; NUM_SEGMENTS],
    pub(crate) pa_f: [Vector3<f64>; NUM_SEGMENTS],
    /// A_k^{-1} B_k (m^-1) and A_k^{-1} u_k (rad/s^2) of the spherical form of each joint.
    pub(crate) a_inv_b: [Matrix3<f64>; NUM_SEGMENTS],
    pub(crate) a_inv_u: [Vector3<f64>; NUM_SEGMENTS],
    /// Body Jacobian columns (angular, linear) of the DOFs for the current segment (reduced form).
    pub(crate) jac_w: Vec<Vector3<f64>>,
    pub(crate) jac_v: Vec<Vector3<f64>>,
    /// I_k P_j(k): the spatial force of each Jacobian column (reduced form).
    pub(crate) force_n: Vec<Vector3<f64>>,
    pub(crate) force_f: Vec<Vector3<f64>>,
    /// First joint moved by each DOF (its Jacobian column is zero below).
    pub(crate) first_joint: Vec<usize>,
    /// S^T M S, then its Cholesky factor (n_dof x n_dof, column-major).
    pub(crate) m_reduced: Vec<f64>,
    /// Right-hand side, then solution, of the reduced system (n_dof).
    pub(crate) rhs_reduced: Vec<f64>,
    /// The Cholesky solver's scratch (systems of n_dof unknowns).
    pub(crate) solver: SpdSolver,
}

impl Workspace {
    /// Allocates all scratch space for `model`.
    pub fn new(model: &Model) -> Workspace {
        let map = model.constraints().clone();
        let n = map.n_dof();
        let mut first_joint = vec![NUM_SEGMENTS; n];
        for i in (0..NUM_AXES).rev() {
            if let Some((j, _)) = map.follows(i) {
                first_joint[j] = i / 3;
            }
        }
        let zero = Vector3::zeros();
        let body = Body::of(model, 0);
        Workspace {
            bodies: std::array::from_fn(|k| Body::of(model, k)),
            follows: std::array::from_fn(|i| map.follows(i)),
            map,
            joints: [Joint::new(0.0, 0.0, 0.0); NUM_SEGMENTS],
            world_from_segment: [Matrix3::identity(); NUM_SEGMENTS],
            c_w: [zero; NUM_SEGMENTS],
            c_v: [zero; NUM_SEGMENTS],
            ia: [body.inertia; NUM_SEGMENTS],
            pa_n: [zero; NUM_SEGMENTS],
            pa_f: [zero; NUM_SEGMENTS],
            a_inv_b: [Matrix3::zeros(); NUM_SEGMENTS],
            a_inv_u: [zero; NUM_SEGMENTS],
            jac_w: vec![zero; n],
            jac_v: vec![zero; n],
            force_n: vec![zero; n],
            force_f: vec![zero; n],
            first_joint,
            m_reduced: vec![0.0; n * n],
            rhs_reduced: vec![0.0; n],
            solver: SpdSolver::new(n),
        }
    }

    /// Whether this workspace was made for `model` (segment constants and constraint map
    /// compared exactly).
    pub fn is_for(&self, model: &Model) -> bool {
        self.map == *model.constraints()
            && (0..NUM_SEGMENTS).all(|k| self.bodies[k] == Body::of(model, k))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use dh_model::Constellation;

    #[test]
    fn a_workspace_knows_its_segments_and_its_constellation() {
        // aba's workspace holds the constraint map as well as the bodies: of the five named
        // constellations only the model's own (the paper's) matches.
        let model = Model::default_model();
        let ws = Workspace::new(&model);
        for c in Constellation::ALL {
            let other = model.with_constellation(c);
            assert_eq!(
                ws.is_for(&other),
                c == Constellation::Paper,
                "{}",
                c.as_str()
            );
        }
        assert!(!ws.is_for(&model.scaled(1.1, 1.0)));
    }
}
