//! Euler angles (section 10 of the note): three turns about coordinate axes, in either of the
//! twelve sequences (six Tait–Bryan, `xyz` …, and six proper Euler, `zxz` …), about the world's
//! fixed axes (extrinsic) or the body's moving ones (intrinsic).
//!
//! Intrinsic `a₁ a₂ a₃` with angles `(θ₁, θ₂, θ₃)` is `q = q(a₁, θ₁) q(a₂, θ₂) q(a₃, θ₃)`: the
//! mapped-axis left products of the note collapse to these right products. Extrinsic is
//! `q = q(a₃, θ₃) q(a₂, θ₂) q(a₁, θ₁)`, so intrinsic `xyz` equals extrinsic `zyx` with each axis
//! keeping its angle.

use glam::{DMat3, DQuat, DVec3};

use super::BODY_AXES;

/// Fixed world axes or moving body axes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Order {
    /// About the world's axes.
    Extrinsic,
    /// About the body's axes.
    Intrinsic,
}

/// A sequence of three axes: indices 0, 1, 2 for x, y, z, with no axis twice in a row.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Sequence(pub [usize; 3]);

/// All twelve sequences: the six Tait–Bryan ones, then the six proper Euler ones.
pub const SEQUENCES: [&str; 12] = ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"];

impl Sequence {
    /// Reads `xyz`, `ZXZ`, … (case does not matter).
    #[must_use]
    pub fn parse(text: &str) -> Option<Self> {
        let axes: Vec<usize> = text.chars().map(|c| "xyz".find(c.to_ascii_lowercase())).collect::<Option<_>>()?;
        let [a, b, c] = axes.try_into().ok()?;
        (a != b && b != c).then_some(Self([a, b, c]))
    }

    /// Whether all three axes differ (Tait–Bryan) rather than the first and last being the same
    /// (proper Euler).
    #[must_use]
    pub fn is_tait_bryan(self) -> bool {
        self.0[0] != self.0[2]
    }

    fn reversed(self) -> Self {
        let [a, b, c] = self.0;
        Self([c, b, a])
    }
}

impl std::fmt::Display for Sequence {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.0.iter().try_for_each(|&axis| write!(f, "{}", ['x', 'y', 'z'][axis]))
    }
}

fn turn(axis: usize, angle: f64) -> DQuat {
    super::quat_from_axis_angle(BODY_AXES[axis], angle).expect("a basis axis has a direction")
}

/// The orientation reached by three turns of `sequence` by `angles`, in the order applied.
#[must_use]
pub fn to_quat(order: Order, sequence: Sequence, angles: [f64; 3]) -> DQuat {
    let [q1, q2, q3] = [0, 1, 2].map(|i| turn(sequence.0[i], angles[i]));
    match order {
        Order::Intrinsic => q1 * q2 * q3,
        Order::Extrinsic => q3 * q2 * q1,
    }
}

/// The same orientation as the rotation matrix `R₁ R₂ R₃` (intrinsic) or `R₃ R₂ R₁`
/// (extrinsic): a second way to compute [`to_quat`], for checks.
#[must_use]
pub fn to_matrix(order: Order, sequence: Sequence, angles: [f64; 3]) -> DMat3 {
    let [r1, r2, r3] = [0, 1, 2].map(|i| DMat3::from_axis_angle(BODY_AXES[sequence.0[i]], angles[i]));
    match order {
        Order::Intrinsic => r1 * r2 * r3,
        Order::Extrinsic => r3 * r2 * r1,
    }
}

/// Angles that give `q` in `sequence`: the middle one in `[−90°, 90°]` (Tait–Bryan) or
/// `[0°, 180°]` (proper Euler), the others in `(−180°, 180°]`.
///
/// At gimbal lock (middle angle ±90° for Tait–Bryan, 0° or 180° for proper Euler) the first and
/// third turns are about the same world axis, only their sum or difference is determined, and
/// the third angle is set to 0. [`to_quat`] of the result is always `q` (up to sign), to
/// rounding, at lock, near it and away from it.
#[must_use]
pub fn from_quat(order: Order, sequence: Sequence, q: DQuat) -> [f64; 3] {
    let r = DMat3::from_quat(super::normalized_or_identity(q));
    match order {
        Order::Intrinsic => intrinsic_from_matrix(sequence, r),
        Order::Extrinsic => {
            let [a, b, c] = intrinsic_from_matrix(sequence.reversed(), r);
            [c, b, a]
        }
    }
}

/// Below this, the middle angle's cosine (Tait–Bryan) or sine (proper Euler) counts as zero:
/// the lock. It is read off the matrix to rounding (about 1e-16), so only an exact lock, as
/// exact as the quaternion can say it, counts.
const LOCKED: f64 = 1e-12;

