//! An evaluated [`Lesson`] → a Rerun recording.
//!
//! A thin, mechanical mapping: every number comes from the lesson; this module only chooses
//! entity paths, colours and labels, and converts `f64` to the `f32` Rerun stores.
//!
//! Layout (see the README):
//!
//! | entity | what |
//! |---|---|
//! | `/world` | `ViewCoordinates` right-handed, Z up (static) |
//! | `/world/axes` | the world's X, Y, Z: red, green, blue arrows (static) |
//! | `/world/axes/labels` | their labels, past their tips (static) |
//! | `/world/frames/NAME` | `Transform3D` (the frame's quaternion) and `TransformAxes3D` |
//! | `/world/frames/NAME/axes` | the frame's own axes as arrows, turned by its transform |
//! | `/world/frames/NAME/axes/labels` | their labels `x`, `y`, `z`, past their tips |
//! | `/world/frames/NAME/name` | a dot at the frame's origin, labelled with its name |
//! | `/world/vectors/NAME` | `Arrows3D` |
//! | `/world/vectors/NAME/label` | `Points3D`: the vector's name, just past its tip |
//! | `/world/paths/NAME/K` | `LineStrips3D`: the curves traced by NAME's K-th motion |
//! | `/world/labels/K` | `Points3D`: the K-th `label`'s words, at its point |
//! | `/world/eye` | an orthographic `view`'s camera: `Transform3D` and `Pinhole` (static) |
//! | `/world/eye/labels/…` | `Points2D`: there, every label above, in the camera's image |
//! | `/narration` | a markdown `TextDocument` per step |
//! | `/values/NAME` | `Scalars`: a frame's components w, x, y, z over time, four series |
//! | `/plots/…` | `Scalars`: what `plot` and `drift` follow (speeds, norms, errors) |
//! | `/world/frames/F/vectors/NAME` | `Arrows3D`: a vector given in frame F's coordinates |
//!
//! Every temporal row has the `step` and `frame` (animation frame) sequence timelines and the
//! `time` duration timeline (seconds at a class's pace, see [`crate::output::timing`]). Nothing depends
//! on the wall clock, so the same lesson gives the same recording.
//!
//! All data goes out as whole chunks (`send_columns` and `send_chunk`), never through the row
//! batcher, so chunk boundaries and order do not depend on timing.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};

use glam::{DQuat, DVec3};
use rerun::external::re_build_info::CrateVersion;
use rerun::external::re_log_encoding::{EncodeError, Encoder, EncodingOptions};
use rerun::external::re_log_types::{LogMsg, StoreId, StoreKind};
use rerun::log::{Chunk, RowId};
use rerun::{
    Arrows3D, AsComponents, Color, EntityPath, LineStrips3D, Pinhole, Points2D, Points3D, RecordingStream, Scalars,
    SerializedComponentColumn, SeriesLines, TextDocument, TimeColumn, TimePoint, Timeline, Transform3D,
    TransformAxes3D, ViewCoordinates,
};
use tempfile::NamedTempFile;

pub mod blueprint;
mod rows;

pub use blueprint::{Layout, Opening};

use crate::model::{Lesson, PlotData, PlotTrack, SceneLabel, Tracer, VectorTrack};
use crate::output::atomic::{self, WriteError};
use crate::output::camera;
use crate::output::style::{
    self, BODY_AXIS_COLORS, COMPONENTS, FRAME_NAME_COLOR, LABEL_COLOR, PLOT_COLORS, WORLD_AXES,
};
use crate::output::timing::Pace;

/// The application id of every recording.
pub const APPLICATION_ID: &str = "quatlesson";

/// The sequence timeline counting steps.
pub const STEP_TIMELINE: &str = "step";
/// The sequence timeline counting animation frames.
pub const FRAME_TIMELINE: &str = "frame";
/// The duration timeline, in seconds, that paces the lesson for a class pressing play.
pub const TIME_TIMELINE: &str = "time";

/// Rows per chunk for long animations.
const ROWS_PER_CHUNK: usize = 1 << 16;

