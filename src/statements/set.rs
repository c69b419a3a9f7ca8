//! `set NAME = VALUE`: a `let` given a new value of the same kind. It is how a value is carried
//! from one time round a `repeat` to the next (an iteration's estimate, a running sum), since a
//! `let` cannot be defined again.

use super::statement::{Statement, Syntax};
use crate::error::{Error, ErrorKind};
use crate::eval::Evaluator;
use crate::syntax::ast::{Expr, Name};
use crate::syntax::parser::Parser;
use crate::source::Span;

/// `set NAME = VALUE`
#[derive(Debug, Clone, PartialEq)]
pub struct Set {
    /// The `let` that changes.
    pub name: Name,
    /// Its new value.
    pub value: Expr,
}

impl Statement for Set {
    const SYNTAX: Syntax = Syntax {
        keyword: "set",
        forms: &["set NAME = VALUE"],
        summary: "gives a `let` a new value of the same kind: what a `repeat` carries from one time round to the next",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        let name = p.name("the value to change")?;
        p.equals("its new value")?;
        let value = p.expr()?;
        Ok(Self { name, value })
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, _: Span) -> Result<(), Error> {
        let old = ev.let_value(&self.name)?;
        let new = ev.value(&self.value)?;
        if new.kind() != old.kind() {
            let kind = ErrorKind::Expected {
                expected: format!("{}, as `{}` is", old.kind().article(), self.name.text),
                found: new.kind().article().to_owned(),
                suggestion: None,
            };
            return Err(Error::new(self.value.span, kind));
        }
        ev.set_value(&self.name, new);
        Ok(())
    }
}
