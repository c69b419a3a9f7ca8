//! `plot FRAME speed|norm|angles|components`: a frame's motions followed in a plot, or its
//! quaternion's components chosen for the components plot; `plot EXPRESSION [as NAME]`: any
//! number or angle, at every frame from here on.

use super::statement::{Statement, Syntax};
use crate::error::Error;
use crate::eval::Evaluator;
use crate::model::Followed;
use crate::source::Span;
use crate::syntax::ast::{Expr, Name};
use crate::syntax::parser::Parser;

/// `plot FRAME speed|norm|angles|components` or `plot EXPRESSION [as NAME]`
#[derive(Debug, Clone, PartialEq)]
pub enum Plot {
    /// A frame's quantity.
    Frame {
        /// The frame.
        frame: Name,
        /// What to plot; `None` for the components.
        quantity: Option<Followed>,
    },
    /// An expression.
    Expression {
        /// What to plot.
        expr: Expr,
        /// Its name in the legend; the expression as written if absent.
        name: Option<Name>,
    },
}

impl Statement for Plot {
    const SYNTAX: Syntax = Syntax {
        keyword: "plot",
        forms: &["plot FRAME speed|norm|angles|components", "plot EXPRESSION [as NAME]"],
        summary: "follows a frame's motions from here on in a plot: degrees turned per frame, the norm |q|, \
                  or its yaw, pitch and roll; or shows its components w, x, y, z in the components plot; \
                  or plots any number or angle at every frame from here on",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        // `plot body velocity` is a frame's plot with a quantity mistyped, not a product of two
        // names (which `plot a * b` writes).
        let of_frame = p.peek_word().is_some() && p.peek_second_word().is_some();
        if !of_frame {
            let expr = p.expr()?;
            let name = if p.eat("as") { Some(p.name("the plotted value, for the legend")?) } else { None };
            return Ok(Self::Expression { expr, name });
        }
        let frame = p.name("the frame to plot")?;
        // Each quantity's word, and `components`.
        let words: Vec<&str> = Followed::ALL.iter().map(|q| q.word()).chain(["components"]).collect();
        let word = p.keyword(&words)?;
        let quantity = Followed::ALL.into_iter().find(|q| q.word() == word);
        Ok(Self::Frame { frame, quantity })
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, span: Span) -> Result<(), Error> {
        match self {
            Self::Frame { frame, quantity } => {
                let index = ev.frame(frame)?;
                match quantity {
                    Some(quantity) => ev.follow(index, *quantity),
                    None => ev.plot_components(index),
                }
                Ok(())
            }
            Self::Expression { expr, name } => {
                let label = name.as_ref().map_or_else(|| ev.source().slice(expr.span).to_owned(), |n| n.text.clone());
                ev.plot_expression(expr, label, name.as_ref(), span)
            }
        }
    }
}
