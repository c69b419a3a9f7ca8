//! `frame NAME [in PARENT] [= QUATERNION] [at POINT] [plain] [overlapping]`: an orientation and a
//! position, drawn as the body's axes; in a parent frame, placed in the parent's coordinates and
//! carried when the parent turns or moves.

use glam::{DQuat, DVec3};

use super::statement::{Statement, Syntax};
use crate::error::{Error, ErrorKind};
use crate::eval::{Entity, Evaluator};
use crate::math;
use crate::model::{Drawn, FrameTrack, Track};
use crate::syntax::TokenKind;
use crate::syntax::ast::{Expr, Name};
use crate::syntax::parser::Parser;
use crate::source::Span;
use crate::value::Value;

/// `frame NAME [in PARENT] [= QUATERNION] [at POINT] [plain] [overlapping]`
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    /// Its name.
    pub name: Name,
    /// The frame it is placed in; the world if absent.
    pub parent: Option<Name>,
    /// Its starting orientation, in the parent's coordinates; the identity if absent.
    pub value: Option<Expr>,
    /// Where its origin is, in the parent's coordinates; the parent's origin if absent.
    pub at: Option<Expr>,
    /// Whether its axes are drawn without their letters.
    pub plain: bool,
    /// Whether it is meant to be drawn over what else is there: no warning about it.
    pub overlapping: bool,
}

impl Statement for Frame {
    const SYNTAX: Syntax = Syntax {
        keyword: "frame",
        forms: &["frame NAME [in PARENT] [= QUATERNION] [at POINT] [plain] [overlapping]"],
        summary: "an orientation and a position, drawn as the body's own axes; in a parent, it moves with the parent",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        let name = p.name("the new frame")?;
        let parent = if p.eat("in") { Some(p.name("the frame it is placed in")?) } else { None };
        let value = if p.eat_kind(&TokenKind::Equals) { Some(p.expr()?) } else { None };
        let at = p.option("at")?;
        if at.is_some() && value.is_none() && *p.peek_kind() == TokenKind::Equals {
            // `frame imu in body at (…) = q(…)`: the clauses in another order than the form's.
            return Err(p.expected("the orientation `= QUATERNION` before `at`, not after it", &[]));
        }
        let plain = p.eat("plain");
        let overlapping = p.eat("overlapping");
        Ok(Self { name, parent, value, at, plain, overlapping })
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, span: Span) -> Result<(), Error> {
        let parent = self.parent.as_ref().map(|parent| ev.frame(parent)).transpose();
        // A pose, `dh(…)` or `pose(q, p)`, gives both the orientation and the position.
        let pose = match &self.value {
            Some(value) => match ev.value(value) {
                Ok(Value::Pose(pose)) => Some(Ok(pose)),
                Ok(_) => None,
                Err(error) => Some(Err(error)),
            },
            None => None,
        };
        let (q, position) = match pose {
            Some(pose) => {
                let twice = match (&self.at, &pose) {
                    (Some(at), Ok(_)) => Err(Error::new(at.span, ErrorKind::PoseAndAt)),
                    _ => Ok(()),
                };
                let pose = pose.and_then(|pose| twice.map(|()| pose));
                (pose.as_ref().map(|p| math::normalized(p.q)).map_err(Clone::clone), pose.map(|p| p.p))
            }
            None => (
                self.value.as_ref().map_or(Ok(DQuat::IDENTITY), |value| ev.unit_quat(value)),
                self.at.as_ref().map_or(Ok(DVec3::ZERO), |at| ev.vector_value(at)),
            ),
        };
        // The name is defined even if its value is wrong, so that later lines using it are not
        // reported too. A parent is always defined before: a chain of parents has no loop.
        ev.define(&self.name, Entity::Frame(ev.frames().len()))?;
        let frame = FrameTrack {
            name: self.name.text.clone(),
            drawn: Drawn { span, overlapping: self.overlapping, plain: self.plain },
            parent: *parent.as_ref().unwrap_or(&None),
            position: Track::new(ev.tick(), *position.as_ref().unwrap_or(&DVec3::ZERO)),
            orientation: Track::new(ev.tick(), *q.as_ref().unwrap_or(&DQuat::IDENTITY)),
            hidden: None,
        };
        ev.push_frame(frame);
        parent?;
        q?;
        position?;
        Ok(())
    }
}
