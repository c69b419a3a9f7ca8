//! Every function of the lesson language against an independent implementation, nalgebra, and
//! through the language itself: a lesson is written with the inputs, evaluated, and its values
//! read back from `values --json`, so the parser, the evaluator and the JSON are covered too.
//! Where nalgebra has no equivalent, the identity that defines the function is tested instead.

use glam::{DQuat, DVec3};
use nalgebra::{
    Isometry3, Matrix3, Matrix4, Point3, Quaternion, Rotation3, SymmetricEigen, Translation3, Unit, UnitQuaternion,
    Vector3, Vector4,
};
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
/// `{w, x, y, z}`, `{"rows": …}` or a pose's `{orientation, position}` (its seven, in that order).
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
    if let (Some(orientation), Some(position)) = (value.get("orientation"), value.get("position")) {
        return [components(orientation), components(position)].concat();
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
    fn least_angle_is_the_nearest_pair_s_angle_and_f32_rounds_as_rust_does(
        qs in prop::collection::vec(unit_quaternion(), 2..8),
        p in quaternion(),
        v in vector(),
    ) {
        let list: Vec<String> = qs.iter().map(|q| quat_text(q)).collect();
        let text = format!(
            "let r_least = least_angle({})\nlet r_f32_q = f32({})\nlet r_f32_v = f32({})\nlet r_f32_x = f32({})\n",
            list.join(", "), quat_text(&p), vec_text(&v), n(p.w),
        );
        let got = values(&text);
        let nearest = (0..qs.len())
            .flat_map(|i| (i + 1..qs.len()).map(move |j| (i, j)))
            .map(|(i, j)| qs[i].angle_to(&qs[j]))
            .fold(f64::INFINITY, f64::min);
        assert_components("r_least", &components(&got["r_least"]), &[nearest], 1e-9);
        let single = |x: f64| f64::from(x as f32);
        // To the digits the JSON keeps, far below f32's rounding (about 1e-7).
        assert_components("r_f32_q", &components(&got["r_f32_q"]), &wxyz(&p).into_iter().map(single).collect::<Vec<_>>(), 1e-15);
        assert_components("r_f32_v", &components(&got["r_f32_v"]), &v.iter().copied().map(single).collect::<Vec<_>>(), 1e-15);
        assert_components("r_f32_x", &components(&got["r_f32_x"]), &[single(p.w)], 1e-15);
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

/// An isometry's seven components as a pose's: `w, x, y, z` of its rotation, then its translation.
fn pose_components(iso: &Isometry3<f64>) -> Vec<f64> {
    let q = iso.rotation.into_inner();
    vec![q.w, q.i, q.j, q.k, iso.translation.x, iso.translation.y, iso.translation.z]
}

/// `q` or `−q`, whichever has `w ≥ 0`: the sign `quat(M)` and `mean` choose.
fn with_w_positive(q: Quaternion<f64>) -> Vec<f64> {
    wxyz(&if q.w < 0.0 { -q } else { q })
}

fn matrix_text(m: &Matrix3<f64>) -> String {
    let column = |c: usize| format!("({}, {}, {})", n(m[(0, c)]), n(m[(1, c)]), n(m[(2, c)]));
    format!("columns({}, {}, {})", column(0), column(1), column(2))
}

fn rows_of(m: &Matrix3<f64>) -> Vec<f64> {
    (0..3).flat_map(|r| (0..3).map(move |c| m[(r, c)])).collect()
}

fn rows_of_4(m: &Matrix4<f64>) -> Vec<f64> {
    (0..4).flat_map(|r| (0..4).map(move |c| m[(r, c)])).collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(150))]

    /// Poses and frame chains, matrices, logarithms and powers, rotation vectors and means,
    /// through the language, against nalgebra's Isometry3, Rotation3, Quaternion::ln, powf,
    /// scaled_axis and SymmetricEigen.
    #[test]
    fn poses_matrices_logs_and_means_agree_with_nalgebra(
        a in unit_quaternion(),
        b in unit_quaternion(),
        c in unit_quaternion(),
        p in quaternion(),
        p1 in vector(),
        p2 in vector(),
        p3 in vector(),
        v in vector(),
        m in (vector(), vector(), vector()),
        weights in (0.1..3.0f64, 0.1..3.0f64, 0.1..3.0f64),
        t in -3.0..3.0f64,
        near_half_turn in axis(),
    ) {
        let (w1, w2, w3) = weights;
        // A general matrix, for the arithmetic of matrices.
        let general = Matrix3::from_columns(&[m.0, m.1, m.2]);
        // A rotation a hair from a half turn, where the trace alone loses its digits.
        let half = UnitQuaternion::from_axis_angle(&Unit::new_normalize(near_half_turn), std::f64::consts::PI - 1e-7);
        let text = format!(
            "frame shoulder = {a} at {p1}\nframe elbow in shoulder = {b} at {p2}\nframe tool in elbow = {c} at {p3}\n\
             let r_world_pose = world_pose(tool)\nlet r_world_orientation = world_orientation(tool)\n\
             let r_world_position = world_position(tool)\nlet r_carry = carry(tool, {v})\n\
             let r_compose = pose({a}, {p1}) * pose({b}, {p2})\nlet r_inverse = inv(pose({a}, {p1}))\n\
             let r_position = position(elbow)\nlet r_pose = pose(elbow)\n\
             let r_quat = quat(matrix({a}))\nlet r_quat_half = quat({half_m})\n\
             let r_columns = {general}\nlet r_rows = rows({r0}, {r1}, {r2})\n\
             let r_transpose = transpose({general})\nlet r_det = det({general})\nlet r_entry = entry({general}, 2, 3)\n\
             let r_log = log({p})\nlet r_pow = align({a}, (1, 0, 0, 0))^{t}\nlet r_rotvec = rotvec({a})\n\
             let r_from_rotvec = from_rotvec({v})\n\
             let r_mean = weighted_mean({w1}, {a}, {w2}, -{b}, {w3}, {c})\nlet r_mean_plain = mean({a}, {b}, -{c})\n\
             let r_w = {a}.w\nlet r_vz = {v}.z\nlet r_pose_position_y = world_pose(tool).position.y\n\
             let r_m4 = matrix4(pose({a}, {p1}))\nlet r_m4_q = matrix4({b})\n\
             let r_m4_compose = matrix4(pose({a}, {p1})) * matrix4(pose({b}, {p2}))\n\
             let r_m4_point = matrix4(pose({a}, {p1})) * {v}\nlet r_m4_entry = entry(matrix4(pose({a}, {p1})), 2, 4)\n",
            a = quat_text(&a), b = quat_text(&b), c = quat_text(&c), p = quat_text(&p),
            p1 = vec_text(&p1), p2 = vec_text(&p2), p3 = vec_text(&p3), v = vec_text(&v),
            half_m = matrix_text(half.to_rotation_matrix().matrix()), general = matrix_text(&general),
            r0 = vec_text(&general.row(0).transpose()), r1 = vec_text(&general.row(1).transpose()),
            r2 = vec_text(&general.row(2).transpose()),
            t = n(t), w1 = n(w1), w2 = n(w2), w3 = n(w3),
        );
        let got = values(&text);
        let check = |name: &str, expected: Vec<f64>, tolerance: f64| {
            assert_components(name, &components(&got[name]), &expected, tolerance);
        };
        // serde_json reads a number back to within a unit in the last place.
        let exact = 1e-15;
        let iso = |q: &UnitQuaternion<f64>, p: &Vector3<f64>| Isometry3::from_parts(Translation3::from(*p), *q);
        let (s_iso, e_iso, t_iso) = (iso(&a, &p1), iso(&b, &p2), iso(&c, &p3));
        let chain = s_iso * e_iso * t_iso;
        check("r_world_pose", pose_components(&chain), 1e-12);
        check("r_world_orientation", wxyz(&chain.rotation.into_inner()), 1e-12);
        check("r_world_position", chain.translation.vector.iter().copied().collect(), 1e-12);
        check("r_carry", chain.transform_point(&Point3::from(v)).coords.iter().copied().collect(), 1e-12);
        check("r_compose", pose_components(&(s_iso * e_iso)), 1e-12);
        check("r_inverse", pose_components(&s_iso.inverse()), 1e-12);
        check("r_position", p2.iter().copied().collect(), exact);
        check("r_pose", pose_components(&e_iso), exact);

        let from_matrix = |r: &UnitQuaternion<f64>| {
            UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(*r.to_rotation_matrix().matrix()))
        };
        check("r_quat", with_w_positive(from_matrix(&a).into_inner()), 1e-12);
        check("r_quat_half", with_w_positive(from_matrix(&half).into_inner()), 1e-9);
        check("r_columns", rows_of(&general), exact);
        check("r_rows", rows_of(&general), exact);
        check("r_transpose", rows_of(&general.transpose()), exact);
        check("r_det", vec![general.determinant()], 1e-12);
        check("r_entry", vec![general[(1, 2)]], exact);

        check("r_log", wxyz(&p.ln()), 1e-12);
        let aligned = if a.w < 0.0 { UnitQuaternion::new_unchecked(-a.into_inner()) } else { a };
        check("r_pow", wxyz(&aligned.powf(t).into_inner()), 1e-9);
        check("r_rotvec", a.scaled_axis().iter().copied().collect(), 1e-9);
        check("r_from_rotvec", wxyz(&UnitQuaternion::from_scaled_axis(v).into_inner()), 1e-12);

        // Markley: the top eigenvector of Σ wᵢ qᵢ qᵢᵀ, whatever the signs.
        let markley = |weighted: &[(f64, &UnitQuaternion<f64>)]| {
            let sum: Matrix4<f64> = weighted.iter().map(|(w, q)| {
                let v = Vector4::new(q.w, q.i, q.j, q.k);
                v * v.transpose() * *w
            }).sum();
            let eigen = SymmetricEigen::new(sum);
            let top = eigen.eigenvalues.imax();
            let e = eigen.eigenvectors.column(top);
            with_w_positive(Quaternion::new(e[0], e[1], e[2], e[3]))
        };
        check("r_mean", markley(&[(w1, &a), (w2, &b), (w3, &c)]), 1e-9);
        check("r_mean_plain", markley(&[(1.0, &a), (1.0, &b), (1.0, &c)]), 1e-9);

        check("r_w", vec![a.w], exact);
        check("r_vz", vec![v.z], exact);
        check("r_pose_position_y", vec![chain.translation.y], 1e-12);

        // 4×4 homogeneous matrices, against Isometry3::to_homogeneous.
        check("r_m4", rows_of_4(&s_iso.to_homogeneous()), 1e-12);
        check("r_m4_q", rows_of_4(&b.to_homogeneous()), 1e-12);
        check("r_m4_compose", rows_of_4(&(s_iso * e_iso).to_homogeneous()), 1e-12);
        check("r_m4_point", s_iso.transform_point(&Point3::from(v)).coords.iter().copied().collect(), 1e-12);
        check("r_m4_entry", vec![p1.y], 1e-12);
    }

    /// The same, in Rust, at the math module the language evaluates with.
    #[test]
    fn the_math_of_poses_logs_and_means_agrees_with_nalgebra(
        a in unit_quaternion(),
        b in unit_quaternion(),
        p1 in vector(),
        p2 in vector(),
        v in vector(),
        t in -3.0..3.0f64,
    ) {
        use quatlesson::math::{self, pose::Pose};
        let glam = |q: &UnitQuaternion<f64>| DQuat::from_xyzw(q.i, q.j, q.k, q.w);
        let dvec = |v: &Vector3<f64>| DVec3::new(v.x, v.y, v.z);
        let quat_parts = |q: DQuat| vec![q.w, q.x, q.y, q.z];
        let pose_parts = |pose: Pose| [quat_parts(pose.q), pose.p.to_array().to_vec()].concat();
        let (pa, pb) = (Pose { q: glam(&a), p: dvec(&p1) }, Pose { q: glam(&b), p: dvec(&p2) });
        let (ia, ib) = (Isometry3::from_parts(Translation3::from(p1), a), Isometry3::from_parts(Translation3::from(p2), b));
        assert_components("then", &pose_parts(pa.then(pb)), &pose_components(&(ia * ib)), 1e-12);
        assert_components("inverse", &pose_parts(pa.inverse()), &pose_components(&ia.inverse()), 1e-12);
        assert_components("carry", &pa.carry(dvec(&v)).to_array(), ia.transform_point(&Point3::from(v)).coords.as_slice(), 1e-12);
        let matrix = glam::DMat3::from_quat(glam(&a));
        let back = math::matrix::quat_from_matrix(matrix).unwrap();
        assert_components("quat(M)", &quat_parts(back), &with_w_positive(a.into_inner()), 1e-12);
        assert_components("log", &quat_parts(math::logs::log(glam(&a))), &wxyz(&a.into_inner().ln()), 1e-12);
        let aligned = if a.w < 0.0 { UnitQuaternion::new_unchecked(-a.into_inner()) } else { a };
        assert_components("pow", &quat_parts(math::logs::pow(glam(&aligned), t)), &wxyz(&aligned.powf(t).into_inner()), 1e-9);
        assert_components("rotvec", &math::logs::rotvec(glam(&a)).to_array(), a.scaled_axis().as_slice(), 1e-9);
        let from = math::logs::from_rotvec(dvec(&v));
        assert_components("from_rotvec", &quat_parts(from), &wxyz(&UnitQuaternion::from_scaled_axis(v).into_inner()), 1e-12);
        let sum = [a, b].iter().map(|q| { let c = Vector4::new(q.w, q.i, q.j, q.k); c * c.transpose() }).sum::<Matrix4<f64>>();
        let mut array = [[0.0; 4]; 4];
        for (r, row) in array.iter_mut().enumerate() {
            for (c, x) in row.iter_mut().enumerate() {
                *x = sum[(r, c)];
            }
        }
        let (mut ours, mut theirs) = (math::mean::symmetric_eigen(array).0.to_vec(), SymmetricEigen::new(sum).eigenvalues.as_slice().to_vec());
        ours.sort_by(f64::total_cmp);
        theirs.sort_by(f64::total_cmp);
        assert_components("eigenvalues", &ours, &theirs, 1e-12);
    }
}

