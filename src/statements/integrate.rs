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
use crate::model::Plot;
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
        let first_tick = ev.animate_computed(index, orientations, true);
        ev.start_clock(first_tick - 1, dt);
        self.plot_errors(ev, first_tick, errors)
    }
}

impl Integrate {
    /// One step of `dt` at the angular velocity `omega` (in the frame's parent's axes for
    /// `in world`), by the statement's method.
    fn step(&self, q: DQuat, omega: DVec3, dt: f64) -> DQuat {
        let w = math::pure(omega);
        let q = match (self.method, self.axes) {
            (Method::Exponential, Axes::Body) => q * math::exp(w * (dt / 2.0)),
            (Method::Exponential, Axes::World) => math::exp(w * (dt / 2.0)) * q,
            (_, Axes::Body) => q + q * w * (dt / 2.0),
            (_, Axes::World) => q + w * q * (dt / 2.0),
        };
        if self.method == Method::Renormalised { q.normalize() } else { q }
    }

    /// `integrate FRAME with GYRO at TIME …`: one step a sample of a table.
    fn evaluate_samples(&self, ev: &mut Evaluator<'_>, span: Span) -> Result<(), Error> {
        let index = ev.frame(&self.frame)?;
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
        let data = ev.table(table);
        let vector = |column: usize, k: usize| DVec3::from_slice(data.sample(column, k));
        let times: &[f64] = &data.columns[time].1;
        // The world's up as the body sees it, and the tilt from the gravity measured.
        let parent = ev.parent_pose(index).q;
        let up_in_body = |q: DQuat| math::sandwich(math::inverse(parent * math::normalized_or_identity(q)), DVec3::Z);
        let mut q = ev.orientation(index);
        let mut orientations = Vec::with_capacity(rows - 1);
        let (mut errors, mut tilts) = (Vec::new(), Vec::new());
        for k in 0..rows - 1 {
            let dt = times[k + 1] - times[k];
            // ω at the step's start, or the mean of the two samples around its middle; the pull
            // compares the accelerometer with the body where the step starts.
            let omega = if self.method == Method::Exponential {
                0.5 * (vector(gyro, k) + vector(gyro, k + 1))
            } else {
                vector(gyro, k)
            };
            let accel = fused.map(|(a, _)| vector(a, k));
            let mut omega = match self.axes {
                Axes::Body => omega,
                Axes::World => ev.world_to_parent(index, omega),
            };
            if let (Some(accel), Some((_, gain))) = (accel, fused) {
                omega += gain * accel.normalize_or_zero().cross(up_in_body(q));
            }
            q = self.step(q, omega, dt);
            if !(q.is_finite() && q.length() > 0.0) {
                return Err(Error::new(self.omega.span, ErrorKind::NotFinite(q.length())));
            }
            if let Some((accel, _)) = fused {
                let measured = vector(accel, k + 1);
                tilts.push(if measured == DVec3::ZERO { 0.0 } else { math::angle_between(measured, up_in_body(q)).to_degrees() });
            }
            if let Some(exact) = exact_at(ev, times[k + 1] - times[0]) {
                errors.push(math::rotation_angle_between(q, exact?).to_degrees());
            }
            orientations.push(q);
        }
        let seconds = times[rows - 1] - times[0];
        // A log's minutes of turning would trace a tangle of paths: it is drawn untraced.
        let first_tick = ev.animate_computed(index, orientations, false);
        // Replayed at the log's own speed.
        ev.time_motion(first_tick, first_tick + steps - 1, seconds);
        self.plot_errors(ev, first_tick, errors)?;
        self.plot_named(ev, Plot::Tilt { frame: self.frame.text.clone() }, "tilt", first_tick, tilts)
    }

    /// Plots the errors against the exact orientation, in degrees, and gives `FRAME_error` the
    /// last.
    fn plot_errors(&self, ev: &mut Evaluator<'_>, first_tick: u64, errors: Vec<f64>) -> Result<(), Error> {
        self.plot_named(ev, Plot::Integration { frame: self.frame.text.clone() }, "error", first_tick, errors)
    }

    /// Plots `values`, in degrees, from `first_tick`, and gives `FRAME_SUFFIX` the last.
    fn plot_named(&self, ev: &mut Evaluator<'_>, plot: Plot, suffix: &str, first_tick: u64, values: Vec<f64>) -> Result<(), Error> {
        let name = &self.frame.text;
        let Some(&last) = values.last() else { return Ok(()) };
        let index = ev.next_plot();
        ev.plot_series(plot, first_tick, values);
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
