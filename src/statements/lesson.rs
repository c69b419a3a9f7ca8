//! `lesson "TITLE"`: the lesson's title.

use super::statement::{Statement, Syntax};
use crate::error::Error;
use crate::eval::Evaluator;
use crate::syntax::ast::Text;
use crate::syntax::parser::Parser;
use crate::source::Span;

/// `lesson "TITLE"`
#[derive(Debug, Clone, PartialEq)]
pub struct Lesson {
    /// The title.
    pub title: Text,
}

impl Statement for Lesson {
    const SYNTAX: Syntax = Syntax {
        keyword: "lesson",
        forms: &["lesson TITLE"],
        summary: "the lesson's title, at most once; without it the title is the file's name",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        Ok(Self { title: p.text()? })
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, _: Span) -> Result<(), Error> {
        ev.set_title(&self.title.text, self.title.span)
    }
}
