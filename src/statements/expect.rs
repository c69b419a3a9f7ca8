//! `expect LEFT = RIGHT`: a check, tested on every run; with `throughout`, at every animation
//! frame of its step's motions so far, not only at their end (see [`crate::eval::Moment`]).

use super::statement::{Statement, Syntax};
use crate::error::{Error, ErrorKind};
use crate::eval::{DEFAULT_TOLERANCE, Evaluator, Moment};
use crate::syntax::TokenKind;
use crate::syntax::ast::Expr;
use crate::syntax::parser::Parser;
use crate::source::Span;
use crate::value::{Value, comparable};

/// `expect LEFT = RIGHT [within TOLERANCE] [up to sign] [throughout]`, or `<` or `>`, or
/// `expect LEFT increasing|decreasing [within TOLERANCE] throughout`.
#[derive(Debug, Clone, PartialEq)]
pub struct Expect {
    /// What is checked.
    pub left: Expr,
    /// How it must compare.
    pub relation: Relation,
    /// What it should be; `None` for a trend.
    pub right: Option<Expr>,
    /// The largest difference allowed in any component; a default if absent.
    pub tolerance: Option<Expr>,
    /// Whether `−right` passes too (for quaternions: the same rotation).
    pub up_to_sign: bool,
    /// Whether it must hold at every frame of the step's motions so far.
    pub throughout: bool,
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
    /// Never less than at the frame before, by more than the tolerance.
    Increasing,
    /// Never more than at the frame before, by more than the tolerance.
    Decreasing,
}

impl Statement for Expect {
    const SYNTAX: Syntax = Syntax {
        keyword: "expect",
        forms: &[
            "expect LEFT = RIGHT [within TOLERANCE] [up to sign] [throughout]",
            "expect LEFT < RIGHT [throughout]",
            "expect LEFT > RIGHT [throughout]",
            "expect LEFT increasing|decreasing [within TOLERANCE] throughout",
        ],
        summary: "a check, tested on every run: two values agree within a tolerance, or compare; with throughout, at every frame of the step's motions",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        let left = p.expr()?;
        let relation = match (p.peek_kind(), p.peek_word()) {
            (TokenKind::Equals, _) => Relation::Equal,
            (TokenKind::Less, _) => Relation::Less,
            (TokenKind::Greater, _) => Relation::Greater,
            (_, Some("increasing")) => Relation::Increasing,
            (_, Some("decreasing")) => Relation::Decreasing,
            _ => return Err(p.expected("`=`, `<`, `>`, `increasing` or `decreasing`", &[])),
        };
        let trend_at = p.peek().span;
        p.advance();
        let trend = matches!(relation, Relation::Increasing | Relation::Decreasing);
        let right = if trend { None } else { Some(p.expr()?) };
        let (mut tolerance, mut up_to_sign, mut throughout) = (None, false, false);
        loop {
            if tolerance.is_none() && p.eat("within") {
                tolerance = Some(p.expr()?);
            } else if !up_to_sign && !trend && p.eat("up") {
                p.keyword(&["to"])?;
                p.keyword(&["sign"])?;
                up_to_sign = true;
            } else if !throughout && p.eat("throughout") {
                throughout = true;
            } else {
                break;
            }
        }
        if trend && !throughout {
            return Err(Error::new(trend_at, ErrorKind::TrendWithoutThroughout));
        }
        Ok(Self { left, relation, right, tolerance, up_to_sign, throughout })
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, span: Span) -> Result<(), Error> {
        let max_difference = if self.throughout { self.check_throughout(ev, span)? } else { self.check(ev, span)? };
        ev.push_check(span, max_difference);
        Ok(())
    }
}