/// Why a recording could not be written.
#[derive(Debug, thiserror::Error)]
pub enum RecordError {
    /// The Rerun SDK refused the data.
    #[error("the Rerun SDK failed: {0}")]
    Sdk(#[from] rerun::RecordingStreamError),
    /// Building a chunk failed.
    #[error("building a chunk failed: {0}")]
    Chunk(#[from] rerun::log::ChunkError),
    /// Serialising a component failed.
    #[error("serialising a component failed: {0}")]
    Serialization(#[from] rerun::SerializationError),
    /// Encoding the `.rrd` failed.
    #[error("encoding the recording failed: {0}")]
    Encode(EncodeError),
    /// The SDK made no recording store.
    #[error("the Rerun SDK made no recording store")]
    NoStore,
    /// Ctrl-C: nothing was written.
    #[error("interrupted; nothing was written")]
    Cancelled,
    /// The file system said no.
    #[error(transparent)]
    File(#[from] WriteError),
}

/// The recording id of a lesson: its file's stem and a hash of its text, so the same lesson
/// always gives the same id, and an edited one a new id (the viewer then shows the two apart
/// rather than merging them).
#[must_use]
pub fn recording_id(lesson: &Lesson, text: &str) -> String {
    let stem = Path::new(&lesson.file).file_stem().map_or_else(|| "lesson".into(), |s| s.to_string_lossy());
    format!("{stem}-{:016x}", fnv1a(text.as_bytes()))
}

/// FNV-1a, 64 bits: stable across Rust versions and platforms, unlike `DefaultHasher`.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |hash, &b| (hash ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3))
}

/// How a recording is made.
#[derive(Debug, Clone, Copy)]
pub struct RecordOptions<'a> {
    /// Where the viewer opens it.
    pub opening: Opening,
    /// Whether its layout carries the narration, or leaves it to the page it is shown on.
    pub layout: Layout,
    /// How fast it plays.
    pub pace: Pace,
    /// Once set (by Ctrl-C), the recording is abandoned and nothing is written.
    pub cancel: &'a AtomicBool,
}

/// Writes `lesson` to an `.rrd` file at `path`, atomically: the recording is encoded into a
/// temporary file beside `path` as its chunks are made, footer included, and renamed over `path`
/// only once complete. On any error the temporary file is removed and whatever was at `path` is
/// left untouched.
///
/// # Errors
///
/// [`RecordError`] if the data cannot be encoded or the file cannot be written.
pub fn write_rrd(
    lesson: &Lesson,
    recording_id: &str,
    options: RecordOptions<'_>,
    path: &Path,
) -> Result<(), RecordError> {
    let file = RrdFile::create(
        lesson,
        recording_id,
        options.opening,
        options.layout,
        options.pace,
        path,
        Some(options.cancel),
    )?;
    send_lesson_to(lesson, &file, options.pace).map_err(|e| file.error(e))?;
    file.finish()
}

/// The bytes of `lesson`'s `.rrd`, as [`write_rrd`] writes them.
///
/// # Errors
///
/// [`RecordError`] if the data cannot be encoded.
pub fn rrd_bytes(lesson: &Lesson, recording_id: &str, options: RecordOptions<'_>) -> Result<Vec<u8>, RecordError> {
    let encoder = RrdEncoder::start(
        lesson,
        recording_id,
        options.opening,
        options.layout,
        options.pace,
        Vec::new(),
        Some(options.cancel),
    )?;
    send_lesson_to(lesson, &encoder, options.pace)?;
    encoder.finish()
}

/// Where the chunks of a recording go, as they are made.
pub(crate) trait Chunks {
    /// Takes one chunk.
    fn send(&self, chunk: Chunk) -> Result<(), RecordError>;
}

/// An `.rrd` being encoded, chunk by chunk as they are made: nothing of the recording is held
/// but the chunk being encoded.
pub(crate) struct RrdEncoder<'a, W: std::io::Write> {
    store_id: StoreId,
    encoder: std::cell::RefCell<Encoder<W>>,
    /// Once set (by Ctrl-C), encoding stops.
    cancel: Option<&'a AtomicBool>,
}

impl<'a, W: std::io::Write> RrdEncoder<'a, W> {
    /// Starts the `.rrd` of `lesson`: its store info and its layout, as the SDK makes them.
    ///
    /// # Errors
    ///
    /// [`RecordError`] if the SDK or the encoder fails.
    pub(crate) fn start(
        lesson: &Lesson,
        recording_id: &str,
        opening: Opening,
        layout: Layout,
        pace: Pace,
        writer: W,
        cancel: Option<&'a AtomicBool>,
    ) -> Result<Self, RecordError> {
        let store_id = StoreId::new(StoreKind::Recording, APPLICATION_ID, recording_id);
        let mut encoder = Encoder::new_eager(CrateVersion::LOCAL, EncodingOptions::PROTOBUF_COMPRESSED, writer)
            .map_err(RecordError::Encode)?;
        let (layout, activation) =
            blueprint::messages(lesson, &format!("{recording_id}-layout"), opening, layout, pace)?;
        let start = std::iter::once(blueprint::store_info(StoreKind::Recording, recording_id)).chain(layout);
        for message in start.chain([LogMsg::BlueprintActivationCommand(activation)]) {
            encoder.append(&message).map_err(RecordError::Encode)?;
        }
        Ok(Self { store_id, encoder: std::cell::RefCell::new(encoder), cancel })
    }

    /// Writes the footer, and returns the writer.
    ///
    /// # Errors
    ///
    /// [`RecordError`] if the footer cannot be written.
    pub(crate) fn finish(self) -> Result<W, RecordError> {
        let mut encoder = self.encoder.into_inner();
        encoder.finish().map_err(RecordError::Encode)?;
        encoder.into_inner().map_err(RecordError::Encode)
    }
}

impl<W: std::io::Write> Chunks for RrdEncoder<'_, W> {
    fn send(&self, chunk: Chunk) -> Result<(), RecordError> {
        if self.cancel.is_some_and(|cancel| cancel.load(Ordering::Relaxed)) {
            return Err(RecordError::Cancelled);
        }
        let message = LogMsg::ArrowMsg(self.store_id.clone(), chunk.to_arrow_msg()?);
        self.encoder.borrow_mut().append(&message).map_err(RecordError::Encode)?;
        Ok(())
    }
}

/// An `.rrd` file being written atomically, chunk by chunk: into a temporary file beside it,
/// renamed over it by [`RrdFile::finish`]. Dropped unfinished, it leaves nothing behind.
pub(crate) struct RrdFile<'a> {
    path: PathBuf,
    temp: NamedTempFile,
    encoder: RrdEncoder<'a, std::io::BufWriter<std::fs::File>>,
}

impl<'a> RrdFile<'a> {
    /// Starts the file of `lesson` at `path`.
    ///
    /// # Errors
    ///
    /// [`RecordError`] if the folder cannot hold it, or the encoder fails.
    pub(crate) fn create(
        lesson: &Lesson,
        recording_id: &str,
        opening: Opening,
        layout: Layout,
        pace: Pace,
        path: &Path,
        cancel: Option<&'a AtomicBool>,
    ) -> Result<Self, RecordError> {
        let temp = atomic::temp_beside(path)?;
        let file = temp.as_file().try_clone().map_err(|e| WriteError::write(path, e))?;
        let writer = std::io::BufWriter::new(file);
        let encoder = RrdEncoder::start(lesson, recording_id, opening, layout, pace, writer, cancel)
            .map_err(|e| on_path(path, e))?;
        Ok(Self { path: path.to_owned(), temp, encoder })
    }

