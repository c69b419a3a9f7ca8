//! The functions an expression may call, in one table: each with its name, how it is written,
//! how many arguments it takes and what it computes. Calls, argument-count errors, help and
//! "did you mean" all read this table; a new function is one entry and its `fn`.

use glam::{DMat3, DQuat, DVec3};

pub use super::call::Arity;
use super::call::{Call, type_error};
use super::{Entity, Evaluator, Result, geometry};
use crate::error::{Error, ErrorKind};
use crate::math::{self, euler};
use crate::model::{Followed, Plot};
use crate::syntax::ast::{Expr, ExprKind, Name};
use crate::value::{Series, Value};

/// A function of the language.
#[derive(Debug, Clone, Copy)]
pub struct Function {
    /// Its name.
    pub name: &'static str,
    /// How a call is written, one form per way to call it.
    pub forms: &'static [&'static str],
    /// What it gives.
    pub summary: &'static str,
    /// The numbers of arguments it takes.
    pub arity: Arity,
    /// Computes it.
    eval: fn(&Call<'_>) -> Result<Value>,
}

/// Every function, in the order the docs list them.
pub static FUNCTIONS: &[Function] = &[
    Function {
        name: "sqrt",
        forms: &["sqrt(x)"],
        summary: "the square root",
        arity: Arity::OneOf(&[1]),
        eval: |c| number(c.number(0)?.sqrt()),
    },
    Function {
        name: "sin",
        forms: &["sin(angle)"],
        summary: "the sine of an angle (or of radians)",
        arity: Arity::OneOf(&[1]),
        eval: |c| number(c.radians(0)?.sin()),
    },
    Function {
        name: "cos",
        forms: &["cos(angle)"],
        summary: "the cosine",
        arity: Arity::OneOf(&[1]),
        eval: |c| number(c.radians(0)?.cos()),
    },
    Function {
        name: "tan",
        forms: &["tan(angle)"],
        summary: "the tangent",
        arity: Arity::OneOf(&[1]),
        eval: |c| number(c.radians(0)?.tan()),
    },
    Function {
        name: "asin",
        forms: &["asin(x)"],
        summary: "the arcsine, in radians",
        arity: Arity::OneOf(&[1]),
        eval: |c| number(c.number(0)?.asin()),
    },
    Function {
        name: "acos",
        forms: &["acos(x)"],
        summary: "the arccosine, in radians",
        arity: Arity::OneOf(&[1]),
        eval: |c| number(c.number(0)?.acos()),
    },
    Function {
        name: "atan",
        forms: &["atan(x)"],
        summary: "the arctangent, in radians",
        arity: Arity::OneOf(&[1]),
        eval: |c| number(c.number(0)?.atan()),
    },
    Function {
        name: "atan2",
        forms: &["atan2(y, x)"],
        summary: "atan2(y, x), in radians",
        arity: Arity::OneOf(&[2]),
        eval: |c| number(c.number(0)?.atan2(c.number(1)?)),
    },
    Function { name: "abs", forms: &["abs(x)"], summary: "the absolute value", arity: Arity::OneOf(&[1]), eval: abs },
    Function {
        name: "exp",
        forms: &["exp(x)", "exp(q)"],
        summary: "e to a number, or the quaternion exponential e^q = e^w (cos|v| + v̂ sin|v|)",
        arity: Arity::OneOf(&[1]),
        eval: exp,
    },
    Function {
        name: "q",
        forms: &["q(axis, angle)"],
        summary: "cos(θ/2) + û sin(θ/2)",
        arity: Arity::OneOf(&[2]),
        eval: q,
    },
    Function {
        name: "conj",
        forms: &["conj(q)"],
        summary: "the conjugate w − x i − y j − z k",
        arity: Arity::OneOf(&[1]),
        eval: |c| Ok(Value::Quat(c.quat(0)?.conjugate())),
    },
    Function {
        name: "inv",
        forms: &["inv(q)"],
        summary: "the inverse q* / |q|²",
        arity: Arity::OneOf(&[1]),
        eval: inv,
    },
    Function {
        name: "norm",
        forms: &["norm(q)", "norm(v)"],
        summary: "the length of a quaternion or vector",
        arity: Arity::OneOf(&[1]),
        eval: norm,
    },
    Function {
        name: "normalize",
        forms: &["normalize(q)", "normalize(v)"],
        summary: "the quaternion or vector divided by its length",
        arity: Arity::OneOf(&[1]),
        eval: normalize,
    },
    Function {
        name: "dot",
        forms: &["dot(a, b)"],
        summary: "the dot product of two vectors or quaternions",
        arity: Arity::OneOf(&[2]),
        eval: dot,
    },
    Function {
        name: "cross",
        forms: &["cross(a, b)"],
        summary: "the cross product of two vectors",
        arity: Arity::OneOf(&[2]),
        eval: |c| Ok(Value::Vector(c.vector(0)?.cross(c.vector(1)?))),
    },
    Function {
        name: "angle",
        forms: &["angle(a, b)", "angle(q)"],
        summary: "between two vectors, or the rotation between two orientations; the rotation q turns by, the short way, 0° to 180°",
        arity: Arity::OneOf(&[1, 2]),
        eval: angle,
    },
    Function {
        name: "axis",
        forms: &["axis(q)"],
        summary: "the unit axis of a rotation quaternion",
        arity: Arity::OneOf(&[1]),
        eval: axis,
    },
    Function {
        name: "rotate",
        forms: &["rotate(q, v)"],
        summary: "the sandwich q v q⁻¹, a vector",
        arity: Arity::OneOf(&[2]),
        eval: |c| Ok(Value::Vector(math::sandwich(c.quat(0)?, c.vector(1)?))),
    },
    Function {
        name: "rodrigues",
        forms: &["rodrigues(axis, angle, v)"],
        summary: "v turned by the Rodrigues formula",
        arity: Arity::OneOf(&[3]),
        eval: |c| Ok(Value::Vector(math::rodrigues(c.axis(0)?, c.angle(1)?, c.vector(2)?))),
    },
    Function {
        name: "euler",
        forms: &["euler(extrinsic|intrinsic, SEQUENCE, angles)", "euler(extrinsic|intrinsic, SEQUENCE, θ1, θ2, θ3)"],
        summary: "the quaternion of three turns",
        arity: Arity::OneOf(&[3, 5]),
        eval: euler_quat,
    },
    Function {
        name: "euler_angles",
        forms: &["euler_angles(q, extrinsic|intrinsic, SEQUENCE)"],
        summary: "three angles that give q",
        arity: Arity::OneOf(&[3]),
        eval: |c| {
            let q = c.unit_quat(0)?;
            Ok(Value::Angles(euler::from_quat(c.order(1)?, c.sequence(2)?, q)))
        },
    },
    Function {
        name: "slerp",
        forms: &["slerp(a, b, t)"],
        summary: "along the shortest arc",
        arity: Arity::OneOf(&[3]),
        eval: |c| Ok(Value::Quat(math::slerp(c.unit_quat(0)?, c.unit_quat(1)?, c.number(2)?))),
    },
    Function {
        name: "nlerp",
        forms: &["nlerp(a, b, t)"],
        summary: "linear towards the nearer of ±b, normalised",
        arity: Arity::OneOf(&[3]),
        eval: |c| lerp(c, true),
    },
    Function {
        name: "lerp",
        forms: &["lerp(a, b, t)"],
        summary: "linear towards the nearer of ±b, not normalised",
        arity: Arity::OneOf(&[3]),
        eval: |c| lerp(c, false),
    },
    Function {
        name: "matrix",
        forms: &["matrix(q)"],
        summary: "the rotation matrix of a quaternion",
        arity: Arity::OneOf(&[1]),
        eval: |c| Ok(Value::Matrix(DMat3::from_quat(c.unit_quat(0)?))),
    },
    Function {
        name: "scalar",
        forms: &["scalar(q)"],
        summary: "a quaternion's scalar part w",
        arity: Arity::OneOf(&[1]),
        eval: |c| number(c.quat(0)?.w),
    },
    Function {
        name: "vec",
        forms: &["vec(q)"],
        summary: "a quaternion's vector part (x, y, z)",
        arity: Arity::OneOf(&[1]),
        eval: |c| {
            let q = c.quat(0)?;
            Ok(Value::Vector(DVec3::new(q.x, q.y, q.z)))
        },
    },
    Function {
        name: "speeds",
        forms: &["speeds(frame)"],
        summary: "what the frame's speed plot shows so far, the angle turned frame by frame: for `spread`, `max`, `min`, `mean`",
        arity: Arity::OneOf(&[1]),
        eval: |c| {
            frame_series(c, |frame| Plot::Followed { frame, quantity: Followed::Speed, curve: 0 }, "speed", "speeds")
        },
    },
    Function {
        name: "norms",
        forms: &["norms(frame)"],
        summary: "what the frame's norm plot shows so far, frame by frame",
        arity: Arity::OneOf(&[1]),
        eval: |c| {
            frame_series(c, |frame| Plot::Followed { frame, quantity: Followed::Norm, curve: 0 }, "norm", "norms")
        },
    },
    Function {
        name: "errors",
        forms: &["errors(frame)"],
        summary: "what an `integrate … against` plots so far, the frame's angle from the exact orientation step by step",
        arity: Arity::OneOf(&[1]),
        eval: |c| frame_series(c, |frame| Plot::Integration { frame }, "error", "errors"),
    },
    Function {
        name: "count",
        forms: &["count(series)"],
        summary: "how many values a series has: the rows of a table's column, the points of a plot",
        arity: Arity::OneOf(&[1]),
        eval: |c| c.series(0).map(|s| Value::Number(s.count as f64)),
    },
    Function {
        name: "sample",
        forms: &["sample(table.column, k)"],
        summary: "row k of a table's column, from 1: a number, or a vector for three columns; angular velocities in rad/s, accelerations in g, times in seconds",
        arity: Arity::OneOf(&[2]),
        eval: sample,
    },
    Function {
        name: "tilts",
        forms: &["tilts(frame)"],
        summary: "what an `integrate … fused with` plots so far, the frame's tilt from the gravity its accelerometer measures, at each sample at rest",
        arity: Arity::OneOf(&[1]),
        eval: |c| frame_series(c, |frame| Plot::Tilt { frame }, "tilt", "tilts"),
    },
    Function {
        name: "spread",
        forms: &["spread(series)"],
        summary: "the greatest value of a plotted series less the least: 0 for a flat line",
        arity: Arity::OneOf(&[1]),
        eval: |c| c.series(0).map(|s| s.figure(s.max - s.min)),
    },
    Function {
        name: "series",
        forms: &["series(NAME)"],
        summary: "every value `plot EXPRESSION as NAME` has plotted so far, for `max`, `min`, `mean`, `spread` and `count`",
        arity: Arity::OneOf(&[1]),
        eval: expression_series,
    },
    Function {
        name: "max",
        forms: &["max(series)", "max(a, b, …)"],
        summary: "the greatest value of a plotted series; or of two or more numbers, or angles",
        arity: Arity::AtLeast(1),
        eval: |c| extreme(c, f64::max, |s| s.max),
    },
    Function {
        name: "min",
        forms: &["min(series)", "min(a, b, …)"],
        summary: "the least value of a plotted series; or of two or more numbers, or angles",
        arity: Arity::AtLeast(1),
        eval: |c| extreme(c, f64::min, |s| s.min),
    },
    Function {
        name: "mean",
        forms: &["mean(series)", "mean(q1, q2, …)"],
        summary: "the mean of a plotted series; or of orientations, by the eigenvector method, whatever their signs",
        arity: Arity::AtLeast(1),
        eval: geometry::mean,
    },
    Function {
        name: "least_angle",
        forms: &["least_angle(q1, q2, …)"],
        summary: "the least angle between any two of these orientations: more than 0° when no two of them are the same rotation",
        arity: Arity::AtLeast(2),
        eval: geometry::least_angle,
    },
    Function {
        name: "f32",
        forms: &["f32(x)", "f32(v)", "f32(q)", "f32(M)"],
        summary: "a number, or each component of a vector, quaternion or matrix, rounded to single precision (f32, about 7 digits), as a program that stores it so holds it",
        arity: Arity::OneOf(&[1]),
        eval: geometry::single_precision,
    },
    Function {
        name: "weighted_mean",
        forms: &["weighted_mean(w1, q1, w2, q2, …)"],
        summary: "the mean of orientations, each counted by its weight",
        arity: Arity::Pairs,
        eval: geometry::weighted_mean,
    },
    Function {
        name: "swept",
        forms: &["swept(frame)", "swept(vector)", "swept(frame, step)", "swept(frame, lesson)"],
        summary: "the angle a frame turned through, or a vector's direction swept, in its last motion (or in every motion of the step or of the lesson so far), summed frame by frame along the way",
        arity: Arity::OneOf(&[1, 2]),
        eval: swept,
    },
    Function {
        name: "log",
        forms: &["log(q)"],
        summary: "the logarithm, ln|q| + v̂ acos(w/|q|): exp(log(q)) = q, and log(q(û, θ)) = û θ/2",
        arity: Arity::OneOf(&[1]),
        eval: |c| Ok(Value::Quat(math::logs::log(c.quat(0)?))),
    },
    Function {
        name: "rotvec",
        forms: &["rotvec(q)"],
        summary: "the rotation vector θ û of a rotation, the short way: from_rotvec(rotvec(q)) = ±q",
        arity: Arity::OneOf(&[1]),
        eval: |c| Ok(Value::Vector(math::logs::rotvec(c.unit_quat(0)?))),
    },
    Function {
        name: "from_rotvec",
        forms: &["from_rotvec(v)"],
        summary: "the rotation by |v| about v: exp(v/2) = q(v, |v|)",
        arity: Arity::OneOf(&[1]),
        eval: |c| Ok(Value::Quat(math::logs::from_rotvec(c.vector(0)?))),
    },
    Function {
        name: "align",
        forms: &["align(q, reference)"],
        summary: "whichever of q and −q is nearer to the reference: the same rotation, on its side",
        arity: Arity::OneOf(&[2]),
        eval: |c| Ok(Value::Quat(math::nearer(c.quat(1)?, c.quat(0)?))),
    },
    Function {
        name: "sign",
        forms: &["sign(x)"],
        summary: "1 for a positive number, −1 for a negative one, 0 for zero",
        arity: Arity::OneOf(&[1]),
        eval: geometry::sign,
    },
    Function {
        name: "columns",
        forms: &["columns(a, b, c)"],
        summary: "the matrix whose columns are the three vectors",
        arity: Arity::OneOf(&[3]),
        eval: |c| Ok(Value::Matrix(DMat3::from_cols(c.vector(0)?, c.vector(1)?, c.vector(2)?))),
    },
    Function {
        name: "rows",
        forms: &["rows(a, b, c)"],
        summary: "the matrix whose rows are the three vectors",
        arity: Arity::OneOf(&[3]),
        eval: |c| Ok(Value::Matrix(DMat3::from_cols(c.vector(0)?, c.vector(1)?, c.vector(2)?).transpose())),
    },
    Function {
        name: "transpose",
        forms: &["transpose(M)"],
        summary: "the matrix with rows and columns swapped: for a rotation, its inverse",
        arity: Arity::OneOf(&[1]),
        eval: |c| c.matrix(0).map(|m| Value::Matrix(m.transpose())),
    },
    Function {
        name: "det",
        forms: &["det(M)"],
        summary: "the determinant: 1 for a rotation, −1 for a reflection",
        arity: Arity::OneOf(&[1]),
        eval: |c| c.matrix(0).map(|m| Value::Number(m.determinant())),
    },
    Function {
        name: "matrix4",
        forms: &["matrix4(pose)", "matrix4(q)"],
        summary: "the 4×4 homogeneous matrix of a pose (or of a rotation at the origin): its rotation matrix, its position in the last column, (0, 0, 0, 1) below; M · (x, y, z) moves a point",
        arity: Arity::OneOf(&[1]),
        eval: geometry::homogeneous,
    },
    Function {
        name: "entry",
        forms: &["entry(M, row, column)"],
        summary: "one entry of a matrix, 3×3 or 4×4, rows and columns counted from 1",
        arity: Arity::OneOf(&[3]),
        eval: geometry::entry,
    },
    Function {
        name: "quat",
        forms: &["quat(M)"],
        summary: "the unit quaternion of a rotation matrix (w ≥ 0), robust near 180°; a matrix that is not a rotation is an error",
        arity: Arity::OneOf(&[1]),
        eval: geometry::quat_of_matrix,
    },
    Function {
        name: "pose",
        forms: &["pose(q, p)", "pose(frame)"],
        summary: "an orientation q and a position p together; or a frame's, in its parent's coordinates. Poses compose by `*`",
        arity: Arity::OneOf(&[1, 2]),
        eval: geometry::pose,
    },
    Function {
        name: "dh",
        forms: &["dh(θ, d, a, α)"],
        summary: "the pose of a robot arm's link by its Denavit–Hartenberg parameters: Rot_z(θ) Trans_z(d) Trans_x(a) Rot_x(α)",
        arity: Arity::OneOf(&[4]),
        eval: geometry::dh,
    },
    Function {
        name: "world_pose",
        forms: &["world_pose(frame)"],
        summary: "a frame's pose in the world: its own, carried by its parents'",
        arity: Arity::OneOf(&[1]),
        eval: |c| geometry::frame_pose(c).map(Value::Pose),
    },
    Function {
        name: "world_orientation",
        forms: &["world_orientation(frame)"],
        summary: "a frame's orientation in the world",
        arity: Arity::OneOf(&[1]),
        eval: |c| geometry::frame_pose(c).map(|p| Value::Quat(p.q)),
    },
    Function {
        name: "world_position",
        forms: &["world_position(frame)"],
        summary: "where a frame's origin is in the world",
        arity: Arity::OneOf(&[1]),
        eval: |c| geometry::frame_pose(c).map(|p| Value::Vector(p.p)),
    },
    Function {
        name: "position",
        forms: &["position(frame)"],
        summary: "where a frame's origin is, in its parent's coordinates",
        arity: Arity::OneOf(&[1]),
        eval: geometry::position,
    },
    Function {
        name: "carry",
        forms: &["carry(frame, point)", "carry(pose, point)"],
        summary: "where a point fixed in a frame, given in its coordinates, is in the world (or in the coordinates a pose is given in): q p q⁻¹ + position",
        arity: Arity::OneOf(&[2]),
        eval: geometry::carry,
    },
];

