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
//!
//! `integrate FRAME with GYRO at TIME in body by … [fused with ACCEL gain K]` steps through a
//! table's samples instead (`data`): each step's `dt` is the difference of two timestamps, and
//! ω is the gyroscope's sample at the step's start (`euler`, `renormalised`) or the mean of the
//! two around it (`exponential`). With `fused with`, a complementary filter (Mahony's, with a
//! proportional gain only) corrects the drift of roll and pitch towards the gravity the
//! accelerometer measures. With `v̂ = q⁻¹ ẑ q` the world's up as the body sees it, and `â` the
//! accelerometer's sample made unit (at rest it measures the reaction to gravity, up),
//!
//! ```text
//! e = â × v̂,    ω ← ω + K e,
//! ```
//!
//! then the step as above. `e` turns the body about the axis that brings `v̂` to `â`, at a rate
//! K times the sine of the tilt between them; it is blind to turns about gravity, so yaw still
//! drifts. K = 0 is the gyroscope alone. The tilt, the angle between `â` and `v̂`, is plotted.

use glam::{DQuat, DVec3};

use super::statement::{Statement, Syntax};
use crate::error::{Error, ErrorKind};
use crate::eval::{Entity, Evaluator};
use crate::limits::MAX_TICKS;
use crate::math;
use crate::model::envelope::Envelope;
use crate::model::{Plot, PlotData, PlotTrack};
use crate::model::integration::{Integration, Source};
use crate::data::Quantity;
use crate::syntax::ast::{Expr, ExprKind, Name};
use crate::syntax::parser::Parser;
use crate::source::Span;
use crate::value::Value;

/// The statement.
#[derive(Debug, Clone, PartialEq)]
pub struct Integrate {
    /// The frame that turns.
    pub frame: Name,
    /// The angular velocity, in radians per second, an expression of `t`; or a table's column.
    pub omega: Expr,
    /// The table's column of times, when `omega` is its column of samples.
    pub at: Option<Expr>,
    /// The table's column of accelerations and the gain of the filter that corrects towards it.
    pub fused: Option<(Expr, Expr)>,
    /// Whose axes ω is given in.
    pub axes: Axes,
    /// How each step is taken.
    pub method: Method,
    /// How long, in seconds (not with samples, whose times say).
    pub seconds: Option<Expr>,
    /// In how many steps (not with samples, one step a sample).
    pub steps: Option<Expr>,
    /// The exact orientation, an expression of `t`, if known.
    pub against: Option<Expr>,
}

pub use crate::model::integration::{Axes, Method};

impl Statement for Integrate {
    const SYNTAX: Syntax = Syntax {
        keyword: "integrate",
        forms: &[
            "integrate FRAME with OMEGA in body|world by euler|renormalised|exponential for SECONDS seconds in N steps [against EXACT]",
            "integrate FRAME with GYRO at TIME in body by euler|renormalised|exponential [fused with ACCEL gain K] [against EXACT]",
        ],
        summary: "turns a frame at an angular velocity that may change with the time t, step by step; against the exact orientation, plots how far it strays",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        let frame = p.name("the frame that turns")?;
        p.keyword(&["with"])?;
        let omega = p.expr()?;
        let at = p.option("at")?;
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
        let (mut seconds, mut steps, mut fused) = (None, None, None);
        if at.is_none() {
            p.keyword(&["for"])?;
            seconds = Some(p.expr()?);
            p.keyword(&["seconds"])?;
            p.keyword(&["in"])?;
            steps = Some(p.expr()?);
            p.keyword(&["steps"])?;
        } else if p.eat("fused") {
            p.keyword(&["with"])?;
            let accel = p.expr()?;
            p.keyword(&["gain"])?;
            fused = Some((accel, p.expr()?));
        }
        let against = p.option("against")?;
        Ok(Self { frame, omega, at, fused, axes, method, seconds, steps, against })
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, span: Span) -> Result<(), Error> {
        let (Some(seconds), Some(steps)) = (&self.seconds, &self.steps) else {
            return self.evaluate_samples(ev, span);
        };
        let index = ev.frame(&self.frame)?;
        ev.ensure_shown(index, self.frame.span)?;
        for expr in std::iter::once(&self.omega).chain(&self.against) {
            ev.no_moving_names(expr, &self.frame.text, "integrate")?;
        }
        let seconds_span = seconds.span;
        let seconds = ev.number(seconds)?;
        if !(seconds.is_finite() && seconds > 0.0) {
            return Err(Error::new(seconds_span, ErrorKind::BadDuration(seconds)));
        }
        let steps_span = steps.span;
        let steps = ev.frame_count(Some(steps), 1.0)?;
        ev.next_ticks(steps_span, steps)?;
        let dt = seconds / steps as f64;
        let start = ev.orientation(index);
        // ω may name the frame itself: its orientation as integrated so far, for a closed loop
        // (a controller that turns the frame towards a target).
        let omega_at = |ev: &Evaluator<'_>, t: f64, q: DQuat| -> Result<DVec3, Error> {
            let omega = ev.with_bound(&self.frame.text, Value::Quat(q), |ev| {
                ev.with_bound("t", Value::Number(t), |ev| ev.vector_value(&self.omega))
            })?;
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
            let omega = omega_at(ev, sampled, q)?;
            q = self.step(q, omega, dt);
            if !(q.is_finite() && q.length() > 0.0) {
                return Err(Error::new(self.omega.span, ErrorKind::NotFinite(q.length())));
            }
            if let Some(exact) = exact_at(ev, t + dt) {
                errors.push(math::rotation_angle_between(q, exact?).to_degrees());
            }
            orientations.push(q);
        }
        let first_tick = ev.animate_computed(index, orientations);
        ev.start_clock(first_tick - 1, dt);
        // Played on its own clock: SECONDS seconds, as the plots' time axes and the narration say.
        ev.time_motion(first_tick, first_tick + steps - 1, seconds);
        self.plot_errors(ev, first_tick, errors)
    }
}

