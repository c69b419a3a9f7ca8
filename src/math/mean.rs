//! The mean of orientations, by the eigenvector method (Markley et al., "Averaging Quaternions",
//! 2007): the unit quaternion that maximises `Σ wᵢ (qᵢ · q)²`, the eigenvector of the largest
//! eigenvalue of `M = Σ wᵢ qᵢ qᵢᵀ`. Each `qᵢ` enters as `qᵢ qᵢᵀ`, the same for `−qᵢ`, so the mean
//! does not depend on the signs of the inputs, as a mean of rotations must not.

use glam::DQuat;

/// The weighted mean of orientations, with `w ≥ 0` (the sign no input can decide). `None` for no
/// input, weights that sum to nothing, or inputs spread so evenly that no orientation is nearest
/// to all of them.
#[must_use]
pub fn mean(weighted: &[(f64, DQuat)]) -> Option<DQuat> {
    let mut m = [[0.0; 4]; 4];
    for &(weight, q) in weighted {
        let q = super::normalized(q);
        let v = [q.w, q.x, q.y, q.z];
        for r in 0..4 {
            for c in 0..4 {
                m[r][c] += weight * v[r] * v[c];
            }
        }
    }
    if weighted.is_empty() || !m.iter().flatten().all(|x| x.is_finite()) {
        return None;
    }
    let (values, vectors) = symmetric_eigen(m);
    let largest = (0..4).fold(0, |best, i| if values[i] > values[best] { i } else { best });
    let second = (0..4).filter(|&i| i != largest).map(|i| values[i]).fold(f64::NEG_INFINITY, f64::max);
    // Two largest alike: every orientation between their eigenvectors is as near, and none is
    // the mean (`mean(1, i)`: 0° and 180° about x, whose halfway is any quarter turn).
    if values[largest] <= 0.0 || values[largest] - second <= 1e-9 * values[largest] {
        return None;
    }
    let v = [0, 1, 2, 3].map(|r| vectors[r][largest]);
    let q = DQuat::from_xyzw(v[1], v[2], v[3], v[0]).normalize();
    Some(if q.w < 0.0 { -q } else { q })
}

/// The eigenvalues and eigenvectors (as columns) of a symmetric 4×4 matrix, by cyclic Jacobi
/// rotations: each sweep zeroes every off-diagonal entry in turn, and they shrink quadratically.
#[must_use]
pub fn symmetric_eigen(mut a: [[f64; 4]; 4]) -> ([f64; 4], [[f64; 4]; 4]) {
    let mut v = [[0.0; 4]; 4];
    for (i, row) in v.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    for _sweep in 0..64 {
        let off: f64 = (0..4).flat_map(|p| (p + 1..4).map(move |q| (p, q))).map(|(p, q)| a[p][q] * a[p][q]).sum();
        let scale: f64 = (0..4).map(|i| a[i][i] * a[i][i]).sum::<f64>().max(f64::MIN_POSITIVE);
        if off <= 1e-30 * scale {
            break;
        }
        for p in 0..4 {
            for q in p + 1..4 {
                if a[p][q] == 0.0 {
                    continue;
                }
                // The rotation in the (p, q) plane that zeroes a[p][q].
                let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
                let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
                let t = if theta == 0.0 { 1.0 } else { t };
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                for row in &mut a {
                    let (akp, akq) = (row[p], row[q]);
                    row[p] = c * akp - s * akq;
                    row[q] = s * akp + c * akq;
                }
                let (row_p, row_q) = (a[p], a[q]);
                for (k, (apk, aqk)) in row_p.into_iter().zip(row_q).enumerate() {
                    a[p][k] = c * apk - s * aqk;
                    a[q][k] = s * apk + c * aqk;
                }
                for row in &mut v {
                    let (vp, vq) = (row[p], row[q]);
                    row[p] = c * vp - s * vq;
                    row[q] = s * vp + c * vq;
                }
            }
        }
    }
    ([a[0][0], a[1][1], a[2][2], a[3][3]], v)
}

#[cfg(test)]
mod tests {
    use glam::DVec3;

    use super::*;
    use crate::math::quat_from_axis_angle;

    #[test]
    fn the_mean_of_one_turn_is_itself_and_signs_do_not_matter() {
        let q = quat_from_axis_angle(DVec3::new(1.0, 1.0, 0.0), 1.0).unwrap();
        assert!(crate::math::same_rotation(mean(&[(1.0, q)]).unwrap(), q, 1e-12));
        let a = quat_from_axis_angle(DVec3::Z, 0.2).unwrap();
        let b = quat_from_axis_angle(DVec3::Z, 0.6).unwrap();
        let m = mean(&[(1.0, a), (1.0, -b)]).unwrap();
        assert!(crate::math::same_rotation(m, quat_from_axis_angle(DVec3::Z, 0.4).unwrap(), 1e-12), "{m:?}");
        assert_eq!(mean(&[]), None);
    }

    #[test]
    fn jacobi_diagonalises() {
        let a = [[4.0, 1.0, 0.5, 0.0], [1.0, 3.0, 0.2, 0.1], [0.5, 0.2, 2.0, 0.3], [0.0, 0.1, 0.3, 1.0]];
        let (values, vectors) = symmetric_eigen(a);
        for k in 0..4 {
            for r in 0..4 {
                let av: f64 = (0..4).map(|c| a[r][c] * vectors[c][k]).sum();
                assert!((av - values[k] * vectors[r][k]).abs() < 1e-12, "A v = λ v for eigenpair {k}");
            }
        }
    }
}
