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
/// the third angle is set to 0. [`to_quat`] of the result is always `q` (up to sign).
#[must_use]
pub fn from_quat(order: Order, sequence: Sequence, q: DQuat) -> [f64; 3] {
    match order {
        Order::Intrinsic => intrinsic_from_matrix(sequence, DMat3::from_quat(super::normalized_or_identity(q))),
        Order::Extrinsic => {
            let [a, b, c] =
                intrinsic_from_matrix(sequence.reversed(), DMat3::from_quat(super::normalized_or_identity(q)));
            [c, b, a]
        }
    }
}

/// Below this, the middle angle's cosine (Tait–Bryan) or sine (proper Euler) counts as zero.
const LOCKED: f64 = 1e-9;

fn intrinsic_from_matrix(sequence: Sequence, r: DMat3) -> [f64; 3] {
    // r.col(c)[row] is the element in row `row`, column `c`.
    let at = |row: usize, col: usize| r.col(col)[row];
    let [i, j, last] = sequence.0;
    let k = 3 - i - j; // the axis that is neither i nor j
    // +1 if (i, j, k) is a cyclic order of (x, y, z), −1 otherwise.
    let parity = if (j + 3 - i) % 3 == 1 { 1.0 } else { -1.0 };
    let middle = if sequence.is_tait_bryan() {
        (parity * at(i, last)).clamp(-1.0, 1.0).asin()
    } else {
        at(i, i).clamp(-1.0, 1.0).acos()
    };
    let locked = if sequence.is_tait_bryan() { middle.cos().abs() < LOCKED } else { middle.sin().abs() < LOCKED };
    if locked {
        // Only the first and third turns combined are known: put all of it in the first.
        let first_only = r * DMat3::from_axis_angle(BODY_AXES[j], middle).transpose();
        let first = (parity * first_only.col(j)[k]).atan2(first_only.col(j)[j]);
        return [first, middle, 0.0];
    }
    if sequence.is_tait_bryan() {
        let first = (-parity * at(j, last)).atan2(at(last, last));
        let third = (-parity * at(i, j)).atan2(at(i, i));
        [first, middle, third]
    } else {
        let first = at(j, i).atan2(-parity * at(k, i));
        let third = at(i, j).atan2(parity * at(i, k));
        [first, middle, third]
    }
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
    fn gimbal_lock_keeps_the_orientation() {
        let sequence = Sequence::parse("zyx").unwrap();
        let q = to_quat(Order::Intrinsic, sequence, [0.4, std::f64::consts::FRAC_PI_2, 0.3]);
        let back = from_quat(Order::Intrinsic, sequence, q);
        assert_eq!(back[2], 0.0);
        assert!(crate::math::same_rotation(to_quat(Order::Intrinsic, sequence, back), q, 1e-9));
    }
}
