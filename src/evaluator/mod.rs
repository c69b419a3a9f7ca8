//! The syntax tree → an evaluated [`Lesson`]: every number computed, every motion sampled,
//! every `expect` tested.
//!
//! [`expr`] evaluates expressions; [`motion`] samples rotations and interpolations over
//! animation frames; this module walks the statements and keeps the state.

mod expr;
mod motion;

use std::collections::HashMap;

use glam::{DQuat, DVec3};

use crate::ast::{Expr, Name, Narration, Plotted, Relation, Script, Statement, StatementKind};
use crate::error::{Error, ErrorKind};
use crate::lesson::{Check, FrameTrack, Lesson, Named, Path, PlotTrack, Sample, Step, VectorTrack};
use crate::source::{Source, Span};
use crate::suggestion::suggest;
use crate::value::Value;

/// The tolerance of an `expect` without `within`.
pub const DEFAULT_TOLERANCE: f64 = 1e-9;

/// How far a student's answer to an `ask` may be off, without `within`: two decimals.
pub const ANSWER_TOLERANCE: f64 = 0.01;

/// How far a frame's quaternion may be from unit length before it is an error. Within this it is
/// normalised, so `(0.7071068, 0.7071068, 0, 0)` is accepted as the note's `q_x`.
pub const UNIT_TOLERANCE: f64 = 1e-6;

/// The most animation frames one lesson may ask for.
pub const MAX_TICKS: u64 = 2_000_000;

/// The most small rotations one `drift` may compose.
pub const MAX_DRIFT_STEPS: u64 = 10_000_000;

/// The most steps one lesson may have.
pub const MAX_STEPS: usize = 2_000;

/// The most frames, vectors, `let`s and `symbol`s one lesson may define.
pub const MAX_NAMES: usize = 1_000;

/// After this many errors a lesson is not read further: the first ones are what a teacher
/// fixes first, and a file of garbage must not take minutes to reject.
pub const MAX_ERRORS: usize = 100;

/// The largest angle a rotation may have: a thousand turns.
pub const MAX_ANGLE_DEG: f64 = 360_000.0;

/// A rotation without `frames` takes one animation frame per this many degrees.
pub const DEGREES_PER_FRAME: f64 = 3.0;

/// The most points a traced path keeps, whatever the number of frames.
pub const MAX_PATH_POINTS: u64 = 181;

/// The name step 0 goes by.
pub const FIRST_STEP_TITLE: &str = "Start";

/// Names that mean something already: axes, quaternion units, constants.
pub const RESERVED: [&str; 8] = ["x", "y", "z", "i", "j", "k", "pi", "tau"];

/// Evaluates a parsed lesson.
///
/// `parse_failed` says that some lines could not be parsed: the statements that were are still
/// evaluated, for the errors each has on its own, but no `expect` is tested, since the state is
/// incomplete (see also [`crate::error::ErrorKind::may_be_defined_on`]). Likewise, after a
/// statement fails, no later `expect` is tested; a failed `expect` itself changes nothing.
///
/// # Errors
///
/// Every error found, in the order of the text.
pub fn evaluate(source: &Source, script: &Script, parse_failed: bool) -> std::result::Result<Lesson, Vec<Error>> {
    let mut evaluator = Evaluator::new(source, parse_failed);
    for statement in &script.statements {
        if evaluator.errors.len() >= MAX_ERRORS {
            break;
        }
        if let Err(error) = evaluator.statement(statement) {
            // A failed check changes nothing; any other error leaves the state unlike the
            // teacher meant it.
            evaluator.unreliable |= !matches!(*error.kind, ErrorKind::ExpectFailed { .. });
            evaluator.errors.push(error);
        }
    }
    evaluator.finish()
}

/// What a name stands for.
#[derive(Debug, Clone, Copy)]
enum Entity {
    Frame(usize),
    Vector(usize),
    Let(Value),
    Symbol(f64),
}

