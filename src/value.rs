//! The values an expression can have, and how they are written for people.
//!
//! Quaternions follow the note: a vector used as a quaternion is the pure quaternion `(0, v)`,
//! a number the scalar `w`, and a complex number `a + b i` the quaternion `a + b i + 0 j + 0 k`.
//! The arithmetic between values is [`crate::eval::arith`].

use glam::{DMat3, DMat4, DQuat, DVec3};

use crate::format::{fixed, readable};
use crate::math::pose::Pose;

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
    /// A 4×4 homogeneous matrix: a rotation and a translation, `matrix4(pose)`.
    Matrix4(DMat4),
    /// What a plot holds: its values, summed up.
    Series(Series),
    /// An orientation and a position: where a frame is, and how it is turned.
    Pose(Pose),
}

/// The values of a plotted quantity (a frame's speed or norm, frame by frame), summed up: what
/// an `expect` can say about a plot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Series {
    /// How many values.
    pub count: usize,
    /// The least.
    pub min: f64,
    /// The greatest.
    pub max: f64,
    /// Their mean.
    pub mean: f64,
    /// Whether they are angles, in radians (a speed in angle per frame), rather than numbers.
    pub angles: bool,
}

impl Series {
    /// The summary of `values`, angles if `angles`; `None` if there are none.
    #[must_use]
    pub fn of(values: impl IntoIterator<Item = f64>, angles: bool) -> Option<Self> {
        let (mut count, mut min, mut max, mut sum) = (0_usize, f64::INFINITY, f64::NEG_INFINITY, 0.0);
        for value in values {
            count += 1;
            min = min.min(value);
            max = max.max(value);
            sum += value;
        }
        (count > 0).then(|| Self { count, min, max, mean: sum / count as f64, angles })
    }

    /// One of its figures as a value: an angle or a number, as the series is.
    #[must_use]
    pub fn figure(&self, x: f64) -> Value {
        if self.angles { Value::Angle(x) } else { Value::Number(x) }
    }
}

/// The kinds of value, for messages.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// A plain number.
    Number,
    /// An angle.
    Angle,
    /// A vector.
    Vector,
    /// A quaternion.
    Quat,
    /// Three Euler angles.
    Angles,
    /// A matrix.
    Matrix,
    /// A 4×4 matrix.
    Matrix4,
    /// A plotted series.
    Series,
    /// A pose.
    Pose,
}

impl Kind {
    /// "a number", "a quaternion", …
    #[must_use]
    pub fn article(self) -> &'static str {
        match self {
            Self::Number => "a number",
            Self::Angle => "an angle",
            Self::Vector => "a vector",
            Self::Quat => "a quaternion",
            Self::Angles => "three angles",
            Self::Matrix => "a matrix",
            Self::Matrix4 => "a 4×4 matrix",
            Self::Series => "a plotted series",
            Self::Pose => "a pose",
        }
    }

    /// "numbers", "quaternions", …
    #[must_use]
    pub fn plural(self) -> &'static str {
        match self {
            Self::Number => "numbers",
            Self::Angle => "angles",
            Self::Vector => "vectors",
            Self::Quat => "quaternions",
            Self::Angles => "sets of three angles",
            Self::Matrix => "matrices",
            Self::Matrix4 => "4×4 matrices",
            Self::Series => "plotted series",
            Self::Pose => "poses",
        }
    }
}

/// The operators between values.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Operator {
    /// `+`
    Add,
    /// `-`
    Sub,
    /// `*`, or two factors side by side
    Mul,
    /// `/`
    Div,
    /// `^`
    Pow,
}

impl Operator {
    /// The verb for messages: "add or subtract", "multiply", …
    #[must_use]
    pub fn verb(self) -> &'static str {
        match self {
            Self::Add | Self::Sub => "add or subtract",
            Self::Mul => "multiply",
            Self::Div => "divide",
            Self::Pow => "raise to a power",
        }
    }
}

