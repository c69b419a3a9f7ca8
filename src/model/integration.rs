//! An orientation integrated from a table's samples (`integrate FRAME with GYRO at TIME …`),
//! kept as the recurrence it is, not as an orientation per sample.
//!
//! Step `k` takes the orientation after `k` steps to the next from the samples `k` and `k + 1`
//! alone, so the orientation after any number of steps is found by stepping from the nearest
//! orientation kept before it. Every [`Integration::every`]-th is kept, at most
//! [`MAX_CHECKPOINTS`] of them, and a cursor remembers the last one reached, so that a recording
//! walking forward through a log of a million samples takes one step a tick and the memory of a
//! few thousand orientations, not of a million. Stepping is deterministic: every way of reaching
//! a sample gives the same orientation, to the bit.
//!
//! A log's rests and slow turns change the orientation by less than the eye sees from one
//! sample to the next. The run marks the samples a recording draws ([`Integration::drawn`]):
//! each whose orientation has moved more than [`SHOWN_CHANGE`] from the last one drawn, and the
//! last. The viewer shows the latest drawn between them, never further than that from the
//! orientation the lesson holds there.

use std::sync::{Arc, Mutex, PoisonError};

use fixedbitset::FixedBitSet;
use glam::{DQuat, DVec3};

use crate::data::Table;
use crate::math;
use crate::model::moving::{Moving, SHOWN_CHANGE};

/// The most orientations an integration keeps to step from.
pub const MAX_CHECKPOINTS: usize = 4096;

/// The fewest steps between two orientations kept.
const FEWEST_BETWEEN: usize = 64;

/// The fastest a sensor at rest turns, in radians a second: 5°/s, above a gyroscope's noise at
/// rest and below any turn a hand makes.
pub const REST_TURN: f64 = 5.0 * std::f64::consts::PI / 180.0;

/// How long before and after a sample the sensor must be still for the sample to be at rest,
/// in seconds; the gravity it measures there is the mean over that second.
pub const REST_FOR: f64 = 0.5;

/// How far from one g the acceleration a sensor at rest measures may be, in g: its noise and
/// its calibration's error, not a push.
pub const REST_PULL: f64 = 0.05;

/// Whose axes an angular velocity is given in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Axes {
    /// The body's own, as a gyroscope on it measures: `q̇ = ½ q ω`.
    Body,
    /// The world's: `q̇ = ½ ω q`.
    World,
}

/// How a step is taken.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// `q ← q + q̇ dt`.
    Euler,
    /// `q ← (q + q̇ dt) / |q + q̇ dt|`.
    Renormalised,
    /// `q ← q exp(ω dt / 2)`.
    Exponential,
}

/// One step of `dt` at the angular velocity `omega` (in the frame's parent's axes for
/// [`Axes::World`]), by `method`.
#[must_use]
pub fn step(method: Method, axes: Axes, q: DQuat, omega: DVec3, dt: f64) -> DQuat {
    let w = math::pure(omega);
    let q = match (method, axes) {
        (Method::Exponential, Axes::Body) => q * math::exp(w * (dt / 2.0)),
        (Method::Exponential, Axes::World) => math::exp(w * (dt / 2.0)) * q,
        (_, Axes::Body) => q + q * w * (dt / 2.0),
        (_, Axes::World) => q + w * q * (dt / 2.0),
    };
    if method == Method::Renormalised { q.normalize() } else { q }
}

/// What an integration steps through: a table's columns, and how.
#[derive(Debug, Clone, PartialEq)]
pub struct Source {
    /// The table.
    pub table: Arc<Table>,
    /// Its column of angular velocities.
    pub gyro: usize,
    /// Its column of times.
    pub time: usize,
    /// Its column of accelerations and the filter's gain, when fused.
    pub fused: Option<(usize, f64)>,
    /// Whose axes the gyroscope's are.
    pub axes: Axes,
    /// How each step is taken.
    pub method: Method,
    /// The orientation of the frame's parent in the world, which stays as it is while the
    /// frame turns.
    pub parent: DQuat,
}

