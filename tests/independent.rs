//! Every function of the lesson language against an independent implementation, nalgebra, and
//! through the language itself: a lesson is written with the inputs, evaluated, and its values
//! read back from `values --json`, so the parser, the evaluator and the JSON are covered too.
//! Where nalgebra has no equivalent, the identity that defines the function is tested instead.

use glam::{DQuat, DVec3};
use nalgebra::{Quaternion, Unit, UnitQuaternion, Vector3};
use proptest::prelude::*;
use quatlesson::math::euler::{Order, SEQUENCES, Sequence};
use quatlesson::source::Source;

use crate::support::{code, folder_with, quatlesson, stderr};

/// The values of a lesson's last step, as `values --json` writes them.
fn values(text: &str) -> serde_json::Value {
    let lesson = quatlesson::compile(&Source::new("generated.lesson", text)).unwrap_or_else(|e| panic!("{e}\n{text}"));
    let json: serde_json::Value = serde_json::from_str(&quatlesson::output::values::json(&lesson)).unwrap();
    json["steps"].as_array().unwrap().last().unwrap()["values"].clone()
}

/// A value's components, as the JSON writes them: a number, `{"rad": …}`, `{x, y, z}`,
/// `{w, x, y, z}` or `{"rows": …}`.
fn components(value: &serde_json::Value) -> Vec<f64> {
    if let Some(x) = value.as_f64() {
        return vec![x];
    }
    if let Some(rad) = value.get("rad") {
        return rad
            .as_f64()
            .map_or_else(|| rad.as_array().unwrap().iter().map(|a| a.as_f64().unwrap()).collect(), |a| vec![a]);
    }
    if let Some(rows) = value.get("rows") {
        return rows
            .as_array()
            .unwrap()
            .iter()
            .flat_map(|r| r.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()))
            .collect();
    }
    let keys: &[&str] = if value.get("w").is_some() { &["w", "x", "y", "z"] } else { &["x", "y", "z"] };
    keys.iter().map(|k| value[k].as_f64().unwrap()).collect()
}

fn assert_components(name: &str, got: &[f64], expected: &[f64], tolerance: f64) {
    assert_eq!(got.len(), expected.len(), "{name}");
    let worst = got.iter().zip(expected).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    assert!(worst <= tolerance, "{name}: got {got:?}, nalgebra {expected:?} (off by {worst:e})");
}

fn wxyz(q: &Quaternion<f64>) -> Vec<f64> {
    vec![q.w, q.i, q.j, q.k]
}

/// A number as the lesson writes it, exactly.
fn n(x: f64) -> String {
    format!("{x:?}")
}

fn quat_text(q: &Quaternion<f64>) -> String {
    format!("({}, {}, {}, {})", n(q.w), n(q.i), n(q.j), n(q.k))
}

fn vec_text(v: &Vector3<f64>) -> String {
    format!("({}, {}, {})", n(v.x), n(v.y), n(v.z))
}

fn unit_quaternion() -> impl Strategy<Value = UnitQuaternion<f64>> {
    (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64)
        .prop_filter("not too short", |(w, x, y, z)| (w * w + x * x + y * y + z * z).sqrt() > 0.1)
        .prop_map(|(w, x, y, z)| UnitQuaternion::from_quaternion(Quaternion::new(w, x, y, z)))
}

fn quaternion() -> impl Strategy<Value = Quaternion<f64>> {
    (-2.0..2.0f64, -2.0..2.0f64, -2.0..2.0f64, -2.0..2.0f64)
        .prop_filter("not too short", |(w, x, y, z)| (w * w + x * x + y * y + z * z).sqrt() > 0.1)
        .prop_map(|(w, x, y, z)| Quaternion::new(w, x, y, z))
}

fn vector() -> impl Strategy<Value = Vector3<f64>> {
    (-3.0..3.0f64, -3.0..3.0f64, -3.0..3.0f64).prop_map(|(x, y, z)| Vector3::new(x, y, z))
}

fn axis() -> impl Strategy<Value = Vector3<f64>> {
    vector().prop_filter("has a direction", |v| v.norm() > 0.1)
}

