//! The moving pelvis in the Lagrangian formulation, checked through the public API against
//! identities whose other side is the fixed-pelvis model (an independent route: no base terms
//! at all) or dh-model's kinematics, each test named after its identity. The identities that
//! every backend shares (the fixed base motion bit for bit, constant velocity, rotation about
//! the vertical, base acceleration as gravity, spin about the L5-PV flexion axis) run on all
//! of them in `oracle-tests/tests/moving_base_identities.rs`.

use dh_model::{BaseMotion, ExternalForce, ForwardKinematics, JointVector, Model, State};
use nalgebra::{Rotation3, Unit, Vector3};

/// A reproducible uniform generator on [-1, 1) (Knuth's MMIX LCG), no dependency.
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }
    fn v3(&mut self, amplitude: f64) -> Vector3<f64> {
        Vector3::new(self.next(), self.next(), self.next()) * amplitude
    }
    fn joints(&mut self, amplitude: f64) -> JointVector {
        JointVector::from_fn(|_, _| amplitude * self.next())
    }
    /// theta +-0.5 rad, theta_dot +-2 rad/s, theta_ddot +-20 rad/s^2.
    fn state(&mut self) -> State {
        State::new(self.joints(0.5), self.joints(2.0), self.joints(20.0))
    }
    /// A general base motion, large rates included: p +-1 m, v +-2 m/s, a +-5 m/s^2,
    /// omega +-6 rad/s, omega_dot +-60 rad/s^2, any orientation.
    fn base(&mut self) -> BaseMotion {
        spinedyn_samples::random_base(|a| self.v3(a), [3.0, 1.0, 2.0, 5.0, 6.0, 60.0])
    }
    /// World loads on TH and HD.
    fn forces(&mut self) -> [ExternalForce; 2] {
        [5, 12].map(|segment| ExternalForce {
            segment,
            point_m: self.v3(0.2),
            force_n: self.v3(150.0),
            moment_n_m: self.v3(5.0),
        })
    }
}

/// A smooth pelvis motion with exact derivatives: p(t) a sum of sines; R(t) = R1(phi1) R2(phi2)
/// about the fixed unit axes u1, u2, so omega = u1 phi1' + R1 u2 phi2' and
/// omega_dot = u1 phi1'' + (u1 phi1') x (R1 u2 phi2') + R1 u2 phi2''.
fn base_at(t: f64) -> BaseMotion {
    let (w, amp) = (Vector3::new(3.0, 2.0, 2.5), Vector3::new(0.05, 0.1, 0.04));
    let sin = Vector3::from_fn(|i, _| (w[i] * t).sin());
    let cos = Vector3::from_fn(|i, _| (w[i] * t).cos());
    let u1 = Unit::new_normalize(Vector3::new(1.0, 0.2, -0.3));
    let u2 = Unit::new_normalize(Vector3::new(-0.2, 1.0, 0.5));
    let (f1, f2) = ((0.3, 1.7, 0.2), (0.25, 2.3, 0.5));
    let phi = |(a, w, c): (f64, f64, f64), d: i32| {
        a * w.powi(d) * (w * t + c + d as f64 * std::f64::consts::FRAC_PI_2).sin()
    };
    let r1 = Rotation3::from_axis_angle(&u1, phi(f1, 0));
    let u2_w = r1 * u2.into_inner();
    let (w1, w2) = (u1.into_inner() * phi(f1, 1), u2_w * phi(f2, 1));
    BaseMotion {
        position_m: amp.component_mul(&sin) + Vector3::new(0.0, 0.3 * t, 0.0),
        world_from_pelvis: r1 * Rotation3::from_axis_angle(&u2, phi(f2, 0)),
        velocity_m_s: amp.component_mul(&w).component_mul(&cos) + Vector3::new(0.0, 0.3, 0.0),
        acceleration_m_s2: -amp.component_mul(&w).component_mul(&w).component_mul(&sin),
        angular_velocity_rad_s: w1 + w2,
        angular_acceleration_rad_s2: u1.into_inner() * phi(f1, 2)
            + w1.cross(&w2)
            + u2_w * phi(f2, 2),
    }
}

