//! Expressions → [`Value`]s.

use glam::{DMat3, DQuat, DVec3};

use super::{Entity, Evaluator, MAX_ANGLE_DEG, Result, UNIT_TOLERANCE, last};
use crate::ast::{EulerOrder, Expr, ExprKind, Name, Unit};
use crate::error::{Error, ErrorKind};
use crate::math::{self, euler};
use crate::suggestion::suggest;
use crate::value::{self, Value};

/// The functions an expression may call: name, fewest and most arguments, what it gives.
/// (`euler` takes its three angles apart or as one value: `euler(intrinsic, xyz, angles)`.)
pub const FUNCTIONS: [(&str, usize, usize, &str); 29] = [
    ("sqrt", 1, 1, "the square root"),
    ("sin", 1, 1, "the sine of an angle (or of radians)"),
    ("cos", 1, 1, "the cosine"),
    ("tan", 1, 1, "the tangent"),
    ("asin", 1, 1, "the arcsine, in radians"),
    ("acos", 1, 1, "the arccosine, in radians"),
    ("atan", 1, 1, "the arctangent, in radians"),
    ("atan2", 2, 2, "atan2(y, x), in radians"),
    ("abs", 1, 1, "the absolute value"),
    ("exp", 1, 1, "e to a number, or the quaternion exponential e^q = e^w (cos|v| + v̂ sin|v|)"),
    ("q", 2, 2, "q(axis, angle) = cos(θ/2) + û sin(θ/2)"),
    ("conj", 1, 1, "the conjugate w − x i − y j − z k"),
    ("inv", 1, 1, "the inverse q* / |q|²"),
    ("norm", 1, 1, "the length of a quaternion or vector"),
    ("normalize", 1, 1, "the quaternion or vector divided by its length"),
    ("dot", 2, 2, "the dot product of two vectors or quaternions"),
    ("cross", 2, 2, "the cross product of two vectors"),
    (
        "angle",
        1,
        2,
        "angle(a, b): between two vectors, or the rotation between two orientations; angle(q): the rotation q turns by",
    ),
    ("axis", 1, 1, "the unit axis of a rotation quaternion"),
    ("rotate", 2, 2, "rotate(q, v): the sandwich q v q⁻¹, a vector"),
    ("rodrigues", 3, 3, "rodrigues(axis, angle, v): v turned by the Rodrigues formula"),
    ("euler", 3, 5, "euler(extrinsic|intrinsic, SEQUENCE, θ1, θ2, θ3): a quaternion"),
    ("euler_angles", 3, 3, "euler_angles(q, extrinsic|intrinsic, SEQUENCE): three angles"),
    ("slerp", 3, 3, "slerp(a, b, t) along the shortest arc"),
    ("nlerp", 3, 3, "nlerp(a, b, t): linear towards the nearer of ±b, normalised"),
    ("lerp", 3, 3, "lerp(a, b, t): linear towards the nearer of ±b, not normalised"),
    ("matrix", 1, 1, "the rotation matrix of a quaternion"),
    ("scalar", 1, 1, "a quaternion's scalar part w"),
    ("vec", 1, 1, "a quaternion's vector part (x, y, z)"),
];

/// The named constants.
pub const CONSTANTS: [(&str, f64); 2] = [("pi", std::f64::consts::PI), ("tau", std::f64::consts::TAU)];

