//! `rotate`: a frame or a vector turned about an axis or by a quaternion.

use glam::DQuat;

use super::statement::{Statement, Syntax};
use crate::error::{Error, ErrorKind};
use crate::eval::{Entity, Evaluator, wrong_kind};
use crate::math;
use crate::model::{Movement, Turn};
use crate::syntax::ast::{Expr, Name};
use crate::syntax::parser::Parser;
use crate::source::Span;

/// `rotate TARGET (global|local) AXIS ANGLE [right]` or `rotate TARGET by QUATERNION [right]`,
/// then `[frames N]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Rotate {
    /// The frame or vector turned.
    pub target: Name,
    /// How.
    pub how: Rotation,
    /// How many animation frames; a default if absent.
    pub frames: Option<Expr>,
}

/// How a `rotate` turns its target.
#[derive(Debug, Clone, PartialEq)]
pub enum Rotation {
    /// About an axis by an angle.
    Axis {
        /// Whose axes.
        space: Space,
        /// The axis.
        axis: Expr,
        /// The angle, with its unit.
        angle: Expr,
    },
    /// About one of the frame's own axes, until its angle about it (its twist, a joint's angle
    /// in its parent) is the angle given: `rotate wrist local x to -45deg`.
    AxisTo {
        /// The axis, in the frame's coordinates.
        axis: Expr,
        /// The angle to end at.
        angle: Expr,
    },
    /// By a quaternion: `q ← g q` (or `q ← q g` with `right`), `v ← g v g⁻¹`.
    By {
        /// The quaternion.
        quaternion: Expr,
        /// Whether to multiply on the right.
        right: bool,
    },
}

/// Whose axes a rotation is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Space {
    /// The world's: `q ← g q`.
    Global,
    /// The body's, mapped into the world and left-multiplied: `q ← q(q a q⁻¹, θ) q`.
    Local,
    /// The body's, by the side note's right product: `q ← q q(a, θ)`.
    LocalRight,
}

impl Statement for Rotate {
    const SYNTAX: Syntax = Syntax {
        keyword: "rotate",
        forms: &[
            "rotate TARGET global AXIS ANGLE [frames N]",
            "rotate FRAME local AXIS ANGLE [right] [frames N]",
            "rotate FRAME local AXIS to ANGLE [frames N]",
            "rotate TARGET by QUATERNION [right] [frames N]",
        ],
        summary: "turns a frame or vector about a world axis, a frame about one of its own, or either by a quaternion",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        let target = p.name("the frame or vector to rotate")?;
        let how = match p.keyword(&["global", "local", "by"])? {
            "by" => {
                let quaternion = p.expr()?;
                Rotation::By { quaternion, right: p.eat("right") }
            }
            space => {
                let axis = p.axis()?;
                if space == "local" && p.eat("to") {
                    let angle = p.expr()?;
                    let frames = p.option("frames")?;
                    return Ok(Self { target, how: Rotation::AxisTo { axis, angle }, frames });
                }
                let angle = p.expr()?;
                let space = match space {
                    "global" => Space::Global,
                    _ if p.eat("right") => Space::LocalRight,
                    _ => Space::Local,
                };
                Rotation::Axis { space, axis, angle }
            }
        };
        let frames = p.option("frames")?;
        Ok(Self { target, how, frames })
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, _: Span) -> Result<(), Error> {
        let frames = self.frames.as_ref();
        match (ev.lookup(&self.target, "frame or vector")?, &self.how) {
            (Entity::Frame(index), Rotation::Axis { space, axis, angle }) => {
                let axis_value = ev.axis_value(axis)?;
                let angle_rad = ev.angle(angle)?;
                let count = ev.frames_for_angle(frames, angle_rad)?;
                let start = ev.orientation(index);
                // In the coordinates of the frame's parent (the world's, for a frame in the world).
                let global = ev.world_to_parent(index, axis_value);
                let axis_in_world = match space {
                    Space::Global => global,
                    Space::Local | Space::LocalRight => math::local_to_world(start, axis_value),
                };
                let end = match space {
                    Space::Global => math::rotate_global(start, global, angle_rad),
                    Space::Local => math::rotate_local(start, axis_value, angle_rad),
                    Space::LocalRight => math::rotate_local_right(start, axis_value, angle_rad),
                }
                .map_err(|e| Error::new(axis.span, e.into()))?;
                let turn = Turn::About { start, axis: axis_in_world, angle: angle_rad };
                ev.animate_frame(index, angle.span, count, turn, end)
            }
            (Entity::Frame(index), Rotation::AxisTo { axis, angle }) => {
                let axis_value = ev.axis_value(axis)?;
                let target = ev.angle(angle)?;
                let start = ev.orientation(index);
                let Some(now) = math::twist_angle(start, axis_value) else {
                    let kind = ErrorKind::NoJointAngle { frame: self.target.text.clone() };
                    return Err(Error::new(axis.span, kind));
                };
                let turn_by = target - now;
                let count = ev.frames_for_angle(frames, turn_by)?;
                let end = math::rotate_local(start, axis_value, turn_by).map_err(|e| Error::new(axis.span, e.into()))?;
                let turn = Turn::About { start, axis: math::local_to_world(start, axis_value), angle: turn_by };
                ev.animate_frame(index, angle.span, count, turn, end)
            }
            (Entity::Frame(index), Rotation::By { quaternion, right }) => {
                let g = ev.unit_quat(quaternion)?;
                let count = ev.frames_for_angle(frames, math::rotation_angle_between(DQuat::IDENTITY, g))?;
                let start = ev.orientation(index);
                // On the left, a rotation of the world, in the parent's coordinates.
                let g = if *right { g } else { ev.world_turn_in_parent(index, g) };
                let end = if *right { start * g } else { g * start };
                ev.animate_frame(index, quaternion.span, count, Turn::By { start, g, right: *right }, end)
            }
            (Entity::Vector(index), Rotation::Axis { space: Space::Global, axis, angle }) => {
                let axis_value = ev.axis_value(axis)?;
                let angle_rad = ev.angle(angle)?;
                let count = ev.frames_for_angle(frames, angle_rad)?;
                let start = ev.vector_now(index);
                let at = Movement::Rodrigues { start, axis: axis_value, angle: angle_rad };
                let g =
                    math::quat_from_axis_angle(axis_value, angle_rad).map_err(|e| Error::new(axis.span, e.into()))?;
                ev.animate_vector(index, angle.span, count, at, math::sandwich(g, start))
            }
            (Entity::Vector(_), Rotation::Axis { .. } | Rotation::AxisTo { .. }) => {
                Err(Error::new(self.target.span, ErrorKind::LocalAxisOfVector(self.target.text.clone())))
            }
            (Entity::Vector(index), Rotation::By { quaternion, .. }) => {
                let g = ev.unit_quat(quaternion)?;
                let count = ev.frames_for_angle(frames, math::rotation_angle_between(DQuat::IDENTITY, g))?;
                let start = ev.vector_now(index);
                let at = Movement::By { start, g };
                ev.animate_vector(index, quaternion.span, count, at, math::sandwich(g, start))
            }
            (other, _) => Err(wrong_kind(&self.target, other, "frame or vector")),
        }
    }
}