/// theta_i(t) = A_i sin(w_i t + i) with exact rates (0.05-0.15 rad, 2-4 rad/s).
fn state_at(t: f64) -> State {
    let (a, w) = (
        |i: usize| 0.1 + 0.05 * (1.3 * i as f64).sin(),
        |i: usize| 3.0 + (0.7 * i as f64).cos(),
    );
    let f = |d: i32| {
        JointVector::from_fn(|i, _| {
            a(i) * w(i).powi(d)
                * (w(i) * t + i as f64 + d as f64 * std::f64::consts::FRAC_PI_2).sin()
        })
    };
    State::new(f(0), f(1), f(2))
}

fn push_at(t: f64) -> [ExternalForce; 1] {
    [ExternalForce {
        segment: 5,
        point_m: Vector3::new(0.136, 0.0, 0.0),
        force_n: Vector3::new(5.0, 40.0 * (4.0 * t).sin(), -10.0),
        moment_n_m: Vector3::new(0.0, 1.0, 0.5 * t.cos()),
    }]
}

#[test]
fn base_trajectory_derivatives_are_consistent() {
    // Guards the test trajectory itself: central differences of p, v, R, omega (h = 1e-5,
    // truncation ~h^2 |x'''| < 1e-8, rounding ~1e-11).
    let (t, h) = (0.4, 1e-5);
    let (b, up, down) = (base_at(t), base_at(t + h), base_at(t - h));
    assert!(((up.position_m - down.position_m) / (2.0 * h) - b.velocity_m_s).norm() < 1e-8);
    assert!(
        ((up.velocity_m_s - down.velocity_m_s) / (2.0 * h) - b.acceleration_m_s2).norm() < 1e-8
    );
    let dw = (up.angular_velocity_rad_s - down.angular_velocity_rad_s) / (2.0 * h);
    assert!((dw - b.angular_acceleration_rad_s2).norm() < 1e-8);
    let r_dot = (up.world_from_pelvis.matrix() - down.world_from_pelvis.matrix()) / (2.0 * h);
    let expected = b.angular_velocity_rad_s.cross_matrix() * b.world_from_pelvis.matrix();
    assert!((r_dot - expected).amax() < 1e-8);
}

/// The world velocity of a point fixed in segment k, from dh-model's kinematics:
/// v + omega x (R x^P) + R (Jv theta_dot).
fn point_velocity(
    model: &Model,
    state: &State,
    base: &BaseMotion,
    f: &ExternalForce,
) -> Vector3<f64> {
    let fk = ForwardKinematics::new(model, &state.theta);
    let x_p = fk.joint_centre(f.segment) + fk.segment_rotation(f.segment) * f.point_m;
    let jv = fk.point_jacobian(f.segment, &f.point_m).fixed_rows::<3>(0) * state.theta_dot;
    let r = base.world_from_pelvis;
    base.velocity_m_s + base.angular_velocity_rad_s.cross(&(r * x_p)) + r * jv
}

/// The world angular velocity of segment k: omega + R (Jw theta_dot).
fn segment_rate(model: &Model, state: &State, base: &BaseMotion, k: usize) -> Vector3<f64> {
    let fk = ForwardKinematics::new(model, &state.theta);
    let jw = fk.point_jacobian(k, &Vector3::zeros()).fixed_rows::<3>(3) * state.theta_dot;
    base.angular_velocity_rad_s + base.world_from_pelvis * jw
}

#[test]
fn power_balance_with_base_work_along_a_trajectory() {
    // dE/dt = tau . theta_dot + sum (f . v_x + n . omega_k) + f_b . v + n_b . omega.
    let model = Model::default_model();
    let mut ws = lagrange::Workspace::new(&model);
    let h = 1e-5;
    for &t in &[0.0, 0.35, 0.8, 1.3] {
        let (s, b, f) = (state_at(t), base_at(t), push_at(t));
        let mut tau = JointVector::zeros();
        lagrange::inverse_dynamics_with_base(&model, &mut ws, &s, &b, &f, &mut tau);
        let wrench = lagrange::base_wrench(&model, &mut ws, &s, &b, &f);
        let external: f64 = f
            .iter()
            .map(|l| {
                l.force_n.dot(&point_velocity(&model, &s, &b, l))
                    + l.moment_n_m.dot(&segment_rate(&model, &s, &b, l.segment))
            })
            .sum();
        let power = tau.dot(&s.theta_dot) + external + wrench.power_w(&b);
        let mut total = |t: f64| {
            let s = state_at(t);
            lagrange::energies_with_base(&model, &mut ws, &s.theta, &s.theta_dot, &base_at(t))
                .total_j()
        };
        let de_dt = (total(t + h) - total(t - h)) / (2.0 * h);
        // Truncation h^2/6 E''' ~ 2e-11 * O(1e4) W; rounding |E| eps / h ~ 1e3 * 1e-16 / 1e-5
        // = 1e-8 W (E includes the base height). Powers are O(10-100) W: 1e-5 W covers both.
        assert!(
            (power - de_dt).abs() < 1e-5,
            "t = {t}: power {power} W, dE/dt = {de_dt} W"
        );
        assert!(wrench.power_w(&b).abs() > 1.0, "the base does work");
    }
}

