//! An evaluated lesson: plain data that every output reads.
//!
//! The Rerun writer, the text and JSON printers, the narration and the snapshot checker all
//! consume a [`Lesson`]; none of them computes anything the course teaches. What to draw is said
//! in typed terms (a frame, a vector, a [`Plot`] of a quantity of a frame, a [`Color`]); how it is
//! drawn (entity paths, titles, colours on screen) is for each renderer to decide.
//!
//! Time is counted in *ticks*, one per animation frame, from 0. Every step starts with a tick of
//! its own, at which its narration appears and nothing moves; a rotation or SLERP of `n` frames
//! then takes the `n` ticks that follow.

use glam::{DQuat, DVec3};

pub use crate::math::pose::Pose;
use crate::value::Value;

mod color;
pub mod condition;
pub mod envelope;
mod followed;
pub mod integration;
pub mod moving;
pub mod track;

pub use color::Color;
pub use followed::{Followed, LEGEND_HEADROOM, Range};
pub use moving::Moving;
pub use track::{Movement, Segment, Track, Turn};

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
    /// Motions that last a given time when played, whatever the pace: first tick, last, seconds.
    pub timed: Vec<(u64, u64, f64)>,
    /// The tables of samples read, as `values` shows them: their names, files, rows and columns.
    pub tables: Vec<TableRead>,
    /// The frames whose components the components plot shows, by index, in the order
    /// `plot FRAME components` named them.
    pub component_plots: Vec<usize>,
    /// The `let`s marked `quiet`: working values, in `values` but not in the narration.
    pub quiet: Vec<String>,
    /// Words drawn in the scene (`label`).
    pub labels: Vec<SceneLabel>,
    /// Where the class looks from, if the lesson says (`view`).
    pub view: Option<View>,
    /// Whether the lesson leaves out the world's axes (`hide world axes`): one that draws its own
    /// references, such as a row of unturned frames.
    pub world_axes_hidden: bool,
    /// Whether later steps were cut off ([`Lesson::until_step`]): then the last step's
    /// questions are still answered "at the next step", not given away.
    pub cut: bool,
    /// How many steps the whole lesson has, after step 0, cut or not: "step 2 of 7".
    pub step_count: usize,
    /// How many ticks the lesson lasts: ticks are `0..ticks`.
    pub ticks: u64,
}

impl Lesson {
    /// The number of the last step; step 0 is the start, so this is also how many `step`s the
    /// lesson has.
    #[must_use]
    pub fn last_step(&self) -> usize {
        self.steps.len() - 1
    }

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

    /// The frame of a vector given in a frame's coordinates.
    #[must_use]
    pub fn frame_of_vector(&self, name: &str) -> Option<&str> {
        self.vectors.iter().find(|v| v.name == name).and_then(|v| v.frame.as_deref())
    }

    /// How many checks hold in all.
    #[must_use]
    pub fn check_count(&self) -> usize {
        self.steps.iter().map(|s| s.checks.len()).sum()
    }

    /// Every question, with the step that asks it.
    pub fn questions(&self) -> impl Iterator<Item = (usize, &Question)> {
        self.steps.iter().flat_map(|step| step.questions.iter().map(move |q| (step.index, q)))
    }

