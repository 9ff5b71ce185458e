//! The hot paths allocate nothing per call: the counting global allocator of `alloc-counter`
//! counts this thread's allocations around the calls.

use dh_model::{InverseDynamics, JointVector, Model, State};
use nalgebra::Vector3;

alloc_counter::install_for_tests!();

#[test]
fn exact_and_paper_modes_allocate_nothing_per_call_fixed_or_moving_base() {
    let model = Model::default_model();
    let mut backend = lagrange::Exact::new(&model);
    let state = State::new(
        JointVector::from_fn(|i, _| 0.1 * (i as f64).sin()),
        JointVector::from_fn(|i, _| (i as f64).cos()),
        JointVector::from_fn(|i, _| 0.5 * (2.0 * i as f64).sin()),
    );
    let forces = [spinedyn_samples::thorax_push(Vector3::new(0.0, 20.0, 0.0))];
    let theta = vec![state.theta; 10];
    let theta_dot = vec![state.theta_dot; 10];
    let force_lists = vec![forces.to_vec(); 10];
    let base = spinedyn_samples::moving_base();
    let bases = vec![base; 10];
    let trajectory = lagrange::Trajectory {
        theta: &theta,
        theta_dot: &theta_dot,
        dt_s: 0.01,
        forces: &force_lists,
        base: &bases,
    };
    let mut tau = JointVector::zeros();
    let mut tau_base = JointVector::zeros();
    let mut out = vec![JointVector::zeros(); 10];

    let n = alloc_counter::allocations_during(|| {
        for _ in 0..10 {
            backend.inverse_dynamics(&model, &state, &forces, &mut tau);
            lagrange::inverse_dynamics_paper(
                &model,
                &mut backend.0,
                &theta,
                &theta_dot,
                0.01,
                &force_lists,
                &mut out,
            )
            .expect("valid trajectory");
            let e = lagrange::energies(&model, &mut backend.0, &state.theta, &state.theta_dot);
            std::hint::black_box(e);
            backend.inverse_dynamics_with_base(&model, &state, &base, &forces, &mut tau_base);
            lagrange::inverse_dynamics_paper_with_base(
                &model,
                &mut backend.0,
                &trajectory,
                &mut out,
            )
            .expect("valid trajectory");
            let w = lagrange::base_wrench(&model, &mut backend.0, &state, &base, &forces);
            let e = lagrange::energies_with_base(
                &model,
                &mut backend.0,
                &state.theta,
                &state.theta_dot,
                &base,
            );
            std::hint::black_box((w, e));
        }
    });
    alloc_counter::assert_installed();
    assert_eq!(n, 0, "allocations in the hot paths");
    assert!(tau.abs().max() > 0.0 && out[5].abs().max() > 0.0 && tau_base != tau);
}
