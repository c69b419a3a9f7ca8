//! The part of a lesson in a window of ticks, as chunks: its frames, vectors, labels, paths,
//! plots and narration, each entity's rows sent in columns.

use glam::{DQuat, DVec3};
use rerun::components::Radius;
use rerun::log::{Chunk, RowId};
use rerun::{
    Arrows3D, AsComponents, EntityPath, LineStrips3D, Points2D, Points3D, Scalars, SerializedComponentColumn,
    SeriesLines, TextDocument, TimeColumn, TimePoint, Timeline, Transform3D, TransformAxes3D,
};

use super::base::{
    FRAME_TIMELINE, ROWS_PER_CHUNK, RecordError, STEP_TIMELINE, TIME_TIMELINE, axis_points, image_points, rgb,
    seconds_to_nanos, to_f32,
};
use super::rows;
use super::sinks::Chunks;
use crate::model::envelope::Envelope;
use crate::model::{FrameTrack, Lesson, PlotData, PlotTrack, SceneLabel, Tracer, VectorTrack};
use crate::output::camera;
use crate::output::style::{self, BODY_AXIS_COLORS, COMPONENTS, FRAME_NAME_COLOR, LABEL_COLOR, PLOT_COLORS};

/// Where a tick of the lesson is shown on the timelines.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stamp {
    /// The `step` timeline.
    pub step: i64,
    /// The `frame` timeline.
    pub frame: i64,
    /// The `time` timeline, in seconds.
    pub seconds: f64,
}

/// Sends the part of a lesson that falls in a window of ticks, at the times `stamp` gives them.
///
/// A recording sends the whole lesson at once; a live session sends one tick at a time, as the
/// presenter reaches it, and at the start of a step re-sends (`hold`) the state the lesson is in
/// there, so that going back shows the earlier state again.
pub(crate) struct Writer<'a> {
    /// The lesson.
    pub lesson: &'a Lesson,
    /// Where the chunks go.
    pub out: &'a dyn Chunks,
    /// The camera the scene is seen through, which labels are placed for.
    pub camera: &'a camera::Camera,
    /// Where each tick is shown on the timelines.
    pub stamp: &'a dyn Fn(u64) -> Stamp,
    /// The ticks to send.
    pub window: std::ops::Range<u64>,
    /// Whether to re-send the state held at the window's start.
    pub hold: bool,
}