    /// An error of writing this file, about its path.
    pub(crate) fn error(&self, error: RecordError) -> RecordError {
        on_path(&self.path, error)
    }

    /// Writes the footer, and renames the file into place.
    ///
    /// # Errors
    ///
    /// [`RecordError`] if it cannot be written, or was cancelled.
    pub(crate) fn finish(self) -> Result<(), RecordError> {
        let cancel = self.encoder.cancel;
        let writer = self.encoder.finish().map_err(|e| on_path(&self.path, e))?;
        writer.into_inner().map_err(|e| WriteError::write(&self.path, e.into_error()))?;
        if cancel.is_some_and(|cancel| cancel.load(Ordering::Relaxed)) {
            return Err(RecordError::Cancelled);
        }
        atomic::commit(self.temp, &self.path)?;
        Ok(())
    }
}

impl Chunks for RrdFile<'_> {
    fn send(&self, chunk: Chunk) -> Result<(), RecordError> {
        self.encoder.send(chunk)
    }
}

/// A write that fails (a full disk) is the file system's error, about the file's path.
fn on_path(path: &Path, error: RecordError) -> RecordError {
    match error {
        RecordError::Encode(EncodeError::Write(source)) => WriteError::write(path, source).into(),
        other => other,
    }
}

/// Recording streams: a live viewer, say.
pub(crate) struct Streams<'a>(pub &'a [&'a RecordingStream]);

impl Chunks for Streams<'_> {
    fn send(&self, chunk: Chunk) -> Result<(), RecordError> {
        if let Some((last, others)) = self.0.split_last() {
            for rec in others {
                rec.send_chunk(chunk.clone());
            }
            last.send_chunk(chunk);
        }
        Ok(())
    }
}

/// Sends everything of `lesson` to `rec`: the static scene, then each frame, vector, path,
/// plot and narration as whole chunks, at the times `pace` gives them.
///
/// # Errors
///
/// [`RecordError`] if the SDK refuses the data.
pub fn send_lesson(lesson: &Lesson, rec: &RecordingStream, pace: Pace) -> Result<(), RecordError> {
    send_lesson_to(lesson, &Streams(&[rec]), pace)
}

pub(crate) fn send_lesson_to(lesson: &Lesson, out: &dyn Chunks, pace: Pace) -> Result<(), RecordError> {
    let clock = pace.clock(lesson);
    let stamp =
        |tick: u64| Stamp { step: lesson.step_of_tick(tick) as i64, frame: tick as i64, seconds: clock.seconds(tick) };
    send_scene(lesson, out)?;
    Writer { lesson, out, stamp: &stamp, window: 0..lesson.ticks, hold: false }.send()
}

/// Where a student's answer is drawn, beside the lesson's own scene.
pub const ANSWER_PATH: &str = style::ANSWER;

/// When a student's answer to a question of `step` is drawn in a recording of `lesson` made at
/// `pace`: from the step's start to the next step's, if there is one.
#[must_use]
pub fn answer_span(lesson: &Lesson, pace: Pace, step: usize) -> (TimePoint, Option<TimePoint>) {
    let clock = pace.clock(lesson);
    let stamp = |tick: u64| {
        TimePoint::default()
            .with(Timeline::new_sequence(STEP_TIMELINE), lesson.step_of_tick(tick) as i64)
            .with(Timeline::new_sequence(FRAME_TIMELINE), tick as i64)
            .with(Timeline::new_duration(TIME_TIMELINE), seconds_to_nanos(clock.seconds(tick)))
    };
    let ticks = lesson.ticks_of_step(step);
    (stamp(ticks.start), (ticks.end < lesson.ticks).then(|| stamp(ticks.end)))
}

/// Where a student's answer to question `index` of `step` is drawn from: the origin of what the
/// lesson's answer is about, so that it stands beside the truth: the frame whose orientation, or
/// the vector whose value, is the answer at the end of the next step (where the answer is
/// shown); the world's origin if none is.
#[must_use]
pub fn answer_origin(lesson: &Lesson, step: usize, index: usize) -> glam::DVec3 {
    use crate::value::Value;
    let Some(question) = lesson.steps.get(step).and_then(|s| s.questions.get(index)) else { return glam::DVec3::ZERO };
    let shown = lesson.ticks_of_step((step + 1).min(lesson.steps.len() - 1));
    let tick = shown.end.saturating_sub(1).max(shown.start);
    match question.answer {
        Value::Quat(answer) => (0..lesson.frames.len())
            .filter_map(|frame| crate::model::world_pose(&lesson.frames, frame, Some(tick)))
            .find(|pose| pose.q.dot(answer).abs() > 1.0 - 1e-9)
            .map_or(glam::DVec3::ZERO, |pose| pose.p),
        Value::Vector(answer) => lesson
            .vectors
            .iter()
            .filter(|vector| vector.frame.is_none())
            .find(|vector| vector.track.at(tick).is_some_and(|v| (v - answer).length() < 1e-9))
            .map_or(glam::DVec3::ZERO, |vector| vector.origin),
        _ => glam::DVec3::ZERO,
    }
}

