//! What every part of a recording shares: its application id and timelines, its error, and how
//! the lesson's `f64`s become what Rerun stores.

use glam::DVec3;
use rerun::Color;
use rerun::external::re_log_encoding::EncodeError;

use super::rows;
use crate::model::{Lesson, PlotData, PlotTrack};
use crate::output::atomic::WriteError;
use crate::output::camera;

/// The application id of every recording.
pub const APPLICATION_ID: &str = "quatlesson";

/// The sequence timeline counting steps.
pub const STEP_TIMELINE: &str = "step";
/// The sequence timeline counting animation frames.
pub const FRAME_TIMELINE: &str = "frame";
/// The duration timeline, in seconds, that paces the lesson for a class pressing play.
pub const TIME_TIMELINE: &str = "time";

/// Rows per chunk for long animations: about a megabyte of transforms and their timelines, so
/// that the chunk being encoded, with its copies in the encoder, stays a few megabytes.
pub(crate) const ROWS_PER_CHUNK: usize = 1 << 14;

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

/// Where `points` land in the image of an orthographic view's camera.
pub(crate) fn image_points(pinhole: &camera::Pinhole, points: &[glam::DVec3]) -> Vec<[f32; 2]> {
    points.iter().map(|p| pinhole.image_point(*p).map_or([f32::NAN; 2], |q| q.map(|c| c as f32))).collect()
}

/// The least and the most a plot's points are, as a recording draws them: `None` if it has none.
pub(crate) fn plot_extent(lesson: &Lesson, plot: &PlotTrack) -> Option<(f64, f64)> {
    let mut extent: Option<(f64, f64)> = None;
    let mut take = |value: f64| extent = Some(extent.map_or((value, value), |(lo, hi)| (lo.min(value), hi.max(value))));
    match &plot.data {
        PlotData::Series { values, .. } => values.iter().copied().for_each(&mut take),
        // Its envelope holds its least and its greatest.
        PlotData::Tilt { drawn, .. } => drawn.iter().map(|&(_, value)| value).for_each(&mut take),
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
pub(crate) fn axis_points(length: f64) -> [[f32; 3]; 3] {
    let l = length as f32;
    [[l, 0.0, 0.0], [0.0, l, 0.0], [0.0, 0.0, l]]
}

/// Seconds → the whole nanoseconds Rerun stores a duration as.
#[expect(clippy::cast_possible_truncation, reason = "a lesson lasts far less than 292 years")]
pub(crate) fn seconds_to_nanos(seconds: f64) -> i64 {
    (seconds * 1e9).round() as i64
}

pub(crate) fn rgb([r, g, b]: [u8; 3]) -> Color {
    Color::from_rgb(r, g, b)
}

/// `f64` → the `f32` Rerun stores.
#[expect(clippy::cast_possible_truncation, reason = "Rerun stores positions as f32")]
pub(crate) fn to_f32(v: DVec3) -> [f32; 3] {
    [v.x as f32, v.y as f32, v.z as f32]
}
