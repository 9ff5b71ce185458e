//! The O(n) forward dynamics of `aba` (articulated-body algorithm; the reduced system by body
//! Jacobians) against every independent route: `crba`'s Cholesky forward dynamics on every
//! constellation of `fixtures/model/`, Newton-Euler inverse dynamics of its result (round
//! trip), Pinocchio's `aba` on the exported exact URDF and MuJoCo's `mj_forward` (qacc) on the
//! exported MJCF. Each test is named after its identity and prints the worst value observed.

use dh_model::{
    AxisMode, BaseMotion, Constellation, ExternalForce, JointVector, Model, NUM_AXES, NUM_SEGMENTS,
    ReducedError, State,
};
use nalgebra::{DMatrix, Rotation3, Unit, Vector3};
use oracle_tests::moving_base::random_bases;
use oracle_tests::states::{Rng, random_constrained_states, random_loads, random_states};
use oracle_tests::{Batch, Exported, Quantity, Sample, max_abs_diff};

/// Every model file of `fixtures/model/` (the shipped constellations), sorted by name.
fn fixture_models() -> Vec<(String, Model)> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/model");
    let mut paths: Vec<_> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    paths.sort();
    assert!(
        paths.len() >= 5,
        "expected the five constellations in {}",
        dir.display()
    );
    paths
        .into_iter()
        .map(|p| {
            let name = p.file_stem().unwrap().to_string_lossy().into_owned();
            let model = Model::from_file(&p).unwrap_or_else(|e| panic!("{e}"));
            (name, model)
        })
        .collect()
}

/// Relative difference max |a - b| / max |b| of two accelerations.
fn relative(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    max_abs_diff(a.iter(), b.iter()) / scale
}

#[test]
fn aba_equals_crba_forward_dynamics_on_every_constellation() {
    // Same equation, two algorithms (O(n) recursion vs Cholesky of M; body-Jacobian S^T M S
    // vs CRBA's M reduced). Both are backward stable; their accelerations differ by
    // round-off amplified by cond(M) ~ 1e7 (the light cervical segments), ~1e-12 relative.
    // Bound: 1e-10 of the largest |qdd| of the sample.
    let mut rng = Rng::new(17);
    for (name, model) in fixture_models() {
        let map = model.constraints();
        let n = model.n_dof();
        let (mut aw, mut cw) = (aba::Workspace::new(&model), crba::Workspace::new(&model));
        let (mut worst_full, mut worst_reduced) = (0.0_f64, 0.0_f64);
        for (s, state) in random_constrained_states(&model, 23, 60)
            .into_iter()
            .enumerate()
        {
            let tau = rng.joint_vector(40.0);
            let forces = if s % 2 == 0 {
                random_loads(&mut rng)
            } else {
                Vec::new()
            };
            let (theta, theta_dot) = (&state.theta, &state.theta_dot);
            let (mut qa, mut qc) = (JointVector::zeros(), JointVector::zeros());
            aba::forward_dynamics(&model, &mut aw, theta, theta_dot, &tau, &forces, &mut qa)
                .unwrap();
            crba::forward_dynamics(&model, &mut cw, theta, theta_dot, &tau, &forces, &mut qc)
                .unwrap();
            worst_full = worst_full.max(relative(qa.as_slice(), qc.as_slice()));
            let (q, qd) = (map.dof_of(theta), map.dof_of(theta_dot));
            let (mut ra, mut rc) = (vec![0.0; n], vec![0.0; n]);
            aba::constrained_forward_dynamics(
                &model,
                &mut aw,
                q.as_slice(),
                qd.as_slice(),
                &tau,
                &forces,
                &mut ra,
            )
            .unwrap();
            crba::constrained_forward_dynamics(
                &model,
                &mut cw,
                q.as_slice(),
                qd.as_slice(),
                &tau,
                &forces,
                &mut rc,
            )
            .unwrap();
            worst_reduced = worst_reduced.max(relative(&ra, &rc));
        }
        println!(
            "{name} ({n} DOF): 39-axis {worst_full:.2e}, reduced {worst_reduced:.2e} relative"
        );
        assert!(
            worst_full <= 1e-10,
            "{name}: 39-axis aba vs crba {worst_full:e}"
        );
        assert!(
            worst_reduced <= 1e-10,
            "{name}: reduced aba vs crba {worst_reduced:e}"
        );
    }
}

