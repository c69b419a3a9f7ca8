//! How a frame or a vector changes over ticks: set at some, moving through others. A motion is
//! kept as the curve it follows, not as a sample per tick, and evaluated at whatever tick an
//! output asks for: a track of a million animation frames takes no more memory than one of ten.
//!
//! A motion over the ticks `start + 1 ..= end` is `curve.at(t)` at `t = (tick − start) /
//! (end − start)`, and exactly its `last` value at `end`, so that rounding in the curve never
//! shows in the state it ends in.

use glam::{DQuat, DVec3};

use crate::math::{self, euler};

pub use super::moving::{Moving, SHOWN_CHANGE};

/// The angle between two quaternions as points of the 4D sphere, the short way: the arc a SLERP
/// between them follows.
fn arc(a: DQuat, b: DQuat) -> f64 {
    crate::math::rotation_angle_between(a, b) / 2.0
}

/// Which of `len` values, from 1, one a tick, stands at `t` of a motion over them.
fn sample_index(t: f64, len: usize) -> usize {
    #[expect(clippy::cast_possible_truncation, clippy::cast_sign_loss, reason = "clamped to 1..=len")]
    let k = ((t * len as f64).round() as usize).clamp(1, len);
    k
}

/// The curves an orientation follows.
#[derive(Debug, Clone, PartialEq)]
pub enum Turn {
    /// A turn about a world axis, `q(â, θ t) start`: a global or local rotation, one turn of an
    /// Euler sequence.
    About {
        /// Where it starts.
        start: DQuat,
        /// The axis, in world coordinates.
        axis: DVec3,
        /// The whole angle, in radians.
        angle: f64,
    },
    /// By a quaternion, `slerp(1, g, t) start`, or on the right, `start slerp(1, g, t)`.
    By {
        /// Where it starts.
        start: DQuat,
        /// The quaternion turned by.
        g: DQuat,
        /// Whether it multiplies on the right.
        right: bool,
    },
    /// SLERP to a goal, the short way or the long way.
    Slerp {
        /// Where it starts.
        start: DQuat,
        /// The goal.
        goal: DQuat,
        /// Whether the long way round.
        long: bool,
    },
    /// NLERP towards `end`.
    Nlerp {
        /// Where it starts.
        start: DQuat,
        /// Where it heads.
        end: DQuat,
    },
    /// LERP towards `end`, not normalised.
    Lerp {
        /// Where it starts.
        start: DQuat,
        /// Where it heads.
        end: DQuat,
    },
    /// Linear in the intrinsic Euler angles of `sequence`.
    EulerAngles {
        /// The sequence.
        sequence: euler::Sequence,
        /// The angles it starts at.
        from: [f64; 3],
        /// The angles it ends at.
        to: [f64; 3],
    },
    /// Computed elsewhere, one value per tick (a drift): `values[k]` at the `k + 1`-th tick.
    Samples(Vec<DQuat>),
    /// Integrated from a table's samples, one step a tick: after `k` steps at the `k`-th.
    Integrated(std::sync::Arc<super::integration::Integration>),
}

impl Moving for DQuat {
    type Curve = Turn;

    fn at(curve: &Turn, t: f64) -> DQuat {
        match curve {
            Turn::About { start, axis, angle } => math::rotate_global(*start, *axis, angle * t).unwrap_or(*start),
            Turn::By { start, g, right: false } => math::slerp(DQuat::IDENTITY, *g, t) * *start,
            Turn::By { start, g, right: true } => *start * math::slerp(DQuat::IDENTITY, *g, t),
            Turn::Slerp { start, goal, long: false } => math::slerp(*start, *goal, t),
            Turn::Slerp { start, goal, long: true } => math::slerp_long(*start, *goal, t),
            Turn::Nlerp { start, end } => math::nlerp(*start, *end, t),
            Turn::Lerp { start, end } => math::lerp(*start, *end, t),
            Turn::EulerAngles { sequence, from, to } => {
                let angles = [0, 1, 2].map(|i| from[i] + t * (to[i] - from[i]));
                euler::to_quat(euler::Order::Intrinsic, *sequence, angles)
            }
            Turn::Samples(values) => values[sample_index(t, values.len()) - 1],
            Turn::Integrated(integration) => integration.after(sample_index(t, integration.steps())),
        }
    }

