//! A student's answer drawn beside the lesson's own scene: where, when, and as a small
//! recording of its own to add to the open one.

use rerun::external::re_build_info::CrateVersion;
use rerun::external::re_log_encoding::{Encoder, EncodingOptions};
use rerun::external::re_log_types::{LogMsg, StoreId, StoreKind};
use rerun::log::{Chunk, RowId};
use rerun::{Arrows3D, Points2D, Points3D, TimePoint, Timeline};

use super::base::{
    APPLICATION_ID, FRAME_TIMELINE, RecordError, STEP_TIMELINE, TIME_TIMELINE, image_points, rgb, seconds_to_nanos,
};
use super::blueprint;
use crate::model::Lesson;
use crate::output::timing::Pace;
use crate::output::{camera, style};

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
        .with_radii([rerun::components::Radius::new_ui_points(crate::output::style::VECTOR_RADIUS)]);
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