fn intrinsic_from_matrix(sequence: Sequence, r: DMat3) -> [f64; 3] {
    // r.col(c)[row] is the element in row `row`, column `c`.
    let at = |row: usize, col: usize| r.col(col)[row];
    let [i, j, last] = sequence.0;
    let k = 3 - i - j; // the axis that is neither i nor j
    // +1 if (i, j, k) is a cyclic order of (x, y, z), −1 otherwise.
    let parity = if (j + 3 - i) % 3 == 1 { 1.0 } else { -1.0 };
    // The middle angle from atan2 of its sine and its cosine, both read off row i: accurate
    // everywhere, where asin near ±1 (or acos near ±1) loses half the digits.
    let (middle, legs) = if sequence.is_tait_bryan() {
        let cos = at(i, i).hypot(at(i, j));
        ((parity * at(i, last)).atan2(cos), cos)
    } else {
        let sin = at(i, j).hypot(at(i, k));
        (sin.atan2(at(i, i)), sin)
    };
    let second = DMat3::from_axis_angle(BODY_AXES[j], middle);
    if legs < LOCKED {
        // Only the first and third turns combined are known: all of it goes to the first.
        return [angle_about(i, r * second.transpose()), middle, 0.0];
    }
    let first = if sequence.is_tait_bryan() {
        (-parity * at(j, last)).atan2(at(last, last))
    } else {
        at(j, i).atan2(-parity * at(k, i))
    };
    // The third turn is what the first two leave of the orientation: exact whatever rounding
    // the first took, so the three always give the orientation back.
    let rest = second.transpose() * DMat3::from_axis_angle(BODY_AXES[i], first).transpose() * r;
    [first, middle, angle_about(last, rest)]
}

/// The angle of `m`, a rotation about the basis axis `axis`.
fn angle_about(axis: usize, m: DMat3) -> f64 {
    let (b, c) = ((axis + 1) % 3, (axis + 2) % 3);
    // For a turn by θ about `axis`: cos θ at (b, b), sin θ at (c, b).
    m.col(b)[c].atan2(m.col(b)[b])
}

/// The world axis each turn of a sequence is about, given the state before it: for extrinsic
/// sequences the world axis itself, for intrinsic ones the body's axis mapped into the world.
#[must_use]
pub fn turn_axis(order: Order, axis: usize, world_from_body: DQuat) -> DVec3 {
    match order {
        Order::Extrinsic => BODY_AXES[axis],
        Order::Intrinsic => super::local_to_world(world_from_body, BODY_AXES[axis]),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sequences_parse() {
        assert_eq!(Sequence::parse("xyz"), Some(Sequence([0, 1, 2])));
        assert_eq!(Sequence::parse("ZXZ"), Some(Sequence([2, 0, 2])));
        assert_eq!(Sequence::parse("xxy"), None);
        assert_eq!(Sequence::parse("xy"), None);
        assert!(SEQUENCES.iter().all(|s| Sequence::parse(s).is_some()));
    }

    #[test]
    fn every_sequence_round_trips() {
        for text in SEQUENCES {
            let sequence = Sequence::parse(text).unwrap();
            for order in [Order::Intrinsic, Order::Extrinsic] {
                let angles = if sequence.is_tait_bryan() { [0.3, -0.7, 1.9] } else { [0.3, 0.7, -1.9] };
                let q = to_quat(order, sequence, angles);
                let back = from_quat(order, sequence, q);
                for (a, b) in angles.iter().zip(back) {
                    assert!((a - b).abs() < 1e-9, "{text} {order:?}: {angles:?} → {back:?}");
                }
            }
        }
    }

    #[test]
    fn every_sequence_round_trips_at_lock_near_it_and_away_from_it() {
        let lock = std::f64::consts::FRAC_PI_2;
        for text in SEQUENCES {
            let sequence = Sequence::parse(text).unwrap();
            let at_lock = if sequence.is_tait_bryan() { [lock, -lock] } else { [0.0, std::f64::consts::PI] };
            for order in [Order::Intrinsic, Order::Extrinsic] {
                for middle in at_lock.into_iter().flat_map(|m| [m, m + 1e-6, m - 1e-6, m + 1e-9, m + 0.3]) {
                    let angles = [-175.72f64.to_radians(), middle, -44.173f64.to_radians()];
                    let q = to_quat(order, sequence, angles);
                    let back = to_quat(order, sequence, from_quat(order, sequence, q));
                    assert!(crate::math::same_rotation(back, q, 1e-12), "{text} {order:?} {angles:?}: {q} → {back}");
                }
            }
        }
    }

    #[test]
    fn gimbal_lock_keeps_the_orientation() {
        let sequence = Sequence::parse("zyx").unwrap();
        let q = to_quat(Order::Intrinsic, sequence, [0.4, std::f64::consts::FRAC_PI_2, 0.3]);
        let back = from_quat(Order::Intrinsic, sequence, q);
        assert_eq!(back[2], 0.0);
        assert!(crate::math::same_rotation(to_quat(Order::Intrinsic, sequence, back), q, 1e-9));
    }
}
