//! Which ticks of a track a recording gives a row: no more than the eye can tell apart.
//!
//! A motion of a million animation frames that turns a body by 90° would otherwise store a
//! million transforms, each a fraction of a pixel from the last. Its rows are thinned instead,
//! evenly: every so many ticks, as many as keep neighbouring rows within [`SHOWN_CHANGE`] of each
//! other by the motion's own bound on its speed ([`Moving::max_step`]), and always its last tick,
//! with the motion's exact end value. Between rows the viewer shows the latest, as it does
//! between any two rows; the frame timeline still counts every animation frame.
//!
//! Which ticks have rows depends on the motion alone, not on the window asked for: a recording
//! and a live session, which sends a tick at a time as the presenter reaches it, send the same
//! rows. They are found as they are written, never collected, and only they are evaluated: a
//! track of any length takes the same memory, and about the same time.
//!
//! A motion computed step by step, a log integrated, chose its rows as it was computed, each
//! that moved past [`SHOWN_CHANGE`] from the last ([`Moving::drawn`]): its rests take none.

use std::ops::Range;

use crate::model::{Moving, Segment, Track};

pub use crate::model::moving::SHOWN_CHANGE;

/// One row of a track.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Row<T> {
    /// Its tick.
    pub tick: u64,
    /// The track's value there.
    pub value: T,
    /// Whether it only repeats the value held since an earlier row (a point of a plot at a
    /// later step's start), rather than a change.
    pub held: bool,
}

/// How many ticks apart a motion's rows are: as many as keep them [`SHOWN_CHANGE`] apart at most.
fn every(max_step: f64, ticks: u64) -> u64 {
    if max_step.is_nan() {
        return 1;
    }
    #[expect(clippy::cast_possible_truncation, clippy::cast_sign_loss, reason = "clamped to 1..=ticks")]
    let every = (SHOWN_CHANGE / max_step).floor().clamp(1.0, ticks as f64) as u64;
    every
}

/// Calls `emit` with the rows of `track` in `window`, in tick order.
///
/// - Every tick the track is set at has a row; so does the last tick of each motion, exactly.
/// - Within a motion, every so many ticks have a row, evenly spaced from its start ([`every`]).
/// - With `hold`, a track defined before the window has a row at the window's start.
/// - Each tick of `holds` after the track's definition, in tick order, has a `held` row unless
///   another row is there.
pub(crate) fn rows<T: Moving, E>(
    track: &Track<T>,
    window: Range<u64>,
    hold: bool,
    holds: &[u64],
    emit: &mut dyn FnMut(Row<T>) -> Result<(), E>,
) -> Result<(), E> {
    if window.is_empty() {
        return Ok(());
    }
    let defined = track.first_tick();
    let mut rows = Rows { last: None, emit };
    if hold && defined < window.start {
        let value = track.at(window.start).expect("defined before the window");
        rows.push(Row { tick: window.start, value, held: false })?;
    }
    let mut holds = holds.iter().copied().filter(|&tick| tick > defined && window.contains(&tick)).peekable();
    let segments = track.segments();
    let first = segments.partition_point(|s| s.last_tick() < window.start);
    for segment in segments[first..].iter().take_while(|s| s.first_tick() < window.end) {
        while let Some(tick) = holds.next_if(|&tick| tick < segment.first_tick()) {
            rows.hold(tick, track)?;
        }
        match segment {
            Segment::Set { tick, value } => rows.push(Row { tick: *tick, value: *value, held: false })?,
            // Rows chosen as the motion was computed: those the eye tells apart.
            Segment::Motion { start, end, curve, .. } if T::drawn(curve, 0).is_some() => {
                let ticks = (start + 1).max(window.start)..(end + 1).min(window.end);
                for tick in ticks.filter(|tick| T::drawn(curve, tick - start) == Some(true)) {
                    rows.push(Row { tick, value: segment.at(tick), held: false })?;
                }
            }
            Segment::Motion { start, end, max_step, .. } => {
                let every = every(*max_step, end - start);
                // The first row tick at or after the window's start.
                let from = start + every * (window.start.saturating_sub(*start).div_ceil(every)).max(1);
                let row_ticks = (from..*end).step_by(usize::try_from(every).unwrap_or(usize::MAX)).chain([*end]);
                for tick in row_ticks.take_while(|tick| *tick < window.end).filter(|tick| window.contains(tick)) {
                    rows.push(Row { tick, value: segment.at(tick), held: false })?;
                }
            }
        }
    }
    for tick in holds {
        rows.hold(tick, track)?;
    }
    Ok(())
}