    /// Turning by a small angle θ moves a unit axis's tip by about θ, and the quaternion by about
    /// θ / 2 (`|Δq| = 2 sin(θ/4)`); a change of norm (plain LERP) counts as it shows in the plots.
    fn distance(a: DQuat, b: DQuat) -> f64 {
        2.0 * (a - b).length()
    }

    fn drawn(curve: &Turn, k: u64) -> Option<bool> {
        match curve {
            Turn::Integrated(integration) => Some(usize::try_from(k).is_ok_and(|k| integration.drawn(k))),
            _ => None,
        }
    }

    /// Turning by δ moves a quaternion by at most δ/2 times its length (its chord is shorter
    /// than its arc); a point moving along a straight line in 4D moves by its share of the line.
    fn max_step(curve: &Turn, ticks: u64, from: DQuat) -> f64 {
        let n = ticks as f64;
        let turned = |angle: f64, start: DQuat| angle.abs() * start.length().max(1.0) / n;
        match curve {
            Turn::About { start, angle, .. } => turned(*angle, *start),
            Turn::By { start, g, .. } => turned(math::rotation_angle_between(DQuat::IDENTITY, *g), *start),
            // Along the 4D sphere by its arc, or by the rest of the half circle the long way.
            Turn::Slerp { start, goal, long } => {
                let short = arc(*start, *goal);
                let way = if *long { std::f64::consts::PI - short } else { short };
                2.0 * way / n
            }
            Turn::Lerp { start, end } => 2.0 * (*end - *start).length() / n,
            // Normalising stretches the line's steps by at most one over its nearest approach to 0.
            Turn::Nlerp { start, end } => {
                let d = *end - *start;
                let nearest = (-start.dot(d) / d.length_squared()).clamp(0.0, 1.0);
                2.0 * d.length() / n / (*start + d * nearest).length()
            }
            // Each elementary turn adds at most its own rate to the body's.
            Turn::EulerAngles { from, to, .. } => (0..3).map(|i| (to[i] - from[i]).abs()).sum::<f64>() / n,
            Turn::Integrated(integration) => integration.max_step(),
            Turn::Samples(values) => std::iter::once(from)
                .chain(values.iter().copied())
                .zip(values.iter().copied())
                .map(|(a, b)| DQuat::distance(a, b))
                .fold(0.0, f64::max),
        }
    }
}

/// The curves a vector follows.
#[derive(Debug, Clone, PartialEq)]
pub enum Movement {
    /// Turned about an axis by the Rodrigues formula.
    Rodrigues {
        /// Where it starts.
        start: DVec3,
        /// The unit axis.
        axis: DVec3,
        /// The whole angle, in radians.
        angle: f64,
    },
    /// Turned by a quaternion, `slerp(1, g, t) v slerp(1, g, t)⁻¹`.
    By {
        /// Where it starts.
        start: DVec3,
        /// The quaternion.
        g: DQuat,
    },
    /// Along a straight line to `end`, at constant speed: a frame's origin moved.
    Line {
        /// Where it starts.
        start: DVec3,
        /// Where it ends.
        end: DVec3,
    },
    /// A point of the plane multiplied by `r exp(iφ)`, gradually: turned by `φ t`, scaled by `rᵗ`.
    Complex {
        /// Where it starts.
        start: DVec3,
        /// The length of the complex number.
        r: f64,
        /// Its angle.
        phi: f64,
    },
}

impl Moving for DVec3 {
    type Curve = Movement;

    fn at(curve: &Movement, t: f64) -> DVec3 {
        match curve {
            Movement::Rodrigues { start, axis, angle } => math::rodrigues(*axis, angle * t, *start),
            Movement::By { start, g } => math::sandwich(math::slerp(DQuat::IDENTITY, *g, t), *start),
            Movement::Line { start, end } => start.lerp(*end, t),
            Movement::Complex { start, r, phi } => {
                let (scale, turn) = (r.powf(t), phi * t);
                let (sin, cos) = turn.sin_cos();
                DVec3::new(scale * (cos * start.x - sin * start.y), scale * (sin * start.x + cos * start.y), 0.0)
            }
        }
    }

    /// How far the tip moves, relative to the vector's length when it is longer than 1: a long
    /// arrow is seen from farther away.
    fn distance(a: DVec3, b: DVec3) -> f64 {
        (a - b).length() / a.length().max(b.length()).max(1.0)
    }

