//! `multiply TARGET by COMPLEX`: a point of the plane multiplied by a complex number.

use glam::DVec3;

use super::statement::{Statement, Syntax};
use crate::error::{Error, ErrorKind};
use crate::eval::Evaluator;
use crate::model::Movement;
use crate::syntax::ast::{Expr, Name};
use crate::syntax::parser::Parser;
use crate::source::Span;

/// `multiply TARGET by COMPLEX [frames N]`: a point of the XY plane, read as the complex number
/// `x + y i`, multiplied on the left.
#[derive(Debug, Clone, PartialEq)]
pub struct Multiply {
    /// The vector.
    pub target: Name,
    /// The complex number (a quaternion `w + x i`).
    pub by: Expr,
    /// How many animation frames; a default if absent.
    pub frames: Option<Expr>,
}

impl Statement for Multiply {
    const SYNTAX: Syntax = Syntax {
        keyword: "multiply",
        forms: &["multiply TARGET by COMPLEX [frames N]"],
        summary: "a vector of the XY plane, read as x + y i, multiplied on the left by a complex number",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        let target = p.name("the vector to multiply")?;
        p.keyword(&["by"])?;
        let by = p.expr()?;
        let frames = p.option("frames")?;
        Ok(Self { target, by, frames })
    }

    /// `v ← w v` with both read as complex numbers of the XY plane: `w = r e^{iφ}` turns the
    /// point by φ and scales it by r, which the animation does gradually.
    fn evaluate(&self, ev: &mut Evaluator<'_>, _: Span) -> Result<(), Error> {
        let index = ev.vector(&self.target)?;
        let start = ev.vector_now(index);
        if start.z.abs() > 1e-12 {
            return Err(Error::new(self.target.span, ErrorKind::NotInPlane(self.target.text.clone())));
        }
        let w = ev.quat_value(&self.by)?;
        if w.y.abs() > 1e-12 || w.z.abs() > 1e-12 {
            return Err(Error::new(self.by.span, ErrorKind::NotComplex));
        }
        let (r, phi) = (w.w.hypot(w.x), w.x.atan2(w.w));
        let count = ev.frames_for_angle(self.frames.as_ref(), phi)?;
        let times = Movement::Complex { start, r, phi };
        let end = DVec3::new(w.w * start.x - w.x * start.y, w.x * start.x + w.w * start.y, 0.0);
        ev.animate_vector(index, self.by.span, count, times, end)
    }
}
