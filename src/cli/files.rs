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
        let mut found = lessons_in(std::slice::from_ref(input))?;
        if input.is_dir() {
            // What cannot be read as a file (a pipe, a dangling link) is not a lesson here.
            found.retain(|path| path.is_file());
        }
        if found.is_empty() {
            bail!("the folder {} has no .lesson files", input.display());
        }
        files.extend(found);
    }
    Ok(files)
}

/// The lesson files named, where a folder may have none: every `*.lesson` entry of a folder
/// that is not a folder itself, so that `serve --watch` can say why a pipe or a link is not read.
///
/// # Errors
///
/// If a path cannot be read.
pub fn lessons_in(inputs: &[PathBuf]) -> anyhow::Result<Vec<PathBuf>> {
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
        found.retain(|path| path.extension().is_some_and(|ext| ext == "lesson") && !path.is_dir());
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

/// The folders the lessons named are in, resolved: a folder named, or the folder of a file named.
/// `serve` reads no lesson outside them.
#[must_use]
pub fn lesson_folders(inputs: &[PathBuf]) -> Vec<PathBuf> {
    let mut folders: Vec<PathBuf> = inputs
        .iter()
        .map(|input| {
            let folder = if input.is_dir() {
                input.clone()
            } else {
                input.parent().filter(|p| !p.as_os_str().is_empty()).map_or_else(|| PathBuf::from("."), Path::to_owned)
            };
            std::fs::canonicalize(&folder).unwrap_or(folder)
        })
        .collect();
    folders.sort();
    folders.dedup();
    folders
}

/// Reads a lesson that is served to a class, as [`read_lesson`] does, if it is a regular file
/// inside one of `folders`: a link to a file elsewhere (a key, `/dev/zero`) is refused with none
/// of its contents read, and so is a pipe, which would wait for a writer.
///
/// # Errors
///
/// If the file is outside the folders, is not a regular file, cannot be read or is too large.
pub fn read_served_lesson(file: &Path, folders: &[PathBuf]) -> anyhow::Result<Source> {
    let real = std::fs::canonicalize(file).with_context(|| format!("cannot read {}", file.display()))?;
    if !folders.iter().any(|folder| real.starts_with(folder)) {
        bail!("{} is a link to a file outside the lessons' folders; it is not read", file.display());
    }
    let metadata = std::fs::metadata(&real).with_context(|| format!("cannot read {}", file.display()))?;
    if !metadata.is_file() {
        bail!("{} is not a regular file (a pipe, a device or a folder); it is not read", file.display());
    }
    read_lesson(file)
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