impl Source {
    /// How many steps: one between each two samples.
    #[must_use]
    pub fn steps(&self) -> usize {
        self.table.rows.saturating_sub(1)
    }

    /// The world's up as a body turned `q` in its parent sees it.
    fn up_in_body(&self, q: DQuat) -> DVec3 {
        math::sandwich(math::inverse(self.parent * math::normalized_or_identity(q)), DVec3::Z)
    }

    /// The time and the angular velocity of sample `k`.
    fn sample(&self, k: usize) -> (f64, DVec3) {
        (self.table.number(self.time, k, 0), self.table.vector(self.gyro, k))
    }

    /// Step `k` (from 0), from `q`, the orientation after `k` steps, between the samples `here`
    /// (`k`) and `next` (`k + 1`): stepping one after another, each sample is read once.
    ///
    /// Each step's `dt` is the difference of two timestamps; ω is the sample at its start
    /// (`euler`, `renormalised`) or the mean of the two around its middle (`exponential`);
    /// fused, the pull compares the accelerometer with the body where the step starts.
    fn step_between(&self, k: usize, q: DQuat, here: (f64, DVec3), next: (f64, DVec3)) -> DQuat {
        let dt = next.0 - here.0;
        let omega = match self.method {
            Method::Exponential => 0.5 * (here.1 + next.1),
            Method::Euler | Method::Renormalised => here.1,
        };
        let mut omega = match self.axes {
            Axes::Body => omega,
            Axes::World => math::sandwich(math::inverse(self.parent), omega),
        };
        if let Some((accel, gain)) = self.fused {
            omega += gain * self.table.vector(accel, k).normalize_or_zero().cross(self.up_in_body(q));
        }
        step(self.method, self.axes, q, omega, dt)
    }

    /// Steps from `q`, the orientation after `from` steps, to the orientation after `to`.
    fn walk(&self, from: usize, to: usize, mut q: DQuat) -> DQuat {
        if from >= to {
            return q;
        }
        let mut here = self.sample(from);
        for k in from..to {
            let next = self.sample(k + 1);
            q = self.step_between(k, q, here, next);
            here = next;
        }
        q
    }

    /// How far, in degrees, the body turned `q` after `k` steps tilts from the gravity its
    /// accelerometer measures around that sample: the mean of the accelerations measured within
    /// [`REST_FOR`] of it, where the noise of one sample is averaged away. `None` if not fused,
    /// or if the sensor is not at rest there ([`Source::rest_around`]): then the accelerometer
    /// measures its own acceleration too, and the angle says nothing of the body's tilt.
    #[must_use]
    pub fn tilt(&self, k: usize, q: DQuat) -> Option<f64> {
        let (accel, _) = self.fused?;
        let around = self.rest_around(k)?;
        let count = around.len() as f64;
        let measured = around.map(|j| self.table.vector(accel, j)).sum::<DVec3>() / count;
        Some(math::angle_between(measured, self.up_in_body(q)).to_degrees())
    }

    /// The samples within [`REST_FOR`] of sample `k`, before and after, if all of them are still:
    /// turning slower than [`REST_TURN`] and measuring, when fused, an acceleration within
    /// [`REST_PULL`] of one g, gravity's alone. A turn that reverses passes through a still
    /// sample; a rest lasts.
    #[must_use]
    pub fn rest_around(&self, k: usize) -> Option<std::ops::Range<usize>> {
        let still = |j: usize| {
            self.table.vector(self.gyro, j).length() < REST_TURN
                && self.fused.is_none_or(|(accel, _)| (self.table.vector(accel, j).length() - 1.0).abs() < REST_PULL)
        };
        let time = |j: usize| self.table.number(self.time, j, 0);
        let near = |j: &usize| (time(*j) - time(k)).abs() <= REST_FOR;
        let last = (k..self.table.rows).take_while(near).last()?;
        let first = (0..k).rev().take_while(near).last().unwrap_or(k);
        (first..=last).all(still).then_some(first..last + 1)
    }
}

