//! `expect LEFT = RIGHT`: a check, tested on every run.

use super::{Statement, Syntax};
use crate::error::{Error, ErrorKind};
use crate::eval::{DEFAULT_TOLERANCE, Evaluator};
use crate::syntax::TokenKind;
use crate::syntax::ast::Expr;
use crate::syntax::parser::Parser;
use crate::source::Span;
use crate::value::{Value, comparable};

/// `expect LEFT = RIGHT [within TOLERANCE] [up to sign]`, or `<` or `>`.
#[derive(Debug, Clone, PartialEq)]
pub struct Expect {
    /// What is checked.
    pub left: Expr,
    /// How it must compare.
    pub relation: Relation,
    /// What it should be.
    pub right: Expr,
    /// The largest difference allowed in any component; a default if absent.
    pub tolerance: Option<Expr>,
    /// Whether `−right` passes too (for quaternions: the same rotation).
    pub up_to_sign: bool,
}

/// How an `expect` compares.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Relation {
    /// Equal within the tolerance.
    Equal,
    /// Less than.
    Less,
    /// Greater than.
    Greater,
}

impl Statement for Expect {
    const SYNTAX: Syntax = Syntax {
        keyword: "expect",
        forms: &["expect LEFT = RIGHT [within TOLERANCE] [up to sign]", "expect LEFT < RIGHT", "expect LEFT > RIGHT"],
        summary: "a check, tested on every run: two values agree within a tolerance, or compare",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        let left = p.expr()?;
        let relation = match p.peek_kind() {
            TokenKind::Equals => Relation::Equal,
            TokenKind::Less => Relation::Less,
            TokenKind::Greater => Relation::Greater,
            _ => return Err(p.expected("`=`, `<` or `>`", &[])),
        };
        p.advance();
        let right = p.expr()?;
        let (mut tolerance, mut up_to_sign) = (None, false);
        loop {
            if tolerance.is_none() && p.eat("within") {
                tolerance = Some(p.expr()?);
            } else if !up_to_sign && p.eat("up") {
                p.keyword(&["to"])?;
                p.keyword(&["sign"])?;
                up_to_sign = true;
            } else {
                break;
            }
        }
        Ok(Self { left, relation, right, tolerance, up_to_sign })
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, span: Span) -> Result<(), Error> {
        let (actual, expected) = (ev.value(&self.left)?, ev.value(&self.right)?);
        // Angles are compared in radians: a plain tolerance is radians, or it may carry a unit.
        let angles = matches!(actual, Value::Angle(_) | Value::Angles(_));
        let tolerance = match &self.tolerance {
            None => DEFAULT_TOLERANCE,
            Some(expr) => ev.tolerance(expr, angles, false)?,
        };
        let max_difference = match self.relation {
            Relation::Equal => self.compare_equal(ev, span, actual, expected, tolerance)?,
            Relation::Less | Relation::Greater => {
                let (Some(a), Some(b)) = (scalar(actual), scalar(expected)) else {
                    return Err(Error::new(self.left.span.to(self.right.span), ErrorKind::NotComparable));
                };
                let holds = if self.relation == Relation::Less { a < b } else { a > b };
                if !holds && !ev.unreliable() {
                    let sign = if self.relation == Relation::Less { "<" } else { ">" };
                    return Err(Error::new(span, ErrorKind::InequalityFailed { left: actual, sign, right: expected }));
                }
                0.0
            }
        };
        ev.push_check(span, max_difference);
        Ok(())
    }
}

impl Expect {
    /// Tests `actual = expected`; returns the largest difference.
    fn compare_equal(
        &self,
        ev: &Evaluator<'_>,
        span: Span,
        actual: Value,
        expected: Value,
        tolerance: f64,
    ) -> Result<f64, Error> {
        let (actual, expected) = comparable(actual, expected).ok_or_else(|| {
            Error::new(self.right.span, ErrorKind::Type { expected: actual.kind().article(), found: expected.kind() })
        })?;
        let direct = actual.max_difference(&expected, 1.0);
        let negative = actual.max_difference(&expected, -1.0);
        let negative_matches = !self.up_to_sign && matches!(actual, Value::Quat(_)) && negative <= tolerance;
        let (max_difference, expected_shown) =
            if self.up_to_sign && negative < direct { (negative, expected.negate()) } else { (direct, expected) };
        if (max_difference.is_nan() || max_difference > tolerance) && !ev.unreliable() {
            return Err(Error::new(
                span,
                ErrorKind::ExpectFailed {
                    name: ev.source().slice(self.left.span).to_owned(),
                    expected: expected_shown,
                    actual,
                    max_difference,
                    tolerance,
                    up_to_sign: self.up_to_sign,
                    negative_matches,
                },
            ));
        }
        Ok(max_difference)
    }
}

/// A number or an angle, for `<` and `>`.
fn scalar(value: Value) -> Option<f64> {
    match value {
        Value::Number(x) | Value::Angle(x) => Some(x),
        _ => None,
    }
}
