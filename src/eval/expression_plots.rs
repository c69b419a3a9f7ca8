//! `plot EXPRESSION [as NAME]`: any number or angle the lesson can compute, plotted at every
//! animation frame from the statement on, as the frames and vectors in it move.
//!
//! The expression is evaluated as `expect … throughout` evaluates its check: at each frame, with
//! every frame and vector as it was then. It is evaluated step by step, when the next step
//! starts and when the lesson ends, so that a name it uses is the one defined when it was
//! written; and its work counts towards the same bound as `throughout`'s.

use super::state::ExpressionPlot;
use super::{Entity, Evaluator, Result};
use crate::error::{Error, ErrorKind};
use crate::model::{Plot, PlotData, PlotTrack};
use crate::source::Span;
use crate::syntax::ast::{Expr, Name};
use crate::value::Value;

impl Evaluator<'_> {
    /// Starts plotting `expr`, named `label` in the legend, from now on. With a `name`, that
    /// name is a value: the plot's latest point, and at each frame a `throughout` looks at, its
    /// point then; `series(name)` gives all of them.
    ///
    /// # Errors
    ///
    /// If it cannot be computed now, is not a number or an angle, or the name is taken.
    pub fn plot_expression(&mut self, expr: &Expr, label: String, name: Option<&Name>, span: Span) -> Result<()> {
        let (value, angle) = match self.value(expr)? {
            Value::Number(x) => (x, false),
            Value::Angle(a) => (a.to_degrees(), true),
            // `plot body` alone is a frame's plot with its quantity left out.
            Value::Quat(_) if expr.word().is_some() => {
                let kind = ErrorKind::Expected {
                    expected: "`speed`, `norm`, `angles` or `components` after the frame's name".into(),
                    found: "the end of the line".into(),
                    suggestion: None,
                };
                return Err(Error::new(Span::new(expr.span.end, expr.span.end), kind));
            }
            other => {
                let kind = ErrorKind::Type { expected: "a number or an angle, to plot", found: other.kind() };
                return Err(Error::new(expr.span, kind));
            }
        };
        let index = self.scene.expression_plots.len();
        let plot = Plot::Expression { label, index, degrees: angle };
        let first_tick = self.timeline.tick;
        self.scene.plots.push(PlotTrack { plot, data: PlotData::Series { first_tick, values: vec![value] } });
        let plot = self.scene.plots.len() - 1;
        let named = name.map(|n| n.text.clone());
        self.scene.expression_plots.push(ExpressionPlot {
            expr: expr.clone(),
            span,
            plot,
            angle,
            next_tick: first_tick + 1,
            name: named,
        });
        if let Some(name) = name {
            let now = if angle { Value::Angle(value.to_radians()) } else { Value::Number(value) };
            let definition = self.source().slice(expr.span).to_owned();
            self.define_value(name, Entity::Let(now), &definition)?;
            self.sample_plot(&name.text, plot, if angle { 1f64.to_radians() } else { 1.0 }, angle);
        }
        Ok(())
    }

    /// The values the expression plot named `name` has shown so far, if there is one.
    #[must_use]
    pub fn expression_series(&self, name: &str) -> Option<crate::value::Series> {
        let plot = self.scene.expression_plots.iter().find(|p| p.name.as_deref() == Some(name))?;
        let PlotTrack { data: PlotData::Series { values, .. }, .. } = &self.scene.plots[plot.plot] else { return None };
        if plot.angle {
            crate::value::Series::of(values.iter().map(|v| v.to_radians()), true)
        } else {
            crate::value::Series::of(values.iter().copied(), false)
        }
    }

    /// Plots every expression followed up to the latest tick.
    ///
    /// # Errors
    ///
    /// The first expression that cannot be computed at a frame, which is followed no further;
    /// or past the bound on the work of `throughout`s.
    pub fn extend_expression_plots(&mut self) -> Result<()> {
        let now = self.timeline.tick;
        let mut plots = std::mem::take(&mut self.scene.expression_plots);
        let mut outcome = Ok(());
        plots.retain_mut(|plot| {
            if outcome.is_err() || plot.next_tick > now {
                return true;
            }
            let (first, frames) = (plot.next_tick, now - plot.next_tick + 1);
            let terms = self.terms(&plot.expr);
            let values = self.count_throughout(plot.span, frames, terms).and_then(|()| {
                (first..=now)
                    .map(|tick| match self.at_moment(tick, None, |ev| ev.value(&plot.expr))? {
                        Value::Angle(a) if plot.angle => Ok(a.to_degrees()),
                        Value::Number(x) if !plot.angle => Ok(x),
                        other => {
                            let expected = if plot.angle {
                                "an angle, as it was at first"
                            } else {
                                "a number, as it was at first"
                            };
                            Err(Error::new(plot.expr.span, ErrorKind::Type { expected, found: other.kind() }))
                        }
                    })
                    .collect::<Result<Vec<_>>>()
            });
            let values = match values {
                Ok(values) => values,
                Err(error) => {
                    outcome = Err(error);
                    return false;
                }
            };
            let Some(PlotTrack { data: PlotData::Series { values: plotted, .. }, .. }) =
                self.scene.plots.get_mut(plot.plot)
            else {
                unreachable!("an expression's plot is a series")
            };
            plotted.extend(values);
            let latest = plotted.last().copied();
            plot.next_tick = now + 1;
            if let (Some(name), Some(latest)) = (&plot.name, latest) {
                let value = if plot.angle { Value::Angle(latest.to_radians()) } else { Value::Number(latest) };
                self.set_value_of(name, value);
            }
            true
        });
        self.scene.expression_plots = plots;
        outcome
    }
}
