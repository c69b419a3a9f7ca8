//! An evaluated lesson: plain data that every output reads.
//!
//! The Rerun writer, the text and JSON printers and the snapshot checker all consume a
//! [`Lesson`]; none of them computes anything the course teaches.
//!
//! Time is counted in *ticks*, one per animation frame, from 0. Every step starts with a tick of
//! its own, at which its narration appears and nothing moves; a rotation or SLERP of `n` frames
//! then takes the `n` ticks that follow.

use glam::{DQuat, DVec3};

use crate::value::Value;

/// A lesson, evaluated.
#[derive(Debug, Clone, PartialEq)]
pub struct Lesson {
    /// Its title, from `lesson "…"`.
    pub title: String,
    /// The file it came from, as the user named it.
    pub file: String,
    /// Step 0 is what comes before the first `step` statement.
    pub steps: Vec<Step>,
    /// Every frame (orientation state) and how it moved.
    pub frames: Vec<FrameTrack>,
    /// Every vector and how it moved.
    pub vectors: Vec<VectorTrack>,
    /// The paths traced by moving axis tips and vector tips.
    pub paths: Vec<Path>,
    /// Quantities plotted over time: angular speeds, norms, drift errors.
    pub plots: Vec<PlotTrack>,
    /// The ticks of each animated motion, first and last: a rotation, a SLERP, one turn of an
    /// Euler sequence. Ticks outside every motion are step starts.
    pub motions: Vec<(u64, u64)>,
    /// Whether later steps were cut off ([`Lesson::until_step`]): then the last step's
    /// questions are still answered "at the next step", not given away.
    pub cut: bool,
    /// How many ticks the lesson lasts: ticks are `0..ticks`.
    pub ticks: u64,
}

impl Lesson {
    /// The step that a tick belongs to.
    #[must_use]
    pub fn step_of_tick(&self, tick: u64) -> usize {
        self.steps.partition_point(|step| step.first_tick <= tick).saturating_sub(1)
    }

    /// The ticks of step `index`.
    #[must_use]
    pub fn ticks_of_step(&self, index: usize) -> std::ops::Range<u64> {
        let end = self.steps.get(index + 1).map_or(self.ticks, |next| next.first_tick);
        self.steps[index].first_tick..end
    }
}

/// One step of a lesson, and the state at its end.
#[derive(Debug, Clone, PartialEq)]
pub struct Step {
    /// 0 for what precedes the first `step`, then 1, 2, …
    pub index: usize,
    /// Its title, from `step "…"`.
    pub title: String,
    /// Its narration, markdown, from its `say` statements.
    pub narration: String,
    /// The tick at which it starts.
    pub first_tick: u64,
    /// Every frame defined by the end of the step, with its orientation then.
    pub frames: Vec<Named<DQuat>>,
    /// Every vector defined by the end of the step, with its value then (in its frame's
    /// coordinates, for a vector given `in` a frame).
    pub vectors: Vec<Named<DVec3>>,
    /// Every `let` and `symbol` defined by the end of the step.
    pub lets: Vec<Named<Value>>,
    /// The step's `expect` statements, all of which held.
    pub checks: Vec<Check>,
    /// The questions the step asks; the next step reveals their answers.
    pub questions: Vec<Question>,
}

/// A question for the class, with the answer the lesson computed.
#[derive(Debug, Clone, PartialEq)]
pub struct Question {
    /// The question.
    pub text: String,
    /// Its answer.
    pub answer: Value,
    /// How far an answer may be off in any component and count as right.
    pub tolerance: f64,
    /// What to tell a student whose answer is wrong.
    pub hint: Option<String>,
    /// Its 1-based line.
    pub line: usize,
}

/// A value with the name of its frame or vector.
#[derive(Debug, Clone, PartialEq)]
pub struct Named<T> {
    /// The name.
    pub name: String,
    /// The value.
    pub value: T,
}

/// An `expect` that held.
#[derive(Debug, Clone, PartialEq)]
pub struct Check {
    /// The statement, as written.
    pub text: String,
    /// Its 1-based line.
    pub line: usize,
    /// The largest component-wise difference found.
    pub max_difference: f64,
}

