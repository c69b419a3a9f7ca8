//! Drift: what happens when many small rotations are composed in single precision, as a
//! simulation or a controller does, step after step.
//!
//! The same small rotation `g` is applied `n` times to
//!
//! * a rotation matrix in `f32`, `M ← G M`: rounding makes it stop being orthogonal;
//! * a quaternion in `f32`, `q ← g q`: rounding makes it stop being unit;
//! * both again, renormalised after every step (Gram–Schmidt for the matrix, `q / |q|`);
//! * a quaternion in `f64`, the reference.

use glam::{DQuat, DVec3, Mat3, Quat, Vec3};

/// The errors after some number of steps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Errors {
    /// How many rotations have been composed.
    pub step: u64,
    /// `max |MᵀM − I|` of the `f32` matrix.
    pub matrix_orthogonality: f64,
    /// `| |q| − 1 |` of the `f32` quaternion.
    pub quat_norm: f64,
    /// `max |MᵀM − I|` of the `f32` matrix re-orthonormalised every step.
    pub matrix_orthogonality_fixed: f64,
    /// `| |q| − 1 |` of the `f32` quaternion normalised every step.
    pub quat_norm_fixed: f64,
    /// How far the `f32` matrix is from the `f64` reference, `max |M − R|`.
    pub matrix_from_reference: f64,
    /// How far the `f32` quaternion is from the `f64` reference, in degrees of rotation.
    pub quat_angle_from_reference_deg: f64,
    /// How far the `f32` quaternion normalised every step is from the reference, in degrees.
    pub quat_fixed_angle_from_reference_deg: f64,
    /// The reference orientation, in `f64`.
    pub reference: DQuat,
    /// The `f32` quaternion (not renormalised), widened.
    pub quat: DQuat,
}

/// Composes `steps` rotations by `angle` about `axis` and samples the errors every `every`
/// steps (and at the last).
///
/// # Errors
///
/// [`super::AxisError`] if the axis has no direction.
pub fn simulate(axis: DVec3, angle: f64, steps: u64, every: u64) -> Result<Vec<Errors>, super::AxisError> {
    let g64 = super::quat_from_axis_angle(axis, angle)?;
    let g32 = g64.as_quat();
    let m_step = Mat3::from_quat(g32);
    let (mut reference, mut q, mut q_fixed) = (DQuat::IDENTITY, Quat::IDENTITY, Quat::IDENTITY);
    let (mut m, mut m_fixed) = (Mat3::IDENTITY, Mat3::IDENTITY);
    let every = every.max(1);
    let mut samples = Vec::with_capacity((steps / every + 2) as usize);
    for step in 0..=steps {
        if step > 0 {
            reference = g64 * reference;
            q = g32 * q;
            q_fixed = (g32 * q_fixed).normalize();
            m = m_step * m;
            m_fixed = orthonormalize(m_step * m_fixed);
        }
        if step % every == 0 || step == steps {
            let reference_matrix = glam::DMat3::from_quat(reference);
            samples.push(Errors {
                step,
                matrix_orthogonality: orthogonality_error(m),
                quat_norm: (f64::from(q.length()) - 1.0).abs(),
                matrix_orthogonality_fixed: orthogonality_error(m_fixed),
                quat_norm_fixed: (f64::from(q_fixed.length()) - 1.0).abs(),
                matrix_from_reference: (m.as_dmat3() - reference_matrix)
                    .to_cols_array()
                    .iter()
                    .fold(0.0, |worst, e| e.abs().max(worst)),
                quat_angle_from_reference_deg: super::rotation_angle_between(q.as_dquat(), reference).to_degrees(),
                quat_fixed_angle_from_reference_deg: super::rotation_angle_between(q_fixed.as_dquat(), reference)
                    .to_degrees(),
                reference,
                quat: q.as_dquat(),
            });
        }
    }
    Ok(samples)
}

/// `max |MᵀM − I|`: zero for a rotation matrix.
#[must_use]
pub fn orthogonality_error(m: Mat3) -> f64 {
    let e = m.as_dmat3().transpose() * m.as_dmat3() - glam::DMat3::IDENTITY;
    e.to_cols_array().iter().fold(0.0, |worst, x| x.abs().max(worst))
}

/// Gram–Schmidt on the columns: the nearest-looking rotation matrix, as a simulation would fix it.
fn orthonormalize(m: Mat3) -> Mat3 {
    let x = m.x_axis.normalize();
    let y = (m.y_axis - x * x.dot(m.y_axis)).normalize();
    let z: Vec3 = x.cross(y);
    Mat3::from_cols(x, y, z)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn renormalising_keeps_the_errors_small_and_the_reference_turns_as_asked() {
        let samples = simulate(DVec3::Z, 0.001, 10_000, 1_000).unwrap();
        assert_eq!(samples.len(), 11);
        let last = samples.last().unwrap();
        assert_eq!(last.step, 10_000);
        assert!(last.quat_norm_fixed < 1e-6, "{last:?}");
        assert!(last.matrix_orthogonality_fixed < 1e-6, "{last:?}");
        let expected = super::super::quat_from_axis_angle(DVec3::Z, 10.0).unwrap();
        assert!(super::super::same_rotation(last.reference, expected, 1e-9));
    }
}