#[test]
fn a_matrix_that_is_not_a_rotation_has_no_quaternion() {
    use quatlesson::math::matrix::quat_from_matrix;
    let skewed = glam::DMat3::from_cols(DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Z);
    let mirror = glam::DMat3::from_cols(DVec3::X, DVec3::Y, -DVec3::Z);
    let scaled = glam::DMat3::from_diagonal(DVec3::splat(1.001));
    for m in [skewed, mirror, scaled] {
        assert_eq!(quat_from_matrix(m), None, "{m}");
        // nalgebra agrees that none of these is a rotation: it is not orthonormal with det 1.
        let n = Matrix3::from_column_slice(&m.to_cols_array());
        assert!((n.transpose() * n - Matrix3::identity()).abs().max() > 1e-6 || (n.determinant() - 1.0).abs() > 1e-6);
    }
}

/// `integrate`, every method in body and world axes, with an ω that turns as it goes, against
/// the same steps taken with nalgebra's quaternions; and its error against the exact answer.
#[test]
fn integrating_an_angular_velocity_agrees_with_nalgebra_step_by_step() {
    let (a, b, seconds, steps) = (1.5, 0.8, 4.0, 20);
    let omega = |t: f64| Vector3::new(b, a * (b * t).sin(), a * (b * t).cos());
    let exact = |t: f64| {
        UnitQuaternion::from_axis_angle(&Vector3::z_axis(), a * t)
            * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), b * t)
    };
    for axes in ["body", "world"] {
        let mut text = String::new();
        for method in ["euler", "renormalised", "exponential"] {
            text.push_str(&format!(
                "frame by_{method}\nintegrate by_{method} with (0.8, 1.5 sin(0.8 t), 1.5 cos(0.8 t)) in {axes} by {method} \
                 for 4 seconds in 20 steps against q(z, (1.5 t) rad) * q(x, (0.8 t) rad)\n"
            ));
        }
        let lesson = quatlesson::compile(&Source::new("integrate.lesson", &text)).unwrap_or_else(|e| panic!("{e}"));
        let json: serde_json::Value = serde_json::from_str(&quatlesson::output::values::json(&lesson)).unwrap();
        let last = json["steps"].as_array().unwrap().last().unwrap().clone();
        let dt = seconds / f64::from(steps);
        for method in ["euler", "renormalised", "exponential"] {
            let mut q = Quaternion::identity();
            for k in 0..steps {
                let t = f64::from(k) * dt;
                let sampled = if method == "exponential" { t + dt / 2.0 } else { t };
                let w = Quaternion::from_imag(omega(sampled));
                q = match (method, axes) {
                    ("exponential", "body") => q * (w * (dt / 2.0)).exp(),
                    ("exponential", _) => (w * (dt / 2.0)).exp() * q,
                    (_, "body") => q + q * w * (dt / 2.0),
                    _ => q + w * q * (dt / 2.0),
                };
                if method == "renormalised" {
                    q = q.normalize();
                }
            }
            let name = format!("by_{method}");
            assert_components(&format!("{axes} {method}"), &components(&last["frames"][&name]), &wxyz(&q), 1e-12);
            let error = UnitQuaternion::from_quaternion(q).angle_to(&exact(seconds));
            let reported = components(&last["values"][&format!("{name}_error")])[0];
            if axes == "body" {
                assert!((reported - error).abs() < 1e-9, "{axes} {method}: error {reported} against {error}");
            }
        }
    }
}

