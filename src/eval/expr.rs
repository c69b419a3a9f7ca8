//! Expressions → [`Value`]s, and the kinds of value statements ask for.

use glam::{DQuat, DVec3};

use super::call::{not_a_quaternion, type_error};
use super::{Entity, Evaluator, Result, UNIT_TOLERANCE, arith, builtins};
use crate::error::{Error, ErrorKind};
use crate::limits::MAX_ANGLE_DEG;
use crate::math;
use crate::source::Span;
use crate::syntax::ast::{Expr, ExprKind, Name, Unit};
use crate::syntax::suggestion::suggest;
use crate::value::{Kind, Operator, Value};

impl Evaluator<'_> {
    /// The value of an expression, which must be finite.
    ///
    /// # Errors
    ///
    /// If it cannot be computed, or is not finite.
    pub fn value(&self, expr: &Expr) -> Result<Value> {
        let value = self.value_unchecked(expr)?;
        if let Some(bad) = value.first_not_finite() {
            return Err(Error::new(expr.span, ErrorKind::NotFinite(bad)));
        }
        Ok(value)
    }

    /// A plain number.
    ///
    /// # Errors
    ///
    /// If the value is not one.
    pub fn number(&self, expr: &Expr) -> Result<f64> {
        match self.value(expr)? {
            Value::Number(x) => Ok(x),
            Value::Angle(_) => Err(Error::new(expr.span, ErrorKind::UnexpectedAngle)),
            other => Err(type_error(expr, "a number", other)),
        }
    }

    /// An angle, in radians.
    ///
    /// # Errors
    ///
    /// If the value is not an angle, or past [`MAX_ANGLE_DEG`].
    pub fn angle(&self, expr: &Expr) -> Result<f64> {
        match self.value(expr)? {
            Value::Angle(a) if a.to_degrees().abs() > MAX_ANGLE_DEG => {
                Err(Error::new(expr.span, ErrorKind::AngleTooLarge { max_deg: MAX_ANGLE_DEG }))
            }
            Value::Angle(a) => Ok(a),
            Value::Number(_) => Err(Error::new(expr.span, ErrorKind::AngleWithoutUnit)),
            other => Err(type_error(expr, "an angle", other)),
        }
    }

    /// A vector.
    ///
    /// # Errors
    ///
    /// If the value is not one.
    pub fn vector_value(&self, expr: &Expr) -> Result<DVec3> {
        match self.value(expr)? {
            Value::Vector(v) => Ok(v),
            other => Err(type_error(expr, "a vector (x, y, z)", other)),
        }
    }

    /// Any quaternion (a number or a vector counts as one).
    ///
    /// # Errors
    ///
    /// If the value is none of these.
    pub fn quat_value(&self, expr: &Expr) -> Result<DQuat> {
        let value = self.value(expr)?;
        value.as_quat().ok_or_else(|| not_a_quaternion(expr, value))
    }

    /// A unit quaternion; within [`UNIT_TOLERANCE`] of unit length it is normalised. It must be
    /// written as a quaternion, or as the number `1` or `-1`: a vector `(x, y, z)` here is a
    /// mistake, not the pure quaternion.
    ///
    /// # Errors
    ///
    /// If the value is not a quaternion, or not unit.
    pub fn unit_quat(&self, expr: &Expr) -> Result<DQuat> {
        let q = match self.value(expr)? {
            Value::Quat(q) => q,
            // A number is the scalar quaternion (n, 0, 0, 0): `1` is the identity.
            Value::Number(n) => DQuat::from_xyzw(0.0, 0.0, 0.0, n),
            other => return Err(not_a_quaternion(expr, other)),
        };
        let norm = q.length();
        if (norm - 1.0).abs() > UNIT_TOLERANCE {
            return Err(Error::new(expr.span, ErrorKind::NotUnit { norm }));
        }
        Ok(q / norm)
    }

    /// A rotation axis, with a direction.
    ///
    /// # Errors
    ///
    /// If the value is not a vector, or has no direction.
    pub fn axis_value(&self, expr: &Expr) -> Result<DVec3> {
        let axis = self.vector_value(expr)?;
        math::unit_axis(axis).map_err(|e| Error::new(expr.span, e.into()))
    }

    /// A tolerance for comparing values, in their own units: a positive number, or, where the
    /// values are angles, an angle too (`within 0.5deg`). A plain number for angles is degrees
    /// if `plain_is_degrees`, radians otherwise. Returned in the values' units (radians for
    /// angles).
    ///
    /// # Errors
    ///
    /// If the value is not a positive number, or is an angle where the values are not.
    pub fn tolerance(&self, expr: &Expr, angles: bool, plain_is_degrees: bool) -> Result<f64> {
        let tolerance = match self.value(expr)? {
            Value::Number(x) if angles && plain_is_degrees => x.to_radians(),
            Value::Number(x) => x,
            Value::Angle(x) if angles => x,
            Value::Angle(_) => return Err(Error::new(expr.span, ErrorKind::UnexpectedAngle)),
            other => return Err(type_error(expr, "a number", other)),
        };
        if tolerance.is_nan() || tolerance <= 0.0 {
            return Err(Error::new(expr.span, ErrorKind::BadTolerance(tolerance)));
        }
        Ok(tolerance)
    }

    fn value_unchecked(&self, expr: &Expr) -> Result<Value> {
        Ok(match &expr.kind {
            ExprKind::Number(x) => Value::Number(*x),
            ExprKind::Name(name) => self.name_value(name)?,
            ExprKind::Tuple(items) => self.tuple(expr, items)?,
            ExprKind::Negate(inner) => self.value_unchecked(inner)?.negate(),
            ExprKind::Unit(inner, unit) => self.with_unit(expr, inner, *unit)?,
            ExprKind::Chain(first, rest) => {
                let mut value = self.value_unchecked(first)?;
                for (op, term) in rest {
                    // An error points at the chain up to the term that could not be combined.
                    let span = first.span.to(term.span);
                    value =
                        arith::binary(*op, value, self.value_unchecked(term)?).map_err(|kind| Error { span, kind })?;
                }
                value
            }
            ExprKind::Power(base, exponent) => {
                let (b, e) = (self.value_unchecked(base)?, self.value_unchecked(exponent)?);
                arith::binary(crate::value::Operator::Pow, b, e).map_err(|kind| Error { span: expr.span, kind })?
            }
            ExprKind::Call(function, args) => self.call(expr, function, args)?,
            ExprKind::Component(base, name) => match self.table_column(base, name)? {
                Some((table, column)) => self.column_series(table, column, expr.span)?,
                None => component(self.value_unchecked(base)?, name)?,
            },
        })
    }

    fn with_unit(&self, expr: &Expr, inner: &Expr, unit: Unit) -> Result<Value> {
        let value = self.value_unchecked(inner).map_err(|error| {
            let mixed = matches!(
                *error.kind,
                ErrorKind::Incompatible { op: Operator::Add | Operator::Sub, left: Kind::Angle, right: Kind::Number }
                    | ErrorKind::Incompatible {
                        op: Operator::Add | Operator::Sub,
                        left: Kind::Number,
                        right: Kind::Angle
                    }
            );
            match &inner.kind {
                ExprKind::Chain(_, rest) if mixed => {
                    let term = rest.last().map_or("", |(_, term)| self.source().slice(term.span)).to_owned();
                    let unit = self.source().slice(Span::new(inner.span.end, expr.span.end)).trim().to_owned();
                    Error::new(error.span, ErrorKind::UnitOverSum { unit, term })
                }
                _ => error,
            }
        })?;
        match value {
            Value::Number(x) => Ok(Value::Angle(x * unit.radians())),
            Value::Angle(_) => Err(Error::new(expr.span, ErrorKind::UnitTwice)),
            other => Err(type_error(inner, "a number", other)),
        }
    }

    /// The table and column `base.name` stands for, if `base` names a table.
    ///
    /// # Errors
    ///
    /// If the table has no such column.
    pub fn table_column(&self, base: &Expr, name: &Name) -> Result<Option<(usize, usize)>> {
        let ExprKind::Name(table) = &base.kind else { return Ok(None) };
        let Some((Entity::Table(index), _)) = self.names.entities.get(&table.text) else { return Ok(None) };
        let columns = &self.table(*index).columns;
        match columns.iter().position(|(spec, _)| spec.name == name.text) {
            Some(column) => Ok(Some((*index, column))),
            None => Err(Error::new(
                name.span,
                ErrorKind::NoColumnNamed {
                    table: table.text.clone(),
                    name: name.text.clone(),
                    columns: columns.iter().map(|(spec, _)| spec.name.clone()).collect(),
                },
            )),
        }
    }

    /// A table's column as a series, for `count`, `max`, `min` and `mean`.
    fn column_series(&self, table: usize, column: usize, span: crate::source::Span) -> Result<Value> {
        self.table(table).summary(column).map(Value::Series).ok_or_else(|| Error::new(span, ErrorKind::NotComparable))
    }

    fn name_value(&self, name: &Name) -> Result<Value> {
        if let Some((_, value)) = self.bound.borrow().iter().rev().find(|(bound, _)| *bound == name.text) {
            return Ok(*value);
        }
        if let Some(builtin) = builtins::get(&name.text) {
            return Ok(builtin.value);
        }
        match self.names.entities.get(&name.text) {
            Some((Entity::Frame(index), _)) => {
                self.frame_seen(*index).map(|pose| Value::Quat(pose.q)).ok_or_else(|| self.not_there(name))
            }
            Some((Entity::Vector(index), _)) => {
                self.vector_seen(*index).map(Value::Vector).ok_or_else(|| self.not_there(name))
            }
            Some((Entity::Let(value), _)) => self.sampled_seen(name).unwrap_or(Ok(*value)),
            Some((Entity::Symbol(value), _)) => Ok(Value::Number(*value)),
            Some((Entity::Table(index), _)) => Err(Error::new(
                name.span,
                ErrorKind::TableAsValue {
                    name: name.text.clone(),
                    columns: self.table(*index).columns.iter().map(|(spec, _)| spec.name.clone()).collect(),
                },
            )),
            Some((Entity::Function(_), _)) => {
                Err(Error::new(name.span, ErrorKind::FunctionAsValue { name: name.text.clone() }))
            }
            None => {
                let builtin = builtins::BUILTINS.iter().map(|b| b.name);
                let units = ["deg", "rad"].into_iter();
                let words = self.stop_words.iter().copied().chain(Unit::WORDS.iter().map(|(w, _)| *w));
                let names = self.names.entities.keys().map(String::as_str);
                let suggestion = suggest(&name.text, builtin.chain(units).chain(words).chain(names));
                let known = |part: &str| builtins::get(part).is_some() || self.names.entities.contains_key(part);
                let glued = name
                    .text
                    .char_indices()
                    .skip(1)
                    .map(|(at, _)| name.text.split_at(at))
                    .find(|(a, b)| known(a) && known(b))
                    .map(|(a, b)| (a.to_owned(), b.to_owned()));
                let kind = ErrorKind::UnknownConstant { name: name.text.clone(), suggestion, glued, later: None };
                Err(Error::new(name.span, kind))
            }
        }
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
}

