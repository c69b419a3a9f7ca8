//! The second stage: the statements' syntax → an evaluated [`Lesson`]: every number computed,
//! every motion laid out, every `expect` tested.
//!
//! The [`Evaluator`] holds the state a lesson builds up, in three parts: its [`Names`], its
//! [`Scene`] (frames, vectors, what they traced and what is plotted) and its [`Timeline`]
//! (steps and ticks). Each statement, in [`crate::statements`], is carried out with the
//! primitives below; [`expr`] evaluates expressions, with the functions of [`functions`] and
//! the built-in names of [`builtins`]; [`motion`] moves frames and vectors over animation frames.

pub mod arith;
pub mod builtins;
mod call;
mod definitions;
mod expr;
mod expression_plots;
pub mod functions;
mod geometry;
mod moment;
mod motion;
mod state;
mod traces;

use std::collections::HashMap;

use glam::{DQuat, DVec3};

use crate::error::{Error, ErrorKind};
use crate::limits::{MAX_NAMES, MAX_STEPS, MAX_TICKS};
use crate::math;
use crate::model::Plot;
use crate::model::{Check, Color, Followed, FrameTrack, Lesson, Named, Question, SceneLabel, Step, VectorTrack, View};
use crate::source::{Source, Span};
use crate::syntax::ast::{Name, Narration};
use crate::syntax::suggestion::suggest;
use crate::value::{Series, Value};

pub use crate::error::Moment;
pub use state::{Clock, Entity, Names, Scene, Swept, Timeline};
use state::{Sampled, SweptKey, Together};

/// The tolerance of an `expect` without `within`.
pub const DEFAULT_TOLERANCE: f64 = 1e-9;

/// How far a student's answer to an `ask` may be off, without `within`: two decimals.
pub const ANSWER_TOLERANCE: f64 = 0.01;

/// How far a frame's quaternion may be from unit length before it is an error. Within this it is
/// normalised, so `(0.7071068, 0.7071068, 0, 0)` is accepted as the note's `q_x`.
pub const UNIT_TOLERANCE: f64 = 1e-6;

/// A rotation without `frames` takes one animation frame per this many degrees.
pub const DEGREES_PER_FRAME: f64 = 3.0;

/// A `move` without `frames` takes one animation frame per this distance.
pub const DISTANCE_PER_FRAME: f64 = 0.05;

/// The name step 0 goes by.
pub const FIRST_STEP_TITLE: &str = "Start";

/// The result of evaluating one part.
pub type Result<T> = std::result::Result<T, Error>;

/// The state of a lesson being evaluated.
pub struct Evaluator<'a> {
    source: &'a Source,
    /// The words that end an expression, for suggestions.
    stop_words: &'a [&'static str],
    /// Set once anything went wrong: from then on the state may not be what the teacher meant,
    /// so `expect`s are no longer tested (their failures would only echo the first error).
    unreliable: bool,
    title: Option<(String, Span)>,
    names: Names,
    scene: Scene,
    timeline: Timeline,
    /// Names bound for a while, newest last: `t` in an `integrate`'s angular velocity, a
    /// `repeat`'s count. They hide any `let` of the same name meanwhile.
    bound: std::cell::RefCell<Vec<(String, Value)>>,
    /// Within the body of a lesson's function, its parameters whose arguments named a frame or a
    /// vector, with that name: so that `world_orientation(c)` in `define f(c) = …` reads the
    /// frame `f(camera)` passed, not a frame called `c`.
    aliases: std::cell::RefCell<Vec<(String, String)>>,
    /// How many `repeat`s are being carried out.
    repeating: usize,
    /// The tick an `expect … throughout` is looking at, if one is: frames, vectors and the
    /// values plots stand for are read as they were then.
    moment: std::cell::Cell<Option<u64>>,
    /// How many terms `throughout`s have evaluated so far, frame by frame.
    throughout_terms: u64,
    /// How many bytes of tables `data` has read so far.
    data_bytes: u64,
    /// For each frame and vector, the angle swept up to the end of each part of its track.
    swept_sums: std::cell::RefCell<HashMap<SweptKey, Vec<f64>>>,
}