/// The look-at a camera lesson needs, written once as the lesson's own functions (issue 23's
/// first workaround typed it out at every use).
const LOOK_AT: &str = "define forward(eye, target) = normalize(target - eye)\n\
    define side(eye, target, up) = normalize(cross(up, forward(eye, target)))\n\
    define look_at(eye, target, up) = quat(columns(side(eye, target, up), cross(forward(eye, target), side(eye, target, up)), forward(eye, target)))\n\
    define rodrigues_by_hand(k, angle, v) = v cos(angle) + cross(k, v) sin(angle) + k dot(k, v) (1 - cos(angle))\n";

proptest! {
    #![proptest_config(ProptestConfig::with_cases(100))]

    /// Functions of the lesson's own, calling each other, against nalgebra's `face_towards` and
    /// its axis–angle rotation; and a call gives exactly what its body written out gives.
    #[test]
    fn a_lesson_s_own_functions_agree_with_nalgebra(
        eye in vector(),
        target in vector(),
        up in axis(),
        k in axis(),
        angle in -6.0..6.0f64,
        v in vector(),
    ) {
        let forward = target - eye;
        prop_assume!(forward.norm() > 1e-3 && up.normalize().cross(&forward.normalize()).norm() > 1e-3);
        let text = format!(
            "{LOOK_AT}let r_look = look_at({eye}, {target}, {up})\n\
             let r_inline = quat(columns(normalize(cross({up}, normalize({target} - {eye}))), \
             cross(normalize({target} - {eye}), normalize(cross({up}, normalize({target} - {eye})))), normalize({target} - {eye})))\n\
             let r_rodrigues = rodrigues_by_hand(normalize({k}), {angle} rad, {v})\n",
            eye = vec_text(&eye), target = vec_text(&target), up = vec_text(&up), k = vec_text(&k), v = vec_text(&v),
            angle = n(angle),
        );
        let got = values(&text);
        let look = UnitQuaternion::face_towards(&forward, &up);
        // `quat` keeps w ≥ 0; nalgebra's sign is its own.
        let look = if look.w < 0.0 { -look.into_inner() } else { look.into_inner() };
        assert_components("r_look", &components(&got["r_look"]), &wxyz(&look), 1e-9);
        prop_assert_eq!(&got["r_look"], &got["r_inline"]);
        let rotation = Rotation3::from_axis_angle(&Unit::new_normalize(k), angle);
        assert_components("r_rodrigues", &components(&got["r_rodrigues"]), rotation.transform_vector(&v).as_slice(), 1e-12);
    }
}