/// An orientation integrated from samples, from a start.
pub struct Integration {
    source: Source,
    /// Every [`Integration::every`]-th orientation: `checkpoints[j]` after `j · every` steps.
    checkpoints: Vec<DQuat>,
    every: usize,
    /// The orientation after the last step.
    last: DQuat,
    /// The largest [`Moving::distance`] between neighbouring orientations, the start's
    /// included.
    max_step: f64,
    /// Bit `k` for the orientation after `k` steps: whether a recording draws it.
    drawn: FixedBitSet,
    /// The orientation last reached and after how many steps.
    cursor: Mutex<(usize, DQuat)>,
}

impl Integration {
    /// Steps through every sample of `source` from `start`, calling `each` with each step and
    /// the orientation after it.
    ///
    /// # Errors
    ///
    /// `each`'s; or, at the first step whose orientation is not finite or has no length,
    /// `not_finite` of the step and the orientation's length.
    pub fn run<E>(
        source: Source,
        start: DQuat,
        each: &mut dyn FnMut(usize, DQuat) -> Result<(), E>,
        not_finite: &dyn Fn(usize, f64) -> E,
    ) -> Result<Self, E> {
        let steps = source.steps();
        let every = steps.div_ceil(MAX_CHECKPOINTS).max(FEWEST_BETWEEN);
        let mut checkpoints = Vec::with_capacity(steps / every + 1);
        let mut drawn = FixedBitSet::with_capacity(steps + 1);
        let (mut q, mut max_step, mut shown) = (start, 0.0_f64, start);
        let mut here = source.sample(0);
        for k in 0..steps {
            if k % every == 0 {
                checkpoints.push(q);
            }
            let sample = source.sample(k + 1);
            let next = source.step_between(k, q, here, sample);
            here = sample;
            if !(next.is_finite() && next.length() > 0.0) {
                return Err(not_finite(k, next.length()));
            }
            max_step = max_step.max(DQuat::distance(q, next));
            if DQuat::distance(shown, next) > SHOWN_CHANGE || k + 1 == steps {
                drawn.insert(k + 1);
                shown = next;
            }
            q = next;
            each(k, q)?;
        }
        Ok(Self { source, checkpoints, every, last: q, max_step, drawn, cursor: Mutex::new((0, start)) })
    }

    /// What it steps through.
    #[must_use]
    pub fn source(&self) -> &Source {
        &self.source
    }

    /// How many steps it takes.
    #[must_use]
    pub fn steps(&self) -> usize {
        self.source.steps()
    }

    /// How many steps apart the orientations it keeps are.
    #[must_use]
    pub fn every(&self) -> usize {
        self.every
    }

    /// The orientation after the last step.
    #[must_use]
    pub fn last(&self) -> DQuat {
        self.last
    }

    /// The largest distance between neighbouring orientations, the start's included.
    #[must_use]
    pub fn max_step(&self) -> f64 {
        self.max_step
    }

    /// Whether a recording draws the orientation after `k` steps ([`Integration`]).
    #[must_use]
    pub fn drawn(&self, k: usize) -> bool {
        self.drawn.contains(k)
    }

    /// The orientation after `k` steps, `k` from 0 (the start) to [`Integration::steps`].
    #[must_use]
    pub fn after(&self, k: usize) -> DQuat {
        let k = k.min(self.steps());
        if k == self.steps() {
            return self.last;
        }
        let mut cursor = self.cursor.lock().unwrap_or_else(PoisonError::into_inner);
        let (mut n, mut q) = *cursor;
        let kept = k / self.every;
        // From the cursor if it is on the way, else from the orientation kept before `k`.
        if n > k || n < kept * self.every {
            (n, q) = (kept * self.every, self.checkpoints[kept]);
        }
        let q = self.source.walk(n, k, q);
        *cursor = (k, q);
        q
    }
}

impl std::fmt::Debug for Integration {
    /// Not the table's million cells.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Integration")
            .field("file", &self.source.table.file)
            .field("steps", &self.steps())
            .field("method", &self.source.method)
            .field("axes", &self.source.axes)
            .field("fused", &self.source.fused)
            .field("last", &self.last)
            .finish_non_exhaustive()
    }
}

