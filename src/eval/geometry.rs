//! The functions of poses, matrices and averages: how each reads its arguments and what it
//! gives, for the table in [`super::functions`].

use glam::{DQuat, DVec3};

use super::Result;
use super::call::{Call, type_error};
use super::{Entity, Evaluator};
use crate::error::{Error, ErrorKind};
use crate::math::{self, pose::Pose};
use crate::value::Value;

/// `mean(series)`, or `mean(q1, …, qn)`: the eigenvector mean, whatever the signs.
pub(super) fn mean(c: &Call<'_>) -> Result<Value> {
    if c.args.len() == 1
        && let Value::Series(s) = c.value(0)?
    {
        return Ok(s.figure(s.mean));
    }
    let quats = (0..c.args.len()).map(|n| Ok((1.0, c.unit_quat(n)?))).collect::<Result<Vec<_>>>()?;
    averaged(c, &quats)
}

/// `weighted_mean(w1, q1, …)`.
pub(super) fn weighted_mean(c: &Call<'_>) -> Result<Value> {
    let mut weighted = Vec::with_capacity(c.args.len() / 2);
    for n in (0..c.args.len()).step_by(2) {
        let weight = c.number(n)?;
        if !(weight >= 0.0 && weight.is_finite()) {
            return Err(Error::new(c.args[n].span, ErrorKind::BadWeight(weight)));
        }
        weighted.push((weight, c.unit_quat(n + 1)?));
    }
    averaged(c, &weighted)
}

/// `least_angle(q1, q2, …)`: the least rotation angle between any two, pair by pair.
pub(super) fn least_angle(c: &Call<'_>) -> Result<Value> {
    let quats = (0..c.args.len()).map(|n| c.unit_quat(n)).collect::<Result<Vec<_>>>()?;
    let least = quats
        .iter()
        .enumerate()
        .flat_map(|(i, a)| quats[i + 1..].iter().map(move |b| math::rotation_angle_between(*a, *b)))
        .fold(f64::INFINITY, f64::min);
    Ok(Value::Angle(least))
}

/// `f32(x)`: each component rounded to the nearest `f32`.
pub(super) fn single_precision(c: &Call<'_>) -> Result<Value> {
    let round = |x: f64| f64::from(x as f32);
    match c.value(0)? {
        Value::Number(x) => Ok(Value::Number(round(x))),
        Value::Vector(v) => Ok(Value::Vector(glam::DVec3::new(round(v.x), round(v.y), round(v.z)))),
        Value::Quat(q) => Ok(Value::Quat(glam::DQuat::from_xyzw(round(q.x), round(q.y), round(q.z), round(q.w)))),
        Value::Matrix(m) => Ok(Value::Matrix(glam::DMat3::from_cols_array(&m.to_cols_array().map(round)))),
        Value::Matrix4(m) => Ok(Value::Matrix4(glam::DMat4::from_cols_array(&m.to_cols_array().map(round)))),
        other => Err(type_error(&c.args[0], "a number, a vector, a quaternion or a matrix", other)),
    }
}

fn averaged(c: &Call<'_>, weighted: &[(f64, glam::DQuat)]) -> Result<Value> {
    math::mean::mean(weighted).map(Value::Quat).ok_or_else(|| Error::new(c.expr.span, ErrorKind::NoMean))
}

/// `sign(x)`.
pub(super) fn sign(c: &Call<'_>) -> Result<Value> {
    let x = match c.value(0)? {
        Value::Number(x) | Value::Angle(x) => x,
        other => return Err(type_error(&c.args[0], "a number", other)),
    };
    Ok(Value::Number(if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }))
}

/// `entry(M, row, column)`, from 1.
pub(super) fn entry(c: &Call<'_>) -> Result<Value> {
    let value = c.value(0)?;
    let Some(rows) = value.rows() else { return Err(type_error(&c.args[0], "a matrix", value)) };
    let index = |n: usize| -> Result<usize> {
        let i = c.number(n)?;
        if i.fract() != 0.0 || !(1.0..=rows.len() as f64).contains(&i) {
            return Err(Error::new(c.args[n].span, ErrorKind::NoEntry { found: i, size: rows.len() }));
        }
        #[expect(clippy::cast_possible_truncation, clippy::cast_sign_loss, reason = "from 1 to the size, checked")]
        Ok(i as usize - 1)
    };
    let (row, column) = (index(1)?, index(2)?);
    Ok(Value::Number(rows[row][column]))
}

