//! `plot FRAME speed|norm`: a frame's motions followed in a plot.

use super::{Statement, Syntax};
use crate::error::Error;
use crate::eval::{Evaluator, Quantity};
use crate::syntax::ast::Name;
use crate::syntax::parser::Parser;
use crate::source::Span;

/// `plot FRAME speed|norm`
#[derive(Debug, Clone, PartialEq)]
pub struct Plot {
    /// The frame.
    pub frame: Name,
    /// What to plot.
    pub quantity: Quantity,
}

impl Statement for Plot {
    const SYNTAX: Syntax = Syntax {
        keyword: "plot",
        forms: &["plot FRAME speed|norm"],
        summary: "follows a frame's motions from here on in a plot: degrees turned per frame, or the norm |q|",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        let frame = p.name("the frame to plot")?;
        let quantity = match p.keyword(&["speed", "norm"])? {
            "speed" => Quantity::Speed,
            _ => Quantity::Norm,
        };
        Ok(Self { frame, quantity })
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, _: Span) -> Result<(), Error> {
        let index = ev.frame(&self.frame)?;
        ev.follow(index, self.quantity);
        Ok(())
    }
}