/// The function called `name`.
#[must_use]
pub fn get(name: &str) -> Option<&'static Function> {
    FUNCTIONS.iter().find(|f| f.name == name)
}

impl Evaluator<'_> {
    /// The value of a call.
    pub(super) fn call(&self, expr: &Expr, function: &Name, args: &[Expr]) -> Result<Value> {
        if let Some(result) = self.call_definition(expr, function, args) {
            return result;
        }
        let Some(definition) = get(&function.text) else {
            return Err(self.unknown_function(function));
        };
        if !definition.arity.accepts(args.len()) {
            return Err(Error::new(function.span, definition.argument_count(args.len())));
        }
        (definition.eval)(&Call { ev: self, expr, args })
    }
}

impl Function {
    /// The error for a call with `found` arguments, which this function does not take.
    pub(super) fn argument_count(&self, found: usize) -> ErrorKind {
        ErrorKind::ArgumentCount {
            function: self.name,
            takes: self.arity.describe(),
            short: self.arity.short(),
            plural: self.arity.plural(),
            forms: self.forms,
            found,
        }
    }
}

#[expect(clippy::unnecessary_wraps, reason = "the shape every function's result has")]
fn number(x: f64) -> Result<Value> {
    Ok(Value::Number(x))
}

/// `series(NAME)`: an expression plot's values.
fn expression_series(c: &Call<'_>) -> Result<Value> {
    c.ev.whole_motion(c.expr.span, "series")?;
    let arg = &c.args[0];
    let Some(name) = arg.word() else { return Err(type_error(arg, "the name a `plot … as NAME` gave", c.value(0)?)) };
    c.ev.expression_series(name).map(Value::Series).ok_or_else(|| {
        let kind = ErrorKind::NotAnExpressionPlot { name: name.to_owned() };
        Error::new(arg.span, kind)
    })
}

