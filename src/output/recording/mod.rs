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

use std::path::Path;
use std::sync::atomic::AtomicBool;

use rerun::components::Radius;
use rerun::log::{Chunk, RowId};
use rerun::{
    Arrows3D, AsComponents, Color, EntityPath, Pinhole, Points2D, Points3D, RecordingStream, TimePoint, Transform3D,
    ViewCoordinates,
};

mod answer;
mod base;
pub mod blueprint;
mod rows;
mod sinks;
mod writer;

pub use answer::{ANSWER_PATH, answer_origin, answer_rrd, answer_span, live_point};
pub(crate) use base::seconds_to_nanos;
pub use base::{APPLICATION_ID, FRAME_TIMELINE, RecordError, STEP_TIMELINE, TIME_TIMELINE};
use base::{axis_points, image_points, rgb, to_f32};
pub use blueprint::{Layout, Opening};
pub(crate) use sinks::{Chunks, RrdEncoder, RrdFile, Streams};
pub use writer::Stamp;
pub(crate) use writer::Writer;

use crate::model::Lesson;
use crate::output::camera;
use crate::output::style::{self, WORLD_AXES};
use crate::output::timing::Pace;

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
    send_lesson_to(lesson, &file, options.pace, options.layout).map_err(|e| file.error(e))?;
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
    send_lesson_to(lesson, &encoder, options.pace, options.layout)?;
    encoder.finish()
}

/// Sends everything of `lesson` to `rec`: the static scene, then each frame, vector, path,
/// plot and narration as whole chunks, at the times `pace` gives them.
///
/// # Errors
///
/// [`RecordError`] if the SDK refuses the data.
pub fn send_lesson(lesson: &Lesson, rec: &RecordingStream, pace: Pace) -> Result<(), RecordError> {
    send_lesson_to(lesson, &Streams(&[rec]), pace, Layout::Viewer)
}

pub(crate) fn send_lesson_to(lesson: &Lesson, out: &dyn Chunks, pace: Pace, layout: Layout) -> Result<(), RecordError> {
    let clock = pace.clock(lesson);
    let stamp =
        |tick: u64| Stamp { step: lesson.step_of_tick(tick) as i64, frame: tick as i64, seconds: clock.seconds(tick) };
    let camera = layout.camera(lesson);
    send_scene(lesson, out, &camera)?;
    Writer { lesson, out, camera: &camera, stamp: &stamp, window: 0..lesson.ticks, hold: false }.send()
}