impl<'a> Evaluator<'a> {
    /// A new lesson of `source`. `unreliable` says that some of its lines could not be read,
    /// so its `expect`s are not to be tested.
    #[must_use]
    pub fn new(source: &'a Source, stop_words: &'a [&'static str], unreliable: bool) -> Self {
        Self {
            source,
            stop_words,
            unreliable,
            title: None,
            names: Names::default(),
            scene: Scene::default(),
            timeline: Timeline {
                steps: vec![Step::new(0, FIRST_STEP_TITLE.into(), 0)],
                tick: 0,
                motions: Vec::new(),
                together: None,
                clock: None,
                timed: Vec::new(),
            },
            bound: std::cell::RefCell::default(),
            aliases: std::cell::RefCell::default(),
            repeating: 0,
            moment: std::cell::Cell::new(None),
            throughout_terms: 0,
            data_bytes: 0,
            swept_sums: std::cell::RefCell::default(),
        }
    }

    /// Binds `name` to `value` until [`Evaluator::unbind`].
    pub fn bind(&self, name: &str, value: Value) {
        self.bound.borrow_mut().push((name.to_owned(), value));
    }

    /// Gives the newest bound name another value.
    pub fn rebind(&self, value: Value) {
        if let Some(last) = self.bound.borrow_mut().last_mut() {
            last.1 = value;
        }
    }

    /// Ends the newest binding.
    pub fn unbind(&self) {
        self.bound.borrow_mut().pop();
    }

    /// Notes that the statements carried out from now on repeat, until [`Evaluator::leave_repeat`]:
    /// none of them may define a name.
    pub fn enter_repeat(&mut self) {
        self.repeating += 1;
    }

    /// Notes that a `repeat` has ended.
    pub fn leave_repeat(&mut self) {
        self.repeating = self.repeating.saturating_sub(1);
    }

    /// Evaluates `work` with `name` bound to `value`, as the name's meaning there.
    pub fn with_bound<T>(&self, name: &str, value: Value, work: impl FnOnce(&Self) -> T) -> T {
        self.bound.borrow_mut().push((name.to_owned(), value));
        let result = work(self);
        self.bound.borrow_mut().pop();
        result
    }

    /// The lesson's text.
    #[must_use]
    pub fn source(&self) -> &'a Source {
        self.source
    }

    /// Whether anything went wrong, so that checks are no longer tested.
    #[must_use]
    pub fn unreliable(&self) -> bool {
        self.unreliable
    }

    /// Notes that something went wrong.
    pub fn mark_unreliable(&mut self) {
        self.unreliable = true;
    }

    /// The 1-based line of a statement.
    #[must_use]
    pub fn line_of(&self, span: Span) -> usize {
        self.source.position(span.start).line + 1
    }

    /// The lesson as it stands, with the state at the end of the last step recorded.
    #[must_use]
    pub fn finish(mut self) -> Lesson {
        self.close_step();
        let title = self.title.map_or_else(|| default_title(self.source.name()), |(title, _)| title);
        let step_count = self.timeline.steps.len() - 1;
        let component_plots = self.scene.components;
        Lesson {
            title,
            file: self.source.name().to_owned(),
            steps: self.timeline.steps,
            frames: self.scene.frames,
            vectors: self.scene.vectors,
            paths: self.scene.paths,
            plots: self.scene.plots,
            motions: self.timeline.motions,
            timed: self.timeline.timed,
            tables: self
                .scene
                .tables
                .into_iter()
                .map(|(name, table)| crate::model::TableRead {
                    name,
                    file: table.file,
                    rows: table.rows,
                    columns: table.columns.into_iter().map(|(spec, _)| spec).collect(),
                })
                .collect(),
            labels: self.scene.labels,
            component_plots,
            quiet: self.scene.quiet,
            view: self.scene.view.map(|(view, _)| view),
            cut: false,
            step_count,
            ticks: self.timeline.tick + 1,
        }
    }

    // --- Title, steps and narration ---

