//! Rotation math, under the names the course uses.
//!
//! Everything here is plain glam in `f64` and knows nothing of lessons or of Rerun.
//!
//! Conventions, as in the note:
//!
//! * A quaternion is `q = w + x i + y j + z k`, written scalar first as `(w, x, y, z)`.
//!   (glam stores it as `x, y, z, w`; only printing code converts.)
//! * A rotation state `world_from_body` maps a vector given in the body's own axes to the world:
//!   `(0, v_world) = q (0, v_body) q⁻¹`.
//! * Applying `g` after `q` is the left product `g q`: every rotation about a *global* axis
//!   multiplies on the left. A rotation about one of the body's *local* axes is done by mapping
//!   that axis into the world and multiplying on the left as well (section 11 of the note).
//! * The frame is right handed; angles are in radians.

use glam::{DQuat, DVec3};

pub mod drift;
pub mod euler;
pub mod logs;
pub mod matrix;
pub mod mean;
pub mod pose;
pub mod symbolic;

/// Below this length a rotation axis has no direction.
pub const MIN_AXIS_LENGTH: f64 = 1e-12;

/// Why an axis cannot be used for a rotation.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum AxisError {
    /// The axis is the zero vector (or too short to have a direction).
    #[error("the rotation axis has no direction: its length is {}", if *.length == 0.0 { "0".to_owned() } else { format!("{:.1e}", .length) })]
    Zero {
        /// The axis' length.
        length: f64,
    },
    /// The axis has a NaN or infinite component.
    #[error("the rotation axis is not finite")]
    NotFinite,
}

/// Returns the unit vector along `axis`.
///
/// # Errors
///
/// [`AxisError`] if `axis` is shorter than [`MIN_AXIS_LENGTH`] or not finite.
pub fn unit_axis(axis: DVec3) -> Result<DVec3, AxisError> {
    if !axis.is_finite() {
        return Err(AxisError::NotFinite);
    }
    let length = axis.length();
    if length < MIN_AXIS_LENGTH {
        return Err(AxisError::Zero { length });
    }
    // Scaled by the largest component first, so that (1, 2, 1e308) has a direction too, rather
    // than a length that overflows to infinity.
    let scaled = axis / axis.abs().max_element();
    Ok(scaled / scaled.length())
}

/// The quaternion that turns vectors by `angle` radians about `axis`, right-handed:
/// `q(û, θ) = cos θ/2 + û sin θ/2` with `û = axis / |axis|`.
///
/// The half angle is what makes the sandwich turn by the whole angle: [`sandwich`] with `q(û, θ)`
/// rotates by θ (section 5 of the note). It satisfies `q(û, θ) q(û, φ) = q(û, θ + φ)`.
///
/// # Errors
///
/// [`AxisError`] if the axis has no direction (see [`unit_axis`]).
pub fn quat_from_axis_angle(axis: DVec3, angle: f64) -> Result<DQuat, AxisError> {
    let u = unit_axis(axis)?;
    let (sin, cos) = (angle / 2.0).sin_cos();
    Ok(DQuat::from_xyzw(u.x * sin, u.y * sin, u.z * sin, cos))
}

/// The pure quaternion `(0, v)`.
#[must_use]
pub fn pure(v: DVec3) -> DQuat {
    DQuat::from_xyzw(v.x, v.y, v.z, 0.0)
}

/// The Hamilton product `a b`, FOILed with `i² = j² = k² = ijk = −1`.
///
/// glam's `*` on quaternions is this product; the function is here to name it.
#[must_use]
pub fn hamilton(a: DQuat, b: DQuat) -> DQuat {
    a * b
}

/// The inverse `q⁻¹ = q* / |q|²` (for a unit quaternion, its conjugate). Infinite for `q = 0`.
///
/// (glam's `DQuat::inverse` is the conjugate, correct only for unit quaternions.)
#[must_use]
pub fn inverse(q: DQuat) -> DQuat {
    q.conjugate() * (1.0 / q.length_squared())
}

/// `q / |q|`, without glam's debug assertion: NaN for `q = 0`, which callers check for.
#[must_use]
pub fn normalized(q: DQuat) -> DQuat {
    q * (1.0 / q.length())
}

/// `q / |q|`, or the identity when `q` has no length to divide by: for drawing only.
#[must_use]
pub fn normalized_or_identity(q: DQuat) -> DQuat {
    let n = normalized(q);
    if n.is_finite() { n } else { DQuat::IDENTITY }
}