/// The rows found so far: the last, and where they go.
struct Rows<'e, T, E> {
    last: Option<(u64, T)>,
    emit: &'e mut dyn FnMut(Row<T>) -> Result<(), E>,
}

impl<T: Moving, E> Rows<'_, T, E> {
    /// Emits a row after the last; one at or before the last's tick is already covered.
    fn push(&mut self, row: Row<T>) -> Result<(), E> {
        if self.last.is_some_and(|(tick, _)| row.tick <= tick) {
            return Ok(());
        }
        self.last = Some((row.tick, row.value));
        (self.emit)(row)
    }

    fn hold(&mut self, tick: u64, track: &Track<T>) -> Result<(), E> {
        let value = track.at(tick).expect("held after the definition");
        self.push(Row { tick, value, held: true })
    }
}

#[cfg(test)]
mod tests {
    use glam::{DQuat, DVec3};

    use super::*;
    use crate::math;
    use crate::model::Turn;

    fn collect<T: Moving>(track: &Track<T>, window: Range<u64>, hold: bool, holds: &[u64]) -> Vec<Row<T>> {
        let mut out = Vec::new();
        rows::<T, ()>(track, window, hold, holds, &mut |row| {
            out.push(row);
            Ok(())
        })
        .unwrap();
        out
    }

    /// A body turned 90° about z over `frames` ticks from tick 1.
    fn quarter_turn(frames: u64) -> Track<DQuat> {
        let angle = std::f64::consts::FRAC_PI_2;
        let end = math::quat_from_axis_angle(DVec3::Z, angle).unwrap();
        let mut track = Track::new(0, DQuat::IDENTITY);
        track.push_motion(0, frames, Turn::About { start: DQuat::IDENTITY, axis: DVec3::Z, angle }, end);
        track
    }

    #[test]
    fn a_long_motion_gets_as_many_rows_as_the_eye_can_tell_apart() {
        let short = collect(&quarter_turn(30), 0..31, false, &[]);
        assert_eq!(short.len(), 31, "3° a frame: every frame is seen");
        let long = collect(&quarter_turn(1_000_000), 0..1_000_001, false, &[]);
        // 90° in steps of about 0.23°, whatever the frame count.
        let expected = (std::f64::consts::FRAC_PI_2 / SHOWN_CHANGE).ceil() as usize;
        assert!((expected..=expected + 2).contains(&long.len()), "{} rows, about {expected} expected", long.len());
        let gaps = long.windows(2).map(|w| DQuat::distance(w[0].value, w[1].value));
        assert!(gaps.clone().all(|gap| gap <= SHOWN_CHANGE), "no gap over a pixel wide");
        let last = long.last().unwrap();
        assert_eq!((last.tick, last.value), (1_000_000, quarter_turn(1).last()), "the end exactly");
    }

