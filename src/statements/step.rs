//! `step "TITLE"`: a new step on the timeline.

use super::statement::{Statement, Syntax};
use crate::error::Error;
use crate::eval::Evaluator;
use crate::syntax::ast::Text;
use crate::syntax::parser::Parser;
use crate::source::Span;

/// `step "TITLE"`
#[derive(Debug, Clone, PartialEq)]
pub struct Step {
    /// Its title.
    pub title: Text,
}

impl Statement for Step {
    const SYNTAX: Syntax = Syntax { keyword: "step", forms: &["step TITLE"], summary: "starts a new step" };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        Ok(Self { title: p.text()? })
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, _: Span) -> Result<(), Error> {
        ev.start_step(&self.title.text, self.title.span)
    }
}