impl Writer<'_> {
    /// Sends the window.
    pub(crate) fn send(&self) -> Result<(), RecordError> {
        let plotted = &self.lesson.component_plots;
        let own_colors = style::frame_colors(self.lesson);
        for (index, own) in own_colors.iter().enumerate() {
            let alone = plotted.len() == 1;
            let colors = plotted
                .contains(&index)
                .then(|| style::component_colors(own.unwrap_or(style::COMPONENT_COLORS[0]), alone));
            self.frame(index, colors, *own)?;
        }
        let pinhole = camera::orthographic(self.lesson);
        for (index, label) in self.lesson.labels.iter().enumerate() {
            self.label(index, label, pinhole.is_some())?;
        }
        for track in &self.lesson.vectors {
            self.vector(track)?;
        }
        for path in &self.lesson.paths {
            self.path(path)?;
        }
        let plots = &self.lesson.plots;
        // Each plot's place among the curves of its view, and how many the view has. The viewer
        // draws a view's curves in the order of their entity paths, each over the ones before,
        // so the place is that order: the wider curves drawn first show as the later ones' rims.
        let styles: Vec<(String, rerun::EntityPath)> = plots
            .iter()
            .map(|plot| {
                let style = style::plot(&plot.plot);
                (style.group, rerun::EntityPath::from(style.path.as_str()))
            })
            .collect();
        let places: Vec<(usize, usize)> = styles
            .iter()
            .map(|(view, path)| {
                let others = styles.iter().filter(|(other, _)| other == view);
                (others.clone().filter(|(_, other)| other < path).count(), others.count())
            })
            .collect();
        let mut sent = vec![false; plots.len()];
        for (index, plot) in plots.iter().enumerate() {
            if sent[index] {
                continue;
            }
            // The curves of one quantity of a frame (its yaw, pitch and roll) in one walk.
            let group: Vec<(&PlotTrack, (usize, usize))> = (index..plots.len())
                .filter(|&other| {
                    let same = other == index || same_walk(plot, &plots[other]);
                    sent[other] |= same;
                    same
                })
                .map(|other| (&plots[other], places[other]))
                .collect();
            self.plots(&group, &own_colors)?;
        }
        self.placed_labels(self.camera, Place::Scene, &own_colors)?;
        if let Some(pinhole) = pinhole {
            self.placed_labels(self.camera, Place::Image(&pinhole), &own_colors)?;
        }
        self.narration()
    }

    /// The labels of the frames and vectors, where `camera` sees them clear of what they label
    /// ([`camera::frame_labels`], [`camera::vector_label`]), moved as that moves: in the 3D scene,
    /// or again in an orthographic view's image, where Rerun's 2D view does not draw the labels
    /// of what it projects. A `label`'s words stay where the lesson put them.
    fn placed_labels(
        &self,
        camera: &camera::Camera,
        place: Place<'_>,
        own_colors: &[Option<[u8; 3]>],
    ) -> Result<(), RecordError> {
        let lesson = self.lesson;
        let axis_colors = BODY_AXIS_COLORS.map(style::label_color);
        // Where every frame's labels are at a tick, worked out once for all of them.
        let cache: std::cell::RefCell<std::collections::HashMap<u64, std::rc::Rc<FrameLabels>>> =
            std::cell::RefCell::default();
        let frames_at = |tick: u64| {
            let mut cache = cache.borrow_mut();
            std::rc::Rc::clone(
                cache.entry(tick).or_insert_with(|| std::rc::Rc::new(camera::frames_labels_at(camera, lesson, tick))),
            )
        };
        for (index, track) in lesson.frames.iter().enumerate() {
            let path = style::frame(&lesson.frames, index);
            let name_color = own_colors[index].map_or(FRAME_NAME_COLOR, style::label_color);
            let plain = track.drawn.plain;
            let placed = |tick: u64| frames_at(tick)[index];
            let mut ticks = Vec::new();
            self.chain_ticks(Some(index), &mut ticks);
            // Its name keeps clear of the other frames' labels and axes, and of the vectors drawn
            // from its origin: where they come, go or move, it may move.
            for other in 0..lesson.frames.len() {
                self.chain_ticks(Some(other), &mut ticks);
                ticks.push(lesson.frames[other].orientation.first_tick());
            }
            for vector in &lesson.vectors {
                ticks.extend([Some(vector.track.first_tick()), vector.hidden_at()].into_iter().flatten());
                self.track_ticks(&vector.track, &mut ticks);
            }
            let first = track.orientation.first_tick();
            match place {
                Place::Scene => {
                    if !plain {
                        let at = |tick: u64| placed(tick).map(|p| p[..3].to_vec());
                        let labels = Labels {
                            path: &style::frame_axis_labels(&path),
                            words: &["x", "y", "z"],
                            colors: &axis_colors,
                        };
                        self.labels(place, Some(index), &labels, first, ticks.clone(), &at)?;
                    }
                    let at = |tick: u64| placed(tick).map(|p| vec![p[3]]);
                    let labels =
                        Labels { path: &style::frame_name_label(&path), words: &[&track.name], colors: &[name_color] };
                    self.labels(place, Some(index), &labels, first, ticks, &at)?;
                }
                Place::Image(_) => {
                    let words: Vec<&str> = if plain { vec![&track.name] } else { vec!["x", "y", "z", &track.name] };
                    let mut colors = if plain { vec![] } else { axis_colors.to_vec() };
                    colors.push(name_color);
                    let at = |tick: u64| placed(tick).map(|p| if plain { vec![p[3]] } else { p.to_vec() });
                    let labels = Labels { path: &path, words: &words, colors: &colors };
                    self.labels(place, None, &labels, first, ticks, &at)?;
                }
            }
        }
        for (index, track) in lesson.vectors.iter().enumerate().filter(|(_, v)| !v.drawn.plain) {
            let holder = lesson.holder(index);
            let color = style::label_color(style::rgb(track.color));
            let at =
                |tick: u64| camera::vector_label_at(camera, lesson, index, tick, &frames_at(tick)).map(|p| vec![p]);
            let path = style::label_of(&style::vector(&lesson.frames, track));
            let mut ticks = Vec::new();
            self.track_ticks(&track.track, &mut ticks);
            self.chain_ticks(holder, &mut ticks);
            // It keeps clear of the labels of a frame it is drawn from, which move as it turns.
            let first = track.track.first_tick();
            let base = lesson.vector_in_world(index, first).map(|(base, _)| base);
            for frame in 0..lesson.frames.len() {
                let from = lesson
                    .world_pose(frame, first)
                    .zip(base)
                    .is_some_and(|(pose, b)| pose.p.distance(b) < camera::FROM_ORIGIN);
                if from {
                    self.chain_ticks(Some(frame), &mut ticks);
                }
            }
            let labels = Labels { path: &path, words: &[&track.name], colors: &[color] };
            self.labels(place, holder, &labels, track.track.first_tick(), ticks, &at)?;
        }
        if let Place::Image(_) = place {
            for (index, label) in lesson.labels.iter().enumerate() {
                let color = style::label_color(label.color.map_or(LABEL_COLOR, style::rgb));
                let at = |tick: u64| label.until.is_none_or(|until| tick < until).then(|| vec![label.position]);
                // Still: only where it appears.
                let labels = Labels { path: &style::label(index), words: &[&label.text], colors: &[color] };
                self.labels(place, None, &labels, label.tick, Vec::new(), &at)?;
            }
        }
        Ok(())
    }

    /// The ticks of the window at which `track` has a row, as the 3D scene draws it: thinned
    /// where it changes slowly.
    fn track_ticks<T: crate::model::Moving>(&self, track: &crate::model::Track<T>, ticks: &mut Vec<u64>) {
        let _ = rows::rows::<_, ()>(track, self.window.clone(), self.hold, &[], &mut |row| {
            ticks.push(row.tick);
            Ok(())
        });
    }

    /// The ticks at which frame `frame`, or any frame that carries it, has a row.
    fn chain_ticks(&self, mut frame: Option<usize>, ticks: &mut Vec<u64>) {
        while let Some(index) = frame {
            let track = &self.lesson.frames[index];
            self.track_ticks(&track.orientation, ticks);
            self.track_ticks(&track.position, ticks);
            frame = track.parent;
        }
    }

    /// `labels`, for what is drawn from tick `first` on, at the points `at` gives in the world:
    /// at its first tick in the window, and at each of `ticks` (those at which what carries it
    /// has a row) where they moved. In the 3D scene they are given in the coordinates of frame
    /// `holder`, whose transform carries them (the world's if `None`); in an orthographic view,
    /// in its camera's image, at the path [`style::projected`] gives.
    fn labels(
        &self,
        place: Place<'_>,
        holder: Option<usize>,
        labels: &Labels<'_>,
        first: u64,
        ticks: Vec<u64>,
        at: &dyn Fn(u64) -> Option<Vec<glam::DVec3>>,
    ) -> Result<(), RecordError> {
        let Labels { path, words, colors } = *labels;
        let colors = || colors.iter().copied().map(rgb);
        match place {
            Place::Scene => {
                let local = |tick: u64| {
                    let into = match holder {
                        Some(frame) => self.lesson.world_pose(frame, tick)?.inverse(),
                        None => crate::math::pose::Pose::IDENTITY,
                    };
                    let points: Vec<[f32; 3]> = at(tick)?.into_iter().map(|p| to_f32(into.carry(p))).collect();
                    points.iter().flatten().all(|c| c.is_finite()).then_some(points)
                };
                let full = |points: &[[f32; 3]]| -> Box<dyn AsComponents> {
                    Box::new(
                        Points3D::new(points.iter().copied())
                            .with_labels(words.iter().copied())
                            .with_colors(colors())
                            .with_radii([0.001]),
                    )
                };
                let moves = |rows: &[Vec<[f32; 3]>]| {
                    Ok(Points3D::update_fields()
                        .with_positions(rows.iter().flatten().copied())
                        .columns(rows.iter().map(Vec::len))?
                        .collect())
                };
                self.moving_points(path, first, ticks, &local, &full, moves)
            }
            Place::Image(pinhole) => {
                // A point the camera cannot see (behind it, or a quaternion of zero length): no row.
                let image = |tick: u64| {
                    let points = image_points(pinhole, &at(tick)?);
                    points.iter().flatten().all(|c| c.is_finite()).then_some(points)
                };
                let full = |points: &[[f32; 2]]| -> Box<dyn AsComponents> {
                    Box::new(
                        Points2D::new(points.iter().copied())
                            .with_labels(words.iter().copied())
                            .with_colors(colors())
                            .with_radii([0.5]),
                    )
                };
                let moves = |rows: &[Vec<[f32; 2]>]| {
                    Ok(Points2D::update_fields()
                        .with_positions(rows.iter().flatten().copied())
                        .columns(rows.iter().map(Vec::len))?
                        .collect())
                };
                self.moving_points(&style::projected(path), first, ticks, &image, &full, moves)
            }
        }
    }

    /// Points at `path` that appear at tick `first` and move: the whole archetype `full` makes at
    /// its first tick in the window, then their positions (`place`) at each of `ticks` where they
    /// moved, in columns `moves` makes.
    fn moving_points<P: Clone + PartialEq>(
        &self,
        path: &str,
        first: u64,
        mut ticks: Vec<u64>,
        place: &dyn Fn(u64) -> Option<Vec<P>>,
        full: &dyn Fn(&[P]) -> Box<dyn AsComponents>,
        moves: impl Fn(&[Vec<P>]) -> Result<Vec<SerializedComponentColumn>, RecordError>,
    ) -> Result<(), RecordError> {
        let mut column = Column::new(self, path.to_owned(), moves);
        let start = self.appears_at(first);
        // Where they were before the window, if it goes on from there.
        let mut last = match start {
            None => self.window.start.checked_sub(1).and_then(place),
            Some(_) => None,
        };
        ticks.extend(start);
        ticks.retain(|&tick| tick >= first && self.window.contains(&tick));
        ticks.sort_unstable();
        ticks.dedup();
        for tick in ticks {
            let Some(now) = place(tick) else { continue };
            if start == Some(tick) {
                self.row(path, tick, full(&now).as_ref())?;
            } else if last.as_ref() != Some(&now) {
                column.push(tick, now.clone())?;
            }
            last = Some(now);
        }
        column.finish()
    }

    fn static_row(&self, path: impl Into<EntityPath>, archetype: &dyn AsComponents) -> Result<(), RecordError> {
        if !self.window.contains(&0) && !self.hold {
            return Ok(()); // sent with the window that starts the lesson
        }
        self.out.send(Chunk::builder(path).with_archetype(RowId::new(), TimePoint::default(), archetype).build()?)
    }

    fn timepoint(&self, tick: u64) -> TimePoint {
        let stamp = (self.stamp)(tick);
        TimePoint::default()
            .with(Timeline::new_sequence(STEP_TIMELINE), stamp.step)
            .with(Timeline::new_sequence(FRAME_TIMELINE), stamp.frame)
            .with(Timeline::new_duration(TIME_TIMELINE), seconds_to_nanos(stamp.seconds))
    }

    fn row(&self, path: impl Into<EntityPath>, tick: u64, archetype: &dyn AsComponents) -> Result<(), RecordError> {
        self.out.send(Chunk::builder(path).with_archetype(RowId::new(), self.timepoint(tick), archetype).build()?)
    }

    /// Where a thing that starts at `first` is shown from, in this window: its first tick, or the
    /// window's start if it existed before and is held; `None` if it is not in the window.
    fn appears_at(&self, first: u64) -> Option<u64> {
        if self.window.contains(&first) {
            Some(first)
        } else if self.hold && first < self.window.start {
            Some(self.window.start)
        } else {
            None
        }
    }

    /// Sends one chunk: one column per component, one row per tick.
    fn columns<T>(
        &self,
        path: &str,
        ticks: &[u64],
        values: &[T],
        to_columns: impl Fn(&[T]) -> Result<Vec<SerializedComponentColumn>, RecordError>,
    ) -> Result<(), RecordError> {
        let stamps: Vec<Stamp> = ticks.iter().map(|&t| (self.stamp)(t)).collect();
        let steps = TimeColumn::new_sequence(STEP_TIMELINE, stamps.iter().map(|s| s.step));
        let frames = TimeColumn::new_sequence(FRAME_TIMELINE, stamps.iter().map(|s| s.frame));
        let time = TimeColumn::new_duration_secs(TIME_TIMELINE, stamps.iter().map(|s| s.seconds));
        let chunk = Chunk::from_auto_row_ids(
            rerun::log::ChunkId::new(),
            path.into(),
            [steps, frames, time].into_iter().map(|c| (*c.timeline().name(), c)).collect(),
            to_columns(values)?.into_iter().map(|c| (c.descriptor, c.list_array)).collect(),
        )?;
        self.out.send(chunk)
    }

    /// A frame: its axes and its name (in its `own` colour, if it has one in the plots), its
    /// transform, and, with `colors`, its components plotted.
    fn frame(&self, index: usize, colors: Option<[[u8; 3]; 4]>, own: Option<[u8; 3]>) -> Result<(), RecordError> {
        let track = &self.lesson.frames[index];
        let name = &track.name;
        let path = style::frame(&self.lesson.frames, index);
        let orthographic = self.lesson.view.is_some_and(|v| v.orthographic);
        if let Some(tick) = self.appears_at(track.orientation.first_tick()) {
            // Not in an orthographic view: seen through its far pinhole, Rerun 0.36 draws these
            // thin lines out to the edge of the view.
            if !orthographic {
                // Before its first row the viewer draws a frame's axes anyway, at the origin and
                // at a length of its own choosing: a triad nothing named. Length 0 until then.
                if tick > self.window.start {
                    self.row(path.as_str(), self.window.start, &TransformAxes3D::new(0.0))?;
                }
                self.row(path.as_str(), tick, &TransformAxes3D::new(1.0))?;
            }
            // The frame's own axes, drawn bolder than `TransformAxes3D` draws them: a child
            // entity, so the frame's transform turns them.
            let axes = Arrows3D::from_vectors(axis_points(1.0))
                .with_colors(BODY_AXIS_COLORS.map(rgb))
                .with_radii([Radius::new_ui_points(style::FRAME_AXIS_RADIUS)]);
            self.row(style::frame_axes(&path), tick, &axes)?;
            // The dot at its origin; its name and its axes' labels are placed where the camera
            // sees them clear ([`Writer::placed_labels`]).
            let dot = Points3D::new([[0.0, 0.0, 0.0]])
                .with_radii([0.05])
                .with_colors([rgb(own.map_or(FRAME_NAME_COLOR, style::label_color))]);
            self.row(style::frame_name(&path), tick, &dot)?;
        }
        // The viewer reads a transform's components as one: a row without a translation stands
        // for none. A frame at its parent's origin that never moves needs none; one placed
        // elsewhere repeats it in every row (constant, it compresses to almost nothing). A
        // quaternion off the unit sphere (plain LERP) is drawn as the rotation it stands for.
        let moves = track.position.segments().len() > 1;
        let fixed = track.position.last();
        let position = (moves || fixed != DVec3::ZERO).then_some(&track.position);
        let mut transforms = Column::new(self, path.clone(), |rows: &[(DQuat, DVec3)]| {
            let quats = rows.iter().map(|(q, _)| {
                rerun::Quaternion::from_xyzw(crate::math::normalized_or_identity(*q).as_quat().to_array())
            });
            let mut transforms = Transform3D::update_fields().with_many_quaternion(quats);
            if position.is_some() {
                transforms = transforms.with_many_translation(rows.iter().map(|(_, p)| to_f32(*p)));
            }
            Ok(transforms.columns_of_unit_batches()?.collect())
        });
        // The components, four series of one entity, so that its timelines are stored once.
        let series = style::components(name);
        if let Some(colors) = colors {
            let names = COMPONENTS.map(|component| format!("{name} {component}"));
            let widths = [0, 1, 2, 3].map(|k| style::curve_width(k, COMPONENTS.len(), colors[k]));
            let lines = SeriesLines::new().with_names(names).with_colors(colors.map(rgb)).with_widths(widths);
            self.static_row(series.as_str(), &lines)?;
        }
        let mut components = Column::new(self, series, |quats: &[DQuat]| {
            let scalars = quats.iter().flat_map(|q| [q.w, q.x, q.y, q.z]);
            Ok(Scalars::new(scalars).columns(std::iter::repeat_n(COMPONENTS.len(), quats.len()))?.collect())
        });
        let plotted = colors.is_some();
        // The plots also get a point at each step's start, so a frame that stands still for a
        // while shows as a flat line rather than nothing.
        let holds: Vec<u64> =
            self.lesson.steps.iter().map(|step| step.first_tick).chain([self.lesson.ticks - 1]).collect();
        rows::rows(&track.orientation, self.window.clone(), self.hold, &holds, &mut |row| {
            if !row.held && !moves {
                transforms.push(row.tick, (row.value, fixed))?;
            }
            if plotted { components.push(row.tick, row.value) } else { Ok(()) }
        })?;
        if moves {
            // The ticks either the orientation or the position has a row at, each row both.
            let mut ticks: Vec<u64> = Vec::new();
            rows::rows::<_, RecordError>(&track.orientation, self.window.clone(), self.hold, &[], &mut |row| {
                ticks.push(row.tick);
                Ok(())
            })?;
            rows::rows::<_, RecordError>(&track.position, self.window.clone(), self.hold, &[], &mut |row| {
                ticks.push(row.tick);
                Ok(())
            })?;
            ticks.sort_unstable();
            ticks.dedup();
            for tick in ticks {
                let (Some(q), Some(p)) = (track.orientation.at(tick), track.position.at(tick)) else { continue };
                transforms.push(tick, (q, p))?;
            }
        }
        transforms.finish()?;
        components.finish()?;
        // Hidden: its axes, its dot and its labels are gone from then on, in an orthographic
        // view's image too. Nothing is placed in it by then, and it does not move again.
        if let Some(hidden) = track.hidden_at().filter(|tick| self.window.contains(tick)) {
            self.row(path.as_str(), hidden, &rerun::Clear::recursive())?;
            if orthographic {
                self.row(style::projected(&path), hidden, &rerun::Clear::flat())?;
            }
        }
        Ok(())
    }

    fn vector(&self, track: &VectorTrack) -> Result<(), RecordError> {
        // A vector given in a frame's coordinates is the frame's child: its transform carries it.
        let path = style::vector(&self.lesson.frames, track);
        let mut styled = self.appears_at(track.track.first_tick()).is_none();
        let mut arrows = Column::new(self, path.clone(), |values: &[DVec3]| {
            Ok(Arrows3D::update_fields()
                .with_vectors(values.iter().copied().map(to_f32))
                .columns_of_unit_batches()?
                .collect())
        });
        let color = rgb(style::rgb(track.color));
        // Its name is placed where the camera sees it clear ([`Writer::placed_labels`]).
        rows::rows(&track.track, self.window.clone(), self.hold, &[], &mut |row| {
            if !track.drawn_at(row.tick) {
                return Ok(());
            }
            if styled {
                return arrows.push(row.tick, row.value);
            }
            styled = true;
            let style = Arrows3D::from_vectors([to_f32(row.value)])
                .with_origins([to_f32(track.origin)])
                .with_colors([color])
                .with_radii([Radius::new_ui_points(style::VECTOR_RADIUS)]);
            self.row(path.as_str(), row.tick, &style)
        })?;
        arrows.finish()?;
        // Hidden: gone from then on, its name with it, in an orthographic view's image too.
        if let Some(hidden) = track.hidden_at().filter(|tick| self.window.contains(tick)) {
            self.row(path.as_str(), hidden, &rerun::Clear::recursive())?;
            if camera::orthographic(self.lesson).is_some() {
                self.row(style::projected(&style::label_of(&path)), hidden, &rerun::Clear::flat())?;
            }
        }
        Ok(())
    }

    /// The tick from which the vector or frame `owner` is hidden, if it is.
    fn hidden_at(&self, owner: &str) -> Option<u64> {
        let vector = self.lesson.vectors.iter().find(|v| v.name == owner).and_then(VectorTrack::hidden_at);
        vector.or_else(|| self.lesson.frames.iter().find(|f| f.name == owner).and_then(FrameTrack::hidden_at))
    }

    /// Words in the scene: a point too small to see, labelled.
    fn label(&self, index: usize, label: &SceneLabel, orthographic: bool) -> Result<(), RecordError> {
        if let Some(tick) = self.appears_at(label.tick).filter(|&tick| label.until.is_none_or(|until| tick < until)) {
            let color = label.color.map_or(LABEL_COLOR, style::rgb);
            let points = Points3D::new([to_f32(label.position)])
                .with_labels([label.text.as_str()])
                .with_radii([0.001])
                .with_colors([rgb(style::label_color(color))]);
            self.row(style::label(index), tick, &points)?;
        }
        // Replaced by a later label at its point: gone from then on, in an orthographic view too.
        if let Some(until) = label.until.filter(|until| self.window.contains(until)) {
            self.row(style::label(index), until, &rerun::Clear::flat())?;
            if orthographic {
                self.row(style::projected(&style::label(index)), until, &rerun::Clear::flat())?;
            }
        }
        Ok(())
    }

    fn path(&self, path: &crate::model::Path) -> Result<(), RecordError> {
        // Hidden with the vector or the frame that traced it, or on its own by `hide paths of`.
        let hidden = [self.hidden_at(&path.owner), path.until].into_iter().flatten().min();
        let entity = style::path(&self.lesson.frames, path);
        if let Some(at) = hidden.filter(|at| self.window.contains(at) && *at >= path.tick) {
            self.row(entity.as_str(), at, &rerun::Clear::flat())?;
        }
        let Some(tick) = self.appears_at(path.tick).filter(|&tick| hidden.is_none_or(|at| tick < at)) else {
            return Ok(());
        };
        let colors = path.strips.iter().map(|strip| match strip.tracer {
            Tracer::Axis(axis) => rgb(BODY_AXIS_COLORS[axis]),
            Tracer::Vector(color) => rgb(style::rgb(color)),
            Tracer::Origin => rgb(FRAME_NAME_COLOR),
        });
        let strips = path.strips.iter().map(|strip| strip.points.iter().copied().map(to_f32).collect::<Vec<_>>());
        let lines =
            LineStrips3D::new(strips).with_colors(colors).with_radii([Radius::new_ui_points(style::TRACE_RADIUS)]);
        self.row(entity, tick, &lines)
    }

    /// The plots of `group`: one, or the curves of a quantity that one walk along a frame's
    /// track gives ([`same_walk`]).
    /// Each comes with its place among the curves of its view and how many the view has.
    fn plots(&self, group: &[(&PlotTrack, (usize, usize))], own_colors: &[Option<[u8; 3]>]) -> Result<(), RecordError> {
        let mut columns = Vec::with_capacity(group.len());
        for &(plot, place) in group {
            columns.push(Column::new(self, self.plot_style(plot, place, own_colors)?, scalars));
        }
        let group: Vec<&PlotTrack> = group.iter().map(|(plot, _)| *plot).collect();
        let Some(span) = group[0].data.span() else { return Ok(()) };
        let window = span.0.max(self.window.start)..(span.1 + 1).min(self.window.end);
        if window.is_empty() {
            return Ok(());
        }
        let mut envelopes: Vec<Envelope> = group.iter().map(|_| Envelope::new(window.start, window.end - 1)).collect();
        match &group[0].data {
            // Drawn as it was found: its envelope over the whole integration.
            PlotData::Tilt { drawn, .. } => {
                for &(tick, value) in drawn.iter().filter(|(tick, _)| window.contains(tick)) {
                    columns[0].push(tick, value)?;
                }
            }
            PlotData::Series { first_tick, values } => {
                let (column, envelope) = (&mut columns[0], &mut envelopes[0]);
                for (tick, value) in (*first_tick..).zip(values.iter().copied()).filter(|(t, _)| window.contains(t)) {
                    envelope.push(tick, value, &mut |tick, value| column.push(tick, value))?;
                }
            }
            // A frame's quantity, at the ticks its orientation has rows.
            PlotData::Follows { frame, motions } => {
                let track = &self.lesson.frames[*frame].orientation;
                let curves: Vec<(crate::model::Followed, usize)> = group
                    .iter()
                    .filter_map(|p| match p.plot {
                        crate::model::Plot::Followed { quantity, curve, .. } => Some((quantity, curve)),
                        _ => None,
                    })
                    .collect();
                let Some(&(quantity, _)) = curves.first() else { return Ok(()) };
                for &(first, last) in motions {
                    let window = first.max(window.start)..(last + 1).min(window.end);
                    rows::rows(track, window, false, &[], &mut |row| {
                        let before = match quantity.needs_before() {
                            true => match row.tick.checked_sub(1).and_then(|tick| track.at(tick)) {
                                Some(before) => Some(before),
                                None => return Ok(()),
                            },
                            false => None,
                        };
                        let values = quantity.values(before, row.value);
                        for ((column, envelope), &(_, curve)) in columns.iter_mut().zip(&mut envelopes).zip(&curves) {
                            if let Some(value) = values[curve] {
                                envelope.push(row.tick, value, &mut |tick, value| column.push(tick, value))?;
                            }
                        }
                        Ok::<(), RecordError>(())
                    })?;
                }
            }
        }
        for (column, envelope) in columns.into_iter().zip(envelopes) {
            let mut column = column;
            envelope.finish(&mut |tick, value| column.push(tick, value))?;
            column.finish()?;
        }
        Ok(())
    }

    /// Sends a plot's style, the `place.0`-th of `place.1` curves of its view; returns the path
    /// its points go to.
    fn plot_style(
        &self,
        plot: &PlotTrack,
        place: (usize, usize),
        own_colors: &[Option<[u8; 3]>],
    ) -> Result<String, RecordError> {
        let style = style::plot(&plot.plot);
        let frame = plot.plot.frame().and_then(|name| self.lesson.frames.iter().position(|f| f.name == name));
        let color = match &plot.plot {
            // A drift's series are told apart, each in one colour across its plots.
            crate::model::Plot::Drift { series, .. } => rgb(style::drift_color(*series)),
            // A curve in the colour of the axis it is about (yaw, pitch, roll).
            crate::model::Plot::Followed { quantity, curve, .. } if quantity.axis_color(*curve).is_some() => {
                rgb(style::BODY_AXIS_COLORS[quantity.axis_color(*curve).unwrap_or(0)])
            }
            crate::model::Plot::Expression { index, .. } => rgb(style::expression_color(*index, own_colors)),
            // A frame has one colour in every plot it is in.
            _ => rgb(frame.and_then(|f| own_colors[f]).unwrap_or(PLOT_COLORS[0])),
        };
        let own = frame.and_then(|f| own_colors[f]).unwrap_or(PLOT_COLORS[0]);
        // A measured tilt is noise around a few degrees: rims would make a wall of the first
        // curve, over the others. Each is a thin line.
        let width = match &plot.plot {
            crate::model::Plot::Tilt { .. } => style::NOISY_WIDTH,
            _ => style::curve_width(place.0, place.1, own),
        };
        self.static_row(
            style.path.as_str(),
            &SeriesLines::new().with_names([style.label.as_str()]).with_colors([color]).with_widths([width]),
        )?;
        Ok(style.path)
    }

    /// Each step's text, at its first tick, as one column.
    fn narration(&self) -> Result<(), RecordError> {
        let mut column = Column::new(self, style::NARRATION.into(), |texts: &[String]| {
            let documents = TextDocument::update_fields()
                .with_many_text(texts.iter().map(String::as_str))
                .with_many_media_type(std::iter::repeat_n(rerun::components::MediaType::markdown(), texts.len()));
            Ok(documents.columns_of_unit_batches()?.collect())
        });
        for step in self.lesson.steps.iter().filter(|s| self.window.contains(&s.first_tick)) {
            column.push(step.first_tick, crate::output::narration::markdown(self.lesson, step.index))?;
        }
        column.finish()
    }
}

