//! When each tick happens, in seconds: the pace a class sees when it presses play.
//!
//! Every motion (a rotation, a SLERP, one turn of an Euler sequence) takes the same time,
//! [`Pace::seconds_per_rotation`], however many animation frames it has; a very long one takes
//! longer in proportion. A step's narration shows for a moment before its first motion starts,
//! and the next step waits until the narration could have been read.

use crate::model::Lesson;

/// How fast a lesson plays.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pace {
    /// How long one motion takes.
    pub seconds_per_rotation: f64,
    /// Whether each step is held until its narration could have been read, as a recording
    /// playing on its own needs. A lesson's page, where the student moves on when ready, holds a
    /// step only a moment: its plots then show motions with no reading time between them.
    pub held_for_reading: bool,
}

impl Default for Pace {
    fn default() -> Self {
        Self { seconds_per_rotation: DEFAULT_SECONDS_PER_ROTATION, held_for_reading: true }
    }
}

/// The default time of one motion.
pub const DEFAULT_SECONDS_PER_ROTATION: f64 = 1.5;

/// Motions of more animation frames than this take proportionally longer.
const FRAMES_AT_BASE_PACE: f64 = 60.0;
/// The pause between a step's narration appearing and its first motion, and after its last.
const PAUSE: f64 = 1.0;
/// The same on a page, and the time a step without motions takes there.
const PAGE_PAUSE: f64 = 0.25;
/// How fast a class reads narration.
const WORDS_PER_SECOND: f64 = 3.3;
/// The least and most time a step is held for reading.
const READING: (f64, f64) = (3.0, 30.0);

impl Pace {
    /// How long a motion of `frames` animation frames takes.
    #[must_use]
    pub fn motion_seconds(&self, frames: u64) -> f64 {
        self.seconds_per_rotation * (frames as f64 / FRAMES_AT_BASE_PACE).max(1.0)
    }

    /// The same pace on a lesson's page: steps are not held for reading.
    #[must_use]
    pub fn on_page(self) -> Self {
        Self { held_for_reading: false, ..self }
    }

    /// How long a step's narration needs on screen.
    #[must_use]
    pub fn reading_seconds(&self, narration: &str) -> f64 {
        (narration.split_whitespace().count() as f64 / WORDS_PER_SECOND).clamp(READING.0, READING.1)
    }

    /// When each tick of `lesson` happens.
    #[must_use]
    pub fn clock(&self, lesson: &Lesson) -> Clock {
        let mut clock = Clock { steps: Vec::with_capacity(lesson.steps.len()), motions: Vec::new() };
        let mut motions = lesson.motions.iter().copied().peekable();
        let mut now = 0.0;
        let pause = if self.held_for_reading { PAUSE } else { PAGE_PAUSE };
        for (index, step) in lesson.steps.iter().enumerate() {
            let ticks = lesson.ticks_of_step(index);
            let start = now;
            clock.steps.push((step.first_tick, start));
            let mut moved = false;
            while let Some((first, last)) = motions.next_if(|(first, _)| ticks.contains(first)) {
                if !moved {
                    now += pause;
                    moved = true;
                }
                let frames = last - first + 1;
                // A motion that lasts a given time (a log at its own speed) sets the time of
                // the motion it plays in, whatever the pace.
                let seconds = lesson
                    .timed
                    .iter()
                    .filter(|(start, end, _)| first <= *start && *end <= last)
                    .map(|(start, end, seconds)| seconds * frames as f64 / (end - start + 1) as f64)
                    .reduce(f64::max)
                    .unwrap_or_else(|| self.motion_seconds(frames));
                let per_frame = seconds / frames as f64;
                clock.motions.push(MotionTime { first, last, before: now, per_frame });
                now += seconds;
            }
            if moved {
                now += pause;
            }
            now = now.max(start + if self.held_for_reading { self.reading_seconds(&step.narration) } else { pause });
        }
        clock
    }
}

/// When each tick of a lesson happens, in seconds from its start: computed for the tick asked
/// for, from one entry per step and per motion, so that a lesson of a million animation frames
/// needs no table of a million times.
#[derive(Debug, Clone, PartialEq)]
pub struct Clock {
    /// Each step's first tick, and when it is shown.
    steps: Vec<(u64, f64)>,
    /// Each motion's timing, in tick order.
    motions: Vec<MotionTime>,
}

/// When one motion's ticks happen.
#[derive(Debug, Clone, Copy, PartialEq)]
struct MotionTime {
    first: u64,
    last: u64,
    /// The time just before its first tick.
    before: f64,
    per_frame: f64,
}

impl Clock {
    /// How long the longest motion takes, in seconds; 0 without motions.
    #[must_use]
    pub fn longest_motion(&self) -> f64 {
        self.motions.iter().map(|m| m.per_frame * (m.last - m.first + 1) as f64).fold(0.0, f64::max)
    }

    /// The time of `tick`: its motion's frames take equal shares of the motion's time; a tick
    /// outside every motion (a step's start) is when its step is shown.
    #[must_use]
    pub fn seconds(&self, tick: u64) -> f64 {
        let after = self.motions.partition_point(|m| m.first <= tick);
        if let Some(motion) = after.checked_sub(1).map(|m| self.motions[m]).filter(|m| tick <= m.last) {
            return motion.before + motion.per_frame * (tick - motion.first + 1) as f64;
        }
        let step = self.steps.partition_point(|(first, _)| *first <= tick).saturating_sub(1);
        self.steps.get(step).map_or(0.0, |(_, seconds)| *seconds)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::source::Source;

    fn lesson(text: &str) -> Lesson {
        crate::compile(&Source::new("t.lesson", text)).unwrap()
    }

    #[test]
    fn each_motion_takes_the_same_time_and_steps_wait_to_be_read() {
        let lesson = lesson("frame b\nstep \"one\"\nrotate b global x 90deg\nrotate b global y 30deg\nstep \"two\"\n");
        let pace = Pace { seconds_per_rotation: 2.0, held_for_reading: true };
        let clock = pace.clock(&lesson);
        let seconds: Vec<f64> = (0..lesson.ticks).map(|tick| clock.seconds(tick)).collect();
        assert!(seconds.windows(2).all(|w| w[0] <= w[1]), "time only moves on: {seconds:?}");
        // Step 1 starts after step 0 was held for reading.
        let step1 = lesson.steps[1].first_tick as usize;
        assert_eq!(seconds[step1], READING.0);
        // 90° in 30 frames and 30° in 10 frames both take 2 s.
        let (first, last) = lesson.motions[0];
        assert_eq!((first, last), (lesson.steps[1].first_tick + 1, lesson.steps[1].first_tick + 30));
        let started = seconds[step1] + PAUSE;
        assert!((seconds[last as usize] - (started + 2.0)).abs() < 1e-12);
        let (_, last2) = lesson.motions[1];
        assert!((seconds[last2 as usize] - (started + 4.0)).abs() < 1e-12);
        // Step 2 waits for the pause after the motions, at least.
        assert!(seconds[lesson.steps[2].first_tick as usize] >= started + 4.0 + PAUSE);
    }

    #[test]
    fn long_narration_is_held_longer_up_to_a_limit() {
        let pace = Pace::default();
        assert_eq!(pace.reading_seconds("a few words"), READING.0);
        assert!(pace.reading_seconds(&"word ".repeat(50)) > READING.0);
        assert_eq!(pace.reading_seconds(&"word ".repeat(5000)), READING.1);
    }
}
