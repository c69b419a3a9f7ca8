//! Motions: a frame or vector sampled over animation frames, with the paths its tips trace and
//! the plots that follow it.

use glam::{DQuat, DVec3};

use super::{DEGREES_PER_FRAME, Evaluator, Result};
use crate::error::{Error, ErrorKind};
use crate::limits::{MAX_PATH_POINTS, MAX_TICKS};
use crate::math;
use crate::model::{FrameTrack, Path, Plot, PlotTrack, Sample, Strip, Tracer, last};
use crate::source::Span;
use crate::syntax::ast::Expr;

/// What `plot` follows of a frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// The angle turned per animation frame, in degrees.
    Speed,
    /// The quaternion's norm.
    Norm,
}

impl Evaluator<'_> {
    /// `frames N`, or `default` frames if absent.
    ///
    /// # Errors
    ///
    /// If N is not a whole number of frames within the limit.
    pub fn frame_count(&self, frames: Option<&Expr>, default: f64) -> Result<u64> {
        let Some(expr) = frames else {
            return Ok(default.ceil().clamp(1.0, MAX_TICKS as f64) as u64);
        };
        let found = self.number(expr)?;
        if found.fract() != 0.0 || found < 1.0 || found >= MAX_TICKS as f64 {
            return Err(Error::new(expr.span, ErrorKind::FrameCount { max: MAX_TICKS - 1, found }));
        }
        Ok(found as u64)
    }

    /// Frames for turning by `angle` radians, by default one per [`DEGREES_PER_FRAME`].
    ///
    /// # Errors
    ///
    /// As [`Evaluator::frame_count`].
    pub fn frames_for_angle(&self, frames: Option<&Expr>, angle: f64) -> Result<u64> {
        self.frame_count(frames, angle.to_degrees().abs() / DEGREES_PER_FRAME)
    }

    /// Samples a frame's motion over `count` ticks, `at(t)` for `t` in `(0, 1)` and exactly
    /// `end` at the last, and records the paths its axis tips trace and what `plot` follows.
    ///
    /// # Errors
    ///
    /// Past the limit on animation frames.
    pub fn animate_frame(
        &mut self,
        index: usize,
        span: Span,
        count: u64,
        at: impl Fn(f64) -> DQuat,
        end: DQuat,
    ) -> Result<()> {
        let end_tick = self.next_ticks(span, count)?;
        let start_tick = self.timeline.tick;
        let first_new = self.scene.frames[index].samples.len();
        let track = &mut self.scene.frames[index];
        let start = last(&track.samples);
        sample_motion(&mut track.samples, start_tick, end_tick, &at, end);
        let position = track.position;
        let strips = (0..3)
            .map(|axis| Strip {
                tracer: Tracer::Axis(axis),
                points: path_parameters(count)
                    .map(|t| {
                        let q = if t == 1.0 { end } else { at(t) };
                        position + math::local_to_world(math::normalized_or_identity(q), math::BODY_AXES[axis])
                    })
                    .collect(),
            })
            .collect();
        let owner = track.name.clone();
        self.push_path(owner, start_tick, strips);
        self.timeline.motions.push((start_tick + 1, end_tick));
        self.follow_motion(index, start, first_new);
        self.timeline.tick = end_tick;
        Ok(())
    }

    /// Appends to the plots that `plot` asked for the frame's samples from `first_new` on.
    fn follow_motion(&mut self, index: usize, start: DQuat, first_new: usize) {
        let Some(wanted) = self.scene.plotted.get(&index).cloned() else { return };
        let track: &FrameTrack = &self.scene.frames[index];
        let name = track.name.clone();
        let new: Vec<Sample<DQuat>> = track.samples[first_new..].to_vec();
        for quantity in wanted {
            let plot = match quantity {
                Quantity::Speed => Plot::Speed { frame: name.clone() },
                Quantity::Norm => Plot::Norm { frame: name.clone() },
            };
            let mut previous = start;
            let samples: Vec<Sample<f64>> = new
                .iter()
                .map(|sample| {
                    let value = match quantity {
                        Quantity::Speed => math::rotation_angle_between(previous, sample.value).to_degrees(),
                        Quantity::Norm => sample.value.length(),
                    };
                    previous = sample.value;
                    Sample { tick: sample.tick, value }
                })
                .collect();
            self.plot_samples(plot, samples);
        }
    }

    /// Appends samples to a plot, which is made if it is new.
    pub fn plot_samples(&mut self, plot: Plot, samples: Vec<Sample<f64>>) {
        match self.scene.plots.iter_mut().find(|p| p.plot == plot) {
            Some(track) => track.samples.extend(samples),
            None => self.scene.plots.push(PlotTrack { plot, samples }),
        }
    }

    /// Samples a vector's motion over `count` ticks, as [`Evaluator::animate_frame`] does a
    /// frame's, and records the path its tip traces.
    ///
    /// # Errors
    ///
    /// Past the limit on animation frames.
    pub fn animate_vector(
        &mut self,
        index: usize,
        span: Span,
        count: u64,
        at: impl Fn(f64) -> DVec3,
        end: DVec3,
    ) -> Result<()> {
        let end_tick = self.next_ticks(span, count)?;
        let start_tick = self.timeline.tick;
        let track = &mut self.scene.vectors[index];
        sample_motion(&mut track.samples, start_tick, end_tick, &at, end);
        // A vector given in a frame's coordinates traces its path where the frame holds it.
        let (origin, frame, owner, color) = (track.origin, track.frame.clone(), track.name.clone(), track.color);
        let (frame_q, frame_position) = match frame.and_then(|f| self.scene.frames.iter().find(|t| t.name == f)) {
            Some(frame) => (math::normalized_or_identity(last(&frame.samples)), frame.position),
            None => (DQuat::IDENTITY, DVec3::ZERO),
        };
        let points = path_parameters(count)
            .map(|t| frame_position + math::sandwich(frame_q, origin + if t == 1.0 { end } else { at(t) }))
            .collect();
        let strips = vec![Strip { tracer: Tracer::Vector(color), points }];
        self.push_path(owner, start_tick, strips);
        self.timeline.motions.push((start_tick + 1, end_tick));
        self.timeline.tick = end_tick;
        Ok(())
    }

    /// Adds a frame whose samples were computed elsewhere (a `drift`), taking the ticks after the
    /// current one; they form one motion.
    pub fn push_computed_frame(&mut self, track: FrameTrack) {
        let start = self.timeline.tick;
        let end = track.samples.last().map_or(start, |s| s.tick);
        if end > start {
            self.timeline.motions.push((start + 1, end));
        }
        self.timeline.tick = end;
        self.scene.frames.push(track);
    }

    fn push_path(&mut self, owner: String, tick: u64, strips: Vec<Strip>) {
        let count = self.scene.path_counts.entry(owner.clone()).or_insert(0);
        *count += 1;
        let number = *count;
        self.scene.paths.push(Path { owner, number, tick, strips });
    }
}

/// Appends a motion's samples: `at(t)` at each tick after `start_tick`, with `t` running up to 1,
/// and exactly `end` at `end_tick`, so that rounding in `at` never shows in the final state.
fn sample_motion<T>(samples: &mut Vec<Sample<T>>, start_tick: u64, end_tick: u64, at: &impl Fn(f64) -> T, end: T) {
    let count = end_tick - start_tick;
    samples.extend((1..count).map(|k| Sample { tick: start_tick + k, value: at(k as f64 / count as f64) }));
    samples.push(Sample { tick: end_tick, value: end });
}

/// The parameters `t` at which a motion of `count` frames is traced: from 0 to 1, at most
/// [`MAX_PATH_POINTS`] of them.
fn path_parameters(count: u64) -> impl Iterator<Item = f64> {
    let segments = count.min(MAX_PATH_POINTS - 1);
    (0..=segments).map(move |k| k as f64 / segments as f64)
}
