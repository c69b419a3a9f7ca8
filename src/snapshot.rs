//! Snapshots of a lesson's values, kept beside it as `NAME.values`, so that a lesson never
//! changes silently. The same code serves `quatlesson snapshot` and the project's own tests.

use std::fmt;
use std::path::{Path, PathBuf};

/// Where the snapshot of a lesson is kept: beside it, with the extension `.values`.
#[must_use]
pub fn path_for(lesson: &Path) -> PathBuf {
    lesson.with_extension("values")
}

/// One difference between a kept snapshot and the values now.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Change {
    /// The step, as its header reads: `step 2: Rotate about the new local Y`.
    pub step: String,
    /// What changed: `frame body (w, x, y, z)`, `title`, …
    pub name: String,
    /// The kept value; `None` if it is new.
    pub old: Option<String>,
    /// The value now; `None` if it is gone.
    pub new: Option<String>,
}

impl fmt::Display for Change {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "  {}, {}:", self.step, self.name)?;
        writeln!(f, "    old {}", self.old.as_deref().unwrap_or("(none)"))?;
        write!(f, "    new {}", self.new.as_deref().unwrap_or("(none)"))
    }
}

/// The differences between a kept snapshot and the values now, in the order of the values.
/// Empty if they agree.
#[must_use]
pub fn diff(old: &str, new: &str) -> Vec<Change> {
    let old = entries(old);
    let new = entries(new);
    let mut changes = Vec::new();
    for entry in &new {
        match old.iter().find(|o| o.key() == entry.key()) {
            Some(o) if o.value == entry.value => {}
            found => changes.push(Change {
                step: entry.step.clone(),
                name: entry.name.clone(),
                old: found.map(|o| o.value.clone()),
                new: Some(entry.value.clone()),
            }),
        }
    }
    for entry in old.iter().filter(|o| !new.iter().any(|n| n.key() == o.key())) {
        changes.push(Change {
            step: entry.step.clone(),
            name: entry.name.clone(),
            old: Some(entry.value.clone()),
            new: None,
        });
    }
    changes
}

/// A line of a values text, placed in its step.
struct Entry {
    step: String,
    step_number: String,
    name: String,
    value: String,
}

impl Entry {
    fn key(&self) -> (&str, &str) {
        (&self.step_number, &self.name)
    }
}

/// Reads a values text (see [`crate::values::text`]) as entries. Steps are matched by number,
/// so a renamed step shows as a changed `title`; lines it does not know are kept whole.
fn entries(text: &str) -> Vec<Entry> {
    let mut out = Vec::new();
    let mut step = String::from("header");
    let mut step_number = String::new();
    for line in text.lines().filter(|line| !line.trim().is_empty()) {
        if let Some(rest) = line.strip_prefix("step ") {
            let (number, title) = rest.split_once(": ").unwrap_or((rest, ""));
            step = line.to_owned();
            step_number = number.to_owned();
            out.push(Entry {
                step: step.clone(),
                step_number: step_number.clone(),
                name: "title".into(),
                value: title.into(),
            });
            continue;
        }
        let (name, value) =
            line.trim().split_once(" = ").or_else(|| line.split_once(": ")).unwrap_or((line.trim(), ""));
        out.push(Entry {
            step: step.clone(),
            step_number: step_number.clone(),
            name: name.into(),
            value: value.into(),
        });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const OLD: &str = "lesson: L\n\nstep 0: Start\n  frame body (w, x, y, z) = (1, 0, 0, 0)\n\nstep 1: Turn\n  frame body (w, x, y, z) = (0.7, 0.7, 0, 0)\n  vector v (x, y, z) = (0, 1, 0)\n";

    #[test]
    fn equal_texts_have_no_changes() {
        assert_eq!(diff(OLD, OLD), []);
    }

    #[test]
    fn a_changed_value_names_its_step_and_name() {
        let new = OLD.replace("(0.7, 0.7, 0, 0)", "(0.5, 0.5, 0.5, 0.5)");
        let changes = diff(OLD, &new);
        assert_eq!(changes.len(), 1);
        assert_eq!(changes[0].step, "step 1: Turn");
        assert_eq!(changes[0].name, "frame body (w, x, y, z)");
        assert_eq!(changes[0].old.as_deref(), Some("(0.7, 0.7, 0, 0)"));
        assert_eq!(changes[0].new.as_deref(), Some("(0.5, 0.5, 0.5, 0.5)"));
    }

    #[test]
    fn added_removed_and_renamed() {
        let new = OLD.replace("  vector v (x, y, z) = (0, 1, 0)\n", "").replace("Turn", "Rotate")
            + "  vector w (x, y, z) = (1, 0, 0)\n";
        let changes = diff(OLD, &new);
        let names: Vec<_> = changes.iter().map(|c| (c.name.as_str(), c.old.is_some(), c.new.is_some())).collect();
        assert_eq!(
            names,
            [("title", true, true), ("vector w (x, y, z)", false, true), ("vector v (x, y, z)", true, false)]
        );
    }
}