/// `max` or `min`: of a series' values, or of the arguments, all numbers or all angles.
fn extreme(c: &Call<'_>, pick: fn(f64, f64) -> f64, of_series: fn(&Series) -> f64) -> Result<Value> {
    if c.args.len() == 1 {
        return c.series(0).map(|s| s.figure(of_series(&s)));
    }
    let first = c.value(0)?;
    let mut best = match first {
        Value::Number(x) | Value::Angle(x) => x,
        other => return Err(type_error(&c.args[0], "a number or an angle", other)),
    };
    for n in 1..c.args.len() {
        best = match (first, c.value(n)?) {
            (Value::Number(_), Value::Number(x)) | (Value::Angle(_), Value::Angle(x)) => pick(best, x),
            (Value::Angle(_), other) => return Err(type_error(&c.args[n], "an angle, as the first is", other)),
            (_, other) => return Err(type_error(&c.args[n], "a number, as the first is", other)),
        };
    }
    Ok(if matches!(first, Value::Angle(_)) { Value::Angle(best) } else { Value::Number(best) })
}

fn abs(c: &Call<'_>) -> Result<Value> {
    match c.value(0)? {
        Value::Number(x) => number(x.abs()),
        Value::Angle(x) => Ok(Value::Angle(x.abs())),
        other => Err(type_error(&c.args[0], "a number", other)),
    }
}

