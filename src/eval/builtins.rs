//! The names the language gives a meaning: the axes, the quaternion units and the constants.
//! Nothing a lesson defines may take them.

use glam::{DQuat, DVec3};

use crate::value::Value;

/// A built-in name.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Builtin {
    /// The name.
    pub name: &'static str,
    /// What it names, for messages: "an axis".
    pub meaning: &'static str,
    /// Its value.
    pub value: Value,
}

/// Every built-in name.
pub const BUILTINS: [Builtin; 8] = [
    Builtin { name: "x", meaning: "an axis", value: Value::Vector(DVec3::X) },
    Builtin { name: "y", meaning: "an axis", value: Value::Vector(DVec3::Y) },
    Builtin { name: "z", meaning: "an axis", value: Value::Vector(DVec3::Z) },
    Builtin { name: "i", meaning: "a quaternion unit", value: Value::Quat(DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0)) },
    Builtin { name: "j", meaning: "a quaternion unit", value: Value::Quat(DQuat::from_xyzw(0.0, 1.0, 0.0, 0.0)) },
    Builtin { name: "k", meaning: "a quaternion unit", value: Value::Quat(DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0)) },
    Builtin { name: "pi", meaning: "a constant", value: Value::Number(std::f64::consts::PI) },
    Builtin { name: "tau", meaning: "a constant", value: Value::Number(std::f64::consts::TAU) },
];

/// The built-in name `name`, if it is one.
#[must_use]
pub fn get(name: &str) -> Option<&'static Builtin> {
    BUILTINS.iter().find(|b| b.name == name)
}