impl Value {
    /// What kind of value it is.
    #[must_use]
    pub fn kind(&self) -> Kind {
        match self {
            Self::Number(_) => Kind::Number,
            Self::Angle(_) => Kind::Angle,
            Self::Vector(_) => Kind::Vector,
            Self::Quat(_) => Kind::Quat,
            Self::Angles(_) => Kind::Angles,
            Self::Matrix(_) => Kind::Matrix,
            Self::Matrix4(_) => Kind::Matrix4,
            Self::Series(_) => Kind::Series,
            Self::Pose(_) => Kind::Pose,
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

    /// Its components, in the order they are written (angles in radians; a matrix row by row).
    #[must_use]
    pub fn components(&self) -> Vec<f64> {
        match *self {
            Self::Number(n) | Self::Angle(n) => vec![n],
            Self::Vector(v) => v.to_array().to_vec(),
            Self::Quat(q) => vec![q.w, q.x, q.y, q.z],
            Self::Angles(a) => a.to_vec(),
            Self::Matrix(_) | Self::Matrix4(_) => self.rows().into_iter().flatten().flatten().collect(),
            Self::Series(s) => vec![s.min, s.max, s.mean],
            Self::Pose(p) => vec![p.q.w, p.q.x, p.q.y, p.q.z, p.p.x, p.p.y, p.p.z],
        }
    }

    /// How its components are labelled when they are written out: `(w, x, y, z)`.
    #[must_use]
    pub fn label(&self) -> &'static str {
        match self {
            Self::Vector(_) => "(x, y, z)",
            Self::Quat(_) => "(w, x, y, z)",
            Self::Matrix(_) | Self::Matrix4(_) => "(row by row)",
            Self::Series(_) => "(least, greatest, mean)",
            Self::Pose(_) => "(w, x, y, z) at (x, y, z)",
            Self::Number(_) | Self::Angle(_) | Self::Angles(_) => "",
        }
    }

    /// The largest difference between a component of `self` and of `sign × other`, which must
    /// be of the same kind. NaN if any component is.
    #[must_use]
    pub fn max_difference(&self, other: &Value, sign: f64) -> f64 {
        // A pose's sign is its orientation's: −q at p is the same pose as q at p.
        let signs = |i: usize| if matches!(self, Self::Pose(_)) && i >= 4 { 1.0 } else { sign };
        self.components().iter().zip(other.components()).enumerate().fold(0.0_f64, |worst, (i, (a, b))| {
            let difference = (a - signs(i) * b).abs();
            if difference.is_nan() || worst.is_nan() { f64::NAN } else { worst.max(difference) }
        })
    }

    /// `self − other`, component by component, as a value of the same kind.
    #[must_use]
    pub fn minus(&self, other: &Value) -> Value {
        match (*self, *other) {
            (Self::Number(a), Self::Number(b)) => Self::Number(a - b),
            (Self::Angle(a), Self::Angle(b)) => Self::Angle(a - b),
            (Self::Vector(a), Self::Vector(b)) => Self::Vector(a - b),
            (Self::Quat(a), Self::Quat(b)) => Self::Quat(a - b),
            (Self::Angles(a), Self::Angles(b)) => Self::Angles([0, 1, 2].map(|i| a[i] - b[i])),
            (Self::Matrix(a), Self::Matrix(b)) => Self::Matrix(a - b),
            (Self::Matrix4(a), Self::Matrix4(b)) => Self::Matrix4(a - b),
            (Self::Pose(a), Self::Pose(b)) => Self::Pose(Pose { q: a.q - b.q, p: a.p - b.p }),
            (a, _) => a,
        }
    }

    /// Written with fixed precision, as `values` and errors write numbers.
    #[must_use]
    pub fn fixed(&self) -> String {
        self.write(fixed)
    }

    /// Written as [`Value::fixed`], but small numbers in scientific notation, so that no two
    /// different values read alike ([`crate::format::precise`]).
    #[must_use]
    pub fn precise(&self) -> String {
        self.write(crate::format::precise)
    }

    /// Written after its label with enough digits to show a difference of `difference`:
    /// [`crate::format::showing`].
    #[must_use]
    pub fn labelled_showing(&self, difference: f64) -> String {
        let written = self.write(|x| crate::format::showing(x, difference));
        match self.label() {
            "" => written,
            label => format!("{label} = {written}"),
        }
    }

    /// Written with fixed precision after its label: `(w, x, y, z) = (…)`.
    #[must_use]
    pub fn labelled(&self) -> String {
        match self.label() {
            "" => self.fixed(),
            label => format!("{label} = {}", self.fixed()),
        }
    }

    /// Written for narration: few decimals, small values such as `1.4e−7` rather than `0`,
    /// angles in degrees, quaternions as the note writes them, `0.707107 + 0.707107 i`, and
    /// every minus sign `−`, as the rest of the narration writes it.
    #[must_use]
    pub fn short(&self) -> String {
        self.narrated().replace('-', "−")
    }

    fn narrated(&self) -> String {
        match *self {
            Self::Quat(q) => algebraic(q),
            Self::Pose(p) => format!(
                "the pose (w, x, y, z) = {} at (x, y, z) = {}",
                crate::format::quat_with(p.q, readable),
                crate::format::vec3_with(p.p, readable)
            ),
            // Rows and columns cannot be mistaken for each other.
            Self::Matrix(_) | Self::Matrix4(_) => {
                let rows: Vec<String> = self
                    .rows()
                    .unwrap_or_default()
                    .iter()
                    .map(|row| crate::format::tuple_with(row, readable))
                    .collect();
                format!("the matrix with rows {}", rows.join(", "))
            }
            _ => self.write(readable),
        }
    }

    /// Written with each number in `format`, for a placeholder that asks for one (`{{ x :e3 }}`).
    #[must_use]
    pub fn formatted(&self, format: crate::format::NumberFormat) -> String {
        self.write(|x| format.write(x))
    }

    fn write(&self, number: impl Fn(f64) -> String + Copy) -> String {
        let degrees = |a: f64| format!("{}°", number(a.to_degrees()));
        match *self {
            Self::Number(n) => number(n),
            Self::Angle(a) => degrees(a),
            Self::Vector(v) => crate::format::vec3_with(v, number),
            Self::Quat(q) => crate::format::quat_with(q, number),
            Self::Angles(a) => format!("({}, {}, {})", degrees(a[0]), degrees(a[1]), degrees(a[2])),
            Self::Matrix(_) | Self::Matrix4(_) => {
                let rows: Vec<String> =
                    self.rows().unwrap_or_default().iter().map(|row| crate::format::tuple_with(row, number)).collect();
                format!("[{}]", rows.join(", "))
            }
            Self::Series(s) => {
                let figure = |x: f64| if s.angles { degrees(x) } else { number(x) };
                format!("{} values from {} to {}, mean {}", s.count, figure(s.min), figure(s.max), figure(s.mean))
            }
            Self::Pose(p) => {
                format!("{} at {}", crate::format::quat_with(p.q, number), crate::format::vec3_with(p.p, number))
            }
        }
    }

    /// A matrix's rows, of either size; `None` for what is not a matrix.
    #[must_use]
    pub fn rows(&self) -> Option<Vec<Vec<f64>>> {
        match *self {
            Self::Matrix(m) => Some((0..3).map(|r| m.row(r).to_array().to_vec()).collect()),
            Self::Matrix4(m) => Some((0..4).map(|r| m.row(r).to_array().to_vec()).collect()),
            _ => None,
        }
    }

    /// Whether every component is finite.
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.components().iter().all(|c| c.is_finite())
    }

