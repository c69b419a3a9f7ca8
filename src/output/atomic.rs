//! Writing files so that nobody ever sees half of one: the bytes go to a temporary file beside
//! the destination, which is renamed over it only once complete. If anything fails the temporary
//! file is removed, and whatever was at the destination before is left as it was.

use std::io::Write as _;
use std::path::Path;

use tempfile::NamedTempFile;

/// A new temporary file in the destination's folder, hidden (`.NAME.XXXXXX.tmp`), readable like
/// any file the user writes. It is deleted when dropped, unless [`commit`] renames it.
///
/// # Errors
///
/// If the folder does not exist or cannot be written.
pub fn temp_beside(destination: &Path) -> std::io::Result<NamedTempFile> {
    let dir = destination.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    let name = destination.file_name().map_or_else(|| "file".into(), |n| n.to_string_lossy().into_owned());
    let prefix = format!(".{name}.");
    let mut builder = tempfile::Builder::new();
    builder.prefix(&prefix).suffix(".tmp");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt as _;
        builder.permissions(std::fs::Permissions::from_mode(0o644));
    }
    builder.tempfile_in(dir)
}

/// Makes the temporary file durable and renames it over `destination`.
///
/// # Errors
///
/// If it cannot be synced or renamed.
pub fn commit(temp: NamedTempFile, destination: &Path) -> std::io::Result<()> {
    temp.as_file().sync_all()?;
    temp.persist(destination).map_err(|e| e.error)?;
    Ok(())
}

/// Writes `bytes` to `destination` atomically.
///
/// # Errors
///
/// If the file cannot be written; `destination` is then untouched.
pub fn write(destination: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let mut temp = temp_beside(destination)?;
    temp.write_all(bytes)?;
    commit(temp, destination)
}
