//! The moving pelvis: the base terms of the joint torques (Featherstone, RBDA, Sec. 9.3
//! "floating bases", and ch. 6).
//!
//! All spatial quantities are in the Plücker coordinates of the stationary frame that
//! coincides with the pelvis (DH frame 0, origin at the L5-PV joint centre) at this instant, in
//! which this crate's kinematics are written. There the pelvis has the twist
//! V_b = [R^T omega; R^T v] and the spatial acceleration A_b = [R^T omega_dot; R^T a - (R^T
//! omega) x (R^T v)] (the spatial, not the classical, acceleration of the body point at the
//! origin; RBDA Sec. 2.11), with (p, R, v, a, omega, omega_dot) of [`dh_model::BaseMotion`].
//! Body b moves with v_b = V_b + v^J_b, v^J_b = sum of s_i theta_dot_i over the axes below it,
//! and its acceleration gains A_b and V_b x v^J_b (each sdot_i = v_{i-1} x s_i now includes
//! V_b). Inserting this in tau_i = s_i . sum_{b >= k} (I_b a_b + v_b x* I_b v_b) (RBDA
//! Sec. 5.3, k the segment of axis i) and sorting by the base quantities gives
//!
//! tau = M theta_ddot + C theta_dot + G(R^T g) + F A_b + c_bj + c_bb - J^T (R^T F_ext),
//!
//! - F A_b, F_i = s_i^T I^c_k: the joint rows of the floating-base mass matrix
//!   [[I^c_0, F^T], [F, M]] (RBDA Sec. 9.3) times the base acceleration;
//! - c_bj,i = s_i . sum_{b >= k} [I_b (V_b x v^J_b) + V_b x* I_b v^J_b + v^J_b x* I_b V_b],
//!   the velocity products of the base twist with theta_dot (bilinear);
//! - c_bb,i = s_i . (V_b x* I^c_k V_b), the base twist with itself (quadratic);
//!
//! M, C and G the fixed-pelvis terms of this crate (G with gravity in pelvis axes). All O(13).

use dh_model::{BaseMotion, JointVector, Model, NUM_AXES, NUM_SEGMENTS, State};
use nalgebra::SMatrix;

use crate::kinematics::ChainKinematics;
use crate::spatial::{Force, Motion};
use crate::workspace::{BaseTerms, Workspace};

/// F (39 x 6): the joint rows of the floating-base mass matrix, F_i = s_i^T I^c_k. Columns:
/// angular x, y, z, then linear x, y, z of the base spatial acceleration, pelvis axes, about
/// the L5-PV joint centre (kg m^2 and kg m).
pub type BaseCouplingMatrix = SMatrix<f64, NUM_AXES, 6>;

/// The pelvis twist V_b and spatial acceleration A_b in the pelvis frame (module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct PelvisMotion {
    /// V_b = [R^T omega; R^T v].
    pub twist: Motion,
    /// A_b = [R^T omega_dot; R^T a - (R^T omega) x (R^T v)].
    pub acceleration: Motion,
}

impl PelvisMotion {
    /// V_b and A_b of `base`.
    pub fn of(base: &BaseMotion) -> PelvisMotion {
        let r = &base.world_from_pelvis;
        let (w, v) = (
            base.angular_velocity_pelvis(),
            r.inverse_transform_vector(&base.velocity_m_s),
        );
        let a = r.inverse_transform_vector(&base.acceleration_m_s2) - w.cross(&v);
        PelvisMotion {
            twist: Motion { w, v_o: v },
            acceleration: Motion {
                w: base.angular_acceleration_pelvis(),
                v_o: a,
            },
        }
    }
}

/// Writes F (39 x 6, see [`BaseCouplingMatrix`]) of the posture `theta` (rad) into `out`.
///
/// ```
/// use dh_model::{JointVector, Model};
/// let model = Model::default_model();
/// let mut ws = crba::Workspace::new(&model);
/// let mut f = crba::BaseCouplingMatrix::zeros();
/// crba::base_coupling_matrix(&model, &mut ws, &JointVector::zeros(), &mut f);
/// // A base angular acceleration about the L5-PV FE axis (pelvis z) loads axis 1 with the
/// // trunk's whole moment of inertia about it, M_11.
/// let mut m = dh_model::JointMatrix::zeros();
/// crba::mass_matrix(&model, &mut ws, &JointVector::zeros(), &mut m);
/// assert!((f[(0, 2)] - m[(0, 0)]).abs() < 1e-12);
/// ```
pub fn base_coupling_matrix(
    model: &Model,
    ws: &mut Workspace,
    theta: &JointVector,
    out: &mut BaseCouplingMatrix,
) {
    ws.kin.update(model, theta);
    for k in 0..NUM_SEGMENTS {
        for i in 3 * k..3 * k + 3 {
            // s_i . (I^c_k e_c) = e_c . (I^c_k s_i): the spatial inertia is symmetric.
            let row = ws.kin.composite[k].apply(&ws.kin.s.get(i)).to_array();
            for (c, x) in row.iter().enumerate() {
                out[(i, c)] = *x;
            }
        }
    }
}

