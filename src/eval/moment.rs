//! Looking back at one moment of a step: what `expect … throughout` evaluates its sides at.
//!
//! A moment is a tick of the current step. While the evaluator looks at one, a frame's or a
//! vector's name is its value then, a value that stands for a plot's latest point (`FRAME_error`,
//! a drift's errors) is the plot's value then, and `t` is the time of the step's timed motion
//! (an `integrate` or a `follow`) then. Everything else (`let`s, numbers) does not change with
//! the moment.

use std::ops::RangeInclusive;

use glam::DVec3;

use super::{Clock, Evaluator, Result, Sampled};
use crate::error::{Error, ErrorKind};
use crate::limits::MAX_THROUGHOUT_TERMS;
use crate::model::{self, Pose};
use crate::source::Span;
use crate::syntax::ast::Name;
use crate::value::Value;

impl Evaluator<'_> {
    /// The ticks `throughout` looks at: those the current step's motions so far move at, or, in
    /// a step that has not moved yet, the last step's that did. Returns them with that step.
    ///
    /// # Errors
    ///
    /// Inside a `together`, whose motions are not laid out yet, or before anything has moved.
    pub fn step_motion(&self, span: Span) -> Result<(RangeInclusive<u64>, usize)> {
        if let Some(open) = self.timeline.together {
            return Err(Error::new(span, ErrorKind::ThroughoutInTogether { open: open.span }));
        }
        let steps = &self.timeline.steps;
        // A step holds the ticks from its first to the next one's, and moves after its first.
        let ends: Vec<u64> = steps.iter().skip(1).map(|next| next.first_tick - 1).chain([self.timeline.tick]).collect();
        steps
            .iter()
            .zip(ends)
            .rev()
            .find(|(step, end)| *end > step.first_tick)
            .map(|(step, end)| (step.first_tick + 1..=end, step.index))
            .ok_or_else(|| Error::new(span, ErrorKind::ThroughoutWithoutMotion))
    }

    /// The clock of the latest timed motion, if it plays within `ticks`.
    #[must_use]
    pub fn clock_within(&self, ticks: &RangeInclusive<u64>) -> Option<Clock> {
        self.timeline.clock.filter(|clock| clock.start + 1 >= *ticks.start())
    }

    /// Makes the motion through ticks `first..=last` last `seconds` when played, however many
    /// ticks it has: a log replayed at its own speed.
    pub fn time_motion(&mut self, first: u64, last: u64, seconds: f64) {
        self.timeline.timed.push((first, last, seconds));
    }

    /// Starts a clock for a motion whose first tick is `start + 1`.
    pub fn start_clock(&mut self, start: u64, dt: f64) {
        self.timeline.clock = Some(Clock { start, dt });
    }

    /// Counts the work of a `throughout`: `terms` evaluated at each of `frames` frames.
    ///
    /// # Errors
    ///
    /// Past [`MAX_THROUGHOUT_TERMS`] in all, before any of it is done.
    pub fn count_throughout(&mut self, span: Span, frames: u64, terms: u64) -> Result<()> {
        self.throughout_terms = self.throughout_terms.saturating_add(frames.saturating_mul(terms));
        if self.throughout_terms > MAX_THROUGHOUT_TERMS {
            return Err(Error::new(span, ErrorKind::TooManyThroughout { max: MAX_THROUGHOUT_TERMS }));
        }
        Ok(())
    }

    /// Evaluates `work` as at `tick`, with `t` bound to `time` if there is one.
    pub fn at_moment<T>(&self, tick: u64, time: Option<f64>, work: impl FnOnce(&Self) -> T) -> T {
        let before = self.moment.replace(Some(tick));
        let result = match time {
            Some(t) => self.with_bound("t", Value::Number(t), work),
            None => work(self),
        };
        self.moment.set(before);
        result
    }

    /// Whether a moment is being looked at.
    #[must_use]
    pub fn looking_back(&self) -> bool {
        self.moment.get().is_some()
    }

    /// Notes that the value `name` stands for the latest point of the plot `plot`, whose values
    /// are multiplied by `scale`, angles if `angle`.
    pub fn sample_plot(&mut self, name: &str, plot: usize, scale: f64, angle: bool) {
        self.scene.sampled.insert(name.to_owned(), Sampled { plot, scale, angle });
    }

    /// The index the next plot added will have.
    #[must_use]
    pub fn next_plot(&self) -> usize {
        self.scene.plots.len()
    }

    /// A frame's pose in its parent, now or at the moment looked at; `None` if it is not defined
    /// then.
    #[must_use]
    pub fn frame_seen(&self, index: usize) -> Option<Pose> {
        let frame = &self.scene.frames[index];
        match self.moment.get() {
            None => Some(Pose { q: frame.orientation.last(), p: frame.position.last() }),
            Some(tick) => Some(Pose { q: frame.orientation.at(tick)?, p: frame.position.at(tick)? }),
        }
    }

    /// A frame's pose in the world, now or at the moment looked at.
    #[must_use]
    pub fn world_pose_seen(&self, index: usize) -> Option<Pose> {
        model::world_pose(&self.scene.frames, index, self.moment.get())
    }

    /// A vector's value, now or at the moment looked at.
    #[must_use]
    pub fn vector_seen(&self, index: usize) -> Option<DVec3> {
        let track = &self.scene.vectors[index].track;
        match self.moment.get() {
            None => Some(track.last()),
            Some(tick) => track.at(tick),
        }
    }

    /// At a moment looked at, the value of `name` if it stands for a plot's point: `None` if it
    /// does not, or no moment is looked at.
    pub(super) fn sampled_seen(&self, name: &Name) -> Option<Result<Value>> {
        let tick = self.moment.get()?;
        let sampled = self.scene.sampled.get(&name.text)?;
        let plot = &self.scene.plots[sampled.plot];
        Some(match plot.value(&self.scene.frames, tick) {
            Some(x) if sampled.angle => Ok(Value::Angle(x * sampled.scale)),
            Some(x) => Ok(Value::Number(x * sampled.scale)),
            None => Err(self.not_there(name)),
        })
    }

    /// The error for a name that is not there at the moment looked at.
    #[must_use]
    pub fn not_there(&self, name: &Name) -> Error {
        Error::new(name.span, ErrorKind::NotThereYet { name: name.text.clone() })
    }

    /// The error for a function that summarises a whole motion, called at a moment.
    ///
    /// # Errors
    ///
    /// At a moment looked at.
    pub fn whole_motion(&self, span: Span, function: &'static str) -> Result<()> {
        if self.looking_back() {
            return Err(Error::new(span, ErrorKind::WholeMotionThroughout { function }));
        }
        Ok(())
    }
}
