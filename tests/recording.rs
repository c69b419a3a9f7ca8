//! Recordings read back with the rerun crate's own decoder.

use std::path::Path;

use glam::{DQuat, DVec3};
use rerun::external::re_log_encoding::DecoderApp;
use rerun::external::re_log_types::LogMsg;
use rerun::log::Chunk;
use rerun::{Arrows3D, Transform3D};

use crate::assert_close;
use crate::support::{code, quatlesson, stderr};

/// Every data chunk of a recording, in file order, and its application and recording ids.
pub(crate) fn read_rrd(path: &Path) -> (String, String, Vec<Chunk>) {
    let file = std::io::BufReader::new(std::fs::File::open(path).expect("the recording exists"));
    let mut ids = None;
    let mut chunks = Vec::new();
    for message in DecoderApp::decode_lazy(file) {
        match message.expect("the recording decodes") {
            LogMsg::SetStoreInfo(info) if info.info.store_id.is_recording() => {
                let id = &info.info.store_id;
                ids = Some((id.application_id().to_string(), id.recording_id().to_string()));
            }
            LogMsg::ArrowMsg(store, arrow) if store.is_recording() => {
                chunks.push(Chunk::from_arrow_msg(&arrow).expect("a chunk"));
            }
            _ => {}
        }
    }
    let (application, recording) = ids.expect("a recording store");
    (application, recording, chunks)
}

/// Checks what `rerun rrd verify` checks of a recording, in process: every message decodes, and
/// the file ends with its footer, whose manifest reads. Returns the number of messages.
pub(crate) fn verify(path: &Path) -> usize {
    let file = std::io::BufReader::new(std::fs::File::open(path).expect("the recording exists"));
    let mut messages = DecoderApp::decode_lazy(file);
    let mut count = 0;
    for message in messages.by_ref() {
        if let Err(error) = message {
            panic!("{} does not decode: {error}", path.display());
        }
        count += 1;
    }
    let manifests = messages.rrd_manifests().unwrap_or_else(|e| panic!("{}: bad footer: {e}", path.display()));
    assert!(!manifests.is_empty(), "{} has no footer", path.display());
    count
}

/// Asserts that two recordings hold the same data, as `rerun rrd compare` does: the same ids
/// and the same chunks, whatever their row ids.
pub(crate) fn assert_same_recording(a: &Path, b: &Path) {
    let (app_a, id_a, chunks_a) = read_rrd(a);
    let (app_b, id_b, chunks_b) = read_rrd(b);
    assert_eq!((app_a, id_a), (app_b, id_b));
    assert_eq!(chunks_a.len(), chunks_b.len());
    for (x, y) in chunks_a.iter().zip(&chunks_b) {
        Chunk::ensure_similar(x, y).unwrap_or_else(|e| panic!("{}: {e:#}", x.entity_path()));
    }
}

/// The data chunks of a recording that may have been cut off (no footer): as many as decode.
pub(crate) fn read_rrd_leniently(path: &Path) -> Vec<Chunk> {
    let file = std::io::BufReader::new(std::fs::File::open(path).expect("the recording exists"));
    let mut chunks = Vec::new();
    for message in DecoderApp::decode_lazy(file) {
        match message {
            Ok(LogMsg::ArrowMsg(store, arrow)) if store.is_recording() => {
                chunks.push(Chunk::from_arrow_msg(&arrow).expect("a chunk"));
            }
            Ok(_) => {}
            Err(_) => break,
        }
    }
    chunks
}

/// The texts of an entity's `TextDocument`s, in the order of the `time` timeline.
pub(crate) fn texts(chunks: &[Chunk], entity: &str) -> Vec<String> {
    let mut all: Vec<(i64, String)> = Vec::new();
    for chunk in chunks.iter().filter(|c| c.entity_path().to_string() == entity) {
        let Some(time) = chunk.timelines().get(&rerun::TimelineName::from_static_str("time")) else { continue };
        let component = rerun::TextDocument::descriptor_text().component;
        for (t, batch) in time.times_raw().iter().zip(chunk.iter_component::<rerun::components::Text>(component)) {
            if let Some(text) = batch.first() {
                all.push((*t, text.as_str().to_owned()));
            }
        }
    }
    all.sort_by_key(|(t, _)| *t);
    all.into_iter().map(|(_, text)| text).collect()
}