/// Writes the three base terms of the state (`theta` rad, `theta_dot` rad/s) on a pelvis
/// moving with `base` into `out` (RBDA Sec. 9.3, in the Plücker coordinates of the stationary
/// frame coinciding with the pelvis, origin at the L5-PV centre):
///
/// - `inertial_n_m` = F A_b, F_i = s_i^T I^c_k ([`base_coupling_matrix`]), with the base
///   spatial acceleration A_b = [R^T omega_dot; R^T a - (R^T omega) x (R^T v)];
/// - `coupling_n_m`_i = s_i . sum_{b >= k} [I_b (V_b x v^J_b) + V_b x* I_b v^J_b +
///   v^J_b x* I_b V_b], the base twist V_b = [R^T omega; R^T v] with the joint velocities
///   v^J_b = sum of s_j theta_dot_j over the axes below body b;
/// - `twist_n_m`_i = s_i . (V_b x* I^c_k V_b),
///
/// k the segment of axis i, I^c_k the composite inertia of segments k..12. With them,
/// tau = M qdd + C qd + G(R^T g) + (their sum) - J^T (R^T F_ext).
///
/// ```
/// use dh_model::{BaseMotion, JointVector, Model};
/// let model = Model::default_model();
/// let mut ws = crba::Workspace::new(&model);
/// let mut terms = crba::BaseTerms::zeros();
/// let (theta, qd) = (JointVector::from_element(0.1), JointVector::from_element(0.5));
/// crba::base_terms(&model, &mut ws, &theta, &qd, &BaseMotion::fixed(), &mut terms);
/// assert_eq!(terms.total(), JointVector::zeros()); // no base motion, no base terms
/// ```
pub fn base_terms(
    model: &Model,
    ws: &mut Workspace,
    theta: &JointVector,
    theta_dot: &JointVector,
    base: &BaseMotion,
    out: &mut BaseTerms,
) {
    ws.kin.update(model, theta);
    fill_base_terms(&ws.kin, theta_dot, &PelvisMotion::of(base), out);
}

/// The base terms on up-to-date kinematics: the bilinear body forces from the base up, then
/// their suffix sums, the composite terms and the projections from the head down.
pub(crate) fn fill_base_terms(
    kin: &ChainKinematics,
    theta_dot: &JointVector,
    pelvis: &PelvisMotion,
    out: &mut BaseTerms,
) {
    let (v_b, a_b) = (&pelvis.twist, &pelvis.acceleration);
    let mut v_j = Motion::default();
    let mut bilinear = [Force::default(); NUM_SEGMENTS];
    for (k, (beta, i_k)) in bilinear.iter_mut().zip(&kin.inertia).enumerate() {
        for i in 3 * k..3 * k + 3 {
            v_j += kin.s.get(i) * theta_dot[i];
        }
        *beta = i_k.apply(&v_b.cross(&v_j))
            + v_b.cross_force(&i_k.apply(&v_j))
            + v_j.cross_force(&i_k.apply(v_b));
    }
    let mut coupling = Force::default();
    for k in (0..NUM_SEGMENTS).rev() {
        coupling += bilinear[k];
        let i_c = &kin.composite[k];
        let (inertial, twist) = (i_c.apply(a_b), v_b.cross_force(&i_c.apply(v_b)));
        for i in 3 * k..3 * k + 3 {
            let s_i = kin.s.get(i);
            out.inertial_n_m[i] = s_i.dot(&inertial);
            out.coupling_n_m[i] = s_i.dot(&coupling);
            out.twist_n_m[i] = s_i.dot(&twist);
        }
    }
}

