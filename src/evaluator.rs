//! The syntax tree → an evaluated [`Lesson`]: every number computed, every motion sampled,
//! every `expect` tested.

use std::collections::HashMap;

use glam::{DQuat, DVec3};

use crate::ast::{Axis, BinaryOp, Expr, ExprKind, Name, Script, Space, Statement, StatementKind, Unit, Value};
use crate::error::{Error, ErrorKind};
use crate::format;
use crate::lesson::{Check, FrameTrack, Lesson, Named, Path, Sample, Step, Strip, Tracer, VectorTrack};
use crate::math;
use crate::parser::{CONSTANTS, FUNCTIONS};
use crate::source::{Source, Span};
use crate::suggestion::suggest;

/// The tolerance of an `expect` without `within`.
pub const DEFAULT_TOLERANCE: f64 = 1e-9;

/// How far a frame's quaternion may be from unit length before it is an error. Within this it is
/// normalised, so `(0.7071068, 0.7071068, 0, 0)` is accepted as the note's `q_x`.
pub const UNIT_TOLERANCE: f64 = 1e-6;

/// The most animation frames one lesson may ask for.
pub const MAX_TICKS: u64 = 2_000_000;

/// The largest angle a rotation may have: a thousand turns.
pub const MAX_ANGLE_DEG: f64 = 360_000.0;

/// A rotation without `frames` takes one animation frame per this many degrees.
pub const DEGREES_PER_FRAME: f64 = 3.0;

/// The most points a traced path keeps, whatever the number of frames.
pub const MAX_PATH_POINTS: u64 = 181;

/// The name step 0 goes by.
pub const FIRST_STEP_TITLE: &str = "Start";

/// Evaluates a parsed lesson.
///
/// `parse_failed` says that some lines could not be parsed: the statements that were are still
/// evaluated, for the errors each has on its own, but no `expect` is tested, since the state is
/// incomplete (see also [`crate::error::ErrorKind::may_be_defined_on`]). Likewise, after a statement
/// fails, no later `expect` is tested; a failed `expect` itself changes nothing.
///
/// # Errors
///
/// Every error found, in the order of the text.
pub fn evaluate(source: &Source, script: &Script, parse_failed: bool) -> std::result::Result<Lesson, Vec<Error>> {
    let mut evaluator = Evaluator::new(source, parse_failed);
    for statement in &script.statements {
        if let Err(error) = evaluator.statement(statement) {
            // A failed check changes nothing; any other error leaves the state unlike the
            // teacher meant it.
            evaluator.unreliable |= !matches!(*error.kind, ErrorKind::ExpectFailed { .. });
            evaluator.errors.push(error);
        }
    }
    evaluator.finish()
}

#[derive(Debug, Clone, Copy)]
enum Entity {
    Frame(usize),
    Vector(usize),
}

impl Entity {
    fn noun(self) -> &'static str {
        match self {
            Self::Frame(_) => "frame",
            Self::Vector(_) => "vector",
        }
    }
}

struct Evaluator<'a> {
    source: &'a Source,
    /// Set once anything went wrong: from then on the state may not be what the teacher meant,
    /// so `expect`s are no longer tested (their failures would only echo the first error).
    unreliable: bool,
    title: Option<(String, Span)>,
    names: HashMap<String, (Entity, Span)>,
    frames: Vec<FrameTrack>,
    vectors: Vec<VectorTrack>,
    paths: Vec<Path>,
    steps: Vec<Step>,
    /// The tick of the latest sample.
    tick: u64,
    errors: Vec<Error>,
}

/// A number or an angle (in radians): expressions keep track of which, so that `90` where an
/// angle is needed, or `1 + 45deg`, is an error rather than a surprise.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Quantity {
    Number(f64),
    Angle(f64),
}

type Result<T> = std::result::Result<T, Error>;

/// An `expect`'s actual and expected components, and how to write them.
type Compared = (Vec<f64>, Vec<f64>, fn(&[f64]) -> String);

