//! The state at the end of each step, as text (for people and snapshots) and as JSON (for
//! programs).
//!
//! The text is stable run to run: fixed precision, `-0` written `0`, names in the order the
//! lesson defines them. It leaves out the file's path, so a snapshot does not depend on the
//! folder it is checked from. [`read`] reads the text back, for comparing snapshots.

use glam::DVec3;
use serde::Serialize;

use crate::format::{fixed, quat_with, vec3_with};
use crate::model::{Lesson, Named};
use crate::value::Value;

/// The label of a quaternion in the text: components scalar first.
pub const QUAT_LABEL: &str = "(w, x, y, z)";
/// The label of a vector in the text.
pub const VEC_LABEL: &str = "(x, y, z)";

/// A lesson's values, as the text holds them.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Values {
    /// The lesson's title.
    pub title: String,
    /// Each step's values.
    pub steps: Vec<StepValues>,
}

/// One step's values.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct StepValues {
    /// The step's number, as written.
    pub number: String,
    /// Its title.
    pub title: String,
    /// Its lines: what (`frame body (w, x, y, z)`) and the value written.
    pub lines: Vec<(String, String)>,
}

/// One value of [`Values`], placed in its step.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Entry {
    /// The step's header as written, `step 2: Rotate`, or `header` before the first step.
    pub step: String,
    /// The step's number, by which steps are matched; empty for the header.
    pub step_number: String,
    /// What it is: `title`, `frame body (w, x, y, z)`, …
    pub name: String,
    /// The value, as written.
    pub value: String,
}

impl Values {
    /// A lesson's values.
    #[must_use]
    pub fn of(lesson: &Lesson) -> Self {
        let steps = lesson
            .steps
            .iter()
            .map(|step| {
                let mut lines = Vec::new();
                for (index, (frame, position)) in step.frames.iter().zip(&step.positions).enumerate() {
                    let parent = lesson.frames[index]
                        .parent
                        .map_or_else(String::new, |p| format!(" in {}", lesson.frames[p].name));
                    lines.push((format!("frame {} {QUAT_LABEL}{parent}", frame.name), quat_with(frame.value, fixed)));
                    lines.push((
                        format!("frame {} position {VEC_LABEL}{parent}", frame.name),
                        vec3_with(*position, fixed),
                    ));
                }
                for vector in &step.vectors {
                    let frame = lesson.frame_of_vector(&vector.name).map_or_else(String::new, |f| format!(" in {f}"));
                    lines.push((format!("vector {} {VEC_LABEL}{frame}", vector.name), vec3_with(vector.value, fixed)));
                }
                for named in &step.lets {
                    let label = match named.value.label() {
                        "" => String::new(),
                        label => format!(" {label}"),
                    };
                    lines.push((format!("let {}{label}", named.name), named.value.fixed()));
                }
                StepValues { number: step.index.to_string(), title: step.title.clone(), lines }
            })
            .collect();
        Self { title: lesson.title.clone(), steps }
    }

    /// The text: one block per step.
    #[must_use]
    pub fn text(&self) -> String {
        let mut out = format!("lesson: {}\n", self.title);
        for step in &self.steps {
            out.push_str(&format!("\n{}\n", step_header(step)));
            for (name, value) in &step.lines {
                out.push_str(&format!("  {name} = {value}\n"));
            }
        }
        out
    }

    /// Every value in order, each placed in its step, the titles included.
    #[must_use]
    pub fn entries(&self) -> Vec<Entry> {
        let mut out = vec![Entry {
            step: "header".into(),
            step_number: String::new(),
            name: "lesson".into(),
            value: self.title.clone(),
        }];
        for step in &self.steps {
            let header = step_header(step);
            let entry = |name: &str, value: &str| Entry {
                step: header.clone(),
                step_number: step.number.clone(),
                name: name.to_owned(),
                value: value.to_owned(),
            };
            out.push(entry("title", &step.title));
            out.extend(step.lines.iter().map(|(name, value)| entry(name, value)));
        }
        out
    }
}

fn step_header(step: &StepValues) -> String {
    format!("step {}: {}", step.number, step.title)
}

/// The values as text, one block per step.
#[must_use]
pub fn text(lesson: &Lesson) -> String {
    Values::of(lesson).text()
}

/// Reads a values text back. Steps are matched by number, so a renamed step shows as a changed
/// title; lines it does not know are kept whole, with an empty value.
#[must_use]
pub fn read(text: &str) -> Values {
    let mut values = Values { title: String::new(), steps: Vec::new() };
    for line in text.lines().filter(|line| !line.trim().is_empty()) {
        if let Some(rest) = line.strip_prefix("step ") {
            let (number, title) = rest.split_once(": ").unwrap_or((rest, ""));
            values.steps.push(StepValues { number: number.into(), title: title.into(), lines: Vec::new() });
            continue;
        }
        if values.steps.is_empty()
            && let Some(title) = line.strip_prefix("lesson: ")
        {
            values.title = title.to_owned();
            continue;
        }
        let (name, value) =
            line.trim().split_once(" = ").or_else(|| line.split_once(": ")).unwrap_or((line.trim(), ""));
        if let Some(step) = values.steps.last_mut() {
            step.lines.push((name.into(), value.into()));
        }
    }
    values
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
    /// What `data` read: each table's file, rows and columns, not its samples.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    tables: Vec<JsonTable<'a>>,
    steps: Vec<JsonStep<'a>>,
}

#[derive(Serialize)]
struct JsonTable<'a> {
    name: &'a str,
    file: &'a str,
    rows: usize,
    columns: Vec<JsonColumn<'a>>,
}

#[derive(Serialize)]
struct JsonColumn<'a> {
    name: &'a str,
    /// Its columns in the file, from 1.
    columns: Vec<usize>,
    unit: &'static str,
}