/// The moment `seconds` into a live session, at `step`: when a student's answer is drawn there,
/// until the presenter shows a step again (which clears it with the scene).
#[must_use]
pub fn live_point(step: usize, seconds: f64) -> TimePoint {
    TimePoint::default()
        .with(Timeline::new_sequence(STEP_TIMELINE), step as i64)
        .with(Timeline::new_duration(TIME_TIMELINE), seconds_to_nanos(seconds))
}

/// A student's answer as a small recording of the lesson's own (`recording_id`), to be added to
/// the open one: a ghost of the vector, or of a frame's axes for a quaternion, from `origin`, in
/// its own colour and labelled "your answer", at `at`, cleared at `until`; the label also in the
/// image of the `eye` an orthographic view looks through. `None` for an answer that is no vector
/// or quaternion (a number, an angle: nothing to draw).
///
/// # Errors
///
/// [`RecordError`] if the SDK or the encoder fails.
pub fn answer_rrd(
    recording_id: &str,
    at: TimePoint,
    until: Option<TimePoint>,
    origin: glam::DVec3,
    answer: &crate::value::Value,
    eye: Option<&camera::Pinhole>,
) -> Result<Option<Vec<u8>>, RecordError> {
    use crate::value::Value;
    let axes: Vec<[f32; 3]> = match *answer {
        Value::Vector(v) => vec![v.as_vec3().to_array()],
        // A rotation's axes; a quaternion far from unit length is drawn as its unit one.
        Value::Quat(q) if q.length() > 1e-9 => {
            let q = q.normalize();
            [glam::DVec3::X, glam::DVec3::Y, glam::DVec3::Z]
                .iter()
                .map(|axis| (q * *axis).as_vec3().to_array())
                .collect()
        }
        _ => return Ok(None),
    };
    let ghost = style::ANSWER_COLOR;
    let from = origin.as_vec3().to_array();
    let tips: Vec<[f32; 3]> = axes.iter().map(|v| [0, 1, 2].map(|i| from[i] + v[i] * 1.08)).collect();
    let arrows = Arrows3D::from_vectors(axes.clone())
        .with_origins(vec![from; axes.len()])
        .with_colors([rgb(ghost)])
        .with_radii([0.02]);
    let label = Points3D::new([tips[0]])
        .with_labels(["your answer"])
        .with_colors([rgb(style::label_color(ghost))])
        .with_radii([0.001]);
    let store_id = StoreId::new(StoreKind::Recording, APPLICATION_ID, recording_id);
    let mut encoder = Encoder::new_eager(CrateVersion::LOCAL, EncodingOptions::PROTOBUF_COMPRESSED, Vec::new())
        .map_err(RecordError::Encode)?;
    encoder.append(&blueprint::store_info(StoreKind::Recording, recording_id)).map_err(RecordError::Encode)?;
    let label_path = style::label_of(ANSWER_PATH);
    let mut chunks = vec![
        Chunk::builder(ANSWER_PATH).with_archetype(RowId::new(), at.clone(), &arrows).build()?,
        Chunk::builder(label_path.as_str()).with_archetype(RowId::new(), at.clone(), &label).build()?,
    ];
    let twin = style::projected(&label_path);
    if let Some(eye) = eye {
        let tip = glam::Vec3::from_array(tips[0]).as_dvec3();
        let seen = Points2D::new(image_points(eye, &[tip]))
            .with_labels(["your answer"])
            .with_colors([rgb(style::label_color(ghost))])
            .with_radii([0.5]);
        chunks.push(Chunk::builder(twin.as_str()).with_archetype(RowId::new(), at, &seen).build()?);
    }
    if let Some(until) = until {
        let clear = rerun::Clear::recursive();
        chunks.push(Chunk::builder(ANSWER_PATH).with_archetype(RowId::new(), until.clone(), &clear).build()?);
        if eye.is_some() {
            chunks.push(Chunk::builder(twin.as_str()).with_archetype(RowId::new(), until, &clear).build()?);
        }
    }
    for chunk in chunks {
        let message = LogMsg::ArrowMsg(store_id.clone(), chunk.to_arrow_msg()?);
        encoder.append(&message).map_err(RecordError::Encode)?;
    }
    encoder.finish().map_err(RecordError::Encode)?;
    Ok(Some(encoder.into_inner().map_err(RecordError::Encode)?))
}

