//! The claims of the course's narration that were false or misleading, each checked: the lesson
//! as it is now holds, and the same check fails on the old text (or on the old claim, written as
//! a check). So each check is seen to tell the claim from its opposite.

use quatlesson::source::Source;

/// The lesson `file` of the course, with each `(old, new)` replaced once (`old` must be there).
fn lesson_with(file: &str, edits: &[(&str, &str)]) -> String {
    let path = format!("{}/lessons/{file}", env!("CARGO_MANIFEST_DIR"));
    let mut text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    for (old, new) in edits {
        assert_eq!(text.matches(old).count(), 1, "{file}: `{old}` is not there once");
        text = text.replacen(old, new, 1);
    }
    text
}

/// The errors of a lesson's text, rendered; empty if it checks.
fn failures(file: &str, text: &str) -> String {
    match quatlesson::compile(&Source::new(file, text)) {
        Ok(_) => String::new(),
        Err(errors) => errors.render(false),
    }
}

/// `file` holds as it is, and fails with `expected` in the message once `edits` bring back the
/// old text or write the old claim as a check.
fn fails_on_the_old_claim(file: &str, edits: &[(&str, &str)], expected: &str) {
    assert_eq!(failures(file, &lesson_with(file, &[])), "", "{file} as it is");
    let failed = failures(file, &lesson_with(file, edits));
    assert!(failed.contains(expected), "{file}: expected `{expected}` in\n{failed}");
}

#[test]
fn lesson_16_s_exact_body_is_on_q_of_t_at_every_frame_not_only_at_its_end() {
    fails_on_the_old_claim(
        "16-imu-integration.lesson",
        &[(
            "follow exact with q(z, (a t) rad) * q(x, (b t) rad) for duration seconds in count steps",
            "rotate exact by q(z, (a duration) rad) * q(x, (b duration) rad) frames count",
        )],
        "expectation failed at frame 1 of step 1, t = 0.2 s: `exact` differs",
    );
}

#[test]
fn lesson_16_s_euler_error_does_not_add_up_step_after_step() {
    // The old text: the error "adds up step after step".
    fails_on_the_old_claim(
        "16-imu-integration.lesson",
        &[("expect count shortfall < by_euler_error", "expect by_euler_error increasing throughout")],
        "`by_euler_error` is not increasing",
    );
}

#[test]
fn lesson_16_s_exponential_step_is_not_exact_here() {
    // The old title: "The exponential step turns exactly".
    fails_on_the_old_claim(
        "16-imu-integration.lesson",
        &[("expect by_exponential_error < by_euler_error / 10", "expect by_exponential_error = 0deg within 1e-6deg")],
        "`by_exponential_error` differs",
    );
}

#[test]
fn lesson_13_s_matrix_error_grows_while_the_quaternion_s_wanders() {
    // The same check of growth, on the quaternion's degrees, fails: they wander.
    fails_on_the_old_claim(
        "13-drift-and-renormalisation.lesson",
        &[(
            "expect spin_matrix_reference_error increasing within 1e-4 throughout",
            "expect spin_quat_reference_angle increasing within 0.00005deg throughout",
        )],
        "`spin_quat_reference_angle` is not increasing",
    );
}

#[test]
fn lesson_13_s_drift_is_mostly_the_rounding_of_the_small_turn() {
    // Without the rounding of g, the repeated turn predicts no stretch at all.
    fails_on_the_old_claim(
        "13-drift-and-renormalisation.lesson",
        &[("expect (norm(f32(q((1, 2, 3), 0.01deg)))^100000 - 1)", "expect (norm(q((1, 2, 3), 0.01deg))^100000 - 1)")],
        "expectation failed",
    );
}

