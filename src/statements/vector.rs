//! `vector NAME = VECTOR [in FRAME] [at POINT] [color COLOR] [plain] [overlapping]`: an arrow.

use glam::DVec3;

use super::statement::{Statement, Syntax};
use crate::error::{Error, ErrorKind};
use crate::eval::{Entity, Evaluator};
use crate::model::{Color, Drawn, Track, VectorTrack};
use crate::syntax::ast::{Expr, Name};
use crate::syntax::parser::Parser;
use crate::source::Span;
use crate::syntax::suggestion::suggest;

/// `vector NAME = VECTOR [in FRAME] [at POINT] [color COLOR] [plain] [overlapping]`
#[derive(Debug, Clone, PartialEq)]
pub struct Vector {
    /// Its name.
    pub name: Name,
    /// Its value.
    pub value: Expr,
    /// The frame whose coordinates it is given in, and which carries it; the world if absent.
    pub frame: Option<Name>,
    /// Where its arrow starts; the origin (of its frame) if absent.
    pub at: Option<Expr>,
    /// Its colour; the next in turn if absent.
    pub color: Option<Name>,
    /// Whether it is drawn without its name.
    pub plain: bool,
    /// Whether it is meant to be drawn over what else is there: no warning about it.
    pub overlapping: bool,
}

impl Statement for Vector {
    const SYNTAX: Syntax = Syntax {
        keyword: "vector",
        forms: &["vector NAME = VECTOR [in FRAME] [at POINT] [color COLOR] [plain] [overlapping]"],
        summary: "a vector, drawn as an arrow labelled with its name",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        let name = p.name("the new vector")?;
        p.equals("the vector's value")?;
        let value = p.expr()?;
        let (mut frame, mut at, mut color, mut plain, mut overlapping) = (None, None, None, false, false);
        loop {
            if frame.is_none() && p.eat("in") {
                frame = Some(p.name("the frame whose coordinates these are")?);
            } else if at.is_none() && p.eat("at") {
                at = Some(p.expr()?);
            } else if color.is_none() && p.eat("color") {
                color = Some(p.name("a colour")?);
            } else if !plain && p.eat("plain") {
                plain = true;
            } else if !overlapping && p.eat("overlapping") {
                overlapping = true;
            } else {
                break;
            }
        }
        Ok(Self { name, value, frame, at, color, plain, overlapping })
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, span: Span) -> Result<(), Error> {
        let v = ev.vector_value(&self.value);
        let origin = self.at.as_ref().map_or(Ok(DVec3::ZERO), |at| ev.vector_value(at));
        let in_frame = self.frame.as_ref().map(|f| ev.frame(f)).transpose();
        let color = self.color.as_ref().map(color_named).transpose();
        let index = ev.vectors().len();
        ev.define(&self.name, Entity::Vector(index))?;
        let frame_name = in_frame.as_ref().ok().copied().flatten().map(|i| ev.frames()[i].name.clone());
        let track = VectorTrack {
            name: self.name.text.clone(),
            drawn: Drawn { span, overlapping: self.overlapping, plain: self.plain },
            frame: frame_name,
            origin: *origin.as_ref().unwrap_or(&DVec3::ZERO),
            color: color.as_ref().ok().copied().flatten().unwrap_or_else(|| Color::in_turn(index)),
            maps_axis: None,
            track: Track::new(ev.tick(), *v.as_ref().unwrap_or(&DVec3::ZERO)),
            hidden: None,
        };
        ev.push_vector(track);
        v?;
        origin?;
        in_frame?;
        color?;
        Ok(())
    }
}

/// The colour a lesson names.
///
/// # Errors
///
/// If it names none; the nearest is suggested.
pub fn color_named(name: &Name) -> Result<Color, Error> {
    Color::from_name(&name.text).ok_or_else(|| {
        let suggestion = suggest(&name.text, Color::ALL.iter().map(|c| c.name()));
        Error::new(name.span, ErrorKind::UnknownColor { name: name.text.clone(), suggestion })
    })
}
