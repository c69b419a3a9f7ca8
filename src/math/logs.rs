//! The quaternion logarithm and what it gives: real powers `q^t` and rotation vectors.
//!
//! For a unit quaternion `q = cos(θ/2) + û sin(θ/2)`, `log q = û θ/2`, so that `exp(log q) = q`;
//! `q^t = exp(t log q)` turns by `t θ` about `û`; and the rotation vector is `θ û = 2 log q`, the
//! axis scaled by the angle, taken the short way (`θ` from 0 to π).

use glam::{DQuat, DVec3};

use super::exp;

/// `log q = ln|q| + v̂ acos(w/|q|)`, with `exp(log q) = q`. The principal value: the vector part's
/// length is from 0 to π. For a negative real `q` every direction would do; `i` is taken. The
/// angle is computed as `atan2(|v|, w)`, which equals `acos(w/|q|)` but keeps every digit of a
/// tiny angle, where `acos` near 1 loses half of them.
#[must_use]
pub fn log(q: DQuat) -> DQuat {
    let norm = q.length();
    let v = DVec3::new(q.x, q.y, q.z);
    let angle = v.length().atan2(q.w);
    let direction = if v.length() > 0.0 {
        v / v.length()
    } else if q.w < 0.0 {
        DVec3::X
    } else {
        DVec3::ZERO
    };
    let part = direction * angle;
    DQuat::from_xyzw(part.x, part.y, part.z, norm.ln())
}

/// `q^t = exp(t log q)`, for any real `t`: for a unit `q`, the turn by `t` times its angle about
/// its axis (the principal branch: a `q` with `w < 0` is taken the long way round).
#[must_use]
pub fn pow(q: DQuat, t: f64) -> DQuat {
    exp(log(q) * t)
}

/// The rotation vector of a rotation quaternion: its axis scaled by its angle, the short way,
/// `θ û` with `θ` from 0 to π, so that `from_rotvec(rotvec(q))` is `q` or `−q`.
#[must_use]
pub fn rotvec(q: DQuat) -> DVec3 {
    let q = if q.w < 0.0 { -q } else { q };
    let l = log(super::normalized(q));
    DVec3::new(l.x, l.y, l.z) * 2.0
}

/// The rotation quaternion of a rotation vector `θ û`: `exp(θ û / 2) = q(û, θ)`.
#[must_use]
pub fn from_rotvec(v: DVec3) -> DQuat {
    exp(super::pure(v / 2.0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::quat_from_axis_angle;

    #[test]
    fn log_undoes_exp_and_powers_scale_the_angle() {
        let q = quat_from_axis_angle(DVec3::new(1.0, -2.0, 0.5), 2.3).unwrap();
        assert!(exp(log(q)).abs_diff_eq(q, 1e-14));
        let half = pow(q, 0.5);
        assert!((half * half).abs_diff_eq(q, 1e-14));
        assert!(pow(q, 3.0).abs_diff_eq(q * q * q, 1e-13));
        let v = rotvec(q);
        assert!((v.length() - 2.3).abs() < 1e-14);
        assert!(from_rotvec(v).abs_diff_eq(q, 1e-14));
        assert!(rotvec(-q).abs_diff_eq(v, 1e-14), "the short way, whatever the sign");
        assert_eq!(log(DQuat::IDENTITY), DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0));
    }
}