    /// The lesson up to the end of step `last`: later steps, motions and paths are dropped.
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
        // What is defined after the cut goes. Frames are kept in the order they were defined, so
        // those that stay keep their indices, which the plots refer to them by.
        self.frames.retain(|f| f.orientation.first_tick() < end);
        self.vectors.retain(|v| v.track.first_tick() < end);
        for frame in &mut self.frames {
            frame.orientation.truncate(end);
            frame.position.truncate(end);
        }
        for vector in &mut self.vectors {
            vector.track.truncate(end);
        }
        self.paths.retain(|p| p.tick < end);
        for path in &mut self.paths {
            path.until = path.until.filter(|&until| until < end);
        }
        self.labels.retain(|l| l.tick < end);
        // A label replaced by one that is gone now stays.
        for label in &mut self.labels {
            label.until = label.until.filter(|&until| until < end);
        }
        let frames = self.frames.len();
        self.component_plots.retain(|&frame| frame < frames);
        for plot in &mut self.plots {
            match &mut plot.data {
                PlotData::Follows { motions, .. } => motions.retain(|(first, _)| *first < end),
                PlotData::Series { first_tick, values } => {
                    values.truncate(usize::try_from(end.saturating_sub(*first_tick)).unwrap_or(usize::MAX));
                }
                PlotData::Tilt { last_tick, drawn, .. } => {
                    *last_tick = (*last_tick).min(end.saturating_sub(1));
                    drawn.retain(|&(tick, _)| tick < end);
                }
            }
        }
        self.plots.retain(|p| !p.data.is_empty());
        self.motions.retain(|(first, _)| *first < end);
        self
    }

    /// The frame vector `index` is given in, which carries it; `None` for the world.
    #[must_use]
    pub fn holder(&self, index: usize) -> Option<usize> {
        let frame = self.vectors[index].frame.as_ref()?;
        self.frames.iter().position(|t| &t.name == frame)
    }

    /// Where vector `index` is drawn from at `tick`, and which way it points, both in the
    /// world; `None` before it (or its frame) is defined.
    #[must_use]
    pub fn vector_in_world(&self, index: usize, tick: u64) -> Option<(DVec3, DVec3)> {
        let vector = &self.vectors[index];
        let holder = match self.holder(index) {
            Some(frame) => self.world_pose(frame, tick)?,
            None => Pose::IDENTITY,
        };
        Some((holder.carry(vector.origin), crate::math::local_to_world(holder.q, vector.track.at(tick)?)))
    }

    /// The pose of frame `frame` in the world at `tick`, as it is drawn: `None` before it is
    /// defined and once it is hidden.
    #[must_use]
    pub fn world_pose(&self, frame: usize, tick: u64) -> Option<Pose> {
        if self.frames[frame].hidden_at().is_some_and(|hidden| tick >= hidden) {
            return None;
        }
        world_pose(&self.frames, frame, Some(tick))
    }

    /// The value of a plot at a tick it covers.
    #[must_use]
    pub fn plot_value(&self, plot: &PlotTrack, tick: u64) -> Option<f64> {
        plot.value(&self.frames, tick)
    }
}

/// A table of samples a lesson read with `data`: what was read, not the samples.
#[derive(Debug, Clone, PartialEq)]
pub struct TableRead {
    /// Its name in the lesson.
    pub name: String,
    /// The file, as the lesson names it.
    pub file: String,
    /// How many rows of samples.
    pub rows: usize,
    /// Its columns, as the lesson asked for them.
    pub columns: Vec<crate::data::ColumnSpec>,
}

/// One step of a lesson, and the state at its end.
#[derive(Debug, Clone, PartialEq)]
pub struct Step {
    /// 0 for what precedes the first `step`, then 1, 2, …
    pub index: usize,
    /// Its title, from `step "…"`.
    pub title: String,
    /// Where its title is written; `None` for step 0, which has no `step`.
    pub span: Option<crate::source::Span>,
    /// Its narration, markdown, from its `say` statements.
    pub narration: String,
    /// The tick at which it starts.
    pub first_tick: u64,
    /// Every frame defined by the end of the step, with its orientation then, in its parent's
    /// coordinates.
    pub frames: Vec<Named<DQuat>>,
    /// Where each of those frames is then, in its parent's coordinates.
    pub positions: Vec<DVec3>,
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

impl Step {
    /// A step with nothing in it yet.
    #[must_use]
    pub fn new(index: usize, title: String, first_tick: u64) -> Self {
        Self {
            index,
            title,
            span: None,
            narration: String::new(),
            first_tick,
            frames: Vec::new(),
            positions: Vec::new(),
            vectors: Vec::new(),
            lets: Vec::new(),
            checks: Vec::new(),
            questions: Vec::new(),
        }
    }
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
    /// What makes an answer right, when not only the lesson's answer is (`accept …`).
    pub accept: Option<condition::Condition>,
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

/// Where the class looks at the scene from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Eye {
    /// Straight down the Z axis, Y up the screen.
    Top,
    /// From in front, looking along +Y.
    Front,
    /// From the right, looking along −X.
    Side,
    /// From a direction, as seen from what it looks at.
    From(DVec3),
}

/// A `view`: where the eye is, and what it looks at (the middle of the scene if not given).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct View {
    /// Where the eye is.
    pub eye: Eye,
    /// What it looks at.
    pub target: Option<DVec3>,
    /// Whether it is drawn without perspective, so that what is equal looks equal anywhere in
    /// the view.
    pub orthographic: bool,
}