#[test]
fn lesson_13_s_renormalised_errors_are_bounds_at_every_sample_not_their_last_values() {
    // The old text: "0 for the quaternion and 1.4e-7 for the matrix".
    fails_on_the_old_claim(
        "13-drift-and-renormalisation.lesson",
        &[("expect spin_quat_fixed_error < 1.5e-7 throughout", "expect spin_quat_fixed_error < 1e-12 throughout")],
        "expectation failed at frame",
    );
    fails_on_the_old_claim(
        "13-drift-and-renormalisation.lesson",
        &[("expect spin_matrix_fixed_error < 4.5e-7 throughout", "expect spin_matrix_fixed_error < 1.5e-7 throughout")],
        "expectation failed at frame",
    );
}

#[test]
fn lesson_13_s_renormalised_quaternion_is_far_from_a_little_farther() {
    // The old text: "no closer, here even a little farther".
    fails_on_the_old_claim(
        "13-drift-and-renormalisation.lesson",
        &[(
            "expect spin_quat_fixed_reference_angle > spin_quat_reference_angle\n",
            "expect spin_quat_fixed_reference_angle < 1.5 spin_quat_reference_angle\n",
        )],
        "does not hold",
    );
}

#[test]
fn lesson_12_s_yaw_and_roll_turn_opposite_ways_at_the_lock() {
    // The old text: "yaw and roll do the same thing".
    fails_on_the_old_claim(
        "12-gimbal-lock.lesson",
        &[(
            "expect euler(intrinsic, zyx, 5deg, 90deg, 0deg) = euler(intrinsic, zyx, 0deg, 90deg, -5deg) up to sign",
            "expect euler(intrinsic, zyx, 5deg, 90deg, 0deg) = euler(intrinsic, zyx, 0deg, 90deg, 5deg) up to sign",
        )],
        "differs from the expected value",
    );
}

#[test]
fn lesson_12_s_first_bodies_are_not_the_upper_row() {
    // The old text: a, b and c are "the upper row"; the row the lesson later calls the top is higher.
    fails_on_the_old_claim(
        "12-gimbal-lock.lesson",
        &[("expect apart < 45deg", "expect apart < 45deg\nexpect position(a).z > position(near_start).z")],
        "does not hold",
    );
}

#[test]
fn lesson_08_s_extrinsic_sequence_reads_backwards_with_the_angles_reversed_too() {
    // The old text: "read backwards with the same angles".
    fails_on_the_old_claim(
        "08-euler-angles.lesson",
        &[(
            "expect int_xyx = euler(extrinsic, xyx, gamma, beta, alpha)",
            "expect int_xyx = euler(extrinsic, xyx, alpha, beta, gamma)",
        )],
        "`int_xyx` differs",
    );
}

#[test]
fn lesson_09_s_right_product_takes_a_world_axis_written_in_body_coordinates() {
    // The old text: the right product "only works for the body's own axes".
    fails_on_the_old_claim(
        "09-local-axis-as-global.lesson",
        &[(
            "expect q_before q(rotate(inv(q_before), x), theta) = q(x, theta) q_before",
            "expect angle(q_before q(rotate(inv(q_before), x), theta), q(x, theta) q_before) > 1e-6deg",
        )],
        "does not hold",
    );
}

#[test]
fn the_claims_about_motions_hold_at_every_frame_and_fail_when_the_motion_breaks_them() {
    // Lesson 11: NLERP on SLERP's arc at every frame; with LERP's road (Euler angles) it is not.
    fails_on_the_old_claim(
        "11-slerp-and-what-it-beats.lesson",
        &[(
            "expect angle(by_nlerp, slerp(start, goal, angle(start, by_nlerp) / total)) = 0deg within 1e-9deg throughout",
            "expect angle(by_euler, slerp(start, goal, angle(start, by_euler) / total)) = 0deg within 1e-9deg throughout",
        )],
        "expectation failed at frame",
    );
    // Lesson 10: parallel all the way; turned by r_A in B too, it is not.
    fails_on_the_old_claim(
        "10-change-of-basis.lesson",
        &[("rotate p_B by r_B frames 45", "rotate p_B by r_A frames 45")],
        "expectation failed",
    );
}
