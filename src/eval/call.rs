//! A call of a built-in function being evaluated: its arguments, read as the function needs
//! them, and how many it may have. The functions' table ([`super::functions`]) and the
//! functions written elsewhere ([`super::geometry`]) both build on this, and neither on the
//! other's module.

use glam::{DMat3, DQuat, DVec3};

use super::{Entity, Evaluator, Result};
use crate::error::{Error, ErrorKind, QUATERNION};
use crate::math::euler;
use crate::syntax::ast::{Expr, ExprKind};
use crate::value::{Series, Value};

/// How many arguments a function takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Arity {
    /// One of these numbers.
    OneOf(&'static [usize]),
    /// This many or more.
    AtLeast(usize),
    /// Pairs: an even number, from 2 up.
    Pairs,
}

impl Arity {
    /// Whether a call with `count` arguments has a number it takes.
    #[must_use]
    pub fn accepts(self, count: usize) -> bool {
        match self {
            Self::OneOf(counts) => counts.contains(&count),
            Self::AtLeast(least) => count >= least,
            Self::Pairs => count >= 2 && count.is_multiple_of(2),
        }
    }

    /// The numbers it takes, as a message says them before "argument(s)": "1 or 2", "2 or
    /// more", "an even number of".
    #[must_use]
    pub fn describe(self) -> String {
        match self {
            Self::OneOf(counts) => counts.iter().map(ToString::to_string).collect::<Vec<_>>().join(" or "),
            Self::AtLeast(least) => format!("{least} or more"),
            Self::Pairs => "an even number of".into(),
        }
    }

    /// The numbers it takes, in a few words for the label under a call: "1 or 2", "pairs".
    #[must_use]
    pub fn short(self) -> String {
        match self {
            Self::Pairs => "pairs".into(),
            other => other.describe(),
        }
    }

    /// Whether "argument" takes its plural after [`Arity::describe`].
    #[must_use]
    pub fn plural(self) -> bool {
        !matches!(self, Self::OneOf(&[1]))
    }

    /// The numbers it takes, up to `most`: for a fuzzer that writes calls.
    #[must_use]
    pub fn counts_up_to(self, most: usize) -> Vec<usize> {
        (0..=most).filter(|&count| self.accepts(count)).collect()
    }
}

/// A call being evaluated: its arguments, read as the function needs them.
pub struct Call<'a> {
    pub(super) ev: &'a Evaluator<'a>,
    /// The whole call.
    pub(super) expr: &'a Expr,
    pub(super) args: &'a [Expr],
}

impl Call<'_> {
    pub(super) fn value(&self, n: usize) -> Result<Value> {
        self.ev.value(&self.args[n])
    }

    pub(super) fn number(&self, n: usize) -> Result<f64> {
        self.ev.number(&self.args[n])
    }

    /// An angle, or a plain number of radians: what trigonometric functions take.
    pub(super) fn radians(&self, n: usize) -> Result<f64> {
        match self.value(n)? {
            Value::Number(x) | Value::Angle(x) => Ok(x),
            other => Err(type_error(&self.args[n], "an angle", other)),
        }
    }

    pub(super) fn angle(&self, n: usize) -> Result<f64> {
        self.ev.angle(&self.args[n])
    }

    pub(super) fn vector(&self, n: usize) -> Result<DVec3> {
        self.ev.vector_value(&self.args[n])
    }

    pub(super) fn quat(&self, n: usize) -> Result<DQuat> {
        self.ev.quat_value(&self.args[n])
    }

    pub(super) fn unit_quat(&self, n: usize) -> Result<DQuat> {
        self.ev.unit_quat(&self.args[n])
    }

    pub(super) fn axis(&self, n: usize) -> Result<DVec3> {
        self.ev.axis_value(&self.args[n])
    }

    pub(super) fn series(&self, n: usize) -> Result<Series> {
        match self.value(n)? {
            Value::Series(series) => Ok(series),
            other => Err(type_error(&self.args[n], "a plotted series, such as `speeds(body)`", other)),
        }
    }

    /// The frame or vector an argument names.
    pub(super) fn entity(&self, n: usize, wanted: &'static str) -> Result<Entity> {
        let expr = &self.args[n];
        let name = match &expr.kind {
            ExprKind::Name(name) => name,
            _ => return Err(Error::new(expr.span, ErrorKind::Type { expected: wanted, found: self.value(n)?.kind() })),
        };
        self.ev.lookup(name, wanted)
    }

    pub(super) fn matrix(&self, n: usize) -> Result<DMat3> {
        match self.value(n)? {
            Value::Matrix(m) => Ok(m),
            other => Err(type_error(&self.args[n], "a matrix", other)),
        }
    }

    pub(super) fn order(&self, n: usize) -> Result<euler::Order> {
        order_argument(&self.args[n])
    }

    pub(super) fn sequence(&self, n: usize) -> Result<euler::Sequence> {
        let expr = &self.args[n];
        expr.word()
            .and_then(euler::Sequence::parse)
            .ok_or_else(|| Error::new(expr.span, ErrorKind::BadSequence(expr.word().unwrap_or("").into())))
    }
}

/// `extrinsic` or `intrinsic`, written as a word in a call.
pub(super) fn order_argument(expr: &Expr) -> Result<euler::Order> {
    match expr.word() {
        Some("extrinsic") => Ok(euler::Order::Extrinsic),
        Some("intrinsic") => Ok(euler::Order::Intrinsic),
        _ => Err(Error::new(
            expr.span,
            ErrorKind::Expected {
                expected: "`extrinsic` or `intrinsic`".into(),
                found: "something else".into(),
                suggestion: None,
            },
        )),
    }
}

/// An error for a value of the wrong kind.
pub(crate) fn type_error(expr: &Expr, expected: &'static str, found: Value) -> Error {
    Error::new(expr.span, ErrorKind::Type { expected, found: found.kind() })
}

/// The error for a vector where a quaternion is needed.
pub(crate) fn not_a_quaternion(expr: &Expr, found: Value) -> Error {
    type_error(expr, QUATERNION, found)
}

#[cfg(test)]
mod tests {
    use super::Arity;

    #[test]
    fn an_arity_is_the_numbers_it_takes_however_many() {
        // Issue 22's `weighted_mean(1, q, 2)` said "takes 2 or 4 or … or 64 arguments".
        assert!(Arity::Pairs.accepts(200) && !Arity::Pairs.accepts(3) && !Arity::Pairs.accepts(0));
        assert_eq!(Arity::Pairs.describe(), "an even number of");
        assert!(Arity::AtLeast(2).accepts(1_000) && !Arity::AtLeast(2).accepts(1));
        assert_eq!(Arity::AtLeast(2).describe(), "2 or more");
        assert_eq!(Arity::OneOf(&[1, 2]).describe(), "1 or 2");
        assert!(!Arity::OneOf(&[1]).plural());
        assert_eq!(Arity::OneOf(&[3, 5]).counts_up_to(6), [3, 5]);
    }
}