/// `matrix4(pose)`, `matrix4(q)`: the 4×4 homogeneous matrix of a pose, or of a rotation at the
/// origin: the rotation matrix in the top left, the position in the last column, `(0, 0, 0, 1)`
/// below.
pub(super) fn homogeneous(c: &Call<'_>) -> Result<Value> {
    let pose = match c.value(0)? {
        Value::Pose(pose) => pose,
        Value::Quat(_) => Pose { q: c.unit_quat(0)?, p: glam::DVec3::ZERO },
        other => return Err(type_error(&c.args[0], "a pose or a quaternion", other)),
    };
    Ok(Value::Matrix4(glam::DMat4::from_rotation_translation(math::normalized_or_identity(pose.q), pose.p)))
}

/// `quat(M)`.
pub(super) fn quat_of_matrix(c: &Call<'_>) -> Result<Value> {
    let m = c.matrix(0)?;
    math::matrix::quat_from_matrix(m).map(Value::Quat).ok_or_else(|| {
        let (orthogonality, det) = math::matrix::rotation_errors(m);
        Error::new(c.args[0].span, ErrorKind::NotRotation { orthogonality, det })
    })
}

/// `pose(q, p)` or `pose(frame)`.
pub(super) fn pose(c: &Call<'_>) -> Result<Value> {
    if c.args.len() == 2 {
        return Ok(Value::Pose(Pose { q: c.unit_quat(0)?, p: c.vector(1)? }));
    }
    Ok(Value::Pose(frame_seen(c, |ev, index| ev.frame_seen(index))?))
}

/// `dh(θ, d, a, α)`: the pose of one link by the Denavit–Hartenberg parameters, in the classic
/// convention `Rot_z(θ) · Trans_z(d) · Trans_x(a) · Rot_x(α)`: the joint turns by θ about its
/// z, slides d along it, then the link reaches a along the new x and twists by α about it.
pub(super) fn dh(c: &Call<'_>) -> Result<Value> {
    let (theta, d, a, alpha) = (c.angle(0)?, c.number(1)?, c.number(2)?, c.angle(3)?);
    let q = DQuat::from_rotation_z(theta) * DQuat::from_rotation_x(alpha);
    let p = DVec3::new(a * theta.cos(), a * theta.sin(), d);
    Ok(Value::Pose(Pose { q, p }))
}

/// The pose of the frame the first argument names, by `seen`, now or at the moment `throughout`
/// looks at.
fn frame_seen(c: &Call<'_>, seen: impl Fn(&Evaluator<'_>, usize) -> Option<Pose>) -> Result<Pose> {
    let index = frame(c, 0)?;
    seen(c.ev, index).ok_or_else(|| c.ev.not_there(c.args[0].word_name().expect("a frame is named")))
}

/// A frame's pose in the world, for `world_pose`, `world_orientation`, `world_position`.
pub(super) fn frame_pose(c: &Call<'_>) -> Result<Pose> {
    frame_seen(c, |ev, index| ev.world_pose_seen(index))
}

/// `position(frame)`.
pub(super) fn position(c: &Call<'_>) -> Result<Value> {
    Ok(Value::Vector(frame_seen(c, |ev, index| ev.frame_seen(index))?.p))
}

/// `carry(frame, point)` or `carry(pose, point)`.
pub(super) fn carry(c: &Call<'_>) -> Result<Value> {
    let pose = match c.value(0)? {
        Value::Pose(pose) => pose,
        _ => frame_pose(c)?,
    };
    Ok(Value::Vector(pose.carry(c.vector(1)?)))
}

/// The frame an argument names.
fn frame(c: &Call<'_>, n: usize) -> Result<usize> {
    match c.entity(n, "frame")? {
        Entity::Frame(index) => Ok(index),
        other => Err(super::wrong_kind(c.args[n].word_name().expect("a name"), other, "frame")),
    }
}