/// A frame's quaternion at the latest `frame` tick.
pub(crate) fn last_quaternion(chunks: &[Chunk], entity: &str) -> DQuat {
    let q: rerun::components::RotationQuat = last_value(chunks, entity, Transform3D::descriptor_quaternion().component);
    let [x, y, z, w] = q.0.0;
    DQuat::from_xyzw(x.into(), y.into(), z.into(), w.into())
}

/// The value of a component at the latest `frame` tick of an entity.
pub(crate) fn last_value<C: rerun::Component + Clone>(
    chunks: &[Chunk],
    entity: &str,
    component: rerun::ComponentIdentifier,
) -> C {
    let mut latest: Option<(i64, C)> = None;
    for chunk in chunks.iter().filter(|c| c.entity_path().to_string() == entity) {
        let Some(frames) = chunk.timelines().get(&rerun::TimelineName::from_static_str("frame")) else {
            continue;
        };
        for (tick, batch) in frames.times_raw().iter().zip(chunk.iter_component::<C>(component)) {
            if let Some(value) = batch.last()
                && latest.as_ref().is_none_or(|(t, _)| tick >= t)
            {
                latest = Some((*tick, value.clone()));
            }
        }
    }
    latest.unwrap_or_else(|| panic!("{entity} has no value")).1
}

fn record(lesson: &str, out: &Path) {
    let output = quatlesson(crate::support::project(), &["record", lesson, "-o", out.to_str().unwrap()]);
    assert_eq!(code(&output), 0, "{}", stderr(&output));
}

#[test]
fn the_worked_example_records_the_final_state_and_z_world() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("worked.rrd");
    record("lessons/06-worked-example.lesson", &out);
    let (application, recording, chunks) = read_rrd(&out);
    assert_eq!(application, "quatlesson");
    assert!(recording.starts_with("06-worked-example-"), "{recording}");

    let q = last_quaternion(&chunks, "/world/frames/body");
    assert_close!(q, DQuat::from_xyzw(0.5, 0.5, 0.5, 0.5), 1e-7);

    let v: rerun::components::Vector3D =
        last_value(&chunks, "/world/vectors/z_world", Arrows3D::descriptor_vectors().component);
    let [x, y, z] = v.0.0;
    assert_close!(DVec3::new(x.into(), y.into(), z.into()), DVec3::X, 1e-7);
}

#[test]
fn every_temporal_row_has_the_step_frame_and_time_timelines_and_no_wall_clock() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("worked.rrd");
    record("lessons/06-worked-example.lesson", &out);
    let (_, _, chunks) = read_rrd(&out);
    let temporal: Vec<&Chunk> = chunks.iter().filter(|c| !c.is_static()).collect();
    assert!(temporal.len() > 10);
    for chunk in temporal {
        let mut names: Vec<String> = chunk.timelines().keys().map(ToString::to_string).collect();
        names.sort();
        assert_eq!(names, ["frame", "step", "time"], "{}", chunk.entity_path());
    }
}

#[test]
fn the_same_lesson_gives_the_same_recording() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("a.rrd"), dir.path().join("b.rrd"));
    record("lessons/06-worked-example.lesson", &a);
    record("lessons/06-worked-example.lesson", &b);
    assert_same_recording(&a, &b);
    assert!(verify(&a) > 10);
}

/// Records a lesson given as text, returning its chunks.
fn record_text(text: &str) -> Vec<Chunk> {
    let dir = tempfile::tempdir().unwrap();
    let lesson = dir.path().join("long.lesson");
    std::fs::write(&lesson, text).unwrap();
    let out = dir.path().join("long.rrd");
    record(lesson.to_str().unwrap(), &out);
    assert!(verify(&out) > 5);
    read_rrd(&out).2
}

