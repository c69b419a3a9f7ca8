//! `view top|front|side|from DIRECTION [at POINT] [orthographic]`: where the class looks at the
//! scene from, and whether with perspective.

use super::statement::{Statement, Syntax};
use crate::error::{Error, ErrorKind};
use crate::eval::Evaluator;
use crate::model::{self, Eye};
use crate::syntax::ast::Expr;
use crate::syntax::parser::Parser;
use crate::source::Span;

/// `view top|front|side|from DIRECTION [at POINT] [orthographic]`
#[derive(Debug, Clone, PartialEq)]
pub struct View {
    /// Where the eye is.
    pub eye: ViewEye,
    /// What it looks at; the middle of the scene if absent.
    pub at: Option<Expr>,
    /// Whether without perspective.
    pub orthographic: bool,
}

/// Where the eye of a `view` is.
#[derive(Debug, Clone, PartialEq)]
pub enum ViewEye {
    /// Straight down the Z axis, Y up the screen: the plane as a page.
    Top,
    /// Along +Y, from in front: X to the right, Z up.
    Front,
    /// Along −X, from the right: Y to the right, Z up.
    Side,
    /// From a direction: `(1, -1.6, 0.9)` is from the front right, a little above.
    From(Expr),
}

impl Statement for View {
    const SYNTAX: Syntax = Syntax {
        keyword: "view",
        forms: &["view top|front|side [at POINT] [orthographic]", "view from DIRECTION [at POINT] [orthographic]"],
        summary: "where the class sees the scene from: straight down, from the front or side, or from a direction such as (1, -1.6, 0.9); as near as keeps all of it in view; orthographic: without perspective, so that equal orientations look equal anywhere in the view",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        let eye = match p.keyword(&["top", "front", "side", "from"])? {
            "top" => ViewEye::Top,
            "front" => ViewEye::Front,
            "side" => ViewEye::Side,
            _ => ViewEye::From(p.expr()?),
        };
        let mut at = p.option("at")?;
        let orthographic = p.eat("orthographic");
        // In either order.
        if orthographic && at.is_none() {
            at = p.option("at")?;
        }
        Ok(Self { eye, at, orthographic })
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, span: Span) -> Result<(), Error> {
        let target = self.at.as_ref().map(|at| ev.vector_value(at)).transpose()?;
        let eye = match &self.eye {
            ViewEye::Top => Eye::Top,
            ViewEye::Front => Eye::Front,
            ViewEye::Side => Eye::Side,
            ViewEye::From(direction) => {
                let from = ev.vector_value(direction)?;
                if from.length() < 1e-9 {
                    return Err(Error::new(direction.span, ErrorKind::NoViewDirection));
                }
                Eye::From(from)
            }
        };
        ev.set_view(model::View { eye, target, orthographic: self.orthographic }, span)
    }
}
