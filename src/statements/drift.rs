//! `drift NAME about AXIS by ANGLE steps N [every K] [at POINT] [overlapping]`: many small
//! rotations composed in single precision.

use glam::{DQuat, DVec3};

use super::statement::{Statement, Syntax};
use crate::error::{Error, ErrorKind};
use crate::eval::{Entity, Evaluator};
use crate::limits::MAX_DRIFT_STEPS;
use crate::math::{self, drift};
use crate::model::{DriftSeries, Drawn, FrameTrack, Plot, Track};
use crate::syntax::ast::{Expr, Name};
use crate::syntax::parser::Parser;
use crate::source::Span;
use crate::value::Value;

/// `drift NAME about AXIS by ANGLE steps N [every K] [at POINT] [overlapping]`
#[derive(Debug, Clone, PartialEq)]
pub struct Drift {
    /// The frame that shows the composed rotation.
    pub name: Name,
    /// The axis of each small rotation.
    pub axis: Expr,
    /// The angle of each small rotation.
    pub angle: Expr,
    /// How many rotations are composed.
    pub steps: Expr,
    /// How often the errors are sampled; a default if absent.
    pub every: Option<Expr>,
    /// Where the frame is drawn; the origin if absent.
    pub at: Option<Expr>,
    /// Whether it is meant to be drawn over what else is there: no warning about it.
    pub overlapping: bool,
}

impl Statement for Drift {
    const SYNTAX: Syntax = Syntax {
        keyword: "drift",
        forms: &["drift NAME about AXIS by ANGLE steps N [every K] [at POINT] [overlapping]"],
        summary: "composes one small rotation N times in f32, as matrices and quaternions, and plots how far each drifts",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        let name = p.name("the frame that shows the drift")?;
        p.keyword(&["about"])?;
        let axis = p.axis()?;
        p.keyword(&["by"])?;
        let angle = p.expr()?;
        p.keyword(&["steps"])?;
        let steps = p.expr()?;
        let every = p.option("every")?;
        let at = p.option("at")?;
        let overlapping = p.eat("overlapping");
        Ok(Self { name, axis, angle, steps, every, at, overlapping })
    }

    /// The frame `name` turns with the `f32` quaternion, one animation frame per sample.
    fn evaluate(&self, ev: &mut Evaluator<'_>, span: Span) -> Result<(), Error> {
        let axis = ev.axis_value(&self.axis)?;
        let position = self.at.as_ref().map(|at| ev.vector_value(at)).transpose()?.unwrap_or(DVec3::ZERO);
        let angle = ev.angle(&self.angle)?;
        let steps = ev.number(&self.steps)?;
        if steps.fract() != 0.0 || !(1.0..=MAX_DRIFT_STEPS as f64).contains(&steps) {
            return Err(Error::new(self.steps.span, ErrorKind::DriftSteps { max: MAX_DRIFT_STEPS, found: steps }));
        }
        let steps = steps as u64;
        let every = match &self.every {
            Some(expr) => ev.frame_count(Some(expr), 1.0)?,
            None => (steps / 100).max(1),
        };
        // One animation frame per sample after the first: checked before the work is done.
        let frames_needed = steps.div_ceil(every);
        ev.next_ticks(self.name.span, frames_needed)?;
        let samples =
            drift::simulate(axis, angle, steps, every).map_err(|e| Error::new(self.axis.span, e.into()))?;
        debug_assert_eq!(samples.len() as u64, frames_needed + 1);
        let frame = ev.frames().len();
        ev.define(&self.name, Entity::Frame(frame))?;
        let start_tick = ev.tick();
        let name = self.name.text.clone();
        let drawn = Drawn { span, overlapping: self.overlapping, plain: false };
        let orientations = samples.iter().map(|s| math::normalized_or_identity(s.quat)).collect();
        let frame = FrameTrack {
            name: name.clone(),
            drawn,
            parent: None,
            position: Track::new(ev.tick(), position),
            orientation: Track::new(0, DQuat::IDENTITY),
            hidden: None,
        };
        ev.push_computed_frame(frame, orientations);
        let definition = format!("drift {}", self.name.text);
        let last = samples.last().expect("at least the start");
        for series in DriftSeries::ALL {
            let plot = ev.next_plot();
            let values = samples.iter().map(|s| series.of(s)).collect();
            ev.plot_series(Plot::Drift { frame: name.clone(), series }, start_tick, values);
            // The value is the plot's last point; `throughout` reads the point of its moment.
            let value = series.of(last);
            let (value, scale) =
                if series.is_angle() { (Value::Angle(value.to_radians()), 1f64.to_radians()) } else { (Value::Number(value), 1.0) };
            let value_name = Name { text: format!("{name}_{}", series.value_suffix()), span: self.name.span };
            ev.define_value(&value_name, Entity::Let(value), &definition)?;
            ev.sample_plot(&value_name.text, plot, scale, series.is_angle());
        }
        let reference = Name { text: format!("{name}_reference"), span: self.name.span };
        ev.define_value(&reference, Entity::Let(Value::Quat(last.reference)), &definition)?;
        Ok(())
    }
}