#[test]
fn l5_pv_torques_are_the_base_moment_about_their_axes() {
    // The three L5-PV hinges pass through the L5-PV centre and their massless links carry
    // the base wrench unchanged: tau_i = z_i . n_b (i = 1..3), z_i the world axes from dh-model.
    let model = Model::default_model();
    let mut ws = lagrange::Workspace::new(&model);
    let mut rng = Lcg(7);
    for _ in 0..10 {
        let (s, b, f) = (rng.state(), rng.base(), rng.forces());
        let mut tau = JointVector::zeros();
        lagrange::inverse_dynamics_with_base(&model, &mut ws, &s, &b, &f, &mut tau);
        let n = lagrange::base_wrench(&model, &mut ws, &s, &b, &f).moment_n_m;
        let jac = ForwardKinematics::new(&model, &s.theta).point_jacobian(0, &Vector3::zeros());
        for i in 0..3 {
            let z = b.world_from_pelvis * Vector3::from(jac.fixed_view::<3, 1>(3, i));
            // Moments O(100) N m; the two are different sums of the same momenta: ~1e-13.
            assert!(
                (tau[i] - z.dot(&n)).abs() < 1e-10 * (1.0 + n.norm()),
                "axis {i}"
            );
        }
    }
}

#[test]
fn base_wrench_of_a_rigid_chain_is_newtons_law_for_its_centre_of_mass() {
    // theta_dot = theta_ddot = 0: the chain moves rigidly with the pelvis, so f_b = m (a_c - g)
    // with a_c = a + wd x r + w x (w x r), r = R c^P the pelvis-to-COM offset (dh-model).
    let model = Model::default_model();
    let mut ws = lagrange::Workspace::new(&model);
    let mut rng = Lcg(8);
    for _ in 0..10 {
        let theta = rng.joints(0.5);
        let b = rng.base();
        let s = State::new(theta, JointVector::zeros(), JointVector::zeros());
        let fk = ForwardKinematics::new(&model, &theta);
        let m = model.total_mass_kg();
        let c_p: Vector3<f64> = (0..13)
            .map(|k| fk.com_world(&model, k) * model.segment(k).mass_kg())
            .sum::<Vector3<f64>>()
            / m;
        let (r, w, wd) = (
            b.world_from_pelvis * c_p,
            b.angular_velocity_rad_s,
            b.angular_acceleration_rad_s2,
        );
        let a_c = b.acceleration_m_s2 + wd.cross(&r) + w.cross(&w.cross(&r));
        let f = lagrange::base_wrench(&model, &mut ws, &s, &b, &[]).force_n;
        // |f| ~ 45 kg x 100 m/s^2: 1e-10 relative is ~1e6 ulps of slack for two routes.
        assert!((f - (a_c - model.gravity_m_s2()) * m).norm() < 1e-10 * f.norm());
    }
}

/// Paper-mode and exact-mode torques with base motion on [0, 2 s] sampled at `dt`.
fn both_modes(dt: f64) -> f64 {
    let model = Model::default_model();
    let mut ws = lagrange::Workspace::new(&model);
    let n = (2.0 / dt).round() as usize + 1;
    let times: Vec<f64> = (0..n).map(|s| s as f64 * dt).collect();
    let states: Vec<State> = times.iter().map(|&t| state_at(t)).collect();
    let bases: Vec<BaseMotion> = times.iter().map(|&t| base_at(t)).collect();
    let forces: Vec<Vec<ExternalForce>> = times.iter().map(|&t| push_at(t).to_vec()).collect();
    let theta: Vec<JointVector> = states.iter().map(|s| s.theta).collect();
    let theta_dot: Vec<JointVector> = states.iter().map(|s| s.theta_dot).collect();
    let trajectory = lagrange::Trajectory {
        theta: &theta,
        theta_dot: &theta_dot,
        dt_s: dt,
        forces: &forces,
        base: &bases,
    };
    let mut paper = vec![JointVector::zeros(); n];
    lagrange::inverse_dynamics_paper_with_base(&model, &mut ws, &trajectory, &mut paper).unwrap();
    let mut worst: f64 = 0.0;
    for s in 0..n {
        let mut tau = JointVector::zeros();
        lagrange::inverse_dynamics_with_base(
            &model, &mut ws, &states[s], &bases[s], &forces[s], &mut tau,
        );
        worst = worst.max((paper[s] - tau).amax());
    }
    worst
}