    /// Sets the lesson's title.
    ///
    /// # Errors
    ///
    /// If it has one already.
    pub fn set_title(&mut self, title: &str, span: Span) -> Result<()> {
        if let Some((_, first)) = &self.title {
            return Err(Error::new(span, ErrorKind::SecondTitle { first: *first }));
        }
        self.title = Some((title.to_owned(), span));
        Ok(())
    }

    /// Starts a new step.
    ///
    /// # Errors
    ///
    /// Past the limits on steps or animation frames.
    pub fn start_step(&mut self, title: &str, span: Span) -> Result<()> {
        if self.timeline.steps.len() > MAX_STEPS {
            return Err(Error::new(span, ErrorKind::TooMany { what: "steps", max: MAX_STEPS }));
        }
        if let Some(open) = self.timeline.together {
            return Err(Error::new(span, ErrorKind::StepInTogether { open: open.span }));
        }
        self.close_step();
        self.timeline.tick = self.next_ticks(span, 1)?;
        let index = self.timeline.steps.len();
        self.timeline.steps.push(Step { span: Some(span), ..Step::new(index, title.to_owned(), self.timeline.tick) });
        Ok(())
    }

    /// Whether a `together` is open.
    #[must_use]
    pub fn in_together(&self) -> bool {
        self.timeline.together.is_some()
    }

    /// Draws what follows every frame (the expressions plotted, the paths traced) up to the
    /// latest tick: after every line (outside a `together`), so that the next line reads it and
    /// what its names mean is still that line's.
    ///
    /// # Errors
    ///
    /// As [`Evaluator::extend_expression_plots`].
    pub fn catch_up(&mut self) -> Result<()> {
        self.extend_traces();
        self.extend_expression_plots()
    }

    fn current_step(&mut self) -> &mut Step {
        self.timeline.steps.last_mut().expect("there is always step 0")
    }

    /// Records the state at the end of the current step.
    fn close_step(&mut self) {
        let frames =
            self.scene.frames.iter().map(|f| Named { name: f.name.clone(), value: f.orientation.last() }).collect();
        let positions = self.scene.frames.iter().map(|f| f.position.last()).collect();
        let vectors =
            self.scene.vectors.iter().map(|v| Named { name: v.name.clone(), value: v.track.last() }).collect();
        let lets = self
            .names
            .values
            .iter()
            .filter_map(|(name, _)| match self.names.entities.get(name) {
                Some((Entity::Let(value), _)) => Some(Named { name: name.clone(), value: *value }),
                Some((Entity::Symbol(value), _)) => Some(Named { name: name.clone(), value: Value::Number(*value) }),
                _ => None,
            })
            .collect();
        let step = self.current_step();
        step.frames = frames;
        step.positions = positions;
        step.vectors = vectors;
        step.lets = lets;
    }

    /// Adds a paragraph to the current step's narration.
    pub fn say(&mut self, text: &str) {
        let narration = &mut self.current_step().narration;
        if !narration.is_empty() {
            narration.push_str("\n\n");
        }
        narration.push_str(text);
    }

    /// A narration with its placeholders filled in.
    ///
    /// # Errors
    ///
    /// If a placeholder's expression fails.
    pub fn narration(&self, narration: &Narration) -> Result<String> {
        self.filled(narration, true)
    }

    /// Words with their placeholders filled in, on one line as a label in the scene draws them.
    ///
    /// # Errors
    ///
    /// If a placeholder's expression fails.
    pub fn one_line(&self, words: &Narration) -> Result<String> {
        self.filled(words, false)
    }

