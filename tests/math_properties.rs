//! The rotation math against independent ground truth: the note's own numbers, identities that
//! must hold, and second ways of computing the same thing (rotation matrices, the Rodrigues
//! formula, glam's own rotation).

use std::f64::consts::{FRAC_1_SQRT_2, FRAC_PI_2, PI};

use glam::{DMat3, DQuat, DVec3};
use proptest::prelude::*;
use quatlesson::math::{
    hamilton, local_to_world, quat_from_axis_angle, rodrigues, rotate_global, rotate_local, rotate_local_right,
    rotation_angle_between, sandwich, slerp, slerp_long,
};

use crate::{assert_close, assert_same_rotation};

const TIGHT: f64 = 1e-12;

// --- The note's own numbers ---

#[test]
fn section_6_q_x_rotates_j_to_k() {
    let q_x = quat_from_axis_angle(DVec3::X, FRAC_PI_2).unwrap();
    let (a, b) = (FRAC_1_SQRT_2, FRAC_1_SQRT_2);
    assert_close!(q_x, DQuat::from_xyzw(b, 0.0, 0.0, a), TIGHT);
    // q_x v = a j + b k, the pure-free product of the FOIL.
    let q_x_v = hamilton(q_x, DQuat::from_xyzw(0.0, 1.0, 0.0, 0.0));
    assert_close!(q_x_v, DQuat::from_xyzw(0.0, a, b, 0.0), TIGHT);
    // (a j + b k)(a − b i) = (a² − b²) j + 2ab k = k.
    assert_close!(hamilton(q_x_v, q_x.conjugate()), DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0), TIGHT);
    assert_close!(sandwich(q_x, DVec3::Y), DVec3::Z, TIGHT);
}

#[test]
fn section_8_local_y_after_global_x() {
    let q_x = rotate_global(DQuat::IDENTITY, DVec3::X, FRAC_PI_2).unwrap();
    assert_close!(local_to_world(q_x, DVec3::Y), DVec3::Z, TIGHT);
    let half = DQuat::from_xyzw(0.5, 0.5, 0.5, 0.5);
    let mapped = rotate_local(q_x, DVec3::Y, FRAC_PI_2).unwrap();
    let naive = rotate_local_right(q_x, DVec3::Y, FRAC_PI_2).unwrap();
    assert_close!(mapped, half, TIGHT);
    assert_close!(naive, half, TIGHT);
    // Section 8.2 spelled out: q_rot = a + b k, then q_rot · q_x.
    let q_rot = quat_from_axis_angle(DVec3::Z, FRAC_PI_2).unwrap();
    assert_close!(hamilton(q_rot, q_x), half, TIGHT);
    // Section 8.4: the new local z points along global x.
    assert_close!(local_to_world(half, DVec3::Z), DVec3::X, TIGHT);
}

#[test]
fn section_10_intrinsic_equals_right_products_and_reversed_extrinsic() {
    let (alpha, beta, gamma) = (0.3, -1.1, 2.0);
    let mut intrinsic = rotate_global(DQuat::IDENTITY, DVec3::X, alpha).unwrap();
    intrinsic = rotate_local(intrinsic, DVec3::Y, beta).unwrap();
    intrinsic = rotate_local(intrinsic, DVec3::Z, gamma).unwrap();
    let q = |axis, angle| quat_from_axis_angle(axis, angle).unwrap();
    let right = q(DVec3::X, alpha) * q(DVec3::Y, beta) * q(DVec3::Z, gamma);
    assert_close!(intrinsic, right, TIGHT);
    // Extrinsic z, y, x with the same angles: q_x q_y q_z again.
    let mut extrinsic = rotate_global(DQuat::IDENTITY, DVec3::Z, gamma).unwrap();
    extrinsic = rotate_global(extrinsic, DVec3::Y, beta).unwrap();
    extrinsic = rotate_global(extrinsic, DVec3::X, alpha).unwrap();
    assert_close!(extrinsic, right, TIGHT);
}