impl Integrate {
    /// One step of `dt` at the angular velocity `omega` (in the frame's parent's axes for
    /// `in world`), by the statement's method.
    fn step(&self, q: DQuat, omega: DVec3, dt: f64) -> DQuat {
        crate::model::integration::step(self.method, self.axes, q, omega, dt)
    }

    /// `integrate FRAME with GYRO at TIME …`: one step a sample of a table.
    fn evaluate_samples(&self, ev: &mut Evaluator<'_>, span: Span) -> Result<(), Error> {
        let index = ev.frame(&self.frame)?;
        ev.ensure_shown(index, self.frame.span)?;
        let at = self.at.as_ref().expect("parsed with `at`, as it has no `for`");
        let (table, gyro) = column(ev, &self.omega, Quantity::AngularVelocity)?;
        let (_, time) = column_in(ev, at, Quantity::Time, table)?;
        let fused = match &self.fused {
            None => None,
            Some((accel, gain)) => {
                let (_, accel) = column_in(ev, accel, Quantity::Acceleration, table)?;
                let k = ev.number(gain)?;
                if !(k.is_finite() && k >= 0.0) {
                    return Err(Error::new(gain.span, ErrorKind::BadGain(k)));
                }
                if self.axes == Axes::World {
                    return Err(Error::new(span, ErrorKind::FusedInWorld));
                }
                Some((accel, k))
            }
        };
        let rows = ev.table(table).rows;
        if rows < 2 {
            return Err(Error::new(self.omega.span, ErrorKind::TooFewSamples));
        }
        let steps = rows as u64 - 1;
        ev.next_ticks(self.omega.span, steps)?;
        let exact_at = |ev: &Evaluator<'_>, t: f64| -> Option<Result<DQuat, Error>> {
            let against = self.against.as_ref()?;
            Some(ev.with_bound("t", Value::Number(t), |ev| ev.unit_quat(against)))
        };
        let source = Source {
            table: ev.shared_table(table),
            gyro,
            time,
            fused,
            axes: self.axes,
            method: self.method,
            parent: ev.parent_pose(index).q,
        };
        let t0 = source.table.number(time, 0, 0);
        let mut errors = Vec::new();
        // The tilt at each step, as its envelope: step `k` is drawn at `k` ticks after the first.
        let (mut tilt_drawn, mut last_tilt) = (Vec::new(), None);
        let mut tilts = Envelope::new(0, steps - 1);
        let mut each = |k: usize, q: DQuat| {
            if let Some(tilt) = source.tilt(k + 1, q) {
                last_tilt = Some(tilt);
                tilts.push(k as u64, tilt, &mut |k, tilt| {
                    tilt_drawn.push((k, tilt));
                    Ok::<(), Error>(())
                })?;
            }
            if let Some(exact) = exact_at(ev, source.table.number(time, k + 1, 0) - t0) {
                errors.push(math::rotation_angle_between(q, exact?).to_degrees());
            }
            Ok(())
        };
        let not_finite = |_, length| Error::new(self.omega.span, ErrorKind::NotFinite(length));
        let integration = Integration::run(source.clone(), ev.orientation(index), &mut each, &not_finite)?;
        tilts.finish(&mut |k, tilt| {
            tilt_drawn.push((k, tilt));
            Ok::<(), Error>(())
        })?;
        let seconds = source.table.number(time, rows - 1, 0) - t0;
        let integration = std::sync::Arc::new(integration);
        let first_tick = ev.animate_integrated(index, integration.clone());
        let last_tick = first_tick + steps - 1;
        // Replayed at the log's own speed.
        ev.time_motion(first_tick, last_tick, seconds);
        self.plot_errors(ev, first_tick, errors)?;
        let Some(last_tilt) = last_tilt else { return Ok(()) };
        let drawn = tilt_drawn.into_iter().map(|(k, tilt)| (first_tick + k, tilt)).collect();
        let data = PlotData::Tilt { first_tick, last_tick, drawn, integration };
        self.plot_data(ev, Plot::Tilt { frame: self.frame.text.clone() }, "tilt", data, last_tilt)
    }

    /// Plots the errors against the exact orientation, in degrees, and gives `FRAME_error` the
    /// last.
    fn plot_errors(&self, ev: &mut Evaluator<'_>, first_tick: u64, errors: Vec<f64>) -> Result<(), Error> {
        self.plot_named(ev, Plot::Integration { frame: self.frame.text.clone() }, "error", first_tick, errors)
    }

    /// Plots `values`, in degrees, from `first_tick`, and gives `FRAME_SUFFIX` the last.
    fn plot_named(&self, ev: &mut Evaluator<'_>, plot: Plot, suffix: &str, first_tick: u64, values: Vec<f64>) -> Result<(), Error> {
        let Some(&last) = values.last() else { return Ok(()) };
        self.plot_data(ev, plot, suffix, PlotData::Series { first_tick, values }, last)
    }

    /// Plots `data`, in degrees, and gives `FRAME_SUFFIX` its last value, `last`.
    fn plot_data(&self, ev: &mut Evaluator<'_>, plot: Plot, suffix: &str, data: PlotData, last: f64) -> Result<(), Error> {
        let name = &self.frame.text;
        let index = ev.next_plot();
        ev.push_plot(PlotTrack { plot, data });
        let value_name = Name { text: format!("{name}_{suffix}"), span: self.frame.span };
        ev.sample_plot(&value_name.text, index, 1f64.to_radians(), true);
        let value = Value::Angle(last.to_radians());
        // Defined by the first `integrate` of the frame that plots it; a later one, or the same
        // one the next time round a `repeat`, gives it its new value.
        if ev.defined_by(&value_name.text) == Some(&format!("integrate {name}")) {
            ev.set_value(&value_name, value);
        } else {
            ev.define_value_anywhere(&value_name, Entity::Let(value), &format!("integrate {name}"))?;
        }
        Ok(())
    }
}

