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
//! | `/world/axes` | the world's X, Y, Z: red, green, blue arrows, labelled (static) |
//! | `/world/frames/NAME` | `Transform3D` (the frame's quaternion) and `TransformAxes3D` |
//! | `/world/frames/NAME/axes` | the frame's own axes as arrows `x`, `y`, `z`, turned by its transform |
//! | `/world/frames/NAME/name` | a dot at the frame's origin, labelled with its name |
//! | `/world/vectors/NAME` | `Arrows3D`, labelled with the name |
//! | `/world/paths/NAME/K` | `LineStrips3D`: the curves traced by NAME's K-th motion |
//! | `/narration` | a markdown `TextDocument` per step |
//! | `/values/NAME/{w,x,y,z}` | `Scalars`: a frame's components over time |
//! | `/plots/…` | `Scalars`: what `plot` and `drift` follow (speeds, norms, errors) |
//! | `/world/frames/F/vectors/NAME` | `Arrows3D`: a vector given in frame F's coordinates |
//!
//! Every temporal row has the `step` and `frame` (animation frame) sequence timelines. Nothing
//! depends on the clock, so the same lesson gives the same recording.
//!
//! All data goes out as whole chunks (`send_columns` and `send_chunk`), never through the row
//! batcher, so chunk boundaries and order do not depend on timing.

use std::io::Write as _;
use std::path::Path;

use glam::{DQuat, DVec3};
use rerun::external::re_build_info::CrateVersion;
use rerun::external::re_log_encoding::{Encoder, EncodingOptions};
use rerun::log::{Chunk, RowId};
use rerun::{
    Arrows3D, AsComponents, Color, EntityPath, LineStrips3D, Points3D, RecordingStream, RecordingStreamBuilder,
    Scalars, SerializedComponentColumn, SeriesLines, TextDocument, TimeColumn, TimePoint, Timeline, Transform3D,
    TransformAxes3D, ViewCoordinates,
};

pub mod blueprint;

pub use blueprint::Opening;

use crate::format::{quat_with, short, vec3_with};
use crate::lesson::{Lesson, Tracer};

/// The application id of every recording.
pub const APPLICATION_ID: &str = "quatlesson";

/// The sequence timeline counting steps.
pub const STEP_TIMELINE: &str = "step";
/// The sequence timeline counting animation frames.
pub const FRAME_TIMELINE: &str = "frame";

/// Rows per chunk for long animations.
const ROWS_PER_CHUNK: usize = 1 << 16;

/// The world axes' colours and labels.
const WORLD_AXES: [([u8; 3], &str); 3] = [([220, 50, 47], "X"), ([40, 170, 60], "Y"), ([38, 110, 230], "Z")];
/// The colours of a frame's own axes and of the paths their tips trace.
const BODY_AXIS_COLORS: [[u8; 3]; 3] = [[255, 120, 110], [120, 220, 120], [110, 170, 255]];
/// The colour of the dot and label at a frame's origin.
const FRAME_NAME_COLOR: [u8; 3] = [235, 235, 235];
/// The colours vectors take, in the order they are defined.
const VECTOR_COLORS: [[u8; 3]; 6] =
    [[255, 150, 0], [190, 90, 230], [0, 190, 200], [230, 60, 160], [200, 180, 0], [150, 110, 70]];
/// The colours of plotted quantities, in the order they are defined.
const PLOT_COLORS: [[u8; 3]; 6] =
    [[255, 150, 0], [0, 190, 200], [190, 90, 230], [120, 220, 120], [230, 60, 160], [200, 180, 0]];
/// The colours of a frame's plotted components w, x, y, z.
const COMPONENT_COLORS: [[u8; 3]; 4] = [[160, 160, 160], [220, 50, 47], [40, 170, 60], [38, 110, 230]];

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
    Encode(#[from] rerun::external::re_log_encoding::EncodeError),
    /// The file system said no.
    #[error("{action} {path}: {source}")]
    Io {
        /// What was being done.
        action: &'static str,
        /// To which path.
        path: String,
        /// Why it failed.
        source: std::io::Error,
    },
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

/// Writes `lesson` to an `.rrd` file at `path`, atomically: the recording is encoded into a
/// temporary file beside `path`, footer included, and renamed over `path` only once complete.
/// On any error the temporary file is removed and whatever was at `path` is left untouched.
///
/// # Errors
///
/// [`RecordError`] if the data cannot be encoded or the file cannot be written.
pub fn write_rrd(lesson: &Lesson, recording_id: &str, opening: Opening, path: &Path) -> Result<(), RecordError> {
    let (rec, storage) = RecordingStreamBuilder::new(APPLICATION_ID).recording_id(recording_id).memory()?;
    blueprint::send(&rec, lesson, &format!("{recording_id}-layout"), opening)?;
    send_lesson(lesson, &rec)?;
    let messages = storage.take();
    drop(rec);

    let path_text = path.display().to_string();
    let io = |action: &'static str| {
        let path = path_text.clone();
        move |source| RecordError::Io { action, path, source }
    };
    let temp = crate::atomic::temp_beside(path).map_err(io("cannot create a file in the folder of"))?;
    let mut writer = std::io::BufWriter::new(temp.as_file());
    let mut encoder = Encoder::new_eager(CrateVersion::LOCAL, EncodingOptions::PROTOBUF_COMPRESSED, &mut writer)?;
    for message in &messages {
        encoder.append(message)?;
    }
    encoder.finish()?;
    drop(encoder);
    writer.flush().map_err(io("cannot write"))?;
    drop(writer);
    crate::atomic::commit(temp, path).map_err(io("cannot write"))?;
    Ok(())
}

