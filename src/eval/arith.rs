//! The arithmetic between values, as the note does it: `i² = j² = k² = ijk = −1`, a vector in a
//! product is the pure quaternion `(0, v)`, a number the scalar `w`. Angles add to angles and
//! scale by numbers, and never mix with a plain number.

use glam::DQuat;

use crate::error::ErrorKind;
use crate::limits::MAX_QUAT_POWER;
use crate::value::{Operator, Value};

/// `left op right`, or why the two cannot be combined so.
///
/// # Errors
///
/// [`ErrorKind::Incompatible`] for kinds that do not combine.
pub fn binary(op: Operator, left: Value, right: Value) -> Result<Value, Box<ErrorKind>> {
    use Value::{Angle, Angles, Matrix, Number, Quat, Vector};
    let cannot = || Box::new(ErrorKind::Incompatible { op, left: left.kind(), right: right.kind() });
    Ok(match (op, left, right) {
        (Operator::Add | Operator::Sub, _, _) => {
            let sign = if op == Operator::Add { 1.0 } else { -1.0 };
            match (left, right) {
                (Number(a), Number(b)) => Number(a + sign * b),
                (Angle(a), Angle(b)) => Angle(a + sign * b),
                (Vector(a), Vector(b)) => Vector(a + sign * b),
                (Angles(a), Angles(b)) => Angles([0, 1, 2].map(|i| a[i] + sign * b[i])),
                (Matrix(a), Matrix(b)) => Matrix(a + b * sign),
                (Value::Matrix4(a), Value::Matrix4(b)) => Value::Matrix4(a + b * sign),
                (Angle(_), _) | (_, Angle(_)) => return Err(cannot()),
                _ => match (left.as_quat(), right.as_quat()) {
                    (Some(a), Some(b)) => Quat(a + b * sign),
                    _ => return Err(cannot()),
                },
            }
        }
        (Operator::Mul, Number(a), Number(b)) => Number(a * b),
        (Operator::Mul, Angle(a), Number(b)) | (Operator::Mul, Number(b), Angle(a)) => Angle(a * b),
        (Operator::Mul, Angle(_), Angle(_)) => return Err(cannot()),
        (Operator::Mul, Number(s) | Angle(s), Vector(v)) | (Operator::Mul, Vector(v), Number(s) | Angle(s)) => {
            Vector(v * s)
        }
        (Operator::Mul, Number(s) | Angle(s), Quat(q)) | (Operator::Mul, Quat(q), Number(s) | Angle(s)) => Quat(q * s),
        (Operator::Mul, Number(s), Angles(a)) | (Operator::Mul, Angles(a), Number(s)) => Angles(a.map(|x| x * s)),
        (Operator::Mul, Number(s), Matrix(m)) | (Operator::Mul, Matrix(m), Number(s)) => Matrix(m * s),
        (Operator::Mul, Matrix(a), Matrix(b)) => Matrix(a * b),
        (Operator::Mul, Matrix(m), Vector(v)) => Vector(m * v),
        (Operator::Mul, Number(s), Value::Matrix4(m)) | (Operator::Mul, Value::Matrix4(m), Number(s)) => {
            Value::Matrix4(m * s)
        }
        (Operator::Mul, Value::Matrix4(a), Value::Matrix4(b)) => Value::Matrix4(a * b),
        // A point, (x, y, z, 1): turned and moved.
        (Operator::Mul, Value::Matrix4(m), Vector(v)) => Vector((m * v.extend(1.0)).truncate()),
        (Operator::Mul, Value::Matrix4(_), _) | (Operator::Mul, _, Value::Matrix4(_)) => return Err(cannot()),
        // One pose after another, the second in the first's coordinates.
        (Operator::Mul, Value::Pose(a), Value::Pose(b)) => Value::Pose(a.then(b)),
        (Operator::Mul, Value::Pose(_), _) | (Operator::Mul, _, Value::Pose(_)) => return Err(cannot()),
        (Operator::Mul, _, _) => match (left.as_quat(), right.as_quat()) {
            (Some(a), Some(b)) => Quat(a * b),
            _ => return Err(cannot()),
        },
        (Operator::Div, Number(a), Number(b)) => Number(a / b),
        (Operator::Div, Angle(a), Number(b)) => Angle(a / b),
        (Operator::Div, Angle(a), Angle(b)) => Number(a / b),
        (Operator::Div, Vector(v), Number(s)) => Vector(v / s),
        (Operator::Div, Angles(a), Number(s)) => Angles(a.map(|x| x / s)),
        (Operator::Div, Matrix(m), Number(s)) => Matrix(m * (1.0 / s)),
        (Operator::Div, Value::Matrix4(m), Number(s)) => Value::Matrix4(m * (1.0 / s)),
        (Operator::Div, Angle(_), _) | (Operator::Div, _, Angle(_)) => return Err(cannot()),
        (Operator::Div, _, Number(s)) if left.as_quat().is_some() => Quat(left.as_quat().expect("checked") / s),
        (Operator::Div, _, _) => match (left.as_quat(), right.as_quat()) {
            (Some(a), Some(b)) if b.length_squared() > 0.0 => Quat(a * crate::math::inverse(b)),
            (Some(_), Some(_)) => Number(f64::NAN),
            _ => return Err(cannot()),
        },
        (Operator::Pow, Number(a), Number(b)) => Number(a.powf(b)),
        // A small whole power is the product written out; any other real power is
        // exp(t log q), which for a rotation turns t times as far.
        (Operator::Pow, _, Number(n)) if left.as_quat().is_some() => {
            let base = left.as_quat().expect("checked");
            if n.fract() == 0.0 && n.abs() <= f64::from(MAX_QUAT_POWER) {
                let base = if n < 0.0 { crate::math::inverse(base) } else { base };
                Quat((0..n.abs() as u32).fold(DQuat::IDENTITY, |product, _| product * base))
            } else {
                Quat(crate::math::logs::pow(base, n))
            }
        }
        (Operator::Pow, _, _) => return Err(cannot()),
    })
}

