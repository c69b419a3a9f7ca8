//! `hide NAME`, `hide "TEXT"`: takes a vector or a frame, or a label, off the screen from here
//! on: an arrow, a body or a caption a step is done with, so that the next step's are not drawn
//! among it. A vector or a frame goes with its labels and the paths its motions traced; its
//! value stays, for the expressions and checks that name it, and it cannot move again.
//!
//! `hide paths of NAME` takes only the paths a vector or a frame traced so far off the screen:
//! the road is done with, and the pose stays to be compared.
//!
//! `hide world axes`, before the first step, leaves the world's axes out of the lesson, for one
//! that draws its own references.

use super::statement::{Statement, Syntax};
use crate::error::Error;
use crate::eval::{Entity, Evaluator};
use crate::source::Span;
use crate::syntax::ast::Name;
use crate::syntax::lexer::TokenKind;
use crate::syntax::parser::Parser;

/// `hide NAME`, `hide paths of NAME`, `hide "TEXT"` or `hide world axes`
#[derive(Debug, Clone, PartialEq)]
pub enum Hide {
    /// A vector or a frame, by its name.
    Named(Name),
    /// The paths a vector or a frame traced so far, by its name.
    Paths(Name),
    /// The labels written so, quotes included, as the lesson writes them.
    Label(Span),
    /// The world's axes, for the whole lesson.
    WorldAxes,
}

impl Statement for Hide {
    const SYNTAX: Syntax = Syntax {
        keyword: "hide",
        forms: &["hide NAME", "hide paths of NAME", "hide TEXT", "hide world axes"],
        summary: "takes a vector or a frame (with its labels and paths) or a label off the screen from here on; its value stays. `hide paths of NAME` takes only the paths it traced so far. `hide world axes`, before the first step, draws no world axes",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        if matches!(p.peek_kind(), TokenKind::Str(_)) {
            return Ok(Self::Label(p.text()?.span));
        }
        // A vector may be called `world`; then `hide world` is it, and `hide world axes` still
        // the world's.
        if p.peek_word() == Some("world") && p.peek_second_word() == Some("axes") {
            p.advance();
            p.advance();
            return Ok(Self::WorldAxes);
        }
        // Likewise `hide paths` is a vector or frame called `paths`, and `hide paths of b` b's.
        if p.peek_word() == Some("paths") && p.peek_second_word() == Some("of") {
            p.advance();
            p.advance();
            return Ok(Self::Paths(p.name("the vector or frame whose paths to hide")?));
        }
        Ok(Self::Named(p.name("the vector or frame, or the label in quotes, to hide")?))
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, span: Span) -> Result<(), Error> {
        match self {
            Self::Named(name) => match ev.lookup(name, "vector or frame")? {
                Entity::Vector(index) => ev.hide_vector(index, span),
                Entity::Frame(index) => ev.hide_frame(index, span),
                other => Err(crate::eval::wrong_kind(name, other, "vector or frame")),
            },
            Self::Paths(name) => ev.hide_paths(name, span),
            Self::WorldAxes => ev.hide_world_axes(span),
            Self::Label(words) => {
                let written = ev.source().slice(*words).to_owned();
                ev.hide_label(&written, *words)
            }
        }
    }
}