fn exp(c: &Call<'_>) -> Result<Value> {
    match c.value(0)? {
        Value::Number(x) => number(x.exp()),
        other => match other.as_quat() {
            Some(q) => Ok(Value::Quat(math::exp(q))),
            None => Err(type_error(&c.args[0], "a number or a quaternion", other)),
        },
    }
}

fn q(c: &Call<'_>) -> Result<Value> {
    let axis = c.vector(0)?;
    let angle = c.angle(1)?;
    let q = math::quat_from_axis_angle(axis, angle).map_err(|e| Error::new(c.args[0].span, e.into()))?;
    Ok(Value::Quat(q))
}

fn inv(c: &Call<'_>) -> Result<Value> {
    if let Value::Pose(pose) = c.value(0)? {
        return Ok(Value::Pose(pose.inverse()));
    }
    inverse_of(c.quat(0)?).map(Value::Quat).map_err(|kind| Error { span: c.args[0].span, kind })
}

/// `q⁻¹`; zero has none.
pub(super) fn inverse_of(q: DQuat) -> std::result::Result<DQuat, Box<ErrorKind>> {
    if q.length_squared() == 0.0 {
        return Err(Box::new(ErrorKind::NotFinite(f64::INFINITY)));
    }
    Ok(math::inverse(q))
}