    fn filled(&self, narration: &Narration, set_out: bool) -> Result<String> {
        let mut text = narration.pieces[0].clone();
        for ((value, format), piece) in narration.values.iter().zip(&narration.formats).zip(&narration.pieces[1..]) {
            match (self.value(value)?, format) {
                (value, Some(format)) => {
                    text.push_str(&value.formatted(*format));
                    text.push_str(piece);
                }
                // A matrix that ends its line is set out row under row, after the line's words.
                (Value::Matrix(m), None) if set_out && ends_line(piece) => {
                    text.truncate(text.trim_end().len());
                    text.push_str("\n\n");
                    text.push_str(&crate::format::matrix_rows(m));
                    let rest = piece.strip_prefix(['.', ',', ':', ';']).unwrap_or(piece);
                    text.push_str(if rest.starts_with('\n') { "\n" } else { "\n\n" });
                    text.push_str(rest.trim_start_matches(' '));
                }
                (value, None) => {
                    text.push_str(&value.short());
                    text.push_str(piece);
                }
            }
        }
        Ok(text)
    }

    /// Adds a check that held to the current step, unless checks are no longer tested.
    pub fn push_check(&mut self, span: Span, max_difference: f64) {
        if self.unreliable {
            return;
        }
        let line = self.line_of(span);
        let text = self.source.slice(span).to_owned();
        self.current_step().checks.push(Check { text, line, max_difference });
    }

    /// Adds a question to the current step.
    pub fn push_question(&mut self, question: Question) {
        self.current_step().questions.push(question);
    }

    // --- Names ---

    /// Defines a name.
    ///
    /// # Errors
    ///
    /// If the name is built in, already defined, or one too many.
    pub fn define(&mut self, name: &Name, entity: Entity) -> Result<()> {
        if let Some(builtin) = builtins::get(&name.text) {
            let kind = ErrorKind::ReservedName { name: name.text.clone(), meaning: builtin.meaning };
            return Err(Error::new(name.span, kind));
        }
        if let Some((_, first)) = self.names.entities.get(&name.text) {
            return Err(Error::new(name.span, ErrorKind::Duplicate { name: name.text.clone(), first: *first }));
        }
        if self.repeating > 0 {
            return Err(Error::new(name.span, ErrorKind::DefinedInRepeat { name: name.text.clone() }));
        }
        if self.names.entities.len() >= MAX_NAMES {
            let what = "frames, vectors, values, symbols, tables and functions";
            return Err(Error::new(name.span, ErrorKind::TooMany { what, max: MAX_NAMES }));
        }
        self.names.entities.insert(name.text.clone(), (entity, name.span));
        Ok(())
    }

    /// Defines a `let` or `symbol`, which the narration lists with its definition.
    ///
    /// # Errors
    ///
    /// As [`Evaluator::define`].
    pub fn define_value(&mut self, name: &Name, entity: Entity, definition: &str) -> Result<()> {
        self.define(name, entity)?;
        self.names.values.push((name.text.clone(), definition.to_owned()));
        Ok(())
    }

    /// Defines a value that a statement makes for itself (`FRAME_error`), inside a `repeat`
    /// too: the statement gives it its new value when it runs again.
    ///
    /// # Errors
    ///
    /// As [`Evaluator::define`], but for being inside a `repeat`.
    pub fn define_value_anywhere(&mut self, name: &Name, entity: Entity, definition: &str) -> Result<()> {
        let repeating = std::mem::take(&mut self.repeating);
        let result = self.define_value(name, entity, definition);
        self.repeating = repeating;
        result
    }

    /// What defined a `let` or `symbol`: the text of its definition.
    #[must_use]
    pub fn defined_by(&self, name: &str) -> Option<&String> {
        self.names.values.iter().find(|(value, _)| value == name).map(|(_, definition)| definition)
    }

    /// The value of a `let`.
    ///
    /// # Errors
    ///
    /// If the name is not defined, or not by a `let`.
    pub fn let_value(&self, name: &Name) -> Result<Value> {
        match self.lookup(name, "value")? {
            Entity::Let(value) => Ok(value),
            other => Err(wrong_kind(name, other, "value")),
        }
    }

    /// Gives the value `name` (a `let`, or a plot's latest point) a new value, if it is one.
    pub fn set_value_of(&mut self, name: &str, value: Value) {
        if let Some((entity @ Entity::Let(_), _)) = self.names.entities.get_mut(name) {
            *entity = Entity::Let(value);
        }
    }

