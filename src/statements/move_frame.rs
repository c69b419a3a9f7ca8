//! `move FRAME to POINT [frames N]`, `move FRAME by VECTOR [frames N]`: a frame's origin moved in a
//! straight line, in its parent's coordinates, carrying its children.

use super::statement::{Statement, Syntax};
use crate::error::Error;
use crate::eval::Evaluator;
use crate::model::Movement;
use crate::syntax::ast::{Expr, Name};
use crate::syntax::parser::Parser;
use crate::source::Span;

/// `move FRAME to POINT [frames N]` or `move FRAME by VECTOR [frames N]`
#[derive(Debug, Clone, PartialEq)]
pub struct Move {
    /// The frame.
    pub frame: Name,
    /// Where to, or by how much.
    pub to: Destination,
    /// Over how many animation frames.
    pub frames: Option<Expr>,
}

/// Where a `move` goes.
#[derive(Debug, Clone, PartialEq)]
pub enum Destination {
    /// To a point, in the parent's coordinates.
    To(Expr),
    /// By a displacement, in the parent's coordinates.
    By(Expr),
}

impl Statement for Move {
    const SYNTAX: Syntax = Syntax {
        keyword: "move",
        forms: &["move FRAME to POINT [frames N]", "move FRAME by VECTOR [frames N]"],
        summary: "moves a frame's origin in a straight line, in its parent's coordinates; its children go with it",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        let frame = p.name("the frame to move")?;
        let to = match p.keyword(&["to", "by"])? {
            "to" => Destination::To(p.expr()?),
            _ => Destination::By(p.expr()?),
        };
        let frames = p.option("frames")?;
        Ok(Self { frame, to, frames })
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, _: Span) -> Result<(), Error> {
        let index = ev.frame(&self.frame)?;
        let start = ev.frames()[index].position.last();
        let (end, span) = match &self.to {
            Destination::To(point) => (ev.vector_value(point)?, point.span),
            Destination::By(vector) => (start + ev.vector_value(vector)?, vector.span),
        };
        let count = ev.frames_for_distance(self.frames.as_ref(), start.distance(end))?;
        ev.animate_position(index, span, count, Movement::Line { start, end }, end)
    }
}