fn norm(c: &Call<'_>) -> Result<Value> {
    norm_of(c.value(0)?).map_err(|kind| Error { span: c.args[0].span, kind })
}

/// The length of a vector or quaternion.
pub(super) fn norm_of(value: Value) -> std::result::Result<Value, Box<ErrorKind>> {
    match value {
        Value::Vector(v) => Ok(Value::Number(v.length())),
        other => match other.as_quat() {
            Some(q) => Ok(Value::Number(q.length())),
            None => Err(Box::new(ErrorKind::Type { expected: "a quaternion or vector", found: other.kind() })),
        },
    }
}

fn normalize(c: &Call<'_>) -> Result<Value> {
    // A value of the wrong kind is the argument's fault; one too short, the call's.
    normalized_value(c.value(0)?).map_err(|kind| {
        let span = if matches!(*kind, ErrorKind::Type { .. }) { c.args[0].span } else { c.expr.span };
        Error { span, kind }
    })
}

/// A vector or quaternion divided by its length. Too short, its direction would be rounding
/// noise (or NaN, for zero): refused, not guessed.
pub(super) fn normalized_value(value: Value) -> std::result::Result<Value, Box<ErrorKind>> {
    let no_direction = |what: &'static str, length: f64| Box::new(ErrorKind::NoDirection { what, length });
    match value {
        // Its largest component stands for a length that underflows to 0.
        Value::Vector(v) if v.length() < math::MIN_AXIS_LENGTH => {
            Err(no_direction("vector", if v.length() > 0.0 { v.length() } else { v.abs().max_element() }))
        }
        Value::Vector(v) => Ok(Value::Vector(v / v.length())),
        other => {
            let Some(q) = other.as_quat() else {
                return Err(Box::new(ErrorKind::Type { expected: "a quaternion or vector", found: other.kind() }));
            };
            if q.length() < math::MIN_AXIS_LENGTH {
                return Err(no_direction("quaternion", q.length()));
            }
            Ok(Value::Quat(math::normalized(q)))
        }
    }
}