/// `a`, or `−a` if that is nearer to `start`: what the language's interpolations head for.
fn nearer(start: &UnitQuaternion<f64>, a: &UnitQuaternion<f64>) -> Quaternion<f64> {
    if start.coords.dot(&a.coords) < 0.0 { -a.into_inner() } else { a.into_inner() }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn the_language_agrees_with_nalgebra(
        a in unit_quaternion(),
        b in unit_quaternion(),
        p in quaternion(),
        u in axis(),
        v in vector(),
        theta in -6.0..6.0f64,
        t in 0.0..1.0f64,
        euler in (-3.0..3.0f64, -1.5..1.5f64, -3.0..3.0f64),
    ) {
        let (alpha, beta, gamma) = euler;
        let text = format!(
            "let a = {a}\nlet b = {b}\nlet p = {p}\nlet u = {u}\nlet v = {v}\n\
             let r_q = q(u, {theta} rad)\nlet r_axis = axis(a)\nlet r_angle = angle(a)\nlet r_angle_to = angle(a, b)\n\
             let r_inv = inv(p)\nlet r_conj = conj(p)\nlet r_exp = exp(p)\nlet r_normalize = normalize(p)\nlet r_norm = norm(p)\n\
             let r_rotate = rotate(a, v)\nlet r_matrix = matrix(a)\nlet r_matrix_v = matrix(a) v\n\
             let r_slerp = slerp(a, b, {t})\nlet r_nlerp = nlerp(a, b, {t})\nlet r_lerp = lerp(a, b, {t})\n\
             let r_euler = euler(extrinsic, xyz, {alpha} rad, {beta} rad, {gamma} rad)\n\
             let r_euler_zyx = euler(intrinsic, zyx, {gamma} rad, {beta} rad, {alpha} rad)\n\
             let r_euler_angles = euler_angles(a, extrinsic, xyz)\n\
             let r_dot = dot(u, v)\nlet r_cross = cross(u, v)\nlet r_product = a b\n",
            a = quat_text(&a), b = quat_text(&b), p = quat_text(&p), u = vec_text(&u), v = vec_text(&v),
            theta = n(theta), t = n(t), alpha = n(alpha), beta = n(beta), gamma = n(gamma),
        );
        let got = values(&text);
        let check = |name: &str, expected: Vec<f64>, tolerance: f64| {
            assert_components(name, &components(&got[name]), &expected, tolerance);
        };
        let tight = 1e-12;
        check("r_q", wxyz(&UnitQuaternion::from_axis_angle(&Unit::new_normalize(u), theta)), tight);
        let (nalgebra_axis, nalgebra_angle) = a.axis_angle().unwrap();
        check("r_axis", nalgebra_axis.iter().copied().collect(), 1e-9);
        check("r_angle", vec![nalgebra_angle], 1e-12);
        check("r_angle_to", vec![a.angle_to(&b)], 1e-9);
        check("r_inv", wxyz(&p.try_inverse().unwrap()), tight);
        check("r_conj", wxyz(&p.conjugate()), tight);
        check("r_exp", wxyz(&p.exp()), 1e-9);
        check("r_normalize", wxyz(&p.normalize()), tight);
        check("r_norm", vec![p.norm()], tight);
        check("r_rotate", a.transform_vector(&v).iter().copied().collect(), 1e-12);
        let matrix = a.to_rotation_matrix();
        let rows: Vec<f64> = (0..3).flat_map(|r| (0..3).map(move |c| (r, c))).map(|(r, c)| matrix[(r, c)]).collect();
        check("r_matrix", rows, 1e-12);
        check("r_matrix_v", (matrix * v).iter().copied().collect(), 1e-12);
        check("r_slerp", wxyz(&a.slerp(&b, t)), 1e-9);
        let b_near = nearer(&a, &b);
        check("r_nlerp", wxyz(&a.into_inner().lerp(&b_near, t).normalize()), 1e-12);
        check("r_lerp", wxyz(&a.into_inner().lerp(&b_near, t)), 1e-12);
        let from_euler = UnitQuaternion::from_euler_angles(alpha, beta, gamma);
        check("r_euler", wxyz(&from_euler), 1e-12);
        check("r_euler_zyx", wxyz(&from_euler), 1e-12);
        let (roll, pitch, yaw) = a.euler_angles();
        check("r_euler_angles", vec![roll, pitch, yaw], 1e-9);
        check("r_dot", vec![u.dot(&v)], tight);
        check("r_cross", u.cross(&v).iter().copied().collect(), tight);
        check("r_product", wxyz(&(a.into_inner() * b.into_inner())), tight);
    }

    #[test]
    fn q_of_axis_and_angle_gives_the_rotation_back(a in unit_quaternion()) {
        let text = format!("let a = {}\nlet back = q(axis(a), angle(a))\nexpect back = a up to sign within 1e-12\n", quat_text(&a));
        values(&text);
    }

    #[test]
    fn slerp_is_the_exponential_of_a_part_of_the_relative_rotation(a in unit_quaternion(), b in unit_quaternion(), t in 0.0..1.0f64) {
        // slerp(a, b, t) = a exp(t log(a⁻¹ b)), with b on a's side of the sphere.
        let relative = a.into_inner().conjugate() * nearer(&a, &b);
        let expected = a.into_inner() * (relative.ln() * t).exp();
        let got = values(&format!("let r = slerp({}, {}, {})\n", quat_text(&a), quat_text(&b), n(t)));
        assert_components("slerp", &components(&got["r"]), &wxyz(&expected), 1e-9);
    }

    #[test]
    fn euler_angles_round_trip_in_every_convention_at_lock_and_near_it(
        first in -3.1..3.1f64,
        third in -3.1..3.1f64,
        away in -1.4..1.4f64,
        near in prop_oneof![Just(0.0), Just(1e-6), Just(-1e-6), Just(1e-9), Just(-1e-9)],
    ) {
        let lock = std::f64::consts::FRAC_PI_2;
        let mut text = String::new();
        for (s, sequence) in SEQUENCES.iter().enumerate() {
            let tait_bryan = Sequence::parse(sequence).unwrap().is_tait_bryan();
            let middles = if tait_bryan { [lock + near, -lock - near, away] } else { [near.abs(), std::f64::consts::PI - near.abs(), away.abs() + 0.1] };
            for order in ["extrinsic", "intrinsic"] {
                for (m, middle) in middles.iter().enumerate() {
                    let q = format!("euler({order}, {sequence}, {} rad, {} rad, {} rad)", n(first), n(*middle), n(third));
                    text.push_str(&format!(
                        "let q_{s}_{order}_{m} = {q}\nexpect euler({order}, {sequence}, euler_angles(q_{s}_{order}_{m}, {order}, {sequence})) = q_{s}_{order}_{m} up to sign within 1e-9\n"
                    ));
                }
            }
        }
        values(&text);
    }
}