#[test]
fn slerp_halfway_between_identity_and_a_quarter_turn_is_an_eighth_turn() {
    let quarter = quat_from_axis_angle(DVec3::Z, FRAC_PI_2).unwrap();
    let eighth = quat_from_axis_angle(DVec3::Z, FRAC_PI_2 / 2.0).unwrap();
    assert_close!(slerp(DQuat::IDENTITY, quarter, 0.5), eighth, TIGHT);
    // The long way round turns the other way: by −(2π − π/2)/2 at the halfway point.
    let long_half = quat_from_axis_angle(DVec3::Z, -(2.0 * PI - FRAC_PI_2) / 2.0).unwrap();
    assert_same_rotation!(slerp_long(DQuat::IDENTITY, quarter, 0.5), long_half, TIGHT);
}

// --- Identities, for random rotations ---

fn unit_vector() -> impl Strategy<Value = DVec3> {
    (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64)
        .prop_filter("not too short", |(x, y, z)| DVec3::new(*x, *y, *z).length() > 1e-3)
        .prop_map(|(x, y, z)| DVec3::new(x, y, z).normalize())
}

fn vector() -> impl Strategy<Value = DVec3> {
    (-10.0..10.0f64, -10.0..10.0f64, -10.0..10.0f64).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

fn angle() -> impl Strategy<Value = f64> {
    -2.0 * PI..2.0 * PI
}

fn rotation() -> impl Strategy<Value = DQuat> {
    (unit_vector(), angle()).prop_map(|(axis, angle)| quat_from_axis_angle(axis, angle).unwrap())
}

proptest! {
    #[test]
    fn the_sandwich_preserves_length(q in rotation(), v in vector()) {
        assert_close!(sandwich(q, v).length(), v.length(), 1e-9);
    }

    #[test]
    fn the_sandwich_is_the_rodrigues_formula_and_the_rotation_matrix(axis in unit_vector(), theta in angle(), v in vector()) {
        let q = quat_from_axis_angle(axis, theta).unwrap();
        let by_sandwich = sandwich(q, v);
        assert_close!(by_sandwich, rodrigues(axis, theta, v), 1e-9);
        assert_close!(by_sandwich, DMat3::from_axis_angle(axis, theta) * v, 1e-9);
        assert_close!(by_sandwich, q.mul_vec3(v), 1e-9);
    }

    #[test]
    fn the_half_angle_turns_by_the_whole_angle(axis in unit_vector(), alpha in angle(), v in vector()) {
        // q = cos α + û sin α turns by 2α.
        let (sin, cos) = alpha.sin_cos();
        let q = DQuat::from_xyzw(axis.x * sin, axis.y * sin, axis.z * sin, cos);
        assert_close!(sandwich(q, v), rodrigues(axis, 2.0 * alpha, v), 1e-9);
    }

    #[test]
    fn composition_is_the_left_product(q1 in rotation(), q2 in rotation(), v in vector()) {
        // q2 (q1 v q1⁻¹) q2⁻¹ = (q2 q1) v (q2 q1)⁻¹
        assert_close!(sandwich(q2, sandwich(q1, v)), sandwich(q2 * q1, v), 1e-9);
        // and matches the product of the rotation matrices, in the same order.
        assert_close!(sandwich(q2 * q1, v), DMat3::from_quat(q2) * DMat3::from_quat(q1) * v, 1e-9);
    }

    #[test]
    fn mapped_axis_left_multiplication_equals_naive_right_multiplication(state in rotation(), axis in unit_vector(), theta in angle()) {
        let mapped = rotate_local(state, axis, theta).unwrap();
        let naive = rotate_local_right(state, axis, theta).unwrap();
        assert_close!(mapped, naive, 1e-12);
    }

    #[test]
    fn a_global_rotation_turns_the_body_as_the_matrix_does(state in rotation(), axis in unit_vector(), theta in angle(), v in vector()) {
        let turned = rotate_global(state, axis, theta).unwrap();
        let matrix = DMat3::from_axis_angle(axis, theta) * DMat3::from_quat(state);
        assert_close!(local_to_world(turned, v), matrix * v, 1e-9);
    }

    #[test]
    fn any_nonzero_quaternion_rotates_by_its_direction(q in rotation(), scale in 0.01..100.0f64, v in vector()) {
        // The sandwich uses q⁻¹ = q*/|q|², so the length of q cancels.
        assert_close!(sandwich(q * scale, v), sandwich(q, v), 1e-9);
        assert_close!(q * scale * quatlesson::math::inverse(q * scale), DQuat::IDENTITY, 1e-12);
    }

    #[test]
    fn q_and_minus_q_are_the_same_rotation(q in rotation(), v in vector()) {
        assert_close!(sandwich(q, v), sandwich(-q, v), 1e-12);
        assert_close!(rotation_angle_between(q, -q), 0.0, 1e-6);
    }

    #[test]
    fn slerp_starts_and_ends_at_its_endpoints(a in rotation(), b in rotation()) {
        assert_close!(slerp(a, b, 0.0), a, 1e-12);
        assert_same_rotation!(slerp(a, b, 1.0), b, 1e-9);
    }

    #[test]
    fn slerp_turns_at_constant_angular_speed(a in rotation(), b in rotation(), t in 0.0..1.0f64) {
        let total = rotation_angle_between(a, b);
        prop_assume!(total > 1e-3);
        let q = slerp(a, b, t);
        assert_close!(q.length(), 1.0, 1e-12);
        assert_close!(rotation_angle_between(a, q), t * total, 1e-6);
        assert_close!(rotation_angle_between(q, b), (1.0 - t) * total, 1e-6);
        // It takes the shortest arc, at most half a turn.
        prop_assert!(total <= PI + 1e-12);
    }

    #[test]
    fn slerp_agrees_with_glam(a in rotation(), b in rotation(), t in 0.0..1.0f64) {
        assert_same_rotation!(slerp(a, b, t), a.slerp(b, t), 1e-6);
    }
}

// --- Euler angles, interpolation, the exponential, drift ---

mod more {
    use super::*;
    use quatlesson::math::euler::{self, Order, SEQUENCES, Sequence};
    use quatlesson::math::{drift, exp, lerp, nearer, nlerp, same_rotation};

    fn sequence() -> impl Strategy<Value = Sequence> {
        (0..SEQUENCES.len()).prop_map(|i| Sequence::parse(SEQUENCES[i]).unwrap())
    }

    fn turn(axis: usize, angle: f64) -> DQuat {
        quat_from_axis_angle(quatlesson::math::BODY_AXES[axis], angle).unwrap()
    }

    proptest! {
        #[test]
        fn euler_sequences_are_products_of_single_axis_turns(s in sequence(), a in angle(), b in angle(), c in angle()) {
            let [i, j, k] = s.0;
            let intrinsic = euler::to_quat(Order::Intrinsic, s, [a, b, c]);
            let extrinsic = euler::to_quat(Order::Extrinsic, s, [a, b, c]);
            assert_close!(intrinsic, turn(i, a) * turn(j, b) * turn(k, c), 1e-12);
            assert_close!(extrinsic, turn(k, c) * turn(j, b) * turn(i, a), 1e-12);
            // … and agree with the rotation matrices multiplied in the same order.
            let v = DVec3::new(0.3, -1.2, 2.0);
            assert_close!(sandwich(intrinsic, v), euler::to_matrix(Order::Intrinsic, s, [a, b, c]) * v, 1e-9);
            assert_close!(sandwich(extrinsic, v), euler::to_matrix(Order::Extrinsic, s, [a, b, c]) * v, 1e-9);
        }

        #[test]
        fn intrinsic_is_extrinsic_reversed_with_the_same_angles(s in sequence(), a in angle(), b in angle(), c in angle()) {
            let [i, j, k] = s.0;
            let reversed = Sequence([k, j, i]);
            assert_close!(
                euler::to_quat(Order::Intrinsic, s, [a, b, c]),
                euler::to_quat(Order::Extrinsic, reversed, [c, b, a]),
                1e-12
            );
        }

        #[test]
        fn intrinsic_turns_by_mapped_axes_equal_the_formula(s in sequence(), a in angle(), b in angle(), c in angle()) {
            // The note's method: map each local axis through the current state, left-multiply.
            let mut state = DQuat::IDENTITY;
            for (&axis, &theta) in s.0.iter().zip(&[a, b, c]) {
                state = rotate_local(state, quatlesson::math::BODY_AXES[axis], theta).unwrap();
            }
            assert_close!(state, euler::to_quat(Order::Intrinsic, s, [a, b, c]), 1e-12);
        }

        #[test]
        fn euler_angles_round_trip(s in sequence(), q in rotation()) {
            for order in [Order::Intrinsic, Order::Extrinsic] {
                let angles = euler::from_quat(order, s, q);
                assert_same_rotation!(euler::to_quat(order, s, angles), q, 1e-9);
            }
        }

        #[test]
        fn nlerp_stays_on_the_slerp_arc_but_not_at_its_speed(a in rotation(), b in rotation(), t in 0.05..0.45f64) {
            let b = nearer(a, b);
            let total = rotation_angle_between(a, b);
            prop_assume!(total > 0.5);
            let n = nlerp(a, b, t);
            assert_close!(n.length(), 1.0, 1e-12);
            // On the great arc: the angles to either end add up to the whole.
            assert_close!(rotation_angle_between(a, n) + rotation_angle_between(n, b), total, 1e-9);
            // Slower than SLERP in the first half.
            prop_assert!(rotation_angle_between(a, n) < t * total);
            // Plain LERP is inside the unit sphere.
            prop_assert!(lerp(a, b, t).length() < 1.0);
        }

        #[test]
        fn the_exponential_is_the_notes_euler_formula(u in unit_vector(), theta in angle()) {
            let e = exp(quatlesson::math::pure(u * theta));
            let expected = quatlesson::math::pure(u * theta.sin()) + DQuat::from_xyzw(0.0, 0.0, 0.0, theta.cos());
            assert_close!(e, expected, 1e-12);
            assert_close!(exp(quatlesson::math::pure(u * theta / 2.0)), quat_from_axis_angle(u, theta).unwrap(), 1e-12);
        }
    }

    #[test]
    fn drift_renormalised_stays_unit_and_the_reference_is_one_rotation() {
        let axis = DVec3::new(1.0, 2.0, 3.0).normalize();
        let samples = drift::simulate(axis, 0.01_f64.to_radians(), 50_000, 10_000).unwrap();
        let last = samples.last().unwrap();
        assert!(last.quat_norm_fixed < 1e-6 && last.matrix_orthogonality_fixed < 1e-6, "{last:?}");
        assert!(last.quat_norm > last.quat_norm_fixed);
        assert!(last.matrix_orthogonality > last.matrix_orthogonality_fixed);
        assert!(same_rotation(last.reference, quat_from_axis_angle(axis, 500_f64.to_radians()).unwrap(), 1e-9));
        // The errors only grow, sample after sample, without renormalising.
        let norms: Vec<f64> = samples.iter().map(|s| s.quat_norm).collect();
        assert!(norms.first() < norms.last());
    }

    #[test]
    fn the_long_way_from_an_orientation_to_itself_is_a_full_turn() {
        let q = quat_from_axis_angle(DVec3::new(1.0, 2.0, 3.0), 0.4).unwrap();
        let halfway = slerp_long(q, q, 0.5);
        assert_close!(halfway.length(), 1.0, 1e-12);
        assert_close!(rotation_angle_between(q, halfway), std::f64::consts::PI, 1e-9);
        assert_close!(slerp_long(q, q, 1.0), -q, 1e-12);
    }

    #[test]
    fn tiny_rotation_angles_are_not_rounded_to_zero() {
        let q = quat_from_axis_angle(DVec3::Z, 1e-7).unwrap();
        assert_close!(rotation_angle_between(DQuat::IDENTITY, q), 1e-7, 1e-15);
        // A rounding error away from unit length is no reason to lose the angle.
        assert_close!(rotation_angle_between(DQuat::IDENTITY * (1.0 + 1e-12), q), 1e-7, 1e-12);
    }
}