impl Evaluator<'_> {
    /// The value of an expression, which must be finite.
    pub(super) fn value(&self, expr: &Expr) -> Result<Value> {
        let value = self.value_unchecked(expr)?;
        if !value.is_finite() {
            let bad = value.components().0.into_iter().find(|c| !c.is_finite()).unwrap_or(f64::NAN);
            return Err(Error::new(expr.span, ErrorKind::NotFinite(bad)));
        }
        Ok(value)
    }

    pub(super) fn number(&self, expr: &Expr) -> Result<f64> {
        match self.value(expr)? {
            Value::Number(x) => Ok(x),
            Value::Angle(_) => Err(Error::new(expr.span, ErrorKind::UnexpectedAngle)),
            other => Err(type_error(expr, "a number", other)),
        }
    }

    /// An angle, in radians.
    pub(super) fn angle(&self, expr: &Expr) -> Result<f64> {
        match self.value(expr)? {
            Value::Angle(a) if a.to_degrees().abs() > MAX_ANGLE_DEG => {
                Err(Error::new(expr.span, ErrorKind::AngleTooLarge { max_deg: MAX_ANGLE_DEG }))
            }
            Value::Angle(a) => Ok(a),
            Value::Number(_) => Err(Error::new(expr.span, ErrorKind::AngleWithoutUnit)),
            other => Err(type_error(expr, "an angle", other)),
        }
    }

    pub(super) fn vector_value(&self, expr: &Expr) -> Result<DVec3> {
        match self.value(expr)? {
            Value::Vector(v) => Ok(v),
            other => Err(type_error(expr, "a vector (x, y, z)", other)),
        }
    }

    /// Any quaternion (a number or a vector counts as one).
    pub(super) fn quat_value(&self, expr: &Expr) -> Result<DQuat> {
        let value = self.value(expr)?;
        value.as_quat().ok_or_else(|| type_error(expr, "a quaternion (w, x, y, z)", value))
    }

    /// A unit quaternion; within [`UNIT_TOLERANCE`] of unit length it is normalised. It must be
    /// written as a quaternion: a vector `(x, y, z)` here is a mistake, not the pure quaternion.
    pub(super) fn unit_quat(&self, expr: &Expr) -> Result<DQuat> {
        let q = match self.value(expr)? {
            Value::Quat(q) => q,
            other => return Err(type_error(expr, "a quaternion (w, x, y, z)", other)),
        };
        let norm = q.length();
        if (norm - 1.0).abs() > UNIT_TOLERANCE {
            return Err(Error::new(expr.span, ErrorKind::NotUnit { norm }));
        }
        Ok(q / norm)
    }

    /// A rotation axis, with a direction.
    pub(super) fn axis_value(&self, expr: &Expr) -> Result<DVec3> {
        let axis = self.vector_value(expr)?;
        math::unit_axis(axis).map_err(|e| Error::new(expr.span, e.into()))
    }

    fn value_unchecked(&self, expr: &Expr) -> Result<Value> {
        Ok(match &expr.kind {
            ExprKind::Number(x) => Value::Number(*x),
            ExprKind::Name(name) => self.name_value(name)?,
            ExprKind::Tuple(items) => self.tuple(expr, items)?,
            ExprKind::Negate(inner) => self.value_unchecked(inner)?.negate(),
            ExprKind::Unit(inner, unit) => {
                let factor = match unit {
                    Unit::Degrees => std::f64::consts::PI / 180.0,
                    Unit::Radians => 1.0,
                };
                match self.value_unchecked(inner)? {
                    Value::Number(x) => Value::Angle(x * factor),
                    Value::Angle(_) => return Err(Error::new(expr.span, ErrorKind::UnitTwice)),
                    other => return Err(type_error(inner, "a number", other)),
                }
            }
            ExprKind::Binary(op, left, right) => {
                let (l, r) = (self.value_unchecked(left)?, self.value_unchecked(right)?);
                value::binary(*op, l, r).map_err(|message| Error::new(expr.span, ErrorKind::Units(message)))?
            }
            ExprKind::Call(function, args) => self.call(expr, function, args)?,
        })
    }

    fn name_value(&self, name: &Name) -> Result<Value> {
        let unit = |x, y, z| Value::Quat(DQuat::from_xyzw(x, y, z, 0.0));
        Ok(match name.text.as_str() {
            "x" => Value::Vector(DVec3::X),
            "y" => Value::Vector(DVec3::Y),
            "z" => Value::Vector(DVec3::Z),
            "i" => unit(1.0, 0.0, 0.0),
            "j" => unit(0.0, 1.0, 0.0),
            "k" => unit(0.0, 0.0, 1.0),
            text => {
                if let Some((_, value)) = CONSTANTS.iter().find(|(c, _)| *c == text) {
                    return Ok(Value::Number(*value));
                }
                match self.names.get(text) {
                    Some((Entity::Frame(index), _)) => Value::Quat(last(&self.frames[*index].samples)),
                    Some((Entity::Vector(index), _)) => Value::Vector(last(&self.vectors[*index].samples)),
                    Some((Entity::Let(value), _)) => *value,
                    Some((Entity::Symbol(value), _)) => Value::Number(*value),
                    None => {
                        let known = ["x", "y", "z", "i", "j", "k", "pi", "tau", "deg", "rad"];
                        let keywords = crate::parser::KEYWORDS.into_iter();
                        let candidates = known.into_iter().chain(keywords).chain(self.names.keys().map(String::as_str));
                        let suggestion = suggest(text, candidates);
                        return Err(Error::new(
                            name.span,
                            ErrorKind::UnknownConstant { name: text.into(), suggestion },
                        ));
                    }
                }
            }
        })
    }

    /// `(x, y, z)` is a vector, `(w, x, y, z)` a quaternion, `(a, b)` the complex number
    /// `a + b i`, and three angles are Euler angles.
    fn tuple(&self, expr: &Expr, items: &[Expr]) -> Result<Value> {
        let values = items.iter().map(|item| self.value(item)).collect::<Result<Vec<_>>>()?;
        let numbers: Option<Vec<f64>> =
            values.iter().map(|v| if let Value::Number(x) = v { Some(*x) } else { None }).collect();
        let angles: Option<Vec<f64>> =
            values.iter().map(|v| if let Value::Angle(x) = v { Some(*x) } else { None }).collect();
        match (numbers.as_deref(), angles.as_deref()) {
            (Some(&[a, b]), _) => Ok(Value::Quat(DQuat::from_xyzw(b, 0.0, 0.0, a))),
            (Some(&[x, y, z]), _) => Ok(Value::Vector(DVec3::new(x, y, z))),
            (Some(&[w, x, y, z]), _) => Ok(Value::Quat(DQuat::from_xyzw(x, y, z, w))),
            (_, Some(&[a, b, c])) => Ok(Value::Angles([a, b, c])),
            (Some(_), _) => Err(Error::new(
                expr.span,
                ErrorKind::TupleLength {
                    what: "a tuple",
                    expected: if items.len() < 3 { 3 } else { 4 },
                    found: items.len(),
                },
            )),
            _ => {
                let (item, value) =
                    items.iter().zip(&values).find(|(_, v)| !matches!(v, Value::Number(_))).expect("not all numbers");
                match value {
                    Value::Angle(_) => Err(Error::new(item.span, ErrorKind::UnexpectedAngle)),
                    other => Err(type_error(item, "a number", *other)),
                }
            }
        }
    }

    fn call(&self, expr: &Expr, function: &Name, args: &[Expr]) -> Result<Value> {
        let Some(&(name, fewest, most, _)) = FUNCTIONS.iter().find(|(f, ..)| *f == function.text) else {
            let suggestion = suggest(&function.text, FUNCTIONS.iter().map(|(f, ..)| *f));
            return Err(Error::new(
                function.span,
                ErrorKind::UnknownFunction { name: function.text.clone(), suggestion },
            ));
        };
        let takes = (fewest..=most).contains(&args.len()) && (name != "euler" || args.len() != 4);
        if !takes {
            let error = ErrorKind::ArgumentCount { function: name.into(), expected: most, found: args.len() };
            return Err(Error::new(function.span, error));
        }
        // Trigonometric functions take an angle, or a plain number as radians.
        let radians = |expr: &Expr| -> Result<f64> {
            match self.value(expr)? {
                Value::Number(x) | Value::Angle(x) => Ok(x),
                other => Err(type_error(expr, "an angle", other)),
            }
        };
        let number = |x: f64| Ok(Value::Number(x));
        match name {
            "sin" => number(radians(&args[0])?.sin()),
            "cos" => number(radians(&args[0])?.cos()),
            "tan" => number(radians(&args[0])?.tan()),
            "sqrt" => number(self.number(&args[0])?.sqrt()),
            "asin" => number(self.number(&args[0])?.asin()),
            "acos" => number(self.number(&args[0])?.acos()),
            "atan" => number(self.number(&args[0])?.atan()),
            "atan2" => number(self.number(&args[0])?.atan2(self.number(&args[1])?)),
            "abs" => match self.value(&args[0])? {
                Value::Number(x) => number(x.abs()),
                Value::Angle(x) => Ok(Value::Angle(x.abs())),
                other => Err(type_error(&args[0], "a number", other)),
            },
            "exp" => match self.value(&args[0])? {
                Value::Number(x) => number(x.exp()),
                other => match other.as_quat() {
                    Some(q) => Ok(Value::Quat(math::exp(q))),
                    None => Err(type_error(&args[0], "a number or a quaternion", other)),
                },
            },
            "q" => {
                let axis = self.vector_value(&args[0])?;
                let angle = self.angle(&args[1])?;
                let q = math::quat_from_axis_angle(axis, angle).map_err(|e| Error::new(args[0].span, e.into()))?;
                Ok(Value::Quat(q))
            }
            "conj" => Ok(Value::Quat(self.quat_value(&args[0])?.conjugate())),
            "inv" => {
                let q = self.quat_value(&args[0])?;
                if q.length_squared() == 0.0 {
                    return Err(Error::new(args[0].span, ErrorKind::NotFinite(f64::INFINITY)));
                }
                Ok(Value::Quat(math::inverse(q)))
            }
            "norm" => match self.value(&args[0])? {
                Value::Vector(v) => number(v.length()),
                other => number(
                    other.as_quat().ok_or_else(|| type_error(&args[0], "a quaternion or vector", other))?.length(),
                ),
            },
            "normalize" => match self.value(&args[0])? {
                // A zero length gives NaN, which `value` reports as not finite.
                Value::Vector(v) => Ok(Value::Vector(v / v.length())),
                other => Ok(Value::Quat(math::normalized(
                    other.as_quat().ok_or_else(|| type_error(&args[0], "a quaternion or vector", other))?,
                ))),
            },
            "dot" => match (self.value(&args[0])?, self.value(&args[1])?) {
                (Value::Vector(a), Value::Vector(b)) => number(a.dot(b)),
                (a, b) => match (a.as_quat(), b.as_quat()) {
                    (Some(a), Some(b)) => number(a.dot(b)),
                    _ => Err(Error::new(
                        expr.span,
                        ErrorKind::Units(format!("cannot take the dot product of {} and {}", a.kind(), b.kind())),
                    )),
                },
            },
            "cross" => Ok(Value::Vector(self.vector_value(&args[0])?.cross(self.vector_value(&args[1])?))),
            "angle" if args.len() == 1 => {
                let q = self.unit_quat(&args[0])?;
                Ok(Value::Angle(math::rotation_angle_between(DQuat::IDENTITY, q)))
            }
            "angle" => match (self.value(&args[0])?, self.value(&args[1])?) {
                (Value::Vector(a), Value::Vector(b)) => Ok(Value::Angle(a.angle_between(b))),
                (Value::Quat(a), Value::Quat(b)) => Ok(Value::Angle(math::rotation_angle_between(a, b))),
                (a, b) => Err(Error::new(
                    expr.span,
                    ErrorKind::Units(format!(
                        "the angle is between two vectors or two orientations, not {} and {}",
                        a.kind(),
                        b.kind()
                    )),
                )),
            },
            "axis" => {
                let (axis, _) = self.unit_quat(&args[0])?.to_axis_angle();
                Ok(Value::Vector(axis))
            }
            "rotate" => Ok(Value::Vector(math::sandwich(self.quat_value(&args[0])?, self.vector_value(&args[1])?))),
            "rodrigues" => {
                let axis = self.axis_value(&args[0])?;
                Ok(Value::Vector(math::rodrigues(axis, self.angle(&args[1])?, self.vector_value(&args[2])?)))
            }
            "euler" => {
                let order = order_argument(&args[0])?;
                let sequence = sequence_argument(&args[1])?;
                let angles = if args.len() == 3 {
                    match self.value(&args[2])? {
                        Value::Angles(angles) => angles,
                        other => return Err(type_error(&args[2], "three angles", other)),
                    }
                } else {
                    [self.angle(&args[2])?, self.angle(&args[3])?, self.angle(&args[4])?]
                };
                Ok(Value::Quat(euler::to_quat(order, sequence, angles)))
            }
            "euler_angles" => {
                let q = self.unit_quat(&args[0])?;
                let order = order_argument(&args[1])?;
                let sequence = sequence_argument(&args[2])?;
                Ok(Value::Angles(euler::from_quat(order, sequence, q)))
            }
            "slerp" => {
                let (a, b) = (self.unit_quat(&args[0])?, self.unit_quat(&args[1])?);
                Ok(Value::Quat(math::slerp(a, b, self.number(&args[2])?)))
            }
            "nlerp" | "lerp" => {
                let (a, b) = (self.unit_quat(&args[0])?, self.unit_quat(&args[1])?);
                let t = self.number(&args[2])?;
                let b = math::nearer(a, b);
                Ok(Value::Quat(if name == "nlerp" { math::nlerp(a, b, t) } else { math::lerp(a, b, t) }))
            }
            "matrix" => Ok(Value::Matrix(DMat3::from_quat(self.unit_quat(&args[0])?))),
            "scalar" => number(self.quat_value(&args[0])?.w),
            "vec" => {
                let q = self.quat_value(&args[0])?;
                Ok(Value::Vector(DVec3::new(q.x, q.y, q.z)))
            }
            _ => unreachable!("every function of FUNCTIONS is evaluated"),
        }
    }
}