/// Adds the base terms of `state` on `pelvis` to `tau`, keeping them in `ws` (kinematics up to
/// date).
pub(crate) fn add_base_terms(
    ws: &mut Workspace,
    state: &State,
    pelvis: &PelvisMotion,
    tau: &mut JointVector,
) {
    fill_base_terms(&ws.kin, &state.theta_dot, pelvis, &mut ws.base);
    *tau += ws.base.total();
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::{Lcg, random_joint_vector, random_load, random_vector3};
    use crate::{coriolis_matrix, external_generalized_forces, gravity_forces};
    use crate::{inverse_dynamics_with_base, mass_matrix};
    use dh_model::{ExternalForce, ForwardKinematics, JointMatrix};
    use nalgebra::{Vector3, Vector6};

    /// theta +-0.5 rad, theta_dot +-2 rad/s, theta_ddot +-20 rad/s^2.
    fn random_state(rng: &mut Lcg) -> State {
        State::new(
            random_joint_vector(rng, 0.5),
            random_joint_vector(rng, 2.0),
            random_joint_vector(rng, 20.0),
        )
    }

    /// Any orientation and large rates: p +-1 m, v +-2 m/s, a +-5 m/s^2, omega +-6 rad/s,
    /// omega_dot +-60 rad/s^2.
    fn random_base(rng: &mut Lcg) -> BaseMotion {
        let ranges = [3.0, 1.0, 2.0, 5.0, 6.0, 60.0];
        spinedyn_samples::random_base(|a| random_vector3(rng, a), ranges)
    }

    fn random_forces(rng: &mut Lcg) -> [ExternalForce; 2] {
        [
            random_load(rng, 5, 0.2, 150.0, 5.0),
            random_load(rng, 12, 0.1, 50.0, 1.0),
        ]
    }

    /// Torques of O(100) N m from two routes of different operation counts: ~1e-13 relative;
    /// 1e-11 (1 + max|tau|) leaves a margin of 100, far below the base terms (O(1..100) N m).
    fn assert_close(a: &JointVector, b: &JointVector, what: &str) {
        let (err, tol) = ((a - b).amax(), 1e-11 * (1.0 + b.amax()));
        assert!(err <= tol, "{what}: {err:e} N m > {tol:e}");
    }

    #[test]
    fn torques_are_the_explicit_sum_of_the_fixed_terms_and_the_base_terms() {
        // tau = M qdd + C qd + G(R^T g) + F A_b + c_bj + c_bb - J^T (R^T F), every term from
        // its own public function; F A_b with A_b built here from the base motion.
        let model = Model::default_model();
        let mut ws = Workspace::new(&model);
        let mut rng = Lcg::new(22);
        for _ in 0..10 {
            let (s, b, forces) = (
                random_state(&mut rng),
                random_base(&mut rng),
                random_forces(&mut rng),
            );
            let r = b.world_from_pelvis;
            let (mut m, mut c, mut f) = (
                JointMatrix::zeros(),
                JointMatrix::zeros(),
                BaseCouplingMatrix::zeros(),
            );
            let (mut g, mut jtf, mut terms) = (
                JointVector::zeros(),
                JointVector::zeros(),
                BaseTerms::zeros(),
            );
            mass_matrix(&model, &mut ws, &s.theta, &mut m);
            coriolis_matrix(&model, &mut ws, &s.theta, &s.theta_dot, &mut c);
            gravity_forces(
                &model
                    .with_gravity(r.inverse() * model.gravity_m_s2())
                    .unwrap(),
                &mut ws,
                &s.theta,
                &mut g,
            );
            let rotated = forces.map(|l| ExternalForce {
                force_n: r.inverse() * l.force_n,
                moment_n_m: r.inverse() * l.moment_n_m,
                ..l
            });
            external_generalized_forces(&model, &mut ws, &s.theta, &rotated, &mut jtf);
            base_coupling_matrix(&model, &mut ws, &s.theta, &mut f);
            base_terms(&model, &mut ws, &s.theta, &s.theta_dot, &b, &mut terms);
            let (w, v) = (
                r.inverse() * b.angular_velocity_rad_s,
                r.inverse() * b.velocity_m_s,
            );
            let a_lin = r.inverse() * b.acceleration_m_s2 - w.cross(&v);
            let a_ang = r.inverse() * b.angular_acceleration_rad_s2;
            let a_b = Vector6::new(a_ang.x, a_ang.y, a_ang.z, a_lin.x, a_lin.y, a_lin.z);
            assert_close(&terms.inertial_n_m, &(f * a_b), "F A_b");
            let explicit = m * s.theta_ddot + c * s.theta_dot + g + terms.total() - jtf;
            let mut tau = JointVector::zeros();
            inverse_dynamics_with_base(&model, &mut ws, &s, &b, &forces, &mut tau);
            assert_close(&tau, &explicit, "explicit form");
            assert_eq!(ws.base_terms_of_last_call(), &terms);
        }
    }

    #[test]
    fn base_velocity_terms_are_bilinear_and_quadratic_in_the_twist() {
        // c_bj scales with the twist and with theta_dot, c_bb with the twist squared and not
        // at all with theta_dot; F A_b ignores both. One pass of products: ~1e-15 relative.
        let model = Model::default_model();
        let mut ws = Workspace::new(&model);
        let mut rng = Lcg::new(23);
        let (theta, qd, b) = (
            random_joint_vector(&mut rng, 0.5),
            random_joint_vector(&mut rng, 2.0),
            random_base(&mut rng),
        );
        let scaled = BaseMotion {
            velocity_m_s: b.velocity_m_s * 2.0,
            angular_velocity_rad_s: b.angular_velocity_rad_s * 2.0,
            ..b
        };
        let (mut t1, mut t2, mut t3) = (BaseTerms::zeros(), BaseTerms::zeros(), BaseTerms::zeros());
        base_terms(&model, &mut ws, &theta, &qd, &b, &mut t1);
        // Doubling the twist doubles the classical-to-spatial shift w x v four-fold: undo it
        // by the acceleration so that A_b is unchanged.
        let (w, v) = (b.angular_velocity_rad_s, b.velocity_m_s);
        let scaled = BaseMotion {
            acceleration_m_s2: b.acceleration_m_s2 + w.cross(&v) * 3.0,
            ..scaled
        };
        base_terms(&model, &mut ws, &theta, &(qd * 3.0), &scaled, &mut t2);
        base_terms(&model, &mut ws, &theta, &JointVector::zeros(), &b, &mut t3);
        let tol = 1e-12 * (1.0 + t1.total().amax());
        assert!((t2.coupling_n_m - t1.coupling_n_m * 6.0).amax() < 6.0 * tol);
        assert!((t2.twist_n_m - t1.twist_n_m * 4.0).amax() < 4.0 * tol);
        assert!((t2.inertial_n_m - t1.inertial_n_m).amax() < tol);
        assert_eq!(t3.coupling_n_m, JointVector::zeros());
        assert!((t3.twist_n_m - t1.twist_n_m).amax() < tol);
        assert!(
            t1.coupling_n_m.amax() > 1.0 && t1.twist_n_m.amax() > 1.0,
            "terms must be non-trivial"
        );
    }

    #[test]
    fn base_coupling_matrix_is_the_cross_term_of_the_kinetic_energy() {
        // T(V_b, qd) = 1/2 V_b^T I^c_0 V_b + qd^T F V_b + 1/2 qd^T M qd, so
        // T(V_b, qd) - T(V_b, 0) - T(0, qd) = qd^T F V_b, with T summed over the segments from
        // dh-model's DH kinematics in pelvis axes (Siciliano Sec. 7.1.1, an independent route).
        let model = Model::default_model();
        let mut ws = Workspace::new(&model);
        let mut rng = Lcg::new(24);
        for _ in 0..5 {
            let (theta, qd) = (
                random_joint_vector(&mut rng, 0.5),
                random_joint_vector(&mut rng, 2.0),
            );
            let (w, v) = (random_vector3(&mut rng, 3.0), random_vector3(&mut rng, 2.0));
            let fk = ForwardKinematics::new(&model, &theta);
            let kinetic = |w: Vector3<f64>, v: Vector3<f64>, qd: &JointVector| -> f64 {
                (0..NUM_SEGMENTS)
                    .map(|k| {
                        let seg = model.segment(k);
                        let twist = fk.point_jacobian(k, &seg.com_m()) * qd;
                        let c = fk.com_world(&model, k);
                        let v_c = v + w.cross(&c) + twist.fixed_rows::<3>(0);
                        let w_k = w + twist.fixed_rows::<3>(3);
                        let r = fk.segment_rotation(k).matrix();
                        let i_w = r * seg.inertia_com_kg_m2() * r.transpose();
                        0.5 * seg.mass_kg() * v_c.norm_squared() + 0.5 * w_k.dot(&(i_w * w_k))
                    })
                    .sum()
            };
            let zero = Vector3::zeros();
            let cross = kinetic(w, v, &qd)
                - kinetic(w, v, &JointVector::zeros())
                - kinetic(zero, zero, &qd);
            let mut f = BaseCouplingMatrix::zeros();
            base_coupling_matrix(&model, &mut ws, &theta, &mut f);
            let expected = qd.dot(&(f * Vector6::new(w.x, w.y, w.z, v.x, v.y, v.z)));
            // T is O(100) J; the difference of three sums cancels to O(10) J: 1e-11 absolute.
            assert!((cross - expected).abs() < 1e-11, "{cross} vs {expected}");
            assert!(expected.abs() > 1.0);
        }
    }
}
