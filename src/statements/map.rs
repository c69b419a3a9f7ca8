//! `map FRAME local AXIS as NAME [color COLOR]`: where a frame's local axis points now.

use glam::DVec3;

use super::vector::color_named;
use super::{Statement, Syntax};
use crate::error::Error;
use crate::eval::{Entity, Evaluator};
use crate::math;
use crate::model::{Color, Track, VectorTrack};
use crate::syntax::ast::{Expr, Name};
use crate::syntax::parser::Parser;
use crate::source::Span;

/// `map FRAME local AXIS as NAME [color COLOR]`
#[derive(Debug, Clone, PartialEq)]
pub struct Map {
    /// The frame whose axis is mapped.
    pub frame: Name,
    /// The local axis.
    pub axis: Expr,
    /// The new world vector.
    pub name: Name,
    /// Its colour.
    pub color: Option<Name>,
}

impl Statement for Map {
    const SYNTAX: Syntax = Syntax {
        keyword: "map",
        forms: &["map FRAME local AXIS as NAME [color COLOR]"],
        summary: "a new world vector: where the frame's local axis points now, Im(q (0, â) q⁻¹)",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        let frame = p.name("the frame whose axis is mapped")?;
        p.keyword(&["local"])?;
        let axis = p.axis()?;
        p.keyword(&["as"])?;
        let name = p.name("the new world vector")?;
        let color = if p.eat("color") { Some(p.name("a colour")?) } else { None };
        Ok(Self { frame, axis, name, color })
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, _: Span) -> Result<(), Error> {
        let mapped = ev.frame(&self.frame).and_then(|index| {
            let world_from_body = ev.orientation(index);
            Ok((math::local_to_world(world_from_body, ev.vector_value(&self.axis)?), ev.frames()[index].position))
        });
        let color = self.color.as_ref().map(color_named).transpose();
        let index = ev.vectors().len();
        ev.define(&self.name, Entity::Vector(index))?;
        let (v, origin) = *mapped.as_ref().unwrap_or(&(DVec3::ZERO, DVec3::ZERO));
        ev.push_vector(VectorTrack {
            name: self.name.text.clone(),
            frame: None,
            origin,
            color: color.as_ref().ok().copied().flatten().unwrap_or_else(|| Color::in_turn(index)),
            track: Track::new(ev.tick(), v),
        });
        mapped?;
        color?;
        Ok(())
    }
}