impl Entity {
    fn noun(self) -> &'static str {
        match self {
            Self::Frame(_) => "frame",
            Self::Vector(_) => "vector",
            Self::Let(_) => "value",
            Self::Symbol(_) => "symbol",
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
    /// `let`s and `symbol`s in the order defined, with the text of their definitions.
    lets: Vec<(String, String)>,
    frames: Vec<FrameTrack>,
    vectors: Vec<VectorTrack>,
    paths: Vec<Path>,
    /// How many paths each frame or vector has traced.
    path_counts: HashMap<String, usize>,
    plots: Vec<PlotTrack>,
    /// The ticks of each animated motion, first and last.
    motions: Vec<(u64, u64)>,
    /// For each frame, what `plot` asked to follow.
    plotted: HashMap<usize, Vec<Plotted>>,
    steps: Vec<Step>,
    /// The tick of the latest sample.
    tick: u64,
    errors: Vec<Error>,
}

type Result<T> = std::result::Result<T, Error>;

impl<'a> Evaluator<'a> {
    fn new(source: &'a Source, parse_failed: bool) -> Self {
        Self {
            source,
            unreliable: parse_failed,
            title: None,
            names: HashMap::new(),
            lets: Vec::new(),
            frames: Vec::new(),
            vectors: Vec::new(),
            paths: Vec::new(),
            path_counts: HashMap::new(),
            plots: Vec::new(),
            motions: Vec::new(),
            plotted: HashMap::new(),
            steps: vec![new_step(0, FIRST_STEP_TITLE.into(), 0)],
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
            plots: self.plots,
            motions: self.motions,
            cut: false,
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
        let lets = self
            .lets
            .iter()
            .filter_map(|(name, _)| match self.names.get(name) {
                Some((Entity::Let(value), _)) => Some(Named { name: name.clone(), value: *value }),
                Some((Entity::Symbol(value), _)) => Some(Named { name: name.clone(), value: Value::Number(*value) }),
                _ => None,
            })
            .collect();
        let step = self.current_step();
        step.frames = frames;
        step.vectors = vectors;
        step.lets = lets;
    }

    fn say(&mut self, text: &str) {
        let narration = &mut self.current_step().narration;
        if !narration.is_empty() {
            narration.push_str("\n\n");
        }
        narration.push_str(text);
    }

    fn statement(&mut self, statement: &Statement) -> Result<()> {
        match &statement.kind {
            StatementKind::Lesson(text) => {
                if let Some((_, first)) = &self.title {
                    return Err(Error::new(text.span, ErrorKind::SecondTitle { first: *first }));
                }
                self.title = Some((text.text.clone(), text.span));
            }
            StatementKind::Say(narration) => {
                let text = self.narration(narration)?;
                self.say(&text);
            }
            StatementKind::Step(text) => {
                if self.steps.len() > MAX_STEPS {
                    return Err(Error::new(text.span, ErrorKind::TooMany { what: "steps", max: MAX_STEPS }));
                }
                self.close_step();
                self.tick = self.next_ticks(text.span, 1)?;
                let index = self.steps.len();
                let first_tick = self.tick;
                self.steps.push(new_step(index, text.text.clone(), first_tick));
            }
            StatementKind::Frame { name, value, at } => {
                let q = value.as_ref().map_or(Ok(DQuat::IDENTITY), |value| self.unit_quat(value));
                let position = at.as_ref().map_or(Ok(DVec3::ZERO), |at| self.vector_value(at));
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
            StatementKind::Vector { name, value, frame, at, color } => {
                let v = self.vector_value(value);
                let origin = at.as_ref().map_or(Ok(DVec3::ZERO), |at| self.vector_value(at));
                let in_frame = frame.as_ref().map(|f| self.frame(f)).transpose();
                let rgb = color.as_ref().map(color_of).transpose();
                self.define(name, Entity::Vector(self.vectors.len()))?;
                let frame_name = in_frame.as_ref().ok().copied().flatten().map(|i| self.frames[i].name.clone());
                let track = VectorTrack {
                    name: name.text.clone(),
                    frame: frame_name,
                    origin: *origin.as_ref().unwrap_or(&DVec3::ZERO),
                    color: rgb.as_ref().ok().copied().flatten(),
                    samples: vec![Sample { tick: self.tick, value: *v.as_ref().unwrap_or(&DVec3::ZERO) }],
                };
                self.vectors.push(track);
                v?;
                origin?;
                in_frame?;
                rgb?;
            }
            StatementKind::Let { name, value } => {
                let result = self.value(value);
                self.define(name, Entity::Let(*result.as_ref().unwrap_or(&Value::Number(0.0))))?;
                self.lets.push((name.text.clone(), self.source.slice(value.span).to_owned()));
                result?;
            }
            StatementKind::Symbol { name, value } => {
                let result = self.number(value);
                self.define(name, Entity::Symbol(*result.as_ref().unwrap_or(&0.0)))?;
                self.lets.push((name.text.clone(), self.source.slice(value.span).to_owned()));
                result?;
            }
            StatementKind::Rotate { target, how, frames } => self.rotate(target, how, frames.as_ref())?,
            StatementKind::Multiply { target, by, frames } => self.multiply(target, by, frames.as_ref())?,
            StatementKind::Map { frame, axis, name, color } => {
                let mapped = self.frame(frame).and_then(|index| {
                    let world_from_body = last(&self.frames[index].samples);
                    Ok((
                        crate::math::local_to_world(world_from_body, self.vector_value(axis)?),
                        self.frames[index].position,
                    ))
                });
                let rgb = color.as_ref().map(color_of).transpose();
                self.define(name, Entity::Vector(self.vectors.len()))?;
                let (v, origin) = *mapped.as_ref().unwrap_or(&(DVec3::ZERO, DVec3::ZERO));
                let color = rgb.as_ref().ok().copied().flatten();
                self.vectors.push(VectorTrack {
                    name: name.text.clone(),
                    frame: None,
                    origin,
                    color,
                    samples: vec![Sample { tick: self.tick, value: v }],
                });
                mapped?;
                rgb?;
            }
            StatementKind::Euler { frame, order, sequence, angles, frames } => {
                self.euler(frame, *order, sequence, angles, frames.as_ref())?;
            }
            StatementKind::Interpolate { frame, target, method, long, frames } => {
                self.interpolate(frame, target, method, *long, frames.as_ref())?;
            }
            StatementKind::Plot { frame, quantity } => {
                let index = self.frame(frame)?;
                let wanted = self.plotted.entry(index).or_default();
                if !wanted.contains(quantity) {
                    wanted.push(*quantity);
                }
            }
            StatementKind::Expand { expr, components, name } => self.expand(expr, *components, name.as_ref())?,
            StatementKind::Drift { name, axis, angle, steps, every } => {
                self.drift(name, axis, angle, steps, every.as_ref())?;
            }
            StatementKind::Ask { question, answer, tolerance, hint } => {
                let answer = self.value(answer)?;
                let tolerance = match tolerance {
                    Some(expr) => self.tolerance(expr)?,
                    None => ANSWER_TOLERANCE,
                };
                let hint = hint.as_ref().map(|hint| self.narration(hint)).transpose()?;
                let line = self.source.position(statement.span.start).line + 1;
                let question = crate::lesson::Question { text: question.text.clone(), answer, tolerance, hint, line };
                self.current_step().questions.push(question);
            }
            StatementKind::Expect { left, relation, right, tolerance, up_to_sign } => {
                self.expect(statement, left, *relation, right, tolerance.as_ref(), *up_to_sign)?;
            }
        }
        Ok(())
    }

    /// A narration with its placeholders filled in.
    fn narration(&self, narration: &Narration) -> Result<String> {
        let mut text = narration.pieces[0].clone();
        for (value, piece) in narration.values.iter().zip(&narration.pieces[1..]) {
            text.push_str(&self.value(value)?.short());
            text.push_str(piece);
        }
        Ok(text)
    }

    fn define(&mut self, name: &Name, entity: Entity) -> Result<()> {
        if RESERVED.contains(&name.text.as_str()) {
            return Err(Error::new(name.span, ErrorKind::ReservedName(name.text.clone())));
        }
        if let Some((_, first)) = self.names.get(&name.text) {
            return Err(Error::new(name.span, ErrorKind::Duplicate { name: name.text.clone(), first: *first }));
        }
        if self.names.len() >= MAX_NAMES {
            let what = "frames, vectors, values and symbols";
            return Err(Error::new(name.span, ErrorKind::TooMany { what, max: MAX_NAMES }));
        }
        self.names.insert(name.text.clone(), (entity, name.span));
        Ok(())
    }

    fn lookup(&self, name: &Name, wanted: &'static str) -> Result<Entity> {
        match self.names.get(&name.text) {
            Some((entity, _)) => Ok(*entity),
            None => {
                let suggestion = suggest(&name.text, self.names.keys().map(String::as_str));
                Err(Error::new(name.span, ErrorKind::UnknownName { name: name.text.clone(), wanted, suggestion }))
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

    // --- Checks ---

    fn expect(
        &mut self,
        statement: &Statement,
        left: &Expr,
        relation: Relation,
        right: &Expr,
        tolerance: Option<&Expr>,
        up_to_sign: bool,
    ) -> Result<()> {
        let tolerance = match tolerance {
            None => DEFAULT_TOLERANCE,
            Some(expr) => self.tolerance(expr)?,
        };
        let (actual, expected) = (self.value(left)?, self.value(right)?);
        let name = self.source.slice(left.span).to_owned();
        let max_difference = match relation {
            Relation::Equal => {
                self.compare_equal(statement, &name, actual, expected, right.span, tolerance, up_to_sign)?
            }
            Relation::Less | Relation::Greater => {
                let (Some(a), Some(b)) = (scalar(actual), scalar(expected)) else {
                    return Err(Error::new(left.span.to(right.span), ErrorKind::NotComparable));
                };
                let holds = if relation == Relation::Less { a < b } else { a > b };
                if !holds && !self.unreliable {
                    let sign = if relation == Relation::Less { "<" } else { ">" };
                    return Err(Error::new(
                        statement.span,
                        ErrorKind::InequalityFailed { left: actual.fixed(), sign, right: expected.fixed() },
                    ));
                }
                0.0
            }
        };
        if self.unreliable {
            return Ok(());
        }
        let line = self.source.position(statement.span.start).line + 1;
        let text = self.source.slice(statement.span).to_owned();
        self.current_step().checks.push(Check { text, line, max_difference });
        Ok(())
    }

    fn tolerance(&self, expr: &Expr) -> Result<f64> {
        let tolerance = self.number(expr)?;
        if tolerance.is_nan() || tolerance <= 0.0 {
            return Err(Error::new(expr.span, ErrorKind::BadTolerance(tolerance)));
        }
        Ok(tolerance)
    }

    /// Tests `actual = expected`; returns the largest difference.
    #[expect(clippy::too_many_arguments, reason = "the parts of one `expect`")]
    fn compare_equal(
        &self,
        statement: &Statement,
        name: &str,
        actual: Value,
        expected: Value,
        expected_span: Span,
        tolerance: f64,
        up_to_sign: bool,
    ) -> Result<f64> {
        let (actual, expected) = comparable(actual, expected).ok_or_else(|| {
            let kind = ErrorKind::Type { expected: actual.kind(), found: expected.kind() };
            Error::new(expected_span, kind)
        })?;
        let (a, label) = actual.components();
        let (e, _) = expected.components();
        let difference = |sign: f64| -> Vec<f64> { a.iter().zip(&e).map(|(a, e)| a - sign * e).collect() };
        let max = |d: &[f64]| d.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        let mut diff = difference(1.0);
        let negative_matches = !up_to_sign && matches!(actual, Value::Quat(_)) && max(&difference(-1.0)) <= tolerance;
        let mut expected_shown = expected;
        if up_to_sign && max(&difference(-1.0)) < max(&diff) {
            diff = difference(-1.0);
            expected_shown = expected.negate();
        }
        let max_difference = max(&diff);
        if (max_difference.is_nan() || max_difference > tolerance) && !self.unreliable {
            let write = |v: &Value| if label.is_empty() { v.fixed() } else { format!("{label} = {}", v.fixed()) };
            // Angles are compared in radians but written in degrees, like the values.
            let diff_text = match actual {
                Value::Angle(_) | Value::Angles(_) => {
                    let degrees: Vec<String> =
                        diff.iter().map(|d| format!("{}°", crate::format::fixed(d.to_degrees()))).collect();
                    if degrees.len() == 1 { degrees[0].clone() } else { format!("({})", degrees.join(", ")) }
                }
                _ if label.is_empty() => components_text(&diff),
                _ => format!("{label} = {}", components_text(&diff)),
            };
            return Err(Error::new(
                statement.span,
                ErrorKind::ExpectFailed {
                    name: name.to_owned(),
                    expected: write(&expected_shown),
                    actual: write(&actual),
                    difference: diff_text,
                    max_difference,
                    tolerance,
                    up_to_sign,
                    negative_matches,
                },
            ));
        }
        Ok(max_difference)
    }
}

fn new_step(index: usize, title: String, first_tick: u64) -> Step {
    Step {
        index,
        title,
        narration: String::new(),
        first_tick,
        frames: Vec::new(),
        vectors: Vec::new(),
        lets: Vec::new(),
        checks: Vec::new(),
        questions: Vec::new(),
    }
}

/// Evaluates a single expression with nothing defined but the constants, the axes and the
/// units: a student's answer to a question.
///
/// # Errors
///
/// Every error found.
pub fn evaluate_expression(source: &Source, expr: &Expr) -> std::result::Result<Value, Vec<Error>> {
    Evaluator::new(source, false).value(expr).map_err(|error| vec![error])
}

/// Brings two values to the same kind for comparison: a number or a vector compares with a
/// quaternion as the quaternion it stands for.
#[must_use]
pub fn comparable(a: Value, b: Value) -> Option<(Value, Value)> {
    if std::mem::discriminant(&a) == std::mem::discriminant(&b) {
        return Some((a, b));
    }
    match (a, b) {
        (Value::Quat(_), _) | (_, Value::Quat(_)) => Some((Value::Quat(a.as_quat()?), Value::Quat(b.as_quat()?))),
        _ => None,
    }
}

fn scalar(value: Value) -> Option<f64> {
    match value {
        Value::Number(x) | Value::Angle(x) => Some(x),
        _ => None,
    }
}

fn components_text(components: &[f64]) -> String {
    match components {
        [one] => crate::format::fixed(*one),
        many => format!("({})", many.iter().map(|&c| crate::format::fixed(c)).collect::<Vec<_>>().join(", ")),
    }
}

fn color_of(name: &Name) -> Result<[u8; 3]> {
    match crate::lesson::COLORS.iter().find(|(c, _)| *c == name.text) {
        Some((_, rgb)) => Ok(*rgb),
        None => {
            let suggestion = suggest(&name.text, crate::lesson::COLORS.iter().map(|(c, _)| *c));
            Err(Error::new(name.span, ErrorKind::UnknownColor { name: name.text.clone(), suggestion }))
        }
    }
}

fn wrong_kind(name: &Name, found: Entity, wanted: &'static str) -> Error {
    Error::new(name.span, ErrorKind::WrongKind { name: name.text.clone(), found: found.noun(), wanted })
}

fn last<T: Copy>(samples: &[Sample<T>]) -> T {
    samples.last().expect("a track has a sample from its definition on").value
}

/// The title of a lesson without `lesson "…"`: its file name without the extension.
fn default_title(file: &str) -> String {
    std::path::Path::new(file).file_stem().map_or_else(|| file.to_owned(), |stem| stem.to_string_lossy().into_owned())
}