/// The sandwich `q (0, v) q⁻¹`, returning the vector part.
///
/// For a unit `q = cos α + û sin α` this is `v` turned by `2α` about `û`: the Rodrigues formula
/// `v cos 2α + (û × v) sin 2α + û (û · v)(1 − cos 2α)` (see [`rodrigues`]). It preserves
/// lengths, `|q v q⁻¹| = |v|`, and `q` and `−q` give the same result.
///
/// `q` need not be unit: the inverse `q* / |q|²` is used, so any nonzero `q` rotates.
#[must_use]
pub fn sandwich(q: DQuat, v: DVec3) -> DVec3 {
    let product = q * pure(v) * inverse(q);
    DVec3::new(product.x, product.y, product.z)
}

/// The quaternion exponential, `e^(w + v) = e^w (cos|v| + v̂ sin|v|)`.
///
/// For a unit pure quaternion `û` and a real `θ` it is the note's Euler formula (section 4.2),
/// `e^(ûθ) = cos θ + û sin θ`, and so `exp(û θ/2) = q(û, θ)`.
#[must_use]
pub fn exp(q: DQuat) -> DQuat {
    let v = DVec3::new(q.x, q.y, q.z);
    let angle = v.length();
    let scale = q.w.exp();
    let direction = if angle > 0.0 { v / angle } else { DVec3::ZERO };
    let (sin, cos) = angle.sin_cos();
    DQuat::from_xyzw(direction.x * sin, direction.y * sin, direction.z * sin, cos) * scale
}

/// The Rodrigues formula: `v` turned by `angle` radians about the unit vector `u`,
/// `v cos θ + (u × v) sin θ + u (u · v)(1 − cos θ)`.
///
/// This is the formula that [`sandwich`] reproduces; it is computed here without quaternions.
#[must_use]
pub fn rodrigues(u: DVec3, angle: f64, v: DVec3) -> DVec3 {
    let (sin, cos) = angle.sin_cos();
    v * cos + u.cross(v) * sin + u * u.dot(v) * (1.0 - cos)
}

/// Maps a vector given in the body's axes into the world: `Im(q (0, v_body) q⁻¹)`.
///
/// This is [`sandwich`] under the name section 7 of the note gives it.
#[must_use]
pub fn local_to_world(world_from_body: DQuat, v_in_body: DVec3) -> DVec3 {
    sandwich(world_from_body, v_in_body)
}

/// Rotates a state about a *global* axis: `q ← q(â, θ) q`.
///
/// # Errors
///
/// [`AxisError`] if the axis has no direction.
pub fn rotate_global(world_from_body: DQuat, axis_in_world: DVec3, angle: f64) -> Result<DQuat, AxisError> {
    Ok(quat_from_axis_angle(axis_in_world, angle)? * world_from_body)
}

/// Rotates a state about one of its own *local* axes the way the note teaches it (section 11):
/// map the axis into the world, `â_world = Im(q (0, â_local) q⁻¹)`, then left-multiply,
/// `q ← q(â_world, θ) q`.
///
/// It equals [`rotate_local_right`], the side note's shortcut: `q(q a q⁻¹, θ) = q q(a, θ) q⁻¹`,
/// so `q(â_world, θ) q = q q(â_local, θ)`.
///
/// # Errors
///
/// [`AxisError`] if the axis has no direction.
pub fn rotate_local(world_from_body: DQuat, axis_in_body: DVec3, angle: f64) -> Result<DQuat, AxisError> {
    let axis_in_world = local_to_world(world_from_body, axis_in_body);
    rotate_global(world_from_body, axis_in_world, angle)
}

/// The angle a state is turned about one of its own axes: the twist θ of the swing–twist
/// decomposition `q = s · q(â, θ)`, in which the swing `s` turns about an axis across `â`.
/// Turning about the local axis by δ (by [`rotate_local`]) adds δ to it and leaves the swing
/// as it was: a joint's angle. In `(−180°, 180°]`; `None` if the axis has no direction, or the
/// swing is a half turn, which leaves the twist undefined.
#[must_use]
pub fn twist_angle(q: DQuat, axis_in_body: DVec3) -> Option<f64> {
    let axis = unit_axis(axis_in_body).ok()?;
    let along = DVec3::new(q.x, q.y, q.z).dot(axis);
    if along.hypot(q.w) < 1e-9 {
        return None;
    }
    let theta = 2.0 * along.atan2(q.w);
    // q and −q are one rotation: fold the twist into one turn.
    Some(if theta > std::f64::consts::PI {
        theta - std::f64::consts::TAU
    } else if theta <= -std::f64::consts::PI {
        theta + std::f64::consts::TAU
    } else {
        theta
    })
}