/// A plot's points, as a column of scalars.
fn scalars(values: &[f64]) -> Result<Vec<SerializedComponentColumn>, RecordError> {
    Ok(Scalars::new(values.iter().copied()).columns_of_unit_batches()?.collect())
}

/// Whether two plots are curves of one quantity of one frame through the same motions, which
/// one walk along the frame's track gives.
fn same_walk(a: &PlotTrack, b: &PlotTrack) -> bool {
    use crate::model::Plot::Followed;
    match (&a.plot, &b.plot) {
        (Followed { frame, quantity, .. }, Followed { frame: other, quantity: same, .. }) => {
            frame == other && quantity == same && a.data == b.data
        }
        _ => false,
    }
}

/// Where every frame's labels are at a tick ([`camera::frames_labels_at`]).
type FrameLabels = Vec<Option<[glam::DVec3; 4]>>;

/// Where labels are written: in the 3D scene, or in an orthographic view's image.
#[derive(Debug, Clone, Copy)]
enum Place<'p> {
    Scene,
    Image(&'p camera::Pinhole),
}

/// Labels of one entity: its path in the 3D scene, their words and their colours.
#[derive(Debug, Clone, Copy)]
struct Labels<'a> {
    path: &'a str,
    words: &'a [&'a str],
    colors: &'a [[u8; 3]],
}

/// One entity's temporal rows, sent in chunks of [`ROWS_PER_CHUNK`] as they come: one column per
/// component, made by `encode`.
struct Column<'w, T, F> {
    writer: &'w Writer<'w>,
    path: String,
    ticks: Vec<u64>,
    values: Vec<T>,
    encode: F,
}

impl<'w, T, F> Column<'w, T, F>
where
    F: Fn(&[T]) -> Result<Vec<SerializedComponentColumn>, RecordError>,
{
    fn new(writer: &'w Writer<'w>, path: String, encode: F) -> Self {
        Self { writer, path, ticks: Vec::new(), values: Vec::new(), encode }
    }

    fn push(&mut self, tick: u64, value: T) -> Result<(), RecordError> {
        self.ticks.push(tick);
        self.values.push(value);
        if self.ticks.len() == ROWS_PER_CHUNK { self.flush() } else { Ok(()) }
    }

    fn flush(&mut self) -> Result<(), RecordError> {
        if !self.ticks.is_empty() {
            self.writer.columns(&self.path, &self.ticks, &self.values, &self.encode)?;
            self.ticks.clear();
            self.values.clear();
        }
        Ok(())
    }

    fn finish(mut self) -> Result<(), RecordError> {
        self.flush()
    }
}