/// The static part of the scene: the recording's name, the view coordinates, the world axes.
///
/// # Errors
///
/// [`RecordError`] if the SDK refuses the data.
pub(crate) fn send_scene(
    lesson: &Lesson,
    out: &dyn Chunks,
    camera: &crate::output::camera::Camera,
) -> Result<(), RecordError> {
    let info = rerun::RecordingInfo::update_fields().with_name(lesson.title.as_str());
    // Not the axis the view looks straight along, which would be a point under its label.
    let drawn = crate::output::camera::world_axes_drawn(lesson);
    let pick =
        |points: [[f32; 3]; 3]| points.into_iter().zip(drawn).filter(|(_, d)| *d).map(|(p, _)| p).collect::<Vec<_>>();
    let shown: Vec<[u8; 3]> =
        WORLD_AXES.into_iter().zip(drawn).filter(|(_, d)| *d).map(|((color, _), _)| color).collect();
    let colors: Vec<Color> = shown.iter().map(|c| rgb(*c)).collect();
    let label_colors: Vec<Color> = shown.iter().map(|c| rgb(style::label_color(*c))).collect();
    // Labelled past their heads, as the camera sees them.
    let (names, label_points): (Vec<String>, Vec<glam::DVec3>) =
        crate::output::camera::world_labels(camera, lesson).into_iter().map(|(_, words, at)| (words, at)).unzip();
    let axes = Arrows3D::from_vectors(pick(axis_points(style::WORLD_AXIS_LENGTH)))
        .with_colors(colors)
        .with_radii([Radius::new_ui_points(style::WORLD_AXIS_RADIUS)]);
    let labels = Points3D::new(label_points.iter().map(|p| to_f32(*p)))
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
    let Some(pinhole) = camera::orthographic(lesson) else { return Ok(()) };
    let at = Transform3D::from_translation_mat3x3(
        to_f32(pinhole.position),
        rerun::datatypes::Mat3x3::from(pinhole.axes.map(to_f32)),
    );
    let (width, height) = pinhole.resolution;
    let lens =
        Pinhole::from_focal_length_and_resolution([pinhole.focal_length as f32; 2], [width as f32, height as f32]);
    let labels = Points2D::new(image_points(&pinhole, &label_points))
        .with_labels(names)
        .with_colors(label_colors)
        .with_radii([0.5]);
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

#[cfg(test)]
mod tests {
    use std::cell::RefCell;

    use rerun::TransformAxes3D;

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
        send_lesson_to(&lesson, &out, Pace::default(), Layout::Page).unwrap();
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
        let view = camera::camera(&lesson);
        let placed = |tick: u64| camera::frame_labels_at(&view, &lesson, 0, tick).unwrap();
        let x_label = |row: &[[f32; 2]]| row[0];
        assert_eq!(x_label(&a[0]), seen(placed(0)[0]));
        let turned = x_label(a.last().unwrap());
        let expected = seen(placed(lesson.ticks - 1)[0]);
        assert!((turned[0] - expected[0]).abs() < 1e-2 && (turned[1] - expected[1]).abs() < 1e-2, "{turned:?}");
        // Past the tip of its x, and, turned a quarter, past the tip of its y, where its x is.
        let origin = glam::DVec3::new(-2.0, 0.0, 0.0);
        let beyond = |tip: glam::DVec3, label: [f32; 2]| {
            let [tip, base] = [tip, origin].map(&seen);
            let along = [tip[0] - base[0], tip[1] - base[1]];
            (label[0] - tip[0]) * along[0] + (label[1] - tip[1]) * along[1] > 0.0
        };
        assert!(beyond(origin + glam::DVec3::X, a[0][0]), "{:?}", a[0]);
        assert!(beyond(origin + glam::DVec3::Y, turned), "{turned:?}");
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
    fn a_long_motion_s_projected_labels_are_thinned_as_its_transform_is() {
        let (_, chunks) =
            recorded("view front orthographic\nframe a\nstep \"s\"\nrotate a global z 90deg frames 100000\n");
        let labels = points_2d(&chunks, "/world/eye/labels/frames/a").len();
        let transforms: usize = chunks
            .iter()
            .filter(|c| c.entity_path().to_string() == "/world/frames/a")
            .filter(|c| c.components().contains_key(&Transform3D::descriptor_quaternion().component))
            .map(|c| c.num_rows())
            .sum();
        assert!(labels <= transforms + 1 && labels < 5_000, "{labels} label rows for {transforms} transforms");
    }

    #[test]
    fn a_label_replaced_by_a_later_one_at_its_point_is_cleared_then() {
        let text = "view front orthographic\nframe b\nlabel \"q = 1\" at (0, 0, 2)\nstep \"turn\"\n\
                    rotate b global z 360deg\nlabel \"q = -1\" at (0, 0, 2)\n";
        let (lesson, chunks) = recorded(text);
        let until = lesson.labels[0].until.expect("replaced");
        let clear = rerun::Clear::descriptor_is_recursive().component;
        for path in ["/world/labels/0", "/world/eye/labels/labels/0"] {
            let cleared: Vec<i64> = chunks
                .iter()
                .filter(|c| c.entity_path().to_string() == path && c.components().contains_key(&clear))
                .flat_map(|c| c.timelines()[&rerun::TimelineName::from_static_str(FRAME_TIMELINE)].times_raw().to_vec())
                .collect();
            assert_eq!(cleared, [until as i64], "{path}");
        }
        // The second is drawn, and never cleared.
        assert!(
            !chunks
                .iter()
                .any(|c| c.entity_path().to_string() == "/world/labels/1" && c.components().contains_key(&clear))
        );
    }

    /// The `frame` timeline's ticks of the rows logged to the entities `at` picks: the clears,
    /// or every other row.
    fn ticks_of(chunks: &[Chunk], cleared: bool, at: impl Fn(&str) -> bool) -> Vec<i64> {
        let clear = rerun::Clear::descriptor_is_recursive().component;
        chunks
            .iter()
            .filter(|c| at(&c.entity_path().to_string()) && c.components().contains_key(&clear) == cleared)
            .flat_map(|c| c.timelines()[&rerun::TimelineName::from_static_str(FRAME_TIMELINE)].times_raw().to_vec())
            .collect()
    }

    #[test]
    fn a_hidden_vector_its_name_and_its_path_are_cleared_then_and_never_drawn_again() {
        let text = "view front orthographic\nframe b at (3, 0, 0)\nvector p = (1, 0, 0)\nstep \"turn\"\n\
                    rotate p global z 90deg frames 5\nstep \"on\"\nhide p\nrotate b global z 90deg frames 5\n";
        let (lesson, chunks) = recorded(text);
        let hidden = lesson.vectors[0].hidden_at().expect("hidden");
        assert_eq!(hidden, lesson.steps[2].first_tick, "from the step it is hidden in");
        let frames = |path: &str, cleared: bool| ticks_of(&chunks, cleared, |at| at == path);
        for path in ["/world/vectors/p", "/world/eye/labels/vectors/p/label", "/world/paths/p/1"] {
            assert_eq!(frames(path, true), [hidden as i64], "{path} is cleared when hidden");
        }
        for path in
            ["/world/vectors/p", "/world/vectors/p/label", "/world/eye/labels/vectors/p/label", "/world/paths/p/1"]
        {
            let drawn = frames(path, false);
            assert!(!drawn.is_empty() && drawn.iter().all(|&t| t < hidden as i64), "{path}: {drawn:?}");
        }
    }

    #[test]
    fn a_hidden_frame_its_labels_and_its_paths_are_cleared_then_and_never_drawn_again() {
        let text = "view front orthographic\nframe b at (3, 0, 0)\nframe c at (-3, 0, 0)\nstep \"turn\"\n\
                    rotate b global z 90deg frames 5\nstep \"on\"\nhide b\nrotate c global z 90deg frames 5\n";
        let (lesson, chunks) = recorded(text);
        let hidden = lesson.frames[0].hidden_at().expect("hidden");
        assert_eq!(hidden, lesson.steps[2].first_tick);
        for path in ["/world/frames/b", "/world/paths/b/1", "/world/eye/labels/frames/b"] {
            assert_eq!(ticks_of(&chunks, true, |at| at == path), [hidden as i64], "{path} is cleared when hidden");
        }
        // Nothing of it is drawn again, though c turns and the labels are placed again then.
        for prefix in ["/world/frames/b", "/world/eye/labels/frames/b"] {
            let drawn = ticks_of(&chunks, false, |at| at.starts_with(prefix));
            assert!(!drawn.is_empty() && drawn.iter().all(|&t| t < hidden as i64), "{prefix}: {drawn:?}");
        }
    }

    #[test]
    fn hide_paths_of_clears_the_paths_traced_so_far_and_nothing_else() {
        let text = "frame b at (3, 0, 0)\nstep \"turn\"\nrotate b global z 90deg frames 5\nstep \"on\"\nhide paths of b\n\
                    rotate b global x 90deg frames 5\n";
        let (lesson, chunks) = recorded(text);
        let erased = lesson.steps[2].first_tick as i64;
        assert_eq!(ticks_of(&chunks, true, |at| at == "/world/paths/b/1"), [erased]);
        assert!(ticks_of(&chunks, true, |at| at == "/world/paths/b/2" || at.starts_with("/world/frames/b")).is_empty());
        let drawn = ticks_of(&chunks, false, |at| at == "/world/paths/b/1");
        assert!(!drawn.is_empty() && drawn.iter().all(|&t| t < erased), "{drawn:?}");
        assert!(!ticks_of(&chunks, false, |at| at == "/world/paths/b/2").is_empty(), "the later road is drawn");
    }

    #[test]
    fn a_frame_that_comes_later_draws_no_axes_before_it_comes() {
        // The viewer draws an entity's transform axes from the start, at the origin, at a
        // length of its own, though the frame's first row is later: a triad nothing named.
        let text = "frame a at (3, 0, 0)\nstep \"one\"\nrotate a global z 90deg frames 5\nstep \"two\"\nframe b at (-3, 0, 0)\n";
        let (lesson, chunks) = recorded(text);
        let length = TransformAxes3D::descriptor_axis_length().component;
        let rows = |path: &str| -> Vec<(i64, f32)> {
            chunks
                .iter()
                .filter(|c| c.entity_path().to_string() == path && c.components().contains_key(&length))
                .flat_map(|c| {
                    let times =
                        c.timelines()[&rerun::TimelineName::from_static_str(FRAME_TIMELINE)].times_raw().to_vec();
                    let lengths: Vec<f32> =
                        c.iter_component::<rerun::components::AxisLength>(length).map(|l| l[0].0.0).collect();
                    times.into_iter().zip(lengths)
                })
                .collect()
        };
        let comes = lesson.frames[1].orientation.first_tick() as i64;
        assert_eq!(rows("/world/frames/b"), [(0, 0.0), (comes, 1.0)]);
        assert_eq!(rows("/world/frames/a"), [(0, 1.0)]);
    }

    #[test]
    fn a_perspective_view_has_no_pinhole_and_no_projected_labels() {
        let (_, chunks) = recorded(TURNING);
        let paths = paths(&chunks);
        assert!(!paths.iter().any(|p| p.starts_with("/world/eye")), "{paths:?}");
        let axes = TransformAxes3D::descriptor_axis_length().component;
        assert!(chunks.iter().any(|c| c.components().contains_key(&axes)), "TransformAxes3D");
    }
}
