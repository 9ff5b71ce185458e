//! Every function of the crate allocates nothing once its `Workspace` exists (the project's
//! hot-path rule), counted by a global allocator on the test's own thread.

use alloc_counter::allocations_during;
use dh_model::{BaseMotion, JointVector};
use nalgebra::{DMatrix, Vector3};

alloc_counter::install_for_tests!();

/// Asserts that `call` succeeds on the warm workspace `ws` without allocating, naming the
/// function and the model's DOF count when it does not.
fn assert_allocation_free(
    name: &str,
    n: usize,
    ws: &mut aba::Workspace,
    call: impl FnOnce(&mut aba::Workspace) -> Result<(), aba::AbaError>,
) {
    let mut result = Ok(());
    let count = allocations_during(|| result = call(ws));
    result.unwrap_or_else(|e| panic!("{name} with {n} DOF: {e}"));
    assert_eq!(count, 0, "{name}: {count} allocations with {n} DOF");
}

#[test]
fn no_function_allocates_after_the_workspace_is_made() {
    // The paper's constellation and one with 39 DOF, so that both faer solve sizes run.
    for model in spinedyn_samples::models_of_both_solve_sizes() {
        let n = model.n_dof();
        let mut ws = aba::Workspace::new(&model);
        let (theta, theta_dot) = (
            JointVector::from_element(0.1),
            JointVector::from_element(0.5),
        );
        let tau = JointVector::from_element(3.0);
        let forces = [spinedyn_samples::thorax_push(Vector3::new(0.0, 200.0, 0.0))];
        let (q, qd) = (vec![0.1; n], vec![0.5; n]);
        let base = BaseMotion {
            velocity_m_s: Vector3::new(0.0, 1.0, 0.0),
            acceleration_m_s2: Vector3::new(0.0, 2.0, -1.0),
            angular_velocity_rad_s: Vector3::new(0.3, 0.0, 0.1),
            ..BaseMotion::fixed()
        };
        let (mut qdd, mut qdd_base) = (JointVector::zeros(), JointVector::zeros());
        let (mut acc, mut acc_base) = (vec![0.0; n], vec![0.0; n]);
        let mut m_reduced = DMatrix::zeros(n, n);
        assert_allocation_free("forward_dynamics", n, &mut ws, |ws| {
            aba::forward_dynamics(&model, ws, &theta, &theta_dot, &tau, &forces, &mut qdd)
        });
        assert_allocation_free("constrained_forward_dynamics", n, &mut ws, |ws| {
            aba::constrained_forward_dynamics(&model, ws, &q, &qd, &tau, &forces, &mut acc)
        });
        assert_allocation_free("reduced_mass_matrix", n, &mut ws, |ws| {
            aba::reduced_mass_matrix(&model, ws, &q, &mut m_reduced)
        });
        assert_allocation_free("forward_dynamics_with_base", n, &mut ws, |ws| {
            aba::forward_dynamics_with_base(
                &model,
                ws,
                &theta,
                &theta_dot,
                &base,
                &tau,
                &forces,
                &mut qdd_base,
            )
        });
        assert_allocation_free("constrained_forward_dynamics_with_base", n, &mut ws, |ws| {
            aba::constrained_forward_dynamics_with_base(
                &model,
                ws,
                &q,
                &qd,
                &base,
                &tau,
                &forces,
                &mut acc_base,
            )
        });
        // The calls did their work (guards against an optimised-away or empty closure).
        assert!(qdd[0] != 0.0 && acc[0] != 0.0 && m_reduced[(0, 0)] > 0.0);
        assert!(qdd_base[0] != qdd[0] && acc_base[0] != acc[0]);
    }
}
