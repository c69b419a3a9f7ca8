//! `let NAME = VALUE [quiet]`: a named value, not drawn; `quiet` keeps a working value out of the
//! narration's list of what a step changed.

use super::statement::{Statement, Syntax};
use crate::error::Error;
use crate::eval::{Entity, Evaluator};
use crate::syntax::ast::{Expr, Name};
use crate::syntax::parser::Parser;
use crate::source::Span;
use crate::value::Value;

/// `let NAME = VALUE [quiet]`
#[derive(Debug, Clone, PartialEq)]
pub struct Let {
    /// Its name.
    pub name: Name,
    /// Its value.
    pub value: Expr,
    /// Whether it is a working value, left out of the narration.
    pub quiet: bool,
}

impl Statement for Let {
    const SYNTAX: Syntax = Syntax {
        keyword: "let",
        forms: &["let NAME = VALUE [quiet]"],
        summary: "a named value of any kind, for later lines; not drawn. `quiet` leaves it out of the narration's list",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        let name = p.name("the value")?;
        p.equals("its value")?;
        let value = p.expr()?;
        let quiet = p.eat("quiet");
        Ok(Self { name, value, quiet })
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, _: Span) -> Result<(), Error> {
        let result = ev.value(&self.value);
        // The name is defined even if its value is wrong, so that later lines using it are not
        // reported too.
        let value = *result.as_ref().unwrap_or(&Value::Number(0.0));
        let definition = ev.source().slice(self.value.span).to_owned();
        ev.define_value(&self.name, Entity::Let(value), &definition)?;
        if self.quiet {
            ev.keep_quiet(&self.name.text);
        }
        result.map(|_| ())
    }
}