    /// Gives the `let` `name` a new value; it must be one, checked by [`Evaluator::let_value`].
    pub fn set_value(&mut self, name: &Name, value: Value) {
        if let Some((entity @ Entity::Let(_), _)) = self.names.entities.get_mut(&name.text) {
            *entity = Entity::Let(value);
        }
    }

    /// The `symbol`s defined so far, with their values and definitions, in order.
    #[must_use]
    pub fn symbols(&self) -> Vec<(String, f64, String)> {
        self.names
            .values
            .iter()
            .filter_map(|(symbol, definition)| match self.names.entities.get(symbol) {
                Some((Entity::Symbol(value), _)) => Some((symbol.clone(), *value, definition.clone())),
                _ => None,
            })
            .collect()
    }

    /// What a name stands for.
    ///
    /// # Errors
    ///
    /// If it is not defined; the nearest defined name is suggested.
    pub fn lookup(&self, name: &Name, wanted: &'static str) -> Result<Entity> {
        let aliased =
            self.aliases.borrow().iter().rev().find(|(parameter, _)| *parameter == name.text).map(|(_, n)| n.clone());
        match self.names.entities.get(aliased.as_ref().unwrap_or(&name.text)) {
            Some((entity, _)) => Ok(*entity),
            None => {
                let suggestion = suggest(&name.text, self.names.entities.keys().map(String::as_str));
                Err(Error::new(name.span, ErrorKind::UnknownName { name: name.text.clone(), wanted, suggestion }))
            }
        }
    }

    /// The index of the frame a name stands for.
    ///
    /// # Errors
    ///
    /// If it is not defined, or not a frame.
    pub fn frame(&self, name: &Name) -> Result<usize> {
        match self.lookup(name, "frame")? {
            Entity::Frame(index) => Ok(index),
            other => Err(wrong_kind(name, other, "frame")),
        }
    }

    /// The index of the vector a name stands for.
    ///
    /// # Errors
    ///
    /// If it is not defined, or not a vector.
    pub fn vector(&self, name: &Name) -> Result<usize> {
        match self.lookup(name, "vector")? {
            Entity::Vector(index) => Ok(index),
            other => Err(wrong_kind(name, other, "vector")),
        }
    }

    // --- The scene ---

    /// The frames defined so far.
    #[must_use]
    pub fn frames(&self) -> &[FrameTrack] {
        &self.scene.frames
    }

    /// The vectors defined so far.
    #[must_use]
    pub fn vectors(&self) -> &[VectorTrack] {
        &self.scene.vectors
    }

    /// A frame's orientation now.
    #[must_use]
    pub fn orientation(&self, frame: usize) -> DQuat {
        self.scene.frames[frame].orientation.last()
    }

    /// A vector's value now.
    #[must_use]
    pub fn vector_now(&self, vector: usize) -> DVec3 {
        self.scene.vectors[vector].track.last()
    }

    /// The latest tick taken.
    #[must_use]
    pub fn tick(&self) -> u64 {
        self.timeline.tick
    }

    /// Adds a frame; its index is the next.
    pub fn push_frame(&mut self, frame: FrameTrack) {
        self.scene.frames.push(frame);
    }

    /// Counts `bytes` more of tables read.
    ///
    /// # Errors
    ///
    /// Past [`crate::limits::MAX_DATA_BYTES`] in all, before they are read.
    pub fn count_data(&mut self, span: Span, bytes: u64) -> Result<()> {
        self.data_bytes = self.data_bytes.saturating_add(bytes);
        if self.data_bytes > crate::limits::MAX_DATA_BYTES {
            let kind = ErrorKind::TooMany { what: "bytes of tables read", max: crate::limits::MAX_DATA_BYTES as usize };
            return Err(Error::new(span, kind));
        }
        Ok(())
    }

    /// Adds a table of samples; returns its index.
    pub fn push_table(&mut self, name: &str, table: crate::data::Table) -> usize {
        self.scene.tables.push((name.to_owned(), table));
        self.scene.tables.len() - 1
    }

    /// The table with this index.
    #[must_use]
    pub fn table(&self, index: usize) -> &crate::data::Table {
        &self.scene.tables[index].1
    }