/// Sends everything of `lesson` to `rec`: the static scene, then each frame, vector, path,
/// narration and plot as whole chunks.
///
/// # Errors
///
/// [`RecordError`] if the SDK refuses the data.
pub fn send_lesson(lesson: &Lesson, rec: &RecordingStream) -> Result<(), RecordError> {
    let writer = Writer { lesson, rec };
    writer.scene()?;
    for track in &lesson.frames {
        writer.frame(track)?;
    }
    for (index, track) in lesson.vectors.iter().enumerate() {
        writer.vector(index, track)?;
    }
    for path in &lesson.paths {
        writer.path(path)?;
    }
    for (index, plot) in lesson.plots.iter().enumerate() {
        writer.plot(index, plot)?;
    }
    writer.narration()?;
    Ok(())
}

struct Writer<'a> {
    lesson: &'a Lesson,
    rec: &'a RecordingStream,
}

impl Writer<'_> {
    fn static_row(&self, path: impl Into<EntityPath>, archetype: &dyn AsComponents) -> Result<(), RecordError> {
        let chunk = Chunk::builder(path).with_archetype(RowId::new(), TimePoint::default(), archetype).build()?;
        self.rec.send_chunk(chunk);
        Ok(())
    }

    fn timepoint(&self, tick: u64) -> TimePoint {
        let step = self.lesson.step_of_tick(tick) as i64;
        TimePoint::default()
            .with(Timeline::new_sequence(STEP_TIMELINE), step)
            .with(Timeline::new_sequence(FRAME_TIMELINE), tick as i64)
    }

    fn row(&self, path: impl Into<EntityPath>, tick: u64, archetype: &dyn AsComponents) -> Result<(), RecordError> {
        let chunk = Chunk::builder(path).with_archetype(RowId::new(), self.timepoint(tick), archetype).build()?;
        self.rec.send_chunk(chunk);
        Ok(())
    }

    /// Sends one column per component, one row per tick, in chunks of [`ROWS_PER_CHUNK`].
    fn columns<T>(
        &self,
        path: &str,
        ticks: &[u64],
        values: &[T],
        to_columns: impl Fn(&[T]) -> Result<Vec<SerializedComponentColumn>, RecordError>,
    ) -> Result<(), RecordError> {
        for (ticks, values) in ticks.chunks(ROWS_PER_CHUNK).zip(values.chunks(ROWS_PER_CHUNK)) {
            let steps =
                TimeColumn::new_sequence(STEP_TIMELINE, ticks.iter().map(|&t| self.lesson.step_of_tick(t) as i64));
            let frames = TimeColumn::new_sequence(FRAME_TIMELINE, ticks.iter().map(|&t| t as i64));
            self.rec.send_columns(path, [steps, frames], to_columns(values)?)?;
        }
        Ok(())
    }

    fn scene(&self) -> Result<(), RecordError> {
        self.static_row(
            EntityPath::properties(),
            &rerun::RecordingInfo::update_fields().with_name(self.lesson.title.as_str()),
        )?;
        self.static_row("world", &ViewCoordinates::RIGHT_HAND_Z_UP())?;
        let axes = Arrows3D::from_vectors([[1.5, 0.0, 0.0], [0.0, 1.5, 0.0], [0.0, 0.0, 1.5]])
            .with_colors(WORLD_AXES.map(|(rgb, _)| Color::from_rgb(rgb[0], rgb[1], rgb[2])))
            .with_labels(WORLD_AXES.map(|(_, label)| format!("world {label}")))
            .with_radii([0.008]);
        self.static_row("world/axes", &axes)
    }

    fn frame(&self, track: &crate::lesson::FrameTrack) -> Result<(), RecordError> {
        let name = &track.name;
        let path = format!("world/frames/{name}");
        let first_tick = track.samples[0].tick;
        let position = to_f32(track.position);
        self.row(path.as_str(), first_tick, &TransformAxes3D::new(1.0))?;
        // The frame's own axes, drawn bolder than `TransformAxes3D` draws them and labelled:
        // a child entity, so the frame's transform turns them.
        let axes = Arrows3D::from_vectors([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
            .with_labels(["x", "y", "z"])
            .with_colors(BODY_AXIS_COLORS.map(rgb))
            .with_radii([0.03]);
        self.row(format!("{path}/axes"), first_tick, &axes)?;
        let label = Points3D::new([[0.0, 0.0, 0.0]])
            .with_labels([name.as_str()])
            .with_radii([0.05])
            .with_colors([rgb(FRAME_NAME_COLOR)]);
        self.row(format!("{path}/name"), first_tick, &label)?;
        let ticks: Vec<u64> = track.samples.iter().map(|s| s.tick).collect();
        let quats: Vec<DQuat> = track.samples.iter().map(|s| s.value).collect();
        self.columns(&path, &ticks, &quats, |quats| {
            // The viewer reads a transform's components together, so every row repeats the
            // translation (constant, it compresses to nothing).
            // A quaternion off the unit sphere (plain LERP) is drawn as the rotation it stands for.
            let quats = quats.iter().map(|q| rerun::Quaternion::from_xyzw(q.normalize().as_quat().to_array()));
            let translations = std::iter::repeat_n(position, quats.len());
            let transforms =
                Transform3D::update_fields().with_many_quaternion(quats).with_many_translation(translations);
            Ok(transforms.columns_of_unit_batches()?.collect())
        })?;

        // The plots also get a point at each step's start, so a frame that stands still for a
        // while shows as a flat line rather than nothing.
        let (ticks, quats) = with_step_starts(self.lesson, &track.samples);
        for (index, component) in ["w", "x", "y", "z"].into_iter().enumerate() {
            let series = format!("values/{name}/{component}");
            let color = rgb(COMPONENT_COLORS[index]);
            self.static_row(
                series.as_str(),
                &SeriesLines::new().with_names([format!("{name} {component}")]).with_colors([color]),
            )?;
            self.columns(&series, &ticks, &quats, |quats| {
                let scalars = quats.iter().map(|q| [q.w, q.x, q.y, q.z][index]);
                Ok(Scalars::new(scalars).columns_of_unit_batches()?.collect())
            })?;
        }
        Ok(())
    }

    fn vector(&self, index: usize, track: &crate::lesson::VectorTrack) -> Result<(), RecordError> {
        // A vector given in a frame's coordinates is the frame's child: its transform carries it.
        let path = match &track.frame {
            Some(frame) => format!("world/frames/{frame}/vectors/{}", track.name),
            None => format!("world/vectors/{}", track.name),
        };
        let color = rgb(vector_color(index, track));
        let first = &track.samples[0];
        let style = Arrows3D::from_vectors([to_f32(first.value)])
            .with_origins([to_f32(track.origin)])
            .with_colors([color])
            .with_labels([track.name.as_str()])
            .with_radii([0.02]);
        self.row(path.as_str(), first.tick, &style)?;
        let ticks: Vec<u64> = track.samples.iter().map(|s| s.tick).collect();
        let values: Vec<DVec3> = track.samples.iter().map(|s| s.value).collect();
        self.columns(&path, &ticks[1..], &values[1..], |values| {
            Ok(Arrows3D::update_fields()
                .with_vectors(values.iter().copied().map(to_f32))
                .columns_of_unit_batches()?
                .collect())
        })
    }

    fn path(&self, path: &crate::lesson::Path) -> Result<(), RecordError> {
        let vector_index = self.lesson.vectors.iter().position(|v| v.name == path.owner);
        let colors = path.strips.iter().map(|strip| match strip.tracer {
            Tracer::Axis(axis) => rgb(BODY_AXIS_COLORS[axis]),
            Tracer::Vector => {
                let index = vector_index.unwrap_or(0);
                rgb(vector_color(index, &self.lesson.vectors[index]))
            }
        });
        let strips = path.strips.iter().map(|strip| strip.points.iter().copied().map(to_f32).collect::<Vec<_>>());
        let lines = LineStrips3D::new(strips).with_colors(colors).with_radii([0.006]);
        self.row(format!("world/paths/{}/{}", path.owner, path.number), path.tick, &lines)
    }

    fn plot(&self, index: usize, plot: &crate::lesson::PlotTrack) -> Result<(), RecordError> {
        let path = format!("plots/{}", plot.path);
        let color = rgb(PLOT_COLORS[index % PLOT_COLORS.len()]);
        self.static_row(path.as_str(), &SeriesLines::new().with_names([plot.label.as_str()]).with_colors([color]))?;
        let ticks: Vec<u64> = plot.samples.iter().map(|s| s.tick).collect();
        let values: Vec<f64> = plot.samples.iter().map(|s| s.value).collect();
        self.columns(&path, &ticks, &values, |values| {
            Ok(Scalars::new(values.iter().copied()).columns_of_unit_batches()?.collect())
        })
    }

    fn narration(&self) -> Result<(), RecordError> {
        for step in &self.lesson.steps {
            let document = TextDocument::from_markdown(narration_markdown(self.lesson, step.index));
            self.row("narration", step.first_tick, &document)?;
        }
        Ok(())
    }
}

/// The narration of a step as shown in the viewer: title, the teacher's text, then the values
/// at the end of the step and the checks that held.
#[must_use]
pub fn narration_markdown(lesson: &Lesson, index: usize) -> String {
    let step = &lesson.steps[index];
    let last = lesson.steps.len() - 1;
    let mut out = if index == 0 {
        format!("# {}\n\n", lesson.title)
    } else {
        format!("## Step {index} of {last}: {}\n\n", step.title)
    };
    if !step.narration.is_empty() {
        out.push_str(&step.narration);
        out.push_str("\n\n");
    }
    // The values this step defined; earlier ones were shown with their steps.
    let earlier = index.checked_sub(1).map_or(0, |previous| lesson.steps[previous].lets.len());
    let new_lets = &step.lets[earlier.min(step.lets.len())..];
    // What this step moved or made; the rest is as the earlier steps left it.
    let ticks = lesson.ticks_of_step(index);
    let touched = |samples: &[crate::lesson::Sample<DQuat>]| samples.iter().any(|s| ticks.contains(&s.tick));
    let frames: Vec<_> =
        step.frames.iter().filter(|f| lesson.frames.iter().any(|t| t.name == f.name && touched(&t.samples))).collect();
    let vectors: Vec<_> = step
        .vectors
        .iter()
        .filter(|v| {
            lesson.vectors.iter().any(|t| t.name == v.name && t.samples.iter().any(|s| ticks.contains(&s.tick)))
        })
        .collect();
    if !frames.is_empty() || !vectors.is_empty() || !new_lets.is_empty() {
        out.push_str("**What this step changed**\n\n");
        for frame in frames {
            out.push_str(&format!("- frame `{}`: (w, x, y, z) = {}\n", frame.name, quat_with(frame.value, short)));
        }
        for vector in vectors {
            let frame = lesson.vectors.iter().find(|v| v.name == vector.name).and_then(|v| v.frame.as_deref());
            let frame = frame.map_or_else(String::new, |f| format!(" in {f}"));
            out.push_str(&format!(
                "- vector `{}`: (x, y, z){frame} = {}\n",
                vector.name,
                vec3_with(vector.value, short)
            ));
        }
        for named in new_lets {
            out.push_str(&format!("- `{}` = {}\n", named.name, named.value.short()));
        }
    }
    if !step.checks.is_empty() {
        out.push_str("\n**Checked**\n\n");
        for check in &step.checks {
            out.push_str(&format!("- ✔ `{}`\n", check.text));
        }
    }
    out
}

/// A frame's samples, and its value held at the start of every later step.
fn with_step_starts(lesson: &Lesson, samples: &[crate::lesson::Sample<DQuat>]) -> (Vec<u64>, Vec<DQuat>) {
    let mut points: Vec<(u64, DQuat)> = samples.iter().map(|s| (s.tick, s.value)).collect();
    let first = samples[0].tick;
    for step in lesson.steps.iter().filter(|step| step.first_tick > first) {
        let held = samples.partition_point(|s| s.tick <= step.first_tick);
        if samples[held - 1].tick != step.first_tick {
            points.push((step.first_tick, samples[held - 1].value));
        }
    }
    // The last tick too, so the line reaches the end of the lesson.
    let end = lesson.ticks - 1;
    if points.iter().all(|(tick, _)| *tick < end) {
        points.push((end, samples[samples.len() - 1].value));
    }
    points.sort_by_key(|(tick, _)| *tick);
    points.into_iter().unzip()
}

/// The colour the lesson asked for, or the next of the palette.
fn vector_color(index: usize, track: &crate::lesson::VectorTrack) -> [u8; 3] {
    track.color.unwrap_or(VECTOR_COLORS[index % VECTOR_COLORS.len()])
}

fn rgb([r, g, b]: [u8; 3]) -> Color {
    Color::from_rgb(r, g, b)
}

/// `f64` → the `f32` Rerun stores.
#[expect(clippy::cast_possible_truncation, reason = "Rerun stores positions as f32")]
fn to_f32(v: DVec3) -> [f32; 3] {
    [v.x as f32, v.y as f32, v.z as f32]
}
