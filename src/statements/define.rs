//! `define NAME(PARAMETER, …) = EXPRESSION`: a function of the lesson's own, called like a
//! built-in one. Its body is evaluated at each call, with its parameters bound to the call's
//! arguments and every other name as it is then; it may call the functions defined before it,
//! but not itself.

use super::statement::{Statement, Syntax};
use crate::error::Error;
use crate::eval::Evaluator;
use crate::source::Span;
use crate::syntax::ast::{Expr, Name};
use crate::syntax::lexer::TokenKind;
use crate::syntax::parser::Parser;

/// `define NAME(PARAMETER, …) = EXPRESSION`
#[derive(Debug, Clone, PartialEq)]
pub struct Define {
    /// The function's name.
    pub name: Name,
    /// Its parameters, at least one.
    pub parameters: Vec<Name>,
    /// What it computes.
    pub body: Expr,
}

impl Statement for Define {
    const SYNTAX: Syntax = Syntax {
        keyword: "define",
        forms: &["define FUNCTION(PARAMETERS) = EXPRESSION"],
        summary: "a function of the lesson's own, `define look_at(eye, target) = …`, called as the built-in ones are",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        let name = p.name("the function")?;
        if !p.eat_kind(&TokenKind::LParen) {
            return Err(p.expected("`(` and the function's parameters, as in `define f(a, b) = a + b`", &[]));
        }
        let mut parameters = vec![p.name("a parameter")?];
        while p.eat_kind(&TokenKind::Comma) {
            parameters.push(p.name("a parameter")?);
        }
        if !p.eat_kind(&TokenKind::RParen) {
            return Err(p.expected("`,` or `)`", &[]));
        }
        p.equals("what the function computes")?;
        let body = p.expr()?;
        Ok(Self { name, parameters, body })
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, _: Span) -> Result<(), Error> {
        ev.define_function(&self.name, &self.parameters, &self.body)
    }
}
