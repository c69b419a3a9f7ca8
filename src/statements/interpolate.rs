//! `interpolate FRAME to OTHER by METHOD`: a frame moved to another's orientation.

use glam::DQuat;

use super::euler::sequence_of;
use super::statement::{Statement, Syntax};
use crate::error::Error;
use crate::eval::Evaluator;
use crate::math::{self, euler};
use crate::model::{Moving, Turn};
use crate::syntax::ast::{Expr, Name};
use crate::syntax::parser::Parser;
use crate::source::Span;

/// `interpolate FRAME to OTHER by METHOD [long] [frames N]`, and `slerp FRAME to OTHER`.
#[derive(Debug, Clone, PartialEq)]
pub struct Interpolate {
    /// The frame that moves.
    pub frame: Name,
    /// The frame it moves to.
    pub target: Name,
    /// How.
    pub method: Method,
    /// Whether to take the long way round (towards the farther of `±OTHER`).
    pub long: bool,
    /// How many animation frames; a default if absent.
    pub frames: Option<Expr>,
}

/// How to interpolate between two orientations.
#[derive(Debug, Clone, PartialEq)]
pub enum Method {
    /// Along the great arc at constant speed.
    Slerp,
    /// Linear, then normalised: the same arc, uneven speed.
    Nlerp,
    /// Linear, not normalised: the quaternion leaves the unit sphere.
    Lerp,
    /// Linear in the Euler angles of the given sequence (intrinsic).
    Euler(Name),
}

impl Statement for Interpolate {
    const SYNTAX: Syntax = Syntax {
        keyword: "interpolate",
        forms: &[
            "interpolate FRAME to OTHER by slerp|nlerp|lerp [long] [frames N]",
            "interpolate FRAME to OTHER by euler SEQUENCE [long] [frames N]",
        ],
        summary: "moves a frame to another frame's orientation by SLERP, NLERP, LERP or Euler angles",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        Self::parse_with(p, None)
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, _: Span) -> Result<(), Error> {
        let index = ev.frame(&self.frame)?;
        let target_index = ev.frame(&self.target)?;
        let start = ev.orientation(index);
        // Turned as the other is in the world, in this frame's parent's coordinates.
        let goal = ev.orientation_for(index, target_index);
        let long = self.long;
        // Head for whichever of ±goal is nearer (or farther, the long way).
        let end = if long { -math::nearer(start, goal) } else { math::nearer(start, goal) };
        let arc = 2.0 * start.dot(end).clamp(-1.0, 1.0).acos();
        let count = ev.frames_for_angle(self.frames.as_ref(), arc)?;
        let span = self.frame.span;
        match &self.method {
            Method::Slerp => ev.animate_frame(index, span, count, Turn::Slerp { start, goal, long }, end),
            Method::Nlerp => ev.animate_frame(index, span, count, Turn::Nlerp { start, end }, end),
            Method::Lerp => ev.animate_frame(index, span, count, Turn::Lerp { start, end }, end),
            Method::Euler(sequence) => {
                let sequence = sequence_of(sequence)?;
                let from = euler::from_quat(euler::Order::Intrinsic, sequence, start);
                let to = euler::from_quat(euler::Order::Intrinsic, sequence, end);
                let turn = Turn::EulerAngles { sequence, from, to };
                let end = DQuat::at(&turn, 1.0);
                ev.animate_frame(index, span, count, turn, end)
            }
        }
    }
}

impl Interpolate {
    /// The rest of the line after the keyword; `method` is given for `slerp`, read after `by`
    /// for `interpolate`.
    pub(super) fn parse_with(p: &mut Parser<'_>, method: Option<Method>) -> Result<Self, Error> {
        let frame = p.name("the frame to move")?;
        p.keyword(&["to"])?;
        let target = p.name("the frame to move to")?;
        let method = match method {
            Some(method) => method,
            None => {
                p.keyword(&["by"])?;
                match p.keyword(&["slerp", "nlerp", "lerp", "euler"])? {
                    "slerp" => Method::Slerp,
                    "nlerp" => Method::Nlerp,
                    "lerp" => Method::Lerp,
                    _ => Method::Euler(p.name("an axis sequence such as `xyz`")?),
                }
            }
        };
        let (mut long, mut frames) = (false, None);
        loop {
            if !long && p.eat("long") {
                long = true;
            } else if frames.is_none() && p.eat("frames") {
                frames = Some(p.expr()?);
            } else {
                break;
            }
        }
        Ok(Self { frame, target, method, long, frames })
    }
}
