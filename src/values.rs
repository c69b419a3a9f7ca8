//! The state at the end of each step, as text (for people and snapshots) and as JSON (for
//! programs).
//!
//! The text is stable run to run: fixed precision, `-0` written `0`, names in the order the
//! lesson defines them. It leaves out the file's path, so a snapshot does not depend on the
//! folder it is checked from.

use std::fmt::Write as _;

use glam::{DQuat, DVec3};
use serde::Serialize;
use serde::ser::SerializeMap as _;

use crate::format::{fixed, quat_with, vec3_with};
use crate::lesson::{Lesson, Named};
use crate::value::Value;

/// The label of a quaternion in the text: components scalar first.
pub const QUAT_LABEL: &str = "(w, x, y, z)";
/// The label of a vector in the text.
pub const VEC_LABEL: &str = "(x, y, z)";

/// The values as text, one block per step.
#[must_use]
pub fn text(lesson: &Lesson) -> String {
    let mut out = format!("lesson: {}\n", lesson.title);
    for step in &lesson.steps {
        let _ = write!(out, "\nstep {}: {}\n", step.index, step.title);
        for frame in &step.frames {
            let _ = writeln!(out, "  {}", frame_line(&frame.name, frame.value));
        }
        for vector in &step.vectors {
            let frame = lesson.vectors.iter().find(|v| v.name == vector.name).and_then(|v| v.frame.as_deref());
            let _ = writeln!(out, "  {}", vector_line(&vector.name, frame, vector.value));
        }
        for named in &step.lets {
            let (_, label) = named.value.components();
            let label = if label.is_empty() { String::new() } else { format!(" {label}") };
            let _ = writeln!(out, "  let {}{label} = {}", named.name, named.value.fixed());
        }
    }
    out
}

/// `frame body (w, x, y, z) = (…)`
#[must_use]
pub fn frame_line(name: &str, q: DQuat) -> String {
    format!("frame {name} {QUAT_LABEL} = {}", quat_with(q, fixed))
}

/// `vector v (x, y, z) = (…)`, or `vector p (x, y, z) in A = (…)` for coordinates in a frame.
#[must_use]
pub fn vector_line(name: &str, frame: Option<&str>, v: DVec3) -> String {
    let frame = frame.map_or_else(String::new, |f| format!(" in {f}"));
    format!("vector {name} {VEC_LABEL}{frame} = {}", vec3_with(v, fixed))
}

/// The values as pretty-printed JSON, full `f64` precision, keys in the lesson's order:
/// `{"lesson": …, "file": …, "steps": [{"step": 0, "title": …, "frames": {"body": {"w": …, …}},
/// "vectors": {"v": {"x": …, …}}, "values": {…}, "checks": […]}]}`.
#[must_use]
pub fn json(lesson: &Lesson) -> String {
    serde_json::to_string_pretty(&JsonLesson::from(lesson)).expect("the values are plain numbers and strings")
}

#[derive(Serialize)]
struct JsonLesson<'a> {
    lesson: &'a str,
    file: &'a str,
    steps: Vec<JsonStep<'a>>,
}

#[derive(Serialize)]
struct JsonStep<'a> {
    step: usize,
    title: &'a str,
    frames: InOrder<'a, DQuat>,
    vectors: InOrder<'a, DVec3>,
    values: InOrder<'a, Value>,
    checks: Vec<JsonCheck<'a>>,
}

#[derive(Serialize)]
struct JsonCheck<'a> {
    line: usize,
    text: &'a str,
    max_difference: f64,
}

#[derive(Serialize)]
struct Wxyz {
    w: f64,
    x: f64,
    y: f64,
    z: f64,
}

#[derive(Serialize)]
struct Xyz {
    x: f64,
    y: f64,
    z: f64,
}

/// Named values as a JSON object whose keys keep the lesson's order.
struct InOrder<'a, T>(&'a [Named<T>]);

impl Serialize for InOrder<'_, DQuat> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_map(Some(self.0.len()))?;
        for Named { name, value: q } in self.0 {
            map.serialize_entry(name, &Wxyz { w: q.w, x: q.x, y: q.y, z: q.z })?;
        }
        map.end()
    }
}

impl Serialize for InOrder<'_, DVec3> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_map(Some(self.0.len()))?;
        for Named { name, value: v } in self.0 {
            map.serialize_entry(name, &Xyz { x: v.x, y: v.y, z: v.z })?;
        }
        map.end()
    }
}

impl Serialize for InOrder<'_, Value> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_map(Some(self.0.len()))?;
        for Named { name, value } in self.0 {
            match *value {
                Value::Number(n) => map.serialize_entry(name, &n)?,
                Value::Angle(a) => map.serialize_entry(name, &serde_json::json!({ "rad": a }))?,
                Value::Vector(v) => map.serialize_entry(name, &Xyz { x: v.x, y: v.y, z: v.z })?,
                Value::Quat(q) => map.serialize_entry(name, &Wxyz { w: q.w, x: q.x, y: q.y, z: q.z })?,
                Value::Angles(a) => map.serialize_entry(name, &serde_json::json!({ "rad": a }))?,
                Value::Matrix(m) => {
                    let rows: Vec<[f64; 3]> = (0..3).map(|r| m.row(r).to_array()).collect();
                    map.serialize_entry(name, &serde_json::json!({ "rows": rows }))?;
                }
            }
        }
        map.end()
    }
}

impl<'a> From<&'a Lesson> for JsonLesson<'a> {
    fn from(lesson: &'a Lesson) -> Self {
        let steps = lesson
            .steps
            .iter()
            .map(|step| JsonStep {
                step: step.index,
                title: &step.title,
                frames: InOrder(&step.frames),
                vectors: InOrder(&step.vectors),
                values: InOrder(&step.lets),
                checks: step
                    .checks
                    .iter()
                    .map(|c| JsonCheck { line: c.line, text: &c.text, max_difference: c.max_difference })
                    .collect(),
            })
            .collect();
        Self { lesson: &lesson.title, file: &lesson.file, steps }
    }
}