    #[test]
    fn a_window_has_the_rows_the_whole_track_has_there() {
        let track = quarter_turn(100_000);
        let whole = collect(&track, 0..100_001, false, &[]);
        // A live session asks for one tick at a time.
        let one_by_one: Vec<Row<DQuat>> =
            (0..100_001).flat_map(|tick| collect(&track, tick..tick + 1, false, &[])).collect();
        assert_eq!(one_by_one, whole);
        let part: Vec<Row<DQuat>> = whole.iter().copied().filter(|r| (400..60_000).contains(&r.tick)).collect();
        assert_eq!(collect(&track, 400..60_000, false, &[]), part);
        assert!(whole.iter().all(|r| Some(r.value) == track.at(r.tick)));
        // Held at the start of a window after the motion, and nothing else there.
        let rows = collect(&track, 200_000..200_010, true, &[]);
        assert_eq!(rows, [Row { tick: 200_000, value: track.last(), held: false }]);
        assert!(collect(&track, 200_000..200_010, false, &[]).is_empty(), "no change in the window");
    }

    #[test]
    fn an_integrated_log_has_rows_where_it_moved_as_far_as_the_eye_sees_and_none_at_rest() {
        use crate::data::{ColumnSpec, Unit};
        use crate::model::integration::{Axes, Integration, Method, Source};
        // 100 Hz: a second turning at 15°/s about z, a second at rest, a second turning again.
        let mut csv = String::from("t,gx,gy,gz\n");
        for k in 0..300 {
            let turning = !(100..200).contains(&k);
            csv.push_str(&format!("{:.2},0,0,{}\n", f64::from(k) * 0.01, if turning { 15 } else { 0 }));
        }
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("log.csv");
        std::fs::write(&path, csv).unwrap();
        let spec = |name: &str, first, width, unit| ColumnSpec { name: name.into(), first, width, unit };
        let columns = [spec("time", 1, 1, Unit::Seconds), spec("gyro", 2, 3, Unit::DegreesPerSecond)];
        let table = std::sync::Arc::new(crate::data::read(&path, "log.csv", &columns).unwrap());
        let source = Source {
            table,
            gyro: 1,
            time: 0,
            fused: None,
            axes: Axes::Body,
            method: Method::Euler,
            parent: DQuat::IDENTITY,
        };
        let integration = Integration::run::<()>(source, DQuat::IDENTITY, &mut |_, _| Ok(()), &|_, _| ()).unwrap();
        let last = integration.last();
        let mut track = Track::new(0, DQuat::IDENTITY);
        track.push_motion(0, 299, Turn::Integrated(std::sync::Arc::new(integration)), last);
        let rows = collect(&track, 0..300, false, &[]);
        // 0.15° a sample: a row every other sample while it turns (0.23° apart at most), none at
        // rest.
        let at_rest = rows.iter().filter(|r| (102..200).contains(&r.tick)).count();
        assert_eq!(at_rest, 0, "{rows:?}");
        assert!((90..=110).contains(&rows.len()), "{} rows", rows.len());
        assert_eq!(rows.last().map(|r| (r.tick, r.value)), Some((299, last)), "the end exactly");
        // Every tick is shown within the threshold by the row before it.
        for tick in 1..300 {
            let shown = rows.iter().rev().find(|r| r.tick <= tick).map_or(DQuat::IDENTITY, |r| r.value);
            assert!(DQuat::distance(shown, track.at(tick).unwrap()) <= SHOWN_CHANGE, "tick {tick}");
        }
        // A live session, a tick at a time, sends the same rows.
        let one_by_one: Vec<Row<DQuat>> =
            (0..300).flat_map(|tick| collect(&track, tick..tick + 1, false, &[])).collect();
        assert_eq!(one_by_one, rows);
    }

    #[test]
    fn held_points_fall_between_motions_once() {
        let track = quarter_turn(10);
        let rows = collect(&track, 0..30, false, &[0, 5, 10, 20, 20, 29]);
        let held: Vec<u64> = rows.iter().filter(|r| r.held).map(|r| r.tick).collect();
        assert_eq!(held, [20, 29], "not at the definition, not where a row is");
        assert!(rows.iter().filter(|r| r.held).all(|r| r.value == track.last()));
    }
}