/// The table and column an expression names (`imu.gyro`), which must hold `quantity`.
fn column(ev: &Evaluator<'_>, expr: &Expr, quantity: Quantity) -> Result<(usize, usize), Error> {
    let found = match &expr.kind {
        ExprKind::Component(base, name) => ev.table_column(base, name)?,
        _ => None,
    };
    let wanted = match quantity {
        Quantity::Time => ("a column of times", 1),
        Quantity::AngularVelocity => ("a gyroscope's column of angular velocities", 3),
        Quantity::Acceleration => ("an accelerometer's column", 3),
    };
    match found {
        Some((table, column))
            if ev.table(table).columns[column].0.unit.quantity() == quantity
                && ev.table(table).columns[column].0.width == wanted.1 =>
        {
            Ok((table, column))
        }
        _ => Err(Error::new(expr.span, ErrorKind::NotAColumn { wanted: wanted.0 })),
    }
}

/// As [`column`], in the table `table`.
fn column_in(ev: &Evaluator<'_>, expr: &Expr, quantity: Quantity, table: usize) -> Result<(usize, usize), Error> {
    let found = column(ev, expr, quantity)?;
    if found.0 != table {
        return Err(Error::new(expr.span, ErrorKind::OtherTable));
    }
    Ok(found)
}
