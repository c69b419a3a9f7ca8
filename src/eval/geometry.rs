//! The functions of poses, matrices and averages: how each reads its arguments and what it
//! gives, for the table in [`super::functions`].

use super::Entity;
use super::Result;
use super::functions::{Call, type_error};
use crate::error::{Error, ErrorKind};
use crate::math::{self, Pose};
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
    let m = c.matrix(0)?;
    let index = |n: usize| -> Result<usize> {
        let i = c.number(n)?;
        if i.fract() != 0.0 || !(1.0..=3.0).contains(&i) {
            return Err(Error::new(c.args[n].span, ErrorKind::NoEntry(i)));
        }
        #[expect(clippy::cast_possible_truncation, clippy::cast_sign_loss, reason = "1, 2 or 3, checked")]
        Ok(i as usize - 1)
    };
    let (row, column) = (index(1)?, index(2)?);
    Ok(Value::Number(m.col(column)[row]))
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
    let index = frame(c, 0)?;
    let f = &c.ev.frames()[index];
    Ok(Value::Pose(Pose { q: f.track.last(), p: f.position.last() }))
}

/// A frame's pose in the world, for `world_pose`, `world_orientation`, `world_position`.
pub(super) fn frame_pose(c: &Call<'_>) -> Result<Pose> {
    Ok(c.ev.world_pose_now(frame(c, 0)?))
}

/// `position(frame)`.
pub(super) fn position(c: &Call<'_>) -> Result<Value> {
    Ok(Value::Vector(c.ev.frames()[frame(c, 0)?].position.last()))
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