/// Words drawn in the scene.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneLabel {
    /// The words.
    pub text: String,
    /// The words as the lesson writes them, quotes and placeholders included: what `hide`
    /// names them by.
    pub written: String,
    /// Where.
    pub position: DVec3,
    /// From when.
    pub tick: u64,
    /// Until when, if a later label at the same point replaces them then, or a `hide` hides
    /// them.
    pub until: Option<u64>,
    /// Their colour, if not the default.
    pub color: Option<Color>,
    /// The statement that draws them.
    pub span: crate::source::Span,
}

/// Where a frame or vector was defined, and whether the lesson said it is meant to overlap
/// what it is drawn over: what `check`'s warnings point at.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Drawn {
    /// The statement that defined it.
    pub span: crate::source::Span,
    /// `overlapping` was written: no warning about what it is drawn over.
    pub overlapping: bool,
    /// `plain` was written: a frame's axes are drawn without their letters, told apart by
    /// their colours alone, for a gallery of many frames; a vector without its name.
    pub plain: bool,
}

/// A frame: an orientation and a position, `parent_from_frame`, drawn as the body's axes. A
/// frame without a parent is placed in the world.
#[derive(Debug, Clone, PartialEq)]
pub struct FrameTrack {
    /// Its name.
    pub name: String,
    /// Where it was defined.
    pub drawn: Drawn,
    /// The frame it is placed in, by index (always an earlier one); `None` for the world.
    pub parent: Option<usize>,
    /// Where its origin is, in its parent's coordinates, over time.
    pub position: Track<DVec3>,
    /// Its orientation, in its parent's coordinates, over time, from its definition on.
    pub orientation: Track<DQuat>,
    /// The tick from which `hide` takes it off the screen, and the `hide`'s span.
    pub hidden: Option<(u64, crate::source::Span)>,
}

impl FrameTrack {
    /// Whether it is drawn at `tick`: from its definition until it is hidden.
    #[must_use]
    pub fn drawn_at(&self, tick: u64) -> bool {
        tick >= self.orientation.first_tick() && self.hidden.is_none_or(|(hidden, _)| tick < hidden)
    }

    /// The tick from which it is not drawn, if it is hidden.
    #[must_use]
    pub fn hidden_at(&self) -> Option<u64> {
        self.hidden.map(|(tick, _)| tick)
    }
}

/// The pose of frame `frame` in the world: its own, carried by its parents'. At `tick`, or now
/// (at the end of everything) if `None`; `None` before the frame is defined.
#[must_use]
pub fn world_pose(frames: &[FrameTrack], frame: usize, tick: Option<u64>) -> Option<Pose> {
    let mut pose = Pose::IDENTITY;
    let mut at = Some(frame);
    // Parents come before their children, so the chain ends.
    while let Some(index) = at {
        let f = &frames[index];
        // As the lesson holds them, not normalised: a frame in the world is exactly its own.
        let own = match tick {
            Some(tick) => Pose { q: f.orientation.at(tick)?, p: f.position.at(tick)? },
            None => Pose { q: f.orientation.last(), p: f.position.last() },
        };
        pose = own.then(pose);
        at = f.parent;
    }
    Some(pose)
}