#[test]
fn a_function_s_body_sees_its_parameters_and_the_names_as_they_are_at_the_call() {
    let got = values(
        "frame body\nlet n = 2\ndefine tilt(q) = angle(rotate(q, z), z)\ndefine scaled(a) = n a\n\
         let before = tilt(body)\nrotate body global x 30deg\nlet after = tilt(body)\nlet shadow = scaled(3)\n\
         define n_again(n) = n + 1\nlet own = n_again(10)\n",
    );
    assert_components("before", &components(&got["before"]), &[0.0], 1e-15);
    assert_components("after", &components(&got["after"]), &[30f64.to_radians()], 1e-12);
    assert_components("shadow", &components(&got["shadow"]), &[6.0], 0.0);
    // A parameter hides the lesson's `n` within the body alone.
    assert_components("own", &components(&got["own"]), &[11.0], 0.0);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(100))]

    /// A four-joint arm by its Denavit–Hartenberg table, link by link and composed, against
    /// nalgebra's isometries built as the convention says: Rot_z(θ) Trans_z(d) Trans_x(a) Rot_x(α).
    #[test]
    fn denavit_hartenberg_links_agree_with_nalgebra(
        links in proptest::collection::vec((-3.0..3.0f64, -1.0..1.0f64, -1.0..1.0f64, -3.0..3.0f64), 4),
    ) {
        let mut text = String::new();
        let mut chain = Isometry3::identity();
        for (n, (theta, d, a, alpha)) in links.iter().enumerate() {
            text.push_str(&format!("let l{n} = dh({} rad, {}, {}, {} rad)\n", self::n(*theta), self::n(*d), self::n(*a), self::n(*alpha)));
            let link = Isometry3::rotation(Vector3::z() * *theta)
                * Translation3::new(0.0, 0.0, *d)
                * Translation3::new(*a, 0.0, 0.0)
                * Isometry3::rotation(Vector3::x() * *alpha);
            chain *= link;
        }
        text.push_str("let tool = l0 * l1 * l2 * l3\n");
        let got = values(&text);
        assert_components("tool", &with_w_positive_pose(&components(&got["tool"])), &with_w_positive_pose(&pose_components(&chain)), 1e-12);
    }
}

