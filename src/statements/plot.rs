//! `plot FRAME speed|norm|angles|components`: a frame's motions followed in a plot, or its quaternion's
//! components chosen for the components plot.

use super::{Statement, Syntax};
use crate::error::Error;
use crate::eval::{Evaluator, Quantity};
use crate::syntax::ast::Name;
use crate::syntax::parser::Parser;
use crate::source::Span;

/// `plot FRAME speed|norm|angles|components`
#[derive(Debug, Clone, PartialEq)]
pub struct Plot {
    /// The frame.
    pub frame: Name,
    /// What to plot; `None` for the components.
    pub quantity: Option<Quantity>,
}

impl Statement for Plot {
    const SYNTAX: Syntax = Syntax {
        keyword: "plot",
        forms: &["plot FRAME speed|norm|angles|components"],
        summary: "follows a frame's motions from here on in a plot: degrees turned per frame, the norm |q|, \
                  or its yaw, pitch and roll; or shows its components w, x, y, z in the components plot",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        let frame = p.name("the frame to plot")?;
        let quantity = match p.keyword(&["speed", "norm", "angles", "components"])? {
            "speed" => Some(Quantity::Speed),
            "norm" => Some(Quantity::Norm),
            "angles" => Some(Quantity::Angles),
            _ => None,
        };
        Ok(Self { frame, quantity })
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, _: Span) -> Result<(), Error> {
        let index = ev.frame(&self.frame)?;
        match self.quantity {
            Some(quantity) => ev.follow(index, quantity),
            None => ev.plot_components(index),
        }
        Ok(())
    }
}