    /// Adds a vector; its index is the next.
    pub fn push_vector(&mut self, vector: VectorTrack) {
        self.scene.vectors.push(vector);
    }

    /// Sets where the class looks from.
    ///
    /// # Errors
    ///
    /// If the lesson has a view already.
    pub fn set_view(&mut self, view: View, span: Span) -> Result<()> {
        if let Some((_, first)) = self.scene.view {
            return Err(Error::new(span, ErrorKind::SecondView { first }));
        }
        self.scene.view = Some((view, span));
        Ok(())
    }

    /// What a plot shows so far, summed up; `None` if there is no such plot or it has no value
    /// yet. A plot in degrees is a series of angles, as `expect` compares them.
    #[must_use]
    pub fn series_of_plot(&self, wanted: &Plot) -> Option<Series> {
        // Every run that plots it: a second `integrate … against` of a frame adds to its line.
        let frames = &self.scene.frames;
        let values = self.scene.plots.iter().filter(|p| &p.plot == wanted).flat_map(|p| p.values(frames));
        if wanted.in_degrees() { Series::of(values.map(f64::to_radians), true) } else { Series::of(values, false) }
    }

    /// The angle a frame turned through, frame by frame: the length of its path among
    /// orientations, in its last motion or since `span`'s start. `None` if it has no last
    /// motion to look at.
    #[must_use]
    pub fn swept_by_frame(&self, frame: usize, span: Swept) -> Option<f64> {
        let track = &self.scene.frames[frame].orientation;
        let angle = |a, b| math::rotation_angle_between(a, b);
        self.swept(track, SweptKey::Frame(frame), span, angle)
    }

    /// The angle a vector's direction swept, frame by frame, in its last motion or since
    /// `span`'s start. `None` if it has no last motion to look at.
    #[must_use]
    pub fn swept_by_vector(&self, vector: usize, span: Swept) -> Option<f64> {
        let track = &self.scene.vectors[vector].track;
        self.swept(track, SweptKey::Vector(vector), span, math::angle_between)
    }

    /// The angle `track` swept, by `angle` between neighbouring ticks. Each motion's is worked
    /// out once and kept, summed with those before it, so that totals asked for again and again
    /// (in a `repeat`) cost a lookup, not a walk through every frame of the lesson.
    fn swept<T: crate::model::Moving>(
        &self,
        track: &crate::model::Track<T>,
        key: SweptKey,
        span: Swept,
        angle: impl Fn(T, T) -> f64,
    ) -> Option<f64> {
        let segments = track.segments();
        let mut cache = self.swept_sums.borrow_mut();
        let sums = cache.entry(key).or_default();
        for segment in &segments[sums.len()..] {
            let turned = match segment {
                crate::model::Segment::Motion { start, end, .. } => {
                    (*start..*end).map(|t| Some(angle(track.at(t)?, track.at(t + 1)?))).sum::<Option<f64>>()?
                }
                crate::model::Segment::Set { .. } => 0.0,
            };
            sums.push(sums.last().copied().unwrap_or(0.0) + turned);
        }
        let moved = |s: &crate::model::Segment<T>| matches!(s, crate::model::Segment::Motion { .. });
        let step_start = self.timeline.steps.last().map_or(0, |step| step.first_tick);
        let first = match span {
            Swept::LastMotion => segments.iter().rposition(moved)?,
            Swept::Step => segments.partition_point(|s| s.first_tick() <= step_start),
            Swept::Lesson => 0,
        };
        let before = first.checked_sub(1).map_or(0.0, |k| sums[k]);
        Some(sums.last().copied().unwrap_or(0.0) - before)
    }

    /// Leaves a `let` out of the narration's list of what a step changed.
    pub fn keep_quiet(&mut self, name: &str) {
        self.scene.quiet.push(name.to_owned());
    }

    /// Shows a frame's components in the components plot.
    pub fn plot_components(&mut self, frame: usize) {
        if !self.scene.components.contains(&frame) {
            self.scene.components.push(frame);
        }
    }

