//! `frame NAME [= QUATERNION] [at POINT] [plain] [overlapping]`: an orientation state, drawn as the body's
//! axes.

use glam::{DQuat, DVec3};

use super::{Statement, Syntax};
use crate::error::Error;
use crate::eval::{Entity, Evaluator};
use crate::model::{Drawn, FrameTrack, Track};
use crate::syntax::TokenKind;
use crate::syntax::ast::{Expr, Name};
use crate::syntax::parser::Parser;
use crate::source::Span;

/// `frame NAME [= QUATERNION] [at POINT] [plain] [overlapping]`
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    /// Its name.
    pub name: Name,
    /// Its starting orientation; the identity if absent.
    pub value: Option<Expr>,
    /// Where it is drawn; the origin if absent.
    pub at: Option<Expr>,
    /// Whether its axes are drawn without their letters.
    pub plain: bool,
    /// Whether it is meant to be drawn over what else is there: no warning about it.
    pub overlapping: bool,
}

impl Statement for Frame {
    const SYNTAX: Syntax = Syntax {
        keyword: "frame",
        forms: &["frame NAME [= QUATERNION] [at POINT] [plain] [overlapping]"],
        summary: "an orientation state, drawn as the body's own axes",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        let name = p.name("the new frame")?;
        let value = if p.eat_kind(&TokenKind::Equals) { Some(p.expr()?) } else { None };
        let at = p.option("at")?;
        let plain = p.eat("plain");
        let overlapping = p.eat("overlapping");
        Ok(Self { name, value, at, plain, overlapping })
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, span: Span) -> Result<(), Error> {
        let q = self.value.as_ref().map_or(Ok(DQuat::IDENTITY), |value| ev.unit_quat(value));
        let position = self.at.as_ref().map_or(Ok(DVec3::ZERO), |at| ev.vector_value(at));
        // The name is defined even if its value is wrong, so that later lines using it are not
        // reported too.
        ev.define(&self.name, Entity::Frame(ev.frames().len()))?;
        let track = Track::new(ev.tick(), *q.as_ref().unwrap_or(&DQuat::IDENTITY));
        let position_value = *position.as_ref().unwrap_or(&DVec3::ZERO);
        let drawn = Drawn { span, overlapping: self.overlapping, plain: self.plain };
        ev.push_frame(FrameTrack { name: self.name.text.clone(), drawn, position: position_value, track });
        q?;
        position?;
        Ok(())
    }
}