/// Largest |ID(FD(tau)) - tau| over random constrained states of `model` (39-axis, and S^T tau
/// of the reduced form), on the fixed pelvis or on the random pelvis motions `bases`.
fn round_trip_worst(model: &Model, rng: &mut Rng, bases: Option<&[BaseMotion]>) -> (f64, f64) {
    let map = model.constraints();
    let mut aw = aba::Workspace::new(model);
    let mut ne = newton_euler::Workspace::new(model);
    let (mut worst_full, mut worst_reduced) = (0.0_f64, 0.0_f64);
    let states = random_constrained_states(model, 31, 40);
    for (s, state) in states.into_iter().enumerate() {
        let tau = rng.joint_vector(40.0);
        let forces = if s % 2 == 1 {
            random_loads(rng)
        } else {
            Vec::new()
        };
        let base = bases.map_or(BaseMotion::fixed(), |b| b[s % b.len()]);
        let (theta, theta_dot) = (state.theta, state.theta_dot);
        let (mut qdd, mut back) = (JointVector::zeros(), JointVector::zeros());
        let (q, qd) = (map.dof_of(&theta), map.dof_of(&theta_dot));
        let mut acc = vec![0.0; model.n_dof()];
        let (q, qd) = (q.as_slice(), qd.as_slice());
        if bases.is_none() {
            aba::forward_dynamics(model, &mut aw, &theta, &theta_dot, &tau, &forces, &mut qdd)
                .unwrap();
            aba::constrained_forward_dynamics(model, &mut aw, q, qd, &tau, &forces, &mut acc)
                .unwrap();
        } else {
            aba::forward_dynamics_with_base(
                model, &mut aw, &theta, &theta_dot, &base, &tau, &forces, &mut qdd,
            )
            .unwrap();
            aba::constrained_forward_dynamics_with_base(
                model, &mut aw, q, qd, &base, &tau, &forces, &mut acc,
            )
            .unwrap();
        }
        let mut id = |state: &State, out: &mut JointVector| match bases {
            None => newton_euler::inverse_dynamics(model, &mut ne, state, &forces, out),
            Some(_) => {
                newton_euler::inverse_dynamics_with_base(model, &mut ne, state, &base, &forces, out)
            }
        };
        id(&State::new(theta, theta_dot, qdd), &mut back);
        worst_full = worst_full.max((back - tau).amax());
        id(&State::new(theta, theta_dot, map.expand(&acc)), &mut back);
        worst_reduced = worst_reduced.max((map.project(&back) - map.project(&tau)).amax());
    }
    (worst_full, worst_reduced)
}

#[test]
fn newton_euler_of_the_aba_accelerations_reproduces_the_torques() {
    // tau -> theta_ddot (aba) -> tau (newton-euler, an independent recursion). The residual of
    // a backward-stable solve is ~eps |M| |qdd| ~ 1e-16 x 10 kg m^2 x 1e5 rad/s^2 = 1e-10 N m
    // on the light cervical axes: bound 1e-9 N m. For a constellation, the reduced generalized
    // force S^T tau is reproduced by inverse dynamics of the full state S theta_dof_ddot. The
    // same on a moving pelvis (random base motions of oracle_tests::moving_base: any
    // orientation, up to violent accelerations), each side started from the base its own way.
    let mut rng = Rng::new(29);
    let bases = random_bases(47, 40);
    for (name, model) in fixture_models() {
        for (what, b) in [("fixed", None), ("moving", Some(&bases[..]))] {
            let (full, reduced) = round_trip_worst(&model, &mut rng, b);
            println!(
                "{name}, {what} pelvis: |ID(FD(tau)) - tau| 39-axis {full:.2e} N m, S^T reduced {reduced:.2e} N m"
            );
            assert!(full <= 1e-9, "{name}, {what}: {full:e} N m");
            assert!(reduced <= 1e-9, "{name}, {what}: {reduced:e} N m");
        }
    }
}