    /// A tip turned by δ moves by at most δ times the vector's length; one also scaled by `rᵗ`
    /// moves at most as fast as `|ln r| + |φ|` at its longest, against its shortest length.
    fn max_step(curve: &Movement, ticks: u64, _: DVec3) -> f64 {
        let n = ticks as f64;
        let turned = |angle: f64, start: DVec3| angle.abs() * start.length() / start.length().max(1.0) / n;
        match curve {
            Movement::Rodrigues { start, angle, .. } => turned(*angle, *start),
            Movement::By { start, g } => turned(math::rotation_angle_between(DQuat::IDENTITY, *g), *start),
            Movement::Line { start, end } => {
                // The step's length is fixed; it is divided by the length of the point nearest
                // the origin, which may lie between the ends.
                let along = *end - *start;
                let t = if along == DVec3::ZERO {
                    0.0
                } else {
                    (-start.dot(along) / along.length_squared()).clamp(0.0, 1.0)
                };
                along.length() / (*start + along * t).length().max(1.0) / n
            }
            Movement::Complex { start, r, phi } => {
                let length = start.length();
                let rate = r.ln().abs() + phi.abs();
                rate * r.max(1.0) * length / (r.min(1.0) * length).max(1.0) / n
            }
        }
    }
}

/// One part of a track.
#[derive(Debug, Clone, PartialEq)]
pub enum Segment<T: Moving> {
    /// Set at a tick: defined there, or changed at once.
    Set {
        /// When.
        tick: u64,
        /// To what.
        value: T,
    },
    /// Moving through the ticks `start + 1 ..= end`.
    Motion {
        /// The tick before the first it moves at.
        start: u64,
        /// The last tick it moves at.
        end: u64,
        /// The curve it follows.
        curve: T::Curve,
        /// Its exact value at `end`.
        last: T,
        /// At most how far it moves from one tick to the next ([`Moving::max_step`]).
        max_step: f64,
    },
}

impl<T: Moving> Segment<T> {
    /// The first tick it has a value at.
    #[must_use]
    pub fn first_tick(&self) -> u64 {
        match self {
            Self::Set { tick, .. } => *tick,
            Self::Motion { start, .. } => start + 1,
        }
    }

    /// The last tick it has a value at.
    #[must_use]
    pub fn last_tick(&self) -> u64 {
        match self {
            Self::Set { tick, .. } => *tick,
            Self::Motion { end, .. } => *end,
        }
    }

    /// Its value at `tick`, which it must cover.
    #[must_use]
    pub fn at(&self, tick: u64) -> T {
        match self {
            Self::Set { value, .. } => *value,
            Self::Motion { end, last, .. } if tick >= *end => *last,
            Self::Motion { start, end, curve, .. } => T::at(curve, (tick - start) as f64 / (end - start) as f64),
        }
    }
}

/// A value over ticks, from its definition on.
#[derive(Debug, Clone, PartialEq)]
pub struct Track<T: Moving> {
    segments: Vec<Segment<T>>,
}

impl<T: Moving> Track<T> {
    /// A track defined at `tick` with `value`.
    #[must_use]
    pub fn new(tick: u64, value: T) -> Self {
        Self { segments: vec![Segment::Set { tick, value }] }
    }

    /// Its parts, in tick order.
    #[must_use]
    pub fn segments(&self) -> &[Segment<T>] {
        &self.segments
    }

    /// The tick it is defined at.
    #[must_use]
    pub fn first_tick(&self) -> u64 {
        self.segments[0].first_tick()
    }

    /// The last tick it changes at.
    #[must_use]
    pub fn last_tick(&self) -> u64 {
        self.segments.last().map_or(0, Segment::last_tick)
    }

    /// Its value now: at its last tick.
    #[must_use]
    pub fn last(&self) -> T {
        let last = self.segments.last().expect("a track has its definition");
        last.at(last.last_tick())
    }

    /// Its value at `tick`: the latest at or before it; `None` before it is defined.
    #[must_use]
    pub fn at(&self, tick: u64) -> Option<T> {
        let after = self.segments.partition_point(|s| s.first_tick() <= tick);
        let segment = self.segments.get(after.checked_sub(1)?)?;
        Some(segment.at(tick.min(segment.last_tick())))
    }

    /// Moves it along `curve` through `start + 1 ..= end`, ending exactly at `last`.
    pub fn push_motion(&mut self, start: u64, end: u64, curve: T::Curve, last: T) {
        let max_step = T::max_step(&curve, end - start, self.last());
        self.segments.push(Segment::Motion { start, end, curve, last, max_step });
    }

