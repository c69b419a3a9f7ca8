//! Poses: an orientation and a position together, `(q, p)`, the placement of a frame in its
//! parent's coordinates. They compose as a robot arm's links do, `(q₁, p₁)(q₂, p₂) =
//! (q₁ q₂, p₁ + q₁ p₂ q₁⁻¹)`: the second pose, given in the first's coordinates, carried into
//! the coordinates the first is given in.

use glam::{DQuat, DVec3};

use super::{inverse, sandwich};

/// An orientation and a position: where a frame is, and how it is turned, in its parent's
/// coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    /// The orientation, `parent_from_frame`.
    pub q: DQuat,
    /// The position of the frame's origin, in the parent's coordinates.
    pub p: DVec3,
}

impl Pose {
    /// The pose of a frame lined up with its parent, at its origin.
    pub const IDENTITY: Self = Self { q: DQuat::IDENTITY, p: DVec3::ZERO };

    /// `self · other`: `other`, given in `self`'s coordinates, in the coordinates `self` is given
    /// in: `(q₁ q₂, p₁ + q₁ p₂ q₁⁻¹)`.
    #[must_use]
    pub fn then(self, other: Self) -> Self {
        Self { q: self.q * other.q, p: self.p + sandwich(self.q, other.p) }
    }

    /// The pose that undoes this one: `(q⁻¹, −q⁻¹ p q)`, so that `pose · pose⁻¹` is the
    /// identity.
    #[must_use]
    pub fn inverse(self) -> Self {
        let q = inverse(self.q);
        Self { q, p: -sandwich(q, self.p) }
    }

    /// Where a point given in the frame's coordinates is in the parent's: `q x q⁻¹ + p`.
    #[must_use]
    pub fn carry(self, x: DVec3) -> DVec3 {
        sandwich(self.q, x) + self.p
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::quat_from_axis_angle;

    #[test]
    fn composing_carries_the_second_into_the_first() {
        let turn = Pose { q: quat_from_axis_angle(DVec3::Z, std::f64::consts::FRAC_PI_2).unwrap(), p: DVec3::X };
        let arm = Pose { q: DQuat::IDENTITY, p: DVec3::X };
        let tip = turn.then(arm);
        assert!(tip.p.abs_diff_eq(DVec3::new(1.0, 1.0, 0.0), 1e-12), "{tip:?}");
        assert!(tip.carry(DVec3::ZERO).abs_diff_eq(turn.carry(arm.carry(DVec3::ZERO)), 1e-12));
        let back = tip.then(tip.inverse());
        assert!(back.p.length() < 1e-12 && back.q.abs_diff_eq(DQuat::IDENTITY, 1e-12), "{back:?}");
    }
}