impl<'a> Evaluator<'a> {
    fn new(source: &'a Source, parse_failed: bool) -> Self {
        let first = Step {
            index: 0,
            title: FIRST_STEP_TITLE.into(),
            narration: String::new(),
            first_tick: 0,
            frames: Vec::new(),
            vectors: Vec::new(),
            checks: Vec::new(),
        };
        Self {
            source,
            unreliable: parse_failed,
            title: None,
            names: HashMap::new(),
            frames: Vec::new(),
            vectors: Vec::new(),
            paths: Vec::new(),
            steps: vec![first],
            tick: 0,
            errors: Vec::new(),
        }
    }

    fn finish(mut self) -> std::result::Result<Lesson, Vec<Error>> {
        self.close_step();
        if !self.errors.is_empty() {
            self.errors.sort_by_key(|error| error.span.start);
            return Err(self.errors);
        }
        let title = self.title.map_or_else(|| default_title(self.source.name()), |(title, _)| title);
        Ok(Lesson {
            title,
            file: self.source.name().to_owned(),
            steps: self.steps,
            frames: self.frames,
            vectors: self.vectors,
            paths: self.paths,
            ticks: self.tick + 1,
        })
    }

    fn current_step(&mut self) -> &mut Step {
        self.steps.last_mut().expect("there is always step 0")
    }

    /// Records the state at the end of the current step.
    fn close_step(&mut self) {
        let frames = self.frames.iter().map(|f| Named { name: f.name.clone(), value: last(&f.samples) }).collect();
        let vectors = self.vectors.iter().map(|v| Named { name: v.name.clone(), value: last(&v.samples) }).collect();
        let step = self.current_step();
        step.frames = frames;
        step.vectors = vectors;
    }

    fn statement(&mut self, statement: &Statement) -> Result<()> {
        match &statement.kind {
            StatementKind::Lesson(text) => {
                if let Some((_, first)) = &self.title {
                    return Err(Error::new(text.span, ErrorKind::SecondTitle { first: *first }));
                }
                self.title = Some((text.text.clone(), text.span));
            }
            StatementKind::Say(text) => {
                let narration = &mut self.current_step().narration;
                if !narration.is_empty() {
                    narration.push_str("\n\n");
                }
                narration.push_str(&text.text);
            }
            StatementKind::Step(text) => {
                self.close_step();
                self.tick = self.next_ticks(text.span, 1)?;
                let index = self.steps.len();
                let first_tick = self.tick;
                self.steps.push(Step {
                    index,
                    title: text.text.clone(),
                    narration: String::new(),
                    first_tick,
                    frames: Vec::new(),
                    vectors: Vec::new(),
                    checks: Vec::new(),
                });
            }
            StatementKind::Frame { name, value, at } => {
                let q = value.as_ref().map_or(Ok(DQuat::IDENTITY), |value| self.quat_value(value));
                let position = at.as_ref().map_or(Ok(DVec3::ZERO), |at| self.vec_value(at));
                // The name is defined even if its value is wrong, so that later lines using it
                // are not reported too.
                self.define(name, Entity::Frame(self.frames.len()))?;
                let tick = self.tick;
                let samples = vec![Sample { tick, value: *q.as_ref().unwrap_or(&DQuat::IDENTITY) }];
                let position_value = *position.as_ref().unwrap_or(&DVec3::ZERO);
                self.frames.push(FrameTrack { name: name.text.clone(), position: position_value, samples });
                q?;
                position?;
            }
            StatementKind::Vector { name, value, at } => {
                let v = self.vec_value(value);
                let origin = at.as_ref().map_or(Ok(DVec3::ZERO), |at| self.vec_value(at));
                self.define(name, Entity::Vector(self.vectors.len()))?;
                self.new_vector(name, *v.as_ref().unwrap_or(&DVec3::ZERO), *origin.as_ref().unwrap_or(&DVec3::ZERO));
                v?;
                origin?;
            }
            StatementKind::Rotate { target, space, axis, angle, frames } => {
                self.rotate(target, *space, axis, angle, frames.as_ref())?;
            }
            StatementKind::Map { frame, axis, name } => {
                let mapped = self.frame(frame).and_then(|index| {
                    let world_from_body = last(&self.frames[index].samples);
                    Ok((math::local_to_world(world_from_body, self.axis(axis)?), self.frames[index].position))
                });
                self.define(name, Entity::Vector(self.vectors.len()))?;
                let (v, origin) = *mapped.as_ref().unwrap_or(&(DVec3::ZERO, DVec3::ZERO));
                self.new_vector(name, v, origin);
                mapped?;
            }
            StatementKind::Slerp { frame, target, frames } => self.slerp(frame, target, frames.as_ref())?,
            StatementKind::Expect { name, value, tolerance, up_to_sign } => {
                self.expect(statement, name, value, tolerance.as_ref(), *up_to_sign)?;
            }
        }
        Ok(())
    }

