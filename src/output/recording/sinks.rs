//! Where a recording's chunks go as they are made: an `.rrd` being encoded, a file written
//! atomically, or the SDK's streams.

use rerun::RecordingStream;
use rerun::external::re_build_info::CrateVersion;
use rerun::external::re_log_encoding::{EncodeError, Encoder, EncodingOptions};
use rerun::external::re_log_types::{LogMsg, StoreId, StoreKind};
use rerun::log::Chunk;

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};

use tempfile::NamedTempFile;

use super::base::{APPLICATION_ID, RecordError};
use super::blueprint::{self, Layout, Opening};
use crate::model::Lesson;
use crate::output::atomic::{self, WriteError};
use crate::output::timing::Pace;

/// Where the chunks of a recording go, as they are made.
pub(crate) trait Chunks {
    /// Takes one chunk.
    fn send(&self, chunk: Chunk) -> Result<(), RecordError>;
}

/// An `.rrd` being encoded, chunk by chunk as they are made: nothing of the recording is held
/// but the few chunks on their way.
///
/// The encoding (Arrow IPC, compression, the write) runs on a thread of its own while the next
/// chunks are made: one encoder takes them in the order they were sent, so the file is the same
/// as if they were encoded one by one.
pub(crate) struct RrdEncoder<'a, W: std::io::Write + Send + 'static> {
    chunks: std::sync::mpsc::SyncSender<Chunk>,
    encoding: std::thread::JoinHandle<Result<Encoder<W>, RecordError>>,
    /// Once set (by Ctrl-C), encoding stops.
    cancel: Option<&'a AtomicBool>,
}

/// How many chunks may wait to be encoded: a few megabytes.
const CHUNKS_ON_THEIR_WAY: usize = 4;

impl<'a, W: std::io::Write + Send + 'static> RrdEncoder<'a, W> {
    /// Starts the `.rrd` of `lesson`: its store info and its layout, as the SDK makes them.
    ///
    /// # Errors
    ///
    /// [`RecordError`] if the SDK or the encoder fails.
    pub(crate) fn start(
        lesson: &Lesson,
        recording_id: &str,
        opening: Opening,
        layout: Layout,
        pace: Pace,
        writer: W,
        cancel: Option<&'a AtomicBool>,
    ) -> Result<Self, RecordError> {
        let store_id = StoreId::new(StoreKind::Recording, APPLICATION_ID, recording_id);
        let mut encoder = Encoder::new_eager(CrateVersion::LOCAL, EncodingOptions::PROTOBUF_COMPRESSED, writer)
            .map_err(RecordError::Encode)?;
        let (layout, activation) =
            blueprint::messages(lesson, &format!("{recording_id}-layout"), opening, layout, pace)?;
        let start = std::iter::once(blueprint::store_info(StoreKind::Recording, recording_id)).chain(layout);
        for message in start.chain([LogMsg::BlueprintActivationCommand(activation)]) {
            encoder.append(&message).map_err(RecordError::Encode)?;
        }
        let (chunks, received) = std::sync::mpsc::sync_channel::<Chunk>(CHUNKS_ON_THEIR_WAY);
        let encoding = std::thread::Builder::new()
            .name("rrd encoder".into())
            .spawn(move || {
                let mut failed = None;
                // After a failure the rest is received and dropped: the first error is the one
                // `finish` reports.
                for chunk in received {
                    if failed.is_none() {
                        let message = chunk
                            .to_arrow_msg()
                            .map_err(RecordError::from)
                            .map(|msg| LogMsg::ArrowMsg(store_id.clone(), msg));
                        if let Err(error) = message.and_then(|m| encoder.append(&m).map_err(RecordError::Encode)) {
                            failed = Some(error);
                        }
                    }
                }
                failed.map_or(Ok(encoder), Err)
            })
            .map_err(|e| RecordError::Encode(EncodeError::Write(e)))?;
        Ok(Self { chunks, encoding, cancel })
    }

    /// Writes the footer, and returns the writer.
    ///
    /// # Errors
    ///
    /// [`RecordError`] if a chunk or the footer cannot be written.
    pub(crate) fn finish(self) -> Result<W, RecordError> {
        drop(self.chunks);
        let mut encoder = self.encoding.join().unwrap_or_else(|panic| std::panic::resume_unwind(panic))?;
        encoder.finish().map_err(RecordError::Encode)?;
        encoder.into_inner().map_err(RecordError::Encode)
    }
}

