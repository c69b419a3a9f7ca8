//! Snapshots of a lesson's values, kept beside it as `NAME.values`, so that a lesson never
//! changes silently. The same code serves `quatlesson snapshot` and the project's own tests.

use std::fmt;
use std::path::{Path, PathBuf};

use super::values::{Entry, Values};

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

/// The differences between kept values and the values now, in the order of the values. Empty
/// if they agree.
#[must_use]
pub fn diff(old: &Values, new: &Values) -> Vec<Change> {
    let old = old.entries();
    let new = new.entries();
    let key = |e: &Entry| (e.step_number.clone(), e.name.clone());
    let mut changes = Vec::new();
    for entry in &new {
        match old.iter().find(|o| key(o) == key(entry)) {
            Some(o) if o.value == entry.value => {}
            found => changes.push(Change {
                step: entry.step.clone(),
                name: entry.name.clone(),
                old: found.map(|o| o.value.clone()),
                new: Some(entry.value.clone()),
            }),
        }
    }
    for entry in old.iter().filter(|o| !new.iter().any(|n| key(n) == key(o))) {
        changes.push(Change {
            step: entry.step.clone(),
            name: entry.name.clone(),
            old: Some(entry.value.clone()),
            new: None,
        });
    }
    changes
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::output::values::read;

    const OLD: &str = "lesson: L\n\nstep 0: Start\n  frame body (w, x, y, z) = (1, 0, 0, 0)\n\nstep 1: Turn\n  frame body (w, x, y, z) = (0.7, 0.7, 0, 0)\n  vector v (x, y, z) = (0, 1, 0)\n";

    fn changes(old: &str, new: &str) -> Vec<Change> {
        diff(&read(old), &read(new))
    }

    #[test]
    fn equal_texts_have_no_changes() {
        assert_eq!(changes(OLD, OLD), []);
    }

    #[test]
    fn a_changed_value_names_its_step_and_name() {
        let new = OLD.replace("(0.7, 0.7, 0, 0)", "(0.5, 0.5, 0.5, 0.5)");
        let changes = changes(OLD, &new);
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
        let changes = changes(OLD, &new);
        let names: Vec<_> = changes.iter().map(|c| (c.name.as_str(), c.old.is_some(), c.new.is_some())).collect();
        assert_eq!(
            names,
            [("title", true, true), ("vector w (x, y, z)", false, true), ("vector v (x, y, z)", true, false)]
        );
    }
}