/// Rotates a state about one of its local axes by right multiplication with the naive local
/// quaternion, `q ← q q(â_local, θ)` (section 8.3 of the note). Same result as [`rotate_local`].
///
/// # Errors
///
/// [`AxisError`] if the axis has no direction.
pub fn rotate_local_right(world_from_body: DQuat, axis_in_body: DVec3, angle: f64) -> Result<DQuat, AxisError> {
    Ok(world_from_body * quat_from_axis_angle(axis_in_body, angle)?)
}

/// The angle in radians between two vectors, in `[0, π]`: `atan2(|a × b|, a · b)`, which keeps
/// every digit of a tiny angle, where `acos` of the normalised dot product (as glam's
/// `angle_between` computes it) loses half of them: `acos` of `cos 1e-9` is 0. 0 if either has no
/// length.
#[must_use]
pub fn angle_between(a: DVec3, b: DVec3) -> f64 {
    a.cross(b).length().atan2(a.dot(b))
}

/// The angle in radians of the rotation that takes orientation `a` to orientation `b`,
/// in `[0, π]`: the length of the shortest arc between them. `q` and `−q` count as one.
///
/// Computed as `4 atan2(|a − b|, |a + b|)` (with the sign of `b` chosen so `a · b ≥ 0`), which
/// stays accurate for tiny angles where `2 acos(a · b)` rounds to zero, and tolerates inputs a
/// rounding error away from unit length.
#[must_use]
pub fn rotation_angle_between(a: DQuat, b: DQuat) -> f64 {
    let (a, b) = (normalized(a), normalized(nearer(a, b)));
    4.0 * (a - b).length().atan2((a + b).length())
}

/// The axis and angle of the rotation `q` stands for, the short way: the angle is in `[0, π]`,
/// the same as [`rotation_angle_between`] the identity and `q`, and the axis is the one it turns
/// about, so `quat_from_axis_angle(axis, angle)` is `q` or `−q` (the same rotation). For
/// `w < 0` that is the axis of `−q`. `None` for the identity, which turns about every axis.
///
/// Computed as `2 atan2(|v|, |w|)`, accurate for tiny and for half-turn angles alike. `q` need
/// not be exactly unit.
#[must_use]
pub fn axis_angle(q: DQuat) -> Option<(DVec3, f64)> {
    let q = nearer(DQuat::IDENTITY, q);
    let v = DVec3::new(q.x, q.y, q.z);
    let length = v.length();
    (length > 0.0 && length.is_finite()).then(|| (v / length, 2.0 * length.atan2(q.w)))
}

/// Spherical linear interpolation from `start` (`t = 0`) to `end` (`t = 1`) along the shortest
/// arc: if `start · end < 0` it heads for `−end`, which is the same rotation.
///
/// `slerp(a, b, t) = (sin((1 − t) Ω) a + sin(t Ω) b) / sin Ω`, with `cos Ω = a · b`. The result
/// stays unit and turns at a constant angular speed: the rotation angle between `start` and the
/// result is `t` times the angle between `start` and `end`. Both inputs must be unit.
#[must_use]
pub fn slerp(start: DQuat, end: DQuat, t: f64) -> DQuat {
    let (end, dot) = if start.dot(end) < 0.0 { (-end, -start.dot(end)) } else { (end, start.dot(end)) };
    slerp_unflipped(start, end, dot, t)
}

/// Like [`slerp`] but along the *long* way round: it heads for whichever of `end` and `−end` is
/// farther, so the body turns through `2π` minus the short angle.
#[must_use]
pub fn slerp_long(start: DQuat, end: DQuat, t: f64) -> DQuat {
    let (end, dot) = if start.dot(end) >= 0.0 { (-end, -start.dot(end)) } else { (end, start.dot(end)) };
    slerp_unflipped(start, end, dot, t)
}

fn slerp_unflipped(start: DQuat, end: DQuat, dot: f64, t: f64) -> DQuat {
    let omega = dot.clamp(-1.0, 1.0).acos();
    let sin_omega = omega.sin();
    if sin_omega < 1e-9 && dot > 0.0 {
        // The two quaternions coincide (up to rounding): there is no arc to follow.
        return normalized_or_identity(start * (1.0 - t) + end * t);
    }
    if sin_omega < 1e-9 {
        // `end` is `−start`: every great circle through both is as short, and the turn is a full
        // one about an axis of our choosing. Head off at right angles to `start`, towards
        // `start · i` (4D-orthogonal to it), round to `−start`.
        let across = start * DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0);
        let (sin, cos) = (t * std::f64::consts::PI).sin_cos();
        return normalized_or_identity(start * cos + across * sin);
    }
    let a = ((1.0 - t) * omega).sin() / sin_omega;
    let b = (t * omega).sin() / sin_omega;
    normalized_or_identity(start * a + end * b)
}