/// One component of a value: `v.x`, `q.w`, `angles.2`, `speeds(b).max`.
fn component(value: Value, name: &Name) -> Result<Value> {
    let found = match (value, name.text.as_str()) {
        (Value::Vector(v), "x") => Some(Value::Number(v.x)),
        (Value::Vector(v), "y") => Some(Value::Number(v.y)),
        (Value::Vector(v), "z") => Some(Value::Number(v.z)),
        (Value::Quat(q), "w") => Some(Value::Number(q.w)),
        (Value::Quat(q), "x") => Some(Value::Number(q.x)),
        (Value::Quat(q), "y") => Some(Value::Number(q.y)),
        (Value::Quat(q), "z") => Some(Value::Number(q.z)),
        (Value::Angles(a), "1") => Some(Value::Angle(a[0])),
        (Value::Angles(a), "2") => Some(Value::Angle(a[1])),
        (Value::Angles(a), "3") => Some(Value::Angle(a[2])),
        (Value::Series(s), "min") => Some(s.figure(s.min)),
        (Value::Series(s), "max") => Some(s.figure(s.max)),
        (Value::Series(s), "mean") => Some(s.figure(s.mean)),
        (Value::Pose(p), "orientation") => Some(Value::Quat(p.q)),
        (Value::Pose(p), "position") => Some(Value::Vector(p.p)),
        _ => None,
    };
    found.ok_or_else(|| {
        let kind = value.kind();
        Error::new(name.span, ErrorKind::NoComponent { kind, name: name.text.clone(), components: components_of(kind) })
    })
}

/// The components a kind of value has, as they are written after its `.`.
pub(super) fn components_of(kind: Kind) -> &'static [&'static str] {
    match kind {
        Kind::Vector => &["x", "y", "z"],
        Kind::Quat => &["w", "x", "y", "z"],
        Kind::Angles => &["1", "2", "3"],
        Kind::Series => &["min", "max", "mean"],
        Kind::Pose => &["orientation", "position"],
        Kind::Number | Kind::Angle | Kind::Matrix | Kind::Matrix4 => &[],
    }
}