#[cfg(test)]
mod tests {
    use glam::DVec3;

    use super::*;

    fn q(w: f64, x: f64, y: f64, z: f64) -> Value {
        Value::Quat(DQuat::from_xyzw(x, y, z, w))
    }

    #[test]
    fn the_multiplication_table() {
        let (i, j, k) = (q(0.0, 1.0, 0.0, 0.0), q(0.0, 0.0, 1.0, 0.0), q(0.0, 0.0, 0.0, 1.0));
        let mul = |a, b| binary(Operator::Mul, a, b).unwrap();
        assert_eq!(mul(i, j), k);
        assert_eq!(mul(j, i), k.negate());
        assert_eq!(mul(j, k), i);
        assert_eq!(mul(k, i), j);
        assert_eq!(mul(mul(i, j), k), q(-1.0, 0.0, 0.0, 0.0));
        assert_eq!(binary(Operator::Pow, i, Value::Number(2.0)).unwrap(), q(-1.0, 0.0, 0.0, 0.0));
    }

    #[test]
    fn numbers_and_vectors_join_quaternions() {
        let sum = binary(Operator::Add, Value::Number(1.0), Value::Vector(DVec3::X)).unwrap();
        assert_eq!(sum, q(1.0, 1.0, 0.0, 0.0));
        let square = binary(Operator::Mul, Value::Vector(DVec3::Z), Value::Vector(DVec3::Z)).unwrap();
        assert_eq!(square, q(-1.0, 0.0, 0.0, 0.0));
    }

    #[test]
    fn angles_do_not_mix_with_plain_numbers() {
        assert!(binary(Operator::Add, Value::Angle(1.0), Value::Number(1.0)).is_err());
        assert!(binary(Operator::Mul, Value::Angle(1.0), Value::Angle(1.0)).is_err());
        assert_eq!(binary(Operator::Div, Value::Angle(1.0), Value::Angle(2.0)).unwrap(), Value::Number(0.5));
    }
}