/// The `frame` ticks and values of one component of an entity, in tick order.
fn rows_of<C: rerun::Component + Clone>(
    chunks: &[Chunk],
    entity: &str,
    component: rerun::ComponentIdentifier,
) -> Vec<(i64, Vec<C>)> {
    let mut rows = Vec::new();
    for chunk in chunks.iter().filter(|c| c.entity_path().to_string() == entity) {
        let Some(frames) = chunk.timelines().get(&rerun::TimelineName::from_static_str("frame")) else { continue };
        for (tick, batch) in frames.times_raw().iter().zip(chunk.iter_component::<C>(component)) {
            if !batch.is_empty() {
                rows.push((*tick, batch.to_vec()));
            }
        }
    }
    rows.sort_by_key(|(tick, _)| *tick);
    rows
}

const LONG_SLERP: &str = "frame body\nframe target = euler(intrinsic, xyz, 120deg, 40deg, 60deg) at (0, 3, 0)\n\
     vector v = (0.5, 0.5, 0) in body\nplot body speed\nplot body components\nstep \"SLERP\"\n\
     slerp body to target frames 100000\n";

#[test]
fn a_long_motion_is_stored_as_finely_as_the_eye_sees_and_ends_exactly() {
    let chunks = record_text(LONG_SLERP);
    let quaternion = Transform3D::descriptor_quaternion().component;
    let rows: Vec<(i64, DQuat)> = rows_of::<rerun::components::RotationQuat>(&chunks, "/world/frames/body", quaternion)
        .into_iter()
        .map(|(tick, q)| {
            let [x, y, z, w] = q[0].0.0;
            (tick, DQuat::from_xyzw(x.into(), y.into(), z.into(), w.into()))
        })
        .collect();
    // The body turns by about 135°: some 600 rows a quarter of a degree apart, not 100 000.
    let lesson = quatlesson::compile(&quatlesson::source::Source::new("long.lesson", LONG_SLERP)).unwrap();
    let end = lesson.steps[1].frames[0].value;
    let angle = quatlesson::math::rotation_angle_between(DQuat::IDENTITY, end);
    let expected = (angle / 0.004).ceil() as usize + 2;
    assert!((expected - 10..=expected + 10).contains(&rows.len()), "{} rows, about {expected} expected", rows.len());
    assert!(rows.windows(2).all(|w| w[0].0 < w[1].0), "ticks only grow");
    for pair in rows.windows(2) {
        let step = 2.0 * (pair[1].1 - pair[0].1).length();
        assert!(step <= 0.004 + 1e-6, "a gap of {step} between ticks {} and {}", pair[0].0, pair[1].0);
    }
    // The last row is the last frame, at the exact end (to f32).
    let (last_tick, last) = *rows.last().unwrap();
    assert_eq!(last_tick as u64, lesson.ticks - 1);
    assert_close!(last, end, 1e-7);
    // The speed plot has a point at each of the body's rows of the motion, the constant speed.
    let speeds = rows_of::<rerun::components::Scalar>(
        &chunks,
        "/plots/speed/body",
        rerun::Scalars::descriptor_scalars().component,
    );
    assert_eq!(speeds.len(), rows.len() - 1, "every row but the definition's");
    let per_frame = angle.to_degrees() / 100_000.0;
    assert!(speeds.iter().all(|(_, s)| (s[0].0.0 - per_frame).abs() < 1e-9), "{per_frame}° a frame throughout");
}

#[test]
fn components_plot_as_one_entity_of_four_series_and_translations_only_where_a_frame_is_placed() {
    let chunks = record_text(LONG_SLERP);
    let names: Vec<rerun::components::Name> =
        last_static(&chunks, "/values/body", rerun::SeriesLines::descriptor_names().component);
    assert_eq!(names.iter().map(|n| n.as_str()).collect::<Vec<_>>(), ["body w", "body x", "body y", "body z"]);
    let scalars =
        rows_of::<rerun::components::Scalar>(&chunks, "/values/body", rerun::Scalars::descriptor_scalars().component);
    assert!(scalars.iter().all(|(_, row)| row.len() == 4), "w, x, y, z in each row");
    assert!(
        !chunks.iter().any(|c| c.entity_path().to_string().starts_with("/values/body/")),
        "no entity per component"
    );
    let translation = Transform3D::descriptor_translation().component;
    assert!(rows_of::<rerun::components::Translation3D>(&chunks, "/world/frames/body", translation).is_empty());
    let target = rows_of::<rerun::components::Translation3D>(&chunks, "/world/frames/target", translation);
    assert!(!target.is_empty() && target.iter().all(|(_, t)| t[0].0.0 == [0.0, 3.0, 0.0]));
}

