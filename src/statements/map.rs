//! `map FRAME local AXIS as NAME [at POINT] [color COLOR] [overlapping]`: where a frame's local
//! axis points now.

use glam::DVec3;

use super::vector::color_named;
use super::statement::{Statement, Syntax};
use crate::error::Error;
use crate::eval::{Entity, Evaluator};
use crate::math;
use crate::model::{Color, Drawn, Track, VectorTrack};
use crate::syntax::ast::{Expr, ExprKind, Name};
use crate::syntax::parser::Parser;
use crate::source::Span;

/// `map FRAME local AXIS as NAME [at POINT] [color COLOR] [overlapping]`
#[derive(Debug, Clone, PartialEq)]
pub struct Map {
    /// The frame whose axis is mapped.
    pub frame: Name,
    /// The local axis.
    pub axis: Expr,
    /// The new world vector.
    pub name: Name,
    /// Where its arrow starts; the frame's origin if absent.
    pub at: Option<Expr>,
    /// Its colour.
    pub color: Option<Name>,
    /// Whether it is meant to be drawn over what else is there: no warning about it.
    pub overlapping: bool,
}

impl Statement for Map {
    const SYNTAX: Syntax = Syntax {
        keyword: "map",
        forms: &["map FRAME local AXIS as NAME [at POINT] [color COLOR] [overlapping]"],
        summary: "a new world vector: where the frame's local axis points now, Im(q (0, â) q⁻¹)",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        let frame = p.name("the frame whose axis is mapped")?;
        p.keyword(&["local"])?;
        let axis = p.axis()?;
        p.keyword(&["as"])?;
        let name = p.name("the new world vector")?;
        let at = p.option("at")?;
        let color = if p.eat("color") { Some(p.name("a colour")?) } else { None };
        let overlapping = p.eat("overlapping");
        Ok(Self { frame, axis, name, at, color, overlapping })
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, span: Span) -> Result<(), Error> {
        let mapped = ev.frame(&self.frame).and_then(|index| {
            let pose = ev.world_pose_now(index);
            let world_from_body = pose.q;
            let origin = match &self.at {
                Some(at) => ev.vector_value(at)?,
                None => pose.p,
            };
            let local = ev.vector_value(&self.axis)?;
            // A local x, y or z named as such: the frame's own axis.
            let named_axis = matches!(&self.axis.kind, ExprKind::Name(n) if ["x", "y", "z"].contains(&n.text.as_str()));
            Ok((math::local_to_world(world_from_body, local), origin, math::basis_axis(local).filter(|_| named_axis)))
        });
        let color = self.color.as_ref().map(color_named).transpose();
        let index = ev.vectors().len();
        ev.define(&self.name, Entity::Vector(index))?;
        let (v, origin, maps_axis) = *mapped.as_ref().unwrap_or(&(DVec3::ZERO, DVec3::ZERO, None));
        // A mapped x, y or z keeps the colour every x, y or z has.
        let default = maps_axis.map_or_else(|| Color::in_turn(index), |axis| Color::AXES[axis]);
        ev.push_vector(VectorTrack {
            name: self.name.text.clone(),
            drawn: Drawn { span, overlapping: self.overlapping, plain: false },
            frame: None,
            origin,
            color: color.as_ref().ok().copied().flatten().unwrap_or(default),
            maps_axis,
            track: Track::new(ev.tick(), v),
            hidden: None,
        });
        mapped?;
        color?;
        Ok(())
    }
}
