//! `repeat N [as NAME]` … `end`: the statements between, N times over, with NAME counting 1, 2, …
//! N. Only what changes the lesson's state may repeat: a name defined inside would be defined
//! again on the second time round, and is an error.
//!
//! Carried out by [`super::evaluate`], which holds the blocks that are open; limited by
//! [`crate::limits::MAX_REPEAT`] and [`crate::limits::MAX_EVALUATIONS`].

use super::statement::{Statement, Syntax};
use crate::error::Error;
use crate::eval::Evaluator;
use crate::syntax::ast::{Expr, Name};
use crate::syntax::parser::Parser;
use crate::source::Span;

/// `repeat N [as NAME]`
#[derive(Debug, Clone, PartialEq)]
pub struct Repeat {
    /// How many times.
    pub count: Expr,
    /// The name of the count, if any.
    pub counter: Option<Name>,
}

impl Statement for Repeat {
    const SYNTAX: Syntax = Syntax {
        keyword: "repeat",
        forms: &["repeat N [as NAME]"],
        summary: "the statements up to `end`, N times over; `as NAME` counts them, 1 to N",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        let count = p.expr()?;
        let counter = if p.eat("as") { Some(p.name("the count")?) } else { None };
        Ok(Self { count, counter })
    }

    /// Nothing by itself: [`super::evaluate`] repeats what follows.
    fn evaluate(&self, _: &mut Evaluator<'_>, _: Span) -> Result<(), Error> {
        Ok(())
    }
}
