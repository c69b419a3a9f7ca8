//! What the lesson draws, as the evaluator builds it: frames, vectors, tables, the view, the
//! plots and what they follow, and the angles swept.

use glam::{DQuat, DVec3};

use super::state::{Entity, Swept, SweptKey};
use super::{Evaluator, Result};
use crate::error::{Error, ErrorKind};
use crate::math;
use crate::model::{Color, Followed, FrameTrack, Plot, SceneLabel, VectorTrack, View};
use crate::source::Span;
use crate::syntax::ast::Name;
use crate::value::Series;

impl Evaluator<'_> {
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
        self.scene.tables.push((name.to_owned(), std::sync::Arc::new(table)));
        self.scene.tables.len() - 1
    }
    /// The table with this index.
    #[must_use]
    pub fn table(&self, index: usize) -> &crate::data::Table {
        &self.scene.tables[index].1
    }
    /// The table with this index, shared: an integration steps through it when asked.
    #[must_use]
    pub fn shared_table(&self, index: usize) -> std::sync::Arc<crate::data::Table> {
        self.scene.tables[index].1.clone()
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
    pub(super) fn swept<T: crate::model::Moving>(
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
    /// Shows a frame's components in the components plot.
    pub fn plot_components(&mut self, frame: usize) {
        if !self.scene.components.contains(&frame) {
            self.scene.components.push(frame);
        }
    }
    /// Takes a vector off the screen from now on, its name and the paths it traced with it.
    ///
    /// # Errors
    ///
    /// If it is hidden already.
    pub fn hide_vector(&mut self, index: usize, span: Span) -> Result<()> {
        let tick = self.timeline.tick;
        let vector = &mut self.scene.vectors[index];
        if let Some((_, hidden)) = vector.hidden {
            return Err(Error::new(
                span,
                ErrorKind::AlreadyHidden { what: "vector", name: vector.name.clone(), hidden },
            ));
        }
        vector.hidden = Some((tick, span));
        Ok(())
    }
    /// Takes a frame off the screen from now on: its axes, its labels and the paths its motions
    /// traced.
    ///
    /// # Errors
    ///
    /// If it is hidden already, or holds a frame or a vector still shown.
    pub fn hide_frame(&mut self, index: usize, span: Span) -> Result<()> {
        let tick = self.timeline.tick;
        let frame = &self.scene.frames[index];
        if let Some((_, hidden)) = frame.hidden {
            return Err(Error::new(span, ErrorKind::AlreadyHidden { what: "frame", name: frame.name.clone(), hidden }));
        }
        let held_frame = self
            .scene
            .frames
            .iter()
            .find(|f| f.parent == Some(index) && f.hidden.is_none())
            .map(|f| (format!("frame `{}`", f.name), f.drawn.span));
        let held_vector = || {
            self.scene
                .vectors
                .iter()
                .find(|v| v.frame.as_deref() == Some(frame.name.as_str()) && v.hidden.is_none())
                .map(|v| (format!("vector `{}`", v.name), v.drawn.span))
        };
        if let Some((held, held_span)) = held_frame.or_else(held_vector) {
            return Err(Error::new(span, ErrorKind::HidesHolder { frame: frame.name.clone(), held, held_span }));
        }
        self.scene.frames[index].hidden = Some((tick, span));
        Ok(())
    }
    /// An error if frame `index` is hidden: a motion of it would show nothing.
    ///
    /// # Errors
    ///
    /// If it is hidden.
    pub fn ensure_shown(&self, index: usize, span: Span) -> Result<()> {
        let frame = &self.scene.frames[index];
        match frame.hidden {
            Some((_, hidden)) => {
                Err(Error::new(span, ErrorKind::MovesHidden { what: "frame", name: frame.name.clone(), hidden }))
            }
            None => Ok(()),
        }
    }
    /// Leaves the world's axes out of the whole lesson.
    ///
    /// # Errors
    ///
    /// Once a step has begun, or if they are hidden already.
    pub fn hide_world_axes(&mut self, span: Span) -> Result<()> {
        if let Some(first_step) = self.timeline.steps.get(1).and_then(|step| step.span) {
            return Err(Error::new(span, ErrorKind::WorldAxesLate { first_step }));
        }
        if let Some(hidden) = self.scene.world_axes_hidden {
            return Err(Error::new(span, ErrorKind::WorldAxesHiddenTwice { hidden }));
        }
        self.scene.world_axes_hidden = Some(span);
        Ok(())
    }
    /// Takes the paths that the vector or frame `owner` traced so far off the screen from now on,
    /// and leaves it shown: a step is done with the road, and the next step compares poses.
    ///
    /// # Errors
    ///
    /// If none is shown: it traced none, they are hidden already, or it is.
    pub fn hide_paths(&mut self, owner: &Name, span: Span) -> Result<()> {
        let tick = self.timeline.tick;
        let (what, hidden) = match self.lookup(owner, "vector or frame")? {
            Entity::Frame(index) => ("frame", self.scene.frames[index].hidden.is_some()),
            Entity::Vector(index) => ("vector", self.scene.vectors[index].hidden.is_some()),
            other => return Err(super::wrong_kind(owner, other, "vector or frame")),
        };
        let mut shown = self
            .scene
            .paths
            .iter_mut()
            .filter(|p| p.owner == owner.text && p.until.is_none() && p.tick < tick)
            .peekable();
        if hidden || shown.peek().is_none() {
            return Err(Error::new(span, ErrorKind::NoPathsShown { what, name: owner.text.clone() }));
        }
        for path in shown {
            path.until = Some(tick);
        }
        Ok(())
    }
    /// Takes the labels written `written` (quotes included) off the screen from now on.
    ///
    /// # Errors
    ///
    /// If none is shown.
    pub fn hide_label(&mut self, written: &str, span: Span) -> Result<()> {
        let tick = self.timeline.tick;
        let mut found = false;
        for label in self.scene.labels.iter_mut().filter(|l| l.until.is_none() && l.written == written) {
            label.until = Some(tick);
            found = true;
        }
        if found {
            return Ok(());
        }
        let shown = self.scene.labels.iter().filter(|l| l.until.is_none()).map(|l| l.written.clone()).collect();
        Err(Error::new(span, ErrorKind::NoSuchLabel { written: written.to_owned(), shown }))
    }
    /// Draws words in the scene from now on.
    pub fn push_label(&mut self, text: String, written: String, position: DVec3, color: Option<Color>, span: Span) {
        let tick = self.timeline.tick;
        // A label at the point of an earlier one replaces it: a step's result updated in place.
        for earlier in self.scene.labels.iter_mut().filter(|l| l.until.is_none()) {
            if earlier.position.distance(position) < 1e-9 {
                earlier.until = Some(tick);
            }
        }
        self.scene.labels.push(SceneLabel { text, written, position, tick, until: None, color, span });
    }
    /// Follows a quantity of a frame in a plot, from its next motion on.
    pub fn follow(&mut self, frame: usize, quantity: Followed) {
        let wanted = self.scene.followed.entry(frame).or_default();
        if !wanted.contains(&quantity) {
            wanted.push(quantity);
        }
    }
}