impl PartialEq for Integration {
    /// The same steps from the same start; where the cursor is does not count.
    fn eq(&self, other: &Self) -> bool {
        self.source == other.source && self.checkpoints == other.checkpoints && self.last == other.last
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::data::{ColumnSpec, Unit};

    /// A table of `rows` samples a hundredth of a second apart, turning about a wandering axis
    /// at about 12°/s: a tenth of a degree a sample.
    fn table(rows: usize) -> Arc<Table> {
        let mut csv = String::from("t,gx,gy,gz,ax,ay,az\n");
        for k in 0..rows {
            let t = k as f64 * 0.01;
            csv.push_str(&format!(
                "{t:.2},{:.6},{:.6},{:.6},{:.5},{:.5},1\n",
                8.0 * (0.7 * t).sin(),
                5.0 * (1.3 * t).cos(),
                10.0,
                0.1 * t.sin(),
                0.1 * t.cos()
            ));
        }
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("log.csv");
        std::fs::write(&path, csv).unwrap();
        let spec = |name: &str, first, width, unit| ColumnSpec { name: name.into(), first, width, unit };
        let columns = [
            spec("time", 1, 1, Unit::Seconds),
            spec("gyro", 2, 3, Unit::DegreesPerSecond),
            spec("accel", 5, 3, Unit::G),
        ];
        Arc::new(crate::data::read(&path, "log.csv", &columns).unwrap())
    }

    #[test]
    fn every_orientation_is_the_one_the_run_reached_in_any_order() {
        let source = Source {
            table: table(1_000),
            gyro: 1,
            time: 0,
            fused: Some((2, 0.5)),
            axes: Axes::Body,
            method: Method::Exponential,
            parent: DQuat::from_rotation_x(0.3),
        };
        let start = DQuat::from_rotation_z(0.2);
        let mut reached = vec![start];
        let mut each = |k, q| {
            assert_eq!(k + 1, reached.len());
            reached.push(q);
            Ok(())
        };
        let integration = Integration::run::<usize>(source, start, &mut each, &|k, _| k).unwrap();
        assert_eq!(integration.steps(), 999);
        assert_eq!(integration.last(), reached[999]);
        // Forward, backward, and jumping about: each to the bit.
        for k in (0..=999).chain((0..=999).rev()).chain([500, 3, 998, 64, 63, 0, 999, 700]) {
            assert_eq!(integration.after(k), reached[k], "after {k} steps");
        }
        let largest = reached.windows(2).map(|w| DQuat::distance(w[0], w[1])).fold(0.0, f64::max);
        assert_eq!(integration.max_step(), largest);
        // Drawn: each sample that moved past the eye's threshold from the last drawn, and the last.
        let drawn: Vec<usize> = (0..=999).filter(|&k| integration.drawn(k)).collect();
        assert!(drawn.len() > 10 && drawn.len() < 999, "{} drawn", drawn.len());
        assert_eq!(drawn.last(), Some(&999));
        let mut shown = reached[0];
        for (k, q) in reached.iter().enumerate().skip(1) {
            let far = DQuat::distance(shown, *q);
            assert_eq!(integration.drawn(k), far > SHOWN_CHANGE || k == 999, "sample {k}");
            assert!(integration.drawn(k) || far <= SHOWN_CHANGE, "sample {k} is shown within the threshold");
            if integration.drawn(k) {
                shown = *q;
            }
        }
    }

    #[test]
    fn a_long_log_keeps_a_bounded_number_of_orientations() {
        let source = Source {
            table: table(300_000),
            gyro: 1,
            time: 0,
            fused: None,
            axes: Axes::World,
            method: Method::Renormalised,
            parent: DQuat::IDENTITY,
        };
        let integration = Integration::run::<usize>(source, DQuat::IDENTITY, &mut |_, _| Ok(()), &|k, _| k).unwrap();
        assert!(integration.checkpoints.len() <= MAX_CHECKPOINTS, "{}", integration.checkpoints.len());
        assert_eq!(integration.every(), 299_999_usize.div_ceil(MAX_CHECKPOINTS));
    }
}