#[derive(Serialize)]
struct JsonStep<'a> {
    step: usize,
    title: &'a str,
    frames: InOrder,
    vectors: InOrder,
    values: InOrder,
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

/// Named things as a JSON object whose keys keep the lesson's order (serde_json's
/// `preserve_order`).
type InOrder = serde_json::Map<String, serde_json::Value>;

fn in_order<T: Serialize>(items: impl IntoIterator<Item = (String, T)>) -> InOrder {
    items.into_iter().map(|(name, item)| (name, serde_json::to_value(item).expect("plain numbers"))).collect()
}

#[derive(Serialize)]
struct JsonFrame<'a> {
    w: f64,
    x: f64,
    y: f64,
    z: f64,
    position: Xyz,
    #[serde(skip_serializing_if = "Option::is_none")]
    parent: Option<&'a str>,
    /// For a frame placed in a parent, its pose in the world.
    #[serde(skip_serializing_if = "Option::is_none")]
    world: Option<JsonPose>,
}

#[derive(Serialize)]
struct JsonPose {
    orientation: Wxyz,
    position: Xyz,
}

/// A value of the lesson: a number as itself, anything else as an object of its parts.
#[derive(Serialize)]
#[serde(untagged)]
enum JsonValue {
    Number(f64),
    Angle { rad: f64 },
    Angles { rad: [f64; 3] },
    Vector(Xyz),
    Quat(Wxyz),
    Matrix { rows: Vec<Vec<f64>> },
    Pose(JsonPose),
    Series { count: usize, min: f64, max: f64, mean: f64 },
}

impl From<DVec3> for Xyz {
    fn from(v: DVec3) -> Self {
        Self { x: v.x, y: v.y, z: v.z }
    }
}

impl From<glam::DQuat> for Wxyz {
    fn from(q: glam::DQuat) -> Self {
        Self { w: q.w, x: q.x, y: q.y, z: q.z }
    }
}

impl From<crate::math::pose::Pose> for JsonPose {
    fn from(pose: crate::math::pose::Pose) -> Self {
        Self { orientation: pose.q.into(), position: pose.p.into() }
    }
}

impl From<&Value> for JsonValue {
    fn from(value: &Value) -> Self {
        match *value {
            Value::Number(n) => Self::Number(n),
            Value::Angle(rad) => Self::Angle { rad },
            Value::Angles(rad) => Self::Angles { rad },
            Value::Vector(v) => Self::Vector(v.into()),
            Value::Quat(q) => Self::Quat(q.into()),
            Value::Matrix(_) | Value::Matrix4(_) => Self::Matrix { rows: value.rows().unwrap_or_default() },
            Value::Pose(p) => Self::Pose(p.into()),
            Value::Series(s) => Self::Series { count: s.count, min: s.min, max: s.max, mean: s.mean },
        }
    }
}

/// A step's frames, in the lesson's order: each its orientation `w, x, y, z`, its `position`,
/// and, placed in a parent, its `parent` and its pose in the `world`.
fn frames(lesson: &Lesson, step: &crate::model::Step) -> InOrder {
    // A frame's pose in the world at the end of the step: its own, then each parent's.
    let world_pose = |frame: usize| {
        let mut pose = crate::math::pose::Pose::IDENTITY;
        let mut at = Some(frame);
        // Parents come before their children, so the chain ends.
        while let Some(index) = at {
            let own = crate::math::pose::Pose { q: step.frames[index].value, p: step.positions[index] };
            pose = own.then(pose);
            at = lesson.frames[index].parent;
        }
        pose
    };
    in_order(step.frames.iter().zip(&step.positions).enumerate().map(|(index, (Named { name, value: q }, p))| {
        let parent = lesson.frames[index].parent.map(|parent| lesson.frames[parent].name.as_str());
        let world = parent.is_some().then(|| world_pose(index).into());
        let frame = JsonFrame { w: q.w, x: q.x, y: q.y, z: q.z, position: (*p).into(), parent, world };
        (name.clone(), frame)
    }))
}

impl<'a> From<&'a Lesson> for JsonLesson<'a> {
    fn from(lesson: &'a Lesson) -> Self {
        let steps = lesson
            .steps
            .iter()
            .map(|step| JsonStep {
                step: step.index,
                title: &step.title,
                frames: frames(lesson, step),
                vectors: in_order(step.vectors.iter().map(|v| (v.name.clone(), Xyz::from(v.value)))),
                values: in_order(step.lets.iter().map(|v| (v.name.clone(), JsonValue::from(&v.value)))),
                checks: step
                    .checks
                    .iter()
                    .map(|c| JsonCheck { line: c.line, text: &c.text, max_difference: c.max_difference })
                    .collect(),
            })
            .collect();
        let tables = lesson
            .tables
            .iter()
            .map(|table| JsonTable {
                name: &table.name,
                file: &table.file,
                rows: table.rows,
                columns: table
                    .columns
                    .iter()
                    .map(|c| JsonColumn {
                        name: &c.name,
                        columns: (c.first..c.first + c.width).collect(),
                        unit: c.unit.text(),
                    })
                    .collect(),
            })
            .collect();
        Self { lesson: &lesson.title, file: &lesson.file, tables, steps }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = "lesson: L\n\nstep 0: Start\n  frame body (w, x, y, z) = (1, 0, 0, 0)\n\nstep 1: Turn\n  vector v (x, y, z) = (0, 1, 0)\n";

    #[test]
    fn the_text_reads_back_as_written() {
        let values = read(TEXT);
        assert_eq!(values.title, "L");
        assert_eq!(values.steps[1].lines, [("vector v (x, y, z)".to_owned(), "(0, 1, 0)".to_owned())]);
        assert_eq!(values.text(), TEXT);
    }
}
