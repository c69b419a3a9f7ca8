//! `together` … `end`: the motions between them play at once, each thing's from the same
//! animation frame (and one after another, if a thing moves more than once), so a class sees
//! them side by side and their plots lie over each other.

use super::statement::{Statement, Syntax};
use crate::error::Error;
use crate::eval::Evaluator;
use crate::syntax::parser::Parser;
use crate::source::Span;

/// `together`
#[derive(Debug, Clone, PartialEq)]
pub struct Together;

impl Statement for Together {
    const SYNTAX: Syntax = Syntax {
        keyword: "together",
        forms: &["together"],
        summary: "starts motions that play at once, each thing's from the same frame, until `end`",
    };

    fn parse(_: &mut Parser<'_>) -> Result<Self, Error> {
        Ok(Self)
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, span: Span) -> Result<(), Error> {
        ev.start_together(span)
    }
}
