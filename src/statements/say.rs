//! `say "MARKDOWN"`: narration for the current step.

use super::statement::{Statement, Syntax};
use crate::error::Error;
use crate::eval::Evaluator;
use crate::syntax::ast::Narration;
use crate::syntax::parser::Parser;
use crate::source::Span;

/// `say "MARKDOWN"` or `say """ … """`
#[derive(Debug, Clone, PartialEq)]
pub struct Say {
    /// The text, with its `{{ expression }}` placeholders.
    pub narration: Narration,
}

impl Statement for Say {
    const SYNTAX: Syntax = Syntax {
        keyword: "say",
        forms: &["say MARKDOWN"],
        summary: "narration for the current step, in Markdown, with `{{ expression }}` placeholders",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        Ok(Self { narration: p.narration()? })
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, _: Span) -> Result<(), Error> {
        let text = ev.narration(&self.narration)?;
        ev.say(&text);
        Ok(())
    }
}