#[test]
fn the_issue_s_gimbal_lock_case_round_trips() {
    let text = "let q0 = euler(intrinsic, xyz, -175.72deg, 90deg, -44.173deg)\n\
                let back = euler(intrinsic, xyz, euler_angles(q0, intrinsic, xyz))\n\
                expect back = q0 up to sign within 1e-12\n\
                expect euler_angles(q0, intrinsic, xyz) = (140.107deg, 90deg, 0deg) within 1e-9\n";
    values(text);
}

#[test]
fn axis_and_angle_agree_for_a_negative_scalar_part() {
    // The issue's case: angle(a) is the short way, 120°, and axis(a) is its axis.
    let text = "frame a = (-0.5, 0.5, 0.5, 0.5)\nexpect angle(a) = 120deg\n\
                expect q(axis(a), angle(a)) = a up to sign within 1e-15\n\
                expect axis(a) = (-1, -1, -1) / sqrt(3) within 1e-15\n";
    values(text);
    let (axis, angle) = quatlesson::math::axis_angle(DQuat::from_xyzw(0.5, 0.5, 0.5, -0.5)).unwrap();
    crate::assert_close!(axis, DVec3::splat(-1.0 / 3f64.sqrt()), 1e-15);
    crate::assert_close!(angle, 120f64.to_radians(), 1e-15);
}

#[test]
fn values_json_from_the_command_line_carries_the_same_numbers() {
    let lesson = "let r = rotate(q((1, 2, 3), 70deg), (0.3, -1, 2))\n";
    let dir = folder_with(&[("r.lesson", lesson)]);
    let output = quatlesson(dir.path(), &["values", "--json", "r.lesson"]);
    assert_eq!(code(&output), 0, "{}", stderr(&output));
    let json: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    let got = components(&json["steps"][0]["values"]["r"]);
    let rotation =
        UnitQuaternion::from_axis_angle(&Unit::new_normalize(Vector3::new(1.0, 2.0, 3.0)), 70f64.to_radians());
    let expected = rotation.transform_vector(&Vector3::new(0.3, -1.0, 2.0));
    assert_components("rotate", &got, &expected.iter().copied().collect::<Vec<_>>(), 1e-12);
}

#[test]
fn euler_angles_match_nalgebra_s_roll_pitch_yaw_where_it_has_one() {
    // nalgebra's one convention, roll-pitch-yaw, is extrinsic xyz; the others round trip above.
    let q = UnitQuaternion::from_euler_angles(0.3, -0.8, 2.9);
    let order = Order::Extrinsic;
    let sequence = Sequence::parse("xyz").unwrap();
    let angles = quatlesson::math::euler::from_quat(order, sequence, DQuat::from_xyzw(q.i, q.j, q.k, q.w));
    let (roll, pitch, yaw) = q.euler_angles();
    assert_components("euler_angles", &angles, &[roll, pitch, yaw], 1e-12);
}
