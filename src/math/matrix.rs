//! Rotation matrices and quaternions, both ways, and what makes a matrix a rotation.

use glam::{DMat3, DQuat};

/// How far a matrix may be from a rotation, in `max |MᵀM − I|` and `|det M − 1|`, and still be
/// read as one.
pub const ROTATION_TOLERANCE: f64 = 1e-6;

/// How far `m` is from a rotation: `max |MᵀM − I|` (0 for orthonormal columns) and its
/// determinant (1 for a rotation, −1 for a reflection).
#[must_use]
pub fn rotation_errors(m: DMat3) -> (f64, f64) {
    let e = m.transpose() * m - DMat3::IDENTITY;
    (e.to_cols_array().iter().fold(0.0, |worst, x| x.abs().max(worst)), m.determinant())
}

/// The unit quaternion of a rotation matrix, by the robust branch (Shepperd's): whichever of
/// `w, x, y, z` is largest is found first, from the trace or a diagonal entry, and the others
/// divided by it, so that no division is by a number near zero. `w ≥ 0`.
///
/// `None` if `m` is not a rotation within [`ROTATION_TOLERANCE`].
#[must_use]
pub fn quat_from_matrix(m: DMat3) -> Option<DQuat> {
    let (orthogonality, det) = rotation_errors(m);
    if !(orthogonality <= ROTATION_TOLERANCE && (det - 1.0).abs() <= ROTATION_TOLERANCE) {
        return None;
    }
    // Entry (row, column), from 0.
    let e = |r: usize, c: usize| m.col(c)[r];
    let trace = e(0, 0) + e(1, 1) + e(2, 2);
    let candidates = [trace, e(0, 0), e(1, 1), e(2, 2)];
    let largest = (0..4).fold(0, |best, i| if candidates[i] > candidates[best] { i } else { best });
    let q = match largest {
        0 => {
            let s = (1.0 + trace).sqrt() * 2.0; // 4w
            DQuat::from_xyzw((e(2, 1) - e(1, 2)) / s, (e(0, 2) - e(2, 0)) / s, (e(1, 0) - e(0, 1)) / s, s / 4.0)
        }
        1 => {
            let s = (1.0 + e(0, 0) - e(1, 1) - e(2, 2)).sqrt() * 2.0; // 4x
            DQuat::from_xyzw(s / 4.0, (e(0, 1) + e(1, 0)) / s, (e(0, 2) + e(2, 0)) / s, (e(2, 1) - e(1, 2)) / s)
        }
        2 => {
            let s = (1.0 + e(1, 1) - e(0, 0) - e(2, 2)).sqrt() * 2.0; // 4y
            DQuat::from_xyzw((e(0, 1) + e(1, 0)) / s, s / 4.0, (e(1, 2) + e(2, 1)) / s, (e(0, 2) - e(2, 0)) / s)
        }
        _ => {
            let s = (1.0 + e(2, 2) - e(0, 0) - e(1, 1)).sqrt() * 2.0; // 4z
            DQuat::from_xyzw((e(0, 2) + e(2, 0)) / s, (e(1, 2) + e(2, 1)) / s, s / 4.0, (e(1, 0) - e(0, 1)) / s)
        }
    };
    let q = q.normalize();
    Some(if q.w < 0.0 { -q } else { q })
}

#[cfg(test)]
mod tests {
    use glam::DVec3;

    use super::*;
    use crate::math::quat_from_axis_angle;

    #[test]
    fn every_branch_gives_the_quaternion_back() {
        // Angles near 180° about each axis reach the x, y and z branches; small ones the trace.
        for (axis, angle) in [
            (DVec3::X, 3.1),
            (DVec3::Y, 3.0),
            (DVec3::Z, std::f64::consts::PI - 1e-3),
            (DVec3::new(1.0, 2.0, 3.0), 0.4),
        ] {
            let q = quat_from_axis_angle(axis, angle).unwrap();
            let back = quat_from_matrix(DMat3::from_quat(q)).unwrap();
            assert!(crate::math::same_rotation(back, q, 1e-12), "{axis} {angle}: {back:?} vs {q:?}");
            assert!(back.w >= 0.0);
        }
    }

    #[test]
    fn a_matrix_that_is_not_a_rotation_has_no_quaternion() {
        assert_eq!(quat_from_matrix(DMat3::from_diagonal(DVec3::new(1.0, 1.0, -1.0))), None, "a reflection");
        assert_eq!(quat_from_matrix(DMat3::from_diagonal(DVec3::splat(1.1))), None, "a stretch");
        assert_eq!(quat_from_matrix(DMat3::IDENTITY), Some(DQuat::IDENTITY));
    }
}
