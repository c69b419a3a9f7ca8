//! Motions: a frame or vector moving along a curve over animation frames, with the paths its tips
//! trace and the plots that follow it.

use glam::{DQuat, DVec3};

use super::{DEGREES_PER_FRAME, DISTANCE_PER_FRAME, Evaluator, Result};
use crate::error::{Error, ErrorKind};
use crate::limits::{MAX_PATH_POINTS, MAX_PATHS, MAX_TICKS};
use crate::math;
use crate::model::{FrameTrack, Movement, Moving, Path, Plot, PlotData, PlotTrack, Pose, Strip, Tracer, Track, Turn};
use crate::source::Span;
use crate::syntax::ast::Expr;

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

    /// Frames for moving by `distance`, by default one per [`DISTANCE_PER_FRAME`].
    ///
    /// # Errors
    ///
    /// As [`Evaluator::frame_count`].
    pub fn frames_for_distance(&self, frames: Option<&Expr>, distance: f64) -> Result<u64> {
        self.frame_count(frames, distance / DISTANCE_PER_FRAME)
    }

    /// Moves a frame along `curve` over the next `count` ticks, ending exactly at `end`, and
    /// records the paths its axis tips trace and what `plot` follows.
    ///
    /// # Errors
    ///
    /// Past the limit on animation frames.
    pub fn animate_frame(&mut self, index: usize, span: Span, count: u64, curve: Turn, end: DQuat) -> Result<()> {
        self.ensure_shown(index, span)?;
        let frame = &self.scene.frames[index];
        let start_tick = self.motion_start(frame.orientation.last_tick());
        let end_tick = super::ticks_after(start_tick, span, count)?;
        // The tips are traced in the parent's coordinates, so that the path goes where the
        // parent later carries the frame.
        let origin = frame.position.last();
        let strips = (0..3)
            .map(|axis| Strip {
                tracer: Tracer::Axis(axis),
                points: path_parameters(count)
                    .map(|t| {
                        let q = math::normalized_or_identity(if t == 1.0 { end } else { DQuat::at(&curve, t) });
                        origin + math::local_to_world(q, math::BODY_AXES[axis])
                    })
                    .collect(),
            })
            .collect();
        let (owner, parent) = (frame.name.clone(), frame.parent);
        self.scene.frames[index].orientation.push_motion(start_tick, end_tick, curve, end);
        self.push_traced(count, owner, parent, start_tick, strips);
        self.take_motion(start_tick, end_tick);
        self.follow_motion(index, (start_tick + 1, end_tick));
        Ok(())
    }

    /// Extends the plots that `plot` asked for of a frame over one more of its motions.
    fn follow_motion(&mut self, index: usize, motion: (u64, u64)) {
        let Some(wanted) = self.scene.followed.get(&index).cloned() else { return };
        let name = self.scene.frames[index].name.clone();
        let plots = wanted.into_iter().flat_map(|quantity| {
            let frame = name.clone();
            (0..quantity.curves()).map(move |curve| Plot::Followed { frame: frame.clone(), quantity, curve })
        });
        for plot in plots {
            match self.scene.plots.iter_mut().find(|p| p.plot == plot) {
                Some(PlotTrack { data: PlotData::Follows { motions, .. }, .. }) => motions.push(motion),
                Some(_) => unreachable!("a frame's speed and norm follow its motions"),
                None => self
                    .scene
                    .plots
                    .push(PlotTrack { plot, data: PlotData::Follows { frame: index, motions: vec![motion] } }),
            }
        }
    }

    /// Adds a plot of values computed elsewhere, one per tick from `first_tick` on.
    pub fn plot_series(&mut self, plot: Plot, first_tick: u64, values: Vec<f64>) {
        self.push_plot(PlotTrack { plot, data: PlotData::Series { first_tick, values } });
    }

    /// Adds a plot.
    pub fn push_plot(&mut self, plot: PlotTrack) {
        self.scene.plots.push(plot);
    }

    /// Moves a vector along `curve` over the next `count` ticks, as [`Evaluator::animate_frame`]
    /// does a frame, and records the path its tip traces.
    ///
    /// # Errors
    ///
    /// Past the limit on animation frames.
    pub fn animate_vector(&mut self, index: usize, span: Span, count: u64, curve: Movement, end: DVec3) -> Result<()> {
        let vector = &self.scene.vectors[index];
        if let Some((_, hidden)) = vector.hidden {
            return Err(Error::new(span, ErrorKind::MovesHidden { what: "vector", name: vector.name.clone(), hidden }));
        }
        let start_tick = self.motion_start(vector.track.last_tick());
        let end_tick = super::ticks_after(start_tick, span, count)?;
        // A vector given in a frame's coordinates traces its path where the frame holds it.
        // A vector given in a frame's coordinates traces its path in them, where the frame holds it.
        let holder = vector.frame.as_ref().and_then(|f| self.scene.frames.iter().position(|t| &t.name == f));
        let points =
            path_parameters(count).map(|t| vector.origin + if t == 1.0 { end } else { DVec3::at(&curve, t) }).collect();
        let strips = vec![Strip { tracer: Tracer::Vector(vector.color), points }];
        let owner = vector.name.clone();
        self.scene.vectors[index].track.push_motion(start_tick, end_tick, curve, end);
        self.push_traced(count, owner, holder, start_tick, strips);
        self.take_motion(start_tick, end_tick);
        Ok(())
    }

    /// Moves a frame's origin along `curve`, in its parent's coordinates, over the next `count`
    /// ticks, ending exactly at `end`, and records the path it traces.
    ///
    /// # Errors
    ///
    /// Past the limit on animation frames.
    pub fn animate_position(
        &mut self,
        index: usize,
        span: Span,
        count: u64,
        curve: Movement,
        end: DVec3,
    ) -> Result<()> {
        self.ensure_shown(index, span)?;
        let frame = &self.scene.frames[index];
        let start_tick = self.motion_start(frame.position.last_tick());
        let end_tick = super::ticks_after(start_tick, span, count)?;
        let points = path_parameters(count).map(|t| if t == 1.0 { end } else { DVec3::at(&curve, t) }).collect();
        let strips = vec![Strip { tracer: Tracer::Origin, points }];
        let (owner, parent) = (frame.name.clone(), frame.parent);
        self.scene.frames[index].position.push_motion(start_tick, end_tick, curve, end);
        self.push_traced(count, owner, parent, start_tick, strips);
        self.take_motion(start_tick, end_tick);
        Ok(())
    }

    /// Moves an existing frame through orientations computed elsewhere (an `integrate`), one a
    /// tick, as one motion, tracing its tips' paths. Returns the tick of the first.
    pub fn animate_computed(&mut self, index: usize, values: Vec<DQuat>) -> u64 {
        let Some(&last) = values.last() else { return self.timeline.tick };
        let frame = &self.scene.frames[index];
        let start = self.motion_start(frame.orientation.last_tick());
        let end = start + values.len() as u64;
        let origin = frame.position.last();
        // The tips' paths, at most as many points as a rotation's.
        let stride = values.len().div_ceil(usize::try_from(MAX_PATH_POINTS).unwrap_or(usize::MAX)).max(1);
        let strips = (0..3)
            .map(|axis| Strip {
                tracer: Tracer::Axis(axis),
                points: std::iter::once(frame.orientation.last())
                    .chain(values.iter().copied().step_by(stride))
                    .chain([last])
                    .map(|q| origin + math::local_to_world(math::normalized_or_identity(q), math::BODY_AXES[axis]))
                    .collect(),
            })
            .collect();
        let (owner, parent) = (frame.name.clone(), frame.parent);
        self.scene.frames[index].orientation.push_motion(start, end, Turn::Samples(values), last);
        self.push_path(owner, parent, start, strips);
        self.take_motion(start, end);
        self.follow_motion(index, (start + 1, end));
        start + 1
    }

    /// Moves an existing frame through an integration of a table's samples, one step a tick, as
    /// one motion. A log's minutes of turning would trace a tangle of paths: it is drawn
    /// untraced. Returns the tick of the first step.
    pub fn animate_integrated(
        &mut self,
        index: usize,
        integration: std::sync::Arc<crate::model::integration::Integration>,
    ) -> u64 {
        let steps = integration.steps() as u64;
        if steps == 0 {
            return self.timeline.tick;
        }
        let last = integration.last();
        let start = self.motion_start(self.scene.frames[index].orientation.last_tick());
        let end = start + steps;
        let curve = Turn::Integrated(integration);
        self.scene.frames[index].orientation.push_motion(start, end, curve, last);
        self.take_motion(start, end);
        self.follow_motion(index, (start + 1, end));
        start + 1
    }

    /// The world pose of a frame's parent now: the identity for a frame in the world.
    #[must_use]
    pub fn parent_pose(&self, index: usize) -> Pose {
        self.scene.frames[index]
            .parent
            .and_then(|parent| crate::model::world_pose(&self.scene.frames, parent, None))
            .unwrap_or(Pose::IDENTITY)
    }

    /// A direction given in the world, in the coordinates of a frame's parent: what a turn about
    /// a world axis is about, for a frame placed in a parent. The same direction for a frame in
    /// the world.
    #[must_use]
    pub fn world_to_parent(&self, index: usize, direction: DVec3) -> DVec3 {
        math::sandwich(math::inverse(self.parent_pose(index).q), direction)
    }

    /// A rotation of the world, as the rotation of a frame's parent's coordinates it is:
    /// `P⁻¹ g P`. The same rotation for a frame in the world.
    #[must_use]
    pub fn world_turn_in_parent(&self, index: usize, g: DQuat) -> DQuat {
        let parent = self.parent_pose(index).q;
        math::inverse(parent) * g * parent
    }

    /// Frame `other`'s orientation in the world, in the coordinates of frame `index`'s parent:
    /// where `index` must turn to, to be turned as `other` is.
    #[must_use]
    pub fn orientation_for(&self, index: usize, other: usize) -> DQuat {
        math::inverse(self.parent_pose(index).q) * self.world_pose_now(other).q
    }

    /// The world pose of a frame now.
    #[must_use]
    pub fn world_pose_now(&self, index: usize) -> Pose {
        crate::model::world_pose(&self.scene.frames, index, None).unwrap_or(Pose::IDENTITY)
    }

    /// Adds a frame whose orientations were computed elsewhere (a `drift`): defined at the current
    /// tick as `values[0]`, then one value per tick after it, as one motion. The frame's own
    /// track is replaced.
    pub fn push_computed_frame(&mut self, mut frame: FrameTrack, values: Vec<DQuat>) {
        let start = self.timeline.tick;
        let mut track = Track::new(start, values[0]);
        let moves = values.len() as u64 - 1;
        if moves > 0 {
            let last = values[values.len() - 1];
            track.push_motion(start, start + moves, Turn::Samples(values[1..].to_vec()), last);
        }
        self.take_motion(start, start + moves);
        frame.orientation = track;
        self.scene.frames.push(frame);
    }

    /// The path a motion of `count` frames traced, unless it is a jump of one frame: the straight
    /// chord between its ends would be a path nothing took.
    fn push_traced(&mut self, count: u64, owner: String, frame: Option<usize>, tick: u64, strips: Vec<Strip>) {
        if count > 1 {
            self.push_path(owner, frame, tick, strips);
        }
    }

    pub(super) fn push_path(&mut self, owner: String, frame: Option<usize>, tick: u64, strips: Vec<Strip>) {
        if self.scene.paths.len() >= MAX_PATHS {
            return;
        }
        let count = self.scene.path_counts.entry(owner.clone()).or_insert(0);
        *count += 1;
        let number = *count;
        self.scene.paths.push(Path { owner, frame, number, tick, until: None, strips });
    }
}

/// The parameters `t` at which a motion of `count` frames is traced: from 0 to 1, at most
/// [`MAX_PATH_POINTS`] of them.
fn path_parameters(count: u64) -> impl Iterator<Item = f64> {
    let segments = count.min(MAX_PATH_POINTS - 1);
    (0..=segments).map(move |k| k as f64 / segments as f64)
}
