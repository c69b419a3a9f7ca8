//! `end`: closes [`super::together`].

use super::statement::{Statement, Syntax};
use crate::error::Error;
use crate::eval::Evaluator;
use crate::syntax::parser::Parser;
use crate::source::Span;

/// `end`
#[derive(Debug, Clone, PartialEq)]
pub struct End;

impl Statement for End {
    const SYNTAX: Syntax = Syntax {
        keyword: "end",
        forms: &["end"],
        summary: "ends a `together` (the lesson goes on when its longest motion has) or a `repeat`",
    };

    fn parse(_: &mut Parser<'_>) -> Result<Self, Error> {
        Ok(Self)
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, span: Span) -> Result<(), Error> {
        ev.end_together(span)
    }
}