    /// The first component that is not finite.
    #[must_use]
    pub fn first_not_finite(&self) -> Option<f64> {
        self.components().into_iter().find(|c| !c.is_finite())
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
            Self::Matrix4(m) => Self::Matrix4(-m),
            Self::Series(s) => Self::Series(Series { min: -s.max, max: -s.min, mean: -s.mean, ..s }),
            Self::Pose(p) => Self::Pose(Pose { q: -p.q, ..p }),
        }
    }
}

/// Brings two values to the same kind for comparison: a number or a vector compares with a
/// quaternion as the quaternion it stands for.
#[must_use]
pub fn comparable(a: Value, b: Value) -> Option<(Value, Value)> {
    if a.kind() == b.kind() {
        return Some((a, b));
    }
    match (a, b) {
        (Value::Quat(_), _) | (_, Value::Quat(_)) => Some((Value::Quat(a.as_quat()?), Value::Quat(b.as_quat()?))),
        _ => None,
    }
}

/// `w + x i + y j + z k` without the zero terms: `0.707107 + 0.707107 i`, `k`, `−1`,
/// `1 + 1.4e−7 k`.
#[must_use]
pub fn algebraic(q: DQuat) -> String {
    let mut out = String::new();
    for (c, unit) in [(q.w, ""), (q.x, "i"), (q.y, "j"), (q.z, "k")] {
        let magnitude = readable(c.abs());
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quaternions_read_as_the_note_writes_them() {
        let h = std::f64::consts::FRAC_1_SQRT_2;
        assert_eq!(algebraic(DQuat::from_xyzw(h, 0.0, 0.0, h)), "0.707107 + 0.707107 i");
        assert_eq!(algebraic(DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0)), "k");
        assert_eq!(algebraic(DQuat::from_xyzw(0.0, -1.0, 0.0, -0.5)), "−0.5 − j");
        assert_eq!(algebraic(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0)), "0");
    }

    #[test]
    fn differences_are_component_wise_and_nan_aware() {
        let a = Value::Vector(DVec3::new(1.0, 2.0, 3.0));
        let b = Value::Vector(DVec3::new(1.0, 2.5, 2.0));
        assert_eq!(a.max_difference(&b, 1.0), 1.0);
        assert_eq!(a.minus(&b), Value::Vector(DVec3::new(0.0, -0.5, 1.0)));
        assert!(Value::Number(f64::NAN).max_difference(&Value::Number(0.0), 1.0).is_nan());
    }

    #[test]
    fn numbers_and_vectors_compare_with_quaternions() {
        let (a, b) = comparable(Value::Number(-1.0), Value::Quat(DQuat::from_xyzw(0.0, 0.0, 0.0, -1.0))).unwrap();
        assert_eq!(a, b);
        assert!(comparable(Value::Angle(1.0), Value::Number(1.0)).is_none());
    }
}