/// The static part of the scene: the recording's name, the view coordinates, the world axes.
///
/// # Errors
///
/// [`RecordError`] if the SDK refuses the data.
pub(crate) fn send_scene(lesson: &Lesson, out: &dyn Chunks) -> Result<(), RecordError> {
    let info = rerun::RecordingInfo::update_fields().with_name(lesson.title.as_str());
    // Not the axis the view looks straight along, which would be a point under its label.
    let drawn = crate::output::camera::world_axes_drawn(lesson);
    let pick =
        |points: [[f32; 3]; 3]| points.into_iter().zip(drawn).filter(|(_, d)| *d).map(|(p, _)| p).collect::<Vec<_>>();
    let shown: Vec<[u8; 3]> =
        WORLD_AXES.into_iter().zip(drawn).filter(|(_, d)| *d).map(|((color, _), _)| color).collect();
    let colors: Vec<Color> = shown.iter().map(|c| rgb(*c)).collect();
    let label_colors: Vec<Color> = shown.iter().map(|c| rgb(style::label_color(*c))).collect();
    let names: Vec<String> =
        WORLD_AXES.into_iter().zip(drawn).filter(|(_, d)| *d).map(|((_, label), _)| format!("world {label}")).collect();
    let axes =
        Arrows3D::from_vectors(pick(axis_points(style::WORLD_AXIS_LENGTH))).with_colors(colors).with_radii([0.008]);
    // Labelled past their tips, where no frame's or vector's label is.
    let labels = Points3D::new(pick(axis_points(style::WORLD_LABEL_AT)))
        .with_labels(names.clone())
        .with_colors(label_colors.clone())
        .with_radii([0.001]);
    let rows: [(EntityPath, &dyn AsComponents); 4] = [
        (EntityPath::properties(), &info),
        (style::WORLD.into(), &ViewCoordinates::RIGHT_HAND_Z_UP()),
        (style::WORLD_AXES_PATH.into(), &axes),
        (style::WORLD_AXIS_LABELS.into(), &labels),
    ];
    for (path, archetype) in rows {
        out.send(Chunk::builder(path).with_archetype(RowId::new(), TimePoint::default(), archetype).build()?)?;
    }
    let Some(pinhole) = orthographic(lesson) else { return Ok(()) };
    let at = Transform3D::from_translation_mat3x3(
        to_f32(pinhole.position),
        rerun::datatypes::Mat3x3::from(pinhole.axes.map(to_f32)),
    );
    let (width, height) = pinhole.resolution;
    let lens =
        Pinhole::from_focal_length_and_resolution([pinhole.focal_length as f32; 2], [width as f32, height as f32]);
    let tips: Vec<glam::DVec3> =
        pick(axis_points(style::WORLD_LABEL_AT)).into_iter().map(|p| glam::Vec3::from_array(p).as_dvec3()).collect();
    let labels =
        Points2D::new(image_points(&pinhole, &tips)).with_labels(names).with_colors(label_colors).with_radii([0.5]);
    let rows: [(EntityPath, &dyn AsComponents); 3] = [
        (style::EYE.into(), &at),
        (style::EYE.into(), &lens),
        (style::projected(style::WORLD_AXIS_LABELS).into(), &labels),
    ];
    for (path, archetype) in rows {
        out.send(Chunk::builder(path).with_archetype(RowId::new(), TimePoint::default(), archetype).build()?)?;
    }
    Ok(())
}

/// The camera an orthographic view of `lesson` is drawn through; `None` in perspective.
pub fn orthographic(lesson: &Lesson) -> Option<camera::Pinhole> {
    lesson.view.is_some_and(|v| v.orthographic).then(|| camera::camera(lesson).pinhole()).flatten()
}