impl<W: std::io::Write + Send + 'static> Chunks for RrdEncoder<'_, W> {
    fn send(&self, chunk: Chunk) -> Result<(), RecordError> {
        if self.cancel.is_some_and(|cancel| cancel.load(Ordering::Relaxed)) {
            return Err(RecordError::Cancelled);
        }
        // The encoder stops taking chunks only by panicking; its panic is printed as it happens.
        self.chunks.send(chunk).map_err(|_| {
            RecordError::Encode(EncodeError::Write(std::io::Error::other("the encoder of the .rrd stopped")))
        })
    }
}

/// An `.rrd` file being written atomically, chunk by chunk: into a temporary file beside it,
/// renamed over it by [`RrdFile::finish`]. Dropped unfinished, it leaves nothing behind.
pub(crate) struct RrdFile<'a> {
    path: PathBuf,
    temp: NamedTempFile,
    encoder: RrdEncoder<'a, std::io::BufWriter<std::fs::File>>,
}

impl<'a> RrdFile<'a> {
    /// Starts the file of `lesson` at `path`.
    ///
    /// # Errors
    ///
    /// [`RecordError`] if the folder cannot hold it, or the encoder fails.
    pub(crate) fn create(
        lesson: &Lesson,
        recording_id: &str,
        opening: Opening,
        layout: Layout,
        pace: Pace,
        path: &Path,
        cancel: Option<&'a AtomicBool>,
    ) -> Result<Self, RecordError> {
        let temp = atomic::temp_beside(path)?;
        let file = temp.as_file().try_clone().map_err(|e| WriteError::write(path, e))?;
        let writer = std::io::BufWriter::new(file);
        let encoder = RrdEncoder::start(lesson, recording_id, opening, layout, pace, writer, cancel)
            .map_err(|e| on_path(path, e))?;
        Ok(Self { path: path.to_owned(), temp, encoder })
    }

    /// An error of writing this file, about its path.
    pub(crate) fn error(&self, error: RecordError) -> RecordError {
        on_path(&self.path, error)
    }

    /// Writes the footer, and renames the file into place.
    ///
    /// # Errors
    ///
    /// [`RecordError`] if it cannot be written, or was cancelled.
    pub(crate) fn finish(self) -> Result<(), RecordError> {
        let cancel = self.encoder.cancel;
        let writer = self.encoder.finish().map_err(|e| on_path(&self.path, e))?;
        writer.into_inner().map_err(|e| WriteError::write(&self.path, e.into_error()))?;
        if cancel.is_some_and(|cancel| cancel.load(Ordering::Relaxed)) {
            return Err(RecordError::Cancelled);
        }
        atomic::commit(self.temp, &self.path)?;
        Ok(())
    }
}

impl Chunks for RrdFile<'_> {
    fn send(&self, chunk: Chunk) -> Result<(), RecordError> {
        self.encoder.send(chunk)
    }
}

/// A write that fails (a full disk) is the file system's error, about the file's path.
fn on_path(path: &Path, error: RecordError) -> RecordError {
    match error {
        RecordError::Encode(EncodeError::Write(source)) => WriteError::write(path, source).into(),
        other => other,
    }
}

/// Recording streams: a live viewer, say.
pub(crate) struct Streams<'a>(pub &'a [&'a RecordingStream]);

impl Chunks for Streams<'_> {
    fn send(&self, chunk: Chunk) -> Result<(), RecordError> {
        if let Some((last, others)) = self.0.split_last() {
            for rec in others {
                rec.send_chunk(chunk.clone());
            }
            last.send_chunk(chunk);
        }
        Ok(())
    }
}