/// Whichever of `end` and `−end` is nearer to `start` (`start · end ≥ 0`): the same rotation,
/// and the one an interpolation should head for to take the short way round.
#[must_use]
pub fn nearer(start: DQuat, end: DQuat) -> DQuat {
    if start.dot(end) < 0.0 { -end } else { end }
}

/// Plain linear interpolation, `start (1 − t) + end t`, *not* normalised: between two unit
/// quaternions it cuts inside the unit sphere (its norm dips below 1). It heads for `end` as
/// given; pass [`nearer`]`(start, end)` for the short way.
#[must_use]
pub fn lerp(start: DQuat, end: DQuat, t: f64) -> DQuat {
    start * (1.0 - t) + end * t
}

/// Linear interpolation, then normalised ("nlerp"): the same great arc as [`slerp`] towards the
/// same `end`, but not at constant speed (fastest in the middle).
#[must_use]
pub fn nlerp(start: DQuat, end: DQuat, t: f64) -> DQuat {
    // Between q and −q the chord passes through 0, which has no direction.
    normalized_or_identity(lerp(start, end, t))
}

/// Do `a` and `b` describe the same rotation, within `tolerance` on every component, allowing
/// for the sign (`q` and `−q` rotate every vector the same way)?
#[must_use]
pub fn same_rotation(a: DQuat, b: DQuat, tolerance: f64) -> bool {
    max_abs_diff(a, b).min(max_abs_diff(a, -b)) <= tolerance
}

/// The largest component-wise difference between two quaternions.
#[must_use]
pub fn max_abs_diff(a: DQuat, b: DQuat) -> f64 {
    (glam::DVec4::from(a) - glam::DVec4::from(b)).abs().max_element()
}

/// The unit basis vectors of a body's own axes, x, y and z.
pub const BODY_AXES: [DVec3; 3] = [DVec3::X, DVec3::Y, DVec3::Z];

/// The basis axis (0, 1, 2 for x, y, z) `v` points along, either way, if it does: its other two
/// components zero and that one not.
#[must_use]
pub fn basis_axis(v: DVec3) -> Option<usize> {
    let a = v.to_array();
    (0..3).find(|&k| a[k] != 0.0 && (0..3).all(|j| j == k || a[j] == 0.0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{FRAC_1_SQRT_2, FRAC_PI_2};

    #[test]
    fn the_notes_q_x() {
        let q = quat_from_axis_angle(DVec3::X, FRAC_PI_2).unwrap();
        assert!(max_abs_diff(q, DQuat::from_xyzw(FRAC_1_SQRT_2, 0.0, 0.0, FRAC_1_SQRT_2)) < 1e-15);
    }

    #[test]
    fn a_zero_axis_is_an_error() {
        assert_eq!(quat_from_axis_angle(DVec3::ZERO, 1.0), Err(AxisError::Zero { length: 0.0 }));
        assert_eq!(quat_from_axis_angle(DVec3::new(f64::NAN, 0.0, 0.0), 1.0), Err(AxisError::NotFinite));
    }

    #[test]
    fn huge_axes_have_a_direction() {
        let u = unit_axis(DVec3::new(1.0, 2.0, -1e308)).unwrap();
        assert!((u - DVec3::NEG_Z).length() < 1e-12, "{u}");
        let tiny = unit_axis(DVec3::new(3e-11, 4e-11, 0.0)).unwrap();
        assert!((tiny - DVec3::new(0.6, 0.8, 0.0)).length() < 1e-12, "{tiny}");
    }

    #[test]
    fn the_axis_is_normalised() {
        let a = quat_from_axis_angle(DVec3::new(0.0, 0.0, 5.0), 1.0).unwrap();
        let b = quat_from_axis_angle(DVec3::Z, 1.0).unwrap();
        assert!(max_abs_diff(a, b) < 1e-15);
    }

    #[test]
    fn axis_and_angle_are_the_short_way_for_either_sign() {
        let a = DQuat::from_xyzw(0.5, 0.5, 0.5, -0.5);
        let (axis, angle) = axis_angle(a).unwrap();
        assert!((angle - 120f64.to_radians()).abs() < 1e-15);
        assert!(same_rotation(quat_from_axis_angle(axis, angle).unwrap(), a, 1e-15));
        assert_eq!(axis_angle(DQuat::IDENTITY), None);
        assert_eq!(axis_angle(-DQuat::IDENTITY), None);
    }

    #[test]
    fn slerp_between_equal_orientations_stays_put() {
        let q = quat_from_axis_angle(DVec3::Y, 0.3).unwrap();
        assert!(max_abs_diff(slerp(q, q, 0.5), q) < 1e-15);
        assert!(same_rotation(slerp(q, -q, 0.5), q, 1e-15));
    }
}