/// Where `points` land in the image of an orthographic view's camera.
fn image_points(pinhole: &camera::Pinhole, points: &[glam::DVec3]) -> Vec<[f32; 2]> {
    points.iter().map(|p| pinhole.image_point(*p).map_or([f32::NAN; 2], |q| q.map(|c| c as f32))).collect()
}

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
        for (index, label) in self.lesson.labels.iter().enumerate() {
            self.label(index, label)?;
        }
        for track in &self.lesson.vectors {
            self.vector(track)?;
        }
        for path in &self.lesson.paths {
            self.path(path)?;
        }
        for plot in &self.lesson.plots {
            self.plot(plot, &own_colors)?;
        }
        if let Some(pinhole) = orthographic(self.lesson) {
            self.projected_labels(&pinhole, &own_colors)?;
        }
        self.narration()
    }

    /// In an orthographic view, every label of the scene again, in its camera's image, where
    /// its 3D twin is seen: Rerun's 2D view does not draw the labels of what it projects.
    fn projected_labels(&self, pinhole: &camera::Pinhole, own_colors: &[Option<[u8; 3]>]) -> Result<(), RecordError> {
        let lesson = self.lesson;
        let axis_colors = BODY_AXIS_COLORS.map(style::label_color);
        for (index, track) in lesson.frames.iter().enumerate() {
            let path = style::frame(&lesson.frames, index);
            let name_color = own_colors[index].map_or(FRAME_NAME_COLOR, style::label_color);
            let words: Vec<&str> = if track.drawn.plain { vec![&track.name] } else { vec!["x", "y", "z", &track.name] };
            let mut colors = if track.drawn.plain { vec![] } else { axis_colors.to_vec() };
            colors.push(name_color);
            let plain = track.drawn.plain;
            let at = |tick: u64| {
                let pose = lesson.world_pose(index, tick)?;
                let axes = crate::math::BODY_AXES.map(|axis| pose.carry(axis * style::FRAME_LABEL_AT));
                Some(if plain { vec![pose.p] } else { vec![axes[0], axes[1], axes[2], pose.p] })
            };
            self.projected(pinhole, &path, track.orientation.first_tick(), &words, &colors, &at)?;
        }
        for track in lesson.vectors.iter().filter(|v| !v.drawn.plain) {
            let holder = track.frame.as_ref().and_then(|f| lesson.frames.iter().position(|t| &t.name == f));
            let color = style::label_color(style::rgb(track.color));
            let at = |tick: u64| {
                let value = track.track.at(tick)?;
                let pose = match holder {
                    Some(frame) => lesson.world_pose(frame, tick)?,
                    None => crate::math::Pose::IDENTITY,
                };
                let direction = crate::math::local_to_world(pose.q, value);
                Some(vec![style::vector_label_at(pose.carry(track.origin), direction)])
            };
            let path = style::label_of(&style::vector(&lesson.frames, track));
            self.projected(pinhole, &path, track.track.first_tick(), &[&track.name], &[color], &at)?;
        }
        for (index, label) in lesson.labels.iter().enumerate() {
            let color = style::label_color(label.color.map_or(LABEL_COLOR, style::rgb));
            let at = |_| Some(vec![label.position]);
            self.projected(pinhole, &style::label(index), label.tick, &[&label.text], &[color], &at)?;
        }
        Ok(())
    }

    /// The `words` labelling what is drawn at `path` from tick `first`, in the image of an
    /// orthographic view's camera: at the points `at` gives in the world, in `colors`, a row
    /// whenever they move.
    fn projected(
        &self,
        pinhole: &camera::Pinhole,
        path: &str,
        first: u64,
        words: &[&str],
        colors: &[[u8; 3]],
        at: &dyn Fn(u64) -> Option<Vec<glam::DVec3>>,
    ) -> Result<(), RecordError> {
        let twin = style::projected(path);
        let image = |tick: u64| at(tick).map(|points| image_points(pinhole, &points));
        let mut moves = Column::new(self, twin.clone(), |rows: &[Vec<[f32; 2]>]| {
            Ok(Points2D::update_fields()
                .with_positions(rows.iter().flatten().copied())
                .columns(rows.iter().map(Vec::len))?
                .collect())
        });
        let start = self.appears_at(first);
        // Where they were before the window, if it goes on from there.
        let mut last = match start {
            None => self.window.start.checked_sub(1).and_then(image),
            Some(_) => None,
        };
        for tick in self.window.clone().filter(|&tick| tick >= first) {
            let Some(now) = image(tick) else { continue };
            if start == Some(tick) {
                let points = Points2D::new(now.clone())
                    .with_labels(words.iter().copied())
                    .with_colors(colors.iter().copied().map(rgb))
                    .with_radii([0.5]);
                self.row(twin.as_str(), tick, &points)?;
            } else if last.as_ref() != Some(&now) {
                moves.push(tick, now.clone())?;
            }
            last = Some(now);
        }
        moves.finish()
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
                self.row(path.as_str(), tick, &TransformAxes3D::new(1.0))?;
            }
            // The frame's own axes, drawn bolder than `TransformAxes3D` draws them, and labelled
            // just past their tips: child entities, so the frame's transform turns them.
            let axes =
                Arrows3D::from_vectors(axis_points(1.0)).with_colors(BODY_AXIS_COLORS.map(rgb)).with_radii([0.03]);
            self.row(style::frame_axes(&path), tick, &axes)?;
            if !track.drawn.plain {
                let labels = Points3D::new(axis_points(style::FRAME_LABEL_AT))
                    .with_labels(["x", "y", "z"])
                    .with_colors(BODY_AXIS_COLORS.map(|c| rgb(style::label_color(c))))
                    .with_radii([0.001]);
                self.row(style::frame_axis_labels(&path), tick, &labels)?;
            }
            let label = Points3D::new([[0.0, 0.0, 0.0]])
                .with_labels([name.as_str()])
                .with_radii([0.05])
                .with_colors([rgb(own.map_or(FRAME_NAME_COLOR, style::label_color))]);
            self.row(style::frame_name(&path), tick, &label)?;
        }
        // The viewer reads a transform's components as one: a row without a translation stands
        // for none. A frame at its parent's origin that never moves needs none; one placed
        // elsewhere repeats it in every row (constant, it compresses to almost nothing). A
        // quaternion off the unit sphere (plain LERP) is drawn as the rotation it stands for.
        let moves = track.position.segments().len() > 1;
        let fixed = track.position.last();
        let position = (moves || fixed != DVec3::ZERO).then_some(&track.position);
        let mut transforms = Column::new(self, path, |rows: &[(DQuat, DVec3)]| {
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
            self.static_row(series.as_str(), &SeriesLines::new().with_names(names).with_colors(colors.map(rgb)))?;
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
        components.finish()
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
        // Labelled just past its tip, off the arrow and clear of its own colour.
        let label_path = style::label_of(&path);
        let origin = track.origin;
        let mut labels = Column::new(self, label_path.clone(), |values: &[DVec3]| {
            Ok(Points3D::update_fields()
                .with_positions(values.iter().map(|v| to_f32(style::vector_label_at(origin, *v))))
                .columns_of_unit_batches()?
                .collect())
        });
        let color = rgb(style::rgb(track.color));
        let named = !track.drawn.plain;
        rows::rows(&track.track, self.window.clone(), self.hold, &[], &mut |row| {
            if styled {
                arrows.push(row.tick, row.value)?;
                return if named { labels.push(row.tick, row.value) } else { Ok(()) };
            }
            styled = true;
            let style = Arrows3D::from_vectors([to_f32(row.value)])
                .with_origins([to_f32(origin)])
                .with_colors([color])
                .with_radii([0.02]);
            self.row(path.as_str(), row.tick, &style)?;
            if !named {
                return Ok(());
            }
            let label = Points3D::new([to_f32(style::vector_label_at(origin, row.value))])
                .with_labels([track.name.as_str()])
                .with_colors([rgb(style::label_color(style::rgb(track.color)))])
                .with_radii([0.001]);
            self.row(label_path.as_str(), row.tick, &label)
        })?;
        arrows.finish()?;
        labels.finish()
    }

    /// Words in the scene: a point too small to see, labelled.
    fn label(&self, index: usize, label: &SceneLabel) -> Result<(), RecordError> {
        let Some(tick) = self.appears_at(label.tick) else { return Ok(()) };
        let color = label.color.map_or(LABEL_COLOR, style::rgb);
        let points = Points3D::new([to_f32(label.position)])
            .with_labels([label.text.as_str()])
            .with_radii([0.001])
            .with_colors([rgb(style::label_color(color))]);
        self.row(style::label(index), tick, &points)
    }

    fn path(&self, path: &crate::model::Path) -> Result<(), RecordError> {
        let Some(tick) = self.appears_at(path.tick) else { return Ok(()) };
        let colors = path.strips.iter().map(|strip| match strip.tracer {
            Tracer::Axis(axis) => rgb(BODY_AXIS_COLORS[axis]),
            Tracer::Vector(color) => rgb(style::rgb(color)),
            Tracer::Origin => rgb(FRAME_NAME_COLOR),
        });
        let strips = path.strips.iter().map(|strip| strip.points.iter().copied().map(to_f32).collect::<Vec<_>>());
        let lines = LineStrips3D::new(strips).with_colors(colors).with_radii([0.006]);
        self.row(style::path(&self.lesson.frames, path), tick, &lines)
    }

    fn plot(&self, plot: &PlotTrack, own_colors: &[Option<[u8; 3]>]) -> Result<(), RecordError> {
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
        let width = style::line_width(frame.and_then(|f| own_colors[f]).unwrap_or(PLOT_COLORS[0]));
        self.static_row(
            style.path.as_str(),
            &SeriesLines::new().with_names([style.label.as_str()]).with_colors([color]).with_widths([width]),
        )?;
        let mut column = Column::new(self, style.path, |values: &[f64]| {
            Ok(Scalars::new(values.iter().copied()).columns_of_unit_batches()?.collect())
        });
        match &plot.data {
            PlotData::Series { first_tick, values } => {
                let points: Vec<(u64, f64)> = (*first_tick..)
                    .zip(values.iter().copied())
                    .filter(|(tick, _)| self.window.contains(tick))
                    .collect();
                for (tick, value) in envelope(&points) {
                    column.push(tick, value)?;
                }
            }
            // A frame's quantity, at the ticks its orientation has rows; past the limit, their
            // envelope, as for computed values.
            PlotData::Follows { frame, motions } => {
                let track = &self.lesson.frames[*frame].orientation;
                let mut points = Vec::new();
                for &(first, last) in motions {
                    let window = first.max(self.window.start)..(last + 1).min(self.window.end);
                    rows::rows(track, window, false, &[], &mut |row| {
                        points.extend(self.lesson.plot_value(plot, row.tick).map(|value| (row.tick, value)));
                        Ok::<(), RecordError>(())
                    })?;
                }
                for (tick, value) in envelope(&points) {
                    column.push(tick, value)?;
                }
            }
        }
        column.finish()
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

/// The most points a plot is drawn with: more than a plot is pixels wide, even on a wide
/// screen.
const MAX_SERIES_POINTS: usize = 4096;

/// A plot's points, or, past [`MAX_SERIES_POINTS`], the least and the greatest of each run of
/// neighbours, in tick order: the curve's envelope, every peak kept, as the eye sees it.
fn envelope(points: &[(u64, f64)]) -> impl Iterator<Item = (u64, f64)> + '_ {
    let run = if points.len() <= MAX_SERIES_POINTS { 1 } else { points.len().div_ceil(MAX_SERIES_POINTS / 2) };
    points.chunks(run).flat_map(move |chunk| {
        if run == 1 {
            return vec![chunk[0]];
        }
        let (least, greatest) = chunk.iter().enumerate().fold((0, 0), |(lo, hi), (k, (_, x))| {
            (if *x < chunk[lo].1 { k } else { lo }, if *x > chunk[hi].1 { k } else { hi })
        });
        match least.cmp(&greatest) {
            std::cmp::Ordering::Equal => vec![chunk[least]],
            std::cmp::Ordering::Less => vec![chunk[least], chunk[greatest]],
            std::cmp::Ordering::Greater => vec![chunk[greatest], chunk[least]],
        }
    })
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

/// The least and the most a plot's points are, as a recording draws them: `None` if it has none.
pub(crate) fn plot_extent(lesson: &Lesson, plot: &PlotTrack) -> Option<(f64, f64)> {
    let mut extent: Option<(f64, f64)> = None;
    let mut take = |value: f64| extent = Some(extent.map_or((value, value), |(lo, hi)| (lo.min(value), hi.max(value))));
    match &plot.data {
        PlotData::Series { values, .. } => values.iter().copied().for_each(&mut take),
        PlotData::Follows { frame, motions } => {
            let track = &lesson.frames[*frame].orientation;
            for &(first, last) in motions {
                let _ = rows::rows::<_, ()>(track, first..last + 1, false, &[], &mut |row| {
                    lesson.plot_value(plot, row.tick).into_iter().for_each(&mut take);
                    Ok(())
                });
            }
        }
    }
    extent
}

/// The points at `length` along X, Y and Z.
#[expect(clippy::cast_possible_truncation, reason = "Rerun stores positions as f32")]
fn axis_points(length: f64) -> [[f32; 3]; 3] {
    let l = length as f32;
    [[l, 0.0, 0.0], [0.0, l, 0.0], [0.0, 0.0, l]]
}

/// Seconds → the whole nanoseconds Rerun stores a duration as.
#[expect(clippy::cast_possible_truncation, reason = "a lesson lasts far less than 292 years")]
pub(crate) fn seconds_to_nanos(seconds: f64) -> i64 {
    (seconds * 1e9).round() as i64
}

fn rgb([r, g, b]: [u8; 3]) -> Color {
    Color::from_rgb(r, g, b)
}

/// `f64` → the `f32` Rerun stores.
#[expect(clippy::cast_possible_truncation, reason = "Rerun stores positions as f32")]
fn to_f32(v: DVec3) -> [f32; 3] {
    [v.x as f32, v.y as f32, v.z as f32]
}

#[cfg(test)]
mod tests {
    use std::cell::RefCell;

    use super::*;
    use crate::source::Source;

    /// The chunks a recording is made of.
    struct Collected(RefCell<Vec<Chunk>>);

    impl Chunks for Collected {
        fn send(&self, chunk: Chunk) -> Result<(), RecordError> {
            self.0.borrow_mut().push(chunk);
            Ok(())
        }
    }

    fn recorded(text: &str) -> (Lesson, Vec<Chunk>) {
        let lesson = crate::compile(&Source::new("o.lesson", text)).unwrap();
        let out = Collected(RefCell::new(Vec::new()));
        send_lesson_to(&lesson, &out, Pace::default()).unwrap();
        (lesson, out.0.into_inner())
    }

    fn paths(chunks: &[Chunk]) -> Vec<String> {
        chunks.iter().map(|c| c.entity_path().to_string()).collect()
    }

    /// The positions of the points of `path`, row by row.
    fn points_2d(chunks: &[Chunk], path: &str) -> Vec<Vec<[f32; 2]>> {
        let component = Points2D::descriptor_positions().component;
        chunks
            .iter()
            .filter(|c| c.entity_path().to_string() == path)
            .flat_map(|c| c.iter_component::<rerun::components::Position2D>(component).map(|row| row.to_vec()))
            .map(|row| row.iter().map(|p| [p.x(), p.y()]).collect())
            .collect()
    }

    const TURNING: &str = "frame a at (-2, 0, 0)\nframe b at (2, 0, 0)\nvector v = (0, 1, 0) in b\n\
                           label \"here\" at (0, 0, 2)\nstep \"turn\"\nrotate a global z 90deg frames 10\n";

    #[test]
    fn an_orthographic_view_is_a_far_pinhole_with_every_label_in_its_image() {
        let (lesson, chunks) = recorded(&format!("view from (1, -1.6, 0.9) orthographic\n{TURNING}"));
        let paths = paths(&chunks);
        assert!(paths.iter().any(|p| p == "/world/eye"), "the camera: {paths:?}");
        // Seen through the pinhole, Rerun draws a frame's thin transform axes to the view's edge.
        let axes = TransformAxes3D::descriptor_axis_length().component;
        assert!(!chunks.iter().any(|c| c.components().contains_key(&axes)), "no TransformAxes3D");
        let pinhole = camera::camera(&lesson).pinhole().unwrap();
        // Each label lands where its 3D twin is seen, at every row: the moving frame's x at the
        // start and after its quarter turn, where the y was.
        let a = points_2d(&chunks, "/world/eye/labels/frames/a");
        assert_eq!(a.len(), 11, "a styled row and one for each frame of the motion");
        let seen = |p: glam::DVec3| pinhole.image_point(p).unwrap().map(|c| c as f32);
        let origin = glam::DVec3::new(-2.0, 0.0, 0.0);
        let x_label = |row: &[[f32; 2]]| row[0];
        assert_eq!(x_label(&a[0]), seen(origin + glam::DVec3::X * style::FRAME_LABEL_AT));
        let turned = x_label(a.last().unwrap());
        let expected = seen(origin + glam::DVec3::Y * style::FRAME_LABEL_AT);
        assert!((turned[0] - expected[0]).abs() < 1e-2 && (turned[1] - expected[1]).abs() < 1e-2, "{turned:?}");
        // A frame that never moves, its vector and a label: one row each.
        for path in
            ["/world/eye/labels/frames/b", "/world/eye/labels/frames/b/vectors/v/label", "/world/eye/labels/labels/0"]
        {
            assert_eq!(points_2d(&chunks, path).len(), 1, "{path}");
        }
        let here = points_2d(&chunks, "/world/eye/labels/labels/0");
        assert_eq!(here[0][0], seen(glam::DVec3::new(0.0, 0.0, 2.0)));
        // Everything the lesson draws is inside the image.
        let (width, height) = pinhole.resolution;
        for row in a.iter().chain(&points_2d(&chunks, "/world/eye/labels/axes/labels")) {
            for p in row {
                assert!((0.0..=width as f32).contains(&p[0]) && (0.0..=height as f32).contains(&p[1]), "{p:?}");
            }
        }
    }

    #[test]
    fn a_perspective_view_has_no_pinhole_and_no_projected_labels() {
        let (_, chunks) = recorded(TURNING);
        let paths = paths(&chunks);
        assert!(!paths.iter().any(|p| p.starts_with("/world/eye")), "{paths:?}");
        let axes = TransformAxes3D::descriptor_axis_length().component;
        assert!(chunks.iter().any(|c| c.components().contains_key(&axes)), "TransformAxes3D");
    }

    #[test]
    fn a_short_series_is_drawn_whole_and_a_long_one_as_its_envelope() {
        let short: Vec<f64> = (0..MAX_SERIES_POINTS as u32).map(f64::from).collect();
        let whole: Vec<(u64, f64)> = (5..).zip(short.iter().copied()).collect();
        assert_eq!(envelope(&whole).collect::<Vec<_>>(), whole);
        // A noisy line with one spike: thinned to the limit, the spike and the extremes stay, in
        // tick order.
        let long: Vec<f64> = (0..100_000).map(|k| if k == 61_234 { 50.0 } else { f64::from(k % 7) }).collect();
        let long: Vec<(u64, f64)> = (0..).zip(long).collect();
        let points: Vec<(u64, f64)> = envelope(&long).collect();
        assert!(points.len() <= MAX_SERIES_POINTS, "{}", points.len());
        assert!(points.windows(2).all(|w| w[0].0 < w[1].0), "in tick order");
        assert!(points.contains(&(61_234, 50.0)), "the spike is kept");
        let (low, high) = points.iter().fold((f64::MAX, f64::MIN), |(lo, hi), (_, x)| (lo.min(*x), hi.max(*x)));
        assert_eq!((low, high), (0.0, 50.0));
    }
}