    fn define(&mut self, name: &Name, entity: Entity) -> Result<()> {
        if matches!(name.text.as_str(), "x" | "y" | "z") {
            return Err(Error::new(name.span, ErrorKind::ReservedName(name.text.clone())));
        }
        if let Some((_, first)) = self.names.get(&name.text) {
            return Err(Error::new(name.span, ErrorKind::Duplicate { name: name.text.clone(), first: *first }));
        }
        self.names.insert(name.text.clone(), (entity, name.span));
        Ok(())
    }

    fn new_vector(&mut self, name: &Name, value: DVec3, origin: DVec3) {
        let tick = self.tick;
        self.vectors.push(VectorTrack { name: name.text.clone(), origin, samples: vec![Sample { tick, value }] });
    }

    fn lookup(&self, name: &Name, wanted: &'static str) -> Result<Entity> {
        match self.names.get(&name.text) {
            Some((entity, _)) => Ok(*entity),
            None => {
                let suggestion = suggest(&name.text, self.names.keys().map(String::as_str));
                let error =
                    Error::new(name.span, ErrorKind::UnknownName { name: name.text.clone(), wanted, suggestion });
                Err(error)
            }
        }
    }

    fn frame(&self, name: &Name) -> Result<usize> {
        match self.lookup(name, "frame")? {
            Entity::Frame(index) => Ok(index),
            other => Err(wrong_kind(name, other, "frame")),
        }
    }

    fn vector(&self, name: &Name) -> Result<usize> {
        match self.lookup(name, "vector")? {
            Entity::Vector(index) => Ok(index),
            other => Err(wrong_kind(name, other, "vector")),
        }
    }

    // --- Motions ---

    /// Reserves `count` more ticks, returning the last.
    fn next_ticks(&self, span: Span, count: u64) -> Result<u64> {
        let last = self.tick.saturating_add(count);
        if last >= MAX_TICKS {
            return Err(Error::new(span, ErrorKind::TooManyFrames { max: MAX_TICKS }));
        }
        Ok(last)
    }

    fn frame_count(&self, frames: Option<&Expr>, default: f64) -> Result<u64> {
        let Some(expr) = frames else {
            return Ok(default.ceil().clamp(1.0, MAX_TICKS as f64) as u64);
        };
        let found = self.number(expr)?;
        if found.fract() != 0.0 || found < 1.0 || found >= MAX_TICKS as f64 {
            return Err(Error::new(expr.span, ErrorKind::FrameCount { max: MAX_TICKS - 1, found }));
        }
        Ok(found as u64)
    }