impl Expect {
    /// Tests the check once, now or at the moment looked at; returns the largest difference.
    fn check(&self, ev: &Evaluator<'_>, span: Span) -> Result<f64, Error> {
        let right = self.right.as_ref().expect("only a trend has no right side, and it is checked throughout");
        let (actual, expected) = (ev.value(&self.left)?, ev.value(right)?);
        let tolerance = self.tolerance_for(ev, &actual)?;
        match self.relation {
            Relation::Equal => self.compare_equal(ev, span, actual, expected, tolerance),
            Relation::Less | Relation::Greater | Relation::Increasing | Relation::Decreasing => {
                let (Some(a), Some(b)) = (scalar(actual), scalar(expected)) else {
                    return Err(Error::new(self.left.span.to(right.span), ErrorKind::NotComparable));
                };
                let holds = if self.relation == Relation::Less { a < b } else { a > b };
                if !holds && !ev.unreliable() {
                    let sign = if self.relation == Relation::Less { "<" } else { ">" };
                    return Err(Error::new(span, ErrorKind::InequalityFailed { left: actual, sign, right: expected }));
                }
                Ok(0.0)
            }
        }
    }

    /// The tolerance: angles are compared in radians, so a plain tolerance is radians, or it may
    /// carry a unit.
    fn tolerance_for(&self, ev: &Evaluator<'_>, actual: &Value) -> Result<f64, Error> {
        let angles = matches!(actual, Value::Angle(_) | Value::Angles(_));
        match &self.tolerance {
            None => Ok(DEFAULT_TOLERANCE),
            Some(expr) => ev.tolerance(expr, angles, false),
        }
    }

    /// Tests the check at every frame of the step's motions so far, in order; the first frame
    /// where it fails is the error. Returns the largest difference.
    fn check_throughout(&self, ev: &mut Evaluator<'_>, span: Span) -> Result<f64, Error> {
        let (ticks, step) = ev.step_motion(span)?;
        let (first, last) = (*ticks.start(), *ticks.end());
        let terms = [Some(&self.left), self.right.as_ref(), self.tolerance.as_ref()].into_iter().flatten().map(|e| ev.terms(e)).sum();
        ev.count_throughout(span, last - first + 1, terms)?;
        let clock = ev.clock_within(&ticks);
        let time = |tick: u64| clock.map(|c| tick.saturating_sub(c.start) as f64 * c.dt);
        let trend = matches!(self.relation, Relation::Increasing | Relation::Decreasing);
        let (mut worst, mut before): (f64, Option<Value>) = (0.0, None);
        for tick in ticks {
            let moment = Moment { frame: tick - first + 1, of: last - first + 1, step, time: time(tick) };
            let outcome = ev.at_moment(tick, moment.time, |ev| {
                if !trend {
                    return self.check(ev, span);
                }
                let now = ev.value(&self.left)?;
                let Some(x) = scalar(now) else {
                    return Err(Error::new(self.left.span, ErrorKind::NotComparable));
                };
                let tolerance = self.tolerance_for(ev, &now)?;
                let previous = before.replace(now).and_then(scalar);
                let back = previous.map_or(0.0, |p| if self.relation == Relation::Increasing { p - x } else { x - p });
                if back > tolerance && !ev.unreliable() {
                    let trend = if self.relation == Relation::Increasing { "increasing" } else { "decreasing" };
                    let name = ev.source().slice(self.left.span).to_owned();
                    let before = before_value(previous, now);
                    return Err(Error::new(span, ErrorKind::NotMonotone { name, trend, before, after: now, tolerance }));
                }
                Ok(back.max(0.0))
            });
            match outcome {
                Ok(difference) => worst = worst.max(difference),
                Err(error) if error.kind.is_failed_check() => {
                    return Err(Error::new(span, ErrorKind::FailedAt { moment, failure: error.kind }));
                }
                Err(error) => return Err(error),
            }
        }
        Ok(worst)
    }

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
            let right = self.right.as_ref().map_or(self.left.span, |right| right.span);
            Error::new(right, ErrorKind::Type { expected: actual.kind().article(), found: expected.kind() })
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

/// The value the frame before had, of the kind `now` is.
fn before_value(previous: Option<f64>, now: Value) -> Value {
    let x = previous.unwrap_or(f64::NAN);
    if matches!(now, Value::Angle(_)) { Value::Angle(x) } else { Value::Number(x) }
}

/// A number or an angle, for `<` and `>`.
fn scalar(value: Value) -> Option<f64> {
    match value {
        Value::Number(x) | Value::Angle(x) => Some(x),
        _ => None,
    }
}