/// `extrinsic` or `intrinsic`, written as a word in a call.
fn order_argument(expr: &Expr) -> Result<euler::Order> {
    match word(expr) {
        Some("extrinsic") => Ok(euler::Order::Extrinsic),
        Some("intrinsic") => Ok(euler::Order::Intrinsic),
        _ => Err(Error::new(
            expr.span,
            ErrorKind::Expected {
                expected: "`extrinsic` or `intrinsic`".into(),
                found: "something else".into(),
                suggestion: None,
            },
        )),
    }
}

/// `xyz`, `zxz`, …, written as a word.
fn sequence_argument(expr: &Expr) -> Result<euler::Sequence> {
    word(expr)
        .and_then(euler::Sequence::parse)
        .ok_or_else(|| Error::new(expr.span, ErrorKind::BadSequence(word(expr).unwrap_or("").into())))
}

/// A name's text, for the words `euler` takes.
fn word(expr: &Expr) -> Option<&str> {
    match &expr.kind {
        ExprKind::Name(name) => Some(&name.text),
        _ => None,
    }
}

pub(super) fn sequence_of(name: &Name) -> Result<euler::Sequence> {
    euler::Sequence::parse(&name.text).ok_or_else(|| Error::new(name.span, ErrorKind::BadSequence(name.text.clone())))
}

pub(super) fn order_of(order: EulerOrder) -> euler::Order {
    match order {
        EulerOrder::Extrinsic => euler::Order::Extrinsic,
        EulerOrder::Intrinsic => euler::Order::Intrinsic,
    }
}

fn type_error(expr: &Expr, expected: &'static str, found: Value) -> Error {
    Error::new(expr.span, ErrorKind::Type { expected, found: found.kind() })
}