    fn rotate(&mut self, target: &Name, space: Space, axis: &Axis, angle: &Expr, frames: Option<&Expr>) -> Result<()> {
        let entity = self.lookup(target, "frame or vector")?;
        let axis_value = self.axis(axis)?;
        let angle_rad = self.angle(angle)?;
        math::unit_axis(axis_value).map_err(|e| Error::new(axis.span(), e.into()))?;
        let count = self.frame_count(frames, angle_rad.to_degrees().abs() / DEGREES_PER_FRAME)?;
        let end_tick = self.next_ticks(angle.span, count)?;
        match entity {
            Entity::Frame(index) => {
                let start = last(&self.frames[index].samples);
                let axis_in_world = match space {
                    Space::Global => axis_value,
                    Space::Local | Space::LocalRight => math::local_to_world(start, axis_value),
                };
                let end = match space {
                    Space::Global => math::rotate_global(start, axis_value, angle_rad),
                    Space::Local => math::rotate_local(start, axis_value, angle_rad),
                    Space::LocalRight => math::rotate_local_right(start, axis_value, angle_rad),
                }
                .map_err(|e| Error::new(axis.span(), e.into()))?;
                let at = |t: f64| math::rotate_global(start, axis_in_world, angle_rad * t).unwrap_or(start);
                self.animate_frame(index, count, end_tick, at, end);
            }
            Entity::Vector(index) => {
                if space != Space::Global {
                    return Err(Error::new(target.span, ErrorKind::LocalAxisOfVector(target.text.clone())));
                }
                let q =
                    math::quat_from_axis_angle(axis_value, angle_rad).map_err(|e| Error::new(axis.span(), e.into()))?;
                let start = last(&self.vectors[index].samples);
                let at = |t: f64| {
                    math::quat_from_axis_angle(axis_value, angle_rad * t).map_or(start, |g| math::sandwich(g, start))
                };
                self.animate_vector(index, count, end_tick, at, math::sandwich(q, start));
            }
        }
        Ok(())
    }

    fn slerp(&mut self, frame: &Name, target: &Name, frames: Option<&Expr>) -> Result<()> {
        let index = self.frame(frame)?;
        let target_index = self.frame(target)?;
        let start = last(&self.frames[index].samples);
        let end = last(&self.frames[target_index].samples);
        let angle = math::rotation_angle_between(start, end);
        let count = self.frame_count(frames, angle.to_degrees() / DEGREES_PER_FRAME)?;
        let end_tick = self.next_ticks(frame.span, count)?;
        let at = |t: f64| math::slerp(start, end, t);
        self.animate_frame(index, count, end_tick, at, at(1.0));
        Ok(())
    }

    /// Samples a frame's motion over `count` ticks ending at `end_tick`, `at(t)` for `t` in
    /// `(0, 1)` and exactly `end` at the last, and records the paths its axis tips trace.
    fn animate_frame(&mut self, index: usize, count: u64, end_tick: u64, at: impl Fn(f64) -> DQuat, end: DQuat) {
        let start_tick = self.tick;
        let track = &mut self.frames[index];
        track.samples.extend((1..count).map(|k| Sample { tick: start_tick + k, value: at(k as f64 / count as f64) }));
        track.samples.push(Sample { tick: end_tick, value: end });
        let position = track.position;
        let strips = (0..3)
            .map(|axis| Strip {
                tracer: Tracer::Axis(axis),
                points: path_parameters(count)
                    .map(|t| position + math::local_to_world(at(t), math::BODY_AXES[axis]))
                    .collect(),
            })
            .collect();
        let owner = track.name.clone();
        self.push_path(owner, start_tick, strips);
        self.tick = end_tick;
    }

    fn animate_vector(&mut self, index: usize, count: u64, end_tick: u64, at: impl Fn(f64) -> DVec3, end: DVec3) {
        let start_tick = self.tick;
        let track = &mut self.vectors[index];
        track.samples.extend((1..count).map(|k| Sample { tick: start_tick + k, value: at(k as f64 / count as f64) }));
        track.samples.push(Sample { tick: end_tick, value: end });
        let origin = track.origin;
        let strips =
            vec![Strip { tracer: Tracer::Vector, points: path_parameters(count).map(|t| origin + at(t)).collect() }];
        let owner = track.name.clone();
        self.push_path(owner, start_tick, strips);
        self.tick = end_tick;
    }

