//! `trace FRAME`: draws the path a frame's origin takes in the world from here on, however it
//! moves; what a frame placed in a moving parent needs, as it traces no path of its own.

use super::statement::{Statement, Syntax};
use crate::error::Error;
use crate::eval::Evaluator;
use crate::source::Span;
use crate::syntax::ast::Name;
use crate::syntax::parser::Parser;

/// `trace FRAME`
#[derive(Debug, Clone, PartialEq)]
pub struct Trace {
    /// The frame.
    pub frame: Name,
}

impl Statement for Trace {
    const SYNTAX: Syntax = Syntax {
        keyword: "trace",
        forms: &["trace FRAME"],
        summary: "draws the path a frame's origin takes in the world from here on, carried by its parents too",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        Ok(Self { frame: p.name("the frame to trace")? })
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, _: Span) -> Result<(), Error> {
        let index = ev.frame(&self.frame)?;
        ev.trace(index);
        Ok(())
    }
}