#[test]
fn a_view_s_curves_narrow_in_the_order_the_viewer_draws_them_so_each_later_one_shows_inside() {
    // Declared zeta first: the viewer draws a view's curves in the natural order of their
    // entity paths, each over the ones before, so `alpha` is drawn first and must be the widest,
    // and `frame10` comes after `frame9`.
    let text = "frame zeta at (3, 0, 0)\nframe alpha at (-3, 0, 0)\nframe frame10 at (0, 3, 0)\nframe frame9 at (0, -3, 0)\n\
                plot zeta norm\nplot alpha norm\nplot frame10 norm\nplot frame9 norm\nstep \"turn\"\n\
                rotate zeta global z 90deg\nrotate alpha global z 90deg\nrotate frame10 global z 90deg\n\
                rotate frame9 global z 90deg\n";
    let chunks = record_text(text);
    let width = |frame: &str| -> f32 {
        let widths: Vec<rerun::components::StrokeWidth> =
            last_static(&chunks, &format!("/plots/norm/{frame}"), rerun::SeriesLines::descriptor_widths().component);
        widths[0].0.0
    };
    let drawn = ["alpha", "frame9", "frame10", "zeta"].map(width);
    assert!(drawn.windows(2).all(|w| w[0] > w[1]), "widest first in the viewer's order: {drawn:?}");
    let mut paths: Vec<rerun::EntityPath> =
        ["zeta", "alpha", "frame10", "frame9"].map(|f| rerun::EntityPath::from(format!("/plots/norm/{f}"))).to_vec();
    paths.sort();
    let sorted: Vec<String> = paths.iter().map(ToString::to_string).collect();
    assert_eq!(sorted, ["/plots/norm/alpha", "/plots/norm/frame9", "/plots/norm/frame10", "/plots/norm/zeta"]);
}

/// The value of a static component of an entity.
fn last_static<C: rerun::Component + Clone>(
    chunks: &[Chunk],
    entity: &str,
    component: rerun::ComponentIdentifier,
) -> Vec<C> {
    chunks
        .iter()
        .filter(|c| c.is_static() && c.entity_path().to_string() == entity)
        .filter_map(|c| c.iter_component::<C>(component).last().map(|batch| batch.to_vec()))
        .last()
        .unwrap_or_else(|| panic!("{entity} has no static value"))
}

#[test]
fn a_frame_has_one_colour_in_every_plot_and_a_chain_is_the_viewer_s_hierarchy() {
    let text = "frame a at (3, 0, 0)\nframe b at (-3, 0, 0)\nframe c in b at (0, 2, 0)\nplot a speed\nplot b speed\n\
                plot b norm\nstep \"turn\"\nrotate b global z 90deg\nrotate a global x 90deg\n";
    let chunks = record_text(text);
    let colors = |entity: &str| -> Vec<rerun::components::Color> {
        last_static(&chunks, entity, rerun::SeriesLines::descriptor_colors().component)
    };
    assert_eq!(colors("/plots/speed/b"), colors("/plots/norm/b"), "b in the speed plot and the norm plot");
    assert_ne!(colors("/plots/speed/a"), colors("/plots/speed/b"));
    // The legend names the frame alone: the view's title says what is plotted.
    let names: Vec<rerun::components::Name> =
        last_static(&chunks, "/plots/norm/b", rerun::SeriesLines::descriptor_names().component);
    assert_eq!(names.iter().map(|n| n.as_str()).collect::<Vec<_>>(), ["b"]);
    // c is drawn under b, at its position in b; b's turn carries it in the viewer.
    let translation = Transform3D::descriptor_translation().component;
    let c = rows_of::<rerun::components::Translation3D>(&chunks, "/world/frames/b/frames/c", translation);
    assert!(!c.is_empty() && c.iter().all(|(_, t)| t[0].0.0 == [0.0, 2.0, 0.0]), "{c:?}");
}