    fn push_path(&mut self, owner: String, tick: u64, strips: Vec<Strip>) {
        let number = 1 + self.paths.iter().filter(|p| p.owner == owner).count();
        self.paths.push(Path { owner, number, tick, strips });
    }

    // --- Checks ---

    fn expect(
        &mut self,
        statement: &Statement,
        name: &Name,
        value: &Value,
        tolerance: Option<&Expr>,
        up_to_sign: bool,
    ) -> Result<()> {
        let tolerance = match tolerance {
            None => DEFAULT_TOLERANCE,
            Some(expr) => {
                let tolerance = self.number(expr)?;
                if tolerance.is_nan() || tolerance <= 0.0 {
                    return Err(Error::new(expr.span, ErrorKind::BadTolerance(tolerance)));
                }
                tolerance
            }
        };
        let entity = self.lookup(name, "frame or vector")?;
        let (actual, expected, write): Compared = match entity {
            Entity::Frame(index) => {
                let actual = last(&self.frames[index].samples);
                let expected = self.quat_value_raw(value)?;
                (wxyz(actual).to_vec(), wxyz(expected).to_vec(), |c| format!("(w, x, y, z) = {}", tuple(c)))
            }
            Entity::Vector(index) => {
                let actual = last(&self.vectors[index].samples);
                let expected = self.vec_value(value)?;
                (actual.to_array().to_vec(), expected.to_array().to_vec(), |c| format!("(x, y, z) = {}", tuple(c)))
            }
        };
        if self.unreliable {
            return Ok(());
        }
        let difference = |sign: f64| -> Vec<f64> { actual.iter().zip(&expected).map(|(a, e)| a - sign * e).collect() };
        let max = |d: &[f64]| d.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        let mut diff = difference(1.0);
        let negative_matches = !up_to_sign && max(&difference(-1.0)) <= tolerance;
        let mut expected_shown = expected.clone();
        if up_to_sign && max(&difference(-1.0)) < max(&diff) {
            diff = difference(-1.0);
            expected_shown = expected.iter().map(|e| -e).collect();
        }
        let max_difference = max(&diff);
        if max_difference.is_nan() || max_difference > tolerance {
            return Err(Error::new(
                statement.span,
                ErrorKind::ExpectFailed {
                    name: name.text.clone(),
                    expected: write(&expected_shown),
                    actual: write(&actual),
                    difference: write(&diff),
                    max_difference,
                    tolerance,
                    up_to_sign,
                    negative_matches,
                },
            ));
        }
        let line = self.source.position(statement.span.start).line + 1;
        let text = self.source.slice(statement.span).to_owned();
        self.current_step().checks.push(Check { text, line, max_difference });
        Ok(())
    }

    // --- Values ---

    fn quat_value(&self, value: &Value) -> Result<DQuat> {
        let q = self.quat_value_raw(value)?;
        let norm = q.length();
        if (norm - 1.0).abs() > UNIT_TOLERANCE {
            return Err(Error::new(value.span(), ErrorKind::NotUnit { norm }));
        }
        Ok(q / norm)
    }

    /// A quaternion `(w, x, y, z)` or a frame's current orientation, as written (not normalised).
    fn quat_value_raw(&self, value: &Value) -> Result<DQuat> {
        match value {
            Value::Tuple(items, span) => {
                let [w, x, y, z] = self.numbers(items, *span, "a quaternion (w, x, y, z)")?;
                Ok(DQuat::from_xyzw(x, y, z, w))
            }
            Value::Named(name) => Ok(last(&self.frames[self.frame(name)?].samples)),
        }
    }

    fn vec_value(&self, value: &Value) -> Result<DVec3> {
        match value {
            Value::Tuple(items, span) => Ok(DVec3::from_array(self.numbers(items, *span, "a vector (x, y, z)")?)),
            Value::Named(name) => Ok(last(&self.vectors[self.vector(name)?].samples)),
        }
    }

