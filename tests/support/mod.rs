//! What the tests share: approximate equality that says by how much, and the real binary.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use glam::{DQuat, DVec3, DVec4};

/// Something with components to compare.
pub trait Components: Copy + std::fmt::Debug {
    /// The components, in a fixed order.
    fn components(self) -> Vec<f64>;
}

impl Components for DVec3 {
    fn components(self) -> Vec<f64> {
        self.to_array().to_vec()
    }
}

impl Components for DQuat {
    fn components(self) -> Vec<f64> {
        DVec4::from(self).to_array().to_vec()
    }
}

impl Components for f64 {
    fn components(self) -> Vec<f64> {
        vec![self]
    }
}

/// The largest component-wise difference.
pub fn max_difference<T: Components>(a: T, b: T) -> f64 {
    a.components().iter().zip(b.components()).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
}

/// Asserts `|a − b| ≤ tolerance` in every component, printing both values and the difference.
#[macro_export]
macro_rules! assert_close {
    ($a:expr, $b:expr, $tolerance:expr $(,)?) => {{
        let (a, b) = ($a, $b);
        let difference = $crate::support::max_difference(a, b);
        assert!(
            difference <= $tolerance,
            "assert_close failed\n  left:  {:?}\n  right: {:?}\n  max difference {:e} > tolerance {:e}\n  at {}:{}",
            a,
            b,
            difference,
            $tolerance,
            file!(),
            line!()
        );
    }};
}

/// Asserts that two quaternions are the same rotation: equal up to sign (q and −q rotate
/// every vector alike), printing both and the nearer difference.
#[macro_export]
macro_rules! assert_same_rotation {
    ($a:expr, $b:expr, $tolerance:expr $(,)?) => {{
        let (a, b): (glam::DQuat, glam::DQuat) = ($a, $b);
        let difference = $crate::support::max_difference(a, b).min($crate::support::max_difference(a, -b));
        assert!(
            difference <= $tolerance,
            "assert_same_rotation failed\n  left:  {:?}\n  right: {:?} (or its negative)\n  max difference {:e} > tolerance {:e}",
            a, b, difference, $tolerance
        );
    }};
}

/// The project's folder.
pub fn project() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// A path in the project.
pub fn project_path(relative: &str) -> PathBuf {
    project().join(relative)
}

/// Runs the real `quatlesson` binary in `dir`.
pub fn quatlesson(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_quatlesson"))
        .args(args)
        .current_dir(dir)
        .env("NO_COLOR", "1")
        .output()
        .expect("the binary runs")
}

/// Standard output as text.
pub fn stdout(output: &Output) -> String {
    String::from_utf8_lossy(&output.stdout).into_owned()
}

/// Standard error as text.
pub fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// The exit code, which must exist (no signal).
pub fn code(output: &Output) -> i32 {
    output.status.code().expect("exited, not killed")
}

/// A fresh temporary folder holding a copy of the given lessons.
pub fn folder_with(lessons: &[(&str, &str)]) -> tempfile::TempDir {
    let dir = tempfile::tempdir().expect("a temporary folder");
    for (name, text) in lessons {
        std::fs::write(dir.path().join(name), text).expect("write a lesson");
    }
    dir
}
