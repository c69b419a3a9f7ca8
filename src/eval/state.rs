//! The state a lesson builds up as it is evaluated, as data: what its names stand for, its
//! scene and its timeline, and the functions, traces and plotted expressions it keeps. A leaf:
//! the evaluator's files act on it, and it knows none of them.

use std::collections::HashMap;

use crate::model::{Followed, FrameTrack, Path, PlotTrack, SceneLabel, Step, VectorTrack, View};
use crate::source::Span;
use crate::syntax::ast::Expr;
use crate::value::Value;

/// What a name stands for.
#[derive(Debug, Clone, Copy)]
pub enum Entity {
    /// The frame with this index.
    Frame(usize),
    /// The vector with this index.
    Vector(usize),
    /// A `let`.
    Let(Value),
    /// A `symbol`: a number that `expand` keeps as a letter.
    Symbol(f64),
    /// A table of samples, `data`, with this index.
    Table(usize),
    /// A function the lesson defined, `define`, with this index.
    Function(usize),
}

impl Entity {
    /// What it is, for messages.
    #[must_use]
    pub fn noun(self) -> &'static str {
        match self {
            Self::Frame(_) => "frame",
            Self::Vector(_) => "vector",
            Self::Let(_) => "value",
            Self::Symbol(_) => "symbol",
            Self::Table(_) => "table",
            Self::Function(_) => "function",
        }
    }
}

/// Every name a lesson has defined.
#[derive(Debug, Default)]
pub struct Names {
    pub(super) entities: HashMap<String, (Entity, Span)>,
    /// `let`s and `symbol`s in the order defined, with the text of their definitions.
    pub(super) values: Vec<(String, String)>,
    /// The functions `define` defined, in order.
    pub(super) functions: Vec<Definition>,
}

/// What the lesson draws: frames, vectors, the paths they traced and the plots that follow them.
#[derive(Debug, Default)]
pub struct Scene {
    pub(super) frames: Vec<FrameTrack>,
    pub(super) vectors: Vec<VectorTrack>,
    pub(super) paths: Vec<Path>,
    /// How many paths each frame or vector has traced.
    pub(super) path_counts: HashMap<String, usize>,
    pub(super) plots: Vec<PlotTrack>,
    /// For each frame, what `plot` asked to follow.
    pub(super) followed: HashMap<usize, Vec<Followed>>,
    pub(super) labels: Vec<SceneLabel>,
    /// The frames whose components `plot` asked for, in that order.
    pub(super) components: Vec<usize>,
    /// The `let`s marked `quiet`.
    pub(super) quiet: Vec<String>,
    /// The `view`, and where it was written.
    pub(super) view: Option<(View, Span)>,
    /// Where `hide world axes` was written, if it was.
    pub(super) world_axes_hidden: Option<Span>,
    /// The tables of samples read, with their names.
    pub(super) tables: Vec<(String, std::sync::Arc<crate::data::Table>)>,
    /// The frames `trace` follows.
    pub(super) traced: Vec<Traced>,
    /// The `plot EXPRESSION`s followed.
    pub(super) expression_plots: Vec<ExpressionPlot>,
    /// The values that stand for a plot's latest point (`FRAME_error`, a drift's errors): at a
    /// moment `throughout` looks at, they are the plot's value then.
    pub(super) sampled: HashMap<String, Sampled>,
}

/// A value that is a plot's latest point.
#[derive(Debug, Clone, Copy)]
pub(super) struct Sampled {
    /// The plot, an index into the scene's.
    pub(super) plot: usize,
    /// What the plot's values are multiplied by (degrees to radians).
    pub(super) scale: f64,
    /// Whether it is an angle.
    pub(super) angle: bool,
}

/// The time of a motion that has one (`integrate`, `follow`): `t` is 0 at `start` and grows by
/// `dt` a tick.
#[derive(Debug, Clone, Copy)]
pub struct Clock {
    /// The tick at which `t` is 0.
    pub start: u64,
    /// Seconds a tick.
    pub dt: f64,
}

/// The lesson's steps and ticks.
#[derive(Debug)]
pub struct Timeline {
    pub(super) steps: Vec<Step>,
    /// The latest tick taken.
    pub(super) tick: u64,
    /// The ticks of each animated motion, first and last.
    pub(super) motions: Vec<(u64, u64)>,
    /// The `together` open, if one is.
    pub(super) together: Option<Together>,
    /// The clock of the latest motion that has one.
    pub(super) clock: Option<Clock>,
    /// Motions that last a given time (a log replayed at its own speed): first tick, last, seconds.
    pub(super) timed: Vec<(u64, u64, f64)>,
}

/// Over what `swept` sums.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Swept {
    /// The last motion, `swept(f)`.
    LastMotion,
    /// Every motion of the step so far, `swept(f, step)`.
    Step,
    /// Every motion of the lesson so far, `swept(f, lesson)`.
    Lesson,
}

/// Whose swept angles are kept.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(super) enum SweptKey {
    Frame(usize),
    Vector(usize),
}

/// Motions playing at once: each starts at `start`; the lesson goes on from `end`.
#[derive(Debug, Clone, Copy)]
pub(super) struct Together {
    /// The `together` statement.
    pub(super) span: Span,
    /// The tick the motions start after.
    pub(super) start: u64,
    /// The last tick of the longest so far.
    pub(super) end: u64,
}

/// A function a lesson defined.
#[derive(Debug, Clone)]
pub struct Definition {
    /// Its name.
    pub name: String,
    /// Where its name is written.
    pub span: Span,
    /// Its parameters' names.
    pub parameters: Vec<String>,
    /// What it computes.
    pub body: Expr,
    /// The terms one call evaluates, with those of the functions it calls.
    pub terms: u64,
    /// How deeply it calls definitions: 1 if it calls none.
    pub depth: usize,
    /// Whether its definition has an error, reported there: it cannot be called.
    pub broken: bool,
}

/// A frame being traced.
#[derive(Debug, Clone, Copy)]
pub struct Traced {
    /// The frame.
    pub(super) frame: usize,
    /// The first tick not traced yet.
    pub(super) next_tick: u64,
}

/// A `plot EXPRESSION` being followed.
#[derive(Debug, Clone)]
pub struct ExpressionPlot {
    /// What is plotted.
    pub(super) expr: Expr,
    /// The statement.
    pub(super) span: Span,
    /// Its plot, among the scene's.
    pub(super) plot: usize,
    /// Whether it is an angle, plotted in degrees.
    pub(super) angle: bool,
    /// The first tick not plotted yet.
    pub(super) next_tick: u64,
    /// The value that stands for its latest point, if it was named.
    pub(super) name: Option<String>,
}