    fn axis(&self, axis: &Axis) -> Result<DVec3> {
        match axis {
            Axis::Basis(index, _) => Ok(math::BODY_AXES[*index]),
            Axis::Tuple(items, span) => Ok(DVec3::from_array(self.numbers(items, *span, "an axis (ax, ay, az)")?)),
            Axis::Named(name) => Ok(last(&self.vectors[self.vector(name)?].samples)),
        }
    }

    fn numbers<const N: usize>(&self, items: &[Expr], span: Span, what: &'static str) -> Result<[f64; N]> {
        if items.len() != N {
            return Err(Error::new(span, ErrorKind::TupleLength { what, expected: N, found: items.len() }));
        }
        let mut values = [0.0; N];
        for (value, item) in values.iter_mut().zip(items) {
            *value = self.number(item)?;
        }
        Ok(values)
    }

    // --- Expressions ---

    fn number(&self, expr: &Expr) -> Result<f64> {
        match self.quantity(expr)? {
            Quantity::Number(value) => Ok(value),
            Quantity::Angle(_) => Err(Error::new(expr.span, ErrorKind::UnexpectedAngle)),
        }
    }

    /// An angle, in radians.
    fn angle(&self, expr: &Expr) -> Result<f64> {
        match self.quantity(expr)? {
            Quantity::Angle(value) if value.to_degrees().abs() > MAX_ANGLE_DEG => {
                Err(Error::new(expr.span, ErrorKind::AngleTooLarge { max_deg: MAX_ANGLE_DEG }))
            }
            Quantity::Angle(value) => Ok(value),
            Quantity::Number(_) => Err(Error::new(expr.span, ErrorKind::AngleWithoutUnit)),
        }
    }

    fn quantity(&self, expr: &Expr) -> Result<Quantity> {
        use Quantity::{Angle, Number};
        let value = match &expr.kind {
            ExprKind::Number(value) => Number(*value),
            ExprKind::Constant(name) => match CONSTANTS.iter().find(|(c, _)| *c == name.text) {
                Some((_, value)) => Number(*value),
                None => {
                    let candidates = CONSTANTS.iter().map(|(c, _)| *c).chain(["deg", "rad"]);
                    let suggestion = suggest(&name.text, candidates);
                    return Err(Error::new(
                        name.span,
                        ErrorKind::UnknownConstant { name: name.text.clone(), suggestion },
                    ));
                }
            },
            ExprKind::Negate(inner) => match self.quantity(inner)? {
                Number(x) => Number(-x),
                Angle(x) => Angle(-x),
            },
            ExprKind::Unit(inner, unit) => {
                let factor = match unit {
                    Unit::Degrees => std::f64::consts::PI / 180.0,
                    Unit::Radians => 1.0,
                };
                match self.quantity(inner)? {
                    Number(x) => Angle(x * factor),
                    Angle(_) => return Err(Error::new(expr.span, ErrorKind::UnitTwice)),
                }
            }
            ExprKind::Binary(op, left, right) => {
                let (l, r) = (self.quantity(left)?, self.quantity(right)?);
                let mismatch = |text: &str| Err(Error::new(expr.span, ErrorKind::Units(text.into())));
                match (op, l, r) {
                    (BinaryOp::Add, Number(a), Number(b)) => Number(a + b),
                    (BinaryOp::Add, Angle(a), Angle(b)) => Angle(a + b),
                    (BinaryOp::Sub, Number(a), Number(b)) => Number(a - b),
                    (BinaryOp::Sub, Angle(a), Angle(b)) => Angle(a - b),
                    (BinaryOp::Add | BinaryOp::Sub, _, _) => {
                        return mismatch("cannot add or subtract an angle and a plain number");
                    }
                    (BinaryOp::Mul, Number(a), Number(b)) => Number(a * b),
                    (BinaryOp::Mul, Angle(a), Number(b)) | (BinaryOp::Mul, Number(a), Angle(b)) => Angle(a * b),
                    (BinaryOp::Mul, Angle(_), Angle(_)) => return mismatch("cannot multiply two angles"),
                    (BinaryOp::Div, Number(a), Number(b)) => Number(a / b),
                    (BinaryOp::Div, Angle(a), Number(b)) => Angle(a / b),
                    (BinaryOp::Div, Angle(a), Angle(b)) => Number(a / b),
                    (BinaryOp::Div, Number(_), Angle(_)) => {
                        return mismatch("cannot divide a plain number by an angle");
                    }
                    (BinaryOp::Pow, Number(a), Number(b)) => Number(a.powf(b)),
                    (BinaryOp::Pow, _, _) => return mismatch("powers take plain numbers, not angles"),
                }
            }
            ExprKind::Call(function, args) => self.call(function, args)?,
        };
        let (Number(x) | Angle(x)) = value;
        if !x.is_finite() {
            return Err(Error::new(expr.span, ErrorKind::NotFinite(x)));
        }
        Ok(value)
    }

