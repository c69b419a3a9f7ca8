//! `symbol NAME = NUMBER`: a named number that `expand` keeps as a letter.

use super::statement::{Statement, Syntax};
use crate::error::Error;
use crate::eval::{Entity, Evaluator};
use crate::syntax::ast::{Expr, Name};
use crate::syntax::parser::Parser;
use crate::source::Span;

/// `symbol NAME = NUMBER`
#[derive(Debug, Clone, PartialEq)]
pub struct Symbol {
    /// Its name.
    pub name: Name,
    /// Its value.
    pub value: Expr,
}

impl Statement for Symbol {
    const SYNTAX: Syntax = Syntax {
        keyword: "symbol",
        forms: &["symbol NAME = NUMBER"],
        summary: "a named number that `expand` keeps as a letter",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        let name = p.name("the symbol")?;
        p.equals("its value")?;
        Ok(Self { name, value: p.expr()? })
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, _: Span) -> Result<(), Error> {
        let result = ev.number(&self.value);
        let definition = ev.source().slice(self.value.span).to_owned();
        ev.define_value(&self.name, Entity::Symbol(*result.as_ref().unwrap_or(&0.0)), &definition)?;
        result.map(|_| ())
    }
}
