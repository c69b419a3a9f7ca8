//! `euler FRAME extrinsic|intrinsic SEQUENCE ANGLES`: three turns, one after the other.

use super::statement::{Statement, Syntax};
use crate::error::{Error, ErrorKind};
use crate::eval::Evaluator;
use crate::math::{self, euler};
use crate::model::Turn;
use crate::syntax::ast::{Expr, Name};
use crate::syntax::parser::Parser;
use crate::source::Span;
use crate::value::Value;

/// `euler FRAME extrinsic|intrinsic SEQUENCE ANGLES [frames N]`
#[derive(Debug, Clone, PartialEq)]
pub struct Euler {
    /// The frame turned.
    pub frame: Name,
    /// About the world's axes or the body's.
    pub order: euler::Order,
    /// The axes, `xyz`, `zxz`, …
    pub sequence: Name,
    /// The three angles, in the order they are applied.
    pub angles: Expr,
    /// Animation frames for each of the three turns; a default if absent.
    pub frames: Option<Expr>,
}

impl Statement for Euler {
    const SYNTAX: Syntax = Syntax {
        keyword: "euler",
        forms: &["euler FRAME extrinsic|intrinsic SEQUENCE ANGLES [frames N]"],
        summary: "three turns about the axes of a sequence, the world's (extrinsic) or the body's (intrinsic)",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        let frame = p.name("the frame to turn")?;
        let order = match p.keyword(&["extrinsic", "intrinsic"])? {
            "extrinsic" => euler::Order::Extrinsic,
            _ => euler::Order::Intrinsic,
        };
        let sequence = p.name("an axis sequence such as `xyz` or `zxz`")?;
        let angles = p.tuple()?;
        let frames = p.option("frames")?;
        Ok(Self { frame, order, sequence, angles, frames })
    }

    /// Each turn about a world axis (extrinsic) or about the body's axis as it points then,
    /// mapped into the world and left-multiplied (intrinsic).
    fn evaluate(&self, ev: &mut Evaluator<'_>, _: Span) -> Result<(), Error> {
        let index = ev.frame(&self.frame)?;
        let sequence = sequence_of(&self.sequence)?;
        let angles = match ev.value(&self.angles)? {
            Value::Angles(a) => a,
            other => {
                return Err(Error::new(
                    self.angles.span,
                    ErrorKind::Type { expected: "three angles", found: other.kind() },
                ));
            }
        };
        for (&axis, &angle) in sequence.0.iter().zip(&angles) {
            let start = ev.orientation(index);
            // Extrinsic turns are about the world's axes, in the parent's coordinates.
            let world_axis = match self.order {
                euler::Order::Extrinsic => ev.world_to_parent(index, euler::turn_axis(self.order, axis, start)),
                euler::Order::Intrinsic => euler::turn_axis(self.order, axis, start),
            };
            let count = ev.frames_for_angle(self.frames.as_ref(), angle)?;
            let end = math::rotate_global(start, world_axis, angle).expect("a basis axis has a direction");
            let turn = Turn::About { start, axis: world_axis, angle };
            ev.animate_frame(index, self.angles.span, count, turn, end)?;
        }
        Ok(())
    }
}

/// The sequence a word names.
///
/// # Errors
///
/// If it names none of the twelve.
pub fn sequence_of(name: &Name) -> Result<euler::Sequence, Error> {
    euler::Sequence::parse(&name.text).ok_or_else(|| Error::new(name.span, ErrorKind::BadSequence(name.text.clone())))
}
