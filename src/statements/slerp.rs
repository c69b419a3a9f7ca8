//! `slerp FRAME to OTHER`: a frame moved along the great arc to another's orientation.

use super::interpolate::{Interpolate, Method};
use super::statement::{Statement, Syntax};
use crate::error::Error;
use crate::eval::Evaluator;
use crate::syntax::parser::Parser;
use crate::source::Span;

/// `slerp FRAME to OTHER [long] [frames N]`: `interpolate … by slerp`.
#[derive(Debug, Clone, PartialEq)]
pub struct Slerp(pub Interpolate);

impl Statement for Slerp {
    const SYNTAX: Syntax = Syntax {
        keyword: "slerp",
        forms: &["slerp FRAME to OTHER [long] [frames N]"],
        summary: "moves a frame to another frame's orientation along the shortest great arc, at constant speed",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        Interpolate::parse_with(p, Some(Method::Slerp)).map(Self)
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, span: Span) -> Result<(), Error> {
        self.0.evaluate(ev, span)
    }
}