fn dot(c: &Call<'_>) -> Result<Value> {
    dot_of(c.value(0)?, c.value(1)?).map_err(|kind| Error { span: c.expr.span, kind })
}

/// The dot product of two vectors, or of two quaternions (a number or vector counts as one).
pub(super) fn dot_of(a: Value, b: Value) -> std::result::Result<Value, Box<ErrorKind>> {
    match (a, b) {
        (Value::Vector(a), Value::Vector(b)) => Ok(Value::Number(a.dot(b))),
        (a, b) => match (a.as_quat(), b.as_quat()) {
            (Some(p), Some(q)) => Ok(Value::Number(p.dot(q))),
            _ => Err(Box::new(ErrorKind::DotOf { left: a.kind(), right: b.kind() })),
        },
    }
}

fn angle(c: &Call<'_>) -> Result<Value> {
    if c.args.len() == 1 {
        let q = c.unit_quat(0)?;
        return Ok(Value::Angle(math::rotation_angle_between(DQuat::IDENTITY, q)));
    }
    match (c.value(0)?, c.value(1)?) {
        (Value::Vector(a), Value::Vector(b)) => {
            Ok(Value::Angle(angle_of_vectors(a, b).map_err(|kind| Error { span: c.expr.span, kind })?))
        }
        (Value::Quat(a), Value::Quat(b)) => Ok(Value::Angle(math::rotation_angle_between(a, b))),
        // Where a unit quaternion is wanted, 1 and −1 are the identity.
        (Value::Quat(_), Value::Number(_)) | (Value::Number(_), Value::Quat(_)) => {
            Ok(Value::Angle(math::rotation_angle_between(c.unit_quat(0)?, c.unit_quat(1)?)))
        }
        (a, b) => Err(Error::new(c.expr.span, ErrorKind::AngleOf { left: a.kind(), right: b.kind() })),
    }
}