#[test]
fn aba_matches_pinocchio_aba_and_mujoco_mj_forward() {
    // The default model's files have 39 coordinates in both engines (URDF mimic tags ignored
    // by Pinocchio, MJCF equality constraints disabled), so the oracles solve the 39-axis
    // system of aba::forward_dynamics. Two independent codes, cond(M) ~ 1e7: round-off
    // ~1e-12 relative; bound 1e-9 of the largest |qdd|.
    let model = Model::default_model();
    let mut rng = Rng::new(41);
    let samples: Vec<Sample> = random_states(43, 40)
        .into_iter()
        .enumerate()
        .map(|(s, state)| Sample {
            forces: if s % 2 == 0 {
                random_loads(&mut rng)
            } else {
                Vec::new()
            },
            tau: Some(rng.joint_vector(40.0)),
            state,
        })
        .collect();
    let mut batch = Batch::new(&model, &[Quantity::ForwardDynamics]).unwrap();
    for which in [Exported::PinocchioUrdfExact, Exported::MujocoMjcf] {
        batch.exported(&model, which).unwrap();
    }
    batch.samples(samples.iter().cloned());
    let eval = batch.run().unwrap_or_else(|e| panic!("{e}"));
    let mut ws = aba::Workspace::new(&model);
    for which in [Exported::PinocchioUrdfExact, Exported::MujocoMjcf] {
        let oracle = eval.backend(which.id());
        assert!(
            oracle.present.iter().all(|&p| p),
            "{}: 39 coordinates",
            which.id()
        );
        let mut worst = 0.0_f64;
        for (sample, o) in samples.iter().zip(&oracle.samples) {
            let s = &sample.state;
            let mut qdd = JointVector::zeros();
            aba::forward_dynamics(
                &model,
                &mut ws,
                &s.theta,
                &s.theta_dot,
                sample.tau.as_ref().unwrap(),
                &sample.forces,
                &mut qdd,
            )
            .unwrap();
            let qdd_o = o.qdd.expect("qdd was computed");
            worst = worst.max(relative(qdd.as_slice(), qdd_o.as_slice()));
        }
        println!("aba vs {}: qdd {worst:.2e} relative", which.id());
        assert!(worst <= 1e-9, "{}: {worst:e}", which.id());
    }
}

/// Closed form of a single free axis, every other axis fixed: the segments above it turn as
/// one rigid body about the fixed line u through the joint centre p, so
/// I_u phi_dd = tau + u . sum_b (R(phi) r_b) x m_b g + u . (R(phi) x) x F, with
/// I_u = sum_b u^T I_b u + m_b |u x r_b|^2 (parallel-axis theorem), r_b the neutral COM
/// relative to p, x the neutral point of the force F relative to p, and R(phi) the rotation
/// about u (no velocity term: a body about a fixed axis).
fn pendulum_acceleration(
    model: &Model,
    axis: usize,
    phi: f64,
    tau: f64,
    load: &ExternalForce,
) -> f64 {
    let k = axis / 3;
    let u = [Vector3::z(), Vector3::x(), Vector3::y()][axis % 3];
    let mut joint = [Vector3::zeros(); NUM_SEGMENTS];
    for b in 1..NUM_SEGMENTS {
        joint[b] = joint[b - 1] + model.segment(b - 1).superior_joint_m();
    }
    let rot = Rotation3::from_axis_angle(&Unit::new_normalize(u), phi);
    let (mut inertia, mut torque) = (0.0, tau);
    for b in k..NUM_SEGMENTS {
        let seg = model.segment(b);
        let r = joint[b] + seg.com_m() - joint[k];
        inertia +=
            u.dot(&(seg.inertia_com_kg_m2() * u)) + seg.mass_kg() * u.cross(&r).norm_squared();
        torque += u.dot(&(rot * r).cross(&(model.gravity_m_s2() * seg.mass_kg())));
    }
    if load.segment >= k {
        let x = joint[load.segment] + load.point_m - joint[k];
        torque += u.dot(&(rot * x).cross(&load.force_n));
    }
    torque / inertia
}