/// A vector, drawn as an arrow.
#[derive(Debug, Clone, PartialEq)]
pub struct VectorTrack {
    /// Its name.
    pub name: String,
    /// Where it was defined.
    pub drawn: Drawn,
    /// The frame whose coordinates its values are in, and which carries it; `None` for the world.
    pub frame: Option<String>,
    /// Where its arrow starts.
    pub origin: DVec3,
    /// Its colour.
    pub color: Color,
    /// The axis (0, 1, 2 for x, y, z) it is a frame's own, mapped into the world: a `map` of a
    /// local x, y or z. Such an arrow takes that axis's colour.
    pub maps_axis: Option<usize>,
    /// Its value over time, from its definition on.
    pub track: Track<DVec3>,
    /// The tick from which it is not drawn, and the `hide` that said so: its value stays.
    pub hidden: Option<(u64, crate::source::Span)>,
}

impl VectorTrack {
    /// Whether it is drawn at `tick`: from its definition until it is hidden.
    #[must_use]
    pub fn drawn_at(&self, tick: u64) -> bool {
        tick >= self.track.first_tick() && self.hidden.is_none_or(|(hidden, _)| tick < hidden)
    }

    /// The tick from which it is not drawn, if it is hidden.
    #[must_use]
    pub fn hidden_at(&self) -> Option<u64> {
        self.hidden.map(|(tick, _)| tick)
    }
}

/// What a plot follows.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Plot {
    /// One curve of a quantity `plot FRAME …` follows through a frame's motions.
    Followed {
        /// The frame.
        frame: String,
        /// What of it.
        quantity: Followed,
        /// Which of the quantity's curves (a yaw, pitch or roll), from 0.
        curve: usize,
    },
    /// How far an `integrate` strays from the exact orientation, in degrees.
    Integration {
        /// The frame integrated.
        frame: String,
    },
    /// How far a frame integrated from a gyroscope tilts from the gravity its accelerometer
    /// measures, in degrees.
    Tilt {
        /// The frame.
        frame: String,
    },
    /// An expression the lesson plots, `plot EXPRESSION [as NAME]`.
    Expression {
        /// Its name in the legend.
        label: String,
        /// Its place among the lesson's expressions plotted.
        index: usize,
        /// Whether it is an angle, plotted in degrees.
        degrees: bool,
    },
    /// One error measured by a `drift`.
    Drift {
        /// The frame the drift defines.
        frame: String,
        /// Which error.
        series: DriftSeries,
    },
}

/// The errors a `drift` measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DriftSeries {
    /// `max |MᵀM − I|` of the `f32` matrix.
    MatrixOrthogonality,
    /// `| |q| − 1 |` of the `f32` quaternion.
    QuatNorm,
    /// The matrix's orthogonality error, re-orthonormalised every step.
    MatrixOrthogonalityFixed,
    /// The quaternion's norm error, renormalised every step.
    QuatNormFixed,
    /// `max |M − R|` from the `f64` reference matrix.
    MatrixFromReference,
    /// Degrees from the `f64` reference orientation.
    QuatAngleFromReference,
    /// Degrees from the `f64` reference orientation, renormalised every step.
    QuatFixedAngleFromReference,
}

impl DriftSeries {
    /// Every series, in the order they are plotted.
    pub const ALL: [DriftSeries; 7] = [
        Self::MatrixOrthogonality,
        Self::QuatNorm,
        Self::MatrixOrthogonalityFixed,
        Self::QuatNormFixed,
        Self::MatrixFromReference,
        Self::QuatAngleFromReference,
        Self::QuatFixedAngleFromReference,
    ];

