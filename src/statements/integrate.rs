//! `integrate FRAME with OMEGA in body|world by euler|renormalised|exponential for SECONDS seconds
//! in N steps [against EXACT]`: a body turning at an angular velocity ω, which may change with the
//! time `t`, followed step by step as a simulation or an IMU's filter does, and compared with the
//! exact orientation when one is known.
//!
//! With ω in the body's own axes the orientation changes as `q̇ = ½ q ω`; in the world's axes as
//! `q̇ = ½ ω q` (ω a pure quaternion). Each step of `dt = SECONDS / N`:
//!
//! * `euler`: `q ← q + q̇ dt`, with ω at the step's start, which leaves the unit sphere a little
//!   every step;
//! * `renormalised`: the same, then `q ← q / |q|`;
//! * `exponential`: `q ← q exp(ω dt / 2)` (body) or `exp(ω dt / 2) q` (world), with ω at the
//!   step's middle: the exact turn for ω held for the step, and exact outright when ω keeps its
//!   direction and changes linearly.

use glam::{DQuat, DVec3};

use super::{Statement, Syntax};
use crate::error::{Error, ErrorKind};
use crate::eval::{Entity, Evaluator};
use crate::limits::MAX_TICKS;
use crate::math;
use crate::model::Plot;
use crate::syntax::ast::{Expr, Name};
use crate::syntax::parser::Parser;
use crate::source::Span;
use crate::value::Value;

/// The statement.
#[derive(Debug, Clone, PartialEq)]
pub struct Integrate {
    /// The frame that turns.
    pub frame: Name,
    /// The angular velocity, in radians per second, an expression of `t`.
    pub omega: Expr,
    /// Whose axes ω is given in.
    pub axes: Axes,
    /// How each step is taken.
    pub method: Method,
    /// How long, in seconds.
    pub seconds: Expr,
    /// In how many steps.
    pub steps: Expr,
    /// The exact orientation, an expression of `t`, if known.
    pub against: Option<Expr>,
}

/// Whose axes an angular velocity is given in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Axes {
    /// The body's own, as a gyroscope on it measures: `q̇ = ½ q ω`.
    Body,
    /// The world's: `q̇ = ½ ω q`.
    World,
}

/// How a step is taken.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// `q ← q + q̇ dt`.
    Euler,
    /// `q ← (q + q̇ dt) / |q + q̇ dt|`.
    Renormalised,
    /// `q ← q exp(ω dt / 2)`.
    Exponential,
}

impl Statement for Integrate {
    const SYNTAX: Syntax = Syntax {
        keyword: "integrate",
        forms: &[
            "integrate FRAME with OMEGA in body|world by euler|renormalised|exponential for SECONDS seconds in N steps [against EXACT]",
        ],
        summary: "turns a frame at an angular velocity that may change with the time t, step by step; against the exact orientation, plots how far it strays",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        let frame = p.name("the frame that turns")?;
        p.keyword(&["with"])?;
        let omega = p.expr()?;
        p.keyword(&["in"])?;
        let axes = match p.keyword(&["body", "world"])? {
            "body" => Axes::Body,
            _ => Axes::World,
        };
        p.keyword(&["by"])?;
        let method = match p.keyword(&["euler", "renormalised", "exponential"])? {
            "euler" => Method::Euler,
            "renormalised" => Method::Renormalised,
            _ => Method::Exponential,
        };
        p.keyword(&["for"])?;
        let seconds = p.expr()?;
        p.keyword(&["seconds"])?;
        p.keyword(&["in"])?;
        let steps = p.expr()?;
        p.keyword(&["steps"])?;
        let against = p.option("against")?;
        Ok(Self { frame, omega, axes, method, seconds, steps, against })
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, _: Span) -> Result<(), Error> {
        let index = ev.frame(&self.frame)?;
        let seconds = ev.number(&self.seconds)?;
        if !(seconds.is_finite() && seconds > 0.0) {
            return Err(Error::new(self.seconds.span, ErrorKind::BadDuration(seconds)));
        }
        let steps = ev.frame_count(Some(&self.steps), 1.0)?;
        ev.next_ticks(self.steps.span, steps)?;
        let dt = seconds / steps as f64;
        let start = ev.orientation(index);
        let omega_at = |ev: &Evaluator<'_>, t: f64| -> Result<DVec3, Error> {
            let omega = ev.with_bound("t", Value::Number(t), |ev| ev.vector_value(&self.omega))?;
            // An angular velocity in the world's axes, in the parent's, for a frame placed in one.
            Ok(match self.axes {
                Axes::Body => omega,
                Axes::World => ev.world_to_parent(index, omega),
            })
        };
        let exact_at = |ev: &Evaluator<'_>, t: f64| -> Option<Result<DQuat, Error>> {
            let against = self.against.as_ref()?;
            Some(ev.with_bound("t", Value::Number(t), |ev| ev.unit_quat(against)))
        };
        let mut q = start;
        let mut orientations = Vec::with_capacity(usize::try_from(steps).unwrap_or(0).min(MAX_TICKS as usize));
        let mut errors = Vec::new();
        for k in 0..steps {
            let t = k as f64 * dt;
            let sampled = if self.method == Method::Exponential { t + dt / 2.0 } else { t };
            let omega = omega_at(ev, sampled)?;
            let w = math::pure(omega);
            q = match (self.method, self.axes) {
                (Method::Exponential, Axes::Body) => q * math::exp(w * (dt / 2.0)),
                (Method::Exponential, Axes::World) => math::exp(w * (dt / 2.0)) * q,
                (_, Axes::Body) => q + q * w * (dt / 2.0),
                (_, Axes::World) => q + w * q * (dt / 2.0),
            };
            if self.method == Method::Renormalised {
                q = q.normalize();
            }
            if !(q.is_finite() && q.length() > 0.0) {
                return Err(Error::new(self.omega.span, ErrorKind::NotFinite(q.length())));
            }
            if let Some(exact) = exact_at(ev, t + dt) {
                errors.push(math::rotation_angle_between(q, exact?).to_degrees());
            }
            orientations.push(q);
        }
        let name = &self.frame.text;
        let first_tick = ev.animate_computed(index, orientations);
        ev.start_clock(first_tick - 1, dt);
        if let Some(&last) = errors.last() {
            let plot = ev.next_plot();
            ev.plot_series(Plot::Integration { frame: name.clone() }, first_tick, errors);
            let error_name = Name { text: format!("{name}_error"), span: self.frame.span };
            ev.sample_plot(&error_name.text, plot, 1f64.to_radians(), true);
            let error = Value::Angle(last.to_radians());
            // Defined by the first `integrate … against` of the frame; a later one, or the same
            // one the next time round a `repeat`, gives it its new value.
            if ev.defined_by(&error_name.text) == Some(&format!("integrate {name}")) {
                ev.set_value(&error_name, error);
            } else {
                ev.define_value_anywhere(&error_name, Entity::Let(error), &format!("integrate {name}"))?;
            }
        }
        Ok(())
    }
}