    /// Whether it changes at any tick of `ticks`.
    #[must_use]
    pub fn changes_in(&self, ticks: &std::ops::Range<u64>) -> bool {
        self.segments.iter().any(|s| s.first_tick() < ticks.end && s.last_tick() >= ticks.start)
    }

    /// The track up to, not including, `end`: what a recording cut there shows of it.
    pub fn truncate(&mut self, end: u64) {
        self.segments.retain(|s| s.first_tick() < end);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The largest distance between neighbouring ticks of a motion, found by visiting them all.
    fn largest_step<T: Moving>(curve: &T::Curve, ticks: u64, from: T, last: T) -> f64 {
        let mut track = Track::new(0, from);
        track.push_motion(0, ticks, curve.clone(), last);
        (0..ticks).map(|k| T::distance(track.at(k).unwrap(), track.at(k + 1).unwrap())).fold(0.0, f64::max)
    }

    #[test]
    fn max_step_bounds_every_step_of_every_curve() {
        let q = |axis: DVec3, angle: f64| math::quat_from_axis_angle(axis, angle).unwrap();
        let start = q(DVec3::new(1.0, 2.0, 3.0), 0.7);
        let goal = q(DVec3::new(-2.0, 0.5, 1.0), 2.9);
        let seq = euler::Sequence::parse("zyx").unwrap();
        let turns = [
            Turn::About { start, axis: DVec3::new(0.0, 0.6, 0.8), angle: 4.0 },
            Turn::By { start, g: goal, right: true },
            Turn::Slerp { start, goal, long: false },
            Turn::Slerp { start, goal, long: true },
            Turn::Nlerp { start, end: math::nearer(start, goal) },
            Turn::Lerp { start, end: -math::nearer(start, goal) },
            Turn::EulerAngles { sequence: seq, from: [0.1, -1.2, 2.0], to: [3.0, 1.4, -2.5] },
            Turn::Samples((1..=40).map(|k| q(DVec3::Z, f64::from(k) * 0.05)).collect()),
        ];
        for turn in turns {
            let ticks = if let Turn::Samples(values) = &turn { values.len() as u64 } else { 40 };
            // A motion starts where its curve does (the statements see to it).
            let from = if let Turn::Samples(_) = &turn { start } else { DQuat::at(&turn, 0.0) };
            let last = DQuat::at(&turn, 1.0);
            let bound = DQuat::max_step(&turn, ticks, from);
            let found = largest_step(&turn, ticks, from, last);
            assert!(found <= bound * (1.0 + 1e-9), "{turn:?}: a step of {found}, over the bound {bound}");
            assert!(bound < 8.0 * found, "{turn:?}: the bound {bound} is far above the largest step {found}");
        }
        let v = DVec3::new(0.3, -2.0, 0.0);
        let movements = [
            Movement::Rodrigues { start: v, axis: DVec3::X, angle: -3.0 },
            Movement::By { start: v, g: goal },
            Movement::Complex { start: v, r: 2.5, phi: 1.2 },
            Movement::Complex { start: v, r: 0.2, phi: -0.4 },
            Movement::Line { start: v, end: DVec3::new(2.0, 1.0, -3.0) },
        ];
        for movement in movements {
            let last = DVec3::at(&movement, 1.0);
            let bound = DVec3::max_step(&movement, 40, v);
            let found = largest_step(&movement, 40, v, last);
            assert!(found <= bound * (1.0 + 1e-9), "{movement:?}: a step of {found}, over the bound {bound}");
            assert!(bound < 8.0 * found, "{movement:?}: the bound {bound} is far above the largest step {found}");
        }
    }

    #[test]
    fn a_motion_is_its_curve_between_and_exact_at_its_end() {
        let q = math::quat_from_axis_angle(DVec3::Z, 1.0).unwrap();
        let mut track = Track::new(0, DQuat::IDENTITY);
        track.push_motion(0, 10, Turn::About { start: DQuat::IDENTITY, axis: DVec3::Z, angle: 1.0 }, q);
        assert_eq!(track.at(0), Some(DQuat::IDENTITY));
        let at5 = track.at(5).unwrap();
        assert!(math::same_rotation(at5, math::quat_from_axis_angle(DVec3::Z, 0.5).unwrap(), 1e-15));
        assert_eq!(track.at(10), Some(q));
        assert_eq!(track.at(99), Some(q));
        assert_eq!(track.last(), q);
        assert!(track.changes_in(&(3..4)) && !track.changes_in(&(11..20)));
    }
}