/// The angle between two vectors; a vector too short to have a direction has no angle to
/// another, where atan2(0, 0) would say 0°.
pub(super) fn angle_of_vectors(a: DVec3, b: DVec3) -> std::result::Result<f64, Box<ErrorKind>> {
    for v in [a, b] {
        if v.length() < math::MIN_AXIS_LENGTH {
            let length = if v.length() > 0.0 { v.length() } else { v.abs().max_element() };
            return Err(Box::new(ErrorKind::NoDirection { what: "vector", length }));
        }
    }
    Ok(math::angle_between(a, b))
}

/// The axis of the short way round, as `angle(q)` gives its angle, so `q(axis(q), angle(q))` is
/// `q` or `−q`.
fn axis(c: &Call<'_>) -> Result<Value> {
    match math::axis_angle(c.unit_quat(0)?) {
        Some((axis, _)) => Ok(Value::Vector(axis)),
        None => Err(Error::new(c.args[0].span, ErrorKind::NoAxis)),
    }
}

fn euler_quat(c: &Call<'_>) -> Result<Value> {
    let order = c.order(0)?;
    let sequence = c.sequence(1)?;
    let angles = if c.args.len() == 3 {
        match c.value(2)? {
            Value::Angles(angles) => angles,
            other => return Err(type_error(&c.args[2], "three angles", other)),
        }
    } else {
        [c.angle(2)?, c.angle(3)?, c.angle(4)?]
    };
    Ok(Value::Quat(euler::to_quat(order, sequence, angles)))
}