    /// The series' value in a sample of the errors.
    #[must_use]
    pub fn of(self, errors: &crate::math::drift::Errors) -> f64 {
        match self {
            Self::MatrixOrthogonality => errors.matrix_orthogonality,
            Self::QuatNorm => errors.quat_norm,
            Self::MatrixOrthogonalityFixed => errors.matrix_orthogonality_fixed,
            Self::QuatNormFixed => errors.quat_norm_fixed,
            Self::MatrixFromReference => errors.matrix_from_reference,
            Self::QuatAngleFromReference => errors.quat_angle_from_reference_deg,
            Self::QuatFixedAngleFromReference => errors.quat_fixed_angle_from_reference_deg,
        }
    }

    /// The name of the value `drift NAME` defines for its last point: `NAME_` and this.
    #[must_use]
    pub fn value_suffix(self) -> &'static str {
        match self {
            Self::MatrixOrthogonality => "matrix_error",
            Self::QuatNorm => "quat_norm_error",
            Self::MatrixOrthogonalityFixed => "matrix_fixed_error",
            Self::QuatNormFixed => "quat_fixed_error",
            Self::MatrixFromReference => "matrix_reference_error",
            Self::QuatAngleFromReference => "quat_reference_angle",
            Self::QuatFixedAngleFromReference => "quat_fixed_reference_angle",
        }
    }

    /// Whether its values are angles, in degrees.
    #[must_use]
    pub fn is_angle(self) -> bool {
        matches!(self, Self::QuatAngleFromReference | Self::QuatFixedAngleFromReference)
    }

    /// Whether the series is how far from a rotation a run renormalised every step is:
    /// rounding noise at the limit of `f32`, which does not grow.
    #[must_use]
    pub fn is_fixed(self) -> bool {
        matches!(self, Self::MatrixOrthogonalityFixed | Self::QuatNormFixed)
    }

    /// Whether the series measures how far from a rotation the result is, rather than how far
    /// from the `f64` result.
    #[must_use]
    pub fn is_rotation_error(self) -> bool {
        !matches!(self, Self::MatrixFromReference | Self::QuatAngleFromReference | Self::QuatFixedAngleFromReference)
    }
}

impl Plot {
    /// Whether its values are angles, in degrees.
    #[must_use]
    pub fn in_degrees(&self) -> bool {
        match self {
            Self::Followed { quantity, .. } => quantity.in_degrees(),
            Self::Integration { .. } | Self::Tilt { .. } => true,
            Self::Expression { degrees, .. } => *degrees,
            Self::Drift { series, .. } => series.is_angle(),
        }
    }

    /// The frame whose quantity is plotted, if one is.
    #[must_use]
    pub fn frame(&self) -> Option<&str> {
        match self {
            Self::Followed { frame, .. }
            | Self::Drift { frame, .. }
            | Self::Integration { frame }
            | Self::Tilt { frame } => Some(frame),
            Self::Expression { .. } => None,
        }
    }
}

/// A quantity over time, for a plot.
#[derive(Debug, Clone, PartialEq)]
pub struct PlotTrack {
    /// What it follows.
    pub plot: Plot,
    /// Its values.
    pub data: PlotData,
}

/// Where a plot's values come from.
#[derive(Debug, Clone, PartialEq)]
pub enum PlotData {
    /// A quantity of a frame ([`Plot::Followed`]), at each tick of the motions it follows:
    /// computed from the frame's track when asked for ([`Lesson::plot_value`]).
    Follows {
        /// The frame's index.
        frame: usize,
        /// The motions followed: their first and last ticks.
        motions: Vec<(u64, u64)>,
    },
    /// Values computed elsewhere (a drift's errors), one per tick.
    Series {
        /// The tick of the first.
        first_tick: u64,
        /// The values.
        values: Vec<f64>,
    },
    /// How far a body integrated from a log tilts from the gravity its accelerometer measures,
    /// at each step of the integration from `first_tick` to `last_tick`: found again from the
    /// integration at any tick asked for, and drawn as the envelope found as it ran.
    Tilt {
        /// The tick of the first step.
        first_tick: u64,
        /// The tick of the last.
        last_tick: u64,
        /// The points drawn ([`envelope`]).
        drawn: Vec<(u64, f64)>,
        /// The integration.
        integration: std::sync::Arc<integration::Integration>,
    },
}