#[test]
fn paper_mode_with_base_motion_converges_at_second_order_to_exact_mode() {
    let (err1, err2) = (both_modes(0.01), both_modes(0.005));
    let ratio = err1 / err2;
    // Halving dt divides a second-order error by 4; the O(dt^3) remainder moves it by a few %.
    assert!(
        ratio > 3.6 && ratio < 4.4,
        "errors {err1} and {err2} N m, ratio {ratio}"
    );
}

#[test]
fn paper_mode_with_a_fixed_base_slice_is_the_fixed_paper_mode() {
    let model = Model::default_model();
    let mut ws = lagrange::Workspace::new(&model);
    let states: Vec<State> = (0..6).map(|s| state_at(0.01 * s as f64)).collect();
    let theta: Vec<JointVector> = states.iter().map(|s| s.theta).collect();
    let theta_dot: Vec<JointVector> = states.iter().map(|s| s.theta_dot).collect();
    let (mut a, mut b) = (vec![JointVector::zeros(); 6], vec![JointVector::zeros(); 6]);
    lagrange::inverse_dynamics_paper(&model, &mut ws, &theta, &theta_dot, 0.01, &[], &mut a)
        .unwrap();
    let fixed = vec![BaseMotion::fixed(); 6];
    let tr = lagrange::Trajectory {
        theta: &theta,
        theta_dot: &theta_dot,
        dt_s: 0.01,
        forces: &[],
        base: &fixed,
    };
    lagrange::inverse_dynamics_paper_with_base(&model, &mut ws, &tr, &mut b).unwrap();
    assert_eq!(a, b);
    let short = &fixed[..5];
    let tr = lagrange::Trajectory { base: short, ..tr };
    assert!(matches!(
        lagrange::inverse_dynamics_paper_with_base(&model, &mut ws, &tr, &mut b),
        Err(lagrange::LagrangeError::LengthMismatch {
            what: "base",
            expected: 6,
            found: 5
        })
    ));
    let mut bad = fixed.clone();
    bad[3].velocity_m_s.y = f64::NAN;
    let tr = lagrange::Trajectory { base: &bad, ..tr };
    assert_eq!(
        lagrange::inverse_dynamics_paper_with_base(&model, &mut ws, &tr, &mut b),
        Err(lagrange::LagrangeError::NonFiniteBase { sample: 3 })
    );
}

#[test]
fn kinetic_energy_of_a_rigidly_carried_chain_is_that_of_one_rigid_body() {
    // theta_dot = 0: T = 1/2 m |v + w x r|^2 + 1/2 w^T I_c w ... summed per segment with
    // dh-model's COMs and inertias rotated by R R_k (Siciliano Sec. 7.1.1, independent sums).
    let model = Model::default_model();
    let mut ws = lagrange::Workspace::new(&model);
    let mut rng = Lcg(9);
    let theta = rng.joints(0.5);
    let b = rng.base();
    let fk = ForwardKinematics::new(&model, &theta);
    let (r, w) = (b.world_from_pelvis, b.angular_velocity_rad_s);
    let expected: f64 = (0..13)
        .map(|k| {
            let seg = model.segment(k);
            let v = b.velocity_m_s + w.cross(&(r * fk.com_world(&model, k)));
            let rk = r.matrix() * fk.segment_rotation(k).matrix();
            0.5 * seg.mass_kg() * v.norm_squared()
                + 0.5 * w.dot(&(rk * seg.inertia_com_kg_m2() * rk.transpose() * w))
        })
        .sum();
    let e = lagrange::energies_with_base(&model, &mut ws, &theta, &JointVector::zeros(), &b);
    // T is O(100) J: 1e-12 relative is ~1e4 ulps.
    assert!(
        (e.kinetic_j - expected).abs() < 1e-12 * expected,
        "{} vs {expected}",
        e.kinetic_j
    );
}