fn lerp(c: &Call<'_>, normalise: bool) -> Result<Value> {
    let (a, b) = (c.unit_quat(0)?, c.unit_quat(1)?);
    let t = c.number(2)?;
    let b = math::nearer(a, b);
    Ok(Value::Quat(if normalise { math::nlerp(a, b, t) } else { math::lerp(a, b, t) }))
}

/// `speeds(frame)`, `norms(frame)`, `errors(frame)`, `tilts(frame)`: the plot `of` the frame,
/// which `plot FRAME WHAT` (or `integrate`) draws, as `function` sums it up.
fn frame_series(c: &Call<'_>, of: fn(String) -> Plot, what: &'static str, function: &'static str) -> Result<Value> {
    c.ev.whole_motion(c.expr.span, function)?;
    match c.entity(0, "frame")? {
        Entity::Frame(index) => {
            let frame = c.ev.frames()[index].name.clone();
            c.ev.series_of_plot(&of(frame.clone()))
                .map(Value::Series)
                .ok_or_else(|| Error::new(c.args[0].span, ErrorKind::NotPlotted { frame, what }))
        }
        other => Err(super::wrong_kind(c.args[0].word_name().expect("a name"), other, "frame")),
    }
}

/// `sample(table.column, k)`.
fn sample(c: &Call<'_>) -> Result<Value> {
    let column = match &c.args[0].kind {
        ExprKind::Component(base, name) => c.ev.table_column(base, name)?,
        _ => None,
    };
    let Some((table, column)) = column else {
        return Err(type_error(&c.args[0], "a table's column, such as `imu.gyro`", c.value(0)?));
    };
    let rows = c.ev.table(table).rows;
    let k = c.number(1)?;
    if k.fract() != 0.0 || !(1.0..=rows as f64).contains(&k) {
        return Err(Error::new(c.args[1].span, ErrorKind::SampleIndex { found: k, rows }));
    }
    Ok(match c.ev.table(table).sample(column, k as usize - 1) {
        crate::data::Sample::Number(x) => Value::Number(x),
        crate::data::Sample::Vector(v) => Value::Vector(v),
    })
}

/// `swept(frame)`, `swept(vector)`, and with `step` or `lesson` after it.
fn swept(c: &Call<'_>) -> Result<Value> {
    c.ev.whole_motion(c.expr.span, "swept")?;
    let span = match c.args.get(1) {
        None => super::Swept::LastMotion,
        Some(arg) => match arg.word() {
            Some("step") => super::Swept::Step,
            Some("lesson") => super::Swept::Lesson,
            _ => {
                let kind = ErrorKind::Expected {
                    expected: "`step` or `lesson`: the motions to sum".into(),
                    found: arg.word().map_or_else(|| "something else".into(), |w| format!("`{w}`")),
                    suggestion: arg.word().and_then(|w| crate::syntax::suggestion::suggest(w, ["step", "lesson"])),
                };
                return Err(Error::new(arg.span, kind));
            }
        },
    };
    let (swept, name) = match c.entity(0, "frame or vector")? {
        Entity::Frame(index) => (c.ev.swept_by_frame(index, span), &c.ev.frames()[index].name),
        Entity::Vector(index) => (c.ev.swept_by_vector(index, span), &c.ev.vectors()[index].name),
        other => return Err(super::wrong_kind(c.args[0].word_name().expect("a name"), other, "frame or vector")),
    };
    swept.map(Value::Angle).ok_or_else(|| Error::new(c.args[0].span, ErrorKind::NeverMoved(name.clone())))
}