/// A pose's seven components with the quaternion's sign made w ≥ 0, as both are the same pose.
fn with_w_positive_pose(components: &[f64]) -> Vec<f64> {
    let sign = if components[0] < 0.0 { -1.0 } else { 1.0 };
    components.iter().enumerate().map(|(i, c)| if i < 4 { sign * c } else { *c }).collect()
}

#[test]
fn values_json_gives_a_child_frame_s_world_pose_as_nalgebra_composes_it() {
    let lesson = "frame shoulder = q((1, 2, 3), 40deg) at (1, 0, 0)\nframe elbow in shoulder = q((0, 1, 0), -70deg) at (0, 0, 2)\n\
                  frame tool in elbow = q((1, 0, 1), 25deg) at (0.5, 0.5, 0)\nrotate shoulder global z 35deg\n";
    let source = Source::new("arm.lesson", lesson);
    let compiled = quatlesson::compile(&source).unwrap_or_else(|e| panic!("{e}"));
    let json: serde_json::Value = serde_json::from_str(&quatlesson::output::values::json(&compiled)).unwrap();
    let frames = &json["steps"][0]["frames"];
    let iso = |axis: Vector3<f64>, degrees: f64, at: Vector3<f64>| {
        Isometry3::from_parts(
            Translation3::from(at),
            UnitQuaternion::from_axis_angle(&Unit::new_normalize(axis), degrees.to_radians()),
        )
    };
    let turn = Isometry3::rotation(Vector3::z() * 35f64.to_radians());
    let shoulder = turn * iso(Vector3::new(1.0, 2.0, 3.0), 40.0, Vector3::new(0.0, 0.0, 0.0));
    let shoulder = Isometry3::from_parts(Translation3::new(1.0, 0.0, 0.0), shoulder.rotation);
    let elbow = shoulder * iso(Vector3::y(), -70.0, Vector3::new(0.0, 0.0, 2.0));
    let tool = elbow * iso(Vector3::new(1.0, 0.0, 1.0), 25.0, Vector3::new(0.5, 0.5, 0.0));
    // A frame in the world has no `world` of its own: its pose is it.
    assert!(frames["shoulder"].get("world").is_none());
    for (name, expected) in [("elbow", elbow), ("tool", tool)] {
        let world = &frames[name]["world"];
        assert_components(
            name,
            &with_w_positive_pose(&components(world)),
            &with_w_positive_pose(&pose_components(&expected)),
            1e-12,
        );
    }
}
