//! Writing files so that nobody ever sees half of one: the bytes go to a temporary file beside
//! the destination, which is renamed over it only once complete. If anything fails the temporary
//! file is removed, and whatever was at the destination before is left as it was. Errors name
//! the destination, or the folder at fault, never the temporary file.

use std::io::Write as _;
use std::path::{Path, PathBuf};

use tempfile::NamedTempFile;

/// Why a file could not be written.
#[derive(Debug, thiserror::Error)]
pub enum WriteError {
    /// The folder it goes in does not exist.
    #[error("cannot write {path}: the folder {folder} does not exist; create it first (`mkdir -p {folder}`)")]
    NoFolder {
        /// The file.
        path: String,
        /// Its folder.
        folder: String,
    },
    /// The folder exists but a file cannot be made in it.
    #[error("cannot create a file in the folder {folder}")]
    Create {
        /// The folder.
        folder: String,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// Writing, syncing or renaming failed: a full disk, say.
    #[error("cannot write {path}")]
    Write {
        /// The file.
        path: String,
        /// Why.
        #[source]
        source: std::io::Error,
    },
}

impl WriteError {
    /// A failure to write `path`.
    #[must_use]
    pub fn write(path: &Path, source: std::io::Error) -> Self {
        Self::Write { path: path.display().to_string(), source }
    }
}

/// The folder a file goes in: `.` for a bare name.
fn folder_of(destination: &Path) -> PathBuf {
    destination.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new(".")).to_owned()
}

/// A new temporary file in the destination's folder, hidden (`.NAME.XXXXXX.tmp`), readable like
/// any file the user writes. It is deleted when dropped, unless [`commit`] renames it.
///
/// # Errors
///
/// If the folder does not exist or no file can be made in it.
pub fn temp_beside(destination: &Path) -> Result<NamedTempFile, WriteError> {
    let dir = folder_of(destination);
    let name = destination.file_name().map_or_else(|| "file".into(), |n| n.to_string_lossy().into_owned());
    let prefix = format!(".{name}.");
    let mut builder = tempfile::Builder::new();
    builder.prefix(&prefix).suffix(".tmp");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt as _;
        builder.permissions(std::fs::Permissions::from_mode(0o644));
    }
    builder.tempfile_in(&dir).map_err(|error| {
        let folder = dir.display().to_string();
        if error.kind() == std::io::ErrorKind::NotFound && !dir.exists() {
            return WriteError::NoFolder { path: destination.display().to_string(), folder };
        }
        // tempfile ends its message with "at path" and the temporary file's name; the folder
        // is what matters, and the system's reason before it.
        let message = error.to_string();
        let reason = message.split(" at path ").next().unwrap_or(&message).to_owned();
        let source = std::io::Error::new(error.kind(), reason);
        WriteError::Create { folder, source }
    })
}

/// Makes the temporary file durable and renames it over `destination`.
///
/// # Errors
///
/// If it cannot be synced or renamed.
pub fn commit(temp: NamedTempFile, destination: &Path) -> Result<(), WriteError> {
    temp.as_file().sync_all().map_err(|e| WriteError::write(destination, e))?;
    temp.persist(destination).map_err(|e| WriteError::write(destination, e.error))?;
    Ok(())
}

/// Writes `bytes` to `destination` atomically.
///
/// # Errors
///
/// If the file cannot be written; `destination` is then untouched.
pub fn write(destination: &Path, bytes: &[u8]) -> Result<(), WriteError> {
    let mut temp = temp_beside(destination)?;
    temp.write_all(bytes).map_err(|e| WriteError::write(destination, e))?;
    commit(temp, destination)
}