    /// Draws words in the scene from now on.
    pub fn push_label(&mut self, text: String, position: DVec3, color: Option<Color>, span: Span) {
        let tick = self.timeline.tick;
        self.scene.labels.push(SceneLabel { text, position, tick, color, span });
    }

    /// Follows a quantity of a frame in a plot, from its next motion on.
    pub fn follow(&mut self, frame: usize, quantity: Followed) {
        let wanted = self.scene.followed.entry(frame).or_default();
        if !wanted.contains(&quantity) {
            wanted.push(quantity);
        }
    }

    /// Starts motions that play at once.
    ///
    /// # Errors
    ///
    /// If some already do.
    pub fn start_together(&mut self, span: Span) -> Result<()> {
        if let Some(open) = self.timeline.together {
            return Err(Error::new(span, ErrorKind::NestedTogether { open: open.span }));
        }
        let tick = self.timeline.tick;
        self.timeline.together = Some(Together { span, start: tick, end: tick });
        Ok(())
    }

    /// Ends motions that play at once: they are one motion of the timeline, as long as the
    /// longest, and the lesson goes on after it.
    ///
    /// # Errors
    ///
    /// If none were started.
    pub fn end_together(&mut self, span: Span) -> Result<()> {
        let Some(together) = self.timeline.together.take() else {
            return Err(Error::new(span, ErrorKind::EndWithoutTogether));
        };
        if together.end > together.start {
            self.timeline.motions.push((together.start + 1, together.end));
        }
        self.timeline.tick = together.end;
        Ok(())
    }

    /// A `together` the lesson never ended, as an error.
    #[must_use]
    pub fn unclosed_together(&self) -> Option<Error> {
        self.timeline.together.map(|open| Error::new(open.span, ErrorKind::UnclosedTogether))
    }

    /// Where a motion of the track last changed at `last_tick` starts: now; in an open
    /// `together`, when the track's own motions in it so far have ended, so that each thing's
    /// motions there play one after another and different things' at once.
    fn motion_start(&self, last_tick: u64) -> u64 {
        match self.timeline.together {
            Some(open) => open.start.max(last_tick),
            None => self.timeline.tick,
        }
    }

    /// Takes the ticks of a motion through `start + 1 ..= end`: a motion of the timeline of its
    /// own, or one of an open `together`'s.
    fn take_motion(&mut self, start: u64, end: u64) {
        match &mut self.timeline.together {
            Some(open) => open.end = open.end.max(end),
            None => {
                if end > start {
                    self.timeline.motions.push((start + 1, end));
                }
                self.timeline.tick = end;
            }
        }
    }

    /// Reserves `count` more ticks, returning the last.
    ///
    /// # Errors
    ///
    /// Past [`MAX_TICKS`] in all.
    pub fn next_ticks(&self, span: Span, count: u64) -> Result<u64> {
        ticks_after(self.timeline.tick, span, count)
    }
}

/// The last of `count` ticks after `tick`.
///
/// # Errors
///
/// Past [`MAX_TICKS`] in all.
fn ticks_after(tick: u64, span: Span, count: u64) -> Result<u64> {
    let last = tick.saturating_add(count);
    if last >= MAX_TICKS {
        return Err(Error::new(span, ErrorKind::TooManyFrames { max: MAX_TICKS }));
    }
    Ok(last)
}

pub(crate) fn wrong_kind(name: &Name, found: Entity, wanted: &'static str) -> Error {
    Error::new(name.span, ErrorKind::WrongKind { name: name.text.clone(), found: found.noun(), wanted })
}

/// The title of a lesson without `lesson "…"`: its file name without the extension.
fn default_title(file: &str) -> String {
    std::path::Path::new(file).file_stem().map_or_else(|| file.to_owned(), |stem| stem.to_string_lossy().into_owned())
}

/// Whether the text after a placeholder starts a new line, or ends the narration, but for a mark
/// that ends its sentence.
fn ends_line(after: &str) -> bool {
    let rest = after.strip_prefix(['.', ',', ':', ';']).unwrap_or(after);
    rest.is_empty() || rest.starts_with('\n')
}