impl PlotTrack {
    /// Its value at a tick it covers; `frames` are the lesson's, which it may follow.
    #[must_use]
    pub fn value(&self, frames: &[FrameTrack], tick: u64) -> Option<f64> {
        match &self.data {
            PlotData::Series { first_tick, values } => {
                values.get(usize::try_from(tick.checked_sub(*first_tick)?).ok()?).copied()
            }
            PlotData::Tilt { first_tick, last_tick, integration, .. } => {
                let k = usize::try_from(tick.checked_sub(*first_tick)? + 1).ok()?;
                if tick > *last_tick {
                    return None;
                }
                integration.source().tilt(k, integration.after(k))
            }
            PlotData::Follows { frame, .. } => {
                let track = &frames[*frame].orientation;
                let now = track.at(tick)?;
                let Plot::Followed { quantity, curve, .. } = self.plot else { return None };
                let before = if quantity.needs_before() { Some(track.at(tick.checked_sub(1)?)?) } else { None };
                quantity.value(curve, before, now)
            }
        }
    }

    /// Every value it has, tick by tick; `frames` are the lesson's.
    pub fn values<'a>(&'a self, frames: &'a [FrameTrack]) -> impl Iterator<Item = f64> + 'a {
        let ticks: Box<dyn Iterator<Item = u64>> = match &self.data {
            PlotData::Series { first_tick, values } => Box::new(*first_tick..*first_tick + values.len() as u64),
            PlotData::Tilt { first_tick, last_tick, .. } => Box::new(*first_tick..=*last_tick),
            PlotData::Follows { motions, .. } => Box::new(motions.iter().flat_map(|&(first, last)| first..=last)),
        };
        ticks.filter_map(move |tick| self.value(frames, tick))
    }
}

impl PlotData {
    /// The first and last ticks it has values at.
    #[must_use]
    pub fn span(&self) -> Option<(u64, u64)> {
        match self {
            Self::Follows { motions, .. } => motions.iter().copied().reduce(|(a, b), (c, d)| (a.min(c), b.max(d))),
            Self::Series { first_tick, values } => {
                (!values.is_empty()).then(|| (*first_tick, first_tick + values.len() as u64 - 1))
            }
            Self::Tilt { first_tick, last_tick, .. } => (first_tick <= last_tick).then_some((*first_tick, *last_tick)),
        }
    }

    /// Whether it has no value at all.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        match self {
            Self::Follows { motions, .. } => motions.is_empty(),
            Self::Series { values, .. } => values.is_empty(),
            Self::Tilt { first_tick, last_tick, .. } => first_tick > last_tick,
        }
    }
}

/// The curves traced by one motion: the tips of a frame's three axes, or of a vector.
#[derive(Debug, Clone, PartialEq)]
pub struct Path {
    /// The frame or vector that moved.
    pub owner: String,
    /// The frame in whose coordinates the strips are, and which carries them when it moves;
    /// `None` for the world's.
    pub frame: Option<usize>,
    /// Counts the owner's motions, from 1.
    pub number: usize,
    /// The tick at which the motion starts; the path is shown from then on.
    pub tick: u64,
    /// The tick from which `hide paths of` takes it off the screen, if it does.
    pub until: Option<u64>,
    /// The curves, in the coordinates of [`Path::frame`].
    pub strips: Vec<Strip>,
}

/// One curve of a [`Path`].
#[derive(Debug, Clone, PartialEq)]
pub struct Strip {
    /// What traced it.
    pub tracer: Tracer,
    /// Its points, in the coordinates of its path's frame.
    pub points: Vec<DVec3>,
}

/// What traced a [`Strip`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Tracer {
    /// The tip of a frame's local axis: 0, 1 or 2 for x, y or z.
    Axis(usize),
    /// The tip of a vector, drawn in its colour.
    Vector(Color),
    /// A frame's origin, moved.
    Origin,
}
