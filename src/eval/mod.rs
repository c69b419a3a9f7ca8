//! The second stage: the statements' syntax → an evaluated [`Lesson`]: every number computed,
//! every motion laid out, every `expect` tested.
//!
//! The [`Evaluator`] holds the state a lesson builds up, in three parts: its [`Names`], its
//! [`Scene`] (frames, vectors, what they traced and what is plotted) and its [`Timeline`]
//! (steps and ticks), kept as data in `state.rs` and acted on in `names.rs`, `scene.rs` and
//! `timeline.rs`; this file holds the steps, the narration and the checks. Each statement, in [`crate::statements`], is carried out with the
//! primitives below; [`expr`] evaluates expressions, with the functions of [`functions`] and
//! the built-in names of [`builtins`]; [`motion`] moves frames and vectors over animation frames.

pub mod arith;
pub mod builtins;
mod call;
pub mod condition;
mod definitions;
mod expr;
mod expression_plots;
pub mod functions;
mod geometry;
mod moment;
mod motion;
mod names;
mod scene;
mod state;
mod timeline;
mod traces;

use std::collections::HashMap;

use crate::error::{Error, ErrorKind};
use crate::limits::{MAX_STEPS, MAX_TICKS};
use crate::model::{Check, Lesson, Named, Question, Step};
use crate::source::{Source, Span};
use crate::syntax::ast::{Name, Narration};
use crate::value::Value;

pub use crate::error::Moment;
pub use state::{Clock, Entity, Names, Scene, Swept, Timeline};
use state::{Sampled, SweptKey};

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
                    file: table.file.clone(),
                    rows: table.rows,
                    columns: table.columns.iter().map(|(spec, _)| spec.clone()).collect(),
                })
                .collect(),
            labels: self.scene.labels,
            component_plots,
            quiet: self.scene.quiet,
            view: self.scene.view.map(|(view, _)| view),
            world_axes_hidden: self.scene.world_axes_hidden.is_some(),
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
                (matrix @ (Value::Matrix(_) | Value::Matrix4(_)), None) if set_out && ends_line(piece) => {
                    text.truncate(text.trim_end().len());
                    text.push_str("\n\n");
                    text.push_str(&crate::format::matrix_rows(&matrix.rows().unwrap_or_default()));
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

    // --- The scene ---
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