/// A backend's constrained forward dynamics with a fresh workspace:
/// (model, theta_dof, theta_dot_dof, tau, loads, theta_dof_ddot out).
type ConstrainedFd = fn(&Model, &[f64], &[f64], &JointVector, &[ExternalForce], &mut [f64]);

/// `$backend::constrained_forward_dynamics` as a [`ConstrainedFd`] (panics on error).
macro_rules! constrained_fd {
    ($backend:ident) => {
        |model, q, qd, tau, loads, out| {
            let mut ws = $backend::Workspace::new(model);
            $backend::constrained_forward_dynamics(model, &mut ws, q, qd, tau, loads, out)
                .unwrap_or_else(|e| panic!("{e}"))
        }
    };
}

#[test]
fn a_single_free_axis_moves_as_the_closed_form_pendulum() {
    // Both O(n) aba and crba's Cholesky of S^T M S, one axis free: L5-PV FE (the whole trunk,
    // gravity acting), C7-TH LB (neck and head), HD-C2 RT (the head about the vertical: no
    // gravity torque about it), at rest and moving. The torques on the fixed axes must not
    // matter. A quotient of sums of a few dozen products: rounding, ~1e-14 relative; bound
    // 1e-10 of max(1, |phi_dd|).
    let backends: [(&str, ConstrainedFd); 2] = [
        ("aba", constrained_fd!(aba)),
        ("crba", constrained_fd!(crba)),
    ];
    let push = ExternalForce::force(
        12,
        Vector3::new(0.1, 0.05, 0.0),
        Vector3::new(3.0, -10.0, 7.0),
    );
    for (name, fd) in backends {
        for axis in [0, 20, 37] {
            let mut modes = [AxisMode::Fixed; NUM_AXES];
            modes[axis] = AxisMode::Free;
            let model = Model::default_model().with_modes(&modes).unwrap();
            let tau = JointVector::from_fn(|i, _| if i == axis { 4.0 } else { 50.0 + i as f64 });
            for (phi, phi_dot) in [(0.0, 0.0), (0.4, 1.5), (-0.7, -3.0)] {
                let mut acc = [0.0];
                fd(&model, &[phi], &[phi_dot], &tau, &[push], &mut acc);
                let expected = pendulum_acceleration(&model, axis, phi, 4.0, &push);
                let err = (acc[0] - expected).abs();
                assert!(
                    err < 1e-10 * expected.abs().max(1.0),
                    "{name}, axis {axis} at {phi}: {} vs {expected}",
                    acc[0]
                );
            }
        }
    }
}

/// Asserts that `$backend`'s two reduced entry points apply dh_model::reduced's checks to
/// the right arguments; `$wrap` maps a ReducedError into the backend's error type.
macro_rules! assert_reduced_checks {
    ($backend:ident, $wrap:expr) => {{
        let (model, tau) = (Model::default_model(), JointVector::zeros());
        let mut ws = $backend::Workspace::new(&model);
        let (q, mut acc) = ([0.0; 6], [0.0; 7]);
        let err =
            $backend::constrained_forward_dynamics(&model, &mut ws, &q, &q, &tau, &[], &mut acc);
        let want = ReducedError::DofLength {
            name: "theta_dof_ddot",
            len: 7,
            n_dof: 6,
        };
        assert_eq!(err, Err($wrap(want)));
        let err = $backend::reduced_mass_matrix(&model, &mut ws, &q, &mut DMatrix::zeros(6, 5));
        assert!(
            err.unwrap_err()
                .to_string()
                .contains("`m_reduced` is 6 x 5")
        );
        let planar = model.with_constellation(Constellation::PlanarFe);
        let err =
            $backend::reduced_mass_matrix(&planar, &mut ws, &[0.0; 2], &mut DMatrix::zeros(2, 2));
        let want = ReducedError::WorkspaceMismatch {
            workspace: 6,
            model: 2,
        };
        assert_eq!(err, Err($wrap(want)));
    }};
}

#[test]
fn the_reduced_functions_check_their_arguments_before_computing() {
    // The checks themselves are tested in dh_model::reduced; here, that both backends' entry
    // points apply them to the right arguments, each with its own error type.
    assert_reduced_checks!(aba, aba::AbaError::Reduced);
    assert_reduced_checks!(crba, std::convert::identity);
}