    fn call(&self, function: &Name, args: &[Expr]) -> Result<Quantity> {
        let Some(&(name, arity)) = FUNCTIONS.iter().find(|(f, _)| *f == function.text) else {
            let suggestion = suggest(&function.text, FUNCTIONS.iter().map(|(f, _)| *f));
            return Err(Error::new(
                function.span,
                ErrorKind::UnknownFunction { name: function.text.clone(), suggestion },
            ));
        };
        if args.len() != arity {
            let error = ErrorKind::ArgumentCount { function: name.into(), expected: arity, found: args.len() };
            return Err(Error::new(function.span, error));
        }
        // Trigonometric functions take an angle, or a plain number as radians.
        let radians = |expr: &Expr| -> Result<f64> {
            match self.quantity(expr)? {
                Quantity::Number(x) | Quantity::Angle(x) => Ok(x),
            }
        };
        let value = match name {
            "sin" => radians(&args[0])?.sin(),
            "cos" => radians(&args[0])?.cos(),
            "tan" => radians(&args[0])?.tan(),
            "sqrt" => self.number(&args[0])?.sqrt(),
            "asin" => self.number(&args[0])?.asin(),
            "acos" => self.number(&args[0])?.acos(),
            "atan" => self.number(&args[0])?.atan(),
            "atan2" => self.number(&args[0])?.atan2(self.number(&args[1])?),
            "abs" => {
                return Ok(match self.quantity(&args[0])? {
                    Quantity::Number(x) => Quantity::Number(x.abs()),
                    Quantity::Angle(x) => Quantity::Angle(x.abs()),
                });
            }
            "exp" => self.number(&args[0])?.exp(),
            _ => unreachable!("every function of FUNCTIONS is evaluated"),
        };
        Ok(Quantity::Number(value))
    }
}

fn wrong_kind(name: &Name, found: Entity, wanted: &'static str) -> Error {
    Error::new(name.span, ErrorKind::WrongKind { name: name.text.clone(), found: found.noun(), wanted })
}

fn last<T: Copy>(samples: &[Sample<T>]) -> T {
    samples.last().expect("a track has a sample from its definition on").value
}

fn wxyz(q: DQuat) -> [f64; 4] {
    [q.w, q.x, q.y, q.z]
}

fn tuple(components: &[f64]) -> String {
    let parts: Vec<String> = components.iter().map(|&c| format::fixed(c)).collect();
    format!("({})", parts.join(", "))
}

/// The parameters `t` at which a motion of `count` frames is traced: from 0 to 1, at most
/// [`MAX_PATH_POINTS`] of them.
fn path_parameters(count: u64) -> impl Iterator<Item = f64> {
    let segments = count.min(MAX_PATH_POINTS - 1);
    (0..=segments).map(move |k| k as f64 / segments as f64)
}

/// The title of a lesson without `lesson "…"`: its file name without the extension.
fn default_title(file: &str) -> String {
    std::path::Path::new(file).file_stem().map_or_else(|| file.to_owned(), |stem| stem.to_string_lossy().into_owned())
}
