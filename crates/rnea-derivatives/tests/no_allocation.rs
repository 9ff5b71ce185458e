//! The derivatives allocate nothing once the `Workspace` exists (the project's hot-path rule),
//! counted on the test's own thread by the project's one counting allocator.

mod common;

use alloc_counter::allocations_during;
use common::Lcg;
use dh_model::Model;
use nalgebra::DMatrix;
use rnea_derivatives::{RneaDerivatives, Workspace, reduce, rnea_derivatives_with_base};

alloc_counter::install_for_tests!();

#[test]
fn derivatives_and_their_reduction_allocate_nothing() {
    let model = Model::default_model();
    let mut ws = Workspace::new(&model);
    let mut rng = Lcg::new(3);
    let (state, base, forces) = (rng.state(), rng.base(), rng.loads());
    let mut d = RneaDerivatives::zeros();
    let mut reduced = DMatrix::zeros(model.n_dof(), model.n_dof());
    let count = allocations_during(|| {
        rnea_derivatives_with_base(&model, &mut ws, &state, &base, &forces, &mut d).unwrap();
        reduce(&model, &d.dtau_dtheta, &mut reduced).unwrap();
    });
    assert_eq!(count, 0, "{count} allocations");
    // The calls did their work (guards against an optimised-away closure).
    assert!(d.dtau_dtheta[(0, 0)] != 0.0 && reduced[(0, 0)] != 0.0);
}
