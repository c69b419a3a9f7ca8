//! The values an expression can have, and the arithmetic between them.
//!
//! Quaternions follow the note: `i² = j² = k² = ijk = −1`, and a vector used as a quaternion is
//! the pure quaternion `(0, v)`. A complex number `a + b i` is the quaternion `a + b i + 0 j + 0 k`.

use glam::{DMat3, DQuat, DVec3};

use crate::ast::BinaryOp;
use crate::format::{fixed, short};

/// A value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    /// A plain number.
    Number(f64),
    /// An angle, in radians.
    Angle(f64),
    /// A vector.
    Vector(DVec3),
    /// A quaternion, unit or not.
    Quat(DQuat),
    /// Three Euler angles, in radians, in the order they are applied.
    Angles([f64; 3]),
    /// A 3×3 matrix.
    Matrix(DMat3),
}

impl Value {
    /// What kind of value it is, for messages: "a number", "a quaternion", …
    #[must_use]
    pub fn kind(&self) -> &'static str {
        match self {
            Self::Number(_) => "a number",
            Self::Angle(_) => "an angle",
            Self::Vector(_) => "a vector",
            Self::Quat(_) => "a quaternion",
            Self::Angles(_) => "three angles",
            Self::Matrix(_) => "a matrix",
        }
    }

    /// The plural of [`Value::kind`]: "numbers", "quaternions", …
    #[must_use]
    pub fn kinds(&self) -> &'static str {
        match self {
            Self::Number(_) => "numbers",
            Self::Angle(_) => "angles",
            Self::Vector(_) => "vectors",
            Self::Quat(_) => "quaternions",
            Self::Angles(_) => "sets of three angles",
            Self::Matrix(_) => "matrices",
        }
    }

    /// The value as a quaternion, if it is one, or a number (its scalar part), or a vector (the
    /// pure quaternion).
    #[must_use]
    pub fn as_quat(&self) -> Option<DQuat> {
        match *self {
            Self::Quat(q) => Some(q),
            Self::Number(n) => Some(DQuat::from_xyzw(0.0, 0.0, 0.0, n)),
            Self::Vector(v) => Some(crate::math::pure(v)),
            _ => None,
        }
    }

    /// Its components, in the order they are written (angles in radians), and how to label
    /// them when they are written out.
    #[must_use]
    pub fn components(&self) -> (Vec<f64>, &'static str) {
        match *self {
            Self::Number(n) => (vec![n], ""),
            Self::Angle(a) => (vec![a], ""),
            Self::Vector(v) => (v.to_array().to_vec(), "(x, y, z)"),
            Self::Quat(q) => (vec![q.w, q.x, q.y, q.z], "(w, x, y, z)"),
            Self::Angles(a) => (a.to_vec(), ""),
            Self::Matrix(m) => (m.transpose().to_cols_array().to_vec(), "(row by row)"),
        }
    }

    /// Written with fixed precision, as `values` and errors write numbers.
    #[must_use]
    pub fn fixed(&self) -> String {
        self.write(fixed)
    }

    /// Written for narration: few decimals, angles in degrees, quaternions as the note writes
    /// them, `0.707107 + 0.707107 i`.
    #[must_use]
    pub fn short(&self) -> String {
        match *self {
            Self::Quat(q) => algebraic(q),
            Self::Number(n) => crate::format::readable(n),
            _ => self.write(short),
        }
    }

    fn write(&self, number: fn(f64) -> String) -> String {
        let degrees = |a: f64| format!("{}°", number(a.to_degrees()));
        match *self {
            Self::Number(n) => number(n),
            Self::Angle(a) => degrees(a),
            Self::Vector(v) => crate::format::vec3_with(v, number),
            Self::Quat(q) => crate::format::quat_with(q, number),
            Self::Angles(a) => format!("({}, {}, {})", degrees(a[0]), degrees(a[1]), degrees(a[2])),
            Self::Matrix(m) => {
                let rows: Vec<String> = (0..3).map(|r| crate::format::vec3_with(m.row(r), number)).collect();
                format!("[{}]", rows.join(", "))
            }
        }
    }

    /// Whether every component is finite.
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.components().0.iter().all(|c| c.is_finite())
    }

    /// The negative.
    #[must_use]
    pub fn negate(self) -> Value {
        match self {
            Self::Number(n) => Self::Number(-n),
            Self::Angle(a) => Self::Angle(-a),
            Self::Vector(v) => Self::Vector(-v),
            Self::Quat(q) => Self::Quat(-q),
            Self::Angles(a) => Self::Angles(a.map(|x| -x)),
            Self::Matrix(m) => Self::Matrix(-m),
        }
    }
}

