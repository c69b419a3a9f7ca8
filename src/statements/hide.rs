//! `hide VECTOR`: takes a vector off the screen from here on, with its name and the paths its
//! motions traced: an arrow a step is done with, so that the next step's are not drawn among
//! it. Its value stays, for the expressions and checks that name it; it cannot move again.

use super::statement::{Statement, Syntax};
use crate::error::Error;
use crate::eval::Evaluator;
use crate::source::Span;
use crate::syntax::ast::Name;
use crate::syntax::parser::Parser;

/// `hide VECTOR`
#[derive(Debug, Clone, PartialEq)]
pub struct Hide {
    /// The vector.
    pub vector: Name,
}

impl Statement for Hide {
    const SYNTAX: Syntax = Syntax {
        keyword: "hide",
        forms: &["hide NAME"],
        summary: "takes a vector, its name and the paths it traced off the screen from here on; its value stays",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        Ok(Self { vector: p.name("the vector to hide")? })
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, span: Span) -> Result<(), Error> {
        let index = ev.vector(&self.vector)?;
        ev.hide_vector(index, span)
    }
}
