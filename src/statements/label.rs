//! `label TEXT at POINT [color COLOR]`: words in the scene, from this step on: a heading over a
//! row of frames, a name for a point, a step's result. Its `{{ expression }}` placeholders are
//! filled in as a `say`'s are, with the values when it is drawn. A label at the point of an
//! earlier one replaces it.

use super::statement::{Statement, Syntax};
use crate::error::Error;
use crate::eval::Evaluator;
use crate::statements::vector::color_named;
use crate::syntax::ast::{Expr, Name, Narration};
use crate::syntax::parser::Parser;
use crate::source::Span;

/// `label TEXT at POINT [color COLOR]`
#[derive(Debug, Clone, PartialEq)]
pub struct Label {
    /// The words, with their placeholders.
    pub text: Narration,
    /// Where.
    pub at: Expr,
    /// Their colour; gray if absent.
    pub color: Option<Name>,
}

impl Statement for Label {
    const SYNTAX: Syntax = Syntax {
        keyword: "label",
        forms: &["label TEXT at POINT [color COLOR]"],
        summary: "words drawn in the scene at a point, from this step on, with `{{ expression }}` placeholders; a label at the point of an earlier one replaces it",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        let text = p.narration()?;
        if !p.eat("at") {
            return Err(p.expected("`at` and the point to draw the words at", &["at"]));
        }
        let at = p.expr()?;
        let color = if p.eat("color") { Some(p.name("a colour")?) } else { None };
        Ok(Self { text, at, color })
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, span: Span) -> Result<(), Error> {
        let position = ev.vector_value(&self.at)?;
        let color = self.color.as_ref().map(color_named).transpose()?;
        let text = ev.one_line(&self.text)?;
        let written = ev.source().slice(self.text.span).to_owned();
        ev.push_label(text, written, position, color, span);
        Ok(())
    }
}