/// `w + x i + y j + z k` without the zero terms: `0.707107 + 0.707107 i`, `k`, `−1`.
#[must_use]
pub fn algebraic(q: DQuat) -> String {
    let mut out = String::new();
    for (c, unit) in [(q.w, ""), (q.x, "i"), (q.y, "j"), (q.z, "k")] {
        let magnitude = short(c.abs());
        if magnitude == "0" {
            continue;
        }
        let term = match (magnitude.as_str(), unit) {
            ("1", u) if !u.is_empty() => u.to_owned(),
            (m, "") => m.to_owned(),
            (m, u) => format!("{m} {u}"),
        };
        let negative = c < 0.0;
        match (out.is_empty(), negative) {
            (true, false) => out.push_str(&term),
            (true, true) => out.push_str(&format!("−{term}")),
            (false, false) => out.push_str(&format!(" + {term}")),
            (false, true) => out.push_str(&format!(" − {term}")),
        }
    }
    if out.is_empty() { "0".into() } else { out }
}

/// `left op right`, or why the two cannot be combined so.
///
/// # Errors
///
/// A sentence saying which kinds do not combine.
pub fn binary(op: BinaryOp, left: Value, right: Value) -> Result<Value, String> {
    use Value::{Angle, Angles, Matrix, Number, Quat, Vector};
    let cannot = |verb: &str| {
        if std::mem::discriminant(&left) == std::mem::discriminant(&right) {
            Err(format!("cannot {verb} two {}", left.kinds()))
        } else {
            Err(format!("cannot {verb} {} and {}", left.kind(), right.kind()))
        }
    };
    Ok(match (op, left, right) {
        (BinaryOp::Add | BinaryOp::Sub, _, _) => {
            let sign = if op == BinaryOp::Add { 1.0 } else { -1.0 };
            match (left, right) {
                (Number(a), Number(b)) => Number(a + sign * b),
                (Angle(a), Angle(b)) => Angle(a + sign * b),
                (Vector(a), Vector(b)) => Vector(a + sign * b),
                (Angles(a), Angles(b)) => Angles([0, 1, 2].map(|i| a[i] + sign * b[i])),
                (Matrix(a), Matrix(b)) => Matrix(a + b * sign),
                (Angle(_), _) | (_, Angle(_)) => return cannot("add or subtract"),
                _ => match (left.as_quat(), right.as_quat()) {
                    (Some(a), Some(b)) => Quat(a + b * sign),
                    _ => return cannot("add or subtract"),
                },
            }
        }
        (BinaryOp::Mul, Number(a), Number(b)) => Number(a * b),
        (BinaryOp::Mul, Angle(a), Number(b)) | (BinaryOp::Mul, Number(b), Angle(a)) => Angle(a * b),
        (BinaryOp::Mul, Angle(_), Angle(_)) => return cannot("multiply"),
        (BinaryOp::Mul, Number(s) | Angle(s), Vector(v)) | (BinaryOp::Mul, Vector(v), Number(s) | Angle(s)) => {
            Vector(v * s)
        }
        (BinaryOp::Mul, Number(s) | Angle(s), Quat(q)) | (BinaryOp::Mul, Quat(q), Number(s) | Angle(s)) => Quat(q * s),
        (BinaryOp::Mul, Number(s), Angles(a)) | (BinaryOp::Mul, Angles(a), Number(s)) => Angles(a.map(|x| x * s)),
        (BinaryOp::Mul, Number(s), Matrix(m)) | (BinaryOp::Mul, Matrix(m), Number(s)) => Matrix(m * s),
        (BinaryOp::Mul, Matrix(a), Matrix(b)) => Matrix(a * b),
        (BinaryOp::Mul, Matrix(m), Vector(v)) => Vector(m * v),
        (BinaryOp::Mul, _, _) => match (left.as_quat(), right.as_quat()) {
            (Some(a), Some(b)) => Quat(a * b),
            _ => return cannot("multiply"),
        },
        (BinaryOp::Div, Number(a), Number(b)) => Number(a / b),
        (BinaryOp::Div, Angle(a), Number(b)) => Angle(a / b),
        (BinaryOp::Div, Angle(a), Angle(b)) => Number(a / b),
        (BinaryOp::Div, Vector(v), Number(s)) => Vector(v / s),
        (BinaryOp::Div, Angles(a), Number(s)) => Angles(a.map(|x| x / s)),
        (BinaryOp::Div, Matrix(m), Number(s)) => Matrix(m * (1.0 / s)),
        (BinaryOp::Div, Angle(_), _) | (BinaryOp::Div, _, Angle(_)) => return cannot("divide"),
        (BinaryOp::Div, _, Number(s)) if left.as_quat().is_some() => Quat(left.as_quat().expect("checked") / s),
        (BinaryOp::Div, _, _) => match (left.as_quat(), right.as_quat()) {
            (Some(a), Some(b)) if b.length_squared() > 0.0 => Quat(a * crate::math::inverse(b)),
            (Some(_), Some(_)) => Number(f64::NAN),
            _ => return cannot("divide"),
        },
        (BinaryOp::Pow, Number(a), Number(b)) => Number(a.powf(b)),
        (BinaryOp::Pow, _, Number(n)) if left.as_quat().is_some() => {
            if n.fract() != 0.0 || n.abs() > 64.0 {
                return Err("a quaternion's power must be a whole number from −64 to 64".into());
            }
            let base = left.as_quat().expect("checked");
            let base = if n < 0.0 { crate::math::inverse(base) } else { base };
            Quat((0..n.abs() as u32).fold(DQuat::IDENTITY, |product, _| product * base))
        }
        (BinaryOp::Pow, _, _) => return Err(format!("cannot raise {} to the power of {}", left.kind(), right.kind())),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(w: f64, x: f64, y: f64, z: f64) -> Value {
        Value::Quat(DQuat::from_xyzw(x, y, z, w))
    }

    #[test]
    fn the_multiplication_table() {
        let (i, j, k) = (q(0.0, 1.0, 0.0, 0.0), q(0.0, 0.0, 1.0, 0.0), q(0.0, 0.0, 0.0, 1.0));
        let mul = |a, b| binary(BinaryOp::Mul, a, b).unwrap();
        assert_eq!(mul(i, j), k);
        assert_eq!(mul(j, i), k.negate());
        assert_eq!(mul(j, k), i);
        assert_eq!(mul(k, i), j);
        assert_eq!(mul(mul(i, j), k), q(-1.0, 0.0, 0.0, 0.0));
        assert_eq!(binary(BinaryOp::Pow, i, Value::Number(2.0)).unwrap(), q(-1.0, 0.0, 0.0, 0.0));
    }

    #[test]
    fn quaternions_read_as_the_note_writes_them() {
        let h = std::f64::consts::FRAC_1_SQRT_2;
        assert_eq!(algebraic(DQuat::from_xyzw(h, 0.0, 0.0, h)), "0.707107 + 0.707107 i");
        assert_eq!(algebraic(DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0)), "k");
        assert_eq!(algebraic(DQuat::from_xyzw(0.0, -1.0, 0.0, -0.5)), "−0.5 − j");
        assert_eq!(algebraic(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0)), "0");
    }

    #[test]
    fn numbers_and_vectors_join_quaternions() {
        let sum = binary(BinaryOp::Add, Value::Number(1.0), Value::Vector(DVec3::X)).unwrap();
        assert_eq!(sum, q(1.0, 1.0, 0.0, 0.0));
        let square = binary(BinaryOp::Mul, Value::Vector(DVec3::Z), Value::Vector(DVec3::Z)).unwrap();
        assert_eq!(square, q(-1.0, 0.0, 0.0, 0.0));
    }

    #[test]
    fn angles_do_not_mix_with_plain_numbers() {
        assert!(binary(BinaryOp::Add, Value::Angle(1.0), Value::Number(1.0)).is_err());
        assert!(binary(BinaryOp::Mul, Value::Angle(1.0), Value::Angle(1.0)).is_err());
        assert_eq!(binary(BinaryOp::Div, Value::Angle(1.0), Value::Angle(2.0)).unwrap(), Value::Number(0.5));
    }
}
