//! The files the command line reads and the names it writes: lessons found in folders, read
//! within the size limit (from a file, a device or a pipe alike), recordings named after them.

use std::io::Read as _;
use std::path::{Path, PathBuf};

use anyhow::{Context as _, bail};

use crate::limits::MAX_LESSON_BYTES;
use crate::source::Source;

/// The lesson files named: files as they are, folders by their `*.lesson` files, in name order.
///
/// # Errors
///
/// If a path cannot be read, or a folder has no lessons.
pub fn lesson_files(inputs: &[PathBuf]) -> anyhow::Result<Vec<PathBuf>> {
    let mut files = Vec::new();
    for input in inputs {
        let metadata = std::fs::metadata(input).with_context(|| format!("cannot read {}", input.display()))?;
        if !metadata.is_dir() {
            files.push(input.clone());
            continue;
        }
        let mut found: Vec<PathBuf> = std::fs::read_dir(input)
            .with_context(|| format!("cannot read the folder {}", input.display()))?
            .map(|entry| entry.map(|e| e.path()))
            .collect::<Result<_, _>>()
            .with_context(|| format!("cannot read the folder {}", input.display()))?;
        found.retain(|path| path.extension().is_some_and(|ext| ext == "lesson") && path.is_file());
        if found.is_empty() {
            bail!("the folder {} has no .lesson files", input.display());
        }
        found.sort();
        files.extend(found);
    }
    Ok(files)
}

/// Reads a lesson file, at most [`MAX_LESSON_BYTES`] of it. The limit holds while reading, so
/// a device or a pipe that never ends (`/dev/zero`) is refused like a file that is too large.
///
/// # Errors
///
/// If the file cannot be read, or is longer than the limit.
pub fn read_lesson(file: &Path) -> anyhow::Result<Source> {
    let too_large = |size: String| {
        anyhow::anyhow!("{} has {size} bytes; a lesson may have at most {MAX_LESSON_BYTES} (16 MiB)", file.display())
    };
    let opened = std::fs::File::open(file).with_context(|| format!("cannot read {}", file.display()))?;
    // A regular file says its size: refused before it is read.
    if let Ok(metadata) = opened.metadata()
        && metadata.is_file()
        && metadata.len() > MAX_LESSON_BYTES
    {
        return Err(too_large(metadata.len().to_string()));
    }
    let mut bytes = Vec::new();
    opened
        .take(MAX_LESSON_BYTES + 1)
        .read_to_end(&mut bytes)
        .with_context(|| format!("cannot read {}", file.display()))?;
    if bytes.len() as u64 > MAX_LESSON_BYTES {
        return Err(too_large(format!("more than {MAX_LESSON_BYTES}")));
    }
    Ok(Source::from_bytes(file.display().to_string(), &bytes))
}

/// `<stem>.rrd`: only the lesson's file name is used, so a recording lands in the chosen folder
/// whatever the lesson is called.
#[must_use]
pub fn recording_name(lesson: &Path) -> PathBuf {
    PathBuf::from(format!("{}.rrd", stem(lesson)))
}

/// A lesson's file name without `.lesson`, never a name that means a folder (`..lesson` has the
/// stem `.`).
#[must_use]
pub fn stem(lesson: &Path) -> String {
    let stem = lesson.file_stem().map_or_else(String::new, |s| s.to_string_lossy().into_owned());
    if stem.is_empty() || stem.chars().all(|c| c == '.') { "lesson".to_owned() } else { stem }
}

/// Makes a folder and the folders above it, if they are not there already.
///
/// # Errors
///
/// If it cannot be made.
pub fn create_dir(dir: &Path) -> anyhow::Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create the folder {}", dir.display()))
}