/// A value at a tick.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample<T> {
    /// When.
    pub tick: u64,
    /// What.
    pub value: T,
}

/// A frame: an orientation `world_from_body`, drawn as the body's axes.
#[derive(Debug, Clone, PartialEq)]
pub struct FrameTrack {
    /// Its name.
    pub name: String,
    /// Where its axes are drawn.
    pub position: DVec3,
    /// Its orientation over time, from its definition on; only the ticks at which it is set.
    pub samples: Vec<Sample<DQuat>>,
}

/// A vector, drawn as an arrow.
#[derive(Debug, Clone, PartialEq)]
pub struct VectorTrack {
    /// Its name.
    pub name: String,
    /// The frame whose coordinates its values are in, and which carries it; `None` for the world.
    pub frame: Option<String>,
    /// Where its arrow starts.
    pub origin: DVec3,
    /// Its colour as the lesson asks for it, red, green, blue; `None` to take the next of a
    /// palette.
    pub color: Option<[u8; 3]>,
    /// Its value over time, from its definition on; only the ticks at which it is set.
    pub samples: Vec<Sample<DVec3>>,
}

/// The colours a lesson may name, for `color`.
pub const COLORS: [(&str, [u8; 3]); 12] = [
    ("orange", [255, 150, 0]),
    ("purple", [190, 90, 230]),
    ("cyan", [0, 190, 200]),
    ("magenta", [230, 60, 160]),
    ("gold", [220, 190, 0]),
    ("brown", [160, 110, 70]),
    ("green", [90, 200, 90]),
    ("red", [230, 70, 60]),
    ("blue", [70, 130, 240]),
    ("pink", [255, 150, 200]),
    ("white", [240, 240, 240]),
    ("gray", [150, 150, 150]),
];

/// A quantity over time, for a plot.
#[derive(Debug, Clone, PartialEq)]
pub struct PlotTrack {
    /// Where it is plotted, below `/plots`: `speed/body`, `drift/spin/quaternion norm error`.
    pub path: String,
    /// Its name in the plot's legend.
    pub label: String,
    /// Its values, at the ticks they were computed for.
    pub samples: Vec<Sample<f64>>,
}

/// The curves traced by one motion: the tips of a frame's three axes, or of a vector.
#[derive(Debug, Clone, PartialEq)]
pub struct Path {
    /// The frame or vector that moved.
    pub owner: String,
    /// Counts the owner's motions, from 1.
    pub number: usize,
    /// The tick at which the motion starts; the path is shown from then on.
    pub tick: u64,
    /// The curves, in world coordinates.
    pub strips: Vec<Strip>,
}

/// One curve of a [`Path`].
#[derive(Debug, Clone, PartialEq)]
pub struct Strip {
    /// What traced it.
    pub tracer: Tracer,
    /// Its points, in world coordinates.
    pub points: Vec<DVec3>,
}

/// What traced a [`Strip`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Tracer {
    /// The tip of a frame's local axis: 0, 1 or 2 for x, y or z.
    Axis(usize),
    /// The tip of a vector.
    Vector,
}

impl Lesson {
    /// The lesson up to the end of step `last`: later steps, samples and paths are dropped.
    /// A recording of it opens at that step, which is how a class is shown a lesson part way.
    #[must_use]
    pub fn until_step(mut self, last: usize) -> Self {
        if last + 1 >= self.steps.len() {
            return self;
        }
        let end = self.steps[last + 1].first_tick;
        self.steps.truncate(last + 1);
        self.cut = true;
        self.ticks = end;
        self.frames.retain(|f| f.samples[0].tick < end);
        self.vectors.retain(|v| v.samples[0].tick < end);
        for samples in self.frames.iter_mut().map(|f| &mut f.samples) {
            samples.retain(|s| s.tick < end);
        }
        for samples in self.vectors.iter_mut().map(|v| &mut v.samples) {
            samples.retain(|s| s.tick < end);
        }
        self.paths.retain(|p| p.tick < end);
        for plot in &mut self.plots {
            plot.samples.retain(|s| s.tick < end);
        }
        self.plots.retain(|p| !p.samples.is_empty());
        self.motions.retain(|(first, _)| *first < end);
        self
    }
}
